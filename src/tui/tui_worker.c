/*
 * tui_worker.c: the explorer's stepping thread (tui.h, part 2).
 *
 * Ownership and threads: the worker thread alone owns the bac_live and its
 * private trail; nothing else touches them. Everything shared lives in
 * struct tui_worker under one mutex `lock`: the requests the UI posts
 * (scene, reset, speed, pause, single steps, write, quit) and the
 * published tui_snapshot `pub`. The lock is never held across a solve, a
 * build or a file write: the worker copies what it needs, unlocks, works,
 * locks and publishes. So a reader (tui_worker_snapshot) waits at most for
 * a copy of a few kilobytes, and the UI never blocks on the solver.
 *
 * Pacing: at a target rate r the worker steps on a clock (deadline +=
 * 1/r; if it falls behind by more than a few steps it starts again from
 * now rather than bursting); at rate 0 it steps back to back. It sleeps on
 * the condition variable `wake` between steps, so a request takes effect
 * at once; one in the middle of a long solve takes effect when that solve
 * ends (bac_live_step cannot be interrupted).
 *
 * Jobs: w (write) and g (render) run on this thread between steps, in
 * the order asked; each result is the snapshot's next message (a ring of
 * TUI_MESSAGE_KEEP, so one that follows another at once is not lost).
 * The command summary.json records is built here from the period's own
 * scene (tui_run_command), the scene that was run.
 *
 * A scene change or reset rebuilds at once (the old bac_live is freed
 * first, to keep memory to one scene). A failed build or step is
 * published as the snapshot's error, and the worker waits for the next
 * scene: it never exits on its own.
 *
 * The sliding data (src/model/scene.h's ownership rule): every scene the
 * worker keeps owns a reference of its own (bac_scene_copy): the request
 * want_scene, the published pub.scene (the bac_live and the jobs borrow
 * it, on this thread), and each snapshot's copy (snapshot_copy retains,
 * tui_snapshot_free releases). So the caller may clear its scene while the
 * worker runs, and a worker left detached at exit reads nothing freed.
 *
 * Nothing here prints or touches the terminal.
 */
#include <limits.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "core/bac_clock.h"
#include "io/datapath.h"
#include "io/output.h"
#include "io/png.h"
#include "model/sliding_data.h"
#include "render/load.h"
#include "tui/tui.h"

#define RATE_WINDOW 64 /* step times kept to measure the rate */

struct tui_worker {
    pthread_t thread;
    pthread_mutex_t lock;
    pthread_cond_t wake; /* a request was posted */
    pthread_cond_t done; /* the thread is leaving */

    /* requests, under lock */
    bac_scene want_scene;
    int want_build;
    int paused;
    double target; /* steps/s, 0: as fast as possible */
    int steps_wanted;
    int quit;
    int want_write;
    char *render_dir; /* non-NULL: render the current instant there */
    unsigned long asks, write_ask, render_ask; /* w and g are served in the order asked */
    char *write_dir, *write_extra; /* malloc'd, owned by the worker struct */
    int exited;
    int detached;

    /* published, under lock */
    tui_snapshot pub;

    /* the worker thread's own */
    bac_period_opts opts;
    bac_live *live;
    bac_live_state st;
    double *tx, *tz; /* trail ring, TUI_TRAIL_MAX */
    int t_head, t_n;
    double stamps[RATE_WINDOW];
    int s_head, s_n;
    long steps;
};

double tui_now(void)
{
    return bac_clock_seconds();
}

/* Grow a group of arrays to hold n doubles each (shared capacity *cap).
 * 0 on success; on failure the arrays keep at least the old capacity. */
static int grow_group(double **arrays[], int count, int *cap, int n)
{
    if (n <= *cap)
        return 0;
    int c = n < 16 ? 16 : n;
    for (int i = 0; i < count; i++) {
        double *q = realloc(*arrays[i], (size_t)c * sizeof *q);
        if (!q)
            return -1;
        *arrays[i] = q;
    }
    *cap = c;
    return 0;
}

/* Size the snapshot's arrays for K samples, nrods rods, trail points;
 * a group that cannot be had is published empty. */
