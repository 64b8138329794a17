/*
 * sweep.h: a sweep, one period for every combination of swept parameters
 * (docs/model.md section 8), as a library: the plan, one row computed into
 * memory, the resume check of rows already computed, the shards. No file
 * is opened and nothing prints here; `bacillaria sweep` (src/cmd/cmd_sweep.c)
 * writes DIR/sweep.csv and DIR/sweep.json from these, and src/api/api_study.c
 * returns the CSV as text (Python's bacillaria.sweep).
 *
 * The plan (sweep.c): each swept parameter's range parsed (src/study/
 * range.h) and every value in it checked against the scene table, the rows
 * counted (at most 1e7), every row's scene checked whole (its layout, and
 * its body set up: a waveform that would part the cells, sliding data for
 * another nrods) before any row runs, and the columns of the rows. Rows are
 * numbered from 0 in a fixed order: nrods, aspect, amplitude, the wall
 * gap, the harmonic's amplitude and phase, the start height (in time),
 * then nlambda fastest. A shard
 * K/M is the rows r with r mod M = K - 1.
 *
 * One row (sweep_row.c): its scene from the plan, its period (or, with
 * optimize, its N_lambda optimum, src/study/optimize.h) computed, its
 * values in the plan's columns; bac_sweep_row_format makes the CSV line.
 * The period's columns are the quantity table's rows marked BAC_IN_SWEEP
 * (src/period/quantity.h), in its order, then the layout's.
 *
 * The anchored colony (wall, docs/model.md section 10): its rows report the
 * pumping (Q_mean, epsilon, ...) in their own columns, and the wall gap is
 * a swept parameter (only with the wall); optimize is the free colony's
 * and is refused.
 *
 * The waveform's harmonic (docs/model.md section 9): harmonic K picks the
 * term k = K of the scene's waveform (default 2), the harmonic's amplitude
 * and phase sweep its c and p; a term with c = 0 is dropped, so that row is
 * the waveform without it.
 *
 * Resume (sweep_resume.c): given the text of a sweep.csv, the rows that are
 * the plan's, whole and valid, and the text without the others.
 *
 * In time (spec->evolve; sweep_evolve.c, docs/commands.md "sweep"): each
 * row is the scene's one body integrated over the given periods
 * (src/evolve/evolve.h) from the given start, its start height above the
 * wall swept (height, L_c: the centre's z), and its row the run's
 * summary (src/evolve/periods.h): the mean velocity and turn per period
 * over the whole periods and, above the wall, the settled height and tilt
 * with their drifts and the smallest gap. A numerical failure of a row's
 * run (a blob through the wall) is that row's result: status "failed",
 * its results empty, the time it reached; the sweep goes on. Every row's
 * start is checked before any row runs (bac_sweep_plan_check_starts: one
 * solve each). Series keep the rows' runs (bac_sweep_row_compute_run).
 * Optimize and the anchored colony are refused.
 *
 * Errors are a bac_status and one line in bac_err naming the flag and the
 * value (the flags' names: --nlambda, --harmonic, ...).
 */
#ifndef BAC_STUDY_SWEEP_H
#define BAC_STUDY_SWEEP_H

#include <stddef.h>

#include "core/bac_err.h"
#include "evolve/evolve.h"
#include "model/scene.h"
#include "period/period_types.h"

enum { BAC_SWEEP_NSWEPT = 8 };
/* The swept parameters, in row order (nlambda fastest). */
enum {
    BAC_SW_NRODS,
    BAC_SW_ASPECT,
    BAC_SW_AMPLITUDE,
    BAC_SW_GAP,
    BAC_SW_HC,
    BAC_SW_HP,
    BAC_SW_HEIGHT, /* in time, above the wall: the start height, L_c */
    BAC_SW_NLAMBDA
};

/* Their names (the CLI's flags without "--"). */
extern const char *const bac_sweep_names[BAC_SWEEP_NSWEPT];

/* A sweep in time: the integration of every row (its progress, frame and
 * tracers are not used) and the body's start (the centre's z replaced by
 * the row's height when height is swept; the orientation is normalised
 * where used). */
typedef struct {
    bac_evolve_opts opts;
    bac_pose start; /* L_c, body -> lab */
    double phase;   /* the sliding's time at t = 0, T */
} bac_sweep_evolve;

/* What is swept. ranges: "start:stop:step" or lists, combined with commas
 * (src/study/range.h), by parameter; NULL: nrods 16 (or the N of the
 * scene's sliding data), nlambda 0.2, the others not swept (the scene's
 * value). The texts must outlive the plan. */
