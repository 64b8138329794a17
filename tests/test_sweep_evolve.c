/*
 * test_sweep_evolve.c: `bacillaria sweep --evolve` (issue 23, item 7;
 * src/study/sweep_evolve.c, src/evolve/periods.c), run as a user runs it:
 *
 * - a tiny map (6 rods at preview lying flat above the wall, 4 periods,
 *   N_lambda 0.2 and 1 by start heights 0.8 and 1.5 L_c, one thread): every
 *   row equals a separate `bacillaria evolve` run of that point to the bit
 *   (its summary.json's mean velocity, mean turn, smallest gap and work;
 *   the settled height and tilt and their drifts recomputed here from its
 *   periods.csv by the definition of docs/commands.md), and --series
 *   writes the rows' periods.csv byte for byte;
 * - a run that fails (no repulsion, the standing colony's rods through the
 *   wall) is its row's result: status failed, the summary empty, the time
 *   reached a number; the sweep goes on and exits 0; evolve itself exits 3
 *   there; a resume keeps the row;
 * - the shards 1/2 and 2/2 together are the whole sweep, and the MPI
 *   build's (mpirun -n 2) is the serial one, row for row;
 * - --resume after a removed row computes that row only, and removes rows
 *   whose status or summary break the rules;
 * - bad values exit 2 naming the flag, before any folder is made.
 * The comparisons are of the CSV's texts, but the wall times.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <ctype.h>
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "test_util.h"

static const char *bin(void)
{
    const char *b = getenv("BAC_BIN");
    return b ? b : "build/bacillaria";
}

static char tmp[128]; /* this run's folder */

static int setup(void **state)
{
    (void)state;
    snprintf(tmp, sizeof tmp, "/tmp/bac_sweep_evolve_%d", (int)getpid());
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s' && mkdir -p '%s'", tmp, tmp);
    return system(cmd) == 0 ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmp);
    return system(cmd) == 0 ? 0 : -1;
}

/* The tiny scene every case sweeps: the colony lying flat above the wall. */
#define FLAT "--nrods 6 --quality preview --above-wall --orientation 1,-1,0,0 --periods 4 " \
             "--threads 1"

/* `bacillaria ARGS`, stdout and stderr to files of tmp; the exit status. */
static int run(const char *args, const char *tag)
{
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "'%s' %s > '%s/%s.out' 2> '%s/%s.err'", bin(), args, tmp, tag, tmp,
             tag);
    int st = system(cmd);
    return WIFEXITED(st) ? WEXITSTATUS(st) : 128;
}

