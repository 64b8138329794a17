/*
 * evolve_picture.c: the pictures of an evolving scene, see
 * evolve_picture.h. The camera and the plate are chosen once (fit_stage,
 * at the first frame) and then moved with the bodies' mean centre; the
 * numbers on the plate and the ruler are placed by projecting their
 * points (render3d.h) and dropped where one would overlap the last one
 * kept, so no two boxes of text meet.
 */
#include "render/evolve_picture.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "evolve/integrate.h"
#include "flow/flow.h"
#include "model/body.h"

#define MAX_LABELS 96
#define LABEL_LEN 40
#define BAND_LINES 4
#define NPALETTE 6

/* The bodies' colours (the first the rods' tan) and their paths'. */
static const float palette[NPALETTE][3] = {
    {BAC_RENDER_ROD_R, BAC_RENDER_ROD_G, BAC_RENDER_ROD_B}, {0.55f, 0.74f, 0.95f},
    {0.95f, 0.62f, 0.55f}, {0.62f, 0.86f, 0.56f}, {0.80f, 0.66f, 0.92f}, {0.92f, 0.88f, 0.50f}};
static const float path_rgb[NPALETTE][3] = {{0.95f, 0.30f, 0.22f}, {0.20f, 0.62f, 1.00f},
                                            {1.00f, 0.45f, 0.60f}, {0.35f, 0.90f, 0.35f},
                                            {0.85f, 0.45f, 1.00f}, {1.00f, 0.85f, 0.20f}};
static const float background[3] = {0.09f, 0.10f, 0.13f};
static const float ink[3] = {0.92f, 0.92f, 0.92f};

struct bac_evolve_picture {
    bac_renderer *r;
    bac_view3d *v3;
    bac_evolve_picture_opts o;
    char caption[512];
    int fitted, wall, text_px, line_px, margin, bar_px;
    bac_camera3d cam0, cam;  /* at the start; the last draw's */
    double c0[3], shift[3];  /* the mean centre at the start; moved by since */
    double half, step;       /* the plate's half width, its grid step (L_c) */
    double plane_z, ztop, slab, zstep;
    char band[BAND_LINES][256];
    int nband;
    /* each body's centre at every frame drawn, 3 a frame */
    size_t nbodies, nframes, path_cap;
    double *path[BAC_EVOLVE_BODIES_MAX];
    double *shadow[BAC_EVOLVE_BODIES_MAX]; /* perspective: the paths on the plane */
    double drop[BAC_EVOLVE_BODIES_MAX][6]; /* and a line from each centre down to it */
    double *blobs; /* the frame's blobs in L_c, their colours */
    float *rgb;
    size_t blob_cap;
    /* the slice */
    int snu, snv;
    double *spts, *su;
    float *speed;
    float vmax;
    int have_vmax;
    /* the text of a frame */
    char label[MAX_LABELS][LABEL_LEN];
    bac_render_text tx[MAX_LABELS];
    double box[MAX_LABELS][4]; /* each text's box, pixels from the top */
    int ntx;
    bac_render_line lines[4];
    double lx[4][64], lz[4][64];
    int nlines;
};

/* 1, 2 or 5 times a power of ten, the nearest at or above x. */
static double nice_step(double x)
{
    double p = pow(10.0, floor(log10(x)));
    return x <= p ? p : x <= 2 * p ? 2 * p : x <= 5 * p ? 5 * p : 10 * p;
}

/* Decimals that write multiples of step exactly. */
static int step_decimals(double step)
{
    int d = (int)ceil(-log10(step) - 1e-9);
    return d < 0 ? 0 : d > 6 ? 6 : d;
}

/* The caption split at "; " into lines that fit width pixels. */
static void wrap_caption(bac_evolve_picture *p, int width)
{
    p->nband = 0;
    const char *s = p->caption;
    while (*s && p->nband < BAND_LINES - 1) {
        char *line = p->band[1 + p->nband++];
        line[0] = '\0';
        for (;;) {
            size_t l = strcspn(s, ";");
            char cand[256];
            snprintf(cand, sizeof cand, "%s%s%.*s", line, *line ? "; " : "", (int)l, s);
            int w, h;
            bac_render_text_size(p->r, p->text_px, cand, &w, &h);
            if (*line && w > width)
                break;
            snprintf(line, 256, "%s", cand);
            s += l;
            while (*s == ';' || *s == ' ')
                s++;
            if (!*s)
                break;
        }
    }
}