static void snapshot_size(tui_snapshot *s, int K, int nrods, int trail)
{
    double **k[] = {&s->omega, &s->uz, &s->q, &s->power};
    double **r[] = {&s->rod_x, &s->rod_z, &s->rod_ax, &s->rod_az};
    double **t[] = {&s->trail_x, &s->trail_z};
    s->K = grow_group(k, 4, &s->cap_K, K) ? 0 : K;
    s->nrods = grow_group(r, 4, &s->cap_rods, nrods) ? 0 : nrods;
    s->trail_n = grow_group(t, 2, &s->cap_trail, trail) ? 0 : trail;
}

void tui_snapshot_free(tui_snapshot *s)
{
    if (!s)
        return;
    free(s->omega);
    free(s->uz);
    free(s->q);
    free(s->power);
    free(s->rod_x);
    free(s->rod_z);
    free(s->rod_ax);
    free(s->rod_az);
    free(s->trail_x);
    free(s->trail_z);
    bac_scene_clear(&s->scene); /* its reference (snapshot_copy's) */
    memset(s, 0, sizeof *s);
}

/* Copy src's published fields and arrays into dst (arrays grown). */
static void snapshot_copy(tui_snapshot *dst, const tui_snapshot *src)
{
    snapshot_size(dst, src->K, src->nrods, src->trail_n);
    int K = dst->K, nr = dst->nrods, nt = dst->trail_n;
    if (K) {
        memcpy(dst->omega, src->omega, (size_t)K * sizeof(double));
        memcpy(dst->uz, src->uz, (size_t)K * sizeof(double));
        memcpy(dst->q, src->q, (size_t)K * sizeof(double));
        memcpy(dst->power, src->power, (size_t)K * sizeof(double));
    }
    if (nr) {
        memcpy(dst->rod_x, src->rod_x, (size_t)nr * sizeof(double));
        memcpy(dst->rod_z, src->rod_z, (size_t)nr * sizeof(double));
        memcpy(dst->rod_ax, src->rod_ax, (size_t)nr * sizeof(double));
        memcpy(dst->rod_az, src->rod_az, (size_t)nr * sizeof(double));
    }
    if (nt) {
        memcpy(dst->trail_x, src->trail_x, (size_t)nt * sizeof(double));
        memcpy(dst->trail_z, src->trail_z, (size_t)nt * sizeof(double));
    }
    /* the scalar fields, keeping dst's arrays and capacities; dst's scene
     * holds a reference of its own (the worker may drop src's) */
    tui_snapshot keep = *dst;
    *dst = *src;
    bac_sliding_data_retain(bac_sliding_of(&dst->scene)->sliding_table);
    bac_sliding_data_release(bac_sliding_of(&keep.scene)->sliding_table);
    dst->omega = keep.omega;
    dst->uz = keep.uz;
    dst->q = keep.q;
    dst->power = keep.power;
    dst->rod_x = keep.rod_x;
    dst->rod_z = keep.rod_z;
    dst->rod_ax = keep.rod_ax;
    dst->rod_az = keep.rod_az;
    dst->trail_x = keep.trail_x;
    dst->trail_z = keep.trail_z;
    dst->cap_K = keep.cap_K;
    dst->cap_rods = keep.cap_rods;
    dst->cap_trail = keep.cap_trail;
    dst->K = K;
    dst->nrods = nr;
    dst->trail_n = nt;
}

/* Under lock: publish the worker's live state into pub. */
static void publish(tui_worker *w)
{
    tui_snapshot *p = &w->pub;
    p->seq++;
    p->steps = w->steps;
    if (!w->live) {
        p->have_live = 0;
        snapshot_size(p, 0, 0, 0);
        return;
    }
    p->have_live = 1;
    p->st = w->st;
    snapshot_size(p, w->st.K, w->st.nrods, w->t_n);
    if (p->K) {
        memcpy(p->omega, bac_live_omega(w->live), (size_t)p->K * sizeof(double));
        memcpy(p->uz, bac_live_uz(w->live), (size_t)p->K * sizeof(double));
        memcpy(p->q, bac_live_q(w->live), (size_t)p->K * sizeof(double));
        memcpy(p->power, bac_live_power(w->live), (size_t)p->K * sizeof(double));
    }
    if (p->nrods)
        bac_live_rods(w->live, p->rod_x, p->rod_z, p->rod_ax, p->rod_az);
    for (int i = 0; i < p->trail_n; i++) {
        int j = (w->t_head - w->t_n + i + TUI_TRAIL_MAX) % TUI_TRAIL_MAX;
        p->trail_x[i] = w->tx[j];
        p->trail_z[i] = w->tz[j];
    }
    /* rate over the recent steps (up to 2 s back) */
    double now = tui_now();
    int n = 0;
    double oldest = now;
    for (int i = 0; i < w->s_n; i++) {
        double s = w->stamps[(w->s_head - 1 - i + RATE_WINDOW) % RATE_WINDOW];
        if (now - s > 2.0)
            break;
        oldest = s;
        n++;
    }
    if (n >= 2 && now > oldest)
        p->rate = (n - 1) / (w->stamps[(w->s_head - 1 + RATE_WINDOW) % RATE_WINDOW] - oldest);
    else if (w->st.step_seconds > 0 && n == 1)
        p->rate = 1.0 / w->st.step_seconds;
    else
        p->rate = 0;
}

