/*
 * test_stability.c: where each method breaks, and that the program says so
 * (src/study/stability.c; the figure is `bacillaria bench --stability`).
 *
 * - the spectral integrator of stability.c is the period analysis's own:
 *   same U_swim as bac_period_compute (1e-12 relative);
 * - explicit Euler over a period converges at first order in the net
 *   displacement D (error ratio per doubling of K in [1.6, 2.5]; measured
 *   2.02 .. 2.07 for K = 32 .. 256 here, 1.96 .. 2.05 in the default scene)
 *   and is worse than the quadrature at every K >= 16 (not at K = 8, where
 *   neither resolves the stroke: quadrature U_swim error 9.3e-2, Euler
 *   1.7e-2). U_swim, a projection on the mean frame, measures second order
 *   with Euler (ratio in [3.2, 5]; measured 3.69 .. 4.03 here, 3.13 .. 4.01
 *   in the default scene, whose K = 32 is less asymptotic): the
 *   first-order orientation error is the constant rotation Omega(0) dt/2
 *   (theta_k = theta(t_k - dt/2) + Omega(0) dt/2 + O(dt^2)), which the
 *   mean frame absorbs; D's error matches |Omega(0)| / (2K) (5%);
 * - a line of 20 blobs: the singular Stokeslet's smallest eigenvalue is
 *   negative at s = 1.0a (and Cholesky fails, and the solver returns
 *   BAC_ENUM with "dpotrf" in its words), RPY's is positive at every spacing
 *   of the scan 4a .. 0.25a (step 0.05a) and Cholesky succeeds; lambda_min
 *   of the Stokeslet crosses 0 between s = 2.05a and 2.10a (measured
 *   2.0707a);
 * - RPY's condition number kappa_1 grows monotonically as s shrinks
 *   (measured 4.83 at 4a to 485 at 0.25a), and the forward error of the
 *   Cholesky solve stays below kappa_1 eps (measured 0.08 .. 0.51 of it);
 * - preconditioned CG needs fewer iterations than plain CG for N = 4, 8,
 *   16 rods (measured 24/56, 27/65, 30/75), both converge, and they agree.
 * Scenes are small (6 rods, L_r/h = 4) so the suite takes a few seconds.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "test_util.h"
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/solver.h"
#include "period/period.h"
#include "study/stability.h"

static bac_scene small_scene(void)
{
    bac_scene s;
    bac_scene_defaults(&s);
    s.nrods = 6;
    bac_rods_of(&s)->aspect = 4.0;
    return s;
}

static void test_spectral_matches_period(void **state)
{
    (void)state;
    bac_scene s = small_scene();
    s.samples = 32;
    bac_period p;
    bac_err err;
    assert_int_equal(bac_period_compute(&s, NULL, &p, &err), BAC_OK);
    bac_stability_swim q;
    assert_int_equal(bac_stability_integrate(BAC_STEP_SPECTRAL, 32, 1, p.Ux, p.Uz, p.Omega, &q,
                                             &err),
                     BAC_OK);
    ASSERT_REL(q.U_swim, p.U_swim, 1e-12);
    /* D = T Ubar, and U_swim, U_x are its mean-frame components */
    ASSERT_REL(hypot(q.D[0], q.D[1]), hypot(p.U_swim, p.U_x), 1e-12);
    bac_period_free(&p);
    assert_int_equal(bac_stability_integrate(BAC_STEP_EULER, 1, 1, NULL, NULL, NULL, &q, &err),
                     BAC_EINPUT);
    assert_non_null(strstr(err.msg, "K >= 2"));
}

/* Measured (this scene, K_ref = 1024; relative errors, printed by the test):
 *     K   Euler U  Euler D   quad U   quad D
 *    16   3.8e-3   1.3e-1    2.5e-3   7.9e-3
 *    32   2.3e-3   6.0e-2    1.8e-4   1.9e-4
 *    64   6.3e-4   2.9e-2    4.5e-6   4.5e-6
 *   128   1.6e-4   1.4e-2    9.6e-9   2.8e-8
 *   256   3.9e-5   7.1e-3    2.4e-8   2.4e-8   (the quadrature's algebraic
 * tail is not monotone: the RPY kink at r = 2a). Bounds in the file comment. */