bac_evolve_picture *bac_evolve_picture_new(int width, int height, const char *shader_dir,
                                           const char *colormap_csv,
                                           const bac_evolve_picture_opts *opts, bac_err *err)
{
    bac_evolve_picture *p = calloc(1, sizeof *p);
    if (!p) {
        bac_fail(err, BAC_ENOMEM, "render: out of memory for the picture");
        return NULL;
    }
    p->o = *opts;
    snprintf(p->caption, sizeof p->caption, "%s", opts->caption ? opts->caption : "");
    p->o.caption = p->caption;
    if (bac_render_open(&p->r, width, height, shader_dir, colormap_csv, err) ||
        !(p->v3 = bac_view3d_new(p->r, shader_dir, err))) {
        bac_evolve_picture_free(p);
        return NULL;
    }
    p->text_px = bac_render_text_px(p->r);
    int w;
    bac_render_text_size(p->r, p->text_px, "Ag", &w, &p->line_px);
    p->line_px += 2;
    p->margin = width / 60 < 6 ? 6 : width / 60;
    p->bar_px = opts->slice ? bac_render_colorbar_column(p->r, "|u|\n(L_c/T)") : 0;
    wrap_caption(p, width - 2 * p->margin - p->bar_px);
    return p;
}

void bac_evolve_picture_free(bac_evolve_picture *p)
{
    if (!p)
        return;
    bac_view3d_free(p->v3);
    bac_render_free(p->r);
    for (size_t b = 0; b < BAC_EVOLVE_BODIES_MAX; b++)
        free(p->path[b]), free(p->shadow[b]);
    free(p->blobs);
    free(p->rgb);
    free(p->spts);
    free(p->su);
    free(p->speed);
    free(p);
}

const unsigned char *bac_evolve_picture_pixels(const bac_evolve_picture *p)
{
    return bac_render_pixels(p->r);
}

bac_renderer *bac_evolve_picture_renderer(bac_evolve_picture *p) { return p->r; }

const bac_camera3d *bac_evolve_picture_camera(const bac_evolve_picture *p) { return &p->cam; }

void bac_evolve_picture_plate(const bac_evolve_picture *p, double box[4], double *z)
{
    double cx = p->c0[0] + p->shift[0], cy = p->c0[1] + p->shift[1];
    box[0] = cx - p->half;
    box[1] = cx + p->half;
    box[2] = cy - p->half;
    box[3] = cy + p->half;
    *z = p->plane_z + p->shift[2];
}

double bac_evolve_picture_color_max(const bac_evolve_picture *p)
{
    return p->have_vmax ? p->vmax : 0.0;
}

/* ---- the stage: plate, heights, camera ---- */

/* The mean of the frame's body centres (L_c). */
static void mean_centre(const bac_evolve_frame *f, double c[3])
{
    c[0] = c[1] = c[2] = 0.0;
    for (size_t b = 0; b < f->nbodies; b++)
        for (int i = 0; i < 3; i++)
            c[i] += f->pose[b].x[i] / (double)f->nbodies;
}

/* The largest distance of a body's blobs from its centre over its first
 * period (its shape at 16 instants of its sliding, bac_body_shape: the
 * body's frame, centred on its centre, h), L_c, blob radius included. A
 * distance, so whatever the body turns by within the period. */
static double body_reach(const bac_evolve_frame *f, size_t b, double *pos)
{
    const bac_evolve_frame_body *fb = &f->bodies[b];
    double a = f->blob_radius / f->length, L = f->length, reach = 0.0;
    for (int k = 0; k < 16; k++) {
        bac_body_shape(fb->body, fb->time + k / 16.0, pos, pos + 3 * fb->count);
        for (size_t i = 0; i < fb->count; i++)
            reach = fmax(reach, sqrt(pos[3 * i] * pos[3 * i] + pos[3 * i + 1] * pos[3 * i + 1] +
                                     pos[3 * i + 2] * pos[3 * i + 2]) / L + a);
    }
    return reach;
}

/* A held body (its pose fixed, only its rods move) over its first
 * period: its blobs at 16 instants placed by its pose, into ext as
 * sweep_extent keeps it. */
static void held_extent(const bac_evolve_frame *f, size_t b, const double c[3], double *pos,
                        double ext[3])
{
    const bac_evolve_frame_body *fb = &f->bodies[b];
    double a = f->blob_radius / f->length, L = f->length;
    const bac_pose *pose = &f->pose[b];
    for (int k = 0; k < 16; k++) {
        bac_body_shape(fb->body, fb->time + k / 16.0, pos, pos + 3 * fb->count);
        for (size_t i = 0; i < fb->count; i++) {
            double w[3];
            bac_quat_rotate(pose->q, pos + 3 * i, w);
            double x = w[0] / L + pose->x[0], y = w[1] / L + pose->x[1];
            double z = w[2] / L + pose->x[2];
            ext[0] = fmax(ext[0], hypot(x - c[0], y - c[1]) + a);
            ext[1] = fmin(ext[1], z - a);
            ext[2] = fmax(ext[2], z + a);
        }
    }
}

