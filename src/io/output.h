/*
 * output.h: the files `bacillaria run --out DIR` writes, and how.
 *
 * summary.json: the period summary (docs/model.md section 5, output units
 * L_c, T, mu) with every parameter and what makes the run reproducible
 * (program version and commit, blob layout, samples, solver, threads);
 * "body" is "colony" or "flagellum", and the flagellum's summary adds
 * "wave_angle" (degrees). With units (`run --units`, src/io/units.h) it
 * adds "si": the units given, L_c in m and the summary's numbers in SI
 * (each key named with its unit, U_swim_m_s; null where the
 * non-dimensional value is null). A quantity that the law's verified
 * half-period mirror makes 0 (period.h: U_x of a free body, Q_mean and
 * epsilon of a held one) keeps its computed value (round-off) and adds
 * NAME_zero_by: BAC_ZERO_BY_MIRROR, or null when nothing makes it 0.
 * timeseries.csv: one row per sample, columns
 *   t, U'_x, U'_z, Omega, theta, com_x, com_z, U1'_x, U1'_z,
 *   M_UOmega_x, M_UOmega_z, gamma_dot, P
 * (see the README for the units of each).
 * forces.csv (bodies of rods): the forces between cells, one row per sample
 * and interface, t, interface, S_x, S_z, M (mu L_c^2/T, moment mu L_c^3/T).
 *
 * Files are written atomically: into DIR/.name.tmpXXXXXX, flushed, then
 * renamed over DIR/name, so an interrupted run never leaves a half file and
 * never destroys the previous one. JSON is made with jansson (Debian
 * libjansson); the CSV is plain fprintf (%.17g round-trips every double).
 */
#ifndef BAC_OUTPUT_H
#define BAC_OUTPUT_H

#include <stddef.h>

#include "core/bac_err.h"
#include "io/units.h"
#include "model/period.h"

struct bac_track_result;

/* The words for a quantity 0 by the half-period mirror (period.h), in the
 * text summary ("0 (mirror symmetry)") and summary.json's NAME_zero_by. */
#define BAC_ZERO_BY_MIRROR "mirror symmetry"

typedef struct {
    const char *command; /* the command line, for the record (may be NULL) */
    /* run --track: the measured motion against the prediction, and its
     * file (both NULL without --track): a "track" object in the summary */
    const struct bac_track_result *track;
    const char *track_file;
} bac_provenance;

/* Create DIR (and parents) if missing and check it is a writable folder:
 * BAC_EIO "output: cannot write to 'DIR': <reason>" otherwise. */
bac_status bac_out_prepare_dir(const char *dir, bac_err *err);

/* For an output FILE: its folder must exist and be writable (a file's
 * missing parents are not made: a typo in a path is an error, not a new
 * tree); BAC_EIO naming the folder and the reason. */
bac_status bac_out_check_dir(const char *dir, bac_err *err);

/* Write len bytes to DIR/name atomically (see above). */
bac_status bac_out_write_atomic(const char *dir, const char *name, const char *data,
                                size_t len, bac_err *err);

/* The files of one result together or not at all: each is staged (written
 * whole to a temporary file beside its place, fsync'd: where a full disk
 * shows), then all are committed (renamed into place, the folder fsync'd);
 * if any stage fails, the caller discards the others and nothing was
 * replaced. The error names the file and the failing call's reason. */
typedef struct {
    char tmp[4200], dst[4200]; /* tmp[0] == 0: nothing staged */
} bac_out_staged;
bac_status bac_out_stage(const char *dir, const char *name, const char *data, size_t len,
                         bac_out_staged *st, bac_err *err);
bac_status bac_out_commit(bac_out_staged *st, int n, bac_err *err);
void bac_out_discard(bac_out_staged *st, int n);

/* len bytes to path directly (no temporary file): for private files only. */
bac_status bac_out_write_plain(const char *path, const char *data, size_t len, bac_err *err);

/* The summary as JSON text (malloc'd, caller frees), or NULL on ENOMEM. */
char *bac_summary_json(const bac_period *p, const bac_provenance *prov);

/* The same with the "si" object for units (NULL: none, as above). */
char *bac_summary_json_si(const bac_period *p, const bac_provenance *prov,
                          const bac_units *units);

/* The forces between cells (bac_period.forces) as CSV text with a header
 * line t,interface,S_x,S_z,M: one row per sample and interface n = 1..N-1
 * (malloc'd), *len its size; NULL for a body without rods or on ENOMEM. */
char *bac_forces_csv(const bac_period *p, size_t *len);

/* The centre of mass and the orientation over `periods` periods in the lab
 * frame, at the samples: t (T), com_x, com_z (L_c), theta (rad), one row
 * a sample and the end point (malloc'd), *len its size. */
char *bac_path_csv(const bac_period *p, int periods, size_t *len);

/* The time series as CSV text with a header line (malloc'd), *len its size. */
char *bac_timeseries_csv(const bac_period *p, size_t *len);

/* One-line names used in the records. */
const char *bac_parallel_name(bac_parallel par);
const char *bac_solver_description(bac_method method, int mixed);
/* The same for the period's solves (a held body solves M lambda = w). */
const char *bac_period_solver_description(const bac_period *p);

#endif
