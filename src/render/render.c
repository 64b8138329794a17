/*
 * render.c: the OSMesa renderer of render.h.
 *
 * One OSMesa context per renderer, OpenGL 3.3 core profile, drawing into the
 * context's own RGBA colour buffer (the top view is drawn back to front;
 * the depth buffer is the 3D view's, render3d.c, which shares the 2D
 * passes through render_gl.h). Three programs: field (the colour-mapped field and the
 * colour bar), rod (instanced lit capsules) and line (CPU-expanded thick
 * lines and arrow heads). Every position is sent relative to the view centre
 * (subtracted in double), so a colony far from the origin keeps float
 * precision. Scratch arrays (line vertices, the field's copy) grow to the
 * largest frame seen and are then reused: a steady stream of frames does not
 * allocate.
 */
#define GL_GLEXT_PROTOTYPES 1
#include "render/render.h"

#include <GL/osmesa.h>
#include <GL/glext.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/png.h"
#include "render/render_gl.h"
#include "render/text.h"

#define CMAP_MAX 4096

struct bac_renderer {
    int w, h;
    OSMesaContext ctx;
    unsigned char *osbuf;  /* the context's colour buffer (bottom row first) */
    unsigned char *pixels; /* the last frame, top row first */
    GLuint prog_field, prog_rod, prog_line;
    GLuint vao_quad, vbo_quad;  /* field and colour bar quads: x, y, u, v */
    GLuint vao_rod, vbo_corner, vbo_rod;
    GLuint vao_line, vbo_line;
    GLuint tex_field, tex_cmap;
    float cmap_low[3];
    /* Scratch, grown as needed. */
    float *lv;
    size_t lv_len, lv_cap; /* floats */
    float *rod_data;
    size_t rod_cap;
    float *field_copy;
    size_t field_cap;
    double *pts; /* a line's points relative to the view centre */
    size_t pts_cap;
    int max_tex;
    bac_font *font;
    float *cmap; /* the colormap's rows, 3 floats each, for bac_render_colormap */
    int ncmap;
    int *boxes; /* the last frame's text boxes, 4 ints each */
    int nboxes, boxes_cap;
};

/* Floats per line vertex: x, y, edge distance, half width, r, g, b. */
#define LV 7

/* Floats a rod instance carries: centre x, z, unit axis, colour r, g, b. */
#define ROD_FLOATS 7

/* The least radius, pixels, of a rod drawn in its own colour. */
#define ROD_MIN_KEYED_PX 2.5

static const float white[3] = {1, 1, 1};
static const float black[3] = {0, 0, 0};

/* ---- files ---- */

static char *read_file(const char *path, bac_err *err)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        bac_fail(err, BAC_EINPUT, "render: cannot read '%s': %s", path, strerror(errno));
        return NULL;
    }
    size_t cap = 4096, len = 0;
    char *s = malloc(cap);
    while (s) {
        size_t n = fread(s + len, 1, cap - len - 1, f);
        len += n;
        if (len < cap - 1)
            break;
        char *t = realloc(s, cap * 2);
        if (!t) {
            free(s);
            s = NULL;
            break;
        }
        s = t;
        cap *= 2;
    }
    int bad = ferror(f);
    fclose(f);
    if (!s) {
        bac_fail(err, BAC_ENOMEM, "render: out of memory reading '%s'", path);
        return NULL;
    }
    if (bad) {
        free(s);
        bac_fail(err, BAC_EINPUT, "render: cannot read '%s'", path);
        return NULL;
    }
    s[len] = '\0';
    return s;
}

/* The colormap table: rows "r,g,b" in [0, 1]; '#' comments, blank lines and
 * one non-numeric header line are skipped. *rgb malloc'd (3 * *n floats). */
static bac_status load_cmap(const char *path, float **rgb, int *n, bac_err *err)
{
    *rgb = NULL;
    *n = 0;
    char *text = read_file(path, err);
    if (!text)
        return BAC_EINPUT;
    float *t = malloc(3 * CMAP_MAX * sizeof *t);
    if (!t) {
        free(text);
        return bac_fail(err, BAC_ENOMEM, "render: out of memory");
    }
    int rows = 0, line = 0, headers = 0;
    bac_status st = BAC_OK;
    for (char *p = text; *p && st == BAC_OK;) {
        char *end = strchr(p, '\n');
        if (end)
            *end = '\0';
        line++;
        while (*p == ' ' || *p == '\t' || *p == '\r')
            p++;
        if (*p && *p != '#') {
            double v[3];
            char *q = p;
            int ok = 1;
            for (int c = 0; c < 3 && ok; c++) {
                char *e;
                errno = 0;
                v[c] = strtod(q, &e);
                ok = e != q && errno == 0 && isfinite(v[c]);
                q = e;
                while (*q == ' ' || *q == '\t')
                    q++;
                if (c < 2 && ok)
                    ok = *q == ',' ? (q++, 1) : 0;
            }
            while (*q == ' ' || *q == '\t' || *q == '\r')
                q++;
            if (ok && *q)
                ok = 0;
            if (!ok && rows == 0 && headers == 0 && (*p < '0' || *p > '9') && *p != '.' &&
                *p != '-') {
                headers++; /* e.g. "r,g,b" */
            } else if (!ok) {
                st = bac_fail(err, BAC_EINPUT, "render: '%s' line %d: want r,g,b, got '%.40s'",
                              path, line, p);
            } else if (rows >= CMAP_MAX) {
                st = bac_fail(err, BAC_EINPUT, "render: '%s': more than %d colormap rows",
                              path, CMAP_MAX);
            } else {
                for (int c = 0; c < 3 && st == BAC_OK; c++)
                    if (v[c] < 0 || v[c] > 1)
                        st = bac_fail(err, BAC_EINPUT,
                                      "render: '%s' line %d: colour %g outside [0, 1]", path,
                                      line, v[c]);
                for (int c = 0; c < 3; c++)
                    t[3 * rows + c] = (float)v[c];
                rows++;
            }
        }
        if (!end)
            break;
        p = end + 1;
    }
    free(text);
    if (st == BAC_OK && rows < 2)
        st = bac_fail(err, BAC_EINPUT, "render: '%s': a colormap needs >= 2 rows, got %d", path,
                      rows);
    if (st != BAC_OK) {
        free(t);
        return st;
    }
    *rgb = t;
    *n = rows;
    return BAC_OK;
}

/* ---- shaders ---- */

/* Did a compile or a link succeed (status GL_COMPILE_STATUS of a shader or
 * GL_LINK_STATUS of a program, read with getiv)? If not, log gets the GL
 * info log (read with getlog) on one line, for a one-line error message. */
static int gl_succeeded(GLuint obj, GLenum status, PFNGLGETSHADERIVPROC getiv,
                        PFNGLGETSHADERINFOLOGPROC getlog, char log[400])
{
    GLint ok = 0;
    getiv(obj, status, &ok);
    if (ok)
        return 1;
    getlog(obj, 400, NULL, log);
    for (char *c = log; *c; c++)
        if (*c == '\n')
            *c = ' ';
    return 0;
}

static GLuint compile(GLenum type, const char *dir, const char *name, bac_err *err)
{
    char path[4200];
    if (snprintf(path, sizeof path, "%s/%s", dir, name) >= (int)sizeof path) {
        bac_fail(err, BAC_EINPUT, "render: shader path too long: '%.40s...'", dir);
        return 0;
    }
    char *src = read_file(path, err);
    if (!src)
        return 0;
    GLuint sh = glCreateShader(type);
    const char *s = src;
    glShaderSource(sh, 1, &s, NULL);
    glCompileShader(sh);
    free(src);
    char log[400] = "";
    if (!gl_succeeded(sh, GL_COMPILE_STATUS, glGetShaderiv, glGetShaderInfoLog, log)) {
        glDeleteShader(sh);
        bac_fail(err, BAC_EINPUT, "render: '%s' does not compile: %s", path, log);
        return 0;
    }
    return sh;
}

