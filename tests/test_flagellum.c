/*
 * test_flagellum.c: the finite flagellum of docs/model.md section 6
 * (src/kinds/flagellum.c, --body flagellum), through the same free-swimmer
 * core and period analysis as the colony.
 *
 * - the deformation velocities w are the time derivative of the blob
 *   positions (centred difference, dt = 1e-4): checks the body frame's
 *   rotation rate and its signs;
 * - the body frame: centre of mass at 0, mean w = 0, y' = 0 (1e-12); the
 *   curve is inextensible: neighbouring blobs sit one arclength spacing s
 *   apart along it, so their distance d obeys 0 <= s - d <= kappa^2 s^3 / 24
 *   (kappa <= psi0 k the largest curvature);
 * - the layout: the calibrated rod of aspect L/h up to 30 at a quarter of
 *   the preset's spacing, beyond it a and s of aspect 30 with its end
 *   inset kept;
 * - N_lambda = 0: straight and steady, nothing swims, no power (1e-12);
 * - the half-period shortcut equals the full period (1e-12);
 * - it swims against the wave (U_swim > 0) and U_swim = U1_swim + U2_swim;
 * - small amplitude: U_swim ~ psi0^2;
 * - many wavelengths: U_swim approaches Lighthill's resistive force theory;
 * - bad input: wave-angle 0 or 90, rod-model rings, and the colony-only
 *   parts (rft, instant, live) refuse the flagellum.
 * Tolerances are stated where measured. The whole program runs in ~2 s.
 */
#ifndef _XOPEN_SOURCE
#define _XOPEN_SOURCE 700 /* j0, the Bessel function */
#endif
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "test_util.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "model/calibrate.h"
#include "model/body.h"
#include "period/instant.h"
#include "period/live.h"
#include "period/period.h"
#include "period/rft.h"

static const double PI = 3.14159265358979323846;

/* The flagellum's own parameter wave-angle (src/kinds/flagellum.c), set
 * by hand as a library user fills a scene: through its row's offset into
 * the scene (bac_scene_layout checks it later). */
static void set_wave_angle(bac_scene *s, double deg)
{
    const bac_param *p = bac_param_find("wave-angle");
    assert_non_null(p);
    memcpy((char *)s + p->offset, &deg, sizeof deg);
}

static double wave_angle(const bac_scene *s)
{
    return bac_scene_value(s, bac_param_find("wave-angle"));
}

static bac_scene flagellum(int nrods, double nlambda, double psi0_deg)
{
    bac_scene s;
    bac_scene_defaults(&s);
    bac_err err;
    assert_int_equal(bac_scene_set(&s, bac_param_find("body"), "flagellum", &err), BAC_OK);
    s.nrods = nrods;
    s.nlambda = nlambda;
    set_wave_angle(&s, psi0_deg);
    return s;
}

static void init(bac_body *c, const bac_scene *s)
{
    bac_err err;
    if (bac_body_init(c, s, &err)) {
        print_error("%s\n", err.msg);
        fail();
    }
}

static void compute(const bac_scene *s, int full, bac_period *p)
{
    bac_period_opts o;
    bac_period_opts_default(&o);
    o.full_period = full;
    bac_err err;
    if (bac_period_compute(s, &o, p, &err)) {
        print_error("%s\n", err.msg);
        fail();
    }
}

/* w = d pos / dt, against the fourth-order centred difference
 * (-p(2dt) + 8 p(dt) - 8 p(-dt) + p(-2dt)) / (12 dt), dt = 1e-4. The
 * second-order one's own error dt^2/6 |x'''| ~ (1e-8 / 6) (2 pi)^3 L/2 is
 * up to 1e-6 of max |w| (the chord's rotation swings the ends); the
 * fourth order's is ~1e-13, below the round-off eps |x| / dt ~ 1e-10.
 * Tolerance 1e-8 of max |w| (measured below): a wrong sign of beta_dot is
 * an error of order 1. */
