/*
 * gait_search.h: the search of a family of sliding laws (study/gait.h)
 * for a better gait than the best travelling sine wave (docs/model.md
 * section 11), as a library call that returns its results in memory:
 * every evaluation, the best, the baseline sine, and with W > 1 the
 * Pareto front and the sine waves' curve. `bacillaria gait`
 * (src/cmd/cmd_gait.c) parses, calls this and writes the files;
 * Python's bacillaria.gait (src/api/api.h: bac_api_gait) calls it too.
 *
 * The search is NLopt's (Debian libnlopt-dev; derivative-free: BOBYQA,
 * or COBYLA for one parameter, xtol_abs 1e-4), from S starts: the
 * baseline mapped into the family (or opts->x_from, clamped to the box),
 * then random members (rand() seeded with opts->seed), each at most M
 * evaluations, one period each. The baseline: for eta and speed the best
 * sine wave of bac_optimize (its N_lambda), else the scene's own sine;
 * speed compares at the baseline's power.
 *
 * pareto W >= 2: the front of |U_swim| against eta. W runs (each of S
 * starts), run k maximising w log(eta / eta_b) + (1 - w) log(|U_swim| /
 * U_b), w = 1 - k / (W - 1) (bac_gait_run_weight), eta_b and U_b the best
 * sine waves'; the first start of each run is the best member of the run
 * before. The front is the members no other evaluated member beats in
 * both; the best is the most efficient member.
 *
 * Resume: opts->prior holds evaluations of an earlier search with the same
 * settings and scene (a killed one's, as its callback reported them). The
 * search runs again from the start, answering NLopt from the prior list
 * while it asks for the recorded members (bitwise), so it retraces its
 * path at no cost and computes where the list ends. When the replay ends
 * (the search asks past the list, asks another member, or ends before the
 * list does) the evaluations the results can come from are run again:
 * the best so far and the last met, with W > 1 every member of the front
 * of those met. Each must reproduce its objective and its two numbers
 * within BAC_GAIT_RERUN_TOL, else the search stops with BAC_EINPUT (or the
 * re-run's own failure), result->bad the evaluation's index. Then the
 * prior evaluations not met are dropped, and on_replay_end says how many
 * were kept, before any new evaluation is reported (the caller cuts its
 * file there).
 *
 * Nothing prints and nothing touches files; errors are bac_status with a
 * message in bac_err. Not reentrant (rand(), and NLopt's state a call).
 * Units: those of bac_period (eta 1, U_swim L_c/T, Q_mean h^3/T).
 */
#ifndef BAC_GAIT_SEARCH_H
#define BAC_GAIT_SEARCH_H

#include "core/bac_err.h"
#include "model/scene.h"
#include "study/gait.h"

/* How closely a prior evaluation must reproduce when run again (relative,
 * the largest over the objective and the two numbers; the weighted
 * objective of pareto, a sum of logarithms, absolutely). Measured: an
 * honest resume runs every line again bitwise (0: all 120 lines of a
 * phases search at N = 6, preview, and all 8 at N = 16, standard, with 1 or
 * 2 threads: one thread a sample and one BLAS thread each, so no sum
 * changes order), and the best read back from a --sliding file to 4e-16 to
 * 1e-15 (the file's %.17g of L / L_r); 1e-10 is five decades above that,
 * for another build's round-off, and the printed objective's tenth digit. */
#define BAC_GAIT_RERUN_TOL 1e-10

/* The objectives' names, in the order of bac_gait_objective. */
#define BAC_GAIT_OBJECTIVES "eta|speed|turn|pumping|epsilon"

/* The sine waves of pareto's curve: N_lambda on 61 points over
 * bac_optimize's range. */
#define BAC_GAIT_SINE_POINTS 61

/* One evaluation: its start (run k's start j is k S + j), its objective
 * (pareto: the weighted one of its run), seconds since the search began
 * (a resumed search goes on from the prior list's last), and two of the
 * period's numbers: a, b = eta, U_swim (free colony) or Q_mean, epsilon
 * (wall). Its parameters are a row of the caller's or the result's x. */
typedef struct {
    int start;
    double obj, secs, a, b;
} bac_gait_eval;

/* The baselines: the phase step, value, power and N_lambda of the sine the
 * search starts from; the best sines for eta and for speed (eta and speed
 * objectives, pareto; else zero). */
