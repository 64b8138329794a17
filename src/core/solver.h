/*
 * solver.h: a body of blobs at one instant in Stokes flow (docs/model.md
 * sections 4 and 10): the blob mobility solve and the constraint that holds
 * the body, dense and direct or iterative.
 *
 * Input: n blobs of one radius a at body-frame positions r_b (relative to
 * the point about which torques and rotations are taken, normally the
 * centre of mass) with prescribed velocities w_b. The core knows nothing
 * about diatoms: any body whose shape is a prescribed function of time can
 * be solved.
 *
 * Two steps. (1) The linear algebra: the mobility M of the kernel
 * (mobility.h, RPY by default) and M X = B for a set of right-hand sides,
 * one Cholesky factorisation (LAPACKE dpotrf, dpotrs) or one CG run for all
 * of them. (2) The constraint kind (constraint.h) says which right-hand
 * sides and turns X into the blob forces lambda (force on the fluid):
 *   free        the free swimmer, M lambda = U + Omega x r_b + w_b,
 *               force and torque free: [K | w], 7 columns or 4 planar,
 *               (U, Omega) = -R^+ K^T M^-1 w with R = K^T M^-1 K, and the
 *               decomposition U1 = -(R^FU)^-1 K_U^T M^-1 w, M_UOmega =
 *               -(R^FU)^-1 R^FOmega, U = U1 + M_UOmega Omega;
 *   prescribed  every blob velocity given: M lambda = w.
 * Every solve then reports the power sum lambda . w, the total force and
 * torque on the fluid and, given the partition of the blobs into rods, the
 * force and torque of every rod about its centre.
 *
 * Planar case: when every blob and every w_b lies in y = 0 (and the kernel
 * has BAC_MOB_KEEPS_PLANE_Y0) the y components decouple and only the
 * (x, z) block of M is factorised (4x less memory, 3.4x fewer flops);
 * U_y = Omega_x = Omega_z = 0 then hold exactly.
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
 * a planar-sized solver first meets a 3D problem (or the iterative method
 * its first problem) and the first time it is given more rods than before.
 */
#ifndef BAC_SOLVER_H
#define BAC_SOLVER_H

#include <stddef.h>

#include "core/bac_err.h"
#include "core/blas_guard.h"
#include "core/constraint.h"
#include "core/mobility.h"

typedef struct bac_solver bac_solver;

typedef enum {
    BAC_PATH_AUTO = 0, /* planar when the input is planar, else 3D */
    BAC_PATH_3D = 1    /* always the general 3D path (for tests, checks) */
} bac_path;

typedef enum {
    BAC_METHOD_DENSE = 0,    /* assemble M, Cholesky (dpotrf), dpotrs */
    BAC_METHOD_ITERATIVE = 1 /* matrix-free preconditioned CG (cg.h), warm
                                started from the previous solve */
} bac_method;

/* A solver for up to nblobs blobs of radius a in a fluid of viscosity mu. */
bac_solver *bac_solver_new(size_t nblobs, double a, double mu, bac_err *err);
void bac_solver_free(bac_solver *self); /* NULL is a no-op */
void bac_solver_set_path(bac_solver *self, bac_path path);
/* The mobility kernel (mobility.h); NULL means RPY, the default. The
 * planar path is taken only with a kernel that has BAC_MOB_KEEPS_PLANE_Y0,
 * mixed precision only with BAC_MOB_ALWAYS_SPD, and the iterative method
 * needs BAC_MOB_MATRIX_FREE (else the solve fails with BAC_EINPUT). */
void bac_solver_set_kernel(bac_solver *self, const bac_mobility *kernel);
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

/* The free swimmer (constraint kind `free`) for n <= nblobs blobs: pos and
 * w are packed xyz (3n), w the deformation velocities. On failure
 * (factorisation, non-finite result) returns BAC_ENUM with words. The same
 * as bac_solver_solve_with with bac_constraint_free and no rods. */
bac_status bac_solver_solve(bac_solver *self, size_t n, const double *pos,
                            const double *w, bac_rigid *out, bac_err *err);

/* Blob forces lambda (3n, packed xyz) of the last successful solve; valid
 * until the next solve or free. */
const double *bac_solver_forces(const bac_solver *self);

/* A body to solve: blobs, and optionally their partition into rods. */
typedef struct {
    size_t n;                 /* blobs, <= the solver's nblobs */
    const double *pos;        /* 3n, packed xyz (torques about the origin) */
    const double *w;          /* 3n: deformation velocities (free) or blob
                                 velocities (prescribed) */
    size_t nrods;             /* 0: no per-rod forces */
    const size_t *rod_first;  /* nrods + 1: rod k has blobs rod_first[k] ..
                                 rod_first[k+1] - 1; rod_first[0] = 0,
                                 rod_first[nrods] = n, increasing */
    const double *rod_centre; /* 3 nrods: the point rod k's torque is about */
} bac_blobs;

/* Result of bac_solver_solve_with. Forces are those the blobs exert on the
 * fluid (lambda); the fluid exerts the opposite on the body. */
typedef struct {
    bac_rigid rigid;          /* the kind's rigid fields, power, planar, ... */
    double force[3];          /* sum_b lambda_b */
    double torque[3];         /* sum_b r_b x lambda_b, about the origin */
    const double *lambda;     /* 3n; valid until the next solve or free */
    size_t nrods;
    const double *rod_force;  /* 3 nrods: sum of lambda_b over rod k */
    const double *rod_torque; /* 3 nrods: sum (r_b - c_k) x lambda_b over rod
                                 k; both NULL when nrods = 0; valid until the
                                 next solve or free */
} bac_solution;

/* Solve body under the constraint kind (constraint.h; NULL: free): one
 * mobility solve for all the kind's right-hand sides, then the kind's
 * reduction, the power, the totals and the per-rod forces. BAC_EINPUT for
 * a bad body (sizes, rod partition), BAC_ENOMEM the first time more rods
 * than ever before are given and memory runs out, BAC_ENUM for numerical
 * failure; out is then not valid. */
bac_status bac_solver_solve_with(bac_solver *self, const bac_constraint *kind,
                                 const bac_blobs *body, bac_solution *out, bac_err *err);

/* Force F_k = sum lambda_b and torque T_k = sum (r_b - c_k) x lambda_b of
 * every rod of body (nrods >= 1, the partition valid) from the blob forces
 * lambda (3n); F and T are 3 nrods. */
void bac_blobs_rod_forces(const bac_blobs *body, const double *lambda, double *F, double *T);

/* Solve the k x k symmetric system A x = b (k <= 6) with the pseudo-inverse
 * of A (eigenvalues below rcond * max|eigenvalue| dropped). A row-major. */
bac_status bac_sym_pinv_solve(int k, const double *A, const double *b,
                              double *x, double rcond, bac_err *err);


#endif
