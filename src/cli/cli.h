/*
 * cli.h: the subcommands of the bacillaria program and what they share.
 * src/cli is the only place that prints to the user. Exit statuses:
 * 0 success, 2 bad input (flag, scene file, output folder), 3 numerical
 * failure (reported in words, never printed as a number).
 *
 * What is shared lives in files of its own, so no cmd_*.c file includes
 * another or reaches into one: the option tables (cli_opts.c), the scene
 * flags (scene_flags.c), errors and small helpers (cli_util.c). Each
 * cmd_*.c is one subcommand; main.c dispatches. Commands that are made of
 * others (figures runs sweep and render, bench its studies) call them by
 * their entry points below, as main.c does.
 */
#ifndef BAC_CLI_H
#define BAC_CLI_H

#include <stddef.h>
#include <stdio.h>

#include "core/bac_err.h"
#include "period/period.h"
#include "model/scene.h"
#include "io/run_opts.h"

/* Exit statuses: 0 success; 2 bad input, or output that cannot be written
 * (a folder, a full disk, standard output); 3 a numerical failure; 4 out
 * of memory. */
enum { BAC_EXIT_OK = 0, BAC_EXIT_INPUT = 2, BAC_EXIT_NUMERIC = 3, BAC_EXIT_MEMORY = 4 };

/* ---- One table per command's options (docs/hacking.md "one table per command"; src/cli/cli_opts.c).
 *
 * Every option of a command is one row (bac_param, src/core/param.h: the
 * row type of the scene's parameters too): its name, the value's metavar,
 * its type, where the value goes (an offset into the command's own settings
 * struct), its bounds or words, its default and its help. bac_cli_parse
 * builds the getopt_long options from the command's table, then, when the
 * command takes a scene, the scene's (src/model/scene.h), --scene FILE
 * (bac_cli_scene_rows) and the sliding data's (src/io/run_opts.h); a name
 * taken by an earlier table is not read from a later one. Each value is
 * stored by bac_param_set (bac_scene_set for the scene's), the one store
 * and range check of every row, and a bad one said as "--NAME: " and the
 * row's message ("--threads: threads must be >= 1, got 0"), or a CUSTOM
 * row's own line; bac_cli_help prints --help from the same rows. No
 * command hand-writes a getopt loop or a second list of its flags. */
/* How a command's --help shows the scene parameters it takes. */
typedef enum {
    BAC_CLI_SCENE_NONE,     /* the command takes no scene flags */
    BAC_CLI_SCENE_FULL,     /* every parameter with its unit, default and range (run) */
    BAC_CLI_SCENE_BRIEF,    /* every parameter, one line each (tui) */
    BAC_CLI_SCENE_UNLISTED  /* taken; the usage line refers to run's --help */
} bac_cli_scene_help;

typedef struct {
    const char *name;        /* "run": in messages and --help */
    const char *usage;       /* --help before the flags: usage lines and prose */
    bac_cli_scene_help scene;
    const bac_param *opts;   /* the table, ended by a row with name NULL */
    const char *epilogue;    /* --help after the flags, or NULL */
} bac_cli_cmd;

enum { BAC_CLI_GO = -1 };

/* Read argv (argv[0] is the command's name) in order: scene flags and
 * --scene FILE into scene (NULL: cmd takes none), the command's own flags
 * into settings as its table says (defaults first). Returns BAC_CLI_GO when
 * the command is to go on; else the exit status to return, having printed
 * --help or --version (0) or the one-line error (a bad value, a flag
 * without its value, an unknown flag, a stray argument).
 * scene (from bac_scene_defaults) then owns the sliding data read for it
 * (--sliding, a --scene file's [sliding]; src/model/scene.h): after
 * BAC_CLI_GO the command clears it (bac_scene_clear) when it is done;
 * after any other return it holds nothing. */
int bac_cli_parse(const bac_cli_cmd *cmd, int argc, char **argv, void *settings,
                  bac_scene *scene);

/* The command's --help, from its table. */
void bac_cli_help(const bac_cli_cmd *cmd, FILE *f);
/* One row of --help in the flags' layout: the flag, then its help's lines
 * (and its default) in a column. */
void bac_cli_help_row(FILE *f, const bac_param *r);

/* The row bac_cli_parse reads --name with for cmd (its own, else the
 * scene's and the scene's other flags when it takes a scene), or NULL. */
const bac_param *bac_cli_row(const bac_cli_cmd *cmd, const char *name);

/* ---- What the table parser uses of the scene (src/cli/scene_flags.c). */

