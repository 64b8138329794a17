/*
 * test_instant.c: the colony at any instant (src/period/instant.c).
 *
 * - at a sample time the interpolated orientation and centre of mass are
 *   the period's own (1e-12), and one period later the colony is where the
 *   mean velocity took it (com(T) = U_bar T, theta(T) = theta(0));
 * - the lab-frame blob forces are force free and the rods average to the
 *   centre of mass (1e-12);
 * - the lab-frame rigid velocity is the period's sample velocity rotated;
 * - the sliding laws' symmetric instants (sliding.h) are where the rods
 *   are mirror and centrally symmetric, for the sine and the tapered law.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>

#include "test_util.h"

#include "model/body.h"
#include "period/instant.h"

static void test_instant(void **state)
{
    (void)state;
    bac_scene s;
    bac_scene_defaults(&s);
    s.nrods = 5;
    bac_rods_of(&s)->aspect = 4.0;
    s.nlambda = 0.4;
    s.samples = 24;
    bac_period p;
    bac_err err;
    bac_period_opts o;
    bac_period_opts_default(&o);
    o.full_period = 1;
    assert_int_equal(bac_period_compute(&s, &o, &p, &err), BAC_OK);
    for (int k = 0; k < 24; k += 5) {
        bac_instant in;
        assert_int_equal(bac_instant_at(&s, &p, p.t[k], &in, &err), BAC_OK);
        ASSERT_ABS(in.theta, p.theta[k], 1e-12);
        ASSERT_ABS(in.com_x, p.com_x[k], 1e-12);
        ASSERT_ABS(in.com_z, p.com_z[k], 1e-12);
        ASSERT_ABS(in.Omega, p.Omega[k], 1e-10 * p.Omega_max);
        double F[2] = {0, 0}, scale = 0, mx = 0, mz = 0;
        for (int b = 0; b < in.nblobs; b++) {
            F[0] += in.lambda[3 * b];
            F[1] += in.lambda[3 * b + 2];
            scale += hypot(in.lambda[3 * b], in.lambda[3 * b + 2]);
        }
        ASSERT_ABS(F[0] / scale, 0.0, 1e-12);
        ASSERT_ABS(F[1] / scale, 0.0, 1e-12);
        for (int n = 0; n < in.nrods; n++) {
            mx += in.rod_x[n] / in.nrods;
            mz += in.rod_z[n] / in.nrods;
        }
        ASSERT_ABS(mx, in.com_x, 1e-12);
        ASSERT_ABS(mz, in.com_z, 1e-12);
        /* lab velocity = R(theta) U' */
        double c = cos(in.theta), sn = sin(in.theta);
        ASSERT_ABS(in.U[0], c * p.Ux[k] + sn * p.Uz[k], 1e-10);
        ASSERT_ABS(in.U[1], -sn * p.Ux[k] + c * p.Uz[k], 1e-10);
        bac_instant_free(&in);
    }
    /* one period on: displaced by U_bar T, same orientation */
    double x0, z0, x1, z1;
    bac_instant_com(&p, 0.3, &x0, &z0);
    bac_instant_com(&p, 1.3, &x1, &z1);
    ASSERT_REL(hypot(x1 - x0, z1 - z0), fabs(p.U_swim), 1e-10);
    bac_period_free(&p);
}

/* The instants the chronophotograph marks: at t_m the rods are symmetric
 * about the colony's mid-plane (x'_n = x'_{N+1-n}), at t_c about its centre
 * (x'_n = -x'_{N+1-n}). Measured residuals 1e-14 h; bound 1e-12. */
static void test_symmetric_instants(void **state)
{
    (void)state;
    const double X[3] = {0.2, 0.7, 1.3};
    for (int i = 0; i < 6; i++) {
        bac_scene s;
        bac_scene_defaults(&s);
        s.nlambda = X[i % 3];
        bac_body c;
        bac_err err;
        assert_int_equal(bac_scene_set(&s, bac_param_find("sliding-law"),
                                       i < 3 ? "wave" : "tapered", &err),
                         BAC_OK);
        assert_int_equal(bac_body_init(&c, &s, &err), BAC_OK);
        double tm[2], tc[2], x[16];
        assert_int_equal(bac_sliding_symmetric_instants(&c.law, tm, tc), 1);
        for (int k = 0; k < 2; k++) {
            bac_body_rods(&c, tm[k], x, NULL);
            for (int n = 0; n < 16; n++)
                ASSERT_ABS(x[n], x[15 - n], 1e-12);
            bac_body_rods(&c, tc[k], x, NULL);
            for (int n = 0; n < 16; n++)
                ASSERT_ABS(x[n], -x[15 - n], 1e-12);
        }
    }
}