/* How far the bodies reach from the mean centre c over their first
 * period: the start's blobs as they are and, for each free body, a
 * sphere of its reach about its centre (whatever it turns by); a held
 * body's blobs where they go (held_extent). The horizontal reach and the z
 * range, L_c. */
static bac_status sweep_extent(const bac_evolve_frame *f, const double c[3], double ext[3],
                               bac_err *err)
{
    double a = f->blob_radius / f->length, L = f->length;
    ext[0] = 0.0, ext[1] = INFINITY, ext[2] = -INFINITY;
    for (size_t i = 0; i < f->nblobs; i++) {
        const double *q = f->pos + 3 * i;
        ext[0] = fmax(ext[0], hypot(q[0] / L - c[0], q[1] / L - c[1]) + a);
        ext[1] = fmin(ext[1], q[2] / L - a);
        ext[2] = fmax(ext[2], q[2] / L + a);
    }
    for (size_t b = 0; b < f->nbodies; b++) {
        const bac_evolve_frame_body *fb = &f->bodies[b];
        if (!fb->body)
            continue;
        double *pos = malloc(6 * (fb->count ? fb->count : 1) * sizeof *pos);
        if (!pos)
            return bac_fail(err, BAC_ENOMEM, "render: out of memory for the picture");
        if (fb->held) {
            held_extent(f, b, c, pos, ext);
            free(pos);
            continue;
        }
        double r = body_reach(f, b, pos);
        free(pos);
        const double *x = f->pose[b].x;
        ext[0] = fmax(ext[0], hypot(x[0] - c[0], x[1] - c[1]) + r);
        ext[1] = fmin(ext[1], x[2] - r);
        ext[2] = fmax(ext[2], x[2] + r);
    }
    return BAC_OK;
}

/* The plate's half width, grid step and the heights shown, from how far
 * the bodies reach over their first period about the mean centre c. */
static bac_status size_stage(bac_evolve_picture *p, const bac_evolve_frame *f, const double c[3],
                             bac_err *err)
{
    double ext[3];
    bac_status st = sweep_extent(f, c, ext, err);
    if (st)
        return st;
    p->half = 1.15 * ext[0] + 0.3;
    p->step = nice_step(2.0 * p->half / 6.0);
    p->plane_z = p->wall ? 0.0 : ext[1] - 0.1 * p->half;
    p->ztop = ext[2] + 0.25 * p->half;
    p->zstep = nice_step((p->ztop - p->plane_z) / 5.0);
    return BAC_OK;
}

/* The plate's corners (at the slab's bottom and at the top height): the
 * points the camera frames. */
static int stage_points(const bac_evolve_picture *p, double *pts)
{
    const double *c = p->c0;
    int n = 0;
    for (int k = 0; k < 8; k++) {
        double *q = pts + 3 * n++;
        q[0] = c[0] + ((k & 1) ? p->half : -p->half);
        q[1] = c[1] + ((k & 2) ? p->half : -p->half);
        q[2] = (k & 4) ? p->ztop : p->plane_z - p->slab;
    }
    return n;
}

/* The rectangle the stage is fitted into (pixels from the lower left):
 * the frame less the band (and a line for the axes' titles) above, the
 * numbers' margins left and below, the colour bar's column right. */
static void free_rect(const bac_evolve_picture *p, double rect[4])
{
    int W = bac_render_width(p->r), H = bac_render_height(p->r), w, h;
    bac_render_text_size(p->r, p->text_px, "-00.00", &w, &h);
    int below = p->o.view == BAC_EVOLVE_VIEW_SIDE ? 1 : 2;
    rect[0] = p->margin + w + 0.8 * p->text_px;
    rect[1] = p->margin + below * p->line_px + 0.5 * p->text_px;
    rect[2] = W - p->margin - (p->bar_px ? p->bar_px : 0.5 * w);
    rect[3] = H - p->margin - (1 + p->nband) * p->line_px - 1.8 * p->line_px;
    if (rect[2] - rect[0] < 0.25 * W || rect[3] - rect[1] < 0.25 * H) {
        /* a frame too small for the text beside the stage (a thumbnail):
         * the stage in its middle, the text over it */
        rect[0] = 0.1 * W, rect[2] = 0.9 * W, rect[1] = 0.1 * H, rect[3] = 0.7 * H;
    }
}