static char *file(const char *fmt, ...)
{
    char path[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(path, sizeof path, fmt, ap);
    va_end(ap);
    char *t = test_slurp(path);
    return t ? t : strdup("");
}

/* A CSV's lines, each split at its commas (in place in text). */
enum { MAXL = 32, MAXF = 40 };
typedef struct {
    char *text;
    int n;                 /* lines, the header first */
    int nf[MAXL];
    char *f[MAXL][MAXF];
} csv;

static void csv_read(csv *c, const char *path)
{
    c->text = file("%s", path);
    c->n = 0;
    for (char *line = c->text; *line && c->n < MAXL;) {
        char *nl = strchr(line, '\n');
        if (nl)
            *nl = '\0';
        int k = 0;
        for (char *p = line; k < MAXF;) {
            c->f[c->n][k++] = p;
            char *comma = strchr(p, ',');
            if (!comma)
                break;
            *comma = '\0';
            p = comma + 1;
        }
        c->nf[c->n++] = k;
        if (!nl)
            break;
        line = nl + 1;
    }
}

static int col(const csv *c, const char *name)
{
    for (int i = 0; i < c->nf[0]; i++)
        if (!strcmp(c->f[0][i], name))
            return i;
    print_error("no column %s\n", name);
    fail();
    return -1;
}

static double num(const csv *c, int line, const char *name)
{
    const char *s = c->f[line][col(c, name)];
    char *end;
    double v = strtod(s, &end);
    if (!*s || *end) {
        print_error("line %d: %s is '%s', not a number\n", line, name, s);
        fail();
    }
    return v;
}

/* Line i of a and line j of b the same but for the wall time. */
static void same_line(const csv *a, int i, const csv *b, int j)
{
    int w = col(a, "wall_seconds");
    assert_int_equal(a->nf[i], b->nf[j]);
    for (int k = 0; k < a->nf[i]; k++)
        if (k != w && strcmp(a->f[i][k], b->f[j][k])) {
            print_error("column %s: '%s' against '%s'\n", a->f[0][k], a->f[i][k], b->f[j][k]);
            fail();
        }
}

/* The sweep in time of the tiny map into tmp/NAME with the extra flags. */
static int sweep(const char *name, const char *extra)
{
    char args[1024];
    snprintf(args, sizeof args,
             "sweep --evolve " FLAT " --nlambda 0.2,1 --height 0.8,1.5 %s --out '%s/%s'", extra,
             tmp, name);
    return run(args, name);
}

static double jnum(const json_t *o, const char *path)
{
    const json_t *v = o;
    char buf[128];
    snprintf(buf, sizeof buf, "%s", path);
    for (char *k = strtok(buf, "."); k && v; k = strtok(NULL, "."))
        v = isdigit((unsigned char)k[0]) ? json_array_get(v, (size_t)atoi(k))
                                         : json_object_get(v, k);
    if (!json_is_number(v)) {
        print_error("summary.json: %s is not a number\n", path);
        fail();
    }
    return json_number_value(v);
}

/* The settled value of the last column k of periods.csv (docs/commands.md):
 * the mean of the last floor(W/2) periods' ends, and the mean of the last
 * max(1, floor(W/4)) minus the mean of the as many before. */
static void settled(const csv *p, const char *name, double *mean, double *drift)
{
    int W = p->n - 1, n = W / 2, q = W / 4 > 1 ? W / 4 : 1;
    double s = 0.0, late = 0.0, early = 0.0;
    for (int k = W - n + 1; k <= W; k++)
        s += num(p, k, name);
    for (int k = W - q + 1; k <= W; k++)
        late += num(p, k, name);
    for (int k = W - 2 * q + 1; k <= W - q; k++)
        early += num(p, k, name);
    *mean = s / n;
    *drift = late / q - early / q;
}

/* Every row of the map equals its own `bacillaria evolve` run, to the bit. */
static void test_rows_equal_evolve(void **state)
{
    (void)state;
    assert_int_equal(sweep("map", "--series 1,2"), 0);
    csv s;
    char path[512];
    snprintf(path, sizeof path, "%s/map/sweep.csv", tmp);
    csv_read(&s, path);
    assert_int_equal(s.n, 5);
    const double nl[4] = {0.2, 1, 0.2, 1}, h[4] = {0.8, 0.8, 1.5, 1.5};
    for (int r = 0; r < 4; r++) {
        int L = r + 1;
        char args[1024], tag[16];
        snprintf(tag, sizeof tag, "ev%d", r);
        snprintf(args, sizeof args, "evolve " FLAT " --nlambda %g --centre 0,0,%g --out '%s/%s'",
                 nl[r], h[r], tmp, tag);
        assert_int_equal(run(args, tag), 0);
        assert_int_equal((int)num(&s, L, "row"), r);
        assert_true(num(&s, L, "nlambda") == nl[r] && num(&s, L, "start_height") == h[r]);
        assert_string_equal(s.f[L][col(&s, "status")], "ok");
        assert_true(num(&s, L, "t_end") == 4.0);
        char *js = file("%s/%s/summary.json", tmp, tag);
        json_error_t je;
        json_t *j = json_loads(js, 0, &je);
        assert_non_null(j);
        const char *vel[3] = {"mean_vx", "mean_vy", "mean_vz"};
        for (int i = 0; i < 3; i++) {
            char key[64];
            snprintf(key, sizeof key, "bodies.0.mean_velocity.%d", i);
            assert_true(num(&s, L, vel[i]) == jnum(j, key));
        }
        assert_true(num(&s, L, "mean_turn") == jnum(j, "bodies.0.mean_turn_per_period"));
        assert_true(num(&s, L, "min_gap") == jnum(j, "smallest_gap.gap_h"));
        assert_true(num(&s, L, "min_gap_t") == jnum(j, "smallest_gap.t"));
        assert_true(num(&s, L, "steps") == jnum(j, "integrator.steps"));
        assert_true(num(&s, L, "solves") == jnum(j, "integrator.rate_calls"));
        json_decref(j);
        free(js);
        csv p;
        snprintf(path, sizeof path, "%s/%s/periods.csv", tmp, tag);
        csv_read(&p, path);
        assert_int_equal(p.n, 5); /* 4 whole periods */
        double m, d;
        settled(&p, "height", &m, &d);
        assert_true(num(&s, L, "height") == m && num(&s, L, "height_drift") == d);
        settled(&p, "tilt", &m, &d);
        assert_true(num(&s, L, "tilt") == m && num(&s, L, "tilt_drift") == d);
        free(p.text);
        /* --series 1,2: those rows' periods.csv, byte for byte evolve's */
        char *want = file("%s/%s/periods.csv", tmp, tag);
        char *got = file("%s/map/series/row_%d.csv", tmp, r);
        if (r == 1 || r == 2)
            assert_string_equal(got, want);
        else
            assert_string_equal(got, ""); /* not asked: not there */
        free(want);
        free(got);
    }
    free(s.text);
}

/* A run through the wall is its row's result; the sweep goes on. */
static void test_failed_row(void **state)
{
    (void)state;
    char args[1024], path[512];
    const char *scene = "--nrods 6 --quality preview --above-wall --no-steric --periods 2 "
                        "--threads 1";
    snprintf(args, sizeof args, "sweep --evolve %s --height 0.6,3 --out '%s/fail'", scene, tmp);
    assert_int_equal(run(args, "fail"), 0);
    char *err = file("%s/fail.err", tmp);
    assert_non_null(strstr(err, "row 0 (nrods 6, aspect 8.7, amplitude 0.84, nlambda 0.2, "
                                "height 0.6): evolve: at t = "));
    assert_non_null(strstr(err, "the row says failed"));
    assert_null(strstr(err, "row 1"));
    free(err);
    snprintf(args, sizeof args, "evolve %s --centre 0,0,0.6", scene);
    assert_int_equal(run(args, "fail_ev"), 3);
    csv s;
    snprintf(path, sizeof path, "%s/fail/sweep.csv", tmp);
    csv_read(&s, path);
    assert_int_equal(s.n, 3);
    assert_string_equal(s.f[1][col(&s, "status")], "failed");
    assert_string_equal(s.f[2][col(&s, "status")], "ok");
    double t = num(&s, 1, "t_end");
    assert_true(t > 0.0 && t < 2.0);
    assert_true(num(&s, 1, "solves") > 0);
    const char *summary[] = {"mean_vx", "mean_vy", "mean_vz", "mean_turn", "height",
                             "height_drift", "tilt", "tilt_drift", "min_gap", "min_gap_t"};
    for (size_t i = 0; i < sizeof summary / sizeof summary[0]; i++) {
        assert_string_equal(s.f[1][col(&s, summary[i])], ""); /* never a number */
        (void)num(&s, 2, summary[i]);
    }
    free(s.text);
    /* resumed: nothing to do, the failed row kept */
    snprintf(args, sizeof args, "sweep --evolve %s --height 0.6,3 --resume --out '%s/fail'", scene,
             tmp);
    assert_int_equal(run(args, "fail_resume"), 0);
    char *out = file("%s/fail_resume.out", tmp);
    assert_non_null(strstr(out, "2 rows (0 computed now"));
    free(out);
}

/* --shard 1/2 and 2/2 together: the whole sweep, each row once. */
static void test_shards(void **state)
{
    (void)state;
    char path[512];
    if (access(strcat(strcpy(path, tmp), "/map/sweep.csv"), R_OK))
        assert_int_equal(sweep("map", ""), 0);
    assert_int_equal(sweep("s1", "--shard 1/2"), 0);
    assert_int_equal(sweep("s2", "--shard 2/2"), 0);
    csv all, s[2];
    csv_read(&all, path);
    for (int k = 0; k < 2; k++) {
        snprintf(path, sizeof path, "%s/s%d/sweep.csv", tmp, k + 1);
        csv_read(&s[k], path);
        assert_int_equal(s[k].n, 3);
        assert_string_equal(s[k].f[0][0], "row");
    }
    for (int r = 0; r < 4; r++) /* row r is shard (r mod 2) + 1's line r / 2 + 1 */
        same_line(&all, r + 1, &s[r % 2], r / 2 + 1);
    free(all.text);
    free(s[0].text);
    free(s[1].text);
}

/* Rewrite tmp/NAME/sweep.csv with line `drop` left out (0: none) and
 * line `edit`'s column `name` set to val (NULL: none). */
static void rewrite(const char *name, int drop, int edit, const char *colname, const char *val)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s/sweep.csv", tmp, name);
    csv c;
    csv_read(&c, path);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    int k = colname ? col(&c, colname) : -1;
    for (int i = 0; i < c.n; i++) {
        if (i == drop && i > 0)
            continue;
        for (int j = 0; j < c.nf[i]; j++)
            fprintf(f, "%s%s", j ? "," : "", i == edit && j == k ? val : c.f[i][j]);
        fputc('\n', f);
    }
    fclose(f);
    free(c.text);
}

