/*
 * gait_search.c: the gait search (gait_search.h): NLopt over a gait
 * family, the replay of a prior list with its checks, the Pareto front and
 * the sine waves' curve. docs/model.md section 11 for the families; what
 * is kept and checked on resume is gait_search.h's. Nothing prints.
 */
#include "study/gait_search.h"

#include <math.h>
#include <nlopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/bac_clock.h"
#include "model/body.h"
#include "model/kinds.h"
#include "model/sliding.h"
#include "study/optimize.h"

static const double PI = 3.14159265358979323846;

typedef struct {
    bac_gait g;
    bac_scene scene;
    const bac_gait_search_opts *o;
    int n, wall;
    int W, starts;            /* runs (pareto W, else 1) and starts a run */
    double w, eta_ref, u_ref; /* pareto: the run's weight, the references */
    double t0, soff;
    bac_gait_eval *R; /* every evaluation so far, replayed ones first */
    double *X;
    long nrec, cap;
    long nreplay; /* prior evaluations; R[pos..nreplay) still to be met */
    long pos;
    unsigned char *checked; /* evaluation i was run again and reproduced */
    long ncheck;
    double check_max;
    int replay_over;
    int start;
    long ibest, irun; /* the best so far, and the best of this run */
    nlopt_opt opt;
    bac_status st;
    bac_err err;
    long bad;
    int bad_ran;
} search;

void bac_gait_search_opts_default(bac_gait_search_opts *o)
{
    *o = (bac_gait_search_opts){.family = BAC_GAIT_PHASES, .harmonics = 3,
                                .objective = BAC_GAIT_ETA, .starts = 3, .maxeval = 200,
                                .seed = 1};
}

const char *bac_gait_pair_names(int wall) { return wall ? "Q_mean,epsilon" : "eta,U_swim"; }

double bac_gait_baseline_of(const bac_gait_result *r, const bac_gait_search_opts *o,
                            int *has_gain)
{
    double base = o->pareto ? r->base.eta_max : r->base.value;
    *has_gain = fabs(base) > 1e-9 * fabs(r->best); /* the sine pumps nothing: no ratio */
    return base;
}

double bac_gait_run_weight(int k, int W) { return W > 1 ? 1.0 - (double)k / (W - 1) : 1.0; }

static double *xrow(const search *s, long i) { return s->X + (size_t)i * (size_t)s->n; }

static double scalarised(const search *s, double w, double eta, double u)
{
    return w * log(fmax(eta, 1e-300) / s->eta_ref) +
           (1 - w) * log(fmax(fabs(u), 1e-300) / s->u_ref);
}

static int grow(search *s)
{
    if (s->nrec < s->cap)
        return 0;
    long cap = s->cap ? 2 * s->cap : 1024;
    while (cap < s->nrec + 1)
        cap *= 2;
    bac_gait_eval *R = realloc(s->R, (size_t)cap * sizeof *R);
    if (R)
        s->R = R;
    double *X = realloc(s->X, (size_t)cap * (size_t)(s->n ? s->n : 1) * sizeof *X);
    if (X)
        s->X = X;
    unsigned char *C = realloc(s->checked, (size_t)cap);
    if (C) {
        memset(C + s->cap, 0, (size_t)(cap - s->cap));
        s->checked = C;
    }
    if (!R || !X || !C)
        return -1;
    s->cap = cap;
    return 0;
}

static void note_best(search *s, long i)
{
    if (s->ibest < 0 || s->R[i].obj > s->R[s->ibest].obj)
        s->ibest = i;
    if (s->irun < 0 || s->R[i].obj > s->R[s->irun].obj)
        s->irun = i;
}

static double fail(search *s, bac_status st)
{
    s->st = st;
    nlopt_force_stop(s->opt);
    return -HUGE_VAL;
}

/* Evaluation i run again: its member's period, and the objective of its
 * run's weight. BAC_EINPUT, naming it and both values, when it does not
 * reproduce within BAC_GAIT_RERUN_TOL. */
