/*
 * test_tui_threads.c: the explorer's worker thread (src/tui/tui_worker.c)
 * stepping a real bac_live while a fake UI thread (this one) reads
 * snapshots, with no terminal. About a second in all; run under
 * ThreadSanitizer by `make tsan`.
 *
 * Checked: steps happen and a period completes; every snapshot is one
 * consistent instant (its arrays match its sizes and scene, the centre of
 * mass is the mean of the rod centres, the last trail point is the centre
 * of mass, the rod axes are unit vectors); a parameter change mid-run
 * rebuilds with the new scene at once; pause, single step and write do
 * what they say (summary.json with S_max and the `bacillaria run` command
 * of the period's scene; a render and a write: both results kept, in
 * the order asked); a scene the model refuses is reported, not fatal; the
 * worker keeps references of its own to a scene's sliding data, so the
 * caller may clear its scene while the worker runs it.
 *
 * The evolve mode's worker (src/tui/tui_evolve.c) too: paused and stepped
 * frame by frame, every frame it publishes (time, centre, orientation,
 * tilt, the history's last point) is bac_evolve_run's for the same scene
 * and start at that output time; the start is lying flat at z0 (tilt 0,
 * every blob above the wall); a new height restarts from t = 0 there; a
 * start through the wall is reported, not fatal; it stops and joins.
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
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "core/solver.h"
#include "evolve/evolve.h"
#include "io/evolve_files.h"
#include "io/sliding_file.h"
#include "model/scene.h"
#include "model/sliding_data.h"
#include "tui/tui.h"

#include "test_util.h"

static void small_scene(bac_scene *s)
{
    bac_scene_defaults(s);
    s->nrods = 4;
    bac_rods_of(s)->aspect = 3;
    s->quality = BAC_QUALITY_PREVIEW;
}

static void nap(double seconds)
{
    struct timespec ts = {0, (long)(seconds * 1e9)};
    nanosleep(&ts, NULL);
}

/* One snapshot is one instant of one scene. */
static void check_consistent(const tui_snapshot *sn)
{
    if (!sn->have_live)
        return;
    const bac_live_state *st = &sn->st;
    assert_int_equal(sn->K, st->K);
    assert_int_equal(sn->nrods, st->nrods);
    assert_int_equal(sn->nrods, sn->scene.nrods);
    assert_true(st->k >= 0 && st->k < st->K);
    assert_true(sn->trail_n >= 1 && sn->trail_n <= TUI_TRAIL_MAX);
    ASSERT_ABS(sn->trail_x[sn->trail_n - 1], st->com_x, 1e-12);
    ASSERT_ABS(sn->trail_z[sn->trail_n - 1], st->com_z, 1e-12);
    double mx = 0, mz = 0;
    for (int n = 0; n < sn->nrods; n++) {
        mx += sn->rod_x[n] / sn->nrods;
        mz += sn->rod_z[n] / sn->nrods;
        ASSERT_ABS(hypot(sn->rod_ax[n], sn->rod_az[n]), 1.0, 1e-12);
    }
    ASSERT_ABS(mx, st->com_x, 1e-9);
    ASSERT_ABS(mz, st->com_z, 1e-9);
    for (int j = 0; j < sn->K; j++)
        assert_true(isfinite(sn->omega[j]) && isfinite(sn->uz[j]));
}

/* Read snapshots until cond holds or seconds pass; check each. */
typedef int (*cond_fn)(const tui_snapshot *, const void *);

static int wait_for(tui_worker *w, tui_snapshot *sn, cond_fn cond, const void *arg,
                    double seconds)
{
    double until = tui_now() + seconds;
    unsigned long seq = sn->seq, gen = sn->generation;
    do {
        tui_worker_snapshot(w, sn);
        assert_true(sn->seq >= seq);
        assert_true(sn->generation >= gen);
        seq = sn->seq;
        gen = sn->generation;
        check_consistent(sn);
        if (cond(sn, arg))
            return 1;
        nap(0.002);
    } while (tui_now() < until);
    return 0;
}

