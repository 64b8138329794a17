/*
 * sweep.c: the plan of a sweep (src/study/sweep.h), made before any row
 * runs: each swept parameter's range parsed (src/study/range.h) and every
 * value in it checked against the scene table, optimize and series checked
 * against each other, the rows counted (at most 1e7), every row's scene
 * checked whole (its layout, and its body set up: a waveform that would
 * part the cells, sliding data for another nrods) before any row runs, and
 * the columns of the rows. Errors are one line (BAC_EINPUT). Nothing is
 * computed here, nothing prints.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "study/sweep.h"
#include "kinds/sliding_table.h"
#include "model/body.h"
#include "model/kinds.h"
#include "period/period.h"
#include "period/quantity.h"
#include "study/optimize.h"
#include "study/range.h"

#define NSWEPT BAC_SWEEP_NSWEPT

const char *const bac_sweep_names[NSWEPT] = {"nrods",          "aspect",
                                             "amplitude",      "wall-gap",
                                             "harmonic-amplitude", "harmonic-phase",
                                             "height",         "nlambda"};

/* A free body's columns: the scene's, the period's numbers the quantity
 * table marks BAC_IN_SWEEP (period/quantity.h, in its order), the layout's. */
static const char *HEADER_HEAD = "row,nrods,aspect,amplitude,nlambda";
static const char *HEADER_TAIL = ",samples,blobs_per_rod,blob_radius,blob_spacing,wall_seconds,"
                                 "U1_rft";

static const char *HEADER_HELD = "row,nrods,aspect,amplitude,nlambda,wall_gap,Q_mean,"
                                 "Q_amplitude,P_swim,epsilon,F_anchor_max,T_anchor_max,"
                                 "S_max,samples,blobs_per_rod,blob_radius,blob_spacing,"
                                 "wall_seconds";

/* In time (sweep_evolve.c writes them): the scene's, the start height
 * above the wall, the run's status and summary, its work. */
static const char *HEADER_EVOLVE_RUN = ",status,t_end,mean_vx,mean_vy,mean_vz,mean_turn";
static const char *HEADER_EVOLVE_WALL = ",height,height_drift,tilt,tilt_drift,min_gap,min_gap_t";
static const char *HEADER_EVOLVE_WORK = ",steps,solves,wall_seconds";

static const char *HEADER_OPT = "row,nrods,aspect,amplitude,nlambda_eta_max,eta_max,"
                                "nlambda_speed_max,U_swim_at_speed_max,evaluations,"
                                "coarse_evaluations,seconds_coarse,seconds_refine";

/* Term k = K of w set to (c, p): changed, added at the end, or dropped when
 * c = 0. 0, or -1 when w has no room for it. */
static int set_harmonic(bac_waveform *w, int K, double c, double p)
{
    int j = 0;
    while (j < w->n && w->k[j] != K)
        j++;
    if (c == 0.0) {
        if (j < w->n) {
            for (int i = j + 1; i < w->n; i++) {
                w->k[i - 1] = w->k[i];
                w->c[i - 1] = w->c[i];
                w->p[i - 1] = w->p[i];
            }
            w->n--;
        }
        return 0;
    }
    if (j == w->n) {
        if (w->n == BAC_WAVEFORM_MAX)
            return -1;
        w->n++;
    }
    w->k[j] = K;
    w->c[j] = c;
    w->p[j] = p;
    return 0;
}

/* Which of the harmonic's two is swept, and the other from the waveform:
 * its amplitude and phase there, or (0, 0) when it is not in it. */
static void harmonic_now(const bac_waveform *w, int K, double *c, double *p)
{
    *c = 0.0;
    *p = 0.0;
    for (int j = 0; j < w->n; j++)
        if (w->k[j] == K) {
            *c = w->c[j];
            *p = w->p[j];
        }
}

/* Parameter k's values, each one the scene table accepts (the harmonic's:
 * any finite number); BAC_OK or the error. */
