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
 * never destroys the previous one. The files of one result (run --out's,
 * a VTK series) are replaced as a whole: bac_out_result below. JSON is
 * made with jansson (Debian libjansson); the CSV is plain fprintf (%.17g
 * round-trips every double).
 */
#ifndef BAC_OUTPUT_H
#define BAC_OUTPUT_H

#include <stddef.h>
#include <stdio.h>

#include "core/bac_err.h"
#include "io/units.h"
#include "period/period.h"

struct bac_track_result;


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

/* A result folder (issue 21: run --out DIR, render --vtk --out DIR): the
 * files of one result replace those of the last as a whole, never a mix.
 *
 * A kind names its files: owns(name) is 1 for every name the result may
 * write (run: timeseries.csv, forces.csv, path.csv, summary.json; a VTK
 * series: frames.pvd and frame*.vts/.vtp), and seal is the one that says
 * the result is there (summary.json, frames.pvd). Only names a kind owns
 * are ever replaced or removed in DIR.
 *
 * Use: bac_out_result_prepare(DIR) before the work (makes DIR if missing,
 * and then marks it as bacillaria's: DIR/.bacillaria-out); at the end
 * bac_out_result_begin, the files written into bac_out_result_dir (a
 * private staging folder; bac_out_result_write, or any writer such as
 * bac_out_write_atomic), then bac_out_result_commit, or _abort (nothing
 * replaced). Two ways, chosen at begin and checked again at commit:
 *
 *   whole: DIR is bacillaria's (the marker), holds nothing but the kind's
 *   files, is not the current folder nor a link nor a mount point, and its
 *   parent is writable. The stage is PARENT/.NAME.bacillaria-XXXXXX; the
 *   commit exchanges it with DIR in one renameat2(RENAME_EXCHANGE) and
 *   removes the old folder's files. A kill at any moment leaves the old
 *   result or the new one, whole. (A shell whose current folder was DIR
 *   is left in the old folder, removed: `cd .` again.)
 *
 *   in place: any other folder (the user's, with files of their own, or
 *   `--out .`). The stage is DIR/.bacillaria-stage-XXXXXX; the commit
 *   removes the seal, then the kind's files this result does not have
 *   (stale: an earlier result of another kind, frames of a longer
 *   series), moves the staged files in and the seal last. The seal there
 *   means the kind's files beside it are its result's; a kill between
 *   leaves no seal (nothing claims to be whole) until the next run.
 *
 * Dead runs: a stage is flock'd by its process while it lives; begin
 * removes the stages nobody holds (beside DIR and in it) and the kind's
 * old temporaries (DIR/.NAME.tmpXXXXXX). A stage of a run live now is
 * left alone. The commits of two runs into one folder take turns (a flock
 * on DIR, held milliseconds; after 10 s of waiting, BAC_EIO). The
 * explorer's `w` (tui) commits its timeseries.csv and summary.json the
 * same way, as a result of bac_out_run_kind.
 *
 * Errors: BAC_EIO naming DIR and the reason; nothing in DIR is changed
 * before commit. */
typedef struct {
    const char *seal;
    int (*owns)(const char *name);
} bac_out_kind;

/* A period's result (run --out, the explorer's w): timeseries.csv,
 * forces.csv, path.csv and the seal summary.json. */
extern const char *const bac_out_run_files[4];
extern const bac_out_kind bac_out_run_kind;

typedef struct bac_out_result bac_out_result;

/* bac_out_prepare_dir, and a folder made now marked as bacillaria's. */
bac_status bac_out_result_prepare(const char *dir, bac_err *err);

/* Clean what dead runs left, choose the way, make the stage: *res (the
 * caller ends it with _commit or _abort). */
bac_status bac_out_result_begin(const char *dir, const bac_out_kind *kind, bac_out_result **res,
                                bac_err *err);

/* The staging folder: where this result's files are written. */
const char *bac_out_result_dir(const bac_out_result *r);

/* len bytes as the staged file name (written and fsync'd). */
bac_status bac_out_result_write(bac_out_result *r, const char *name, const char *data,
                                size_t len, bac_err *err);

/* The staged files into DIR (see above); r is freed either way. */
bac_status bac_out_result_commit(bac_out_result *r, bac_err *err);

/* Nothing replaced: the stage removed, r freed (NULL: a no-op). */
void bac_out_result_abort(bac_out_result *r);

/* len bytes to path directly (no temporary file): for private files only. */
bac_status bac_out_write_plain(const char *path, const char *data, size_t len, bac_err *err);

/* The summary as JSON text (malloc'd, caller frees), or NULL on ENOMEM. */
char *bac_summary_json(const bac_period *p, const bac_provenance *prov);

/* The same with the "si" object for units (NULL: none, as above). */
char *bac_summary_json_si(const bac_period *p, const bac_provenance *prov,
                          const bac_units *units);

/* The quantities of `bacillaria run`'s text summary to f: the lines of
 * the body's summary numbers (the free or the held body's), with units
 * the SI block (its head line and the numbers in SI), then the wall time;
 * every line made from the quantity table's rows (period/quantity.h,
 * bac_quantity_text). */
void bac_summary_text(FILE *f, const bac_period *p, const bac_units *units);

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
