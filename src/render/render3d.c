/*
 * render3d.c: the 3D view of render3d.h in a renderer's OSMesa context.
 *
 * Three programs of its own: sphere (instanced impostor quads, ray-cast,
 * writing depth), wall (the slab's faces and the grid drawn on its top by
 * the fragment shader) and slice (a textured quad through the colormap);
 * the paths and everything 2D go through the renderer's own passes
 * (render_gl.h). Every vertex is sent in view coordinates computed in
 * double (render3d.h); the projection matrix holds the lens shift. Scratch
 * arrays grow to the largest frame seen and are reused.
 */
#define GL_GLEXT_PROTOTYPES 1
#include "render/render3d.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "render/render_gl.h"

/* Floats a sphere instance carries: view-space centre, radius, colour. */
#define SPHERE_FLOATS 7
/* Floats a wall vertex carries: view-space position, grid (x, y) / step, shade. */
#define WALL_FLOATS 6
/* The slice's opacity: what is behind the plane shows through dimmed. */
#define SLICE_ALPHA 0.85f

struct bac_view3d {
    bac_renderer *r;
    GLuint prog_sphere, prog_wall, prog_slice;
    GLuint vao_sphere, vbo_corner, vbo_sphere;
    GLuint vao_wall, vbo_wall;
    GLuint vao_slice, vbo_slice, tex_slice;
    float *inst;
    size_t inst_cap;
    double *pts; /* the paths' pixels, x then y of each path */
    size_t pts_cap;
    bac_render_line *lines;
    size_t lines_cap;
    float *field;
    size_t field_cap;
};

/* ---- the camera ---- */

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void cross3(const double a[3], const double b[3], double c[3])
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

static void unit3(double a[3])
{
    double l = sqrt(dot3(a, a));
    for (int i = 0; i < 3; i++)
        a[i] /= l;
}

void bac_camera3d_look(bac_camera3d *c, const double target[3], const double dir[3],
                       const double up[3], double distance, int perspective)
{
    double d[3] = {dir[0], dir[1], dir[2]};
    unit3(d);
    cross3(d, up, c->right);
    unit3(c->right);
    cross3(c->right, d, c->up);
    for (int i = 0; i < 3; i++) {
        c->back[i] = -d[i];
        c->eye[i] = target[i] - distance * d[i];
    }
    c->perspective = perspective;
    c->f = 1.0;
    c->cx = c->cy = 0.0;
    c->znear = 1e-3;
    c->zfar = 1e6;
}

/* p in view coordinates. */
static void to_view(const bac_camera3d *c, const double p[3], double v[3])
{
    double q[3] = {p[0] - c->eye[0], p[1] - c->eye[1], p[2] - c->eye[2]};
    v[0] = dot3(q, c->right);
    v[1] = dot3(q, c->up);
    v[2] = dot3(q, c->back);
}

int bac_camera3d_project(const bac_camera3d *c, const double p[3], double px[2],
                         double *depth)
{
    double v[3];
    to_view(c, p, v);
    double d = -v[2];
    if (depth)
        *depth = d;
    if (!(d > 0))
        return 0;
    double s = c->perspective ? 1.0 / d : 1.0;
    px[0] = c->cx + c->f * v[0] * s;
    px[1] = c->cy + c->f * v[1] * s;
    return 1;
}

void bac_camera3d_fit(bac_camera3d *c, int n, const double *pts, double x0, double y0,
                      double x1, double y1)
{
    double a0 = INFINITY, a1 = -INFINITY, b0 = INFINITY, b1 = -INFINITY;
    double d0 = INFINITY, d1 = -INFINITY;
    for (int i = 0; i < n; i++) {
        double v[3];
        to_view(c, pts + 3 * i, v);
        double d = -v[2], s = c->perspective ? 1.0 / d : 1.0;
        a0 = fmin(a0, v[0] * s);
        a1 = fmax(a1, v[0] * s);
        b0 = fmin(b0, v[1] * s);
        b1 = fmax(b1, v[1] * s);
        d0 = fmin(d0, d);
        d1 = fmax(d1, d);
    }
    double fa = (x1 - x0) / fmax(a1 - a0, 1e-300), fb = (y1 - y0) / fmax(b1 - b0, 1e-300);
    c->f = fmin(fa, fb);
    c->cx = 0.5 * (x0 + x1) - c->f * 0.5 * (a0 + a1);
    c->cy = 0.5 * (y0 + y1) - c->f * 0.5 * (b0 + b1);
    double span = fmax(d1 - d0, 1e-6 * fmax(fabs(d1), 1.0));
    c->znear = fmax(d0 - span, c->perspective ? 0.05 * d0 : 1e-9);
    c->zfar = d1 + span;
}

