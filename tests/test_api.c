/*
 * test_api.c: the flat entry point bac_api_run (src/api/api.c) as a foreign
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
 *
 * The period handle (bac_api_period_new): sliding data given as an array
 * give the summary, the time series and the forces of the same data read
 * from a file (bac_sliding_file_read, as run --sliding reads it) bit for
 * bit, in both units (periods and L_r; seconds and h), and a bad array is
 * refused with the file's message; forces.csv is bac_forces_csv of the
 * period, as run --out writes it. bac_api_flow is render's field at its
 * nodes (bac_field_compute on the same instant) and obeys two laws: the
 * free colony exerts no net force on the fluid, so far away its flow is
 * the force dipole of its blob forces' first moment and decays as 1/R^2 (a
 * Stokeslet's would decay as 1/R); above the wall the fluid does not slip
 * on the plane z = 0 (Blake's images).
 */
#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L
#endif

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "api/api.h"
#include "io/output.h"
#include "io/sliding_file.h"
#include "flow/flow.h"
#include "period/instant.h"
#include "model/kinds.h"
#include "period/period.h"
#include "model/scene.h"
#include "test_util.h"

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
        {"threads=0", "threads must be >= 1, got 0"},
        {"threads=2000", "threads must be <= 1024, got 2000"},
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

/* A text without the lines naming any of keys (what differs by nature
 * between two computations of one scene: the time, the command). */
static char *without(const char *text, const char *const *keys, int nkeys)
{
    char *out = malloc(strlen(text) + 1);
    assert_non_null(out);
    size_t o = 0;
    for (const char *s = text; *s;) {
        size_t len = strcspn(s, "\n");
        int drop = 0;
        for (int k = 0; k < nkeys; k++) {
            char want[64];
            snprintf(want, sizeof want, "\"%s\":", keys[k]);
            const char *hit = strstr(s, want);
            if (hit && hit < s + len)
                drop = 1;
        }
        if (!drop) {
            memcpy(out + o, s, len);
            o += len;
            out[o++] = '\n';
        }
        s += len + (s[len] == '\n');
    }
    out[o] = '\0';
    return out;
}

static const char *const VARY[] = {"wall_seconds", "command"};

/* Sliding data of N = 6 cells that is no sine (two harmonics, a phase per
 * interface, a weaker second harmonic at the fourth): rows rows and the
 * closing row (rows + 1 in all, SL_N values each), at uniform times or
 * not; t in T times tscale, L in L_r times lscale. */
#define SL_N 6
static double *gait_rows(int rows, int uniform, double tscale, double lscale)
{
    double *v = malloc((size_t)(rows + 1) * SL_N * sizeof *v);
    assert_non_null(v);
    for (int j = 0; j <= rows; j++) {
        double t = (double)j / rows;
        if (!uniform && j > 0 && j < rows)
            t += 0.3 / rows * sin(2 * M_PI * t); /* still increasing */
        double *r = v + (size_t)j * SL_N;
        r[0] = t * tscale;
        for (int n = 1; n < SL_N; n++) {
            double ph = 2 * M_PI * (t - 0.15 * n);
            double L = 0.35 * sin(ph) + 0.12 * cos(2 * ph + 0.4) * (n == 4 ? 0.5 : 1.0);
            r[n] = j == rows ? v[n] : L * lscale; /* the closing row is the first */
        }
    }
    return v;
}

/* rows rows of v as a --sliding file (%.17g: the same doubles read back). */
static void write_rows(const char *path, const double *v, int rows, int cols)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fprintf(f, "t");
    for (int n = 1; n < cols; n++)
        fprintf(f, ",L%d", n);
    fprintf(f, "\n");
    for (int j = 0; j < rows; j++) {
        for (int c = 0; c < cols; c++)
            fprintf(f, "%s%.17g", c ? "," : "", v[(size_t)j * cols + c]);
        fprintf(f, "\n");
    }
    fclose(f);
}

static void temp_path(char *path)
{
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    close(fd);
}

/* The scene N = 6, preview; its period with one thread (p), or only the
 * table read (p NULL): the status and err of reading the file. */
