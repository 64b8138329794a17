/*
 * tui_evolve_screen.c: the panes of the evolve mode (tui.h, part 4; the
 * screen around them, the controls, message and status lines, is tui.c's).
 *
 *   - the path of the centre seen from the side (x-z, the wall z = 0 a
 *     line along the bottom) or from above (x-y; key v), with the
 *     colony's blobs where they are now, numbered axes in L_c, the same
 *     scale on both (a braille dot is square);
 *   - two strip charts against t (T): the centre's height above the wall
 *     (L_c) and the tilt of the colony's plane against the wall
 *     (degrees), the whole run (the history of tui_evolve.c), numbered
 *     axes, the current value in the bottom border;
 *   - the current numbers (t, height, tilt, x and y, the lowest blob's gap
 *     to the wall, the frames a second) and what is integrated (rkck,
 *     its tolerance and frames a period, the blobs).
 *
 * Drawn from one snapshot a frame, by the UI thread; nothing else here.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "tui/tui.h"
#include "tui/tui_draw.h"

/* A tick step of 1, 2 or 5 x 10^k making about n intervals of span. */
static double nice_step(double span, int n)
{
    double raw = span / (n > 0 ? n : 1);
    if (!(raw > 0) || !isfinite(raw))
        return 1.0;
    double e = pow(10.0, floor(log10(raw))), m = raw / e;
    return (m <= 1.0 ? 1.0 : m <= 2.0 ? 2.0 : m <= 5.0 ? 5.0 : 10.0) * e;
}

/* The number of a tick at the step's precision ("0.25", "4", "-1.5"). */
static void tick_text(char *buf, size_t cap, double v, double step)
{
    int dec = step >= 1.0 ? 0 : (int)ceil(-log10(step) - 1e-9);
    if (fabs(v) < 0.5 * step * 1e-6)
        v = 0.0; /* no "-0" */
    snprintf(buf, cap, "%.*f", dec > 6 ? 6 : dec, v);
}

/* A plotting area with numbered axes inside box r: the canvas right of a
 * column of y numbers (ylw wide, ending in the axis line), above a row of
 * x numbers ending in the x unit. Ranges in the data's units. */
typedef struct {
    int y, x, w, h; /* the canvas, cells */
    double xlo, xhi, ylo, yhi;
} axes;

static double ax_px(const axes *a, double v)
{
    return (2.0 * a->w - 1) * (v - a->xlo) / (a->xhi - a->xlo);
}

static double ax_py(const axes *a, double v)
{
    return (4.0 * a->h - 1) * (a->yhi - v) / (a->yhi - a->ylo);
}

/* The numbers along both axes, and the y axis line. xunit closes the x row. */
static void draw_axes(const axes *a, int ylw, double xstep, double ystep, const char *xunit)
{
    attr_t dim = A_DIM;
    char num[32];
    for (int r = 0; r < a->h; r++)
        mvaddstr(a->y + r, a->x - 1, "│");
    int last = -1;
    for (double v = ceil(a->ylo / ystep - 1e-9) * ystep; v <= a->yhi + 1e-9 * ystep;
         v += ystep) {
        int row = (int)(ax_py(a, v) / 4.0);
        if (row < 0 || row >= a->h || row == last)
            continue;
        last = row;
        tick_text(num, sizeof num, v, ystep);
        tui_put(a->y + row, a->x - ylw, ylw - 1, dim, "%*s", ylw - 1, num);
        mvaddstr(a->y + row, a->x - 1, "┤");
    }
    int uw = (int)strlen(xunit), end = a->x + a->w - uw; /* the unit's column */
    tui_put(a->y + a->h, a->x - 1, 1, dim, "└");
    tui_put(a->y + a->h, end, uw, dim, "%s", xunit);
    int free_from = a->x;
    for (double v = ceil(a->xlo / xstep - 1e-9) * xstep; v <= a->xhi + 1e-9 * xstep;
         v += xstep) {
        tick_text(num, sizeof num, v, xstep);
        int len = (int)strlen(num);
        int col = a->x + (int)lround(ax_px(a, v) / 2.0) - len / 2;
        if (col < free_from)
            col = free_from;
        if (col + len >= end)
            break;
        tui_put(a->y + a->h, col, len, dim, "%s", num);
        free_from = col + len + 1;
    }
}

