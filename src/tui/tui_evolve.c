/*
 * tui_evolve.c: the evolve mode's worker thread (tui.h, part 4): the free
 * colony above the wall integrated in time by bac_evolve_run
 * (src/evolve/evolve.h; docs/model.md section 13), its frames published
 * for the screen.
 *
 * Threads, as tui_worker.c: the thread alone runs the integration; what
 * is shared (the requests and the published snapshot) is under one mutex,
 * and a reader (tui_evolver_snapshot) waits only for a copy. The engine
 * calls on_frame at every output time, on this thread: it records the
 * frame (a few hundred numbers) and publishes it under the lock, then
 * paces: it waits there while paused (a single step lets one frame
 * through) or until the next frame is due at the asked rate. A scene
 * change or quit seen there makes it return a status, which stops the run
 * at that frame (evolve.h); the loop then starts again or leaves. So a
 * request takes effect within one frame's solves (a few ms at preview;
 * more near a contact, where the steps shrink).
 *
 * The integration goes on in spans of TUI_EVO_SPAN periods: each starts
 * from the last one's end pose with its phase advanced by the span, so
 * the sliding goes on where it was; the frames of the first span are
 * those of `bacillaria evolve` with the same flags (tui.h).
 * A failure of the integration (a blob through the wall: the repulsion
 * did not keep it off) is published as the error, and the worker waits
 * for a new scene.
 *
 * History: every frame's time, centre and tilt, up to TUI_EVO_HISTORY
 * points; when full, every other point is dropped and from then on only
 * every 2nd (4th, ...) frame is kept, so the whole run stays on the chart
 * at a bounded cost. The last point is always the frame just published.
 *
 * Nothing here prints or touches the terminal.
 */
#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "io/evolve_files.h"
#include "model/sliding_data.h"
#include "tui/tui.h"

#define RATE_WINDOW 64 /* frame times kept to measure the rate */

struct tui_evolver {
    pthread_t thread;
    pthread_mutex_t lock;
    pthread_cond_t wake; /* a request was posted */
    pthread_cond_t done; /* the thread is leaving */

    /* requests, under lock */
    bac_scene want_scene;
    double want_height;
    int want_build;
    int paused;
    double target; /* frames/s, 0: as fast as possible */
    int steps_wanted;
    int quit;
    int exited;

    /* published, under lock */
    tui_evo_snapshot pub;

    /* the thread's own (also read under lock by on_frame) */
    int threads;
    double t_offset; /* the span's start time */
    int span;        /* spans begun in this generation */
    int stopped;     /* on_frame stopped the run (a request, not a failure) */
    double due;      /* when the next frame may go */
    long every;      /* history stride: frames between kept points */
    long kept_at;    /* the frame (from 0) of the last kept point */
    int transient;   /* the history's last point is only the last frame's */
    double stamps[RATE_WINDOW];
    int s_head, s_n;
};

void tui_evolve_start(double height, bac_pose *p)
{
    *p = (bac_pose){{0.0, 0.0, height}, {1.0, -1.0, 0.0, 0.0}};
}

void tui_evolve_opts(bac_evolve_opts *o, int threads)
{
    bac_evolve_opts_default(o);
    o->method = BAC_INTEGRATOR_RKCK;
    o->tol = TUI_EVO_TOL;
    o->steps = TUI_EVO_STEPS;
    o->periods = TUI_EVO_SPAN;
    o->above_wall = 1;
    o->threads = threads;
}

/* ---- the snapshot's arrays ---- */

static int grow(double **a, int *cap, int n)
{
    if (n <= *cap)
        return 0;
    double *q = realloc(*a, (size_t)n * sizeof *q);
    if (!q)
        return -1;
    *a = q;
    *cap = n;
    return 0;
}

/* Room for n history points in s (all five arrays); 0 or -1. */
static int grow_history(tui_evo_snapshot *s, int n)
{
    if (n <= s->cap_n)
        return 0;
    double **a[] = {&s->ht, &s->hx, &s->hy, &s->hz, &s->htilt};
    for (int i = 0; i < 5; i++) {
        int cap = s->cap_n;
        if (grow(a[i], &cap, n))
            return -1;
    }
    s->cap_n = n;
    return 0;
}