static bac_status check_line(search *s, long i)
{
    if (s->checked[i])
        return BAC_OK;
    bac_err err;
    double v = 0.0;
    bac_period p;
    bac_status st = bac_gait_value(&s->g, &s->scene, xrow(s, i), &v, &p, &err);
    if (st) {
        s->bad = i;
        s->bad_ran = 1;
        return bac_fail(&s->err, st, "evaluation %ld run again: %s", i + 1, err.msg);
    }
    const bac_gait_eval *r = &s->R[i];
    double a = s->wall ? p.Q_mean : p.eta, b = s->wall ? p.epsilon : p.U_swim;
    bac_period_free(&p);
    int weighted = s->W > 1; /* pareto: a sum of logarithms, compared absolutely */
    if (weighted)
        v = scalarised(s, bac_gait_run_weight(r->start / s->starts, s->W), a, b);
    const char *names[3] = {"objective", s->wall ? "Q_mean" : "eta",
                            s->wall ? "epsilon" : "U_swim"};
    const double rec[3] = {r->obj, r->a, r->b}, again[3] = {v, a, b};
    int worst = 0;
    double dmax = -1.0;
    for (int k = 0; k < 3; k++) {
        double scale = k == 0 && weighted ? 1.0 : fmax(fabs(rec[k]), fabs(again[k]));
        double d = rec[k] == again[k] ? 0.0 : fabs(rec[k] - again[k]) / scale;
        if (!(d <= dmax)) { /* NaN is the worst */
            dmax = d;
            worst = k;
        }
    }
    s->ncheck++;
    if (!(dmax <= BAC_GAIT_RERUN_TOL)) {
        s->bad = i;
        s->bad_ran = 0;
        return bac_fail(&s->err, BAC_EINPUT,
                        "evaluation %ld does not reproduce: %s %.10g on record, %.10g run again "
                        "(%s difference %.1e, tolerance %.0e)",
                        i + 1, names[worst], rec[worst], again[worst],
                        worst == 0 && weighted ? "absolute" : "relative", dmax,
                        BAC_GAIT_RERUN_TOL);
    }
    s->check_max = fmax(s->check_max, dmax);
    s->checked[i] = 1;
    return BAC_OK;
}

/* The front of the first nr evaluations of R: members no other of them
 * beats in both eta (a) and |U_swim| (b), by eta ascending. idx gets their
 * indices; their count, -1 out of memory. */
static const bac_gait_eval *sort_R; /* qsort has no context argument */
static int by_eta(const void *pa, const void *pb) /* eta descending, then speed */
{
    const bac_gait_eval *a = &sort_R[*(const long *)pa], *b = &sort_R[*(const long *)pb];
    if (a->a != b->a)
        return a->a < b->a ? 1 : -1;
    if (fabs(a->b) != fabs(b->b))
        return fabs(a->b) < fabs(b->b) ? 1 : -1;
    long ia = *(const long *)pa, ib = *(const long *)pb; /* a member met twice: its first */
    return ia < ib ? -1 : ia > ib;
}

static long front(const bac_gait_eval *R, long nr, long *idx)
{
    long *all = malloc((size_t)(nr ? nr : 1) * sizeof *all);
    if (!all)
        return -1;
    for (long i = 0; i < nr; i++)
        all[i] = i;
    sort_R = R;
    qsort(all, (size_t)nr, sizeof *all, by_eta); /* eta descending */
    long m = 0;
    double umax = -1.0;
    for (long k = 0; k < nr; k++) { /* on the front: faster than every more efficient one */
        double u = fabs(R[all[k]].b);
        if (u > umax) {
            idx[m++] = all[k];
            umax = u;
        }
    }
    free(all);
    for (long k = 0; k < m / 2; k++) { /* eta ascending */
        long t = idx[k];
        idx[k] = idx[m - 1 - k];
        idx[m - 1 - k] = t;
    }
    return m;
}

/* The checks of the replay's end: the best of the first m, the last, with
 * pareto the front of them. */
static bac_status check_met(search *s, long m)
{
    long ib = 0;
    for (long i = 1; i < m; i++)
        if (s->R[i].obj > s->R[ib].obj)
            ib = i;
    bac_status st = check_line(s, ib);
    if (!st)
        st = check_line(s, m - 1);
    if (!st && s->W > 1) { /* the front of the evaluations met */
        long *idx = malloc((size_t)m * sizeof *idx);
        long nf = idx ? front(s->R, m, idx) : -1;
        if (nf < 0)
            st = bac_fail(&s->err, BAC_ENOMEM, "out of memory for the front");
        for (long k = 0; !st && k < nf; k++)
            st = check_line(s, idx[k]);
        free(idx);
    }
    return st;
}

/* The replay is over (why: the reason the prior evaluations not met are
 * dropped): those met that a result can come from are run again, the
 * caller is told, the rest dropped. Once; 0, or the search's status set. */
