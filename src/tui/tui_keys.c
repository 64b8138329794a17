/*
 * tui_keys.c: what each key of the explorer does, as pure logic (tui.h).
 *
 * tui_handle_key(state, key) edits a tui_state and returns TUI_ACT_* bits;
 * the main loop (tui.c) turns them into worker requests and redraws. No
 * curses here (keys are ASCII or the TUI_KEY_* codes), no threads, no
 * printing, no allocation: tests/test_tui_keys.c drives it directly.
 *
 * Sliders: N_lambda, L_r/h, N and alpha take their range, unit and default
 * from the parameter table (bac_params); an open end of a range (aspect
 * > 0, alpha < 1) stops one fine step inside it. Values move on a grid of
 * the fine step, kept as integer / (1 / step), so 8.7 stays the double
 * 8.7 that `bacillaria run --aspect 8.7` reads. A value the scene as a whole
 * would refuse (bac_scene_layout: e.g. a rod too short for its blobs) is
 * not taken; state->message says why. quality cycles through its words;
 * speed climbs a ladder of steps per second ending in "as fast as
 * possible". Every scene change asks for a rebuild (TUI_ACT_RESTART):
 * bac_live is planned for one scene; speed changes do not.
 *
 * The anchored scene (docs/model.md section 10): key a turns the scene's wall
 * on or off, a scene change like the others. The scene refuses a gap
 * without the wall, so the gap control is refused while the wall is off
 * (the message says to press a), and toggling off keeps the gap in
 * state->wall_gap to give it back when the wall comes on again.
 *
 * Sliding data (the law "table", `tui --sliding FILE|DIR`, a law kind with
 * BAC_SLIDING_DATA): the data give every L_n(t), so N_lambda, alpha, c2
 * and p2 are shown as unused and refuse to move; the data's columns fix N,
 * and their L were read in L_r of the starting L_r/h, so N and L_r/h are
 * fixed too (a refusal says to start again with other flags): what runs
 * is always what `bacillaria run` with the same flags runs. There is no
 * control for the law itself.
 *
 * The evolve mode (key e; tui.h, part 4): the same scene sliders (each a
 * restart from t = 0), the gap's row the start height z0 in L_c (fine
 * 0.1, coarse 1, in [TUI_EVO_HEIGHT_MIN, TUI_EVO_HEIGHT_MAX]), v the
 * path's view; the anchored colony (a), w and g belong to the period
 * explorer and are refused there with a message saying so.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "model/body.h"
#include "model/kinds.h"
#include "model/scene.h"
#include "model/sliding.h"
#include "kinds/sliding_table.h"
#include "tui/tui.h"

/* Steps per second; the last rung (0) is "as fast as possible". */
static const double speeds[] = {1, 2, 5, 10, 20, 30, 60, 120, 250, 500, 1000, 0};
#define NSPEEDS ((int)(sizeof speeds / sizeof speeds[0]))
#define SPEED_DEFAULT 6 /* 60 steps/s */

typedef struct {
    const char *label;
    const char *param; /* bac_params name, NULL for speed and the harmonic */
    double fine, coarse;
} control_def;

static const control_def controls[TUI_NCTL] = {
    [TUI_CTL_NLAMBDA] = {"N_lambda", "nlambda", 0.05, 0.5},
    [TUI_CTL_ASPECT] = {"L_r/h", "aspect", 0.1, 1.0},
    [TUI_CTL_NRODS] = {"N", "nrods", 1, 10},
    [TUI_CTL_AMPLITUDE] = {"alpha", "amplitude", 0.01, 0.1},
    [TUI_CTL_QUALITY] = {"quality", "quality", 1, 1},
    [TUI_CTL_HARM2] = {"c2", NULL, 0.05, 0.25},
    [TUI_CTL_PHASE2] = {"p2", NULL, 15, 90},
    [TUI_CTL_GAP] = {"gap", "wall-gap", 0.05, 0.5},
    [TUI_CTL_SPEED] = {"speed", NULL, 1, 3},
};

/* ---- the waveform's second harmonic (the scene's waveform, k = 2) ----- */

