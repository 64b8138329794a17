/*
 * test_period.c: physical laws of the period analysis (src/period/period.c).
 *
 * - a reciprocal stroke (N_lambda = 0, or any stroke of two rods) does not
 *   swim: U_swim = 0 to 1e-10 relative to the velocity scale;
 * - the half-period shortcut equals the full period (1e-12);
 * - the planar path equals the 3D path over a period (1e-10);
 * - U_swim = U1_swim + U2_swim with U2 from M_UOmega Omega, independently
 *   computed (1e-10);
 * - U_x and the mean of Omega vanish (full period, no symmetry imposed);
 * - U_swim converges as the samples grow: measured exponentially, see
 *   test_samples_convergence;
 * - the spectral integrator and the interpolant maximum on known functions;
 * - amplitude 0: no stroke, nothing moves.
 * Scenes are small (6 rods, L_r/h = 4) to keep the suite fast.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "test_util.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "period/period.h"

static const double PI = 3.14159265358979323846;

static bac_scene small_scene(double nlambda, int samples)
{
    bac_scene s;
    bac_scene_defaults(&s);
    s.nrods = 6;
    bac_rods_of(&s)->aspect = 4.0;
    s.nlambda = nlambda;
    s.samples = samples;
    return s;
}

static void compute(const bac_scene *s, int full, bac_path path, bac_period *p)
{
    bac_period_opts o;
    bac_period_opts_default(&o);
    o.full_period = full;
    o.path = path;
    bac_err err;
    bac_status st = bac_period_compute(s, &o, p, &err);
    if (st) {
        print_error("%s\n", err.msg);
        fail();
    }
}

static double vmax(const bac_period *p)
{
    double m = 0.0;
    for (int k = 0; k < p->samples; k++)
        m = fmax(m, hypot(p->Ux[k], p->Uz[k]));
    return m;
}

/* N_lambda = 0: every pair slides in phase, a reciprocal stroke. The shape
 * is then centrally symmetric at every instant, so U'(t) itself vanishes and
 * the colony only rocks (Omega != 0); over a period it goes nowhere. The
 * scale is the rocking: Omega_max times the colony length (1 L_c). */
static void test_reciprocal_does_not_swim(void **state)
{
    (void)state;
    bac_scene s = small_scene(0.0, 32);
    bac_period p;
    compute(&s, 1, BAC_PATH_AUTO, &p);
    double v = p.Omega_max;
    assert_true(v > 1e-2); /* it does move within the period */
    ASSERT_ABS(p.U_swim, 0.0, 1e-10 * v);
    ASSERT_ABS(p.U1_swim, 0.0, 1e-10 * v);
    ASSERT_ABS(p.U2_swim, 0.0, 1e-10 * v);
    ASSERT_ABS(p.com_x[p.samples / 3], 0.0, 1e-10); /* never leaves */
    ASSERT_ABS(p.com_z[p.samples / 3], 0.0, 1e-10);
    bac_period_free(&p);
}

/* Two rods have one shape degree of freedom, L_1(t): every stroke is
 * reciprocal (the scallop theorem), whatever N_lambda says. */
static void test_two_rods_do_not_swim(void **state)
{
    (void)state;
    bac_scene s = small_scene(0.7, 24);
    s.nrods = 2;
    bac_period p;
    compute(&s, 1, BAC_PATH_AUTO, &p);
    double v = p.Omega_max + vmax(&p);
    assert_true(v > 1e-2);
    ASSERT_ABS(p.U_swim, 0.0, 1e-10 * v);
    ASSERT_ABS(p.U_x, 0.0, 1e-10 * v);
    bac_period_free(&p);
}

static void test_half_equals_full(void **state)
{
    (void)state;
    bac_scene s = small_scene(0.37, 24);
    bac_period h, f;
    compute(&s, 0, BAC_PATH_AUTO, &h);
    compute(&s, 1, BAC_PATH_AUTO, &f);
    assert_int_equal(h.solves, 12);
    assert_int_equal(f.solves, 24);
    double v = vmax(&f);
    ASSERT_ABS(h.U_swim, f.U_swim, 1e-12 * v);
    ASSERT_ABS(h.U1_swim, f.U1_swim, 1e-12 * v);
    ASSERT_ABS(h.eta, f.eta, 1e-12 * fabs(f.eta));
    ASSERT_ABS(h.Omega_max, f.Omega_max, 1e-12 * f.Omega_max);
    for (int k = 0; k < 24; k++) {
        ASSERT_ABS(h.Ux[k], f.Ux[k], 1e-12 * v);
        ASSERT_ABS(h.Uz[k], f.Uz[k], 1e-12 * v);
        ASSERT_ABS(h.Omega[k], f.Omega[k], 1e-12 * f.Omega_max);
        ASSERT_ABS(h.U1x[k], f.U1x[k], 1e-12 * v);
        ASSERT_ABS(h.MUOx[k], f.MUOx[k], 1e-12);
        ASSERT_ABS(h.MUOz[k], f.MUOz[k], 1e-12);
        ASSERT_ABS(h.P[k], f.P[k], 1e-12 * f.P_swim);
        ASSERT_ABS(h.theta[k], f.theta[k], 1e-12);
    }
    bac_period_free(&h);
    bac_period_free(&f);
}

