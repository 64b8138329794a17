/*
 * test_anchored.c: the colony anchored above a no-slip wall (docs/model.md
 * section 10; src/kinds/anchored.c, period_held.c, the wall kernel
 * src/core/wall.c), its physics:
 *
 * - the pure sine is mirror symmetric half a period later, so it pumps
 *   nothing: found without assuming it (the whole period solved), |Q_mean|
 *   below 1e-12 of Q_amplitude (measured ~1e-16); the half-period shortcut
 *   gives the whole period's numbers (1e-12); the period says so
 *   (half_mirror, from the law: the summaries print "0 (mirror symmetry)"),
 *   for odd harmonics too (1:1:0,3:0.2:30), never for an even one;
 * - a second harmonic breaks the symmetry and pumps (measured |Q_mean| 1.55%
 *   of the amplitude at 1:1:0,2:0.3:45, alpha 0.6, N 8), and the stroke played backwards
 *   pumps the other way by as much (1e-10);
 * - at N_lambda = 0 the stroke is reciprocal and pumps nothing, to the
 *   sampling error (which falls with K);
 * - Q(t) = (1/(pi mu)) sum z_b lambda_b,x from the blob forces is the flux
 *   of the computed flow through half-planes x = X beside the colony,
 *   integrated numerically (the trapezoid rule after y = c sinh s,
 *   z = c e^t; tolerance 1e-8 of Q_amplitude, measured 1.2e-10 and
 *   9.3e-10 at two planes; the quadrature's own error at this step and
 *   extent, measured on one blob in test_wall.c, is ~1e-8);
 * - the power balance P(t) = -sum_n S_n,x dL_n/dt with the forces between
 *   cells summed from the top (1e-12 of max P, measured 2.4e-16), and rod 1
 *   in balance: the anchor's force (from the blob totals) is the contact
 *   S_1 (from the interface sums) less the rod's own load (from an
 *   instant's blob forces), 1e-12 of F_anchor_max (measured 3.7e-16);
 * - bad scenes: a flagellum above the wall, a negative gap, another
 *   kernel; the rings model at gap 0 is fine (its blobs sit inside the
 *   rod's surface, above the wall).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "model/body.h"
#include "flow/flow.h"
#include "period/instant.h"
#include "period/period.h"
#include "model/scene.h"
#include "test_util.h"

static const double PI = 3.14159265358979323846;

static bac_scene anchored(const char *waveform, double amplitude)
{
    bac_scene s;
    bac_scene_defaults(&s);
    s.wall = 1;
    s.nrods = 8;
    bac_sliding_of(&s)->amplitude = amplitude;
    s.quality = BAC_QUALITY_PREVIEW;
    bac_err err;
    if (waveform)
        assert_int_equal(bac_scene_set(&s, bac_param_find("waveform"), waveform, &err), BAC_OK);
    return s;
}

static void period(const bac_scene *s, int full, bac_period *p)
{
    bac_period_opts o;
    bac_period_opts_default(&o);
    o.full_period = full;
    bac_err err;
    if (bac_period_compute(s, &o, p, &err) != BAC_OK) {
        print_error("%s\n", err.msg);
        fail();
    }
    assert_true(p->held);
}

static void test_sine_pumps_nothing(void **state)
{
    (void)state;
    bac_scene s = anchored(NULL, 0.84);
    bac_period full, half;
    period(&s, 1, &full);
    period(&s, 0, &half);
    print_message("sine, whole period: Q_mean %.3g, Q_amplitude %.6f L_c^3/T, P %.6f\n",
                  full.Q_mean, full.Q_amplitude, full.P_swim);
    assert_int_equal(full.solves, full.samples);
    assert_int_equal(2 * half.solves, half.samples);
    assert_true(full.Q_amplitude > 1.0);
    ASSERT_ABS(full.Q_mean, 0.0, 1e-12 * full.Q_amplitude);
    /* the law declares the mirror and the body verifies it: Q_mean and
     * epsilon are reported 0 by it, whichever way the period was solved */
    assert_int_equal(full.half_mirror, 1);
    assert_int_equal(half.half_mirror, 1);
    ASSERT_REL(half.Q_amplitude, full.Q_amplitude, 1e-12);
    ASSERT_REL(half.P_swim, full.P_swim, 1e-12);
    ASSERT_REL(half.F_anchor_max, full.F_anchor_max, 1e-12);
    ASSERT_REL(half.T_anchor_max, full.T_anchor_max, 1e-12);
    ASSERT_REL(half.S_max, full.S_max, 1e-12);
    bac_period_free(&full);
    bac_period_free(&half);
}

/* Odd harmonics only (L_n(t + T/2) = -L_n(t), a wave that is not the
 * sine): the law declares the mirror, so the flag is set, and the whole
 * period solved (no shortcut assumed) pumps nothing to round-off. */
static void test_odd_harmonics_mirror(void **state)
{
    (void)state;
    bac_scene s = anchored("1:1:0,3:0.2:30", 0.6);
    bac_period full;
    period(&s, 1, &full);
    print_message("1:1:0,3:0.2:30, whole period: Q_mean %.3g of Q_amplitude %.6f\n",
                  full.Q_mean, full.Q_amplitude);
    assert_int_equal(full.half_mirror, 1);
    ASSERT_ABS(full.Q_mean, 0.0, 1e-12 * full.Q_amplitude);
    bac_period_free(&full);
}

