/*
 * test_evolve_scene.c: scene files of several bodies (issue 23, item 1):
 * src/io/scene_file.h's [body] sections, each a body of its own from the
 * file's [scene] values, with its start (centre, orientation, phase) and
 * its own sliding data; and `bacillaria evolve --scene FILE` running them
 * (the program, build/bacillaria or $BAC_BIN, run from the tree's top):
 * a mirror pair stays
 * mirrored, scene flags after the file apply to every body and flags
 * before it give way to the file, a file without [body] runs as the same
 * flags do, and every bad input is one line naming file:line and the
 * value, exit status 2, other commands refusing [body] too.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <jansson.h>

#include "test_util.h"
#include "io/scene_file.h"
#include "kinds/sliding_table.h"
#include "model/kinds.h"
#include "model/scene.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

/* ---- the parse ------------------------------------------------------- */

static void test_bodies_from_scene(void **state)
{
    (void)state;
    const char *text = "# a pair\n"
                       "[scene]\n"
                       "nrods = 6\n"
                       "quality = preview\n"
                       "[body]            ; the first\n"
                       "centre = 0.8, 0, 0\n"
                       "[body]\n"
                       "centre = -0.8,0,0 # the second\n"
                       "orientation = 0,0,0,2\n"
                       "nrods = 4\n"
                       "phase = 0.25\n"
                       "[body]\n";
    bac_scene s;
    bac_scene_defaults(&s);
    bac_scene_bodies b;
    bac_err err;
    assert_int_equal(bac_scene_read_bodies_string(text, "pair.ini", 64, &s, &b, &err), BAC_OK);
    assert_int_equal(b.n, 3);
    assert_int_equal(s.nrods, 6); /* the file's [scene] onto the scene, as without bodies */
    assert_int_equal(b.body[0].scene.nrods, 6);
    assert_int_equal(b.body[1].scene.nrods, 4);
    assert_int_equal(b.body[2].scene.nrods, 6);
    for (int k = 0; k < 3; k++)
        assert_true(bac_scene_given(&b.body[k].scene, "quality")); /* [scene]'s default */
    assert_true(b.body[0].centre[0] == 0.8 && b.body[0].centre[1] == 0 &&
                b.body[0].centre[2] == 0);
    assert_true(b.body[0].orientation[0] == 1 && b.body[0].orientation[3] == 0);
    assert_true(b.body[1].centre[0] == -0.8);
    /* as given: the run normalises it, as --orientation's */
    assert_true(b.body[1].orientation[0] == 0 && b.body[1].orientation[3] == 2);
    assert_true(b.body[1].phase == 0.25 && b.body[0].phase == 0);
    assert_true(b.body[2].centre[0] == 0 && b.body[2].orientation[0] == 1);
    assert_int_equal(b.body[0].line, 5);
    assert_int_equal(b.body[1].line, 7);
    assert_int_equal(b.body[2].line, 12);
    bac_scene_bodies_clear(&b);
    assert_int_equal(b.n, 0);
    bac_scene_clear(&s);

    /* without [body]: no bodies, the scene as bac_scene_read_string makes it */
    bac_scene a, c;
    bac_scene_defaults(&a);
    bac_scene_defaults(&c);
    const char *plain = "[scene]\nnrods = 5\naspect = 4\n";
    assert_int_equal(bac_scene_read_bodies_string(plain, "p.ini", 64, &a, &b, &err), BAC_OK);
    assert_int_equal(bac_scene_read_string(plain, "p.ini", &c, &err), BAC_OK);
    assert_int_equal(b.n, 0);
    assert_memory_equal(&a, &c, sizeof a);
}

/* Every bad input: one message naming file:line and the value; the scene
 * untouched and no bodies. */