/* --resume after row 2 was removed computes row 2 alone, in its place
 * after the others; corrupt rows of a sweep in time are removed too. */
static void test_resume(void **state)
{
    (void)state;
    char path[512], args[1024];
    assert_int_equal(sweep("res", ""), 0);
    snprintf(path, sizeof path, "%s/res/sweep.csv", tmp);
    csv before;
    csv_read(&before, path);
    rewrite("res", 3, 0, NULL, NULL); /* line 3: row 2 */
    assert_int_equal(sweep("res", "--resume"), 0);
    char *out = file("%s/res.out", tmp);
    assert_non_null(strstr(out, "4 rows (1 computed now"));
    free(out);
    csv after;
    csv_read(&after, path);
    assert_int_equal(after.n, 5);
    for (int i = 1; i <= 2; i++) /* rows 0 and 1 untouched: their wall times too */
        for (int k = 0; k < before.nf[i]; k++)
            assert_string_equal(after.f[i][k], before.f[i][k]);
    for (int k = 0; k < before.nf[4]; k++)
        assert_string_equal(after.f[3][k], before.f[4][k]);
    same_line(&after, 4, &before, 3); /* row 2 again, at the end */
    free(after.text);
    /* a status not a word of the rows, a failed row with a number, an ok
     * row without one: each removed and recomputed */
    rewrite("res", 0, 1, "status", "maybe");
    rewrite("res", 0, 2, "status", "failed");
    rewrite("res", 0, 3, "height", "");
    assert_int_equal(sweep("res", "--resume"), 0);
    char *err = file("%s/res.err", tmp);
    assert_non_null(strstr(err, "row 0 is corrupt (status is 'maybe', want ok or failed)"));
    assert_non_null(strstr(err, "row 1 is corrupt (mean_vx is"));
    assert_non_null(strstr(err, "want it empty"));
    assert_non_null(strstr(err, "row 3 is corrupt (height is empty)"));
    free(err);
    out = file("%s/res.out", tmp);
    assert_non_null(strstr(out, "4 rows (3 computed now"));
    free(out);
    csv_read(&after, path);
    assert_int_equal(after.n, 5);
    for (int i = 1; i <= 4; i++) { /* the same rows, in some order */
        int r = (int)num(&after, i, "row");
        same_line(&after, i, &before, r + 1);
    }
    free(after.text);
    free(before.text);
    /* another integration is another sweep */
    snprintf(args, sizeof args,
             "sweep --evolve " FLAT " --steps 24 --nlambda 0.2,1 --height 0.8,1.5 --resume --out "
             "'%s/res'",
             tmp);
    assert_int_equal(run(args, "res_other"), 2);
}