void tui_evo_snapshot_free(tui_evo_snapshot *s)
{
    if (!s)
        return;
    free(s->blob);
    free(s->ht);
    free(s->hx);
    free(s->hy);
    free(s->hz);
    free(s->htilt);
    bac_scene_clear(&s->scene);
    memset(s, 0, sizeof *s);
}

static void snapshot_copy(tui_evo_snapshot *dst, const tui_evo_snapshot *src)
{
    tui_evo_snapshot keep = *dst;
    int nb = grow(&keep.blob, &keep.cap_blobs, 3 * src->nblobs) ? 0 : src->nblobs;
    int n = grow_history(&keep, src->n) ? 0 : src->n;
    if (nb)
        memcpy(keep.blob, src->blob, 3 * (size_t)nb * sizeof(double));
    const double *from[] = {src->ht, src->hx, src->hy, src->hz, src->htilt};
    double *to[] = {keep.ht, keep.hx, keep.hy, keep.hz, keep.htilt};
    for (int i = 0; i < 5 && n; i++)
        memcpy(to[i], from[i], (size_t)n * sizeof(double));
    *dst = *src; /* the scalars; then dst's own arrays and scene reference */
    bac_sliding_data_retain(bac_sliding_of(&dst->scene)->sliding_table);
    bac_sliding_data_release(bac_sliding_of(&keep.scene)->sliding_table);
    dst->blob = keep.blob;
    dst->cap_blobs = keep.cap_blobs;
    dst->nblobs = nb;
    dst->ht = keep.ht;
    dst->hx = keep.hx;
    dst->hy = keep.hy;
    dst->hz = keep.hz;
    dst->htilt = keep.htilt;
    dst->cap_n = keep.cap_n;
    dst->n = n;
}

/* ---- the frames (on the worker thread, under lock) ---- */

/* The history's last point is the frame; a point is kept every `every`
 * frames, and when the history is full every other one goes. */
static void history_push(tui_evolver *w, double t, const double *x, double tilt)
{
    tui_evo_snapshot *p = &w->pub;
    long frame = p->frames - 1;
    if (w->transient && p->n > 0)
        p->n--; /* the point of the frame before was only that: it gives way */
    int keep = p->n == 0 || frame - w->kept_at >= w->every;
    if (keep)
        w->kept_at = frame;
    w->transient = !keep;
    if (p->n == TUI_EVO_HISTORY) {
        int k = 0;
        for (int i = 0; i < p->n; i += 2, k++) {
            p->ht[k] = p->ht[i];
            p->hx[k] = p->hx[i];
            p->hy[k] = p->hy[i];
            p->hz[k] = p->hz[i];
            p->htilt[k] = p->htilt[i];
        }
        p->n = k;
        w->every *= 2;
    }
    if (grow_history(p, TUI_EVO_HISTORY))
        return;
    p->ht[p->n] = t;
    p->hx[p->n] = x[0];
    p->hy[p->n] = x[1];
    p->hz[p->n] = x[2];
    p->htilt[p->n] = tilt;
    p->n++;
}

static void rate_push(tui_evolver *w, double now)
{
    w->stamps[w->s_head] = now;
    w->s_head = (w->s_head + 1) % RATE_WINDOW;
    if (w->s_n < RATE_WINDOW)
        w->s_n++;
    int n = 0;
    double oldest = now;
    for (int i = 0; i < w->s_n; i++) {
        double s = w->stamps[(w->s_head - 1 - i + RATE_WINDOW) % RATE_WINDOW];
        if (now - s > 2.0)
            break;
        oldest = s;
        n++;
    }
    w->pub.rate = n >= 2 && now > oldest ? (n - 1) / (now - oldest) : 0.0;
}

/* The frame into the published snapshot. */
static void record(tui_evolver *w, double t, const bac_evolve_frame *f)
{
    tui_evo_snapshot *p = &w->pub;
    const bac_pose *pose = &f->pose[0];
    p->seq++;
    p->frames++;
    p->state = TUI_EVO_RUNNING;
    p->t = t;
    memcpy(p->x, pose->x, sizeof p->x);
    memcpy(p->q, pose->q, sizeof p->q);
    p->tilt = bac_evolve_tilt(pose);
    p->length = f->length;
    p->blob_radius = f->blob_radius / f->length;
    double low = INFINITY;
    int nb = grow(&p->blob, &p->cap_blobs, 3 * (int)f->nblobs) ? 0 : (int)f->nblobs;
    for (int i = 0; i < nb; i++) {
        for (int d = 0; d < 3; d++)
            p->blob[3 * i + d] = f->pos[3 * i + d] / f->length;
        low = fmin(low, f->pos[3 * i + 2] - f->blob_radius);
    }
    p->nblobs = nb;
    p->gap = low;
    history_push(w, t, pose->x, p->tilt);
    rate_push(w, tui_now());
}

