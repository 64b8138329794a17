/*
 * sweep_plan.c: the plan of a sweep (src/cli/sweep.h), made before any
 * row runs or any file is touched: each swept parameter's range parsed
 * (src/study/range.h) and every value in it checked against the scene
 * table, --optimize and --series checked against each other, the rows
 * counted (at most 1e7), every row's scene checked whole (its layout, and
 * its body set up: a waveform that would part the cells, sliding data for
 * another nrods) before any row runs, and the record of the plan that
 * DIR/sweep.json keeps so a --resume with other parameters is refused.
 * Errors are one line, exit status 2. Nothing is computed here.
 */
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "cli/sweep.h"
#include "model/kinds.h"
#include "model/body.h"
#include "study/optimize.h"
#include "period/quantity.h"
#include "kinds/sliding_table.h"
#include "study/range.h"

#define NSWEPT BAC_SWEEP_NSWEPT

const char *const bac_sweep_names[NSWEPT] = {"nrods",          "aspect",
                                             "amplitude",      "wall-gap",
                                             "harmonic-amplitude", "harmonic-phase",
                                             "nlambda"};

/* A free body's columns: the scene's, the period's numbers the quantity
 * table marks BAC_IN_SWEEP (period/quantity.h, in its order), the layout's. */
static const char *HEADER_HEAD = "row,nrods,aspect,amplitude,nlambda";
static const char *HEADER_TAIL = ",samples,blobs_per_rod,blob_radius,blob_spacing,wall_seconds,"
                                 "U1_rft";

static const char *HEADER_HELD = "row,nrods,aspect,amplitude,nlambda,wall_gap,Q_mean,"
                                 "Q_amplitude,P_swim,epsilon,F_anchor_max,T_anchor_max,"
                                 "S_max,samples,blobs_per_rod,blob_radius,blob_spacing,"
                                 "wall_seconds";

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
 * any finite number); 0 or the exit status. */
static int plan_range(const char *cmd, bac_sweep_plan *plan, int k)
{
    char flag[32], msg[BAC_ERR_LEN + 64];
    bac_err err;
    bac_status st;
    snprintf(flag, sizeof flag, "--%s", bac_sweep_names[k]);
    if (!plan->ranges[k]) { /* the gap or the harmonic, not swept */
        plan->nv[k] = 1;
        return BAC_EXIT_OK;
    }
    if ((st = bac_range_parse(plan->ranges[k], flag, &plan->vals[k], &plan->nv[k], &err)))
        return bac_cli_error(cmd, st, err.msg);
    if (k == BAC_SW_HC || k == BAC_SW_HP)
        return BAC_EXIT_OK;
    const bac_param *p = bac_param_find(bac_sweep_names[k]);
    for (int i = 0; i < plan->nv[k]; i++) {
        bac_scene probe = plan->fixed;
        char text[64];
        snprintf(text, sizeof text, "%.17g", plan->vals[k][i]);
        if ((st = bac_scene_set(&probe, p, text, &err))) {
            snprintf(msg, sizeof msg, "%s: %s", flag, err.msg);
            return bac_cli_error(cmd, st, msg);
        }
    }
    return BAC_EXIT_OK;
}

/* --series ROWS: the rows whose time series are kept; 0 or the exit status. */
static int plan_series(const char *cmd, bac_sweep_plan *plan, const char *text)
{
    if (plan->optimize)
        return bac_cli_error(cmd, BAC_EINPUT,
                             "--series: an optimisation has no time series (drop --optimize)");
    long total = plan->total;
    plan->series = calloc((size_t)total, 1);
    if (!plan->series)
        return bac_cli_error(cmd, BAC_ENOMEM, "out of memory");
    if (!strcmp(text, "all")) {
        memset(plan->series, 1, (size_t)total);
        return BAC_EXIT_OK;
    }
    double *rv = NULL;
    int nr = 0;
    bac_err err;
    bac_status st;
    if ((st = bac_range_parse(text, "--series", &rv, &nr, &err)))
        return bac_cli_error(cmd, st, err.msg);
    for (int i = 0; i < nr; i++) {
        if (!(rv[i] >= 0 && rv[i] < total && rv[i] == floor(rv[i]))) {
            char msg[128];
            snprintf(msg, sizeof msg, "--series: %.17g is not a row number (0 to %ld)", rv[i],
                     total - 1);
            free(rv);
            return bac_cli_error(cmd, BAC_EINPUT, msg);
        }
        plan->series[(long)rv[i]] = 1;
    }
    free(rv);
    return BAC_EXIT_OK;
}