/* Its range: c2 in [-1, 1] (relative to the first harmonic's 1), p2 in
 * [-180, 180] degrees; an even harmonic breaks the half-period symmetry,
 * so the colony turns (dtheta in the summary). */
static const double HARM_LO[2] = {-1.0, -180.0}, HARM_HI[2] = {1.0, 180.0};

static int harm_index(int control) { return control == TUI_CTL_HARM2 ? 0 : 1; }

static int is_harmonic(int control)
{
    return control == TUI_CTL_HARM2 || control == TUI_CTL_PHASE2;
}

static int term2(const bac_waveform *w)
{
    for (int j = 0; j < w->n; j++)
        if (w->k[j] == 2)
            return j;
    return -1;
}

static double harm_get(const bac_scene *sc, int control)
{
    int j = term2(bac_scene_waveform(sc));
    if (j < 0)
        return 0.0;
    return harm_index(control) == 0 ? bac_scene_waveform(sc)->c[j] : bac_scene_waveform(sc)->p[j];
}

/* Set c2 or p2; the term is dropped again when both are 0 (so the default
 * stays the pure sine, exactly). */
static void harm_set(bac_scene *sc, int control, double v)
{
    bac_waveform *w = bac_scene_waveform(sc);
    int j = term2(w);
    if (j < 0) {
        if (v == 0.0 || w->n == BAC_WAVEFORM_MAX)
            return;
        j = w->n++;
        w->k[j] = 2;
        w->c[j] = w->p[j] = 0.0;
    }
    if (harm_index(control) == 0)
        w->c[j] = v;
    else
        w->p[j] = v;
    if (w->c[j] == 0.0 && w->p[j] == 0.0) {
        for (int i = j; i + 1 < w->n; i++) {
            w->k[i] = w->k[i + 1];
            w->c[i] = w->c[i + 1];
            w->p[i] = w->p[i + 1];
        }
        w->n--;
        w->k[w->n] = 0; /* the free slot as the parser leaves it */
        w->c[w->n] = w->p[w->n] = 0.0;
    }
}

int tui_speed_count(void)
{
    return NSPEEDS;
}

double tui_speed_value(int index)
{
    if (index < 0)
        index = 0;
    if (index >= NSPEEDS)
        index = NSPEEDS - 1;
    return speeds[index];
}

int tui_speed_index(double sps)
{
    if (!(sps > 0))
        return NSPEEDS - 1;
    int best = 0;
    for (int i = 1; i < NSPEEDS - 1; i++)
        if (fabs(log(speeds[i] / sps)) < fabs(log(speeds[best] / sps)))
            best = i;
    return best;
}

void tui_state_init(tui_state *s, const bac_scene *scene)
{
    memset(s, 0, sizeof *s);
    if (scene)
        s->scene = *scene;
    else
        bac_scene_defaults(&s->scene);
    s->speed = SPEED_DEFAULT;
    s->height = TUI_EVO_HEIGHT;
}

void tui_control_steps(int control, double *fine, double *coarse)
{
    if (control < 0 || control >= TUI_NCTL)
        control = 0;
    *fine = controls[control].fine;
    *coarse = controls[control].coarse;
}

/* Controls the data leave without effect, and those the data fix. */
static int unused_by_data(int control)
{
    return control == TUI_CTL_NLAMBDA || control == TUI_CTL_AMPLITUDE ||
           control == TUI_CTL_HARM2 || control == TUI_CTL_PHASE2;
}

static int fixed_by_data(int control)
{
    return control == TUI_CTL_NRODS || control == TUI_CTL_ASPECT;
}

void tui_law_text(const tui_state *s, char *buf, size_t cap)
{
    const bac_sliding_data *tab = bac_scene_sliding_data(&s->scene);
    const bac_param *law = bac_param_find("sliding-law");
    const bac_sliding_kind *k = bac_sliding_kind_at(bac_sliding_of(&s->scene)->sliding_law);
    if (tab)
        snprintf(buf, cap, "%s (%s)", k->name, tab->source);
    else if (k && law && bac_sliding_of(&s->scene)->sliding_law != (int)law->def)
        snprintf(buf, cap, "law %s", k->name);
    else if (cap)
        buf[0] = '\0';
}