/* The projection matrix (column-major) from view coordinates to clip
 * space for a W x H frame: render3d.h's pixel map, the depths znear ..
 * zfar onto -1 .. 1. */
static void projection(const bac_camera3d *c, int W, int H, float m[16])
{
    double n = c->znear, f = c->zfar;
    memset(m, 0, 16 * sizeof *m);
    m[0] = (float)(2 * c->f / W);
    m[5] = (float)(2 * c->f / H);
    if (c->perspective) {
        m[8] = (float)(1 - 2 * c->cx / W);
        m[9] = (float)(1 - 2 * c->cy / H);
        m[10] = (float)(-(f + n) / (f - n));
        m[11] = -1.0f;
        m[14] = (float)(-2 * f * n / (f - n));
    } else {
        m[12] = (float)(2 * c->cx / W - 1);
        m[13] = (float)(2 * c->cy / H - 1);
        m[10] = (float)(-2 / (f - n));
        m[14] = (float)(-(f + n) / (f - n));
        m[15] = 1.0f;
    }
}

/* ---- life cycle ---- */

static GLuint attrib_buffer(GLuint vao)
{
    GLuint vbo;
    glBindVertexArray(vao);
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    return vbo;
}

static void attrib(GLuint loc, int size, int stride, int offset, int divisor)
{
    glVertexAttribPointer(loc, size, GL_FLOAT, GL_FALSE, stride * (int)sizeof(float),
                          (void *)(offset * sizeof(float)));
    glVertexAttribDivisor(loc, (GLuint)divisor);
    glEnableVertexAttribArray(loc);
}

