/*
 * tui.c: the screen of the terminal explorer (tui.h, part 3); with
 * tui_draw.c (its drawing primitives) and tui_evolve_screen.c (the evolve
 * mode's screen) the only files of bacillaria that include curses.
 *
 * What it shows, from one tui_snapshot a frame (src/tui/tui_worker.c):
 *   - the colony in the lab frame, z up, drawn in braille (U+2800..): each
 *     rod a segment centre +- L_r/2 along its axis (bac_live_rods, lengths
 *     in L_c), the view centred on the centre of mass and scaled to the
 *     largest extent seen in this scene, with the centre-of-mass trail;
 *   - Omega(t) and U'_z(t) over the current period, braille line plots
 *     (this period bright, the rest of the previous one dim);
 *   - the anchored scene (key a; a held body, live.h) instead: a side view
 *     in the wall's frame (the wall along the bottom, the rods stacked
 *     from it, rod 1 clamped), Q(t) and P(t) plotted, and the summary
 *     Q_mean, Q_amplitude, epsilon, P_swim, the anchor's force and the
 *     current Q(t) (tui_summary_rows, tui_text.c), Q(t) on the status line;
 *   - the controls (value, unit, range from the parameter table; the title
 *     names a law other than the default, "table (best_sliding.csv)" for
 *     sliding data, whose unused controls are dim), the last
 *     period's summary, the resolution and what it is worth (the measured
 *     error of the preset), the steps per second achieved; a scene whose
 *     step takes longer than 1/30 s says so and shows its progress.
 *   - the evolve mode (key e, tui --evolve; tui.h, part 4): the panes of
 *     tui_evolve_screen.c (the path, height and tilt against t, the
 *     numbers now) beside the same controls, fed by the evolve worker
 *     (tui_evolve.c); each mode's worker is stopped and joined before the
 *     other one starts (run_mode).
 * What it does not do: step the solver (the worker thread does), decide
 * what a key means (tui_keys.c), print outside the screen.
 *
 * Threads: this is the UI thread. It reads the worker's state only through
 * tui_worker_snapshot (a copy under the worker's mutex) and posts requests;
 * it never waits for a solve. Frames are drawn at 20 per second (getch
 * times out at the next frame), and after every key that changed something.
 * Each frame is built on stdscr and written with one refresh().
 *
 * The terminal is restored on every way out: quit keys, SIGINT, SIGTERM,
 * SIGHUP, SIGQUIT (Ctrl-\ in cbreak mode) and SIGPIPE (the handlers only
 * set a flag; the loop sees it within a
 * frame, ends curses, then stops the worker), and errors after the screen
 * was opened. newterm is used instead of initscr so that a terminal that
 * cannot be opened is an error value, not an exit.
 */
#include <langinfo.h>
#include <locale.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <wchar.h>

#include "tui/tui.h"
#include "tui/tui_draw.h"

#define MIN_COLS 80
#define MIN_LINES 24
#define FRAME_SECONDS 0.05 /* 20 frames a second */
#define LIVE_STEP_SECONDS (1.0 / 30) /* slower than this is not "live" */
#define RIGHT_MIN 40
#define RIGHT_MAX 56

/* Measured relative errors of each quality preset, against the converged
 * line model (n_b = 52, K = 192), for the default scene (N = 16, L_r/h =
 * 8.7, N_lambda = 0.2); at N = 50 they are similar or smaller. From
 * README.md, section "Accuracy (measured)", table "Quality presets"
 * (`bacillaria bench --pareto`, data in screenshots/pareto.csv). Other
 * scenes: indicative, not measured. */
static const struct {
    const char *name;
    double u_swim, eta;
} preset_error[3] = {
    {"preview", 7e-3, 6.4e-3},
    {"standard", 1.0e-3, 2.6e-5},
    {"fine", 2.4e-4, 1.0e-4},
};


static volatile sig_atomic_t got_signal;

static void on_signal(int sig)
{
    got_signal = sig;
}


/* ---- the view's own state (UI thread) ---- */

typedef struct {
    unsigned long generation; /* of the extent below */
    double extent;            /* largest colony radius seen, L_c */
    double xlo, xhi;          /* anchored: the rods' x range seen, L_c */
    tui_message_line results; /* which result of w and g is on the message line */
} view;

/* ---- panes ---- */

/* The anchored colony (held body): a side view in the wall's frame, z up,
 * the wall z = 0 along the bottom (a braille line and a hatched row under
 * it), the rods stacked from it, rod 1 (clamped, its centre at x = 0)
 * magenta with a tick down to the wall. x is scaled to the range the rods
 * have swept in this scene, z to the stack; the dots are square unless the
 * stack would get less than a cell row (4 dots) a rod, where z is
 * stretched up to that (the title says by how much). */
