/*
 * test_forces.c: the forces between cells (docs/model.md section 9,
 * src/period/period.h).
 *
 * - The power balance: the power the fluid dissipates equals the power the
 *   interfaces deliver, P(t) = -sum_n S_n,x dL_n/dt, at every sample, for
 *   the sine and the tapered law and several waves (1e-10 of max |P|; the
 *   two sides are sums of the same blob forces in a different order, so
 *   they agree to round-off: measured 2e-16 .. 1e-15 of max |P|).
 * - S_N = 0: the forces of all rods on the fluid add up to nothing for a
 *   free swimmer (1e-10 of S_max; measured 4e-16 .. 7e-16).
 * - The moments S_M against an independent sum over the blob forces of the
 *   same solve, about the contact point of rods n and n+1 (1e-10; measured
 *   1e-15).
 * - The half-period shortcut mirrors the forces correctly: S_x, S_z, S_M
 *   equal the full period's (1e-12 of S_max).
 * - A body without rods (the flagellum) has no forces between cells.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <math.h>
#include <stdlib.h>

#include "core/solver.h"
#include "model/body.h"
#include "period/period.h"
#include "model/scene.h"
#include "test_util.h"

static bac_scene scene(const char *law, int nrods, double nlambda)
{
    bac_scene s;
    bac_scene_defaults(&s);
    bac_err err;
    assert_int_equal(bac_scene_set(&s, bac_param_find("sliding-law"), law, &err), BAC_OK);
    s.nrods = nrods;
    s.nlambda = nlambda;
    s.quality = BAC_QUALITY_PREVIEW;
    return s;
}

static void test_power_balance(void **state)
{
    (void)state;
    const char *laws[2] = {"wave", "tapered"};
    const double waves[3] = {0.2, 0.7, -0.4};
    for (int l = 0; l < 2; l++)
        for (int w = 0; w < 3; w++) {
            bac_scene s = scene(laws[l], 10, waves[w]);
            bac_err err;
            bac_period p;
            bac_body body;
            assert_int_equal(bac_period_compute(&s, NULL, &p, &err), BAC_OK);
            assert_int_equal(bac_body_init(&body, &s, &err), BAC_OK);
            assert_true(p.forces);
            const int I = s.nrods - 1;
            const double L = p.length;
            double pmax = 0.0, worst = 0.0;
            for (int k = 0; k < p.samples; k++)
                pmax = fmax(pmax, fabs(p.P[k]));
            for (int k = 0; k < p.samples; k++) {
                double dL[16], delivered = 0.0;
                bac_sliding_eval(&body.law, p.t[k], NULL, dL);
                for (int n = 0; n < I; n++)
                    delivered -= p.S_x[(size_t)k * I + n] * dL[n] / L; /* h/T -> L_c/T */
                worst = fmax(worst, fabs(delivered - p.P[k]));
            }
            print_message("%s N_lambda %+.1f: max |P + sum S dL/dt| = %.2g of max P %.4g; "
                          "|S_N| %.2g of S_max %.4g\n",
                          laws[l], waves[w], worst, pmax, p.S_N_max, p.S_max);
            assert_true(worst <= 1e-10 * pmax);
            assert_true(p.S_N_max <= 1e-10 * p.S_max);
            assert_true(p.S_rms > 0 && p.S_rms <= p.S_max);
            assert_true(p.S_max_interface >= 1 && p.S_max_interface <= I);
            bac_body_free(&body);
            bac_period_free(&p);
        }
}

static void test_moments_independent(void **state)
{
    (void)state;
    bac_scene s = scene("wave", 6, 0.5);
    bac_err err;
    bac_period p;
    bac_body body;
    assert_int_equal(bac_period_compute(&s, NULL, &p, &err), BAC_OK);
    assert_int_equal(bac_body_init(&body, &s, &err), BAC_OK);
    const int N = s.nrods, I = N - 1, nb = body.layout.blobs_per_rod, n = N * nb;
    const double L = p.length;
    double *pos = malloc(6 * (size_t)n * sizeof *pos), *w = pos + 3 * n;
    bac_solver *sv = bac_solver_new((size_t)n, body.layout.blob_radius, 1.0, &err);
    assert_non_null(sv);
    double worst = 0.0, mmax = 0.0;
    for (int k = 0; k < p.samples; k += 3) {
        double t = p.t[k], x[16];
        bac_body_shape(&body, t, pos, w);
        bac_body_rods(&body, t, x, NULL);
        bac_rigid r;
        assert_int_equal(bac_solver_solve(sv, (size_t)n, pos, w, &r, &err), BAC_OK);
        const double *lam = bac_solver_forces(sv);
        for (int c = 0; c < I; c++) {
            /* the moment of rods 1..c+1 on the fluid about their contact point */
            double cx = 0.5 * (x[c] + x[c + 1]), cz = c + 1 - 0.5 * N, m = 0.0;
            for (int b = 0; b < (c + 1) * nb; b++)
                m += (pos[3 * b + 2] - cz) * lam[3 * b] - (pos[3 * b] - cx) * lam[3 * b + 2];
            double got = p.S_M[(size_t)k * I + c] * L * L * L;
            worst = fmax(worst, fabs(got - m));
            mmax = fmax(mmax, fabs(m));
        }
    }
    print_message("moments: max difference %.2g of max %.4g (internal units)\n", worst, mmax);
    assert_true(mmax > 0.0);
    assert_true(worst <= 1e-10 * mmax);
    bac_solver_free(sv);
    free(pos);
    bac_body_free(&body);
    bac_period_free(&p);
}

static void test_half_equals_full(void **state)
{
    (void)state;
    bac_scene s = scene("tapered", 12, 0.3);
    bac_err err;
    bac_period a, b;
    bac_period_opts full;
    bac_period_opts_default(&full);
    full.full_period = 1;
    assert_int_equal(bac_period_compute(&s, NULL, &a, &err), BAC_OK);
    assert_int_equal(bac_period_compute(&s, &full, &b, &err), BAC_OK);
    assert_int_equal(a.solves * 2, a.samples);
    assert_int_equal(b.solves, b.samples);
    const size_t m = (size_t)a.samples * (s.nrods - 1);
    for (size_t i = 0; i < m; i++) {
        ASSERT_ABS(a.S_x[i], b.S_x[i], 1e-12 * a.S_max);
        ASSERT_ABS(a.S_z[i], b.S_z[i], 1e-12 * a.S_max);
        ASSERT_ABS(a.S_M[i], b.S_M[i], 1e-12 * a.S_max);
    }
    ASSERT_REL(a.S_max, b.S_max, 1e-12);
    ASSERT_REL(a.S_rms, b.S_rms, 1e-12);
    bac_period_free(&a);
    bac_period_free(&b);
}

static void test_no_rods_no_forces(void **state)
{
    (void)state;
    bac_scene s;
    bac_scene_defaults(&s);
    bac_err err;
    assert_int_equal(bac_scene_set(&s, bac_param_find("body"), "flagellum", &err), BAC_OK);
    s.nrods = 20;
    s.nlambda = 1.0;
    s.quality = BAC_QUALITY_PREVIEW;
    bac_period p;
    assert_int_equal(bac_period_compute(&s, NULL, &p, &err), BAC_OK);
    assert_false(p.forces);
    assert_null(p.S_x);
    assert_true(isnan(p.R_circle));
    bac_period_free(&p);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_power_balance),
        cmocka_unit_test(test_moments_independent),
        cmocka_unit_test(test_half_equals_full),
        cmocka_unit_test(test_no_rods_no_forces),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
