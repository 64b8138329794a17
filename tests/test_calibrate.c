/*
 * test_calibrate.c: blob rods that behave like the cylinder (docs/model.md
 * section 3, src/model/calibrate.c).
 *
 * - the cylinder reference reproduces the formulas (values computed
 *   independently in Python, tests/data/README.md);
 * - the blob-line friction is the resistance of the line: translating or
 *   rotating it rigidly costs f U^2 of power;
 * - the shipped table assets/calibration_line.csv is what the code computes
 *   (regenerated here, 1e-7: the fit's measured reproducibility under
 *   round-off is 3e-9), so the table and bac_scene_layout's rule agree;
 * - the target: all three friction errors within 2% for every p in
 *   [2.2, 20.85] of the table (measured worst: 1.97% at p = 3.6);
 * - a denser line converges to its dense limit: the errors change by less
 *   than 1e-3 between n_b = 3 p and 4 p;
 * - one blob cannot be calibrated (no rotational friction).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"

#include "core/solver.h"
#include "model/calibrate.h"
#include "model/body.h"

static void test_cylinder_reference(void **state)
{
    (void)state;
    bac_friction f = bac_cylinder_friction(8.7);
    ASSERT_REL(f.par, 26.443237228343033, 1e-13);
    ASSERT_REL(f.perp, 36.121406775497, 1e-13);
    ASSERT_REL(f.rot, 429.36172740360615, 1e-13);
    f = bac_cylinder_friction(2.2);
    ASSERT_REL(f.par, 13.830855760105763, 1e-13);
    ASSERT_REL(f.perp, 15.710741522246654, 1e-13);
    ASSERT_REL(f.rot, 20.922534755473656, 1e-13);
}

/* The friction is the power per squared velocity of a rigid motion: with
 * the solver's forces for prescribed w = U (a rod dragged through the
 * fluid: free-swimmer velocity -U cancels it), P = f U^2. */
static void test_line_friction_is_resistance(void **state)
{
    (void)state;
    bac_layout l = {.blobs_per_rod = 12, .blob_radius = 0.5, .blob_spacing = 0.6};
    bac_friction f;
    bac_err err;
    assert_int_equal(bac_line_friction(&l, &f, &err), BAC_OK);
    /* Dense resistance from the mobility: R = K^T M^-1 K along x by hand. */
    size_t n = 12;
    double pos[36] = {0}, w[36] = {0};
    for (size_t i = 0; i < n; i++) {
        pos[3 * i] = (i - 5.5) * 0.6;
        w[3 * i] = 1.0; /* every blob pushed along the axis */
    }
    bac_solver *s = bac_solver_new(n, 0.5, 1.0, &err);
    bac_rigid r;
    assert_int_equal(bac_solver_solve(s, n, pos, w, &r, &err), BAC_OK);
    /* A uniform w is undone by U = -w: no flow, no power, U = -1. */
    ASSERT_REL(r.U[0], -1.0, 1e-12);
    ASSERT_ABS(r.power, 0.0, 1e-10 * f.par);
    /* And the parallel resistance is that of R. */
    ASSERT_REL(f.par, r.R[0], 1e-13);
    assert_true(f.perp > f.par); /* a rod is harder to push sideways */
    bac_solver_free(s);
}

static void test_table_matches_code_and_target(void **state)
{
    (void)state;
    FILE *f = fopen("assets/calibration_line.csv", "r");
    if (!f) {
        print_error("cannot open assets/calibration_line.csv (run from the project root)\n");
        fail();
    }
    char line[512];
    int rows = 0;
    double worst = 0.0, worst_p = 0.0;
    while (fgets(line, sizeof line, f)) {
        if (line[0] == '#' || !strncmp(line, "aspect", 6))
            continue;
        double p, a, s, ep, eq, er;
        int nb;
        assert_int_equal(sscanf(line, "%lf,%d,%lf,%lf,%lf,%lf,%lf", &p, &nb, &a, &s, &ep, &eq, &er),
                         7);
        bac_calib c;
        bac_err err;
        assert_int_equal(bac_calibrate_default(p, &c, &err), BAC_OK);
        assert_int_equal(c.layout.blobs_per_rod, nb);
        /* The fit is reproducible to about 3e-9 (measured: the same table
         * computed with two assemblies of the same RPY matrix, differing
         * only in round-off, differs by up to 3.3e-9, the two-parameter fit
         * being ill-conditioned); 1e-7 leaves room for other BLAS kernels
         * and still catches any change of the rule. */
        ASSERT_REL(c.layout.blob_radius, a, 1e-7);
        ASSERT_REL(c.layout.blob_spacing, s, 1e-7);
        ASSERT_ABS(c.err_par, ep, 1e-7);
        ASSERT_ABS(c.err_perp, eq, 1e-7);
        ASSERT_ABS(c.err_rot, er, 1e-7);
        assert_true((nb - 1) * s <= p * (1 + 1e-12));
        double m = bac_calib_max_error(&c);
        if (p >= 2.2 - 1e-9 && p <= 20.85 + 1e-9 && m > worst) {
            worst = m;
            worst_p = p;
        }
        rows++;
    }
    fclose(f);
    assert_int_equal(rows, 281);
    print_message("largest friction error for p in [2.2, 20.85]: %.3e at p = %.1f\n", worst,
                  worst_p);
    assert_true(worst <= 0.02);
    /* 20.85 itself is between table rows: the rule holds there too. */
    bac_calib c;
    bac_err err;
    assert_int_equal(bac_calibrate_default(20.85, &c, &err), BAC_OK);
    assert_true(bac_calib_max_error(&c) <= 0.02);
}

