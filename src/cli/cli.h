/*
 * cli.h: the subcommands of the bacillaria program and what they share.
 * src/cli is the only place that prints to the user. Exit statuses:
 * 0 success, 2 bad input (flag, scene file, output folder), 3 numerical
 * failure (reported in words, never printed as a number).
 */
#ifndef BAC_CLI_H
#define BAC_CLI_H

#include "core/bac_err.h"
#include "model/period.h"

enum { BAC_EXIT_OK = 0, BAC_EXIT_INPUT = 2, BAC_EXIT_NUMERIC = 3 };

/* Exit status for a failed call's status. */
int bac_cli_exit_status(bac_status st);

/* Print "bacillaria CMD: error: MSG" on stderr and return the exit status. */
int bac_cli_error(const char *cmd, bac_status st, const char *msg);


int bac_cmd_run(int argc, char **argv);
int bac_cmd_bench(int argc, char **argv);
int bac_cmd_calibrate(int argc, char **argv);
int bac_cmd_tui(int argc, char **argv); /* src/cli/cmd_tui.c: the explorer */

/* `bacillaria bench --stability [--out DIR]` (src/cli/cmd_stability.c):
 * where each method breaks, with numbers; writes DIR/stability_*.csv and
 * the figure DIR/stability.png, .pdf (DIR default screenshots). */
int bac_bench_stability(const char *out_dir);

/* `bacillaria bench --pareto [--quick] [--out DIR]` (src/cli/cmd_pareto.c). */
int bac_bench_pareto(const char *out_dir, int quick);

#endif
