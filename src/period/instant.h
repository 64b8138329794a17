/*
 * instant.h: the colony at any instant of a computed period, in the lab
 * frame, for pictures (the renderer, flow fields, chronophotographs).
 *
 * Given the scene and its bac_period (from bac_period_compute), the state
 * at time t (in T, any t >= 0, not only a sample) is: the body-frame shape
 * and forces from one free-swimmer solve at t mod T; the orientation
 * theta(t) and the centre of mass from the period's samples by
 * trigonometric interpolation (theta is periodic; the centre of mass is
 * periodic after its mean drift U_bar t is taken out, and moves by U_bar T
 * each period), so a movie of many periods costs one solve a frame.
 *
 * Units (docs/model.md section 1): lengths L_c, blob forces mu L_c^2 / T, so
 * bac_flow_velocity with the blob radius in L_c gives the fluid velocity
 * in L_c / T. The caller owns the arrays (bac_instant_free).
 *
 * Colony only: body flagellum is refused (BAC_EINPUT), the instant's rods
 * are the colony's. The colony anchored above a wall (a held body, docs/model.md
 * section 10) is solved with its own constraint and kernel and does not
 * move: theta = 0, the centre of mass at the origin, U = Omega = 0, and
 * the lab frame is the body frame (the wall the plane z = 0); flows of it
 * need the instant's kernel (the wall's).
 */
#ifndef BAC_INSTANT_H
#define BAC_INSTANT_H

#include "core/bac_err.h"
#include "period/period.h"
#include "model/scene.h"

typedef struct {
    double t, theta, com_x, com_z;   /* T, rad, L_c */
    double U[2], Omega;              /* lab-frame colony velocity (L_c/T), rate (1/T) */
    int nblobs;
    double blob_radius;              /* L_c */
    double *pos, *lambda;            /* 3 nblobs each, lab frame */
    int nrods;
    double rod_length, rod_radius;   /* L_c */
    double *rod_x, *rod_z, *rod_ax, *rod_az; /* nrods each */
    const bac_mobility *kernel;      /* the fluid's (the body's kernel): for the
                                        flow, bac_flow_velocity; NULL: RPY */
    void *kernel_copy;               /* owned: the kernel when it is an instance
                                        (body.h), copied with its data so that
                                        it outlives the body; else NULL */
} bac_instant;

bac_status bac_instant_at(const bac_scene *scene, const bac_period *p, double t,
                          bac_instant *out, bac_err *err);
void bac_instant_free(bac_instant *in); /* NULL is a no-op */

/* Orientation theta(t) from the period alone (no solve), rad: the
 * periodic part interpolated, plus dtheta t for a colony that turns. */
double bac_instant_theta(const bac_period *p, double t);

/* Centre of mass at time t from the period alone (no solve), L_c. */
void bac_instant_com(const bac_period *p, double t, double *x, double *z);

/* The same at n times t[i] into x[i], z[i], the interpolant prepared once:
 * O(K^2 + n K) instead of n times O(K^2) (path.csv, trajectories). The
 * values of bac_instant_com to the last bit. BAC_OK or BAC_ENOMEM. */
bac_status bac_instant_com_path(const bac_period *p, int n, const double *t, double *x,
                                double *z, bac_err *err);

#endif