static void trail_push(tui_worker *w, double x, double z)
{
    w->tx[w->t_head] = x;
    w->tz[w->t_head] = z;
    w->t_head = (w->t_head + 1) % TUI_TRAIL_MAX;
    if (w->t_n < TUI_TRAIL_MAX)
        w->t_n++;
}

/* Called with the lock held; returns with it held. */
static void build(tui_worker *w)
{
    bac_scene scene;
    bac_scene_copy(&scene, &w->want_scene); /* ours while unlocked: a new request may replace it */
    w->want_build = 0;
    w->pub.busy = TUI_BUSY_BUILD;
    w->pub.busy_since = tui_now();
    pthread_mutex_unlock(&w->lock);

    bac_live_free(w->live);
    w->live = NULL;
    bac_err err;
    err.msg[0] = '\0';
    bac_live *live = bac_live_new(&scene, &w->opts, &err);
    w->t_n = w->t_head = 0;
    w->s_n = w->s_head = 0;
    w->steps = 0;
    if (live) {
        bac_live_get(live, &w->st);
        trail_push(w, w->st.com_x, w->st.com_z);
    }

    pthread_mutex_lock(&w->lock);
    w->live = live;
    w->pub.generation++;
    bac_scene_clear(&w->pub.scene);
    w->pub.scene = scene; /* our reference, now the published scene's (the live borrows it) */
    if (live)
        w->pub.error[0] = '\0';
    else
        snprintf(w->pub.error, sizeof w->pub.error, "%s", err.msg[0] ? err.msg : "cannot plan the scene");
    w->pub.busy = TUI_BUSY_IDLE;
    publish(w);
}

/* Called with the lock held; returns with it held. */
/* Under lock: the next message (a result of w or g) into the ring. */
static void post_message(tui_worker *w, const char *msg)
{
    tui_snapshot *p = &w->pub;
    snprintf(p->messages[p->message_seq % TUI_MESSAGE_KEEP], TUI_MESSAGE_LEN, "%s", msg);
    p->message_seq++;
}

static void write_files(tui_worker *w)
{
    char *dir = w->write_dir, *extra = w->write_extra;
    w->write_dir = w->write_extra = NULL;
    w->want_write = 0;
    w->pub.jobs &= ~TUI_JOB_WRITE;
    w->pub.busy = TUI_BUSY_WRITE;
    w->pub.busy_since = tui_now();
    pthread_mutex_unlock(&w->lock);

    char msg[TUI_MESSAGE_LEN];
    const bac_period *p = w->live ? bac_live_period(w->live) : NULL;
    bac_err err;
    bac_status st = BAC_OK;
    if (!p) {
        snprintf(msg, sizeof msg, "nothing to write yet: no period has completed");
    } else if ((st = bac_out_result_prepare(dir, &err)) == BAC_OK) {
        /* the command that computes this period: its scene's flags */
        char *command = tui_run_command(&p->scene, extra);
        bac_provenance prov = {.command = command};
        char *summary = command ? bac_summary_json(p, &prov) : NULL;
        free(command);
        size_t len = 0;
        char *csv = bac_timeseries_csv(p, &len);
        bac_out_result *res = NULL;
        if (!summary || !csv)
            st = bac_fail(&err, BAC_ENOMEM, "output: out of memory");
        /* one result, as run --out's (src/io/output.h): both or neither */
        if (!st)
            st = bac_out_result_begin(dir, &bac_out_run_kind, &res, &err);
        if (!st)
            st = bac_out_result_write(res, "timeseries.csv", csv, len, &err);
        if (!st)
            st = bac_out_result_write(res, "summary.json", summary, strlen(summary), &err);
        if (st)
            bac_out_result_abort(res);
        else
            st = bac_out_result_commit(res, &err);
        free(summary);
        free(csv);
        if (!st)
            snprintf(msg, sizeof msg, "wrote %s/summary.json, %s/timeseries.csv (period %d)", dir,
                     dir, w->st.periods);
    }
    if (st)
        snprintf(msg, sizeof msg, "write failed: %s", err.msg);
    free(dir);
    free(extra);

    pthread_mutex_lock(&w->lock);
    post_message(w, msg);
    w->pub.busy = TUI_BUSY_IDLE;
}