static int has_period(const tui_snapshot *sn, const void *arg)
{
    (void)arg;
    return sn->have_live && sn->st.have_period;
}

static int is_scene(const tui_snapshot *sn, const void *arg)
{
    const bac_scene *want = arg;
    return sn->have_live && sn->busy != TUI_BUSY_BUILD && sn->scene.nrods == want->nrods &&
           sn->scene.nlambda == want->nlambda && sn->steps > 0;
}

static int has_message(const tui_snapshot *sn, const void *arg)
{
    return sn->message_seq > *(const unsigned long *)arg;
}

static int has_error(const tui_snapshot *sn, const void *arg)
{
    (void)arg;
    return sn->error[0] && !sn->have_live && sn->busy == TUI_BUSY_IDLE;
}

/* The worker owns what it keeps of a scene (src/tui/tui_worker.c): its
 * copies of a scene with sliding data hold references of their own, so
 * the caller may clear its scene at once and the worker still runs the
 * data; the snapshot holds one too; stopping the worker and freeing the
 * snapshot drop them all. Before, the worker copied the scene by value and
 * read the caller's table: with the caller's reference dropped the count
 * was 1 (this test's own) here, and without it the worker read freed data. */
static void test_worker_owns_sliding_data(void **state)
{
    (void)state;
    double v[8 * 4]; /* 4 rods: t, L1..L3 in L_r, a travelling sine */
    for (int j = 0; j < 8; j++) {
        v[4 * j] = j / 8.0;
        for (int n = 1; n < 4; n++)
            v[4 * j + n] = 0.3 * sin(2 * M_PI * j / 8.0 + n);
    }
    bac_err err;
    bac_sliding_data *made;
    assert_int_equal(bac_sliding_data_from_array(v, 8, 4, 3.0, 0.0, 0, &made, &err), BAC_OK);
    bac_scene sc;
    small_scene(&sc); /* 4 rods, L_r = 3 h */
    bac_scene_take_sliding(&sc, made);
    /* to watch it */
    const bac_sliding_data *tab = bac_sliding_data_retain(bac_sliding_of(&sc)->sliding_table);
    tui_worker *w = tui_worker_start(&sc, NULL, 0, 0, &err);
    assert_non_null(w);
    bac_scene_clear(&sc); /* the caller's scene is gone */
    tui_snapshot sn;
    memset(&sn, 0, sizeof sn);
    assert_true(wait_for(w, &sn, has_period, NULL, 5.0));
    assert_ptr_equal(bac_sliding_of(&sn.scene)->sliding_table, tab);
    assert_true(isfinite(sn.st.U_swim) && sn.st.U_swim != 0);
    /* ours, the worker's request and published scene, the snapshot's */
    assert_int_equal(bac_sliding_data_refs(tab), 4);
    tui_snapshot_free(&sn);
    assert_int_equal(bac_sliding_data_refs(tab), 3);
    assert_int_equal(tui_worker_stop(w, 5.0), 0);
    assert_int_equal(bac_sliding_data_refs(tab), 1); /* only ours is left */
    bac_sliding_data_release(tab);
}