/* --scene FILE: the scene file applied to the scene where it stands (a
 * CUSTOM row, base the scene); a row with name NULL ends. */
extern const bac_param bac_cli_scene_rows[];
/* Where the sliding data's rows (bac_sliding_rows) are stored while
 * bac_cli_parse reads argv; it resets them first. */
bac_sliding_opts *bac_cli_sliding(void);

/* After the flags: the sliding data given (--sliding FILE, --period S,
 * --sliding-units L_r|h): bac_cli_sliding_attach takes N from the file's
 * header (refusing a --nrods that differs), reads it for the scene's
 * aspect, hands it to the scene (which owns it from then on, releasing a
 * scene file's) and selects the law "table" (BAC_CLI_GO or the exit
 * status). */
int bac_cli_sliding_attach(const char *cmd, bac_scene *scene);
/* The sliding-data flags given, as run reads them ("--sliding 'my dir'
 * --period 20 --sliding-units h"; "" when none; the path quoted for a
 * shell where it needs it): what a scene with sliding data adds to its
 * reproducing command (the scene's flags cannot say which file). */
void bac_cli_sliding_args(char *buf, size_t cap);

/* The scene's part of --help, in the given form (FULL or BRIEF): its
 * parameters, then the rows of --scene and of the sliding data. */
void bac_cli_scene_help_print(bac_cli_scene_help how, FILE *f);

/* ---- Shared helpers (src/cli/cli_util.c). */

/* Exit status for a failed call's status. */
int bac_cli_exit_status(bac_status st);

/* Print "bacillaria CMD: error: MSG" on stderr ("numerical failure" or "out
 * of memory" in place of "error" for those) and return the exit status. */
int bac_cli_error(const char *cmd, bac_status st, const char *msg);

/* "bacillaria ARGV..." for the record (malloc'd). */
char *bac_cli_join_args(int argc, char **argv);

/* An advisory write lock (fcntl) on DIR/NAME, held until the process ends
 * (*fd stays open), so two runs on one folder never overlap; the second is
 * refused: "'DIR' is in use by another WHAT (pid P); nothing changed ...",
 * exit 2. 0 or the exit status (printed). */
int bac_cli_lock_folder(const char *cmd, const char *out, const char *name, const char *what,
                        int *fd);

/* Append data[0..len) to fd whole or not at all (EINTR retried; fsync'd
 * when sync): on a failed or short write, or a failed fsync, the file is
 * cut back to its length before (ftruncate) and why names the real error
 * (errno of the failing call, or "wrote N of M bytes" for a short write
 * without one). 0 or -1. */
int bac_cli_write_whole(int fd, const char *data, size_t len, int sync, char *why, size_t cap);

/* Run gnuplot -e expr script, without a shell (so folder names pass as
 * they are); returns its exit status, or -1 if it could not be started. */
int bac_cli_gnuplot(const char *script, const char *expr);

/* Run gnuplot on script with expr (it writes DIR/NAME.png and .pdf) and
 * print its outcome on stdout, one line after lead: "figure: DIR/NAME.png
 * and DIR/NAME.pdf", or SKIPPED (no gnuplot) or FAILED (its exit status);
 * never fails the command. */
void bac_cli_gnuplot_figure(const char *script, const char *expr, const char *lead,
                            const char *dir, const char *name);

/* Find a data file or folder by its path relative to the project root
 * (e.g. "shaders", "assets/colormap_viridis.csv"): $BAC_DATA/rel, ./rel,
 * <program dir>/../rel, <program dir>/../share/bacillaria/rel. Returns 1
 * and the path in path, or 0. */
int bac_cli_find_data(const char *rel, char *path, size_t n);

/* Progress on stderr: on a terminal a bar, "\r  [####    ] done/total
 * WHAT, " then tail (rates, time left), a newline when done == total; in a
 * log a line "  done/total WHAT, tail" every 5 s (none for work that ends
 * sooner). The clock starts at done <= 1. */
void bac_cli_progress(int done, int total, const char *what, const char *tail);

/* ---- Progress bars with a time left from the measured cost (cli_util.c).
 *
 * Work of many items whose costs differ (a sweep's rows grow with N and
 * the quality): the time left is predicted from the items done, by a cost
 * model fitted to their measured seconds against each item's size (any
 * positive measure the cost grows with, e.g. a period's estimated seconds
 * or solves x blobs^3), summed over the sizes of the items left. So the
 * estimate of a sweep whose last rows are its largest does not run low.
 *
 * The model: seconds = a size^p, p fitted by least squares on the logs,
 * each item weighted by its seconds (the costly items, like those left,
 * steer p; a fixed overhead of the small ones much less), p kept in
 * [0, 3] (1 when the sizes are all alike or one item is done),
 * then a = sum secs / sum size^p, so the model's total over the items done
 * is their measured total: with equal sizes, the plain mean. */