/* The camera of the view at the start, fitted to the stage. */
static void fit_camera(bac_evolve_picture *p)
{
    static const double down[3] = {0, 0, -1}, north[3] = {0, 1, 0}, zup[3] = {0, 0, 1};
    static const double oblique[3] = {0.45, 1.0, -0.9}; /* 39 degrees down */
    double target[3] = {p->c0[0], p->c0[1], 0.5 * (p->plane_z + p->ztop)};
    double size = p->half + (p->ztop - p->plane_z);
    switch (p->o.view) {
    case BAC_EVOLVE_VIEW_TOP:
        bac_camera3d_look(&p->cam0, target, down, north, 20 * size, 0);
        break;
    case BAC_EVOLVE_VIEW_SIDE:
        bac_camera3d_look(&p->cam0, target, north, zup, 20 * size, 0);
        break;
    default:
        bac_camera3d_look(&p->cam0, target, oblique, zup, 3.5 * size, 1);
        break;
    }
    double pts[3 * 8], rect[4];
    free_rect(p, rect);
    bac_camera3d_fit(&p->cam0, stage_points(p, pts), pts, rect[0], rect[1], rect[2], rect[3]);
}

/* The stage and the camera from the first frame: the side view's slab
 * tall enough for a line of numbers, the others' a sliver. */
static bac_status fit_stage(bac_evolve_picture *p, const bac_evolve_frame *f, bac_err *err)
{
    p->wall = f->kernel != NULL;
    mean_centre(f, p->c0);
    bac_status st = size_stage(p, f, p->c0, err);
    if (st)
        return st;
    p->slab = p->o.view == BAC_EVOLVE_VIEW_TOP ? 0.02 * p->half : 0.06 * p->half;
    fit_camera(p);
    if (p->o.view == BAC_EVOLVE_VIEW_SIDE) {
        for (int it = 0; it < 3; it++) { /* the slab 1.4 lines tall at the fitted scale */
            p->slab = 1.4 * p->line_px / p->cam0.f;
            fit_camera(p);
        }
    }
    p->fitted = 1;
    return BAC_OK;
}

/* ---- what a frame holds ---- */

static bac_status grow(void **buf, size_t *cap, size_t need, size_t elem, bac_err *err)
{
    if (need <= *cap)
        return BAC_OK;
    void *q = realloc(*buf, need * elem);
    if (!q)
        return bac_fail(err, BAC_ENOMEM, "render: out of memory for the picture");
    *buf = q;
    *cap = need;
    return BAC_OK;
}

/* The frame's blobs in L_c, each its body's colour; the centres appended
 * to the paths. */
static bac_status take_frame(bac_evolve_picture *p, const bac_evolve_frame *f, bac_err *err)
{
    size_t cap = p->blob_cap;
    void *b = p->blobs, *c = p->rgb;
    bac_status st = grow(&b, &cap, 3 * f->nblobs, sizeof(double), err);
    p->blobs = b;
    if (!st) {
        size_t cap2 = p->blob_cap;
        st = grow(&c, &cap2, 3 * f->nblobs, sizeof(float), err);
        p->rgb = c;
        p->blob_cap = cap;
    }
    if (st)
        return st;
    for (size_t i = 0; i < 3 * f->nblobs; i++)
        p->blobs[i] = f->pos[i] / f->length;
    for (size_t k = 0; k < f->nbodies; k++)
        for (size_t i = f->bodies[k].first; i < f->bodies[k].first + f->bodies[k].count; i++)
            memcpy(p->rgb + 3 * i, palette[k % NPALETTE], 3 * sizeof(float));
    if (p->nframes && f->nbodies != p->nbodies)
        return bac_fail(err, BAC_EINPUT, "render: a frame of %zu bodies after %zu",
                        f->nbodies, p->nbodies);
    if (f->nbodies > BAC_EVOLVE_BODIES_MAX)
        return bac_fail(err, BAC_EINPUT, "render: %zu bodies, at most %d", f->nbodies,
                        BAC_EVOLVE_BODIES_MAX);
    p->nbodies = f->nbodies;
    if (3 * (p->nframes + 1) > p->path_cap) {
        size_t cap = p->path_cap ? 2 * p->path_cap : 3 * 256;
        for (size_t k = 0; k < f->nbodies; k++) {
            double *q = realloc(p->path[k], cap * sizeof *q);
            if (q)
                p->path[k] = q;
            double *sh = q ? realloc(p->shadow[k], cap * sizeof *sh) : NULL;
            if (!sh)
                return bac_fail(err, BAC_ENOMEM, "render: out of memory for the paths");
            p->shadow[k] = sh;
        }
        p->path_cap = cap;
    }
    for (size_t k = 0; k < f->nbodies; k++)
        memcpy(p->path[k] + 3 * p->nframes, f->pose[k].x, 3 * sizeof(double));
    p->nframes++;
    return BAC_OK;
}

