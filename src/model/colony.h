/*
 * colony.h: the Bacillaria colony of MODEL.md section 1 as blobs.
 *
 * Internal units: lengths in rod diameters h, times in periods T, mu = 1.
 * N rods of length L_r = aspect h stacked along e'_z one diameter apart,
 *     z'_n = (n - 1 - (N - 1)/2) h,
 * sliding along e'_x with L_n(t) = x'_{n+1} - x'_n = A sin(2 pi t + phi_n),
 * phi_n = (n - 1) dphi, dphi = 2 pi N_lambda / (N - 1), A = alpha L_r; the
 * constant in x'_n is fixed so that the mean of the rod centres is 0 at all
 * times (so the sliding velocities v_n have zero mean too). Each rod is the
 * line of n_b blobs x = x'_n + (i - (n_b - 1)/2) s on its axis, or (rings
 * model) rings of blobs on its surface (bac_rod_blob, scene.h).
 *
 * Body flagellum (scene.h): the same calls describe the flagellum of
 * src/model/flagellum.h instead, as one "rod" of blobs_per_rod blobs:
 * bac_colony_blobs is its blob count, bac_colony_shape its sine-generated
 * shape. bac_colony_rods fills x and v with zeros (nrods entries each), so
 * the mean shear gamma_dot = (v_N - v_1) / ((N - 1) h) of a period is 0:
 * the shear is a colony quantity, reported 0 for the flagellum.
 *
 * Nothing here allocates: the caller passes arrays of 3 * nblobs doubles.
 */
#ifndef BAC_COLONY_H
#define BAC_COLONY_H

#include "model/scene.h"

typedef struct {
    int nrods;
    double aspect, nlambda, amplitude;
    bac_layout layout;
    int body;          /* bac_body */
    double wave_angle; /* flagellum: psi0 in radians */
} bac_colony;

/* A colony from a validated scene (bac_scene_layout must have accepted it). */
bac_status bac_colony_init(bac_colony *self, const bac_scene *scene, bac_err *err);

int bac_colony_blobs(const bac_colony *self);

/* Blobs per block of the iterative solver's block-diagonal preconditioner
 * (bac_solver_set_blocks): one rod of the colony; for the flagellum
 * segments of BAC_FLAGELLUM_BLOCK consecutive blobs (or all of them, if
 * fewer). */
int bac_colony_block(const bac_colony *self);
#define BAC_FLAGELLUM_BLOCK 16

/* Rod centres x'_n(t) and sliding velocities v_n(t) (each nrods long; either
 * may be NULL). t in periods. */
void bac_colony_rods(const bac_colony *self, double t, double *x, double *v);

/* Blob positions and deformation velocities (3 * blobs each), body frame. */
void bac_colony_shape(const bac_colony *self, double t, double *pos, double *w);

#endif