typedef struct {
    double dphi, value, power, nlambda;
    double eta_max, nl_eta, speed_max, nl_speed;
} bac_gait_baseline;

/* What on_replay_end is told: the first `kept` of the nprior evaluations
 * were met and stay; the rest are dropped, why says why (NULL when none
 * are). ncheck of them were run again, to check_max at most. */
typedef struct {
    long kept, nprior, ncheck;
    double check_max;
    const char *why;
} bac_gait_replay;

typedef struct {
    bac_gait_family family;
    int harmonics;                /* K_h, families harmonics and interfaces */
    bac_gait_objective objective; /* ignored with pareto (eta, then the weights) */
    int pareto;                   /* W: 0 off, else >= 2 */
    int starts, maxeval, seed;    /* S >= 1, M >= 2 */
    const double *x_from;         /* NULL, or the first start (clamped into the box) */
    long nprior;                  /* resume: the prior evaluations and their parameters */
    const bac_gait_eval *prior;   /* (nprior rows of bac_gait_nparams each) */
    const double *prior_x;
    /* Callbacks (each may be NULL; a status other than BAC_OK stops the
     * search with it and the callback's err). on_begin: the baseline is
     * computed, the search begins. on_replay_end: once, before the first
     * evaluation computed (or at the end). on_eval: every evaluation
     * computed (not those replayed), i its index (from 0), x its
     * parameters, best the best objective so far (pareto: of the run). */
    bac_status (*on_begin)(void *ctx, const bac_gait_baseline *base, bac_err *err);
    bac_status (*on_replay_end)(void *ctx, const bac_gait_replay *r, bac_err *err);
    bac_status (*on_eval)(void *ctx, long i, const bac_gait_eval *e, const double *x, double best,
                          bac_err *err);
    void *ctx;
} bac_gait_search_opts;

/* What a search found. evals and x (n rows of nparams) hold every
 * evaluation, the replayed first; ibest the best's index, best its value
 * (the objective; pareto: its eta); umax the largest |b|. With pareto:
 * front (nfront indices, eta ascending) and the sine curve (sine: 61 rows
 * of N_lambda, eta, |U_swim|). bad: on a prior evaluation that does not
 * reproduce, its index (bad_ran: its re-run failed rather than differed),
 * else -1. Owned by the result (bac_gait_result_free). */
typedef struct {
    int nparams;
    long n;
    bac_gait_eval *evals;
    double *x;
    long replayed, ncheck;
    double check_max;
    long ibest;
    double best, umax, seconds;
    bac_gait_baseline base;
    long nfront;
    long *front;
    double *sine;
    long bad;
    int bad_ran;
} bac_gait_result;

/* The defaults of `bacillaria gait`: phases, K_h 3, eta, S 3, M 200,
 * seed 1, no pareto, no prior, no callbacks. */
void bac_gait_search_opts_default(bac_gait_search_opts *o);

/* The refusals of a search before it starts, for a laid-out scene
 * (bac_scene_layout): a body without a sliding law, the scene's own
 * sliding (data, a law, a waveform), pareto 1, pareto with the wall, an
 * objective of the other body, and a turn or pumping objective of a
 * half-period antisymmetric family. BAC_EINPUT naming what. */
bac_status bac_gait_search_check(const bac_scene *scene, const bac_gait_search_opts *o,
                                 bac_err *err);

/* The names of an evaluation's a and b, "eta,U_swim" or "Q_mean,epsilon". */
const char *bac_gait_pair_names(int wall);

/* What a finished search r is compared with: the baseline sine's
 * objective (its eta_max with pareto), and in *has_gain whether the ratio
 * best / baseline means anything (not when the sine gives nothing: a
 * baseline within 1e-9 of the best's size of 0). */
double bac_gait_baseline_of(const bac_gait_result *r, const bac_gait_search_opts *o,
                            int *has_gain);

/* pareto W: run k's weight on log eta, from 1 (eta alone) to 0 (speed). */
double bac_gait_run_weight(int k, int W);

/* The search (checked as bac_gait_search_check does) of a laid-out scene.
 * On BAC_OK *res holds the results; on an error *res holds what is known
 * (bad among it) and must still be freed. */
bac_status bac_gait_search(const bac_scene *scene, const bac_gait_search_opts *o,
                           bac_gait_result *res, bac_err *err);

void bac_gait_result_free(bac_gait_result *res);

#endif
