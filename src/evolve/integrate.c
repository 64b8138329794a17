/*
 * integrate.c: poses advanced in time, see integrate.h.
 *
 * The state is the poses themselves, 7 doubles a body (x, then q), the
 * layout GSL's steppers work on. The derivative is taken at the poses
 * with every quaternion scaled to unit length for the caller's rate
 * function, and dq/dt = (1/2) (0, Omega) q with q as it stands: the
 * equation extended to every q != 0, whose exact flow keeps |q| = 1, so
 * that the stages of a step need no renormalising and a method keeps its
 * order; the state is renormalised after each step.
 */
#include "evolve/integrate.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>
#include <stdio.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

_Static_assert(sizeof(bac_pose) == 7 * sizeof(double), "a pose is 7 packed doubles");

#define POSE_DIM 7

struct bac_integrator {
    bac_integrator_opts opts;
    size_t nbodies;
    bac_pose_rate_fn rate;
    void *ctx;
    bac_integrator_stats stats;
    bac_pose *unit;   /* the poses the rate function sees */
    double *vel;      /* 6 nbodies */
    double *k;        /* fixed-step stages: 4 x 7 nbodies */
    double *stage;    /* 7 nbodies */
    double *hist;     /* ab4: the rates at the last 4 steps, newest first (4 x 7 nbodies) */
    int nhist;        /* how many of them hold (0 to 4) */
    double hist_h;    /* the step they were taken with */
    gsl_odeiv2_step *step;
    gsl_odeiv2_control *control;
    gsl_odeiv2_evolve *evolve;
    bac_status failed; /* the rate function's, inside GSL */
    bac_err *err;
};

static const char *const names[] = {"midpoint", "rk4", "rkck", "ab4"};
#define NMETHODS (sizeof names / sizeof names[0])

int bac_integrator_find(const char *name)
{
    for (size_t i = 0; name && i < NMETHODS; i++)
        if (strcmp(name, names[i]) == 0)
            return (int)i;
    return -1;
}

const char *bac_integrator_name(bac_integrator_method method)
{
    return (size_t)method < NMETHODS ? names[method] : "?";
}

const char *bac_integrator_words(void) { return "midpoint|rk4|rkck|ab4"; }

