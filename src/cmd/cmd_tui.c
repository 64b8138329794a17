/*
 * cmd_tui.c: `bacillaria tui`, the terminal explorer (src/tui/tui.h).
 *
 * The scene flags are `run`'s (built from the parameter table; --scene
 * FILE applies where it stands, so later flags override it), plus --out
 * DIR (where 'w' writes summary.json and timeseries.csv, default
 * ./bacillaria-out), --speed S (solver steps per second, or max) and
 * --threads. 'w' records in summary.json the `bacillaria run` command
 * that computes the written period (its scene's flags, and the --sliding
 * flags given here), not this command line. The scene is validated before the screen opens, so a bad flag
 * is a one-line error and exit status 2, like run. Errors from inside the
 * explorer are printed after the terminal is restored. --sliding FILE|DIR
 * (scene_flags.c) is read here, before the screen opens, like run's. A
 * SIGTERM or SIGHUP exits with 128 + the signal; Ctrl-C is a way to quit
 * (status 0). --evolve starts in the evolve mode (key e; src/tui/tui.h,
 * part 4) at the start height --z0, the quality preview unless --quality
 * is given (a period's solves there take well under a millisecond; the
 * standard ones six times that), and refuses --wall (the anchored colony
 * is the period explorer's).
 */
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd/cmd.h"
#include "model/body.h"
#include "io/scene_file.h"
#include "model/scene.h"
#include "tui/tui.h"

/* --speed S|max: solver steps per second in [1, 1000], or max (0). */
static bac_status parse_speed(const char *text, void *field, bac_err *err)
{
    double *speed = field;
    if (!strcmp(text, "max")) {
        *speed = 0;
        return BAC_OK;
    }
    bac_status st = bac_parse_double(text, "speed", speed, err);
    if (st)
        return st;
    if (!(*speed >= 1 && *speed <= 1000))
        return bac_fail(err, BAC_EINPUT, "--speed must be in [1, 1000] or max, got %s", text);
    return BAC_OK;
}

#define S(f) offsetof(tui_options, f)
static const bac_param tui_opts[] = {
    {.name = "out", .metavar = "DIR", .type = BAC_PARAM_STR, .offset = S(out_dir),
     .def_text = "bacillaria-out", .group = "explorer",
     .help = "where w writes summary.json, timeseries.csv"},
    {.name = "speed", .metavar = "S|max", .type = BAC_PARAM_CUSTOM, .offset = S(steps_per_second),
     .parse = parse_speed, .def_text = "60", .help = "solver steps per second"},
    {.name = "evolve", .type = BAC_PARAM_FLAG, .offset = S(evolve),
     .help = "start in the evolve mode (key e): the colony lying\nflat above the wall, "
             "integrated in time (quality\npreview unless --quality is given)"},
    {.name = "z0", .metavar = "Z", .type = BAC_PARAM_DOUBLE, .offset = S(height),
     .min = TUI_EVO_HEIGHT_MIN, .max = TUI_EVO_HEIGHT_MAX, .def_text = "1",
     .help = "the evolve mode's start height of the centre, L_c"},
    {BAC_ROW_THREADS, .offset = S(opts.threads),
     .help = "solver threads (default: OMP_NUM_THREADS or cores)"},
    {.name = "help", .type = BAC_PARAM_HELP, .help = ""},
    {0}};
#undef S

static const bac_cli_cmd tui_cmd = {
    .name = "tui",
    .usage = "usage: bacillaria tui [flags]\n\n"
             "The terminal explorer: watch the colony swim while it is computed, one time\n"
             "sample a step, and change N_lambda, L_r/h, N, alpha, quality and speed live;\n"
             "a anchors it above a wall (--wall starts there) and shows what it pumps.\n"
             "--sliding FILE|DIR runs sliding data (as run; DIR: a gait's --out DIR,\n"
             "its best_sliding.csv): the law table, N and L_r/h fixed by the data,\n"
             "N_lambda, alpha, c2 and p2 unused. e (or --evolve) integrates the colony\n"
             "in time above the wall, its height, tilt and path live. Press ? inside\n"
             "for the keys.\n\n",
    .scene = BAC_CLI_SCENE_BRIEF,
    .opts = tui_opts,
    .epilogue = "\nNeeds a terminal of at least 80x24 with UTF-8 (braille drawing).\n"};

static int tui_scene(tui_options *o);

/* --quality on the command line (as --quality Q or --quality=Q). */
static int quality_given(int argc, char **argv)
{
    for (int i = 1; i < argc; i++)
        if (!strcmp(argv[i], "--quality") || !strncmp(argv[i], "--quality=", 10))
            return 1;
    return 0;
}

int bac_cmd_tui(int argc, char **argv)
{
    tui_options o;
    memset(&o, 0, sizeof o);
    bac_scene_defaults(&o.scene);
    bac_period_opts_default(&o.opts);
    int status = bac_cli_parse(&tui_cmd, argc, argv, &o, &o.scene);
    if (status != BAC_CLI_GO)
        return status;
    if (o.evolve && !quality_given(argc, argv))
        o.scene.quality = 0; /* preview: the evolve mode's solves, many a frame */
    status = tui_scene(&o);
    bac_scene_clear(&o.scene); /* it owns the sliding data the parse read (src/model/scene.h) */
    return status;
}

/* The explorer on the parsed options; their scene stays theirs. */
static int tui_scene(tui_options *o)
{
    const char *cmd = "tui";
    bac_err err;
    bac_status st;
    if ((st = bac_scene_layout(&o->scene, NULL, &err)) ||
        (st = bac_scene_require(&o->scene, BAC_KIND_RODS, cmd, &err)))
        return bac_cli_error(cmd, st, err.msg);
    if (o->evolve && o->scene.wall)
        return bac_cli_error(cmd, BAC_EINPUT,
                             "--evolve: the colony is free above the wall there; --wall (the "
                             "anchored colony) is the period explorer's");

    /* 'w' records the `bacillaria run` that reproduces the scene on screen:
     * the scene's flags (tui_run_command) and the sliding data's, which the
     * scene cannot say */
    char extra[4400];
    bac_cli_sliding_args(extra, sizeof extra);
    o->run_extra = extra[0] ? extra : NULL;
    st = bac_tui_run(o, &err);
    if (st)
        return bac_cli_error(cmd, st, err.msg);
    int sig = bac_tui_signal();
    return sig && sig != 2 /* SIGINT: Ctrl-C quits */ ? 128 + sig : BAC_EXIT_OK;
}
