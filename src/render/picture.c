/*
 * picture.c: one picture of a scene, see picture.h. The view is fixed for
 * the scene (it holds every rod over its span, bac_picture_fit) and follows
 * the centre of mass; the text's layout (the band's lines, the colour
 * bar's column) is made once per picture (panel_layout), before the fit,
 * which keeps the rods out of it; the speed scale is the period's, from a
 * coarse pass before the first frame (bac_picture_color_range).
 */
#include "render/picture.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/bac_clock.h"
#include "model/body.h"
#include "flow/flow.h"
#include "period/instant.h"
#include "model/sliding.h"
#include "kinds/sliding_table.h"
#include "flow/streamlines.h"
#include "io/output.h"
#include "io/vtk.h"

/* One panel: the scene, its period, a renderer of the panel's size. */
struct bac_picture {
    bac_scene scene;
    bac_period period;
    bac_renderer *r;
    double half_w, half_h; /* view half extents, L_c */
    double off_x, off_z;   /* the view's centre from the centre of mass, L_c (a held
                              body's: the middle of what its rods sweep) */
    double off_px_x, off_px_z; /* and in pixels (a free body's: the rods in the part
                                  of the frame the text leaves) */
    bac_picture_view view; /* what a held body's view frames */
    int held;              /* the colony anchored above the wall: side view, the
                              wall at z = 0, no path or arrows */
    int color_by_force;    /* rods coloured by their interface's sliding force */
    const double *mask;    /* the mean flow's masked stadiums: x0, x1, z, radius
                              each (L_c), nmask of them; drawn by draw_scene */
    int nmask;
    double color_max;      /* the speed scale's top, L_c/T; 0: not known yet */
    int color_set;         /* color_max given (bac_picture_set_color_max) */
    double last_vmax;      /* the scale of the last draw */
    /* The text: a panel label, the scene's parameters (lines fitted to
     * the width), the upper band they take and the colour bar's column. */
    char label[96];
    char params[4][192];
    int nparams;
    int band_px, bar_px, text_px, line_px;
    int no_text; /* a frame too small for text: the colour bar alone */
    double units_lc;  /* L_c in metres: the scale bar in micrometres; 0: in L_c */
    int color_log;    /* the speed on a log scale, four decades */
    double last_vmin; /* the scale's bottom of the last draw (log: its lowest decade) */
    int vtk_nx, vtk_nz; /* the VTK files' node grid; 0: the frame's */
};
typedef bac_picture panel;

/* The margin text keeps from the frame's edges, pixels. */
static int text_margin(const panel *pn)
{
    int W = bac_render_width(pn->r);
    return W / 60 < 6 ? 6 : W / 60;
}

/* The first line of the upper band: the panel's label and the time (the
 * widest time the format gives). */
static void first_line(const panel *pn, const char *time, char *buf, size_t cap)
{
    snprintf(buf, cap, "%s%s%s", pn->label, pn->label[0] ? "    " : "", time);
}

/* Lines of parameters the band always keeps room for. */
#define BAND_PARAM_LINES 2

/* The scene's parameters, one line, split at ", " into lines that fit
 * the width left of the colour bar's column; the band they and the first
 * line take. */
static void panel_layout(panel *pn)
{
    const bac_scene *sc = &pn->scene;
    char all[512], wf[160], ar[32], nl[32], al[32], gap[32];
    /* the numbers a person set, in their shortest exact form (scene.h) */
    bac_format_double(ar, bac_rods_of(sc)->aspect);
    bac_format_double(nl, sc->nlambda);
    bac_format_double(al, bac_sliding_of(sc)->amplitude);
    bac_format_double(gap, bac_scene_get(sc, "wall-gap"));
    const bac_sliding_data *data = bac_scene_sliding_data(sc);
    int n = data ? snprintf(all, sizeof all, "N = %d, L_r/h = %s, sliding data %s", sc->nrods,
                            ar, data->source)
                 : snprintf(all, sizeof all, "N = %d, L_r/h = %s, N_lambda = %s, alpha = %s",
                            sc->nrods, ar, nl, al);
    if (!data && !bac_waveform_is_sine(bac_scene_waveform(sc))) {
        bac_waveform_format(bac_scene_waveform(sc), wf, sizeof wf);
        n += snprintf(all + n, sizeof all - (size_t)n, ", waveform %s", wf);
    }
    if (sc->wall)
        snprintf(all + n, sizeof all - (size_t)n, ", anchored, gap %s h", gap);
    pn->text_px = bac_render_text_px(pn->r);
    /* the column holds the force's key too (--color-by force), whether
     * drawn or not: the view is the same with it and without */
    pn->bar_px = bac_render_colorbar_key_column(pn->r, BAC_PICTURE_SPEED_LABEL,
                                                BAC_PICTURE_FORCE_LABEL);
    int W = bac_render_width(pn->r), m = text_margin(pn), avail = W - pn->bar_px - 2 * m;
    int w, h;
    bac_render_text_size(pn->r, pn->text_px, "Ag", &w, &pn->line_px);
    pn->line_px += 2; /* the boxes' halos apart */
    /* greedy: as many ", "-separated items on a line as fit */
    pn->nparams = 0;
    const char *p = all;
    while (*p && pn->nparams < 4) {
        char *line = pn->params[pn->nparams++];
        line[0] = '\0';
        size_t used = 0;
        for (;;) {
            const char *q = strstr(p, ", ");
            size_t l = q ? (size_t)(q - p) : strlen(p);
            char trial[192];
            snprintf(trial, sizeof trial, "%s%s%.*s", line, used ? ", " : "", (int)l, p);
            bac_render_text_size(pn->r, pn->text_px, trial, &w, &h);
            if (used && w > avail)
                break; /* the item starts the next line */
            snprintf(line, 192, "%s", trial);
            used++;
            p += l;
            if (!q) {
                break;
            }
            p += 2;
        }
    }
    /* the band kept free: the first line and BAND_PARAM_LINES lines of
     * parameters, or more if they take more: a caption that fits never
     * changes the zoom */
    int lines = 1 + (pn->nparams > BAND_PARAM_LINES ? pn->nparams : BAND_PARAM_LINES);
    pn->band_px = m + lines * pn->line_px + m / 2;
    /* A frame too small for legible text (the column over a quarter of the
     * width or the band over a fifth of the height; a thumbnail, 96 x 64):
     * no text, the colour bar's ticks alone in its 7% column, as before. */
    int H = bac_render_height(pn->r);
    pn->no_text = pn->bar_px > W / 4 || pn->band_px > H / 5;
    if (pn->no_text) {
        double bw = fmax(8, W / 40.0), bm = fmax(6, W / 60.0);
        pn->bar_px = (int)ceil(bm + 1.6 * bw) + 1;
        pn->band_px = 0;
        pn->nparams = 0;
    }
}

static bac_status panel_init(panel *pn, const bac_scene *scene, int w, int h,
                             const char *shaders, const char *cmap, bac_err *err)
{
    memset(pn, 0, sizeof *pn);
    pn->scene = *scene;
    bac_status st = bac_scene_require(scene, BAC_KIND_RODS, "render", err);
    if (st)
        return st;
    st = bac_period_compute(scene, NULL, &pn->period, err);
    if (st)
        return st;
    pn->held = pn->period.held;
    if ((st = bac_render_open(&pn->r, w, h, shaders, cmap, err)))
        return st;
    panel_layout(pn);
    return bac_picture_fit(pn, 1.0, err);
}

/* The view: margins as fractions of the frame (picture.h). */
#define VIEW_MARGIN 0.04
#define VIEW_MAX_INSTANTS 4096

/* The fractions of the width the colour bar's column takes and of the
 * height the text band takes (at least the margin). */
static double bar_frac(const panel *pn) { return (double)pn->bar_px / bac_render_width(pn->r); }
static double band_frac(const panel *pn)
{
    return fmax(VIEW_MARGIN, (double)pn->band_px / bac_render_height(pn->r));
}

/* The part of the frame the rods may take, pixels (columns x0..x1, rows
 * y0..y1 from the top): inside the 4% margins, left of the colour bar's
 * column, below the text's band and above `bottom` pixels (the scale
 * bar's box, or the wall's strip). */
static void free_area(const panel *pn, double bottom, double *x0, double *x1, double *y0,
                      double *y1)
{
    int W = bac_render_width(pn->r), H = bac_render_height(pn->r);
    double mw = VIEW_MARGIN * W, mh = VIEW_MARGIN * H;
    *x0 = mw;
    *x1 = W - pn->bar_px - mw;
    *y0 = fmax(mh, pn->band_px);
    *y1 = H - fmax(mh, bottom);
}

/* The height of the scale bar's box at the lower left, pixels (none in a
 * frame without text). */
static double scalebar_rows(const panel *pn)
{
    int w, h;
    if (pn->no_text)
        return 0.0;
    bac_render_scalebar_box(pn->r, "0.5 L_c", &w, &h);
    return h;
}

/* A free body's view: the box of half extents ex, ez (L_c) about the
 * centre of mass, as large as the frame's free part holds and centred in
 * it (the view's centre off the centre of mass by pixels, so that a
 * wider view, bac_picture_set_half_width, keeps it there). Up and down the
 * text's band is kept free on both sides (the colony's arrows reach out
 * of its box, and stay clear of the text so). */
static void place_free(panel *pn, double ex, double ez)
{
    int W = bac_render_width(pn->r), H = bac_render_height(pn->r);
    double x0, x1, y0, y1;
    free_area(pn, scalebar_rows(pn), &x0, &x1, &y0, &y1);
    y1 = H - fmax(y0, H - y1);
    double px = fmax(2.0 * ex / (x1 - x0), 2.0 * ez / (y1 - y0)); /* L_c a pixel */
    pn->half_w = 0.5 * W * px;
    pn->half_h = 0.5 * H * px;
    pn->off_x = pn->off_z = 0.0;
    pn->off_px_x = 0.5 * W - 0.5 * (x0 + x1);
    pn->off_px_z = 0.5 * (y0 + y1) - 0.5 * H;
}

/* What a held body's rods sweep over the period, L_c: x from *lo to *hi
 * (their ends and radius), z from 0 (the wall) to *top (the top rod's
 * surface); 64 instants. */
static void held_sweep(const panel *pn, bac_body *col, double *xr, double *lo, double *hi,
                       double *top)
{
    const int N = pn->scene.nrods;
    const double L = bac_body_length(col), half = 0.5 * bac_rods_of(&pn->scene)->aspect;
    *lo = INFINITY;
    *hi = -INFINITY;
    for (int k = 0; k < 64; k++) {
        bac_body_rods(col, k / 64.0, xr, NULL);
        for (int n = 0; n < N; n++) {
            *lo = fmin(*lo, (xr[n] - half - 0.5) / L);
            *hi = fmax(*hi, (xr[n] + half + 0.5) / L);
        }
    }
    *top = (col->rod_z0 + (N - 1) + 0.5) / L;
}

/* A held body's view of the colony (BAC_PICTURE_VIEW_COLONY): fixed, the
 * lab frame; what the rods sweep over the period as large as the frame's
 * free part holds, the wall at the top of a strip at the bottom as tall as
 * the scale bar's box (which it holds), the sweep centred across. */
