/*
 * cmd_sweep.c: `bacillaria sweep`, one period for every combination of the
 * swept parameters, one row of DIR/sweep.csv each (docs/model.md section 8).
 *
 *   bacillaria sweep [--nlambda R] [--nrods R] [--aspect R] [--amplitude R]
 *                    [other scene flags] [--resume] --out DIR
 *
 * R is a range "start:stop:step" (stop included) or a list, combined with
 * commas ("10,16,20:60:10"). Rows run in a fixed order (nrods, aspect,
 * amplitude, the waveform harmonic's amplitude and phase, the start
 * height, then nlambda fastest), numbered from 0. --harmonic K (default 2) with
 * --harmonic-amplitude R and/or --harmonic-phase R sweeps the term k = K
 * of --waveform (docs/model.md section 9); the CSV then has columns cK, pK, and
 * dtheta, R_circle whenever some row's colony can turn.
 *
 * --evolve: each row the scene's body integrated in time (evolve's flags,
 * io/evolve_files.h, hold for every row; without --evolve each is
 * refused), --height R its start height above the wall; the row is the
 * run's summary (src/study/sweep_evolve.c).
 *
 * Lossless and restartable: DIR/sweep.json (written atomically before the
 * first row) records the sweep; each finished row is appended to
 * DIR/sweep.csv with one write(2) of the whole line on an O_APPEND file
 * and then fsync'd, so a row is either there whole or not at all (a write
 * that fails part-way, e.g. a full disk, is cut back off the file and its
 * real error named). After a kill (SIGINT, SIGTERM, kill -9) `--resume`
 * keeps the rows that are there and valid (src/study/sweep_resume.c: a
 * partial, corrupt, duplicated or foreign line is removed and said) and
 * computes only the rows that are missing. A --resume with other
 * parameters than sweep.json's, or a new sweep into a folder that already
 * has one, is refused (exit 2) and nothing is touched. One sweep at a time
 * in a folder: a lock on DIR/.sweep.lock, held for the whole run, refuses
 * a second (exit 2, naming the first's pid).
 *
 * The engine is the library's (src/study/sweep.h: the plan, one row, what
 * --resume keeps, the shards); the files around it are src/cli/
 * sweep_files.c, the MPI ranks src/cli/sweep_mpi.c; this file is the
 * driver: the flags, the folder, its lock and its record, --resume,
 * --shard, the rows in turn.
 *
 * Threads: the configurations run one after another, each period using
 * both cores (samples in parallel): measured faster on 2 cores than two
 * single-threaded shards side by side (0.98 s against 1.12 s for 40 rows of
 * the default scene).
 */
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cmd/cmd.h"
#include "io/run_opts.h"
#include "cli/sweep.h"
#include "core/bac_clock.h"
#include "io/output.h"

#define S(f) offsetof(bac_sweep_args, f)
/* The swept parameters take ranges in place of the scene's single values. */
#define RANGE_ROW(k, nm, d, text)                                                             \
    {.name = nm, .metavar = "R", .type = BAC_PARAM_STR, .offset = S(spec.ranges[k]), .def_text = d,        \
     .help = text}