static GLuint program(const char *dir, const char *base, bac_err *err);

GLuint bac_render_gl_program(const char *dir, const char *base, bac_err *err)
{
    return program(dir, base, err);
}

static GLuint program(const char *dir, const char *base, bac_err *err)
{
    char vn[64], fn[64];
    snprintf(vn, sizeof vn, "%s.vert", base);
    snprintf(fn, sizeof fn, "%s.frag", base);
    GLuint vs = compile(GL_VERTEX_SHADER, dir, vn, err);
    if (!vs)
        return 0;
    GLuint fs = compile(GL_FRAGMENT_SHADER, dir, fn, err);
    if (!fs) {
        glDeleteShader(vs);
        return 0;
    }
    GLuint p = glCreateProgram();
    glAttachShader(p, vs);
    glAttachShader(p, fs);
    glLinkProgram(p);
    glDeleteShader(vs);
    glDeleteShader(fs);
    char log[400] = "";
    if (!gl_succeeded(p, GL_LINK_STATUS, glGetProgramiv, glGetProgramInfoLog, log)) {
        glDeleteProgram(p);
        bac_fail(err, BAC_EINPUT, "render: '%s/%s' + '%s' do not link: %s", dir, vn, fn, log);
        return 0;
    }
    return p;
}

/* ---- life cycle ---- */

static int make_current(bac_renderer *r)
{
    return OSMesaMakeCurrent(r->ctx, r->osbuf, GL_UNSIGNED_BYTE, r->w, r->h);
}

bac_renderer *bac_render_new(int width, int height, const char *shader_dir,
                             const char *colormap_csv, bac_err *err)
{
    bac_renderer *r = NULL;
    bac_render_open(&r, width, height, shader_dir, colormap_csv, err);
    return r;
}

/* The OSMesa context on the renderer's colour buffer: OpenGL 3.3 core, RGBA,
 * a 24-bit depth buffer (the 3D view's, render3d.c; the top view never
 * enables the test), no stencil or accumulation buffer; made current. */
static bac_status open_context(bac_renderer *r, bac_err *err)
{
    const int attr[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                        OSMESA_STENCIL_BITS, 0, OSMESA_ACCUM_BITS, 0,
                        OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                        OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    r->ctx = OSMesaCreateContextAttribs(attr, NULL);
    if (!r->ctx || !make_current(r))
        return bac_fail(err, BAC_EIO, "render: OSMesa cannot make an OpenGL 3.3 core "
                                      "context (%d x %d RGBA)", r->w, r->h);
    const char *ver = (const char *)glGetString(GL_VERSION);
    int major = 0, minor = 0;
    if (!ver || sscanf(ver, "%d.%d", &major, &minor) != 2 || major * 10 + minor < 33)
        return bac_fail(err, BAC_EIO, "render: OpenGL 3.3 core needed, OSMesa gave '%s'",
                        ver ? ver : "(none)");
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &r->max_tex);
    return BAC_OK;
}

/* The three programs, each of shader_dir/NAME.vert and NAME.frag; the first
 * failure stops (err says which file). */
static bac_status open_programs(bac_renderer *r, const char *shader_dir, bac_err *err)
{
    r->prog_field = program(shader_dir, "field", err);
    if (r->prog_field)
        r->prog_rod = program(shader_dir, "rod", err);
    if (r->prog_rod)
        r->prog_line = program(shader_dir, "line", err);
    return r->prog_line ? BAC_OK : BAC_EINPUT;
}

/* A new 2D texture, left bound: linear between texels, clamped at the edges. */
static GLuint new_texture(void)
{
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return tex;
}

/* The colormap, an ncmap x 1 float texture (linear between rows; its low end
 * kept as the clear colour), and the field's texture, filled per frame. */
static void open_textures(bac_renderer *r, const float *cmap, int ncmap)
{
    r->tex_cmap = new_texture();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB32F, ncmap, 1, 0, GL_RGB, GL_FLOAT, cmap);
    memcpy(r->cmap_low, cmap, sizeof r->cmap_low);
    r->tex_field = new_texture();
}

/* The vertex arrays of the quads, the rods and the lines. */
static void open_buffers(bac_renderer *r)
{
    /* Quads: 4 vertices (x, y, u, v) as a triangle strip, refilled per use. */
    glGenVertexArrays(1, &r->vao_quad);
    glGenBuffers(1, &r->vbo_quad);
    glBindVertexArray(r->vao_quad);
    glBindBuffer(GL_ARRAY_BUFFER, r->vbo_quad);
    glBufferData(GL_ARRAY_BUFFER, 16 * sizeof(float), NULL, GL_DYNAMIC_DRAW);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 4 * sizeof(float), (void *)0);
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 4 * sizeof(float),
                          (void *)(2 * sizeof(float)));
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);

    /* Rods: a unit square strip, and per instance centre + axis. */
    static const float corners[8] = {-1, -1, 1, -1, -1, 1, 1, 1};
    glGenVertexArrays(1, &r->vao_rod);
    glGenBuffers(1, &r->vbo_corner);
    glGenBuffers(1, &r->vbo_rod);
    glBindVertexArray(r->vao_rod);
    glBindBuffer(GL_ARRAY_BUFFER, r->vbo_corner);
    glBufferData(GL_ARRAY_BUFFER, sizeof corners, corners, GL_STATIC_DRAW);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, (void *)0);
    glEnableVertexAttribArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, r->vbo_rod);
    /* per rod: centre and axis (4 floats), then its colour (3) */
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, ROD_FLOATS * sizeof(float), (void *)0);
    glVertexAttribDivisor(1, 1);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, ROD_FLOATS * sizeof(float),
                          (void *)(4 * sizeof(float)));
    glVertexAttribDivisor(2, 1);
    glEnableVertexAttribArray(2);

    /* Lines: triangles of LV floats per vertex. */
    glGenVertexArrays(1, &r->vao_line);
    glGenBuffers(1, &r->vbo_line);
    glBindVertexArray(r->vao_line);
    glBindBuffer(GL_ARRAY_BUFFER, r->vbo_line);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, LV * sizeof(float), (void *)0);
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, LV * sizeof(float),
                          (void *)(2 * sizeof(float)));
    glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, LV * sizeof(float),
                          (void *)(4 * sizeof(float)));
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);
    glEnableVertexAttribArray(2);
    glBindVertexArray(0);
}

