/*
 * cli.h: the subcommands of the bacillaria program and what they share.
 * src/cli is the only place that prints to the user. Exit statuses:
 * 0 success, 2 bad input (flag, scene file, output folder), 3 numerical
 * failure (reported in words, never printed as a number).
 */
#ifndef BAC_CLI_H
#define BAC_CLI_H

#include <getopt.h>
#include <stddef.h>

#include "core/bac_err.h"
#include "model/period.h"
#include "model/scene.h"

enum { BAC_EXIT_OK = 0, BAC_EXIT_INPUT = 2, BAC_EXIT_NUMERIC = 3 };

/* getopt_long values of the shared scene options (src/cli/scene_flags.c):
 * BAC_CLI_OPT_PARAM + index into bac_params(), and --scene. A command's
 * own options use values from BAC_CLI_OPT_OWN on. */
enum { BAC_CLI_OPT_PARAM = 1000, BAC_CLI_OPT_SCENE = 2000, BAC_CLI_OPT_OWN = 2001 };

/* Fill opts with the scene options (every parameter, --scene); returns how
 * many (at most cap - 1, leaving room for the terminator). */
size_t bac_cli_scene_options(struct option *opts, size_t cap);

/* If c is a scene option, apply it to scene (in command-line order) and
 * return 1; *status is then 0 or the exit status of a one-line error
 * already printed. Returns 0 for other options. */
int bac_cli_scene_arg(const char *cmd, int c, const char *arg, bac_scene *scene, int *status);

/* The option loop every subcommand shares: after bac_cli_getopt_start(),
 * bac_cli_next returns the next option that is the command's own, having
 * applied scene options to scene (NULL: the command has none) in order;
 * -1 when the options are done; BAC_CLI_FAIL with the exit status in
 * *status after printing the one-line error for a bad scene value, a flag
 * without its value, an unknown flag or a stray argument. */
enum { BAC_CLI_FAIL = -2 };
void bac_cli_getopt_start(void);
int bac_cli_next(const char *cmd, int argc, char **argv, const struct option *opts,
                 bac_scene *scene, int *status);

/* getopt_long returned ':' (a flag without its value) or anything unknown:
 * print the one-line error naming the flag and return exit status 2. */
int bac_cli_bad_flag(const char *cmd, int c, char **argv);

/* After getopt_long: 0 if no positional argument is left, else the
 * one-line error and exit status 2. */
int bac_cli_no_args(const char *cmd, int argc, char **argv);

/* ---- Shared helpers (src/cli/cli_util.c). */

/* "bacillaria ARGV..." for the record (malloc'd). */
char *bac_cli_join_args(int argc, char **argv);

/* Run gnuplot -e expr script, without a shell (so folder names pass as
 * they are); returns its exit status, or -1 if it could not be started. */
int bac_cli_gnuplot(const char *script, const char *expr);

/* Find a data file or folder by its path relative to the project root
 * (e.g. "shaders", "assets/colormap_viridis.csv"): $BAC_DATA/rel, ./rel,
 * <program dir>/../rel, <program dir>/../share/bacillaria/rel. Returns 1
 * and the path in path, or 0. */
int bac_cli_find_data(const char *rel, char *path, size_t n);

/* Exit status for a failed call's status. */
int bac_cli_exit_status(bac_status st);

/* Print "bacillaria CMD: error: MSG" on stderr and return the exit status. */
int bac_cli_error(const char *cmd, bac_status st, const char *msg);


int bac_cmd_run(int argc, char **argv);
int bac_cmd_bench(int argc, char **argv);
int bac_cmd_calibrate(int argc, char **argv);
int bac_cmd_render(int argc, char **argv);
int bac_cmd_sweep(int argc, char **argv);
int bac_cmd_optimize(int argc, char **argv);
int bac_cmd_figures(int argc, char **argv);
int bac_cmd_movie(int argc, char **argv);
int bac_cmd_tui(int argc, char **argv); /* src/cli/cmd_tui.c: the explorer */

/* `bacillaria bench --stability [--out DIR]` (src/cli/cmd_stability.c):
 * where each method breaks, with numbers; writes DIR/stability_*.csv and
 * the figure DIR/stability.png, .pdf (DIR default screenshots). */
int bac_bench_stability(const char *out_dir);

/* `bacillaria bench --pareto [--quick] [--out DIR]` (src/cli/cmd_pareto.c). */
int bac_bench_pareto(const char *out_dir, int quick);

#endif