/* A control the data leave unused or fix: refused, saying why. */
static unsigned refuse_for_data(tui_state *s, int control, const bac_sliding_data *tab)
{
    const char *label = controls[control].label;
    char num[32];
    if (control == TUI_CTL_NRODS)
        snprintf(s->message, sizeof s->message,
                 "N = %d is fixed by %.200s (L1..L%d): restart with other --nrods and data",
                 s->scene.nrods, tab->source, tab->interfaces);
    else if (control == TUI_CTL_ASPECT)
        snprintf(s->message, sizeof s->message,
                 "L_r/h = %s is fixed by %.200s (read in L_r): restart with --aspect",
                 bac_format_double(num, bac_rods_of(&s->scene)->aspect), tab->source);
    else
        snprintf(s->message, sizeof s->message,
                 "%s is unused: %.200s gives every L_n(t) (law table)", label, tab->source);
    return TUI_ACT_REDRAW;
}

static const bac_param *param_of(int control)
{
    return controls[control].param ? bac_param_find(controls[control].param) : NULL;
}

static double get_value(const bac_scene *sc, const bac_param *p)
{
    const char *base = (const char *)sc + p->offset;
    if (p->type == BAC_PARAM_INT) {
        int v;
        memcpy(&v, base, sizeof v);
        return v;
    }
    double v;
    memcpy(&v, base, sizeof v);
    return v;
}

static void set_value(bac_scene *sc, const bac_param *p, double v)
{
    char *base = (char *)sc + p->offset;
    if (p->type == BAC_PARAM_INT) {
        int i = (int)lround(v);
        memcpy(base, &i, sizeof i);
    } else {
        memcpy(base, &v, sizeof v);
    }
}


static int choice_count(const char *choices)
{
    int n = 1;
    for (const char *c = choices; *c; c++)
        n += *c == '|';
    return n;
}

void tui_describe(const tui_state *s, int control, tui_control_text *out)
{
    memset(out, 0, sizeof *out);
    if (control < 0 || control >= TUI_NCTL)
        control = 0;
    out->label = controls[control].label;
    if (control == TUI_CTL_GAP && s->evolve) {
        out->label = "z0";
        bac_format_double(out->value, s->height);
        out->unit = "L_c";
        snprintf(out->range, sizeof out->range, "[%g, %g]", TUI_EVO_HEIGHT_MIN,
                 TUI_EVO_HEIGHT_MAX);
        out->help = "the centre's start height above the wall, lying flat (a restart)";
        return;
    }
    if (control == TUI_CTL_SPEED) {
        double v = tui_speed_value(s->speed);
        out->unit = v > 0 ? (s->evolve ? "frames/s" : "steps/s") : "";
        if (v > 0)
            snprintf(out->value, sizeof out->value, "%g", v);
        else
            snprintf(out->value, sizeof out->value, "max");
        snprintf(out->range, sizeof out->range, "%g..%g, max", speeds[0], speeds[NSPEEDS - 2]);
        out->help = s->evolve ? "frames (output times, 24 a period) per second, or as fast "
                                "as the machine goes"
                              : "solver steps per second, or as fast as the machine goes";
        return;
    }
    if (bac_scene_sliding_data(&s->scene) && unused_by_data(control)) {
        snprintf(out->value, sizeof out->value, "-");
        out->unit = "";
        snprintf(out->range, sizeof out->range, "unused (table)");
        out->help = "unused: the sliding data give every L_n(t)";
        out->inactive = 1;
        return;
    }
    if (is_harmonic(control)) {
        int i = harm_index(control);
        out->unit = i ? "deg" : "";
        /* what it does depends on the scene: an even harmonic breaks the
         * half-period symmetry; free, the colony then turns; anchored it
         * cannot, and pumps instead (the sine's Q_mean is 0 by symmetry) */
        out->help = i ? "phase of the waveform's second harmonic (degrees)"
                    : s->scene.wall ? "second harmonic of the waveform, relative to the first: "
                                      "anchored, it pumps (Q_mean)"
                                    : "second harmonic of the waveform, relative to the first: "
                                      "the colony turns";
        bac_format_double(out->value, harm_get(&s->scene, control));
        snprintf(out->range, sizeof out->range, "[%g, %g]", HARM_LO[i], HARM_HI[i]);
        return;
    }
    const bac_param *p = param_of(control);
    out->help = p->help;
    out->unit = strcmp(p->unit, "1") ? p->unit : "";
    double v = get_value(&s->scene, p);
    if (control == TUI_CTL_GAP && !s->scene.wall) {
        snprintf(out->value, sizeof out->value, "off");
        out->unit = "";
        out->help = "the gap between rod 1 and the wall: turn the wall on first (a)";
        snprintf(out->range, sizeof out->range, "a: wall on");
        return;
    }
    if (p->choices) {
        bac_choice_word(p->choices, (int)v, out->value, sizeof out->value);
        char first[32], last[32];
        bac_choice_word(p->choices, 0, first, sizeof first);
        bac_choice_word(p->choices, choice_count(p->choices) - 1, last, sizeof last);
        snprintf(out->range, sizeof out->range, "%.20s..%.20s", first, last);
        return;
    }
    bac_format_double(out->value, v);
    if (bac_scene_sliding_data(&s->scene) && fixed_by_data(control)) {
        snprintf(out->range, sizeof out->range, "fixed by data");
        out->help = control == TUI_CTL_NRODS
                        ? "fixed by the sliding data (N - 1 columns): start with other data"
                        : "fixed by the sliding data (read in L_r): start with --aspect";
        return;
    }
    snprintf(out->range, sizeof out->range, "%c%g, %g%c", p->min_open ? '(' : '[', p->min, p->max,
             p->max_open ? ')' : ']');
}