/* The camera moved with the bodies' mean centre (along the wall; in free
 * space in z too). */
static void follow(bac_evolve_picture *p, const bac_evolve_frame *f)
{
    double c[3];
    mean_centre(f, c);
    for (int i = 0; i < 3; i++)
        p->shift[i] = (i < 2 || !p->wall) ? c[i] - p->c0[i] : 0.0;
    p->cam = p->cam0;
    for (int i = 0; i < 3; i++)
        p->cam.eye[i] += p->shift[i];
}

/* ---- the slice ---- */

/* The slice's plane: origin and edges (L_c), through the mean centre. */
static void slice_plane(const bac_evolve_picture *p, double o[3], double u[3], double v[3])
{
    double box[4], z;
    bac_evolve_picture_plate(p, box, &z);
    const double *c = p->c0;
    memset(u, 0, 3 * sizeof *u);
    memset(v, 0, 3 * sizeof *v);
    o[0] = box[0];
    u[0] = box[1] - box[0];
    if (p->o.view == BAC_EVOLVE_VIEW_TOP) {
        o[1] = box[2];
        o[2] = c[2] + p->shift[2];
        v[1] = box[3] - box[2];
    } else {
        o[1] = c[1] + p->shift[1];
        o[2] = z;
        v[2] = p->ztop + p->shift[2] - z;
    }
}

/* The flow speed at the slice's nodes (one per 6 pixels of the plate's
 * width, at most 240 x 240), L_c/T: the bodies' flow from the blob forces
 * (h/T, divided by L_c in h) plus the background G r. */
static bac_status compute_slice(bac_evolve_picture *p, const bac_evolve_frame *f, double o[3],
                                double u[3], double v[3], bac_err *err)
{
    if (!f->force)
        return bac_fail(err, BAC_EINPUT, "render: a slice of the flow needs the frame's forces");
    slice_plane(p, o, u, v);
    if (!p->snu) {
        double lu = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
        double lv = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        double px = p->cam0.f * (p->cam0.perspective ? 1.0 / (3.5 * p->half) : 1.0);
        p->snu = (int)fmin(240, fmax(8, lu * px / 6));
        p->snv = (int)fmin(240, fmax(8, p->snu * lv / lu));
        size_t n = (size_t)p->snu * p->snv;
        p->spts = malloc(3 * n * sizeof *p->spts);
        p->su = malloc(3 * n * sizeof *p->su);
        p->speed = malloc(n * sizeof *p->speed);
        if (!p->spts || !p->su || !p->speed)
            return bac_fail(err, BAC_ENOMEM, "render: out of memory for the slice");
    }
    size_t n = (size_t)p->snu * p->snv;
    for (int j = 0; j < p->snv; j++)
        for (int i = 0; i < p->snu; i++) {
            double s = (double)i / (p->snu - 1), t = (double)j / (p->snv - 1);
            double *q = p->spts + 3 * ((size_t)j * p->snu + i);
            for (int k = 0; k < 3; k++)
                q[k] = (o[k] + s * u[k] + t * v[k]) * f->length;
        }
    bac_flow_velocity(f->kernel, f->nblobs, f->pos, f->force, f->blob_radius, 1.0, n, p->spts,
                      p->su);
    for (size_t q = 0; q < n; q++) {
        double w[3], r[3] = {p->spts[3 * q] / f->length, p->spts[3 * q + 1] / f->length,
                             p->spts[3 * q + 2] / f->length};
        for (int k = 0; k < 3; k++)
            w[k] = p->su[3 * q + k] / f->length + f->grad[3 * k] * r[0] +
                   f->grad[3 * k + 1] * r[1] + f->grad[3 * k + 2] * r[2];
        p->speed[q] = (float)sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    }
    return BAC_OK;
}

/* ---- the text ---- */

/* The box a text would take (pixels from the top), halo and veil
 * included, for the overlap test. */