/* The rings model (blobs on the surface, out of the plane): the 3D path is
 * taken, and the mirror symmetry the half-period shortcut relies on holds
 * for it too. */
static void test_rings_half_equals_full(void **state)
{
    (void)state;
    bac_scene s = small_scene(0.4, 16);
    s.nrods = 4;
    bac_rods_of(&s)->aspect = 3.0;
    bac_rods_of(&s)->rod_model = BAC_ROD_RINGS;
    bac_period h, f;
    compute(&s, 0, BAC_PATH_AUTO, &h);
    compute(&s, 1, BAC_PATH_AUTO, &f);
    assert_int_equal(h.planar, 0);
    assert_int_equal(h.unknowns, 3 * h.blobs);
    double v = vmax(&f) + f.Omega_max;
    ASSERT_ABS(h.U_swim, f.U_swim, 1e-12 * v);
    ASSERT_ABS(h.eta, f.eta, 1e-10 * fabs(f.eta));
    ASSERT_ABS(h.Omega_max, f.Omega_max, 1e-12 * f.Omega_max);
    ASSERT_ABS(f.U_x, 0.0, 1e-10 * v);
    bac_period_free(&h);
    bac_period_free(&f);
}

/* Dense Cholesky and matrix-free CG give the same period to the CG
 * tolerance. Measured relative differences, U_swim / eta: line (6 rods,
 * L_r/h = 4) 2.6e-7 / 5.2e-7 at tol 1e-8, 4.0e-11 / 8.5e-11 at 1e-10;
 * rings (3 rods, L_r/h = 2.5) 1.6e-8 / 3.1e-8 and 4.5e-10 / 8.9e-10. The
 * bounds are the larger of each pair times 3. */
static void test_dense_equals_iterative(void **state)
{
    (void)state;
    for (int rings = 0; rings <= 1; rings++) {
        bac_scene s = small_scene(0.5, 12);
        if (rings) {
            s.nrods = 3;
            bac_rods_of(&s)->aspect = 2.5;
            bac_rods_of(&s)->rod_model = BAC_ROD_RINGS;
        }
        bac_period d;
        compute(&s, 0, BAC_PATH_AUTO, &d);
        const double tols[2] = {1e-8, 1e-10}, bound[2] = {8e-7, 1.4e-9},
                     bound_eta[2] = {1.6e-6, 2.7e-9};
        for (int k = 0; k < 2; k++) {
            bac_period_opts o;
            bac_period_opts_default(&o);
            o.solver = BAC_SOLVER_ITERATIVE;
            o.tol = tols[k];
            bac_period it;
            bac_err err;
            assert_int_equal(bac_period_compute(&s, &o, &it, &err), BAC_OK);
            assert_int_equal(it.method, BAC_METHOD_ITERATIVE);
            assert_true(it.iterations_max > 0);
            double rel = fabs(it.U_swim - d.U_swim) / fabs(d.U_swim);
            print_message("%s, tol %.0e: |dU_swim|/|U_swim| = %.2e, %.1f iterations\n",
                          rings ? "rings" : "line", tols[k], rel, it.iterations_mean);
            assert_true(rel < bound[k]);
            ASSERT_ABS(it.eta, d.eta, bound_eta[k] * d.eta);
            bac_period_free(&it);
        }
        assert_int_equal(d.method, BAC_METHOD_DENSE);
        bac_period_free(&d);
    }
}

static void test_planar_equals_3d_period(void **state)
{
    (void)state;
    bac_scene s = small_scene(0.6, 8);
    bac_period a, b;
    compute(&s, 0, BAC_PATH_AUTO, &a);
    compute(&s, 0, BAC_PATH_3D, &b);
    assert_int_equal(a.planar, 1);
    assert_int_equal(b.planar, 0);
    double v = vmax(&a);
    ASSERT_ABS(a.U_swim, b.U_swim, 1e-10 * v);
    ASSERT_ABS(a.U2_swim, b.U2_swim, 1e-10 * v);
    ASSERT_ABS(a.eta, b.eta, 1e-10 * a.eta);
    ASSERT_ABS(a.Omega_max, b.Omega_max, 1e-10 * a.Omega_max);
    bac_period_free(&a);
    bac_period_free(&b);
}

