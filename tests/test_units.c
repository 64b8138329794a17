/*
 * test_units.c: `bacillaria run --units mu=PA_S,h=M,period=S` (issue 11)
 * gives the same summary in SI. The real program (build/bacillaria or
 * $BAC_BIN) is run as a user runs it; what is checked:
 *
 * - every SI value of "si" is the non-dimensional value of the same
 *   summary times its unit, computed here from docs/model.md section 1 alone
 *   (L_c = N h, velocity L_c/T, rate 1/T, force mu L_c^2/T, power
 *   mu L_c^3/T^2), to 1e-14 relative: for the default colony, a colony
 *   that turns (R_circle_m a number) and the flagellum (S_max_N, S_rms_N
 *   null: it has no interfaces);
 * - a hand-computed example: the default scene (N = 16) with h = 6 um and
 *   T = 20 s has L_c = 9.6e-5 m, so U_swim = -0.97293828572937058 L_c/T
 *   (tests/data/golden/default) is -4.6701037715e-6 m/s;
 * - without --units there is no "si" and no SI line, and with it every
 *   other key and every text line before "wall" is unchanged.
 *
 * The bad --units texts (exit status 2, one line) are in test_cli.c with
 * the other bad flags.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "period/quantity.h"
#include "test_util.h"

#define UNITS "mu=1e-3,h=6e-6,period=20"
static const double MU = 1e-3, H = 6e-6, T = 20;

static const char *bin(void)
{
    const char *b = getenv("BAC_BIN");
    return b ? b : "build/bacillaria";
}

/* Run `bin() run ARGS...` (NULL-terminated); its standard output in out
 * (malloc'd), the exit status returned. */
static int run(char **out, const char *const *args)
{
    char *argv[40];
    int n = 0;
    argv[n++] = (char *)bin();
    argv[n++] = "run";
    argv[n++] = "--threads";
    argv[n++] = "2";
    for (; *args && n < 39; args++)
        argv[n++] = (char *)*args;
    argv[n] = NULL;
    char path[] = "/tmp/bac_units_outXXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        dup2(fd, 1);
        execv(argv[0], argv);
        _exit(127);
    }
    int st;
    waitpid(pid, &st, 0);
    FILE *f = fdopen(fd, "r");
    assert_non_null(f);
    fseek(f, 0, SEEK_END);
    long len = ftell(f);
    rewind(f);
    *out = calloc((size_t)len + 1, 1);
    assert_non_null(*out);
    assert_int_equal(fread(*out, 1, (size_t)len, f), (size_t)len);
    fclose(f);
    unlink(path);
    return WIFEXITED(st) ? WEXITSTATUS(st) : 128;
}

/* The --format json summary of `run ARGS...`. */
static json_t *summary(const char *const *args)
{
    const char *a[32];
    int n = 0;
    for (; *args; args++)
        a[n++] = *args;
    a[n++] = "--format";
    a[n++] = "json";
    a[n] = NULL;
    char *out;
    int status = run(&out, a);
    if (status != 0)
        print_error("run %s ...: exit status %d\n", a[0] ? a[0] : "", status);
    assert_int_equal(status, 0);
    json_error_t je;
    json_t *j = json_loads(out, 0, &je);
    if (!j)
        print_error("summary is not JSON: %s\n", je.text);
    assert_non_null(j);
    free(out);
    return j;
}

static double num(const json_t *o, const char *key)
{
    const json_t *v = json_object_get(o, key);
    if (!json_is_number(v))
        print_error("'%s' is not a number\n", key);
    assert_true(json_is_number(v));
    return json_number_value(v);
}

