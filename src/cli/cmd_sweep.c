/*
 * cmd_sweep.c: `bacillaria sweep`, one period for every combination of the
 * swept parameters, one row of DIR/sweep.csv each (MODEL.md section 8).
 *
 *   bacillaria sweep [--nlambda R] [--nrods R] [--aspect R] [--amplitude R]
 *                    [other scene flags] [--resume] --out DIR
 *
 * R is a range "start:stop:step" (stop included) or a list, combined with
 * commas ("10,16,20:60:10"). Rows run in a fixed order (nrods, aspect,
 * amplitude, then nlambda fastest), numbered from 0.
 *
 * Lossless and restartable: DIR/sweep.json (written atomically before the
 * first row) records the sweep; each finished row is appended to
 * DIR/sweep.csv with one write(2) of the whole line on an O_APPEND file
 * and then fsync'd, so a row is either there whole or not at all. After a
 * kill (SIGINT, SIGTERM, kill -9) `--resume` reads the rows that are
 * there, drops a trailing partial line should a crash have left one, and
 * computes only the rows that are missing. A --resume with other
 * parameters than sweep.json's, or a new sweep into a folder that already
 * has one, is refused (exit 2) and nothing is touched.
 *
 * Threads: the configurations run one after another, each period using
 * both cores (samples in parallel): measured faster on 2 cores than two
 * single-threaded shards side by side (0.98 s against 1.12 s for 40 rows of
 * the default scene).
 */
#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <jansson.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#ifdef BAC_MPI
#include <mpi.h>
#endif

#include "cli/cli.h"
#include "model/body.h"
#include "core/bac_clock.h"
#include "io/output.h"
#include "model/period.h"
#include "model/optimize.h"
#include "model/range.h"
#include "model/rft.h"
#include "model/scene.h"

#define NSWEPT 4
static const char *swept_names[NSWEPT] = {"nrods", "aspect", "amplitude", "nlambda"};

static const char *HEADER = "row,nrods,aspect,amplitude,nlambda,U_swim,U_x,U1_swim,U2_swim,eta,"
                            "P_swim,P_pull,Omega_max,samples,blobs_per_rod,blob_radius,"
                            "blob_spacing,wall_seconds,U1_rft\n";

static const char *HEADER_OPT = "row,nrods,aspect,amplitude,nlambda_eta_max,eta_max,"
                                "nlambda_speed_max,U_swim_at_speed_max,evaluations,"
                                "coarse_evaluations,seconds_coarse,seconds_refine\n";

/* The record of a sweep: the swept ranges' texts and the fixed scene. */
static char *manifest(const char *ranges[NSWEPT], const bac_scene *fixed, int shard_k,
                      int shard_m, const char *header)
{
    json_t *o = json_object(), *r = json_object(), *f = json_object();
    for (int i = 0; i < NSWEPT; i++)
        json_object_set_new(r, swept_names[i], json_string(ranges[i]));
    size_t np;
    const bac_param *ps = bac_params(&np);
    for (size_t i = 0; i < np; i++) {
        const char *base = (const char *)fixed + ps[i].offset;
        int swept = 0;
        for (int k = 0; k < NSWEPT; k++)
            swept |= !strcmp(ps[i].name, swept_names[k]);
        if (swept)
            continue;
        if (ps[i].type == BAC_PARAM_INT)
            json_object_set_new(f, ps[i].name, json_integer(*(const int *)(const void *)base));
        else
            json_object_set_new(f, ps[i].name, json_real(*(const double *)(const void *)base));
    }
    json_object_set_new(o, "program", json_string("bacillaria sweep"));
    json_object_set_new(o, "ranges", r);
    json_object_set_new(o, "fixed", f);
    json_object_set_new(o, "columns", json_string(header));
    json_object_set_new(o, "shard", json_pack("[ii]", shard_k, shard_m));
    char *t = json_dumps(o, JSON_INDENT(2) | JSON_SORT_KEYS | JSON_REAL_PRECISION(17));
    json_decref(o);
    return t;
}