static void fit_held_colony(panel *pn, bac_body *col, double *xr)
{
    int W = bac_render_width(pn->r), H = bac_render_height(pn->r);
    double lo, hi, top, x0, x1, y0, y1;
    held_sweep(pn, col, xr, &lo, &hi, &top);
    double strip = fmax(VIEW_MARGIN * H, scalebar_rows(pn));
    free_area(pn, strip, &x0, &x1, &y0, &y1);
    double px = fmax((hi - lo) / (x1 - x0), top / (y1 - y0)); /* L_c a pixel */
    pn->half_w = 0.5 * W * px;
    pn->half_h = 0.5 * H * px;
    pn->off_px_x = pn->off_px_z = 0.0;
    pn->off_x = 0.5 * (lo + hi) + (0.5 * W - 0.5 * (x0 + x1)) * px;
    pn->off_z = -strip * px + pn->half_h; /* the wall at `strip` pixels up */
}

void bac_picture_set_view(bac_picture *p, bac_picture_view view) { p->view = view; }

/* A held body's view (the anchored colony) of the flow
 * (BAC_PICTURE_VIEW_FLOW): fixed, the lab frame; what
 * the rods sweep over the period, with a fifth of its height of fluid
 * above and on each side, and the wall's strip below z = 0. */
static void fit_held(bac_picture *pn, bac_body *col, double *xr)
{
    double lo, hi, hgt;
    held_sweep(pn, col, xr, &lo, &hi, &hgt);
    double w = hi - lo, pad = 0.2 * fmax(w, hgt);
    double z0 = -0.06 * (hgt + 2 * pad), z1 = hgt + pad; /* the wall strip below 0 */
    double aspect = (double)bac_render_width(pn->r) / bac_render_height(pn->r);
    /* x: clear of the colour bar's column (both sides, centred); z: the
     * top rod below the text band */
    double hw = fmax((0.5 * w + pad) / (1.0 - 2.0 * (bar_frac(pn) + VIEW_MARGIN)),
                     0.5 * (z1 - z0) * aspect);
    hw = fmax(hw, 0.5 * aspect * (hgt - z0) / (1.0 - band_frac(pn)));
    pn->half_w = hw;
    pn->half_h = hw / aspect;
    pn->off_x = 0.5 * (lo + hi);
    pn->off_z = z0 + pn->half_h; /* the wall strip at the bottom of the frame */
}

bac_status bac_picture_fit(bac_picture *pn, double t_end, bac_err *err)
{
    const bac_scene *scene = &pn->scene;
    const bac_period *p = &pn->period;
    bac_body col;
    bac_status st;
    if ((st = bac_body_init(&col, scene, err)))
        return st;
    const int N = scene->nrods;
    double *xr = malloc((size_t)N * sizeof *xr);
    if (!xr) {
        bac_body_free(&col);
        return bac_fail(err, BAC_ENOMEM, "render: out of memory");
    }
    if (pn->held) {
        if (pn->view == BAC_PICTURE_VIEW_FLOW)
            fit_held(pn, &col, xr);
        else
            fit_held_colony(pn, &col, xr);
        free(xr);
        bac_body_free(&col);
        return BAC_OK;
    }
    const double L = bac_body_length(&col), half = 0.5 * bac_rods_of(scene)->aspect;
    if (!(t_end >= 1.0))
        t_end = 1.0;
    long m = (long)ceil(64.0 * t_end);
    if (m > VIEW_MAX_INSTANTS)
        m = VIEW_MAX_INSTANTS;
    double ex = 0.0, ez = 0.0; /* half extents of what the rods cover, h */
    for (long i = 0; i <= m; i++) {
        double t = t_end * (double)i / (double)m, th = bac_instant_theta(p, t);
        double c = cos(th), sn = sin(th);
        bac_body_rods(&col, t - floor(t), xr, NULL);
        /* a rod's ends (axis (c, -sn)) and its radius 1/2 all round */
        double rx = half * fabs(c) + 0.5, rz = half * fabs(sn) + 0.5;
        for (int n = 0; n < N; n++) {
            double bx = xr[n], bz = n - 0.5 * (N - 1);
            ex = fmax(ex, fabs(c * bx + sn * bz) + rx);
            ez = fmax(ez, fabs(-sn * bx + c * bz) + rz);
        }
    }
    free(xr);
    bac_body_free(&col);
    place_free(pn, ex / L, ez / L);
    return BAC_OK;
}

double bac_picture_half_width(const bac_picture *p) { return p->half_w; }

void bac_picture_set_half_width(bac_picture *p, double half_w)
{
    double aspect = p->half_w / p->half_h;
    p->half_w = half_w;
    p->half_h = half_w / aspect;
}

static void panel_free(panel *pn)
{
    bac_render_free(pn->r);
    bac_period_free(&pn->period);
}

/* Steps of the centre of mass's trajectory (TRAJ_STEPS + 1 points). */
#define TRAJ_STEPS 200

/* A turn of the plane (the chronophotograph's: the lab frame turned so
 * that the net displacement points right): c, s the cosine and sine of
 * the angle turned through. */
typedef struct {
    double c, s;
} mean_frame;

/* (x, z) turned by m: [[c, -s], [s, c]] applied. */
static void to_mean(const mean_frame *m, double x, double z, double *ox, double *oz)
{
    *ox = m->c * x - m->s * z;
    *oz = m->s * x + m->c * z;
}

/* The trajectory of the centre of mass from 0 to t (in T), in the lab
 * frame: x in traj[0..TRAJ_STEPS], z after it. */
static void com_trajectory(const bac_period *p, double t, double *traj)
{
    double ts[TRAJ_STEPS + 1];
    for (int i = 0; i <= TRAJ_STEPS; i++)
        ts[i] = t * i / TRAJ_STEPS;
    if (bac_instant_com_path(p, TRAJ_STEPS + 1, ts, traj, traj + TRAJ_STEPS + 1, NULL))
        for (int i = 0; i <= TRAJ_STEPS; i++)
            bac_instant_com(p, ts[i], &traj[i], &traj[TRAJ_STEPS + 1 + i]);
}

/* The trajectory as drawn: red, over the rods (it lies inside the colony). */
static bac_render_line trajectory_line(const double *traj)
{
    return (bac_render_line){.n = TRAJ_STEPS + 1, .x = traj, .z = traj + TRAJ_STEPS + 1,
                             .rgb = {0.9f, 0.1f, 0.1f}, .width_px = 2.5f, .over_rods = 1};
}

/* Rods coloured by the sliding force S_n,x of the interface above them
 * (rod n by interface n, between rods n and n+1; the top rod, which has
 * none, by its lower one's reaction -S_{N-1},x), interpolated in time from
 * the period's samples: blue (pushed towards -e'_x) through the base
 * colour to red, one scale for the whole period (+-S_max), so frames
 * compare. NULL where the period has no forces. */
/* The force's colours: -S_max, 0 (the rods' own), +S_max; its key. */
static const float force_key_rgb[9] = {0.15f, 0.35f, 0.95f, BAC_RENDER_ROD_R, BAC_RENDER_ROD_G,
                                       BAC_RENDER_ROD_B, 0.95f, 0.2f, 0.15f};

static const float *force_colours(const panel *pn, double t, float *rgb)
{
    const bac_period *p = &pn->period;
    if (!p->forces || !(p->S_max > 0.0))
        return NULL;
    const int N = pn->scene.nrods, I = N - 1, K = p->samples;
    double col[K];
    const float *neg = force_key_rgb, *pos = force_key_rgb + 6, *base = force_key_rgb + 3;
    for (int n = 0; n < N; n++) {
        int i = n < I ? n : I - 1;
        for (int k = 0; k < K; k++)
            col[k] = p->S_x[(size_t)k * I + i];
        double s = bac_trig_interp(K, col, t - floor(t)) / p->S_max * (n < I ? 1.0 : -1.0);
        s = s > 1.0 ? 1.0 : s < -1.0 ? -1.0 : s;
        const float *end = s < 0 ? neg : pos;
        float w = (float)fabs(s);
        for (int c = 0; c < 3; c++)
            rgb[3 * n + c] = (1.0f - w) * base[c] + w * end[c];
    }
    return rgb;
}

/* (The band's text says what the colours mean: laid out again, before
 * bac_picture_fit.) */
void bac_picture_set_color_by_force(bac_picture *p, int on)
{
    p->color_by_force = on;
    panel_layout(p);
}

/* The upper end of one frame's speed colour range: 0.6 of its peak (the
 * field near the rods is large; the peak itself would leave the rest
 * dark). */
static float speed_range(const float *speed, int n)
{
    float vmax = 0.0f;
    for (int i = 0; i < n; i++)
        if (isfinite(speed[i]) && speed[i] > vmax)
            vmax = speed[i];
    return vmax > 0 ? 0.6f * vmax : 1.0f;
}

/* The two arrows (tail x, z, vector dx, dz each): the velocity at the centre
 * of mass, and the rotation at the last rod. */
static void panel_arrows(const panel *pn, const bac_instant *in, double arrows[8])
{
    /* lengths from the view's shorter half extent (a tall frame's height
     * would draw them out of the colony's box, into the text) */
    const double hs = fmin(pn->half_w, pn->half_h);
    double sc = 0.25 * hs / fmax(hypot(in->U[0], in->U[1]), 1e-12);
    double vlen = hypot(in->U[0], in->U[1]) * sc;
    if (vlen > 0.5 * hs)
        sc *= 0.5 * hs / vlen;
    int last = in->nrods - 1;
    double ex = -in->rod_az[last], ez = in->rod_ax[last]; /* across the rods (e'_z) */
    double tipx = in->rod_x[last] + 0.1 * ex, tipz = in->rod_z[last] + 0.1 * ez;
    /* rotation arrow: along the leading rod, its length the rate relative to
     * the period's peak (a full-length arrow at Omega_max) */
    double om = in->Omega / fmax(pn->period.Omega_max, 1e-12) * 0.35 * hs;
    double a[8] = {in->com_x, in->com_z, in->U[0] * sc, in->U[1] * sc, tipx, tipz,
                   om * in->rod_ax[last], om * in->rod_az[last]};
    memcpy(arrows, a, sizeof a);
}

/* A held body's wall: a dark grey strip below z = 0 over whatever the
 * flow drew there (the field's last row blends across it; streamlines
 * end on it), the line z = 0 and hatching, grey. The strip is bands of at
 * most WALL_BAND_PX pixels (a line's width is limited), WALL_BANDS at most
 * (a strip 8192 px deep). */
#define WALL_HATCH 24
#define WALL_BAND_PX 400.0
#define WALL_BANDS 21
#define WALL_LINES (WALL_HATCH + 2 + WALL_BANDS)
#define WALL_DOUBLES (4 * (WALL_HATCH + 2 + WALL_BANDS))
static int wall_fill(const panel *pn, double x0, double x1, double z0, double *buf,
                     bac_render_line *lines)
{
    double px = (x1 - x0) / bac_render_width(pn->r), depth = -z0 + 2.0 * px;
    int nb = (int)ceil(depth / px / WALL_BAND_PX);
    nb = nb < 1 ? 1 : nb > WALL_BANDS ? WALL_BANDS : nb;
    double t = depth / nb;
    for (int i = 0; i < nb; i++) {
        double *q = buf + 4 * i;
        q[0] = x0 - 2.0 * px;
        q[1] = x1 + 2.0 * px;
        q[2] = q[3] = -(i + 0.5) * t;
        lines[i] = (bac_render_line){.n = 2, .x = q, .z = q + 2, .rgb = {0.3f, 0.3f, 0.3f},
                                     .width_px = (float)(t / px + 1.0), .over_rods = 0};
    }
    return nb;
}