/* The next tick step up: 1, 2, 5 x 10^k. */
static double step_up(double step)
{
    double e = pow(10.0, floor(log10(step) + 1e-9)), m = step / e;
    return (m < 1.5 ? 2.0 : m < 3.5 ? 5.0 : 10.0) * e;
}

/* [lo, hi] padded, at least min_span wide, within [floor_, ceil_] (NAN:
 * open), snapped outward to the ticks of a step making at most n
 * intervals; *step set. */
static void range_ticks(double *lo, double *hi, double min_span, int n, double floor_,
                        double ceil_, double *step)
{
    double span = *hi - *lo;
    if (!(span >= min_span)) {
        double c = 0.5 * (*lo + *hi);
        *lo = c - 0.5 * min_span;
        *hi = c + 0.5 * min_span;
        span = min_span;
    }
    double a = *lo - 0.05 * span, b = *hi + 0.05 * span;
    if (isfinite(floor_) && a < floor_)
        a = floor_;
    if (isfinite(ceil_) && b > ceil_)
        b = ceil_;
    *step = nice_step(b - a, n);
    for (int i = 0; i < 8; i++) {
        *lo = floor(a / *step + 1e-9) * *step;
        *hi = ceil(b / *step - 1e-9) * *step;
        if ((*hi - *lo) / *step <= n + 1e-9)
            break;
        *step = step_up(*step);
    }
    if (isfinite(floor_) && *lo < floor_)
        *lo = floor_;
    if (isfinite(ceil_) && *hi > ceil_)
        *hi = ceil_;
}

#define YLW 6 /* y numbers and the axis line */

/* The long title where it fits in box r's top border, else the short. */
static const char *fit(tui_rect r, const char *title, const char *brief)
{
    return (int)strlen(title) + 6 <= r.w ? title : brief;
}

/* A strip chart of v against the history's t (and the frame's point),
 * in box r; y clamped to [floor_, ceil_] (NAN: none). */
static void draw_chart(tui_rect r, const char *title, const tui_evo_snapshot *sn,
                       const double *v, double now, double floor_, double ceil_,
                       double min_span, int pair)
{
    char note[64] = "";
    if (sn->frames > 0)
        snprintf(note, sizeof note, "now %.4g", now);
    tui_box(r, title, note);
    axes a = {r.y + 1, r.x + 1 + YLW, r.w - 2 - YLW, r.h - 3, 0, 1, 0, 1};
    if (a.w < 8 || a.h < 2)
        return;
    double lo = INFINITY, hi = -INFINITY;
    for (int i = 0; i < sn->n; i++) {
        lo = fmin(lo, v[i]);
        hi = fmax(hi, v[i]);
    }
    if (sn->n == 0)
        lo = hi = now;
    double ystep, tspan = fmax(sn->t, 1.0);
    /* at most a number a row: intervals over 4 dots */
    range_ticks(&lo, &hi, min_span, a.h > 2 ? a.h - 1 : 1, floor_, ceil_, &ystep);
    double tstep = nice_step(tspan, 5);
    a.ylo = lo;
    a.yhi = hi;
    a.xhi = ceil(tspan / tstep - 1e-9) * tstep;
    tui_canvas c;
    if (tui_canvas_init(&c, a.w, a.h))
        return;
    for (int i = 1; i < sn->n; i++)
        tui_line(&c, ax_px(&a, sn->ht[i - 1]), ax_py(&a, v[i - 1]), ax_px(&a, sn->ht[i]),
                 ax_py(&a, v[i]), pair, 1);
    tui_canvas_blit(&c, a.y, a.x);
    tui_canvas_free(&c);
    draw_axes(&a, YLW, tstep, ystep, "t/T");
}

