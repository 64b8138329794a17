/*
 * flagellum.h: the finite flagellum of docs/model.md section 6, the classical
 * undulatory swimmer the colony is compared with (`--body flagellum`).
 *
 * Internal units: h = 1 (the filament's diameter), T = 1 (the wave's
 * period), mu = 1, as for the colony.
 *
 * Body: a slender filament of diameter h and length L = N h, N = nrods, so
 * `--body flagellum --nrods 50` is as long as a 50-cell colony and as thick
 * as one cell. Output units stay L_c = N h = L, T (src/period/period.c
 * converts the same way for both bodies). The colony's aspect and
 * amplitude are ignored; rod-model rings is refused (bac_scene_layout).
 *
 * Kinematics: an inextensible sine-generated curve in the (x', z') plane
 * (y' = 0). Arclength s in [-L/2, L/2]; the tangent makes the angle
 *     psi(s, t) = psi0 sin(k s + 2 pi t),   k = 2 pi N_lambda / L
 * with e'_z (psi0 = wave-angle, in (0, 90) degrees). A crest keeps its
 * phase k s + 2 pi t, so the wave travels towards -s, i.e. towards -e'_z as
 * the colony's wave does, and the flagellum swims towards +e'_z
 * (U_swim > 0). In the wave's frame
 *     r(s) = int_0^s (sin psi, cos psi) ds'          (x', z')
 *     dr/dt = int_0^s dpsi/dt (cos psi, -sin psi) ds',  dpsi/dt = 2 pi psi0 cos(k s + 2 pi t)
 * both by 8-point Gauss-Legendre quadrature between consecutive blobs (and
 * from the ends to the end blobs), each interval cut into pieces of at most
 * 1/(4 k) so that the quadrature is exact to round-off for any N_lambda;
 * the same rule for both, so dr/dt is exactly the time derivative of the
 * computed r. Because |psi| < 90 degrees, the chord's z' part
 * int cos psi ds is positive and the chord never vanishes.
 *
 * Body frame: rotated so that the end-to-end chord c = r(L/2) - r(-L/2)
 * lies along +e'_z: q = Q(beta) r with beta = atan2(c_x, c_z) and
 * Q(g) = [[cos g, -sin g], [sin g, cos g]] on (x, z); then
 *     dq/dt = beta_dot J q + Q(beta) dr/dt,  J q = (-q_z, q_x),
 *     beta_dot = (c_z dc_x/dt - c_x dc_z/dt) / |c|^2,
 * and the mean blob position and mean blob velocity are subtracted (the
 * centre of mass at the origin, blobs all alike). The deformation
 * velocities w_b = dq_b/dt (tests/test_flagellum.c checks them against a
 * finite difference of the positions).
 *
 * Symmetry: psi(s, t + 1/2) = -psi(s, t), so the shape at t + T/2 is the
 * mirror x' -> -x' of the shape at t and period.c's half-period shortcut
 * holds unchanged.
 *
 * N_lambda = 0: the filament is straight at every instant and only tilts
 * rigidly by psi0 sin(2 pi t), which the body frame follows: the body-frame
 * shape is exactly the straight line and w = 0 (set exactly, so that
 * P_swim = 0 and eta = 0 instead of a ratio of round-off).
 *
 * Blobs: the line layout of bac_scene_layout for body flagellum
 * (blobs_per_rod blobs of radius blob_radius at uniform arclength spacing
 * blob_spacing, centred on s = 0) at a quarter of the preset's spacing
 * target: the calibrated straight rod of aspect L/h for L/h in [2, 30];
 * beyond, a and s of the calibrated line at aspect 30 with its end inset
 * kept (src/model/scene.c says how, and why the finer spacing).
 *
 * Nothing here allocates or prints.
 */
#ifndef BAC_FLAGELLUM_H
#define BAC_FLAGELLUM_H

/* Blobs per block of the iterative solver's block-diagonal preconditioner:
 * segments of this many consecutive blobs (or all of them, if fewer). */
#define BAC_FLAGELLUM_BLOCK 16

/* Body-frame positions pos and deformation velocities w (3 nblobs each,
 * packed xyz, y = 0) of the flagellum of length `length` (h) with nblobs
 * blobs spaced `spacing` along the arclength, at time t (T), with
 * nlambda wavelengths and peak tangent angle psi0 (radians, in (0, pi/2)).
 * w may be NULL. */
void bac_flagellum_shape(int nblobs, double spacing, double length, double nlambda,
                         double psi0, double t, double *pos, double *w);

#endif
