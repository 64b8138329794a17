/*
 * layout.c: the blob layout rules, see layout.h.
 *
 * With blob-radius and blob-spacing automatic and the aspect
 * inside the cylinder reference's range (2..30), the layout is calibrated
 * (src/model/calibrate.h): n_b is the default rule's (or the one given, if
 * at least 2: one blob has no rotational friction to fit) and
 * a, s are fitted so the line of blobs has the cylinder's three friction
 * coefficients; e.g. aspect 8.7 gives n_b = 16, a = 0.516, s = 0.551. The
 * fit is redone each time (about 1 ms): it is the same computation that
 * wrote assets/calibration_line.csv, and a test checks they agree.
 * Otherwise the uncalibrated fallback, all lengths in h, L_r = aspect:
 *     a   = blob-radius                  if set, else 0.5
 *     n_b = blobs-per-rod                if set, else max(1, round(L_r / a))
 *     s   = blob-spacing                 if set,
 *           else L_r / n_b               if n_b > 1,
 *           else L_r                     (one blob: s is irrelevant)
 * The resolved layout must fit in the rod: (n_b - 1) s <= L_r (to a
 * relative 1e-12), and the automatic n_b must not exceed the blobs-per-rod
 * maximum (10000). Either way the layout's friction errors against the
 * cylinder are reported (NaN outside 2..30).
 *
 * Body flagellum: the same rules with L_r replaced by the flagellum's
 * length L = nrods h (one "rod": blobs-per-rod is its blob count) and the
 * preset's spacing target divided by BAC_FLAGELLUM_REFINE = 4 (measured: at
 * the colony's spacings a bent filament's U_swim is 1.1% (standard) off its
 * converged value, against 1e-3 for the colony; at a quarter of them the
 * errors are those in the README's flagellum table). With the layout
 * automatic and L > 30 h, beyond the reference, a and s are those of the
 * calibrated line at aspect 30, which also fixes its end inset
 * D = 30 - (n_30 - 1) s_30 (how far the end blobs sit inside the ends);
 * then n_b - 1 = round((L - D) / s_30) and s = (L - D) / (n_b - 1), a
 * stretch of less than 1 / (2 n_b) (BAC_LAYOUT_FLAGELLUM_LONG): the friction
 * per length of a long line is set by a and s, and keeping the inset makes
 * the layout converge steadily with the spacing (rounding L / s alone made
 * the covered length jump). rod-model rings is refused for the flagellum.
 *
 *
 * Messages name the target ("rod L_r", "flagellum L"), so one rule serves
 * every body.
 */
#include "model/layout.h"

#include <math.h>
#include <stdio.h>

#include "model/calibrate.h"

#define AUTO_BLOB_RADIUS 0.5
#define LAYOUT_REL_TOL 1e-12

/* A calibrated layout with its rule and its friction errors. */
static bac_status from_calib(const bac_calib *c, bac_layout_rule rule, bac_layout *layout)
{
    if (layout != NULL) {
        *layout = c->layout;
        layout->rule = rule;
        layout->err_par = c->err_par;
        layout->err_perp = c->err_perp;
        layout->err_rot = c->err_rot;
    }
    return BAC_OK;
}

/* A line longer than the cylinder reference (long_rule): the calibrated
 * line at aspect 30 sets a and s (the friction per length of a long line),
 * and n_b = max(2, round(L / s)) with (n_b - 1) s <= L. */
static bac_status long_line(const bac_scene *scene, const bac_layout_target *tg,
                            bac_layout *layout, bac_err *err)
{
    bac_status st;
    const double len = tg->len;
    const bac_param *pn = bac_param_find("blobs-per-rod");
    bac_calib c;
    st = bac_calibrate_spaced(BAC_CALIB_P_MAX,
                              bac_quality_preset(scene->quality).spacing / tg->refine,
                              &c, err);
    if (st)
        return st;
    double sp = c.layout.blob_spacing;
    double inset = BAC_CALIB_P_MAX - (c.layout.blobs_per_rod - 1) * sp;
    double r = 1.0 + round((len - inset) / sp);
    if (r < 2)
        r = 2;
    if (r > pn->max) {
        char rb[32], lb[32];
        return bac_fail(err, BAC_EINPUT,
                        "blob layout: round(L / s) = %s blobs along the flagellum is more "
                        "than %d (L = %s h)",
                        bac_format_double(rb, r), (int)pn->max, bac_format_double(lb, len));
    }
    if (layout != NULL) {
        *layout = c.layout;
        layout->blobs_per_rod = layout->rings = (int)r;
        layout->blob_spacing = (len - inset) / (r - 1);
        layout->rule = BAC_LAYOUT_FLAGELLUM_LONG;
        layout->err_par = layout->err_perp = layout->err_rot = NAN;
    }
    return BAC_OK;
}

