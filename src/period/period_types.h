/*
 * period_types.h: what a period is asked and what it gives (period.h):
 * the options of a period's solves and the bac_period result, its summary
 * and time series. Types alone, with no functions of their own, so that
 * the modules that fill parts of a result (period.c, period_held.c,
 * cell_forces.c) share them without depending on each other.
 */
#ifndef BAC_PERIOD_TYPES_H
#define BAC_PERIOD_TYPES_H

#include "core/solver.h"
#include "model/layout.h"
#include "model/scene.h"

typedef enum {
    BAC_PAR_AUTO = 0,    /* choose by size */
    BAC_PAR_SAMPLES = 1, /* samples in parallel, 1 BLAS thread each */
    BAC_PAR_BLAS = 2     /* samples in turn, threaded BLAS */
} bac_parallel;

typedef enum {
    BAC_SOLVER_AUTO = 0,
    BAC_SOLVER_DENSE = 1,
    BAC_SOLVER_ITERATIVE = 2
} bac_solver_choice;

typedef struct {
    int threads;         /* 0: OpenMP's default (OMP_NUM_THREADS or cores) */
    bac_parallel parallel;
    int full_period;     /* 1: solve all K samples, no half-period shortcut */
    bac_path path;       /* BAC_PATH_3D forces the general path */
    const bac_mobility *kernel; /* NULL: RPY; the singular Stokeslet for studies */
    bac_solver_choice solver; /* auto: dense while its matrix fits in memory */
    double tol;          /* iterative: CG relative residual (0: 1e-8) */
    /* Called after every solved sample (from whichever thread solved it,
     * one call at a time): done of total solves. NULL: none. The core
     * never prints; a command shows progress through this. */
    void (*progress)(void *ctx, int done, int total);
    void *progress_ctx;
} bac_period_opts;

/* Under BAC_PAR_AUTO, scenes above this many unknowns solve samples in turn
 * with threaded BLAS; below, samples run in parallel. Measured on 2 cores
 * (`bacillaria bench`, crossover table): samples in parallel win at every
 * size tried, by 40% at 1020 unknowns and still 8% at 5040 (the largest
 * paper scene), so the switch only guards memory: one matrix per thread,
 * 8 m^2 bytes each (512 MB at 8000). */
#define BAC_PAR_CROSSOVER_UNKNOWNS 8000

#define BAC_DTHETA_STRAIGHT 1e-12

/* U_swim at most this fraction of the largest sample velocity is the
 * solve's round-off (U_swim_roundoff below), and its word in summaries. */
#define BAC_ROUNDOFF_REL 1e-12
#define BAC_ZERO_BY_ROUNDOFF "round-off"
/* The words for a quantity 0 by the half-period mirror (half_mirror below),
 * in the text summary ("0 (mirror symmetry)") and summary.json's NAME_zero_by. */
#define BAC_ZERO_BY_MIRROR "mirror symmetry"

