/*
 * test_body.c: the body and sliding-law interfaces (src/model/kinds.h,
 * body.h, sliding.h) and the period analysis without the mirror symmetry.
 *
 * - Every registered kind fills its table; the parameter words are the
 *   registries' names, each accepted by bac_scene_set.
 * - Every registered law: dL_n/dt is the time derivative of L_n (central
 *   differences, 1e-6 of the amplitude: the difference's own error at
 *   h = 1e-4 is ~1e-8 (A (2 pi)^3 h^2 / 6) plus round-off ~1e-12 / h).
 * - The example law of issue 10, tapered (one file, one registry line):
 *   |L_n| <= A, and for N = 2 it is the sine law, number for number; its
 *   half-period shortcut equals the full period (1e-12).
 * - A law that declares the antisymmetry but breaks it is refused.
 * - The sine law handed in as a kind that does not declare its symmetry
 *   goes through the full period and the drift integrals: the same U_swim,
 *   eta, ... as the declared sine within 1e-11 (both are spectrally exact;
 *   the difference is round-off), and dtheta = 0 to 1e-13.
 * - A law with a second harmonic turns the colony by dtheta per period:
 *   the displacement and the mean frame of the drift integrals agree with
 *   an independent RK4 integration of theta' = Omega, com' = R(theta) U'
 *   through the samples' interpolants (4000 steps), to the sampling error
 *   (measured in test_net_rotation), and U_swim = U1_swim + U2_swim holds
 *   (1e-10).
 * - The second harmonic's phase: 180 degrees turns the other way (the
 *   mirror image), 90 degrees does not turn (the stroke reversed is the
 *   stroke turned by pi), to the sampling error.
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
#include "model/kinds.h"
#include "period/period.h"
#include "model/scene.h"
#include "model/sliding.h"
#include "kinds/sliding_table.h"
#include "test_util.h"

static const double PI = 3.14159265358979323846;

static bac_scene scene_with(const char *body, const char *law, int nrods, double nlambda)
{
    bac_scene s;
    bac_scene_defaults(&s);
    bac_err err;
    assert_int_equal(bac_scene_set(&s, bac_param_find("body"), body, &err), BAC_OK);
    assert_int_equal(bac_scene_set(&s, bac_param_find("sliding-law"), law, &err), BAC_OK);
    s.nrods = nrods;
    s.nlambda = nlambda;
    s.quality = BAC_QUALITY_PREVIEW;
    return s;
}

static void test_registry(void **state)
{
    (void)state;
    char words[256] = "";
    for (int i = 0; bac_body_kind_at(i); i++) {
        const bac_body_kind *k = bac_body_kind_at(i);
        assert_non_null(k->name);
        assert_non_null(k->layout);
        assert_non_null(k->samples);
        assert_non_null(k->blobs);
        assert_non_null(k->block);
        assert_non_null(k->length);
        assert_non_null(k->shape);
        assert_non_null(k->describe);
        assert_non_null(k->blobs_where);
        assert_int_equal(k->rods != NULL, (k->flags & BAC_KIND_RODS) != 0);
        if (i)
            strcat(words, "|");
        strcat(words, k->name);
        bac_scene s;
        bac_scene_defaults(&s);
        bac_err err;
        assert_int_equal(bac_scene_set(&s, bac_param_find("body"), k->name, &err), BAC_OK);
        assert_ptr_equal(bac_scene_body_kind(&s), k);
    }
    assert_string_equal(words, bac_body_words());
    assert_string_equal(bac_param_find("body")->choices, bac_body_words());
    words[0] = '\0';
    for (int i = 0; bac_sliding_kind_at(i); i++) {
        const bac_sliding_kind *k = bac_sliding_kind_at(i);
        assert_non_null(k->eval);
        if (i)
            strcat(words, "|");
        strcat(words, k->name);
    }
    assert_string_equal(words, bac_sliding_words());
    assert_string_equal(bac_param_find("sliding-law")->choices, bac_sliding_words());
    bac_scene s;
    bac_scene_defaults(&s);
    bac_err err;
    assert_int_equal(bac_scene_set(&s, bac_param_find("sliding-law"), "wobbly", &err),
                     BAC_EINPUT);
    char want[256];
    snprintf(want, sizeof want, "sliding-law must be one of %s", bac_sliding_words());
    assert_non_null(strstr(err.msg, want));
}

/* Sliding data for the law "table": 10 non-uniform rows of a smooth stroke
 * for 11 interfaces (the other laws ignore them). */