/* Wait on c until when at the latest (tui_now(): the condition variables
 * run on CLOCK_MONOTONIC). */
static void timed_wait(pthread_cond_t *c, pthread_mutex_t *m, double when)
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
    pthread_cond_timedwait(c, m, &ts);
}

/* After a frame: 0 to go on to the next, 1 to stop the run (a new start
 * or quit was asked). Waits while paused, or until the next frame is due. */
static int pace(tui_evolver *w)
{
    for (;;) {
        if (w->quit || w->want_build)
            return 1;
        if (w->steps_wanted > 0) {
            w->steps_wanted--;
            w->due = tui_now();
            return 0;
        }
        if (w->paused) {
            w->pub.paused = 1;
            pthread_cond_wait(&w->wake, &w->lock);
            w->due = tui_now();
            continue;
        }
        if (!(w->target > 0))
            return 0;
        double now = tui_now(), dt = 1.0 / w->target;
        if (now < w->due) {
            timed_wait(&w->wake, &w->lock, w->due);
            continue; /* re-check the requests */
        }
        w->due += dt;
        if (w->due < now - 4 * dt)
            w->due = now; /* fell behind (slow frames): no burst */
        return 0;
    }
}

static bac_status on_frame(void *ctx, const bac_evolve_frame *f, bac_err *err)
{
    tui_evolver *w = ctx;
    if (f->row == 0 && w->span > 1)
        return BAC_OK; /* the start of a span is the last frame of the one before */
    pthread_mutex_lock(&w->lock);
    record(w, w->t_offset + f->t, f);
    int stop = pace(w);
    w->stopped = stop;
    pthread_mutex_unlock(&w->lock);
    return stop ? bac_fail(err, BAC_EINPUT, "tui: the integration starts again") : BAC_OK;
}

/* ---- the thread ---- */

/* The spans of one start, until a request stops it or it fails. Called
 * with the lock held; returns with it held. */
static void integrate(tui_evolver *w)
{
    bac_evolve_body b = {.phase = 0.0};
    bac_scene_copy(&b.scene, &w->want_scene); /* ours while unlocked */
    tui_evolve_start(w->want_height, &b.start);
    tui_evo_snapshot *p = &w->pub;
    bac_scene_clear(&p->scene);
    bac_scene_copy(&p->scene, &b.scene);
    p->height = w->want_height;
    p->generation++;
    p->state = TUI_EVO_PLANNING;
    p->error[0] = '\0';
    p->frames = 0;
    p->n = 0;
    p->nblobs = 0;
    p->t = 0.0;
    w->want_build = 0;
    w->t_offset = 0.0;
    w->span = 0;
    w->stopped = 0;
    w->every = 1;
    w->kept_at = 0;
    w->transient = 0;
    w->s_n = w->s_head = 0;
    w->due = tui_now();
    bac_evolve_opts o;
    tui_evolve_opts(&o, w->threads);
    o.frame = on_frame;
    o.frame_ctx = w;
    pthread_mutex_unlock(&w->lock);

    bac_status st = BAC_OK;
    bac_err err;
    while (!st) {
        bac_evolve_result r;
        w->span++;
        st = bac_evolve_run(&b, 1, &o, &r, &err);
        if (!st) { /* the next span from this one's end */
            b.start = r.pose[r.nrows - 1];
            b.phase += o.periods;
            pthread_mutex_lock(&w->lock);
            w->t_offset += o.periods;
            pthread_mutex_unlock(&w->lock);
        }
        bac_evolve_result_free(&r);
    }

    pthread_mutex_lock(&w->lock);
    if (!w->stopped) {
        p->state = TUI_EVO_FAILED;
        snprintf(p->error, sizeof p->error, "%s", err.msg);
        p->seq++;
    }
    bac_scene_clear(&b.scene);
}