static int end_replay(search *s, const char *why)
{
    if (s->replay_over)
        return 0;
    s->replay_over = 1;
    long m = s->pos < s->nreplay ? s->pos : s->nreplay;
    bac_status st = m > 0 ? check_met(s, m) : BAC_OK;
    bac_gait_replay r = {.kept = m, .nprior = s->nreplay, .ncheck = s->ncheck,
                         .check_max = s->check_max, .why = m < s->nreplay ? why : NULL};
    if (!st && s->o->on_replay_end)
        st = s->o->on_replay_end(s->o->ctx, &r, &s->err);
    if (st) {
        s->st = st;
        return -1;
    }
    s->nreplay = s->nrec = m;
    return 0;
}

/* A new evaluation of x: its period, recorded and reported. */
static double compute(search *s, unsigned n, const double *x)
{
    bac_err err;
    double v = 0.0;
    bac_period p;
    bac_status st = bac_gait_value(&s->g, &s->scene, x, &v, &p, &err);
    if (st) {
        bac_fail(&s->err, st, "%s", err.msg);
        return fail(s, st);
    }
    double a = s->wall ? p.Q_mean : p.eta, b = s->wall ? p.epsilon : p.U_swim;
    bac_period_free(&p);
    if (!isfinite(a) || !isfinite(b)) {
        bac_fail(&s->err, BAC_ENUM, "gait: evaluation %ld: %s is not finite", s->nrec + 1,
                 !isfinite(a) ? (s->wall ? "Q_mean" : "eta") : (s->wall ? "epsilon" : "U_swim"));
        return fail(s, BAC_ENUM);
    }
    if (s->w >= 0)
        v = scalarised(s, s->w, a, b);
    if (grow(s)) {
        bac_fail(&s->err, BAC_ENOMEM, "out of memory for the search's record");
        return fail(s, BAC_ENOMEM);
    }
    double el = s->soff + (bac_clock_seconds() - s->t0);
    long i = s->nrec++;
    s->R[i] = (bac_gait_eval){.start = s->start, .obj = v, .secs = el, .a = a, .b = b};
    memcpy(xrow(s, i), x, n * sizeof *x);
    s->pos = s->nrec;
    note_best(s, i);
    if (s->o->on_eval &&
        (st = s->o->on_eval(s->o->ctx, i, &s->R[i], xrow(s, i), s->R[s->ibest].obj, &s->err)))
        return fail(s, st);
    return v;
}

static double objective(unsigned n, const double *x, double *grad, void *data)
{
    (void)grad;
    search *s = data;
    if (s->st)
        return -HUGE_VAL;
    if (s->pos < s->nreplay) { /* the prior list answers, while it is this path */
        const bac_gait_eval *r = &s->R[s->pos];
        if (r->start == s->start && !memcmp(xrow(s, s->pos), x, n * sizeof *x)) {
            note_best(s, s->pos);
            return s->R[s->pos++].obj;
        }
    }
    if (!s->replay_over) {
        char why[160];
        snprintf(why, sizeof why,
                 "at evaluation %ld the search asks for another member than the one recorded "
                 "(another build of the program or of NLopt, or the line was edited)",
                 s->pos + 1);
        if (end_replay(s, why))
            return fail(s, s->st);
    }
    return compute(s, n, x);
}

/* Every run and start, NLopt asking, the prior list answering while it
 * can. */
static void run_search(search *s, const double *lo, const double *hi, const double *x0)
{
    const bac_gait_search_opts *o = s->o;
    double *x = calloc((size_t)(s->n ? s->n : 1), sizeof *x);
    double *warm = calloc((size_t)(s->n ? s->n : 1), sizeof *warm);
    if (!x || !warm) {
        s->st = bac_fail(&s->err, BAC_ENOMEM, "out of memory");
        free(x);
        free(warm);
        return;
    }
    memcpy(warm, x0, (size_t)s->n * sizeof *warm);
    srand((unsigned)o->seed);
    for (int k = 0; k < s->W && !s->st; k++) {
        s->w = o->pareto ? bac_gait_run_weight(k, s->W) : -1.0;
        s->irun = -1;
        s->ibest = o->pareto ? -1 : s->ibest; /* pareto: a run's own best */
        for (int j = 0; j < o->starts && !s->st; j++) {
            for (int i = 0; i < s->n; i++)
                x[i] = j == 0 ? warm[i] : lo[i] + (hi[i] - lo[i]) * rand() / (double)RAND_MAX;
            s->start = k * o->starts + j;
            s->opt = nlopt_create(s->n >= 2 ? NLOPT_LN_BOBYQA : NLOPT_LN_COBYLA, (unsigned)s->n);
            nlopt_set_lower_bounds(s->opt, lo);
            nlopt_set_upper_bounds(s->opt, hi);
            nlopt_set_max_objective(s->opt, objective, s);
            nlopt_set_maxeval(s->opt, o->maxeval);
            nlopt_set_xtol_abs1(s->opt, 1e-4);
            double fx;
            nlopt_optimize(s->opt, x, &fx);
            nlopt_destroy(s->opt);
            s->opt = NULL;
        }
        if (s->irun >= 0) /* the next weight starts from this one's best */
            memcpy(warm, xrow(s, s->irun), (size_t)s->n * sizeof *warm);
    }
    free(x);
    free(warm);
}