/* --harmonic K with its amplitude or phase swept: the body must have a
 * waveform, the harmonic room in it, and a swept phase an amplitude. */
static int plan_harmonic(const char *cmd, const bac_sweep_args *args, bac_sweep_plan *plan)
{
    int swept = args->ranges[BAC_SW_HC] || args->ranges[BAC_SW_HP];
    char msg[BAC_ERR_LEN + 128], w[256];
    if (!swept) {
        if (args->harmonic)
            return bac_cli_error(cmd, BAC_EINPUT,
                                 "--harmonic: nothing to sweep (give --harmonic-amplitude or "
                                 "--harmonic-phase)");
        return BAC_EXIT_OK;
    }
    plan->harmonic = args->harmonic ? args->harmonic : 2;
    const bac_body_kind *kind = bac_scene_body_kind(&plan->fixed);
    if (!kind || !bac_body_kind_uses(kind, "waveform")) {
        snprintf(msg, sizeof msg, "--harmonic-%s: body %s has no waveform",
                 args->ranges[BAC_SW_HC] ? "amplitude" : "phase", kind ? kind->name : "?");
        return bac_cli_error(cmd, BAC_EINPUT, msg);
    }
    double c, p;
    harmonic_now(&plan->fixed.waveform, plan->harmonic, &c, &p);
    bac_waveform_format(&plan->fixed.waveform, w, sizeof w);
    if (!args->ranges[BAC_SW_HC] && c == 0.0) {
        snprintf(msg, sizeof msg,
                 "--harmonic-phase: harmonic %d is not in the waveform '%s' (give "
                 "--harmonic-amplitude too)",
                 plan->harmonic, w);
        return bac_cli_error(cmd, BAC_EINPUT, msg);
    }
    bac_waveform probe = plan->fixed.waveform;
    if (set_harmonic(&probe, plan->harmonic, 1.0, 0.0)) {
        snprintf(msg, sizeof msg, "--harmonic %d: the waveform '%s' has %d harmonics already",
                 plan->harmonic, w, BAC_WAVEFORM_MAX);
        return bac_cli_error(cmd, BAC_EINPUT, msg);
    }
    return BAC_EXIT_OK;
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
 * R_circle. 0 or the exit status. */
static int plan_scenes(const char *cmd, bac_sweep_plan *plan)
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
        const bac_sliding_data *tab = sc.sliding_table;
        if (tab && bac_sliding_kind_has(sc.sliding_law, BAC_SLIDING_DATA) &&
            sc.nrods != tab->interfaces + 1) {
            char msg[BAC_ERR_LEN + 160];
            snprintf(msg, sizeof msg,
                     "--nrods %d conflicts with the sliding data '%.300s', whose header "
                     "t,L1,...,L%d fixes N = %d (leave --nrods out)",
                     sc.nrods, tab->source, tab->interfaces, tab->interfaces + 1);
            return bac_cli_error(cmd, BAC_EINPUT, msg);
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
            bac_waveform_format(&sc.waveform, w, sizeof w);
            snprintf(msg, sizeof msg, "row %ld (nrods %d, aspect %.12g, amplitude %.12g%s%s): %s",
                     i * stride, sc.nrods, sc.aspect, sc.amplitude,
                     plan->harmonic ? ", waveform " : "", plan->harmonic ? w : "", err.msg);
            return bac_cli_error(cmd, st, msg);
        }
        plan->turning |= !body.half_mirror;
        bac_body_free(&body);
    }
    return BAC_EXIT_OK;
}

/* The CSV's header: the base columns, the harmonic's (cK,pK), and dtheta,
 * R_circle when some row can turn (the period analysis only; an optimum
 * has no single dtheta). */