static void test_harmonic_pumps_and_reverses(void **state)
{
    (void)state;
    bac_scene fwd = anchored("1:1:0,2:0.3:45", 0.6);
    bac_scene rev = anchored("1:-1:0,2:-0.3:-45", 0.6);
    rev.nlambda = -fwd.nlambda;
    bac_period a, b;
    period(&fwd, 0, &a);
    period(&rev, 0, &b);
    print_message("1:1:0,2:0.3:45: Q_mean %.10f (%.2f%% of the amplitude %.6f), epsilon %.3g; "
                  "reversed %.10f\n",
                  a.Q_mean, 100 * fabs(a.Q_mean) / a.Q_amplitude, a.Q_amplitude, a.epsilon,
                  b.Q_mean);
    assert_true(fabs(a.Q_mean) > 1e-2 * a.Q_amplitude);
    assert_int_equal(a.half_mirror, 0); /* an even harmonic: no mirror, nothing 0 by it */
    assert_int_equal(b.half_mirror, 0);
    ASSERT_REL(b.Q_mean, -a.Q_mean, 1e-10);
    ASSERT_REL(b.P_swim, a.P_swim, 1e-10);
    ASSERT_REL(a.epsilon, a.Q_mean * a.Q_mean / a.P_swim, 1e-15);
    bac_period_free(&a);
    bac_period_free(&b);
}

/* N_lambda = 0: every interface slides in phase, the shape is one number
 * going back and forth, a reciprocal stroke: Q_mean = 0 whatever the
 * waveform (the scallop theorem). The number computed is the sampling
 * error, measured 2.5e-5 (K 32), 5.4e-7 (64), 3.6e-8 (128), 2.2e-8 (256)
 * of the amplitude at N 8, preview; asserted below 1e-7 at K 256 and
 * 1e-2 of K 32's. */
static void test_reciprocal_pumps_nothing(void **state)
{
    (void)state;
    double q[2], amp = 0.0;
    const int K[2] = {32, 256};
    for (int i = 0; i < 2; i++) {
        bac_scene s = anchored("1:1:0,2:0.3:45", 0.6);
        s.nlambda = 0.0;
        s.samples = K[i];
        bac_period p;
        period(&s, 0, &p);
        q[i] = p.Q_mean;
        amp = p.Q_amplitude;
        bac_period_free(&p);
    }
    print_message("N_lambda 0: Q_mean %.3g (K 32), %.3g (K 256) of Q_amplitude %.4f\n",
                  q[0] / amp, q[1] / amp, amp);
    ASSERT_ABS(q[1], 0.0, 1e-7 * amp);
    assert_true(fabs(q[1]) < 1e-2 * fabs(q[0]));
}

/* Flux of u_x through x = X (all y, z > 0): trapezoid rule in s, t with
 * y = c sinh s, z = c e^t (test_wall.c measured the extent and step). */
static double flux(const bac_instant *in, double X, double c)
{
    const double h = 0.2, S = 20.0;
    int n = (int)ceil(S / h), m = 2 * n + 1;
    double *pts = malloc(3 * (size_t)m * sizeof *pts), *u = malloc(3 * (size_t)m * sizeof *u);
    assert_non_null(pts);
    assert_non_null(u);
    double q = 0.0;
    for (int i = -n; i <= n; i++) {
        double y = c * sinh(i * h), wy = c * cosh(i * h);
        for (int j = -n; j <= n; j++) {
            double *x = pts + 3 * (j + n);
            x[0] = X;
            x[1] = y;
            x[2] = c * exp(j * h);
        }
        bac_flow_velocity(in->kernel, (size_t)in->nblobs, in->pos, in->lambda, in->blob_radius,
                          1.0, (size_t)m, pts, u);
        for (int j = 0; j < m; j++)
            q += u[3 * j] * wy * pts[3 * j + 2];
    }
    free(pts);
    free(u);
    return q * h * h;
}

static void test_q_is_the_flux(void **state)
{
    (void)state;
    bac_scene s = anchored("1:1:0,2:0.3:45", 0.6);
    bac_period p;
    period(&s, 0, &p);
    const int k = 5; /* a sample: Q[k] is the period's */
    bac_instant in;
    bac_err err;
    assert_int_equal(bac_instant_at(&s, &p, (double)k / p.samples, &in, &err), BAC_OK);
    assert_non_null(in.kernel);
    double q = 0.0, xmax = -INFINITY, xmin = INFINITY;
    for (int b = 0; b < in.nblobs; b++) {
        q += in.pos[3 * b + 2] * in.lambda[3 * b] / PI;
        xmax = fmax(xmax, in.pos[3 * b]);
        xmin = fmin(xmin, in.pos[3 * b]);
    }
    ASSERT_REL(q, p.Q[k], 1e-12); /* the instant's solve is the period's */
    double planes[2] = {xmax + 0.5, xmin - 1.0};
    for (int i = 0; i < 2; i++) {
        double f = flux(&in, planes[i], 0.5);
        print_message("Q(t_%d) %.10f, flux through x = %.3f: %.10f (%.1e of Q_amplitude)\n", k,
                      p.Q[k], planes[i], f, fabs(f - p.Q[k]) / p.Q_amplitude);
        ASSERT_ABS(f, p.Q[k], 1e-8 * p.Q_amplitude);
    }
    bac_instant_free(&in);
    bac_period_free(&p);
}

