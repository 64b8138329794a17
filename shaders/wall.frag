#version 330 core
// wall.frag: the slab's colour u_base times the face's shade; on the top
// face (shade 1) grid lines u_line_px pixels wide where v_grid is an
// integer, antialiased by the screen-space rate of v_grid (fwidth), so a
// line keeps its width in pixels however far or tilted the plane is.
in vec2 v_grid;
in float v_shade;
uniform vec3 u_base;
uniform vec3 u_line;
uniform float u_line_px;
out vec4 o_color;

void main()
{
    vec3 c = u_base * v_shade;
    if (v_shade > 0.999) {
        vec2 w = max(fwidth(v_grid), vec2(1e-6));
        vec2 g = abs(fract(v_grid - 0.5) - 0.5) / w;
        float dist = min(g.x, g.y);
        float a = clamp(0.5 * u_line_px + 0.5 - dist, 0.0, 1.0);
        c = mix(c, u_line, a);
    }
    o_color = vec4(c, 1.0);
}