static void test_worker_steps_and_rebuilds(void **state)
{
    (void)state;
    bac_scene sc;
    small_scene(&sc);
    bac_err err;
    tui_worker *w = tui_worker_start(&sc, NULL, 0, 0, &err);
    assert_non_null(w);
    tui_snapshot sn;
    memset(&sn, 0, sizeof sn);

    assert_true(wait_for(w, &sn, has_period, NULL, 0.5));
    assert_true(sn.steps >= sn.st.K);
    assert_true(isfinite(sn.st.U_swim) && sn.st.U_swim != 0);
    assert_true(sn.rate > 0);
    unsigned long gen = sn.generation;

    /* mid-way: a new N and N_lambda; the worker rebuilds at once */
    bac_scene sc2 = sc;
    sc2.nrods = 5;
    sc2.nlambda = 0.4;
    tui_worker_set_scene(w, &sc2);
    assert_true(wait_for(w, &sn, is_scene, &sc2, 0.3));
    assert_true(sn.generation > gen);
    assert_int_equal(sn.nrods, 5);
    assert_true(wait_for(w, &sn, has_period, NULL, 0.5));
    assert_true(sn.scene.nlambda == 0.4);

    /* paused: no steps; a single step: one */
    tui_worker_set_paused(w, 1);
    nap(0.02);
    tui_worker_snapshot(w, &sn);
    long steps = sn.steps;
    nap(0.05);
    tui_worker_snapshot(w, &sn);
    assert_int_equal(sn.steps, steps);
    assert_true(sn.paused);
    tui_worker_step(w);
    double until = tui_now() + 0.3;
    do {
        nap(0.002);
        tui_worker_snapshot(w, &sn);
    } while (sn.steps == steps && tui_now() < until);
    assert_int_equal(sn.steps, steps + 1);
    check_consistent(&sn);

    /* a slow target rate is kept (about 50 steps/s, not thousands) */
    tui_worker_set_speed(w, 50);
    tui_worker_set_paused(w, 0);
    nap(0.01);
    tui_worker_snapshot(w, &sn);
    steps = sn.steps;
    nap(0.2);
    tui_worker_snapshot(w, &sn);
    assert_true(sn.steps - steps >= 3 && sn.steps - steps <= 20);
    tui_worker_set_speed(w, 0);

    /* write: the files of `run --out`, asked with a render that fails at
     * once (a folder that cannot be made): both results are kept, in the
     * order asked */
    char dir[] = "/tmp/bac_tui_writeXXXXXX";
    assert_non_null(mkdtemp(dir));
    unsigned long mseq = sn.message_seq;
    tui_worker_render(w, "/proc/bac_no_such/frames");
    tui_worker_write(w, dir, NULL);
    tui_worker_snapshot(w, &sn);
    assert_true(sn.jobs || sn.busy == TUI_BUSY_RENDER || sn.busy == TUI_BUSY_WRITE ||
                sn.message_seq > mseq); /* in hand from the request on */
    unsigned long two = mseq + 1;
    assert_true(wait_for(w, &sn, has_message, &two, 1.0));
    assert_int_equal(sn.message_seq, mseq + 2);
    assert_int_equal(sn.jobs, 0);
    const char *m1 = tui_snapshot_message(&sn, mseq + 1), *m2 = tui_snapshot_message(&sn, mseq + 2);
    assert_true(m1 && m2);
    assert_non_null(strstr(m1, "render failed")); /* served in the order asked */
    assert_non_null(strstr(m2, "wrote"));
    char path[256];
    struct stat stt;
    snprintf(path, sizeof path, "%s/summary.json", dir);
    assert_int_equal(stat(path, &stt), 0);
    assert_true(stt.st_size > 100);
    /* the summary: the forces between cells (not null), the command that
     * computes this period (sc2's flags), its numbers as they were set */
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    static char text[65536];
    size_t len = fread(text, 1, sizeof text - 1, f);
    text[len] = '\0';
    fclose(f);
    assert_null(strstr(text, "\"S_max\": null"));
    assert_non_null(strstr(text, "\"S_max\": "));
    assert_non_null(strstr(text, "\"command\": \"bacillaria run --nrods 5 --aspect 3 "
                                 "--nlambda 0.4 --quality preview\""));
    assert_non_null(strstr(text, "\"nlambda\": 0.4,"));
    assert_non_null(strstr(text, "\"aspect\": 3.0,"));
    unlink(path);
    snprintf(path, sizeof path, "%s/timeseries.csv", dir);
    assert_int_equal(stat(path, &stt), 0);
    unlink(path);
    rmdir(dir);

    /* a scene the model refuses: reported; then a good one recovers */
    bac_scene bad = sc;
    bad.nrods = 1;
    tui_worker_set_scene(w, &bad);
    assert_true(wait_for(w, &sn, has_error, NULL, 0.5));
    tui_worker_set_scene(w, &sc);
    assert_true(wait_for(w, &sn, is_scene, &sc, 0.5));
    assert_int_equal(sn.error[0], '\0');

    assert_int_equal(tui_worker_stop(w, 2.0), 0);
    tui_snapshot_free(&sn);
}