static const bac_param sweep_opts[] = {
    /* no default in the table: --sliding data fix N by their header */
    {.name = "nrods", .metavar = "R", .type = BAC_PARAM_STR, .offset = S(spec.ranges[BAC_SW_NRODS]),
     .group = "swept",
     .help = "N (default 16, or the N of the --sliding data)"},
    RANGE_ROW(BAC_SW_ASPECT, "aspect", "8.7", "L_r/h"),
    RANGE_ROW(BAC_SW_AMPLITUDE, "amplitude", "0.84", "alpha"),
    /* no default in the table: the plan fills in 0.2, so that --optimize
     * (which chooses N_lambda) can tell a --nlambda given and refuse it */
    RANGE_ROW(BAC_SW_NLAMBDA, "nlambda", NULL, "N_lambda; 0.2 when not given (not with\n--optimize)"),
    RANGE_ROW(BAC_SW_GAP, "wall-gap", NULL,
              "with --wall: the gap between rod 1 and the wall, h;\n"
              "not swept by default"),
    RANGE_ROW(BAC_SW_HC, "harmonic-amplitude", NULL,
              "c of the waveform's harmonic --harmonic (relative to\n"
              "the amplitude; 0 drops the term); not swept by default"),
    RANGE_ROW(BAC_SW_HP, "harmonic-phase", NULL,
              "p of that harmonic, degrees; not swept by default"),
    RANGE_ROW(BAC_SW_HEIGHT, "height", NULL,
              "with --evolve --above-wall: the start height above the\n"
              "wall (the centre's z), L_c; not swept by default (the\n"
              "z of --centre)"),
    {.name = "harmonic", .metavar = "K", .type = BAC_PARAM_INT, .offset = S(spec.harmonic), .min = 1,
     .max = 64,
     .help = "the harmonic k of --waveform whose amplitude and phase\n"
             "are swept (added to the waveform when not in it);\n"
             "2 when not given"},
    {.name = "out", .metavar = "DIR", .type = BAC_PARAM_STR, .offset = S(out), .group = "flags",
     .help = "the folder of sweep.csv and sweep.json; required"},
    {.name = "resume", .type = BAC_PARAM_FLAG, .offset = S(resume),
     .help = "compute only the rows missing from DIR"},
    {.name = "optimize", .type = BAC_PARAM_FLAG, .offset = S(spec.optimize),
     .help = "instead of every N_lambda, the N_lambda of the largest\n"
             "eta and of the largest |U_swim| for each (nrods,\n"
             "aspect, amplitude), into DIR/optimize.csv (the eta_max\n"
             "map): a scan at preview, then Brent's method at\n"
             "--quality to 1% of N_lambda, as bacillaria optimize"},
    {.name = "eta-only", .type = BAC_PARAM_FLAG, .offset = S(spec.eta_only),
     .help = "with --optimize, only the eta maximum (the speed\ncolumns are left empty)"},
    {.name = "series", .metavar = "ROWS", .type = BAC_PARAM_STR, .offset = S(spec.series),
     .help = "also the time series of these rows (row numbers as a\n"
             "list or range, e.g. 0,5,10:20:1, or all) into\n"
             "DIR/series/row_R.csv, the columns of bacillaria run's\ntimeseries.csv "
             "(with --evolve: the row's periods.csv)"},
    {BAC_ROW_SHARD, .offset = S(spec.shard),
     .help = "compute only the rows r with r mod M = K - 1 (a job\n"
             "array's task K of M; give each its own DIR and\nconcatenate the CSVs)"},
    {.name = "help", .type = BAC_PARAM_HELP},
    {0}};
/* --evolve, before evolve's own rows (their group). */
static const bac_param evolve_row = {
    .name = "evolve", .type = BAC_PARAM_FLAG, .offset = S(evolve), .group = "in time",
    .help = "each row the scene integrated in time as bacillaria\n"
            "evolve does it (its flags below), its summary a row:\n"
            "the mean velocity and turn, above the wall the settled\n"
            "height and tilt (docs/commands.md)"};
#undef RANGE_ROW
#undef S

/* The table: sweep's swept rows, --evolve and evolve's rows
 * (io/evolve_files.h) moved to the offset of args.ev, then sweep's flags
 * from --out on. */
static bac_param sweep_table[64];

static void build_opts(void)
{
    size_t n = 0;
    const bac_param *p = sweep_opts;
    for (; p->name && strcmp(p->name, "out"); p++)
        sweep_table[n++] = *p;
    sweep_table[n++] = evolve_row;
    for (const bac_param *e = bac_evolve_rows; e->name; e++) {
        sweep_table[n] = *e;
        sweep_table[n].offset += offsetof(bac_sweep_args, ev);
        sweep_table[n++].group = NULL;
    }
    for (; p->name; p++)
        sweep_table[n++] = *p;
    memset(&sweep_table[n], 0, sizeof sweep_table[n]);
}