static bac_status plan_range(bac_sweep_plan *plan, int k, bac_err *out)
{
    char flag[32], msg[BAC_ERR_LEN + 64];
    bac_err err;
    bac_status st;
    snprintf(flag, sizeof flag, "--%s", bac_sweep_names[k]);
    if (!plan->ranges[k]) { /* the gap or the harmonic, not swept */
        plan->nv[k] = 1;
        return BAC_OK;
    }
    if ((st = bac_range_parse(plan->ranges[k], flag, &plan->vals[k], &plan->nv[k], &err)))
        return bac_fail(out, st, "%s", err.msg);
    if (k == BAC_SW_HC || k == BAC_SW_HP)
        return BAC_OK;
    if (k == BAC_SW_HEIGHT) { /* a start above the wall */
        for (int i = 0; i < plan->nv[k]; i++)
            if (!(plan->vals[k][i] > 0.0) || plan->vals[k][i] > 1e6)
                return bac_fail(out, BAC_EINPUT,
                                "--height: the start height above the wall must be in (0, "
                                "1e6] L_c, got %.12g",
                                plan->vals[k][i]);
        return BAC_OK;
    }
    const bac_param *p = bac_param_find(bac_sweep_names[k]);
    for (int i = 0; i < plan->nv[k]; i++) {
        bac_scene probe = plan->fixed;
        char text[64];
        snprintf(text, sizeof text, "%.17g", plan->vals[k][i]);
        if ((st = bac_scene_set(&probe, p, text, &err))) {
            snprintf(msg, sizeof msg, "%s: %s", flag, err.msg);
            return bac_fail(out, st, "%s", msg);
        }
    }
    return BAC_OK;
}

/* --series ROWS: the rows whose time series are kept; BAC_OK or the error. */
static bac_status plan_series(bac_sweep_plan *plan, const char *text, bac_err *out)
{
    if (plan->optimize)
        return bac_fail(out, BAC_EINPUT, "%s", "--series: an optimisation has no time series (drop --optimize)");
    long total = plan->total;
    plan->series = calloc((size_t)total, 1);
    if (!plan->series)
        return bac_fail(out, BAC_ENOMEM, "%s", "out of memory");
    if (!strcmp(text, "all")) {
        memset(plan->series, 1, (size_t)total);
        return BAC_OK;
    }
    double *rv = NULL;
    int nr = 0;
    bac_err err;
    bac_status st;
    if ((st = bac_range_parse(text, "--series", &rv, &nr, &err)))
        return bac_fail(out, st, "%s", err.msg);
    for (int i = 0; i < nr; i++) {
        if (!(rv[i] >= 0 && rv[i] < total && rv[i] == floor(rv[i]))) {
            char msg[128];
            snprintf(msg, sizeof msg, "--series: %.17g is not a row number (0 to %ld)", rv[i],
                     total - 1);
            free(rv);
            return bac_fail(out, BAC_EINPUT, "%s", msg);
        }
        plan->series[(long)rv[i]] = 1;
    }
    free(rv);
    return BAC_OK;
}

/* --harmonic K with its amplitude or phase swept: the body must have a
 * waveform, the harmonic room in it, and a swept phase an amplitude. */
static bac_status plan_harmonic(const bac_sweep_spec *args, bac_sweep_plan *plan,
                                bac_err *out)
{
    int swept = args->ranges[BAC_SW_HC] || args->ranges[BAC_SW_HP];
    char msg[BAC_ERR_LEN + 128], w[256];
    if (!swept) {
        if (args->harmonic)
            return bac_fail(out, BAC_EINPUT, "%s", "--harmonic: nothing to sweep (give --harmonic-amplitude or "
                                 "--harmonic-phase)");
        return BAC_OK;
    }
    plan->harmonic = args->harmonic ? args->harmonic : 2;
    const bac_body_kind *kind = bac_scene_body_kind(&plan->fixed);
    if (!kind || !bac_body_kind_uses(kind, "waveform")) {
        snprintf(msg, sizeof msg, "--harmonic-%s: body %s has no waveform",
                 args->ranges[BAC_SW_HC] ? "amplitude" : "phase", kind ? kind->name : "?");
        return bac_fail(out, BAC_EINPUT, "%s", msg);
    }
    double c, p;
    harmonic_now(bac_scene_waveform(&plan->fixed), plan->harmonic, &c, &p);
    bac_waveform_format(bac_scene_waveform(&plan->fixed), w, sizeof w);
    if (!args->ranges[BAC_SW_HC] && c == 0.0) {
        snprintf(msg, sizeof msg,
                 "--harmonic-phase: harmonic %d is not in the waveform '%s' (give "
                 "--harmonic-amplitude too)",
                 plan->harmonic, w);
        return bac_fail(out, BAC_EINPUT, "%s", msg);
    }
    bac_waveform probe = *bac_scene_waveform(&plan->fixed);
    if (set_harmonic(&probe, plan->harmonic, 1.0, 0.0)) {
        snprintf(msg, sizeof msg, "--harmonic %d: the waveform '%s' has %d harmonics already",
                 plan->harmonic, w, BAC_WAVEFORM_MAX);
        return bac_fail(out, BAC_EINPUT, "%s", msg);
    }
    return BAC_OK;
}

