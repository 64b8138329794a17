/*
 * test_sweep.c: sweep ranges and `bacillaria sweep` (src/study/range.c,
 * src/cmd/cmd_sweep.c), run as a user runs it.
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
 *   written, and so are --harmonic alone and a resume with another K;
 * - issue 13: a second sweep on a folder in use (new or --resume) is
 *   refused by the folder's lock, naming the first's pid, and the first's
 *   rows are there once; --resume removes and recomputes every corrupt
 *   row (cut short, a parameter not the plan's, twice, garbage, not a
 *   number, empty where it must not be, out of range, partial) and keeps
 *   the good ones in place, the result a clean sweep's row for row, with
 *   no false alarm on clean sweeps of every kind; a full disk (a 64 kB
 *   tmpfs, root only) fails with ENOSPC named, the CSV left ending with a
 *   whole row, and --resume completes it; a plan whose last rows are bad
 *   touches nothing; --optimize with --nlambda is refused; the MPI
 *   build's rank 0 holds the lock too (refused, no hang, while this test
 *   holds it).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "study/range.h"
#include "study/optimize.h"
#include "period/period.h"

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
        bac_rods_of(&sc)->aspect = a;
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
    const char *tail = ",U1_rft,c2,p2,dtheta,R_circle,quality,body\n";
    assert_true(hl > strlen(tail) && !strcmp(line + hl - strlen(tail), tail));
    int rows = 0, turned = 0;
    while (fgets(line, sizeof line, f)) {
        /* 0 row, 4 nlambda, 5 U_swim, 19 c2, 20 p2, 21 dtheta, 22 R_circle,
         * 23 quality, 24 body */
        char *fld[26];
        int nf = 0;
        for (char *q = line; nf < 26;) {
            fld[nf++] = q;
            char *comma = strchr(q, ',');
            if (!comma)
                break;
            *comma = '\0';
            q = comma + 1;
        }
        assert_int_equal(nf, 25);
        assert_string_equal(fld[23], "preview");
        assert_string_equal(fld[24], "colony\n");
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
        bac_sliding_of(&sc)->amplitude = 0.5;
        sc.nlambda = nl;
        sc.quality = BAC_QUALITY_PREVIEW;
        char w[64];
        snprintf(w, sizeof w, cc == 0 ? "1:1:0" : "1:1:0,2:%.17g:%.17g", cc, pp);
        bac_err err;
        assert_int_equal(bac_waveform_parse(w, bac_scene_waveform(&sc), &err), BAC_OK);
        bac_period p;
        assert_int_equal(bac_period_compute(&sc, NULL, &p, &err), BAC_OK);
        assert_true(u == p.U_swim);
        assert_true(dth == p.dtheta);
        if (cc == 0) { /* the term dropped: the sine, straight, R_circle empty */
            assert_true(dth == 0.0);
            assert_string_equal(fld[22], "");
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

/* Issue 13: two sweeps on one folder at once. The folder's lock refuses
 * the second (a new sweep or a --resume) with the first's pid while the
 * first runs (a long sweep, killed once the checks are done), and the
 * first's CSV has each row once. Two new sweeps started together: one
 * runs, the other is refused, and the CSV has every row once. */
static void test_lock(void **state)
{
    (void)state;
    char d[2][256], c[2][300], e[2][300];
    for (int i = 0; i < 2; i++) {
        snprintf(d[i], sizeof d[i], "/tmp/bac_lock_%d_%d", (int)getpid(), i);
        snprintf(c[i], sizeof c[i], "%s/sweep.csv", d[i]);
        snprintf(e[i], sizeof e[i], "/tmp/bac_lock_%d_err%d", (int)getpid(), i);
    }
    /* 2001 rows, some 25 s: still running whatever else loads the machine */
    const char *args[] = {"--nlambda", "0:2:0.001", "--nrods", "6", "--quality", "preview",
                          "--out", d[0], NULL};
    const char *again[] = {"--nlambda", "0:2:0.001", "--nrods", "6", "--quality", "preview",
                           "--resume", "--out", d[0], NULL};
    pid_t first = spawn_sweep(args, "/dev/null", "/dev/null");
    for (int i = 0; i < 20000 && count_lines(c[0]) < 2; i++) {
        struct timespec ts = {0, 1000000};
        nanosleep(&ts, NULL);
    }
    int r_new = run_sweep_to(args, "/dev/null", e[0]);
    int r_resume = run_sweep_to(again, "/dev/null", e[1]);
    int st;
    pid_t ended = waitpid(first, &st, WNOHANG); /* else the test proved nothing */
    if (ended != 0)
        print_error("the first sweep ended before the second ran: make it slower\n");
    assert_int_equal(ended, 0);
    char want[64];
    snprintf(want, sizeof want, "is in use by another sweep (pid %d)", (int)first);
    for (int i = 0; i < 2; i++) {
        char *msg = slurp(e[i]);
        print_message("second sweep (exit %d): %s", i ? r_resume : r_new, msg);
        assert_non_null(strstr(msg, want));
        assert_non_null(strstr(msg, "bacillaria sweep: error: "));
        free(msg);
    }
    assert_int_equal(r_new, 2);
    assert_int_equal(r_resume, 2);
    kill(first, SIGKILL);
    waitpid(first, &st, 0);
    double big[2001];
    int have = read_rows(c[0], big, 2001); /* -1 on a row twice */
    print_message("the first had %d rows when killed\n", have);
    assert_true(have >= 1);
    assert_int_equal(count_lines(c[0]), have + 1);
    const int total = 101;
    double rows[101];
    /* two new sweeps at once into a fresh folder */
    const char *fresh[] = {"--nlambda", "0:2:0.02", "--nrods", "6", "--quality", "preview",
                           "--out", d[1], NULL};
    pid_t a = spawn_sweep(fresh, "/dev/null", "/dev/null");
    pid_t b = spawn_sweep(fresh, "/dev/null", "/dev/null");
    int ra = wait_sweep(a), rb = wait_sweep(b);
    print_message("two at once: exit %d and %d\n", ra, rb);
    assert_true((ra == 0 && rb == 2) || (ra == 2 && rb == 0));
    assert_int_equal(read_rows(c[1], rows, total), total);
    assert_int_equal(count_lines(c[1]), total + 1);
    char cmd[1400];
    snprintf(cmd, sizeof cmd, "rm -rf '%s' '%s' '%s' '%s'", d[0], d[1], e[0], e[1]);
    assert_int_equal(system(cmd), 0);
}

/* A resume of a clean sweep keeps every row (no false alarm: the empty
 * fields where the rows leave them empty); 0 computed, nothing said. */
static void resume_clean(const char *const *args, const char *dir, const char *csv)
{
    char o[320], e[320], keep[340], cmd[1400];
    snprintf(o, sizeof o, "%s.out", dir);
    snprintf(e, sizeof e, "%s.err", dir);
    snprintf(keep, sizeof keep, "%s.clean", dir);
    assert_int_equal(run_sweep(args, 1), 0);
    snprintf(cmd, sizeof cmd, "cp '%s' '%s'", csv, keep);
    assert_int_equal(system(cmd), 0);
    const char *ra[40];
    int n = 0;
    for (; args[n]; n++)
        ra[n] = args[n];
    ra[n++] = "--resume";
    ra[n] = NULL;
    assert_int_equal(run_sweep_to(ra, o, e), 0);
    char *out = slurp(o), *err = slurp(e);
    assert_non_null(strstr(out, "(0 computed now"));
    assert_string_equal(err, "");
    free(out);
    free(err);
    snprintf(cmd, sizeof cmd, "cmp -s '%s' '%s'", csv, keep);
    assert_int_equal(system(cmd), 0);
}

/* Issue 13: --resume validates each row. A finished sweep's CSV corrupted
 * (a row cut short, a parameter changed, a row twice, garbage, a field
 * not a number, a number field empty, a row number out of range, a partial
 * last line) is repaired: the bad lines removed and said, the good rows
 * kept in place, the removed rows computed again; the result is a clean
 * sweep's, row for row. Clean sweeps of every kind resume with nothing
 * removed. */
static void test_resume_validates(void **state)
{
    (void)state;
    char d[256], c[300], clean[300], o[300], e[300], cmd[1400];
    snprintf(d, sizeof d, "/tmp/bac_valid_%d", (int)getpid());
    snprintf(c, sizeof c, "%s/sweep.csv", d);
    snprintf(clean, sizeof clean, "%s.csv", d);
    snprintf(o, sizeof o, "%s.out", d);
    snprintf(e, sizeof e, "%s.err", d);
    const char *args[] = {"--nlambda", "0:1:0.25", "--nrods", "4,5", "--aspect", "4",
                          "--quality", "preview", "--out", d, NULL};
    const char *resume[] = {"--nlambda", "0:1:0.25", "--nrods", "4,5", "--aspect", "4",
                            "--quality", "preview", "--resume", "--out", d, NULL};
    assert_int_equal(run_sweep(args, 1), 0);
    snprintf(cmd, sizeof cmd, "cp '%s' '%s'", c, clean);
    assert_int_equal(system(cmd), 0);
    char *L[16];
    assert_int_equal(load_lines(c, L, 16), 11); /* header, rows 0 to 9 */
    FILE *f = fopen(c, "w");
    assert_non_null(f);
    char *cut = edit_field(L[3], 3, NULL);          /* row 2: 3 columns */
    char *aspect = edit_field(L[5], 2, "5");        /* row 4: aspect 5, not 4 */
    char *nan_text = edit_field(L[8], 6, "x1");     /* row 7: U_x not a number */
    char *empty = edit_field(L[9], 18, "");         /* row 8: U1_rft empty */
    char *far = edit_field(L[10], 0, "99");         /* row 99: not in the sweep */
    const char *order[] = {L[0], L[1], L[2], cut, L[4], aspect, L[6], L[2] /* row 1 again */,
                           "garbage text, not a row\n", L[7], nan_text, empty, far, L[10]};
    for (size_t i = 0; i < sizeof order / sizeof order[0]; i++)
        fputs(order[i], f);
    fputs("3,4,4,0.8", f); /* a partial last line */
    fclose(f);
    free(cut), free(aspect), free(nan_text), free(empty), free(far);
    free_lines(L, 11);
    assert_int_equal(run_sweep_to(resume, o, e), 0);
    char *out = slurp(o), *err = slurp(e);
    print_message("%s", err);
    const char *said[] = {"resume: row 2 is corrupt (3 columns, want 21): recomputed",
                          "resume: row 4 is corrupt (aspect is 5, want 4): recomputed",
                          "resume: row 1 is there twice: line 8 removed",
                          "resume: line 9 is not a row ('garbage text, not a row'): removed",
                          "resume: row 7 is corrupt (U_x 'x1' is not a number): recomputed",
                          "resume: row 8 is corrupt (U1_rft is empty): recomputed",
                          "resume: line 13 is corrupt (row 99 is not in the sweep, 0 to 9)",
                          "resume: a partial last line (9 bytes, no newline) removed"};
    for (size_t i = 0; i < sizeof said / sizeof said[0]; i++) {
        if (!strstr(err, said[i]))
            print_error("missing: %s\n", said[i]);
        assert_non_null(strstr(err, said[i]));
    }
    assert_non_null(strstr(out, "(4 computed now"));
    free(out);
    free(err);
    assert_int_equal(same_rows(clean, c), 10);
    /* the good rows stayed where they were, the recomputed ones after */
    char *R[16];
    assert_int_equal(load_lines(c, R, 16), 11);
    const int rows[10] = {0, 1, 3, 5, 6, 9, 2, 4, 7, 8};
    for (int i = 0; i < 10; i++)
        assert_int_equal(atoi(R[i + 1]), rows[i]);
    free_lines(R, 11);
    snprintf(cmd, sizeof cmd, "rm -rf '%s' '%s' '%s' '%s'", d, clean, o, e);
    assert_int_equal(system(cmd), 0);

    /* no false alarms: the anchored colony, a swept harmonic (R_circle
     * empty where straight), the flagellum (U1_rft empty), --eta-only
     * (the speed columns empty), a shard */
    const char *kinds[][24] = {
        {"--wall", "--nrods", "4", "--aspect", "4", "--wall-gap", "1,2", "--nlambda", "0,0.5",
         "--quality", "preview", "--out", d, NULL},
        {"--amplitude", "0.5", "--nrods", "6", "--harmonic-amplitude", "0,0.3",
         "--harmonic-phase", "0,90", "--nlambda", "0.2,0.4", "--quality", "preview", "--out", d,
         NULL},
        {"--body", "flagellum", "--nrods", "10", "--nlambda", "0,0.5", "--quality", "preview",
         "--out", d, NULL},
        {"--optimize", "--eta-only", "--nrods", "4,5", "--aspect", "4", "--quality", "preview",
         "--out", d, NULL},
        {"--nlambda", "0:1:0.25", "--nrods", "4", "--aspect", "4", "--quality", "preview",
         "--shard", "2/3", "--out", d, NULL}};
    const char *base[] = {"sweep", "sweep", "sweep", "optimize", "sweep"};
    for (int k = 0; k < 5; k++) {
        snprintf(c, sizeof c, "%s/%s.csv", d, base[k]);
        resume_clean(kinds[k], d, c);
        snprintf(cmd, sizeof cmd, "rm -rf '%s' '%s'.*", d, d);
        assert_int_equal(system(cmd), 0);
    }
    /* and a number where the row leaves the field empty is corrupt: the
     * flagellum's U1_rft, --eta-only's speed */
    const int kind_of[2] = {2, 3}, field[2] = {18, 6};
    const char *said2[2] = {"resume: row 1 is corrupt (U1_rft is '0.5', want it empty)",
                            "resume: row 1 is corrupt (nlambda_speed_max is '0.5', want it "
                            "empty)"};
    for (int k = 0; k < 2; k++) {
        const char *const *a = kinds[kind_of[k]];
        snprintf(c, sizeof c, "%s/%s.csv", d, base[kind_of[k]]);
        assert_int_equal(run_sweep(a, 1), 0);
        snprintf(cmd, sizeof cmd, "cp '%s' '%s'", c, clean);
        assert_int_equal(system(cmd), 0);
        char *M[8];
        int n = load_lines(c, M, 8);
        assert_int_equal(n, 3);
        char *bad = edit_field(M[2], field[k], "0.5");
        f = fopen(c, "w");
        fputs(M[0], f), fputs(M[1], f), fputs(bad, f);
        fclose(f);
        free(bad);
        free_lines(M, n);
        const char *ra[24];
        int m = 0;
        for (; a[m]; m++)
            ra[m] = a[m];
        ra[m++] = "--resume";
        ra[m] = NULL;
        assert_int_equal(run_sweep_to(ra, o, e), 0);
        char *msg = slurp(e);
        assert_non_null(strstr(msg, said2[k]));
        free(msg);
        assert_int_equal(same_rows(clean, c), 2);
        snprintf(cmd, sizeof cmd, "rm -rf '%s' '%s' '%s' '%s'", d, clean, o, e);
        assert_int_equal(system(cmd), 0);
    }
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
    for (char *q = text; *q;) { /* every line whole: 21 fields */
        char *nl = strchr(q, '\n');
        int commas = 0;
        for (char *p = q; p < nl; p++)
            commas += *p == ',';
        assert_int_equal(commas, 20);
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

/* A folder of the earlier record format (tests/data/sweep_legacy) resumes
 * as it is: no row recomputed, the CSV and the record unchanged; a new
 * sweep of the same plan has the words (quality, body columns; "preview",
 * "colony", "auto" in the record). */
static void test_legacy_folder_resumes(void **state)
{
    (void)state;
    char d[256], cmd[2048];
    snprintf(d, sizeof d, "/tmp/bac_legacy_%d", (int)getpid());
    snprintf(cmd, sizeof cmd, "rm -rf '%s' && cp -r tests/data/sweep_legacy '%s'", d, d);
    assert_int_equal(system(cmd), 0);
    assert_int_equal(run_sweep((const char *const[]){"--nrods", "4,8", "--nlambda", "0:1:0.5",
                                                     "--quality", "preview", "--resume",
                                                     "--out", d, NULL},
                               1),
                     0);
    snprintf(cmd, sizeof cmd,
             "cmp -s '%s/sweep.csv' tests/data/sweep_legacy/sweep.csv && "
             "cmp -s '%s/sweep.json' tests/data/sweep_legacy/sweep.json",
             d, d);
    assert_int_equal(system(cmd), 0);
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", d);
    assert_int_equal(system(cmd), 0);
    assert_int_equal(run_sweep((const char *const[]){"--nrods", "4,8", "--nlambda", "0:1:0.5",
                                                     "--quality", "preview", "--out", d, NULL},
                               1),
                     0);
    snprintf(cmd, sizeof cmd,
             "head -1 '%s/sweep.csv' | grep -q ',U1_rft,quality,body$' && "
             "grep -q '\"quality\": \"preview\"' '%s/sweep.json' && "
             "grep -q '\"blob-radius\": \"auto\"' '%s/sweep.json' && "
             "grep -q ',preview,colony$' '%s/sweep.csv'",
             d, d, d, d);
    assert_int_equal(system(cmd), 0);
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", d);
    assert_int_equal(system(cmd), 0);
}

/* The MPI build: mpirun -n 2 (one coordinator, one worker) writes the same
 * sweep.csv as the serial sweep, row for row. */
static void test_mpi_equals_serial(void **state)
{
    (void)state;
    const char *mbin = getenv("BAC_MPI_BIN") ? getenv("BAC_MPI_BIN") : "build-mpi/bacillaria";
    if (access(mbin, X_OK) != 0) {
        /* MPI is optional: without mpicc there is no MPI build to test */
        if (system("command -v mpicc >/dev/null 2>&1 && command -v mpirun >/dev/null 2>&1")) {
            print_message("no mpicc/mpirun: the optional MPI build is not tested "
                          "(scripts/install-deps installs OpenMPI)\n");
            skip();
        }
        print_error("%s missing though mpicc is there: make test builds it\n", mbin);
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
    /* rank 0 takes the folder's lock too: with the lock held here, the
     * MPI sweep is refused naming this process, its worker stopped (no
     * hang: a time limit), and the CSV untouched */
    char lock[700], err[300];
    snprintf(lock, sizeof lock, "%s/.sweep.lock", d[1]);
    snprintf(err, sizeof err, "%s.err", d[1]);
    int fd = open(lock, O_RDWR | O_CREAT, 0666);
    assert_true(fd >= 0);
    struct flock fl = {.l_type = F_WRLCK, .l_whence = SEEK_SET};
    assert_int_equal(fcntl(fd, F_SETLK, &fl), 0);
    snprintf(cmd, sizeof cmd,
             "timeout 60 mpirun -n 2 --oversubscribe --allow-run-as-root %s sweep --nlambda "
             "0:1:0.25 --nrods 5,8 --aspect 4 --resume --out %s > /dev/null 2> '%s'",
             mbin, d[1], err);
    int st = system(cmd);
    close(fd);
    assert_true(WIFEXITED(st) && WEXITSTATUS(st) != 0 && WEXITSTATUS(st) != 124);
    char *msg = slurp(err), want[64];
    snprintf(want, sizeof want, "is in use by another sweep (pid %d)", (int)getpid());
    assert_non_null(strstr(msg, want));
    free(msg);
    assert_int_equal(read_rows(c[1], b, 10), 10);
    assert_int_equal(count_lines(c[1]), 11);
    snprintf(cmd, sizeof cmd, "rm -rf '%s' '%s' '%s'", d[0], d[1], err);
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
        cmocka_unit_test(test_legacy_folder_resumes),
        cmocka_unit_test(test_lock),
        cmocka_unit_test(test_resume_validates),
        cmocka_unit_test_teardown(test_disk_full, unmount_full),
        cmocka_unit_test(test_plan_refused_whole),
        cmocka_unit_test(test_mpi_equals_serial),
    };
    return cmocka_run_group_tests_name("sweep", tests, NULL, NULL);
}