static const bac_cli_cmd sweep_cmd = {
    .name = "sweep",
    .usage = "usage: bacillaria sweep [--nlambda R] [--nrods R] [--aspect R] [--amplitude R]\n"
             "                        [--harmonic K --harmonic-amplitude R --harmonic-phase R]\n"
             "                        [--wall [--wall-gap R]]\n"
             "                        [other scene flags] [--resume] --out DIR\n"
             "       bacillaria sweep --evolve [evolve's flags] [--above-wall --height R]\n"
             "                        [--nlambda R] [--nrods R] ... --out DIR\n\n"
             "One period for every combination; one row each of DIR/sweep.csv with the\n"
             "summary of bacillaria run. R: start:stop:step (stop included) or a list,\n"
             "combined with commas, e.g. --nrods 10,16,20:60:10. Rows are appended\n"
             "whole and fsync'd; after a kill, --resume computes only what is missing.\n"
             "Other scene flags as for bacillaria run (see bacillaria run --help).\n"
             "With --evolve each row is a run of bacillaria evolve instead, and its\n"
             "summary (--threads: the last bits depend on it).\n",
    .scene = BAC_CLI_SCENE_UNLISTED,
    .opts = sweep_table};

/* The folder and its record: a new sweep writes DIR/sweep.json, a resumed
 * one must match it. cpath gets the CSV's path, *csv_exists whether it is
 * there. 0 or the exit status; nothing is touched on an error. */
static int open_record(const char *cmd, const bac_sweep_plan *plan, const char *out, int resume,
                       char *cpath, size_t n, int *csv_exists)
{
    const char *base = plan->optimize ? "optimize" : "sweep";
    char msg[PATH_MAX + 128], mpath[PATH_MAX + 32];
    bac_err err;
    char *man = bac_sweep_plan_manifest(plan);
    snprintf(mpath, sizeof mpath, "%s/%s.json", out, base);
    snprintf(cpath, n, "%s/%s.csv", out, base);
    size_t hlen = 0;
    char *have = bac_sweep_read_all(mpath, &hlen);
    struct stat sb;
    *csv_exists = stat(cpath, &sb) == 0;
    msg[0] = '\0';
    if (resume && !have)
        snprintf(msg, sizeof msg, "--resume: no sweep in '%s' (no sweep.json)", out);
    else if (resume && strcmp(have, man) != 0)
        snprintf(msg, sizeof msg,
                 "--resume: '%s/sweep.json' was made with other parameters; nothing changed", out);
    else if (!resume && (have || *csv_exists))
        snprintf(msg, sizeof msg,
                 "'%s' already holds a sweep (use --resume, or another folder); nothing changed",
                 out);
    int status = BAC_EXIT_OK;
    if (msg[0])
        status = bac_cli_error(cmd, BAC_EINPUT, msg);
    else if (!resume && bac_out_write_atomic(out, plan->optimize ? "optimize.json" : "sweep.json",
                                             man, strlen(man), &err))
        status = bac_cli_error(cmd, BAC_EINPUT, err.msg);
    free(man);
    free(have);
    return status;
}

/* The CSV opened for appending, its header written if it is new or empty. */
static int open_csv(const char *cmd, const char *cpath, int csv_exists, const char *header,
                    int *fd)
{
    char msg[PATH_MAX + 320];
    struct stat sb;
    *fd = open(cpath, O_WRONLY | O_CREAT | O_APPEND, 0666);
    if (*fd < 0) {
        int e = errno;
        snprintf(msg, sizeof msg, "output: cannot write '%s': %s", cpath, strerror(e));
        return bac_cli_error(cmd, BAC_EINPUT, msg);
    }
    if (csv_exists && !(fstat(*fd, &sb) == 0 && sb.st_size == 0))
        return BAC_EXIT_OK;
    char why[256];
    if (bac_cli_write_whole(*fd, header, strlen(header), 1, why, sizeof why)) {
        snprintf(msg, sizeof msg, "output: cannot write '%s': %s", cpath, why);
        return bac_cli_error(cmd, BAC_EINPUT, msg);
    }
    return BAC_EXIT_OK;
}

