/*
 * optimize.h: the wave that swims best (issue "sweeps and figures"): the
 * N_lambda in [lo, hi] that maximises eta, and the one that maximises
 * |U_swim|, for a fixed colony and cell shape.
 *
 * Method: a coarse scan (`coarse` equal steps, both ends included) finds
 * the best grid point of each objective; a golden-section search then
 * refines it inside the bracket of its two neighbours until the bracket is
 * narrower than tol (absolute, in N_lambda). Each evaluation is one period
 * (bac_period_compute); evaluations are counted, and points are shared
 * between the two objectives. A multimodal objective is located to the
 * coarse grid's resolution first: a peak narrower than two grid steps can
 * be missed (the caller chooses `coarse`). Nothing prints.
 */
#ifndef BAC_OPTIMIZE_H
#define BAC_OPTIMIZE_H

#include "core/bac_err.h"
#include "model/scene.h"

typedef struct {
    double nlambda_eta_max, eta_max;
    double nlambda_speed_max, U_swim_at_speed_max;
    int evaluations;
} bac_optimum;

bac_status bac_optimize_nlambda(const bac_scene *base, double lo, double hi, int coarse,
                                double tol, bac_optimum *out, bac_err *err);

#endif