/* Many readers' worth of requests in a burst while stepping flat out. */
static void test_request_storm(void **state)
{
    (void)state;
    bac_scene sc;
    small_scene(&sc);
    bac_err err;
    tui_worker *w = tui_worker_start(&sc, NULL, 0, 0, &err);
    assert_non_null(w);
    tui_snapshot sn;
    memset(&sn, 0, sizeof sn);
    for (int i = 0; i < 200; i++) {
        bac_scene s = sc;
        s.nrods = 3 + i % 4;
        s.nlambda = 0.05 * (i % 7);
        if (i % 10 == 0)
            tui_worker_set_scene(w, &s);
        if (i % 13 == 0)
            tui_worker_set_paused(w, i % 2);
        if (i % 17 == 0)
            tui_worker_step(w);
        if (i % 19 == 0)
            tui_worker_reset(w);
        tui_worker_set_speed(w, i % 3 ? 0 : 500);
        tui_worker_snapshot(w, &sn);
        check_consistent(&sn);
        nap(0.0005);
    }
    tui_worker_set_paused(w, 0);
    assert_int_equal(tui_worker_stop(w, 2.0), 0);
    tui_snapshot_free(&sn);
    assert_int_equal(tui_worker_stop(NULL, 1.0), 0);
}

/* ---- the evolve mode's worker ---- */

typedef int (*evo_cond_fn)(const tui_evo_snapshot *, const void *);

/* Read snapshots until cond holds or seconds pass; each one consistent:
 * the history's last point is the frame, its times increasing. */
static int evo_wait(tui_evolver *w, tui_evo_snapshot *sn, evo_cond_fn cond, const void *arg,
                    double seconds)
{
    double until = tui_now() + seconds;
    do {
        tui_evolver_snapshot(w, sn);
        if (sn->frames > 0) {
            assert_true(sn->n >= 1 && sn->n <= TUI_EVO_HISTORY);
            assert_true(sn->ht[sn->n - 1] == sn->t && sn->hz[sn->n - 1] == sn->x[2]);
            assert_true(sn->htilt[sn->n - 1] == sn->tilt);
            for (int i = 1; i < sn->n; i++)
                assert_true(sn->ht[i] > sn->ht[i - 1]);
        }
        if (cond(sn, arg))
            return 1;
        nap(0.002);
    } while (tui_now() < until);
    return 0;
}

static int evo_frames(const tui_evo_snapshot *sn, const void *arg)
{
    return sn->frames == *(const long *)arg;
}

static int evo_generation(const tui_evo_snapshot *sn, const void *arg)
{
    return sn->generation == *(const unsigned long *)arg && sn->frames >= 1;
}

static int evo_failed(const tui_evo_snapshot *sn, const void *arg)
{
    (void)arg;
    return sn->state == TUI_EVO_FAILED;
}

static int evo_after_half(const tui_evo_snapshot *sn, const void *arg)
{
    return sn->generation == *(const unsigned long *)arg && sn->t >= 0.5;
}