/* This shard's missing rows, one after another. */
static int run_rows(const char *cmd, const bac_sweep_plan *plan, const char *out,
                    const unsigned char *done, bac_sweep_csv *csv)
{
    char msg[PATH_MAX + BAC_ERR_LEN + 128];
    bac_status st;
    for (long row = 0; row < plan->total; row++) {
        if (done[row] || !bac_sweep_plan_mine(plan, row))
            continue;
        char line[1024];
        int len = 0;
        if ((st = bac_sweep_row_line(plan, out, row, line, sizeof line, &len, msg, sizeof msg)) ||
            (st = bac_sweep_row_append(csv, line, len, msg, sizeof msg))) {
            bac_sweep_csv_end(csv); /* the bar's line ended before the error's */
            return bac_cli_error(cmd, st, msg);
        }
    }
    bac_sweep_csv_end(csv);
    printf("wrote %s: %ld rows%s (%d computed now, %.1f s)\n", csv->path, csv->mine,
           plan->shard_m > 1 ? " of this shard" : "", csv->ndone - csv->first,
           bac_clock_seconds() - csv->t0);
    return BAC_EXIT_OK;
}

/* Rank 0 (or the only one): the record, the rows already there, the rows
 * missing, by this process or by the workers. */
static int drive(const char *cmd, const bac_sweep_plan *plan, const char *out, int resume,
                 int workers)
{
    char cpath[PATH_MAX + 32];
    int csv_exists = 0, status, lock = -1;
    bac_err err;
    unsigned char *done = NULL;
    bac_sweep_csv csv = {.fd = -1, .path = cpath};
    if (bac_sweep_plan_check_starts(plan, &err)) { /* in time: before any file */
        status = bac_cli_error(cmd, BAC_EINPUT, err.msg);
        goto out;
    }
    if (bac_out_prepare_dir(out, &err)) {
        status = bac_cli_error(cmd, BAC_EINPUT, err.msg);
        goto out;
    }
    if ((status = bac_cli_lock_folder(cmd, out, ".sweep.lock", "sweep", &lock)) ||
        (status = open_record(cmd, plan, out, resume, cpath, sizeof cpath, &csv_exists)))
        goto out;
    if (!(done = calloc((size_t)plan->total, 1))) {
        status = bac_cli_error(cmd, BAC_ENOMEM, "out of memory");
        goto out;
    }
    const char *name = plan->optimize ? "optimize.csv" : "sweep.csv";
    if ((csv_exists && (status = bac_sweep_resume_read(cmd, plan, out, cpath, name, done))) ||
        (status = open_csv(cmd, cpath, csv_exists, bac_sweep_plan_header(plan), &csv.fd)))
        goto out;
    csv.t0 = bac_clock_seconds();
    for (long row = 0; row < plan->total; row++)
        if (bac_sweep_plan_mine(plan, row)) {
            csv.mine++;
            csv.ndone += done[row];
        }
    csv.first = csv.ndone;
    bac_sweep_csv_bar(&csv, plan, done);
    if (workers > 0) {
        status = bac_sweep_mpi_master(cmd, plan, done, &csv, workers);
        workers = 0; /* stopped */
    } else {
        status = run_rows(cmd, plan, out, done, &csv);
    }
out:
    bac_sweep_csv_end(&csv);
    if (workers > 0)
        bac_sweep_mpi_stop_all(workers);
    if (csv.fd >= 0)
        close(csv.fd);
    if (lock >= 0)
        close(lock); /* the lock goes with it */
    free(done);
    return status;
}

/* --resume of a folder recorded in the earlier format (numbers where the
 * record now has words, no quality and body columns): the plan goes on in
 * that format, so its rows stay valid. Every rank decides it the same way
 * (the MPI workers format rows too). */