static int wall_lines(const panel *pn, double x0, double x1, double z0, double *buf,
                      bac_render_line *lines)
{
    const float grey[3] = {0.72f, 0.72f, 0.72f};
    int nb = wall_fill(pn, x0, x1, z0, buf + 4 + 4 * (WALL_HATCH + 1), lines);
    lines += nb;
    buf[0] = x0;
    buf[1] = x1;
    buf[2] = buf[3] = 0.0;
    lines[0] = (bac_render_line){.n = 2, .x = buf, .z = buf + 2, .rgb = {grey[0], grey[1], grey[2]},
                                 .width_px = 4.0f, .over_rods = 0};
    double d = (x1 - x0) / WALL_HATCH, depth = fmin(-z0, d);
    (void)pn;
    for (int i = 0; i <= WALL_HATCH; i++) {
        double *q = buf + 4 + 4 * i;
        q[0] = x0 + i * d - depth;
        q[1] = x0 + i * d;
        q[2] = -depth;
        q[3] = 0.0;
        lines[1 + i] = (bac_render_line){.n = 2, .x = q, .z = q + 2,
                                         .rgb = {grey[0], grey[1], grey[2]},
                                         .width_px = 1.5f, .over_rods = 0};
    }
    return nb + WALL_HATCH + 2;
}

/* The view of the panel around the instant's centre of mass. */
static void panel_view(const panel *pn, const bac_instant *in, double v[4])
{
    double px = 2.0 * pn->half_w / bac_render_width(pn->r);
    double cx = in->com_x + pn->off_x + pn->off_px_x * px;
    double cz = in->com_z + pn->off_z + pn->off_px_z * px;
    v[0] = cx - pn->half_w;
    v[1] = cx + pn->half_w;
    v[2] = cz - pn->half_h;
    v[3] = cz + pn->half_h;
}

/* No fluid below a wall: nodes there are still and drawn as the low end. */
static void mask_wall(bac_field *f)
{
    for (int j = 0; j < f->nz; j++) {
        if (f->z0 + j * f->dz >= 0.0)
            continue;
        for (int i = 0; i < f->nx; i++) {
            size_t q = (size_t)j * f->nx + i;
            f->ux[q] = f->uz[q] = 0.0f;
            f->speed[q] = NAN;
        }
    }
}

/* A scale bar's length: 1, 2 or 5 times a power of ten, at most a fifth
 * of the view's width (L_c). */
static double scale_length(double width)
{
    double x = 0.2 * width, p = pow(10.0, floor(log10(x)));
    return x >= 5 * p ? 5 * p : x >= 2 * p ? 2 * p : p;
}

/* Does the field go above vmax anywhere (the colour bar's top clips)? */
static int faster_than(const bac_field *f, double vmax)
{
    for (size_t q = 0; q < (size_t)f->nx * f->nz; q++)
        if (isfinite(f->speed[q]) && f->speed[q] > vmax)
            return 1;
    return 0;
}

/* A streamline's sharp turns (more than KINK_DEG between two steps: near
 * an eddy's centre the direction of a slow flow turns within a step, and
 * the line hooks) cut off: the shorter side of each is dropped (its
 * points set non-finite, which the renderer skips). */
#define KINK_DEG 50.0
static void unkink(bac_polyline *pl)
{
    const double cmin = cos(KINK_DEG * M_PI / 180.0);
    for (int i = 1; i + 1 < pl->n; i++) {
        double ax = pl->x[i] - pl->x[i - 1], az = pl->z[i] - pl->z[i - 1];
        double bx = pl->x[i + 1] - pl->x[i], bz = pl->z[i + 1] - pl->z[i];
        double la = hypot(ax, az), lb = hypot(bx, bz);
        if (!(la > 0 && lb > 0) || (ax * bx + az * bz) / (la * lb) >= cmin)
            continue;
        int from = i < pl->n / 2 ? 0 : i + 1, to = i < pl->n / 2 ? i : pl->n;
        for (int k = from; k < to; k++)
            pl->x[k] = pl->z[k] = NAN;
    }
}

/* The mean flow's masked region (pn->mask: each rod's stadium from its
 * leftmost to its rightmost place), flat grey over the field and the
 * streamlines, under the rods: a thick segment each, its ends out by the
 * radius (a rectangle, so it covers the stadium). buf: 4 doubles a
 * stadium. */
static int mask_lines(const panel *pn, const double v[4], double *buf, bac_render_line *lines)
{
    double px = (v[1] - v[0]) / bac_render_width(pn->r);
    for (int i = 0; i < pn->nmask; i++) {
        const double *m = pn->mask + 4 * i;
        double *q = buf + 4 * i;
        q[0] = m[0] - m[3];
        q[1] = m[1] + m[3];
        q[2] = q[3] = m[2];
        lines[i] = (bac_render_line){.n = 2, .x = q, .z = q + 2, .rgb = {0.6f, 0.6f, 0.6f},
                                     .width_px = (float)fmin(1000.0, 2.0 * m[3] / px + 1.0)};
    }
    return pn->nmask;
}

/* The scale bar for a view `width` L_c wide: its length (L_c) and label,
 * a 1-2-5 length of L_c, or of micrometres with units set
 * (bac_picture_set_units). */
static double scale_bar(const panel *pn, double width, char *label, size_t cap)
{
    if (pn->units_lc > 0) {
        double um = pn->units_lc * 1e6, len = scale_length(width * um);
        snprintf(label, cap, "%g um", len);
        return len / um;
    }
    double len = scale_length(width);
    snprintf(label, cap, "%g L_c", len);
    return len;
}

/* The speed on the log scale (bac_picture_set_color_log): log10 of the
 * n speeds into lg (0 and non-finite: NaN, drawn as the low end), the
 * scene's range the four decades below the first decade at or above top
 * (L_c/T), so its five ticks are decades, written into words. */
static void log_scale(panel *pn, const float *speed, int n, double top, float *lg,
                      bac_render_scene *rs, char (*words)[16], const char **ticks)
{
    int b = (int)ceil(log10(top > 0 ? top : 1.0) - 1e-9), a = b - 4;
    for (int i = 0; i < n; i++)
        lg[i] = isfinite(speed[i]) && speed[i] > 0 ? log10f(speed[i]) : NAN;
    rs->field = lg;
    rs->vmin = (float)a;
    rs->vmax = (float)b;
    for (int t = 0; t <= 4; t++) {
        int k = a + t;
        if (k >= -4 && k <= 4)
            snprintf(words[t], 16, "%g", pow(10.0, k));
        else
            snprintf(words[t], 16, "1e%d", k);
        ticks[t] = words[t];
    }
    rs->colorbar_ticks = ticks;
    if (rs->colorbar_label)
        rs->colorbar_label = BAC_PICTURE_SPEED_LOG_LABEL;
    pn->last_vmin = pow(10.0, a);
    pn->last_vmax = pow(10.0, b);
}

/* The upper band's strings (the label and the time, then the
 * parameters), left-aligned in the upper left corner; *n of them. */
static void band_texts(const panel *pn, const char *first, bac_render_text *tx, int *n)
{
    int m = text_margin(pn);
    tx[0] = (bac_render_text){.text = first, .x = m, .y = m};
    for (int i = 0; i < pn->nparams; i++)
        tx[1 + i] = (bac_render_text){.text = pn->params[i], .x = m,
                                      .y = m + (1 + i) * pn->line_px};
    *n = 1 + pn->nparams;
}

/* Draw the field f with its streamlines, the instant's rods and, for a
 * free colony, the path since t = 0 and the two arrows; for a held one the
 * wall; the speed scale 0..vmax; the text: time (when) or `caption`. */
/* The scene's lines: white streamlines under the rods, each with its
 * arrowhead, then the trajectory from t = 0 and the velocity arrows (a
 * free body), or the wall and the mean flow's mask (a held one), into
 * lines (traj: their points); their count. */
static int scene_lines(panel *pn, const bac_instant *in, double t, const double v[4],
                       bac_streamlines *sl, double *traj, bac_render_line *lines,
                       double arrows[8], int *narrows)
{
    float head = (float)fmax(7.0, 0.5 * pn->text_px);
    for (int i = 0; i < sl->count; i++) {
        unkink(&sl->lines[i]);
        lines[i] = (bac_render_line){.n = sl->lines[i].n, .x = sl->lines[i].x,
                                     .z = sl->lines[i].z, .rgb = {1.0f, 1.0f, 1.0f},
                                     .width_px = 1.2f, .over_rods = 0, .head_px = head};
    }
    int nl = sl->count;
    *narrows = 0;
    if (pn->held) {
        nl += mask_lines(pn, v, traj + WALL_DOUBLES, lines + nl);
        nl += wall_lines(pn, v[0], v[1], v[2], traj, lines + nl);
    } else {
        com_trajectory(&pn->period, t, traj);
        lines[nl++] = trajectory_line(traj);
        panel_arrows(pn, in, arrows);
        *narrows = 2;
    }
    return nl;
}

static bac_status draw_scene(panel *pn, const bac_field *f, const bac_instant *in, double t,
                             const double v[4], double vmax, const char *caption,
                             bac_err *err)
{
    int nx = f->nx, nz = f->nz;
    bac_streamlines sl = {0, NULL};
    double *traj = NULL;
    bac_render_line *lines = NULL;
    double dsep = (v[1] - v[0]) / 28.0;
    bac_status st = bac_streamlines_compute(f, dsep, 0.5, dsep / 4.0, 400, &sl, err);
    if (st)
        return st;
    size_t ntraj = pn->held ? WALL_DOUBLES + 4 * (size_t)pn->nmask
                            : 2 * (size_t)(TRAJ_STEPS + 1);
    traj = malloc(ntraj * sizeof *traj);
    lines = malloc((size_t)(sl.count + WALL_LINES + pn->nmask) * sizeof *lines);
    if (!traj || !lines) {
        st = bac_fail(err, BAC_ENOMEM, "render: out of memory");
        goto done;
    }
    int narrows = 0;
    double arrows[8];
    int nl = scene_lines(pn, in, t, v, &sl, traj, lines, arrows, &narrows);
    float argb[6] = {0.2f, 0.9f, 0.3f, 1.0f, 0.6f, 0.1f};
    float rod_rgb[3 * 1000];
    const float *rgb = pn->color_by_force ? force_colours(pn, t, rod_rgb) : NULL;
    char time[64], first[192], bar[48];
    if (caption)
        snprintf(time, sizeof time, "%s", caption);
    else
        snprintf(time, sizeof time, "t = %.3f T", t);
    first_line(pn, time, first, sizeof first);
    bac_render_text tx[8];
    int ntx;
    band_texts(pn, first, tx, &ntx);
    double sb = scale_bar(pn, v[1] - v[0], bar, sizeof bar);
    pn->last_vmax = vmax;
    bac_render_key key = {.ncolors = 3, .rgb = force_key_rgb, .vmin = -pn->period.S_max,
                          .vmax = pn->period.S_max, .label = BAC_PICTURE_FORCE_LABEL};
    pn->last_vmin = 0.0;
    bac_render_scene rs = {
        .x0 = v[0], .x1 = v[1], .z0 = v[2], .z1 = v[3],
        .field_nx = nx, .field_nz = nz, .field = f->speed, .vmin = 0.0f,
        .vmax = (float)vmax,
        .nrods = in->nrods, .rod_x = in->rod_x, .rod_z = in->rod_z, .rod_ax = in->rod_ax,
        .rod_az = in->rod_az, .rod_length = in->rod_length, .rod_radius = in->rod_radius,
        .rod_rgb = rgb, .nlines = nl, .lines = lines,
        .narrows = narrows, .arrow_xz = arrows, .arrow_rgb = argb,
        .colorbar = 1, .colorbar_label = BAC_PICTURE_SPEED_LABEL,
        .colorbar_extend = faster_than(f, vmax), .rod_key = rgb ? &key : NULL,
        .scalebar = sb, .scalebar_label = bar, .ntexts = ntx, .texts = tx,
    };
    if (pn->no_text) {
        rs.colorbar = 2; /* the bar and its ticks, no values */
        rs.colorbar_label = NULL;
        rs.scalebar = 0.0;
        rs.ntexts = 0;
    }
    /* the log scale: its top the period's peak (the linear scale's 0.6 of
     * it) or the one given */
    char words[5][16];
    const char *ticks[5];
    float *lg = pn->color_log ? malloc((size_t)nx * nz * sizeof *lg) : NULL;
    if (pn->color_log && !lg) {
        st = bac_fail(err, BAC_ENOMEM, "render: out of memory");
        goto done;
    }
    if (lg)
        log_scale(pn, f->speed, nx * nz, pn->color_set ? vmax : vmax / 0.6, lg, &rs, words,
                  ticks);
    st = bac_render_draw(pn->r, &rs, err);
    free(lg);
done:
    free(traj);
    free(lines);
    bac_streamlines_free(&sl);
    return st;
}