bac_status bac_render_open(bac_renderer **out, int width, int height, const char *shader_dir,
                           const char *colormap_csv, bac_err *err)
{
    *out = NULL;
    if (width < 1 || width > BAC_RENDER_MAX_SIZE) {
        return bac_fail(err, BAC_EINPUT, "render: width must be in 1..%d pixels, got %d",
                        BAC_RENDER_MAX_SIZE, width);
    }
    if (height < 1 || height > BAC_RENDER_MAX_SIZE) {
        return bac_fail(err, BAC_EINPUT, "render: height must be in 1..%d pixels, got %d",
                        BAC_RENDER_MAX_SIZE, height);
    }
    if (!shader_dir || !*shader_dir || !colormap_csv || !*colormap_csv) {
        return bac_fail(err, BAC_EINPUT, "render: no %s given",
                        (!shader_dir || !*shader_dir) ? "shader folder" : "colormap file");
    }
    float *cmap = NULL;
    int ncmap = 0;
    bac_status st = load_cmap(colormap_csv, &cmap, &ncmap, err);
    if (st != BAC_OK)
        return st;

    bac_renderer *r = calloc(1, sizeof *r);
    size_t npix = (size_t)width * (size_t)height * 4;
    if (r) {
        r->osbuf = malloc(npix);
        r->pixels = calloc(npix, 1);
    }
    if (!r || !r->osbuf || !r->pixels) {
        st = bac_fail(err, BAC_ENOMEM, "render: out of memory for a %d x %d frame", width,
                      height);
    } else {
        r->w = width;
        r->h = height;
        st = open_context(r, err);
    }
    if (st == BAC_OK)
        st = open_programs(r, shader_dir, err);
    if (st == BAC_OK)
        st = bac_font_open(&r->font, err);
    if (st == BAC_OK) {
        open_textures(r, cmap, ncmap);
        open_buffers(r);
        r->cmap = cmap;
        r->ncmap = ncmap;
        cmap = NULL;
        GLenum e = glGetError();
        if (e != GL_NO_ERROR)
            st = bac_fail(err, BAC_EIO, "render: GL error 0x%x while setting up", (unsigned)e);
    }
    free(cmap);
    if (st != BAC_OK) {
        bac_render_free(r); /* NULL, or as far as it got */
        return st;
    }
    *out = r;
    return BAC_OK;
}

void bac_render_free(bac_renderer *r)
{
    if (!r)
        return;
    if (r->ctx) {
        if (make_current(r)) {
            GLuint bufs[] = {r->vbo_quad, r->vbo_corner, r->vbo_rod, r->vbo_line};
            GLuint vaos[] = {r->vao_quad, r->vao_rod, r->vao_line};
            GLuint tex[] = {r->tex_field, r->tex_cmap};
            glDeleteBuffers(4, bufs);
            glDeleteVertexArrays(3, vaos);
            glDeleteTextures(2, tex);
            glDeleteProgram(r->prog_field);
            glDeleteProgram(r->prog_rod);
            glDeleteProgram(r->prog_line);
            OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
        }
        OSMesaDestroyContext(r->ctx);
    }
    free(r->osbuf);
    free(r->pixels);
    free(r->lv);
    free(r->rod_data);
    free(r->field_copy);
    free(r->pts);
    free(r->cmap);
    free(r->boxes);
    bac_font_free(r->font);
    free(r);
}

/* ---- scene checks ---- */

static bac_status check_scene(const bac_renderer *r, const bac_render_scene *s, bac_err *err)
{
    if (!(isfinite(s->x0) && isfinite(s->x1) && s->x1 > s->x0))
        return bac_fail(err, BAC_EINPUT, "render: view needs x0 < x1, got %g, %g", s->x0, s->x1);
    if (!(isfinite(s->z0) && isfinite(s->z1) && s->z1 > s->z0))
        return bac_fail(err, BAC_EINPUT, "render: view needs z0 < z1, got %g, %g", s->z0, s->z1);
    if (s->field || s->colorbar)
        if (!(isfinite(s->vmin) && isfinite(s->vmax)))
            return bac_fail(err, BAC_EINPUT, "render: field range must be finite, got %g..%g",
                            s->vmin, s->vmax);
    if (s->field && (s->field_nx < 2 || s->field_nz < 2 || s->field_nx > r->max_tex ||
                     s->field_nz > r->max_tex))
        return bac_fail(err, BAC_EINPUT, "render: field grid must be 2..%d nodes a side, got "
                        "%d x %d", r->max_tex, s->field_nx, s->field_nz);
    if (s->nrods < 0 || (s->nrods > 0 && (!s->rod_x || !s->rod_z || !s->rod_ax || !s->rod_az)))
        return bac_fail(err, BAC_EINPUT, "render: %d rods without their arrays", s->nrods);
    if (s->nrods > 0 && !(isfinite(s->rod_length) && isfinite(s->rod_radius) &&
                          s->rod_length > 0 && s->rod_radius > 0))
        return bac_fail(err, BAC_EINPUT, "render: rod length and radius must be > 0, got %g, %g",
                        s->rod_length, s->rod_radius);
    for (int k = 0; k < s->nrods; k++) {
        double ax = s->rod_ax[k], az = s->rod_az[k];
        if (!(isfinite(s->rod_x[k]) && isfinite(s->rod_z[k]) && isfinite(ax) && isfinite(az)))
            return bac_fail(err, BAC_EINPUT, "render: rod %d has a non-finite pose", k);
        if (ax * ax + az * az < 1e-300)
            return bac_fail(err, BAC_EINPUT, "render: rod %d has a zero axis", k);
    }
    if (s->nlines < 0 || (s->nlines > 0 && !s->lines))
        return bac_fail(err, BAC_EINPUT, "render: %d lines without their array", s->nlines);
    for (int i = 0; i < s->nlines; i++) {
        const bac_render_line *l = &s->lines[i];
        if (l->n < 0 || (l->n > 0 && (!l->x || !l->z)))
            return bac_fail(err, BAC_EINPUT, "render: line %d: %d points without arrays", i,
                            l->n);
        if (!(l->width_px > 0 && l->width_px <= 1000))
            return bac_fail(err, BAC_EINPUT, "render: line %d: width must be in (0, 1000] px, "
                            "got %g", i, (double)l->width_px);
    }
    if (s->narrows < 0 || (s->narrows > 0 && !s->arrow_xz))
        return bac_fail(err, BAC_EINPUT, "render: %d arrows without their array", s->narrows);
    if (s->ntexts < 0 || (s->ntexts > 0 && !s->texts))
        return bac_fail(err, BAC_EINPUT, "render: %d strings without their array", s->ntexts);
    if (s->rod_key && (s->rod_key->ncolors < 2 || s->rod_key->ncolors > 16 ||
                       !s->rod_key->rgb || !isfinite(s->rod_key->vmin) ||
                       !isfinite(s->rod_key->vmax) || !(s->rod_key->vmax > s->rod_key->vmin)))
        return bac_fail(err, BAC_EINPUT, "render: the rods' key needs 2..16 colours and "
                        "vmin < vmax, got %d, %g..%g", s->rod_key->ncolors, s->rod_key->vmin,
                        s->rod_key->vmax);
    if (!isfinite(s->scalebar))
        return bac_fail(err, BAC_EINPUT, "render: scale bar length must be finite, got %g",
                        s->scalebar);
    return BAC_OK;
}

/* ---- geometry ---- */

int bac_render_fit(void **buf, size_t *cap, size_t need, size_t elem)
{
    if (need <= *cap)
        return 1;
    void *p = realloc(*buf, need * elem);
    if (!p)
        return 0;
    *buf = p;
    *cap = need;
    return 1;
}

static int lv_reserve(bac_renderer *r, size_t more)
{
    if (r->lv_len + more <= r->lv_cap)
        return 1;
    size_t cap = r->lv_cap ? r->lv_cap : 4096;
    while (cap < r->lv_len + more)
        cap *= 2;
    float *p = realloc(r->lv, cap * sizeof *p);
    if (!p)
        return 0;
    r->lv = p;
    r->lv_cap = cap;
    return 1;
}

static void lv_push(bac_renderer *r, double x, double y, double edge, double hw,
                    const float rgb[3])
{
    float *v = r->lv + r->lv_len;
    v[0] = (float)x;
    v[1] = (float)y;
    v[2] = (float)edge;
    v[3] = (float)hw;
    v[4] = rgb[0];
    v[5] = rgb[1];
    v[6] = rgb[2];
    r->lv_len += LV;
}

