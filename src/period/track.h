/*
 * track.h: a colony's measured motion against the prediction (docs/model.md
 * section 9): the centre of mass x, z and the orientation theta at times t
 * over one or more periods, in the model's units (t in T, lengths in L_c,
 * theta in rad; src/io/track_file.c converts from a file). The measurement
 * starts at the model's t = 0 (the same phase of the sliding).
 *
 * For every whole period [k, k + 1] inside the data (the track linearly
 * interpolated at the period ends) the measured displacement in the
 * colony's frame at the period's start, R(theta_k)^T (com(k+1) - com(k)),
 * and the measured turn theta(k+1) - theta(k) are averaged over the
 * periods and compared with the predicted displacement d = com(T) (the
 * model's body frame at t = 0 is the lab's) and dtheta. Nothing prints.
 */
#ifndef BAC_TRACK_H
#define BAC_TRACK_H

#include "core/bac_err.h"
#include "period/period.h"

typedef struct bac_track_result {
    int periods;            /* whole periods in the data */
    double d_measured[2];   /* mean displacement a period, colony frame (x, z), L_c */
    double d_predicted[2];  /* the model's, L_c */
    double d_error;         /* |predicted - measured|, L_c */
    double dtheta_measured; /* mean turn a period, rad */
    double dtheta_error;    /* predicted - measured, rad */
} bac_track_result;

/* n >= 2 rows, t strictly increasing. BAC_EINPUT when the data hold no
 * whole period. */
bac_status bac_track_compare(const bac_period *p, int n, const double *t, const double *x,
                             const double *z, const double *theta, bac_track_result *out,
                             bac_err *err);

#endif