static char *read_all(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    char *buf = NULL;
    size_t cap = 0, n = 0;
    for (;;) {
        if (n + 4096 > cap) {
            cap = cap ? 2 * cap : 65536;
            char *nb = realloc(buf, cap + 1);
            if (!nb) {
                free(buf);
                fclose(f);
                return NULL;
            }
            buf = nb;
        }
        size_t r = fread(buf + n, 1, cap - n, f);
        n += r;
        if (r == 0)
            break;
    }
    fclose(f);
    buf[n] = '\0';
    *len = n;
    return buf;
}

static void progress(int done, int total, double t0, int first_done)
{
    if (!isatty(2))
        return;
    int width = 40, fill = total ? done * width / total : width;
    double el = bac_clock_seconds() - t0;
    int since = done - first_done;
    double rate = el > 0 ? since / el : 0.0;
    double left = rate > 0 ? (total - done) / rate : 0.0;
    fprintf(stderr, "\r  [%.*s%*s] %d/%d rows, %.2f rows/s, %.0f s left ", fill,
            "########################################", width - fill, "", done, total, rate,
            left);
    if (done == total)
        fputc('\n', stderr);
    fflush(stderr);
}

/* The rows whose time series are written (--series): DIR/series/row_R.csv. */
typedef struct {
    const char *dir;           /* the sweep's folder */
    const unsigned char *rows; /* one flag a row, or NULL: none */
} series_sel;

/* Row `row` of the sweep as one CSV line (with its newline) in line; on
 * failure the message names the row. */
static bac_status row_line(const bac_scene fixed, double *const vals[NSWEPT],
                           const int nv[NSWEPT], long row, char *line, size_t cap, int *len,
                           char *msg, size_t msgcap, int optimize, const series_sel *ser)
{
    long q = row;
    int idx[NSWEPT];
    for (int k = NSWEPT - 1; k >= 0; k--) {
        idx[k] = (int)(q % nv[k]);
        q /= nv[k];
    }
    bac_scene sc = fixed;
    sc.nrods = (int)lround(vals[0][idx[0]]);
    sc.aspect = vals[1][idx[1]];
    sc.amplitude = vals[2][idx[2]];
    sc.nlambda = vals[3][idx[3]];
    bac_period p;
    bac_err err;
    double u1_rft = NAN;
    if (optimize) {
        bac_optimum o;
        bac_optimize_opts oo;
        bac_optimize_opts_default(&oo);
        oo.speed = optimize != 2; /* 2: --eta-only */
        bac_status so = bac_optimize(&sc, &oo, &o, &err);
        if (so) {
            snprintf(msg, msgcap, "row %ld (nrods %d, aspect %g, amplitude %g): %s", row,
                     sc.nrods, sc.aspect, sc.amplitude, err.msg);
            return so;
        }
        char speed[80] = ","; /* not asked (--eta-only): empty fields, not numbers */
        if (oo.speed)
            snprintf(speed, sizeof speed, "%.17g,%.17g", o.nlambda_speed_max,
                     o.U_swim_at_speed_max);
        *len = snprintf(line, cap, "%ld,%d,%.12g,%.12g,%.17g,%.17g,%s,%d,%d,%.6g,%.6g\n", row,
                        sc.nrods, sc.aspect, sc.amplitude, o.nlambda_eta_max, o.eta_max, speed,
                        o.evaluations, o.coarse_evaluations, o.seconds_coarse,
                        o.seconds_refine);
        return BAC_OK;
    }
    bac_status st = bac_period_compute(&sc, NULL, &p, &err);
    /* U1_rft is the colony's RFT: left empty for body flagellum */
    char rft[32] = "";
    if (st == BAC_OK && (bac_scene_body_kind(&sc)->flags & BAC_KIND_RODS)) {
        st = bac_rft_u1(&sc, p.samples, BAC_RFT_RATIO, p.theta, NULL, NULL, &u1_rft, &err);
        if (st)
            bac_period_free(&p);
        else
            snprintf(rft, sizeof rft, "%.17g", u1_rft);
    }
    if (st == BAC_OK && ser && ser->rows && ser->rows[row]) {
        char sdir[PATH_MAX], name[64];
        snprintf(sdir, sizeof sdir, "%s/series", ser->dir);
        snprintf(name, sizeof name, "row_%ld.csv", row);
        size_t clen = 0;
        char *csv = bac_timeseries_csv(&p, &clen);
        st = !csv ? bac_fail(&err, BAC_ENOMEM, "out of memory for the time series")
                  : bac_out_prepare_dir(sdir, &err);
        if (!st)
            st = bac_out_write_atomic(sdir, name, csv, clen, &err);
        free(csv);
        if (st)
            bac_period_free(&p);
    }
    if (st) {
        snprintf(msg, msgcap, "row %ld (nrods %d, aspect %g, amplitude %g, nlambda %g): %s", row,
                 sc.nrods, sc.aspect, sc.amplitude, sc.nlambda, err.msg);
        return st;
    }
    *len = snprintf(line, cap,
                    "%ld,%d,%.12g,%.12g,%.12g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,"
                    "%.17g,%d,%d,%.17g,%.17g,%.6g,%s\n",
                    row, sc.nrods, sc.aspect, sc.amplitude, sc.nlambda, p.U_swim, p.U_x,
                    p.U1_swim, p.U2_swim, p.eta, p.P_swim, p.P_pull, p.Omega_max, p.samples,
                    p.layout.blobs_per_rod, p.layout.blob_radius, p.layout.blob_spacing,
                    p.wall_seconds, rft);
    bac_period_free(&p);
    return BAC_OK;
}

