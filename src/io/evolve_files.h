/*
 * evolve_files.h: the files of `bacillaria evolve` (docs/commands.md
 * "evolve", columns and units there): the tracers it reads (--tracers
 * FILE) and what --out DIR writes, one result (output.h: bac_out_result)
 * of three or four files, summary.json the seal.
 *
 *   --tracers grid:X,Y,Z  a grid instead of a file: each axis a value or
 *                   from:to:count (count >= 2 evenly, both ends in), the
 *                   points x fastest, then y, then z (L_c, t = 0)
 *   --tracers FILE  one point a line, x,y,z in L_c (lab frame, t = 0);
 *                   an optional header line x,y,z; blank lines and lines
 *                   from '#' skipped; at most BAC_EVOLVE_TRACERS_MAX
 *                   points (a larger file is refused at the line past it,
 *                   without reading on); a regular file only
 *
 *   trajectory.csv  t,body,x,y,z,qw,qx,qy,qz: every body's pose at every
 *                   output time (t in T; the centre in L_c; the unit
 *                   quaternion from the body's frame to the lab's)
 *   periods.csv     body,period,dx,dy,dz,dx_body,dy_body,dz_body,turn,
 *                   axis_x,axis_y,axis_z: each whole period's displacement
 *                   of the centre in the lab frame and in the body's frame
 *                   at the period's start (L_c), the angle it turned by
 *                   (rad, in [0, pi]) and the axis (lab; 0 0 0 when the
 *                   turn is 0); above the wall also height (the centre's
 *                   z at the period's end, L_c) and tilt (the angle between
 *                   the body's plane, its frame's x-z plane, and the wall
 *                   at the period's end, degrees: 0 lying flat, 90
 *                   standing)
 *   tracers.csv     t,tracer,x,y,z: every tracer at every output time
 *                   (with tracers only; L_c)
 *   drift.csv       tracer,period,x,y,z,dx,dy,dz: each tracer's start of
 *                   every whole period and its displacement over it, the
 *                   Lagrangian drift (with tracers only; L_c)
 *   summary.json    the integrator and its work, the smallest gap between
 *                   bodies or to the wall at any solve (h, when, where;
 *                   null with one body and no wall) and whether the
 *                   repulsion acted, the solves' size, each
 *                   body's start and end poses, its mean velocity (L_c/T)
 *                   and mean turn per period over the whole periods, and
 *                   the record (program, version, commit, command)
 *
 * Numbers are written in the shortest form that reads back to the same
 * double. Nothing here touches the disk except through output.h; the
 * texts are malloc'd for the caller.
 */
#ifndef BAC_EVOLVE_FILES_H
#define BAC_EVOLVE_FILES_H

#include <stddef.h>

#include "evolve/evolve.h"
#include "evolve/periods.h" /* the per-period numbers the files write */
#include "io/output.h"

/* What evolve's own settings are, wherever they are given (the command's
 * flags, the library's API keys): the rows below store into it. */
typedef struct {
    bac_evolve_opts eo;
    double centre[3];      /* the body's start, L_c */
    double orientation[4]; /* body -> lab, normalised where used */
    double phase;          /* T */
    double shear;          /* u = G z e_x, 1/T: into eo.grad by bac_evolve_settings_flow */
    double extension;      /* u = E (x, 0, -z), 1/T: the same */
} bac_evolve_settings;

void bac_evolve_settings_default(bac_evolve_settings *s);
/* The shear and the extension into the options' gradient. */
void bac_evolve_settings_flow(bac_evolve_settings *s);

/* evolve's rows (core/param.h), offsets into bac_evolve_settings, ended by
 * a row whose name is NULL: periods, steps, integrator, tol, centre,
 * orientation, phase, shear, extension, above-wall, steric-strength, steric-range,
 * no-steric, lab-frame. The command's table
 * and the API read them (their help and ranges are here). */
extern const bac_param bac_evolve_rows[];

extern const bac_out_kind bac_out_evolve_kind;
extern const char *const bac_out_evolve_files[5]; /* the seal last */

/* The tracers of path into *pts (3 *n, malloc'd): BAC_EINPUT naming the
 * file and line, BAC_EIO, BAC_ENOMEM. */
bac_status bac_tracers_read(const char *path, double **pts, size_t *n, bac_err *err);

char *bac_evolve_trajectory_csv(const bac_evolve_result *r, size_t *len);
char *bac_evolve_tracers_csv(const bac_evolve_result *r, size_t *len);
char *bac_evolve_drift_csv(const bac_evolve_result *r, int steps, size_t *len);
char *bac_evolve_periods_csv(const bac_evolve_result *r, int steps, size_t *len);
char *bac_evolve_summary_json(const bac_evolve_result *r, const bac_evolve_opts *o,
                              const char *command);

#endif
