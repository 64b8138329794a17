/*
 * track_file.h: a colony's measured motion from CSV, for bac_track_compare
 * (src/period/track.h).
 *
 * Format: a header t,x,z,theta (or t,com_x,com_z,theta, as run's own
 * path.csv), then rows: t in periods (or in seconds
 * when period_s > 0), x, z the centre of mass in L_c (or in metres when
 * L_c_m > 0), theta the orientation in rad, the lab frame of the model
 * (z along the colony's stacking at t = 0). t strictly increasing, at
 * least 2 rows, every cell a finite number; an error names file and line.
 * Arrays malloc'd (one block: t; free(*t) frees all).
 */
#ifndef BAC_TRACK_FILE_H
#define BAC_TRACK_FILE_H

#include "core/bac_err.h"

bac_status bac_track_file_read(const char *path, double period_s, double L_c_m, int *n,
                               double **t, double **x, double **z, double **theta,
                               bac_err *err);

#endif
