/*
 * transport.h: the Lagrangian picture of pumping (docs/model.md section
 * 13, "Transport across a plane"): the volume of fluid a scene above the
 * wall carries across the half-plane x = X (z > 0, every y) over its
 * span, from tracers seeded on that half-plane.
 *
 * The identity. The tracers seeded on the half-plane P at t = 0 are a
 * material surface M(t). The fluid is incompressible and still on the
 * wall, so the signed volume between P and M(t) grows at the flux through
 * P: after the span it is int_0^t Q dt, Q_mean t over whole periods of
 * the anchored colony (section 10). By the divergence theorem with the
 * field (x - X, 0, 0) that volume is, exactly, whatever the surface's
 * folds,
 *     V = int int xi_x (y0, z0) det d(y, z)/d(y0, z0) dy0 dz0,
 * xi the tracer's displacement from (X, y0, z0) and (y, z) = (y0, z0) +
 * (xi_y, xi_z): the linear term alone (det = 1) is the drift's flux,
 * right only where the displacements are small.
 *
 * The quadrature. The half-plane is mapped onto a square: y0 = c tan(pi
 * u / 2), z0 = c tan(pi v / 2), n nodes evenly in each of u, v over
 * [0, u_max] (and [-u_max, 0] in y unless the scene is its own mirror
 * image y -> -y, when y0 >= 0 is seeded and the integral doubled), so
 * that the nodes crowd where the colony is and reach far out (c tan(pi
 * u_max / 2), 382 L_c at c = 6, u_max = 0.99). The derivatives are
 * second-order differences in u and v, the integral the trapezoid rule
 * in u and v (the map's Jacobian in the weights). Beyond the reach the
 * flux density is the far field of the pumping (Blake's: q = (3/2) V
 * z X^2 / r^5 for the wall-parallel forces at the origin); the patch's
 * share of that field, F, corrects the volume: V = V_patch / F.
 *
 * Measured on the anchored colony with a second harmonic (waveform
 * 1:1:0,2:0.3:0, amplitude 0.6; Q_mean = 0.709634 L_c^3/T converged in
 * samples): at X = 8 L_c, c = 6, u_max = 0.99, rk4 at 48 steps, V =
 * 0.70870, 0.70862, 0.70861 L_c^3 at n = 40, 80, 160, with F = 0.99947:
 * 0.70909, 0.08% under Q_mean T; at X = 12, n = 40, 0.03% over; at X =
 * 6 and 12, n = 80, 0.16% and 0.01% under (tests/test_transport.c;
 * docs/model.md section 13). Beside it the linear term alone is 0.2% under
 * the whole at X = 8: there the surface moves little.
 *
 * Memory: nothing kept; the run's tracers are freed here. Nothing prints.
 */
#ifndef BAC_TRANSPORT_H
#define BAC_TRANSPORT_H

#include <stddef.h>

#include "evolve/evolve.h"

typedef struct {
    double x;      /* the plane x = X, L_c */
    double scale;  /* c of the map, L_c (> 0) */
    int n;         /* nodes along u and along v, 8 .. 400 */
    double u_max;  /* the map's reach, in (0, 1) */
    int mirror_y;  /* the scene is its own mirror image y -> -y (the anchored colony) */
} bac_transport_plane;

typedef struct {
    double volume;       /* V = V_patch / F, L_c^3 over the span */
    double patch;        /* V_patch: the seeded half-plane's */
    double linear;       /* the linear term's alone (det = 1), the patch's */
    double inside;       /* F: the patch's share of the far field's flux */
    double reach;        /* the last node's y0 and z0, L_c */
    size_t tracers;      /* seeded */
    double seconds;      /* of the integration */
} bac_transport;

void bac_transport_plane_default(bac_transport_plane *p); /* X 8, c 6, n 40, u_max 0.99 */

/* The transport across the plane over opts->periods of the scene, which
 * must be above the wall (opts->above_wall or a held body); opts' own
 * tracers must be none (the plane's are seeded here). BAC_EINPUT for a
 * bad plane or scene (with words), else bac_evolve_run's status. */
bac_status bac_evolve_transport(const bac_evolve_body *bodies, size_t nbodies,
                                const bac_evolve_opts *opts, const bac_transport_plane *plane,
                                bac_transport *out, bac_err *err);

#endif
