/*
 * test_sweep.c: sweep ranges and `bacillaria sweep` (src/model/range.c,
 * src/cli/cmd_sweep.c), run as a user runs it.
 *
 * - ranges: start:stop:step includes stop, lists combine, bad texts are
 *   refused with the flag and the text named;
 * - a sweep killed with SIGKILL mid-way and resumed has every row exactly
 *   once, and the same numbers as a sweep run in one go (the rows are
 *   deterministic: 1e-15);
 * - bad ranges, a --resume with other parameters, and a new sweep into a
 *   folder that holds one are refused (exit 2) and nothing is changed;
 * - the waveform's harmonic swept (--harmonic-amplitude, --harmonic-phase):
 *   every row is the period of that waveform computed on its own (the same
 *   doubles), a dropped term is the pure sine (dtheta 0), an even harmonic
 *   turns; a row that would part the cells is refused before anything is
 *   written, and so are --harmonic alone and a resume with another K.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "model/range.h"
#include "model/optimize.h"
#include "model/period.h"

static const char *bin(void)
{
    const char *b = getenv("BAC_BIN");
    return b ? b : "build/bacillaria";
}

static void test_ranges(void **state)
{
    (void)state;
    double *v;
    int n;
    bac_err err;
    assert_int_equal(bac_range_parse("0:2:0.025", "--nlambda", &v, &n, &err), BAC_OK);
    assert_int_equal(n, 81);
    assert_true(fabs(v[80] - 2.0) < 1e-12);
    free(v);
    assert_int_equal(bac_range_parse("10,16,20:60:10", "--nrods", &v, &n, &err), BAC_OK);
    assert_int_equal(n, 7);
    const double want[7] = {10, 16, 20, 30, 40, 50, 60};
    for (int i = 0; i < 7; i++)
        assert_true(v[i] == want[i]);
    free(v);
    const char *bad[][2] = {{"0:2:0", "step"}, {"2:0:0.1", "below"}, {"a:b", "start:stop:step"},
                            {"", "empty"},     {"1,,2", "empty"},    {"x", "not a number"}};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        assert_int_equal(bac_range_parse(bad[i][0], "--nlambda", &v, &n, &err), BAC_EINPUT);
        assert_non_null(strstr(err.msg, "--nlambda"));
        assert_non_null(strstr(err.msg, bad[i][1]));
        assert_null(v);
    }
}

/* Start `bacillaria sweep args...` with its stdout and stderr into the
 * files named (NULL: inherited); its pid. */
static pid_t spawn_sweep(const char *const *args, const char *out, const char *errf)
{
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        if (out)
            freopen(out, "w", stdout);
        if (errf)
            freopen(errf, "w", stderr);
        char *argv[40];
        int k = 0;
        argv[k++] = (char *)bin();
        argv[k++] = "sweep";
        for (; args[k - 2] && k < 39; k++)
            argv[k] = (char *)args[k - 2];
        argv[k] = NULL;
        execv(argv[0], argv);
        _exit(127);
    }
    return pid;
}

static int wait_sweep(pid_t pid)
{
    int st;
    waitpid(pid, &st, 0);
    return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

static int run_sweep(const char *const *args, int quiet)
{
    return wait_sweep(spawn_sweep(args, quiet ? "/dev/null" : NULL, quiet ? "/dev/null" : NULL));
}

/* The same, stdout and stderr into out and errf. */
static int run_sweep_to(const char *const *args, const char *out, const char *errf)
{
    return wait_sweep(spawn_sweep(args, out, errf));
}

/* The whole of a (small) file, NUL-terminated (malloc'd); "" if missing. */
static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    char *buf = calloc(1, 1 << 20);
    assert_non_null(buf);
    if (f) {
        size_t n = fread(buf, 1, (1 << 20) - 1, f);
        buf[n] = '\0';
        fclose(f);
    }
    return buf;
}

static int count_lines(const char *path)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return 0;
    int n = 0, c;
    while ((c = fgetc(f)) != EOF)
        n += c == '\n';
    fclose(f);
    return n;
}

