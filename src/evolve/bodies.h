/*
 * bodies.h: several rigid bodies of blobs at one instant, in the lab frame
 * (docs/model.md section 13, with the blob model of section 2, the free
 * swimmer of section 4 and the wall of section 10): what a scene that evolves
 * in time solves at every step.
 *
 * Input: n blobs of one radius a at lab positions r_i, each of exactly one
 * body b (a range [first, first + count) of the blobs), w_i the prescribed
 * deformation velocity of every blob in the lab frame (a colony's sliding;
 * NULL: none), and a linear background flow u_inf(r) = G r (G a 3x3
 * velocity gradient, row-major, u_i = G_ij r_j; NULL: fluid at rest; a flow
 * that satisfies Stokes and, with a wall, vanishes on it, is the caller's
 * choice). Unknowns: lambda, the force each blob exerts on the fluid, and the
 * rigid velocity Y_b = (U_b, Omega_b) of every FREE body, with rotations and
 * torques about its centre c_b:
 *     M(r) lambda = K Y + w - u_inf(r)     at every blob (no slip)
 *     K_b^T lambda = (F_b, T_b)            for every FREE body
 * (K Y)_i = U_b + Omega_b x (r_i - c_b) for blob i of body b; K_b^T lambda is
 * the force sum lambda_i and the torque sum (r_i - c_b) x lambda_i its blobs
 * exert on the fluid, which equals the external force and torque on the body
 * (the fluid pushes back with -K_b^T lambda). A PRESCRIBED body (the
 * anchored colony, a towed body) has Y_b given and no balance row; the solve
 * reports the force and torque its blobs exert on the fluid (what holds it).
 *
 * Method: dense. M is the kernel's (mobility.h, RPY by default), assembled
 * and Cholesky-factorised (LAPACKE dpotrf); with v = K_p Y_p + w - u_inf the
 * known velocities, lambda = M^-1 (v + K_f Y_f) and the free bodies' rows
 * give the Schur complement
 *     N Y_f = F_ext - K_f^T M^-1 v,      N = K_f^T M^-1 K_f,
 * solved by a second Cholesky. N is only semi-definite when some body's K_b
 * has a null space: a straight line of blobs (its centre on the line) cannot
 * be spun about its own axis, a single blob at its centre cannot be spun at
 * all. N's null space is exactly K_f's (M is positive definite and the
 * bodies' blobs are disjoint), so each body's is found from its geometry
 * alone: the 6x6 G_b = K_b'^T K_b', with the rotations scaled by the body's
 * size ell_b (the rms distance of its blobs from c_b, at least a) so that
 * every entry is a number of blobs, has its eigenvalues below
 * BAC_BODIES_RCOND times its largest dropped (LAPACKE dsyev): a spin about
 * an axis through c_b is dropped when the blobs' rms distance from that
 * axis is below 1e-6 ell_b, which moves them by less than 1e-6 ell_b |Omega|.
 * N is reduced to the kept eigenvectors, where it is positive definite
 * (tests/test_bodies.c, test_threshold, shows the cut). Y_f is then the
 * minimum-norm solution (in (U, ell Omega)): an undetermined spin is 0, and
 * the part of an external torque about a line's axis is ignored (no such
 * body can hold it).
 *
 * Cost: the 3n x 3n matrix (n^3 / 3 flops to factorise) and at most 6 n_free
 * + 1 right-hand sides of 3n rows; the handle holds them, sized at
 * bac_bodies_new, and a solve allocates nothing. Threads: the kernel's
 * assembly and OpenBLAS's (blas_guard.h brackets every call into it).
 *
 * Units: whatever the caller uses consistently (lengths, mu, times): M in
 * 1/(mu length), G in 1/time, forces those of lambda, torques force times
 * length. Nothing here prints.
 */
#ifndef BAC_BODIES_H
#define BAC_BODIES_H

#include <stddef.h>

#include "core/bac_err.h"
#include "core/mobility.h"

/* Relative eigenvalue threshold of a body's geometric matrix G_b (above):
 * modes of K_b below it are its null space. */
#define BAC_BODIES_RCOND 1e-12

typedef enum { BAC_BODIES_FREE = 0, BAC_BODIES_PRESCRIBED = 1 } bac_bodies_motion;

/* One body. In and out depend on its motion: a FREE body gives force and
 * torque (the external load on it) and gets U and Omega; a PRESCRIBED body
 * gives U and Omega and gets force and torque (what its blobs exert on the
 * fluid). */
typedef struct {
    size_t first, count;        /* its blobs: [first, first + count) */
    bac_bodies_motion motion;
    double centre[3];           /* the point rotations and torques are about (lab) */
    double force[3], torque[3]; /* about centre */
    double U[3], Omega[3];      /* lab frame */
} bac_bodies_body;

typedef struct bac_bodies bac_bodies;

/* A handle for up to nblobs_max blobs in up to nbodies_max bodies, blobs of
 * radius a in viscosity mu; NULL with err on bad sizes or no memory. */
bac_bodies *bac_bodies_new(size_t nblobs_max, size_t nbodies_max, double a, double mu,
                           bac_err *err);
void bac_bodies_free(bac_bodies *self); /* NULL: no-op */

/* Matrix-free instead (core/cg.h): M is never stored. X = M^-1 [K_red | v]
 * by preconditioned CG, every column to ||r|| <= tol ||b|| (warm-started
 * from the last solve's X), blocks of `block` consecutive blobs in the
 * preconditioner (a rod's; 0: none); then the same Schur complement,
 * N = K_red^T X_K made symmetric, and lambda = X_v + X_K y. Memory 3n (r +
 * 1) doubles beside the kernel's, not (3n)^2: what runs where the dense
 * matrix does not fit. The kernel must be matrix-free (RPY and the wall's
 * are). */
bac_bodies *bac_bodies_new_cg(size_t nblobs_max, size_t nbodies_max, double a, double mu,
                              double tol, int block, bac_err *err);
/* The last matrix-free solve's CG iterations (the most of its columns); 0
 * for a dense handle. */
int bac_bodies_iterations(const bac_bodies *self);
/* The mobility kernel (mobility.h); NULL: RPY (bac_mobility_default). A kernel
 * with BAC_MOB_HALF_SPACE needs every blob above z = 0. The kernel is not
 * copied: it must outlive the solves. */
void bac_bodies_set_kernel(bac_bodies *self, const bac_mobility *kernel);

/* Solve one instant: pos, w are 3 nblobs (packed xyz, lab frame; w NULL: 0),
 * grad 9 (row-major, NULL: no flow), bodies nbodies (their U, Omega or
 * force, torque filled as above), lambda 3 nblobs (out; NULL: not wanted).
 * BAC_EINPUT with words for sizes beyond the handle's, bodies whose blob
 * ranges leave [0, nblobs), overlap or leave a blob out, non-finite input, a
 * blob at or below the wall of a half-space kernel; BAC_ENUM when a
 * factorisation fails or a result is not finite; BAC_ENOMEM when OpenBLAS
 * cannot get its buffers (blas_guard.h). On failure the outputs are not
 * valid. */
bac_status bac_bodies_solve(bac_bodies *self, size_t nblobs, const double *pos,
                            const double *w, const double *grad, size_t nbodies,
                            bac_bodies_body *bodies, double *lambda, bac_err *err);

#endif
