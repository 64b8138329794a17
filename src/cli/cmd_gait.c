/*
 * cmd_gait.c: `bacillaria gait`, a search of a family of sliding laws for
 * a better gait than the best travelling sine wave (MODEL.md section 11;
 * the families and objectives are src/model/gait.h).
 *
 *   bacillaria gait [scene flags] [--family step|phases|harmonics]
 *                   [--harmonics K] [--objective eta|speed|turn|pumping|epsilon]
 *                   [--starts S] [--maxeval M] [--seed S] --out DIR
 *
 * The search is NLopt's (Debian libnlopt-dev; derivative-free: BOBYQA, or
 * COBYLA for one parameter), from S starts: the baseline mapped into the
 * family, then random members (seeded), each at most M evaluations, one
 * period each. The baseline: for eta and speed the best sine wave of
 * `optimize` (its N_lambda), else the scene's own sine; speed compares at
 * the baseline's power. Written: DIR/gait.csv (every evaluation: its
 * number, start, objective, seconds since the start), DIR/best_sliding.csv
 * (the best member as a --sliding file, t in periods, L in L_r, which
 * `run --sliding` reads back: checked here, the objective again) and
 * DIR/gait.json (family, objective, baseline, best, gain, the parameters,
 * evaluations and time). Progress on stderr.
 *
 * Not yet: a checkpoint to resume from after a kill, --pareto, the family
 * of per-interface harmonics (issue 15 lists them).
 */
#include <errno.h>
#include <jansson.h>
#include <limits.h>
#include <math.h>
#include <nlopt.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "core/bac_clock.h"
#include "io/output.h"
#include "io/sliding_file.h"
#include "model/body.h"
#include "model/gait.h"
#include "model/kinds.h"
#include "model/optimize.h"

static const double PI = 3.14159265358979323846;

typedef struct {
    int family, harmonics, objective, starts, maxeval, seed;
    const char *out;
} gait_settings;

#define S(f) offsetof(gait_settings, f)
static const bac_opt gait_opts[] = {
    {.name = "family", .type = BAC_OPT_CHOICE, .offset = S(family),
     .choices = "step|phases|harmonics", .def = "phases", .group = "search",
     .help = "step: the sine wave's phase step (what optimize\n"
             "searches); phases: every interface's own phase;\n"
             "harmonics: a travelling wave of K harmonics"},
    {.name = "harmonics", .metavar = "K", .type = BAC_OPT_INT, .offset = S(harmonics), .min = 1,
     .max = 8, .def = "3", .help = "harmonics of the family harmonics"},
    {.name = "objective", .type = BAC_OPT_CHOICE, .offset = S(objective),
     .choices = "eta|speed|turn|pumping|epsilon", .def = "eta",
     .help = "what to maximise: eta; |U_swim| at the baseline's\n"
             "power; |dtheta|; with --wall |Q_mean| or epsilon"},
    {.name = "starts", .metavar = "S", .type = BAC_OPT_INT, .offset = S(starts), .min = 1,
     .max = 100, .def = "3", .help = "starts: the baseline, then random members"},
    {.name = "maxeval", .metavar = "M", .type = BAC_OPT_INT, .offset = S(maxeval), .min = 2,
     .max = 100000, .def = "200", .help = "evaluations (periods) a start at most"},
    {.name = "seed", .metavar = "S", .type = BAC_OPT_INT, .offset = S(seed), .min = 0,
     .max = 1000000000, .def = "1", .help = "the random starts' seed"},
    {.name = "out", .metavar = "DIR", .type = BAC_OPT_STR, .offset = S(out), .group = "flags",
     .help = "where gait.csv, gait.json and best_sliding.csv go;\nrequired"},
    {.name = "help", .type = BAC_OPT_HELP},
    {0}};
#undef S

static const bac_cli_cmd gait_cmd = {
    .name = "gait",
    .usage = "usage: bacillaria gait [scene flags] [--family step|phases|harmonics] "
             "[--objective O] --out DIR\n\n"
             "Search a family of sliding laws for a better gait than the best sine wave\n"
             "(NLopt, derivative-free, several starts), one period an evaluation; the best\n"
             "as DIR/best_sliding.csv for run --sliding, the history in DIR/gait.csv.\n",
    .scene = BAC_CLI_SCENE_UNLISTED,
    .opts = gait_opts};

