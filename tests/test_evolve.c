/*
 * test_evolve.c: a scene integrated in time (src/evolve/evolve.h) against
 * the period analysis.
 *
 * One free colony in free space: P periods of evolve must be the period
 * analysis (`bacillaria run`'s numbers) composed P times: after period p
 * the centre is sum_{k<p} R(k dtheta) d and the orientation p dtheta
 * about y, d the centre's displacement over the first period and dtheta
 * the turn per period (bac_instant_com, bac_period.dtheta). The colonies:
 * a straight swimmer (the default law, mirror-symmetric: dtheta = 0) and
 * a turning one (waveform 1:1:0,2:0.3:45). Measured here: the error at K
 * and 2K steps a period and its order, for rk4 and midpoint, and rkck's
 * error at its tolerance; the motion stays in the plane y = 0.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "evolve/evolve.h"
#include "period/instant.h"
#include "period/period.h"

static void set(bac_scene *s, const char *name, const char *text)
{
    bac_err err;
    assert_int_equal(bac_scene_set(s, bac_param_find(name), text, &err), BAC_OK);
}

static void colony(bac_scene *s, int turning)
{
    bac_scene_defaults(s);
    set(s, "nrods", "6");
    set(s, "quality", "preview");
    set(s, "nlambda", "0.6");
    if (turning) {
        set(s, "amplitude", "0.6");
        set(s, "waveform", "1:1:0,2:0.3:45");
    }
}

/* The pose after P periods, from the period analysis. */
static void composed(const bac_period *p, int P, bac_pose *out)
{
    double dx, dz;
    bac_instant_com(p, 1.0, &dx, &dz);
    memset(out, 0, sizeof *out);
    for (int k = 0; k < P; k++) {
        double c = cos(k * p->dtheta), s = sin(k * p->dtheta);
        out->x[0] += c * dx + s * dz;
        out->x[2] += -s * dx + c * dz;
    }
    out->q[0] = cos(0.5 * P * p->dtheta);
    out->q[2] = sin(0.5 * P * p->dtheta);
}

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

/* Evolve P periods at K steps a period; the error of the last pose. */
static double evolve_error(const bac_scene *s, const bac_period *p, bac_integrator_method m,
                           int K, int P, bac_evolve_result *keep)
{
    bac_evolve_body b = {.scene = *s, .start = {{0, 0, 0}, {1, 0, 0, 0}}};
    bac_evolve_opts o;
    bac_evolve_opts_default(&o);
    o.method = m;
    o.steps = K;
    o.periods = P;
    o.tol = 1e-9;
    bac_evolve_result r;
    bac_err err;
    assert_int_equal(bac_evolve_run(&b, 1, &o, &r, &err), BAC_OK);
    assert_int_equal(r.nrows, (size_t)(K * P + 1));
    assert_true(r.t[r.nrows - 1] == P);
    bac_pose want;
    composed(p, P, &want);
    const bac_pose *last = &r.pose[r.nrows - 1];
    for (size_t i = 0; i < r.nrows; i++) /* in the plane */
        assert_true(r.pose[i].x[1] == 0.0 && r.pose[i].q[1] == 0.0 && r.pose[i].q[3] == 0.0);
    assert_true(r.planar);
    double e = pose_error(last, &want);
    if (keep)
        *keep = r;
    else
        bac_evolve_result_free(&r);
    return e;
}

static void check_against_period(int turning)
{
    bac_scene s;
    colony(&s, turning);
    bac_period_opts po;
    bac_period_opts_default(&po);
    bac_period p, half;
    bac_err err;
    /* the reference at 512 samples a period, where its own error (the
     * spectral integral of the samples) is far under the integrators':
     * measured against 256 samples below */
    bac_scene fine = s, coarse = s;
    set(&fine, "samples", "4096");
    set(&coarse, "samples", "2048");
    assert_int_equal(bac_period_compute(&fine, &po, &p, &err), BAC_OK);
    assert_int_equal(bac_period_compute(&coarse, &po, &half, &err), BAC_OK);
    bac_pose a, b;
    composed(&p, 3, &a);
    composed(&half, 3, &b);
    print_message("  the reference's own error (4096 against 2048 samples): %.1e\n",
                  pose_error(&a, &b));
    bac_period_free(&half);
    double d[2];
    bac_instant_com(&p, 1.0, &d[0], &d[1]);
    print_message("%s colony: a period moves it (%.6f, %.6f) L_c, turns it %.6f rad\n",
                  turning ? "turning" : "straight", d[0], d[1], p.dtheta);
    assert_true(turning ? fabs(p.dtheta) > 1e-2 : p.dtheta == 0.0);
    const int P = 3;
    double e[2];
    for (int i = 0; i < 2; i++) {
        int K = 384 << i;
        e[i] = evolve_error(&s, &p, BAC_INTEGRATOR_RK4, K, P, NULL);
        print_message("  rk4, %d steps a period, %d periods: %.3e from the composed period\n",
                      K, P, e[i]);
    }
    print_message("  rk4 order %.2f\n", log2(e[0] / e[1]));
    assert_true(fabs(log2(e[0] / e[1]) - 4.0) < 0.7);
    double m[2];
    for (int i = 0; i < 2; i++)
        m[i] = evolve_error(&s, &p, BAC_INTEGRATOR_MIDPOINT, 384 << i, P, NULL);
    print_message("  midpoint, 384 and 768 steps: %.3e, %.3e, order %.2f\n", m[0], m[1],
                  log2(m[0] / m[1]));
    assert_true(fabs(log2(m[0] / m[1]) - 2.0) < 0.2);
    bac_evolve_result r;
    double ck = evolve_error(&s, &p, BAC_INTEGRATOR_RKCK, 24, P, &r);
    print_message("  rkck tol 1e-9: %.3e in %ld steps (%ld rate calls)\n", ck, r.stats.steps,
                  r.stats.rates);
    assert_true(ck < 1e-7);
    bac_evolve_result_free(&r);
    bac_period_free(&p);
}

static void test_straight_colony(void **state)
{
    (void)state;
    check_against_period(0);
}

static void test_turning_colony(void **state)
{
    (void)state;
    check_against_period(1);
}

static void test_refused(void **state)
{
    (void)state;
    bac_scene s;
    colony(&s, 0);
    bac_evolve_body b[2] = {{.scene = s, .start = {{0, 0, 0}, {1, 0, 0, 0}}},
                            {.scene = s, .start = {{0, 0, 5}, {1, 0, 0, 0}}}};
    bac_evolve_opts o;
    bac_evolve_opts_default(&o);
    bac_evolve_result r;
    bac_err err;
    assert_int_equal(bac_evolve_run(b, 2, &o, &r, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "2 bodies: several bodies need the coupled"));
    o.steps = 1;
    assert_int_equal(bac_evolve_run(b, 1, &o, &r, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "steps must be in [2, 100000], got 1"));
    bac_evolve_opts_default(&o);
    b[0].start.q[0] = 0.0;
    assert_int_equal(bac_evolve_run(b, 1, &o, &r, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "not a rotation"));
    b[0].start.q[0] = 1.0;
    set(&b[0].scene, "wall", "on");
    assert_int_equal(bac_evolve_run(b, 1, &o, &r, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "the wall needs the coupled lab-frame solve"));
    bac_evolve_result_free(&r);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_straight_colony),
        cmocka_unit_test(test_turning_colony),
        cmocka_unit_test(test_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
