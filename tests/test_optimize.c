/*
 * test_optimize.c: the best N_lambda (src/model/optimize.c) against a dense
 * grid. For a small colony (6 rods, L_r/h = 4, preview) the coarse scan and
 * golden-section refinement find the maxima of eta and |U_swim| within
 * 0.01 in N_lambda of those of a 0.0025 grid over [0, 2] (801 periods),
 * with 41 periods instead (measured: 0.0015 and 0.0013 apart), and the
 * maxima found are no worse than the grid's (measured 2.3e-5 and 8e-6
 * relative above them; bound: not more than 1e-4 below).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>

#include "model/optimize.h"
#include "model/period.h"

static void test_against_dense_grid(void **state)
{
    (void)state;
    bac_scene s;
    bac_scene_defaults(&s);
    s.nrods = 6;
    s.aspect = 4.0;
    s.quality = BAC_QUALITY_PREVIEW;
    bac_optimum o;
    bac_err err;
    assert_int_equal(bac_optimize_nlambda(&s, 0.0, 2.0, 20, 0.005, &o, &err), BAC_OK);
    assert_int_equal(o.evaluations, 41);
    double best_eta = -1, x_eta = 0, best_u = -1, x_u = 0;
    for (int i = 0; i <= 800; i++) {
        bac_scene t = s;
        t.nlambda = 2.0 * i / 800;
        bac_period p;
        assert_int_equal(bac_period_compute(&t, NULL, &p, &err), BAC_OK);
        if (p.eta > best_eta) {
            best_eta = p.eta;
            x_eta = t.nlambda;
        }
        if (fabs(p.U_swim) > best_u) {
            best_u = fabs(p.U_swim);
            x_u = t.nlambda;
        }
        bac_period_free(&p);
    }
    print_message("eta max %.6e at %.4f (grid %.6e at %.4f); |U| max %.6e at %.4f (grid %.6e "
                  "at %.4f)\n",
                  o.eta_max, o.nlambda_eta_max, best_eta, x_eta, fabs(o.U_swim_at_speed_max),
                  o.nlambda_speed_max, best_u, x_u);
    assert_true(fabs(o.nlambda_eta_max - x_eta) <= 0.01);
    assert_true(fabs(o.nlambda_speed_max - x_u) <= 0.01);
    assert_true(o.eta_max >= best_eta * (1 - 1e-4));
    assert_true(fabs(o.U_swim_at_speed_max) >= best_u * (1 - 1e-4));
}

static void test_bad_input(void **state)
{
    (void)state;
    bac_scene s;
    bac_scene_defaults(&s);
    bac_optimum o;
    bac_err err;
    assert_int_equal(bac_optimize_nlambda(&s, 2.0, 0.0, 20, 0.005, &o, &err), BAC_EINPUT);
    assert_int_equal(bac_optimize_nlambda(&s, 0.0, 2.0, 1, 0.005, &o, &err), BAC_EINPUT);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_against_dense_grid),
        cmocka_unit_test(test_bad_input),
    };
    return cmocka_run_group_tests_name("optimize", tests, NULL, NULL);
}
