/*
 * sweep.h: the parts of `bacillaria sweep` (src/cmd/cmd_sweep.c), private
 * to src/cli. The engine is the library's (src/study/sweep.h: the plan, one
 * row, the resume check, the shards); here are the files and the screen:
 * the folder's record DIR/sweep.json, the CSV read back for --resume and
 * rewritten, each row's line appended whole and its time series written
 * (sweep_files.c), the progress bar, the driver (cmd_sweep.c: the folder,
 * its lock, --resume, --shard) and, in the MPI build, the ranks of
 * sweep_mpi.c (rank 0 is the driver, and holds the lock).
 */
#ifndef BAC_CLI_SWEEP_H
#define BAC_CLI_SWEEP_H

#include <jansson.h>
#include <stddef.h>

#include "cli/cli.h"
#include "core/bac_err.h"
#include "io/evolve_files.h"
#include "model/scene.h"
#include "study/sweep.h"

/* What sweep's flags set (the table is in cmd_sweep.c). */
typedef struct {
    bac_sweep_spec spec;
    const char *out; /* the folder, required */
    int resume;
    int evolve;             /* --evolve: each row in time, with ev's settings */
    bac_evolve_settings ev; /* evolve's flags (io/evolve_files.h) */
} bac_sweep_args;

/* The sweep of args over the fixed scene (its flags applied, as
 * bac_cli_parse leaves it) into args->out: planned, recorded, resumed,
 * computed (by this process or the MPI ranks), with the lines and errors of
 * `bacillaria sweep` under the name cmd; the exit status. What `sweep`
 * runs after parsing its flags, and what `figures` runs for its data. */
int bac_sweep_drive(const char *cmd, const bac_sweep_args *args, const bac_scene *fixed);

/* The record of the plan for DIR/sweep.json (malloc'd): the ranges' texts,
 * the fixed scene (word parameters as their words, automatic ones as
 * "auto"), the columns, the shard; with plan->legacy the record of the
 * earlier format (numbers, no such columns). */
char *bac_sweep_plan_manifest(const bac_sweep_plan *plan);

/* Row `row` computed, as one CSV line with its newline in line (*len
 * bytes); its time series written into DIR/series/ (dir: the sweep's
 * folder) when the plan asks. On failure msg names the row. */
bac_status bac_sweep_row_line(const bac_sweep_plan *plan, const char *dir, long row,
                              char *line, size_t cap, int *len, char *msg, size_t msgcap);

/* The scene's parameters as a JSON object for a folder's record (every
 * parameter by name, choices as words unless legacy, "auto" where it is
 * auto; skip_swept: not the swept ones; the sliding data's source).
 * sweep.json's "fixed", and gait_search.json's "scene". */
json_t *bac_sweep_scene_record(const bac_scene *sc, int legacy, int skip_swept);

/* The whole file at path (malloc'd, NUL-terminated, *len bytes), or NULL
 * when it cannot be read. */
char *bac_sweep_read_all(const char *path, size_t *len);

/* --resume: the rows of the CSV at cpath (DIR/name, dir the folder) that
 * are the plan's, whole and valid (bac_sweep_resume_check), flagged in
 * done; every other line removed (the file rewritten atomically, each
 * removal said on stderr), so those rows are computed again. 0 or the exit
 * status. */
int bac_sweep_resume_read(const char *cmd, const bac_sweep_plan *plan, const char *dir,
                          const char *cpath, const char *name, unsigned char *done);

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

/* Append one line; 0 or BAC_EIO with the message in msg. Shows progress. */
bac_status bac_sweep_row_append(bac_sweep_csv *csv, const char *line, int len, char *msg,
                                size_t msgcap);

/* MPI (sweep_mpi.c; without BAC_MPI: one rank, and nothing to do). The
 * number of ranks, and this one's in *rank. */
int bac_sweep_mpi_size(int *rank);

/* A worker rank: rows from rank 0 until it says stop (time series into
 * dir); the exit status. */
int bac_sweep_mpi_worker(const bac_sweep_plan *plan, const char *dir);

/* Rank 0: hand the missing rows of this shard (done: one flag a row) to the
 * workers, biggest first, append what they send back; the exit status,
 * every worker stopped. */
int bac_sweep_mpi_master(const char *cmd, const bac_sweep_plan *plan, const unsigned char *done,
                         bac_sweep_csv *csv, int workers);

/* Rank 0 on an early error: tell every worker to stop. */
void bac_sweep_mpi_stop_all(int workers);

#endif