/* The field's node grid for a frame of the panel's size. */
static void field_size(const panel *pn, int *nx, int *nz)
{
    int W = bac_render_width(pn->r), H = bac_render_height(pn->r);
    *nx = W / 6 < 16 ? 16 : W / 6;
    *nz = H / 6 < 16 ? 16 : H / 6;
}

/* The VTK files' node grid: the one set (bac_picture_set_vtk_grid), else
 * the frame's. */
static void vtk_size(const panel *pn, int *nx, int *nz)
{
    if (pn->vtk_nx >= 2 && pn->vtk_nz >= 2) {
        *nx = pn->vtk_nx;
        *nz = pn->vtk_nz;
    } else {
        field_size(pn, nx, nz);
    }
}

/* The instant t's speed on the panel's field grid, in f (made here). */
static bac_status instant_field(panel *pn, double t, bac_instant *in, bac_field *f,
                                double v[4], bac_err *err)
{
    bac_status st = bac_instant_at(&pn->scene, &pn->period, t, in, err);
    if (st)
        return st;
    panel_view(pn, in, v);
    int nx, nz;
    field_size(pn, &nx, &nz);
    if ((st = bac_field_new(f, nx, nz, v[0], v[1], v[2], v[3], err))) {
        bac_instant_free(in);
        return st;
    }
    bac_field_compute(f, in->kernel, (size_t)in->nblobs, in->pos, in->lambda, in->blob_radius,
                      1.0);
    if (pn->held)
        mask_wall(f);
    return BAC_OK;
}

/* The coarse pass for the period's speed scale: COLOR_INSTANTS evenly
 * spaced instants, each frame's 0.6 x peak on the frames' own grid and
 * view; the scale is the largest. */
#define COLOR_INSTANTS 16

bac_status bac_picture_color_range(bac_picture *pn, double *vmax, bac_err *err)
{
    if (!(pn->color_max > 0)) {
        double top = 0.0;
        for (int k = 0; k < COLOR_INSTANTS; k++) {
            bac_instant in;
            bac_field f;
            double v[4];
            bac_status st = instant_field(pn, (double)k / COLOR_INSTANTS, &in, &f, v, err);
            if (st)
                return st;
            top = fmax(top, speed_range(f.speed, f.nx * f.nz));
            bac_field_free(&f);
            bac_instant_free(&in);
        }
        pn->color_max = top > 0 ? top : 1.0;
    }
    if (vmax)
        *vmax = pn->color_max;
    return BAC_OK;
}

void bac_picture_set_color_max(bac_picture *p, double vmax)
{
    p->color_max = vmax > 0 ? vmax : 0.0;
    p->color_set = vmax > 0;
}

double bac_picture_last_color_max(const bac_picture *p) { return p->last_vmax; }

void bac_picture_set_units(bac_picture *p, double lc_metres)
{
    p->units_lc = lc_metres > 0 ? lc_metres : 0.0;
}

void bac_picture_set_color_log(bac_picture *p, int on) { p->color_log = on; }

double bac_picture_last_color_min(const bac_picture *p) { return p->last_vmin; }

void bac_picture_set_vtk_grid(bac_picture *p, int nx, int nz)
{
    p->vtk_nx = nx >= 2 ? nx : 0;
    p->vtk_nz = nz >= 2 ? nz : 0;
}

void bac_picture_set_label(bac_picture *p, const char *label)
{
    snprintf(p->label, sizeof p->label, "%s", label ? label : "");
}

bac_renderer *bac_picture_renderer(bac_picture *p) { return p->r; }

/* Draw the panel's colony at time t. */
static bac_status panel_draw(panel *pn, double t, bac_picture_times *tm, bac_err *err)
{
    double vmax;
    bac_status st = bac_picture_color_range(pn, &vmax, err);
    if (st)
        return st;
    double c0 = bac_clock_seconds();
    bac_instant in;
    if ((st = bac_instant_at(&pn->scene, &pn->period, t, &in, err)))
        return st;
    double v[4];
    panel_view(pn, &in, v);
    int nx, nz;
    field_size(pn, &nx, &nz);
    bac_field f;
    if ((st = bac_field_new(&f, nx, nz, v[0], v[1], v[2], v[3], err)))
        goto done;
    double c1 = bac_clock_seconds();
    bac_field_compute(&f, in.kernel, (size_t)in.nblobs, in.pos, in.lambda, in.blob_radius, 1.0);
    if (pn->held)
        mask_wall(&f);
    double c2 = bac_clock_seconds();
    st = draw_scene(pn, &f, &in, t, v, vmax, NULL, err);
    if (tm) {
        tm->solve = c1 - c0;
        tm->field = c2 - c1;
        tm->streamlines = 0.0; /* inside the drawing now */
        tm->draw = bac_clock_seconds() - c2;
    }
done:
    bac_field_free(&f);
    bac_instant_free(&in);
    return st;
}

/* DIR/STEM+ext[i] holding text[i] (len[i] bytes), i < n (at most 4): all
 * of them in place or none (staged, then renamed in). */
static bac_status write_files(const char *dir, const char *stem, const char *const *ext,
                              char *const *text, const size_t *len, int n, bac_err *err)
{
    bac_out_staged stg[4];
    bac_status st = BAC_OK;
    int k = 0;
    for (int i = 0; i < n && !st; i++) {
        char name[512];
        snprintf(name, sizeof name, "%s%s", stem, ext[i]);
        if (!(st = bac_out_stage(dir, name, text[i], len[i], &stg[k], err)))
            k++;
    }
    if (st)
        bac_out_discard(stg, k);
    else
        st = bac_out_commit(stg, k, err);
    return st;
}

bac_status bac_picture_vtk(bac_picture *pn, double t, const char *dir, const char *stem,
                           bac_err *err)
{
    bac_instant in;
    bac_status st = bac_instant_at(&pn->scene, &pn->period, t, &in, err);
    if (st)
        return st;
    double v[4];
    panel_view(pn, &in, v);
    int nx, nz;
    vtk_size(pn, &nx, &nz);
    bac_field f;
    bac_streamlines sl = {0, NULL};
    char *text[4] = {NULL, NULL, NULL, NULL};
    size_t len[4] = {0, 0, 0, 0};
    memset(&f, 0, sizeof f);
    if ((st = bac_field_new(&f, nx, nz, v[0], v[1], v[2], v[3], err)))
        goto done;
    bac_field_compute(&f, in.kernel, (size_t)in.nblobs, in.pos, in.lambda, in.blob_radius, 1.0);
    if (pn->held)
        mask_wall(&f);
    double dsep = (v[1] - v[0]) / 28.0; /* the picture's streamlines */
    if ((st = bac_streamlines_compute(&f, dsep, 0.5, dsep / 4.0, 400, &sl, err)))
        goto done;
    if (pn->held) /* no flow below the wall: its nodes are still, speed 0 for VTK */
        for (size_t q = 0; q < (size_t)nx * nz; q++)
            if (!isfinite(f.speed[q]))
                f.speed[q] = 0.0f;
    if ((st = bac_vtk_field_text(&f, 0.0, &text[0], &len[0], err)) ||
        (st = bac_vtk_rods_text(&in, &text[1], &len[1], err)) ||
        (st = bac_vtk_blobs_text(&in, &text[2], &len[2], err)) ||
        (st = bac_vtk_lines_text(&sl, 0.0, &text[3], &len[3], err)))
        goto done;
    static const char *const ext[4] = {".vts", "_rods.vtp", "_blobs.vtp", "_lines.vtp"};
    st = write_files(dir, stem, ext, text, len, 4, err);
done:
    for (int i = 0; i < 4; i++)
        free(text[i]);
    bac_streamlines_free(&sl);
    bac_field_free(&f);
    bac_instant_free(&in);
    return st;
}

/* Instants a held body's sweep is sampled at for the mean flow's mask. */
#define MASK_INSTANTS 256

/* The region a held body's rods pass over during the period: rod n's
 * stadium (its axis at z_n from its leftmost to its rightmost centre,
 * half its length less the radius beyond each, the radius all round),
 * MASK_INSTANTS instants; *mask (x0, x1, z, radius each, N of them,
 * malloc'd) for drawing, and the field's nodes inside it masked (still,
 * speed NaN: neither coloured nor followed by a streamline). */
static bac_status mask_swept(panel *pn, bac_field *f, double **mask, bac_err *err)
{
    bac_body col;
    bac_status st = bac_body_init(&col, &pn->scene, err);
    if (st)
        return st;
    const int N = pn->scene.nrods;
    const double L = bac_body_length(&col);
    double *xr = malloc((size_t)N * sizeof *xr), *m = malloc(4 * (size_t)N * sizeof *m);
    if (!xr || !m) {
        free(xr);
        free(m);
        bac_body_free(&col);
        return bac_fail(err, BAC_ENOMEM, "render: out of memory");
    }
    double r = 0.5 / L, a = 0.5 * bac_rods_of(&pn->scene)->aspect / L - r; /* radius, half axis */
    for (int n = 0; n < N; n++) {
        m[4 * n] = INFINITY;
        m[4 * n + 1] = -INFINITY;
        m[4 * n + 2] = (col.rod_z0 + n) / L;
        m[4 * n + 3] = r;
    }
    for (int k = 0; k < MASK_INSTANTS; k++) {
        bac_body_rods(&col, (double)k / MASK_INSTANTS, xr, NULL);
        for (int n = 0; n < N; n++) {
            m[4 * n] = fmin(m[4 * n], xr[n] / L - a);
            m[4 * n + 1] = fmax(m[4 * n + 1], xr[n] / L + a);
        }
    }
    for (int j = 0; j < f->nz; j++)
        for (int i = 0; i < f->nx; i++) {
            double x = f->x0 + i * f->dx, z = f->z0 + j * f->dz;
            for (int n = 0; n < N; n++) {
                const double *q = m + 4 * n;
                double cx = fmin(fmax(x, q[0]), q[1]);
                if (hypot(x - cx, z - q[2]) <= q[3]) {
                    size_t p = (size_t)j * f->nx + i;
                    f->ux[p] = f->uz[p] = 0.0f;
                    f->speed[p] = NAN;
                    break;
                }
            }
        }
    /* drawn a node spacing wider: the field's bilinear blend with a masked
     * node goes that far */
    for (int n = 0; n < N; n++)
        m[4 * n + 3] = r + fmax(f->dx, f->dz);
    free(xr);
    bac_body_free(&col);
    *mask = m;
    pn->nmask = N;
    return BAC_OK;
}

