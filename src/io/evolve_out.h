/*
 * evolve_out.h: the files of `bacillaria evolve --out DIR` (docs/commands.md
 * "evolve", columns and units there): one result (output.h: bac_out_result)
 * of three files, summary.json the seal.
 *
 *   trajectory.csv  t,body,x,y,z,qw,qx,qy,qz: every body's pose at every
 *                   output time (t in T; the centre in L_c; the unit
 *                   quaternion from the body's frame to the lab's)
 *   periods.csv     body,period,dx,dy,dz,dx_body,dy_body,dz_body,turn,
 *                   axis_x,axis_y,axis_z: each whole period's displacement
 *                   of the centre in the lab frame and in the body's frame
 *                   at the period's start (L_c), the angle it turned by
 *                   (rad, in [0, pi]) and the axis (lab; 0 0 0 when the
 *                   turn is 0)
 *   summary.json    the integrator and its work, the solves' size, each
 *                   body's start and end poses, its mean velocity (L_c/T)
 *                   and mean turn per period over the whole periods, and
 *                   the record (program, version, commit, command)
 *
 * Numbers are written in the shortest form that reads back to the same
 * double. Nothing here touches the disk except through output.h; the
 * texts are malloc'd for the caller.
 */
#ifndef BAC_EVOLVE_OUT_H
#define BAC_EVOLVE_OUT_H

#include <stddef.h>

#include "evolve/evolve.h"
#include "io/output.h"

extern const bac_out_kind bac_out_evolve_kind;
extern const char *const bac_out_evolve_files[3]; /* the seal last */

/* The whole periods of a result (rows at multiples of steps). */
int bac_evolve_whole_periods(const bac_evolve_result *r, int steps);

char *bac_evolve_trajectory_csv(const bac_evolve_result *r, size_t *len);
char *bac_evolve_periods_csv(const bac_evolve_result *r, int steps, size_t *len);
char *bac_evolve_summary_json(const bac_evolve_result *r, const bac_evolve_opts *o,
                              const char *command);

#endif
