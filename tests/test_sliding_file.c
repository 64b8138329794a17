/*
 * test_sliding_file.c: sliding data (src/io/sliding_file.c, the law
 * "table" of src/kinds/sliding_table.c).
 *
 * - assets/sliding/sine24_n16.csv, the seed study's sine sampled at 24
 *   uniform instants, is the sine law again: U_swim, eta, Omega_max equal
 *   the wave law's at the same samples (1e-6, the bound; measured
 *   2e-15: trigonometric interpolation of a sampled sine is the sine).
 * - Non-uniform rows: the periodic spline passes through every row
 *   (1e-12) and its rate is continuous at the rows (1e-9); a smooth
 *   stroke sampled at 200 non-uniform rows is interpolated to 1e-6.
 * - t in seconds with a period equals t in periods; without a period,
 *   t past 1 is refused with the advice to give one.
 * - The header fixes N: no nrods need be given, a different one is refused.
 * - Every bad file of issue 11 is refused with file:line and the problem,
 *   and nothing is returned.
 * - A table's count (src/model/sliding_data.h): a scene copied and cleared
 *   a million times on each of 4 OpenMP threads at once leaves it at the
 *   one reference it started with (a plain int count tried instead lost
 *   updates: 6 left); the last release frees it (LeakSanitizer under
 *   make check sees nothing left).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io/sliding_file.h"
#include "io/track_file.h"
#include "model/body.h"
#include "period/period.h"
#include "model/scene.h"
#include "model/sliding_data.h"
#include "test_util.h"

static const double PI = 3.14159265358979323846;

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

static void test_sampled_sine_is_the_sine(void **state)
{
    (void)state;
    bac_scene s;
    bac_scene_defaults(&s);
    s.samples = 48;
    bac_sliding_data *tab;
    bac_err err;
    assert_int_equal(bac_sliding_file_read("assets/sliding/sine24_n16.csv", s.nrods,
                                           bac_rods_of(&s)->aspect,
                                           0.0, 0, &tab, &err),
                     BAC_OK);
    assert_int_equal(tab->rows, 24); /* the closing row dropped */
    bac_period a, b;
    assert_int_equal(bac_period_compute(&s, NULL, &a, &err), BAC_OK);
    bac_sliding_of(&s)->sliding_table = tab;
    bac_sliding_of(&s)->sliding_law = bac_sliding_kind_find("table");
    assert_int_equal(bac_period_compute(&s, NULL, &b, &err), BAC_OK);
    print_message("sine24: U_swim %.15f against %.15f, eta %.15g against %.15g\n", b.U_swim,
                  a.U_swim, b.eta, a.eta);
    ASSERT_REL(b.U_swim, a.U_swim, 1e-6);
    ASSERT_REL(b.eta, a.eta, 1e-6);
    ASSERT_REL(b.Omega_max, a.Omega_max, 1e-6);
    bac_period_free(&a);
    bac_period_free(&b);
    bac_sliding_data_release(tab);
}

/* A smooth stroke g(t) = sin(2 pi t) + 0.4 cos(4 pi t + 1), rows at
 * non-uniform times t_j = u + 0.1 sin(2 pi u) / (2 pi), u = j / rows. */
static double stroke(double t) { return 0.5 * (sin(2 * PI * t) + 0.4 * cos(4 * PI * t + 1)); }

static void write_stroke(const char *path, int rows, double period)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fprintf(f, "t,L1,L2\n");
    for (int j = 0; j <= rows; j++) {
        double u = (double)j / rows, t = u + 0.1 * sin(2 * PI * u) / (2 * PI);
        fprintf(f, "%.17g,%.17g,%.17g\n", t * period, stroke(t), -stroke(t + 0.25));
    }
    fclose(f);
}

