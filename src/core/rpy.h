/*
 * rpy.h: the Rotne-Prager-Yamakawa blob mobility (docs/model.md section 2), the
 * model's kernel and the default of every solver; a mobility kind
 * (mobility.h), also found as bac_mobility_find("rpy").
 *
 * All blobs have the same radius a; mu is the viscosity.
 * Blob-blob (r = r_i - r_j, r = |r|, rr = r r^T / r^2):
 *   i == j : I / (6 pi mu a)
 *   r >  2a: 1/(8 pi mu r) [ (1 + 2a^2/(3r^2)) I + (1 - 2a^2/r^2) rr ]
 *   r <= 2a: 1/(6 pi mu a) [ (1 - 9r/(32a)) I + (3r/(32a)) rr ]
 * (coincident distinct blobs get the self mobility, as i == j).
 * Blob-point (a tracer of radius 0 at distance d from a blob), the velocity
 * method:
 *   d >= a : 1/(8 pi mu d) [ (1 + a^2/(3d^2)) I + (1 - a^2/d^2) dd ]
 *   d <  a : I / (6 pi mu a)
 *
 * The matrix is symmetric positive definite for any blob positions, which is
 * why the free-swimmer solve can always use Cholesky (src/core/solver.c):
 * flags BAC_MOB_ALWAYS_SPD, and also BAC_MOB_TRANSLATION_INVARIANT,
 * BAC_MOB_KEEPS_PLANE_Y0 (r_y = 0 makes every xy and zy entry 0) and
 * BAC_MOB_MATRIX_FREE. Nothing here allocates or prints; rpy.c says when
 * the methods use OpenMP threads.
 */
#ifndef BAC_RPY_H
#define BAC_RPY_H

#include "core/mobility.h"

extern const bac_mobility bac_mobility_rpy;

#endif