typedef struct {
    /* scene and resolution */
    bac_scene scene;
    bac_layout layout;
    int blobs, unknowns;   /* unknowns of one factorisation */
    int solves;            /* factorisations done */
    int planar;
    int threads;           /* threads used */
    bac_parallel parallel; /* strategy used */
    bac_method method;     /* dense or iterative, as used */
    int mixed;             /* dense solves in mixed precision (dsposv) */
    double tol;            /* iterative: CG tolerance used */
    double iterations_mean;/* iterative: CG iterations per solve (slowest column) */
    int iterations_max;
    double wall_seconds;   /* wall time of the period computation */

    /* summary (output units) */
    double U_swim, U_x, U1_swim, U2_swim, eta, P_swim, P_pull, Omega_max;
    double t_Omega_max;    /* where |Omega| peaks, in T */
    double dtheta;         /* net rotation per period, rad (0 under the mirror symmetry) */
    double R_circle;       /* radius of the long-time circular path of the centre
                              of mass, |d| / (2 |sin(dtheta / 2)|), L_c; NAN when
                              |dtheta| <= BAC_DTHETA_STRAIGHT (a straight path:
                              a turn below round-off of the period's integral) */
    double e_z[2];         /* the mean frame's axis in the lab (x, z), unit */
    /* The body's half-period mirror symmetry holds: declared by its law
     * (L_n(t + T/2) = -L_n(t): a wave of odd harmonics only) and verified
     * (body.h). Then U_x and dtheta of a free body, Q_mean and epsilon of
     * a held one, are 0 by that symmetry (the mirror flips U'_x, Omega and
     * Q): what is computed for them is round-off, and the summaries say
     * "0 (mirror symmetry)". Decided from the law, never from the size of
     * the number. */
    int half_mirror;
    /* U_swim is below the solve's round-off: |U_swim| <= 1e-12 of the
     * largest velocity of the samples, the colony's |U'(t_k)| or a rod's
     * sliding speed, in L_c/T (a colony of 2 rods, which does not
     * swim, gave -1.9e-17; amplitude 1e-20 gave -1.2e-37 where the alpha^2
     * law says +1.5e-40). The summaries then say "0 (round-off)" and give
     * no direction; the computed value stays in summary.json. */
    int U_swim_roundoff;
    /* The same test for U1_swim, U2_swim and U_x; P_pull and eta are the
     * power to pull the body at U_swim and its share (P_pull ~ U_swim^2),
     * round-off with it; dtheta when |dtheta| <= 1e-12 of max |Omega| x T
     * (its integral's round-off). Each says "0 (round-off)" the same way. */
    int U1_swim_roundoff, U2_swim_roundoff, U_x_roundoff, eta_roundoff, dtheta_roundoff;
    double length;         /* L_c in h: the body's length scale */

    /* time series, K = scene.samples entries each, owned by this struct */
    int samples;
    double *t, *Ux, *Uz, *Omega, *theta, *com_x, *com_z, *U1x, *U1z;
    double *MUOx, *MUOz, *gamma_dot, *P;

    /* Forces between cells (docs/model.md section 9), for a body of rods (else
     * forces = 0 and the arrays NULL): S_n, the force rod n+1 exerts on rod
     * n, is the sum over rods m <= n of the force rod m exerts on the fluid
     * (body frame); S_x the sliding force, S_z the normal one, S_M the
     * moment about the contact point of the two rods (the midpoint of their
     * centres), all at sample k and interface n = 1..N-1 at index
     * k (N - 1) + n - 1, in mu L_c^2/T (forces) and mu L_c^3/T (moment). The
     * power balance P(t) = -sum_n S_n,x dL_n/dt holds (tests/test_forces.c). */
    int forces;
    double *S_x, *S_z, *S_M;
    double S_max, S_rms;   /* max and rms over samples and interfaces of |S_x| */
    int S_max_interface;   /* the interface (1..N-1) of S_max */
    double t_S_max;        /* and its sample time, T */
    double S_N_max;        /* max over samples of |S_N| (the total force: 0 for a
                              free swimmer; a check), mu L_c^2/T */

    /* A held body (docs/model.md section 10: the colony anchored above the
     * wall, constraint prescribed): held = 1, and instead of the swimming
     * quantities (U_swim ... and their series, which stay 0 and NULL) the
     * pumping and the anchor's load. Q(t) = (1/(pi mu)) sum_b z_b
     * lambda_b,x, the flux of the x-velocity through any half-plane x = X
     * (L_c^3/T); Q_mean its period mean, Q_amplitude max_t |Q| of the
     * interpolant; P_swim the mean power; epsilon = mu Q_mean^2 / (P_swim
     * L_c^3); the anchor holds -sum lambda_b and -sum r_b x lambda_b (about
     * the origin, on the wall under rod 1's centre): F_anchor (mu L_c^2/T,
     * x and z), T_anchor (mu L_c^3/T, about e_y), their largest magnitudes
     * over the period's samples. The forces between cells are summed from
     * the top rod down (the anchor takes the rest at rod 1). */
    int held;
    double Q_mean, Q_amplitude, t_Q_max, epsilon, F_anchor_max, T_anchor_max;
    double *Q, *F_anchor_x, *F_anchor_z, *T_anchor; /* K each, held only */
} bac_period;

#endif