/* One search's state, for the objective callback. */
typedef struct {
    bac_gait g;
    bac_scene scene;
    FILE *csv;
    int evals, total, start;
    double t0, best;
    double *xbest;
    int n;
    bac_status st;
    bac_err err;
} search;

static double objective(unsigned n, const double *x, double *grad, void *data)
{
    (void)grad;
    search *s = data;
    double v = 0.0;
    bac_err err;
    bac_status st = bac_gait_value(&s->g, &s->scene, x, &v, NULL, &err);
    if (st) {
        s->st = st;
        s->err = err;
        return -HUGE_VAL;
    }
    s->evals++;
    double el = bac_clock_seconds() - s->t0;
    fprintf(s->csv, "%d,%d,%.17g,%.3f\n", s->evals, s->start, v, el);
    if (v > s->best) {
        s->best = v;
        memcpy(s->xbest, x, n * sizeof *x);
    }
    char tail[96];
    snprintf(tail, sizeof tail, "best %.6g, %.0f s", s->best, el);
    bac_cli_progress(s->evals, s->total, "evaluations", tail);
    return v;
}

/* The family's bounds and the baseline (a sine of phase step dphi) in it. */
static void bounds(const bac_gait *g, int n, double dphi, double *lo, double *hi, double *x0)
{
    for (int i = 0; i < n; i++) {
        lo[i] = -2 * PI;
        hi[i] = 2 * PI;
        x0[i] = g->family == BAC_GAIT_PHASES ? (i + 1) * dphi : dphi;
    }
    if (g->family == BAC_GAIT_HARMONICS)
        for (int k = 2; k <= g->harmonics; k++) {
            lo[2 * k - 3] = -1.0; /* relative amplitude */
            hi[2 * k - 3] = 1.0;
            x0[2 * k - 3] = 0.0;
            lo[2 * k - 2] = -PI; /* phase */
            hi[2 * k - 2] = PI;
            x0[2 * k - 2] = 0.0;
        }
    for (int i = 0; i < n; i++) /* a start inside the bounds */
        x0[i] = fmin(hi[i], fmax(lo[i], x0[i]));
}

/* DIR/best_sliding.csv: the member as sliding data, L in L_r, the closing
 * row at t = 1 (the reader's rule). */
static bac_status write_sliding(const char *dir, const bac_sliding_data *tab, double Lr,
                                bac_err *err)
{
    char *buf = NULL;
    size_t size = 0;
    FILE *f = open_memstream(&buf, &size);
    if (!f)
        return bac_fail(err, BAC_ENOMEM, "gait: out of memory for the sliding file");
    fprintf(f, "t");
    for (int n = 0; n < tab->interfaces; n++)
        fprintf(f, ",L%d", n + 1);
    fprintf(f, "\n");
    for (int j = 0; j <= tab->rows; j++) {
        int r = j % tab->rows;
        fprintf(f, "%.17g", j == tab->rows ? 1.0 : tab->t[r]);
        for (int n = 0; n < tab->interfaces; n++)
            fprintf(f, ",%.17g", tab->L[(size_t)r * tab->interfaces + n] / Lr);
        fprintf(f, "\n");
    }
    fclose(f);
    bac_status st = bac_out_write_atomic(dir, "best_sliding.csv", buf, size, err);
    free(buf);
    return st;
}

/* The baseline: the best sine of optimize for eta and speed, else the
 * scene's own; its phase step, value and power. */
