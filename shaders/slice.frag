#version 330 core
// slice.frag: the field on the slice through the colormap, as field.frag
// (t = (value - vmin) * u_scale, clamped), at opacity u_alpha (what is
// behind the plane shows through it dimmed).
in vec2 v_uv;
uniform sampler2D u_field;
uniform sampler2D u_cmap;
uniform float u_vmin;
uniform float u_scale;
uniform float u_alpha;
out vec4 o_color;

void main()
{
    float t = clamp((texture(u_field, v_uv).r - u_vmin) * u_scale, 0.0, 1.0);
    float n = float(textureSize(u_cmap, 0).x);
    o_color = vec4(texture(u_cmap, vec2((t * (n - 1.0) + 0.5) / n, 0.5)).rgb, u_alpha);
}