/* The unit normal (the segment's direction turned a quarter left) of the
 * segment from point i to point i + 1. */
static void segment_normal(const double *x, const double *z, int i, double *nx, double *nz)
{
    double dx = x[i + 1] - x[i], dz = z[i + 1] - z[i], l = hypot(dx, dz);
    *nx = -dz / l;
    *nz = dx / l;
}

/* A polyline run of n finite points (already relative to the view centre),
 * px world units per pixel, as mitred quads: each vertex is offset along the
 * bisector of its two segments' normals by hw / cos(half the turn), capped
 * at 3 hw on sharp turns. */
static int push_run(bac_renderer *r, int n, const double *x, const double *z, double px,
                    double hw_px, const float rgb[3])
{
    if (n < 2)
        return 1;
    if (!lv_reserve(r, (size_t)(n - 1) * 6 * LV))
        return 0;
    double ext_px = hw_px + 1.0, ext = ext_px * px; /* one pixel for the soft edge */
    double pox = 0, poz = 0, pix = 0, piz = 0;     /* previous vertex's two sides */
    for (int i = 0; i < n; i++) {
        /* Normals of the segments before and after point i. */
        double nbx = 0, nbz = 0, nax = 0, naz = 0;
        if (i > 0)
            segment_normal(x, z, i - 1, &nbx, &nbz);
        if (i < n - 1)
            segment_normal(x, z, i, &nax, &naz);
        if (i == 0) {
            nbx = nax;
            nbz = naz;
        }
        if (i == n - 1) {
            nax = nbx;
            naz = nbz;
        }
        double mx = nbx + nax, mz = nbz + naz, ml = hypot(mx, mz);
        double scale = ext;
        if (ml < 1e-6) { /* a full turn back: use the incoming normal */
            mx = nbx;
            mz = nbz;
        } else {
            mx /= ml;
            mz /= ml;
            double c = mx * nax + mz * naz;
            scale = ext / fmax(c, 1.0 / 3.0);
        }
        double ox = x[i] + mx * scale, oz = z[i] + mz * scale;
        double ix = x[i] - mx * scale, iz = z[i] - mz * scale;
        if (i > 0) {
            lv_push(r, pox, poz, ext_px, hw_px, rgb);
            lv_push(r, pix, piz, -ext_px, hw_px, rgb);
            lv_push(r, ox, oz, ext_px, hw_px, rgb);
            lv_push(r, ox, oz, ext_px, hw_px, rgb);
            lv_push(r, pix, piz, -ext_px, hw_px, rgb);
            lv_push(r, ix, iz, -ext_px, hw_px, rgb);
        }
        pox = ox;
        poz = oz;
        pix = ix;
        piz = iz;
    }
    return 1;
}

/* Line l relative to (cx, cz): split at non-finite points, drop repeated
 * points (closer than 1e-3 px), push each run. Uses the scratch pts. */
static int push_line(bac_renderer *r, const bac_render_line *l, double cx, double cz,
                     double px, double *pts)
{
    double *xs = pts, *zs = pts + l->n;
    int m = 0;
    for (int i = 0; i <= l->n; i++) {
        int ok = i < l->n && isfinite(l->x[i]) && isfinite(l->z[i]);
        if (ok) {
            double x = l->x[i] - cx, z = l->z[i] - cz;
            if (m > 0 && hypot(x - xs[m - 1], z - zs[m - 1]) < 1e-3 * px)
                continue;
            xs[m] = x;
            zs[m] = z;
            m++;
        } else {
            if (!push_run(r, m, xs, zs, px, 0.5 * l->width_px, l->rgb))
                return 0;
            m = 0;
        }
    }
    return 1;
}

/* Arrow from (x, z) by (dx, dz), relative coordinates, px world per pixel. */
static int push_arrow(bac_renderer *r, double x, double z, double dx, double dz, double px,
                      const float rgb[3])
{
    double len = hypot(dx, dz);
    if (!(len >= px)) /* shorter than a pixel, or not finite: nothing to see */
        return 1;
    double ux = dx / len, uz = dz / len, vx = -uz, vz = ux;
    double head = fmin(14.0 * px, 0.45 * len), half = 6.0 * px * head / (14.0 * px);
    double bx = x + dx - ux * head, bz = z + dz - uz * head;
    double sx[2] = {x, bx + ux * 0.5 * px}, sz[2] = {z, bz + uz * 0.5 * px};
    if (!push_run(r, 2, sx, sz, px, 1.5, rgb) || !lv_reserve(r, 3 * LV))
        return 0;
    lv_push(r, x + dx, z + dz, 0, 1e4, rgb);
    lv_push(r, bx + vx * half, bz + vz * half, 0, 1e4, rgb);
    lv_push(r, bx - vx * half, bz - vz * half, 0, 1e4, rgb);
    return 1;
}

/* Line l's arrowhead (head_px > 0): a filled triangle head_px long and
 * 0.8 of that wide, centred on the point at half the line's length (its
 * finite runs end to end), pointing along the segment there; none on a
 * line shorter than 3 heads. Relative to (cx, cz), px world per pixel. */
static int push_head(bac_renderer *r, const bac_render_line *l, double cx, double cz,
                     double px)
{
    if (!(l->head_px > 0) || l->n < 2)
        return 1;
    double total = 0.0;
    for (int i = 0; i + 1 < l->n; i++) {
        double d = hypot(l->x[i + 1] - l->x[i], l->z[i + 1] - l->z[i]);
        if (isfinite(d))
            total += d;
    }
    double head = l->head_px * px;
    if (!(total >= 3.0 * head))
        return 1;
    double half = 0.5 * total, run = 0.0;
    for (int i = 0; i + 1 < l->n; i++) {
        double dx = l->x[i + 1] - l->x[i], dz = l->z[i + 1] - l->z[i], d = hypot(dx, dz);
        if (!isfinite(d) || d <= 0.0)
            continue;
        if (run + d < half) {
            run += d;
            continue;
        }
        double f = (half - run) / d, ux = dx / d, uz = dz / d;
        double mx = l->x[i] + f * dx - cx, mz = l->z[i] + f * dz - cz;
        double w = 0.4 * head;
        if (!lv_reserve(r, 3 * LV))
            return 0;
        lv_push(r, mx + 0.5 * head * ux, mz + 0.5 * head * uz, 0, 1e4, l->rgb);
        lv_push(r, mx - 0.5 * head * ux - w * uz, mz - 0.5 * head * uz + w * ux, 0, 1e4, l->rgb);
        lv_push(r, mx - 0.5 * head * ux + w * uz, mz - 0.5 * head * uz - w * ux, 0, 1e4, l->rgb);
        return 1;
    }
    return 1;
}

/* Into the (emptied) vertex scratch: the lines with over_rods == over, and
 * with over also the arrows. 0 when out of memory. */
static int push_lines(bac_renderer *r, const bac_render_scene *s, int over, double cx,
                      double cz, double px)
{
    r->lv_len = 0;
    for (int i = 0; i < s->nlines; i++) {
        const bac_render_line *l = &s->lines[i];
        if ((l->over_rods != 0) != over)
            continue;
        size_t need = 2 * (size_t)l->n;
        void *p = r->pts;
        if (!bac_render_fit(&p, &r->pts_cap, need, sizeof *r->pts))
            return 0;
        r->pts = p;
        if (!push_line(r, l, cx, cz, px, r->pts) || !push_head(r, l, cx, cz, px))
            return 0;
    }
    for (int a = 0; over && a < s->narrows; a++) {
        const double *v = s->arrow_xz + 4 * a;
        if (!push_arrow(r, v[0] - cx, v[1] - cz, v[2], v[3], px,
                        s->arrow_rgb ? s->arrow_rgb + 3 * a : white))
            return 0;
    }
    return 1;
}

