#version 330 core
// line.vert: triangles of thick lines and arrow heads, expanded on the CPU.
// a_edge.x: signed distance from the line's centre in pixels at this vertex,
// a_edge.y: the line's half width in pixels (a large value: no edge, as for
// arrow heads). u_xform maps a_pos to clip space: ndc = pos * xy + zw.
layout(location = 0) in vec2 a_pos;
layout(location = 1) in vec2 a_edge;
layout(location = 2) in vec3 a_rgb;
uniform vec4 u_xform;
out vec2 v_edge;
out vec3 v_rgb;

void main()
{
    v_edge = a_edge;
    v_rgb = a_rgb;
    gl_Position = vec4(a_pos * u_xform.xy + u_xform.zw, 0.0, 1.0);
}