static void decide_legacy(bac_sweep_plan *plan, const char *out, int resume)
{
    if (!resume)
        return;
    char mpath[PATH_MAX + 32];
    snprintf(mpath, sizeof mpath, "%s/%s.json", out, plan->optimize ? "optimize" : "sweep");
    size_t hlen = 0;
    char *have = bac_sweep_read_all(mpath, &hlen), *now = bac_sweep_plan_manifest(plan);
    if (have && now && strcmp(have, now) != 0) {
        bac_sweep_plan_set_legacy(plan, 1);
        char *old = bac_sweep_plan_manifest(plan);
        if (!old || strcmp(have, old) != 0)
            bac_sweep_plan_set_legacy(plan, 0); /* neither: open_record refuses it */
        free(old);
    }
    free(have);
    free(now);
}

int bac_sweep_drive(const char *cmd, const bac_sweep_args *args, const bac_scene *fixed)
{
    bac_sweep_plan plan;
    bac_err err;
    bac_sweep_spec spec = args->spec;
    bac_sweep_evolve ev;
    if (args->evolve) { /* evolve's settings as bacillaria evolve reads them */
        bac_evolve_settings s = args->ev;
        bac_evolve_settings_flow(&s);
        ev = (bac_sweep_evolve){.opts = s.eo, .phase = s.phase};
        memcpy(ev.start.x, s.centre, sizeof s.centre);
        memcpy(ev.start.q, s.orientation, sizeof s.orientation);
        spec.evolve = &ev;
    }
    bac_status st = bac_sweep_plan_build(&spec, fixed, &plan, &err);
    if (st)
        return bac_cli_error(cmd, st, err.msg);
    decide_legacy(&plan, args->out, args->resume);
    int status, rank, size = bac_sweep_mpi_size(&rank);
    if (size > 1 && rank > 0)
        status = bac_sweep_mpi_worker(&plan, args->out);
    else
        status = drive(cmd, &plan, args->out, args->resume, size - 1);
    bac_sweep_plan_free(&plan);
    return status;
}

/* The first of evolve's flags that argv gives, or NULL: argv read again
 * into settings whose fields are NaN (a double's, a centre's) or -1 (an
 * integer's, a flag's) until given, which no given value is. */
static const char *evolve_flag_given(int argc, char **argv)
{
    bac_sweep_args probe = {.out = NULL};
    memset(&probe.ev, 0xff, sizeof probe.ev);
    bac_scene sc;
    bac_scene_defaults(&sc);
    int status = bac_cli_parse(&sweep_cmd, argc, argv, &probe, &sc);
    if (status == BAC_CLI_GO)
        bac_scene_clear(&sc);
    for (const bac_param *p = bac_evolve_rows; status == BAC_CLI_GO && p->name; p++) {
        const char *f = (const char *)&probe.ev + p->offset;
        int given = p->type == BAC_PARAM_INT || p->type == BAC_PARAM_FLAG
                        ? *(const int *)(const void *)f != -1
                        : !isnan(*(const double *)(const void *)f);
        if (given)
            return p->name;
    }
    return NULL;
}

static int sweep_scene(int argc, char **argv, bac_scene *fixed)
{
    const char *cmd = "sweep";
    bac_sweep_args args = {.out = NULL};
    bac_evolve_settings_default(&args.ev);
    int status = bac_cli_parse(&sweep_cmd, argc, argv, &args, fixed);
    if (status != BAC_CLI_GO)
        return status;
    const char *given = args.evolve ? NULL : evolve_flag_given(argc, argv);
    if (given) {
        char msg[128];
        snprintf(msg, sizeof msg, "--%s: a setting of the integration in time (give --evolve)",
                 given);
        return bac_cli_error(cmd, BAC_EINPUT, msg);
    }
    if (!args.out)
        return bac_cli_error(cmd, BAC_EINPUT, "--out DIR is required");
    return bac_sweep_drive(cmd, &args, fixed);
}

/* The scene owns the sliding data the parse read (src/model/scene.h). */
int bac_cmd_sweep(int argc, char **argv)
{
    build_opts();
    bac_scene fixed;
    bac_scene_defaults(&fixed);
    int status = sweep_scene(argc, argv, &fixed);
    bac_scene_clear(&fixed);
    return status;
}
