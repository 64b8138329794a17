#version 330 core
// line.frag: solid colour, coverage falling from 1 to 0 over the pixel at
// each side of the line (|distance| from half width - 0.5 to + 0.5).
in vec2 v_edge;
in vec3 v_rgb;
out vec4 o_color;

void main()
{
    float cover = clamp(v_edge.y + 0.5 - abs(v_edge.x), 0.0, 1.0);
    if (cover <= 0.0)
        discard;
    o_color = vec4(v_rgb, cover);
}