void tui_evo_draw_charts(tui_rect height, tui_rect tilt, const tui_evo_snapshot *sn)
{
    draw_chart(height,
               fit(height, "height of the centre above the wall, z (L_c)",
                   "height above the wall, z (L_c)"),
               sn, sn->hz, sn->x[2], 0.0, NAN, 0.05, PAIR_OMEGA);
    draw_chart(tilt,
               fit(tilt, "tilt of the colony's plane to the wall (deg)",
                   "tilt to the wall (deg)"),
               sn, sn->htilt, sn->tilt, 0.0, 90.0, 2.0, PAIR_UZ);
}

/* The extent of the path and the blobs along the view's axes (x, and z
 * from the side or y from above). */
static void path_extent(const tui_evo_snapshot *sn, int top, double *ulo, double *uhi,
                        double *vlo, double *vhi)
{
    const double *hv = top ? sn->hy : sn->hz;
    *ulo = *vlo = INFINITY;
    *uhi = *vhi = -INFINITY;
    for (int i = 0; i < sn->n; i++) {
        *ulo = fmin(*ulo, sn->hx[i]);
        *uhi = fmax(*uhi, sn->hx[i]);
        *vlo = fmin(*vlo, hv[i]);
        *vhi = fmax(*vhi, hv[i]);
    }
    for (int i = 0; i < sn->nblobs; i++) {
        const double *b = &sn->blob[3 * i];
        *ulo = fmin(*ulo, b[0]);
        *uhi = fmax(*uhi, b[0]);
        *vlo = fmin(*vlo, b[top ? 1 : 2]);
        *vhi = fmax(*vhi, b[top ? 1 : 2]);
    }
    if (!top)
        *vlo = fmin(*vlo, 0.0); /* the wall in view */
}

/* The view's ranges with one scale on both axes (square dots), centred on
 * the extent; *step the ticks'. */
static void path_ranges(axes *a, double ulo, double uhi, double vlo, double vhi, int top,
                        double *step)
{
    double pad = 0.08 * fmax(fmax(uhi - ulo, vhi - vlo), 0.5);
    ulo -= pad;
    uhi += pad;
    vlo -= top ? pad : 0.03 * pad;
    vhi += pad;
    double s = fmin((2.0 * a->w - 1) / (uhi - ulo), (4.0 * a->h - 1) / (vhi - vlo));
    double uw = (2.0 * a->w - 1) / s, vw = (4.0 * a->h - 1) / s;
    double uc = 0.5 * (ulo + uhi);
    a->xlo = uc - 0.5 * uw;
    a->xhi = uc + 0.5 * uw;
    if (top) {
        double vc = 0.5 * (vlo + vhi);
        a->ylo = vc - 0.5 * vw;
    } else {
        a->ylo = vlo; /* the wall stays at the bottom */
    }
    a->yhi = a->ylo + vw;
    *step = nice_step(fmin(uw, vw), 4);
}

void tui_evo_draw_path(tui_rect r, const tui_evo_snapshot *sn, int top)
{
    char note[96] = "";
    if (sn->frames > 0)
        snprintf(note, sizeof note, "t = %.2f T, v turns", sn->t);
    tui_box(r, top ? fit(r, "path of the centre from above, x-y (L_c)", "path from above, x-y (L_c)")
                   : fit(r, "path of the centre from the side, x-z (L_c)",
                         "path from the side, x-z (L_c)"),
            note);
    axes a = {r.y + 1, r.x + 1 + YLW, r.w - 2 - YLW, r.h - 3, 0, 1, 0, 1};
    if (a.w < 8 || a.h < 2)
        return;
    if (sn->frames == 0) {
        tui_put(a.y + a.h / 2, a.x + 1, a.w - 2, 0,
                sn->state == TUI_EVO_FAILED ? "no frame: see below" : "starting...");
        return;
    }
    double ulo, uhi, vlo, vhi, step;
    path_extent(sn, top, &ulo, &uhi, &vlo, &vhi);
    path_ranges(&a, ulo, uhi, vlo, vhi, top, &step);
    tui_canvas c;
    if (tui_canvas_init(&c, a.w, a.h))
        return;
    const double *hv = top ? sn->hy : sn->hz;
    if (!top)
        tui_line(&c, 0, ax_py(&a, 0.0), 2.0 * a.w - 1, ax_py(&a, 0.0), PAIR_TITLE, 1);
    for (int i = 1; i < sn->n; i++)
        tui_line(&c, ax_px(&a, sn->hx[i - 1]), ax_py(&a, hv[i - 1]), ax_px(&a, sn->hx[i]),
                 ax_py(&a, hv[i]), PAIR_TRAIL, 0);
    for (int i = 0; i < sn->nblobs; i++) {
        const double *b = &sn->blob[3 * i];
        tui_dot(&c, (int)lround(ax_px(&a, b[0])), (int)lround(ax_py(&a, b[top ? 1 : 2])),
                PAIR_ROD, 1);
    }
    tui_dot(&c, (int)lround(ax_px(&a, sn->x[0])), (int)lround(ax_py(&a, top ? sn->x[1] : sn->x[2])),
            PAIR_ROD1, 1);
    tui_canvas_blit(&c, a.y, a.x);
    tui_canvas_free(&c);
    draw_axes(&a, YLW, step, step, "x/L_c");
    if (!top)
        tui_put(a.y + a.h - 1, a.x + a.w - 5, 4, tui_attr(PAIR_TITLE), "wall");
}