static void test_evolver_frames(void **state)
{
    (void)state;
    bac_scene sc;
    small_scene(&sc);
    const double z0 = 1.0;
    /* the reference: the engine itself, one period */
    bac_evolve_body b = {.scene = sc, .phase = 0.0};
    tui_evolve_start(z0, &b.start);
    bac_evolve_opts o;
    tui_evolve_opts(&o, 1);
    o.periods = 1;
    bac_evolve_result r;
    bac_err err;
    assert_int_equal(bac_evolve_run(&b, 1, &o, &r, &err), BAC_OK);
    assert_int_equal((int)r.nrows, TUI_EVO_STEPS + 1);

    tui_evolver *w = tui_evolver_start(&sc, z0, 1, 0, 1, &err);
    assert_non_null(w);
    tui_evo_snapshot sn;
    memset(&sn, 0, sizeof sn);
    double worst = 0;
    for (long k = 0; k < (long)r.nrows; k++) {
        long want = k + 1;
        if (k > 0)
            tui_evolver_step(w);
        assert_true(evo_wait(w, &sn, evo_frames, &want, 10.0));
        const bac_pose *p = &r.pose[k];
        assert_true(sn.t == r.t[k]);
        for (int d = 0; d < 3; d++)
            worst = fmax(worst, fabs(sn.x[d] - p->x[d]));
        for (int d = 0; d < 4; d++)
            worst = fmax(worst, fabs(sn.q[d] - p->q[d]));
        ASSERT_ABS(sn.tilt, bac_evolve_tilt(p), 1e-12);
        assert_int_equal(sn.n, (int)want);
    }
    /* the same code on the same thread count: the same numbers (measured 0) */
    print_message("evolve worker against bac_evolve_run over a period: largest pose "
                  "difference %.3g\n", worst);
    ASSERT_ABS(worst, 0.0, 1e-13);
    assert_true(fabs(sn.x[2] - z0) > 1e-4); /* it moved */
    bac_evolve_result_free(&r);

    /* a new start height: from t = 0 there, lying flat, above the wall */
    unsigned long gen = sn.generation + 1;
    tui_evolver_set_scene(w, &sc, 2.0);
    assert_true(evo_wait(w, &sn, evo_generation, &gen, 10.0));
    assert_true(sn.t == 0.0 && sn.frames == 1 && sn.n == 1);
    assert_true(sn.x[0] == 0.0 && sn.x[1] == 0.0 && sn.x[2] == 2.0 && sn.height == 2.0);
    /* 0 to acos's round-off at 1: sqrt(2 eps) rad = 1.2e-6 deg (measured) */
    ASSERT_ABS(sn.tilt, 0.0, 1e-5);
    assert_true(sn.nblobs > 0 && sn.gap > 0);
    for (int i = 0; i < sn.nblobs; i++)
        ASSERT_ABS(sn.blob[3 * i + 2], 2.0, 0.5 / sc.nrods); /* flat: within a rod's h */
    /* running, as fast as it goes: it leaves z0 */
    tui_evolver_set_paused(w, 0);
    assert_true(evo_wait(w, &sn, evo_after_half, &gen, 20.0));
    /* it swims along the wall (about 0.5 L_c by t = T/2); its height may
     * be back near 2 at a half period, so the whole displacement counts */
    assert_true(hypot(hypot(sn.x[0], sn.x[1]), sn.x[2] - 2.0) > 1e-2);

    /* through the wall at the start: said, and a good start again after */
    tui_evolver_set_scene(w, &sc, 0.001);
    assert_true(evo_wait(w, &sn, evo_failed, NULL, 10.0));
    assert_non_null(strstr(sn.error, "evolve"));
    assert_int_equal((int)sn.frames, 0);
    gen = sn.generation + 1;
    tui_evolver_set_scene(w, &sc, z0);
    assert_true(evo_wait(w, &sn, evo_generation, &gen, 10.0));
    assert_int_equal(sn.state, TUI_EVO_RUNNING);
    assert_int_equal(tui_evolver_stop(w, 2.0), 0);
    tui_evo_snapshot_free(&sn);
}

int main(void)
{
    bac_blas_set_threads(1); /* small matrices; and keeps TSan to our threads */
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_worker_steps_and_rebuilds),
        cmocka_unit_test(test_worker_owns_sliding_data),
        cmocka_unit_test(test_request_storm),
        cmocka_unit_test(test_evolver_frames),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