void bac_quat_mul(const double a[4], const double b[4], double out[4])
{
    double r[4] = {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
                   a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
                   a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
                   a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
    memcpy(out, r, sizeof r);
}

void bac_quat_rotate(const double q[4], const double v[3], double out[3])
{
    /* v + 2 w (u x v) + 2 u x (u x v), u the vector part */
    const double *u = q + 1;
    double c[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    double cc[3] = {u[1] * c[2] - u[2] * c[1], u[2] * c[0] - u[0] * c[2], u[0] * c[1] - u[1] * c[0]};
    for (int i = 0; i < 3; i++)
        out[i] = v[i] + 2.0 * (q[0] * c[i] + cc[i]);
}

int bac_quat_normalise(double q[4])
{
    double n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!(n > 0.0) || !isfinite(n))
        return -1;
    for (int i = 0; i < 4; i++)
        q[i] /= n;
    return 0;
}

/* dy/dt at (t, y) into dy: the rates at the unit poses. */
static bac_status derivative(bac_integrator *self, double t, const double *y, double *dy,
                             bac_err *err)
{
    size_t nb = self->nbodies;
    memcpy(self->unit, y, nb * sizeof *self->unit);
    for (size_t b = 0; b < nb; b++)
        if (bac_quat_normalise(self->unit[b].q))
            return bac_fail(err, BAC_ENUM, "evolve: body %zu's orientation at t = %g is not a "
                                           "rotation (quaternion of length 0 or not finite)",
                            b + 1, t);
    self->stats.rates++;
    bac_status st = self->rate(self->ctx, t, self->unit, self->vel, err);
    if (st)
        return st;
    for (size_t b = 0; b < nb; b++) {
        const double *v = self->vel + 6 * b, *q = y + POSE_DIM * b + 3;
        for (int i = 0; i < 6; i++)
            if (!isfinite(v[i]))
                return bac_fail(err, BAC_ENUM, "evolve: body %zu's velocity at t = %g is not "
                                               "finite",
                                b + 1, t);
        double w[4] = {0.0, v[3], v[4], v[5]}, dq[4];
        bac_quat_mul(w, q, dq);
        double *d = dy + POSE_DIM * b;
        memcpy(d, v, 3 * sizeof *d);
        for (int i = 0; i < 4; i++)
            d[3 + i] = 0.5 * dq[i];
    }
    return BAC_OK;
}

static bac_status renormalise(bac_integrator *self, double t, bac_pose *poses, bac_err *err)
{
    for (size_t b = 0; b < self->nbodies; b++) {
        for (int i = 0; i < 3; i++)
            if (!isfinite(poses[b].x[i]))
                return bac_fail(err, BAC_ENUM, "evolve: body %zu's centre at t = %g is not "
                                               "finite",
                                b + 1, t);
        if (bac_quat_normalise(poses[b].q))
            return bac_fail(err, BAC_ENUM, "evolve: body %zu's orientation at t = %g is not a "
                                           "rotation",
                            b + 1, t);
    }
    return BAC_OK;
}

/* y + h sum_j a[j] k[j] into out (n values). */
static void combine(size_t n, const double *y, double h, const double *a, const double *k,
                    int nk, double *out)
{
    for (size_t i = 0; i < n; i++) {
        double s = 0.0;
        for (int j = 0; j < nk; j++)
            s += a[j] * k[(size_t)j * n + i];
        out[i] = y[i] + h * s;
    }
}

/* ab4's history: the rate at this step (in k) becomes the newest. */
static void remember(bac_integrator *self, const double *k, double h, size_t n)
{
    /* another step (not one that differs in its last bits, as the spans
     * between output times do): the old rates no longer fit */
    if (self->nhist > 0 && fabs(self->hist_h - h) > 1e-12 * h)
        self->nhist = 0;
    memmove(self->hist + n, self->hist, 3 * n * sizeof *self->hist);
    memcpy(self->hist, k, n * sizeof *k);
    self->hist_h = h;
    self->nhist = self->nhist < 4 ? self->nhist + 1 : 4;
}

/* One step of a fixed-step method from (t, y), y updated in place. */
static bac_status fixed_step(bac_integrator *self, double t, double h, double *y, bac_err *err)
{
    size_t n = POSE_DIM * self->nbodies;
    double *k = self->k, *s = self->stage;
    bac_status st;
    if ((st = derivative(self, t, y, k, err)))
        return st;
    if (self->opts.method == BAC_INTEGRATOR_AB4) {
        remember(self, k, h, n);
        if (self->nhist == 4) {
            combine(n, y, h, (const double[]){55.0 / 24, -59.0 / 24, 37.0 / 24, -9.0 / 24},
                    self->hist, 4, y);
            return BAC_OK;
        }
    }
    if (self->opts.method == BAC_INTEGRATOR_MIDPOINT) {
        combine(n, y, 0.5 * h, (const double[]){1.0}, k, 1, s);
        if ((st = derivative(self, t + 0.5 * h, s, k + n, err)))
            return st;
        combine(n, y, h, (const double[]){0.0, 1.0}, k, 2, y);
        return BAC_OK;
    }
    /* the classical RK4 */
    combine(n, y, 0.5 * h, (const double[]){1.0}, k, 1, s);
    if ((st = derivative(self, t + 0.5 * h, s, k + n, err)))
        return st;
    combine(n, y, 0.5 * h, (const double[]){0.0, 1.0}, k, 2, s);
    if ((st = derivative(self, t + 0.5 * h, s, k + 2 * n, err)))
        return st;
    combine(n, y, h, (const double[]){0.0, 0.0, 1.0}, k, 3, s);
    if ((st = derivative(self, t + h, s, k + 3 * n, err)))
        return st;
    combine(n, y, h, (const double[]){1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6}, k, 4, y);
    return BAC_OK;
}

static int gsl_rate(double t, const double y[], double dydt[], void *params)
{
    bac_integrator *self = params;
    self->failed = derivative(self, t, y, dydt, self->err);
    /* GSL_FAILURE: GSL restores y and t, and the step is retried smaller
     * (advance_gsl); out of memory is no step's fault */
    return !self->failed ? GSL_SUCCESS : self->failed == BAC_ENOMEM ? GSL_EBADFUNC : GSL_FAILURE;
}

static pthread_once_t gsl_once = PTHREAD_ONCE_INIT;
static void gsl_quiet(void) { gsl_set_error_handler_off(); }

static bac_status check_opts(const bac_integrator_opts *o, size_t nbodies, bac_err *err)
{
    if ((size_t)o->method >= NMETHODS)
        return bac_fail(err, BAC_EINPUT, "integrator: method must be one of %s, got %d",
                        bac_integrator_words(), (int)o->method);
    if (!(o->dt > 0.0) || !isfinite(o->dt))
        return bac_fail(err, BAC_EINPUT, "integrator: dt must be > 0, got %g", o->dt);
    if (o->method == BAC_INTEGRATOR_RKCK && (!(o->tol > 0.0) || !isfinite(o->tol)))
        return bac_fail(err, BAC_EINPUT, "integrator: tol must be > 0, got %g", o->tol);
    if (!(o->dt_min >= 0.0) || !isfinite(o->dt_min))
        return bac_fail(err, BAC_EINPUT, "integrator: dt_min must be >= 0, got %g", o->dt_min);
    if (nbodies == 0)
        return bac_fail(err, BAC_EINPUT, "integrator: no body to move");
    return BAC_OK;
}

bac_status bac_integrator_new(const bac_integrator_opts *opts, size_t nbodies,
                              bac_pose_rate_fn rate, void *ctx, bac_integrator **out,
                              bac_err *err)
{
    *out = NULL;
    bac_status st = check_opts(opts, nbodies, err);
    if (st)
        return st;
    pthread_once(&gsl_once, gsl_quiet);
    size_t n = POSE_DIM * nbodies;
    bac_integrator *self = calloc(1, sizeof *self);
    if (self) {
        self->unit = malloc(nbodies * sizeof *self->unit);
        self->vel = malloc(6 * nbodies * sizeof *self->vel);
        self->k = malloc(4 * n * sizeof *self->k);
        self->stage = malloc(n * sizeof *self->stage);
        self->hist = opts->method == BAC_INTEGRATOR_AB4 ? malloc(4 * n * sizeof *self->hist)
                                                        : NULL;
    }
    if (self && opts->method == BAC_INTEGRATOR_RKCK) {
        self->step = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rkck, n);
        self->control = gsl_odeiv2_control_standard_new(opts->tol, 0.0, 1.0, 0.0);
        self->evolve = gsl_odeiv2_evolve_alloc(n);
    }
    if (!self || !self->unit || !self->vel || !self->k || !self->stage ||
        (opts->method == BAC_INTEGRATOR_AB4 && !self->hist) ||
        (opts->method == BAC_INTEGRATOR_RKCK && (!self->step || !self->control || !self->evolve))) {
        bac_integrator_free(self);
        return bac_fail(err, BAC_ENOMEM, "integrator: out of memory for %zu bodies", nbodies);
    }
    self->opts = *opts;
    self->nbodies = nbodies;
    self->rate = rate;
    self->ctx = ctx;
    self->stats.dt = opts->dt;
    *out = self;
    return BAC_OK;
}