/* rows[r] = U_swim of row r; returns rows seen, -1 on a duplicate. */
static int read_rows(const char *path, double *rows, int total)
{
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    char line[2048];
    int seen = 0;
    char *got = calloc((size_t)total, 1);
    assert_non_null(fgets(line, sizeof line, f)); /* header */
    while (fgets(line, sizeof line, f)) {
        int r;
        double a, b, c, d, u;
        assert_int_equal(sscanf(line, "%d,%lf,%lf,%lf,%lf,%lf", &r, &a, &b, &c, &d, &u), 6);
        assert_true(r >= 0 && r < total);
        if (got[r]) {
            seen = -1;
            break;
        }
        got[r] = 1;
        rows[r] = u;
        seen++;
    }
    free(got);
    fclose(f);
    return seen;
}

static void test_kill_and_resume(void **state)
{
    (void)state;
    char a[256], b[256], ca[300], cb[300];
    snprintf(a, sizeof a, "/tmp/bac_sweep_%d_a", (int)getpid());
    snprintf(b, sizeof b, "/tmp/bac_sweep_%d_b", (int)getpid());
    snprintf(ca, sizeof ca, "%s/sweep.csv", a);
    snprintf(cb, sizeof cb, "%s/sweep.csv", b);
    const int total = 21;
    /* reference: in one go */
    assert_int_equal(run_sweep((const char *const[]){"--nlambda", "0:2:0.1", "--quality",
                                                     "preview", "--out", b, NULL},
                               1),
                     0);
    /* the same, killed with SIGKILL once a few rows are in */
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        freopen("/dev/null", "w", stdout);
        freopen("/dev/null", "w", stderr);
        execl(bin(), bin(), "sweep", "--nlambda", "0:2:0.1", "--quality", "preview", "--out", a,
              (char *)NULL);
        _exit(127);
    }
    int lines = 0;
    for (int i = 0; i < 2000 && lines < 4; i++) {
        struct timespec ts = {0, 1000000};
        nanosleep(&ts, NULL);
        lines = count_lines(ca);
    }
    kill(pid, SIGKILL);
    int st;
    waitpid(pid, &st, 0);
    int before = count_lines(ca) - 1;
    print_message("killed after %d of %d rows\n", before, total);
    assert_true(WIFSIGNALED(st) || before == total);
    /* resume: only the missing rows */
    assert_int_equal(run_sweep((const char *const[]){"--nlambda", "0:2:0.1", "--quality",
                                                     "preview", "--resume", "--out", a, NULL},
                               1),
                     0);
    double ra[21], rb[21];
    assert_int_equal(read_rows(ca, ra, total), total);
    assert_int_equal(read_rows(cb, rb, total), total);
    for (int r = 0; r < total; r++)
        assert_true(fabs(ra[r] - rb[r]) <= 1e-15 * fmax(1.0, fabs(rb[r])));
    /* refused: other parameters, a second sweep into a full folder, bad ranges */
    assert_int_equal(run_sweep((const char *const[]){"--nlambda", "0:1:0.1", "--resume", "--out",
                                                     a, NULL},
                               1),
                     2);
    assert_int_equal(run_sweep((const char *const[]){"--nlambda", "0:2:0.1", "--out", a, NULL}, 1),
                     2);
    /* the waveform is part of the record: another one is another sweep */
    assert_int_equal(run_sweep((const char *const[]){"--nlambda", "0:2:0.1", "--quality",
                                                     "preview", "--waveform", "1:1:0,3:0.2:0",
                                                     "--resume", "--out", a, NULL},
                               1),
                     2);
    const char *bad[] = {"0:2:0", "2:0:0.1", "a:b", ""};
    for (int i = 0; i < 4; i++)
        assert_int_equal(run_sweep((const char *const[]){"--nlambda", bad[i], "--out", a, NULL},
                                   1),
                         2);
    assert_int_equal(run_sweep((const char *const[]){"--nlambda", "0", "--out", "/proc/bac", NULL},
                               1),
                     2);
    assert_int_equal(count_lines(ca), total + 1); /* nothing changed */
    char cmd[700];
    snprintf(cmd, sizeof cmd, "rm -rf '%s' '%s'", a, b);
    assert_int_equal(system(cmd), 0);
}