static void text_box(bac_evolve_picture *p, const char *s, double x, double y, int align,
                     double b[4])
{
    int w, h;
    bac_render_text_size(p->r, p->text_px, s, &w, &h);
    b[0] = x - (align == 1 ? 0.5 * w : align == 2 ? w : 0) - 4;
    b[2] = b[0] + w + 8;
    b[1] = y - 2;
    b[3] = y + h + 2;
}

static int boxes_meet(const double a[4], const double b[4])
{
    return a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3];
}

/* A text at pixel (x, y from the top: its box's top); unless must, only
 * if its box is inside the frame and meets no text kept before. s is
 * copied (LABEL_LEN) or, long (the band's lines), pointed to. */
static void place_text(bac_evolve_picture *p, const char *s, double x, double y, int align,
                       int must)
{
    double b[4];
    text_box(p, s, x, y, align, b);
    int W = bac_render_width(p->r), H = bac_render_height(p->r);
    if (p->ntx >= MAX_LABELS)
        return;
    if (!must) {
        if (b[0] < 0 || b[2] > W || b[1] < 0 || b[3] > H)
            return;
        for (int i = 0; i < p->ntx; i++)
            if (boxes_meet(b, p->box[i]))
                return;
    }
    const char *text = s;
    if (strlen(s) < LABEL_LEN) {
        snprintf(p->label[p->ntx], LABEL_LEN, "%s", s);
        text = p->label[p->ntx];
    }
    p->tx[p->ntx] = (bac_render_text){.text = text, .x = x, .y = y, .align = align};
    memcpy(p->box[p->ntx++], b, sizeof b);
}

/* A multiple of step, "-0" written 0. */
static void format_tick(char *s, size_t cap, double v, double step)
{
    if (fabs(v) < 1e-6 * step)
        v = 0.0;
    snprintf(s, cap, "%.*f", step_decimals(step), v);
}

/* The x numbers along the plate's front edge (below it; in the side view
 * inside the slab) and the axis's title under them. */
static void x_labels(bac_evolve_picture *p, const double box[4], double z, int titles)
{
    int H = bac_render_height(p->r), side = p->o.view == BAC_EVOLVE_VIEW_SIDE;
    int lh = p->line_px - 2;
    double px[2], zl = side ? z - 0.5 * p->slab : z - p->slab;
    double qt[3] = {0.5 * (box[0] + box[1]), box[2], z - p->slab};
    if (titles) { /* the titles first: the numbers give way */
        if (bac_camera3d_project(&p->cam, qt, px, NULL))
            place_text(p, "x (L_c)", px[0], H - px[1] + 3 + (side ? 0 : p->line_px + 4), 1, 1);
        return;
    }
    for (long k = (long)ceil(box[0] / p->step - 1e-9); k * p->step <= box[1] + 1e-9; k++) {
        double q[3] = {k * p->step, box[2], zl};
        char s[32];
        if (!bac_camera3d_project(&p->cam, q, px, NULL))
            continue;
        format_tick(s, sizeof s, k * p->step, p->step);
        place_text(p, s, px[0], H - px[1] + (side ? -0.5 * lh : 3), 1, 0);
    }
}

/* The y numbers along the plate's left edge (top and perspective views),
 * left of it, and the title a line above the farthest. */
static void y_labels(bac_evolve_picture *p, const double box[4], double z, int titles)
{
    int H = bac_render_height(p->r), lh = p->line_px - 2;
    double px[2], qt[3] = {box[0], box[3], z};
    if (titles) {
        if (p->o.view == BAC_EVOLVE_VIEW_PERSPECTIVE) { /* left of the edge's middle number */
            int widest = 0, w, h;
            for (int e = 0; e < 2; e++) {
                char s[32];
                format_tick(s, sizeof s, (e ? floor : ceil)(box[2 + !e] / p->step) * p->step,
                            p->step);
                bac_render_text_size(p->r, p->text_px, s, &w, &h);
                widest = w > widest ? w : widest;
            }
            qt[1] = 0.5 * (box[2] + box[3]);
            qt[2] = z - p->slab;
            if (bac_camera3d_project(&p->cam, qt, px, NULL))
                place_text(p, "y (L_c)", px[0] - 20 - widest, H - px[1] - 0.5 * lh, 2, 1);
        } else if (bac_camera3d_project(&p->cam, qt, px, NULL)) { /* above the top number */
            place_text(p, "y (L_c)", px[0] - 8, H - px[1] - 0.5 * lh - p->line_px, 2, 1);
        }
        return;
    }
    for (long k = (long)ceil(box[2] / p->step - 1e-9); k * p->step <= box[3] + 1e-9; k++) {
        double q[3] = {box[0], k * p->step, z - p->slab};
        char s[32];
        if (!bac_camera3d_project(&p->cam, q, px, NULL))
            continue;
        format_tick(s, sizeof s, k * p->step, p->step);
        place_text(p, s, px[0] - 8, H - px[1] - 0.5 * lh, 2, 0);
    }
}

