/*
 * cg.h: matrix-free preconditioned conjugate gradients for the blob
 * mobility, M X = B with many right-hand sides (docs/model.md section 2).
 *
 * What: the matrix M of a mobility kernel (mobility.h; RPY unless
 * bac_cg_set_kernel says otherwise) that the kernel's assemble (3D,
 * unknowns 3i..3i+2 are x y z of blob i) and assemble_planar (planar,
 * unknown 2i is x of blob i, 2i+1 its z; blobs in y = 0, y is ignored)
 * build densely, applied without ever being stored: the kernel's apply.
 * Each column of B gets its own CG iteration.
 * What not: no rigid-body constraints (that is src/core/solver.c); no fast
 * multipole or Ewald sums: one RPY product costs O(n^2 nrhs) (every blob
 * pair, once per target blob, applied to all active columns at once).
 *
 * Why CG works: the RPY M is symmetric positive definite for any blob
 * positions (docs/model.md section 2), so preconditioned CG converges monotonically in the
 * M-norm, at a rate set by the condition number of P^-1 M.
 *
 * Preconditioner (bac_cg_set_blocks): block-diagonal by groups of `block`
 * consecutive blobs (one rigid rod's blobs). Each block's dense self
 * mobility, (ncomp block)^2, is Cholesky-factorised (LAPACKE dpotrf) and
 * applied with dpotrs. It removes the ill-conditioning within a rod (its
 * overlapping blobs), not the collective modes of the whole colony: for
 * rods 3 apart (a = 0.5) the iterations stay nearly flat (15, 19, 22 for
 * 4, 8, 16 rods; plain CG 62, 75, 88), but for touching rods (1 apart)
 * both grow like about N^0.5 (35, 51, 68; plain 64, 82, 105). A block that is a rigid translate of an already factorised block
 * (relative positions equal to 1e-12 of the block's size) reuses that
 * factor; factors are kept across solves while some block still has that
 * shape, so a colony of identical parallel rods costs one factorisation for
 * its whole life. If n is not a multiple of block the last, shorter block is
 * a block of its own.
 *
 * Units: whatever the caller uses consistently (lengths in pos and a,
 * viscosity mu); X has the units of B divided by those of M.
 *
 * Ownership and threads: the solver owns its workspace (allocated by
 * bac_cg_new, grown once by a solve that needs more right-hand sides or
 * 3 components than seen before; the iteration loop never allocates). One
 * bac_cg per thread. The product is the kernel's (RPY's runs OpenMP-parallel
 * over target blobs for n >= 256 blobs; called from inside a parallel
 * region it runs on the calling thread, with bitwise the same result).
 * Nothing here prints.
 */
#ifndef BAC_CG_H
#define BAC_CG_H

#include <stddef.h>

#include "core/bac_err.h"
#include "core/mobility.h"

typedef struct bac_cg bac_cg;

/* What the last solve did. */
typedef struct {
    int iterations_max;   /* iterations of the slowest column */
    int iterations_total; /* summed over columns (products per column) */
    double residual_max;  /* max over columns of ||b - M x|| / ||b|| (the
                             recursively updated residual) */
    int converged;        /* 1 if every column reached tol */
} bac_cg_stats;

/* A solver for up to nblobs_max blobs of radius a in viscosity mu, with the
 * RPY kernel until bac_cg_set_kernel. No preconditioner until
 * bac_cg_set_blocks. NULL with err filled on bad
 * arguments or out of memory. */
bac_cg *bac_cg_new(size_t nblobs_max, double a, double mu, bac_err *err);
void bac_cg_free(bac_cg *self); /* NULL is a no-op */

/* The kernel (NULL: RPY). It must have BAC_MOB_MATRIX_FREE, else
 * BAC_EINPUT with words and the kernel is unchanged. A new kernel drops the
 * cached block factors. For a kernel without BAC_MOB_TRANSLATION_INVARIANT
 * a block shares a factor only with a block in the same place. */
bac_status bac_cg_set_kernel(bac_cg *self, const bac_mobility *kernel, bac_err *err);

/* Block-diagonal preconditioner by groups of `block` consecutive blobs;
 * block <= 0 means none (plain CG). Changing it drops the cached factors. */
void bac_cg_set_blocks(bac_cg *self, int block);

/* Solve M X = B for n <= nblobs_max blobs at pos (packed xyz, 3n), with
 * ncomp = 2 (planar) or 3 (xyz) components per blob: B and X are
 * column-major m x nrhs, m = ncomp n, leading dimension m. X is the initial
 * guess on entry (warm start; zeros are fine and save one product) and the
 * solution on exit. Column k has converged when ||r_k|| <= tol ||b_k||; a
 * column stops iterating when it converges and is dropped from the product.
 * A zero column of B gives a zero column of X.
 * Errors: BAC_EINPUT for bad arguments; BAC_ENUM for no convergence within
 * maxit iterations (X then holds the last iterate), a non-finite value, or a
 * preconditioner block that is not positive definite. stats may be NULL. */
bac_status bac_cg_solve(bac_cg *self, size_t n, const double *pos, int ncomp,
                        int nrhs, const double *B, double *X, double tol,
                        int maxit, bac_cg_stats *stats, bac_err *err);

/* Block factorisations computed since bac_cg_new (all solves together). */
long bac_cg_factorisations(const bac_cg *self);

#endif