static void open_buffers(bac_view3d *v)
{
    static const float corners[8] = {-1, -1, 1, -1, -1, 1, 1, 1};
    glGenVertexArrays(1, &v->vao_sphere);
    v->vbo_corner = attrib_buffer(v->vao_sphere);
    glBufferData(GL_ARRAY_BUFFER, sizeof corners, corners, GL_STATIC_DRAW);
    attrib(0, 2, 2, 0, 0);
    glGenBuffers(1, &v->vbo_sphere);
    glBindBuffer(GL_ARRAY_BUFFER, v->vbo_sphere);
    attrib(1, 4, SPHERE_FLOATS, 0, 1);
    attrib(2, 3, SPHERE_FLOATS, 4, 1);
    glGenVertexArrays(1, &v->vao_wall);
    v->vbo_wall = attrib_buffer(v->vao_wall);
    attrib(0, 3, WALL_FLOATS, 0, 0);
    attrib(1, 2, WALL_FLOATS, 3, 0);
    attrib(2, 1, WALL_FLOATS, 5, 0);
    glGenVertexArrays(1, &v->vao_slice);
    v->vbo_slice = attrib_buffer(v->vao_slice);
    attrib(0, 3, 5, 0, 0);
    attrib(1, 2, 5, 3, 0);
    glBindVertexArray(0);
    glGenTextures(1, &v->tex_slice);
    glBindTexture(GL_TEXTURE_2D, v->tex_slice);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

bac_view3d *bac_view3d_new(bac_renderer *r, const char *shader_dir, bac_err *err)
{
    if (!r || !shader_dir) {
        bac_fail(err, BAC_EINPUT, "render: the 3D view needs a renderer and a shader folder");
        return NULL;
    }
    bac_view3d *v = calloc(1, sizeof *v);
    if (!v) {
        bac_fail(err, BAC_ENOMEM, "render: out of memory for the 3D view");
        return NULL;
    }
    v->r = r;
    if (!bac_render_gl_current(r)) {
        free(v);
        bac_fail(err, BAC_EIO, "render: cannot make the OSMesa context current");
        return NULL;
    }
    v->prog_sphere = bac_render_gl_program(shader_dir, "sphere", err);
    if (v->prog_sphere)
        v->prog_wall = bac_render_gl_program(shader_dir, "wall", err);
    if (v->prog_wall)
        v->prog_slice = bac_render_gl_program(shader_dir, "slice", err);
    if (!v->prog_slice) {
        bac_view3d_free(v);
        return NULL;
    }
    open_buffers(v);
    GLenum e = glGetError();
    if (e != GL_NO_ERROR) {
        bac_view3d_free(v);
        bac_fail(err, BAC_EIO, "render: GL error 0x%x setting up the 3D view", (unsigned)e);
        return NULL;
    }
    return v;
}

void bac_view3d_free(bac_view3d *v)
{
    if (!v)
        return;
    if (bac_render_gl_current(v->r)) {
        GLuint bufs[] = {v->vbo_corner, v->vbo_sphere, v->vbo_wall, v->vbo_slice};
        GLuint vaos[] = {v->vao_sphere, v->vao_wall, v->vao_slice};
        glDeleteBuffers(4, bufs);
        glDeleteVertexArrays(3, vaos);
        glDeleteTextures(1, &v->tex_slice);
        glDeleteProgram(v->prog_sphere);
        glDeleteProgram(v->prog_wall);
        glDeleteProgram(v->prog_slice);
    }
    free(v->inst);
    free(v->pts);
    free(v->lines);
    free(v->field);
    free(v);
}

/* ---- checks ---- */

static int finite3(const double *p) { return isfinite(p[0]) && isfinite(p[1]) && isfinite(p[2]); }

static bac_status check_camera(const bac_camera3d *c, bac_err *err)
{
    if (!(finite3(c->eye) && finite3(c->right) && finite3(c->up) && finite3(c->back)))
        return bac_fail(err, BAC_EINPUT, "render: the camera's eye or frame is not finite");
    if (!(isfinite(c->f) && c->f > 0 && isfinite(c->cx) && isfinite(c->cy)))
        return bac_fail(err, BAC_EINPUT, "render: the camera's scale must be > 0, got %g", c->f);
    if (!(c->znear > 0 && c->zfar > c->znear && isfinite(c->zfar)))
        return bac_fail(err, BAC_EINPUT, "render: the camera's depths need 0 < near < far, got "
                        "%g, %g", c->znear, c->zfar);
    return BAC_OK;
}

static bac_status check_scene3d(const bac_render_scene3d *s, bac_err *err)
{
    bac_status st = check_camera(&s->cam, err);
    if (st)
        return st;
    if (s->nspheres < 0 || (s->nspheres > 0 && !s->sphere_xyz))
        return bac_fail(err, BAC_EINPUT, "render: %d spheres without their centres", s->nspheres);
    if (s->nspheres > 0 && !s->sphere_radius && !(s->radius > 0 && isfinite(s->radius)))
        return bac_fail(err, BAC_EINPUT, "render: the spheres' radius must be > 0, got %g",
                        s->radius);
    if (s->npoints < 0 || (s->npoints > 0 && (!s->point_xyz || !(s->point_px > 0))))
        return bac_fail(err, BAC_EINPUT, "render: %d points without centres or a size > 0",
                        s->npoints);
    if (s->npaths < 0 || (s->npaths > 0 && !s->paths))
        return bac_fail(err, BAC_EINPUT, "render: %d paths without their array", s->npaths);
    if (s->plane != BAC_PLANE_NONE &&
        !(s->grid_step > 0 && isfinite(s->plane_z) && s->slab >= 0 &&
          s->plane_box[1] > s->plane_box[0] && s->plane_box[3] > s->plane_box[2]))
        return bac_fail(err, BAC_EINPUT, "render: the plane needs a box x0 < x1, y0 < y1, a grid "
                        "step > 0 and a slab >= 0, got step %g", s->grid_step);
    if (s->slice && (s->slice_nu < 2 || s->slice_nv < 2 || !(isfinite(s->vmin) &&
                                                          isfinite(s->vmax))))
        return bac_fail(err, BAC_EINPUT, "render: the slice needs >= 2 x 2 values and a finite "
                        "range, got %d x %d", s->slice_nu, s->slice_nv);
    return BAC_OK;
}

/* ---- drawing ---- */

/* A wall vertex: world point p, its grid coordinates, the face's shade. */
static float *wall_vertex(float *o, const bac_camera3d *c, const double p[3], double step,
                          double shade)
{
    double v[3];
    to_view(c, p, v);
    o[0] = (float)v[0];
    o[1] = (float)v[1];
    o[2] = (float)v[2];
    o[3] = (float)(p[0] / step);
    o[4] = (float)(p[1] / step);
    o[5] = (float)shade;
    return o + WALL_FLOATS;
}

/* One face, the quad a b c d (in order round it), as two triangles. */
static float *wall_face(float *o, const bac_camera3d *c, const double q[4][3], double step,
                        double shade)
{
    static const int tri[6] = {0, 1, 2, 0, 2, 3};
    for (int i = 0; i < 6; i++)
        o = wall_vertex(o, c, q[tri[i]], step, shade);
    return o;
}

/* The plane: its top face (shade 1, with the grid) and, for the wall, the
 * slab's four sides. */
static void draw_plane(bac_view3d *v, const bac_render_scene3d *s, const float proj[16])
{
    if (s->plane == BAC_PLANE_NONE)
        return;
    const double *b = s->plane_box;
    double z = s->plane_z, zb = z - s->slab;
    int wall = s->plane == BAC_PLANE_WALL;
    float buf[5 * 6 * WALL_FLOATS], *o = buf;
    const double top[4][3] = {{b[0], b[2], z}, {b[1], b[2], z}, {b[1], b[3], z}, {b[0], b[3], z}};
    o = wall_face(o, &s->cam, top, s->grid_step, 1.0);
    if (s->slab > 0) {
        const double sides[4][4][3] = {
            {{b[0], b[2], zb}, {b[1], b[2], zb}, {b[1], b[2], z}, {b[0], b[2], z}},
            {{b[0], b[3], zb}, {b[1], b[3], zb}, {b[1], b[3], z}, {b[0], b[3], z}},
            {{b[0], b[2], zb}, {b[0], b[3], zb}, {b[0], b[3], z}, {b[0], b[2], z}},
            {{b[1], b[2], zb}, {b[1], b[3], zb}, {b[1], b[3], z}, {b[1], b[2], z}}};
        /* the wall's sides darker; the grid plane's nearly its top's (it
         * is dark already), under 1 so no grid is drawn on them */
        const double shade[2][4] = {{0.62, 0.5, 0.7, 0.56}, {0.95, 0.9, 0.97, 0.93}};
        for (int f = 0; f < 4; f++)
            o = wall_face(o, &s->cam, sides[f], s->grid_step, shade[!wall][f]);
    }
    glUseProgram(v->prog_wall);
    glUniformMatrix4fv(glGetUniformLocation(v->prog_wall, "u_proj"), 1, GL_FALSE, proj);
    glUniform3f(glGetUniformLocation(v->prog_wall, "u_base"), wall ? 0.58f : 0.25f,
                wall ? 0.60f : 0.27f, wall ? 0.64f : 0.32f);
    glUniform3f(glGetUniformLocation(v->prog_wall, "u_line"), wall ? 0.28f : 0.50f,
                wall ? 0.30f : 0.54f, wall ? 0.35f : 0.60f);
    glUniform1f(glGetUniformLocation(v->prog_wall, "u_line_px"), 1.5f);
    glBindVertexArray(v->vao_wall);
    glBindBuffer(GL_ARRAY_BUFFER, v->vbo_wall);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)((size_t)(o - buf) * sizeof(float)), buf,
                 GL_STREAM_DRAW);
    glDrawArrays(GL_TRIANGLES, 0, (GLsizei)((o - buf) / WALL_FLOATS));
}