/* si[si_key] == summary[key] * unit (1e-14 relative), or both null. */
static void expect_si(const json_t *j, const char *key, const char *si_key, double unit)
{
    const json_t *si = json_object_get(j, "si");
    const json_t *v = json_object_get(j, key), *s = json_object_get(si, si_key);
    if (!s)
        print_error("si has no '%s'\n", si_key);
    assert_non_null(s);
    if (json_is_null(v)) {
        if (!json_is_null(s))
            print_error("%s is null but si.%s is not\n", key, si_key);
        assert_true(json_is_null(s));
        return;
    }
    ASSERT_REL(num(si, si_key), num(j, key) * unit, 1e-14);
}

/* Every SI value of j against its non-dimensional value and docs/model.md's
 * units, for the body's length scale L_c = nrods h. */
static void expect_si_all(const json_t *j)
{
    const json_t *si = json_object_get(j, "si");
    assert_true(json_is_object(si));
    const double L = (double)json_integer_value(json_object_get(j, "nrods")) * H;
    assert_true(num(si, "mu_Pa_s") == MU && num(si, "h_m") == H && num(si, "period_s") == T);
    ASSERT_REL(num(si, "L_c_m"), L, 1e-14);
    expect_si(j, "U_swim", "U_swim_m_s", L / T);
    expect_si(j, "U_x", "U_x_m_s", L / T);
    expect_si(j, "U1_swim", "U1_swim_m_s", L / T);
    expect_si(j, "U2_swim", "U2_swim_m_s", L / T);
    expect_si(j, "Omega_max", "Omega_max_1_s", 1 / T);
    expect_si(j, "P_swim", "P_swim_W", MU * L * L * L / (T * T));
    expect_si(j, "P_pull", "P_pull_W", MU * L * L * L / (T * T));
    expect_si(j, "P_cell", "P_cell_W", MU * L * L * L / (T * T));
    expect_si(j, "S_max", "S_max_N", MU * L * L / T);
    expect_si(j, "S_rms", "S_rms_N", MU * L * L / T);
    expect_si(j, "R_circle", "R_circle_m", L);
    expect_si(j, "dtheta", "dtheta_rad", 1.0);
    /* and nothing else: the head's 4 keys, then one a row of the quantity
     * table reported in the free body's si (a row's own unit is checked
     * by tests/test_quantities.c), so that a new row needs no line here */
    int n, rows = 0;
    const bac_quantity *q = bac_quantities(&n);
    for (int i = 0; i < n; i++)
        rows += q[i].value && (q[i].in & BAC_IN_FREE) && (q[i].in & BAC_IN_SI);
    assert_true(rows >= 12);
    assert_int_equal(json_object_size(si), 4 + rows);
}

/* The default colony: SI = non-dimensional times the unit; the hand-made
 * numbers; no "si" without --units, and the other keys the same. */
static void test_default_scene(void **state)
{
    (void)state;
    json_t *j = summary((const char *const[]){"--units", UNITS, NULL});
    expect_si_all(j);
    const json_t *si = json_object_get(j, "si");
    /* 16 x 6e-6 m = 9.6e-5 m; U_swim, Omega_max, S_max as recorded in
     * tests/data/golden/default/summary.json, times the units by hand */
    ASSERT_REL(num(si, "L_c_m"), 9.6e-5, 1e-15);
    ASSERT_REL(num(si, "U_swim_m_s"), -4.6701037715e-6, 1e-10);
    ASSERT_REL(num(si, "Omega_max_1_s"), 12.730882502 / 20, 1e-10);
    /* P_swim 995.90220248 mu L_c^3/T^2: 1e-3 x 8.84736e-13 / 400 W */
    ASSERT_REL(num(si, "P_swim_W"), 995.90220248 * 1e-3 * 8.84736e-13 / 400, 1e-10);
    assert_true(json_is_null(json_object_get(si, "R_circle_m")));
    assert_true(num(si, "S_max_N") > 0);

    json_t *plain = summary((const char *const[]){NULL});
    assert_null(json_object_get(plain, "si"));
    const char *key;
    json_t *v;
    json_object_foreach(plain, key, v) assert_non_null(json_object_get(j, key));
    assert_int_equal(json_object_size(j), json_object_size(plain) + 1);
    json_decref(plain);
    json_decref(j);
}