static void draw_quad(bac_renderer *r, const float q[16])
{
    glBindVertexArray(r->vao_quad);
    glBindBuffer(GL_ARRAY_BUFFER, r->vbo_quad);
    glBufferSubData(GL_ARRAY_BUFFER, 0, 16 * sizeof(float), q);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
}

static void draw_lines(bac_renderer *r, const float xform[4])
{
    if (r->lv_len == 0)
        return;
    glUseProgram(r->prog_line);
    glUniform4fv(glGetUniformLocation(r->prog_line, "u_xform"), 1, xform);
    glBindVertexArray(r->vao_line);
    glBindBuffer(GL_ARRAY_BUFFER, r->vbo_line);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(r->lv_len * sizeof(float)), r->lv,
                 GL_STREAM_DRAW);
    glDrawArrays(GL_TRIANGLES, 0, (GLsizei)(r->lv_len / LV));
}

/* ---- drawing ---- */

/* A frame's view: the centre, world units per pixel (the larger of the two,
 * so the whole rectangle shows), and the maps to clip space from world
 * coordinates relative to the centre and from pixels (lower left origin). */
typedef struct {
    double cx, cz, px;
    float world[4], pixel[4];
} view;

static view view_of(const bac_renderer *r, const bac_render_scene *s)
{
    view vw;
    vw.cx = 0.5 * (s->x0 + s->x1);
    vw.cz = 0.5 * (s->z0 + s->z1);
    vw.px = fmax((s->x1 - s->x0) / r->w, (s->z1 - s->z0) / r->h);
    const float world[4] = {(float)(2.0 / (vw.px * r->w)), (float)(2.0 / (vw.px * r->h)),
                            0, 0};
    const float pixel[4] = {2.0f / (float)r->w, 2.0f / (float)r->h, -1, -1};
    memcpy(vw.world, world, sizeof world);
    memcpy(vw.pixel, pixel, sizeof pixel);
    return vw;
}

/* Clear to the colormap's low end; blend straight alpha over, keeping the
 * frame's alpha at 1. */
static void begin_frame(bac_renderer *r, int light)
{
    glViewport(0, 0, r->w, r->h);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    if (light)
        glClearColor(1, 1, 1, 1);
    else
        glClearColor(r->cmap_low[0], r->cmap_low[1], r->cmap_low[2], 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
}

/* The field program with the scene's range, the field texture on unit 0 and
 * the colormap on unit 1: set once, for the field and the colour bar. */
static void use_field_program(bac_renderer *r, const bac_render_scene *s)
{
    float scale = s->vmax > s->vmin ? 1.0f / (s->vmax - s->vmin) : 0.0f;
    glUseProgram(r->prog_field);
    glUniform1i(glGetUniformLocation(r->prog_field, "u_field"), 0);
    glUniform1i(glGetUniformLocation(r->prog_field, "u_cmap"), 1);
    glUniform1f(glGetUniformLocation(r->prog_field, "u_vmin"), s->vmin);
    glUniform1f(glGetUniformLocation(r->prog_field, "u_scale"), scale);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, r->tex_cmap);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, r->tex_field);
}

/* The field (if any) over the view rectangle: copied with non-finite values
 * set to vmin (a NaN would spread to its neighbours through the bilinear
 * filter). The field program is in use. */
static bac_status draw_field(bac_renderer *r, const bac_render_scene *s, const view *vw,
                             bac_err *err)
{
    if (!s->field)
        return BAC_OK;
    size_t nn = (size_t)s->field_nx * (size_t)s->field_nz;
    void *p = r->field_copy;
    if (!bac_render_fit(&p, &r->field_cap, nn, sizeof *r->field_copy))
        return bac_fail(err, BAC_ENOMEM, "render: out of memory for the field");
    r->field_copy = p;
    for (size_t i = 0; i < nn; i++)
        r->field_copy[i] = isfinite(s->field[i]) ? s->field[i] : s->vmin;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, s->field_nx, s->field_nz, 0, GL_RED, GL_FLOAT,
                 r->field_copy);
    /* Texel centres on the nodes: u = (i + 1/2) / nx. */
    float hx = (float)(0.5 * (s->x1 - s->x0)), hz = (float)(0.5 * (s->z1 - s->z0));
    float u0 = 0.5f / s->field_nx, u1 = 1 - u0, v0 = 0.5f / s->field_nz, v1 = 1 - v0;
    float q[16] = {-hx, -hz, u0, v0, hx, -hz, u1, v0, -hx, hz, u0, v1, hx, hz, u1, v1};
    glUniform4fv(glGetUniformLocation(r->prog_field, "u_xform"), 1, vw->world);
    glUniform1i(glGetUniformLocation(r->prog_field, "u_ramp"), 0);
    draw_quad(r, q);
    return BAC_OK;
}

/* The lines under the rods (over 0), or those over them and the arrows. */
static bac_status draw_line_layer(bac_renderer *r, const bac_render_scene *s, int over,
                                  const view *vw, bac_err *err)
{
    if (!push_lines(r, s, over, vw->cx, vw->cz, vw->px))
        return bac_fail(err, BAC_ENOMEM, "render: out of memory for lines");
    draw_lines(r, vw->world);
    return BAC_OK;
}

/* The rods, one instance each: centre relative to the view, unit axis. */
static bac_status draw_rods(bac_renderer *r, const bac_render_scene *s, const view *vw,
                            bac_err *err)
{
    if (s->nrods <= 0)
        return BAC_OK;
    size_t need = ROD_FLOATS * (size_t)s->nrods;
    void *p = r->rod_data;
    if (!bac_render_fit(&p, &r->rod_cap, need, sizeof *r->rod_data))
        return bac_fail(err, BAC_ENOMEM, "render: out of memory for %d rods", s->nrods);
    r->rod_data = p;
    for (int k = 0; k < s->nrods; k++) {
        double ax = s->rod_ax[k], az = s->rod_az[k], l = hypot(ax, az);
        float *d = r->rod_data + ROD_FLOATS * (size_t)k;
        d[0] = (float)(s->rod_x[k] - vw->cx);
        d[1] = (float)(s->rod_z[k] - vw->cz);
        d[2] = (float)(ax / l);
        d[3] = (float)(az / l);
        d[4] = s->rod_rgb ? s->rod_rgb[3 * k] : BAC_RENDER_ROD_R;
        d[5] = s->rod_rgb ? s->rod_rgb[3 * k + 1] : BAC_RENDER_ROD_G;
        d[6] = s->rod_rgb ? s->rod_rgb[3 * k + 2] : BAC_RENDER_ROD_B;
    }
    /* rods of their own colours at least ROD_MIN_KEYED_PX in radius, longer
     * by as much (the caps): thinner, the lighting leaves no colour to see */
    double rad = s->rod_radius, hl = 0.5 * s->rod_length;
    if (s->rod_rgb && rad < ROD_MIN_KEYED_PX * vw->px) {
        hl += ROD_MIN_KEYED_PX * vw->px - rad;
        rad = ROD_MIN_KEYED_PX * vw->px;
    }
    glUseProgram(r->prog_rod);
    glUniform4fv(glGetUniformLocation(r->prog_rod, "u_xform"), 1, vw->world);
    glUniform1f(glGetUniformLocation(r->prog_rod, "u_half_len"), (float)hl);
    glUniform1f(glGetUniformLocation(r->prog_rod, "u_radius"), (float)rad);
    glUniform1f(glGetUniformLocation(r->prog_rod, "u_px"), (float)vw->px);
    glUniform3f(glGetUniformLocation(r->prog_rod, "u_light"), -0.3f, 0.4f, 0.866f);
    glBindVertexArray(r->vao_rod);
    glBindBuffer(GL_ARRAY_BUFFER, r->vbo_rod);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(need * sizeof(float)), r->rod_data,
                 GL_STREAM_DRAW);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, s->nrods);
    return BAC_OK;
}

