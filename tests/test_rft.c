/*
 * test_rft.c: resistive force theory for subproblem 1 (src/period/rft.c).
 *
 * - isotropic drag (xi_perp = xi_par) cannot swim: U1 = 0 at every instant;
 * - no wave (N_lambda = 0) and two rods (one shape degree of freedom) give
 *   no net motion;
 * - with xi_perp > xi_par a travelling wave drives the colony against the
 *   wave (+e'_z, the wave runs to -e'_z), as for a classical flagellum;
 * - its speed grows with the drag anisotropy.
 * Tolerances: exact zeros are to round-off (1e-12 of the sliding velocity
 * scale, measured 1e-16).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>

#include "test_util.h"

#include "period/rft.h"

static bac_scene scene(int nrods, double nlambda)
{
    bac_scene s;
    bac_scene_defaults(&s);
    s.nrods = nrods;
    s.nlambda = nlambda;
    return s;
}

static void test_isotropic_drag_does_not_swim(void **state)
{
    (void)state;
    bac_scene s = scene(16, 0.7);
    double ux[32], uz[32], u;
    bac_err err;
    assert_int_equal(bac_rft_u1(&s, 32, 1.0, NULL, ux, uz, &u, &err), BAC_OK);
    for (int k = 0; k < 32; k++)
        ASSERT_ABS(uz[k], 0.0, 1e-12);
    ASSERT_ABS(u, 0.0, 1e-12);
}

static void test_reciprocal_strokes(void **state)
{
    (void)state;
    double u;
    bac_err err;
    bac_scene s = scene(16, 0.0);
    assert_int_equal(bac_rft_u1(&s, 32, BAC_RFT_RATIO, NULL, NULL, NULL, &u, &err), BAC_OK);
    ASSERT_ABS(u, 0.0, 1e-12);
    s = scene(2, 0.6);
    assert_int_equal(bac_rft_u1(&s, 32, BAC_RFT_RATIO, NULL, NULL, NULL, &u, &err), BAC_OK);
    ASSERT_ABS(u, 0.0, 1e-12);
}

static void test_swims_against_the_wave(void **state)
{
    (void)state;
    bac_scene s = scene(16, 1.0);
    double u15, u2, u3;
    bac_err err;
    assert_int_equal(bac_rft_u1(&s, 48, 1.5, NULL, NULL, NULL, &u15, &err), BAC_OK);
    assert_int_equal(bac_rft_u1(&s, 48, 2.0, NULL, NULL, NULL, &u2, &err), BAC_OK);
    assert_int_equal(bac_rft_u1(&s, 48, 3.0, NULL, NULL, NULL, &u3, &err), BAC_OK);
    assert_true(u15 > 0.0 && u2 > u15 && u3 > u2);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_isotropic_drag_does_not_swim),
        cmocka_unit_test(test_reciprocal_strokes),
        cmocka_unit_test(test_swims_against_the_wave),
    };
    return cmocka_run_group_tests_name("rft", tests, NULL, NULL);
}