static void test_velocities_are_time_derivatives(void **state)
{
    (void)state;
    const int ns[] = {20, 50};
    const double nls[] = {0.5, 1.3, 2.0}, psis[] = {20.0, 45.0, 80.0};
    const double ts[] = {0.0, 0.137, 0.61};
    const double dt = 1e-4;
    double worst = 0.0;
    for (int a = 0; a < 2; a++)
        for (int b = 0; b < 3; b++)
            for (int c = 0; c < 3; c++) {
                bac_scene s = flagellum(ns[a], nls[b], psis[c]);
                bac_body col;
                init(&col, &s);
                int n = bac_body_blobs(&col);
                double *buf = malloc(18 * (size_t)n * sizeof *buf);
                assert_non_null(buf);
                double *pos = buf, *w = pos + 3 * n, *p1 = w + 3 * n, *m1 = p1 + 3 * n;
                double *p2 = m1 + 3 * n, *m2 = p2 + 3 * n;
                for (int d = 0; d < 3; d++) {
                    bac_body_shape(&col, ts[d], pos, w);
                    bac_body_shape(&col, ts[d] + dt, p1, NULL);
                    bac_body_shape(&col, ts[d] + 2 * dt, p2, NULL);
                    bac_body_shape(&col, ts[d] - dt + 1.0, m1, NULL); /* periodic in t */
                    bac_body_shape(&col, ts[d] - 2 * dt + 1.0, m2, NULL);
                    double wmax = 0.0, emax = 0.0;
                    for (int i = 0; i < 3 * n; i++) {
                        double fd = (-p2[i] + 8 * p1[i] - 8 * m1[i] + m2[i]) / (12 * dt);
                        wmax = fmax(wmax, fabs(w[i]));
                        emax = fmax(emax, fabs(fd - w[i]));
                    }
                    assert_true(wmax > 0.1);
                    worst = fmax(worst, emax / wmax);
                    if (!(emax <= 1e-8 * wmax)) {
                        print_error("N %d N_lambda %g psi0 %g t %g: |w - FD| %.3g of max |w| %.3g\n",
                                    ns[a], nls[b], psis[c], ts[d], emax / wmax, wmax);
                        fail();
                    }
                }
                free(buf);
            }
    print_message("w against the centred difference: at worst %.2g of max |w|\n", worst);
}

static void test_body_frame_and_inextensible(void **state)
{
    (void)state;
    const int ns[] = {20, 50};
    const double nls[] = {0.5, 1.0, 3.0}, psis[] = {10.0, 45.0, 80.0};
    for (int a = 0; a < 2; a++)
        for (int b = 0; b < 3; b++)
            for (int c = 0; c < 3; c++) {
                bac_scene s = flagellum(ns[a], nls[b], psis[c]);
                bac_body col;
                init(&col, &s);
                int n = bac_body_blobs(&col);
                double sp = col.layout.blob_spacing;
                double kap = psis[c] * PI / 180 * 2 * PI * nls[b] / ns[a];
                double *pos = malloc(6 * (size_t)n * sizeof *pos), *w = pos + 3 * n;
                assert_non_null(pos);
                for (int k = 0; k < 8; k++) {
                    bac_body_shape(&col, k / 8.0 + 0.01, pos, w);
                    double m[6] = {0};
                    for (int i = 0; i < n; i++)
                        for (int d = 0; d < 3; d++) {
                            m[d] += pos[3 * i + d] / n;
                            m[3 + d] += w[3 * i + d] / n;
                        }
                    for (int d = 0; d < 6; d++)
                        ASSERT_ABS(m[d], 0.0, 1e-12);
                    for (int i = 0; i < n; i++) {
                        assert_true(pos[3 * i + 1] == 0.0 && w[3 * i + 1] == 0.0);
                        if (i == 0)
                            continue;
                        double d = hypot(pos[3 * i] - pos[3 * i - 3],
                                         pos[3 * i + 2] - pos[3 * i - 1]);
                        double lo = -1e-12, hi = kap * kap * sp * sp * sp / 24 * 1.001 + 1e-12;
                        if (!(sp - d >= lo && sp - d <= hi)) {
                            print_error("N %d N_lambda %g psi0 %g: s - d = %.3g outside "
                                        "[0, %.3g]\n", ns[a], nls[b], psis[c], sp - d, hi);
                            fail();
                        }
                    }
                }
                free(pos);
            }
}

