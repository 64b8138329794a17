/*
 * test_optimize.c: the best N_lambda (src/study/optimize.c) against a dense
 * grid of 801 periods over [0, 2] (step 0.0025, its peak placed by the
 * parabola through the best three grid points), for a small colony (6 rods,
 * L_r/h = 4):
 *  - one level (scan and refinement at preview, tolerance 0.005 absolute):
 *    measured 30 periods, both maxima within 3e-4 of the grid's peak; bound
 *    0.005, the tolerance asked for;
 *  - two levels (scan at preview, Brent at standard, 1% of N_lambda):
 *    measured 21 preview and 13 standard periods, both maxima within 1e-4
 *    of the standard grid's peak; bound 1% of N_lambda + 1e-4, as asked;
 *  - the same for a colony that swims backward best (N = 10, L_r/h = 8.7,
 *    peaks near 0.19): 21 + 12 periods, within 5e-4 (bound 0.0019).
 * The maxima found are no lower than the grid's best point (measured equal
 * or above; bound 1e-4 relative below).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>

#include "study/optimize.h"
#include "period/period.h"

/* The maximum of a dense grid, located by the parabola through the best
 * grid point and its neighbours (the grid step is 0.0025: the parabola puts
 * the peak to ~1e-5). */
static double grid_peak(const double *f, int n, double step, int *ibest)
{
    int i = 0;
    for (int k = 1; k < n; k++)
        if (f[k] > f[i])
            i = k;
    *ibest = i;
    if (i == 0 || i == n - 1)
        return i * step;
    double den = f[i - 1] - 2 * f[i] + f[i + 1];
    return (i + 0.5 * (f[i - 1] - f[i + 1]) / den) * step;
}

/* An 801-point grid of the scene s at its quality: eta and |U_swim|. */
static void dense_grid(const bac_scene *s, double *eta, double *au)
{
    bac_err err;
    for (int i = 0; i <= 800; i++) {
        bac_scene t = *s;
        t.nlambda = 2.0 * i / 800;
        bac_period p;
        assert_int_equal(bac_period_compute(&t, NULL, &p, &err), BAC_OK);
        eta[i] = p.eta;
        au[i] = fabs(p.U_swim);
        bac_period_free(&p);
    }
}

/* The optimum o of scene s against its dense grid: both maxima within
 * tol_rel x + tol_abs of the grid's peaks, and no lower than its best. */
static void check_against_grid(const char *label, const bac_scene *s, const bac_optimum *o,
                               double tol_rel, double tol_abs)
{
    static double eta[801], au[801];
    dense_grid(s, eta, au);
    int ie, iu;
    double x_eta = grid_peak(eta, 801, 0.0025, &ie), x_u = grid_peak(au, 801, 0.0025, &iu);
    print_message("%s: eta max %.6e at %.4f (grid %.6e at %.4f); |U| max %.6e at %.4f "
                  "(grid %.6e at %.4f); %d periods, %d of them at the coarse quality\n",
                  label, o->eta_max, o->nlambda_eta_max, eta[ie], x_eta,
                  fabs(o->U_swim_at_speed_max), o->nlambda_speed_max, au[iu], x_u,
                  o->evaluations, o->coarse_evaluations);
    assert_true(fabs(o->nlambda_eta_max - x_eta) <= tol_rel * x_eta + tol_abs);
    assert_true(fabs(o->nlambda_speed_max - x_u) <= tol_rel * x_u + tol_abs);
    assert_true(o->eta_max >= eta[ie] * (1 - 1e-4));
    assert_true(fabs(o->U_swim_at_speed_max) >= au[iu] * (1 - 1e-4));
}

static bac_scene small_colony(int quality)
{
    bac_scene s;
    bac_scene_defaults(&s);
    s.nrods = 6;
    bac_rods_of(&s)->aspect = 4.0;
    s.quality = quality;
    return s;
}

/* One level at preview, 0.005 absolute. */
static void test_against_dense_grid(void **state)
{
    (void)state;
    bac_scene s = small_colony(BAC_QUALITY_PREVIEW);
    bac_optimum o;
    bac_err err;
    bac_optimize_opts oo;
    bac_optimize_opts_default(&oo);
    oo.coarse_quality = -1; /* the scan at the scene's own quality */
    oo.tol_rel = 0.0;
    oo.tol_abs = 0.005;
    assert_int_equal(bac_optimize(&s, &oo, &o, &err), BAC_OK);
    assert_true(o.evaluations <= 41);
    assert_int_equal(o.coarse_evaluations, 0);
    check_against_grid("one level", &s, &o, 0.0, 0.005);
}

/* Two levels: the scan at preview, the refinement at standard, against a
 * dense grid at standard: both maxima located to 1% of N_lambda. */
static void test_two_levels(void **state)
{
    (void)state;
    bac_scene s = small_colony(BAC_QUALITY_STANDARD);
    bac_optimize_opts oo;
    bac_optimize_opts_default(&oo);
    bac_optimum o;
    bac_err err;
    assert_int_equal(bac_optimize(&s, &oo, &o, &err), BAC_OK);
    assert_int_equal(o.coarse_evaluations, 21);
    check_against_grid("two levels", &s, &o, 0.01, 1e-4);
}

/* The same where the colony swims backward best (N = 10, L_r/h = 8.7: the
 * peak near N_lambda = 0.2, so 1% is 0.002). */
static void test_two_levels_backward_peak(void **state)
{
    (void)state;
    bac_scene s = small_colony(BAC_QUALITY_STANDARD);
    s.nrods = 10;
    bac_rods_of(&s)->aspect = 8.7;
    bac_optimize_opts oo;
    bac_optimize_opts_default(&oo);
    bac_optimum o;
    bac_err err;
    assert_int_equal(bac_optimize(&s, &oo, &o, &err), BAC_OK);
    assert_true(o.nlambda_eta_max < 0.5 && o.U_swim_at_speed_max < 0);
    check_against_grid("two levels, backward", &s, &o, 0.01, 1e-4);
}

static void test_bad_input(void **state)
{
    (void)state;
    bac_scene s;
    bac_scene_defaults(&s);
    bac_optimum o;
    bac_err err;
    bac_optimize_opts def, oo;
    bac_optimize_opts_default(&def);
    oo = def; /* hi below lo */
    oo.lo = 2.0;
    oo.hi = 0.0;
    assert_int_equal(bac_optimize(&s, &oo, &o, &err), BAC_EINPUT);
    oo = def; /* one scan step */
    oo.coarse = 1;
    assert_int_equal(bac_optimize(&s, &oo, &o, &err), BAC_EINPUT);
    oo = def; /* no tolerance at all */
    oo.tol_rel = 0.0;
    oo.tol_abs = 0.0;
    assert_int_equal(bac_optimize(&s, &oo, &o, &err), BAC_EINPUT);
    oo = def; /* no such quality */
    oo.coarse_quality = 3;
    assert_int_equal(bac_optimize(&s, &oo, &o, &err), BAC_EINPUT);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_against_dense_grid),
        cmocka_unit_test(test_two_levels),
        cmocka_unit_test(test_two_levels_backward_peak),
        cmocka_unit_test(test_bad_input),
    };
    return cmocka_run_group_tests_name("optimize", tests, NULL, NULL);
}
