/*
 * test_periods.c: a result's whole periods (src/evolve/periods.h) on
 * results made by hand, where every number is known:
 *
 * - the tilt of the body's plane against the wall: 90 degrees for the
 *   identity (the plane x-z standing), 0 for the turn by -90 degrees about
 *   x (lying flat, as `--orientation 1,-1,0,0`), the angle itself for a
 *   turn by t about x, for either sign and after a spin about z;
 * - the whole periods of a run cut short, the mean velocity over them;
 * - each period's turn and its mean (a steady spin about z by w a period:
 *   w each, w the mean);
 * - the settled height and tilt and their drifts by the definition of
 *   docs/commands.md (the mean of the last floor(W/2) period ends; the
 *   mean of the last max(1, floor(W/4)) minus the mean of the as many
 *   before), for W = 2 to 9, on heights k^2 (so every window is seen),
 *   to round-off; NAN with fewer than 2 whole periods.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "evolve/periods.h"
#include "test_util.h"

static const double PI = 3.14159265358979323846;

/* The turn by angle a about the unit axis (x, y, z) as a quaternion. */
static void quat(double a, double x, double y, double z, double q[4])
{
    q[0] = cos(a / 2);
    q[1] = sin(a / 2) * x;
    q[2] = sin(a / 2) * y;
    q[3] = sin(a / 2) * z;
}

static void test_tilt(void **state)
{
    (void)state;
    bac_pose p = {{0, 0, 1}, {1, 0, 0, 0}};
    ASSERT_ABS(bac_evolve_tilt(&p), 90.0, 1e-12);
    quat(-PI / 2, 1, 0, 0, p.q);
    ASSERT_ABS(bac_evolve_tilt(&p), 0.0, 1e-6); /* acos near 1: sqrt of round-off */
    for (double t = 10; t <= 80; t += 10) {
        double spin[4], tilt[4];
        quat((t - 90) * PI / 180, 1, 0, 0, tilt); /* from flat, tilted by t */
        memcpy(p.q, tilt, sizeof tilt);
        ASSERT_ABS(bac_evolve_tilt(&p), t, 1e-10);
        quat((90 - t) * PI / 180, 1, 0, 0, p.q); /* the other way */
        ASSERT_ABS(bac_evolve_tilt(&p), t, 1e-10);
        quat(0.7, 0, 0, 1, spin); /* a spin about the wall's normal keeps it */
        bac_quat_mul(spin, tilt, p.q);
        ASSERT_ABS(bac_evolve_tilt(&p), t, 1e-10);
    }
}

/* A result of one body: nrows rows, steps a period, the centre at row r
 * (0, -r, z(r)) and the pose turned by w r / steps about z. */
static void made(bac_evolve_result *r, size_t nrows, int steps, double (*z)(size_t, int),
                 double w)
{
    memset(r, 0, sizeof *r);
    r->nbodies = 1;
    r->nrows = nrows;
    r->wall = 1;
    r->t = calloc(nrows, sizeof *r->t);
    r->pose = calloc(nrows, sizeof *r->pose);
    assert_non_null(r->t);
    assert_non_null(r->pose);
    for (size_t k = 0; k < nrows; k++) {
        r->t[k] = (double)k / steps;
        r->pose[k].x[1] = -(double)k;
        r->pose[k].x[2] = z(k, steps);
        quat(w * (double)k / steps, 0, 0, 1, r->pose[k].q);
    }
}

/* The height k^2 at the end of period k (in between: anything). */
static double squares(size_t row, int steps)
{
    double k = (double)row / steps;
    return row % (size_t)steps ? -1.0 : k * k;
}

static void test_whole_periods_and_means(void **state)
{
    (void)state;
    bac_evolve_result r;
    made(&r, 3 * 4 + 3, 4, squares, 0.25); /* 3 whole periods and 3 rows of a fourth */
    assert_int_equal(bac_evolve_whole_periods(&r, 4), 3);
    double v[3];
    assert_int_equal(bac_evolve_mean_velocity(&r, 4, 0, v), 3);
    ASSERT_ABS(v[0], 0.0, 0.0);
    ASSERT_ABS(v[1], -4.0, 1e-15); /* y = -row: -steps a period */
    ASSERT_ABS(v[2], 3.0, 1e-15);  /* z from 0 to 9 in 3 */
    double d[3], db[3], ax[3];
    for (int k = 0; k < 3; k++) {
        ASSERT_ABS(bac_evolve_period_motion(&r, 4, 0, k, d, db, ax), 0.25, 1e-14);
        ASSERT_ABS(ax[2], 1.0, 1e-14);
        ASSERT_ABS(d[1], -4.0, 1e-15);
        ASSERT_ABS(d[2], (k + 1.0) * (k + 1.0) - k * k, 1e-14);
        /* in the body's frame at the start: the lab's turned back by its pose */
        double c = cos(0.25 * k), s = sin(0.25 * k);
        ASSERT_ABS(db[0], s * d[1], 1e-13);
        ASSERT_ABS(db[1], c * d[1], 1e-13);
    }
    ASSERT_ABS(bac_evolve_mean_turn(&r, 4, 0), 0.25, 1e-14);
    double h, t;
    bac_evolve_period_end(&r, 4, 0, 2, &h, &t);
    assert_true(h == 4.0);
    ASSERT_ABS(t, 90.0, 1e-12);
    bac_evolve_result_free(&r);
}

static void test_settled(void **state)
{
    (void)state;
    for (int W = 0; W <= 9; W++) {
        bac_evolve_result r;
        made(&r, (size_t)W * 3 + 1, 3, squares, 0.0);
        bac_evolve_settled s;
        bac_evolve_settle(&r, 3, 0, &s);
        assert_int_equal(s.whole, W);
        if (W < 2) {
            assert_true(isnan(s.height) && isnan(s.height_drift) && isnan(s.tilt));
            bac_evolve_result_free(&r);
            continue;
        }
        int n = W / 2, q = W / 4 > 1 ? W / 4 : 1;
        assert_int_equal(s.last, n);
        assert_int_equal(s.quarter, q);
        double mean = 0, late = 0, early = 0;
        for (int k = W - n + 1; k <= W; k++)
            mean += (double)k * k / n;
        for (int k = W - q + 1; k <= W; k++)
            late += (double)k * k / q;
        for (int k = W - 2 * q + 1; k <= W - q; k++)
            early += (double)k * k / q;
        ASSERT_REL(s.height, mean, 1e-15);
        ASSERT_REL(s.height_drift, late - early, 1e-14);
        ASSERT_ABS(s.tilt, 90.0, 1e-12); /* standing all along */
        ASSERT_ABS(s.tilt_drift, 0.0, 1e-12);
        bac_evolve_result_free(&r);
    }
    /* W = 8: the mean of periods 5 to 8, and (49 + 64 - 25 - 36) / 2 */
    bac_evolve_result r;
    made(&r, 8 * 3 + 1, 3, squares, 0.0);
    bac_evolve_settled s;
    bac_evolve_settle(&r, 3, 0, &s);
    ASSERT_REL(s.height, (25.0 + 36 + 49 + 64) / 4, 1e-15);
    ASSERT_REL(s.height_drift, 26.0, 1e-15);
    bac_evolve_result_free(&r);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_tilt),
        cmocka_unit_test(test_whole_periods_and_means),
        cmocka_unit_test(test_settled),
    };
    return cmocka_run_group_tests_name("periods", tests, NULL, NULL);
}