typedef struct {
    const char *ranges[BAC_SWEEP_NSWEPT];
    int harmonic;       /* K, or 0: 2 when its amplitude or phase is swept */
    const char *series; /* rows whose periods the caller keeps (bac_sweep_row_compute's
                           series): a range of row numbers, "all", or NULL */
    int optimize;       /* each row the N_lambda optimum (nlambda is then not swept) */
    int eta_only;       /* with optimize: the eta maximum only */
    int shard[2];       /* K/M; {0, 0} is 1/1 */
    const bac_sweep_evolve *evolve; /* each row in time (copied); NULL: a period */
} bac_sweep_spec;

/* A column of the rows: its name (the CSV header's), how its value is
 * written and what the resume check asks of it. */
enum { BAC_SWEEP_COLS_MAX = 64 };
typedef enum {
    BAC_SWEEP_INT,   /* an integer, %d */
    BAC_SWEEP_PARAM, /* a swept parameter, %.12g */
    BAC_SWEEP_REAL,  /* a result, %.17g (round-trips exactly) */
    BAC_SWEEP_SHORT, /* a time in seconds, %.6g */
    BAC_SWEEP_WORD   /* quality, body: the row's words */
} bac_sweep_format;
typedef enum {
    BAC_SWEEP_NUMBER, /* any number */
    BAC_SWEEP_ROW,    /* the row number */
    BAC_SWEEP_SWEPT,  /* a swept parameter: must be the plan's */
    BAC_SWEEP_RFT,    /* U1_rft: empty for a body without rods, else a number */
    BAC_SWEEP_MAYBE,  /* R_circle: a number, or empty (a straight path) */
    BAC_SWEEP_SPEED,  /* optimize's speed columns: empty with eta_only */
    BAC_SWEEP_WORDS,  /* quality, body: the plan's words for the row */
    BAC_SWEEP_STATUS, /* in time: "ok" or "failed" */
    BAC_SWEEP_RESULT  /* in time: a number when the row's status is ok, else empty */
} bac_sweep_role;
typedef struct {
    char name[32];
    bac_sweep_format format;
    bac_sweep_role role;
} bac_sweep_col;

/* A planned sweep. Built by bac_sweep_plan_build, freed by
 * bac_sweep_plan_free; not to be copied (ranges[BAC_SW_NRODS] may point
 * into nrods_default). */
typedef struct {
    bac_scene fixed;
    const char *ranges[BAC_SWEEP_NSWEPT]; /* as DIR/sweep.json records them */
    double *vals[BAC_SWEEP_NSWEPT];       /* the gap's and harmonic's when swept, else NULL */
    int nv[BAC_SWEEP_NSWEPT];
    int harmonic;   /* K when its amplitude or phase is swept, else 0 */
    int turning;    /* the rows have dtheta and R_circle (not the pure sine) */
    int held;       /* the anchored colony (wall): the pumping columns */
    int legacy;     /* the columns of a folder recorded before the records had
                       words: no quality and body columns */
    char header[512]; /* the CSV's, with its newline */
    int ncols;
    bac_sweep_col cols[BAC_SWEEP_COLS_MAX]; /* the header's columns */
    long total;     /* rows: the product of nv */
    int optimize;   /* 0 a sweep; 1 optimize; 2 optimize, eta only */
    int evolve;     /* each row in time (ev) */
    bac_sweep_evolve ev;
    int shard_k, shard_m;
    char nrods_default[16];  /* the text of nrods when not swept */
    unsigned char *series;   /* one flag a row (spec->series), or NULL: none */
} bac_sweep_plan;

/* Plan the sweep of spec over the fixed scene (its kind's defaults set, as
 * after bac_scene_kind_defaults); on an error plan is freed. */
bac_status bac_sweep_plan_build(const bac_sweep_spec *spec, const bac_scene *fixed,
                                bac_sweep_plan *plan, bac_err *err);
void bac_sweep_plan_free(bac_sweep_plan *plan);

/* The CSV header of the plan's rows ("row,nrods,...\n"). legacy: the
 * columns of the earlier format (no quality and body), so that a folder
 * made before still resumes; bac_sweep_plan_set_legacy switches and
 * rebuilds the columns. */
const char *bac_sweep_plan_header(const bac_sweep_plan *plan);
void bac_sweep_plan_set_legacy(bac_sweep_plan *plan, int legacy);

/* The words the rows end with: ",standard,colony" (empty in legacy). */
void bac_sweep_plan_words(const bac_sweep_plan *plan, const bac_scene *sc, char *buf,
                          size_t cap);

/* The scene of row `row`, and (plan->harmonic set) the harmonic's
 * amplitude and phase there, as swept (a term dropped at c = 0 still has
 * its row's phase). */