void tui_evo_draw_now(tui_rect r, const tui_evo_snapshot *sn)
{
    tui_box(r, "now", NULL);
    int x = r.x + 2, y = r.y + 1, w = r.w - 4, end = r.y + r.h - 1;
    if (sn->frames == 0) {
        if (y < end)
            tui_put(y, x, w, 0, "%s", sn->state == TUI_EVO_FAILED ? "no frame" : "starting...");
        return;
    }
    const char *rows[6];
    char buf[6][96];
    snprintf(buf[0], 96, "t       %.4f T", sn->t);
    snprintf(buf[1], 96, "height  %.6g L_c (centre z)", sn->x[2]);
    snprintf(buf[2], 96, "tilt    %.2f deg (0 flat)", sn->tilt);
    snprintf(buf[3], 96, "x, y    %+.4f, %+.4f L_c", sn->x[0], sn->x[1]);
    snprintf(buf[4], 96, "gap     %.3g h (lowest blob)", sn->gap);
    char z0[32];
    snprintf(buf[5], 96, "start   z0 = %s L_c, flat", bac_format_double(z0, sn->height));
    for (int i = 0; i < 6; i++)
        rows[i] = buf[i];
    for (int i = 0; i < 6 && y < end; i++)
        tui_put(y++, x, w, i == 1 ? A_BOLD : 0, "%s", rows[i]);
}

void tui_evo_draw_info(tui_rect r, const tui_evo_snapshot *sn)
{
    static const char *qn[] = {"preview", "standard", "fine"};
    int q = sn->scene.quality >= 0 && sn->scene.quality <= 2 ? sn->scene.quality : 1;
    char title[64];
    snprintf(title, sizeof title, "integration: %s", qn[q]);
    tui_box(r, title, NULL);
    int x = r.x + 2, y = r.y + 1, w = r.w - 4, end = r.y + r.h - 1;
    if (y < end)
        tui_put(y++, x, w, 0, "rkck, tol 1e-6, %d frames a T", TUI_EVO_STEPS);
    if (y < end && sn->nblobs > 0)
        tui_put(y++, x, w, 0, "%d blobs, %d unknowns (3D)", sn->nblobs, 3 * sn->nblobs);
    if (y < end) {
        if (sn->paused)
            tui_put(y++, x, w, 0, "frame %ld, paused", sn->frames);
        else if (sn->target > 0)
            tui_put(y++, x, w, 0, "frame %ld, %.0f frames/s (asked %g)", sn->frames, sn->rate,
                    sn->target);
        else
            tui_put(y++, x, w, 0, "frame %ld, %.0f frames/s (max)", sn->frames, sn->rate);
    }
    if (y < end)
        tui_put(y++, x, w, A_DIM, "free above the wall z = 0, repulsion");
    if (y < end)
        tui_put(y++, x, w, A_DIM, "as bacillaria evolve --above-wall");
    if (y < end)
        tui_put(y++, x, w, A_DIM, "(docs/commands.md, tui)");
}