/* Every row's scene whole, before any row runs: the scene's checks and the
 * layout, then its body set up (a waveform that would part the cells,
 * sliding data for another nrods are refused here, naming the values).
 * The body does not depend on N_lambda but through the law's phase step,
 * which every value passes: the first one stands for all. With --optimize
 * the scene at the scan's coarse quality is checked as well. The period
 * itself refuses nothing else as input before it solves (src/model/
 * period.c: its memory check refuses a dense matrix that does not fit, but
 * the sweep's solver is always auto, which goes iterative first; the
 * kernel checks are the body kind's, the same for every row). Also whether
 * some row can turn (no half-period mirror): the CSV then has dtheta and
 * R_circle. BAC_OK or the error. */
static bac_status plan_scenes(bac_sweep_plan *plan, bac_err *out)
{
    long combos = plan->total / plan->nv[BAC_SW_NLAMBDA];
    long stride = plan->nv[BAC_SW_NLAMBDA];
    /* --optimize scans at its coarse quality first: that scene must pass too */
    bac_optimize_opts oo;
    bac_optimize_opts_default(&oo);
    int scan = plan->optimize && oo.coarse_quality >= 0;
    for (long i = 0; i < combos; i++) {
        bac_scene sc = bac_sweep_plan_scene(plan, i * stride);
        bac_err err;
        bac_body body;
        bac_status st = BAC_OK;
        const bac_sliding_data *tab = bac_sliding_of(&sc)->sliding_table;
        if (tab && bac_sliding_kind_has(bac_sliding_of(&sc)->sliding_law, BAC_SLIDING_DATA) &&
            sc.nrods != tab->interfaces + 1) {
            char msg[BAC_ERR_LEN + 160];
            snprintf(msg, sizeof msg,
                     "--nrods %d conflicts with the sliding data '%.300s', whose header "
                     "t,L1,...,L%d fixes N = %d (leave --nrods out)",
                     sc.nrods, tab->source, tab->interfaces, tab->interfaces + 1);
            return bac_fail(out, BAC_EINPUT, "%s", msg);
        }
        if (scan && oo.coarse_quality != sc.quality) {
            bac_scene coarse = sc;
            coarse.quality = oo.coarse_quality;
            if (!(st = bac_scene_layout(&coarse, NULL, &err)) &&
                !(st = bac_body_init(&body, &coarse, &err)))
                bac_body_free(&body);
        }
        if (!st)
            st = bac_scene_layout(&sc, NULL, &err);
        if (!st)
            st = bac_body_init(&body, &sc, &err);
        if (st) {
            char w[256], msg[BAC_ERR_LEN + 512];
            bac_waveform_format(bac_scene_waveform(&sc), w, sizeof w);
            snprintf(msg, sizeof msg, "row %ld (nrods %d, aspect %.12g, amplitude %.12g%s%s): %s",
                     i * stride, sc.nrods, bac_rods_of(&sc)->aspect, bac_sliding_of(&sc)->amplitude,
                     plan->harmonic ? ", waveform " : "", plan->harmonic ? w : "", err.msg);
            return bac_fail(out, st, "%s", msg);
        }
        plan->turning |= !body.half_mirror;
        bac_body_free(&body);
    }
    return BAC_OK;
}

/* How column `name` is written and checked (the writer is sweep_row.c):
 * the swept parameters %.12g, the counts %d, the times %.6g, the results
 * %.17g; its role in the resume check (sweep.h). */