static bac_status period_from_file(const char *path, double period_s, int units_h,
                                   bac_period *p, bac_sliding_data **tab, bac_err *err)
{
    bac_scene sc;
    bac_scene_defaults(&sc);
    assert_int_equal(bac_scene_set(&sc, bac_param_find("nrods"), "6", err), BAC_OK);
    assert_int_equal(bac_scene_set(&sc, bac_param_find("quality"), "preview", err), BAC_OK);
    bac_status st = bac_sliding_file_read(path, sc.nrods, bac_rods_of(&sc)->aspect, period_s,
                                          units_h, tab, err);
    if (st || !p)
        return st;
    bac_sliding_of(&sc)->sliding_table = *tab;
    bac_sliding_of(&sc)->sliding_law = bac_sliding_kind_find("table");
    assert_int_equal(bac_scene_layout(&sc, NULL, err), BAC_OK);
    bac_period_opts o;
    bac_period_opts_default(&o);
    o.threads = 1;
    assert_int_equal(bac_period_compute(&sc, &o, p, err), BAC_OK);
    return BAC_OK;
}

static bac_api_period *period_ok(const char *params, const double *v, int rows, int cols)
{
    char msg[512];
    bac_api_period *h = NULL;
    int st = bac_api_period_new(params, v, rows, cols, &h, msg, sizeof msg);
    if (st)
        print_error("bac_api_period_new(\"%s\"): %d %s\n", params, st, msg);
    assert_int_equal(st, BAC_OK);
    assert_non_null(h);
    return h;
}

/* The array and the file give the same summary and series, to the bit:
 * uniform rows (trigonometric interpolation) in T and L_r, non-uniform
 * rows (the periodic spline) in seconds and h. N comes from the columns. */
static void test_array_is_the_file(void **state)
{
    (void)state;
    const struct {
        int uniform;
        double period_s, lscale;
        const char *params;
    } cases[] = {
        {1, 0.0, 1.0, "quality=preview,threads=1"},
        {0, 20.0, 8.7, "nrods=6,quality=preview,threads=1,period=20,sliding_units=h"},
    };
    for (int c = 0; c < 2; c++) {
        const int rows = 12;
        double *v = gait_rows(rows, cases[c].uniform, cases[c].period_s > 0 ? cases[c].period_s : 1,
                              cases[c].lscale);
        char path[] = "/tmp/bac_api_slidingXXXXXX";
        temp_path(path);
        write_rows(path, v, rows + 1, SL_N);
        bac_period p;
        bac_sliding_data *tab;
        bac_err err;
        assert_int_equal(period_from_file(path, cases[c].period_s, cases[c].lscale != 1.0, &p,
                                          &tab, &err),
                         BAC_OK);
        unlink(path);
        bac_provenance prov = {.command = "file"};
        char *fs = bac_summary_json(&p, &prov);
        size_t len;
        char *ft = bac_timeseries_csv(&p, &len);
        char *ff = bac_forces_csv(&p, &len);

        bac_api_period *h = period_ok(cases[c].params, v, rows + 1, SL_N);
        char *s, *t, *f, msg[256];
        assert_int_equal(bac_api_period_texts(h, &s, &t, &f, msg, sizeof msg), BAC_OK);
        assert_string_equal(t, ft);
        assert_string_equal(f, ff);
        char *a = without(s, VARY, 2), *b = without(fs, VARY, 2);
        assert_string_equal(a, b);
        assert_non_null(strstr(s, "\"sliding_law\": \"table\""));
        assert_non_null(strstr(s, "--sliding 'ARRAY(13x6)'"));
        free(a);
        free(b);
        bac_api_free(s);
        bac_api_free(t);
        bac_api_free(f);
        bac_api_period_free(h);
        free(fs);
        free(ft);
        free(ff);
        bac_period_free(&p);
        bac_sliding_data_release(tab);
        free(v);
    }
    bac_api_period_free(NULL);
}

/* A bad array gets the message of the same rows in a file, the row named
 * as sliding data[j] (j from 0) instead of FILE:LINE (line j + 2). */