/* Called with the lock held; returns with it held. One picture at the
 * current time: its own period (the same numbers as the live one), one
 * solve, the flow and streamlines, OpenGL through OSMesa, a PNG. */
static void render_frame(tui_worker *w)
{
    char *dir = w->render_dir;
    w->render_dir = NULL;
    w->pub.jobs &= ~TUI_JOB_RENDER;
    w->pub.busy = TUI_BUSY_RENDER;
    w->pub.busy_since = tui_now();
    bac_scene scene = w->pub.scene;
    double t = w->st.t;
    pthread_mutex_unlock(&w->lock);

    char msg[TUI_MESSAGE_LEN], shaders[PATH_MAX], cmap[PATH_MAX], path[PATH_MAX];
    bac_err err;
    bac_status st = BAC_OK;
    const bac_render_api *gl = NULL; /* the renderer module, loaded on the first render */
    if (!bac_data_find("shaders", shaders, sizeof shaders) ||
        !bac_data_find("assets/colormap_viridis.csv", cmap, sizeof cmap)) {
        st = bac_fail(&err, BAC_EINPUT, "cannot find shaders/ and assets/ (set BAC_DATA)");
    } else if (!(gl = bac_render_load(&err))) {
        st = BAC_EINPUT;
    } else if ((st = bac_out_prepare_dir(dir, &err)) == BAC_OK) {
        bac_picture *pic = gl->picture_new(&scene, 1280, 720, shaders, cmap, &err);
        st = pic ? gl->picture_draw(pic, t, NULL, &err) : BAC_EIO;
        if (!st) {
            snprintf(path, sizeof path, "%s/frame_t%.3f.png", dir, t);
            st = bac_png_write_rgba(path, 1280, 720, gl->picture_pixels(pic), &err);
        }
        gl->picture_free(pic);
    }
    if (st)
        snprintf(msg, sizeof msg, "render failed: %s", err.msg);
    else
        snprintf(msg, sizeof msg, "rendered %.900s (t = %.3f T)", path, t);
    free(dir);

    pthread_mutex_lock(&w->lock);
    post_message(w, msg);
    w->pub.busy = TUI_BUSY_IDLE;
}

/* Called with the lock held; returns with it held. */
static void step(tui_worker *w)
{
    w->pub.busy = TUI_BUSY_STEP;
    w->pub.busy_since = tui_now();
    pthread_mutex_unlock(&w->lock);

    bac_err err;
    bac_status st = bac_live_step(w->live, &err);
    double now = tui_now();
    if (!st) {
        bac_live_get(w->live, &w->st);
        trail_push(w, w->st.com_x, w->st.com_z);
        w->stamps[w->s_head] = now;
        w->s_head = (w->s_head + 1) % RATE_WINDOW;
        if (w->s_n < RATE_WINDOW)
            w->s_n++;
        w->steps++;
    }

    pthread_mutex_lock(&w->lock);
    w->pub.busy = TUI_BUSY_IDLE;
    if (!st)
        w->pub.error[0] = '\0';
    if (st) {
        snprintf(w->pub.error, sizeof w->pub.error, "%s", err.msg);
        w->paused = 1; /* do not repeat a failing solve */
        w->pub.paused = 1;
    }
    publish(w);
}

/* The condition variables run on CLOCK_MONOTONIC, like tui_now(). */
static struct timespec abs_time(double when)
{
    struct timespec ts;
    ts.tv_sec = (time_t)when;
    ts.tv_nsec = (long)((when - (double)ts.tv_sec) * 1e9);
    if (ts.tv_nsec >= 1000000000L) {
        ts.tv_sec++;
        ts.tv_nsec -= 1000000000L;
    }
    if (ts.tv_nsec < 0)
        ts.tv_nsec = 0;
    return ts;
}

