#version 330 core
// field.frag: a scalar through the colormap. The scalar is the R32F field
// texture (bilinear between grid nodes), or, for the colour bar (u_ramp = 1),
// the texture coordinate v_uv.y itself. t = (value - vmin) * u_scale, clamped
// to [0, 1]; the colormap is an n x 1 texture whose texel centres are the
// table's rows, so t = 0 gives row 0 exactly and t = 1 the last row.
in vec2 v_uv;
uniform sampler2D u_field;
uniform sampler2D u_cmap;
uniform float u_vmin;
uniform float u_scale;
uniform int u_ramp;
out vec4 o_color;

void main()
{
    float t = (u_ramp != 0) ? v_uv.y : (texture(u_field, v_uv).r - u_vmin) * u_scale;
    t = clamp(t, 0.0, 1.0);
    float n = float(textureSize(u_cmap, 0).x);
    o_color = vec4(texture(u_cmap, vec2((t * (n - 1.0) + 0.5) / n, 0.5)).rgb, 1.0);
}