/* Bad values: exit 2, the flag named, no folder made. */
static void test_bad_values(void **state)
{
    (void)state;
    static const struct {
        const char *flags, *said;
    } bad[] = {
        {"--evolve --above-wall --periods 2 --height 0:1:0", "--height"},
        {"--evolve --above-wall --periods 2 --height -1", "--height: the start height above "
                                                          "the wall must be in (0, 1e6] L_c, got "
                                                          "-1"},
        {"--evolve --periods 2 --height 1", "--height: the start height above the wall (give "
                                            "--above-wall)"},
        {"--height 1", "--height: the start height of a sweep in time"},
        {"--periods 3", "--periods: a setting of the integration in time (give --evolve)"},
        {"--above-wall", "--above-wall: a setting of the integration in time"},
        {"--evolve --above-wall --height 1 --periods 1.5", "--periods: the settled values"},
        {"--evolve --above-wall --height 1", "got 1 (give --periods P)"},
        {"--evolve --above-wall --periods 2", "--above-wall: the start must be above the wall"},
        {"--evolve --above-wall --periods 2 --height 1,0.01",
         "row 1 (nrods 6, aspect 8.7, amplitude 0.84, nlambda 0.2, height 0.01): evolve: at the "
         "start"},
        {"--evolve --periods 2 --steps 1", "--steps"},
        {"--evolve --periods 2 --integrator foo", "--integrator"},
        {"--evolve --periods 2 --wall", "--evolve: the anchored colony (--wall)"},
        {"--evolve --periods 2 --optimize", "--optimize: not with --evolve"},
        {"--evolve --periods 2 --series 5", "--series"},
        {"--evolve --above-wall --periods 2 --height 1 --extension 1", "the background flow"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char args[1024], out[300];
        snprintf(out, sizeof out, "%s/bad", tmp);
        snprintf(args, sizeof args, "sweep --nrods 6 --quality preview %s --out '%s'",
                 bad[i].flags, out);
        int st = run(args, "bad");
        char *err = file("%s/bad.err", tmp);
        if (st != 2 || !strstr(err, bad[i].said)) {
            print_error("sweep %s: exit %d, said '%s'; want 2 and '%s'\n", bad[i].flags, st,
                        err, bad[i].said);
            fail();
        }
        assert_int_equal(strchr(err, '\n') - err + 1, (int)strlen(err)); /* one line */
        free(err);
        struct stat sb;
        assert_true(stat(out, &sb) != 0); /* nothing made */
    }
}

/* The MPI build (mpirun -n 2: one coordinator, one worker) writes the
 * serial sweep's rows. */
static void test_mpi(void **state)
{
    (void)state;
    const char *mbin = getenv("BAC_MPI_BIN") ? getenv("BAC_MPI_BIN") : "build-mpi/bacillaria";
    if (access(mbin, X_OK) != 0) {
        if (system("command -v mpicc >/dev/null 2>&1 && command -v mpirun >/dev/null 2>&1")) {
            print_message("no mpicc/mpirun: the optional MPI build is not tested\n");
            skip();
        }
        print_error("%s missing though mpicc is there: make test builds it\n", mbin);
        fail();
    }
    char path[512], cmd[2048];
    if (access(strcat(strcpy(path, tmp), "/map/sweep.csv"), R_OK))
        assert_int_equal(sweep("map", ""), 0);
    snprintf(cmd, sizeof cmd,
             "mpirun -n 2 --oversubscribe --allow-run-as-root %s sweep --evolve " FLAT
             " --nlambda 0.2,1 --height 0.8,1.5 --out '%s/mpi' > /dev/null 2>&1",
             mbin, tmp);
    assert_int_equal(system(cmd), 0);
    csv all, m;
    csv_read(&all, path);
    snprintf(path, sizeof path, "%s/mpi/sweep.csv", tmp);
    csv_read(&m, path);
    assert_int_equal(m.n, 5);
    for (int i = 1; i <= 4; i++)
        same_line(&m, i, &all, (int)num(&m, i, "row") + 1);
    free(all.text);
    free(m.text);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rows_equal_evolve),
        cmocka_unit_test(test_failed_row),
        cmocka_unit_test(test_shards),
        cmocka_unit_test(test_resume),
        cmocka_unit_test(test_bad_values),
        cmocka_unit_test(test_mpi),
    };
    return cmocka_run_group_tests_name("sweep_evolve", tests, setup, teardown);
}