/* The colour bar's place, pixels from the lower left corner: the ramp
 * x0..x1, y0..y1, its ticks 0.6 bw long on its left. */
typedef struct {
    double bw, margin, x0, x1, y0, y1;
} bar_geometry;

static bar_geometry bar_of(const bac_renderer *r)
{
    bar_geometry g;
    g.bw = fmax(8, r->w / 40.0);
    g.margin = fmax(6, r->w / 60.0);
    g.x1 = r->w - g.margin;
    g.x0 = g.x1 - g.bw;
    g.y0 = 0.15 * r->h;
    g.y1 = 0.85 * r->h;
    return g;
}

static bar_geometry bar_in(bac_renderer *r, const bac_render_scene *s);
static double bar_cap(bac_renderer *r);

/* The triangle on top of the bar that says the field goes above its top
 * (colorbar_extend): the colormap's high end, outlined in ink. */
static int push_extend(bac_renderer *r, const bar_geometry *g, double tip, const float ink[3])
{
    const float *top = r->cmap + 3 * (r->ncmap - 1);
    double xm = 0.5 * (g->x0 + g->x1);
    if (!lv_reserve(r, 3 * LV))
        return 0;
    lv_push(r, g->x0, g->y1, 0, 1e4, top);
    lv_push(r, g->x1, g->y1, 0, 1e4, top);
    lv_push(r, xm, g->y1 + tip, 0, 1e4, top);
    double ex[3] = {g->x0, xm, g->x1}, ey[3] = {g->y1, g->y1 + tip, g->y1};
    return push_run(r, 3, ex, ey, 1.0, 0.6, ink);
}

/* The colour bar (if asked), in pixels from the lower left corner: the ramp,
 * a frame and five ticks on its left (white, black on a light frame). */
static bac_status draw_colorbar(bac_renderer *r, const bac_render_scene *s, const view *vw,
                                bac_err *err)
{
    if (!s->colorbar)
        return BAC_OK;
    const float *ink = s->light ? black : white;
    bar_geometry g = bar_in(r, s);
    double bw = g.bw, x1 = g.x1, x0 = g.x0, y0 = g.y0, y1 = g.y1;
    /* v runs from 0 at the bottom to 1 at the top (u unused). */
    float q[16] = {(float)x0, (float)y0, 0, 0, (float)x1, (float)y0, 0, 0,
                   (float)x0, (float)y1, 0, 1, (float)x1, (float)y1, 0, 1};
    glUseProgram(r->prog_field);
    glUniform4fv(glGetUniformLocation(r->prog_field, "u_xform"), 1, vw->pixel);
    glUniform1i(glGetUniformLocation(r->prog_field, "u_ramp"), 1);
    draw_quad(r, q);
    r->lv_len = 0;
    double fx[5] = {x0, x1, x1, x0, x0}, fy[5] = {y0, y0, y1, y1, y0};
    int ok = push_run(r, 5, fx, fy, 1.0, 0.6, ink);
    for (int t = 0; t <= 4 && ok; t++) {
        double y = y0 + (y1 - y0) * t / 4.0;
        double tx[2] = {x0 - 0.6 * bw, x0}, ty[2] = {y, y};
        ok = push_run(r, 2, tx, ty, 1.0, 0.6, ink);
    }
    if (ok && s->colorbar_extend)
        ok = push_extend(r, &g, fmin(0.6 * bw, bar_cap(r)), ink);
    if (!ok)
        return bac_fail(err, BAC_ENOMEM, "render: out of memory for the colour bar");
    draw_lines(r, vw->pixel);
    return BAC_OK;
}

static bar_geometry key_in(bac_renderer *r, const bac_render_scene *s);

/* The key to the rods' colours (rod_key) under the colour bar: its colours
 * as a gradient (flat-shaded triangles, linear between the colours), a
 * frame and five ticks, as the bar. */
static bac_status draw_key(bac_renderer *r, const bac_render_scene *s, const view *vw,
                           bac_err *err)
{
    const bac_render_key *k = s->rod_key;
    if (s->colorbar != 1 || !k)
        return BAC_OK;
    const float *ink = s->light ? black : white;
    bar_geometry g = key_in(r, s);
    r->lv_len = 0;
    int ok = lv_reserve(r, 6 * (size_t)(k->ncolors - 1) * LV);
    for (int i = 0; ok && i + 1 < k->ncolors; i++) {
        double ya = g.y0 + (g.y1 - g.y0) * i / (k->ncolors - 1);
        double yb = g.y0 + (g.y1 - g.y0) * (i + 1) / (k->ncolors - 1);
        const float *ca = k->rgb + 3 * i, *cb = k->rgb + 3 * (i + 1);
        lv_push(r, g.x0, ya, 0, 1e4, ca);
        lv_push(r, g.x1, ya, 0, 1e4, ca);
        lv_push(r, g.x1, yb, 0, 1e4, cb);
        lv_push(r, g.x0, ya, 0, 1e4, ca);
        lv_push(r, g.x1, yb, 0, 1e4, cb);
        lv_push(r, g.x0, yb, 0, 1e4, cb);
    }
    double fx[5] = {g.x0, g.x1, g.x1, g.x0, g.x0}, fy[5] = {g.y0, g.y0, g.y1, g.y1, g.y0};
    ok = ok && push_run(r, 5, fx, fy, 1.0, 0.6, ink);
    for (int t = 0; t <= 4 && ok; t++) {
        double y = g.y0 + (g.y1 - g.y0) * t / 4.0;
        double tx[2] = {g.x0 - 0.6 * g.bw, g.x0}, ty[2] = {y, y};
        ok = push_run(r, 2, tx, ty, 1.0, 0.6, ink);
    }
    if (!ok)
        return bac_fail(err, BAC_ENOMEM, "render: out of memory for the key");
    draw_lines(r, vw->pixel);
    return BAC_OK;
}

/* ---- text ---- */

int bac_render_text_px(const bac_renderer *r)
{
    int m = r->w < r->h ? r->w : r->h;
    return m / 40 < BAC_RENDER_MIN_TEXT_PX ? BAC_RENDER_MIN_TEXT_PX : m / 40;
}

void bac_render_text_size(bac_renderer *r, int px, const char *s, int *width, int *height)
{
    int a, d;
    bac_font_measure(r->font, px > 0 ? px : bac_render_text_px(r), s, width, &a, &d);
    *height = a + d;
}

/* The widest line of a '\n'-separated text and the number of lines. */
static int text_lines(bac_renderer *r, int px, const char *text, int *widest)
{
    int n = 0;
    *widest = 0;
    char line[256];
    for (const char *p = text; p && *p;) {
        size_t l = strcspn(p, "\n");
        snprintf(line, sizeof line, "%.*s", (int)(l < 255 ? l : 255), p);
        int w, h;
        bac_render_text_size(r, px, line, &w, &h);
        *widest = w > *widest ? w : *widest;
        n++;
        p += l;
        if (*p)
            p++;
    }
    return n;
}

/* The line height of text at the frame's size, pixels. */
static int line_height(bac_renderer *r)
{
    int w, lh;
    bac_render_text_size(r, 0, "0", &w, &lh);
    return lh;
}

