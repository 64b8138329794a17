#version 330 core
// field.vert: a quad carrying texture coordinates, for the colour-mapped
// scalar field (world positions) and for the colour bar (pixel positions).
// u_xform maps the input position to clip space: ndc = pos * xy + zw.
layout(location = 0) in vec2 a_pos;
layout(location = 1) in vec2 a_uv;
uniform vec4 u_xform;
out vec2 v_uv;

void main()
{
    v_uv = a_uv;
    gl_Position = vec4(a_pos * u_xform.xy + u_xform.zw, 0.0, 1.0);
}