static void draw_side(tui_rect r, const tui_snapshot *sn, view *v)
{
    const int N = sn->nrods;
    double half = 0.5 * bac_rods_of(&sn->scene)->aspect / sn->scene.nrods; /* L_r / 2 in L_c */
    char note[96], gap[32];
    snprintf(note, sizeof note, "t = %.2f T, gap %s h", sn->st.t,
             bac_format_double(gap, bac_scene_get(&sn->scene, "wall-gap")));
    int iw = r.w - 2, ih = r.h - 2;
    double lo = 0.0, hi = 0.0, top = 0.0;
    for (int n = 0; n < N; n++) {
        lo = fmin(lo, sn->rod_x[n] - half);
        hi = fmax(hi, sn->rod_x[n] + half);
        top = fmax(top, sn->rod_z[n]);
    }
    top += 0.5 / N; /* the top rod's upper surface: rods are h = L_c / N thick */
    if (v->generation != sn->generation || !(v->xhi > v->xlo)) {
        v->generation = sn->generation;
        v->xlo = lo;
        v->xhi = hi;
    }
    v->xlo = fmin(v->xlo, lo);
    v->xhi = fmax(v->xhi, hi);
    int ch = ih - 1; /* tui_canvas rows; the last inner row is the wall */
    if (iw < 4 || ch < 2) {
        tui_box(r, "side view above the wall", note);
        return;
    }
    double dw = 2.0 * iw, dh = 4.0 * ch;
    double sx = dw / (1.08 * (v->xhi - v->xlo)), szmax = (dh - 1) / (1.12 * top);
    double s = fmin(sx, szmax), sz = s;
    if (sz / N < 4.0) /* less than a cell row a rod: stretch z, as far as it fits */
        sz = fmax(s, fmin(4.0 * N, szmax));
    char title[96];
    if (sz > 1.05 * s)
        snprintf(title, sizeof title, "side view above the wall, z x%.1f", sz / s);
    else
        snprintf(title, sizeof title, "side view above the wall (z up)");
    tui_box(r, title, note);
    tui_canvas c;
    if (tui_canvas_init(&c, iw, ch))
        return;
    double xc = 0.5 * (v->xlo + v->xhi);
#define PX(xx) (0.5 * dw + ((xx) - xc) * s)
#define PZ(zz) (dh - 1 - (zz) * sz)
    tui_line(&c, 0, PZ(0.0), dw - 1, PZ(0.0), PAIR_TITLE, 1);
    if (N > 0)
        for (double z = 0.0; z < sn->rod_z[0]; z += 0.5 / sz)
            tui_dot(&c, (int)lround(PX(0.0)), (int)lround(PZ(z)), PAIR_TRAIL, 0);
    for (int n = 0; n < N; n++)
        tui_line(&c, PX(sn->rod_x[n] - half), PZ(sn->rod_z[n]), PX(sn->rod_x[n] + half),
             PZ(sn->rod_z[n]), n == 0 ? PAIR_ROD1 : n % 2 ? PAIR_ROD : PAIR_ROD2, 1);
#undef PX
#undef PZ
    tui_canvas_blit(&c, r.y + 1, r.x + 1);
    tui_canvas_free(&c);
    attr_t a = tui_attr(PAIR_TITLE) | A_DIM;
    attron(a);
    for (int i = 0; i < iw; i++)
        mvaddstr(r.y + ih, r.x + 1 + i, "╱");
    attroff(a);
    /* scale bar: 0.5 L_c along x, top left */
    int bar = (int)lround(0.5 * s / 2.0);
    if (bar >= 2 && bar < iw - 12) {
        attron(A_DIM);
        mvaddstr(r.y + 1, r.x + 2, "├");
        for (int i = 1; i < bar - 1; i++)
            mvaddstr(r.y + 1, r.x + 2 + i, "─");
        mvaddstr(r.y + 1, r.x + 1 + bar, "┤");
        attroff(A_DIM);
        tui_put(r.y + 1, r.x + 3 + bar, iw - bar - 3, A_DIM, "L_c/2");
    }
}

static void draw_colony(tui_rect r, const tui_snapshot *sn, view *v)
{
    if (sn->have_live && sn->st.held && sn->nrods > 0) {
        draw_side(r, sn, v);
        return;
    }
    char note[96] = "";
    if (sn->have_live)
        snprintf(note, sizeof note, "t = %.2f T, θ = %+.1f°", sn->st.t,
                 sn->st.theta * 180.0 / M_PI);
    tui_box(r, "colony, lab frame (z up)", note);
    int iw = r.w - 2, ih = r.h - 2;
    if (!sn->have_live || sn->nrods == 0 || iw < 4 || ih < 2) {
        if (sn->busy == TUI_BUSY_BUILD)
            tui_put(r.y + 1 + ih / 2, r.x + 2, iw - 2, 0, "planning the scene...");
        else if (sn->error[0])
            tui_put(r.y + 1 + ih / 2, r.x + 2, iw - 2, tui_attr(PAIR_ERROR), "no scene: see below");
        return;
    }
    double cx = sn->st.com_x, cz = sn->st.com_z;
    double half = 0.5 * bac_rods_of(&sn->scene)->aspect / sn->scene.nrods; /* L_r / 2 in L_c */
    double ext = 0.55;
    for (int n = 0; n < sn->nrods; n++) {
        double d = hypot(sn->rod_x[n] - cx, sn->rod_z[n] - cz) + half;
        if (d > ext)
            ext = d;
    }
    if (v->generation != sn->generation || !(v->extent > 0)) {
        v->generation = sn->generation;
        v->extent = ext;
    }
    if (ext > v->extent)
        v->extent = ext;
    tui_canvas c;
    if (tui_canvas_init(&c, iw, ih))
        return;
    double dw = 2.0 * iw, dh = 4.0 * ih;
    /* square dots when a cell is twice as tall as wide */
    double s = fmin(dw, dh) / (2.1 * v->extent);
#define PX(xx) (0.5 * dw + ((xx) - cx) * s)
#define PY(zz) (0.5 * dh - ((zz) - cz) * s)
    for (int i = 1; i < sn->trail_n; i++)
        tui_line(&c, PX(sn->trail_x[i - 1]), PY(sn->trail_z[i - 1]), PX(sn->trail_x[i]),
             PY(sn->trail_z[i]), PAIR_TRAIL, 0);
    for (int n = 0; n < sn->nrods; n++) {
        double x0 = sn->rod_x[n] - half * sn->rod_ax[n], z0 = sn->rod_z[n] - half * sn->rod_az[n];
        double x1 = sn->rod_x[n] + half * sn->rod_ax[n], z1 = sn->rod_z[n] + half * sn->rod_az[n];
        /* alternate colours so that neighbours can be told apart; rod 1
         * (the end the wave travels to) its own */
        tui_line(&c, PX(x0), PY(z0), PX(x1), PY(z1),
             n == 0 ? PAIR_ROD1 : n % 2 ? PAIR_ROD : PAIR_ROD2, 1);
    }
    tui_dot(&c, (int)lround(PX(cx)), (int)lround(PY(cz)), PAIR_TRAIL, 1);
#undef PX
#undef PY
    tui_canvas_blit(&c, r.y + 1, r.x + 1);
    tui_canvas_free(&c);
    /* scale bar: 0.5 L_c */
    int bar = (int)lround(0.5 * s / 2.0);
    if (bar >= 2 && bar < iw - 12) {
        attr_t a = A_DIM;
        attron(a);
        mvaddstr(r.y + ih, r.x + 2, "├");
        for (int i = 1; i < bar - 1; i++)
            mvaddstr(r.y + ih, r.x + 2 + i, "─");
        mvaddstr(r.y + ih, r.x + 1 + bar, "┤");
        attroff(a);
        tui_put(r.y + ih, r.x + 3 + bar, iw - bar - 3, A_DIM, "L_c/2");
    }
}

