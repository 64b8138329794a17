/*
 * rpy.h: Rotne-Prager-Yamakawa kernels and the dense blob mobility matrix
 * (MODEL.md section 2).
 *
 * All blobs have the same radius a; mu is the viscosity. Positions are
 * packed xyz triples (pos[3*i + 0..2]). Matrices are column-major, as LAPACK
 * wants them. Only the lower triangle of the mobility matrix is written: the
 * Cholesky factorisation (dpotrf 'L') reads nothing else.
 *
 * Blob-blob (r = r_i - r_j, r = |r|, rr = r r^T / r^2):
 *   i == j : I / (6 pi mu a)
 *   r >  2a: 1/(8 pi mu r) [ (1 + 2a^2/(3r^2)) I + (1 - 2a^2/r^2) rr ]
 *   r <= 2a: 1/(6 pi mu a) [ (1 - 9r/(32a)) I + (3r/(32a)) rr ]
 * Blob-point (tracer of radius 0 at distance d from a blob):
 *   d >= a : 1/(8 pi mu d) [ (1 + a^2/(3d^2)) I + (1 - a^2/d^2) dd ]
 *   d <  a : I / (6 pi mu a)
 *
 * The matrix is symmetric positive definite for any blob positions, which is
 * why the free-swimmer solve can always use Cholesky (src/core/solver.c).
 * Nothing here allocates or prints.
 */
#ifndef BAC_RPY_H
#define BAC_RPY_H

#include <stddef.h>

/* 3x3 blob-blob block (row-major, symmetric) for separation r = r_i - r_j.
 * r = 0 gives the self mobility. */
void bac_rpy_blob_blob(const double r[3], double a, double mu, double m[9]);

/* 3x3 blob-to-point block (row-major, symmetric) for d = x - r_j. */
void bac_rpy_blob_point(const double d[3], double a, double mu, double m[9]);

/* Which pair kernel a mobility uses. RPY is the model; the singular
 * Stokeslet (Oseen tensor (I + rr)/(8 pi mu r) between distinct blobs, the
 * RPY self term on the diagonal) is there to show what happens without
 * regularisation: the matrix loses positive definiteness once blobs come
 * close, and Cholesky fails (MODEL.md section 2, the accuracy issue's
 * stability study). */
typedef enum { BAC_KERNEL_RPY = 0, BAC_KERNEL_STOKESLET = 1 } bac_kernel;

/* Lower triangle of the mobility with either kernel; planar as below. */
void bac_mobility_assemble(bac_kernel kernel, int planar, size_t n, const double *pos,
                           double a, double mu, double *mat, size_t ld);

/* Lower triangle of the 3n x 3n mobility, column-major, leading dim ld. */
void bac_rpy_assemble(size_t n, const double *pos, double a, double mu,
                      double *mat, size_t ld);

/* Lower triangle of the 2n x 2n in-plane mobility for blobs in y = 0:
 * unknown 2i is the x component of blob i, 2i+1 its z component. The y rows
 * decouple exactly in that case (r_y = 0 makes every xy and zy entry 0). */
void bac_rpy_assemble_planar(size_t n, const double *pos, double a, double mu,
                             double *mat, size_t ld);

/* Fluid velocity u at point x from blob forces lambda (3n), section 2. */
void bac_rpy_velocity(size_t n, const double *pos, const double *lambda,
                      double a, double mu, const double x[3], double u[3]);

#endif