static bac_status advance_fixed(bac_integrator *self, double *t, double t_end, bac_pose *poses,
                                bac_err *err)
{
    double span = t_end - *t, t0 = *t;
    long n = (long)ceil(span / self->opts.dt * (1.0 - 1e-12));
    if (n < 1)
        n = 1;
    double h = span / (double)n;
    for (long i = 0; i < n; i++) {
        bac_status st = fixed_step(self, *t, h, (double *)(void *)poses, err);
        if (!st)
            st = renormalise(self, *t + h, poses, err);
        if (st)
            return st;
        self->stats.steps++;
        self->stats.dt = h;
        *t = i + 1 == n ? t_end : t0 + (double)(i + 1) * h;
    }
    return BAC_OK;
}

static bac_status advance_gsl(bac_integrator *self, double *t, double t_end, bac_pose *poses,
                              bac_err *err)
{
    gsl_odeiv2_system sys = {gsl_rate, NULL, POSE_DIM * self->nbodies, self};
    double *y = (double *)(void *)poses, h = self->stats.dt;
    self->err = err;
    while (*t < t_end) {
        self->failed = BAC_OK;
        size_t before = self->evolve->failed_steps;
        int gs = gsl_odeiv2_evolve_apply(self->evolve, self->control, self->step, &sys, t, t_end,
                                         &h, y);
        self->stats.rejected += (long)(self->evolve->failed_steps - before);
        if (self->failed == BAC_ENOMEM)
            return self->failed;
        if (self->failed) {
            /* a trial stage the rates cannot be had at (a blob through
             * the wall): the step was too long; half of it, down to
             * dt_min (or 1e-12 of the time, where a step no longer
             * moves it), then the failure is the integration's */
            h *= 0.5;
            self->stats.rejected++;
            gsl_odeiv2_step_reset(self->step);
            if (h < self->opts.dt_min || h < 1e-12 * fmax(1.0, fabs(*t))) {
                char inner[sizeof err->msg];
                snprintf(inner, sizeof inner, "%s", err->msg);
                return bac_fail(err, BAC_ENUM, "%s (the %s step halved to %g without getting "
                                               "past it)",
                                inner, bac_integrator_name(self->opts.method), h);
            }
            continue;
        }
        if (gs != GSL_SUCCESS)
            return bac_fail(err, BAC_ENUM, "evolve: the %s step failed at t = %g (%s)",
                            bac_integrator_name(self->opts.method), *t, gsl_strerror(gs));
        self->stats.steps++;
        self->stats.dt = h;
        bac_status st = renormalise(self, *t, poses, err);
        if (st)
            return st;
        if (h < self->opts.dt_min && *t < t_end)
            return bac_fail(err, BAC_ENUM, "evolve: the %s step fell to %g at t = %g, below "
                                           "dt_min %g (tol %g)",
                            bac_integrator_name(self->opts.method), h, *t, self->opts.dt_min,
                            self->opts.tol);
    }
    return BAC_OK;
}

bac_status bac_integrator_advance(bac_integrator *self, double *t, double t_end,
                                  bac_pose *poses, bac_err *err)
{
    if (!(t_end > *t) || !isfinite(t_end))
        return bac_fail(err, BAC_EINPUT, "integrator: t_end must be after t = %g, got %g", *t,
                        t_end);
    if (self->opts.method == BAC_INTEGRATOR_RKCK)
        return advance_gsl(self, t, t_end, poses, err);
    return advance_fixed(self, t, t_end, poses, err);
}

bac_integrator_stats bac_integrator_stats_of(const bac_integrator *self) { return self->stats; }

void bac_integrator_free(bac_integrator *self)
{
    if (!self)
        return;
    if (self->evolve)
        gsl_odeiv2_evolve_free(self->evolve);
    if (self->control)
        gsl_odeiv2_control_free(self->control);
    if (self->step)
        gsl_odeiv2_step_free(self->step);
    free(self->unit);
    free(self->vel);
    free(self->k);
    free(self->stage);
    free(self->hist);
    free(self);
}