static void draw_plot(tui_rect r, const char *name, const char *unit, const double *val, int K,
                      int k, int symmetric, int pair)
{
    double lo = 0, hi = 0;
    for (int j = 0; j < K; j++) {
        if (val[j] < lo)
            lo = val[j];
        if (val[j] > hi)
            hi = val[j];
    }
    if (symmetric) {
        hi = fmax(fabs(lo), fabs(hi));
        lo = -hi;
    }
    char title[64], note[64] = "";
    snprintf(title, sizeof title, "%s %s", name, unit);
    if (K > 0)
        snprintf(note, sizeof note, "%+.3g..%+.3g", lo, hi);
    tui_box(r, title, note);
    int iw = r.w - 2, ih = r.h - 2;
    if (K < 2 || iw < 2 || ih < 1)
        return;
    if (!(hi - lo > 1e-300)) {
        hi = 1;
        lo = -1;
    }
    double pad = 0.06 * (hi - lo);
    lo -= pad;
    hi += pad;
    tui_canvas c;
    if (tui_canvas_init(&c, iw, ih))
        return;
    double dw = 2.0 * iw, dh = 4.0 * ih;
#define X(j) ((dw - 1) * (double)(j) / K)
#define Y(vv) ((dh - 1) * (hi - (vv)) / (hi - lo))
    for (int px = 0; px < (int)dw; px += 2)
        tui_dot(&c, px, (int)lround(Y(0.0)), pair, 2);
    /* previous period first (dim), this one over it */
    for (int j = k; j + 1 < K; j++)
        tui_line(&c, X(j), Y(val[j]), X(j + 1), Y(val[j + 1]), pair, 2);
    for (int j = 0; j + 1 < k; j++)
        tui_line(&c, X(j), Y(val[j]), X(j + 1), Y(val[j + 1]), pair, 1);
    if (k > 0)
        for (int py = 0; py < (int)dh; py += 3)
            tui_dot(&c, (int)lround(X(k - 1)), py, PAIR_TITLE, 0);
#undef X
#undef Y
    tui_canvas_blit(&c, r.y + 1, r.x + 1);
    tui_canvas_free(&c);
}

/* Where the controls were last drawn (the mouse maps clicks to rows). */
static tui_rect ctl_rect;

/* Control row under screen cell (y, x), or -1. */
static int control_at(int y, int x)
{
    if (x <= ctl_rect.x || x >= ctl_rect.x + ctl_rect.w - 1)
        return -1;
    int row = y - ctl_rect.y - 1;
    return row >= 0 && row < TUI_NCTL ? row : -1;
}

static void draw_controls(tui_rect r, const tui_state *s)
{
    char law[160], title[192] = "controls";
    tui_law_text(s, law, sizeof law);
    if (law[0])
        snprintf(title, sizeof title, "controls: %s", law);
    tui_box(r, title, "↑↓ ←→");
    int iw = r.w - 2;
    for (int c = 0; c < TUI_NCTL && c < r.h - 2; c++) {
        tui_control_text t;
        tui_describe(s, c, &t);
        int sel = c == s->selected;
        attr_t a = sel ? (tui_attr(PAIR_SELECT) | A_BOLD) : t.inactive ? A_DIM : 0;
        int y = r.y + 1 + c, x = r.x + 1;
        char value[64];
        snprintf(value, sizeof value, "%s%s%s", t.value, t.unit[0] ? " " : "", t.unit);
        tui_put(y, x, iw, a, "%s %-9s%-13s", sel ? "▸" : " ", t.label, value);
        tui_put(y, x + 24, iw - 24, sel ? A_BOLD : A_DIM, "%s", t.range);
    }
}

static void draw_summary(tui_rect r, const tui_snapshot *sn)
{
    const bac_live_state *st = &sn->st;
    char title[64];
    if (sn->have_live && st->have_period)
        snprintf(title, sizeof title, "period %d summary", st->periods);
    else
        snprintf(title, sizeof title, "period summary");
    tui_box(r, title, NULL);
    int iw = r.w - 2, x = r.x + 2;
    if (!sn->have_live)
        return;
    if (!st->have_period) {
        tui_put(r.y + 1, x, iw - 2, 0, "first period: sample %d of %d", st->k, st->K);
        int bw = iw - 4;
        if (bw > 2 && st->K > 0) {
            int fill = (int)((double)bw * st->k / st->K);
            for (int i = 0; i < bw; i++)
                mvaddstr(r.y + 2, x + i, i < fill ? "█" : "░");
        }
        tui_put(r.y + 3, x, iw - 2, A_DIM, "the summary appears when it is in");
        tui_row rows[1];
        if (tui_summary_rows(st, rows, 1) == 1 && r.h - 2 >= 5) /* held: Q(t) now */
            tui_put(r.y + 5, x, iw - 2, 0, "%-11s %+.4e %s", rows[0].name, rows[0].value,
                rows[0].unit);
        return;
    }
    tui_row rows[8];
    int n = tui_summary_rows(st, rows, 8);
    /* the held rows' names and units are longer: a digit less */
    int nw = st->held ? 11 : 10, digits = st->held ? 4 : 5;
    for (int i = 0; i < n && i < r.h - 2; i++)
        if (rows[i].zero_by) /* below round-off: 0, saying why */
            tui_put(r.y + 1 + i, x, iw - 2, rows[i].bold ? A_BOLD : 0, "%-*s  0 (%s) %s", nw,
                rows[i].name, rows[i].zero_by, rows[i].unit);
        else
            tui_put(r.y + 1 + i, x, iw - 2, rows[i].bold ? A_BOLD : 0, "%-*s %+.*e %s", nw,
                rows[i].name, digits, rows[i].value, rows[i].unit);
}

