/*
 * cmd.h: the commands (src/cmd: one file each, and main.c, which picks
 * one by its name). A command parses its flags with the option tables of
 * src/cli (cli.h), calls the library, and writes; no command calls
 * another through argv: what two commands share is a function here
 * (bac_cli_gait for bench --gait) or in src/cli (the sweep's driver).
 */
#ifndef BAC_CMD_H
#define BAC_CMD_H

#include "cli/cli.h"

int bac_cmd_run(int argc, char **argv);
int bac_cmd_bench(int argc, char **argv);
int bac_cmd_calibrate(int argc, char **argv);
int bac_cmd_render(int argc, char **argv);
int bac_cmd_sweep(int argc, char **argv);
int bac_cmd_gait(int argc, char **argv);

/* `bacillaria gait` after its flags are parsed (src/cmd/cmd_gait.c): the
 * search of src/study/gait_search.h for the scene (laid out here) with
 * these settings, its files in out; command is the command line recorded
 * in best_summary.json. The exit status (said). For commands that run a
 * search (bench --gait) without going through argv. */
typedef struct {
    int family, harmonics, objective, pareto, starts, maxeval, seed, resume;
    const char *out, *from;
} bac_cli_gait_settings;
int bac_cli_gait(const char *cmd, bac_scene *scene, const bac_cli_gait_settings *gs,
                 const char *command);
int bac_cmd_optimize(int argc, char **argv);
int bac_cmd_evolve(int argc, char **argv); /* src/cmd/cmd_evolve.c */
int bac_cmd_figures(int argc, char **argv);
int bac_cmd_movie(int argc, char **argv);
int bac_cmd_tui(int argc, char **argv); /* src/cmd/cmd_tui.c: the explorer */

/* `bacillaria bench --stability [--out DIR]` (src/cmd/cmd_stability.c):
 * where each method breaks, with numbers; writes DIR/stability_*.csv and
 * the figure DIR/stability.png, .pdf (DIR default screenshots). */
int bac_bench_stability(const char *out_dir);

/* `bacillaria bench --pareto [--quick] [--out DIR]` (src/cmd/cmd_pareto.c). */
int bac_bench_pareto(const char *out_dir, int quick);

#endif