/* The room above the bar's top kept for the extend triangle and the top
 * value's upper half, pixels: the bar's label goes above it. */
static double bar_cap(bac_renderer *r)
{
    return fmax(0.6 * bar_of(r).bw, 0.5 * line_height(r));
}

/* The colour bar's place for the scene: the whole height, or with a key
 * the upper part of it, the key (key_in) under it; between them the bar's
 * lowest value, the key's label and its top value, each clear of the
 * next. */
static void bars_keyed(bac_renderer *r, const char *key_label, bar_geometry *bar,
                       bar_geometry *key)
{
    *bar = *key = bar_of(r);
    int px = bac_render_text_px(r), lh = line_height(r), w;
    int nl = text_lines(r, px, key_label, &w);
    double gap = 0.3 * px, need = 0.5 * lh + gap + nl * (lh + 2) + gap + 0.5 * lh + gap;
    double each = 0.5 * (bar->y1 - bar->y0 - need);
    bar->y0 = bar->y1 - each;
    key->y1 = key->y0 + each;
}

static bar_geometry bar_in(bac_renderer *r, const bac_render_scene *s)
{
    bar_geometry bar, key;
    if (!s->rod_key || s->colorbar != 1)
        return bar_of(r);
    bars_keyed(r, s->rod_key->label, &bar, &key);
    return bar;
}

static bar_geometry key_in(bac_renderer *r, const bac_render_scene *s)
{
    bar_geometry bar, key;
    bars_keyed(r, s->rod_key->label, &bar, &key);
    return key;
}

int bac_render_colorbar_key_column(bac_renderer *r, const char *label, const char *key_label)
{
    int a = bac_render_colorbar_column(r, label), b = bac_render_colorbar_column(r, key_label);
    return a > b ? a : b;
}

int bac_render_colorbar_column(bac_renderer *r, const char *label)
{
    bar_geometry g = bar_of(r);
    int px = bac_render_text_px(r), tw, th, lw = 0;
    bac_render_text_size(r, px, "00.000", &tw, &th);
    text_lines(r, px, label, &lw);
    double gap = 0.3 * px;
    double ticks = g.margin + 1.6 * g.bw + gap + tw, lab = g.margin + lw;
    return (int)ceil(fmax(ticks, lab) + gap);
}

void bac_render_scalebar_box(bac_renderer *r, const char *label, int *w, int *h)
{
    int px = bac_render_text_px(r), tw, th;
    bac_render_text_size(r, px, label ? label : "", &tw, &th);
    double margin = fmax(6, r->w / 60.0);
    *w = (int)ceil(margin + tw + 2);
    *h = (int)ceil(margin + 4 + 0.3 * px + th + 2);
}

int bac_render_text_boxes(const bac_renderer *r, const int **boxes)
{
    *boxes = r->boxes;
    return r->nboxes;
}

void bac_render_colormap(const bac_renderer *r, double v, float rgb[3])
{
    v = v < 0 ? 0 : v > 1 ? 1 : v;
    double q = v * (r->ncmap - 1);
    int i = (int)floor(q);
    if (i >= r->ncmap - 1)
        i = r->ncmap - 2;
    double f = q - i;
    for (int c = 0; c < 3; c++)
        rgb[c] = (float)((1 - f) * r->cmap[3 * i + c] + f * r->cmap[3 * (i + 1) + c]);
}

/* One string onto the read-back pixels, anchored as bac_render_text says;
 * its box kept. 0 when out of memory for the box. */
static int put_text(bac_renderer *r, const char *text, double x, double y, int align,
                    int valign, int px, int light)
{
    if (!text || !*text)
        return 1;
    int w, a, d;
    bac_font_measure(r->font, px, text, &w, &a, &d);
    int left = (int)lround(x - (align == 1 ? 0.5 * w : align == 2 ? w : 0));
    int top = (int)lround(valign ? y - (a + d) : y);
    static const unsigned char ink_w[3] = {255, 255, 255}, ink_b[3] = {0, 0, 0};
    static const unsigned char halo[3] = {16, 16, 24};
    if (!light) /* a veil under the text: the field and streamlines dimmed to 60% */
        for (int y = top < 0 ? 0 : top; y < top + a + d && y < r->h; y++)
            for (int x = left - 3 < 0 ? 0 : left - 3; x < left + w + 3 && x < r->w; x++) {
                unsigned char *q = r->pixels + ((size_t)y * r->w + x) * 4;
                for (int c = 0; c < 3; c++)
                    q[c] = (unsigned char)(q[c] * 3 / 5);
            }
    bac_font_draw(r->font, px, text, r->pixels, r->w, r->h, left, top + a, light ? ink_b : ink_w,
                  light ? NULL : halo);
    if (r->nboxes >= r->boxes_cap) {
        int cap = r->boxes_cap ? 2 * r->boxes_cap : 32;
        int *b = realloc(r->boxes, (size_t)cap * 4 * sizeof *b);
        if (!b)
            return 0;
        r->boxes = b;
        r->boxes_cap = cap;
    }
    int *b = r->boxes + 4 * r->nboxes++;
    b[0] = left - 3;
    b[1] = top - 1;
    b[2] = left + w + 3;
    b[3] = top + a + d + 1;
    return 1;
}

/* A label's n lines ('\n' apart) right-aligned at x, the last one's
 * baseline row at bottom, lh + 2 px apart (the boxes' halos clear);
 * 0 when a line cannot be drawn. */
static int label_lines(bac_renderer *r, const char *label, int n, double x, double bottom,
                       int lh, int px, int light)
{
    const char *p = label;
    for (int i = 0; p && i < n; i++) {
        char line[256];
        size_t l = strcspn(p, "\n");
        snprintf(line, sizeof line, "%.*s", (int)(l < 255 ? l : 255), p);
        if (!put_text(r, line, x, bottom - (n - 1 - i) * (lh + 2), 2, 1, px, light))
            return 0;
        p += l;
        if (*p)
            p++;
    }
    return 1;
}

/* The colour bar's numbers (right-aligned left of the ticks, three
 * significant digits of the larger end) and its label above it. */
static int colorbar_text(bac_renderer *r, const bac_render_scene *s, int px)
{
    bar_geometry g = bar_in(r, s);
    double big = fmax(fabs(s->vmin), fabs(s->vmax));
    int dec = big > 0 ? 2 - (int)floor(log10(big)) : 2;
    dec = dec < 0 ? 0 : dec > 6 ? 6 : dec;
    double gap = 0.3 * px, tx = g.x0 - 0.6 * g.bw - gap;
    int w, lh;
    bac_render_text_size(r, px, "0", &w, &lh);
    for (int t = 0; t <= 4; t++) {
        char num[32];
        double v = s->vmin + (s->vmax - s->vmin) * t / 4.0;
        if (s->colorbar_ticks && s->colorbar_ticks[t])
            snprintf(num, sizeof num, "%s", s->colorbar_ticks[t]);
        else
            snprintf(num, sizeof num, "%.*f", dec, v);
        double row = r->h - (g.y0 + (g.y1 - g.y0) * t / 4.0); /* from the top */
        if (!put_text(r, num, tx, row - 0.5 * lh, 2, 0, px, s->light))
            return 0;
    }
    if (!s->colorbar_label)
        return 1;
    int widest, n = text_lines(r, px, s->colorbar_label, &widest);
    double bottom = r->h - g.y1 - bar_cap(r) - gap; /* above the bar and its top value */
    return label_lines(r, s->colorbar_label, n, g.x1, bottom, lh, px, s->light);
}