/* Move a numeric slider by dir (+-1) steps of step; clamp to the table's
 * range; check the whole scene. */
/* The whole scene, as the worker will make it: layout and sliding law (the
 * overlap check of a waveform is the law's). */
static int scene_ok(const bac_scene *trial, bac_err *err)
{
    bac_body b;
    if (bac_body_init(&b, trial, err) != BAC_OK)
        return 0;
    bac_body_free(&b);
    return 1;
}

/* What a slider checks: the layout; above the wall the whole body too
 * (the anchored colony refuses blobs its wall kernel cannot tell apart,
 * anchored.c). */
static int layout_ok(const bac_scene *trial, bac_err *err)
{
    if (trial->wall)
        return scene_ok(trial, err);
    return bac_scene_layout(trial, NULL, err) == BAC_OK;
}

/* cur moved by units fine steps, on the fine step's decimal grid: for a
 * step below 1 the value is an integer / (1 / step), so that 3 steps of
 * 0.05 are 3 / 20, the double 0.15 that `--waveform 1:1:0,2:0.15:0` reads
 * (3 * 0.05 is 0.15000000000000002), and the value shown, the value
 * written and the value run are one double; a whole step (N, p2's 15 deg)
 * is a multiple of it, exact as it is. */
static double on_grid(double cur, double units, double fine)
{
    if (fine >= 1.0)
        return (round(cur / fine) + units) * fine;
    double inv = round(1.0 / fine);
    return (round(cur * inv) + units) / inv;
}

static unsigned move_harmonic(tui_state *s, int control, int dir, int coarse)
{
    const control_def *c = &controls[control];
    int i = harm_index(control);
    double cur = harm_get(&s->scene, control);
    double next = on_grid(cur, dir * round((coarse ? c->coarse : c->fine) / c->fine), c->fine);
    if (next < HARM_LO[i])
        next = HARM_LO[i];
    if (next > HARM_HI[i])
        next = HARM_HI[i];
    if (next == cur) {
        snprintf(s->message, sizeof s->message, "%s is at the %s of its range [%g, %g]",
                 c->label, dir > 0 ? "top" : "bottom", HARM_LO[i], HARM_HI[i]);
        return TUI_ACT_REDRAW;
    }
    bac_scene trial = s->scene;
    harm_set(&trial, control, next);
    bac_err err;
    char num[32];
    if (!scene_ok(&trial, &err)) {
        snprintf(s->message, sizeof s->message, "%s = %s refused: %.400s", c->label,
                 bac_format_double(num, next), err.msg);
        return TUI_ACT_REDRAW;
    }
    s->scene = trial;
    return TUI_ACT_PARAM | TUI_ACT_RESTART | TUI_ACT_REDRAW;
}

