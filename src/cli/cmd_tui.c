/*
 * cmd_tui.c: `bacillaria tui`, the terminal explorer (src/tui/tui.h).
 *
 * The scene flags are `run`'s (built from the parameter table; --scene
 * FILE applies where it stands, so later flags override it), plus --out
 * DIR (where 'w' writes summary.json and timeseries.csv, default
 * ./bacillaria-out), --speed S (solver steps per second, or max) and
 * --threads. The scene is validated before the screen opens, so a bad flag
 * is a one-line error and exit status 2, like run. Errors from inside the
 * explorer are printed after the terminal is restored. A SIGTERM or SIGHUP
 * exits with 128 + the signal; Ctrl-C is a way to quit (status 0).
 */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "model/body.h"
#include "io/scene_file.h"
#include "model/scene.h"
#include "tui/tui.h"

enum { OPT_OUT = BAC_CLI_OPT_OWN, OPT_SPEED, OPT_THREADS, OPT_HELP };

static void print_help(void)
{
    size_t np;
    const bac_param *ps = bac_params(&np);
    printf("usage: bacillaria tui [flags]\n\n"
           "The terminal explorer: watch the colony swim while it is computed, one time\n"
           "sample a step, and change N_lambda, L_r/h, N, alpha, quality and speed live.\n"
           "Press ? inside for the keys.\n\n"
           "scene (as bacillaria run; see bacillaria run --help for ranges):\n");
    for (size_t i = 0; i < np; i++)
        printf("  --%-20s %s\n", ps[i].name, ps[i].help);
    printf("  --%-20s read scene parameters from an INI file; later flags override it\n\n",
           "scene FILE");
    printf("explorer:\n"
           "  --out DIR              where w writes summary.json, timeseries.csv\n"
           "                         (default ./bacillaria-out)\n"
           "  --speed S|max          solver steps per second (default 60)\n"
           "  --threads T            solver threads (default: OMP_NUM_THREADS or cores)\n"
           "  --help\n\n"
           "Needs a terminal of at least 80x24 with UTF-8 (braille drawing).\n");
}

int bac_cmd_tui(int argc, char **argv)
{
    const char *cmd = "tui";
    struct option opts[64];
    size_t no = bac_cli_scene_options(opts, 48);
    opts[no++] = (struct option){"out", required_argument, NULL, OPT_OUT};
    opts[no++] = (struct option){"speed", required_argument, NULL, OPT_SPEED};
    opts[no++] = (struct option){"threads", required_argument, NULL, OPT_THREADS};
    opts[no++] = (struct option){"help", no_argument, NULL, OPT_HELP};
    opts[no++] = (struct option){NULL, 0, NULL, 0};

    tui_options o;
    memset(&o, 0, sizeof o);
    bac_scene_defaults(&o.scene);
    bac_period_opts_default(&o.opts);
    o.steps_per_second = 60;
    o.out_dir = "bacillaria-out";
    bac_err err;
    bac_status st;
    char msg[BAC_ERR_LEN + 128];

    bac_cli_getopt_start();
    int c, fst;
    while ((c = bac_cli_next(cmd, argc, argv, opts, &o.scene, &fst)) != -1) {
        if (c == BAC_CLI_FAIL)
            return fst;
        switch (c) {
        case OPT_OUT:
            o.out_dir = optarg;
            break;
        case OPT_SPEED:
            if (!strcmp(optarg, "max")) {
                o.steps_per_second = 0;
                break;
            }
            if ((st = bac_parse_double(optarg, "speed", &o.steps_per_second, &err)))
                return bac_cli_error(cmd, st, err.msg);
            if (!(o.steps_per_second >= 1 && o.steps_per_second <= 1000)) {
                snprintf(msg, sizeof msg, "--speed must be in [1, 1000] or max, got %s", optarg);
                return bac_cli_error(cmd, BAC_EINPUT, msg);
            }
            break;
        case OPT_THREADS:
            if ((st = bac_parse_int(optarg, "threads", &o.opts.threads, &err)))
                return bac_cli_error(cmd, st, err.msg);
            if (o.opts.threads < 1 || o.opts.threads > 1024) {
                snprintf(msg, sizeof msg, "--threads must be in [1, 1024], got %s", optarg);
                return bac_cli_error(cmd, BAC_EINPUT, msg);
            }
            break;
        case OPT_HELP:
            print_help();
            return BAC_EXIT_OK;
        }
    }
    if ((st = bac_scene_layout(&o.scene, NULL, &err)) ||
        (st = bac_scene_require(&o.scene, BAC_KIND_RODS, cmd, &err)))
        return bac_cli_error(cmd, st, err.msg);

    char *command = bac_cli_join_args(argc, argv);
    o.command = command;
    st = bac_tui_run(&o, &err);
    free(command);
    if (st)
        return bac_cli_error(cmd, st, err.msg);
    int sig = bac_tui_signal();
    return sig && sig != 2 /* SIGINT: Ctrl-C quits */ ? 128 + sig : BAC_EXIT_OK;
}
