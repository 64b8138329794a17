#version 330 core
// sphere.frag: the sphere inside its quad, ray-cast in view space: the ray
// from the eye (perspective, u_persp 1) or along -z (orthographic) through
// the quad's point meets the sphere |p - c| = r at its first root; a miss
// is discarded. The hit point gives the normal (lighting: ambient +
// Lambert diffuse + Blinn-Phong specular, the light u_light in view space)
// and the depth written (gl_FragDepth from u_proj), so spheres overlap as
// they do in space and hide what is behind them. The ray's origin is first
// moved to its point nearest the centre (t0), so the root is solved with
// numbers of the sphere's size, not the eye's distance (in float, b^2 - c
// at a distance of 100 radii would lose the radius).
in vec3 v_pos;
flat in vec4 v_sphere;
flat in vec3 v_color;
uniform mat4 u_proj;
uniform int u_persp;
uniform vec3 u_light;
out vec4 o_color;

void main()
{
    vec3 o = u_persp != 0 ? vec3(0.0) : vec3(v_pos.xy, 0.0);
    vec3 d = u_persp != 0 ? normalize(v_pos) : vec3(0.0, 0.0, -1.0);
    o += dot(v_sphere.xyz - o, d) * d;
    vec3 oc = o - v_sphere.xyz;
    float disc = v_sphere.w * v_sphere.w - dot(oc, oc);
    if (disc < 0.0)
        discard;
    vec3 h = o - sqrt(disc) * d;
    vec3 n = (h - v_sphere.xyz) / v_sphere.w;
    vec3 l = normalize(u_light);
    vec3 hv = normalize(l - d);
    float diff = max(dot(n, l), 0.0);
    float spec = pow(max(dot(n, hv), 0.0), 60.0);
    vec3 col = v_color * (0.35 + 0.7 * diff) + vec3(0.22 * spec);
    vec4 clip = u_proj * vec4(h, 1.0);
    gl_FragDepth = 0.5 * clip.z / clip.w + 0.5;
    o_color = vec4(min(col, vec3(1.0)), 1.0);
}