static void test_euler_first_order(void **state)
{
    (void)state;
    bac_scene s = small_scene();
    bac_stability_euler e;
    bac_err err;
    bac_status st = bac_stability_euler_study(&s, 8, 256, 1024, 0, &e, &err);
    if (st) {
        print_error("%s\n", err.msg);
        fail();
    }
    assert_int_equal(e.nK, 6);
    assert_true(e.ref_change < 1e-8); /* the reference is converged */
    for (int i = 0; i < e.nK; i++)
        print_message("K %4d: Euler U %.2e D %.2e | quadrature U %.2e D %.2e\n", e.K[i],
                      e.err_U_euler[i], e.err_D_euler[i], e.err_U_spec[i], e.err_D_spec[i]);
    for (int i = 0; i < e.nK; i++) {
        if (e.K[i] < 16)
            continue;
        assert_true(e.err_U_euler[i] > e.err_U_spec[i]);
        assert_true(e.err_D_euler[i] > e.err_D_spec[i]);
    }
    for (int i = 1; i < e.nK; i++) {
        if (e.K[i - 1] < 32)
            continue; /* pre-asymptotic below */
        double rD = e.err_D_euler[i - 1] / e.err_D_euler[i];
        double rU = e.err_U_euler[i - 1] / e.err_U_euler[i];
        print_message("K %d -> %d: Euler error ratio D %.2f, U_swim %.2f\n", e.K[i - 1],
                      e.K[i], rD, rU);
        assert_true(rD >= 1.6 && rD <= 2.5);
        assert_true(rU >= 3.2 && rU <= 5.0);
    }
    /* Why: Euler's orientation is the exact one half a step late plus the
     * constant rotation Omega(0) dt / 2, so the first-order error of D is
     * |Omega(0)| / (2K) (measured 1.0% above it at K = 256, here and in
     * the default scene; bound 5%). */
    ASSERT_REL(e.err_D_euler[e.nK - 1], fabs(e.Omega0) / (2.0 * e.K[e.nK - 1]), 0.05);
    /* Euler at K = 256 is still worse than the quadrature at K = 32. */
    assert_true(e.err_D_euler[e.nK - 1] > e.err_D_spec[2]);
}

static void test_stokeslet_indefinite_rpy_not(void **state)
{
    (void)state;
    bac_err err;
    bac_stability_line l;
    assert_int_equal(bac_stability_line_point(20, 1.0, 1.0, &l, &err), BAC_OK);
    assert_true(l.lmin_stokeslet < 0.0);
    assert_int_not_equal(l.potrf_stokeslet, 0);
    assert_true(l.lmin_rpy > 0.0);
    for (int i = 0; i <= 75; i++) {
        double s = 4.0 - 0.05 * i;
        assert_int_equal(bac_stability_line_point(20, 1.0, s, &l, &err), BAC_OK);
        if (!(l.lmin_rpy > 0.0) || l.potrf_rpy) {
            print_error("RPY at s = %g a: lambda_min %g, dpotrf %d\n", s, l.lmin_rpy,
                        l.potrf_rpy);
            fail();
        }
    }
    ASSERT_REL(l.s_over_a, 0.25, 1e-12);
    double s0;
    assert_int_equal(bac_stability_stokeslet_zero(20, 1.0, 1.0, 4.0, &s0, &err), BAC_OK);
    print_message("Stokeslet lambda_min = 0 at s = %.6f a\n", s0);
    assert_true(s0 > 2.05 && s0 < 2.10);
    assert_int_equal(bac_stability_stokeslet_zero(20, 1.0, 3.0, 4.0, &s0, &err), BAC_EINPUT);
    assert_int_equal(bac_stability_line_point(1, 1.0, 1.0, &l, &err), BAC_EINPUT);
}