/* 0.001 -> "1e-3", 0.00024 -> "2.4e-4". */
static const char *short_exp(char buf[16], double v)
{
    int e = (int)floor(log10(v));
    double m = v / pow(10.0, e);
    if (fabs(m - round(m)) < 1e-9)
        snprintf(buf, 16, "%.0fe%d", m, e);
    else
        snprintf(buf, 16, "%.1fe%d", m, e);
    return buf;
}

static void draw_resolution(tui_rect r, const tui_snapshot *sn, const view *v)
{
    (void)v;
    int q = sn->scene.quality >= 0 && sn->scene.quality <= 2 ? sn->scene.quality : 1;
    char title[64];
    snprintf(title, sizeof title, "resolution: %s", preset_error[q].name);
    tui_box(r, title, NULL);
    int iw = r.w - 2, x = r.x + 2, y = r.y + 1, w = iw - 2;
    const bac_live_state *st = &sn->st;
    if (!sn->have_live) {
        if (sn->busy == TUI_BUSY_BUILD)
            tui_put(y, x, w, 0, "planning the scene...");
        return;
    }
    /* every line only inside the box: at 80x24 it has two rows, and a
     * scene too slow to step live says so before what its preset is worth */
    const int end = r.y + r.h - 1;
    double now = tui_now();
    double busy = sn->busy == TUI_BUSY_STEP ? now - sn->busy_since : 0;
    int slow = st->step_seconds > LIVE_STEP_SECONDS || busy > LIVE_STEP_SECONDS;
    int scarce = slow && r.h - 2 < 5;
    if (y < end)
        tui_put(y++, x, w, 0, "%d blobs/rod, K %d, %d unknowns", st->layout.blobs_per_rod, st->K,
            st->unknowns);
    char eu[16], ee[16];
    if (scarce)
        ; /* the warning below needs the rows */
    else if (y < end && st->held) /* the presets' errors were measured for the swimmer */
        tui_put(y++, x, w, A_DIM, "anchored: errors measured free only");
    else if (y < end)
        tui_put(y++, x, w, A_DIM, "measured: U_swim ±%s, eta ±%s",
            short_exp(eu, preset_error[q].u_swim), short_exp(ee, preset_error[q].eta));
    /* the line model's own error against surface-resolved rods (README,
     * "Model error: line against rings"); the rings model is the reference */
    if (y < end && !scarce && !st->held && st->layout.model == BAC_ROD_LINE)
        tui_put(y++, x, w, A_DIM, "vs surface rods: U 1.6%%, eta 13%%");
    if (slow) {
        double ms = 1e3 * fmax(st->step_seconds, busy);
        char what[96];
        snprintf(what, sizeof what, "scene too large to step live: %s%.0f ms a step",
                 busy > st->step_seconds ? "> " : "", ms);
        int one = (int)strlen(what) <= w;
        if (one || y + 1 >= end) {
            if (y < end)
                tui_put(y++, x, w, tui_attr(PAIR_WARN) | A_BOLD, "%s", what);
        } else {
            tui_put(y++, x, w, tui_attr(PAIR_WARN) | A_BOLD, "scene too large to step live:");
            tui_put(y++, x, w, tui_attr(PAIR_WARN) | A_BOLD, "%s%.0f ms a step",
                busy > st->step_seconds ? "> " : "", ms);
        }
        if (y < r.y + r.h - 1) {
            int k = sn->busy == TUI_BUSY_STEP ? st->k + 1 : st->k;
            int n = tui_put(y, x, w, 0, "sample %d of %d ", k, st->K);
            int bw = w - n;
            if (bw > 2 && st->K > 0) {
                int fill = (int)((double)bw * k / st->K);
                for (int i = 0; i < bw; i++)
                    mvaddstr(y, x + n + i, i < fill ? "█" : "░");
            }
            y++;
        }
    }
    if (!slow && y < r.y + r.h - 1) {
        if (sn->paused)
            tui_put(y++, x, w, 0, "step %.2f ms, paused", 1e3 * st->step_seconds);
        else if (sn->target > 0)
            tui_put(y++, x, w, 0, "step %.2f ms, %.0f steps/s (asked %g)", 1e3 * st->step_seconds,
                sn->rate, sn->target);
        else
            tui_put(y++, x, w, 0, "step %.2f ms, %.0f steps/s (max)", 1e3 * st->step_seconds, sn->rate);
    }
    /* what the blob rod is, where there is room */
    const bac_layout *l = &st->layout;
    static const char *rule[] = {"calibrated", "calibrated n_b", "given", "uncalibrated"};
    if (y < r.y + r.h - 1)
        tui_put(y++, x, w, A_DIM, "a %.3g h, s %.3g h, %s", l->blob_radius, l->blob_spacing,
            rule[l->rule >= 0 && l->rule <= 3 ? l->rule : 3]);
    if (y < r.y + r.h - 1 && isfinite(l->err_par))
        tui_put(y++, x, w, A_DIM, "rod vs cylinder: %+.1f%% %+.1f%% %+.1f%%", 100 * l->err_par,
            100 * l->err_perp, 100 * l->err_rot);
    if (y < r.y + r.h - 1 && isfinite(l->err_par))
        tui_put(y++, x, w, A_DIM, "  (friction along, across, rotation)");
}