static void test_bad_arrays(void **state)
{
    (void)state;
    enum { ROWS = 8 };
    for (int c = 0; c < 5; c++) {
        double *v = gait_rows(ROWS, 1, 1.0, 1.0);
        int rows = ROWS + 1;
        if (c == 0)
            v[2 * SL_N] = v[1 * SL_N]; /* t does not increase at row 2 */
        else if (c == 1)
            v[3 * SL_N + 2] = -1.2; /* |L2| >= L_r at row 3 */
        else if (c == 2)
            v[ROWS * SL_N + 1] += 0.05; /* the closing row is not the first */
        else if (c == 3) {
            rows = 4; /* 3 rows and a closing row at t = 1 */
            for (int n = 0; n < SL_N; n++)
                v[3 * SL_N + n] = n ? v[n] : 1.0;
        } else
            for (int j = 0; j < rows; j++) /* no sliding */
                for (int n = 1; n < SL_N; n++)
                    v[j * SL_N + n] = 0.0;
        char path[] = "/tmp/bac_api_badXXXXXX";
        temp_path(path);
        write_rows(path, v, rows, SL_N);
        bac_sliding_data *tab = NULL;
        bac_err err;
        assert_int_equal(period_from_file(path, 0.0, 0, NULL, &tab, &err), BAC_EINPUT);
        unlink(path);
        char msg[512];
        bac_api_period *h = (bac_api_period *)1;
        int st = bac_api_period_new("quality=preview", v, rows, SL_N, &h, msg, sizeof msg);
        assert_int_equal(st, BAC_EINPUT);
        assert_null(h);
        /* FILE:LINE: what  /  sliding data[j]: what  (or FILE: / sliding data:) */
        const char *fw = strstr(err.msg + strlen(path), ": "), *aw = strstr(msg, ": ");
        assert_non_null(fw);
        assert_non_null(aw);
        if (strcmp(fw, aw))
            print_error("case %d: file '%s', array '%s'\n", c, err.msg, msg);
        assert_string_equal(fw, aw);
        int line = 0, j = -1;
        const char *at = err.msg + strlen(path); /* ":LINE: " or ": " */
        if (at[1] != ' ' && sscanf(at, ":%d:", &line) == 1) {
            assert_int_equal(sscanf(msg, "sliding data[%d]:", &j), 1);
            assert_int_equal(j, line - 2);
        } else {
            assert_int_equal(strncmp(msg, "sliding data: ", 14), 0);
        }
        free(v);
    }
    /* what only an array can get wrong, and the data's keys without data */
    double *v = gait_rows(ROWS, 1, 1.0, 1.0);
    v[2 * SL_N + 3] = NAN;
    const struct {
        const double *v;
        int rows, cols;
        const char *params, *words;
    } bad[] = {
        {v, ROWS + 1, SL_N, "", "sliding data[2, 3]: nan is not a finite number"},
        {v, ROWS + 1, 1, "", "sliding data: 1 columns, need t,L1,...,L{N-1}"},
        {v, 0, SL_N, "", "sliding data: no rows"},
        {v + SL_N, ROWS, SL_N, "nrods=8",
         "nrods 8, but the sliding data have 6 columns (t,L1,...,L5: nrods 6)"},
        {NULL, 0, 0, "period=20", "period and sliding_units describe sliding data"},
        {NULL, 0, 0, "sliding_units=cm", "sliding-units must be one of L_r|h, got 'cm'"},
        {NULL, 0, 0, "period=-1", "period must be > 0 (seconds), got -1"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char msg[512];
        bac_api_period *h = (bac_api_period *)1;
        int st = bac_api_period_new(bad[i].params, bad[i].v, bad[i].rows, bad[i].cols, &h, msg,
                                    sizeof msg);
        if (st != BAC_EINPUT || !strstr(msg, bad[i].words))
            print_error("case %zu: %d '%s', want '%s'\n", i, st, msg, bad[i].words);
        assert_int_equal(st, BAC_EINPUT);
        assert_non_null(strstr(msg, bad[i].words));
        assert_null(h);
    }
    free(v);
}

/* forces.csv: the period's bac_forces_csv, which run --out writes; none
 * for the flagellum (no rods). */
static void test_forces(void **state)
{
    (void)state;
    bac_api_period *h = period_ok("nrods=6,quality=preview,threads=1,nlambda=0.6", NULL, 0, 0);
    char *f, *s, msg[256];
    assert_int_equal(bac_api_period_texts(h, NULL, NULL, &f, msg, sizeof msg), BAC_OK);
    bac_api_period_free(h);
    bac_scene sc;
    bac_scene_defaults(&sc);
    bac_err err;
    const char *kv[][2] = {{"nrods", "6"}, {"quality", "preview"}, {"nlambda", "0.6"}};
    for (int i = 0; i < 3; i++)
        assert_int_equal(bac_scene_set(&sc, bac_param_find(kv[i][0]), kv[i][1], &err), BAC_OK);
    bac_period_opts o;
    bac_period_opts_default(&o);
    o.threads = 1;
    bac_period p;
    assert_int_equal(bac_period_compute(&sc, &o, &p, &err), BAC_OK);
    size_t len;
    char *want = bac_forces_csv(&p, &len);
    assert_string_equal(f, want);
    assert_int_equal(strncmp(f, "t,interface,S_x,S_z,M\n", 22), 0);
    free(want);
    bac_api_free(f);
    bac_period_free(&p);

    h = period_ok("body=flagellum,nrods=6,quality=preview,threads=1", NULL, 0, 0);
    f = (char *)1;
    assert_int_equal(bac_api_period_texts(h, &s, NULL, &f, msg, sizeof msg), BAC_OK);
    assert_non_null(s);
    assert_null(f);
    double x[3] = {0.5, 0, 0}, u[3];
    assert_int_equal(bac_api_flow(h, 0.3, 1, x, u, msg, sizeof msg), BAC_EINPUT);
    bac_api_free(s);
    bac_api_period_free(h);
}

/* The instant t of the scene of params as render makes it: its own period
 * and bac_instant_at. */
static void instant_of(const char *const kv[][2], int n, double t, bac_instant *in,
                       bac_period *p)
{
    bac_scene sc;
    bac_scene_defaults(&sc);
    bac_err err;
    for (int i = 0; i < n; i++)
        assert_int_equal(bac_scene_set(&sc, bac_param_find(kv[i][0]), kv[i][1], &err), BAC_OK);
    assert_int_equal(bac_scene_layout(&sc, NULL, &err), BAC_OK);
    bac_period_opts o;
    bac_period_opts_default(&o);
    o.threads = 1;
    assert_int_equal(bac_period_compute(&sc, &o, p, &err), BAC_OK);
    assert_int_equal(bac_instant_at(&p->scene, p, t, in, &err), BAC_OK);
}

static void flow_ok(const bac_api_period *h, double t, size_t n, const double *x, double *u)
{
    char msg[256];
    int st = bac_api_flow(h, t, n, x, u, msg, sizeof msg);
    if (st)
        print_error("bac_api_flow: %d %s\n", st, msg);
    assert_int_equal(st, BAC_OK);
}

/* At the nodes of render's field (bac_field_compute on the same instant)
 * the flow is the field's, to the float the field stores; u_y = 0 in the
 * mid-plane of the planar colony. */
static void test_flow_is_renders_field(void **state)
{
    (void)state;
    const char *kv[][2] = {{"nrods", "6"}, {"quality", "preview"}, {"nlambda", "0.6"}};
    bac_api_period *h = period_ok("nrods=6,quality=preview,threads=1,nlambda=0.6", NULL, 0, 0);
    for (int k = 0; k < 2; k++) {
        const double t = k ? 2.3 : 0.3; /* a later period: the colony has moved */
        bac_instant in;
        bac_period p;
        instant_of(kv, 3, t, &in, &p);
        bac_field f;
        bac_err err;
        assert_int_equal(bac_field_new(&f, 24, 14, in.com_x - 1.2, in.com_x + 1.2,
                                       in.com_z - 0.7, in.com_z + 0.7, &err),
                         BAC_OK);
        bac_field_compute(&f, in.kernel, (size_t)in.nblobs, in.pos, in.lambda, in.blob_radius,
                          1.0);
        const size_t m = (size_t)f.nx * f.nz;
        double *x = malloc(6 * m * sizeof *x), *u = x + 3 * m;
        for (size_t q = 0; q < m; q++) {
            x[3 * q] = f.x0 + (double)(q % f.nx) * f.dx;
            x[3 * q + 1] = 0.0;
            x[3 * q + 2] = f.z0 + (double)(q / f.nx) * f.dz;
        }
        flow_ok(h, t, m, x, u);
        float peak = 0.0f;
        for (size_t q = 0; q < m; q++) {
            assert_true((float)u[3 * q] == f.ux[q]);
            assert_true((float)u[3 * q + 2] == f.uz[q]);
            assert_true(u[3 * q + 1] == 0.0);
            peak = fmaxf(peak, f.speed[q]);
        }
        assert_true(peak > 0.1f); /* a flow, not a still fluid */
        free(x);
        bac_field_free(&f);
        bac_instant_free(&in);
        bac_period_free(&p);
    }
    char msg[256];
    double x[3] = {0, 0, 0}, u[3];
    assert_int_equal(bac_api_flow(h, -0.1, 1, x, u, msg, sizeof msg), BAC_EINPUT);
    assert_non_null(strstr(msg, "t must be"));
    x[1] = NAN;
    assert_int_equal(bac_api_flow(h, 0.1, 1, x, u, msg, sizeof msg), BAC_EINPUT);
    assert_non_null(strstr(msg, "point 0"));
    bac_api_period_free(h);
}

/* Far from the free colony: no net force on the fluid, so the flow is the
 * force dipole u_i = -d_k G_ij(x - c) D_jk of the blob forces' first
 * moment D_jk = sum_b lambda_bj (r_b - c)_k (G the Stokeslet, mu = 1, c
 * the blobs' centroid), to O(size / R), and decays as 1/R^2. */
static void test_flow_far_field_is_a_dipole(void **state)
{
    (void)state;
    const char *kv[][2] = {{"nrods", "6"}, {"quality", "preview"}, {"nlambda", "0.6"}};
    bac_api_period *h = period_ok("nrods=6,quality=preview,threads=1,nlambda=0.6", NULL, 0, 0);
    const double t = 0.3;
    bac_instant in;
    bac_period p;
    instant_of(kv, 3, t, &in, &p);
    double c[3] = {0, 0, 0}, F[3] = {0, 0, 0}, D[3][3] = {{0}}, fsum = 0.0;
    for (int b = 0; b < in.nblobs; b++)
        for (int i = 0; i < 3; i++)
            c[i] += in.pos[3 * b + i] / in.nblobs;
    for (int b = 0; b < in.nblobs; b++)
        for (int j = 0; j < 3; j++) {
            F[j] += in.lambda[3 * b + j];
            fsum += fabs(in.lambda[3 * b + j]);
            for (int k = 0; k < 3; k++)
                D[j][k] += in.lambda[3 * b + j] * (in.pos[3 * b + k] - c[k]);
        }
    double fnet = sqrt(F[0] * F[0] + F[1] * F[1] + F[2] * F[2]) / fsum;
    print_message("net force / sum |lambda| = %.3g\n", fnet);
    assert_true(fnet < 1e-12); /* measured 4.5e-17 */
    const double dirs[2][3] = {{0.819152, 0, 0.573576}, {0.3, 0.8, 0.519615}};
    const double R[4] = {10, 100, 1000, 10000};
    for (int d = 0; d < 2; d++) {
        double e[3], en = 0;
        for (int i = 0; i < 3; i++)
            en += dirs[d][i] * dirs[d][i];
        for (int i = 0; i < 3; i++)
            e[i] = dirs[d][i] / sqrt(en);
        double speed[4], relerr[4];
        for (int r = 0; r < 4; r++) {
            double x[3], u[3], ud[3] = {0, 0, 0}, X[3];
            for (int i = 0; i < 3; i++) {
                X[i] = R[r] * e[i];
                x[i] = c[i] + X[i];
            }
            flow_ok(h, t, 1, x, u);
            /* d_k G_ij(X) = (-delta_ij X_k + delta_ik X_j + delta_jk X_i) / R^3
             *               - 3 X_i X_j X_k / R^5, over 8 pi */
            double R3 = pow(R[r], 3), R5 = pow(R[r], 5);
            for (int i = 0; i < 3; i++)
                for (int j = 0; j < 3; j++)
                    for (int k = 0; k < 3; k++) {
                        double dG = ((i == j) * -X[k] + (i == k) * X[j] + (j == k) * X[i]) / R3 -
                                    3 * X[i] * X[j] * X[k] / R5;
                        ud[i] -= dG * D[j][k] / (8 * M_PI);
                    }
            double du = 0, n2 = 0, nd = 0;
            for (int i = 0; i < 3; i++) {
                du += (u[i] - ud[i]) * (u[i] - ud[i]);
                n2 += u[i] * u[i];
                nd += ud[i] * ud[i];
            }
            speed[r] = sqrt(n2);
            relerr[r] = sqrt(du / nd);
            print_message("dir %d R %6.0f L_c: |u| %.6e L_c/T, |u - dipole| / |dipole| %.3e\n", d,
                          R[r], speed[r], relerr[r]);
        }
        /* measured (2026-12-21): relative error 0.50 / R and 0.85 / R in the
         * two directions for R = 100..10000 L_c, and the slope within 0.0023
         * of -2 from R = 100 on (a Stokeslet's would be -1) */
        for (int r = 1; r < 4; r++) {
            double slope = log(speed[r] / speed[r - 1]) / log(R[r] / R[r - 1]);
            print_message("dir %d slope d log|u| / d log R over [%g, %g]: %.6f\n", d, R[r - 1],
                          R[r], slope);
            assert_true(relerr[r] <= 1.5 / R[r]);
            if (r >= 2)
                ASSERT_ABS(slope, -2.0, 0.005);
        }
    }
    bac_instant_free(&in);
    bac_period_free(&p);
    bac_api_period_free(h);
}

/* Above the wall (the anchored colony): the fluid does not slip on the
 * plane z = 0, and no point below it is fluid. */
static void test_flow_no_slip_at_the_wall(void **state)
{
    (void)state;
    bac_api_period *h = period_ok("nrods=4,wall,quality=preview,threads=1", NULL, 0, 0);
    enum { NX = 41 };
    double x[3 * 2 * NX], u[3 * 2 * NX];
    double wall = 0.0, above = 0.0;
    for (int k = 0; k < 2; k++) {
        for (int i = 0; i < NX; i++) {
            double *p = x + 3 * (k * NX + i);
            p[0] = -2.0 + 4.0 * i / (NX - 1);
            p[1] = k ? 0.0 : 0.2;
            p[2] = k ? 0.5 : 0.0;
        }
    }
    flow_ok(h, 0.3, 2 * NX, x, u);
    for (int q = 0; q < 2 * NX; q++) {
        double s = sqrt(u[3 * q] * u[3 * q] + u[3 * q + 1] * u[3 * q + 1] +
                        u[3 * q + 2] * u[3 * q + 2]);
        if (q < NX)
            wall = fmax(wall, s);
        else
            above = fmax(above, s);
    }
    print_message("wall: max |u| on z = 0 %.3e, at z = 0.5 %.3e L_c/T\n", wall, above);
    assert_true(above > 1e-3);
    assert_true(wall <= 1e-13 * above); /* measured 1.1e-16 of it */
    char msg[256];
    double b[3] = {0.1, 0, -0.01}, ub[3];
    assert_int_equal(bac_api_flow(h, 0.3, 1, b, ub, msg, sizeof msg), BAC_EINPUT);
    assert_non_null(strstr(msg, "below the wall"));
    bac_api_period_free(h);
}

/* Issue 22, item 2: a result is one row of the quantity table. P_cell,
 * the mean power a cell spends (P_swim / N), was added as that one row
 * (src/period/quantity.c) and nothing else: summary.json has it after
 * P_pull, the SI object as P_cell_W, and a body without cells (the
 * flagellum) has null. */
static void test_result_is_one_row(void **state)
{
    (void)state;
    const char *bodies[2] = {"colony", "flagellum"};
    for (int b = 0; b < 2; b++) {
        bac_scene s;
        bac_scene_defaults(&s);
        s.quality = BAC_QUALITY_PREVIEW;
        s.nrods = 6;
        bac_err err;
        assert_int_equal(bac_scene_set(&s, bac_param_find("body"), bodies[b], &err), BAC_OK);
        assert_int_equal(bac_scene_layout(&s, NULL, &err), BAC_OK);
        bac_period p;
        assert_int_equal(bac_period_compute(&s, NULL, &p, &err), BAC_OK);
        bac_units u = {.mu = 1e-3, .h = 6e-6, .period = 20};
        char *js = bac_summary_json_si(&p, NULL, &u);
        assert_non_null(js);
        const char *pull = strstr(js, "\"P_pull\":"), *cell = strstr(js, "\"P_cell\":");
        assert_non_null(cell);
        assert_true(pull && pull < cell);
        const char *si = strstr(js, "\"P_cell_W\":");
        assert_non_null(si);
        if (b == 0) {
            ASSERT_REL(strtod(cell + 9, NULL), p.P_swim / 6, 1e-15);
            const char *sw = strstr(js, "\"P_swim_W\":");
            assert_non_null(sw);
            ASSERT_REL(strtod(si + 11, NULL), strtod(sw + 11, NULL) / 6, 1e-15);
        } else {
            assert_true(strncmp(cell + 9, " null", 5) == 0);
            assert_true(strncmp(si + 11, " null", 5) == 0);
        }
        free(js);
        bac_period_free(&p);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_result_is_one_row),
        cmocka_unit_test(test_forms_agree_with_the_library),
        cmocka_unit_test(test_pairs),
        cmocka_unit_test(test_bad_input),
        cmocka_unit_test(test_params_and_version),
        cmocka_unit_test(test_array_is_the_file),
        cmocka_unit_test(test_bad_arrays),
        cmocka_unit_test(test_forces),
        cmocka_unit_test(test_flow_is_renders_field),
        cmocka_unit_test(test_flow_far_field_is_a_dipole),
        cmocka_unit_test(test_flow_no_slip_at_the_wall),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
