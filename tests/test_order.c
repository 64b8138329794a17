/*
 * test_order.c: the same scene gives the same numbers in every order of
 * flags and files (issue 21, item 4). Sliding data in L_r are converted
 * to h with the scene's aspect; the old program converted a scene file's
 * [sliding] data with the aspect the file knew, so `run --scene s1.ini
 * --aspect 20` gave U_swim -3.36e-02 where `--aspect 20 --sliding
 * good.csv` gives -8.78e-02. Each order here runs the program and its
 * U_swim and S_max (17 digits, summary.json's text) must equal the
 * reference's exactly: the data are read once, for the final scene.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static const char *bin(void)
{
    const char *b = getenv("BAC_BIN");
    return b ? b : "build/bacillaria";
}

static char dir[] = "/tmp/bac_orderXXXXXX";

static void put(const char *name, const char *text)
{
    char path[256];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    assert_int_equal(fclose(f), 0);
}

static int setup(void **state)
{
    (void)state;
    if (!mkdtemp(dir))
        return -1;
    /* N = 4: three interfaces, a travelling wave of 0.2 L_r, 12 rows */
    char csv[2048];
    int n = snprintf(csv, sizeof csv, "t,L1,L2,L3\n");
    for (int j = 0; j < 12; j++) {
        double t = j / 12.0;
        n += snprintf(csv + n, sizeof csv - (size_t)n, "%.17g", t);
        for (int k = 0; k < 3; k++)
            n += snprintf(csv + n, sizeof csv - (size_t)n, ",%.6f",
                          0.2 * sin(2 * M_PI * (t - 0.25 * k)));
        n += snprintf(csv + n, sizeof csv - (size_t)n, "\n");
    }
    put("good.csv", csv);
    put("s1.ini", "[scene]\nnrods = 4\nquality = preview\n[sliding]\nfile = good.csv\n");
    put("s2.ini", "[scene]\naspect = 20\nquality = preview\n");
    put("s3.ini", "[scene]\naspect = 20\nquality = preview\n[sliding]\nfile = good.csv\n");
    put("s5.ini", "[scene]\naspect = 5\nquality = preview\n[sliding]\nfile = good.csv\n");
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    const char *names[] = {"good.csv", "s1.ini", "s2.ini", "s3.ini", "s5.ini"};
    char path[256];
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
        snprintf(path, sizeof path, "%s/%s", dir, names[i]);
        unlink(path);
    }
    rmdir(dir);
    return 0;
}

/* The text of "KEY": VALUE in the program's JSON summary for these flags
 * (ARGS with %s for the folder, up to three times). */
static void numbers(const char *args, char *u, char *s, size_t cap)
{
    char flags[1024], cmd[2048];
    snprintf(flags, sizeof flags, args, dir, dir, dir);
    snprintf(cmd, sizeof cmd, "%s run --format json %s 2>&1", bin(), flags);
    FILE *p = popen(cmd, "r");
    assert_non_null(p);
    static char out[1 << 16];
    size_t n = fread(out, 1, sizeof out - 1, p);
    out[n] = '\0';
    int st = pclose(p);
    if (st != 0)
        print_error("%s: status %d: %s\n", flags, st, out);
    assert_int_equal(st, 0);
    const char *keys[2] = {"\"U_swim\": ", "\"S_max\": "};
    char *dst[2] = {u, s};
    for (int i = 0; i < 2; i++) {
        const char *at = strstr(out, keys[i]);
        assert_non_null(at);
        at += strlen(keys[i]);
        size_t len = strcspn(at, ",\n}");
        assert_true(len > 0 && len < cap);
        memcpy(dst[i], at, len);
        dst[i][len] = '\0';
    }
}

static void test_every_order(void **state)
{
    (void)state;
    char u0[64], s0[64];
    numbers("--quality preview --aspect 20 --sliding %s/good.csv", u0, s0, sizeof u0);
    const char *orders[] = {
        "--scene %s/s1.ini --aspect 20",
        "--aspect 20 --scene %s/s1.ini",
        "--scene %s/s1.ini --scene %s/s2.ini",
        "--scene %s/s2.ini --scene %s/s1.ini",
        "--scene %s/s3.ini",
        "--scene %s/s5.ini --aspect 20",
        "--scene %s/s5.ini --scene %s/s2.ini",
        "--sliding %s/good.csv --aspect 20 --quality preview",
        "--sliding %s/good.csv --scene %s/s2.ini",
        "--scene %s/s2.ini --sliding %s/good.csv",
        "--aspect 5 --scene %s/s3.ini",
        "--scene %s/s5.ini --sliding %s/good.csv --aspect 20",
    };
    int bad = 0;
    for (size_t i = 0; i < sizeof orders / sizeof orders[0]; i++) {
        char u[64], s[64];
        numbers(orders[i], u, s, sizeof u);
        if (strcmp(u, u0) || strcmp(s, s0)) {
            print_error("%s: U_swim %s, S_max %s; the reference: %s, %s\n", orders[i], u, s,
                        u0, s0);
            bad++;
        }
    }
    assert_int_equal(bad, 0);
    /* and aspect 5 is another scene: the data were not ignored */
    char u5[64], s5[64];
    numbers("--scene %s/s5.ini", u5, s5, sizeof u5);
    assert_true(strcmp(u5, u0) != 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_order),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
