/*
 * sweep.h: the parts of `bacillaria sweep` (src/cli/cmd_sweep.c), private
 * to src/cli. The sweep is planned (sweep_plan.c: the ranges parsed, every
 * swept value checked against the scene table, the rows counted, the rows
 * whose time series are kept), then each row is computed and formatted as
 * one CSV line and appended whole (sweep_row.c), by the driver in
 * cmd_sweep.c (the folder, its lock, its record, --resume, --shard,
 * progress) or, in the MPI build, by the ranks of sweep_mpi.c (rank 0 is
 * the driver, and holds the lock). --resume keeps only the rows of the CSV
 * that are the plan's, whole and valid (sweep_resume.c). Rows are numbered from 0
 * in a fixed order: nrods, aspect, amplitude, the wall gap, the harmonic's
 * amplitude and phase, then nlambda fastest.
 *
 * The anchored colony (--wall, docs/model.md section 10): its rows report the
 * pumping (Q_mean, epsilon, ...) in their own columns, and --wall-gap R
 * is a swept parameter (only with --wall); --optimize is the free
 * colony's and is refused.
 *
 * The waveform's harmonic (docs/model.md section 9): --harmonic K picks the term
 * k = K of the scene's waveform (default 2), --harmonic-amplitude and
 * --harmonic-phase sweep its c and p; a term with c = 0 is dropped, so that
 * row is the waveform without it. Unswept, the two are one value each and
 * the rows, the CSV and DIR/sweep.json are as they were before.
 */
#ifndef BAC_CLI_SWEEP_H
#define BAC_CLI_SWEEP_H

#include <jansson.h>
#include <stddef.h>

#include "cli/cli.h"
#include "core/bac_err.h"
#include "model/scene.h"

enum { BAC_SWEEP_NSWEPT = 7 };
/* The swept parameters, in row order (nlambda fastest). */
enum {
    BAC_SW_NRODS,
    BAC_SW_ASPECT,
    BAC_SW_AMPLITUDE,
    BAC_SW_GAP,
    BAC_SW_HC,
    BAC_SW_HP,
    BAC_SW_NLAMBDA
};

/* Their names (the flags without "--"). */
extern const char *const bac_sweep_names[BAC_SWEEP_NSWEPT];

/* What sweep's flags set (the table is in cmd_sweep.c). */
typedef struct {
    const char *ranges[BAC_SWEEP_NSWEPT]; /* "start:stop:step" or lists, by name;
                                             NULL: the harmonic's not swept */
    int harmonic;                         /* --harmonic K */
    const char *out;                      /* the folder, required */
    const char *series;                   /* --series ROWS, or NULL */
    int resume, optimize, eta_only;
    int shard[2];                         /* K/M: rows r with r mod M = K - 1 */
} bac_sweep_args;

/* A planned sweep: the fixed scene, each swept parameter's values, the
 * rows. Built by bac_sweep_plan_build, freed by bac_sweep_plan_free. */
typedef struct {
    bac_scene fixed;
    const char *ranges[BAC_SWEEP_NSWEPT]; /* as recorded in DIR/sweep.json */
    double *vals[BAC_SWEEP_NSWEPT];       /* the gap's and harmonic's when swept, else NULL */
    int nv[BAC_SWEEP_NSWEPT];
    int harmonic;           /* K when its amplitude or phase is swept, else 0 */
    int turning;            /* the CSV has dtheta and R_circle (not the pure sine) */
    int held;               /* the anchored colony (--wall): the pumping columns */
    int legacy;             /* resuming a folder recorded before the records had
                               words (numbers for quality, body, auto; no quality
                               and body columns): its record and columns kept */
    char header[512];       /* the CSV's */
    long total;             /* rows: the product of nv */
    int optimize;           /* 0 a sweep; 1 --optimize; 2 --optimize --eta-only */
    int shard_k, shard_m;
    const char *out;
    unsigned char *series;  /* one flag a row (--series), or NULL: none */
} bac_sweep_plan;

/* Plan the sweep of args over the fixed scene; 0, or the exit status of the
 * one-line error printed (plan is then freed). */
int bac_sweep_plan_build(const char *cmd, const bac_sweep_args *args, const bac_scene *fixed,
                         bac_sweep_plan *plan);
void bac_sweep_plan_free(bac_sweep_plan *plan);

/* The CSV header of the plan's rows, and its record for DIR/sweep.json
 * (malloc'd): the ranges' texts, the fixed scene (word parameters as their
 * words, automatic ones as "auto"), the columns, the shard. The rows end
 * with the scene's quality and body as words. With plan->legacy the
 * record and header of the earlier format (numbers, no such columns), so
 * that a folder made before still resumes; bac_sweep_plan_set_legacy
 * switches and rebuilds the header. */
