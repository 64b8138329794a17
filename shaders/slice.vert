#version 330 core
// slice.vert: the plane the flow is drawn on, a quad in view space with
// the field's texture coordinates.
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec2 a_uv;
uniform mat4 u_proj;
out vec2 v_uv;

void main()
{
    v_uv = a_uv;
    gl_Position = u_proj * vec4(a_pos, 1.0);
}
