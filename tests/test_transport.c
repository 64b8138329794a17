/*
 * test_transport.c: the Lagrangian picture of pumping (src/evolve/
 * transport.h, docs/model.md section 13): the volume the tracers seeded on
 * the half-plane x = X carry across it over one period equals Q_mean T,
 * the Eulerian flux of the period analysis (section 10), whatever X.
 *
 * The scene: the default colony anchored above the wall with a second
 * harmonic (waveform 1:1:0,2:0.3:0, amplitude 0.6), which pumps
 * (Q_mean = 0.70968 L_c^3/T at its 56 samples; 0.709634 converged). Its
 * rods sweep to about 5 L_c from the anchor, so the planes are past them.
 * Measured: at X = 8 L_c, n = 40, V = 0.70909 L_c^3 (0.08% under Q_mean
 * T), at X = 12 0.01% under; the check is 0.3%. The linear term alone (the
 * drift's flux, no Jacobian) is printed beside it.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "evolve/transport.h"
#include "period/period.h"

static bac_scene pumping(void)
{
    bac_scene s;
    bac_scene_defaults(&s);
    s.wall = 1;
    bac_sliding_of(&s)->amplitude = 0.6;
    bac_err err;
    assert_int_equal(bac_scene_set(&s, bac_param_find("waveform"), "1:1:0,2:0.3:0", &err),
                     BAC_OK);
    return s;
}

static double q_mean(const bac_scene *s)
{
    bac_period_opts o;
    bac_period_opts_default(&o);
    bac_period p;
    bac_err err;
    assert_int_equal(bac_period_compute(s, &o, &p, &err), BAC_OK);
    double q = p.Q_mean;
    bac_period_free(&p);
    return q;
}

static bac_transport across(const bac_scene *s, double X, int n)
{
    bac_evolve_body b = {.scene = *s, .start = {{0, 0, 0}, {1, 0, 0, 0}}};
    bac_evolve_opts o;
    bac_evolve_opts_default(&o);
    bac_transport_plane p;
    bac_transport_plane_default(&p);
    p.x = X;
    p.n = n;
    p.mirror_y = 1; /* the colony lies in the x-z plane */
    bac_transport t;
    bac_err err;
    bac_status st = bac_evolve_transport(&b, 1, &o, &p, &t, &err);
    if (st)
        print_error("%s\n", err.msg);
    assert_int_equal(st, BAC_OK);
    return t;
}

static void test_transport_is_q_mean(void **state)
{
    (void)state;
    bac_scene s = pumping();
    double Q = q_mean(&s);
    const double X[2] = {8.0, 12.0};
    for (int k = 0; k < 2; k++) {
        bac_transport t = across(&s, X[k], 40);
        double rel = t.volume / Q - 1.0;
        print_message("x = %g L_c, %zu tracers to %.0f L_c (%.2f s): V %.6f L_c^3 (patch %.6f, "
                      "its share %.6f; linear term %.6f), Q_mean T %.6f: %+.2e\n",
                      X[k], t.tracers, t.reach, t.seconds, t.volume, t.patch, t.inside,
                      t.linear, Q, rel);
        assert_true(fabs(rel) < 3e-3);
    }
}

/* The nodes converge: n = 24 against n = 40 at X = 8 (measured 0.70870 at
 * 40, 0.70862 at 80). */
static void test_transport_converges(void **state)
{
    (void)state;
    bac_scene s = pumping();
    bac_transport a = across(&s, 8.0, 24), b = across(&s, 8.0, 40);
    double d = fabs(a.patch - b.patch) / b.patch;
    print_message("n = 24: %.6f, n = 40: %.6f L_c^3 (%.1e apart)\n", a.patch, b.patch, d);
    assert_true(d < 2e-3);
}

static void test_transport_refused(void **state)
{
    (void)state;
    bac_scene s = pumping();
    bac_evolve_body b = {.scene = s, .start = {{0, 0, 0}, {1, 0, 0, 0}}};
    bac_evolve_opts o;
    bac_evolve_opts_default(&o);
    bac_transport_plane p;
    bac_transport_plane_default(&p);
    bac_transport t;
    bac_err err;
    p.n = 4;
    assert_int_equal(bac_evolve_transport(&b, 1, &o, &p, &t, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "got 4"));
    bac_transport_plane_default(&p);
    p.u_max = 1.0;
    assert_int_equal(bac_evolve_transport(&b, 1, &o, &p, &t, &err), BAC_EINPUT);
    /* a free colony in free space has no wall to pump along */
    bac_scene_defaults(&b.scene);
    b.scene.nrods = 6;
    b.scene.quality = BAC_QUALITY_PREVIEW;
    bac_transport_plane_default(&p);
    p.n = 8;
    o.periods = 0.25;
    assert_int_equal(bac_evolve_transport(&b, 1, &o, &p, &t, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "needs the wall"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_transport_is_q_mean),
        cmocka_unit_test(test_transport_converges),
        cmocka_unit_test(test_transport_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