static const char *help_lines[] = {
    "bacillaria tui: a sliding colony swimming in Stokes flow",
    "",
    "Up Down  (k j, Tab)       select a control",
    "Left Right  (h l, - +)    change it by a fine step",
    "Shift-Left Right, PgUp PgDn  (< >)   a coarse step",
    "Home  (0)                 the selected control's default",
    "space  (p)                pause / run",
    ".  (s)                    solve one sample (pauses)",
    "r                         reset: t = 0, same scene",
    "w                         write the last period's files",
    "                          (summary.json, timeseries.csv)",
    "g                         render this instant (PNG, OpenGL)",
    "a                         anchored scene: the wall on / off",
    "e                         evolve: in time above the wall",
    "?                         this help; any key closes it",
    "q, Ctrl-C                 quit",
    "",
    "Colony: lab frame, z up; rod 1 magenta; the centre of",
    "mass leaves a yellow trail. Plots: this period bright,",
    "the rest of the last one dim. Units: L_c = N h, T.",
    "Changing N_lambda, L_r/h, N, alpha, quality, c2, p2 or gap",
    "starts the scene again at t = 0; speed does not. c2, p2:",
    "the waveform's second harmonic; with it the colony turns,",
    "and anchored it pumps. Anchored (a): a side view, the wall",
    "at the bottom, rod 1 clamped; plots Q(t) (the flux, +x)",
    "and P(t); the summary Q_mean, epsilon, P_swim, the anchor.",
};

static const char *help_evolve_lines[] = {
    "bacillaria tui, evolve: the colony above the wall in time",
    "",
    "Up Down  (k j, Tab)       select a control",
    "Left Right  (h l, - +)    change it by a fine step",
    "Shift-Left Right, PgUp PgDn  (< >)   a coarse step",
    "Home  (0)                 the selected control's default",
    "space  (p)                pause / run",
    ".  (s)                    one frame (pauses)",
    "r                         start again from z0 at t = 0",
    "v                         the path: side (x-z) or top (x-y) view",
    "e                         back to the period explorer",
    "?                         this help; any key closes it",
    "q, Ctrl-C                 quit",
    "",
    "The free colony starts lying flat, its centre at z0 above",
    "the wall z = 0, and is integrated in time (bacillaria evolve",
    "--above-wall; rkck, tol 1e-6, 24 frames a period). Changing",
    "N_lambda, L_r/h, N, alpha, quality, c2, p2 or z0 starts it",
    "again from z0 at t = 0. Charts: the centre's height z and",
    "the tilt of the colony's plane to the wall (0 lying flat,",
    "90 standing) against t. Units: L_c = N h, T, degrees.",
};

static void draw_help(int evolve)
{
    const char **help = evolve ? help_evolve_lines : help_lines;
    int n = evolve ? (int)(sizeof help_evolve_lines / sizeof help_evolve_lines[0])
                   : (int)(sizeof help_lines / sizeof help_lines[0]);
    int w = 64, h = n + 2;
    if (w > COLS - 2)
        w = COLS - 2;
    if (h > LINES - 2)
        h = LINES - 2;
    tui_rect r = {(LINES - h) / 2, (COLS - w) / 2, h, w};
    for (int y = 0; y < h; y++)
        mvhline(r.y + y, r.x, ' ', w);
    tui_box(r, "help", "any key closes");
    for (int i = 0; i < n && i < h - 2; i++)
        tui_put(r.y + 1 + i, r.x + 2, w - 4, i == 0 ? A_BOLD : 0, "%s", help[i]);
}

static void draw_too_small(void)
{
    const char *msg = "terminal too small";
    int y = LINES / 2 - 1;
    tui_put(y < 0 ? 0 : y, 0, COLS, A_BOLD, "%s", msg);
    tui_put(y + 1 < LINES ? y + 1 : 0, 0, COLS, 0, "%dx%d, need %dx%d", COLS, LINES, MIN_COLS,
        MIN_LINES);
    tui_put(y + 2 < LINES ? y + 2 : 0, 0, COLS, A_DIM, "q quits");
}

/* The message line: refusal > error > the results of w and g, each in
 * turn (tui_message_pick) > the one in hand > help of the control. */
static void draw_message(const tui_state *s, const tui_snapshot *sn, view *v,
                         const tui_options *o)
{
    int my = LINES - 2;
    double now = tui_now();
    /* w and g asked (tui_worker_write and _render set jobs at once) or at work */
    int render = sn->busy == TUI_BUSY_RENDER ||
                 (sn->busy != TUI_BUSY_WRITE && (sn->jobs & TUI_JOB_RENDER));
    int in_hand = sn->jobs || sn->busy == TUI_BUSY_WRITE || sn->busy == TUI_BUSY_RENDER;
    const char *result = NULL;
    if (s->message[0])
        tui_put(my, 1, COLS - 2, tui_attr(PAIR_WARN) | A_BOLD, "%s", s->message);
    else if (sn->error[0])
        tui_put(my, 1, COLS - 2, tui_attr(PAIR_ERROR) | A_BOLD, "error: %s", sn->error);
    else if ((result = tui_message_pick(&v->results, sn, now)))
        tui_put(my, 1, COLS - 2,
            strncmp(result, "wrote", 5) && strncmp(result, "rendered", 8)
                ? tui_attr(PAIR_WARN)
                : tui_attr(PAIR_GOOD) | A_BOLD,
            "%s", result);
    else if (in_hand && render)
        tui_put(my, 1, COLS - 2, 0, "rendering t = %.3f T to %s ... (its period, the flow)",
            sn->st.t, o->out_dir);
    else if (in_hand)
        tui_put(my, 1, COLS - 2, 0, "writing to %s ...", o->out_dir);
    else {
        tui_control_text t;
        tui_describe(s, s->selected, &t);
        tui_put(my, 1, COLS - 2, A_DIM, "%s: %s", t.label, t.help);
    }

}

