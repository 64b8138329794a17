/*
 * scene_flags.c: what every subcommand that takes a scene shares: the
 * getopt_long options built from the parameter table (src/model/scene.c)
 * plus --scene FILE, their handling in command-line order (so flags after
 * --scene override it), and the option loop every subcommand shares. The
 * helpers that are not about options are in src/cli/cli_util.c.
 */
#include <stdio.h>
#include <string.h>

#include "cli/cli.h"
#include "io/scene_file.h"

size_t bac_cli_scene_options(struct option *opts, size_t cap)
{
    size_t np, no = 0;
    const bac_param *ps = bac_params(&np);
    for (size_t i = 0; i < np && no + 1 < cap; i++)
        opts[no++] = (struct option){ps[i].name, required_argument, NULL,
                                     BAC_CLI_OPT_PARAM + (int)i};
    if (no + 1 < cap)
        opts[no++] = (struct option){"scene", required_argument, NULL, BAC_CLI_OPT_SCENE};
    return no;
}

int bac_cli_scene_arg(const char *cmd, int c, const char *arg, bac_scene *scene, int *status)
{
    size_t np;
    const bac_param *ps = bac_params(&np);
    bac_err err;
    bac_status st;
    *status = BAC_EXIT_OK;
    if (c >= BAC_CLI_OPT_PARAM && c < BAC_CLI_OPT_PARAM + (int)np) {
        const bac_param *p = &ps[c - BAC_CLI_OPT_PARAM];
        if ((st = bac_scene_set(scene, p, arg, &err))) {
            char msg[BAC_ERR_LEN + 128];
            snprintf(msg, sizeof msg, "--%s: %s", p->name, err.msg);
            *status = bac_cli_error(cmd, st, msg);
        }
        return 1;
    }
    if (c == BAC_CLI_OPT_SCENE) {
        if ((st = bac_scene_read_file(arg, scene, &err)))
            *status = bac_cli_error(cmd, st == BAC_EIO ? BAC_EINPUT : st, err.msg);
        return 1;
    }
    return 0;
}

int bac_cli_bad_flag(const char *cmd, int c, char **argv)
{
    char msg[512];
    if (c == ':')
        snprintf(msg, sizeof msg, "flag '%.200s' needs a value", argv[optind - 1]);
    else
        snprintf(msg, sizeof msg, "unknown flag '%.200s' (see bacillaria %s --help)",
                 argv[optind - 1], cmd);
    return bac_cli_error(cmd, BAC_EINPUT, msg);
}

int bac_cli_no_args(const char *cmd, int argc, char **argv)
{
    if (optind >= argc)
        return BAC_EXIT_OK;
    char msg[512];
    snprintf(msg, sizeof msg, "unexpected argument '%.200s' (see bacillaria %s --help)",
             argv[optind], cmd);
    return bac_cli_error(cmd, BAC_EINPUT, msg);
}

void bac_cli_getopt_start(void)
{
    opterr = 0;
    optind = 1;
}

int bac_cli_next(const char *cmd, int argc, char **argv, const struct option *opts,
                 bac_scene *scene, int *status)
{
    *status = BAC_EXIT_OK;
    for (;;) {
        int c = getopt_long(argc, argv, ":", opts, NULL);
        if (c == -1) {
            *status = bac_cli_no_args(cmd, argc, argv);
            return *status ? BAC_CLI_FAIL : -1;
        }
        if (c == ':' || c == '?') {
            *status = bac_cli_bad_flag(cmd, c, argv);
            return BAC_CLI_FAIL;
        }
        if (scene && bac_cli_scene_arg(cmd, c, optarg, scene, status)) {
            if (*status)
                return BAC_CLI_FAIL;
            continue;
        }
        return c;
    }
}