/* The period-averaged flow on an nx x nz grid over the view v, into f
 * (made here): the mean of u over the period's samples at every node
 * (trapezoidal, spectrally accurate for the periodic flow), one solve
 * each; below a wall masked. */
static bac_status mean_field(panel *pn, const double v[4], int nx, int nz, bac_field *f,
                             bac_err *err)
{
    const bac_period *p = &pn->period;
    const int K = p->samples;
    bac_field g;
    memset(&g, 0, sizeof g);
    size_t nn = (size_t)nx * nz;
    double *acc = calloc(2 * nn, sizeof *acc);
    if (!acc)
        return bac_fail(err, BAC_ENOMEM, "render: out of memory");
    bac_status st;
    if ((st = bac_field_new(f, nx, nz, v[0], v[1], v[2], v[3], err))) {
        free(acc);
        return st;
    }
    if ((st = bac_field_new(&g, nx, nz, v[0], v[1], v[2], v[3], err)))
        goto done;
    for (int k = 0; k < K && !st; k++) {
        bac_instant ik;
        if ((st = bac_instant_at(&pn->scene, p, (double)k / K, &ik, err)))
            break;
        bac_field_compute(&g, ik.kernel, (size_t)ik.nblobs, ik.pos, ik.lambda, ik.blob_radius,
                          1.0);
        for (size_t q = 0; q < nn; q++) {
            acc[q] += g.ux[q] / K;
            acc[nn + q] += g.uz[q] / K;
        }
        bac_instant_free(&ik);
    }
    if (st)
        goto done;
    for (size_t q = 0; q < nn; q++) {
        f->ux[q] = (float)acc[q];
        f->uz[q] = (float)acc[nn + q];
        f->speed[q] = (float)hypot(acc[q], acc[nn + q]);
    }
    if (pn->held)
        mask_wall(f);
done:
    if (st)
        bac_field_free(f);
    bac_field_free(&g);
    free(acc);
    return st;
}

bac_status bac_picture_mean_flow(bac_picture *pn, bac_err *err)
{
    bac_instant in;
    bac_status st = bac_instant_at(&pn->scene, &pn->period, 0.0, &in, err);
    if (st)
        return st;
    double v[4];
    panel_view(pn, &in, v); /* the view of t = 0: fixed for a held body */
    int nx, nz;
    field_size(pn, &nx, &nz);
    bac_field f;
    if ((st = mean_field(pn, v, nx, nz, &f, err))) {
        bac_instant_free(&in);
        return st;
    }
    /* where the rods pass, masked (the picture's; the VTK file has the
     * Eulerian mean everywhere, for the reader to judge) */
    double *mask = NULL;
    if (pn->held && (st = mask_swept(pn, &f, &mask, err))) {
        bac_field_free(&f);
        bac_instant_free(&in);
        return st;
    }
    /* its own scale (the mean flow is far weaker than the instants'),
     * unless one was given */
    double vmax = pn->color_set ? pn->color_max : speed_range(f.speed, nx * nz);
    pn->mask = mask;
    st = draw_scene(pn, &f, &in, 0.0, v, vmax,
                    mask ? "mean over the period; grey: where the rods pass (masked)"
                         : "mean over the period",
                    err);
    pn->mask = NULL;
    pn->nmask = 0;
    free(mask);
    bac_field_free(&f);
    bac_instant_free(&in);
    return st;
}

bac_status bac_picture_mean_flow_vtk(bac_picture *pn, const char *dir, const char *stem,
                                     bac_err *err)
{
    bac_instant in;
    bac_status st = bac_instant_at(&pn->scene, &pn->period, 0.0, &in, err);
    if (st)
        return st;
    double v[4];
    panel_view(pn, &in, v);
    int nx, nz;
    vtk_size(pn, &nx, &nz);
    bac_field f;
    bac_streamlines sl = {0, NULL};
    char *text[3] = {NULL, NULL, NULL};
    size_t len[3] = {0, 0, 0};
    if ((st = mean_field(pn, v, nx, nz, &f, err))) {
        bac_instant_free(&in);
        return st;
    }
    double dsep = (v[1] - v[0]) / 28.0; /* the picture's streamlines */
    if ((st = bac_streamlines_compute(&f, dsep, 0.5, dsep / 4.0, 400, &sl, err)))
        goto done;
    for (size_t q = 0; q < (size_t)nx * nz; q++) /* no flow below the wall: speed 0 */
        if (!isfinite(f.speed[q]))
            f.speed[q] = 0.0f;
    if ((st = bac_vtk_field_text(&f, 0.0, &text[0], &len[0], err)) ||
        (st = bac_vtk_rods_text(&in, &text[1], &len[1], err)) ||
        (st = bac_vtk_lines_text(&sl, 0.0, &text[2], &len[2], err)))
        goto done;
    static const char *const ext[3] = {".vts", "_rods.vtp", "_lines.vtp"};
    st = write_files(dir, stem, ext, text, len, 3, err);
done:
    for (int i = 0; i < 3; i++)
        free(text[i]);
    bac_streamlines_free(&sl);
    bac_field_free(&f);
    bac_instant_free(&in);
    return st;
}

bac_picture *bac_picture_new(const bac_scene *scene, int width, int height,
                             const char *shader_dir, const char *colormap_csv, bac_err *err)
{
    bac_picture *pn = calloc(1, sizeof *pn);
    if (!pn) {
        bac_fail(err, BAC_ENOMEM, "render: out of memory");
        return NULL;
    }
    bac_status st = panel_init(pn, scene, width, height, shader_dir, colormap_csv, err);
    if (st) {
        bac_picture_free(pn);
        return NULL;
    }
    return pn;
}

void bac_picture_free(bac_picture *p)
{
    if (!p)
        return;
    panel_free(p);
    free(p);
}

bac_status bac_picture_draw(bac_picture *p, double t, bac_picture_times *times, bac_err *err)
{
    return panel_draw(p, t, times, err);
}

const unsigned char *bac_picture_pixels(const bac_picture *p) { return bac_render_pixels(p->r); }

const bac_period *bac_picture_period(const bac_picture *p) { return &p->period; }

/* The sliding law's symmetric instants (sliding.h); the registered laws
 * all have them. */
void bac_picture_symmetric_instants(const bac_scene *scene, double tm[2], double tc[2])
{
    bac_sliding law;
    bac_err err;
    tm[0] = tm[1] = tc[0] = tc[1] = 0.0;
    if (bac_sliding_init(&law, scene, &err) == BAC_OK) {
        bac_sliding_symmetric_instants(&law, tm, tc);
        bac_sliding_free(&law);
    }
}

/* The chronophotograph (picture.h): MARK kinds of its snapshots. */
enum { SNAP_PLAIN, SNAP_MIRROR, SNAP_CENTRAL };
#define CHRONO_MAX_STRIDE 8
#define CHRONO_PATH_PER_PERIOD 64
#define CHRONO_MAX (64 + 4)
/* Pixels kept clear between two snapshots' rods, and around a label. */
#define CHRONO_GAP_PX 4.0
#define CHRONO_LABEL_PAD 3

/* Its snapshots: phases sorted in [0, 1) with their kinds, each drawn at
 * time t = phase + i * stride periods, moved right by drift (t - t[0]). */
typedef struct {
    int M, N, stride;
    double phase[CHRONO_MAX], t[CHRONO_MAX];
    int kind[CHRONO_MAX];
    double *rx, *rz, *ax, *az; /* rods, turned, N * M each, snapshot-major */
    double *cx, *cz;           /* each snapshot's centre of mass, turned */
    float *rgb;                /* rods' colours */
    double lo_x, hi_x, lo_z, hi_z; /* the box of every snapshot, drift included */
    double rod_len, rod_rad;
    double drift; /* L_c/T: the frame drawn moves left at this speed */
} chrono;

/* The phases: `instants` evenly, and the four symmetric instants, sorted. */
static void chrono_phases(const bac_scene *scene, chrono *ch, int instants)
{
    double tm[2], tc[2];
    bac_picture_symmetric_instants(scene, tm, tc);
    int m = 0;
    for (int j = 0; j < instants; j++) {
        ch->phase[m] = (double)j / instants;
        ch->kind[m++] = SNAP_PLAIN;
    }
    for (int k = 0; k < 2; k++) {
        ch->phase[m] = tm[k] - floor(tm[k]);
        ch->kind[m++] = SNAP_MIRROR;
        ch->phase[m] = tc[k] - floor(tc[k]);
        ch->kind[m++] = SNAP_CENTRAL;
    }
    for (int a = 1; a < m; a++) /* insertion sort, kinds along */
        for (int b = a; b > 0 && ch->phase[b] < ch->phase[b - 1]; b--) {
            double t = ch->phase[b];
            ch->phase[b] = ch->phase[b - 1];
            ch->phase[b - 1] = t;
            int k = ch->kind[b];
            ch->kind[b] = ch->kind[b - 1];
            ch->kind[b - 1] = k;
        }
    ch->M = m;
}

/* Periods between snapshots: the colony's reach D (twice the farthest rod
 * end from the centre of mass over the period) against its displacement d
 * in one period; one period when half of D is covered, else enough that it
 * is (at most CHRONO_MAX_STRIDE: a colony that hardly moves overlaps). */
static int chrono_stride(const panel *pn, bac_err *err, bac_status *st)
{
    double x0, z0, x1, z1, reach = 0.0;
    bac_instant_com(&pn->period, 0.0, &x0, &z0);
    bac_instant_com(&pn->period, 1.0, &x1, &z1);
    for (int k = 0; k < 8 && !*st; k++) {
        bac_instant in;
        if ((*st = bac_instant_at(&pn->scene, &pn->period, k / 8.0, &in, err)))
            break;
        for (int n = 0; n < in.nrods; n++)
            reach = fmax(reach, hypot(in.rod_x[n] - in.com_x, in.rod_z[n] - in.com_z) +
                                    0.5 * in.rod_length);
        bac_instant_free(&in);
    }
    double d = hypot(x1 - x0, z1 - z0);
    int k = d > 1e-9 ? (int)ceil(0.25 * reach / d - 1e-9) : CHRONO_MAX_STRIDE;
    return k < 1 ? 1 : k > CHRONO_MAX_STRIDE ? CHRONO_MAX_STRIDE : k;
}

/* The poses of the snapshots at their lab-frame places, turned by rot
 * (the lab frame turned so that the net displacement points right),
 * coloured by their phase. */
static bac_status chrono_poses(const panel *pn, const mean_frame *rot, chrono *ch,
                               bac_err *err)
{
    const int N = ch->N;
    for (int j = 0; j < ch->M; j++) {
        bac_instant in;
        ch->t[j] = ch->phase[j] + (double)j * ch->stride;
        bac_status st = bac_instant_at(&pn->scene, &pn->period, ch->t[j], &in, err);
        if (st)
            return st;
        ch->rod_len = in.rod_length;
        ch->rod_rad = in.rod_radius;
        float rgb[3];
        bac_render_colormap(pn->r, ch->phase[j], rgb);
        to_mean(rot, in.com_x, in.com_z, &ch->cx[j], &ch->cz[j]);
        for (int n = 0; n < N; n++) {
            size_t q = (size_t)j * N + n;
            to_mean(rot, in.rod_x[n], in.rod_z[n], &ch->rx[q], &ch->rz[q]);
            to_mean(rot, in.rod_ax[n], in.rod_az[n], &ch->ax[q], &ch->az[q]);
            memcpy(ch->rgb + 3 * q, rgb, sizeof rgb);
        }
        bac_instant_free(&in);
    }
    return BAC_OK;
}

/* Rod q's axis segment (the cylinder's, caps excluded: its ends are the
 * caps' centres), moved dx right. */