static void test_spline(void **state)
{
    (void)state;
    char path[] = "/tmp/bac_slidingXXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    close(fd);
    bac_scene s;
    bac_scene_defaults(&s);
    s.nrods = 3;
    bac_err err;
    bac_sliding_data *tab, *tsec;
    write_stroke(path, 200, 1.0);
    assert_int_equal(bac_sliding_file_read(path, 3, bac_rods_of(&s)->aspect, 0.0, 1, &tab, &err),
                     BAC_OK);
    write_stroke(path, 200, 20.0);
    assert_int_equal(bac_sliding_file_read(path, 3, bac_rods_of(&s)->aspect, 20.0, 1, &tsec, &err),
                     BAC_OK);
    for (int j = 0; j < tab->rows; j++)
        ASSERT_ABS(tsec->t[j], tab->t[j], 1e-15);
    bac_sliding_of(&s)->sliding_table = tab;
    bac_sliding_of(&s)->sliding_law = bac_sliding_kind_find("table");
    bac_sliding law;
    assert_int_equal(bac_sliding_init(&law, &s, &err), BAC_OK);
    double L[2], dL[2], Lm[2], dLm[2], Lp[2], dLp[2], worst = 0.0;
    for (int j = 0; j < tab->rows; j++) {
        bac_sliding_eval(&law, tab->t[j], L, NULL);
        ASSERT_ABS(L[0], tab->L[2 * j], 1e-12);
        ASSERT_ABS(L[1], tab->L[2 * j + 1], 1e-12);
        bac_sliding_eval(&law, tab->t[j] - 1e-11, Lm, dLm);
        bac_sliding_eval(&law, tab->t[j] + 1e-11, Lp, dLp);
        ASSERT_ABS(dLm[0], dLp[0], 1e-9 * 2 * PI);
    }
    for (int i = 0; i < 997; i++) {
        double t = i / 997.0;
        bac_sliding_eval(&law, t, L, dL);
        worst = fmax(worst, fabs(L[0] - stroke(t)));
    }
    print_message("spline, 200 non-uniform rows: max |L - stroke| = %.2g h\n", worst);
    assert_true(worst < 1e-6);
    bac_sliding_free(&law);
    bac_sliding_data_release(tab);
    bac_sliding_data_release(tsec);
    unlink(path);
}

static void expect_bad(const char *text, int nrods, double period, const char *want)
{
    char path[] = "/tmp/bac_slidingXXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    close(fd);
    write_file(path, text);
    bac_sliding_data *tab = (bac_sliding_data *)1;
    bac_err err;
    bac_status st = bac_sliding_file_read(path, nrods, 8.7, period, 0, &tab, &err);
    if (st != BAC_EINPUT || !strstr(err.msg, want) || !strstr(err.msg, path)) {
        print_error("%s: status %d, '%s'; want '%s'\n", text, st, st ? err.msg : "", want);
        fail();
    }
    assert_null(tab);
    unlink(path);
}

static void test_bad_files(void **state)
{
    (void)state;
    const char *four = "0,0.1,0.2\n0.25,0.2,0.1\n0.5,-0.1,-0.2\n0.75,-0.2,-0.1\n";
    char text[512];
    snprintf(text, sizeof text, "t,L1\n%s", "0,0.1\n0.25,0.2\n0.5,-0.1\n0.75,-0.2\n");
    expect_bad(text, 3, 0, ":1: the header has 2 columns (L1..L1), but nrods 3 needs 3");
    snprintf(text, sizeof text, "t,L1,X\n%s", four);
    expect_bad(text, 3, 0, ":1: column 3 must be L2, got 'X'");
    expect_bad("t,L1,L2\n0,0.1,0.2\n0.5,0.2,0.1\n0.25,-0.1,-0.2\n0.75,0.1,0.1\n", 3, 0,
               ":4: t = 0.25 does not increase");
    expect_bad("t,L1,L2\n0,0.1,0.2\n0.25,0.2,0.1\n0.5,-0.1,-0.2\n1.5,-0.2,-0.1\n", 3, 0,
               ":5: t = 1.5 is outside one period [0, 1]");
    /* t past 1 without a period: the message says how to give one */
    expect_bad("t,L1,L2\n0,0.1,0.2\n0.25,0.2,0.1\n0.5,-0.1,-0.2\n1.5,-0.2,-0.1\n", 3, 0,
               "if t is in seconds, give the period in seconds (--period S");
    expect_bad("t,L1,L2\n0,0.1,0.2\n0.25,nan,0.1\n0.5,-0.1,-0.2\n0.75,-0.2,-0.1\n", 3, 0,
               ":3: column 2: not a finite number");
    expect_bad("t,L1,L2\n0,0.1,0.2\n0.25,,0.1\n0.5,-0.1,-0.2\n0.75,-0.2,-0.1\n", 3, 0,
               ":3: column 2 is empty");
    expect_bad("t,L1,L2\n0,0.1,0.2\n0.25,0.2,0.1\n0.5,-0.1\n0.75,-0.2,-0.1\n", 3, 0,
               ":4: 2 columns, the header has 3");
    expect_bad("t,L1,L2\n0,0.1,0.2\n0.3,0.2,0.1\n0.6,-0.1,-0.2\n", 3, 0,
               "3 rows of one period, need at least 4");
    expect_bad("t,L1,L2\n0,0.1,0.2\n0.25,0.2,0.1\n0.5,-0.1,-0.2\n0.75,-0.2,-0.1\n1,0.3,0.2\n", 3, 0,
               ":6: the data do not close over the period: L1 jumps by 0.2 L_r");
    /* a ramp: each step 0.1, then 0.5 back to the start */
    expect_bad("t,L1,L2\n0,0.1,0.1\n0.15,0.2,0.1\n0.3,0.3,-0.1\n0.45,0.4,-0.1\n0.6,0.5,0.1\n"
               "0.75,0.6,0.1\n",
               3, 0, ":7: the data do not close over the period: L1 jumps by -0.5 L_r");
    expect_bad("t,L1,L2\n0,0.1,0.2\n0.25,1.0,0.1\n0.5,-0.1,-0.2\n0.75,-0.2,-0.1\n", 3, 0,
               ":3: |L1| = 1 L_r: neighbouring cells would no longer overlap");
    expect_bad("t,L1,L2\n0,0.1,0.2\n5,0.2,0.1\n10,-0.1,-0.2\n25,-0.2,-0.1\n", 3, 20.0,
               ":5: t = 25 is outside one period [0, 20]");
    expect_bad("", 3, 0, "empty");
}