static void test_bodies_refused(void **state)
{
    (void)state;
    const char *bad[][2] = {
        {"[scene]\nnrods = 6\n[body]\nnrod = 3\n", "b.ini:4: unknown key 'nrod'"},
        {"[body]\nnrods = 1\n", "b.ini:2: nrods must be >= 2, got 1"},
        {"[body]\ncentre = 1,2\n", "b.ini:2: centre must be 3 numbers x,y,z, got '1,2'"},
        {"[body]\ncentre = 1,x,2\n", "b.ini:2: centre: not a number: 'x'"},
        {"[body]\ncentre = 1,2,3,4\n", "b.ini:2: centre must be 3 numbers x,y,z, got '1,2,3,4'"},
        /* a control byte shown escaped: the message stays one line (found by
         * tests/fuzz_scene.c) */
        {"[body]\ncentre = 1,2\001\n", "b.ini:2: centre must be 3 numbers x,y,z, got '1,2\\x01'"},
        {"[body]\norientation = 0,0,0,0\n",
         "b.ini:2: orientation: the quaternion '0,0,0,0' has length 0"},
        {"[body]\norientation = 1,0,0\n",
         "b.ini:2: orientation must be 4 numbers w,x,y,z, got '1,0,0'"},
        {"[body]\nphase = 2e6\n", "b.ini:2: phase must be <= 1000000 (in T), got 2000000"},
        {"[body]\nphase = soon\n", "b.ini:2: phase: not a number: 'soon'"},
        {"[scene]\ncentre = 1,2,3\n", "b.ini:2: unknown key 'centre'"},
        {"[body]\n\n[scene]\nnrods = 4\n", "b.ini:3: [scene] after a [body] section"},
        {"[body]\n[body]\n[body]\n", "b.ini:3: more than 2 bodies (at most 2)"},
        {"[body]\n[sliding]\nperiod = 20\n", "b.ini: [sliding] of the [body] at line 1 needs a "
                                             "file = PATH key"},
        {"[body] x\n", "b.ini:1: text after the section header"},
        /* and a data path's (the reader would echo it raw; also without bodies) */
        {"[sliding]\nfile = x\001.csv\n",
         "b.ini:2: [sliding] file: a path with a control byte, got 'x\\x01.csv'"},
        {"[bodies]\n", "b.ini:1: unknown section [bodies] (expected [scene], [sliding] or [body])"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        bac_scene s, before;
        bac_scene_defaults(&s);
        before = s;
        bac_scene_bodies b = {.n = 99};
        bac_err err;
        bac_status st = bac_scene_read_bodies_string(bad[i][0], "b.ini", 2, &s, &b, &err);
        if (st != BAC_EINPUT || !strstr(err.msg, bad[i][1]) || strchr(err.msg, '\n')) {
            print_error("case %zu: status %d '%s', want '%s'\n", i, st, err.msg, bad[i][1]);
            fail();
        }
        assert_int_equal(b.n, 0);
        assert_memory_equal(&s, &before, sizeof s);
    }
    /* one scene only (every command but evolve): [body] is refused at its line */
    bac_scene s;
    bac_scene_defaults(&s);
    bac_err err;
    assert_int_equal(bac_scene_read_string("[scene]\nnrods = 6\n[body]\ncentre = 0,0,0\n",
                                           "pair.ini", &s, &err),
                     BAC_EINPUT);
    assert_non_null(strstr(err.msg, "pair.ini:3: a [body] section"));
    assert_non_null(strstr(err.msg, "bacillaria evolve"));
}

static void read_ok(const char *ini, bac_scene *s, bac_scene_bodies *b)
{
    bac_err err;
    bac_status st = bac_scene_read_bodies_file(ini, 64, s, b, &err);
    if (st != BAC_OK) {
        print_error("%s\n", err.msg);
        fail();
    }
}

/* Sliding data: a [sliding] above the first [body] is every body's (read
 * for each body's scene), one after a [body] that body's own. */
static void test_body_sliding(void **state)
{
    (void)state;
    char dir[] = "/tmp/bac_evscXXXXXX";
    assert_non_null(mkdtemp(dir));
    char data[256], ini[256];
    snprintf(data, sizeof data, "%s/stroke.csv", dir);
    snprintf(ini, sizeof ini, "%s/pair.ini", dir);
    FILE *f = fopen(data, "w");
    assert_non_null(f);
    fprintf(f, "t,L1,L2\n0,0.1,0.2\n5,0.2,-0.1\n10,-0.1,-0.2\n15,-0.2,0.1\n20,0.1,0.2\n");
    fclose(f);
    f = fopen(ini, "w");
    assert_non_null(f);
    /* (a [scene] nrods would be the second body's too, and its data's
     * header says 3: refused, as below) */
    fprintf(f, "[scene]\nquality = preview\n[body]\nnrods = 6\ncentre = 5,0,0\n[body]\n"
               "[sliding]\nfile = stroke.csv\nperiod = 20\n");
    fclose(f);
    bac_scene s;
    bac_scene_defaults(&s);
    bac_scene_bodies b;
    bac_err err;
    read_ok(ini, &s, &b);
    assert_int_equal(b.n, 2);
    assert_null(bac_sliding_of(&s)->sliding_table);
    assert_null(bac_sliding_of(&b.body[0].scene)->sliding_table);
    assert_int_equal(b.body[0].scene.nrods, 6);
    const bac_scene *s1 = &b.body[1].scene;
    assert_non_null(bac_sliding_of(s1)->sliding_table);
    assert_int_equal(s1->nrods, 3); /* the data's header */
    assert_int_equal(bac_sliding_of(s1)->sliding_table->rows, 4);
    assert_string_equal(bac_sliding_kind_at(bac_sliding_of(s1)->sliding_law)->name, "table");
    bac_scene_bodies_clear(&b);

    f = fopen(ini, "w");
    assert_non_null(f);
    fprintf(f, "[scene]\n[sliding]\nfile = stroke.csv\nperiod = 20\n[body]\n[body]\ncentre = "
               "5,0,0\n");
    fclose(f);
    read_ok(ini, &s, &b);
    assert_int_equal(b.n, 2);
    assert_non_null(bac_sliding_of(&s)->sliding_table);
    for (int k = 0; k < 2; k++) {
        assert_non_null(bac_sliding_of(&b.body[k].scene)->sliding_table);
        assert_int_equal(b.body[k].scene.nrods, 3);
    }
    bac_scene_bodies_clear(&b);
    /* a body's nrods that the data's header contradicts */
    f = fopen(ini, "w");
    assert_non_null(f);
    fprintf(f, "[scene]\n[body]\nnrods = 5\n[sliding]\nfile = stroke.csv\nperiod = 20\n");
    fclose(f);
    assert_int_equal(bac_scene_read_bodies_file(ini, 64, &s, &b, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "nrods 5 conflicts with the sliding data"));
    assert_int_equal(b.n, 0);
    bac_scene_clear(&s);
    unlink(data);
    unlink(ini);
    rmdir(dir);
}

/* ---- the program ----------------------------------------------------- */

static const char *bin(void)
{
    const char *b = getenv("BAC_BIN");
    return b ? b : "build/bacillaria";
}

typedef struct {
    int status;
    char out[16384];
    char err[8192];
} result;

static void drain(int fd, char *buf, size_t cap)
{
    size_t n = 0;
    ssize_t r;
    while (n < cap - 1 && (r = read(fd, buf + n, cap - 1 - n)) > 0)
        n += (size_t)r;
    buf[n] = '\0';
}

/* Run the program with args (NULL-terminated), stdout and stderr kept. */
static void run(result *res, const char *const *args)
{
    char *argv[64];
    int n = 0;
    argv[n++] = (char *)bin();
    for (; args[n - 1] && n < 63; n++)
        argv[n] = (char *)args[n - 1];
    argv[n] = NULL;
    char tout[] = "/tmp/bac_evsc_outXXXXXX", terr[] = "/tmp/bac_evsc_errXXXXXX";
    int fo = mkstemp(tout), fe = mkstemp(terr);
    assert_true(fo >= 0 && fe >= 0);
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        dup2(fo, 1);
        dup2(fe, 2);
        execvp(argv[0], argv);
        _exit(127);
    }
    int st;
    assert_int_equal(waitpid(pid, &st, 0), pid);
    res->status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    lseek(fo, 0, SEEK_SET);
    lseek(fe, 0, SEEK_SET);
    drain(fo, res->out, sizeof res->out);
    drain(fe, res->err, sizeof res->err);
    close(fo);
    close(fe);
    unlink(tout);
    unlink(terr);
}

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    assert_int_equal(fclose(f), 0);
}