static unsigned move_slider(tui_state *s, int control, int dir, int coarse)
{
    if (is_harmonic(control))
        return move_harmonic(s, control, dir, coarse);
    const control_def *c = &controls[control];
    const bac_param *p = param_of(control);
    double cur = get_value(&s->scene, p);
    double next;
    if (p->choices) {
        int n = choice_count(p->choices);
        next = (((int)cur + dir) % n + n) % n;
    } else {
        double step = coarse ? c->coarse : c->fine;
        double lo = p->min_open ? p->min + c->fine : p->min;
        double hi = p->max_open ? p->max - c->fine : p->max;
        next = on_grid(cur, dir * round(step / c->fine), c->fine);
        if (next < lo)
            next = lo;
        if (next > hi)
            next = hi;
        if (next == cur) {
            tui_control_text t;
            tui_describe(s, control, &t);
            snprintf(s->message, sizeof s->message, "%s is at the %s of its range %s", c->label,
                     dir > 0 ? "top" : "bottom", t.range);
            return TUI_ACT_REDRAW;
        }
    }
    bac_scene trial = s->scene;
    set_value(&trial, p, next);
    bac_err err;
    char num[32];
    if (!layout_ok(&trial, &err)) {
        snprintf(s->message, sizeof s->message, "%s = %s refused: %.400s", c->label,
                 bac_format_double(num, next), err.msg);
        return TUI_ACT_REDRAW;
    }
    s->scene = trial;
    return TUI_ACT_PARAM | TUI_ACT_RESTART | TUI_ACT_REDRAW;
}

static unsigned move_speed(tui_state *s, int dir, int coarse)
{
    int next = s->speed + dir * (coarse ? (int)controls[TUI_CTL_SPEED].coarse : 1);
    if (next < 0)
        next = 0;
    if (next > NSPEEDS - 1)
        next = NSPEEDS - 1;
    if (next == s->speed) {
        snprintf(s->message, sizeof s->message, "speed is at its %s",
                 dir > 0 ? "top: as fast as possible" : "bottom");
        return TUI_ACT_REDRAW;
    }
    s->speed = next;
    return TUI_ACT_PARAM | TUI_ACT_SPEED | TUI_ACT_REDRAW;
}

/* The gap without the wall: refused with the way to the wall. */
static unsigned gap_needs_wall(tui_state *s)
{
    snprintf(s->message, sizeof s->message,
             "gap: only for the anchored scene; press a to put the colony above the wall");
    return TUI_ACT_REDRAW;
}

/* a: the anchored scene on or off. */
static unsigned toggle_wall(tui_state *s)
{
    bac_scene trial = s->scene;
    if (trial.wall) {
        s->wall_gap = bac_scene_get(&trial, "wall-gap");
        trial.wall = 0;
        bac_scene_put(&trial, "wall-gap", 0.0);
    } else {
        trial.wall = 1;
        bac_scene_put(&trial, "wall-gap", s->wall_gap);
    }
    bac_err err;
    if (!scene_ok(&trial, &err)) {
        snprintf(s->message, sizeof s->message, "wall %s refused: %.400s",
                 trial.wall ? "on" : "off", err.msg);
        return TUI_ACT_REDRAW;
    }
    s->scene = trial;
    return TUI_ACT_PARAM | TUI_ACT_RESTART | TUI_ACT_REDRAW;
}