/* --shard K/M: the shards together are the whole sweep, each row once. */
static void test_shards(void **state)
{
    (void)state;
    char d[3][256], c[3][300];
    for (int i = 0; i < 3; i++) {
        snprintf(d[i], sizeof d[i], "/tmp/bac_shard_%d_%d", (int)getpid(), i);
        snprintf(c[i], sizeof c[i], "%s/sweep.csv", d[i]);
    }
    assert_int_equal(run_sweep((const char *const[]){"--nlambda", "0:1:0.25", "--nrods", "5,6",
                                                     "--aspect", "4", "--out", d[0], NULL},
                               1),
                     0);
    const char *shard[2] = {"1/2", "2/2"};
    for (int i = 0; i < 2; i++)
        assert_int_equal(run_sweep((const char *const[]){"--nlambda", "0:1:0.25", "--nrods",
                                                         "5,6", "--aspect", "4", "--shard",
                                                         shard[i], "--out", d[1 + i], NULL},
                                   1),
                         0);
    double all[10], s1[10], s2[10];
    for (int r = 0; r < 10; r++)
        s1[r] = s2[r] = NAN;
    assert_int_equal(read_rows(c[0], all, 10), 10);
    assert_int_equal(read_rows(c[1], s1, 10), 5);
    assert_int_equal(read_rows(c[2], s2, 10), 5);
    for (int r = 0; r < 10; r++) {
        double v = r % 2 == 0 ? s1[r] : s2[r];
        assert_true(v == all[r]);
    }
    assert_int_equal(run_sweep((const char *const[]){"--shard", "3/2", "--out", d[0], NULL}, 1),
                     2);
    char cmd[1000];
    snprintf(cmd, sizeof cmd, "rm -rf '%s' '%s' '%s'", d[0], d[1], d[2]);
    assert_int_equal(system(cmd), 0);
}

/* --series: the chosen rows' time series, byte for byte the timeseries.csv
 * of bacillaria run for the same scene; other rows have none. */
static void test_series(void **state)
{
    (void)state;
    char d[64], cmd[2400];
    snprintf(d, sizeof d, "/tmp/bac_series_%d", (int)getpid());
    assert_int_equal(run_sweep((const char *const[]){"--nrods", "6", "--nlambda", "0:1:0.5",
                                                     "--series", "1", "--out", d, NULL},
                               1),
                     0);
    snprintf(cmd, sizeof cmd,
             "'%s' run --nrods 6 --nlambda 0.5 --out '%s/run' >/dev/null && "
             "cmp -s '%s/run/timeseries.csv' '%s/series/row_1.csv' && "
             "test ! -e '%s/series/row_0.csv' && test ! -e '%s/series/row_2.csv'",
             bin(), d, d, d, d, d);
    assert_int_equal(system(cmd), 0);
    /* a row that does not exist, and --series with --optimize: exit 2 */
    assert_int_equal(run_sweep((const char *const[]){"--nrods", "6", "--nlambda", "0:1:0.5",
                                                     "--series", "3", "--out", d, NULL},
                               1),
                     2);
    assert_int_equal(run_sweep((const char *const[]){"--optimize", "--nrods", "6", "--series",
                                                     "0", "--out", d, NULL},
                               1),
                     2);
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", d);
    assert_int_equal(system(cmd), 0);
}

/* sweep --optimize: one row per (nrods, aspect) with the best N_lambda. */
static void test_optimize_map(void **state)
{
    (void)state;
    char d[256], c[320];
    snprintf(d, sizeof d, "/tmp/bac_optmap_%d", (int)getpid());
    snprintf(c, sizeof c, "%s/optimize.csv", d);
    assert_int_equal(run_sweep((const char *const[]){"--optimize", "--nrods", "6,8", "--aspect",
                                                     "4", "--quality", "preview", "--out", d,
                                                     NULL},
                               1),
                     0);
    assert_int_equal(count_lines(c), 3);
    FILE *f = fopen(c, "r");
    char line[1024];
    assert_non_null(fgets(line, sizeof line, f));
    assert_non_null(strstr(line, "nlambda_eta_max"));
    while (fgets(line, sizeof line, f)) {
        int r, n, ev, evc;
        double a, al, xe, e, xs, us;
        assert_int_equal(sscanf(line, "%d,%d,%lf,%lf,%lf,%lf,%lf,%lf,%d,%d", &r, &n, &a, &al,
                                &xe, &e, &xs, &us, &ev, &evc),
                         10);
        /* the row is bacillaria optimize's answer for that colony */
        bac_scene sc;
        bac_scene_defaults(&sc);
        sc.nrods = n;
        sc.aspect = a;
        sc.quality = BAC_QUALITY_PREVIEW;
        bac_optimize_opts oo;
        bac_optimize_opts_default(&oo);
        bac_optimum o;
        bac_err err;
        assert_int_equal(bac_optimize(&sc, &oo, &o, &err), BAC_OK);
        assert_true(fabs(xe - o.nlambda_eta_max) <= 1e-12 && fabs(e - o.eta_max) <= 1e-15);
        assert_true(fabs(us - o.U_swim_at_speed_max) <= 1e-15);
        assert_int_equal(ev, o.evaluations);
        assert_int_equal(evc, 0); /* preview scene: the scan is at its own quality */
    }
    fclose(f);
    char cmd[700];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", d);
    assert_int_equal(system(cmd), 0);
}