/* One sphere instance: centre p (world) in view coordinates, radius, colour. */
static void sphere_instance(float *d, const bac_camera3d *c, const double p[3], double radius,
                            const float *rgb)
{
    double w[3];
    to_view(c, p, w);
    d[0] = (float)w[0];
    d[1] = (float)w[1];
    d[2] = (float)w[2];
    d[3] = (float)radius;
    d[4] = rgb ? rgb[0] : BAC_RENDER_ROD_R;
    d[5] = rgb ? rgb[1] : BAC_RENDER_ROD_G;
    d[6] = rgb ? rgb[2] : BAC_RENDER_ROD_B;
}

/* The spheres and then the points (spheres point_px pixels in radius at
 * their depth), one instanced draw. */
static bac_status draw_spheres(bac_view3d *v, const bac_render_scene3d *s, const float proj[16],
                               bac_err *err)
{
    size_t n = (size_t)s->nspheres + (size_t)s->npoints;
    if (n == 0)
        return BAC_OK;
    void *p = v->inst;
    if (!bac_render_fit(&p, &v->inst_cap, n * SPHERE_FLOATS, sizeof *v->inst))
        return bac_fail(err, BAC_ENOMEM, "render: out of memory for %zu spheres", n);
    v->inst = p;
    const bac_camera3d *c = &s->cam;
    for (int i = 0; i < s->nspheres; i++)
        sphere_instance(v->inst + SPHERE_FLOATS * (size_t)i, c, s->sphere_xyz + 3 * i,
                        s->sphere_radius ? s->sphere_radius[i] : s->radius,
                        s->sphere_rgb ? s->sphere_rgb + 3 * i : NULL);
    size_t k = (size_t)s->nspheres;
    for (int i = 0; i < s->npoints; i++) {
        double d = 1.0;
        double px[2];
        bac_camera3d_project(c, s->point_xyz + 3 * i, px, &d);
        double rad = s->point_px / c->f * (c->perspective ? fmax(d, 1e-9) : 1.0);
        sphere_instance(v->inst + SPHERE_FLOATS * k++, c, s->point_xyz + 3 * i, rad,
                        s->point_rgb);
    }
    glUseProgram(v->prog_sphere);
    glUniformMatrix4fv(glGetUniformLocation(v->prog_sphere, "u_proj"), 1, GL_FALSE, proj);
    glUniform1i(glGetUniformLocation(v->prog_sphere, "u_persp"), c->perspective);
    glUniform3f(glGetUniformLocation(v->prog_sphere, "u_light"), -0.4f, 0.6f, 0.7f);
    glBindVertexArray(v->vao_sphere);
    glBindBuffer(GL_ARRAY_BUFFER, v->vbo_sphere);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(n * SPHERE_FLOATS * sizeof(float)), v->inst,
                 GL_STREAM_DRAW);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, (GLsizei)n);
    return BAC_OK;
}