static double table_t[10], table_L[10 * 11];
static bac_sliding_data table_data = {.rows = 10, .interfaces = 11, .t = table_t, .L = table_L,
                                      .source = "test"};

static void fill_table(void)
{
    for (int j = 0; j < 10; j++) {
        table_t[j] = (j + 0.3 * sin(2 * PI * j / 10.0) / (2 * PI)) / 10.0;
        for (int n = 0; n < 11; n++)
            table_L[j * 11 + n] = 3.0 * sin(2 * PI * table_t[j] + 0.4 * n);
    }
}

/* Kinds by role (kinds.h, issue 22 item 3): the registry's functions, not
 * names, give the default law, the law that takes data and a wall form's
 * free form, and a law of data tells the colony its samples and words. */
static void test_roles(void **state)
{
    (void)state;
    fill_table();
    int def = bac_sliding_kind_default(), data = bac_sliding_kind_for_data(-1);
    assert_int_equal(bac_sliding_kind_for_data(def), data); /* a law of parameters: the data's */
    assert_int_equal(bac_sliding_kind_for_data(data), data);
    assert_int_equal(def, (int)bac_param_find("sliding-law")->def);
    assert_false(bac_sliding_kind_has(def, BAC_SLIDING_DATA));
    assert_true(data >= 0);
    assert_true(bac_sliding_kind_has(data, BAC_SLIDING_DATA));
    for (int i = 0; i < data; i++) /* the first that takes data */
        assert_false(bac_sliding_kind_has(i, BAC_SLIDING_DATA));
    assert_false(bac_sliding_kind_has(-1, 0));
    for (int i = 0; bac_sliding_kind_at(i); i++)
        assert_true(bac_sliding_kind_has(i, 0));
    /* the law of data: 4 samples a row, its words in the colony's line */
    bac_scene s = scene_with("colony", bac_sliding_kind_at(data)->name, 12, 0.7);
    const bac_sliding_kind *law = bac_sliding_kind_at(data);
    char buf[256];
    assert_int_equal(law->samples(&s), 0);             /* no data given */
    assert_int_equal(law->describe(&s, buf, sizeof buf), 0);
    bac_sliding_of(&s)->sliding_table = &table_data;
    assert_int_equal(law->samples(&s), 40);
    assert_int_equal(law->describe(&s, buf, sizeof buf), 1);
    assert_string_equal(buf, "sliding data test (10 rows)");
    bac_scene_kind(&s)->describe(&s, buf, sizeof buf);
    assert_string_equal(buf, "N = 12 rods, L_r/h = 8.7, sliding data test (10 rows)");
    bac_layout lay;
    bac_err err;
    assert_int_equal(bac_scene_layout(&s, &lay, &err), BAC_OK);
    assert_int_equal(bac_scene_samples(&s, &lay), 40); /* preview's rule gives fewer */
    bac_sliding_of(&s)->sliding_law = def; /* the data unused: the wave's rule */
    assert_true(bac_scene_samples(&s, &lay) < 40);
    /* a body's wall form reuses its free form through the registry */
    int forms = 0;
    for (int i = 0; bac_body_kind_at(i); i++) {
        const bac_body_kind *k = bac_body_kind_at(i);
        assert_null(bac_body_kind_free_form(k));
        if (k->above_wall) {
            assert_ptr_equal(bac_body_kind_free_form(k->above_wall), k);
            forms++;
        }
    }
    assert_true(forms > 0);
    assert_null(bac_body_kind_free_form(NULL));
}