/* The status line: state, time and sample, rate, work in hand, keys. */
static void draw_status(const tui_state *s, const tui_snapshot *sn)
{
    int sy = LINES - 1;
    const char *state = sn->busy == TUI_BUSY_BUILD ? "planning"
                        : s->paused                 ? "paused"
                                                    : "running";
    int n = tui_put(sy, 1, COLS - 2, A_REVERSE | A_BOLD, " %s ", state);
    if (sn->have_live)
        n += tui_put(sy, 1 + n, COLS - 2 - n, 0, " t = %.3f T, sample %d/%d of period %d, %.0f steps/s",
                 sn->st.t, sn->st.k, sn->st.K, sn->st.periods + 1, s->paused ? 0.0 : sn->rate);
    if (sn->have_live && sn->st.held)
        n += tui_put(sy, 1 + n, COLS - 2 - n, 0, ", Q(t) %+.3e", sn->st.Q);
    if (sn->busy == TUI_BUSY_WRITE || sn->busy == TUI_BUSY_RENDER) /* w or g at work (a
                                    render of a large scene: its period) */
        n += tui_put(sy, 1 + n, COLS - 2 - n, A_BOLD, "  %s, %.0f s",
                 sn->busy == TUI_BUSY_RENDER ? "rendering" : "writing", tui_now() - sn->busy_since);
    const char *keys = "? help  q quit";
    int kw = (int)strlen(keys);
    if (COLS - 1 - kw > n + 2)
        tui_put(sy, COLS - 1 - kw, kw, A_DIM, "%s", keys);

}

static void draw(const tui_state *s, const tui_snapshot *sn, view *v, const tui_options *o)
{
    erase();
    if (COLS < MIN_COLS || LINES < MIN_LINES) {
        draw_too_small();
        refresh();
        return;
    }
    int H = LINES - 2; /* two lines at the bottom: message, status */
    int RW = COLS * 2 / 5;
    if (RW < RIGHT_MIN)
        RW = RIGHT_MIN;
    if (RW > RIGHT_MAX)
        RW = RIGHT_MAX;
    int LW = COLS - RW;
    int ph = H / 3 < 7 ? 7 : H / 3;
    tui_rect colony = {0, 0, H - ph, LW};
    tui_rect pom = {H - ph, 0, ph, LW / 2};
    tui_rect puz = {H - ph, LW / 2, ph, LW - LW / 2};
    tui_rect ctl = {0, LW, TUI_NCTL + 2, RW};
    ctl_rect = ctl; /* for the mouse */
    tui_rect sum = {ctl.h, LW, 8, RW};
    tui_rect res = {ctl.h + sum.h, LW, H - ctl.h - sum.h, RW};

    draw_colony(colony, sn, v);
    int K = sn->have_live ? sn->K : 0;
    if (sn->have_live && sn->st.held) { /* anchored: what it pumps, what it costs */
        draw_plot(pom, "Q(t)", "L_c^3/T", sn->q, K, sn->st.k, 1, PAIR_OMEGA);
        draw_plot(puz, "P(t)", "mu L_c^3/T^2", sn->power, K, sn->st.k, 0, PAIR_UZ);
    } else {
        draw_plot(pom, "Omega(t)", "1/T", sn->omega, K, sn->st.k, 1, PAIR_OMEGA);
        draw_plot(puz, "U'_z(t)", "L_c/T", sn->uz, K, sn->st.k, 0, PAIR_UZ);
    }
    draw_controls(ctl, s);
    draw_summary(sum, sn);
    draw_resolution(res, sn, v);

    draw_message(s, sn, v, o);
    draw_status(s, sn);
    if (s->help)
        draw_help(0);
    refresh();
}

/* The evolve mode's message line: a refusal > why it stopped > the
 * selected control's help. */
static void draw_evolve_message(const tui_state *s, const tui_evo_snapshot *sn)
{
    int my = LINES - 2;
    if (s->message[0])
        tui_put(my, 1, COLS - 2, tui_attr(PAIR_WARN) | A_BOLD, "%s", s->message);
    else if (sn->error[0])
        tui_put(my, 1, COLS - 2, tui_attr(PAIR_ERROR) | A_BOLD, "stopped: %s", sn->error);
    else {
        tui_control_text t;
        tui_describe(s, s->selected, &t);
        tui_put(my, 1, COLS - 2, A_DIM, "%s: %s", t.label, t.help);
    }
}

static void draw_evolve_status(const tui_state *s, const tui_evo_snapshot *sn)
{
    int sy = LINES - 1;
    const char *state = sn->state == TUI_EVO_FAILED     ? "stopped"
                        : sn->state == TUI_EVO_PLANNING ? "starting"
                        : s->paused                      ? "paused"
                                                         : "running";
    int n = tui_put(sy, 1, COLS - 2, A_REVERSE | A_BOLD, " evolve: %s ", state);
    if (sn->frames > 0)
        n += tui_put(sy, 1 + n, COLS - 2 - n, 0, " t = %.3f T, frame %ld, %.0f frames/s", sn->t,
                     sn->frames, s->paused ? 0.0 : sn->rate);
    const char *keys = "e period  ? help  q quit";
    int kw = (int)strlen(keys);
    if (COLS - 1 - kw > n + 2)
        tui_put(sy, COLS - 1 - kw, kw, A_DIM, "%s", keys);
}