/* Up to 30 h the calibrated rod of aspect L/h at a quarter of the preset's
 * spacing; beyond, a and s of that line at aspect 30, its end inset D kept:
 * (n_b - 1) s = L - D, s stretched by less than 1 / (2 n_b). */
static void test_layout(void **state)
{
    (void)state;
    bac_err err;
    bac_layout lf;
    bac_calib c;
    bac_scene f = flagellum(20, 1.0, 45.0);
    assert_int_equal(bac_scene_layout(&f, &lf, &err), BAC_OK);
    assert_int_equal(bac_calibrate_spaced(20.0, 0.55 / 4, &c, &err), BAC_OK);
    assert_int_equal(lf.rule, BAC_LAYOUT_CALIBRATED);
    assert_int_equal(lf.blobs_per_rod, c.layout.blobs_per_rod);
    assert_true(lf.blob_radius == c.layout.blob_radius &&
                lf.blob_spacing == c.layout.blob_spacing);

    const int ns[] = {31, 50, 200};
    assert_int_equal(bac_calibrate_spaced(30.0, 0.55 / 4, &c, &err), BAC_OK);
    double s30 = c.layout.blob_spacing, inset = 30.0 - (c.layout.blobs_per_rod - 1) * s30;
    assert_true(inset > 0 && inset < 1.0); /* 0.207 h measured (standard) */
    for (int i = 0; i < 3; i++) {
        f = flagellum(ns[i], 1.0, 45.0);
        assert_int_equal(bac_scene_layout(&f, &lf, &err), BAC_OK);
        assert_int_equal(lf.rule, BAC_LAYOUT_FLAGELLUM_LONG);
        assert_true(lf.blob_radius == c.layout.blob_radius);
        double s = lf.blob_spacing;
        assert_true(fabs((lf.blobs_per_rod - 1) * s - (ns[i] - inset)) <= 1e-9 * ns[i]);
        assert_true(fabs(s / s30 - 1.0) < 0.5 / lf.blobs_per_rod);
        bac_body col;
        init(&col, &f);
        assert_int_equal(bac_body_blobs(&col), lf.blobs_per_rod);
    }
    f = flagellum(50, 1.0, 45.0);
    assert_int_equal(bac_scene_layout(&f, &lf, &err), BAC_OK);
    assert_int_equal(lf.blobs_per_rod, 365); /* standard: s = 0.137 h */
}

/* N_lambda = 0: psi = psi0 sin(2 pi t) is uniform along the filament, which
 * only tilts rigidly; in the body frame nothing deforms. */
static void test_no_wave_no_swimming(void **state)
{
    (void)state;
    bac_scene s = flagellum(30, 0.0, 45.0);
    s.samples = 16;
    bac_period p;
    compute(&s, 1, &p);
    ASSERT_ABS(p.U_swim, 0.0, 1e-12);
    ASSERT_ABS(p.U_x, 0.0, 1e-12);
    ASSERT_ABS(p.P_swim, 0.0, 1e-12);
    ASSERT_ABS(p.Omega_max, 0.0, 1e-12);
    ASSERT_ABS(p.eta, 0.0, 1e-12);
    bac_period_free(&p);

    bac_body col;
    init(&col, &s);
    int n = bac_body_blobs(&col);
    double *pos = malloc(6 * (size_t)n * sizeof *pos), *w = pos + 3 * n;
    assert_non_null(pos);
    bac_body_shape(&col, 0.3, pos, w);
    for (int i = 0; i < n; i++) {
        ASSERT_ABS(pos[3 * i], 0.0, 1e-15);
        ASSERT_ABS(w[3 * i] + w[3 * i + 2], 0.0, 1e-15);
    }
    free(pos);
}

/* psi(s, t + 1/2) = -psi(s, t): the mirror image, so period.c's shortcut
 * holds. */
