/*
 * test_gait.c: the gait families (src/study/gait.c, docs/model.md section 11).
 *
 * - The family step at dphi = 2 pi N_lambda / (N - 1) is the seed study's
 *   sine wave: its table, read by the law "table" (trigonometric
 *   interpolation, exact for a sine from 3 rows on), gives the sine law's
 *   U_swim and eta at the same samples to round-off (measured 4e-16;
 *   asserted 1e-12); phases at phi_n = (n - 1) dphi and harmonics with one
 *   harmonic are the same member.
 * - Every member keeps the cells overlapping: max |L_n| over the table is
 *   A = alpha L_r (the harmonics' waveform scaled to peak 1, 4096 phases:
 *   the rows can only fall short of it, by less than 1e-3 here).
 * - The objective is the period's: eta, |dtheta|; any phases of a sine keep
 *   the half-period mirror and do not turn (1e-12), an even harmonic does.
 * - The family interfaces (every interface its own peak, phase and
 *   harmonics): its count 2 K_h (N - 1) - 1; the sine wave as its member
 *   from bac_gait_bounds (every family's start) is the sine law again
 *   (1e-12), at K_h = 1 and 2; a peak r_n is that interface's max |L_n|
 *   (r_n A, the 256 rows short of it by less than 1e-3), the others keep A.
 * - A member of one family embedded in a family that holds it (step in any,
 *   phases and harmonics in interfaces, fewer harmonics in more) is the same
 *   sliding: its period again to 1e-12; one that does not hold it (phases
 *   as harmonics, three harmonics in two) is refused.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <math.h>
#include <stdlib.h>

#include "study/gait.h"
#include "period/period.h"
#include "test_util.h"

static const double PI = 3.14159265358979323846;

static bac_scene scene8(void)
{
    bac_scene s;
    bac_scene_defaults(&s);
    s.nrods = 8;
    s.nlambda = 0.3;
    s.quality = BAC_QUALITY_PREVIEW;
    s.samples = 48;
    return s;
}

/* The scene's sine law: its period, and its phase step. */
static double the_sine(const bac_scene *s, bac_period *sine)
{
    bac_err err;
    assert_int_equal(bac_period_compute(s, NULL, sine, &err), BAC_OK);
    return 2 * PI * s->nlambda / (s->nrods - 1);
}

static void test_step_is_the_sine(void **state)
{
    (void)state;
    bac_scene s = scene8();
    bac_err err;
    bac_period sine;
    double dphi = the_sine(&s, &sine);
    bac_gait step = {.family = BAC_GAIT_STEP, .objective = BAC_GAIT_ETA};
    bac_gait harm = {.family = BAC_GAIT_HARMONICS, .harmonics = 1, .objective = BAC_GAIT_ETA};
    bac_gait ph = {.family = BAC_GAIT_PHASES, .objective = BAC_GAIT_ETA};
    assert_int_equal(bac_gait_nparams(&step, 8), 1);
    assert_int_equal(bac_gait_nparams(&ph, 8), 6);
    assert_int_equal(bac_gait_nparams(&harm, 8), 1);
    double xp[6];
    for (int n = 0; n < 6; n++)
        xp[n] = (n + 1) * dphi;
    const bac_gait *g[3] = {&step, &harm, &ph};
    const double *x[3] = {&dphi, &dphi, xp};
    for (int i = 0; i < 3; i++) {
        double v;
        bac_period p;
        assert_int_equal(bac_gait_value(g[i], &s, x[i], &v, &p, &err), BAC_OK);
        print_message("family %d: U_swim %.15f (sine %.15f), eta %.3e\n", (int)g[i]->family,
                      p.U_swim, sine.U_swim, p.eta);
        ASSERT_REL(p.U_swim, sine.U_swim, 1e-12);
        ASSERT_REL(p.eta, sine.eta, 1e-12);
        ASSERT_REL(v, sine.eta, 1e-12);
        bac_period_free(&p);
    }
    bac_period_free(&sine);
}

