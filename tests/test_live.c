/*
 * test_live.c: the colony stepped one sample at a time (src/period/live.c).
 *
 * - after K steps the period's numbers are those of bac_period_compute with
 *   every sample solved (same solves, same finishing: 1e-12);
 * - the lab-frame orientation comes back after a period (the mean of Omega
 *   vanishes: the periodic trapezoidal sum is exact, 1e-12 rad);
 * - the rod centres average to the centre of mass, and each rod's axis is a
 *   unit vector;
 * - a bad scene is refused with words;
 * - the colony anchored above the wall (a held body: constraint prescribed,
 *   kernel wall): after K steps Q_mean, Q_amplitude, P_swim, epsilon and
 *   the anchor's peaks are bac_period_compute's with every sample solved
 *   (same solves, same finish: 1e-12 relative; measured 0 to a few ulp),
 *   Q(t_k) at each step is the period's Q[k], nothing moves (theta and the
 *   "centre" 0, rods along e_x stacked from the wall, rod 1 at x = 0), and
 *   the swimming fields are 0; under the pure sine (half-period mirror)
 *   the live Q_mean vanishes like compute's half-period one (to 1e-12 of
 *   Q_amplitude) and the other numbers agree with it to 1e-12.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "test_util.h"

#include "period/live.h"

static bac_scene small(void)
{
    bac_scene s;
    bac_scene_defaults(&s);
    s.nrods = 5;
    bac_rods_of(&s)->aspect = 4.0;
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

/* The anchored colony with an even harmonic, which pumps (test_anchored). */
static bac_scene anchored(void)
{
    bac_scene s = small();
    s.wall = 1;
    bac_sliding_of(&s)->amplitude = 0.6;
    bac_scene_waveform(&s)->n = 2;
    bac_scene_waveform(&s)->k[1] = 2;
    bac_scene_waveform(&s)->c[1] = 0.3;
    bac_scene_waveform(&s)->p[1] = 45.0;
    return s;
}

static void check_held(const bac_scene *s, int full_period, double tol_mean)
{
    bac_err err;
    bac_live *l = bac_live_new(s, NULL, &err);
    assert_non_null(l);
    bac_period_opts o;
    bac_period_opts_default(&o);
    o.full_period = full_period;
    bac_period p;
    assert_int_equal(bac_period_compute(s, &o, &p, &err), BAC_OK);
    assert_true(p.held);
    const int K = p.samples, N = s->nrods;
    double x[16], z[16], ax[16], az[16];
    assert_true(N <= 16);
    for (int k = 0; k < K; k++) {
        assert_int_equal(bac_live_step(l, &err), BAC_OK);
        bac_live_state st;
        bac_live_get(l, &st);
        assert_true(st.held);
        ASSERT_ABS(st.Q, p.Q[k], 1e-12 * p.Q_amplitude);
        ASSERT_ABS(bac_live_q(l)[k], p.Q[k], 1e-12 * p.Q_amplitude);
        ASSERT_REL(st.P, p.P[k], 1e-12);
        ASSERT_REL(bac_live_power(l)[k], p.P[k], 1e-12);
        ASSERT_ABS(st.F_anchor_x, p.F_anchor_x[k], 1e-12 * p.F_anchor_max);
        ASSERT_ABS(st.F_anchor_z, p.F_anchor_z[k], 1e-12 * p.F_anchor_max);
        assert_true(st.theta == 0.0 && st.com_x == 0.0 && st.com_z == 0.0);
        assert_true(st.Ux == 0.0 && st.Uz == 0.0 && st.Omega == 0.0);
        ASSERT_ABS(st.t, (double)k / K, 1e-15);
        bac_live_rods(l, x, z, ax, az);
        assert_true(x[0] == 0.0); /* rod 1 is clamped */
        for (int n = 0; n < N; n++) {
            ASSERT_ABS(z[n], (0.5 + bac_scene_get(s, "wall-gap") + n) / N, 1e-15);
            assert_true(ax[n] == 1.0 && az[n] == 0.0);
        }
        assert_int_equal(st.have_period, k == K - 1);
    }
    const bac_period *lp = bac_live_period(l);
    assert_non_null(lp);
    assert_true(lp->held);
    ASSERT_ABS(lp->Q_mean, p.Q_mean, tol_mean * p.Q_amplitude);
    ASSERT_REL(lp->Q_amplitude, p.Q_amplitude, 1e-12);
    ASSERT_REL(lp->P_swim, p.P_swim, 1e-12);
    ASSERT_REL(lp->F_anchor_max, p.F_anchor_max, 1e-12);
    ASSERT_REL(lp->T_anchor_max, p.T_anchor_max, 1e-12);
    bac_live_state st;
    bac_live_get(l, &st);
    assert_true(st.have_period && st.held);
    assert_int_equal(st.periods, 1);
    assert_true(st.Q_mean == lp->Q_mean && st.Q_amplitude == lp->Q_amplitude &&
                st.epsilon == lp->epsilon && st.P_swim == lp->P_swim &&
                st.F_anchor_max == lp->F_anchor_max && st.T_anchor_max == lp->T_anchor_max);
    assert_true(st.U_swim == 0.0 && st.eta == 0.0 && st.Omega_max == 0.0);
    if (full_period) {
        ASSERT_REL(lp->Q_mean, p.Q_mean, 1e-12);
        ASSERT_REL(lp->epsilon, p.epsilon, 1e-12);
    }
    bac_period_free(&p);
    bac_live_free(l);
}

static void test_held_equals_compute(void **state)
{
    (void)state;
    bac_scene s = anchored();
    check_held(&s, 1, 1e-12);
    bac_scene_put(&s, "wall-gap", 0.5); /* and lifted off the wall */
    check_held(&s, 1, 1e-12);
}

/* The pure sine: compute takes the half-period shortcut (the mirror
 * flips Q), live solves every sample; Q_mean is 0 in both. */
static void test_held_sine(void **state)
{
    (void)state;
    bac_scene s = small();
    s.wall = 1;
    check_held(&s, 0, 1e-12);
}

/* A half-space kernel for a free body, or another kernel for the held one,
 * is refused with words (as bac_period_compute refuses them). */
static void test_held_kernel(void **state)
{
    (void)state;
    bac_scene s = small();
    bac_period_opts o;
    bac_period_opts_default(&o);
    o.kernel = bac_mobility_find("wall");
    assert_non_null(o.kernel);
    bac_err err;
    assert_null(bac_live_new(&s, &o, &err));
    assert_non_null(strstr(err.msg, "wall"));
    s.wall = 1;
    bac_live *l = bac_live_new(&s, &o, &err); /* the body's own kernel: fine */
    assert_non_null(l);
    bac_live_free(l);
    o.kernel = bac_mobility_find("rpy");
    assert_non_null(o.kernel);
    assert_null(bac_live_new(&s, &o, &err));
    assert_non_null(strstr(err.msg, "needs the wall kernel"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_period_equals_compute),
        cmocka_unit_test(test_lab_frame),
        cmocka_unit_test(test_bad_scene),
        cmocka_unit_test(test_held_equals_compute),
        cmocka_unit_test(test_held_sine),
        cmocka_unit_test(test_held_kernel),
    };
    return cmocka_run_group_tests_name("live", tests, NULL, NULL);
}