/* The baselines (gait_search.h): the best sine of optimize for eta and
 * speed (pareto: both), else the scene's own. */
static bac_status baseline(const bac_gait *g, const bac_scene *sc, int pareto,
                           bac_gait_baseline *bl, bac_err *err)
{
    bac_status st;
    bac_scene b = *sc;
    *bl = (bac_gait_baseline){0};
    if (pareto || g->objective == BAC_GAIT_ETA || g->objective == BAC_GAIT_SPEED) {
        bac_optimize_opts oo;
        bac_optimize_opts_default(&oo);
        if (pareto)
            oo.speed = 1;
        bac_optimum o;
        if ((st = bac_optimize(sc, &oo, &o, err)))
            return st;
        b.nlambda = g->objective == BAC_GAIT_SPEED ? o.nlambda_speed_max : o.nlambda_eta_max;
        bl->eta_max = o.eta_max;
        bl->nl_eta = o.nlambda_eta_max;
        bl->speed_max = fabs(o.U_swim_at_speed_max);
        bl->nl_speed = o.nlambda_speed_max;
    }
    bl->nlambda = b.nlambda;
    bl->dphi = 2 * PI * b.nlambda / (sc->nrods - 1);
    bac_gait step = *g;
    step.family = BAC_GAIT_STEP;
    bac_period p;
    if ((st = bac_gait_value(&step, &b, &bl->dphi, &bl->value, &p, err)))
        return st;
    bl->power = p.P_swim;
    bac_period_free(&p);
    return BAC_OK;
}

bac_status bac_gait_search_check(const bac_scene *scene, const bac_gait_search_opts *o,
                                 bac_err *err)
{
    if (!bac_body_kind_uses(bac_scene_body_kind(scene), "sliding-law"))
        return bac_fail(err, BAC_EINPUT, "gait: the body has no sliding law (the colony)");
    int wallobj = o->objective == BAC_GAIT_PUMPING || o->objective == BAC_GAIT_EPSILON;
    /* the family gives the sliding: a law, a waveform or data of the scene's
     * would be ignored, or worse, be the baseline */
    const bac_sliding_params *sl = bac_sliding_of(scene);
    if (sl->sliding_table || sl->sliding_law != bac_sliding_kind_default() ||
        !bac_waveform_is_sine(bac_scene_waveform(scene)))
        return bac_fail(err, BAC_EINPUT, "%s",
                        bac_sliding_of(scene)->sliding_table
                            ? "--sliding: a search makes its own sliding (its family's); to "
                              "start from a gait, --from its search's folder"
                            : "--sliding-law and --waveform: a search makes its own sliding "
                              "(its family's) and compares it with the sine wave; leave them "
                              "at the default");
    if (o->pareto == 1)
        return bac_fail(err, BAC_EINPUT, "--pareto 1: a front needs 2 runs or more (W >= 2)");
    if (o->pareto && scene->wall)
        return bac_fail(err, BAC_EINPUT, "--pareto is the front of speed against eta, the free "
                                         "colony's: drop --wall");
    if (!o->pareto && wallobj != scene->wall)
        return bac_fail(err, BAC_EINPUT, "%s",
                        wallobj ? "--objective pumping and epsilon are the anchored "
                                  "colony's: add --wall"
                                : "--wall: the anchored colony's objectives are pumping "
                                  "and epsilon");
    /* a family of sines (any phases, peaks) keeps L_n(t + T/2) = -L_n(t): the
     * colony's mirror half a period on, so nothing turns or pumps, by symmetry */
    int odd = o->family == BAC_GAIT_STEP || o->family == BAC_GAIT_PHASES || o->harmonics == 1;
    if (!o->pareto && odd && (wallobj || o->objective == BAC_GAIT_TURN)) {
        char fw[16], ow[16];
        return bac_fail(err, BAC_EINPUT,
                        "--objective %s: every member of the family %s%s is half-period "
                        "antisymmetric (L_n(t + T/2) = -L_n(t)), which %s by symmetry; search "
                        "--family harmonics or interfaces with --harmonics 2 or more",
                        bac_choice_word(BAC_GAIT_OBJECTIVES, o->objective, ow, sizeof ow),
                        bac_choice_word(BAC_GAIT_FAMILIES, o->family, fw, sizeof fw),
                        o->family >= BAC_GAIT_HARMONICS ? " with --harmonics 1" : "",
                        o->objective == BAC_GAIT_TURN ? "never turns (dtheta = 0)"
                                                      : "pumps nothing (Q_mean = 0)");
    }
    if (o->starts < 1 || o->maxeval < 2 || o->pareto < 0 || o->harmonics < 1 ||
        o->harmonics > 8)
        return bac_fail(err, BAC_EINPUT,
                        "gait: starts must be >= 1, maxeval >= 2, pareto >= 0 and harmonics "
                        "1 to 8, got %d, %d, %d and %d",
                        o->starts, o->maxeval, o->pareto, o->harmonics);
    return BAC_OK;
}