/* The height ruler (side: at the plate's left edge; perspective: its
 * back left corner, away from the bodies above the plate): a line from
 * the plane to the top height with ticks every zstep, the numbers left
 * of them; with titles, its title above it alone. */
static void z_ruler(bac_evolve_picture *p, const double box[4], double z, int titles)
{
    int H = bac_render_height(p->r), lh = p->line_px - 2, side = p->o.view == BAC_EVOLVE_VIEW_SIDE;
    double x = box[0], y = side ? 0.5 * (box[2] + box[3]) : box[3];
    double top = p->ztop + p->shift[2], a[2], b[2];
    double qa[3] = {x, y, z}, qb[3] = {x, y, top};
    if (!bac_camera3d_project(&p->cam, qa, a, NULL) || !bac_camera3d_project(&p->cam, qb, b, NULL))
        return;
    double *lx = p->lx[0], *lz = p->lz[0];
    int n = 0, tick = (int)fmax(5, 0.4 * p->text_px);
    if (titles) {
        place_text(p, "z (L_c)", b[0], H - b[1] - p->line_px - 4, 1, 1);
        return;
    }
    lx[n] = a[0], lz[n++] = a[1];
    lx[n] = b[0], lz[n++] = b[1];
    for (long k = (long)ceil(z / p->zstep - 1e-9); k * p->zstep <= top + 1e-9 && n + 3 <= 64;
         k++) {
        double q[3] = {x, y, k * p->zstep}, t[2];
        char s[32];
        if (!bac_camera3d_project(&p->cam, q, t, NULL))
            continue;
        lx[n] = NAN, lz[n++] = NAN;
        lx[n] = t[0] - tick, lz[n++] = t[1];
        lx[n] = t[0], lz[n++] = t[1];
        format_tick(s, sizeof s, k * p->zstep, p->zstep);
        if (side || k * p->zstep > z + 1e-9) /* perspective: 0 is the plate's corner */
            place_text(p, s, t[0] - tick - 4, H - t[1] - 0.5 * lh, 2, 0);
    }
    p->lines[p->nlines++] = (bac_render_line){.n = n, .x = lx, .z = lz,
                                              .rgb = {ink[0], ink[1], ink[2]}, .width_px = 1.5f,
                                              .over_rods = 1};
}

/* The band: the time and the view, then the caption's lines. */
static void band_text(bac_evolve_picture *p, double t, double plane_z)
{
    static const char *const what[3] = {"perspective view", "top view, looking down -z",
                                         "side view, looking along +y"};
    char first[256];
    int n = snprintf(first, sizeof first, "t = %.3f T   %s", t, what[p->o.view]);
    if (!p->wall)
        snprintf(first + n, sizeof first - (size_t)n, "; no wall: the grid at z = %.3g L_c",
                 plane_z);
    snprintf(p->band[0], sizeof p->band[0], "%s", first);
    for (int i = 0; i <= p->nband; i++)
        place_text(p, p->band[i], p->margin, p->margin + i * p->line_px, 0, 1);
}

/* The slice into s and the colour bar into its overlay: the scale's top
 * fixed at the first frame (0.6 x its peak), a triangle when faster. */
static bac_status add_slice(bac_evolve_picture *p, const bac_evolve_frame *f,
                            bac_render_scene3d *s, bac_err *err)
{
    bac_status st = compute_slice(p, f, s->slice_origin, s->slice_u, s->slice_v, err);
    if (st)
        return st;
    size_t n = (size_t)p->snu * p->snv;
    float peak = 0.0f;
    for (size_t q = 0; q < n; q++)
        peak = isfinite(p->speed[q]) && p->speed[q] > peak ? p->speed[q] : peak;
    if (!p->have_vmax) {
        p->vmax = peak > 0 ? 0.6f * peak : 1.0f;
        p->have_vmax = 1;
    }
    s->slice = p->speed;
    s->slice_nu = p->snu;
    s->slice_nv = p->snv;
    s->vmin = 0.0f;
    s->vmax = p->vmax;
    s->overlay.colorbar = 1;
    s->overlay.colorbar_label = "|u|\n(L_c/T)";
    s->overlay.colorbar_extend = peak > p->vmax;
    s->overlay.vmin = 0.0f;
    s->overlay.vmax = p->vmax;
    return BAC_OK;
}