static void test_power_balance_and_anchor(void **state)
{
    (void)state;
    bac_scene s = anchored("1:1:0,2:0.3:45", 0.6);
    bac_period p;
    period(&s, 0, &p);
    bac_body body;
    bac_err err;
    assert_int_equal(bac_body_init(&body, &s, &err), BAC_OK);
    const int N = s.nrods, I = N - 1, K = p.samples;
    const double L = p.length;
    double pmax = 0.0, worst = 0.0;
    for (int k = 0; k < K; k++)
        pmax = fmax(pmax, fabs(p.P[k]));
    for (int k = 0; k < K; k++) {
        double v[1000], bal = 0.0;
        bac_body_rods(&body, (double)k / K, NULL, v);
        for (int n = 0; n < I; n++) /* dL_n/dt = v_{n+1} - v_n, h/T -> L_c/T */
            bal -= p.S_x[(size_t)k * I + n] * (v[n + 1] - v[n]) / L;
        worst = fmax(worst, fabs(bal - p.P[k]));
    }
    print_message("power balance: worst |P + sum S dL/dt| %.2e of max P %.4f\n", worst / pmax,
                  pmax);
    ASSERT_ABS(worst, 0.0, 1e-12 * pmax);
    /* the anchor: rod 1 in balance, the fluid's force on it (-F_1, from an
     * instant's blob forces), the contact S_1 from the rods above (the
     * interface sums) and the anchor's (the blob totals), three paths */
    const int nb = body.layout.blobs_per_rod;
    double aworst = 0.0;
    for (int k = 0; k < K; k += 7) {
        bac_instant in;
        assert_int_equal(bac_instant_at(&s, &p, (double)k / K, &in, &err), BAC_OK);
        double f1x = 0.0, f1z = 0.0;
        for (int b = 0; b < nb; b++) {
            f1x += in.lambda[3 * b];
            f1z += in.lambda[3 * b + 2];
        }
        double ax = -f1x + p.S_x[(size_t)k * I], az = -f1z + p.S_z[(size_t)k * I];
        aworst = fmax(aworst, hypot(ax - p.F_anchor_x[k], az - p.F_anchor_z[k]));
        bac_instant_free(&in);
    }
    print_message("anchor = S_1 - F_1: worst %.2e of F_anchor_max %.4f\n",
                  aworst / p.F_anchor_max, p.F_anchor_max);
    ASSERT_ABS(aworst, 0.0, 1e-12 * p.F_anchor_max);
    bac_body_free(&body);
    bac_period_free(&p);
}

static void test_bad_scenes(void **state)
{
    (void)state;
    bac_err err;
    bac_scene s = anchored(NULL, 0.84);
    assert_int_equal(bac_scene_set(&s, bac_param_find("rod-model"), "rings", &err), BAC_OK);
    bac_body body;
    /* the rings sit inside the rod's surface: above the wall even at gap 0 */
    assert_int_equal(bac_body_init(&body, &s, &err), BAC_OK);
    double *pos = malloc(3 * (size_t)bac_body_blobs(&body) * sizeof *pos), low = INFINITY;
    assert_non_null(pos);
    bac_body_shape(&body, 0.3, pos, NULL);
    for (int b = 0; b < bac_body_blobs(&body); b++)
        low = fmin(low, pos[3 * b + 2]);
    print_message("rings at gap 0: lowest blob centre %.4f h above the wall\n", low);
    assert_true(low > 0.0);
    free(pos);
    bac_body_free(&body);
    /* a negative gap would put rod 1 into the wall */
    assert_int_equal(bac_scene_set(&s, bac_param_find("wall-gap"), "-0.1", &err), BAC_EINPUT);
    bac_scene f = anchored(NULL, 0.84);
    assert_int_equal(bac_scene_set(&f, bac_param_find("body"), "flagellum", &err), BAC_OK);
    assert_int_equal(bac_body_init(&body, &f, &err), BAC_EINPUT);
    bac_scene w = anchored(NULL, 0.84);
    bac_period_opts o;
    bac_period_opts_default(&o);
    o.kernel = bac_mobility_find("rpy");
    bac_period p;
    assert_int_equal(bac_period_compute(&w, &o, &p, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "wall kernel"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sine_pumps_nothing),
        cmocka_unit_test(test_odd_harmonics_mirror),
        cmocka_unit_test(test_harmonic_pumps_and_reverses),
        cmocka_unit_test(test_reciprocal_pumps_nothing),
        cmocka_unit_test(test_q_is_the_flux),
        cmocka_unit_test(test_power_balance_and_anchor),
        cmocka_unit_test(test_bad_scenes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