/* A colony that turns (an even harmonic, docs/model.md section 9): at the
 * samples the instant is the period's own; one period later it has turned
 * by dtheta and moved by d = com(T), two periods later by d + R(dtheta) d,
 * and its blobs are those of one period before, turned and moved (1e-10:
 * the same solve, rotated). */
static void test_turning(void **state)
{
    (void)state;
    bac_scene s;
    bac_scene_defaults(&s);
    s.nrods = 8;
    bac_sliding_of(&s)->amplitude = 0.6;
    s.quality = BAC_QUALITY_PREVIEW;
    bac_err err;
    assert_int_equal(bac_scene_set(&s, bac_param_find("waveform"), "1:1:0,2:0.3:45", &err),
                     BAC_OK);
    bac_period p;
    assert_int_equal(bac_period_compute(&s, NULL, &p, &err), BAC_OK);
    assert_true(fabs(p.dtheta) > 1e-3);
    for (int k = 0; k < p.samples; k += 5) {
        double x, z;
        bac_instant_com(&p, p.t[k], &x, &z);
        ASSERT_ABS(x, p.com_x[k], 1e-12);
        ASSERT_ABS(z, p.com_z[k], 1e-12);
    }
    const double d[2] = {p.U_swim * p.e_z[0] + p.U_x * p.e_z[1],
                         p.U_swim * p.e_z[1] - p.U_x * p.e_z[0]};
    double x1, z1, x2, z2, c = cos(p.dtheta), sn = sin(p.dtheta);
    bac_instant_com(&p, 1.0, &x1, &z1);
    bac_instant_com(&p, 2.0, &x2, &z2);
    ASSERT_ABS(x1, d[0], 1e-12);
    ASSERT_ABS(z1, d[1], 1e-12);
    ASSERT_ABS(x2, d[0] + c * d[0] + sn * d[1], 1e-12);
    ASSERT_ABS(z2, d[1] - sn * d[0] + c * d[1], 1e-12);
    bac_instant a, b;
    assert_int_equal(bac_instant_at(&s, &p, 0.37, &a, &err), BAC_OK);
    assert_int_equal(bac_instant_at(&s, &p, 1.37, &b, &err), BAC_OK);
    ASSERT_ABS(b.theta, a.theta + p.dtheta, 1e-12);
    for (int i = 0; i < a.nblobs; i++) {
        double ax = a.pos[3 * i], az = a.pos[3 * i + 2];
        ASSERT_ABS(b.pos[3 * i], d[0] + c * ax + sn * az, 1e-10);
        ASSERT_ABS(b.pos[3 * i + 2], d[1] - sn * ax + c * az, 1e-10);
    }
    bac_instant_free(&a);
    bac_instant_free(&b);
    bac_period_free(&p);
}

/* The centre of mass at many times, the interpolant prepared once (issue
 * 21, item 2: path.csv took 47 s for 2000 samples, each point recomputing
 * the O(K^2) coefficients): the same values as one at a time, to the bit,
 * straight and turning, and bac_trig_eval as bac_trig_interp. */
static void test_com_path_same_bits(void **state)
{
    (void)state;
    const char *waves[2] = {"1:1:0", "1:1:0,2:0.3:45"};
    for (int w = 0; w < 2; w++) {
        bac_scene s;
        bac_scene_defaults(&s);
        s.nrods = 8;
        bac_sliding_of(&s)->amplitude = 0.6;
        s.quality = BAC_QUALITY_PREVIEW;
        bac_err err;
        assert_int_equal(bac_scene_set(&s, bac_param_find("waveform"), waves[w], &err), BAC_OK);
        bac_period p;
        assert_int_equal(bac_period_compute(&s, NULL, &p, &err), BAC_OK);
        assert_true(w == 0 ? p.dtheta == 0.0 : fabs(p.dtheta) > 1e-3);
        enum { NT = 97 };
        double t[NT], x[NT], z[NT];
        for (int i = 0; i < NT; i++)
            t[i] = -0.5 + 3.7 * i / (NT - 1.0);
        assert_int_equal(bac_instant_com_path(&p, NT, t, x, z, &err), BAC_OK);
        for (int i = 0; i < NT; i++) {
            double x1, z1;
            bac_instant_com(&p, t[i], &x1, &z1);
            assert_true(x1 == x[i] && z1 == z[i]);
        }
        bac_trig tr;
        assert_int_equal(bac_trig_prepare(&tr, p.samples, p.theta, &err), BAC_OK);
        for (int i = 0; i < NT; i++)
            assert_true(bac_trig_eval(&tr, t[i]) == bac_trig_interp(p.samples, p.theta, t[i]));
        bac_trig_free(&tr);
        bac_period_free(&p);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_instant),
                                       cmocka_unit_test(test_symmetric_instants),
                                       cmocka_unit_test(test_turning),
                                       cmocka_unit_test(test_com_path_same_bits)};
    return cmocka_run_group_tests_name("instant", tests, NULL, NULL);
}