static char folder[64];

static const char *in_folder(char *buf, size_t n, const char *name)
{
    snprintf(buf, n, "%s/%s", folder, name);
    return buf;
}

static int setup(void **state)
{
    (void)state;
    snprintf(folder, sizeof folder, "/tmp/bac_evsc_%d", (int)getpid());
    return mkdir(folder, 0700);
}

static int teardown(void **state)
{
    (void)state;
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", folder);
    return system(cmd);
}

/* The pair of assets/scenes/pair.ini: tests/test_evolve.c's mirror pair
 * with the centres swapped, 6 L_c apart (closer, the sliding rods of the
 * two reach into each other at the start: bad input). */
static const char *pair_ini = "[scene]\n"
                              "nrods = 6\n"
                              "quality = preview\n"
                              "nlambda = 0.6\n"
                              "[body]\n"
                              "centre = -3,0,0\n"
                              "[body]\n"
                              "centre = 3,0,0\n"
                              "orientation = 0,0,0,1\n";

/* The pair of colonies mirrored by x -> -x, run by the command over two
 * periods: rows of both bodies at every output time, the two apart, and
 * still mirrored at the end to round-off: on one thread |x1 + x2| is
 * 8.9e-16 and |z1 - z2| 5.6e-17 (measured; 1.9e-13 and 2.2e-13 for a
 * pair 1.6 L_c apart, whose rods then reach into each other): the run is
 * on one thread, the bound 1e-12. */
