/*
 * integrate.h: the poses of rigid bodies advanced in time, given their
 * velocities (docs/model.md section 13).
 *
 * A pose is a body's centre x and its orientation, a unit quaternion
 * q = (w, x, y, z) that turns body-frame vectors into lab-frame ones. The
 * caller's rate function gives, for every body at time t and the poses,
 * its lab-frame velocity U and angular velocity Omega; then
 *     dx/dt = U,    dq/dt = (1/2) (0, Omega) q
 * (the quaternion product, Omega on the left because it is the lab
 * frame's), and every quaternion is renormalised after each step.
 *
 * Methods (bac_integrator_method):
 *   midpoint  fixed step, order 2: the rates at the start, a half step,
 *             the rates there, the whole step with them (the explicit
 *             midpoint rule; the deterministic midpoint of the
 *             multiblob codes). 2 rate calls a step.
 *   rk4       fixed step, the classical Runge-Kutta method, order 4.
 *             4 rate calls a step.
 *   ab4       fixed step, the 4-step Adams-Bashforth method, order 4: the
 *             step from the rates at this and the last three steps, so 1
 *             rate call a step once it has them; started (and restarted
 *             whenever the step changes) by rk4.
 *   rkck      GSL's embedded Cash-Karp pair 4(5) (gsl_odeiv2_step_rkck),
 *             the step chosen by GSL's control so that the estimated
 *             error of every pose component in a step stays under tol
 *             (absolute: lengths in the caller's unit, quaternion
 *             components). 6 rate calls a step, rejected ones included.
 *             A rate call that fails (other than out of memory: a trial
 *             stage with a blob through the wall) rejects the step and
 *             halves it, down to dt_min (or 1e-12 of t), then the failure
 *             is the advance's; the fixed-step methods fail at once.
 * Every rate call is a mobility solve for the callers of section 12, so
 * the fixed-step methods are written here: GSL's rk4 (measured with GSL
 * 2.7.1) spends 11 rate calls a step on its step-doubling error estimate
 * and its rk2 3, where the methods need 4 and 2.
 *
 * A fixed-step advance from t to t_end takes n = ceil((t_end - t) / dt)
 * equal steps of (t_end - t) / n, so a period of K steps ends on the
 * period exactly.
 *
 * Errors: the rate function's status is passed on as it is (with its
 * message); a non-finite rate or pose is BAC_ENUM; a step GSL's control
 * shrinks below dt_min is BAC_ENUM naming the time and the step. GSL's
 * error handler is turned off (gsl_set_error_handler_off, once for the
 * process) the first time an integrator is made: the library reports
 * GSL's errors as values, never by aborting.
 *
 * Nothing here prints.
 */
#ifndef BAC_INTEGRATE_H
#define BAC_INTEGRATE_H

#include <stddef.h>

#include "core/bac_err.h"

typedef struct {
    double x[3]; /* centre, lab frame */
    double q[4]; /* unit quaternion w, x, y, z: body frame -> lab frame */
} bac_pose;

/* The velocities of the nbodies bodies at time t, poses given: vel[6 b ..
 * 6 b + 2] is body b's U, vel[6 b + 3 .. 6 b + 5] its Omega, lab frame. */
typedef bac_status (*bac_pose_rate_fn)(void *ctx, double t, const bac_pose *poses,
                                       double *vel, bac_err *err);

typedef enum {
    BAC_INTEGRATOR_MIDPOINT = 0,
    BAC_INTEGRATOR_RK4 = 1,
    BAC_INTEGRATOR_RKCK = 2,
    BAC_INTEGRATOR_AB4 = 3
} bac_integrator_method;

typedef struct {
    bac_integrator_method method;
    double dt;     /* fixed-step methods: the step; rkck: the first step */
    double tol;    /* rkck: the error allowed in a step, absolute (> 0) */
    double dt_min; /* rkck: the smallest step before giving up (>= 0) */
} bac_integrator_opts;

typedef struct {
    long steps;    /* steps taken */
    long rejected; /* rkck: steps its control rejected and retook */
    long rates;    /* calls of the rate function */
    double dt;     /* the last step */
} bac_integrator_stats;

typedef struct bac_integrator bac_integrator;

/* An integrator of nbodies poses; BAC_EINPUT for a method, dt, tol or
 * dt_min out of range, BAC_ENOMEM. */
bac_status bac_integrator_new(const bac_integrator_opts *opts, size_t nbodies,
                              bac_pose_rate_fn rate, void *ctx, bac_integrator **out,
                              bac_err *err);

/* Advance poses (nbodies of them) from *t to t_end > *t; *t is t_end on
 * success and the time reached on failure (the poses are then those of
 * that time). */
bac_status bac_integrator_advance(bac_integrator *self, double *t, double t_end,
                                  bac_pose *poses, bac_err *err);

bac_integrator_stats bac_integrator_stats_of(const bac_integrator *self);

void bac_integrator_free(bac_integrator *self); /* NULL is a no-op */

/* The method called name ("midpoint", "rk4", "rkck", "ab4"), -1 if none; its
 * name; the names joined by '|'. */
int bac_integrator_find(const char *name);
const char *bac_integrator_name(bac_integrator_method method);
const char *bac_integrator_words(void);

/* Quaternion helpers: the product a b, the rotation of v by unit q, and q
 * scaled to unit length (BAC_ENUM-worthy when |q| is 0 or not finite:
 * returns -1 and leaves q). */
void bac_quat_mul(const double a[4], const double b[4], double out[4]);
void bac_quat_rotate(const double q[4], const double v[3], double out[3]);
int bac_quat_normalise(double q[4]);

#endif
