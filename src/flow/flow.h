/*
 * flow.h: the fluid velocity around the colony at an instant (docs/model.md
 * section 7), at arbitrary points and on a grid in the mid-plane y = 0.
 *
 * What: given blob positions and the blob forces lambda that the solver
 * found (force exerted by each blob on the fluid), the velocity of a tracer
 * (radius 0) at x is the section-2 blob-point sum
 *     u(x) = sum_j M_bp(x - r_j) lambda_j,
 *     M_bp(d) = 1/(8 pi mu d) [ (1 + a^2/(3d^2)) I + (1 - a^2/d^2) dd ]  (d >= a)
 *     M_bp(d) = I / (6 pi mu a)                                           (d <  a)
 * the tracer velocity of the mobility kernel (src/core/mobility.h; RPY's is
 * in rpy.c, the one place its formula is written). The velocity is in
 * whatever frame lambda was computed in (the solver's: lab frame, still
 * fluid at infinity).
 *
 * What not: no wall, no background flow, no time dependence, no rendering
 * (src/render draws a bac_field; flow/streamlines.h traces it).
 *
 * Grid: bac_field is a NODE grid: node (i, j), i = 0..nx-1, j = 0..nz-1,
 * sits at x = x0 + i dx, z = z0 + j dz with dx = (x1 - x0)/(nx - 1), so the
 * first and last nodes lie on the domain edges. Arrays are row-major in z:
 * value of node (i, j) at index j * nx + i. ux, uz are the in-plane
 * components; speed is the in-plane speed sqrt(ux^2 + uz^2) (for a planar
 * colony with in-plane forces u_y = 0 by symmetry, so this is |u|). Stored
 * as float (7 digits: enough for a picture); computed in double.
 *
 * Units: those of the caller (docs/model.md: lengths in h, forces and mu
 * consistent with the solver), velocity = force / (mu * length).
 *
 * Ownership: bac_field_new allocates the three arrays, bac_field_free
 * releases them (and zeroes the struct; freeing a zeroed struct is a no-op).
 * bac_flow_velocity and bac_field_compute do not allocate and do not print.
 */
#ifndef BAC_FLOW_H
#define BAC_FLOW_H

#include <stddef.h>

#include "core/bac_err.h"
#include "core/mobility.h"

/* u[3k..3k+2] = fluid velocity at pts[3k..3k+2], k < npts, from nblobs blobs
 * at pos (3 per blob) carrying forces lambda (3 per blob), radius a,
 * viscosity mu, by the tracer velocity of kernel (NULL: RPY). OpenMP over
 * points when npts * nblobs > 1e5. */
void bac_flow_velocity(const bac_mobility *kernel, size_t nblobs, const double *pos,
                       const double *lambda, double a, double mu, size_t npts,
                       const double *pts, double *u);

typedef struct {
    int nx, nz;           /* nodes along x and z, each >= 2 */
    double x0, z0, dx, dz; /* first node and node spacing */
    float *ux, *uz, *speed; /* nx * nz values each, index j * nx + i */
} bac_field;

/* A zeroed node grid over [x0, x1] x [z0, z1] (plane y = 0). nx, nz >= 2,
 * x1 > x0, z1 > z0. On failure *f is zeroed and err says why. */
bac_status bac_field_new(bac_field *f, int nx, int nz, double x0, double x1, double z0,
                         double z1, bac_err *err);

/* Fill ux, uz, speed at every node from the blobs (bac_flow_velocity at
 * y = 0). No allocation. */
void bac_field_compute(bac_field *f, const bac_mobility *kernel, size_t nblobs,
                       const double *pos, const double *lambda, double a, double mu);

/* Bilinear interpolation of (ux, uz) at (x, z); (0, 0) outside the node
 * rectangle [x0, x0 + (nx-1) dx] x [z0, z0 + (nz-1) dz]. */
void bac_field_sample(const bac_field *f, double x, double z, double *ux, double *uz);

void bac_field_free(bac_field *f);

#endif
