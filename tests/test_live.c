/*
 * test_live.c: the colony stepped one sample at a time (src/model/live.c).
 *
 * - after K steps the period's numbers are those of bac_period_compute with
 *   every sample solved (same solves, same finishing: 1e-12);
 * - the lab-frame orientation comes back after a period (the mean of Omega
 *   vanishes: the periodic trapezoidal sum is exact, 1e-12 rad);
 * - the rod centres average to the centre of mass, and each rod's axis is a
 *   unit vector;
 * - a bad scene is refused with words.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "test_util.h"

#include "model/live.h"

static bac_scene small(void)
{
    bac_scene s;
    bac_scene_defaults(&s);
    s.nrods = 5;
    s.aspect = 4.0;
    s.nlambda = 0.45;
    s.samples = 16;
    return s;
}

static void test_period_equals_compute(void **state)
{
    (void)state;
    bac_scene s = small();
    bac_err err;
    bac_live *l = bac_live_new(&s, NULL, &err);
    assert_non_null(l);
    assert_null(bac_live_period(l));
    for (int k = 0; k < 16; k++)
        assert_int_equal(bac_live_step(l, &err), BAC_OK);
    const bac_period *lp = bac_live_period(l);
    assert_non_null(lp);
    bac_period_opts o;
    bac_period_opts_default(&o);
    o.full_period = 1;
    bac_period p;
    assert_int_equal(bac_period_compute(&s, &o, &p, &err), BAC_OK);
    ASSERT_REL(lp->U_swim, p.U_swim, 1e-12);
    ASSERT_REL(lp->eta, p.eta, 1e-12);
    ASSERT_REL(lp->Omega_max, p.Omega_max, 1e-12);
    for (int k = 0; k < 16; k++)
        ASSERT_ABS(lp->Omega[k], p.Omega[k], 1e-12 * p.Omega_max);
    bac_live_state st;
    bac_live_get(l, &st);
    assert_int_equal(st.periods, 1);
    assert_int_equal(st.k, 0);
    assert_true(st.have_period);
    ASSERT_REL(st.U_swim, p.U_swim, 1e-12);
    bac_period_free(&p);
    bac_live_free(l);
}

static void test_lab_frame(void **state)
{
    (void)state;
    bac_scene s = small();
    bac_err err;
    bac_live *l = bac_live_new(&s, NULL, &err);
    double x[5], z[5], ax[5], az[5];
    for (int k = 0; k <= 16; k++) { /* one period and one more sample */
        assert_int_equal(bac_live_step(l, &err), BAC_OK);
        bac_live_state st;
        bac_live_get(l, &st);
        bac_live_rods(l, x, z, ax, az);
        double mx = 0, mz = 0;
        for (int n = 0; n < 5; n++) {
            mx += x[n] / 5;
            mz += z[n] / 5;
            ASSERT_ABS(hypot(ax[n], az[n]), 1.0, 1e-14);
        }
        ASSERT_ABS(mx, st.com_x, 1e-12);
        ASSERT_ABS(mz, st.com_z, 1e-12);
        if (k == 16) /* t = T: back to the starting orientation */
            ASSERT_ABS(st.theta, 0.0, 1e-12);
    }
    bac_live_free(l);
}

static void test_bad_scene(void **state)
{
    (void)state;
    bac_scene s = small();
    s.nrods = 1;
    bac_err err;
    assert_null(bac_live_new(&s, NULL, &err));
    assert_non_null(strstr(err.msg, "nrods"));
    bac_live_free(NULL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_period_equals_compute),
        cmocka_unit_test(test_lab_frame),
        cmocka_unit_test(test_bad_scene),
    };
    return cmocka_run_group_tests_name("live", tests, NULL, NULL);
}
