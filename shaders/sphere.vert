#version 330 core
// sphere.vert: one camera-facing quad per sphere (instanced), in view space
// (x right, y up, z towards the viewer; the centres are computed in double
// on the CPU relative to the eye). The quad lies in the plane through the
// centre facing the viewer, 1.25 radii across each way: a sphere's
// silhouette in perspective is an ellipse a little larger than its radius
// (by r / sqrt(d^2 - r^2) of the distance d: under 1% for the scenes drawn),
// and the fragment shader ray-casts the exact sphere inside the quad.
layout(location = 0) in vec2 a_corner;   // a corner of [-1,1]^2
layout(location = 1) in vec4 a_sphere;   // centre (view space) and radius
layout(location = 2) in vec3 a_color;
uniform mat4 u_proj;
out vec3 v_pos;                          // the quad's point, view space
flat out vec4 v_sphere;
flat out vec3 v_color;

void main()
{
    v_sphere = a_sphere;
    v_color = a_color;
    v_pos = a_sphere.xyz + vec3(a_corner * 1.25 * a_sphere.w, 0.0);
    gl_Position = u_proj * vec4(v_pos, 1.0);
}