/* The prior evaluations into the search: in order of start, each start a
 * run's, every number finite. */
static bac_status take_prior(search *s, bac_err *err)
{
    const bac_gait_search_opts *o = s->o;
    const long runs = (long)s->W * s->starts;
    if (o->nprior > 0 && (!o->prior || !o->prior_x))
        return bac_fail(err, BAC_EINPUT, "gait: %ld prior evaluations without their data",
                        o->nprior);
    for (long i = 0; i < o->nprior; i++) {
        const bac_gait_eval *r = &o->prior[i];
        int ok = r->start >= 0 && r->start < runs && (i == 0 || r->start >= o->prior[i - 1].start)
                 && isfinite(r->obj) && isfinite(r->secs) && isfinite(r->a) && isfinite(r->b);
        for (int k = 0; ok && k < s->n; k++)
            ok = isfinite(o->prior_x[(size_t)i * (size_t)s->n + (size_t)k]);
        if (!ok)
            return bac_fail(err, BAC_EINPUT,
                            "gait: prior evaluation %ld is not one of this search's (start %d of "
                            "%ld, in order, every number finite)",
                            i + 1, r->start, runs);
        s->nrec = i;
        if (grow(s))
            return bac_fail(err, BAC_ENOMEM, "out of memory for the search's record");
        s->R[i] = *r;
        memcpy(xrow(s, i), o->prior_x + (size_t)i * (size_t)s->n, (size_t)s->n * sizeof(double));
    }
    s->nrec = s->nreplay = o->nprior > 0 ? o->nprior : 0;
    s->soff = s->nrec ? s->R[s->nrec - 1].secs : 0.0;
    return BAC_OK;
}

/* pareto: the front of every evaluation and the sine waves over
 * optimize's N_lambda range, for comparison. */
static bac_status pareto_parts(search *s, bac_gait_result *res, bac_err *err)
{
    res->front = malloc((size_t)(s->nrec ? s->nrec : 1) * sizeof *res->front);
    res->nfront = res->front ? front(s->R, s->nrec, res->front) : -1;
    res->sine = malloc(3 * BAC_GAIT_SINE_POINTS * sizeof *res->sine);
    if (res->nfront < 0 || !res->sine) {
        res->nfront = 0;
        return bac_fail(err, BAC_ENOMEM, "out of memory for the front");
    }
    bac_optimize_opts oo;
    bac_optimize_opts_default(&oo);
    bac_gait step = s->g;
    step.family = BAC_GAIT_STEP;
    for (int k = 0; k < BAC_GAIT_SINE_POINTS; k++) {
        double nl = oo.lo + (oo.hi - oo.lo) * k / (BAC_GAIT_SINE_POINTS - 1.0),
               dphi = 2 * PI * nl / (s->scene.nrods - 1), v;
        bac_period p;
        bac_status st = bac_gait_value(&step, &s->scene, &dphi, &v, &p, err);
        if (st)
            return st;
        double *row = res->sine + 3 * k;
        row[0] = nl;
        row[1] = p.eta;
        row[2] = fabs(p.U_swim);
        bac_period_free(&p);
    }
    return BAC_OK;
}