/* The bodies, their paths, the tracers and the plate into s. */
static void add_bodies(bac_evolve_picture *p, const bac_evolve_frame *f, bac_render_scene3d *s,
                       bac_render_path3d *paths)
{
    s->nspheres = (int)f->nblobs;
    s->sphere_xyz = p->blobs;
    s->radius = f->blob_radius / f->length;
    s->sphere_rgb = p->rgb;
    s->npoints = (int)f->ntracers;
    s->point_xyz = f->tracer;
    s->point_px = fmax(2.0, bac_render_height(p->r) / 300.0);
    for (int c = 0; c < 3; c++)
        s->point_rgb[c] = 0.97f;
    s->plane = p->wall ? BAC_PLANE_WALL : BAC_PLANE_GRID;
    bac_evolve_picture_plate(p, s->plane_box, &s->plane_z);
    int n = 0, shadows = p->o.view == BAC_EVOLVE_VIEW_PERSPECTIVE;
    for (size_t b = 0; b < f->nbodies && shadows; b++) {
        /* where the height does not show: each path's shadow on the plane
         * (dark) and a line down from the centre, drawn first */
        const float *c = path_rgb[b % NPALETTE];
        for (size_t k = 0; k < p->nframes; k++) {
            memcpy(p->shadow[b] + 3 * k, p->path[b] + 3 * k, 2 * sizeof(double));
            p->shadow[b][3 * k + 2] = s->plane_z;
        }
        memcpy(p->drop[b], f->pose[b].x, 3 * sizeof(double));
        memcpy(p->drop[b] + 3, f->pose[b].x, 2 * sizeof(double));
        p->drop[b][5] = s->plane_z;
        paths[n++] = (bac_render_path3d){.n = (int)p->nframes, .xyz = p->shadow[b],
                                         .rgb = {0.45f * c[0], 0.45f * c[1], 0.45f * c[2]},
                                         .width_px = 1.5f};
        paths[n++] = (bac_render_path3d){.n = 2, .xyz = p->drop[b],
                                         .rgb = {c[0], c[1], c[2]}, .width_px = 1.0f};
    }
    for (size_t b = 0; b < f->nbodies; b++) {
        const float *c = path_rgb[b % NPALETTE];
        paths[n++] = (bac_render_path3d){.n = (int)p->nframes, .xyz = p->path[b],
                                         .rgb = {c[0], c[1], c[2]}, .width_px = 2.0f};
    }
    s->npaths = n;
    s->paths = paths;
    s->grid_step = p->step;
    s->slab = p->slab;
}

bac_status bac_evolve_picture_draw(bac_evolve_picture *p, const bac_evolve_frame *f,
                                   bac_err *err)
{
    if (!p || !f || f->nblobs == 0 || f->nbodies == 0 || !f->pos || !f->pose ||
        !(f->length > 0))
        return bac_fail(err, BAC_EINPUT, "render: a frame without bodies or blobs");
    bac_status st = p->fitted ? BAC_OK : fit_stage(p, f, err);
    if (!st)
        st = take_frame(p, f, err);
    if (st)
        return st;
    follow(p, f);
    bac_render_scene3d s;
    memset(&s, 0, sizeof s);
    s.cam = p->cam;
    memcpy(s.background, background, sizeof background);
    bac_render_path3d paths[3 * BAC_EVOLVE_BODIES_MAX];
    add_bodies(p, f, &s, paths);
    if (p->o.slice && (st = add_slice(p, f, &s, err)))
        return st;
    p->ntx = 0;
    p->nlines = 0;
    band_text(p, f->t, s.plane_z);
    for (int titles = 1; titles >= 0; titles--) { /* the titles, then the numbers */
        if (p->o.view != BAC_EVOLVE_VIEW_TOP) /* its 0 before the plate's corner number */
            z_ruler(p, s.plane_box, s.plane_z, titles);
        x_labels(p, s.plane_box, s.plane_z, titles);
        if (p->o.view != BAC_EVOLVE_VIEW_SIDE)
            y_labels(p, s.plane_box, s.plane_z, titles);
    }
    s.overlay.ntexts = p->ntx;
    s.overlay.texts = p->tx;
    s.overlay.nlines = p->nlines;
    s.overlay.lines = p->lines;
    return bac_view3d_draw(p->v3, &s, err);
}
