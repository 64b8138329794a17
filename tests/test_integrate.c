/*
 * test_integrate.c: the pose integrators (src/evolve/integrate.h).
 *
 * The swimmer: a body with a constant body-frame angular velocity W and a
 * body-frame velocity U(t) = U0 (1 + 0.5 sin 2 pi t), what a colony's
 * period looks like from far away. Its orientation is known exactly,
 * q(t) = q0 exp(t W / 2), so its centre is the integral of R(q(s)) U(s),
 * taken here by composite Simpson with 40000 intervals (error below
 * 1e-14, far under the integrators' errors tested). Checks:
 *   - the measured order of midpoint (2) and rk4 (4) from errors at
 *     halved steps, and their rate calls a step (2 and 4);
 *   - rkck under tol 1e-9: the error against the steps x tol bound;
 *   - every quaternion unit to 1e-14 after each advance;
 *   - two bodies integrated together as each alone;
 *   - bad options (BAC_EINPUT) and a failing or non-finite rate (its
 *     status, BAC_ENUM) passed on with the time reached.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "evolve/integrate.h"

static const double PI = 3.14159265358979323846;

typedef struct {
    double W[3];  /* body-frame angular velocity */
    double U0[3]; /* body-frame velocity scale */
} swimmer;

typedef struct {
    const swimmer *sw; /* one a body */
    double fail_after; /* the rate fails (BAC_ENUM) past this time; inf: never */
    int nan_after;     /* ... or returns NaN instead */
} rate_ctx;

static const swimmer SW_A = {{0.3, -0.5, 1.9}, {1.0, 0.4, -0.2}};
static const swimmer SW_B = {{-1.2, 0.2, 0.7}, {-0.3, 0.8, 0.5}};
static const bac_pose START_A = {{0.5, -1.0, 2.0}, {0.8, 0.0, 0.6, 0.0}};
static const bac_pose START_B = {{-3.0, 0.0, 1.0}, {0.5, 0.5, 0.5, 0.5}};

static double speed(double t) { return 1.0 + 0.5 * sin(2.0 * PI * t); }

static bac_status rate(void *vctx, double t, const bac_pose *poses, double *vel, bac_err *err)
{
    rate_ctx *c = vctx;
    if (t > c->fail_after && !c->nan_after)
        return bac_fail(err, BAC_ENUM, "test rate: failed at t = %g", t);
    for (int b = 0; c->sw[b].W[0] != 0.0; b++) {
        double u[3];
        for (int i = 0; i < 3; i++)
            u[i] = c->sw[b].U0[i] * speed(t);
        bac_quat_rotate(poses[b].q, u, vel + 6 * b);
        bac_quat_rotate(poses[b].q, c->sw[b].W, vel + 6 * b + 3);
        if (t > c->fail_after)
            vel[6 * b] = NAN;
    }
    return BAC_OK;
}

/* q0 exp(t W / 2) */
static void exact_q(const swimmer *sw, const bac_pose *p0, double t, double q[4])
{
    double w = sqrt(sw->W[0] * sw->W[0] + sw->W[1] * sw->W[1] + sw->W[2] * sw->W[2]);
    double e[4] = {cos(0.5 * w * t), 0, 0, 0};
    for (int i = 0; i < 3; i++)
        e[1 + i] = sin(0.5 * w * t) * sw->W[i] / w;
    bac_quat_mul(p0->q, e, q);
}

static void exact_pose(const swimmer *sw, const bac_pose *p0, double t, bac_pose *out)
{
    const int n = 40000;
    double x[3] = {0, 0, 0};
    for (int k = 0; k <= n; k++) {
        double s = t * k / n, q[4], u[3], v[3];
        exact_q(sw, p0, s, q);
        for (int i = 0; i < 3; i++)
            u[i] = sw->U0[i] * speed(s);
        bac_quat_rotate(q, u, v);
        double wgt = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
        for (int i = 0; i < 3; i++)
            x[i] += wgt * v[i];
    }
    for (int i = 0; i < 3; i++)
        out->x[i] = p0->x[i] + x[i] * t / (3.0 * n);
    exact_q(sw, p0, t, out->q);
}

/* The largest difference of centre and quaternion components (q and -q
 * are one rotation: the sign nearer the exact one). */