static void chrono_segment(const chrono *ch, size_t q, double dx, double s[4])
{
    double l = hypot(ch->ax[q], ch->az[q]), h = 0.5 * ch->rod_len - ch->rod_rad;
    double ux = h * ch->ax[q] / l, uz = h * ch->az[q] / l;
    s[0] = ch->rx[q] - ux + dx;
    s[1] = ch->rz[q] - uz;
    s[2] = ch->rx[q] + ux + dx;
    s[3] = ch->rz[q] + uz;
}

/* The distance from point (px, pz) to segment a (x0, z0, x1, z1). */
static double point_segment(double px, double pz, const double *a)
{
    double dx = a[2] - a[0], dz = a[3] - a[1], l2 = dx * dx + dz * dz;
    double s = l2 > 0 ? ((px - a[0]) * dx + (pz - a[1]) * dz) / l2 : 0.0;
    s = s < 0 ? 0 : s > 1 ? 1 : s;
    double ex = px - a[0] - s * dx, ez = pz - a[1] - s * dz;
    return sqrt(ex * ex + ez * ez); /* not hypot: no overflow here, and it was 36% of the time */
}

/* The distance between segments a and b (0 when they cross). */
static double segment_segment(const double *a, const double *b)
{
    double d1x = a[2] - a[0], d1z = a[3] - a[1], d2x = b[2] - b[0], d2z = b[3] - b[1];
    double den = d1x * d2z - d1z * d2x;
    if (fabs(den) > 1e-300) {
        double s = ((b[0] - a[0]) * d2z - (b[1] - a[1]) * d2x) / den;
        double u = ((b[0] - a[0]) * d1z - (b[1] - a[1]) * d1x) / den;
        if (s >= 0 && s <= 1 && u >= 0 && u <= 1)
            return 0.0;
    }
    return fmin(fmin(point_segment(a[0], a[1], b), point_segment(a[2], a[3], b)),
                fmin(point_segment(b[0], b[1], a), point_segment(b[2], b[3], a)));
}

/* The shifts s (world, to the right) of rod qb for which it comes within
 * R of rod qa: an interval (*lo, *hi), the distance being convex in s;
 * 0 when there is none. */
static int chrono_clash(const chrono *ch, size_t qa, size_t qb, double R, double *lo,
                        double *hi)
{
    double a[4], b[4];
    chrono_segment(ch, qa, 0.0, a);
    chrono_segment(ch, qb, 0.0, b);
    if (fmin(a[1], a[3]) - fmax(b[1], b[3]) >= R || fmin(b[1], b[3]) - fmax(a[1], a[3]) >= R)
        return 0;
    *lo = *hi = 0.0;
    double s0 = fmin(a[0], a[2]) - fmax(b[0], b[2]) - R;
    double s1 = fmax(a[0], a[2]) - fmin(b[0], b[2]) + R;
    double g = 0.5 * (sqrt(5.0) - 1.0), l = s0, r = s1;
    for (int it = 0; it < 40; it++) { /* golden section, to 1e-8 of the range */
        double m1 = r - g * (r - l), m2 = l + g * (r - l), b1[4], b2[4];
        chrono_segment(ch, qb, m1, b1);
        chrono_segment(ch, qb, m2, b2);
        if (segment_segment(a, b1) < segment_segment(a, b2))
            r = m2;
        else
            l = m1;
    }
    double smin = 0.5 * (l + r), bm[4];
    chrono_segment(ch, qb, smin, bm);
    if (segment_segment(a, bm) >= R)
        return 0;
    double e[2] = {s0, s1};
    for (int side = 0; side < 2; side++) { /* bisect each end: outside, inside */
        double out = e[side], in = smin;
        for (int it = 0; it < 32; it++) { /* to 1e-9 of the range */
            double mid = 0.5 * (out + in), bb[4];
            chrono_segment(ch, qb, mid, bb);
            if (segment_segment(a, bb) < R)
                in = mid;
            else
                out = mid;
        }
        *(side ? hi : lo) = out;
    }
    return 1;
}

static int cmp_interval(const void *a, const void *b)
{
    double x = ((const double *)a)[0], y = ((const double *)b)[0];
    return (x > y) - (x < y);
}

/* The least drift V >= 0 (L_c/T) at which no two snapshots' rods come
 * within 2 radii + gap of each other, snapshot k moved right by
 * V (t_k - t_0): every pair of rods of two snapshots j < k clashes for
 * shifts in an interval, so for V in (lo, hi) / (t_k - t_j); V is the
 * first point no interval holds. -1 when out of memory. */
static double chrono_drift(const chrono *ch, double gap)
{
    const int N = ch->N, M = ch->M;
    size_t cap = 1024, n = 0;
    double *iv = malloc(2 * cap * sizeof *iv), R = 2.0 * ch->rod_rad + gap;
    if (!iv)
        return -1.0;
    for (int j = 0; j < M; j++)
        for (int k = j + 1; k < M; k++) {
            double dt = ch->t[k] - ch->t[j];
            for (int a = 0; a < N; a++)
                for (int b = 0; b < N; b++) {
                    double lo, hi;
                    if (!chrono_clash(ch, (size_t)j * N + a, (size_t)k * N + b, R, &lo, &hi) ||
                        hi <= 0)
                        continue;
                    if (n == cap) {
                        double *more = realloc(iv, 4 * cap * sizeof *iv);
                        if (!more) {
                            free(iv);
                            return -1.0;
                        }
                        iv = more;
                        cap *= 2;
                    }
                    iv[2 * n] = lo / dt;
                    iv[2 * n + 1] = hi / dt;
                    n++;
                }
        }
    qsort(iv, n, 2 * sizeof *iv, cmp_interval);
    double V = 0.0;
    for (size_t i = 0; i < n && iv[2 * i] < V + 1e-12; i++)
        V = fmax(V, iv[2 * i + 1]);
    free(iv);
    return V > 0 ? V * (1.0 + 1e-9) : 0.0;
}

/* The drift applied (each snapshot moved right by drift (t - t_0) from its
 * lab-frame place, ch->rx and cx holding those) and the box of it all. */
static void chrono_spread(chrono *ch, const double *rx0, const double *cx0)
{
    const int N = ch->N;
    ch->lo_x = ch->lo_z = 1e300;
    ch->hi_x = ch->hi_z = -1e300;
    for (int j = 0; j < ch->M; j++) {
        double dx = ch->drift * (ch->t[j] - ch->t[0]);
        ch->cx[j] = cx0[j] + dx;
        for (int n = 0; n < N; n++) {
            size_t q = (size_t)j * N + n;
            ch->rx[q] = rx0[q] + dx;
            double l = hypot(ch->ax[q], ch->az[q]);
            double ex = 0.5 * ch->rod_len * fabs(ch->ax[q]) / l + ch->rod_rad;
            double ez = 0.5 * ch->rod_len * fabs(ch->az[q]) / l + ch->rod_rad;
            ch->lo_x = fmin(ch->lo_x, ch->rx[q] - ex);
            ch->hi_x = fmax(ch->hi_x, ch->rx[q] + ex);
            ch->lo_z = fmin(ch->lo_z, ch->rz[q] - ez);
            ch->hi_z = fmax(ch->hi_z, ch->rz[q] + ez);
        }
    }
}

/* A snapshot's mark: a mirror axis (through the centre of mass along the
 * first rod, as wide as the snapshot along it) or a short bar at the
 * centre (across: along the first rod turned a quarter); two points into
 * x[2], z[2]. */
static void chrono_mark(const chrono *ch, int j, int across, double *x, double *z)
{
    const int N = ch->N;
    size_t q0 = (size_t)j * N;
    double ux = ch->ax[q0], uz = ch->az[q0], l = hypot(ux, uz);
    ux /= l;
    uz /= l;
    if (across) {
        double t = ux;
        ux = -uz;
        uz = t;
    }
    double hl = 0.3 * ch->rod_len;
    if (ch->kind[j] == SNAP_MIRROR) {
        hl = 0.0;
        for (int n = 0; n < N; n++) {
            size_t q = q0 + n;
            hl = fmax(hl, fabs((ch->rx[q] - ch->cx[j]) * ux + (ch->rz[q] - ch->cz[j]) * uz));
        }
        hl += 0.5 * ch->rod_len + 2 * ch->rod_rad;
    }
    x[0] = ch->cx[j] - hl * ux;
    z[0] = ch->cz[j] - hl * uz;
    x[1] = ch->cx[j] + hl * ux;
    z[1] = ch->cz[j] + hl * uz;
}

/* Where the labels may go: a mask of the frame's pixels (1: taken, by a
 * rod or a line with a margin, or outside the free area) and its summed
 * table, so that a box is free in four looks; the view's x0, z1 and px. */
typedef struct {
    int W, H;
    unsigned char *taken;
    int *sum; /* (W + 1) * (H + 1) */
    double x0, z1, px;
} label_room;

/* A capsule (segment s in world units, radius r in pixels) marked taken. */
static void room_capsule(label_room *lr, const double *s, double r)
{
    double a[4] = {(s[0] - lr->x0) / lr->px, (lr->z1 - s[1]) / lr->px,
                   (s[2] - lr->x0) / lr->px, (lr->z1 - s[3]) / lr->px};
    int c0 = (int)floor(fmin(a[0], a[2]) - r), c1 = (int)ceil(fmax(a[0], a[2]) + r);
    int r0 = (int)floor(fmin(a[1], a[3]) - r), r1 = (int)ceil(fmax(a[1], a[3]) + r);
    for (int y = r0 < 0 ? 0 : r0; y <= r1 && y < lr->H; y++)
        for (int x = c0 < 0 ? 0 : c0; x <= c1 && x < lr->W; x++)
            if (point_segment(x + 0.5, y + 0.5, a) <= r)
                lr->taken[(size_t)y * lr->W + x] = 1;
}

static void room_sum(label_room *lr)
{
    const int W = lr->W;
    for (int x = 0; x <= W; x++)
        lr->sum[x] = 0;
    for (int y = 0; y < lr->H; y++) {
        int row = 0;
        lr->sum[(size_t)(y + 1) * (W + 1)] = 0;
        for (int x = 0; x < W; x++) {
            row += lr->taken[(size_t)y * W + x];
            lr->sum[(size_t)(y + 1) * (W + 1) + x + 1] = lr->sum[(size_t)y * (W + 1) + x + 1] + row;
        }
    }
}

/* Is the box [x0, x1) x [y0, y1) (pixels) free of everything taken? */
static int room_free(const label_room *lr, int x0, int y0, int x1, int y1)
{
    if (x0 < 0 || y0 < 0 || x1 > lr->W || y1 > lr->H)
        return 0;
    const int w = lr->W + 1;
    return lr->sum[(size_t)y1 * w + x1] - lr->sum[(size_t)y0 * w + x1] -
               lr->sum[(size_t)y1 * w + x0] + lr->sum[(size_t)y0 * w + x0] == 0;
}

/* The distance (pixels) from the box to the rods of snapshot j: the
 * least over its rods of the box's distance to the axis, less a radius. */