/* A colony that turns (an even harmonic): R_circle_m is a number. */
static void test_turning_colony(void **state)
{
    (void)state;
    json_t *j = summary((const char *const[]){"--nrods", "6", "--amplitude", "0.6",
                                              "--waveform", "1:1:0,2:0.3:45", "--units",
                                              UNITS, NULL});
    expect_si_all(j);
    assert_true(num(json_object_get(j, "si"), "R_circle_m") > 0);
    assert_true(fabs(num(json_object_get(j, "si"), "dtheta_rad")) > 0.1);
    json_decref(j);
}

/* The flagellum (L_c = L = N h): no forces between cells, so null. */
static void test_flagellum(void **state)
{
    (void)state;
    json_t *j = summary((const char *const[]){"--body", "flagellum", "--nrods", "20",
                                              "--nlambda", "1", "--units", UNITS, NULL});
    expect_si_all(j);
    const json_t *si = json_object_get(j, "si");
    ASSERT_REL(num(si, "L_c_m"), 1.2e-4, 1e-15);
    assert_true(json_is_null(json_object_get(si, "S_max_N")));
    assert_true(json_is_null(json_object_get(si, "S_rms_N")));
    json_decref(j);
}

/* The text summary: the SI block with the hand-made L_c, every line of
 * the plain summary before "wall" unchanged and in order. */
static void test_text_summary(void **state)
{
    (void)state;
    char *si, *plain;
    assert_int_equal(run(&si, (const char *const[]){"--units", UNITS, NULL}), 0);
    assert_int_equal(run(&plain, (const char *const[]){NULL}), 0);
    assert_null(strstr(plain, "\nSI "));
    const char *block = strstr(si, "\nSI         mu = 0.001 Pa s, h = 6e-06 m, T = 20 s: "
                                   "L_c = 16 h = 9.6e-05 m\n");
    assert_non_null(block);
    assert_non_null(strstr(block, "U_swim    -4.6701037715e-06  m/s\n"));
    const char *wall = strstr(plain, "\nwall ");
    assert_non_null(wall);
    size_t before = (size_t)(wall - plain) + 1;
    assert_memory_equal(si, plain, before); /* the lines before the SI block */
    assert_true((size_t)(block - si) + 1 == before);
    assert_non_null(strstr(block + 1, "\nwall "));
    free(si);
    free(plain);
}

/* Units whose SI factors overflow or underflow are refused before any
 * number is printed (issue 21, item 5): mu=1e300,h=1e300,period=1e-300
 * printed U_swim -inf m/s with exit 0 and summary.json dropped eight si
 * keys; now exit 2 and nothing on standard output. Extreme but
 * representable units still run. */
static void test_extreme_units(void **state)
{
    (void)state;
    static const char *bad[] = {"mu=1e300,h=1e300,period=1e-300", "mu=1e-3,h=1e-160,period=20",
                                "mu=1e-3,h=6e-6,period=1e-200"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char *out;
        assert_int_equal(run(&out, (const char *const[]){"--quality", "preview", "--units",
                                                         bad[i], NULL}),
                         2);
        assert_string_equal(out, "");
        free(out);
    }
    char *out;
    assert_int_equal(run(&out, (const char *const[]){"--quality", "preview", "--units",
                                                     "mu=1e-9,h=1e-9,period=1e9", NULL}),
                     0);
    assert_null(strstr(out, "inf"));
    assert_null(strstr(out, "nan"));
    free(out);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_default_scene),
        cmocka_unit_test(test_turning_colony),
        cmocka_unit_test(test_flagellum),
        cmocka_unit_test(test_text_summary),
        cmocka_unit_test(test_extreme_units),
    };
    return cmocka_run_group_tests_name("units", tests, NULL, NULL);
}