static void column_kind(const bac_sweep_plan *plan, bac_sweep_col *c)
{
    static const char *const ints[] = {"row", "nrods", "samples", "blobs_per_rod",
                                       "evaluations", "coarse_evaluations", "steps", "solves"};
    static const char *const swept[] = {"aspect", "amplitude", "nlambda", "wall_gap",
                                        "start_height"};
    /* in time: the run's summary, empty when it failed */
    static const char *const results[] = {"mean_vx", "mean_vy",      "mean_vz", "mean_turn",
                                          "height",  "height_drift", "tilt",    "tilt_drift",
                                          "min_gap", "min_gap_t"};
    static const char *const secs[] = {"wall_seconds", "seconds_coarse", "seconds_refine"};
    char hk[16] = "", hp[16] = "";
    if (plan->harmonic) {
        snprintf(hk, sizeof hk, "c%d", plan->harmonic);
        snprintf(hp, sizeof hp, "p%d", plan->harmonic);
    }
    const char *n = c->name;
    const bac_quantity *q = bac_quantity_find(n);
    c->format = BAC_SWEEP_REAL;
    c->role = BAC_SWEEP_NUMBER;
    for (size_t i = 0; i < sizeof ints / sizeof ints[0]; i++)
        if (!strcmp(n, ints[i]))
            c->format = BAC_SWEEP_INT;
    for (size_t i = 0; i < sizeof secs / sizeof secs[0]; i++)
        if (!strcmp(n, secs[i]))
            c->format = BAC_SWEEP_SHORT;
    for (size_t i = 0; i < sizeof swept / sizeof swept[0]; i++)
        if (!strcmp(n, swept[i]))
            c->format = BAC_SWEEP_PARAM;
    if ((hk[0] && !strcmp(n, hk)) || (hp[0] && !strcmp(n, hp)))
        c->format = BAC_SWEEP_PARAM;
    if (!strcmp(n, "row"))
        c->role = BAC_SWEEP_ROW;
    else if (!strcmp(n, "nrods") || c->format == BAC_SWEEP_PARAM)
        c->role = BAC_SWEEP_SWEPT;
    else if (!strcmp(n, "U1_rft"))
        c->role = BAC_SWEEP_RFT;
    else if (q && (q->in & BAC_IN_NULLABLE)) /* R_circle: a number or empty */
        c->role = BAC_SWEEP_MAYBE;
    else if (!strcmp(n, "nlambda_speed_max") || !strcmp(n, "U_swim_at_speed_max"))
        c->role = BAC_SWEEP_SPEED;
    else if (!strcmp(n, "quality") || !strcmp(n, "body"))
        c->role = BAC_SWEEP_WORDS;
    else if (plan->evolve && !strcmp(n, "status"))
        c->role = BAC_SWEEP_STATUS;
    for (size_t i = 0; plan->evolve && i < sizeof results / sizeof results[0]; i++)
        if (!strcmp(n, results[i]))
            c->role = BAC_SWEEP_RESULT;
    if (c->role == BAC_SWEEP_WORDS || c->role == BAC_SWEEP_STATUS)
        c->format = BAC_SWEEP_WORD;
}

/* The header's columns, each with its format and role. */
static void plan_columns(bac_sweep_plan *plan)
{
    const char *h = plan->header;
    plan->ncols = 0;
    while (*h && *h != '\n' && plan->ncols < BAC_SWEEP_COLS_MAX) {
        size_t n = strcspn(h, ",\n");
        bac_sweep_col *c = &plan->cols[plan->ncols++];
        snprintf(c->name, sizeof c->name, "%.*s", (int)n, h);
        column_kind(plan, c);
        h += n;
        if (*h == ',')
            h++;
    }
}

/* The CSV's header: the base columns, the harmonic's (cK,pK), and dtheta,
 * R_circle when some row can turn (the period analysis only; an optimum
 * has no single dtheta). */