static double box_to_snapshot(const label_room *lr, const chrono *ch, int j, const double *box)
{
    double best = 1e300;
    for (int n = 0; n < ch->N; n++) {
        double s[4], a[4];
        chrono_segment(ch, (size_t)j * ch->N + n, 0.0, s);
        a[0] = (s[0] - lr->x0) / lr->px;
        a[1] = (lr->z1 - s[1]) / lr->px;
        a[2] = (s[2] - lr->x0) / lr->px;
        a[3] = (lr->z1 - s[3]) / lr->px;
        double d;
        int inside = 0;
        for (int e = 0; e < 2; e++)
            inside |= a[2 * e] >= box[0] && a[2 * e] <= box[2] && a[2 * e + 1] >= box[1] &&
                      a[2 * e + 1] <= box[3];
        if (inside) {
            d = 0.0;
        } else {
            double edges[4][4] = {{box[0], box[1], box[2], box[1]},
                                  {box[2], box[1], box[2], box[3]},
                                  {box[2], box[3], box[0], box[3]},
                                  {box[0], box[3], box[0], box[1]}};
            d = 1e300;
            for (int e = 0; e < 4; e++)
                d = fmin(d, segment_segment(a, edges[e]));
        }
        best = fmin(best, d - ch->rod_rad / lr->px);
    }
    return best;
}

/* Snapshot j's label (w x h pixels, the text's box) placed in the free
 * room, clear of the boxes placed so far: of the free places near it, the
 * one nearest its own rods, a place nearer another snapshot's rods than
 * its own costing twice the difference. The text's anchor (its middle,
 * top) into *x, *y; 0 when no place is free. */
static int place_label(const label_room *lr, const chrono *ch, int j, int w, int h,
                       const int *placed, int nplaced, double *x, double *y)
{
    const int pad = CHRONO_LABEL_PAD, bw = w + 6 + 2 * pad, bh = h + 2 + 2 * pad;
    *x = *y = 0.0;
    double best = 1e300, sb[4] = {1e300, 1e300, -1e300, -1e300}; /* the snapshot's box */
    for (int n = 0; n < ch->N; n++) {
        double s[4];
        chrono_segment(ch, (size_t)j * ch->N + n, 0.0, s);
        for (int e = 0; e < 2; e++) {
            double c = (s[2 * e] - lr->x0) / lr->px, r = (lr->z1 - s[2 * e + 1]) / lr->px;
            sb[0] = fmin(sb[0], c);
            sb[1] = fmin(sb[1], r);
            sb[2] = fmax(sb[2], c);
            sb[3] = fmax(sb[3], r);
        }
    }
    int found = 0;
    for (int y0 = 0; y0 + bh <= lr->H; y0 += 3) /* on a 3 px grid */
        for (int x0 = 0; x0 + bw <= lr->W; x0 += 3) {
            /* the distance to the snapshot's box: no nearer to its rods */
            double gx = fmax(0.0, fmax(sb[0] - (x0 + bw - pad), x0 + pad - sb[2]));
            double gy = fmax(0.0, fmax(sb[1] - (y0 + bh - pad), y0 + pad - sb[3]));
            if (hypot(gx, gy) - ch->rod_rad / lr->px >= best ||
                !room_free(lr, x0, y0, x0 + bw, y0 + bh))
                continue;
            int clash = 0;
            for (int i = 0; i < nplaced && !clash; i++) {
                const int *b = placed + 4 * i;
                clash = x0 < b[2] && b[0] < x0 + bw && y0 < b[3] && b[1] < y0 + bh;
            }
            if (clash)
                continue;
            double box[4] = {x0 + pad, y0 + pad, x0 + bw - pad, y0 + bh - pad};
            double own = box_to_snapshot(lr, ch, j, box);
            if (own >= best)
                continue;
            double other = 1e300;
            for (int k = 0; k < ch->M; k++)
                if (k != j && abs(k - j) <= 3)
                    other = fmin(other, box_to_snapshot(lr, ch, k, box));
            double cost = own + 2.0 * fmax(0.0, own - other);
            if (cost < best) {
                best = cost;
                *x = x0 + 0.5 * bw;
                *y = y0 + pad + 1;
                found = 1;
            }
        }
    return found;
}

/* Which snapshot's rods cover each pixel (bac_picture_chrono_owners):
 * each snapshot's rods drawn alone on the white frame, in the figure's
 * layout; a pixel not white is covered. */
static bac_status chrono_owners(panel *pn, const bac_render_scene *fig, const chrono *ch,
                                unsigned char *owner, bac_err *err)
{
    const int N = ch->N;
    const size_t np = (size_t)bac_render_width(pn->r) * bac_render_height(pn->r);
    memset(owner, 0, np);
    for (int j = 0; j < ch->M; j++) {
        bac_render_scene rs = *fig;
        rs.nrods = N;
        rs.rod_x = ch->rx + (size_t)j * N;
        rs.rod_z = ch->rz + (size_t)j * N;
        rs.rod_ax = ch->ax + (size_t)j * N;
        rs.rod_az = ch->az + (size_t)j * N;
        rs.rod_rgb = ch->rgb + 3 * (size_t)j * N;
        rs.nlines = rs.ntexts = rs.colorbar = 0;
        rs.scalebar = 0.0;
        bac_status st = bac_render_draw(pn->r, &rs, err);
        if (st)
            return st;
        const unsigned char *px = bac_render_pixels(pn->r);
        for (size_t i = 0; i < np; i++)
            if (px[4 * i] < 250 || px[4 * i + 1] < 250 || px[4 * i + 2] < 250)
                owner[i] = owner[i] ? 255 : (unsigned char)(j + 1);
    }
    return BAC_OK;
}

static const char *const quality_words[3] = {"preview", "standard", "fine"};

/* text split into lines no wider than avail pixels, appended to
 * lines[*n..max-1]: at "; " where it can (whole clauses on a line, as many
 * as fit), else at blanks (a word wider than avail alone on its line). */
#define CHRONO_LINE 200
static void wrap_text(bac_renderer *r, int px, const char *text, int avail,
                      char (*lines)[CHRONO_LINE], int *n, int max)
{
    const char *p = text;
    while (*p && *n < max) {
        char *line = lines[(*n)++];
        line[0] = '\0';
        int clauses = 1; /* whole clauses so far: try the next clause whole */
        for (;;) {
            const char *semi = strstr(p, "; "), *blank = strchr(p, ' ');
            size_t lc = semi ? (size_t)(semi - p) + 1 : strlen(p); /* the clause, its ';' */
            size_t lw = blank ? (size_t)(blank - p) : strlen(p);
            char trial[CHRONO_LINE];
            int w, h;
            size_t l = lc;
            if (clauses) {
                snprintf(trial, sizeof trial, "%s%s%.*s", line, line[0] ? " " : "", (int)lc, p);
                bac_render_text_size(r, px, trial, &w, &h);
                if (w > avail) {
                    if (line[0])
                        break; /* the clause starts the next line */
                    clauses = 0; /* a clause too long alone: by words */
                }
            }
            if (!clauses) {
                l = lw;
                snprintf(trial, sizeof trial, "%s%s%.*s", line, line[0] ? " " : "", (int)lw, p);
                bac_render_text_size(r, px, trial, &w, &h);
                if (line[0] && w > avail)
                    break; /* the word starts the next line */
            }
            snprintf(line, CHRONO_LINE, "%s", trial);
            p += l;
            if (!clauses && p[-1] == ';')
                clauses = 1; /* the long clause ended: whole clauses again */
            while (*p == ' ')
                p++;
            if (!*p)
                break;
        }
    }
}

/* The upper band: the title's three sentences, each wrapped to avail
 * pixels, and the scene's parameters; lines into band, how many. */
static int chrono_band(const panel *pn, const chrono *ch, double speed, int avail,
                       char (*band)[CHRONO_LINE])
{
    char sentence[3][240], qual[32] = "";
    int n = 0;
    if (pn->scene.quality != BAC_QUALITY_STANDARD)
        snprintf(qual, sizeof qual, ", %s quality", quality_words[pn->scene.quality % 3]);
    if (ch->stride == 1)
        snprintf(sentence[0], sizeof sentence[0], "Chronophotograph%s: a snapshot a period, "
                 "each at a later phase t/T (colour and label)", qual);
    else
        snprintf(sentence[0], sizeof sentence[0], "Chronophotograph%s: a snapshot every %d "
                 "periods, each at a later phase t/T (colour and label)", qual, ch->stride);
    if (ch->drift > 0)
        snprintf(sentence[1], sizeof sentence[1], "the colony swims right at %.3f L_c/T; seen "
                 "from a frame moving left at %.2f L_c/T, which spaces the snapshots", speed,
                 ch->drift);
    else
        snprintf(sentence[1], sizeof sentence[1], "the colony swims right at %.3f L_c/T (lab "
                 "frame)", speed);
    snprintf(sentence[2], sizeof sentence[2], "red: mirror axis; black cross: centre of "
             "symmetry; grey: the centre of mass's path");
    for (int i = 0; i < 3; i++)
        wrap_text(pn->r, pn->text_px, sentence[i], avail, band, &n, 8);
    for (int i = 0; i < pn->nparams && n < 8; i++)
        snprintf(band[n++], CHRONO_LINE, "%s", pn->params[i]);
    return n;
}

/* A chronophotograph's frame, as chrono_fit lays it out: the picture's
 * size, margin and colour-bar column, the band of text above (nband of
 * its lines laid out), the free area (top and bottom margins, aw x ah
 * pixels; top 0 when the frame is too small for the text), the world's
 * scale px (L_c a pixel) and its top-left corner (x0, z1). */
typedef struct {
    int W, H, m, bar_px, nband;
    double top, bottom, aw, ah, px, x0, z1;
    double t_end, speed; /* the last snapshot's time, the net speed (L_c/T) */
    mean_frame rot;      /* the lab frame turned: the net displacement right */
    char band[8][CHRONO_LINE];
} chrono_frame;

/* The band, the free area and the moving frame's drift: the least that
 * keeps CHRONO_GAP_PX between the snapshots, the gap's world length from
 * the scale it gives (twice over: the scale shrinks as the drift grows);
 * the snapshots spread by it from their lab-frame places rx0, cx0; then
 * the scale and the view's corner. 0, or -1 when out of memory. */
static int chrono_fit(bac_picture *pn, chrono *ch, const double *rx0, const double *cx0,
                      int lab_frame, chrono_frame *f)
{
    const int N = ch->N, M = ch->M;
    /* The free area: below the upper band (the title's three lines and
     * the parameters), above the scale bar, left of the colour bar; the
     * snapshots' box in it, a line of text's room for labels above and
     * below. */
    f->bar_px = bac_render_colorbar_column(pn->r, "t/T");
    int lh = pn->line_px;
    int sbw, sbh;
    bac_render_scalebar_box(pn->r, "0.5 L_c", &sbw, &sbh);
    ch->drift = 10.0; /* the band's lines with the longest words: the drift's are not known yet */
    f->nband = chrono_band(pn, ch, f->speed, f->W - f->bar_px - 2 * f->m, f->band);
    f->top = f->m + f->nband * (lh + 2) + 0.5 * f->m;
    f->bottom = sbh + 0.5 * f->m;
    f->aw = f->W - f->bar_px - 2.0 * f->m;
    f->ah = f->H - f->top - f->bottom - 3.0 * lh;
    if (f->aw < 8 || f->ah < 8) {
        f->aw = f->W;
        f->ah = f->H; /* a frame too small for the text: the snapshots alone */
        f->top = f->bottom = 0;
    }
    double px = 0.0, gap = 2.0 * ch->rod_rad;
    for (int it = 0; it < 4; it++) {
        memcpy(ch->rx, rx0, (size_t)N * M * sizeof *rx0); /* from the lab-frame places */
        ch->drift = lab_frame ? 0.0 : chrono_drift(ch, gap);
        if (ch->drift < 0)
            return -1;
        chrono_spread(ch, rx0, cx0);
        px = fmax((ch->hi_x - ch->lo_x) / f->aw, (ch->hi_z - ch->lo_z) / f->ah) * 1.04;
        if (gap >= CHRONO_GAP_PX * px)
            break;
        gap = CHRONO_GAP_PX * px * 1.25;
    }
    /* the free area's centre */
    double ccol = f->m + 0.5 * f->aw, crow = f->top + 1.5 * lh + 0.5 * f->ah;
    if (f->top == 0) {
        ccol = 0.5 * f->W;
        crow = 0.5 * f->H;
    }
    f->px = px;
    f->x0 = 0.5 * (ch->lo_x + ch->hi_x) - ccol * px;
    f->z1 = 0.5 * (ch->lo_z + ch->hi_z) + crow * px;
    return 0;
}