/* The slice's quad with its texture (non-finite values drawn as vmin),
 * blended over the plane, depth-tested, not writing depth: the bodies,
 * drawn after it, show whole in front of it. */
static bac_status draw_slice(bac_view3d *v, const bac_render_scene3d *s, const float proj[16],
                             bac_err *err)
{
    if (!s->slice)
        return BAC_OK;
    size_t nn = (size_t)s->slice_nu * (size_t)s->slice_nv;
    void *p = v->field;
    if (!bac_render_fit(&p, &v->field_cap, nn, sizeof *v->field))
        return bac_fail(err, BAC_ENOMEM, "render: out of memory for the slice");
    v->field = p;
    for (size_t i = 0; i < nn; i++)
        v->field[i] = isfinite(s->slice[i]) ? s->slice[i] : s->vmin;
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, bac_render_gl_colormap(v->r));
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, v->tex_slice);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, s->slice_nu, s->slice_nv, 0, GL_RED, GL_FLOAT,
                 v->field);
    float q[20];
    float u0 = 0.5f / s->slice_nu, u1 = 1 - u0, v0 = 0.5f / s->slice_nv, v1 = 1 - v0;
    const float uv[4][2] = {{u0, v0}, {u1, v0}, {u0, v1}, {u1, v1}};
    for (int k = 0; k < 4; k++) {
        double w[3], vw[3];
        for (int i = 0; i < 3; i++)
            w[i] = s->slice_origin[i] + (k & 1) * s->slice_u[i] + (k >> 1) * s->slice_v[i];
        to_view(&s->cam, w, vw);
        float *o = q + 5 * k;
        o[0] = (float)vw[0], o[1] = (float)vw[1], o[2] = (float)vw[2];
        o[3] = uv[k][0], o[4] = uv[k][1];
    }
    float scale = s->vmax > s->vmin ? 1.0f / (s->vmax - s->vmin) : 0.0f;
    GLuint pr = v->prog_slice;
    glUseProgram(pr);
    glUniformMatrix4fv(glGetUniformLocation(pr, "u_proj"), 1, GL_FALSE, proj);
    glUniform1i(glGetUniformLocation(pr, "u_field"), 0);
    glUniform1i(glGetUniformLocation(pr, "u_cmap"), 1);
    glUniform1f(glGetUniformLocation(pr, "u_vmin"), s->vmin);
    glUniform1f(glGetUniformLocation(pr, "u_scale"), scale);
    glUniform1f(glGetUniformLocation(pr, "u_alpha"), SLICE_ALPHA);
    glDepthMask(GL_FALSE);
    glBindVertexArray(v->vao_slice);
    glBindBuffer(GL_ARRAY_BUFFER, v->vbo_slice);
    glBufferData(GL_ARRAY_BUFFER, sizeof q, q, GL_STREAM_DRAW);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDepthMask(GL_TRUE);
    return BAC_OK;
}