static void plan_header(bac_sweep_plan *plan)
{
    size_t cap = sizeof plan->header;
    char results[256];
    bac_quantity_keys(BAC_IN_SWEEP, results, sizeof results);
    int wall = plan->ev.opts.above_wall;
    int n = plan->evolve ? snprintf(plan->header, cap, "%s%s%s%s%s", HEADER_HEAD,
                                    wall ? ",start_height" : "", HEADER_EVOLVE_RUN,
                                    wall ? HEADER_EVOLVE_WALL : "", HEADER_EVOLVE_WORK)
            : plan->optimize || plan->held
                ? snprintf(plan->header, cap, "%s", plan->optimize ? HEADER_OPT : HEADER_HELD)
                : snprintf(plan->header, cap, "%s%s%s", HEADER_HEAD, results, HEADER_TAIL);
    if (plan->harmonic)
        n += snprintf(plan->header + n, cap - (size_t)n, ",c%d,p%d", plan->harmonic,
                      plan->harmonic);
    if (plan->turning && !plan->optimize && !plan->held && !plan->evolve) { /* dtheta, R_circle */
        bac_quantity_keys(BAC_IN_SWEEP_TURN, results, sizeof results);
        n += snprintf(plan->header + n, cap - (size_t)n, "%s", results);
    }
    if (!plan->legacy)
        n += snprintf(plan->header + n, cap - (size_t)n, ",quality,body");
    snprintf(plan->header + n, cap - (size_t)n, "\n");
    plan_columns(plan);
}

void bac_sweep_plan_set_legacy(bac_sweep_plan *plan, int legacy)
{
    plan->legacy = legacy;
    plan_header(plan);
}


void bac_sweep_plan_words(const bac_sweep_plan *plan, const bac_scene *sc, char *buf,
                          size_t cap)
{
    buf[0] = '\0';
    if (plan->legacy)
        return;
    char q[32];
    const bac_param *qp = bac_param_find("quality");
    const bac_body_kind *k = bac_scene_body_kind(sc);
    snprintf(buf, cap, ",%s,%s", bac_choice_word(qp->choices, sc->quality, q, sizeof q),
             k ? k->name : "?");
}

/* In time: what the rows' runs need of the plan, and what they refuse. */
static bac_status plan_evolve(const bac_sweep_spec *args, bac_sweep_plan *plan, bac_err *out)
{
    if (!plan->evolve)
        return args->ranges[BAC_SW_HEIGHT]
                   ? bac_fail(out, BAC_EINPUT, "%s", "--height: the start height of a sweep in "
                                                     "time (give --evolve --above-wall)")
                   : BAC_OK;
    const bac_evolve_opts *o = &plan->ev.opts;
    if (plan->held)
        return bac_fail(out, BAC_EINPUT, "%s", "--evolve: the anchored colony (--wall) is held "
                             "where it is: nothing moves (--above-wall is the free colony "
                             "above the wall)");
    if (args->optimize)
        return bac_fail(out, BAC_EINPUT, "%s", "--optimize: not with --evolve (each row is a "
                                               "run in time)");
    if (args->ranges[BAC_SW_HEIGHT] && !o->above_wall)
        return bac_fail(out, BAC_EINPUT, "%s", "--height: the start height above the wall "
                                               "(give --above-wall)");
    if (o->above_wall && !args->ranges[BAC_SW_HEIGHT] && !(plan->ev.start.x[2] > 0.0))
        return bac_fail(out, BAC_EINPUT, "--above-wall: the start must be above the wall: "
                        "give --height R (or --centre X,Y,Z with Z > 0; Z is %g)",
                        plan->ev.start.x[2]);
    if (!(o->periods >= 2.0))
        return bac_fail(out, BAC_EINPUT, "--periods: the settled values of a sweep in time "
                        "need 2 whole periods at least, got %g (give --periods P)", o->periods);
    return BAC_OK;
}