static double pose_error(const bac_pose *a, const bac_pose *b)
{
    double e = 0.0, sp = 0.0, sm = 0.0;
    for (int i = 0; i < 3; i++)
        e = fmax(e, fabs(a->x[i] - b->x[i]));
    for (int i = 0; i < 4; i++) {
        sp = fmax(sp, fabs(a->q[i] - b->q[i]));
        sm = fmax(sm, fabs(a->q[i] + b->q[i]));
    }
    return fmax(e, fmin(sp, sm));
}

/* Integrate body A over [0, t_end], K steps a unit of time; the error. */
static double run_a(bac_integrator_method m, int K, double t_end, bac_integrator_stats *stats)
{
    const swimmer sws[2] = {SW_A, {{0}, {0}}};
    rate_ctx c = {sws, INFINITY, 0};
    bac_integrator_opts o = {.method = m, .dt = 1.0 / K, .tol = 1e-9};
    bac_integrator *in;
    bac_err err;
    assert_int_equal(bac_integrator_new(&o, 1, rate, &c, &in, &err), BAC_OK);
    bac_pose p = START_A, ref;
    double t = 0.0;
    for (int period = 1; period <= (int)t_end; period++) {
        assert_int_equal(bac_integrator_advance(in, &t, (double)period, &p, &err), BAC_OK);
        assert_true(t == (double)period);
        double n = sqrt(p.q[0] * p.q[0] + p.q[1] * p.q[1] + p.q[2] * p.q[2] + p.q[3] * p.q[3]);
        assert_true(fabs(n - 1.0) < 1e-14);
    }
    exact_pose(&SW_A, &START_A, t_end, &ref);
    if (stats)
        *stats = bac_integrator_stats_of(in);
    bac_integrator_free(in);
    return pose_error(&p, &ref);
}

static void check_order(bac_integrator_method m, const int K[3], double order, long calls)
{
    double e[3];
    for (int i = 0; i < 3; i++) {
        bac_integrator_stats st;
        e[i] = run_a(m, K[i], 2.0, &st);
        assert_int_equal(st.steps, 2 * K[i]);
        assert_int_equal(st.rates, calls * st.steps);
        print_message("%s: %d steps a unit, error %.3e%s", bac_integrator_name(m), K[i], e[i],
                      i ? "" : "\n");
        if (i)
            print_message(", order %.3f\n", log2(e[i - 1] / e[i]));
    }
    for (int i = 1; i < 3; i++)
        assert_true(fabs(log2(e[i - 1] / e[i]) - order) < 0.1);
}

static void test_midpoint_order(void **state)
{
    (void)state;
    check_order(BAC_INTEGRATOR_MIDPOINT, (const int[]){32, 64, 128}, 2.0, 2);
}

static void test_rk4_order(void **state)
{
    (void)state;
    check_order(BAC_INTEGRATOR_RK4, (const int[]){8, 16, 32}, 4.0, 4);
}

/* ab4: order 4, and one rate call a step after rk4's first three (4 each). */
static void test_ab4_order(void **state)
{
    (void)state;
    const int K[3] = {16, 32, 64};
    double e[3];
    for (int i = 0; i < 3; i++) {
        bac_integrator_stats st;
        e[i] = run_a(BAC_INTEGRATOR_AB4, K[i], 2.0, &st);
        assert_int_equal(st.steps, 2 * K[i]);
        assert_int_equal(st.rates, 3 * 4 + (2 * K[i] - 3));
        print_message("ab4: %d steps a unit, error %.3e", K[i], e[i]);
        if (i)
            print_message(", order %.3f", log2(e[i - 1] / e[i]));
        print_message("\n");
    }
    for (int i = 1; i < 3; i++)
        assert_true(fabs(log2(e[i - 1] / e[i]) - 4.0) < 0.15);
}

static void test_rkck_tolerance(void **state)
{
    (void)state;
    bac_integrator_stats st;
    double e = run_a(BAC_INTEGRATOR_RKCK, 4, 2.0, &st);
    print_message("rkck tol 1e-9: error %.3e in %ld steps (%ld rejected, %ld rate calls)\n", e,
                  st.steps, st.rejected, st.rates);
    assert_true(e < (double)st.steps * 1e-9);
    assert_true(st.steps > 2 && st.rates >= 6 * st.steps);
    double again = run_a(BAC_INTEGRATOR_RKCK, 4, 2.0, NULL);
    assert_true(again == e); /* the same run, the same numbers */
}

