/*
 * stability.h: where each numerical method of bacillaria breaks, measured
 * (the accuracy issue, part 3; docs/model.md sections 2, 4 and 5).
 *
 * Four studies, each a computation that returns numbers (nothing here
 * prints; `bacillaria bench --stability`, src/cmd/cmd_stability.c, prints
 * them and draws the figure):
 *
 * (a) Time integration over a period. From the same K uniform body-frame
 *     samples U'(t_k), Omega(t_k) (bac_period, output units L_c, T):
 *       explicit Euler, what a naive integrator does,
 *         theta_{k+1} = theta_k + Omega_k dt,
 *         com_{k+1}   = com_k + R(theta_k) U'_k dt,   dt = T / K,
 *       against the quadrature of docs/model.md section 5 (src/period/period.c):
 *         theta spectral from the trigonometric series of Omega, the mean
 *         lab velocity by the trapezoidal rule (the sample mean).
 *     Both give U_swim (mean velocity along the mean e_z) and the net
 *     displacement D over one period (lab frame, x and z). Errors are
 *     against a converged reference: the quadrature at K_ref samples. The
 *     K-sample series are every (K_ref/K)-th sample of the reference
 *     series, so the whole scan costs the K_ref/2 solves of the reference.
 * (b) The singular Stokeslet in place of RPY: the smallest eigenvalue of the
 *     full 3n x 3n mobility of a straight line of blobs (LAPACKE dsyev)
 *     against the spacing s/a. RPY is positive definite at any spacing
 *     (docs/model.md section 2); the Stokeslet is not once blobs come close.
 * (c) Conditioning of the RPY mobility of the same line: the 1-norm
 *     condition number (LAPACKE_dlansy, dpotrf, dpocon: kappa_1 = 1/rcond),
 *     and the relative forward error ||x^ - x||_inf / ||x||_inf of the
 *     Cholesky solve of M x = b with b = M x formed by the dense product
 *     for a known x, to set next to kappa_1 eps.
 * (d) Matrix-free CG (src/core/cg.h) on the planar colony mobility, plain
 *     and with the rod block-diagonal preconditioner, for the four planar
 *     right-hand sides the free-swimmer solve needs (the columns of K for
 *     U'_x, U'_z, Omega_y, and w; docs/model.md section 4).
 *
 * Units: (a) output units (lengths L_c = N h, times T); (b), (c) lengths
 * in the blob radius a, mu = 1, eigenvalues in 1/(mu a); (d) the colony's
 * internal units (h, T, mu = 1). Every result is a plain struct the caller
 * owns; nothing keeps memory between calls.
 */
#ifndef BAC_STABILITY_H
#define BAC_STABILITY_H

#include "core/bac_err.h"
#include "model/scene.h"

/* ---- (a) Euler against the spectral quadrature ------------------------- */

typedef enum {
    BAC_STEP_EULER = 0,   /* explicit Euler, first order */
    BAC_STEP_SPECTRAL = 1 /* docs/model.md section 5, as src/period/period.c */
} bac_step_method;

/* What one integration of one period gives (output units). */
typedef struct {
    double U_swim; /* mean centre-of-mass velocity along the mean e_z, L_c / T */
    double D[2];   /* net displacement over one period, lab (x, z), L_c */
} bac_stability_swim;

/* Integrate K body-frame samples: sample k is Ux[k * stride], Uz[...],
 * Omega[...] (L_c / T, 1 / T), at t_k = k T / K with T = 1. BAC_EINPUT for
 * K < 2 or stride < 1, BAC_ENOMEM. */
bac_status bac_stability_integrate(bac_step_method method, int K, int stride,
                                   const double *Ux, const double *Uz, const double *Omega,
                                   bac_stability_swim *out, bac_err *err);

#define BAC_STABILITY_MAXK 16