static void wait_until(tui_worker *w, double when)
{
    if (when <= tui_now())
        return;
    struct timespec ts = abs_time(when);
    pthread_cond_timedwait(&w->wake, &w->lock, &ts);
}

static void *worker_main(void *arg)
{
    tui_worker *w = arg;
    double due = tui_now();
    pthread_mutex_lock(&w->lock);
    for (;;) {
        if (w->quit)
            break;
        if (w->want_build) {
            build(w);
            due = tui_now();
            continue;
        }
        if (w->want_write && !(w->render_dir && w->render_ask < w->write_ask)) {
            write_files(w);
            continue;
        }
        if (w->render_dir) {
            render_frame(w);
            continue;
        }
        if (!w->live) {
            pthread_cond_wait(&w->wake, &w->lock);
            continue;
        }
        if (w->steps_wanted > 0) {
            w->steps_wanted--;
            step(w);
            continue;
        }
        if (w->paused) {
            pthread_cond_wait(&w->wake, &w->lock);
            due = tui_now();
            continue;
        }
        if (w->target > 0) {
            double now = tui_now(), dt = 1.0 / w->target;
            if (now < due) {
                wait_until(w, due);
                continue; /* re-check the requests */
            }
            due += dt;
            if (due < now - 4 * dt)
                due = now; /* fell behind (slow steps): no burst */
        }
        step(w);
    }
    w->exited = 1;
    pthread_cond_broadcast(&w->done);
    /* detached (tui_worker_stop timed out): nobody frees w; the process is
     * leaving, and freeing under exit() would race its destructors */
    pthread_mutex_unlock(&w->lock);
    return NULL;
}

tui_worker *tui_worker_start(const bac_scene *scene, const bac_period_opts *opts,
                             double steps_per_second, int paused, bac_err *err)
{
    tui_worker *w = calloc(1, sizeof *w);
    if (!w) {
        bac_fail(err, BAC_ENOMEM, "tui: out of memory");
        return NULL;
    }
    w->tx = malloc(TUI_TRAIL_MAX * sizeof *w->tx);
    w->tz = malloc(TUI_TRAIL_MAX * sizeof *w->tz);
    if (!w->tx || !w->tz) {
        free(w->tx);
        free(w->tz);
        free(w);
        bac_fail(err, BAC_ENOMEM, "tui: out of memory");
        return NULL;
    }
    if (opts)
        w->opts = *opts;
    else
        bac_period_opts_default(&w->opts);
    bac_scene_copy(&w->want_scene, scene); /* the worker's own: the caller's may go */
    w->want_build = 1;
    w->target = steps_per_second > 0 ? steps_per_second : 0;
    w->paused = paused;
    bac_scene_copy(&w->pub.scene, scene);
    w->pub.paused = paused;
    w->pub.target = w->target;
    w->pub.busy = TUI_BUSY_BUILD;
    w->pub.busy_since = tui_now();
    pthread_mutex_init(&w->lock, NULL);
    pthread_condattr_t ca;
    pthread_condattr_init(&ca);
    pthread_condattr_setclock(&ca, CLOCK_MONOTONIC);
    pthread_cond_init(&w->wake, &ca);
    pthread_cond_init(&w->done, &ca);
    pthread_condattr_destroy(&ca);

    /* signals go to the UI thread: block them here, the worker inherits */
    sigset_t all, old;
    sigfillset(&all);
    pthread_sigmask(SIG_BLOCK, &all, &old);
    int rc = pthread_create(&w->thread, NULL, worker_main, w);
    pthread_sigmask(SIG_SETMASK, &old, NULL);
    if (rc) {
        bac_fail(err, BAC_ENOMEM, "tui: cannot start the worker thread: %s", strerror(rc));
        pthread_mutex_destroy(&w->lock);
        pthread_cond_destroy(&w->wake);
        pthread_cond_destroy(&w->done);
        bac_scene_clear(&w->want_scene);
        bac_scene_clear(&w->pub.scene);
        free(w->tx);
        free(w->tz);
        free(w);
        return NULL;
    }
    return w;
}