/* The header fixes N (issue 20): read_for takes it from there, so no nrods
 * need be given; a given nrods that differs is refused, one that agrees is
 * taken; a header that is not t,L1,...,L{N-1} is refused as the reader
 * refuses it. */
static void test_header_fixes_n(void **state)
{
    (void)state;
    int n = 0;
    bac_err err;
    assert_int_equal(bac_sliding_file_nrods("assets/sliding/fast_slow_n8.csv", &n, &err), BAC_OK);
    assert_int_equal(n, 8);
    assert_int_equal(bac_sliding_file_nrods("assets/sliding/sine24_n16.csv", &n, &err), BAC_OK);
    assert_int_equal(n, 16);

    bac_scene s;
    bac_scene_defaults(&s);
    const bac_param *nrods = bac_param_find("nrods");
    assert_int_equal(bac_scene_set(&s, nrods, "6", &err), BAC_OK);
    bac_sliding_data *tab = (bac_sliding_data *)1;
    assert_int_equal(bac_sliding_file_read_for("assets/sliding/fast_slow_n8.csv", &s, 20.0, 0,
                                               &tab, &err),
                     BAC_EINPUT);
    assert_null(tab);
    assert_non_null(strstr(err.msg, "nrods 6 conflicts with the sliding data"));
    assert_non_null(strstr(err.msg, "t,L1,...,L7 fixes N = 8"));
    assert_int_equal(s.nrods, 6); /* nothing changed */

    bac_scene_defaults(&s); /* nrods 16 by default, not given */
    assert_false(bac_scene_given(&s, "nrods"));
    assert_int_equal(bac_sliding_file_read_for("assets/sliding/fast_slow_n8.csv", &s, 20.0, 0,
                                               &tab, &err),
                     BAC_OK);
    assert_int_equal(s.nrods, 8);
    assert_int_equal(tab->interfaces, 7);
    assert_int_equal(tab->rows, 40);
    bac_sliding_data_release(tab);

    bac_scene_defaults(&s);
    assert_int_equal(bac_scene_set(&s, nrods, "8", &err), BAC_OK);
    assert_int_equal(bac_sliding_file_read_for("assets/sliding/fast_slow_n8.csv", &s, 20.0, 0,
                                               &tab, &err),
                     BAC_OK);
    bac_sliding_data_release(tab);

    /* seconds without their period: the advice names --period */
    bac_scene_defaults(&s);
    assert_int_equal(bac_sliding_file_read_for("assets/sliding/fast_slow_n8.csv", &s, 0.0, 0,
                                               &tab, &err),
                     BAC_EINPUT);
    assert_non_null(strstr(err.msg, "fast_slow_n8.csv:5: t = 1.38439 is outside one period"));
    assert_non_null(strstr(err.msg, "--period S"));

    char path[] = "/tmp/bac_slidingXXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    close(fd);
    write_file(path, "# a comment first\n\nt,L1,L3\n0,0.1,0.2\n");
    assert_int_equal(bac_sliding_file_nrods(path, &n, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "column 3 must be L2, got 'L3'"));
    write_file(path, "t\n0\n");
    assert_int_equal(bac_sliding_file_nrods(path, &n, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "N >= 2"));
    write_file(path, "");
    assert_int_equal(bac_sliding_file_nrods(path, &n, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "empty"));
    unlink(path);
}