typedef struct {
    int nK;                      /* K = K_min, 2 K_min, ..., K_max */
    int K[BAC_STABILITY_MAXK];
    double U_euler[BAC_STABILITY_MAXK], U_spec[BAC_STABILITY_MAXK]; /* L_c / T */
    /* |U - U_ref| / |U_ref| and |D - D_ref| / |D_ref| */
    double err_U_euler[BAC_STABILITY_MAXK], err_U_spec[BAC_STABILITY_MAXK];
    double err_D_euler[BAC_STABILITY_MAXK], err_D_spec[BAC_STABILITY_MAXK];
    int K_ref;
    double U_ref, D_ref[2];
    double ref_change;  /* |U_spec(K_ref / 2) - U_ref| / |U_ref|: the reference's
                           own error is below this */
    double Omega0;      /* Omega(t = 0), 1 / T: Euler's theta_k is the exact
                           theta(t_k - dt/2) plus the constant Omega0 dt / 2
                           (+ O(dt^2)), so D's first-order error is that
                           rotation, |D_Euler - D| / |D| ~ |Omega0| / (2K),
                           which the mean frame, and so U_swim, absorbs */
    int blobs, solves;
    double wall_seconds;
} bac_stability_euler;

/* Study (a) for a scene (scene->samples is ignored). K_min >= 2, K_max =
 * K_min 2^j (at most BAC_STABILITY_MAXK values), K_ref = K_max 2^i, i >= 1.
 * threads as bac_period_opts (0 = OpenMP's default). Errors of
 * bac_period_compute pass through. */
bac_status bac_stability_euler_study(const bac_scene *scene, int K_min, int K_max, int K_ref,
                                     int threads, bac_stability_euler *out, bac_err *err);

/* ---- (b), (c) a line of blobs against its spacing ---------------------- */

typedef struct {
    int nblobs;
    double s_over_a;
    double lmin_rpy, lmax_rpy; /* extreme eigenvalues, 1 / (mu a) */
    double lmin_stokeslet;
    int potrf_rpy;             /* dpotrf info: 0 factorised, else the failing column */
    int potrf_stokeslet;
    double cond1_rpy;          /* 1 / rcond of dpocon (1-norm); INFINITY if dpotrf failed */
    double cond2_rpy;          /* lmax / lmin, the 2-norm condition number */
    double fwd_err_rpy;        /* ||x^ - x||_inf / ||x||_inf of the Cholesky solve */
} bac_stability_line;

/* Both kernels' full 3n x 3n mobility of nblobs (>= 2) blobs of radius a
 * spaced s along x (mu = 1). BAC_EINPUT for bad arguments, BAC_ENOMEM,
 * BAC_ENUM if dsyev fails (a failed dpotrf is a result, not an error). */
bac_status bac_stability_line_point(int nblobs, double a, double s, bac_stability_line *out,
                                    bac_err *err);

/* The spacing in (s_lo, s_hi) where the Stokeslet's smallest eigenvalue
 * crosses 0, by bisection to 1e-10 a (it must be negative at s_lo and
 * positive at s_hi, else BAC_EINPUT). */
bac_status bac_stability_stokeslet_zero(int nblobs, double a, double s_lo, double s_hi,
                                        double *s_zero, bac_err *err);

/* ---- (d) CG with and without the preconditioner ------------------------ */

typedef struct {
    int nrods, blobs, unknowns, block; /* block: blobs per rod */
    int it_plain, it_prec;       /* iterations of the slowest right-hand side */
    int total_plain, total_prec; /* summed over the 4 right-hand sides */
    double res_plain, res_prec;  /* max relative residual reached */
    int conv_plain, conv_prec;   /* 1 if all 4 converged within maxit */
    double sec_plain, sec_prec;  /* wall time of each solve */
    double rel_diff;             /* max |X_plain - X_prec| / max |X_prec| */
} bac_stability_cg;

/* Study (d) for the default scene with nrods rods (its calibrated layout),
 * frozen at time t (in T). A solve that does not converge within maxit is
 * a result (conv = 0), not an error. */
bac_status bac_stability_cg_point(int nrods, double t, double tol, int maxit,
                                  bac_stability_cg *out, bac_err *err);

#endif