bac_scene bac_sweep_plan_scene(const bac_sweep_plan *plan, long row);
void bac_sweep_plan_harmonic(const bac_sweep_plan *plan, long row, double *c, double *p);

/* In time: row `row`'s start (the height's z when swept), and every row's
 * start checked whole by one solve there (the checks of bac_evolve_run:
 * blobs below the wall, a flow the wall does not allow), in row order,
 * this shard's rows only; the first bad one named with its parameters
 * (BAC_EINPUT). Not in time: nothing to check. */
bac_pose bac_sweep_plan_start(const bac_sweep_plan *plan, long row);
bac_status bac_sweep_plan_check_starts(const bac_sweep_plan *plan, bac_err *err);

/* Is row one of this shard's? */
int bac_sweep_plan_mine(const bac_sweep_plan *plan, long row);

/* What a row costs, for a progress bar's time left: its period's
 * estimated seconds (src/period/period.h); any positive measure that grows
 * with the cost. */
double bac_sweep_plan_row_size(const bac_sweep_plan *plan, long row);

/* One computed row: a value for each of the plan's columns, in order
 * (integers as doubles; NAN and empty[i] set where the field is empty), and
 * the words of its quality and body columns. */
typedef struct {
    long row;
    int ncols;
    double v[BAC_SWEEP_COLS_MAX];
    unsigned char empty[BAC_SWEEP_COLS_MAX];
    char quality[32];
    const char *body; /* static storage: the kind's name */
    const char *status; /* in time: "ok" or "failed" (static), else NULL */
    char failure[BAC_ERR_LEN + 272]; /* in time, failed: why, naming the row */
} bac_sweep_row;

/* Row `row` computed. series (may be NULL): when the row is one of
 * spec->series, its period is moved there (*kept = 1; the caller frees it
 * with bac_period_free), else *kept = 0. On failure err names the row and
 * its parameters. In time, a numerical failure of the row's run is no
 * failure of this call: the row says it (status "failed", failure). */
bac_status bac_sweep_row_compute(const bac_sweep_plan *plan, long row, bac_sweep_row *out,
                                 bac_period *series, int *kept, bac_err *err);

/* In time: bac_sweep_row_compute, and when the row is one of
 * spec->series its run moved into *run (*kept = 1; the caller frees it with
 * bac_evolve_result_free; a failed run's rows are those it reached), else
 * *kept = 0. */
bac_status bac_sweep_row_compute_run(const bac_sweep_plan *plan, long row, bac_sweep_row *out,
                                     bac_evolve_result *run, int *kept, bac_err *err);

/* In time (sweep_evolve.c): row `row` of scene sc run and its columns up
 * to the harmonic's put in out (bac_sweep_row_compute adds the rest); the
 * run moved into keep (NULL: freed). */
bac_status bac_sweep_evolve_row(const bac_sweep_plan *plan, const bac_scene *sc, long row,
                                bac_sweep_row *out, bac_evolve_result *keep, bac_err *err);

/* The row as one CSV line with its newline, as sweep.csv holds it; the
 * length (snprintf's: >= cap when cut). */
int bac_sweep_row_format(const bac_sweep_plan *plan, const bac_sweep_row *r, char *line,
                         size_t cap);

/* The resume check (sweep_resume.c). A line of csv (len bytes; its fields
 * are cut in place) is kept only when it is a row the plan would write:
 *   - it has the header's number of columns;
 *   - every field is a number (strtod takes it whole), except the fields
 *     the rows leave empty: U1_rft for a body without rods (and only
 *     there), R_circle for a straight path, the two speed columns of
 *     optimize with eta only (and only there);
 *   - its row number is a row of the plan and of this shard, and not one
 *     seen already in the file (the first whole copy is kept);
 *   - its swept parameters (whichever the header has) are the plan's for
 *     that row number, read back as the writer formats them, and its
 *     quality and body words the plan's.
 * A trailing partial line is removed too. done (plan->total flags) gets a
 * 1 for each row kept; kept->text (malloc'd) is the plan's header and the
 * kept rows in their order, kept->changed whether that differs from csv
 * (the caller then rewrites the file), kept->notes the number of removals,
 * each said (the first BAC_SWEEP_NOTES of them) by note(ctx, line), e.g.
 * "row 3 is corrupt (U_swim is empty): recomputed". */
enum { BAC_SWEEP_NOTES = 20 };
typedef struct {
    char *text;
    size_t len;
    int changed;
    int notes;
} bac_sweep_kept;

bac_status bac_sweep_resume_check(const bac_sweep_plan *plan, char *csv, size_t len,
                                  unsigned char *done, void (*note)(void *ctx, const char *line),
                                  void *ctx, bac_sweep_kept *kept, bac_err *err);

#endif