static void *evolver_main(void *arg)
{
    tui_evolver *w = arg;
    pthread_mutex_lock(&w->lock);
    while (!w->quit) {
        if (w->want_build)
            integrate(w);
        else
            pthread_cond_wait(&w->wake, &w->lock);
    }
    w->exited = 1;
    pthread_cond_broadcast(&w->done);
    pthread_mutex_unlock(&w->lock);
    return NULL;
}

static void evolver_free(tui_evolver *w)
{
    pthread_mutex_destroy(&w->lock);
    pthread_cond_destroy(&w->wake);
    pthread_cond_destroy(&w->done);
    bac_scene_clear(&w->want_scene);
    tui_evo_snapshot_free(&w->pub);
    free(w);
}

tui_evolver *tui_evolver_start(const bac_scene *scene, double height, int threads,
                               double fps, int paused, bac_err *err)
{
    tui_evolver *w = calloc(1, sizeof *w);
    if (!w) {
        bac_fail(err, BAC_ENOMEM, "tui: out of memory");
        return NULL;
    }
    bac_scene_copy(&w->want_scene, scene);
    w->want_height = height;
    w->want_build = 1;
    w->threads = threads;
    w->target = fps > 0 ? fps : 0;
    w->paused = paused != 0;
    bac_scene_copy(&w->pub.scene, scene);
    w->pub.height = height;
    w->pub.paused = w->paused;
    w->pub.target = w->target;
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
    int rc = pthread_create(&w->thread, NULL, evolver_main, w);
    pthread_sigmask(SIG_SETMASK, &old, NULL);
    if (rc) {
        bac_fail(err, BAC_ENOMEM, "tui: cannot start the evolve thread: %s", strerror(rc));
        evolver_free(w);
        return NULL;
    }
    return w;
}

void tui_evolver_set_scene(tui_evolver *w, const bac_scene *scene, double height)
{
    pthread_mutex_lock(&w->lock);
    bac_scene_clear(&w->want_scene);
    bac_scene_copy(&w->want_scene, scene);
    w->want_height = height;
    w->want_build = 1;
    w->steps_wanted = 0;
    pthread_cond_signal(&w->wake);
    pthread_mutex_unlock(&w->lock);
}

void tui_evolver_set_speed(tui_evolver *w, double fps)
{
    pthread_mutex_lock(&w->lock);
    w->target = fps > 0 ? fps : 0;
    w->pub.target = w->target;
    w->due = tui_now();
    pthread_cond_signal(&w->wake);
    pthread_mutex_unlock(&w->lock);
}

void tui_evolver_set_paused(tui_evolver *w, int paused)
{
    pthread_mutex_lock(&w->lock);
    w->paused = paused != 0;
    w->pub.paused = w->paused;
    pthread_cond_signal(&w->wake);
    pthread_mutex_unlock(&w->lock);
}

void tui_evolver_step(tui_evolver *w)
{
    pthread_mutex_lock(&w->lock);
    if (w->steps_wanted < 1000)
        w->steps_wanted++;
    pthread_cond_signal(&w->wake);
    pthread_mutex_unlock(&w->lock);
}

void tui_evolver_snapshot(tui_evolver *w, tui_evo_snapshot *out)
{
    pthread_mutex_lock(&w->lock);
    snapshot_copy(out, &w->pub);
    pthread_mutex_unlock(&w->lock);
}

int tui_evolver_stop(tui_evolver *w, double timeout)
{
    if (!w)
        return 0;
    pthread_mutex_lock(&w->lock);
    w->quit = 1;
    pthread_cond_signal(&w->wake);
    double until = tui_now() + (timeout > 0 ? timeout : 0);
    while (!w->exited && tui_now() < until) {
        double next = tui_now() + 0.05;
        timed_wait(&w->done, &w->lock, next < until ? next : until);
    }
    if (!w->exited) {
        /* a long solve: leave it; the process is about to exit */
        pthread_mutex_unlock(&w->lock);
        pthread_detach(w->thread);
        return 1;
    }
    pthread_mutex_unlock(&w->lock);
    pthread_join(w->thread, NULL);
    evolver_free(w);
    return 0;
}