static void test_half_period_equals_full(void **state)
{
    (void)state;
    const double nls[] = {0.7, 1.3};
    for (int i = 0; i < 2; i++) {
        bac_scene s = flagellum(30, nls[i], 45.0);
        bac_period h, f;
        compute(&s, 0, &h);
        compute(&s, 1, &f);
        assert_int_equal(h.solves * 2, h.samples);
        assert_int_equal(f.solves, f.samples);
        ASSERT_REL(h.U_swim, f.U_swim, 1e-12);
        ASSERT_REL(h.U1_swim, f.U1_swim, 1e-12);
        ASSERT_REL(h.U2_swim, f.U2_swim, 1e-12);
        ASSERT_REL(h.eta, f.eta, 1e-12);
        ASSERT_REL(h.P_swim, f.P_swim, 1e-12);
        ASSERT_REL(h.Omega_max, f.Omega_max, 1e-12);
        ASSERT_ABS(f.U_x, 0.0, 1e-12 * fabs(f.U_swim));
        for (int k = 0; k < f.samples; k++) {
            ASSERT_ABS(h.Omega[k], f.Omega[k], 1e-12 * f.Omega_max);
            ASSERT_ABS(f.gamma_dot[k], 0.0, 0.0); /* a colony quantity: 0 here */
        }
        bac_period_free(&h);
        bac_period_free(&f);
    }
}

/* The wave runs towards -e'_z; the flagellum swims towards +e'_z. */
static void test_swims_against_the_wave(void **state)
{
    (void)state;
    const double nls[] = {1.0, 2.0};
    for (int i = 0; i < 2; i++) {
        bac_scene s = flagellum(50, nls[i], 45.0);
        bac_period p;
        compute(&s, 0, &p);
        print_message("N 50, N_lambda %g, psi0 45: U_swim %.6f L/T, eta %.5f\n", nls[i],
                      p.U_swim, p.eta);
        assert_true(p.U_swim > 0.01);
        assert_true(p.eta > 0.0 && p.eta < 1.0);
        ASSERT_ABS(p.U1_swim + p.U2_swim, p.U_swim, 1e-10 * p.U_swim);
        bac_period_free(&p);
    }
}

/* U_swim = O(psi0^2): U(10 deg) / U(5 deg) = 4 (1 + O(psi0^2)). Measured
 * 3.93 at N 50, N_lambda 1 (and 3.926 at N 200, N_lambda 4, where the
 * resistive force theory's finite-amplitude law gives 3.921): the
 * correction is -1.9%, (10 deg)^2 = 0.03 rad^2 times 0.6. Tolerance 4%,
 * twice that. */
static void test_small_amplitude_law(void **state)
{
    (void)state;
    bac_scene s = flagellum(50, 1.0, 5.0);
    bac_period p5, p10;
    compute(&s, 0, &p5);
    set_wave_angle(&s, 10.0);
    compute(&s, 0, &p10);
    double r = p10.U_swim / p5.U_swim;
    print_message("U(10 deg) / U(5 deg) = %.5f\n", r);
    ASSERT_REL(r, 4.0, 0.04);
    assert_true(r < 4.0); /* the finite-amplitude correction slows it */
    bac_period_free(&p5);
    bac_period_free(&p10);
}

/* Resistive force theory (Gray & Hancock; Lighthill 1976) for an infinite
 * sine-generated filament. In the wave's frame the shape is fixed and the
 * material slides along it at V = Lambda / T (Lambda = L / N_lambda the
 * wavelength along the arclength); the wave frame moves at U - c along e_z
 * (c = lambda / T, lambda = Lambda <cos psi> = Lambda J0(psi0) the axial
 * wavelength). Force balance along e_z over a wavelength, with
 * rho = xi_perp / xi_par:
 *     U / c = (rho - 1) S / (1 + (rho - 1) S),  S = <sin^2 psi> = (1 - J0(2 psi0)) / 2,
 * -> (rho - 1) psi0^2 / 2 at small amplitude, i.e. U = (rho - 1) psi0^2 /
 * (2 N_lambda) L/T. Lighthill's coefficients for a filament of radius
 * b = h/2: xi_par = 2 pi mu / ln(2q/b), xi_perp = 4 pi mu / (ln(2q/b) + 1/2),
 * q = 0.09 lambda. RFT is accurate to O(1 / ln(lambda / b)) and holds for
 * many wavelengths; the finite filament's end effects fade as 1/N_lambda.
 * Measured at L = 200 h, psi0 = 10 deg, standard quality: blob / RFT =
 * 0.656, 0.868, 0.939, 0.977 at N_lambda 1, 2, 4, 8 (0.996 at L = 400 h,
 * N_lambda 16). Asserted: within 5% at N_lambda 8, and closer than at 4. */