static void plan_header(bac_sweep_plan *plan)
{
    size_t cap = sizeof plan->header;
    char results[256];
    bac_quantity_keys(BAC_IN_SWEEP, results, sizeof results);
    int n = plan->optimize || plan->held
                ? snprintf(plan->header, cap, "%s", plan->optimize ? HEADER_OPT : HEADER_HELD)
                : snprintf(plan->header, cap, "%s%s%s", HEADER_HEAD, results, HEADER_TAIL);
    if (plan->harmonic)
        n += snprintf(plan->header + n, cap - (size_t)n, ",c%d,p%d", plan->harmonic,
                      plan->harmonic);
    if (plan->turning && !plan->optimize && !plan->held) { /* dtheta, R_circle */
        bac_quantity_keys(BAC_IN_SWEEP_TURN, results, sizeof results);
        n += snprintf(plan->header + n, cap - (size_t)n, "%s", results);
    }
    if (!plan->legacy)
        n += snprintf(plan->header + n, cap - (size_t)n, ",quality,body");
    snprintf(plan->header + n, cap - (size_t)n, "\n");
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

static int plan_checked(const char *cmd, const bac_sweep_args *args, bac_sweep_plan *plan)
{
    int status;
    plan->held = plan->fixed.wall;
    if (args->ranges[BAC_SW_GAP] && !plan->held)
        return bac_cli_error(cmd, BAC_EINPUT, "--wall-gap: only with the wall (--wall)");
    if (args->optimize && plan->held)
        return bac_cli_error(cmd, BAC_EINPUT,
                             "--optimize: the free colony's eta; the anchored colony (--wall) "
                             "has none (sweep --nlambda instead)");
    if (args->optimize && args->ranges[BAC_SW_NLAMBDA]) {
        char msg[128];
        snprintf(msg, sizeof msg,
                 "--nlambda %.40s: --optimize chooses N_lambda itself (drop --nlambda)",
                 args->ranges[BAC_SW_NLAMBDA]);
        return bac_cli_error(cmd, BAC_EINPUT, msg);
    }
    if ((status = plan_harmonic(cmd, args, plan)))
        return status;
    for (int k = 0; k < NSWEPT; k++)
        if ((status = plan_range(cmd, plan, k)))
            return status;
    if (args->eta_only && !args->optimize)
        return bac_cli_error(cmd, BAC_EINPUT, "--eta-only needs --optimize");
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
        return bac_cli_error(cmd, BAC_EINPUT, msg);
    }
    if ((status = plan_scenes(cmd, plan)))
        return status;
    plan_header(plan);
    return args->series ? plan_series(cmd, plan, args->series) : BAC_EXIT_OK;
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
    harmonic_now(&plan->fixed.waveform, plan->harmonic, c, p);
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
    sc.aspect = plan->vals[BAC_SW_ASPECT][idx[BAC_SW_ASPECT]];
    sc.amplitude = plan->vals[BAC_SW_AMPLITUDE][idx[BAC_SW_AMPLITUDE]];
    if (plan->vals[BAC_SW_GAP])
        sc.wall_gap = plan->vals[BAC_SW_GAP][idx[BAC_SW_GAP]];
    sc.nlambda = plan->vals[BAC_SW_NLAMBDA][idx[BAC_SW_NLAMBDA]];
    if (plan->harmonic) {
        double c, p;
        bac_sweep_plan_harmonic(plan, row, &c, &p);
        set_harmonic(&sc.waveform, plan->harmonic, c, p); /* room checked by the plan */
    }
    return sc;
}

