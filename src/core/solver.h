/*
 * solver.h: the free-swimmer problem at one instant (MODEL.md section 4),
 * dense and direct.
 *
 * Input: n blobs of one radius a at body-frame positions r_b (relative to
 * the point about which torques and rotations are taken, normally the
 * centre of mass) with prescribed deformation velocities w_b. The core knows
 * nothing about diatoms: any body whose shape is a prescribed function of
 * time can be solved.
 *
 * Unknowns: blob forces lambda (on the fluid) and the rigid velocity
 * (U, Omega). Equations: M lambda = U + Omega x r_b + w_b, sum lambda = 0,
 * sum r_b x lambda = 0. With K (3n x 6) mapping (U, Omega) to blob
 * velocities:
 *     R = K^T M^-1 K             (6 x 6 resistance of the frozen shape)
 *     (U, Omega) = -R^+ K^T M^-1 w
 * One Cholesky factorisation of M (LAPACKE dpotrf) serves all right-hand
 * sides (dpotrs on [K | w], 7 columns, or 4 in the planar case). R^+ is the
 * pseudo-inverse: a straight line of blobs cannot resist spinning about its
 * own axis, and that null mode gets zero spin.
 *
 * Planar case: when every blob and every w_b lies in y = 0 the y components
 * decouple and only the (x, z) block of M is factorised (4x less memory,
 * 3.4x fewer flops); U_y = Omega_x = Omega_z = 0 then hold exactly.
 *
 * Decomposition: U1 = -(R^FU)^-1 K_U^T M^-1 w (subproblem 1, Omega = 0,
 * force free), M_UOmega = -(R^FU)^-1 R^FOmega, and U = U1 + M_UOmega Omega.
 *
 * Units are whatever the caller uses consistently (mu, lengths, times).
 * Iterative method: the same right-hand sides solved by matrix-free CG with
 * a block-diagonal preconditioner (src/core/cg.h), warm started from the
 * previous solve; O(n) memory instead of O(n^2). Measured on 2 cores: dense
 * is 10 to 25 times faster up to 1700 blobs, so it is the choice until the
 * matrix no longer fits in memory.
 *
 * The solver holds its workspace; the dense matrix is allocated on the
 * first dense solve, and a solve allocates nothing else except the one time
 * a planar-sized solver first meets a 3D problem.
 */
#ifndef BAC_SOLVER_H
#define BAC_SOLVER_H

#include <stddef.h>

#include "core/bac_err.h"
#include "core/rpy.h"

typedef struct bac_solver bac_solver;

typedef enum {
    BAC_PATH_AUTO = 0, /* planar when the input is planar, else 3D */
    BAC_PATH_3D = 1    /* always the general 3D path (for tests, checks) */
} bac_path;

/* Result of one solve. Indices of 6-vectors: Ux Uy Uz Omx Omy Omz. */
typedef struct {
    double U[3], Omega[3]; /* rigid velocity of the body frame */
    double U1[3];          /* subproblem 1 (Omega = 0, force free) */
    double M_UOmega[9];    /* -(R^FU)^-1 R^FOmega, row-major: [U_i][Omega_j] */
    double R[36];          /* resistance (F, T) = R (U, Omega), row-major.
                              Planar path: only rows/columns 0, 2, 4 are
                              computed, the others are left 0. */
    double power;          /* P = sum_b lambda_b . w_b */
    int planar;            /* 1 if the planar path was taken */
    int iterations;        /* iterative method: CG iterations (0 for dense) */
    int mixed;             /* dense: solved in mixed precision (dsposv) */
} bac_rigid;

typedef enum {
    BAC_METHOD_DENSE = 0,    /* assemble M, Cholesky (dpotrf), dpotrs */
    BAC_METHOD_ITERATIVE = 1 /* matrix-free preconditioned CG (cg.h), warm
                                started from the previous solve */
} bac_method;

/* A solver for up to nblobs blobs of radius a in a fluid of viscosity mu. */
bac_solver *bac_solver_new(size_t nblobs, double a, double mu, bac_err *err);
void bac_solver_free(bac_solver *self); /* NULL is a no-op */
void bac_solver_set_path(bac_solver *self, bac_path path);
/* The pair kernel (rpy.h); RPY unless changed. */
void bac_solver_set_kernel(bac_solver *self, bac_kernel kernel);
/* Dense (default) or iterative; tol is CG's relative residual per column
 * (<= 0 keeps the default 1e-8). */
void bac_solver_set_method(bac_solver *self, bac_method method, double tol);
/* Dense systems from this many unknowns are solved in mixed precision
 * (single-precision Cholesky refined to double, LAPACK dsposv); measured
 * crossover in README "Speed". */
#define BAC_MIXED_MIN_UNKNOWNS 2000

/* Allow (1, default) or forbid (0) mixed precision for large dense solves. */
void bac_solver_set_mixed(bac_solver *self, int mixed);

/* Iterative: the preconditioner's blocks of consecutive blobs (one rigid
 * rod each); 0 for none. */
void bac_solver_set_blocks(bac_solver *self, int block);

/* Solve for n <= nblobs blobs: pos and w are packed xyz (3n). On failure
 * (factorisation, non-finite result) returns BAC_ENUM with words. */
bac_status bac_solver_solve(bac_solver *self, size_t n, const double *pos,
                            const double *w, bac_rigid *out, bac_err *err);

/* Blob forces lambda (3n, packed xyz) of the last successful solve; valid
 * until the next solve or free. */
const double *bac_solver_forces(const bac_solver *self);

/* Solve the k x k symmetric system A x = b (k <= 6) with the pseudo-inverse
 * of A (eigenvalues below rcond * max|eigenvalue| dropped). A row-major. */
bac_status bac_sym_pinv_solve(int k, const double *A, const double *b,
                              double *x, double rcond, bac_err *err);

/* Number of threads BLAS may use in the calling thread (OpenBLAS). */
void bac_blas_set_threads(int threads);
int bac_blas_get_threads(void);

#endif
