/*
 * test_tui_evolve.c: the explorer's evolve mode over a long run, with no
 * terminal (src/tui/tui_evolve.c; the short checks, frame by frame, are
 * test_tui_threads.c's). A small colony (4 rods, preview) lying flat at
 * 1 L_c above the wall, run as fast as it goes past two spans of
 * TUI_EVO_SPAN periods and past TUI_EVO_HISTORY frames, against one
 * bac_evolve_run over the whole time:
 *
 *   - the history stays bounded (every frame kept, then every other one
 *     when full), on the output times, in order, from t = 0;
 *   - within the first span its points are the engine's (the same run);
 *   - after a span's end the next continues the colony where it was (its
 *     pose and its sliding's phase), so the points go on agreeing with the
 *     single run to the integrator's tolerance (rkck restarts its step
 *     there; the difference is measured below).
 * About 1.5 s.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "core/solver.h"
#include "evolve/evolve.h"
#include "io/evolve_files.h"
#include "model/scene.h"
#include "tui/tui.h"

#include "test_util.h"

#define PERIODS 185 /* past 2 spans, and 4440 frames > TUI_EVO_HISTORY */

static void nap(double seconds)
{
    struct timespec ts = {0, (long)(seconds * 1e9)};
    nanosleep(&ts, NULL);
}

static void test_long_run(void **state)
{
    (void)state;
    bac_scene sc;
    bac_scene_defaults(&sc);
    sc.nrods = 4;
    bac_rods_of(&sc)->aspect = 3;
    sc.quality = BAC_QUALITY_PREVIEW;
    bac_evolve_body b = {.scene = sc, .phase = 0.0};
    tui_evolve_start(1.0, &b.start);
    bac_evolve_opts o;
    tui_evolve_opts(&o, 1);
    o.periods = PERIODS;
    bac_evolve_result r;
    bac_err err;
    assert_int_equal(bac_evolve_run(&b, 1, &o, &r, &err), BAC_OK);

    tui_evolver *w = tui_evolver_start(&sc, 1.0, 1, 0, 0, &err);
    assert_non_null(w);
    tui_evo_snapshot sn;
    memset(&sn, 0, sizeof sn);
    double until = tui_now() + 120.0;
    do {
        nap(0.05);
        tui_evolver_snapshot(w, &sn);
    } while (sn.t < PERIODS - 2 && sn.state != TUI_EVO_FAILED && tui_now() < until);
    tui_evolver_set_paused(w, 1);
    tui_evolver_snapshot(w, &sn);
    assert_int_equal(sn.state, TUI_EVO_RUNNING);
    assert_true(sn.t >= PERIODS - 2);
    print_message("%ld frames to t = %.4g T, %d history points\n", sn.frames, sn.t, sn.n);

    /* bounded, in order, on the output times, from the start */
    assert_true(sn.n <= TUI_EVO_HISTORY && sn.n > TUI_EVO_HISTORY / 2);
    assert_true(sn.ht[0] == 0.0 && sn.hz[0] == 1.0);
    assert_true(sn.ht[sn.n - 1] == sn.t && sn.hz[sn.n - 1] == sn.x[2]);
    double first = 0, later = 0;
    for (int i = 0; i < sn.n; i++) {
        double k = sn.ht[i] * TUI_EVO_STEPS;
        ASSERT_ABS(k, round(k), 1e-9);
        if (i > 0) { /* every frame, then every other one: at most 2 apart */
            double gap = round(k) - round(sn.ht[i - 1] * TUI_EVO_STEPS);
            assert_true(gap >= 1 && gap <= 2);
        }
        size_t row = (size_t)round(k);
        if (row >= r.nrows)
            continue;
        const bac_pose *p = &r.pose[row];
        double d = fmax(fmax(fabs(sn.hx[i] - p->x[0]), fabs(sn.hy[i] - p->x[1])),
                        fabs(sn.hz[i] - p->x[2]));
        d = fmax(d, fabs(sn.htilt[i] - bac_evolve_tilt(p)) * M_PI / 180.0);
        if (sn.ht[i] <= TUI_EVO_SPAN)
            first = fmax(first, d);
        else
            later = fmax(later, d);
    }
    print_message("against one bac_evolve_run: largest difference %.3g in the first span, "
                  "%.3g after (L_c; tilt in rad)\n", first, later);
    ASSERT_ABS(first, 0.0, 1e-13); /* the same run: measured 0 */
    /* the next spans: the colony continued, to rkck's tolerance (1e-6 a
     * step): measured 5.8e-6 (2026-12-21); with the spans restarted from
     * the start pose instead it was 4.79 (tried) */
    ASSERT_ABS(later, 0.0, 1e-4);
    assert_int_equal(tui_evolver_stop(w, 2.0), 0);
    tui_evo_snapshot_free(&sn);
    bac_evolve_result_free(&r);
}

int main(void)
{
    bac_blas_set_threads(1);
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_long_run),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
