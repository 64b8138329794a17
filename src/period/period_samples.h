/*
 * period_samples.h: the period analysis from raw samples, shared by
 * bac_period_compute (all samples solved at once) and bac_live (samples
 * solved one step at a time). Model-internal: not installed as public API
 * beyond these two declarations.
 *
 * A bac_sample holds one instant's solve in internal units (h = 1, T = 1,
 * mu = 1): body-frame U', Omega, U1', the coupling M_UOmega, power P and the
 * in-plane translational resistance (xx, xz, zz).
 */
#ifndef BAC_PERIOD_SAMPLES_H
#define BAC_PERIOD_SAMPLES_H

#include "core/solver.h"
#include "model/body.h"
#include "period/period_types.h"

typedef struct {
    double Ux, Uz, Om, U1x, U1z, MUOx, MUOz, P, Rxx, Rxz, Rzz;
    /* a held body (period.h): sum_b z_b lambda_b,x, the total force on the
     * fluid (x, z) and its torque about the origin (y) */
    double Qz, Fx, Fz, Ty;
} bac_sample;

/* The held parts of one solve from the blob positions and forces (3n). */
void bac_sample_take_held(bac_sample *s, size_t n, const double *pos, const double *lambda);

/* The in-plane parts of one solve. */
void bac_sample_take(bac_sample *s, const bac_rigid *r);

/* Finish a period from K uniform samples raw[0..K-1] (t_k = k/K): fills the
 * summary, the time series, scene, layout and samples of out (which owns
 * its arrays); the solver fields of out are left to the caller. loads (or
 * NULL) are the rods' loads on the fluid, 3 nrods per sample (F_x, F_z,
 * T_y about the rod centre, bac_body_rod_loads): with them the forces
 * between cells are filled. */
bac_status bac_period_finish_samples(const bac_body *body, int K, const bac_sample *raw,
                                     const double *loads, bac_period *out, bac_err *err);

#endif