/* Two bodies in one state move as each alone: bitwise, since their rates
 * do not couple. */
static void test_two_bodies(void **state)
{
    (void)state;
    const swimmer both[3] = {SW_A, SW_B, {{0}, {0}}}, only_b[2] = {SW_B, {{0}, {0}}};
    bac_err err;
    for (int m = 0; m < 4; m++) {
        bac_integrator_opts o = {.method = (bac_integrator_method)m, .dt = 0.05, .tol = 1e-8};
        rate_ctx c2 = {both, INFINITY, 0}, c1 = {only_b, INFINITY, 0};
        bac_integrator *i2, *i1;
        assert_int_equal(bac_integrator_new(&o, 2, rate, &c2, &i2, &err), BAC_OK);
        assert_int_equal(bac_integrator_new(&o, 1, rate, &c1, &i1, &err), BAC_OK);
        bac_pose p2[2] = {START_A, START_B}, p1 = START_B;
        double t2 = 0.0, t1 = 0.0;
        assert_int_equal(bac_integrator_advance(i2, &t2, 1.5, p2, &err), BAC_OK);
        assert_int_equal(bac_integrator_advance(i1, &t1, 1.5, &p1, &err), BAC_OK);
        bac_pose ref;
        exact_pose(&SW_B, &START_B, 1.5, &ref);
        print_message("%s, two bodies: body 2 off its exact pose by %.2e\n",
                      bac_integrator_name(o.method), pose_error(&p2[1], &ref));
        if (m != BAC_INTEGRATOR_RKCK) /* rkck's steps follow both bodies' errors */
            assert_memory_equal(&p2[1], &p1, sizeof p1);
        /* measured 5.2e-4, 3.5e-7, 1.6e-9, 3.3e-4: 2 to 6 times under */
        const double bound[4] = {1e-3, 1e-6, 1e-8, 1e-3};
        assert_true(pose_error(&p2[1], &ref) < bound[m]);
        bac_integrator_free(i2);
        bac_integrator_free(i1);
    }
}

static void test_bad_options(void **state)
{
    (void)state;
    const swimmer sws[2] = {SW_A, {{0}, {0}}};
    rate_ctx c = {sws, INFINITY, 0};
    bac_integrator *in = (bac_integrator *)&c;
    bac_err err;
    bac_integrator_opts bad[] = {{.method = 4, .dt = 0.1},
                                 {.method = BAC_INTEGRATOR_RK4, .dt = 0.0},
                                 {.method = BAC_INTEGRATOR_RK4, .dt = NAN},
                                 {.method = BAC_INTEGRATOR_RKCK, .dt = 0.1, .tol = 0.0},
                                 {.method = BAC_INTEGRATOR_RKCK, .dt = 0.1, .tol = 1e-6,
                                  .dt_min = -1}};
    const char *words[] = {"method must be one of midpoint|rk4|rkck|ab4, got 4", "dt must be > 0, got 0",
                           "dt must be > 0, got nan", "tol must be > 0, got 0",
                           "dt_min must be >= 0, got -1"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        assert_int_equal(bac_integrator_new(&bad[i], 1, rate, &c, &in, &err), BAC_EINPUT);
        assert_null(in);
        assert_non_null(strstr(err.msg, words[i]));
    }
    bac_integrator_opts o = {.method = BAC_INTEGRATOR_MIDPOINT, .dt = 0.1};
    assert_int_equal(bac_integrator_new(&o, 0, rate, &c, &in, &err), BAC_EINPUT);
    assert_int_equal(bac_integrator_new(&o, 1, rate, &c, &in, &err), BAC_OK);
    bac_pose p = START_A;
    double t = 1.0;
    assert_int_equal(bac_integrator_advance(in, &t, 1.0, &p, &err), BAC_EINPUT);
    bac_integrator_free(in);
    assert_int_equal(bac_integrator_find("rk4"), BAC_INTEGRATOR_RK4);
    assert_int_equal(bac_integrator_find("euler"), -1);
}