/* What is not a regular file is refused at once (issue 21, item 3): a
 * FIFO (which fopen would wait on for a writer forever) and /dev/zero
 * (which never ends), as --sliding, a scene's [sliding] file and --track;
 * before, each hung. An alarm turns a hang into a failure. */
static void test_not_regular_files(void **state)
{
    (void)state;
    char fifo[] = "/tmp/bac_fifo_XXXXXX";
    assert_non_null(mkdtemp(fifo));
    char path[64];
    snprintf(path, sizeof path, "%s/f", fifo);
    assert_int_equal(mkfifo(path, 0600), 0);
    const char *paths[2] = {path, "/dev/zero"};
    alarm(20);
    for (int i = 0; i < 2; i++) {
        bac_err err = {{0}};
        bac_sliding_data *tab = NULL;
        assert_int_equal(bac_sliding_file_read(paths[i], 4, 8.7, 0.0, 0, &tab, &err),
                         BAC_EINPUT);
        assert_non_null(strstr(err.msg, "is not a regular file"));
        assert_non_null(strstr(err.msg, paths[i]));
        int nrods;
        assert_int_equal(bac_sliding_file_nrods(paths[i], &nrods, &err), BAC_EINPUT);
        assert_non_null(strstr(err.msg, "is not a regular file"));
        int n;
        double *t = NULL, *x = NULL, *z = NULL, *th = NULL;
        assert_int_equal(bac_track_file_read(paths[i], 0.0, 0.0, &n, &t, &x, &z, &th, &err),
                         BAC_EINPUT);
        assert_non_null(strstr(err.msg, "track: '"));
        assert_non_null(strstr(err.msg, "is not a regular file"));
        print_message("%s: %s\n", paths[i], err.msg);
    }
    alarm(0);
    unlink(path);
    rmdir(fifo);
}

/* A NUL byte in a row and a line longer than 64 KiB are refused with the
 * file and line (issue 21, item 11); before, the NUL ended the row
 * unseen, and fgets split the long line into two rows, both valid (the
 * second one padded out to the buffer's end). */
static void test_nul_and_long_lines(void **state)
{
    (void)state;
    const char *path = "/tmp/bac_sliding_bytes.csv";
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    static const char nul[] = "t,L1,L2,L3\n0,0,0,0\n0.25,0.1\0junk,0.1,0.1\n0.5,0,0,0\n"
                              "0.75,-0.1,-0.1,-0.1\n";
    fwrite(nul, 1, sizeof nul - 1, f);
    fclose(f);
    bac_err err = {{0}};
    bac_sliding_data *tab = NULL;
    assert_int_equal(bac_sliding_file_read(path, 4, 8.7, 0.0, 0, &tab, &err), BAC_EINPUT);
    print_message("NUL: %s\n", err.msg);
    assert_non_null(strstr(err.msg, ":3: a NUL byte"));
    /* one physical line holding two rows, the second past 64 KiB */
    f = fopen(path, "wb");
    assert_non_null(f);
    fputs("t,L1,L2,L3\n0,0,0,0\n0.2,0.1,0.1,0.1", f);
    for (int i = 0; i < 65536 - 15; i++)
        fputc(' ', f);
    fputs("0.4,0.1,0.1,0.1\n0.6,0,0,0\n0.8,-0.1,-0.1,-0.1\n", f);
    fclose(f);
    assert_int_equal(bac_sliding_file_read(path, 4, 8.7, 0.0, 0, &tab, &err), BAC_EINPUT);
    print_message("long: %s\n", err.msg);
    assert_non_null(strstr(err.msg, ":3: line longer than 65536 bytes"));
    int nrods;
    assert_int_equal(bac_sliding_file_nrods(path, &nrods, &err), BAC_OK); /* the header is fine */
    assert_int_equal(nrods, 4);
    remove(path);
}

