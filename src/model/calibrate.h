/*
 * calibrate.h: blob rods that behave like the cylinder (docs/model.md section 3).
 *
 * The cylinder reference: friction coefficients of a finite cylinder of
 * length L = p d, diameter d (Tirado, Lopez Martinez & Garcia de la Torre,
 * J. Chem. Phys. 81, 2047, 1984; valid 2 <= p <= 30):
 *   f_par  = 2 pi mu L / (ln p + nu_par)     translation along the axis
 *   f_perp = 4 pi mu L / (ln p + nu_perp)    translation across it
 *   f_rot  = pi mu L^3 / (3 (ln p + d_perp)) rotation about a perpendicular
 *                                             axis through the centre
 * The blob rod's coefficients are the diagonal of its 6 x 6 resistance
 * (src/core/solver.h) for the line of blobs centred on the rod.
 *
 * Calibration: for a given p and number of blobs n_b, the radius a and the
 * spacing s are fitted (Levenberg-Marquardt in log a, log s) to make the
 * three coefficients match in the least-squares sense of their log ratios.
 * Two parameters for three targets: the residual is what remains, and
 * bac_calib reports all three relative errors. The rings model (blobs on
 * the cylinder's surface, src/kinds/colony.c bac_rod_blob) also fits the
 * ring radius: three parameters, and the three frictions match to round-off.
 *
 * Units: lengths in the rod diameter h (d = 1), mu = 1. Nothing prints.
 */
#ifndef BAC_CALIBRATE_H
#define BAC_CALIBRATE_H

#include "core/bac_err.h"
#include "model/rod.h"
#include "model/scene.h"

typedef struct {
    double par, perp, rot;
} bac_friction;

/* The cylinder reference for aspect ratio p (d = 1, mu = 1). */
bac_friction bac_cylinder_friction(double p);

/* The friction of one rod of blobs (layout in h), any rod model. */
bac_status bac_rod_friction(const bac_layout *layout, bac_friction *f, bac_err *err);

/* The same for the line model (layout->model is ignored). */
bac_status bac_line_friction(const bac_layout *layout, bac_friction *f, bac_err *err);

typedef struct {
    double aspect;
    bac_layout layout;
    double err_par, err_perp, err_rot; /* (blob - cylinder) / cylinder */
    int iterations;
} bac_calib;

/* Fit a and s for the given p and n_b; guess (may be NULL) seeds the fit. */
bac_status bac_calibrate_line(double p, int nb, const bac_layout *guess, bac_calib *out,
                              bac_err *err);

/* Rings model: m blobs a ring, `rings` rings, end caps; a, s and the ring
 * radius R fitted (three parameters for the three frictions). */
bac_status bac_calibrate_rings(double p, int m, int rings, bac_calib *out, bac_err *err);

/* Default number of rings for p and m: ring spacing about the spacing of
 * blobs around a ring of outer radius h/2 (2 pi R / m). */
int bac_rings_default_count(double p, int m);

/* The range of p where the cylinder reference holds, and so where layouts
 * are calibrated. */
#define BAC_CALIB_P_MIN 2.0
#define BAC_CALIB_P_MAX 30.0

/* Spacing target of the default resolution, in h (see bac_calibrate_default). */
#define BAC_CALIB_SPACING 0.55

/* The default calibrated layout for aspect p (BAC_CALIB_P_MIN..MAX):
 *   n_dense = max(2, ceil(p / BAC_CALIB_SPACING)) blobs, a and s fitted;
 *   if that dense line misses one of the three frictions by more than 2%
 *   (short rods, p up to 3.5 in the table, whose flat ends a dense line of round
 *   blobs cannot mimic), the n_b in 2..n_dense with the smallest largest
 *   error instead.
 * The spacing 0.55 h is measured: for the default colony the calibrated
 * line's U_swim is within 1e-3 of its dense limit from n_b = 16 on
 * (s = 0.55 h at p = 8.7). */
bac_status bac_calibrate_default(double p, bac_calib *out, bac_err *err);

/* The same rule for another spacing target (the quality presets). Results
 * are remembered (the fit is deterministic; see calibrate.c). */
bac_status bac_calibrate_spaced(double p, double spacing, bac_calib *out, bac_err *err);

/* Largest of the three relative errors. */
double bac_calib_max_error(const bac_calib *c);

#endif