typedef struct {
    double a, p;
    int n; /* items fitted; 0: none, no estimate */
} bac_cli_cost;

bac_cli_cost bac_cli_cost_fit(int n, const double *size, const double *secs);
/* The seconds m items of these sizes take by the model (0 when n is 0). */
double bac_cli_cost_predict(const bac_cli_cost *c, int m, const double *size);

/* One job's bar on stderr. On a terminal, once the job has run 1 s (so
 * every job over 2 s shows one), at most 5 times a second, and its last
 * state at bac_cli_bar_end (which ends the line):
 * "\r  [#####     ] done/total WHAT, 12 s, about 40 s left" (the 1 s is
 * $BAC_PROGRESS_AFTER when set, for tests); in a log
 * (stderr not a terminal) a line every 5 s, none for work that ends
 * sooner. */
typedef struct {
    const char *what;
    int total, done;     /* total: as foreseen, raised when more are done */
    int items;           /* of size and secs (malloc'd); secs < 0: not done */
    double *size, *secs;
    double t0, t_last, t_drawn;
    int tty, drawn, drawn_done; /* drawn_done: done at the last draw */
    double after; /* s before a terminal's first draw: 1, or $BAC_PROGRESS_AFTER */
    char note[64]; /* the caller's, drawn after the time ("best 0.0107"); may be "" */
} bac_cli_bar;

/* size: each item's size (NULL: all alike); copied. Never fails: without
 * memory the bar shows no estimate. */
void bac_cli_bar_begin(bac_cli_bar *b, const char *what, int total, const double *size);
/* Item i (0..total-1) is done after secs seconds (< 0: the time since the
 * previous item, or the begin: items done one after another). */
void bac_cli_bar_step(bac_cli_bar *b, int i, double secs);
/* The time left by the model, s (-1 before any item is done). */
double bac_cli_bar_left(const bac_cli_bar *b);
/* The bar's last state and the newline, if one was drawn; frees. Call
 * it before printing anything else (an error) after the bar. */
void bac_cli_bar_end(bac_cli_bar *b);

/* Work that reports no steps (one library call, e.g. render --mean-flow):
 * a thread draws the bar by the clock against expected seconds (the
 * estimate; <= 0: elapsed time only) until stop. NULL when no bar is shown
 * (stderr not a terminal) or no thread could be started. */
typedef struct bac_cli_busy bac_cli_busy;
bac_cli_busy *bac_cli_busy_start(const char *what, double expected);
void bac_cli_busy_stop(bac_cli_busy *b); /* NULL is a no-op */

/* What render --mean-flow will take, s: a solve and the flow on the
 * frame's node grid (a node every 6 pixels, at least 16 a side, as
 * src/render draws it) a sample, at the measured cost a blob-node pair
 * (wall: the Blake image kernel). */
double bac_cli_mean_flow_seconds(int samples, int blobs, int width, int height, int wall);

/* Before work that may take long: one line on stderr when it is estimated
 * at over 10 s (or, for the iterative solver, whose time is not foretold,
 * when one period has over 20000 unknowns), saying what one period of the
 * scene needs (e: bac_period_estimate_scene) and the time of all of it,
 * seconds (< 0: not foretold), for_what (e.g. "for 120 periods"; "" for
 * one):
 * "bacillaria CMD: a large scene: B blobs, M unknowns, K samples (S
 * solved), X GB of matrices of the Y GB this process may use; about T on N
 * threads for_what". Returns whether it spoke. */
int bac_cli_say_large(const char *cmd, const bac_period_estimate *e, double seconds,
                      const char *for_what);

/* The same for n periods of one scene ("for n periods", "for at most n
 * periods" with at_most): 0, or the exit status of a scene refused for its
 * size (bac_cli_error has spoken). */
int bac_cli_announce_periods(const char *cmd, const bac_scene *scene,
                             const bac_period_opts *popts, double n, int at_most);

/* Split a file path into its folder ("." or "/" where it has none) and
 * name, for the atomic writes of src/io/output.h; returns the name. */
const char *bac_cli_split_path(const char *path, char *dir, size_t n);

#endif