/* The harmonic's amplitude and phase as swept parameters: each row is the
 * period of its waveform, computed here on its own. */
static void test_harmonic_sweep(void **state)
{
    (void)state;
    char d[256], c[320], cmd[700];
    snprintf(d, sizeof d, "/tmp/bac_harm_%d", (int)getpid());
    snprintf(c, sizeof c, "%s/sweep.csv", d);
    assert_int_equal(run_sweep((const char *const[]){"--amplitude", "0.5", "--nrods", "8",
                                                     "--harmonic-amplitude", "0,0.3",
                                                     "--harmonic-phase", "0,90", "--nlambda",
                                                     "0.2,0.4", "--quality", "preview", "--out",
                                                     d, NULL},
                               1),
                     0);
    FILE *f = fopen(c, "r");
    assert_non_null(f);
    char line[2048];
    assert_non_null(fgets(line, sizeof line, f));
    size_t hl = strlen(line);
    const char *tail = ",U1_rft,c2,p2,dtheta,R_circle\n";
    assert_true(hl > strlen(tail) && !strcmp(line + hl - strlen(tail), tail));
    int rows = 0, turned = 0;
    while (fgets(line, sizeof line, f)) {
        /* 0 row, 4 nlambda, 5 U_swim, 19 c2, 20 p2, 21 dtheta, 22 R_circle */
        char *fld[24];
        int nf = 0;
        for (char *q = line; nf < 24;) {
            fld[nf++] = q;
            char *comma = strchr(q, ',');
            if (!comma)
                break;
            *comma = '\0';
            q = comma + 1;
        }
        assert_int_equal(nf, 23);
        int r = atoi(fld[0]);
        double nl = atof(fld[4]), u = atof(fld[5]), cc = atof(fld[19]), pp = atof(fld[20]);
        double dth = atof(fld[21]);
        /* row order: c2, then p2, then nlambda fastest */
        assert_true(nl == (r % 2 ? 0.4 : 0.2));
        assert_true(pp == (r / 2 % 2 ? 90.0 : 0.0));
        assert_true(cc == (r / 4 ? 0.3 : 0.0));
        bac_scene sc;
        bac_scene_defaults(&sc);
        sc.nrods = 8;
        sc.amplitude = 0.5;
        sc.nlambda = nl;
        sc.quality = BAC_QUALITY_PREVIEW;
        char w[64];
        snprintf(w, sizeof w, cc == 0 ? "1:1:0" : "1:1:0,2:%.17g:%.17g", cc, pp);
        bac_err err;
        assert_int_equal(bac_waveform_parse(w, &sc.waveform, &err), BAC_OK);
        bac_period p;
        assert_int_equal(bac_period_compute(&sc, NULL, &p, &err), BAC_OK);
        assert_true(u == p.U_swim);
        assert_true(dth == p.dtheta);
        if (cc == 0) { /* the term dropped: the sine, straight, R_circle empty */
            assert_true(dth == 0.0);
            assert_string_equal(fld[22], "\n");
        } else if (pp == 0) {
            turned += fabs(dth) > 0.1; /* measured 0.3 to 0.6 rad at these */
            assert_true(fabs(atof(fld[22]) - p.R_circle) <= 1e-15 * p.R_circle);
        }
        bac_period_free(&p);
        rows++;
    }
    fclose(f);
    assert_int_equal(rows, 8);
    assert_int_equal(turned, 2);
    /* a resume with another harmonic is refused, the CSV untouched */
    assert_int_equal(run_sweep((const char *const[]){"--amplitude", "0.5", "--nrods", "8",
                                                     "--harmonic", "4", "--harmonic-amplitude",
                                                     "0,0.3", "--harmonic-phase", "0,90",
                                                     "--nlambda", "0.2,0.4", "--quality",
                                                     "preview", "--resume", "--out", d, NULL},
                               1),
                     2);
    assert_int_equal(count_lines(c), 9);
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", d);
    assert_int_equal(system(cmd), 0);
    /* a harmonic that parts the cells at one row: refused before any file */
    assert_int_equal(run_sweep((const char *const[]){"--harmonic-amplitude", "0,0.5", "--out", d,
                                                     NULL},
                               1),
                     2);
    struct stat sb;
    assert_true(stat(d, &sb) != 0);
    /* --harmonic with nothing swept; a phase for a term not in the waveform */
    assert_int_equal(run_sweep((const char *const[]){"--harmonic", "3", "--out", d, NULL}, 1), 2);
    assert_int_equal(
        run_sweep((const char *const[]){"--harmonic-phase", "0,90", "--out", d, NULL}, 1), 2);
    assert_true(stat(d, &sb) != 0);
}