#ifdef BAC_MPI
enum { TAG_REQ = 11, TAG_TASK = 12 };

/* A worker rank: ask rank 0 for a row, compute it, send the line back with
 * the next request ("!" and a message on failure); stop on row -1. */
static int mpi_worker(const bac_scene fixed, double *const vals[NSWEPT], const int nv[NSWEPT],
                      int optimize, const series_sel *ser)
{
    char buf[1024] = "";
    int n = 1;
    for (;;) {
        MPI_Send(buf, n, MPI_CHAR, 0, TAG_REQ, MPI_COMM_WORLD);
        long task;
        MPI_Recv(&task, 1, MPI_LONG, 0, TAG_TASK, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        if (task < 0)
            return BAC_EXIT_OK;
        int len = 0;
        char msg[900];
        if (row_line(fixed, vals, nv, task, buf, sizeof buf, &len, msg, sizeof msg, optimize,
                     ser)) {
            snprintf(buf, sizeof buf, "!%s", msg);
            len = (int)strlen(buf);
        }
        n = len + 1;
    }
}

/* Rank 0: answer every worker's next request with "stop". */
static void mpi_stop_all(int workers)
{
    for (int i = 0; i < workers; i++) {
        char buf[1024];
        MPI_Status ms;
        MPI_Recv(buf, sizeof buf, MPI_CHAR, MPI_ANY_SOURCE, TAG_REQ, MPI_COMM_WORLD, &ms);
        long stop = -1;
        MPI_Send(&stop, 1, MPI_LONG, ms.MPI_SOURCE, TAG_TASK, MPI_COMM_WORLD);
    }
}

/* Bigger configurations first: cost ~ (nrods aspect)^3, the dense solve. */
static const double *cost_key;
static int by_cost(const void *a, const void *b)
{
    double ca = cost_key[*(const long *)a], cb = cost_key[*(const long *)b];
    return ca < cb ? 1 : ca > cb ? -1 : (*(const long *)a > *(const long *)b) - (*(const long *)a < *(const long *)b);
}
#endif

int bac_cmd_sweep(int argc, char **argv)
{
    const char *cmd = "sweep";
    enum { O_OUT = BAC_CLI_OPT_OWN, O_RESUME, O_HELP, O_SHARD, O_OPTIMIZE, O_ETA_ONLY, O_SERIES, O_RANGE };
    struct option opts[64];
    size_t no = bac_cli_scene_options(opts, 48);
    /* the swept parameters take ranges instead of single values */
    for (size_t i = 0; i < no; i++)
        for (int k = 0; k < NSWEPT; k++)
            if (!strcmp(opts[i].name, swept_names[k]))
                opts[i].val = O_RANGE + k;
    opts[no++] = (struct option){"out", required_argument, NULL, O_OUT};
    opts[no++] = (struct option){"resume", no_argument, NULL, O_RESUME};
    opts[no++] = (struct option){"shard", required_argument, NULL, O_SHARD};
    opts[no++] = (struct option){"optimize", no_argument, NULL, O_OPTIMIZE};
    opts[no++] = (struct option){"eta-only", no_argument, NULL, O_ETA_ONLY};
    opts[no++] = (struct option){"series", required_argument, NULL, O_SERIES};
    opts[no++] = (struct option){"help", no_argument, NULL, O_HELP};
    opts[no++] = (struct option){NULL, 0, NULL, 0};

    bac_scene fixed;
    bac_scene_defaults(&fixed);
    const char *ranges[NSWEPT] = {"16", "8.7", "0.84", "0.2"};
    const char *out = NULL;
    int resume = 0, shard_k = 1, shard_m = 1, optimize = 0, eta_only = 0;
    const char *series_text = NULL;
    unsigned char *series_rows = NULL;
    char msg[PATH_MAX + BAC_ERR_LEN + 128];
    bac_err err;
    bac_cli_getopt_start();
    int c, fst;
    while ((c = bac_cli_next(cmd, argc, argv, opts, &fixed, &fst)) != -1) {
        if (c == BAC_CLI_FAIL)
            return fst;
        if (c >= O_RANGE && c < O_RANGE + NSWEPT) {
            ranges[c - O_RANGE] = optarg;
            continue;
        }
        switch (c) {
        case O_OUT:
            out = optarg;
            break;
        case O_RESUME:
            resume = 1;
            break;
        case O_OPTIMIZE:
            optimize = optimize ? optimize : 1;
            break;
        case O_ETA_ONLY:
            eta_only = 1;
            break;
        case O_SERIES:
            series_text = optarg;
            break;
        case O_SHARD: {
            char *end;
            long k = strtol(optarg, &end, 10), m = 0;
            if (end != optarg && *end == '/')
                m = strtol(end + 1, &end, 10);
            if (*end || k < 1 || m < 1 || k > m || m > 100000) {
                snprintf(msg, sizeof msg, "--shard must be K/M with 1 <= K <= M, got '%s'",
                         optarg);
                return bac_cli_error(cmd, BAC_EINPUT, msg);
            }
            shard_k = (int)k;
            shard_m = (int)m;
            break;
        }
        case O_HELP:
            printf("usage: bacillaria sweep [--nlambda R] [--nrods R] [--aspect R] [--amplitude R]\n"
                   "                        [other scene flags] [--resume] --out DIR\n\n"
                   "One period for every combination; one row each of DIR/sweep.csv with the\n"
                   "summary of bacillaria run. R: start:stop:step (stop included) or a list,\n"
                   "combined with commas, e.g. --nrods 10,16,20:60:10. Rows are appended\n"
                   "whole and fsync'd; after a kill, --resume computes only what is missing.\n"
                   "--optimize: instead of every N_lambda, the N_lambda of the largest eta and\n"
                   "of the largest |U_swim| for each (nrods, aspect, amplitude), into\n"
                   "DIR/optimize.csv (the eta_max map): a scan at preview, then Brent's\n"
                   "method at --quality to 1%% of N_lambda, as bacillaria optimize.\n"
                   "--eta-only: only the eta maximum (the speed columns are left empty).\n"
                   "--series ROWS: also the time series of these rows (row numbers as a list\n"
                   "or range, e.g. 0,5,10:20:1, or all) into DIR/series/row_R.csv, the columns\n"
                   "of bacillaria run's timeseries.csv.\n"
                   "--shard K/M computes only the rows r with r mod M = K - 1 (a job array's\n"
                   "task K of M; give each its own DIR and concatenate the CSVs).\n");
            return BAC_EXIT_OK;
        }
    }
    if (!out)
        return bac_cli_error(cmd, BAC_EINPUT, "--out DIR is required");

    /* Ranges, and every swept value checked against the parameter table. */
    double *vals[NSWEPT] = {NULL};
    int nv[NSWEPT] = {0};
    int status = BAC_EXIT_OK, mpi_size = 1, mpi_stopped = 1;
    char *man = NULL, *have = NULL;
    int fd = -1;
    bac_status st;
    for (int k = 0; k < NSWEPT; k++) {
        char flag[32];
        snprintf(flag, sizeof flag, "--%s", swept_names[k]);
        if ((st = bac_range_parse(ranges[k], flag, &vals[k], &nv[k], &err))) {
            status = bac_cli_error(cmd, st, err.msg);
            goto done;
        }
        const bac_param *p = bac_param_find(swept_names[k]);
        for (int i = 0; i < nv[k]; i++) {
            bac_scene probe = fixed;
            char text[64];
            snprintf(text, sizeof text, "%.17g", vals[k][i]);
            if ((st = bac_scene_set(&probe, p, text, &err))) {
                snprintf(msg, sizeof msg, "%s: %s", flag, err.msg);
                status = bac_cli_error(cmd, st, msg);
                goto done;
            }
        }
    }
    if (eta_only && !optimize) {
        status = bac_cli_error(cmd, BAC_EINPUT, "--eta-only needs --optimize");
        goto done;
    }
    if (optimize) { /* N_lambda is what is optimised: not swept */
        nv[3] = 1;
        ranges[3] = eta_only ? "optimised in [0, 2], eta only" : "optimised in [0, 2]";
        optimize = eta_only ? 2 : 1;
    }
    long total = 1;
    for (int k = 0; k < NSWEPT; k++)
        total *= nv[k];
    if (total > 10000000) {
        snprintf(msg, sizeof msg, "%ld combinations is more than 1e7", total);
        status = bac_cli_error(cmd, BAC_EINPUT, msg);
        goto done;
    }
    if (series_text) {
        if (optimize) {
            status = bac_cli_error(cmd, BAC_EINPUT, "--series: an optimisation has no time "
                                                    "series (drop --optimize)");
            goto done;
        }
        series_rows = calloc((size_t)total, 1);
        if (!series_rows) {
            status = bac_cli_error(cmd, BAC_ENOMEM, "out of memory");
            goto done;
        }
        if (!strcmp(series_text, "all")) {
            memset(series_rows, 1, (size_t)total);
        } else {
            double *rv = NULL;
            int nr = 0;
            if ((st = bac_range_parse(series_text, "--series", &rv, &nr, &err))) {
                status = bac_cli_error(cmd, st, err.msg);
                goto done;
            }
            for (int i = 0; i < nr; i++) {
                if (!(rv[i] >= 0 && rv[i] < total && rv[i] == floor(rv[i]))) {
                    snprintf(msg, sizeof msg, "--series: %.17g is not a row number (0 to %ld)",
                             rv[i], total - 1);
                    free(rv);
                    status = bac_cli_error(cmd, BAC_EINPUT, msg);
                    goto done;
                }
                series_rows[(long)rv[i]] = 1;
            }
            free(rv);
        }
    }
    series_sel ser = {.dir = out, .rows = series_rows};

#ifdef BAC_MPI
    {
        int on = 0, rank = 0;
        MPI_Initialized(&on);
        if (on) {
            MPI_Comm_rank(MPI_COMM_WORLD, &rank);
            MPI_Comm_size(MPI_COMM_WORLD, &mpi_size);
        }
        if (mpi_size > 1 && rank > 0) {
            status = mpi_worker(fixed, vals, nv, optimize, &ser);
            goto done;
        }
        mpi_stopped = mpi_size <= 1;
    }
#endif

    /* The folder and the record. */
    if ((st = bac_out_prepare_dir(out, &err))) {
        status = bac_cli_error(cmd, BAC_EINPUT, err.msg);
        goto done;
    }
    man = manifest(ranges, &fixed, shard_k, shard_m, optimize ? HEADER_OPT : HEADER);
    char mpath[PATH_MAX + 32], cpath[PATH_MAX + 32];
    const char *base = optimize ? "optimize" : "sweep";
    snprintf(mpath, sizeof mpath, "%s/%s.json", out, base);
    snprintf(cpath, sizeof cpath, "%s/%s.csv", out, base);
    size_t hlen = 0;
    have = read_all(mpath, &hlen);
    struct stat sb;
    int csv_exists = stat(cpath, &sb) == 0;
    if (resume) {
        if (!have) {
            snprintf(msg, sizeof msg, "--resume: no sweep in '%s' (no sweep.json)", out);
            status = bac_cli_error(cmd, BAC_EINPUT, msg);
            goto done;
        }
        if (strcmp(have, man) != 0) {
            snprintf(msg, sizeof msg,
                     "--resume: '%s/sweep.json' was made with other parameters; nothing changed",
                     out);
            status = bac_cli_error(cmd, BAC_EINPUT, msg);
            goto done;
        }
    } else if (have || csv_exists) {
        snprintf(msg, sizeof msg,
                 "'%s' already holds a sweep (use --resume, or another folder); nothing changed",
                 out);
        status = bac_cli_error(cmd, BAC_EINPUT, msg);
        goto done;
    } else if ((st = bac_out_write_atomic(out, optimize ? "optimize.json" : "sweep.json", man,
                                          strlen(man), &err))) {
        status = bac_cli_error(cmd, BAC_EINPUT, err.msg);
        goto done;
    }

    /* Rows already there (resume): whole lines only. */
    char *done_rows = calloc((size_t)total, 1);
    if (!done_rows) {
        status = bac_cli_error(cmd, BAC_ENOMEM, "out of memory");
        goto done;
    }
    size_t clen = 0;
    char *csv = csv_exists ? read_all(cpath, &clen) : NULL;
    int ndone = 0;
    if (csv) {
        size_t keep = clen;
        while (keep > 0 && csv[keep - 1] != '\n')
            keep--; /* a partial last line, from a crash: dropped */
        if (keep < clen && truncate(cpath, (off_t)keep) != 0) {
            snprintf(msg, sizeof msg, "cannot repair '%s': %s", cpath, strerror(errno));
            status = bac_cli_error(cmd, BAC_EIO, msg);
            free(csv);
            free(done_rows);
            goto done;
        }
        csv[keep] = '\0';
        for (char *line = csv; *line;) {
            char *nl = strchr(line, '\n');
            char *endp;
            long r = strtol(line, &endp, 10);
            if (endp != line && *endp == ',' && r >= 0 && r < total && !done_rows[r]) {
                done_rows[r] = 1;
                ndone++;
            }
            if (!nl)
                break;
            line = nl + 1;
        }
        free(csv);
    }
    fd = open(cpath, O_WRONLY | O_CREAT | O_APPEND, 0666);
    if (fd < 0) {
        snprintf(msg, sizeof msg, "output: cannot write '%s': %s", cpath, strerror(errno));
        status = bac_cli_error(cmd, BAC_EINPUT, msg);
        free(done_rows);
        goto done;
    }
    const char *header = optimize ? HEADER_OPT : HEADER;
    if (!csv_exists || (fstat(fd, &sb) == 0 && sb.st_size == 0)) {
        if (write(fd, header, strlen(header)) != (ssize_t)strlen(header) || fsync(fd) != 0) {
            snprintf(msg, sizeof msg, "output: cannot write '%s': %s", cpath, strerror(errno));
            status = bac_cli_error(cmd, BAC_EINPUT, msg);
            free(done_rows);
            goto done;
        }
    }

    double t0 = bac_clock_seconds();
    int first = ndone;
    long mine = 0;
    for (long row = 0; row < total; row++)
        mine += row % shard_m == shard_k - 1;
    int first_mine = 0;
    for (long row = 0; row < total; row++)
        first_mine += done_rows[row] && row % shard_m == shard_k - 1;
    ndone = first_mine;
    first = ndone;
#ifdef BAC_MPI
    if (mpi_size > 1) {
        /* Dynamic load balancing: rows to whoever asks, biggest first. */
        long npend = 0, *pend = malloc((size_t)total * sizeof *pend);
        double *cost = malloc((size_t)total * sizeof *cost);
        if (!pend || !cost) {
            free(pend);
            free(cost);
            status = bac_cli_error(cmd, BAC_ENOMEM, "out of memory");
            free(done_rows);
            goto done;
        }
        for (long row = 0; row < total; row++) {
            long q = row / nv[3] / nv[2]; /* (nrods, aspect) of the row */
            double a = vals[1][q % nv[1]], n = vals[0][q / nv[1]];
            cost[row] = pow(n * a, 3.0);
            if (!done_rows[row] && row % shard_m == shard_k - 1)
                pend[npend++] = row;
        }
        cost_key = cost;
        qsort(pend, (size_t)npend, sizeof *pend, by_cost);
        long next = 0;
        int active = mpi_size - 1, failed = 0;
        while (active > 0) {
            MPI_Status ms;
            int flag = 0;
            MPI_Iprobe(MPI_ANY_SOURCE, TAG_REQ, MPI_COMM_WORLD, &flag, &ms);
            if (!flag) {
                struct timespec ts = {0, 1000000}; /* no busy wait: leave the core */
                nanosleep(&ts, NULL);
                continue;
            }
            char buf[1024];
            int n = 0;
            MPI_Recv(buf, sizeof buf, MPI_CHAR, ms.MPI_SOURCE, TAG_REQ, MPI_COMM_WORLD, &ms);
            MPI_Get_count(&ms, MPI_CHAR, &n);
            if (n > 1 && buf[0] == '!') {
                if (!failed)
                    status = bac_cli_error(cmd, BAC_ENUM, buf + 1);
                failed = 1;
            } else if (n > 1) {
                int len = (int)strlen(buf);
                if (write(fd, buf, (size_t)len) != len || fsync(fd) != 0) {
                    if (!failed) {
                        snprintf(msg, sizeof msg, "output: cannot append to '%s': %s", cpath,
                                 strerror(errno));
                        status = bac_cli_error(cmd, BAC_EIO, msg);
                    }
                    failed = 1;
                } else {
                    ndone++;
                    progress(ndone, (int)mine, t0, first);
                }
            }
            long task = (!failed && next < npend) ? pend[next++] : -1;
            MPI_Send(&task, 1, MPI_LONG, ms.MPI_SOURCE, TAG_TASK, MPI_COMM_WORLD);
            if (task < 0)
                active--;
        }
        mpi_stopped = 1;
        free(pend);
        free(cost);
        free(done_rows);
        if (!failed)
            printf("wrote %s: %ld rows (%d computed now by %d ranks, %.1f s)\n", cpath, mine,
                   ndone - first, mpi_size - 1, bac_clock_seconds() - t0);
        goto done;
    }
#endif
    for (long row = 0; row < total; row++) {
        if (done_rows[row] || row % shard_m != shard_k - 1)
            continue;
        char line[1024];
        int len = 0;
        if ((st = row_line(fixed, vals, nv, row, line, sizeof line, &len, msg, sizeof msg,
                           optimize, &ser))) {
            status = bac_cli_error(cmd, st, msg);
            free(done_rows);
            goto done;
        }
        /* one write of the whole line on an O_APPEND file, then fsync */
        if (write(fd, line, (size_t)len) != len || fsync(fd) != 0) {
            snprintf(msg, sizeof msg, "output: cannot append to '%s': %s", cpath,
                     strerror(errno));
            status = bac_cli_error(cmd, BAC_EIO, msg);
            free(done_rows);
            goto done;
        }
        ndone++;
        progress(ndone, (int)mine, t0, first);
    }
    free(done_rows);
    printf("wrote %s: %ld rows%s (%d computed now, %.1f s)\n", cpath, mine,
           shard_m > 1 ? " of this shard" : "", ndone - first, bac_clock_seconds() - t0);
done:
#ifdef BAC_MPI
    if (!mpi_stopped)
        mpi_stop_all(mpi_size - 1);
#else
    (void)mpi_stopped;
    (void)mpi_size;
#endif
    if (fd >= 0)
        close(fd);
    free(man);
    free(have);
    free(series_rows);
    for (int k = 0; k < NSWEPT; k++)
        free(vals[k]);
    return status;
}