/* The rings model: calibrated rings of ring-blobs blobs on the surface. */
static bac_status rings(const bac_scene *scene, const bac_layout_target *tg,
                        bac_layout *layout, bac_err *err)
{
    bac_status st;
    const double len = tg->len;
    if (scene->blobs_per_rod || scene->blob_radius > 0 || scene->blob_spacing > 0)
        return bac_fail(err, BAC_EINPUT,
                        "rod-model rings: blobs-per-rod, blob-radius and blob-spacing "
                        "belong to the line model (set ring-blobs instead)");
    if (!(len >= BAC_CALIB_P_MIN && len <= BAC_CALIB_P_MAX)) {
        char lb[32];
        return bac_fail(err, BAC_EINPUT,
                        "rod-model rings: aspect must be in [%g, %g] (the cylinder "
                        "reference it is calibrated to), got %s",
                        BAC_CALIB_P_MIN, BAC_CALIB_P_MAX, bac_format_double(lb, len));
    }
    int m = bac_rods_of(scene)->ring_blobs ? bac_rods_of(scene)->ring_blobs : 6;
    bac_calib c;
    st = bac_calibrate_rings(len, m, bac_rings_default_count(len, m), &c, err);
    if (st)
        return st;
    return from_calib(&c, BAC_LAYOUT_CALIBRATED, layout);
}

/* Calibrated against the cylinder (src/model/calibrate.h): radius and
 * spacing automatic, the reference covers the length. */
static bac_status calibrated_line(const bac_scene *scene, const bac_layout_target *tg,
                                  bac_layout *layout, bac_err *err)
{
    bac_status st;
    const double len = tg->len;
    bac_calib c;
    st = scene->blobs_per_rod
             ? bac_calibrate_line(len, scene->blobs_per_rod, NULL, &c, err)
             : bac_calibrate_spaced(len,
                                    bac_quality_preset(scene->quality).spacing / tg->refine,
                                    &c, err);
    if (st)
        return st;
    return from_calib(&c, scene->blobs_per_rod ? BAC_LAYOUT_CALIBRATED_NB : BAC_LAYOUT_CALIBRATED,
                      layout);
}

/* The uncalibrated fallback (or the given layout), with its frictions
 * against the cylinder where the reference holds. */
static bac_status fallback_line(const bac_scene *scene, const bac_layout_target *tg,
                                bac_layout *layout, bac_err *err)
{
    bac_status st;
    const double len = tg->len;
    const char *what = tg->what;
    const bac_param *pn = bac_param_find("blobs-per-rod");

    double a = scene->blob_radius > 0 ? scene->blob_radius : AUTO_BLOB_RADIUS;

    int nb = scene->blobs_per_rod;
    if (nb == 0) {
        double r = round(len / a);
        if (r > pn->max) {
            char rb[32], ab[32], lb[32];
            return bac_fail(err, BAC_EINPUT,
                            "blob layout: round(%s / a) = %s blobs per rod "
                            "is more than %d (%s = %s h, blob-radius %s); set "
                            "blobs-per-rod or a larger blob-radius",
                            tg->symbol, bac_format_double(rb, r), (int)pn->max,
                            what, bac_format_double(lb, len), bac_format_double(ab, a));
        }
        nb = r < 1 ? 1 : (int)r;
    }

    double s;
    if (scene->blob_spacing > 0)
        s = scene->blob_spacing;
    else if (nb > 1)
        s = len / nb;
    else
        s = len;

    double line = (nb - 1) * s;
    if (line > len * (1 + LAYOUT_REL_TOL))
        return bac_fail(err, BAC_EINPUT,
                        "blob layout: centre line (n_b - 1) s = %g h is longer "
                        "than the %s = %g h (blobs-per-rod %d, "
                        "blob-spacing %g)",
                        line, what, len, nb, s);

    if (layout != NULL) {
        layout->blobs_per_rod = nb;
        layout->blob_radius = a;
        layout->blob_spacing = s;
        layout->model = BAC_ROD_LINE;
        layout->rings = nb;
        layout->ring_blobs = 1;
        layout->ring_radius = 0.0;
        layout->rule = (scene->blobs_per_rod && scene->blob_radius > 0 &&
                        scene->blob_spacing > 0)
                           ? BAC_LAYOUT_GIVEN
                           : BAC_LAYOUT_FALLBACK;
        /* How cylinder-like the rods are, where the reference holds. */
        layout->err_par = layout->err_perp = layout->err_rot = NAN;
        if (len >= BAC_CALIB_P_MIN && len <= BAC_CALIB_P_MAX) {
            bac_friction f, ref = bac_cylinder_friction(len);
            if ((st = bac_line_friction(layout, &f, err)))
                return st;
            layout->err_par = f.par / ref.par - 1.0;
            layout->err_perp = f.perp / ref.perp - 1.0;
            layout->err_rot = f.rot / ref.rot - 1.0;
        }
    }
    return BAC_OK;
}

bac_status bac_layout_resolve(const bac_scene *scene, const bac_layout_target *tg,
                              bac_layout *layout, bac_err *err)
{
    const int automatic = scene->blob_radius == 0 && scene->blob_spacing == 0;
    if (tg->long_rule && automatic && scene->blobs_per_rod == 0 && tg->len > BAC_CALIB_P_MAX)
        return long_line(scene, tg, layout, err);
    if (bac_rods_of(scene)->rod_model == BAC_ROD_RINGS)
        return rings(scene, tg, layout, err);
    if (automatic && scene->blobs_per_rod != 1 && tg->len >= BAC_CALIB_P_MIN &&
        tg->len <= BAC_CALIB_P_MAX)
        return calibrated_line(scene, tg, layout, err);
    return fallback_line(scene, tg, layout, err);
}