/* The search's results from its record: the best (pareto: the most
 * efficient member; one from the prior list run again), umax, pareto's
 * parts. */
static bac_status results(search *s, bac_gait_result *res, bac_err *err)
{
    long ib = s->ibest;
    if (s->o->pareto)
        for (long i = 0; i < s->nrec; i++)
            if (s->R[i].a > s->R[ib].a)
                ib = i;
    bac_status st;
    /* a best from the prior list was run again when the replay ended
     * (end_replay); so it is, whatever the path to here */
    if (ib < res->replayed && (st = check_line(s, ib))) {
        *err = s->err;
        return st;
    }
    res->ibest = ib;
    res->best = s->o->pareto ? s->R[ib].a : s->R[ib].obj;
    res->umax = 0.0;
    for (long i = 0; i < s->nrec; i++)
        res->umax = fmax(res->umax, fabs(s->R[i].b));
    return s->o->pareto ? pareto_parts(s, res, err) : BAC_OK;
}

/* The search's record handed to the result (and freed with it). */
static void hand_over(search *s, bac_gait_result *res)
{
    res->n = s->nrec;
    res->evals = s->R;
    res->x = s->X;
    res->ncheck = s->ncheck;
    res->check_max = s->check_max;
    res->bad = s->bad;
    res->bad_ran = s->bad_ran;
    s->R = NULL;
    s->X = NULL;
    free(s->checked);
    s->checked = NULL;
}

/* The search itself once its box and start are known; s->st and s->err
 * say how it ended. */
static void search_body(search *s, const double *lo, const double *hi, const double *x0,
                        bac_gait_result *res)
{
    if (s->o->on_begin && (s->st = s->o->on_begin(s->o->ctx, &res->base, &s->err)))
        return;
    run_search(s, lo, hi, x0);
    if (!s->st) /* the search is over before the prior list: checked, the rest dropped */
        end_replay(s, "the search ended before it asked for them");
    res->seconds = s->soff + bac_clock_seconds() - s->t0;
    res->replayed = s->nreplay < s->pos ? s->nreplay : s->pos;
    if (!s->st && s->ibest < 0)
        s->st = bac_fail(&s->err, BAC_ENUM, "gait: the search evaluated nothing");
    if (!s->st)
        s->st = results(s, res, &s->err);
}

bac_status bac_gait_search(const bac_scene *scene, const bac_gait_search_opts *o,
                           bac_gait_result *res, bac_err *err)
{
    *res = (bac_gait_result){.ibest = -1, .bad = -1};
    bac_status st = bac_gait_search_check(scene, o, err);
    if (st)
        return st;
    search s = {.g = {.family = o->family, .harmonics = o->harmonics,
                      .objective = o->pareto ? BAC_GAIT_ETA : o->objective},
                .scene = *scene, .o = o, .wall = scene->wall, .w = -1.0, .ibest = -1,
                .irun = -1, .W = o->pareto ? o->pareto : 1, .starts = o->starts, .bad = -1};
    s.n = res->nparams = bac_gait_nparams(&s.g, scene->nrods);
    if (s.n < 1)
        return bac_fail(err, BAC_EINPUT, "gait: the family has no parameters for this N");
    double *mem = calloc(3 * (size_t)s.n, sizeof *mem);
    if (!mem)
        return bac_fail(err, BAC_ENOMEM, "out of memory");
    double *lo = mem, *hi = mem + s.n, *x0 = mem + 2 * s.n;
    if (!(st = take_prior(&s, err)) && !(st = baseline(&s.g, scene, o->pareto, &res->base, err))) {
        s.g.p_ref = res->base.power;
        s.eta_ref = res->base.eta_max;
        s.u_ref = res->base.speed_max;
        bac_gait_bounds(&s.g, scene->nrods, res->base.dphi, lo, hi, x0);
        if (o->x_from) /* another search's best, inside the box */
            for (int i = 0; i < s.n; i++)
                x0[i] = fmin(hi[i], fmax(lo[i], o->x_from[i]));
        s.t0 = bac_clock_seconds();
        search_body(&s, lo, hi, x0, res);
        if ((st = s.st))
            *err = s.err;
    }
    hand_over(&s, res);
    free(mem);
    return st;
}

void bac_gait_result_free(bac_gait_result *res)
{
    if (!res)
        return;
    free(res->evals);
    free(res->x);
    free(res->front);
    free(res->sine);
    *res = (bac_gait_result){.ibest = -1, .bad = -1};
}