static bac_status plan_checked(const bac_sweep_spec *args, bac_sweep_plan *plan, bac_err *out)
{
    bac_status status;
    plan->held = plan->fixed.wall;
    if ((status = plan_evolve(args, plan, out)))
        return status;
    if (args->ranges[BAC_SW_GAP] && !plan->held)
        return bac_fail(out, BAC_EINPUT, "%s", "--wall-gap: only with the wall (--wall)");
    if (args->optimize && plan->held)
        return bac_fail(out, BAC_EINPUT, "%s", "--optimize: the free colony's eta; the anchored colony (--wall) "
                             "has none (sweep --nlambda instead)");
    if (args->optimize && args->ranges[BAC_SW_NLAMBDA]) {
        char msg[128];
        snprintf(msg, sizeof msg,
                 "--nlambda %.40s: --optimize chooses N_lambda itself (drop --nlambda)",
                 args->ranges[BAC_SW_NLAMBDA]);
        return bac_fail(out, BAC_EINPUT, "%s", msg);
    }
    if ((status = plan_harmonic(args, plan, out)))
        return status;
    for (int k = 0; k < NSWEPT; k++)
        if ((status = plan_range(plan, k, out)))
            return status;
    if (args->eta_only && !args->optimize)
        return bac_fail(out, BAC_EINPUT, "%s", "--eta-only needs --optimize");
    if (args->optimize) { /* N_lambda is what is optimised: not swept */
        plan->nv[BAC_SW_NLAMBDA] = 1;
        plan->ranges[BAC_SW_NLAMBDA] =
            args->eta_only ? "optimised in [0, 2], eta only" : "optimised in [0, 2]";
        plan->optimize = args->eta_only ? 2 : 1;
    }
    plan->total = 1;
    for (int k = 0; k < NSWEPT; k++)
        plan->total *= plan->nv[k];
    if (plan->total > 10000000) {
        char msg[64];
        snprintf(msg, sizeof msg, "%ld combinations is more than 1e7", plan->total);
        return bac_fail(out, BAC_EINPUT, "%s", msg);
    }
    if ((status = plan_scenes(plan, out)))
        return status;
    plan_header(plan);
    return args->series ? plan_series(plan, args->series, out) : BAC_OK;
}

/* Row `row`'s index into each swept parameter's values. */
static void row_index(const bac_sweep_plan *plan, long row, int idx[NSWEPT])
{
    long q = row;
    for (int k = NSWEPT - 1; k >= 0; k--) {
        idx[k] = (int)(q % plan->nv[k]);
        q /= plan->nv[k];
    }
}

void bac_sweep_plan_harmonic(const bac_sweep_plan *plan, long row, double *c, double *p)
{
    int idx[NSWEPT];
    row_index(plan, row, idx);
    harmonic_now(bac_scene_waveform(&plan->fixed), plan->harmonic, c, p);
    if (plan->vals[BAC_SW_HC])
        *c = plan->vals[BAC_SW_HC][idx[BAC_SW_HC]];
    if (plan->vals[BAC_SW_HP])
        *p = plan->vals[BAC_SW_HP][idx[BAC_SW_HP]];
}

bac_scene bac_sweep_plan_scene(const bac_sweep_plan *plan, long row)
{
    int idx[NSWEPT];
    row_index(plan, row, idx);
    bac_scene sc = plan->fixed;
    sc.nrods = (int)lround(plan->vals[BAC_SW_NRODS][idx[BAC_SW_NRODS]]);
    bac_rods_of(&sc)->aspect = plan->vals[BAC_SW_ASPECT][idx[BAC_SW_ASPECT]];
    bac_sliding_of(&sc)->amplitude = plan->vals[BAC_SW_AMPLITUDE][idx[BAC_SW_AMPLITUDE]];
    if (plan->vals[BAC_SW_GAP])
        bac_scene_put(&sc, "wall-gap", plan->vals[BAC_SW_GAP][idx[BAC_SW_GAP]]);
    sc.nlambda = plan->vals[BAC_SW_NLAMBDA][idx[BAC_SW_NLAMBDA]];
    if (plan->harmonic) {
        double c, p;
        bac_sweep_plan_harmonic(plan, row, &c, &p);
        set_harmonic(bac_scene_waveform(&sc), plan->harmonic, c, p); /* room checked by the plan */
    }
    return sc;
}