static void test_command_pair(void **state)
{
    (void)state;
    char ini[128], out[128], f[160];
    write_file(in_folder(ini, sizeof ini, "pair.ini"), pair_ini);
    in_folder(out, sizeof out, "pair");
    result r;
    const char *threads = getenv("OMP_NUM_THREADS");
    char *was = threads ? strdup(threads) : NULL;
    setenv("OMP_NUM_THREADS", "1", 1);
    run(&r, (const char *const[]){"evolve", "--scene", ini, "--periods", "2", "--out", out,
                                  NULL});
    if (was)
        setenv("OMP_NUM_THREADS", was, 1);
    else
        unsetenv("OMP_NUM_THREADS");
    free(was);
    if (r.status != 0)
        print_error("%s", r.err);
    assert_int_equal(r.status, 0);
    assert_non_null(strstr(r.out, "evolve     2 bodies, rk4, 48 steps a period, 2 periods"));
    assert_non_null(strstr(r.out, "body 2     mean velocity"));
    snprintf(f, sizeof f, "%s/trajectory.csv", out);
    char *t = test_slurp(f);
    assert_non_null(t);
    const char *head = "t,body,x,y,z,qw,qx,qy,qz\n0,1,-3,0,0,1,0,0,0\n"
                       "0,2,3,0,0,0,0,0,1\n";
    assert_true(strncmp(t, head, strlen(head)) == 0);
    int rows = 0;
    const char *last[2] = {NULL, NULL};
    for (const char *c = strchr(t, '\n') + 1; *c; c = strchr(c, '\n') + 1) {
        last[0] = last[1];
        last[1] = c;
        rows++;
    }
    assert_int_equal(rows, 2 * 97);
    double p[2][9];
    for (int b = 0; b < 2; b++)
        assert_int_equal(sscanf(last[b], "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &p[b][0],
                                &p[b][1], &p[b][2], &p[b][3], &p[b][4], &p[b][5], &p[b][6],
                                &p[b][7], &p[b][8]),
                         9);
    free(t);
    assert_true(p[0][0] == 2.0 && p[1][0] == 2.0 && p[0][1] == 1 && p[1][1] == 2);
    double apart = p[1][2] - p[0][2];
    print_message("pair by the command: %.4f L_c apart (6 at the start); |x1 + x2| %.1e, "
                  "|z1 - z2| %.1e\n",
                  apart, fabs(p[0][2] + p[1][2]), fabs(p[0][4] - p[1][4]));
    assert_true(apart > 5.8 && apart < 6.0);
    assert_true(fabs(p[0][2] + p[1][2]) < 1e-12 && fabs(p[0][4] - p[1][4]) < 1e-12);
}