/* The evolve mode's start height: on the grid of its fine step. */
static unsigned move_height(tui_state *s, int dir, int coarse)
{
    double next = on_grid(s->height, dir * (coarse ? 10.0 : 1.0), 0.1);
    next = fmin(fmax(next, TUI_EVO_HEIGHT_MIN), TUI_EVO_HEIGHT_MAX);
    if (next == s->height) {
        snprintf(s->message, sizeof s->message, "z0 is at the %s of its range [%g, %g]",
                 dir > 0 ? "top" : "bottom", TUI_EVO_HEIGHT_MIN, TUI_EVO_HEIGHT_MAX);
        return TUI_ACT_REDRAW;
    }
    s->height = next;
    return TUI_ACT_PARAM | TUI_ACT_RESTART | TUI_ACT_REDRAW;
}

/* e: the evolve mode on or off; the free colony goes in (the anchored
 * wall off, its gap kept for a). */
static unsigned toggle_evolve(tui_state *s)
{
    if (!s->evolve && s->scene.wall) {
        bac_scene trial = s->scene;
        s->wall_gap = bac_scene_get(&trial, "wall-gap");
        trial.wall = 0;
        bac_scene_put(&trial, "wall-gap", 0.0);
        bac_err err;
        if (!scene_ok(&trial, &err)) {
            snprintf(s->message, sizeof s->message, "evolve mode refused: %.400s", err.msg);
            return TUI_ACT_REDRAW;
        }
        s->scene = trial;
    }
    s->evolve = !s->evolve;
    return TUI_ACT_MODE | TUI_ACT_RESTART | TUI_ACT_REDRAW;
}

/* v: the evolve mode's path from the side or from above. */
static unsigned turn_view(tui_state *s)
{
    if (!s->evolve)
        return TUI_ACT_NONE;
    s->view_top = !s->view_top;
    return TUI_ACT_REDRAW;
}

/* What the evolve mode does not have (a, w, g): refused, saying so. */
static unsigned not_in_evolve(tui_state *s, int key)
{
    const char *what = key == 'a' || key == 'A'
                           ? "a (the anchored colony)"
                           : key == 'w' || key == 'W' ? "w (a period's files)" : "g (a picture)";
    snprintf(s->message, sizeof s->message,
             "%s: not in the evolve mode; e goes back to the period explorer", what);
    return TUI_ACT_REDRAW;
}

static unsigned change(tui_state *s, int dir, int coarse)
{
    if (s->evolve && s->selected == TUI_CTL_GAP)
        return move_height(s, dir, coarse);
    const bac_sliding_data *tab = bac_scene_sliding_data(&s->scene);
    if (tab && (unused_by_data(s->selected) || fixed_by_data(s->selected)))
        return refuse_for_data(s, s->selected, tab);
    if (s->selected == TUI_CTL_GAP && !s->scene.wall)
        return gap_needs_wall(s);
    if (s->selected == TUI_CTL_SPEED)
        return move_speed(s, dir, coarse);
    return move_slider(s, s->selected, dir, coarse);
}

static unsigned to_default(tui_state *s)
{
    if (s->evolve && s->selected == TUI_CTL_GAP) {
        if (s->height == TUI_EVO_HEIGHT)
            return TUI_ACT_NONE;
        s->height = TUI_EVO_HEIGHT;
        return TUI_ACT_PARAM | TUI_ACT_RESTART | TUI_ACT_REDRAW;
    }
    if (s->selected == TUI_CTL_SPEED) {
        if (s->speed == SPEED_DEFAULT)
            return TUI_ACT_NONE;
        s->speed = SPEED_DEFAULT;
        return TUI_ACT_PARAM | TUI_ACT_SPEED | TUI_ACT_REDRAW;
    }
    const bac_sliding_data *tab = bac_scene_sliding_data(&s->scene);
    if (tab && (unused_by_data(s->selected) || fixed_by_data(s->selected)))
        return refuse_for_data(s, s->selected, tab);
    if (s->selected == TUI_CTL_GAP && !s->scene.wall) {
        if (s->wall_gap == 0.0)
            return TUI_ACT_NONE;
        s->wall_gap = 0.0; /* the kept gap, for the next a */
        return TUI_ACT_REDRAW;
    }
    if (is_harmonic(s->selected)) {
        if (harm_get(&s->scene, s->selected) == 0.0)
            return TUI_ACT_NONE;
        harm_set(&s->scene, s->selected, 0.0);
        return TUI_ACT_PARAM | TUI_ACT_RESTART | TUI_ACT_REDRAW;
    }
    const bac_param *p = param_of(s->selected);
    if (get_value(&s->scene, p) == p->def)
        return TUI_ACT_NONE;
    bac_scene trial = s->scene;
    set_value(&trial, p, p->def);
    bac_err err;
    if (!layout_ok(&trial, &err)) {
        snprintf(s->message, sizeof s->message, "default refused: %.400s", err.msg);
        return TUI_ACT_REDRAW;
    }
    s->scene = trial;
    return TUI_ACT_PARAM | TUI_ACT_RESTART | TUI_ACT_REDRAW;
}