/* The overlay's lines and the paths projected to pixels (a point behind
 * the eye breaks its path), into v->lines; *n their count. */
static bac_status project_paths(bac_view3d *v, const bac_render_scene3d *s, int *n, bac_err *err)
{
    size_t total = 0, nl = (size_t)s->overlay.nlines + (size_t)s->npaths;
    for (int i = 0; i < s->npaths; i++)
        total += 2 * (size_t)(s->paths[i].n > 0 ? s->paths[i].n : 0);
    void *pl = v->lines, *pp = v->pts;
    int ok = bac_render_fit(&pl, &v->lines_cap, nl ? nl : 1, sizeof *v->lines);
    v->lines = pl;
    ok = ok && bac_render_fit(&pp, &v->pts_cap, total ? total : 1, sizeof *v->pts);
    v->pts = pp;
    if (!ok)
        return bac_fail(err, BAC_ENOMEM, "render: out of memory for the paths");
    if (s->overlay.nlines)
        memcpy(v->lines, s->overlay.lines, (size_t)s->overlay.nlines * sizeof *v->lines);
    double *q = v->pts;
    for (int i = 0; i < s->npaths; i++) {
        const bac_render_path3d *p = &s->paths[i];
        int m = p->n > 0 ? p->n : 0;
        double *x = q, *z = q + m;
        for (int k = 0; k < m; k++) {
            double px[2];
            if (finite3(p->xyz + 3 * k) && bac_camera3d_project(&s->cam, p->xyz + 3 * k, px, NULL)) {
                x[k] = px[0];
                z[k] = px[1];
            } else {
                x[k] = z[k] = NAN;
            }
        }
        v->lines[s->overlay.nlines + i] = (bac_render_line){
            .n = m, .x = x, .z = z, .rgb = {p->rgb[0], p->rgb[1], p->rgb[2]},
            .width_px = p->width_px, .over_rods = 1};
        q += 2 * m;
    }
    *n = (int)nl;
    return BAC_OK;
}

bac_status bac_view3d_draw(bac_view3d *v, const bac_render_scene3d *s, bac_err *err)
{
    if (!v || !s)
        return bac_fail(err, BAC_EINPUT, "render: no 3D view or no scene");
    bac_status st = check_scene3d(s, err);
    if (st)
        return st;
    bac_renderer *r = v->r;
    int W = bac_render_width(r), H = bac_render_height(r), nl = 0;
    if ((st = project_paths(v, s, &nl, err)))
        return st;
    if (!bac_render_gl_begin(r, s->background))
        return bac_fail(err, BAC_EIO, "render: cannot make the OSMesa context current");
    float proj[16];
    projection(&s->cam, W, H, proj);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    draw_plane(v, s, proj);
    st = draw_slice(v, s, proj, err);
    if (st == BAC_OK)
        st = draw_spheres(v, s, proj, err);
    glDisable(GL_DEPTH_TEST);
    glBindVertexArray(0);
    if (st)
        return st;
    bac_render_scene o = s->overlay;
    o.x0 = 0;
    o.x1 = W;
    o.z0 = 0;
    o.z1 = H;
    o.field = NULL;
    o.nrods = 0;
    o.nlines = nl;
    o.lines = v->lines;
    return bac_render_gl_finish(r, &o, err);
}