/* The blobs of a run (summary.json's run.blobs) of args after "evolve". */
static long blobs_of(const char *const *args)
{
    char out[128], f[160];
    in_folder(out, sizeof out, "blobs");
    const char *argv[32] = {"evolve", "--periods", "1", "--steps", "2", "--out", out};
    int n = 7;
    for (int i = 0; args[i] && n < 31; i++)
        argv[n++] = args[i];
    argv[n] = NULL;
    result r;
    run(&r, argv);
    if (r.status != 0)
        print_error("%s", r.err);
    assert_int_equal(r.status, 0);
    snprintf(f, sizeof f, "%s/summary.json", out);
    json_error_t je;
    json_t *j = json_load_file(f, 0, &je);
    assert_non_null(j);
    long b = (long)json_integer_value(json_object_get(json_object_get(j, "run"), "blobs"));
    json_decref(j);
    assert_true(b > 0);
    return b;
}

/* Scene flags before the file give way to it; after it they apply to
 * every body. A file without [body] is a scene as the same flags. */
static void test_command_flags(void **state)
{
    (void)state;
    char ini[128], plain[128];
    write_file(in_folder(ini, sizeof ini, "two.ini"),
               "[scene]\nquality = preview\n[body]\nnrods = 6\n[body]\nnrods = 4\ncentre = "
               "0,0,5\n");
    long b6 = blobs_of((const char *const[]){"--quality", "preview", "--nrods", "6", NULL});
    long b4 = blobs_of((const char *const[]){"--quality", "preview", "--nrods", "4", NULL});
    long b8 = blobs_of((const char *const[]){"--quality", "preview", "--nrods", "8", NULL});
    long file = blobs_of((const char *const[]){"--scene", ini, NULL});
    long after = blobs_of((const char *const[]){"--scene", ini, "--nrods", "8", NULL});
    long before = blobs_of((const char *const[]){"--nrods", "8", "--scene", ini, NULL});
    print_message("blobs: 6 rods %ld, 4 rods %ld, 8 rods %ld; the file %ld, --nrods 8 after "
                  "it %ld, before it %ld\n",
                  b6, b4, b8, file, after, before);
    assert_true(b4 < b6 && b6 < b8);
    assert_int_equal(file, b6 + b4);
    assert_int_equal(after, 2 * b8);
    assert_int_equal(before, b6 + b4);
    /* --sliding FILE: every body's data (their header's N = 16) */
    char plain2[128];
    write_file(in_folder(plain2, sizeof plain2, "free.ini"),
               "[scene]\nquality = preview\n[body]\n[body]\ncentre = 0,0,5\n");
    const char *data = "assets/sliding/sine24_n16.csv";
    long one = blobs_of((const char *const[]){"--quality", "preview", "--sliding", data, NULL});
    long two = blobs_of((const char *const[]){"--scene", plain2, "--sliding", data, NULL});
    assert_int_equal(two, 2 * one);
    assert_true(one > b8);

    write_file(in_folder(plain, sizeof plain, "plain.ini"), "[scene]\nnrods = 6\nquality = "
                                                           "preview\n");
    result a, c;
    run(&a, (const char *const[]){"evolve", "--scene", plain, "--periods", "0.5", NULL});
    run(&c, (const char *const[]){"evolve", "--nrods", "6", "--quality", "preview", "--periods",
                                  "0.5", NULL});
    assert_int_equal(a.status, 0);
    assert_int_equal(c.status, 0);
    /* the same numbers but the time of the first line: from ")," on */
    char *ta = strstr(a.out, "),"), *tc = strstr(c.out, "),");
    assert_non_null(ta);
    assert_non_null(tc);
    size_t la = strcspn(a.out, ")"), lc = strcspn(c.out, ")");
    assert_int_equal(la, lc);
    assert_memory_equal(a.out, c.out, la);
    assert_string_equal(strchr(a.out, '\n'), strchr(c.out, '\n'));
}