static void test_rates_are_derivatives(void **state)
{
    (void)state;
    fill_table();
    for (int i = 0; bac_sliding_kind_at(i); i++) {
        bac_scene s = scene_with("colony", bac_sliding_kind_at(i)->name, 12, 0.7);
        bac_sliding_of(&s)->sliding_table = &table_data;
        bac_sliding law;
        bac_err err;
        assert_int_equal(bac_sliding_init(&law, &s, &err), BAC_OK);
        const int n = law.interfaces;
        double L[64], dL[64], Lp[64], Lm[64], h = 1e-4;
        for (double t = 0.05; t < 1.0; t += 0.19) {
            bac_sliding_eval(&law, t, L, dL);
            bac_sliding_eval(&law, t + h, Lp, NULL);
            bac_sliding_eval(&law, t - h, Lm, NULL);
            for (int k = 0; k < n; k++) {
                ASSERT_ABS(dL[k], (Lp[k] - Lm[k]) / (2 * h), 1e-6 * law.amplitude * 2 * PI);
                assert_true(fabs(L[k]) <= law.amplitude * (1 + 1e-15));
            }
        }
        bac_sliding_free(&law);
    }
}

static void test_tapered(void **state)
{
    (void)state;
    bac_err err;
    /* N = 2: A_1 = A sin(pi / 2) = A, the sine law exactly */
    bac_scene sine = scene_with("colony", "wave", 2, 0.0), tap = scene_with("colony", "tapered", 2, 0.0);
    bac_period a, b;
    assert_int_equal(bac_period_compute(&sine, NULL, &a, &err), BAC_OK);
    assert_int_equal(bac_period_compute(&tap, NULL, &b, &err), BAC_OK);
    for (int k = 0; k < a.samples; k++) {
        assert_true(a.Ux[k] == b.Ux[k] && a.Uz[k] == b.Uz[k] && a.Omega[k] == b.Omega[k]);
        assert_true(a.P[k] == b.P[k]);
    }
    bac_period_free(&a);
    bac_period_free(&b);

    /* N = 16: the amplitude tapers, the shortcut holds */
    tap = scene_with("colony", "tapered", 16, 0.2);
    bac_body body;
    assert_int_equal(bac_body_init(&body, &tap, &err), BAC_OK);
    assert_true(body.half_mirror);
    double L[15];
    double peak[15] = {0};
    for (int k = 0; k < 64; k++) {
        bac_sliding_eval(&body.law, k / 64.0, L, NULL);
        for (int n = 0; n < 15; n++)
            peak[n] = fmax(peak[n], fabs(L[n]));
    }
    for (int n = 0; n < 15; n++)
        assert_true(peak[n] <= body.law.amplitude * sin(PI * (n + 1) / 16.0) * (1 + 1e-15));
    assert_true(peak[0] < 0.2 * body.law.amplitude && peak[7] > 0.98 * body.law.amplitude);
    bac_body_free(&body);
    bac_period_opts full;
    bac_period_opts_default(&full);
    full.full_period = 1;
    assert_int_equal(bac_period_compute(&tap, NULL, &a, &err), BAC_OK);
    assert_int_equal(bac_period_compute(&tap, &full, &b, &err), BAC_OK);
    assert_int_equal(a.solves * 2, a.samples);
    assert_int_equal(b.solves, b.samples);
    ASSERT_REL(a.U_swim, b.U_swim, 1e-12);
    ASSERT_REL(a.eta, b.eta, 1e-12);
    ASSERT_REL(a.Omega_max, b.Omega_max, 1e-12);
    print_message("tapered N = 16, N_lambda 0.2 (preview): U_swim %.6f, eta %.4g\n", a.U_swim,
                  a.eta);
    bac_period_free(&a);
    bac_period_free(&b);
}

/* The sine law without its declaration, and a law with a second harmonic. */
extern const bac_sliding_kind bac_sliding_wave; /* src/kinds/sliding_wave.c */
static void sine_eval(const bac_sliding *self, double t, double *L, double *dL)
{
    bac_sliding_wave.eval(self, t, L, dL);
}

static const bac_sliding_kind undeclared_sine = {.name = "undeclared-sine", .eval = sine_eval};

static void second_eval(const bac_sliding *self, double t, double *L, double *dL)
{
    for (int n = 0; n < self->interfaces; n++) {
        double p1 = 2 * PI * t + n * self->dphi, p2 = 4 * PI * t + 2 * n * self->dphi + 0.3;
        double A = self->amplitude / 1.5;
        if (L)
            L[n] = A * (sin(p1) + 0.5 * sin(p2));
        if (dL)
            dL[n] = A * 2 * PI * (cos(p1) + cos(p2));
    }
}