static void test_members_keep_overlap(void **state)
{
    (void)state;
    bac_scene s = scene8();
    bac_gait harm = {.family = BAC_GAIT_HARMONICS, .harmonics = 3};
    double x[5] = {0.4, 0.7, 1.1, 0.3, -0.6};
    bac_sliding_data tab;
    bac_err err;
    assert_int_equal(bac_gait_table(&harm, &s, x, 256, &tab, &err), BAC_OK);
    double A = bac_sliding_of(&s)->amplitude * bac_rods_of(&s)->aspect, m = 0.0;
    for (int i = 0; i < tab.rows * tab.interfaces; i++)
        m = fmax(m, fabs(tab.L[i]));
    print_message("harmonics 3: max |L_n| %.6f of A %.6f\n", m, A);
    assert_true(m <= A * (1 + 1e-12));
    assert_true(m > A * (1 - 1e-3));
    bac_gait_table_free(&tab);
    /* two near-equal maxima of the waveform (found by a review's search):
     * refining only the grid's best missed the peak by 6.4e-7 of A; every
     * local maximum is refined now, 2^16 rows see it */
    bac_scene s3 = s;
    s3.nrods = 3;
    bac_gait h4 = {.family = BAC_GAIT_HARMONICS, .harmonics = 4};
    const double x4[7] = {0.3, 0.39961099689808255, -1.0672507664554571, 0.17496470509793838,
                          0.89828379121238111, 0.98120655770469756, -1.283539876522678};
    assert_int_equal(bac_gait_table(&h4, &s3, x4, 1 << 16, &tab, &err), BAC_OK);
    m = 0.0;
    for (int i = 0; i < tab.rows * tab.interfaces; i++)
        m = fmax(m, fabs(tab.L[i]));
    print_message("harmonics 4, near-equal maxima: max |L_n| / A - 1 = %.2e\n", m / A - 1);
    assert_true(m <= A * (1 + 1e-12));
    assert_true(m > A * (1 - 1e-6));
    bac_gait_table_free(&tab);
    /* too few rows for the highest harmonic is refused */
    assert_int_equal(bac_gait_table(&harm, &s, x, 5, &tab, &err), BAC_EINPUT);
}

static void test_objectives(void **state)
{
    (void)state;
    bac_scene s = scene8();
    /* any phases of a sine: L_n(t + T/2) = -L_n(t), the mirror, no turn
     * (measured ~1e-17, found with the whole period solved) */
    bac_gait ph = {.family = BAC_GAIT_PHASES, .objective = BAC_GAIT_TURN};
    double x[6] = {0.3, 1.9, 0.2, 2.5, 0.9, 1.4};
    double v;
    bac_period p;
    bac_err err;
    assert_int_equal(bac_gait_value(&ph, &s, x, &v, &p, &err), BAC_OK);
    print_message("phases: |dtheta| %.3g, eta %.3e\n", v, p.eta);
    ASSERT_ABS(v, 0.0, 1e-12);
    bac_gait eta = ph;
    eta.objective = BAC_GAIT_ETA;
    ASSERT_REL(bac_gait_objective_of(&eta, &p), p.eta, 1e-15);
    bac_period_free(&p);
    /* an even harmonic breaks it: the objective turn is the period's |dtheta| */
    bac_gait h2 = {.family = BAC_GAIT_HARMONICS, .harmonics = 2, .objective = BAC_GAIT_TURN};
    double xh[3] = {0.3, 0.3, 0.8};
    assert_int_equal(bac_gait_value(&h2, &s, xh, &v, &p, &err), BAC_OK);
    print_message("harmonics 2: |dtheta| %.6f\n", v);
    ASSERT_REL(v, fabs(p.dtheta), 1e-15);
    assert_true(v > 1e-3);
    bac_period_free(&p);
}