bac_status bac_sweep_plan_build(const bac_sweep_spec *spec, const bac_scene *fixed,
                                bac_sweep_plan *plan, bac_err *err)
{
    memset(plan, 0, sizeof *plan);
    plan->fixed = *fixed;
    for (int k = 0; k < NSWEPT; k++)
        plan->ranges[k] = spec->ranges[k];
    if (!plan->ranges[BAC_SW_NLAMBDA])
        plan->ranges[BAC_SW_NLAMBDA] = "0.2"; /* the scene's default, one value */
    if (!plan->ranges[BAC_SW_NRODS]) {
        /* 16, or the N that the sliding data's header fixes */
        const bac_sliding_params *sl = bac_sliding_of(fixed);
        int table = sl->sliding_table && bac_sliding_kind_has(sl->sliding_law, BAC_SLIDING_DATA);
        snprintf(plan->nrods_default, sizeof plan->nrods_default, "%d",
                 table ? fixed->nrods : 16);
        plan->ranges[BAC_SW_NRODS] = plan->nrods_default;
    }
    if (spec->evolve) {
        plan->evolve = 1;
        plan->ev = *spec->evolve;
    }
    plan->shard_k = spec->shard[1] > 0 ? spec->shard[0] : 1;
    plan->shard_m = spec->shard[1] > 0 ? spec->shard[1] : 1;
    bac_status st = BAC_OK;
    if (plan->shard_k < 1 || plan->shard_k > plan->shard_m)
        st = bac_fail(err, BAC_EINPUT, "--shard must be K/M with 1 <= K <= M, got '%d/%d'",
                      spec->shard[0], spec->shard[1]);
    if (!st)
        st = plan_checked(spec, plan, err);
    if (st)
        bac_sweep_plan_free(plan);
    return st;
}

void bac_sweep_plan_free(bac_sweep_plan *plan)
{
    for (int k = 0; k < NSWEPT; k++) {
        free(plan->vals[k]);
        plan->vals[k] = NULL;
    }
    free(plan->series);
    plan->series = NULL;
}

const char *bac_sweep_plan_header(const bac_sweep_plan *plan)
{
    return plan->header;
}

int bac_sweep_plan_mine(const bac_sweep_plan *plan, long row)
{
    return row % plan->shard_m == plan->shard_k - 1;
}

/* In time: a row's seconds at the estimate's rates (period.h), its solves
 * each a dense factorisation of 3 n unknowns (2 n planar: one body in free
 * space at rest) and an assembly, so many a step (rkck: its 6 at the
 * nominal step; measured 1.65 times more steps above the wall). */
static double evolve_seconds(const bac_sweep_plan *plan, const bac_period_estimate *e)
{
    const bac_evolve_opts *o = &plan->ev.opts;
    int flow = 0;
    for (int i = 0; i < 9; i++)
        flow |= o->grad[i] != 0.0;
    double m = (o->above_wall || flow || o->lab_frame ? 3.0 : 2.0) * e->blobs;
    int threads = o->threads > 0 ? o->threads : e->threads > 0 ? e->threads : 1;
    static const double per_step[] = {[BAC_INTEGRATOR_MIDPOINT] = 2, [BAC_INTEGRATOR_RK4] = 4,
                                      [BAC_INTEGRATOR_RKCK] = 6, [BAC_INTEGRATOR_AB4] = 1};
    int k = (int)o->method;
    double solves = (k >= 0 && k <= BAC_INTEGRATOR_AB4 ? per_step[k] : 4.0) * o->steps * o->periods;
    double one = m * m * m / 3.0 / (BAC_EST_GFLOPS * 1e9 * threads) +
                 (double)e->blobs * e->blobs * BAC_EST_NS_PAIR * 1e-9;
    return solves * one;
}

bac_pose bac_sweep_plan_start(const bac_sweep_plan *plan, long row)
{
    int idx[NSWEPT];
    row_index(plan, row, idx);
    bac_pose p = plan->ev.start;
    if (plan->vals[BAC_SW_HEIGHT])
        p.x[2] = plan->vals[BAC_SW_HEIGHT][idx[BAC_SW_HEIGHT]];
    return p;
}

double bac_sweep_plan_row_size(const bac_sweep_plan *plan, long row)
{
    bac_scene sc = bac_sweep_plan_scene(plan, row);
    bac_period_estimate e;
    bac_err err;
    if (bac_period_estimate_scene(&sc, NULL, &e, &err) != BAC_OK)
        return pow((double)sc.nrods * bac_rods_of(&sc)->aspect, 3.0) * 1e-9;
    if (plan->evolve)
        return evolve_seconds(plan, &e);
    if (e.seconds > 0.0)
        return e.seconds;
    /* the iterative solver's time is not foretold: in the same unit, its
     * matrix-vector products (about 100 a solve, a pair each) */
    return (double)e.solves * e.blobs * e.blobs * 100.0 * BAC_EST_NS_PAIR * 1e-9;
}