const char *bac_sweep_plan_header(const bac_sweep_plan *plan);
char *bac_sweep_plan_manifest(const bac_sweep_plan *plan);
void bac_sweep_plan_set_legacy(bac_sweep_plan *plan, int legacy);
/* The words the rows end with: ",standard,colony" (empty in legacy). */
void bac_sweep_plan_words(const bac_sweep_plan *plan, const bac_scene *sc, char *buf,
                          size_t cap);

/* The scene of row `row`, and (plan->harmonic set) the harmonic's
 * amplitude and phase there, as swept (a term dropped at c = 0 still has
 * its row's phase). */
bac_scene bac_sweep_plan_scene(const bac_sweep_plan *plan, long row);
void bac_sweep_plan_harmonic(const bac_sweep_plan *plan, long row, double *c, double *p);

/* Is row one of this shard's? */
int bac_sweep_plan_mine(const bac_sweep_plan *plan, long row);

/* Row `row` computed, as one CSV line with its newline in line (*len
 * bytes); its time series written too when the plan asks. On failure msg
 * names the row. */
bac_status bac_sweep_row_line(const bac_sweep_plan *plan, long row, char *line, size_t cap,
                              int *len, char *msg, size_t msgcap);

/* The whole file at path (malloc'd, NUL-terminated, *len bytes), or NULL
 * when it cannot be read. */
/* The scene's parameters as a JSON object for a folder's record (every
 * parameter by name, choices as words unless legacy, "auto" where it is
 * auto; skip_swept: not the swept ones; the sliding data's source).
 * sweep.json's "fixed", and gait_search.json's "scene". */
json_t *bac_sweep_scene_record(const bac_scene *sc, int legacy, int skip_swept);

char *bac_sweep_read_all(const char *path, size_t *len);

/* --resume (sweep_resume.c): the rows of the CSV at cpath (DIR/name) that
 * are the plan's, whole and valid, flagged in done; every other line
 * removed (the file rewritten atomically, each removal said on stderr), so
 * those rows are computed again. 0 or the exit status. */
int bac_sweep_resume_read(const char *cmd, const bac_sweep_plan *plan, const char *cpath,
                          const char *name, unsigned char *done);

/* The CSV being written: one write(2) a whole line on an O_APPEND file,
 * then fsync, so a row is there whole or not at all (a failed write is
 * taken back: bac_cli_write_whole, cli.h). */
typedef struct {
    int fd;
    const char *path;
    long mine;          /* this shard's rows */
    int ndone, first;   /* rows there now, rows there at the start */
    double t0;          /* when this run started */
    /* the progress bar over the rows missing at the start (rows: their
     * numbers, increasing; NULL: no bar), its time left from their sizes */
    long *rows;
    bac_cli_bar bar;
} bac_sweep_csv;

/* The bar over the rows of this shard not done (done: a flag a row), each
 * sized by bac_sweep_plan_row_size; bac_sweep_csv_end ends it. */
void bac_sweep_csv_bar(bac_sweep_csv *csv, const bac_sweep_plan *plan,
                       const unsigned char *done);
void bac_sweep_csv_end(bac_sweep_csv *csv);

/* What a row costs, for the time left: its period's estimated seconds
 * (src/period/period.h: the blobs, samples and solves of the row's scene at
 * its quality; an --optimize row runs a number of such periods); any
 * positive measure that grows with the cost. */
double bac_sweep_plan_row_size(const bac_sweep_plan *plan, long row);

/* Append one line; 0 or BAC_EIO with the message in msg. Shows progress. */
bac_status bac_sweep_row_append(bac_sweep_csv *csv, const char *line, int len, char *msg,
                                size_t msgcap);

/* MPI (sweep_mpi.c; without BAC_MPI: one rank, and nothing to do). The
 * number of ranks, and this one's in *rank. */
int bac_sweep_mpi_size(int *rank);

/* A worker rank: rows from rank 0 until it says stop; the exit status. */
int bac_sweep_mpi_worker(const bac_sweep_plan *plan);

/* Rank 0: hand the missing rows of this shard (done: one flag a row) to the
 * workers, biggest first, append what they send back; the exit status,
 * every worker stopped. */
int bac_sweep_mpi_master(const char *cmd, const bac_sweep_plan *plan, const unsigned char *done,
                         bac_sweep_csv *csv, int workers);

/* Rank 0 on an early error: tell every worker to stop. */
void bac_sweep_mpi_stop_all(int workers);

#endif
