/*
 * wall.h: the blob mobility above a no-slip wall (docs/model.md section 10), a
 * mobility kind (mobility.h) for the anchored colony: blobs of radius a in
 * fluid z > 0 above the plane z = 0; the z component of a position is its
 * height.
 *
 * Blob-blob (Swan & Brady, Phys. Fluids 19, 113306, 2007: the
 * Rotne-Prager tensor corrected for a plane wall, as RigidMultiblobsWall
 * and libMobility use it), with mu_0 = 1/(6 pi mu a), effective heights
 * z' = max(z, a) and damping factors b = clamp(z/a, 0, 1):
 *   M_ij = b_i b_j [ M_rpy(r_i' - r_j') + mu_0 W_ij ]
 * M_rpy the free-space RPY block of rpy.h at the effective positions
 * r' = (x, y, z'), and the wall correction, for i the target and j the
 * source, with R = (x_i - x_j, y_i - y_j, z_i' + z_j') / a, e = R/|R|,
 * e_z = e . z, c = z_j' / (z_i' + z_j'), R = |R|:
 *   W_ij = A I + B e e^T + C e z^T + D z e^T + E z z^T
 *   A = -1/4 [3(1 + 2c(1-c) e_z^2)/R + 2(1 - 3e_z^2)/R^3 - 2(1 - 5e_z^2)/R^5]
 *   B = -1/4 [3(1 - 6c(1-c) e_z^2)/R - 6(1 - 5e_z^2)/R^3 + 10(1 - 7e_z^2)/R^5]
 *   C =  1/2 e_z [3c(1 - 6(1-c) e_z^2)/R - 6(1 - 5e_z^2)/R^3 + 10(2 - 7e_z^2)/R^5]
 *   D =  1/2 e_z [3c/R - 10/R^5]
 *   E = -[3c^2 e_z^2/R + 3e_z^2/R^3 + (2 - 15e_z^2)/R^5]
 * and for a blob with itself (and distinct blobs at the same effective
 * position, where the pair formula has the same limit), H = z'/a:
 *   W_ii = -[(9/H - 2/H^3 + 1/H^5)/16 (I - z z^T) + (9/H - 4/H^3 + 1/H^5)/8 z z^T]
 * (a blob at z = a: M_xx = mu_0/2, M_zz = mu_0/4). Far from the wall the
 * self correction falls off as 9/(16 H) of mu_0 (parallel) and 9/(8 H)
 * (normal).
 *
 * Tracer velocity at x (radius 0, x_z >= 0): each source j sits at its
 * effective position with the damped force b_j lambda_j; its velocity is
 * the free-space blob-point velocity of rpy.h plus Blake's image system
 * (Blake, Proc. Camb. Phil. Soc. 70, 303, 1971) for a regularised source
 * of radius a: with h = x_z, s = z_j', R = (x - x_j, y - y_j, h + s) (not
 * scaled), R = |R|, l = J lambda, J = diag(1, 1, -1), the image adds
 *   -1/(8 pi mu) [ S(R) l + T(R) l + (2a^2/3) U(R) l ]
 *   S l = [(1 + a^2/(3R^2)) l + (1 - a^2/R^2) R (R.l)/R^2] / R
 *   T l = 2 [ -z l_z/R - h R l_z/R^3 - s z (R.l)/R^3
 *            + h s (l/R^3 - 3 R (R.l)/R^5) ]
 *   U l = -z l_z/R^3 + 3 R_z z (R.l)/R^5
 *         - h [3 R_z l/R^5 + 3 z (R.l)/R^5 + 3 R l_z/R^5 - 15 R_z R (R.l)/R^7]
 * (the image of RigidMultiblobsWall's source-target product with wall = 1
 * and target radius 0). It vanishes on z = 0 (the effective heights keep
 * every source at least a from the wall, where the free part is the
 * singular one plus its a^2 term), and far from the blob it is the blob's
 * column of M_ij with the target at x, to (a/d)^2.
 *
 * Where it holds, flags: the xy and zy entries vanish for blobs in y = 0
 * (BAC_MOB_KEEPS_PLANE_Y0) and the product is matrix-free
 * (BAC_MOB_MATRIX_FREE); it is not translation invariant (heights matter).
 * M is symmetric for any positions, and positive definite when every blob
 * is above the wall (z > 0, so b > 0) and no two blobs share an effective
 * position (x, y, max(z, a)): tested (dpotrf and eigenvalues) with 64
 * random sets of 5..60 blobs at heights 1e-3 a .. 7 a, overlapping the
 * wall and each other (tests/test_wall.c), not proven. It is NOT positive
 * definite for every set of distinct positions with z > 0: two blobs at
 * the same (x, y), both below z = a, have the same effective position, and
 * the damping makes their 6x6 matrix b_i b_j times one 3x3 block, which is
 * singular (and nearly so when they are close). A blob at z <= 0 has
 * b = 0: its rows are zero. So no BAC_MOB_ALWAYS_SPD: the solver keeps
 * double precision, and a failed Cholesky is an error with words.
 *
 * Units: as rpy.h (M in 1/(mu length)). Nothing here allocates or prints;
 * wall.c says when the methods use OpenMP threads.
 */
#ifndef BAC_WALL_H
#define BAC_WALL_H

#include "core/mobility.h"

extern const bac_mobility bac_mobility_wall;

#endif