static int baseline(const char *cmd, const bac_gait *g, const bac_scene *sc, double *dphi,
                    double *value, double *power, double *nl)
{
    bac_err err;
    bac_status st;
    bac_scene b = *sc;
    if (g->objective == BAC_GAIT_ETA || g->objective == BAC_GAIT_SPEED) {
        bac_optimize_opts oo;
        bac_optimize_opts_default(&oo);
        bac_optimum o;
        if ((st = bac_optimize(sc, &oo, &o, &err)))
            return bac_cli_error(cmd, st, err.msg);
        b.nlambda = g->objective == BAC_GAIT_ETA ? o.nlambda_eta_max : o.nlambda_speed_max;
    }
    *nl = b.nlambda;
    *dphi = 2 * PI * b.nlambda / (sc->nrods - 1);
    bac_gait step = *g;
    step.family = BAC_GAIT_STEP;
    bac_period p;
    if ((st = bac_gait_value(&step, &b, dphi, value, &p, &err)))
        return bac_cli_error(cmd, st, err.msg);
    *power = p.P_swim;
    bac_period_free(&p);
    return BAC_EXIT_OK;
}

int bac_cmd_gait(int argc, char **argv)
{
    const char *cmd = "gait";
    bac_scene scene;
    bac_scene_defaults(&scene);
    gait_settings gs = {.out = NULL};
    int status = bac_cli_parse(&gait_cmd, argc, argv, &gs, &scene);
    if (status != BAC_CLI_GO)
        return status;
    bac_err err;
    bac_status st;
    if (!gs.out)
        return bac_cli_error(cmd, BAC_EINPUT, "--out DIR is required");
    if ((st = bac_scene_layout(&scene, NULL, &err)))
        return bac_cli_error(cmd, st, err.msg);
    if (!bac_body_kind_uses(bac_scene_body_kind(&scene), "sliding-law"))
        return bac_cli_error(cmd, BAC_EINPUT, "gait: the body has no sliding law (the colony)");
    int wallobj = gs.objective == BAC_GAIT_PUMPING || gs.objective == BAC_GAIT_EPSILON;
    if (wallobj != scene.wall)
        return bac_cli_error(cmd, BAC_EINPUT,
                             wallobj ? "--objective pumping and epsilon are the anchored "
                                       "colony's: add --wall"
                                     : "--wall: the anchored colony's objectives are pumping "
                                       "and epsilon");
    if (bac_out_prepare_dir(gs.out, &err))
        return bac_cli_error(cmd, BAC_EINPUT, err.msg);
    search s = {.g = {.family = gs.family, .harmonics = gs.harmonics,
                      .objective = gs.objective},
                .scene = scene, .best = -HUGE_VAL, .st = BAC_OK};
    s.n = bac_gait_nparams(&s.g, scene.nrods);
    double dphi = 0.0, base = 0.0, power = 0.0, nl = 0.0;
    if ((status = baseline(cmd, &s.g, &scene, &dphi, &base, &power, &nl)))
        return status;
    s.g.p_ref = power;
    double *mem = calloc(4 * (size_t)(s.n > 0 ? s.n : 1), sizeof *mem);
    if (!mem)
        return bac_cli_error(cmd, BAC_ENOMEM, "out of memory");
    double *lo = mem, *hi = mem + s.n, *x0 = mem + 2 * s.n;
    s.xbest = mem + 3 * s.n;
    bounds(&s.g, s.n, dphi, lo, hi, x0);
    char cpath[PATH_MAX + 32];
    snprintf(cpath, sizeof cpath, "%s/gait.csv", gs.out);
    s.csv = fopen(cpath, "w");
    if (!s.csv) {
        free(mem);
        char msg[PATH_MAX + 96];
        snprintf(msg, sizeof msg, "output: cannot write '%s': %s", cpath, strerror(errno));
        return bac_cli_error(cmd, BAC_EINPUT, msg);
    }
    fprintf(s.csv, "evaluation,start,objective,seconds\n");
    s.t0 = bac_clock_seconds();
    s.total = gs.starts * gs.maxeval;
    srand((unsigned)gs.seed);
    for (int k = 0; k < gs.starts && !s.st; k++) {
        double *x = calloc((size_t)s.n, sizeof *x);
        if (!x)
            break;
        for (int i = 0; i < s.n; i++)
            x[i] = k == 0 ? x0[i] : lo[i] + (hi[i] - lo[i]) * rand() / (double)RAND_MAX;
        s.start = k;
        nlopt_opt o = nlopt_create(s.n >= 2 ? NLOPT_LN_BOBYQA : NLOPT_LN_COBYLA, (unsigned)s.n);
        nlopt_set_lower_bounds(o, lo);
        nlopt_set_upper_bounds(o, hi);
        nlopt_set_max_objective(o, objective, &s);
        nlopt_set_maxeval(o, gs.maxeval);
        nlopt_set_xtol_abs1(o, 1e-4);
        double fx;
        nlopt_optimize(o, x, &fx);
        nlopt_destroy(o);
        free(x);
    }
    fclose(s.csv);
    double seconds = bac_clock_seconds() - s.t0;
    if (s.st) {
        free(mem);
        return bac_cli_error(cmd, s.st, s.err.msg);
    }
    /* the best as a --sliding file, read back and run again */
    bac_sliding_data tab;
    if ((st = bac_gait_table(&s.g, &scene, s.xbest, 0, &tab, &err)) ||
        (st = write_sliding(gs.out, &tab, scene.aspect, &err))) {
        bac_gait_table_free(&tab);
        free(mem);
        return bac_cli_error(cmd, st, err.msg);
    }
    bac_gait_table_free(&tab);
    char spath[PATH_MAX + 32];
    snprintf(spath, sizeof spath, "%s/best_sliding.csv", gs.out);
    bac_sliding_data *back = NULL;
    bac_period p;
    double again = NAN;
    if ((st = bac_sliding_file_read(spath, scene.nrods, scene.aspect, 0.0, 0, &back, &err)) == 0) {
        bac_scene sc = scene;
        sc.sliding_table = back;
        sc.sliding_law = bac_sliding_kind_find("table");
        if ((st = bac_period_compute(&sc, NULL, &p, &err)) == 0) {
            again = bac_gait_objective_of(&s.g, &p);
            bac_period_free(&p);
        }
        bac_sliding_file_free(back);
    }
    if (st) {
        free(mem);
        return bac_cli_error(cmd, st, err.msg);
    }
    char fw[16], ow[16];
    bac_choice_word(gait_opts[0].choices, gs.family, fw, sizeof fw);
    bac_choice_word(gait_opts[2].choices, gs.objective, ow, sizeof ow);
    json_t *j = json_object(), *xa = json_array();
    for (int i = 0; i < s.n; i++)
        json_array_append_new(xa, json_real(s.xbest[i]));
    json_object_set_new(j, "family", json_string(fw));
    json_object_set_new(j, "objective", json_string(ow));
    json_object_set_new(j, "baseline", json_real(base));
    json_object_set_new(j, "baseline_nlambda", json_real(nl));
    json_object_set_new(j, "best", json_real(s.best));
    json_object_set_new(j, "best_again_from_file", json_real(again));
    json_object_set_new(j, "gain", fabs(base) > 1e-9 * fabs(s.best) ? json_real(s.best / base)
                                                                    : json_null());
    json_object_set_new(j, "parameters", xa);
    json_object_set_new(j, "evaluations", json_integer(s.evals));
    json_object_set_new(j, "starts", json_integer(gs.starts));
    json_object_set_new(j, "seconds", json_real(seconds));
    json_object_set_new(j, "sliding_file", json_string("best_sliding.csv"));
    char *text = json_dumps(j, JSON_INDENT(2) | JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(17));
    json_decref(j);
    st = text ? bac_out_write_atomic(gs.out, "gait.json", text, strlen(text), &err)
              : bac_fail(&err, BAC_ENOMEM, "out of memory");
    free(text);
    free(mem);
    if (st)
        return bac_cli_error(cmd, st, err.msg);
    char gain[64];
    if (fabs(base) > 1e-9 * fabs(s.best)) /* the sine pumps nothing: no ratio */
        snprintf(gain, sizeof gain, "gain %.4gx", s.best / base);
    else
        snprintf(gain, sizeof gain, "the sine gives 0 (by symmetry)");
    printf("gait %s, objective %s: best %.10g, baseline (sine, N_lambda %.4f) %.10g, %s; %d "
           "evaluations in %.1f s; %s/best_sliding.csv runs again to %.10g (relative %.1e)\n",
           fw, ow, s.best, nl, base, gain, s.evals, seconds, gs.out, again,
           fabs(again - s.best) / fmax(fabs(s.best), 1e-300));
    return BAC_EXIT_OK;
}