/* The key's numbers (as the bar's, linear from vmin to vmax) and its
 * label above it, clear of its top value. */
static int key_text(bac_renderer *r, const bac_render_scene *s, int px)
{
    const bac_render_key *k = s->rod_key;
    bar_geometry g = key_in(r, s);
    double big = fmax(fabs(k->vmin), fabs(k->vmax));
    int dec = big > 0 ? 2 - (int)floor(log10(big)) : 2;
    dec = dec < 0 ? 0 : dec > 6 ? 6 : dec;
    double gap = 0.3 * px, tx = g.x0 - 0.6 * g.bw - gap;
    int lh = line_height(r);
    for (int t = 0; t <= 4; t++) {
        char num[32];
        snprintf(num, sizeof num, "%.*f", dec, k->vmin + (k->vmax - k->vmin) * t / 4.0);
        double row = r->h - (g.y0 + (g.y1 - g.y0) * t / 4.0);
        if (!put_text(r, num, tx, row - 0.5 * lh, 2, 0, px, s->light))
            return 0;
    }
    int widest, n = text_lines(r, px, k->label, &widest);
    double bottom = r->h - g.y1 - 0.5 * lh - gap;
    return label_lines(r, k->label, n, g.x1, bottom, lh, px, s->light);
}

/* The scale bar in the lower left corner (GL, pixels): a bar 4 px thick,
 * the label above it (on the pixels, after the read). */
static bac_status draw_scalebar(bac_renderer *r, const bac_render_scene *s, const view *vw,
                                bac_err *err)
{
    if (!(s->scalebar > 0))
        return BAC_OK;
    double margin = fmax(6, r->w / 60.0), len = s->scalebar / vw->px;
    double bx[2] = {margin, margin + len}, by[2] = {margin + 2, margin + 2};
    r->lv_len = 0;
    const float *ink = s->light ? black : white;
    if (!push_run(r, 2, bx, by, 1.0, 2.0, ink))
        return bac_fail(err, BAC_ENOMEM, "render: out of memory for the scale bar");
    draw_lines(r, vw->pixel);
    return BAC_OK;
}

/* Every string of the frame, onto the pixels read back. */
static bac_status draw_texts(bac_renderer *r, const bac_render_scene *s, bac_err *err)
{
    int px = bac_render_text_px(r), ok = 1;
    r->nboxes = 0;
    if (s->colorbar == 1)
        ok = colorbar_text(r, s, px);
    if (ok && s->colorbar == 1 && s->rod_key)
        ok = key_text(r, s, px);
    if (ok && s->scalebar > 0 && s->scalebar_label) {
        double margin = fmax(6, r->w / 60.0);
        ok = put_text(r, s->scalebar_label, margin, r->h - (margin + 4 + 0.3 * px), 0, 1, px,
                      s->light);
    }
    for (int i = 0; ok && i < s->ntexts; i++) {
        const bac_render_text *t = &s->texts[i];
        ok = put_text(r, t->text, t->x, t->y, t->align, t->valign,
                      t->size_px > 0 ? t->size_px : px, s->light);
    }
    return ok ? BAC_OK : bac_fail(err, BAC_ENOMEM, "render: out of memory for text");
}

/* One frame, one read: finish, read bottom row first, flip to top row
 * first, set alpha to 255. */
static bac_status read_frame(bac_renderer *r, bac_err *err)
{
    glFinish();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, r->w, r->h, GL_RGBA, GL_UNSIGNED_BYTE, r->pixels);
    GLenum e = glGetError();
    if (e != GL_NO_ERROR)
        return bac_fail(err, BAC_EIO, "render: GL error 0x%x while drawing", (unsigned)e);
    size_t row = (size_t)r->w * 4;
    for (int y = 0; y < r->h / 2; y++) {
        unsigned char *a = r->pixels + (size_t)y * row, *b = r->pixels + (size_t)(r->h - 1 - y) * row;
        for (size_t i = 0; i < row; i++) {
            unsigned char t = a[i];
            a[i] = b[i];
            b[i] = t;
        }
    }
    for (size_t i = 3; i < row * (size_t)r->h; i += 4)
        r->pixels[i] = 255;
    return BAC_OK;
}

/* The scene's passes; clear 0: over what the GL holds already (the 3D
 * view's bodies, bac_render_gl_finish). */
static bac_status draw_scene(bac_renderer *r, const bac_render_scene *s, int clear, bac_err *err)
{
    if (!r || !s)
        return bac_fail(err, BAC_EINPUT, "render: no renderer or no scene");
    bac_status st = check_scene(r, s, err);
    if (st != BAC_OK)
        return st;
    if (!make_current(r))
        return bac_fail(err, BAC_EIO, "render: cannot make the OSMesa context current");
    view vw = view_of(r, s);
    if (clear) {
        begin_frame(r, s->light);
    } else {
        glViewport(0, 0, r->w, r->h);
        glDisable(GL_DEPTH_TEST);
        glDepthMask(GL_FALSE);
        glEnable(GL_BLEND);
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    }
    use_field_program(r, s);
    /* Back to front: the field, the lines under the rods, the rods, the
     * lines over them with the arrows, the colour bar. */
    st = draw_field(r, s, &vw, err);
    if (st == BAC_OK)
        st = draw_line_layer(r, s, 0, &vw, err);
    if (st == BAC_OK)
        st = draw_rods(r, s, &vw, err);
    if (st == BAC_OK)
        st = draw_line_layer(r, s, 1, &vw, err);
    if (st == BAC_OK)
        st = draw_colorbar(r, s, &vw, err);
    if (st == BAC_OK)
        st = draw_key(r, s, &vw, err);
    if (st == BAC_OK)
        st = draw_scalebar(r, s, &vw, err);
    if (st != BAC_OK)
        return st;
    glBindVertexArray(0);
    glDepthMask(GL_TRUE);
    if ((st = read_frame(r, err)))
        return st;
    return draw_texts(r, s, err);
}

bac_status bac_render_draw(bac_renderer *r, const bac_render_scene *s, bac_err *err)
{
    return draw_scene(r, s, 1, err);
}

int bac_render_gl_begin(bac_renderer *r, const float rgb[3])
{
    if (!make_current(r))
        return 0;
    glViewport(0, 0, r->w, r->h);
    glDisable(GL_CULL_FACE);
    glClearColor(rgb[0], rgb[1], rgb[2], 1);
    glClearDepth(1.0);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    return 1;
}

bac_status bac_render_gl_finish(bac_renderer *r, const bac_render_scene *overlay, bac_err *err)
{
    return draw_scene(r, overlay, 0, err);
}

unsigned bac_render_gl_colormap(const bac_renderer *r) { return r->tex_cmap; }

int bac_render_gl_current(bac_renderer *r) { return make_current(r); }

const unsigned char *bac_render_pixels(const bac_renderer *r) { return r->pixels; }
int bac_render_width(const bac_renderer *r) { return r->w; }
int bac_render_height(const bac_renderer *r) { return r->h; }

const char *bac_render_gl_version(const bac_renderer *r)
{
    if (!make_current((bac_renderer *)r))
        return "";
    const char *v = (const char *)glGetString(GL_VERSION);
    return v ? v : "";
}

const char *bac_render_gl_renderer(const bac_renderer *r)
{
    if (!make_current((bac_renderer *)r))
        return "";
    const char *v = (const char *)glGetString(GL_RENDERER);
    return v ? v : "";
}

bac_status bac_render_write_png(const bac_renderer *r, const char *path, bac_err *err)
{
    return bac_png_write_rgba(path, r->w, r->h, r->pixels, err);
}