unsigned tui_handle_key(tui_state *s, int key)
{
    if (key == 'q' || key == 'Q' || key == TUI_KEY_CTRL_C)
        return TUI_ACT_QUIT;
    if (key == TUI_KEY_RESIZE)
        return TUI_ACT_REDRAW;
    if (s->help) {
        /* the overlay takes the next key and closes */
        s->help = 0;
        return TUI_ACT_HELP | TUI_ACT_REDRAW;
    }
    s->message[0] = '\0';
    if (s->evolve && key > 0 && key < 128 && strchr("aAwWgG", key))
        return not_in_evolve(s, key);
    switch (key) {
    case '?':
        s->help = 1;
        return TUI_ACT_HELP | TUI_ACT_REDRAW;
    case TUI_KEY_UP:
    case 'k':
        s->selected = (s->selected + TUI_NCTL - 1) % TUI_NCTL;
        return TUI_ACT_REDRAW;
    case TUI_KEY_DOWN:
    case 'j':
    case '\t':
        s->selected = (s->selected + 1) % TUI_NCTL;
        return TUI_ACT_REDRAW;
    case TUI_KEY_RIGHT:
    case 'l':
    case '+':
        return change(s, +1, 0);
    case TUI_KEY_LEFT:
    case 'h':
    case '-':
        return change(s, -1, 0);
    case TUI_KEY_SRIGHT:
    case TUI_KEY_PPAGE:
    case 'L':
    case '>':
        return change(s, +1, 1);
    case TUI_KEY_SLEFT:
    case TUI_KEY_NPAGE:
    case 'H':
    case '<':
        return change(s, -1, 1);
    case TUI_KEY_HOME:
    case '0':
        return to_default(s);
    case ' ':
    case 'p':
        s->paused = !s->paused;
        return TUI_ACT_PAUSE | TUI_ACT_REDRAW;
    case '.':
    case 's':
        if (!s->paused) {
            s->paused = 1;
            return TUI_ACT_STEP | TUI_ACT_PAUSE | TUI_ACT_REDRAW;
        }
        return TUI_ACT_STEP;
    case 'r':
    case 'R':
        return TUI_ACT_RESTART | TUI_ACT_REDRAW;
    case 'w':
    case 'W':
        return TUI_ACT_WRITE;
    case 'g':
    case 'G':
        return TUI_ACT_RENDER;
    case 'a':
    case 'A':
        return toggle_wall(s);
    case 'e':
    case 'E':
        return toggle_evolve(s);
    case 'v':
    case 'V':
        return turn_view(s);
    case TUI_KEY_ESC:
        return TUI_ACT_NONE;
    default:
        return TUI_ACT_NONE;
    }
}

unsigned tui_handle_click(tui_state *s, int row, int wheel)
{
    if (row < 0 || row >= TUI_NCTL)
        return TUI_ACT_NONE;
    if (s->help) {
        s->help = 0;
        return TUI_ACT_HELP | TUI_ACT_REDRAW;
    }
    unsigned act = TUI_ACT_NONE;
    if (s->selected != row) {
        s->selected = row;
        act |= TUI_ACT_REDRAW;
    }
    if (wheel > 0)
        act |= tui_handle_key(s, TUI_KEY_RIGHT);
    else if (wheel < 0)
        act |= tui_handle_key(s, TUI_KEY_LEFT);
    return act;
}