static const bac_sliding_kind second = {.name = "second-harmonic", .eval = second_eval};
static const bac_sliding_kind liar = {
    .name = "liar", .flags = BAC_SLIDING_HALF_ANTISYMMETRIC, .eval = second_eval};

static void test_declaration_checked(void **state)
{
    (void)state;
    bac_scene s = scene_with("colony", "wave", 8, 0.5);
    bac_body body;
    bac_err err;
    assert_int_equal(bac_body_init(&body, &s, &err), BAC_OK);
    assert_int_equal(bac_body_set_law(&body, &liar, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "sliding law liar declares L_n(t + T/2) = -L_n(t), but"));
    bac_body_free(&body);
}

static void test_undeclared_sine_same_numbers(void **state)
{
    (void)state;
    bac_scene s = scene_with("colony", "wave", 10, 0.6);
    bac_err err;
    bac_period a, b;
    assert_int_equal(bac_period_compute(&s, NULL, &a, &err), BAC_OK);
    bac_body body;
    assert_int_equal(bac_body_init(&body, &s, &err), BAC_OK);
    assert_int_equal(bac_body_set_law(&body, &undeclared_sine, &err), BAC_OK);
    assert_false(body.half_mirror);
    assert_int_equal(bac_period_compute_body(&body, NULL, &b, &err), BAC_OK);
    bac_body_free(&body);
    assert_int_equal(b.solves, b.samples);
    ASSERT_ABS(b.dtheta, 0.0, 1e-13);
    ASSERT_REL(b.U_swim, a.U_swim, 1e-11);
    ASSERT_ABS(b.U_x, a.U_x, 1e-11 * fabs(a.U_swim));
    ASSERT_REL(b.U1_swim, a.U1_swim, 1e-11);
    ASSERT_REL(b.U2_swim, a.U2_swim, 1e-11);
    ASSERT_REL(b.eta, a.eta, 1e-11);
    ASSERT_REL(b.P_pull, a.P_pull, 1e-11);
    for (int k = 0; k < a.samples; k++) {
        ASSERT_ABS(b.com_x[k], a.com_x[k], 1e-11);
        ASSERT_ABS(b.com_z[k], a.com_z[k], 1e-11);
    }
    bac_period_free(&a);
    bac_period_free(&b);
}

/* d/dt (theta, x, z) from the samples' interpolants, output units. */
static void rhs(const bac_period *p, double t, const double y[3], double dy[3])
{
    int K = p->samples;
    double ux = bac_trig_interp(K, p->Ux, t), uz = bac_trig_interp(K, p->Uz, t);
    double c = cos(y[0]), s = sin(y[0]);
    dy[0] = bac_trig_interp(K, p->Omega, t);
    dy[1] = c * ux + s * uz;
    dy[2] = -s * ux + c * uz;
}

/* One period of the second-harmonic law at K samples against RK4 through
 * the same samples' interpolants: returns |d - d_RK4|. */