int bac_sweep_plan_build(const char *cmd, const bac_sweep_args *args, const bac_scene *fixed,
                         bac_sweep_plan *plan)
{
    memset(plan, 0, sizeof *plan);
    plan->fixed = *fixed;
    for (int k = 0; k < NSWEPT; k++)
        plan->ranges[k] = args->ranges[k];
    if (!plan->ranges[BAC_SW_NLAMBDA])
        plan->ranges[BAC_SW_NLAMBDA] = "0.2"; /* the scene's default, one value */
    if (!plan->ranges[BAC_SW_NRODS]) {
        /* 16, or the N that the sliding data's header fixes (one plan a
         * process: the text lives in static storage, as argv's do) */
        static char header_n[16];
        int table = fixed->sliding_table && bac_sliding_kind_has(fixed->sliding_law,
                                                                 BAC_SLIDING_DATA);
        snprintf(header_n, sizeof header_n, "%d", table ? fixed->nrods : 16);
        plan->ranges[BAC_SW_NRODS] = header_n;
    }
    plan->shard_k = args->shard[0];
    plan->shard_m = args->shard[1];
    plan->out = args->out;
    int status = plan_checked(cmd, args, plan);
    if (status)
        bac_sweep_plan_free(plan);
    return status;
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

json_t *bac_sweep_scene_record(const bac_scene *sc, int legacy, int skip_swept)
{
    json_t *f = json_object();
    size_t np;
    const bac_param *ps = bac_params(&np);
    for (size_t i = 0; i < np; i++) {
        const char *base = (const char *)sc + ps[i].offset;
        int swept = 0;
        for (int k = 0; k < NSWEPT; k++)
            swept |= skip_swept && !strcmp(ps[i].name, bac_sweep_names[k]);
        if (swept)
            continue;
        if (ps[i].quiet && ps[i].type != BAC_PARAM_WAVEFORM &&
            (ps[i].type == BAC_PARAM_INT ? *(const int *)(const void *)base == (int)ps[i].def
                                         : *(const double *)(const void *)base == ps[i].def))
            continue; /* added later: at its default, the record is as it was */
        int iv = ps[i].type == BAC_PARAM_INT ? *(const int *)(const void *)base : 0;
        double dv = ps[i].type == BAC_PARAM_DOUBLE ? *(const double *)(const void *)base : 0.0;
        if (ps[i].type == BAC_PARAM_WAVEFORM) {
            char w[256];
            bac_waveform_format((const bac_waveform *)(const void *)base, w, sizeof w);
            json_object_set_new(f, ps[i].name, json_string(w));
        } else if (!legacy && ps[i].choices) { /* words read as words */
            char w[64];
            json_object_set_new(f, ps[i].name, json_string(bac_choice_word(ps[i].choices, iv, w, sizeof w)));
        } else if (!legacy && ps[i].auto_allowed &&
                   (ps[i].type == BAC_PARAM_INT ? iv == 0 : dv == 0.0)) {
            json_object_set_new(f, ps[i].name, json_string("auto"));
        } else if (ps[i].type == BAC_PARAM_INT) {
            json_object_set_new(f, ps[i].name, json_integer(*(const int *)(const void *)base));
        } else {
            json_object_set_new(f, ps[i].name, json_real(*(const double *)(const void *)base));
        }
    }
    /* sliding data: which file, so a resume with other data is refused */
    if (sc->sliding_table)
        json_object_set_new(f, "sliding-data", json_string(sc->sliding_table->source));
    return f;
}

char *bac_sweep_plan_manifest(const bac_sweep_plan *plan)
{
    json_t *o = json_object(), *r = json_object();
    for (int i = 0; i < NSWEPT; i++)
        if (plan->ranges[i]) /* the harmonic's only when swept: older records still match */
            json_object_set_new(r, bac_sweep_names[i], json_string(plan->ranges[i]));
    if (plan->harmonic)
        json_object_set_new(o, "harmonic", json_integer(plan->harmonic));
    json_t *f = bac_sweep_scene_record(&plan->fixed, plan->legacy, 1);
    json_object_set_new(o, "program", json_string("bacillaria sweep"));
    json_object_set_new(o, "ranges", r);
    json_object_set_new(o, "fixed", f);
    json_object_set_new(o, "columns", json_string(bac_sweep_plan_header(plan)));
    json_object_set_new(o, "shard", json_pack("[ii]", plan->shard_k, plan->shard_m));
    char *t = json_dumps(o, JSON_INDENT(2) | JSON_SORT_KEYS | JSON_REAL_PRECISION(17));
    json_decref(o);
    return t;
}

double bac_sweep_plan_row_size(const bac_sweep_plan *plan, long row)
{
    bac_scene sc = bac_sweep_plan_scene(plan, row);
    bac_period_estimate e;
    bac_err err;
    if (bac_period_estimate_scene(&sc, NULL, &e, &err) != BAC_OK)
        return pow((double)sc.nrods * sc.aspect, 3.0) * 1e-9;
    if (e.seconds > 0.0)
        return e.seconds;
    /* the iterative solver's time is not foretold: in the same unit, its
     * matrix-vector products (about 100 a solve, a pair each) */
    return (double)e.solves * e.blobs * e.blobs * 100.0 * BAC_EST_NS_PAIR * 1e-9;
}