/* The evolve mode's screen: the path and the charts on the left, the
 * controls, the numbers now and the integration on the right. */
static void draw_evolve(const tui_state *s, const tui_evo_snapshot *sn)
{
    erase();
    if (COLS < MIN_COLS || LINES < MIN_LINES) {
        draw_too_small();
        refresh();
        return;
    }
    int H = LINES - 2;
    int RW = COLS * 2 / 5;
    RW = RW < RIGHT_MIN ? RIGHT_MIN : RW > RIGHT_MAX ? RIGHT_MAX : RW;
    int LW = COLS - RW;
    int ch = H * 3 / 10 < 7 ? 7 : H * 3 / 10; /* a chart's height */
    tui_rect path = {0, 0, H - 2 * ch, LW};
    tui_rect height = {H - 2 * ch, 0, ch, LW};
    tui_rect tilt = {H - ch, 0, ch, LW};
    tui_rect ctl = {0, LW, TUI_NCTL + 2, RW};
    ctl_rect = ctl;
    tui_rect now = {ctl.h, LW, 8, RW};
    tui_rect info = {ctl.h + now.h, LW, H - ctl.h - now.h, RW};
    tui_evo_draw_path(path, sn, s->view_top);
    tui_evo_draw_charts(height, tilt, sn);
    draw_controls(ctl, s);
    tui_evo_draw_now(now, sn);
    tui_evo_draw_info(info, sn);
    draw_evolve_message(s, sn);
    draw_evolve_status(s, sn);
    if (s->help)
        draw_help(1);
    refresh();
}

static int map_key(int ch)
{
    switch (ch) {
    case KEY_UP: return TUI_KEY_UP;
    case KEY_DOWN: return TUI_KEY_DOWN;
    case KEY_LEFT: return TUI_KEY_LEFT;
    case KEY_RIGHT: return TUI_KEY_RIGHT;
    case KEY_SLEFT: return TUI_KEY_SLEFT;
    case KEY_SRIGHT: return TUI_KEY_SRIGHT;
    case KEY_PPAGE: return TUI_KEY_PPAGE;
    case KEY_NPAGE: return TUI_KEY_NPAGE;
    case KEY_HOME: return TUI_KEY_HOME;
    case KEY_RESIZE: return TUI_KEY_RESIZE;
    case KEY_BTAB: return TUI_KEY_UP;
    case KEY_ENTER: return '\n';
    default: return ch >= KEY_MIN ? 0 : ch;
    }
}

static void init_colors(void)
{
    tui_colors_ok = has_colors() && start_color() == OK;
    if (!tui_colors_ok)
        return;
    short bg = use_default_colors() == OK ? -1 : COLOR_BLACK;
    init_pair(PAIR_ROD, COLOR_CYAN, bg);
    init_pair(PAIR_ROD1, COLOR_MAGENTA, bg);
    init_pair(PAIR_ROD2, COLOR_WHITE, bg);
    init_pair(PAIR_TRAIL, COLOR_YELLOW, bg);
    init_pair(PAIR_OMEGA, COLOR_GREEN, bg);
    init_pair(PAIR_UZ, COLOR_CYAN, bg);
    init_pair(PAIR_TITLE, COLOR_BLUE, bg);
    init_pair(PAIR_ERROR, COLOR_RED, bg);
    init_pair(PAIR_GOOD, COLOR_GREEN, bg);
    init_pair(PAIR_WARN, COLOR_YELLOW, bg);
    init_pair(PAIR_SELECT, COLOR_YELLOW, bg);
}

/* Wait for a key until the next frame is due (at most 50 ms); the
 * TUI_ACT_* bits it makes, or -1 for none. *ch: the key. */
static long next_action(tui_state *s, double next, int *ch)
{
    int ms = (int)((next - tui_now()) * 1e3);
    timeout(ms < 0 ? 0 : ms > 50 ? 50 : ms);
    *ch = getch();
    if (*ch == ERR)
        return -1;
    if (*ch == KEY_MOUSE) {
        MEVENT me;
        if (getmouse(&me) != OK)
            return -1;
        int wheel = (me.bstate & BUTTON4_PRESSED) ? 1 : 0;
#ifdef BUTTON5_PRESSED
        if (me.bstate & BUTTON5_PRESSED)
            wheel = -1;
#endif
        return tui_handle_click(s, control_at(me.y, me.x), wheel);
    }
    unsigned act = tui_handle_key(s, map_key(*ch));
    if (*ch == KEY_RESIZE)
        clearok(curscr, TRUE);
    return act;
}

/* What a loop returns: the user quit (or a signal came), or the mode changed. */
enum { LOOP_QUIT = 1, LOOP_MODE = 0 };

/* The period explorer's loop, until quit, a signal, or e (the mode). */
static int run_loop(tui_state *s, tui_worker *w, const tui_options *o)
{
    tui_snapshot sn;
    memset(&sn, 0, sizeof sn);
    view v;
    memset(&v, 0, sizeof v);
    double next = 0;
    int dirty = 1, ret = LOOP_QUIT;
    const char *out_dir = o->out_dir ? o->out_dir : "bacillaria-out";
    while (!got_signal) {
        double now = tui_now();
        if (dirty || now >= next) {
            tui_worker_snapshot(w, &sn);
            if (sn.paused && !s->paused)
                s->paused = 1; /* the worker stopped after a failure */
            draw(s, &sn, &v, o);
            next = now + FRAME_SECONDS;
            dirty = 0;
        }
        int ch;
        long got = next_action(s, next, &ch);
        if (got < 0)
            continue;
        unsigned act = (unsigned)got;
        if (act & TUI_ACT_QUIT)
            break;
        if (act & TUI_ACT_MODE) {
            ret = LOOP_MODE;
            break;
        }
        if (act & TUI_ACT_RESTART)
            tui_worker_set_scene(w, &s->scene);
        if (act & TUI_ACT_SPEED)
            tui_worker_set_speed(w, tui_speed_value(s->speed));
        if (act & TUI_ACT_PAUSE)
            tui_worker_set_paused(w, s->paused);
        if (act & TUI_ACT_STEP)
            tui_worker_step(w);
        if (act & TUI_ACT_WRITE)
            tui_worker_write(w, out_dir, o->run_extra);
        if (act & TUI_ACT_RENDER)
            tui_worker_render(w, out_dir);
        if (act)
            dirty = 1;
    }
    tui_snapshot_free(&sn);
    return ret;
}

