/*
 * test_api.c: the flat entry point bac_api_run (src/io/api.c) as a foreign
 * caller uses it.
 *
 * What is tested: the two forms of the parameters (key=value list and JSON)
 * give the same scene and byte for byte the same timeseries.csv text as
 * bac_period_compute + bac_timeseries_csv on that scene set directly; the
 * summary is bac_summary_json's but for wall_seconds; a waveform's commas
 * stay in its value; a key alone is the flag alone; later keys win; every
 * bad input is BAC_EINPUT with no texts returned and a message naming the
 * parameter (the scene table's messages); run.command is the command line
 * that gives the same numbers. Scenes are small (N = 6, preview).
 */
#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L
#endif

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/api.h"
#include "io/output.h"
#include "model/period.h"
#include "model/scene.h"

/* The line of key in a summary text ("  \"key\": ...,"), copied into buf. */
static const char *line_of(const char *text, const char *key, char *buf, size_t n)
{
    char want[64];
    snprintf(want, sizeof want, "\"%s\":", key);
    const char *p = strstr(text, want);
    if (!p) {
        buf[0] = '\0';
        return buf;
    }
    size_t len = strcspn(p, "\n");
    snprintf(buf, n, "%.*s", (int)len, p);
    return buf;
}

/* A summary text without its wall_seconds line (the only line that varies
 * between two computations of one scene with the same command). */
static char *without_wall(const char *text)
{
    char *out = strdup(text);
    char *w = strstr(out, "  \"wall_seconds\"");
    if (w) {
        char *end = strchr(w, '\n');
        memmove(w, end + 1, strlen(end + 1) + 1);
    }
    return out;
}

static void run_ok(const char *params, char **s, char **t)
{
    char msg[512];
    int st = bac_api_run(params, s, t, msg, sizeof msg);
    if (st)
        print_error("bac_api_run(\"%s\"): %d %s\n", params, st, msg);
    assert_int_equal(st, BAC_OK);
    assert_non_null(*s);
    assert_non_null(*t);
}

/* The list, the JSON and the scene set by hand agree to the byte. */
static void test_forms_agree_with_the_library(void **state)
{
    (void)state;
    char *s1, *t1, *s2, *t2;
    run_ok("nrods=6, quality=preview,waveform=1:1:0,3:0.2:30 ,sliding_law=tapered,threads=1",
           &s1, &t1);
    run_ok("{\"nrods\": 6, \"quality\": \"preview\", \"waveform\": \"1:1:0,3:0.2:30\", "
           "\"sliding_law\": \"tapered\", \"threads\": 1}",
           &s2, &t2);
    assert_string_equal(t1, t2);
    char *a = without_wall(s1), *b = without_wall(s2);
    assert_string_equal(a, b);
    free(a);
    free(b);

    bac_scene sc;
    bac_scene_defaults(&sc);
    bac_err err;
    const char *kv[][2] = {{"nrods", "6"}, {"quality", "preview"},
                           {"waveform", "1:1:0,3:0.2:30"}, {"sliding-law", "tapered"}};
    for (int i = 0; i < 4; i++)
        assert_int_equal(bac_scene_set(&sc, bac_param_find(kv[i][0]), kv[i][1], &err), BAC_OK);
    bac_period_opts o;
    bac_period_opts_default(&o);
    o.threads = 1;
    bac_period p;
    assert_int_equal(bac_period_compute(&sc, &o, &p, &err), BAC_OK);
    size_t len;
    char *t3 = bac_timeseries_csv(&p, &len);
    assert_string_equal(t1, t3);
    bac_provenance prov = {.command = "bacillaria run --nrods 6 --quality preview --waveform "
                                      "1:1:0,3:0.2:30 --sliding-law tapered --threads 1"};
    char *s3 = bac_summary_json(&p, &prov);
    a = without_wall(s1);
    b = without_wall(s3);
    assert_string_equal(a, b);
    free(a);
    free(b);
    free(s3);
    free(t3);
    bac_period_free(&p);
    bac_api_free(s1);
    bac_api_free(t1);
    bac_api_free(s2);
    bac_api_free(t2);
}

/* A key alone, JSON true and "=on" are the same flag; later keys win;
 * blanks and a trailing ',' are dropped; NULL is the default scene. */