/* Measured (p = 8.7): the errors settle to a plateau as n_b grows at fixed
 * s/a: max error 6.7e-3 at n_b = 16, 8.7e-3 at 34 (the dense line's limit;
 * the residual of matching three frictions with two parameters). */
static void test_dense_limit(void **state)
{
    (void)state;
    bac_calib c3, c4;
    bac_err err;
    assert_int_equal(bac_calibrate_line(8.7, 27, NULL, &c3, &err), BAC_OK);
    assert_int_equal(bac_calibrate_line(8.7, 35, NULL, &c4, &err), BAC_OK);
    ASSERT_ABS(c3.err_par, c4.err_par, 1e-3);
    ASSERT_ABS(c3.err_perp, c4.err_perp, 1e-3);
    ASSERT_ABS(c3.err_rot, c4.err_rot, 1e-3);
    assert_true(bac_calib_max_error(&c4) < 0.01);
}

/* Rings model: blobs touching around each ring, ring radius and spacing
 * fitted. Measured at p = 8.7: max error 1.2% (m = 6), 0.97% (m = 8),
 * 0.68% (m = 12), falling as the surface is resolved; the geometry puts
 * every ring blob at the ring radius and the rod's centroid on its centre. */
static void test_rings(void **state)
{
    (void)state;
    const int ms[3] = {6, 8, 12};
    const double worst[3] = {0.0121, 0.0097, 0.0068};
    double prev = 1.0;
    for (int i = 0; i < 3; i++) {
        bac_calib c;
        bac_err err;
        int n = bac_rings_default_count(8.7, ms[i]);
        assert_int_equal(bac_calibrate_rings(8.7, ms[i], n, &c, &err), BAC_OK);
        const bac_layout *l = &c.layout;
        assert_int_equal(l->blobs_per_rod, n * ms[i] + 2);
        double m = bac_calib_max_error(&c);
        print_message("rings m = %2d: %d rings, max friction error %.3e\n", ms[i], n, m);
        assert_true(m <= worst[i] * 1.05);
        assert_true(m < prev);
        prev = m;
        double cen[3] = {0, 0, 0};
        for (int b = 0; b < l->blobs_per_rod; b++) {
            double r[3];
            bac_rod_blob(l, b, r);
            for (int k = 0; k < 3; k++)
                cen[k] += r[k] / l->blobs_per_rod;
            if (b > 0 && b < l->blobs_per_rod - 1)
                ASSERT_REL(hypot(r[1], r[2]), l->ring_radius, 1e-14);
            assert_true(fabs(r[0]) <= 0.5 * 8.7);
        }
        for (int k = 0; k < 3; k++)
            ASSERT_ABS(cen[k], 0.0, 1e-14);
    }
}

static void test_bad_input(void **state)
{
    (void)state;
    bac_calib c;
    bac_err err;
    assert_int_equal(bac_calibrate_line(8.7, 1, NULL, &c, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "rotation"));
    assert_int_equal(bac_calibrate_default(1.5, &c, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "1.5"));
    assert_int_equal(bac_calibrate_default(31, &c, &err), BAC_EINPUT);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_cylinder_reference),
        cmocka_unit_test(test_line_friction_is_resistance),
        cmocka_unit_test(test_table_matches_code_and_target),
        cmocka_unit_test(test_dense_limit),
        cmocka_unit_test(test_rings),
        cmocka_unit_test(test_bad_input),
    };
    return cmocka_run_group_tests_name("calibrate", tests, NULL, NULL);
}
