#version 330 core
// rod.vert: one quad per rod (instanced). a_corner is a corner of the unit
// square [-1,1]^2; a_rod the rod's centre (x, z, relative to the view centre)
// and unit axis (ax, az). The quad covers the capsule plus 1.5 pixels for the
// antialiased edge. v_local: position along and across the rod, world units.
layout(location = 0) in vec2 a_corner;
layout(location = 1) in vec4 a_rod;
layout(location = 2) in vec3 a_color; // the rod's colour
uniform vec4 u_xform;
uniform float u_half_len;  // half the tip-to-tip length
uniform float u_radius;
uniform float u_px;        // world units per pixel
out vec2 v_local;
flat out vec2 v_axis;
flat out vec3 v_color;

void main()
{
    vec2 a = a_rod.zw;
    vec2 p = vec2(-a.y, a.x);
    vec2 ext = vec2(u_half_len + 1.5 * u_px, u_radius + 1.5 * u_px);
    v_local = a_corner * ext;
    v_axis = a;
    v_color = a_color;
    vec2 w = a_rod.xy + a * v_local.x + p * v_local.y;
    gl_Position = vec4(w * u_xform.xy + u_xform.zw, 0.0, 1.0);
}