static void test_interfaces(void **state)
{
    (void)state;
    bac_scene s = scene8();
    bac_err err;
    bac_period sine;
    double dphi = the_sine(&s, &sine);
    const bac_gait fam[] = {{.family = BAC_GAIT_STEP},
                            {.family = BAC_GAIT_PHASES},
                            {.family = BAC_GAIT_HARMONICS, .harmonics = 3},
                            {.family = BAC_GAIT_INTERFACES, .harmonics = 1},
                            {.family = BAC_GAIT_INTERFACES, .harmonics = 2}};
    const int count[] = {1, 6, 5, 13, 27};
    for (int f = 0; f < 5; f++) {
        assert_int_equal(bac_gait_nparams(&fam[f], 8), count[f]);
        double lo[27], hi[27], x0[27], v;
        bac_gait_bounds(&fam[f], 8, dphi, lo, hi, x0);
        for (int i = 0; i < count[f]; i++)
            assert_true(lo[i] <= x0[i] && x0[i] <= hi[i] && lo[i] < hi[i]);
        bac_period p;
        assert_int_equal(bac_gait_value(&fam[f], &s, x0, &v, &p, &err), BAC_OK);
        print_message("family %d at the sine: U_swim %.15f (sine %.15f)\n", f, p.U_swim,
                      sine.U_swim);
        ASSERT_REL(p.U_swim, sine.U_swim, 1e-12);
        ASSERT_REL(p.eta, sine.eta, 1e-12);
        bac_period_free(&p);
    }
    bac_period_free(&sine);
    /* a peak of its own: interface 3 at r = 0.5, with a second harmonic */
    const bac_gait *g = &fam[4];
    double lo[27], hi[27], x[27];
    bac_gait_bounds(g, 8, dphi, lo, hi, x);
    x[2] = 0.5;
    for (int i = 13; i < 27; i += 2) {
        x[i] = 0.4;
        x[i + 1] = 0.3 * i;
    }
    bac_sliding_data tab;
    assert_int_equal(bac_gait_table(g, &s, x, 256, &tab, &err), BAC_OK);
    const double A = bac_sliding_of(&s)->amplitude * bac_rods_of(&s)->aspect;
    for (int n = 0; n < tab.interfaces; n++) {
        double m = 0.0, want = n == 2 ? 0.5 * A : A;
        for (int j = 0; j < tab.rows; j++)
            m = fmax(m, fabs(tab.L[(size_t)j * tab.interfaces + n]));
        assert_true(m <= want * (1 + 1e-12));
        assert_true(m > want * (1 - 1e-3));
    }
    bac_gait_table_free(&tab);
}

static void test_embed(void **state)
{
    (void)state;
    bac_scene s = scene8();
    bac_err err;
    const bac_gait step = {.family = BAC_GAIT_STEP}, ph = {.family = BAC_GAIT_PHASES},
                   h3 = {.family = BAC_GAIT_HARMONICS, .harmonics = 3},
                   i1 = {.family = BAC_GAIT_INTERFACES, .harmonics = 1},
                   i3 = {.family = BAC_GAIT_INTERFACES, .harmonics = 3},
                   i4 = {.family = BAC_GAIT_INTERFACES, .harmonics = 4};
    double xs[1] = {0.9}, xp[6] = {0.3, 1.9, 0.2, 2.5, 0.9, 1.4},
           xh[5] = {0.7, 0.3, 1.1, -0.36, -2.0}, xi[13], lo[13], hi[13];
    bac_gait_bounds(&i1, 8, 0.4, lo, hi, xi); /* a sine, then peaks of its own */
    for (int m = 0; m < 7; m++)
        xi[m] = 0.5 + 0.07 * m;
    const struct {
        const bac_gait *f, *t;
        const double *x;
    } pair[] = {{&step, &ph, xs}, {&step, &i4, xs}, {&ph, &i1, xp},
                {&h3, &i3, xh},   {&h3, &i4, xh},  {&i1, &i3, xi}};
    for (size_t k = 0; k < sizeof pair / sizeof pair[0]; k++) {
        double xt[64], va, vb;
        bac_period pa, pb;
        assert_int_equal(bac_gait_embed(pair[k].f, pair[k].x, pair[k].t, 8, xt, &err), BAC_OK);
        assert_int_equal(bac_gait_value(pair[k].f, &s, pair[k].x, &va, &pa, &err), BAC_OK);
        assert_int_equal(bac_gait_value(pair[k].t, &s, xt, &vb, &pb, &err), BAC_OK);
        print_message("embed %zu: U_swim %.15f and %.15f\n", k, pa.U_swim, pb.U_swim);
        ASSERT_REL(pb.U_swim, pa.U_swim, 1e-12);
        ASSERT_REL(pb.eta, pa.eta, 1e-12);
        bac_period_free(&pa);
        bac_period_free(&pb);
    }
    double xt[64];
    const bac_gait h2 = {.family = BAC_GAIT_HARMONICS, .harmonics = 2};
    assert_int_equal(bac_gait_embed(&ph, xp, &h3, 8, xt, &err), BAC_EINPUT);
    assert_int_equal(bac_gait_embed(&h3, xh, &h2, 8, xt, &err), BAC_EINPUT);
    assert_int_equal(bac_gait_embed(&i3, xt, &ph, 8, xt, &err), BAC_EINPUT);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_step_is_the_sine),
        cmocka_unit_test(test_members_keep_overlap),
        cmocka_unit_test(test_objectives),
        cmocka_unit_test(test_interfaces),
        cmocka_unit_test(test_embed),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
