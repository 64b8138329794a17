/*
 * optimize.h: the wave that swims best (issue "sweeps and figures"): the
 * N_lambda in [lo, hi] that maximises eta, and the one that maximises
 * |U_swim|, for a fixed colony and cell shape.
 *
 * Method, two levels:
 *  1. a coarse scan (`coarse` equal steps, both ends included) at the
 *     coarse quality (preview by default: ~7e-3 in U_swim, 8 to 15 times
 *     cheaper than standard) finds the best grid point of each objective;
 *  2. at the scene's own quality, the grid point and its two neighbours are
 *     solved again; if the middle is not the best of the three the bracket
 *     steps along the grid until it is (so a coarse level that misplaces
 *     the peak by a grid step or more is corrected, not trusted); then
 *     Brent's method (parabolic interpolation with golden-section steps)
 *     shrinks the bracket until every point of it lies within
 *     tol_rel |x| + tol_abs of the best point found.
 * Every reported value comes from the scene's quality; the coarse level only
 * chooses where to look. Points solved at the scene's quality are cached and
 * shared between the two objectives. A multimodal objective is located to
 * the coarse grid's resolution first: a peak narrower than two grid steps
 * can be missed (the caller chooses `coarse`).
 *
 * Why by hand and not GSL's gsl_min_fminimizer_brent: one objective
 * evaluation is a whole period (milliseconds to seconds), the two
 * objectives share their points through the cache, and the bracket search
 * on the grid comes first; GSL would add a dependency (and a global abort-
 * on-error handler) for the 40 lines of the iteration itself.
 * Nothing prints.
 */
#ifndef BAC_OPTIMIZE_H
#define BAC_OPTIMIZE_H

#include "core/bac_err.h"
#include "model/scene.h"

typedef struct {
    double lo, hi;       /* the N_lambda range searched */
    int coarse;          /* scan steps, >= 2 */
    int coarse_quality;  /* bac_quality of the scan; -1: the scene's own */
    double tol_rel, tol_abs; /* location: |x - x*| <= tol_rel |x*| + tol_abs */
    int speed;           /* also locate the largest |U_swim| */
    /* Called after each period computed (coarse: 1 for the scan's), or
     * NULL: a command shows progress through this; nothing prints here. */
    void (*progress)(void *ctx, int coarse);
    void *progress_ctx;
} bac_optimize_opts;

/* [0, 2], 20 steps at preview, 1% of N_lambda (plus 1e-4), both objectives. */
void bac_optimize_opts_default(bac_optimize_opts *opts);

typedef struct {
    double nlambda_eta_max, eta_max;
    double nlambda_speed_max, U_swim_at_speed_max; /* NaN when not asked */
    int evaluations;        /* periods computed, both levels */
    int coarse_evaluations; /* of which at the coarse quality */
    double seconds_coarse, seconds_refine; /* wall time of each level */
} bac_optimum;

bac_status bac_optimize(const bac_scene *base, const bac_optimize_opts *opts, bac_optimum *out,
                        bac_err *err);

#endif