static double net_rotation_at(int K)
{
    bac_scene s = scene_with("colony", "wave", 10, 0.4);
    s.samples = K;
    bac_err err;
    bac_body body;
    assert_int_equal(bac_body_init(&body, &s, &err), BAC_OK);
    assert_int_equal(bac_body_set_law(&body, &second, &err), BAC_OK);
    assert_false(body.half_mirror);
    bac_period p;
    assert_int_equal(bac_period_compute_body(&body, NULL, &p, &err), BAC_OK);
    bac_body_free(&body);
    assert_int_equal(p.solves, p.samples);
    assert_true(fabs(p.dtheta) > 0.1);

    const int steps = 4000;
    double y[3] = {0, 0, 0}, h = 1.0 / steps, ez[2] = {0, 0};
    for (int i = 0; i < steps; i++) {
        double t = i * h, k1[3], k2[3], k3[3], k4[3], yt[3];
        rhs(&p, t, y, k1);
        for (int j = 0; j < 3; j++)
            yt[j] = y[j] + 0.5 * h * k1[j];
        rhs(&p, t + 0.5 * h, yt, k2);
        for (int j = 0; j < 3; j++)
            yt[j] = y[j] + 0.5 * h * k2[j];
        rhs(&p, t + 0.5 * h, yt, k3);
        for (int j = 0; j < 3; j++)
            yt[j] = y[j] + h * k3[j];
        rhs(&p, t + h, yt, k4);
        ez[0] += h * sin(y[0]);
        ez[1] += h * cos(y[0]);
        for (int j = 0; j < 3; j++)
            y[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    }
    /* theta(T): both integrate the interpolant of Omega exactly */
    ASSERT_ABS(y[0], p.dtheta, 1e-10);
    /* the mean frame: the rectangle rule on a non-periodic integrand is
     * first order, about dtheta / steps */
    double ezn = hypot(ez[0], ez[1]);
    ASSERT_ABS(p.e_z[0], ez[0] / ezn, fabs(p.dtheta) / steps);
    ASSERT_ABS(p.e_z[1], ez[1] / ezn, fabs(p.dtheta) / steps);
    /* U = U1 + U2 at every instant, so in the drift means too */
    ASSERT_REL(p.U1_swim + p.U2_swim, p.U_swim, 1e-10);
    assert_true(p.eta > 0 && p.eta < 1);
    /* the displacement d = U_bar T = U_swim e_z + U_x e_x */
    double dx = p.U_swim * p.e_z[0] + p.U_x * p.e_z[1];
    double dz = p.U_swim * p.e_z[1] - p.U_x * p.e_z[0];
    double diff = hypot(dx - y[1], dz - y[2]);
    print_message("second harmonic, N = 10, K = %d: dtheta %.6f rad, U_swim %.6f, U_x %.6f, "
                  "|d - d_RK4| %.2g\n",
                  K, p.dtheta, p.U_swim, p.U_x, diff);
    bac_period_free(&p);
    return diff;
}

/* The two integrate different products of interpolants (the drift
 * integrals the interpolant of R(theta_p) U', RK4 R(theta) of the
 * interpolant times the interpolant of U'), so they agree to the sampling
 * error, which falls like the period analysis's (RPY is C^1: about K^-3
 * here). Measured |d - d_RK4|: 8.7e-7 (K 32), 5.1e-8 (64), 9.6e-9 (128),
 * 4.4e-10 (256). */
static void test_net_rotation(void **state)
{
    (void)state;
    double d64 = net_rotation_at(64), d256 = net_rotation_at(256);
    assert_true(d64 < 1e-7);
    assert_true(d256 < 1e-9);
    assert_true(d256 < d64 / 8);
}

/* ---- the waveform (issue 11) ------------------------------------------ */

static bac_scene waveform_scene(const char *waveform, int nrods, double nlambda)
{
    bac_scene s = scene_with("colony", "wave", nrods, nlambda);
    bac_err err;
    assert_int_equal(bac_scene_set(&s, bac_param_find("waveform"), waveform, &err), BAC_OK);
    return s;
}

/* The wave law without any declaration of symmetry (so the period is
 * integrated whole, with the drift). */
static void wave_eval(const bac_sliding *self, double t, double *L, double *dL)
{
    bac_sliding_wave.eval(self, t, L, dL);
}

static const bac_sliding_kind undeclared_wave = {.name = "undeclared-wave", .eval = wave_eval};

static void period_undeclared(const bac_scene *s, bac_period *p)
{
    bac_err err;
    bac_body body;
    assert_int_equal(bac_body_init(&body, s, &err), BAC_OK);
    assert_int_equal(bac_body_set_law(&body, &undeclared_wave, &err), BAC_OK);
    assert_false(body.half_mirror);
    assert_int_equal(bac_period_compute_body(&body, NULL, p, &err), BAC_OK);
    bac_body_free(&body);
}

/* Odd harmonics: the shape at t + T/2 is the mirror image, so the colony
 * does not turn and does not drift sideways, found without assuming it
 * (the whole period integrated: measured |dtheta| ~1e-16, |U_x| ~1e-16;
 * asserted 1e-12). An even harmonic breaks the symmetry: the colony turns,
 * on a circle. The declaration follows the harmonics. */
static void test_waveform_symmetry(void **state)
{
    (void)state;
    bac_scene odd = waveform_scene("1:1:0,3:0.3:40", 10, 0.4);
    bac_err err;
    bac_body body;
    assert_int_equal(bac_body_init(&body, &odd, &err), BAC_OK);
    assert_true(body.half_mirror);
    bac_body_free(&body);
    bac_period p;
    period_undeclared(&odd, &p);
    print_message("waveform 1:1:0,3:0.3:40 (whole period): dtheta %.2g, U_x %.2g, U_swim %.6f\n",
                  p.dtheta, p.U_x, p.U_swim);
    ASSERT_ABS(p.dtheta, 0.0, 1e-12);
    ASSERT_ABS(p.U_x, 0.0, 1e-12);
    bac_period_free(&p);

    bac_scene even = waveform_scene("1:1:0,2:0.3:45", 10, 0.4);
    bac_sliding_of(&even)->amplitude = 0.6; /* its peak, 1.26 A, must stay below L_r */
    assert_int_equal(bac_body_init(&body, &even, &err), BAC_OK);
    assert_false(body.half_mirror);
    bac_body_free(&body);
    assert_int_equal(bac_period_compute(&even, NULL, &p, &err), BAC_OK);
    print_message("waveform 1:1:0,2:0.3:45: dtheta %.6f rad, R_circle %.4f L_c, U_swim %.6f\n",
                  p.dtheta, p.R_circle, p.U_swim);
    assert_int_equal(p.solves, p.samples);
    assert_true(fabs(p.dtheta) > 1e-3);
    assert_true(isfinite(p.R_circle) && p.R_circle > 0);
    ASSERT_REL(p.R_circle, hypot(p.U_swim, p.U_x) / (2 * fabs(sin(0.5 * p.dtheta))), 1e-14);
    bac_period_free(&p);
}

/* Two symmetries of the second harmonic's phase p2 (waveform
 * g = sin 2 pi s + c sin(4 pi s + p2)), found by the whole-period analysis:
 * - p2 = 180 is p2 = 0 half a period later with L -> -L, the colony's
 *   mirror image x' -> -x': it turns the other way, the same dtheta to
 *   round-off (measured 1.3e-15 relative; asserted 1e-12);
 * - p2 = 90: g(1/2 - s) = g(s), so the stroke played backwards is the
 *   stroke of the colony turned by pi (interfaces in reverse order, L kept):
 *   a rotation keeps Omega, reversal flips it, so dtheta = 0 exactly. The
 *   number computed is the sampling error (the instants t and 1/2 - t are
 *   not on one grid), measured 5.5e-5 (K 32), 6.2e-6 (64), 3.7e-8 (128),
 *   1.2e-9 (256) rad at N = 10, preview; asserted: below 1e-8 at K 256 and
 *   1e-3 of K 32's. (sweep --harmonic-phase shows both: accuracy.md) */
static void test_harmonic_phase_symmetries(void **state)
{
    (void)state;
    bac_err err;
    bac_period a, b;
    bac_scene s0 = waveform_scene("1:1:0,2:0.3:0", 10, 0.4);
    bac_scene s180 = waveform_scene("1:1:0,2:0.3:180", 10, 0.4);
    bac_sliding_of(&s0)->amplitude = bac_sliding_of(&s180)->amplitude = 0.6;
    s0.samples = s180.samples = 64;
    assert_int_equal(bac_period_compute(&s0, NULL, &a, &err), BAC_OK);
    assert_int_equal(bac_period_compute(&s180, NULL, &b, &err), BAC_OK);
    print_message("p2 0 and 180: dtheta %.17g and %.17g\n", a.dtheta, b.dtheta);
    assert_true(fabs(a.dtheta) > 0.1);
    ASSERT_REL(b.dtheta, -a.dtheta, 1e-12);
    bac_period_free(&a);
    bac_period_free(&b);
    double d[2];
    const int K[2] = {32, 256};
    for (int i = 0; i < 2; i++) {
        bac_scene s90 = waveform_scene("1:1:0,2:0.3:90", 10, 0.4);
        bac_sliding_of(&s90)->amplitude = 0.6;
        s90.samples = K[i];
        assert_int_equal(bac_period_compute(&s90, NULL, &a, &err), BAC_OK);
        assert_false(a.solves < a.samples); /* no shortcut: the whole period */
        d[i] = a.dtheta;
        bac_period_free(&a);
    }
    print_message("p2 90: dtheta %.3g (K 32), %.3g (K 256)\n", d[0], d[1]);
    assert_true(fabs(d[1]) < 1e-8);
    assert_true(fabs(d[1]) < 1e-3 * fabs(d[0]));
}

/* Stokes flow is reversible: the stroke played backwards, L_n(-t), swims
 * the other way. For the wave law L_n(-t) is the wave of N_lambda -> -N_lambda
 * with every (k, c, p) -> (k, -c, -p), sampled at the same instants, so
 * U_swim changes sign to the solver's round-off (measured ~1e-15; asserted
 * 1e-10), eta and P_swim stay. */
static void test_time_reversal(void **state)
{
    (void)state;
    bac_scene fwd = waveform_scene("1:1:0,3:0.3:40", 10, 0.3);
    bac_scene rev = waveform_scene("1:-1:0,3:-0.3:-40", 10, -0.3);
    bac_err err;
    bac_period a, b;
    assert_int_equal(bac_period_compute(&fwd, NULL, &a, &err), BAC_OK);
    assert_int_equal(bac_period_compute(&rev, NULL, &b, &err), BAC_OK);
    print_message("time reversal: U_swim %.12f and %.12f\n", a.U_swim, b.U_swim);
    ASSERT_REL(b.U_swim, -a.U_swim, 1e-10);
    ASSERT_REL(b.eta, a.eta, 1e-10);
    ASSERT_REL(b.P_swim, a.P_swim, 1e-10);
    bac_period_free(&a);
    bac_period_free(&b);
}

/* The pure sine written as a waveform is the seed study's law, number for
 * number; a waveform whose largest |L_n| reaches L_r is refused. */
static void test_waveform_sine_and_overlap(void **state)
{
    (void)state;
    bac_scene def = scene_with("colony", "wave", 8, 0.5);
    bac_scene one = waveform_scene("1:1:0", 8, 0.5);
    bac_err err;
    bac_period a, b;
    assert_int_equal(bac_period_compute(&def, NULL, &a, &err), BAC_OK);
    assert_int_equal(bac_period_compute(&one, NULL, &b, &err), BAC_OK);
    assert_true(a.U_swim == b.U_swim && a.eta == b.eta);
    bac_period_free(&a);
    bac_period_free(&b);
    bac_scene big = waveform_scene("1:1:0,2:1:0", 8, 0.5);
    bac_body body;
    assert_int_equal(bac_body_init(&body, &big, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "would no longer overlap"));
    bac_scene s;
    bac_scene_defaults(&s);
    const bac_param *w = bac_param_find("waveform");
    assert_int_equal(bac_scene_set(&s, w, "1:1", &err), BAC_EINPUT);
    assert_int_equal(bac_scene_set(&s, w, "0:1:0", &err), BAC_EINPUT);
    assert_int_equal(bac_scene_set(&s, w, "1:0:0", &err), BAC_EINPUT);
    assert_int_equal(bac_scene_set(&s, w, "1:1:0,1:2:0", &err), BAC_EINPUT);
    assert_int_equal(bac_scene_set(&s, w, "1:nan:0", &err), BAC_EINPUT);
    assert_int_equal(bac_scene_set(&s, w, "1:1:0,2:0.3:45", &err), BAC_OK);
    char text[128];
    bac_waveform_format(bac_scene_waveform(&s), text, sizeof text);
    assert_string_equal(text, "1:1:0,2:0.3:45");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_registry),
        cmocka_unit_test(test_rates_are_derivatives),
        cmocka_unit_test(test_roles),
        cmocka_unit_test(test_tapered),
        cmocka_unit_test(test_declaration_checked),
        cmocka_unit_test(test_undeclared_sine_same_numbers),
        cmocka_unit_test(test_net_rotation),
        cmocka_unit_test(test_waveform_symmetry),
        cmocka_unit_test(test_harmonic_phase_symmetries),
        cmocka_unit_test(test_time_reversal),
        cmocka_unit_test(test_waveform_sine_and_overlap),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
