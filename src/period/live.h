/*
 * live.h: the colony stepped in time, one sample at a time, for a live view
 * (the terminal explorer) and for anything that wants to watch a period
 * being computed.
 *
 * A bac_live is planned once for a scene (layout, solver, samples K, as
 * bac_period_compute would choose them) and then stepped: each
 * bac_live_step solves the body's problem at the next sample t_k = k T / K
 * (no half-period shortcut: every step is a real instant). When the K-th
 * sample of a period is in, the period is finished exactly as
 * bac_period_compute finishes one: the same numbers and the same files as
 * `bacillaria run`.
 *
 * Two kinds of body, as bac_period_compute solves them:
 *   - free (the colony): the free-swimmer problem; the lab-frame
 *     orientation theta and centre of mass advance by the trapezoidal rule,
 *     for drawing; the period gives spectral theta, U_swim, eta, ...;
 *   - held (the colony anchored above a wall, scene wall on, docs/model.md
 *     section 10: a constraint without rigid motion, bac_body_constraint):
 *     each sample is solved with the body's constraint and kernel (the
 *     wall's), nothing moves (theta 0, the "centre" the anchor point (0, 0)
 *     on the wall under rod 1), and the state reports the pumping flux Q(t)
 *     and power P(t) at the sample, and with a period Q_mean, Q_amplitude,
 *     epsilon, P_swim and the anchor's peaks (period.h's held fields)
 *     instead of the swimming numbers (which are 0).
 *
 * Threads: a bac_live is used by one thread (the worker). The state getters
 * return copies or pointers valid until the next step; a UI thread reads a
 * copy the worker publishes (src/tui does that under its own lock). Nothing
 * prints. Units as bac_period: L_c = N h, T, mu. Bodies of rods only: body
 * flagellum is refused (BAC_EINPUT), the view draws rods.
 */
#ifndef BAC_LIVE_H
#define BAC_LIVE_H

#include "core/bac_err.h"
#include "period/period.h"
#include "model/scene.h"

typedef struct bac_live bac_live;

/* Plan a live run for scene (validated here). NULL with err on failure. */
bac_live *bac_live_new(const bac_scene *scene, const bac_period_opts *opts, bac_err *err);
void bac_live_free(bac_live *self); /* NULL is a no-op */

/* Solve the next sample; on the last sample of a period, finish it. */
bac_status bac_live_step(bac_live *self, bac_err *err);

/* What a view needs, copied out. */
typedef struct {
    int k, K;              /* next sample to solve, samples per period */
    int periods;           /* periods completed */
    double t;              /* time of the last solved sample, in T (running) */
    double theta;          /* lab orientation at t, rad */
    double com_x, com_z;   /* lab centre of mass at t, L_c */
    double Ux, Uz, Omega;  /* body-frame velocity at t, L_c/T and 1/T */
    double step_seconds;   /* wall time of the last step */
    int nrods, blobs;
    bac_layout layout;
    int unknowns;
    int have_period;       /* a period is complete: summary below is valid */
    double U_swim, U1_swim, U2_swim, eta, Omega_max, P_swim;
    double dtheta;         /* net rotation a period, rad (0 under the mirror symmetry) */
    /* below the solve's round-off: shown as 0 (period.h) */
    int U_swim_roundoff, U1_swim_roundoff, U2_swim_roundoff, eta_roundoff, dtheta_roundoff;
    /* a held body (held = 1; then U_swim ... dtheta are 0): at the last
     * solved sample Q(t) (L_c^3/T), P(t) (mu L_c^3/T^2) and the anchor's
     * force (mu L_c^2/T); with have_period the period's summary (period.h) */
    int held;
    double Q, P, F_anchor_x, F_anchor_z;
    double Q_mean, Q_amplitude, epsilon, F_anchor_max, T_anchor_max;
} bac_live_state;

void bac_live_get(const bac_live *self, bac_live_state *out);

/* The current period's samples so far: Omega(t_j) and U'_z(t_j), j < k (and
 * the rest of the previous period's values, or 0), K values each. Valid
 * until the next step. */
const double *bac_live_omega(const bac_live *self);
const double *bac_live_uz(const bac_live *self);
/* Likewise Q(t_j) (L_c^3/T) and P(t_j) (mu L_c^3/T^2): a held body's
 * series (zeros for a free one). */
const double *bac_live_q(const bac_live *self);
const double *bac_live_power(const bac_live *self);

/* Rod centres and axis directions in the lab frame at the last solved
 * sample: x, z (L_c) and the unit axis (ax, az), nrods each. A held body:
 * the wall's frame, rod n's axis at z = (1/2 + g + n) h above the wall,
 * rod 1's centre at x = 0, every axis e_x. */
void bac_live_rods(const bac_live *self, double *x, double *z, double *ax, double *az);

/* The last completed period, as bac_period_compute would return it; NULL
 * before the first one. Valid until the next step that completes a period. */
const bac_period *bac_live_period(const bac_live *self);

#endif