static void test_pairs(void **state)
{
    (void)state;
    char *s, *t, line[256];
    run_ok(" nrods=4 , wall, quality=preview,nlambda=0.6,nlambda=0.4,", &s, &t);
    assert_string_equal(line_of(s, "wall", line, sizeof line), "\"wall\": true,");
    /* as set: its shortest exact form (issue 20, section 5), the double 0.4 */
    assert_string_equal(line_of(s, "nlambda", line, sizeof line), "\"nlambda\": 0.4,");
    assert_string_equal(line_of(s, "command", line, sizeof line),
                        "\"command\": \"bacillaria run --nrods 4 --wall --quality preview "
                        "--nlambda 0.6 --nlambda 0.4\",");
    bac_api_free(s);
    bac_api_free(t);
    run_ok("{\"nrods\": 4, \"wall\": true, \"quality\": \"preview\", \"blob_radius\": null}", &s,
           &t);
    assert_string_equal(line_of(s, "wall", line, sizeof line), "\"wall\": true,");
    assert_string_equal(line_of(s, "command", line, sizeof line),
                        "\"command\": \"bacillaria run --nrods 4 --wall=on --quality preview "
                        "--blob-radius auto\",");
    bac_api_free(s);
    bac_api_free(t);
    /* the default scene; either output may be left out */
    char msg[8];
    assert_int_equal(bac_api_run(NULL, &s, NULL, msg, sizeof msg), BAC_OK);
    assert_string_equal(line_of(s, "nrods", line, sizeof line), "\"nrods\": 16,");
    assert_string_equal(line_of(s, "command", line, sizeof line),
                        "\"command\": \"bacillaria run\",");
    bac_api_free(s);
    bac_api_free(NULL);
}

/* Every bad input: BAC_EINPUT, no texts, the words. */
static void test_bad_input(void **state)
{
    (void)state;
    static const char *cases[][2] = {
        {"nrods=1", "nrods must be >= 2, got 1"},
        {"nrods=6,aspect=abc", "aspect: not a"},
        {"amplitude=1", "amplitude"},
        {"nrod=6", "unknown parameter 'nrod'"},
        {"=6", "a value without a key"},
        {"waveform=1:1", "waveform"},
        {"threads=0", "threads must be in [1, 1024], got 0"},
        {"units=mu=1", "units"},
        {"body=whale", "body must be one of"},
        {"{\"nrods\": 1}", "nrods must be >= 2, got 1"},
        {"{\"nrods\": [6]}", "nrods: a value must be"},
        {"{\"nrods\": 6, \"nrods\": 7}", "params: not JSON"},
        {"{\"nrods\": 6", "params: not JSON"},
        {"{} x", "params: not JSON"},
        {"sliding_law=table", "sliding data"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char *s = (char *)1, *t = (char *)1, msg[512];
        int st = bac_api_run(cases[i][0], &s, &t, msg, sizeof msg);
        if (st != BAC_EINPUT || !strstr(msg, cases[i][1]))
            print_error("\"%s\": status %d, message '%s', want '%s'\n", cases[i][0], st, msg,
                        cases[i][1]);
        assert_int_equal(st, BAC_EINPUT);
        assert_non_null(strstr(msg, cases[i][1]));
        assert_null(s);
        assert_null(t);
    }
    /* a short buffer is cut, still terminated; NULL is allowed */
    char small[6];
    assert_int_equal(bac_api_run("nrods=1", NULL, NULL, small, sizeof small), BAC_EINPUT);
    assert_string_equal(small, "nrods");
    assert_int_equal(bac_api_run("nrods=1", NULL, NULL, NULL, 0), BAC_EINPUT);
}

static void test_params_and_version(void **state)
{
    (void)state;
    char *p = bac_api_params();
    assert_non_null(p);
    assert_non_null(strstr(p, "{\"name\": \"nrods\", \"unit\": \"1\", \"type\": \"int\""));
    assert_non_null(strstr(p, "\"name\": \"blob-radius\""));
    bac_api_free(p);
    assert_string_equal(bac_api_version(), BAC_VERSION);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_forms_agree_with_the_library),
        cmocka_unit_test(test_pairs),
        cmocka_unit_test(test_bad_input),
        cmocka_unit_test(test_params_and_version),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