/* The lines of a file (at most max, their newlines kept), as malloc'd
 * strings; how many. */
static int load_lines(const char *path, char **lines, int max)
{
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    char buf[4096];
    int n = 0;
    while (n < max && fgets(buf, sizeof buf, f))
        lines[n++] = strdup(buf);
    fclose(f);
    return n;
}

static void free_lines(char **lines, int n)
{
    for (int i = 0; i < n; i++)
        free(lines[i]);
}

/* line with field k replaced by val (val NULL: the line cut after k fields). */
static char *edit_field(const char *line, int k, const char *val)
{
    char *out = calloc(1, strlen(line) + 64);
    assert_non_null(out);
    const char *q = line;
    for (int i = 0; i < k && q; i++) {
        const char *c = strchr(q, ',');
        q = c ? c + 1 : NULL;
    }
    assert_non_null(q);
    size_t pre = (size_t)(q - line);
    if (!val) {
        memcpy(out, line, pre - 1); /* without its comma */
        strcat(out, "\n");
        return out;
    }
    memcpy(out, line, pre);
    strcat(out, val);
    const char *rest = q + strcspn(q, ",\n");
    strcat(out, rest);
    return out;
}

/* Every row of want is in got once, the same but for the timing columns
 * (wall_seconds, seconds_coarse, seconds_refine), and got has no other;
 * the number of rows. */
static int same_rows(const char *want, const char *got)
{
    char *a[2100], *b[2100];
    int na = load_lines(want, a, 2100), nb = load_lines(got, b, 2100);
    assert_true(na >= 1 && nb >= 1);
    assert_string_equal(a[0], b[0]);
    int timing[64] = {0}, col = 0;
    for (const char *q = a[0]; *q; col++) {
        size_t n = strcspn(q, ",\n");
        timing[col] = (n == 12 && !strncmp(q, "wall_seconds", n)) ||
                      (n == 14 && !strncmp(q, "seconds_coarse", n)) ||
                      (n == 14 && !strncmp(q, "seconds_refine", n));
        q += n;
        if (*q)
            q++;
        if (*q == '\0' || q[-1] == '\n')
            break;
    }
    for (int f = 0; f < 2; f++) /* blank the timing fields */
        for (int i = 1; i < (f ? nb : na); i++) {
            char *line = f ? b[i] : a[i];
            for (int k = 0; k < 64; k++)
                if (timing[k]) {
                    char *e = edit_field(line, k, "T");
                    free(line);
                    line = e;
                }
            if (f)
                b[i] = line;
            else
                a[i] = line;
        }
    assert_int_equal(na, nb);
    for (int i = 1; i < na; i++) {
        int found = 0;
        for (int j = 1; j < nb; j++)
            found += !strcmp(a[i], b[j]);
        if (found != 1)
            print_error("row line '%s' found %d times in %s\n", a[i], found, got);
        assert_int_equal(found, 1);
    }
    free_lines(a, na);
    free_lines(b, nb);
    return na - 1;
}

