#version 330 core
// wall.vert: the faces of the wall's slab (or the grid's plane), in view
// space. a_grid: the world (x, y) over the grid's step (its lines where
// these are integers); a_shade: the face's brightness, 1 on top (where the
// grid is drawn), less on the sides.
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec2 a_grid;
layout(location = 2) in float a_shade;
uniform mat4 u_proj;
out vec2 v_grid;
out float v_shade;

void main()
{
    v_grid = a_grid;
    v_shade = a_shade;
    gl_Position = u_proj * vec4(a_pos, 1.0);
}