/* Exit 2, one line on stderr with both needles, nothing on stdout. */
static void expect_bad(const char *const *args, const char *n1, const char *n2)
{
    result r;
    run(&r, args);
    const char *nl = strchr(r.err, '\n');
    if (r.status != 2 || !nl || nl[1] || !strstr(r.err, n1) || (n2 && !strstr(r.err, n2)) ||
        r.out[0]) {
        print_error("%s %s: status %d, stderr '%s', stdout '%.80s'; want 2 and '%s' '%s'\n",
                    args[0], args[1], r.status, r.err, r.out, n1, n2 ? n2 : "");
        fail();
    }
}

static void test_command_refused(void **state)
{
    (void)state;
    char ini[128], many[128], badkey[128], badc[128];
    write_file(in_folder(ini, sizeof ini, "pair.ini"), pair_ini);
    write_file(in_folder(badkey, sizeof badkey, "badkey.ini"),
               "[scene]\nnrods = 6\n[body]\ncentre = 1,0,0\nnrod = 3\n");
    write_file(in_folder(badc, sizeof badc, "badc.ini"), "[body]\ncentre = 1;0;0\n");
    char text[1024] = "[scene]\nnrods = 2\n";
    for (int k = 0; k < 65; k++)
        strcat(text, "[body]\n");
    write_file(in_folder(many, sizeof many, "many.ini"), text);
    expect_bad((const char *const[]){"evolve", "--scene", badkey, NULL}, "badkey.ini:5: unknown "
                                                                        "key 'nrod'",
               NULL);
    expect_bad((const char *const[]){"evolve", "--scene", badc, NULL},
               "badc.ini:2: centre must be 3 numbers x,y,z, got '1;0;0'", NULL);
    expect_bad((const char *const[]){"evolve", "--scene", many, NULL},
               "many.ini:67: more than 64 bodies (at most 64)", NULL);
    expect_bad((const char *const[]){"run", "--scene", ini, NULL}, "pair.ini:5: a [body] section",
               "bacillaria evolve");
    expect_bad((const char *const[]){"sweep", "--scene", ini, "--out", "/tmp/x", NULL},
               "pair.ini:5: a [body] section", NULL);
    expect_bad((const char *const[]){"evolve", "--scene", ini, "--centre", "1,0,0", NULL},
               "--centre", "[body]");
    expect_bad((const char *const[]){"evolve", "--scene", ini, "--scene", ini, NULL},
               "pair.ini", "one file of bodies");
    /* a body's own checks (bac_scene_layout), naming the body */
    write_file(badc, "[body]\nnrods = 6\n[body]\naspect = 6.075\nblobs-per-rod = 14\n"
                     "blob-spacing = 0.5\ncentre = 0,0,4\n");
    expect_bad((const char *const[]){"evolve", "--scene", badc, NULL},
               "body 2 (" /* the folder */, "badc.ini:3): blob layout: centre line");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bodies_from_scene),
        cmocka_unit_test(test_bodies_refused),
        cmocka_unit_test(test_body_sliding),
        cmocka_unit_test(test_command_pair),
        cmocka_unit_test(test_command_flags),
        cmocka_unit_test(test_command_refused),
    };
    return cmocka_run_group_tests_name("evolve_scene", tests, setup, teardown);
}