/* The lines over the rods: the centre of mass's path (grey, steps + 1
 * points into path, in the moving frame), a red axis for a
 * mirror-symmetric snapshot, a black cross at the centre of a centrally
 * symmetric one (their ends in marks). Their number. */
static int chrono_lines(const bac_period *p, const chrono *ch, const chrono_frame *f,
                        int steps, double *path, double marks[8][4], bac_render_line lines[9])
{
    for (int i = 0; i <= steps; i++) {
        double x, z, t = ch->phase[0] + (f->t_end - ch->phase[0]) * i / steps;
        bac_instant_com(p, t, &x, &z);
        to_mean(&f->rot, x, z, &path[i], &path[steps + 1 + i]);
        path[i] += ch->drift * (t - ch->t[0]);
    }
    int nl = 0;
    lines[nl++] = (bac_render_line){.n = steps + 1, .x = path, .z = path + steps + 1,
                                    .rgb = {0.45f, 0.45f, 0.45f}, .width_px = 2.0f,
                                    .over_rods = 1};
    int nm = 0;
    for (int j = 0; j < ch->M && nm < 8; j++) {
        if (ch->kind[j] == SNAP_PLAIN)
            continue;
        int mirror = ch->kind[j] == SNAP_MIRROR;
        for (int a = 0; a < (mirror ? 1 : 2) && nm < 8; a++) {
            double *q = marks[nm++];
            chrono_mark(ch, j, a, q, q + 2);
            lines[nl++] = (bac_render_line){.n = 2, .x = q, .z = q + 2,
                                            .rgb = {mirror ? 0.85f : 0.0f,
                                                    mirror ? 0.1f : 0.0f,
                                                    mirror ? 0.1f : 0.0f},
                                            .width_px = mirror ? 2.5f : 3.5f,
                                            .over_rods = 1};
        }
    }
    return nl;
}

/* Where labels may go (lr, its mask and sums filled): the free room
 * below the band and above the scale bar, left of the colour bar, less
 * every rod and line with a margin. */
static void chrono_room(const chrono *ch, const chrono_frame *f, const bac_render_line *lines,
                        int nl, label_room *lr)
{
    const int W = f->W, H = f->H;
    lr->x0 = f->x0;
    lr->z1 = f->z1;
    lr->px = f->px;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
            lr->taken[(size_t)y * W + x] =
                f->top > 0 && (y < f->top || y >= H - f->bottom || x < f->m || x >= W - f->bar_px);
    for (size_t q = 0; q < (size_t)ch->N * ch->M; q++) {
        double s[4];
        chrono_segment(ch, q, 0.0, s);
        room_capsule(lr, s, ch->rod_rad / f->px + CHRONO_GAP_PX);
    }
    for (int i = 0; i < nl; i++)
        for (int k = 0; k + 1 < lines[i].n; k++) {
            double s[4] = {lines[i].x[k], lines[i].z[k], lines[i].x[k + 1], lines[i].z[k + 1]};
            room_capsule(lr, s, 0.5 * lines[i].width_px + 2.0);
        }
    room_sum(lr);
}

/* The texts: the band's lines (again, with the drift now known: no more
 * lines than were laid out for), then each snapshot's label (its t/T)
 * placed clear of every rod, line and other text, the marked snapshots
 * first (longer words); a label with no room is left out (the colour
 * says the phase). Their number, into tx (words holds the labels). */
static int chrono_texts(bac_picture *pn, const chrono *ch, chrono_frame *f,
                        const label_room *lr, char words[][48], bac_render_text *tx)
{
    int ntx = 0, lh = pn->line_px;
    int laid = f->nband; /* the lines laid out for: no more (a drift of 10 or more words the same) */
    int nband = chrono_band(pn, ch, f->speed, f->W - f->bar_px - 2 * f->m, f->band);
    nband = nband < laid ? nband : laid;
    for (int i = 0; i < nband; i++) /* lines of boxes apart (a box is 2 px taller) */
        tx[ntx++] = (bac_render_text){.text = f->band[i], .x = f->m, .y = f->m + i * (lh + 2)};
    int placed[4 * CHRONO_MAX], np = 0;
    for (int pass = 0; pass < 2 && f->top > 0; pass++)
        for (int j = 0; j < ch->M; j++) {
            if ((ch->kind[j] == SNAP_PLAIN) != pass)
                continue;
            snprintf(words[j], 48, "%.3f%s", ch->phase[j],
                     ch->kind[j] == SNAP_MIRROR    ? " (mirror)"
                     : ch->kind[j] == SNAP_CENTRAL ? " (central)"
                                                   : "");
            int lw, lh2;
            bac_render_text_size(pn->r, pn->text_px, words[j], &lw, &lh2);
            double x, y;
            if (!place_label(lr, ch, j, lw, lh2, placed, np, &x, &y))
                continue;
            int *b = placed + 4 * np++;
            b[0] = (int)floor(x - 0.5 * lw) - 3 - CHRONO_LABEL_PAD;
            b[1] = (int)floor(y) - 1 - CHRONO_LABEL_PAD;
            b[2] = (int)ceil(x + 0.5 * lw) + 3 + CHRONO_LABEL_PAD;
            b[3] = (int)ceil(y) + lh2 + 1 + CHRONO_LABEL_PAD;
            tx[ntx++] = (bac_render_text){.text = words[j], .x = x, .y = y, .align = 1};
        }
    return ntx;
}

/* The snapshots at their lab-frame places (ch's arrays in buf, the
 * places kept in rx0, cx0), the lab frame turned so that the net
 * displacement from the first snapshot to the last points right. */
static bac_status chrono_place(bac_picture *pn, chrono *ch, double *buf, chrono_frame *f,
                               double **rx0, double **cx0, bac_err *err)
{
    const size_t NM = (size_t)ch->N * ch->M;
    ch->rx = buf;
    ch->rz = ch->rx + NM;
    ch->ax = ch->rz + NM;
    ch->az = ch->ax + NM;
    ch->cx = ch->az + NM;
    ch->cz = ch->cx + ch->M;
    *rx0 = ch->cz + ch->M;
    *cx0 = *rx0 + NM;
    double xa, za, xb, zb;
    bac_instant_com(&pn->period, ch->phase[0], &xa, &za);
    bac_instant_com(&pn->period, f->t_end, &xb, &zb);
    double phi = hypot(xb - xa, zb - za) > 1e-9 ? atan2(zb - za, xb - xa) : 0.0;
    f->speed = hypot(xb - xa, zb - za) / (f->t_end - ch->phase[0]);
    f->rot = (mean_frame){cos(phi), -sin(phi)}; /* a turn by -phi */
    bac_status st = chrono_poses(pn, &f->rot, ch, err);
    if (st)
        return st;
    memcpy(*rx0, ch->rx, NM * sizeof **rx0);
    memcpy(*cx0, ch->cx, (size_t)ch->M * sizeof **cx0);
    return BAC_OK;
}

/* The chronophotograph; lab_frame: no moving frame; owner non-NULL:
 * chrono_owners's map as well (the figure drawn last). */
static bac_status chrono_draw(bac_picture *pn, int instants, int lab_frame,
                              unsigned char *owner, bac_err *err)
{
    const int N = pn->scene.nrods;
    if (instants < 1 || instants > 64)
        return bac_fail(err, BAC_EINPUT, "render: a chronophotograph takes 1 to 64 instants, "
                                         "got %d", instants);
    chrono ch = {.N = N};
    chrono_phases(&pn->scene, &ch, instants);
    const int M = ch.M;
    bac_status st = BAC_OK;
    ch.stride = chrono_stride(pn, err, &st);
    if (st)
        return st;
    chrono_frame f = {.W = bac_render_width(pn->r), .H = bac_render_height(pn->r),
                      .m = text_margin(pn)};
    f.t_end = ch.phase[M - 1] + (double)(M - 1) * ch.stride;
    int steps = (int)ceil(CHRONO_PATH_PER_PERIOD * (f.t_end - ch.phase[0]));
    steps = steps < 2 ? 2 : steps > 8192 ? 8192 : steps;
    double *buf = malloc((7 * (size_t)N * M + 3 * (size_t)M) * sizeof *buf);
    double *path = malloc(2 * (size_t)(steps + 1) * sizeof *path);
    float *rgb = malloc(3 * (size_t)N * M * sizeof *rgb);
    label_room lr = {.W = f.W, .H = f.H};
    lr.taken = calloc((size_t)f.W * f.H, 1);
    lr.sum = malloc((size_t)(f.W + 1) * (f.H + 1) * sizeof *lr.sum);
    double marks[8][4], *rx0, *cx0;
    bac_render_line lines[9];
    char words[CHRONO_MAX][48], sb_label[32];
    bac_render_text tx[CHRONO_MAX + 16];
    if (!buf || !path || !rgb || !lr.taken || !lr.sum) {
        st = bac_fail(err, BAC_ENOMEM, "render: out of memory");
        goto done;
    }
    ch.rgb = rgb;
    if ((st = chrono_place(pn, &ch, buf, &f, &rx0, &cx0, err)))
        goto done;
    if (chrono_fit(pn, &ch, rx0, cx0, lab_frame, &f) != 0) {
        st = bac_fail(err, BAC_ENOMEM, "render: out of memory");
        goto done;
    }
    int nl = chrono_lines(&pn->period, &ch, &f, steps, path, marks, lines);
    chrono_room(&ch, &f, lines, nl, &lr);
    int ntx = chrono_texts(pn, &ch, &f, &lr, words, tx);
    double sb = scale_bar(pn, f.aw * f.px, sb_label, sizeof sb_label);
    bac_render_scene rs = {
        .x0 = f.x0, .x1 = f.x0 + f.W * f.px, .z0 = f.z1 - f.H * f.px, .z1 = f.z1,
        .vmin = 0.0f, .vmax = 1.0f, .colorbar = 1, .colorbar_label = "t/T",
        .nrods = N * M, .rod_x = ch.rx, .rod_z = ch.rz, .rod_ax = ch.ax, .rod_az = ch.az,
        .rod_length = ch.rod_len, .rod_radius = ch.rod_rad, .rod_rgb = rgb,
        .nlines = nl, .lines = lines, .scalebar = sb, .scalebar_label = sb_label,
        .ntexts = ntx, .texts = tx, .light = 1,
    };
    if (owner && (st = chrono_owners(pn, &rs, &ch, owner, err)))
        goto done;
    st = bac_render_draw(pn->r, &rs, err);
done:
    free(buf);
    free(path);
    free(rgb);
    free(lr.taken);
    free(lr.sum);
    return st;
}

bac_status bac_picture_chrono(bac_picture *pn, int instants, bac_err *err)
{
    return chrono_draw(pn, instants, 0, NULL, err);
}

bac_status bac_picture_chrono_owners(bac_picture *pn, int instants, int lab_frame,
                                     unsigned char *owner, bac_err *err)
{
    return chrono_draw(pn, instants, lab_frame, owner, err);
}