/* The evolve mode's loop (tui.h, part 4), until quit, a signal, or e. */
static int evolve_loop(tui_state *s, tui_evolver *w)
{
    tui_evo_snapshot sn;
    memset(&sn, 0, sizeof sn);
    double next = 0;
    int dirty = 1, ret = LOOP_QUIT;
    while (!got_signal) {
        double now = tui_now();
        if (dirty || now >= next) {
            tui_evolver_snapshot(w, &sn);
            draw_evolve(s, &sn);
            next = now + FRAME_SECONDS;
            dirty = 0;
        }
        int ch;
        long got = next_action(s, next, &ch);
        if (got < 0)
            continue;
        unsigned act = (unsigned)got;
        if (act & TUI_ACT_QUIT)
            break;
        if (act & TUI_ACT_MODE) {
            ret = LOOP_MODE;
            break;
        }
        if (act & TUI_ACT_RESTART)
            tui_evolver_set_scene(w, &s->scene, s->height);
        if (act & TUI_ACT_SPEED)
            tui_evolver_set_speed(w, tui_speed_value(s->speed));
        if (act & TUI_ACT_PAUSE)
            tui_evolver_set_paused(w, s->paused);
        if (act & TUI_ACT_STEP)
            tui_evolver_step(w);
        if (act)
            dirty = 1;
    }
    tui_evo_snapshot_free(&sn);
    return ret;
}

/* One mode's worker and loop: LOOP_QUIT or LOOP_MODE; BAC_ENOMEM in *st
 * when its thread cannot be had. */
static int run_mode(tui_state *s, const tui_options *o, bac_status *st, bac_err *err)
{
    int ret;
    if (s->evolve) {
        tui_evolver *e = tui_evolver_start(&s->scene, s->height, o->opts.threads,
                                           tui_speed_value(s->speed), s->paused, err);
        if (!e) {
            *st = BAC_ENOMEM;
            return LOOP_QUIT;
        }
        ret = evolve_loop(s, e);
        if (ret == LOOP_QUIT)
            endwin(); /* the terminal first, then the worker (a solve may end late) */
        tui_evolver_stop(e, 1.0);
    } else {
        tui_worker *w = tui_worker_start(&s->scene, &o->opts, tui_speed_value(s->speed),
                                         s->paused, err);
        if (!w) {
            *st = BAC_ENOMEM;
            return LOOP_QUIT;
        }
        ret = run_loop(s, w, o);
        if (ret == LOOP_QUIT)
            endwin();
        tui_worker_stop(w, 1.0);
    }
    return ret;
}

bac_status bac_tui_run(const tui_options *o, bac_err *err)
{
    if (!isatty(STDIN_FILENO) || !isatty(STDOUT_FILENO))
        return bac_fail(err, BAC_EINPUT,
                        "tui: needs a terminal on standard input and output "
                        "(for a pipe or a script, use bacillaria run)");
    setlocale(LC_ALL, "");
    if (strcmp(nl_langinfo(CODESET), "UTF-8"))
        setlocale(LC_CTYPE, "C.UTF-8"); /* braille and box drawing need UTF-8 */

    tui_state s;
    tui_state_init(&s, &o->scene);
    s.speed = tui_speed_index(o->steps_per_second);
    s.evolve = o->evolve;
    if (o->height > 0)
        s.height = o->height;

    got_signal = 0;
    /* every signal that ends the program by default and can be caught;
     * installed before newterm, so curses leaves them to us */
    static const int sigs[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE};
    enum { NSIG_TUI = sizeof sigs / sizeof sigs[0] };
    struct sigaction sa, old[NSIG_TUI];
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    for (int i = 0; i < NSIG_TUI; i++)
        sigaction(sigs[i], &sa, &old[i]);

    bac_status st = BAC_OK;
    SCREEN *scr = newterm(NULL, stdout, stdin);
    if (!scr) {
        const char *term = getenv("TERM");
        st = bac_fail(err, BAC_EINPUT, "tui: cannot open the terminal (TERM=%s)",
                      term ? term : "unset");
        goto restore;
    }
    set_term(scr);
    cbreak();
    noecho();
    nonl();
    keypad(stdscr, TRUE);
    /* the mouse where the terminal has it: click selects a control, the
     * wheel changes it */
    mousemask(BUTTON1_CLICKED | BUTTON1_PRESSED | BUTTON4_PRESSED
#ifdef BUTTON5_PRESSED
                  | BUTTON5_PRESSED
#endif
              ,
              NULL);
    mouseinterval(0);
    set_escdelay(25);
    curs_set(0);
    init_colors();

    /* each mode its worker, stopped and joined before the other starts */
    while (!got_signal && run_mode(&s, o, &st, err) == LOOP_MODE && !st)
        ;

    if (!isendwin()) /* a mode's loop that quit has ended it already */
        endwin();
    delscreen(scr);
restore:
    for (int i = 0; i < NSIG_TUI; i++)
        sigaction(sigs[i], &old[i], NULL);
    return st;
}

int bac_tui_signal(void)
{
    return got_signal;
}