/* The rate fails past t = 0.52: its status and message come back, the
 * time reached is before the failure (ab4: at most a step after), and the
 * poses are that time's. */
static void test_rate_failure(void **state)
{
    (void)state;
    const swimmer sws[2] = {SW_A, {{0}, {0}}};
    bac_err err;
    for (int m = 0; m < 4; m++)
        for (int nan = 0; nan < 2; nan++) {
            rate_ctx c = {sws, 0.52, nan};
            bac_integrator_opts o = {.method = (bac_integrator_method)m, .dt = 0.1, .tol = 1e-8};
            bac_integrator *in;
            assert_int_equal(bac_integrator_new(&o, 1, rate, &c, &in, &err), BAC_OK);
            bac_pose p = START_A;
            double t = 0.0;
            assert_int_equal(bac_integrator_advance(in, &t, 2.0, &p, &err), BAC_ENUM);
            print_message("%s, %s: stopped at t = %g: %s\n", bac_integrator_name(o.method),
                          nan ? "NaN rate" : "failing rate", t, err.msg);
            assert_non_null(strstr(err.msg, nan ? "velocity at t = " : "test rate: failed"));
            /* ab4 takes a step on the rates before it, so it may reach the
             * step after the failure's time */
            assert_true(t <= 0.52 + (m == BAC_INTEGRATOR_AB4 ? o.dt : 0.0) && t > 0.2);
            bac_pose ref;
            exact_pose(&SW_A, &START_A, t, &ref);
            assert_true(pose_error(&p, &ref) < 1e-2);
            bac_integrator_free(in);
        }
}

/* A state the rates cannot be had at is a step too long for rkck, not
 * the end: dx/dt = 1 - x from 0 approaches 1 (x = 1 - e^-t), and the rate
 * refuses x > 1, which a trial stage of a long step overshoots to. rkck
 * (tol 1e-3, a first step of 3) halves the step and goes on; the fixed
 * steps of rk4 at 3 fail. */
static bac_status approach(void *vctx, double t, const bac_pose *poses, double *vel,
                           bac_err *err)
{
    (void)t;
    int *refused = vctx;
    if (poses[0].x[0] > 1.0) {
        ++*refused;
        return bac_fail(err, BAC_ENUM, "test rate: x = %g is past 1", poses[0].x[0]);
    }
    memset(vel, 0, 6 * sizeof *vel);
    vel[0] = 1.0 - poses[0].x[0];
    return BAC_OK;
}

static void test_step_too_long(void **state)
{
    (void)state;
    bac_err err;
    for (int m = 0; m < 2; m++) {
        int refused = 0;
        bac_integrator_opts o = {.method = m ? BAC_INTEGRATOR_RKCK : BAC_INTEGRATOR_RK4,
                                 .dt = 3.0, .tol = 1e-3};
        bac_integrator *in;
        assert_int_equal(bac_integrator_new(&o, 1, approach, &refused, &in, &err), BAC_OK);
        bac_pose p = {{0, 0, 0}, {1, 0, 0, 0}};
        double t = 0.0;
        bac_status st = bac_integrator_advance(in, &t, 6.0, &p, &err);
        bac_integrator_stats s = bac_integrator_stats_of(in);
        print_message("%s from a step of 3: %s, t = %g, x = %.6f (exact %.6f), %d refused, "
                      "%ld rejected\n",
                      bac_integrator_name(o.method), st ? err.msg : "ok", t, p.x[0],
                      1.0 - exp(-t), refused, s.rejected);
        if (m) {
            assert_int_equal(st, BAC_OK);
            assert_true(refused > 0 && s.rejected >= refused);
            assert_true(fabs(p.x[0] - (1.0 - exp(-6.0))) < 1e-2);
        } else {
            assert_int_equal(st, BAC_ENUM);
        }
        bac_integrator_free(in);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_midpoint_order), cmocka_unit_test(test_rk4_order),
        cmocka_unit_test(test_ab4_order),
        cmocka_unit_test(test_rkck_tolerance), cmocka_unit_test(test_two_bodies),
        cmocka_unit_test(test_bad_options),    cmocka_unit_test(test_rate_failure),
        cmocka_unit_test(test_step_too_long),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