/* Issue 13: a full disk mid-sweep. On a 64 kB tmpfs the CSV fills up: the
 * sweep fails with the real error (ENOSPC, not a stale errno), the row that
 * did not fit is taken back whole (the CSV ends with a whole line, every
 * line whole), and after the space is freed --resume completes the sweep,
 * equal to a sweep run in one go. Needs root (mount); skipped otherwise. */
static char full_mount[256]; /* mounted by test_disk_full, until its teardown */

static int unmount_full(void **state)
{
    (void)state;
    if (full_mount[0]) {
        char cmd[700];
        snprintf(cmd, sizeof cmd, "umount '%s' 2>/dev/null; rm -rf '%s'", full_mount,
                 full_mount);
        if (system(cmd) != 0)
            return -1;
        full_mount[0] = '\0';
    }
    return 0;
}

static void test_disk_full(void **state)
{
    (void)state;
    if (geteuid() != 0) {
        print_message("skipped: mounting a small tmpfs needs root\n");
        skip();
    }
    char m[256], d[300], c[320], ref[300], rc[320], o[300], e[300], cmd[1400];
    snprintf(m, sizeof m, "/tmp/bac_full_%d", (int)getpid());
    snprintf(d, sizeof d, "%s/s", m);
    snprintf(c, sizeof c, "%s/sweep.csv", d);
    snprintf(ref, sizeof ref, "/tmp/bac_full_%d_ref", (int)getpid());
    snprintf(rc, sizeof rc, "%s/sweep.csv", ref);
    snprintf(o, sizeof o, "/tmp/bac_full_%d.out", (int)getpid());
    snprintf(e, sizeof e, "/tmp/bac_full_%d.err", (int)getpid());
    mkdir(m, 0755);
    snprintf(cmd, sizeof cmd, "mount -t tmpfs -o size=64k tmpfs '%s' 2>/dev/null", m);
    if (system(cmd) != 0) {
        rmdir(m);
        print_message("skipped: mount -t tmpfs is not permitted here\n");
        skip();
    }
    snprintf(full_mount, sizeof full_mount, "%s", m);
    const int total = 501; /* about 260 bytes a row: 130 kB, twice the disk */
    const char *args[] = {"--nlambda", "0:2:0.004", "--nrods", "4", "--aspect", "4",
                          "--quality", "preview", "--out", d, NULL};
    const char *resume[] = {"--nlambda", "0:2:0.004", "--nrods", "4", "--aspect", "4",
                            "--quality", "preview", "--resume", "--out", d, NULL};
    const char *clean[] = {"--nlambda", "0:2:0.004", "--nrods", "4", "--aspect", "4",
                           "--quality", "preview", "--out", ref, NULL};
    int st = run_sweep_to(args, o, e);
    char *msg = slurp(e);
    print_message("full: exit %d: %s", st, msg);
    assert_int_equal(st, 2);
    assert_non_null(strstr(msg, "No space left on device"));
    assert_null(strstr(msg, "Inappropriate ioctl"));
    free(msg);
    char *text = slurp(c);
    size_t n = strlen(text);
    assert_true(n > 1000 && text[n - 1] == '\n');
    int lines = 0;
    for (char *q = text; *q;) { /* every line whole: 19 fields */
        char *nl = strchr(q, '\n');
        int commas = 0;
        for (char *p = q; p < nl; p++)
            commas += *p == ',';
        assert_int_equal(commas, 18);
        lines++;
        q = nl + 1;
    }
    free(text);
    print_message("%d rows fitted of %d\n", lines - 1, total);
    assert_true(lines - 1 > 0 && lines - 1 < total);
    snprintf(cmd, sizeof cmd, "mount -o remount,size=2m '%s'", m);
    assert_int_equal(system(cmd), 0);
    assert_int_equal(run_sweep_to(resume, o, e), 0);
    assert_int_equal(run_sweep(clean, 1), 0);
    assert_int_equal(same_rows(rc, c), total);
    snprintf(cmd, sizeof cmd, "rm -rf '%s' '%s' '%s'", ref, o, e);
    assert_int_equal(system(cmd), 0);
}