/* Sliding data of more rows than a period's samples can resolve (4 a row,
 * at most 20000 samples: BAC_SLIDING_ROWS_MAX) are refused, and a huge
 * file as soon as the reader sees one row too many (issue 21, item 2):
 * before, 10000 rows ran 40000 samples, past the documented maximum, for
 * 541 s, and 10^6 rows were silent after 120 s. The largest table allowed
 * still reads. */
static void test_too_many_rows(void **state)
{
    (void)state;
    const char *path = "/tmp/bac_sliding_rows.csv";
    const int counts[3] = {BAC_SLIDING_ROWS_MAX, BAC_SLIDING_ROWS_MAX + 1, 200000};
    for (int c = 0; c < 3; c++) {
        FILE *f = fopen(path, "w");
        assert_non_null(f);
        fputs("t,L1,L2\n", f);
        for (int j = 0; j < counts[c]; j++) {
            double t = (double)j / counts[c];
            fprintf(f, "%.17g,%.6f,%.6f\n", t, 0.5 * sin(2 * M_PI * t),
                    0.5 * sin(2 * M_PI * t + 0.3));
        }
        fclose(f);
        bac_err err = {{0}};
        bac_sliding_data *tab = NULL;
        bac_status st = bac_sliding_file_read(path, 3, 8.7, 0.0, 0, &tab, &err);
        if (c == 0) {
            assert_int_equal(st, BAC_OK);
            assert_int_equal(tab->rows, BAC_SLIDING_ROWS_MAX);
            bac_sliding_data_release(tab);
        } else {
            assert_int_equal(st, BAC_EINPUT);
            print_message("%d rows: %s\n", counts[c], err.msg);
            assert_non_null(strstr(err.msg, "resample the data to 5000 rows or fewer"));
        }
    }
    remove(path);
}

/* Copies of one scene in many threads at once, as OpenMP's sweep rows and
 * the explorer's worker make them: the atomic count loses no update. */
static void test_count_across_threads(void **state)
{
    (void)state;
    bac_scene s;
    bac_scene_defaults(&s);
    bac_sliding_data *tab;
    bac_err err;
    assert_int_equal(bac_sliding_file_read("assets/sliding/sine24_n16.csv", s.nrods,
                                           bac_rods_of(&s)->aspect,
                                           0.0, 0, &tab, &err),
                     BAC_OK);
    bac_scene_take_sliding(&s, tab);
    assert_int_equal(bac_sliding_data_refs(tab), 1);
    int threads = 0;
#pragma omp parallel num_threads(4)
    {
#pragma omp atomic
        threads++;
        for (int i = 0; i < 1000000; i++) {
            bac_scene mine;
            bac_scene_copy(&mine, &s);
            assert_true(bac_sliding_of(&mine)->sliding_table == tab);
            bac_scene_clear(&mine);
        }
    }
    print_message("%d threads, 1000000 copies each: %d reference left\n", threads,
                  bac_sliding_data_refs(tab));
    assert_int_equal(bac_sliding_data_refs(tab), 1);
    bac_scene copy;
    bac_scene_copy(&copy, &s);
    bac_scene_clear(&s); /* the original gone: the copy keeps the data */
    assert_int_equal(bac_sliding_data_refs(tab), 1);
    assert_int_equal(bac_sliding_of(&copy)->sliding_table->rows, 24);
    bac_scene_clear(&copy); /* the last: freed */
    assert_null(bac_sliding_of(&copy)->sliding_table);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sampled_sine_is_the_sine),
        cmocka_unit_test(test_count_across_threads),
        cmocka_unit_test(test_spline),
        cmocka_unit_test(test_bad_files),
        cmocka_unit_test(test_header_fixes_n),
        cmocka_unit_test(test_not_regular_files),
        cmocka_unit_test(test_nul_and_long_lines),
        cmocka_unit_test(test_too_many_rows),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