void tui_worker_set_scene(tui_worker *w, const bac_scene *scene)
{
    pthread_mutex_lock(&w->lock);
    bac_scene_clear(&w->want_scene);
    bac_scene_copy(&w->want_scene, scene);
    w->want_build = 1;
    w->steps_wanted = 0;
    pthread_cond_signal(&w->wake);
    pthread_mutex_unlock(&w->lock);
}

void tui_worker_reset(tui_worker *w)
{
    pthread_mutex_lock(&w->lock);
    w->want_build = 1; /* want_scene is the last scene asked for */
    w->steps_wanted = 0;
    pthread_cond_signal(&w->wake);
    pthread_mutex_unlock(&w->lock);
}

void tui_worker_set_speed(tui_worker *w, double sps)
{
    pthread_mutex_lock(&w->lock);
    w->target = sps > 0 ? sps : 0;
    w->pub.target = w->target;
    pthread_cond_signal(&w->wake);
    pthread_mutex_unlock(&w->lock);
}

void tui_worker_set_paused(tui_worker *w, int paused)
{
    pthread_mutex_lock(&w->lock);
    w->paused = paused != 0;
    w->pub.paused = w->paused;
    pthread_cond_signal(&w->wake);
    pthread_mutex_unlock(&w->lock);
}

void tui_worker_step(tui_worker *w)
{
    pthread_mutex_lock(&w->lock);
    if (w->steps_wanted < 1000)
        w->steps_wanted++;
    pthread_cond_signal(&w->wake);
    pthread_mutex_unlock(&w->lock);
}

static char *dup_or_null(const char *s)
{
    if (!s)
        return NULL;
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d)
        memcpy(d, s, n);
    return d;
}

void tui_worker_write(tui_worker *w, const char *dir, const char *extra)
{
    char *d = dup_or_null(dir ? dir : "bacillaria-out");
    char *c = dup_or_null(extra);
    pthread_mutex_lock(&w->lock);
    free(w->write_dir);
    free(w->write_extra);
    w->write_dir = d;
    w->write_extra = c;
    w->want_write = d != NULL;
    w->write_ask = ++w->asks;
    if (d)
        w->pub.jobs |= TUI_JOB_WRITE;
    pthread_cond_signal(&w->wake);
    pthread_mutex_unlock(&w->lock);
}

void tui_worker_render(tui_worker *w, const char *dir)
{
    char *d = dup_or_null(dir ? dir : "bacillaria-out");
    pthread_mutex_lock(&w->lock);
    free(w->render_dir);
    w->render_dir = d;
    w->render_ask = ++w->asks;
    if (d)
        w->pub.jobs |= TUI_JOB_RENDER;
    pthread_cond_signal(&w->wake);
    pthread_mutex_unlock(&w->lock);
}

void tui_worker_snapshot(tui_worker *w, tui_snapshot *out)
{
    pthread_mutex_lock(&w->lock);
    snapshot_copy(out, &w->pub);
    pthread_mutex_unlock(&w->lock);
}

int tui_worker_stop(tui_worker *w, double timeout)
{
    if (!w)
        return 0;
    pthread_mutex_lock(&w->lock);
    w->quit = 1;
    pthread_cond_signal(&w->wake);
    double until = tui_now() + (timeout > 0 ? timeout : 0);
    while (!w->exited) {
        double left = until - tui_now();
        if (left <= 0)
            break;
        struct timespec ts = abs_time(tui_now() + (left < 0.05 ? left : 0.05));
        pthread_cond_timedwait(&w->done, &w->lock, &ts);
    }
    if (!w->exited) {
        /* a long solve: leave it; the process is about to exit */
        w->detached = 1;
        pthread_mutex_unlock(&w->lock);
        pthread_detach(w->thread);
        return 1;
    }
    pthread_mutex_unlock(&w->lock);
    pthread_join(w->thread, NULL);
    bac_live_free(w->live);
    tui_snapshot_free(&w->pub); /* with pub.scene's reference */
    bac_scene_clear(&w->want_scene);
    free(w->write_dir);
    free(w->write_extra);
    free(w->render_dir);
    free(w->tx);
    free(w->tz);
    pthread_mutex_destroy(&w->lock);
    pthread_cond_destroy(&w->done);
    pthread_cond_destroy(&w->wake);
    free(w);
    return 0;
}
