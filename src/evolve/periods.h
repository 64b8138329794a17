/*
 * periods.h: what a scene integrated in time did period by period
 * (docs/model.md section 13; docs/commands.md "evolve", periods.csv and
 * summary.json): each whole period's displacement and turn, a body's
 * height above the wall and the tilt of its plane, the means over the
 * whole periods, and the settled height and tilt a sweep maps
 * (docs/commands.md "sweep", --evolve). From a result of bac_evolve_run
 * (evolve.h) alone; nothing is computed again and nothing prints.
 *
 * A whole period k (from 1) runs from output row (k - 1) steps to row
 * k steps; a run of P periods (or one cut short by a failure) has
 * W = floor((nrows - 1) / steps) of them.
 *
 * Settled (bac_evolve_settle), with the wall: the values at the ends of
 * the whole periods, v_1 .. v_W, and
 *     settled = the mean of the last n = floor(W / 2) of them
 *               (v_{W-n+1} .. v_W, summed in that order, divided by n),
 *     drift   = the mean of the last q = max(1, floor(W / 4)) minus the
 *               mean of the q before them (v_{W-2q+1} .. v_{W-q}),
 * for the height (the centre's z, L_c) and the tilt (degrees). A settled
 * value with a drift small beside it is where the motion holds; a large
 * drift says it has not settled in W periods. W >= 2 is needed for both;
 * with fewer they are NAN.
 *
 * Units: lengths in L_c, times in T, turns in rad, tilts in degrees.
 */
#ifndef BAC_EVOLVE_PERIODS_H
#define BAC_EVOLVE_PERIODS_H

#include <stddef.h>

#include "evolve/evolve.h"

/* The whole periods of a result (rows at multiples of steps). */
int bac_evolve_whole_periods(const bac_evolve_result *r, int steps);

/* Body b's mean velocity over the whole periods into v (L_c/T; 0 without
 * one), what summary.json and the text summary say; the whole periods. */
int bac_evolve_mean_velocity(const bac_evolve_result *r, int steps, size_t b, double v[3]);

/* Body b's period k (from 0: rows k steps to (k + 1) steps): the lab
 * displacement d of its centre, the same in the body's frame at the
 * period's start db (L_c), the turn's lab axis (0 0 0 for no turn); the
 * angle it turned by, rad in [0, pi]. */
double bac_evolve_period_motion(const bac_evolve_result *r, int steps, size_t b, int k,
                                double d[3], double db[3], double axis[3]);

/* Body b's mean turn per period over the whole periods (the sum of each
 * period's turn / W, in order; rad), summary.json's mean_turn_per_period;
 * 0 without a whole period. */
double bac_evolve_mean_turn(const bac_evolve_result *r, int steps, size_t b);

/* The angle between the body's plane (its frame's x-z plane) and the wall
 * z = 0, degrees in [0, 90]: 0 lying flat, 90 standing. */
double bac_evolve_tilt(const bac_pose *p);

/* Body b at the end of whole period k (from 1): its height (the centre's
 * z, L_c) and tilt (degrees), periods.csv's last two columns. */
void bac_evolve_period_end(const bac_evolve_result *r, int steps, size_t b, int k,
                           double *height, double *tilt);

/* Body b's settled height and tilt and their drifts (above). */
typedef struct {
    int whole;          /* W */
    int last, quarter;  /* n and q of the definition */
    double height, height_drift; /* L_c */
    double tilt, tilt_drift;     /* degrees */
} bac_evolve_settled;

void bac_evolve_settle(const bac_evolve_result *r, int steps, size_t b, bac_evolve_settled *s);

#endif
