/*
 * rft.h: resistive force theory for subproblem 1 (docs/model.md section 6), the
 * cheapest estimate of how the colony swims.
 *
 * The curve through the rod centres, (x'_n(t), z'_n), is a filament with
 * local drag: a piece of length ds moving with velocity u feels
 *     df = -[xi_par (u . t) t + xi_perp (u - (u . t) t)] ds
 * (t the unit tangent). Rotation suppressed (Omega = 0) and force free:
 * the nodes move with U1 + v_n e'_x, and sum_n df_n = 0 fixes U1(t). Only
 * the ratio xi_perp / xi_par matters for the velocity.
 *
 * Coefficients: the ratio is a parameter; BAC_RFT_RATIO = 2 is the slender
 * limit of Gray & Hancock (1955) and Lighthill (1976), xi_perp / xi_par ->
 * 2 as ln(q / b) -> infinity, and with it no filament radius enters.
 * Lighthill's finite-radius coefficients (q = 0.09 wavelength, radius b)
 * do not apply here: the "filament" is a ribbon of width L_r (8.7 h by
 * default) against a wavelength of N h / N_lambda (80 h at N_lambda = 0.2,
 * 16 h at 1), so ln(2q/b) is below 1 and the theory's expansion fails; the
 * slender limit is the stated, reproducible choice. Isotropic drag (ratio 1)
 * cannot swim: a check.
 *
 * Discretisation: one node per rod centre, tangents by central differences
 * (one-sided at the ends), arc-length weights half the sum of the adjacent
 * segment lengths. The centre line is a discrete curve of N points, so this
 * is RFT at the colony's own resolution, O(N) a sample.
 *
 * Body flagellum (scene.h) is refused (BAC_EINPUT): this is the RFT of the
 * colony's rod-centre curve.
 *
 * Units: as bac_period: velocities in L_c/T. Nothing prints.
 */
#ifndef BAC_RFT_H
#define BAC_RFT_H

#include "core/bac_err.h"
#include "model/scene.h"

#define BAC_RFT_RATIO 2.0

/* U1'(t) by RFT at K uniform samples (body frame, L_c/T; either output may
 * be NULL), and U1_rft, the period mean along the mean colony axis: with
 * theta (K samples, rad, e.g. the full problem's, or NULL for theta = 0) the
 * same average as U1_swim in bac_period. */
bac_status bac_rft_u1(const bac_scene *scene, int K, double ratio, const double *theta,
                      double *U1x, double *U1z, double *U1_rft, bac_err *err);

#endif