static void test_superposition_and_symmetry(void **state)
{
    (void)state;
    const double nl[3] = {0.2, 0.8, 1.7};
    for (int i = 0; i < 3; i++) {
        bac_scene s = small_scene(nl[i], 20);
        bac_period p;
        compute(&s, 1, BAC_PATH_AUTO, &p); /* no symmetry imposed */
        double v = vmax(&p);
        ASSERT_ABS(p.U1_swim + p.U2_swim, p.U_swim, 1e-10 * v);
        ASSERT_ABS(p.U_x, 0.0, 1e-10 * v);
        double mean = 0.0;
        for (int k = 0; k < p.samples; k++)
            mean += p.Omega[k] / p.samples;
        ASSERT_ABS(mean, 0.0, 1e-10 * p.Omega_max);
        /* per sample: U' = U1' + M_UOmega Omega */
        for (int k = 0; k < p.samples; k++) {
            ASSERT_ABS(p.U1x[k] + p.MUOx[k] * p.Omega[k], p.Ux[k], 1e-10 * v);
            ASSERT_ABS(p.U1z[k] + p.MUOz[k] * p.Omega[k], p.Uz[k], 1e-10 * v);
        }
        assert_true(p.eta > 0.0 && p.eta < 1.0);
        assert_true(p.P_pull > 0.0 && p.P_swim > p.P_pull);
        bac_period_free(&p);
    }
}

/* Measured (6 rods, L_r/h = 4, N_lambda = 0.2, calibrated layout): the
 * relative error of U_swim against K = 256 falls exponentially while the
 * samples resolve the stroke, K = 16: 2.5e-3, 32: 1.8e-4, 48: 8.8e-6, then
 * algebraically, 64: 4.4e-6 (about K^-3). The tail is the RPY kernel: it is
 * C^1 but not C^2 at r = 2a, and blobs of neighbouring rods (a > h/2) cross
 * that distance as they slide, so the time series have jumps in their
 * second derivative. Bounds: the measurements with a factor 3 of margin. */
static void test_samples_convergence(void **state)
{
    (void)state;
    bac_scene s = small_scene(0.2, 256);
    bac_period ref;
    compute(&s, 0, BAC_PATH_AUTO, &ref);
    const int Ks[4] = {16, 32, 48, 64};
    double errs[4];
    for (int i = 0; i < 4; i++) {
        s.samples = Ks[i];
        bac_period p;
        compute(&s, 0, BAC_PATH_AUTO, &p);
        errs[i] = fabs(p.U_swim - ref.U_swim) / fabs(ref.U_swim);
        print_message("samples %3d: |dU_swim|/|U_swim| = %.2e\n", Ks[i], errs[i]);
        bac_period_free(&p);
    }
    for (int i = 1; i < 3; i++)
        assert_true(errs[i] < 0.1 * errs[i - 1]);
    assert_true(errs[3] < errs[2]);
    assert_true(errs[2] < 2.7e-5 && errs[3] < 1.4e-5);
    bac_period_free(&ref);
}

static void test_spectral_integrate(void **state)
{
    (void)state;
    int K = 16;
    double f[16], F[16];
    for (int k = 0; k < K; k++) {
        double t = (double)k / K;
        f[k] = 0.5 + cos(2 * PI * t) - 2.0 * sin(6 * PI * t) + 0.3 * cos(14 * PI * t);
    }
    bac_spectral_integrate(K, 1.0, f, F);
    for (int k = 0; k < K; k++) {
        double t = (double)k / K;
        double want = 0.5 * t + sin(2 * PI * t) / (2 * PI) +
                      2.0 * (cos(6 * PI * t) - 1.0) / (6 * PI) + 0.3 * sin(14 * PI * t) / (14 * PI);
        ASSERT_ABS(F[k], want, 1e-13);
    }
}

static void test_trig_absmax(void **state)
{
    (void)state;
    /* f = sin(2 pi (t - 0.1234)) - 0.4 cos(4 pi t): max |f| off the grid. */
    int K = 12;
    double f[12];
    for (int k = 0; k < K; k++) {
        double t = (double)k / K;
        f[k] = sin(2 * PI * (t - 0.1234)) - 0.4 * cos(4 * PI * t);
    }
    double tm, m = bac_trig_absmax(K, f, &tm);
    double best = 0.0;
    for (int g = 0; g < 2000000; g++) {
        double t = g / 2e6;
        best = fmax(best, fabs(sin(2 * PI * (t - 0.1234)) - 0.4 * cos(4 * PI * t)));
    }
    ASSERT_ABS(m, best, 1e-10);
    double gridmax = 0.0;
    for (int k = 0; k < K; k++)
        gridmax = fmax(gridmax, fabs(f[k]));
    assert_true(m > gridmax + 1e-3); /* not limited to the samples */
}

