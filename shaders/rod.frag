#version 330 core
// rod.frag: a capped cylinder seen from above. The nearest point of the
// rod's axis segment (half length u_half_len - u_radius) gives the offset q;
// |q| <= r is inside, and the surface normal is (q / r, sqrt(1 - |q/r|^2)):
// across the width that is the cylinder's normal, beyond the segment's ends
// the hemispherical cap's. Lighting: ambient + Lambert diffuse + Blinn-Phong
// specular, light from the upper left and towards the viewer (u_light, in
// image x, image y, towards the viewer), viewer along +z. The centre line
// (normal towards the viewer) comes out at about the rod's colour v_color. Coverage of the
// edge pixel is antialiased over one pixel.
in vec2 v_local;
flat in vec2 v_axis;
flat in vec3 v_color;
uniform float u_half_len;
uniform float u_radius;
uniform float u_px;
uniform vec3 u_light;
out vec4 o_color;

void main()
{
    float hs = max(u_half_len - u_radius, 0.0);
    vec2 q = vec2(v_local.x - clamp(v_local.x, -hs, hs), v_local.y);
    float d = length(q);
    float cover = clamp((u_radius - d) / u_px + 0.5, 0.0, 1.0);
    if (cover <= 0.0)
        discard;
    vec2 qn = q / u_radius;
    float nz = sqrt(max(1.0 - dot(qn, qn), 0.0));
    vec2 nxy = v_axis * qn.x + vec2(-v_axis.y, v_axis.x) * qn.y;
    vec3 n = vec3(nxy, nz);
    vec3 L = normalize(u_light);
    vec3 H = normalize(L + vec3(0.0, 0.0, 1.0));
    float diff = max(dot(n, L), 0.0);
    float spec = pow(max(dot(n, H), 0.0), 80.0);
    vec3 c = v_color * (0.35 + 0.75 * diff) + vec3(0.25 * spec);
    o_color = vec4(min(c, vec3(1.0)), cover);
}