/* The solver says so: with the Stokeslet, the free-swimmer solve of a line
 * at s = 1.0a fails with BAC_ENUM and words; with RPY it succeeds. */
static void test_solver_reports_stokeslet(void **state)
{
    (void)state;
    enum { N = 20 };
    double pos[3 * N], w[3 * N];
    for (int i = 0; i < N; i++) {
        pos[3 * i] = (i - 0.5 * (N - 1)) * 1.0;
        pos[3 * i + 1] = pos[3 * i + 2] = 0.0;
        w[3 * i] = 0.0;
        w[3 * i + 1] = 0.0;
        w[3 * i + 2] = 0.1 * (i - 0.5 * (N - 1)) * (i - 0.5 * (N - 1)); /* bending */
    }
    bac_err err;
    bac_solver *s = bac_solver_new(N, 1.0, 1.0, &err);
    assert_non_null(s);
    bac_rigid r;
    assert_int_equal(bac_solver_solve(s, N, pos, w, &r, &err), BAC_OK);
    bac_solver_set_kernel(s, bac_mobility_find("stokeslet"));
    memset(&err, 0, sizeof err);
    assert_int_equal(bac_solver_solve(s, N, pos, w, &r, &err), BAC_ENUM);
    assert_non_null(strstr(err.msg, "lapack: dpotrf failed"));
    bac_solver_free(s);
}

static void test_condition_grows(void **state)
{
    (void)state;
    bac_err err;
    double prev = 0.0;
    for (int i = 0; i <= 75; i++) {
        double s = 4.0 - 0.05 * i;
        bac_stability_line l;
        assert_int_equal(bac_stability_line_point(20, 1.0, s, &l, &err), BAC_OK);
        if (!(l.cond1_rpy > prev) || !(l.cond2_rpy >= 1.0)) {
            print_error("kappa_1 at s = %g a: %g, not above %g\n", s, l.cond1_rpy, prev);
            fail();
        }
        prev = l.cond1_rpy;
        if (!(l.fwd_err_rpy <= l.cond1_rpy * DBL_EPSILON)) {
            print_error("forward error at s = %g a: %g > kappa_1 eps = %g\n", s, l.fwd_err_rpy,
                        l.cond1_rpy * DBL_EPSILON);
            fail();
        }
        if (i == 0)
            ASSERT_REL(l.cond1_rpy, 4.83, 0.01);
    }
    ASSERT_REL(prev, 485.0, 0.01); /* at 0.25a */
}

static void test_preconditioner_helps(void **state)
{
    (void)state;
    const int Ns[3] = {4, 8, 16};
    for (int i = 0; i < 3; i++) {
        bac_stability_cg c;
        bac_err err;
        bac_status st = bac_stability_cg_point(Ns[i], 0.1, 1e-8, 5000, &c, &err);
        if (st) {
            print_error("%s\n", err.msg);
            fail();
        }
        print_message("N %2d: CG iterations plain %d, preconditioned %d\n", Ns[i], c.it_plain,
                      c.it_prec);
        assert_int_equal(c.blobs, 16 * Ns[i]);
        assert_true(c.conv_plain && c.conv_prec);
        assert_true(c.it_prec < c.it_plain);
        assert_true(c.rel_diff < 1e-5); /* measured 3e-8 .. 7e-8 at tol 1e-8 */
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_spectral_matches_period),
        cmocka_unit_test(test_euler_first_order),
        cmocka_unit_test(test_stokeslet_indefinite_rpy_not),
        cmocka_unit_test(test_solver_reports_stokeslet),
        cmocka_unit_test(test_condition_grows),
        cmocka_unit_test(test_preconditioner_helps),
    };
    return cmocka_run_group_tests_name("stability", tests, NULL, NULL);
}