/* Issue 13: every row's scene is checked before anything is written: a
 * plan whose last rows are bad leaves an existing folder untouched and
 * creates none; --optimize with --nlambda (the optimiser chooses N_lambda)
 * is refused, naming both. */
static void test_plan_refused_whole(void **state)
{
    (void)state;
    char d[256], e[300], cmd[700];
    snprintf(d, sizeof d, "/tmp/bac_refused_%d", (int)getpid());
    snprintf(e, sizeof e, "/tmp/bac_refused_%d.err", (int)getpid());
    assert_int_equal(mkdir(d, 0755), 0);
    /* rows 4, 5 (c2 = 0.5) part the cells; rows 0 to 3 are fine */
    const char *last_bad[] = {"--nlambda", "0,0.5", "--harmonic-amplitude", "0,0.2,0.5",
                              "--quality", "preview", "--out", d, NULL};
    assert_int_equal(run_sweep_to(last_bad, "/dev/null", e), 2);
    char *msg = slurp(e);
    assert_non_null(strstr(msg, "bacillaria sweep: error: row 4 "));
    free(msg);
    snprintf(cmd, sizeof cmd, "test -z \"$(ls -A '%s')\"", d); /* still empty: no lock, no record */
    assert_int_equal(system(cmd), 0);
    assert_int_equal(rmdir(d), 0);
    assert_int_equal(run_sweep(last_bad, 1), 2);
    struct stat sb;
    assert_true(stat(d, &sb) != 0);
    /* --optimize chooses N_lambda: a --nlambda given is a conflict */
    const char *opt[] = {"--optimize", "--nlambda", "0.3", "--nrods", "4", "--quality",
                         "preview", "--out", d, NULL};
    assert_int_equal(run_sweep_to(opt, "/dev/null", e), 2);
    msg = slurp(e);
    assert_non_null(strstr(msg, "--nlambda 0.3: --optimize chooses N_lambda itself"));
    free(msg);
    assert_true(stat(d, &sb) != 0);
    unlink(e);
}

/* The MPI build: mpirun -n 2 (one coordinator, one worker) writes the same
 * sweep.csv as the serial sweep, row for row. */
static void test_mpi_equals_serial(void **state)
{
    (void)state;
    const char *mbin = getenv("BAC_MPI_BIN") ? getenv("BAC_MPI_BIN") : "build-mpi/bacillaria";
    if (access(mbin, X_OK) != 0) {
        print_error("%s missing: make test builds it with mpicc (OpenMPI, scripts/install-deps)\n",
                    mbin);
        fail();
    }
    char d[2][256], c[2][600], cmd[1600];
    for (int i = 0; i < 2; i++) {
        snprintf(d[i], sizeof d[i], "/tmp/bac_mpi_%d_%d", (int)getpid(), i);
        snprintf(c[i], sizeof c[i], "%s/sweep.csv", d[i]);
    }
    assert_int_equal(run_sweep((const char *const[]){"--nlambda", "0:1:0.25", "--nrods", "5,8",
                                                     "--aspect", "4", "--out", d[0], NULL},
                               1),
                     0);
    snprintf(cmd, sizeof cmd,
             "mpirun -n 2 --oversubscribe --allow-run-as-root %s sweep --nlambda 0:1:0.25 "
             "--nrods 5,8 --aspect 4 --out %s > /dev/null 2>&1",
             mbin, d[1]);
    assert_int_equal(system(cmd), 0);
    double a[10], b[10];
    assert_int_equal(read_rows(c[0], a, 10), 10);
    assert_int_equal(read_rows(c[1], b, 10), 10);
    for (int r = 0; r < 10; r++)
        assert_true(a[r] == b[r]);
    snprintf(cmd, sizeof cmd, "rm -rf '%s' '%s'", d[0], d[1]);
    assert_int_equal(system(cmd), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_ranges),
        cmocka_unit_test(test_kill_and_resume),
        cmocka_unit_test(test_shards),
        cmocka_unit_test(test_optimize_map),
        cmocka_unit_test(test_series),
        cmocka_unit_test(test_harmonic_sweep),
        cmocka_unit_test_teardown(test_disk_full, unmount_full),
        cmocka_unit_test(test_plan_refused_whole),
        cmocka_unit_test(test_mpi_equals_serial),
    };
    return cmocka_run_group_tests_name("sweep", tests, NULL, NULL);
}