static double rft_speed(double nlambda, double psi0_deg, double length)
{
    double psi = psi0_deg * PI / 180, j0p = j0(psi);
    double lam = length / nlambda * j0p, lq = log(2 * 0.09 * lam / 0.5);
    double rho = 2 * lq / (lq + 0.5), S = 0.5 * (1 - j0(2 * psi));
    return j0p / nlambda * (rho - 1) * S / (1 + (rho - 1) * S);
}

static void test_many_wavelengths_match_rft(void **state)
{
    (void)state;
    double ratio[2];
    const double nls[] = {4.0, 8.0};
    for (int i = 0; i < 2; i++) {
        bac_scene s = flagellum(200, nls[i], 10.0);
        bac_period p;
        compute(&s, 0, &p);
        ratio[i] = p.U_swim / rft_speed(nls[i], 10.0, 200.0);
        print_message("L 200 h, N_lambda %g, psi0 10: U_swim %.6e, RFT %.6e, ratio %.4f\n",
                      nls[i], p.U_swim, rft_speed(nls[i], 10.0, 200.0), ratio[i]);
        bac_period_free(&p);
    }
    ASSERT_REL(ratio[1], 1.0, 0.05);
    assert_true(fabs(ratio[1] - 1.0) < fabs(ratio[0] - 1.0));
}

static void test_bad_input(void **state)
{
    (void)state;
    bac_scene s;
    bac_scene_defaults(&s);
    assert_string_equal(bac_scene_body_kind(&s)->name, "colony");
    assert_true(wave_angle(&s) == 45.0);
    bac_err err;
    const bac_param *wa = bac_param_find("wave-angle"), *body = bac_param_find("body");
    assert_non_null(wa);
    assert_non_null(body);
    assert_int_equal(bac_scene_set(&s, wa, "0", &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "wave-angle must be > 0"));
    assert_int_equal(bac_scene_set(&s, wa, "90", &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "wave-angle must be < 90"));
    assert_int_equal(bac_scene_set(&s, wa, "89.5", &err), BAC_OK);
    assert_int_equal(bac_scene_set(&s, body, "flagellum", &err), BAC_OK);
    assert_string_equal(bac_scene_body_kind(&s)->name, "flagellum");
    assert_int_equal(bac_scene_set(&s, body, "worm", &err), BAC_EINPUT);

    /* a hand-filled scene is re-checked */
    bac_scene f = flagellum(20, 1.0, 90.0);
    assert_int_equal(bac_scene_layout(&f, NULL, &err), BAC_EINPUT);
    f = flagellum(20, 1.0, 45.0);
    bac_rods_of(&f)->rod_model = BAC_ROD_RINGS;
    assert_int_equal(bac_scene_layout(&f, NULL, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "rings"));

    /* the colony-only parts say so */
    f = flagellum(20, 1.0, 45.0);
    double u;
    assert_int_equal(bac_rft_u1(&f, 8, BAC_RFT_RATIO, NULL, NULL, NULL, &u, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "rft: body flagellum is not supported, only the colony"));
    assert_null(bac_live_new(&f, NULL, &err));
    assert_non_null(strstr(err.msg, "body flagellum is not supported"));
    bac_period p;
    compute(&f, 0, &p);
    bac_instant in;
    assert_int_equal(bac_instant_at(&f, &p, 0.1, &in, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "body flagellum is not supported"));
    bac_period_free(&p);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_velocities_are_time_derivatives),
        cmocka_unit_test(test_body_frame_and_inextensible),
        cmocka_unit_test(test_layout),
        cmocka_unit_test(test_no_wave_no_swimming),
        cmocka_unit_test(test_half_period_equals_full),
        cmocka_unit_test(test_swims_against_the_wave),
        cmocka_unit_test(test_small_amplitude_law),
        cmocka_unit_test(test_many_wavelengths_match_rft),
        cmocka_unit_test(test_bad_input),
    };
    return cmocka_run_group_tests_name("flagellum", tests, NULL, NULL);
}