static void test_no_stroke(void **state)
{
    (void)state;
    bac_scene s = small_scene(0.3, 8);
    bac_sliding_of(&s)->amplitude = 0.0;
    bac_period p;
    compute(&s, 0, BAC_PATH_AUTO, &p);
    ASSERT_ABS(p.U_swim, 0.0, 1e-300);
    ASSERT_ABS(p.P_swim, 0.0, 1e-300);
    ASSERT_ABS(p.eta, 0.0, 0.0);
    bac_period_free(&p);
}

static void test_bad_scene(void **state)
{
    (void)state;
    bac_scene s = small_scene(0.2, 8);
    s.nrods = 1;
    bac_period p;
    bac_err err;
    assert_int_equal(bac_period_compute(&s, NULL, &p, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "nrods"));
}

/* A U_swim below the solve's round-off is flagged (issue 21, item 12), so
 * that no direction is read into it: 2 rods (which do not swim: the pair
 * slides, its centre stays) and amplitude 1e-20 (where the alpha^2 law
 * gives 1e-40) are flagged, the default scene and amplitude 1e-6 (U_swim
 * ~1e-12, real, 3e-7 of the rods' sliding speed) are not, nor a colony at
 * rest (amplitude 0: U_swim exactly 0, no velocity to be round-off of). */
static void test_u_swim_roundoff(void **state)
{
    (void)state;
    static const struct {
        int nrods;
        double amplitude;
        int flagged;
    } cases[] = {{2, 0.84, 1}, {16, 1e-20, 1}, {16, 0.84, 0}, {16, 1e-6, 0}, {16, 0.0, 0}};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        bac_scene s;
        bac_scene_defaults(&s);
        s.quality = BAC_QUALITY_PREVIEW;
        s.nrods = cases[i].nrods;
        bac_sliding_of(&s)->amplitude = cases[i].amplitude;
        bac_period p;
        bac_err err;
        assert_int_equal(bac_period_compute(&s, NULL, &p, &err), BAC_OK);
        print_message("N %d, amplitude %g: U_swim %.3g, round-off %d\n", s.nrods,
                      bac_sliding_of(&s)->amplitude,
                      p.U_swim, p.U_swim_roundoff);
        assert_int_equal(p.U_swim_roundoff, cases[i].flagged);
        /* P_pull and eta go with U_swim; at N = 2 and amplitude 1e-20 U1_swim
         * and U2_swim are noise as well (N = 2: -5.4e-18, 2.1e-18) */
        assert_int_equal(p.eta_roundoff, cases[i].flagged);
        assert_int_equal(p.U1_swim_roundoff, cases[i].flagged);
        assert_int_equal(p.U2_swim_roundoff, cases[i].flagged);
        assert_int_equal(p.dtheta_roundoff, 0); /* 0 exactly: the mirror */
        bac_period_free(&p);
    }
    /* a turning wave (an even harmonic, no mirror) at amplitude 1e-20: U_x
     * and dtheta are noise too (-4.7e-37 and -1.0e-34 where the alpha^2 law
     * gives about 1e-40); at amplitude 0.6 they are real (a turn of 0.26) */
    const double amps[2] = {1e-20, 0.6};
    for (int i = 0; i < 2; i++) {
        bac_scene s;
        bac_scene_defaults(&s);
        s.quality = BAC_QUALITY_PREVIEW;
        bac_sliding_of(&s)->amplitude = amps[i];
        bac_err err;
        assert_int_equal(bac_scene_set(&s, bac_param_find("waveform"), "1:1:0,2:0.3:45", &err),
                         BAC_OK);
        bac_period p;
        assert_int_equal(bac_period_compute(&s, NULL, &p, &err), BAC_OK);
        print_message("turning, amplitude %g: U_x %.3g, dtheta %.3g\n", amps[i], p.U_x,
                      p.dtheta);
        assert_int_equal(p.dtheta_roundoff, i == 0);
        assert_int_equal(p.U_x_roundoff, i == 0);
        assert_int_equal(p.U_swim_roundoff, i == 0);
        assert_true(i == 0 ? isnan(p.R_circle) : isfinite(p.R_circle));
        bac_period_free(&p);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_reciprocal_does_not_swim),
        cmocka_unit_test(test_two_rods_do_not_swim),
        cmocka_unit_test(test_half_equals_full),
        cmocka_unit_test(test_planar_equals_3d_period),
        cmocka_unit_test(test_dense_equals_iterative),
        cmocka_unit_test(test_rings_half_equals_full),
        cmocka_unit_test(test_superposition_and_symmetry),
        cmocka_unit_test(test_samples_convergence),
        cmocka_unit_test(test_spectral_integrate),
        cmocka_unit_test(test_trig_absmax),
        cmocka_unit_test(test_no_stroke),
        cmocka_unit_test(test_bad_scene),
        cmocka_unit_test(test_u_swim_roundoff),
    };
    return cmocka_run_group_tests_name("period", tests, NULL, NULL);
}
