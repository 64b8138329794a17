/*
 * test_scene.c: the scene parameter table, strict value parsing, the
 * provisional blob layout rule and INI scene files (src/model/scene.c,
 * src/io/scene_file.c).
 *
 * What is tested: every out-of-range or malformed value is refused with
 * BAC_EINPUT and a message that names the parameter and the value, and
 * leaves the scene untouched; good values parse; '_' stands for '-'; the
 * defaults are the table's; the layout rule (aspect 8.7 -> a = 0.5 h,
 * n_b = 17, s = 8.7/17 h) and the fit check ((n_b - 1) s <= L_r); scene-file
 * errors name file, line and key, and the first error in line order wins.
 *
 * Data: tests/data/scene_good.ini (hand-written). The data folder is found
 * from this file's path (__FILE__), or from $BAC_TEST_DATA if set. Other
 * files are written to mkstemp() temporaries and removed.
 */
#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L
#endif

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/bac_err.h"
#include "test_util.h"
#include "io/scene_file.h"
#include "model/body.h"
#include "model/kinds.h"
#include "model/scene.h"
#include "kinds/sliding_table.h"

/* Fail with both strings shown when needle is not in hay. */
#define assert_contains(hay, needle)                                          \
    do {                                                                      \
        if (strstr((hay), (needle)) == NULL)                                  \
            fail_msg("expected \"%s\" in message \"%s\"", (needle), (hay));   \
    } while (0)

/* cmocka 1.1.5 has only a float comparison: compare doubles ourselves. */
#define assert_close(a, b, tol)                                               \
    do {                                                                      \
        double a_ = (a), b_ = (b);                                            \
        if (!(fabs(a_ - b_) <= (tol)))                                        \
            fail_msg("%s = %.17g, want %.17g", #a, a_, b_);                   \
    } while (0)

static const bac_param *param(const char *name)
{
    const bac_param *p = bac_param_find(name);
    if (p == NULL)
        fail_msg("parameter %s not in the table", name);
    return p;
}

/* ---- the table and the defaults ---- */

static void test_table_order_and_defaults(void **state)
{
    (void)state;
    static const char *names[] = {"nrods",   "aspect",        "nlambda",
                                  "amplitude", "samples",     "blobs-per-rod",
                                  "blob-radius", "blob-spacing", "rod-model",
                                  "ring-blobs", "quality", "body", "wave-angle", "sphere-radius",
                                  "sliding-law", "waveform", "wall", "wall-gap"};
    static const char *units[] = {"1", "1", "1", "L_r", "1", "1", "h", "h", "1", "1", "1",
                                  "1", "deg", "h", "1", "1", "1", "h"};
    static const char *metavars[] = {"N", "P", "X", "ALPHA", "K", "n", "a", "s",
                                     "line|rings", "m", "preview|standard|fine",
                                     NULL /* body: the registry's */, "PSI", "R",
                                     NULL /* sliding-law: the registry's */, "k:c:p,...",
                                     "off|on", "G"};
    size_t n = 0;
    const bac_param *t = bac_params(&n);
    assert_int_equal(n, 18);
    for (size_t i = 0; i < n; i++) {
        assert_string_equal(t[i].name, names[i]);
        assert_string_equal(t[i].unit, units[i]);
        assert_string_equal(t[i].metavar, metavars[i] ? metavars[i] : t[i].choices);
        assert_non_null(t[i].help);
        assert_true(bac_param_find(names[i]) == &t[i]);
    }
    assert_int_equal(t[0].type, BAC_PARAM_INT);
    assert_int_equal(t[4].type, BAC_PARAM_INT);
    assert_int_equal(t[5].type, BAC_PARAM_INT);
    assert_int_equal(t[1].type, BAC_PARAM_DOUBLE);
    assert_true(t[1].min_open && !t[1].max_open);
    assert_true(!t[3].min_open && t[3].max_open);
    assert_true(t[6].min_open && t[7].min_open);
    assert_true(t[5].auto_allowed && t[6].auto_allowed && t[7].auto_allowed);
    assert_false(t[0].auto_allowed);
    assert_string_equal(t[8].choices, "line|rings");
    assert_string_equal(t[11].choices, bac_body_words());
    assert_true(t[12].type == BAC_PARAM_DOUBLE && t[12].min_open && t[12].max_open);
    /* the words of body and sliding-law are the registries' (kinds.h) */
    assert_string_equal(t[14].choices, bac_sliding_words());
    /* the largest index is the number of words less one */
    for (int k = 0; k < 2; k++) {
        const char *w = t[k ? 14 : 11].choices;
        int bars = 0;
        for (; *w; w++)
            bars += *w == '|';
        assert_true(t[k ? 14 : 11].max == bars && bars >= 1);
    }
    /* wall: a flag whose bare form is on; both added later, so quiet */
    assert_string_equal(t[16].bare, "on");
    assert_true(t[16].quiet && t[17].quiet && !t[0].quiet);
    {
        bac_scene w;
        bac_err e;
        bac_scene_defaults(&w);
        assert_int_equal(w.wall, 0);
        assert_int_equal(bac_scene_set(&w, &t[16], NULL, &e), BAC_OK);
        assert_int_equal(w.wall, 1);
        assert_int_equal(bac_scene_set(&w, &t[16], "off", &e), BAC_OK);
        assert_int_equal(w.wall, 0);
        /* a gap without the wall, and the flagellum above a wall, are refused */
        bac_scene_put(&w, "wall-gap", 0.5);
        assert_int_equal(bac_scene_layout(&w, NULL, &e), BAC_EINPUT);
        assert_non_null(strstr(e.msg, "only with the wall"));
        bac_scene_put(&w, "wall-gap", 0.0);
        w.wall = 1;
        assert_int_equal(bac_scene_set(&w, bac_param_find("body"), "flagellum", &e), BAC_OK);
        assert_int_equal(bac_scene_layout(&w, NULL, &e), BAC_EINPUT);
        assert_non_null(strstr(e.msg, "cannot be anchored"));
    }

    /* A word parameter stores the index of its word. */
    {
        bac_scene w;
        bac_err e;
        bac_scene_defaults(&w);
        assert_int_equal(bac_rods_of(&w)->rod_model, BAC_ROD_LINE);
        assert_int_equal(bac_scene_set(&w, &t[8], " rings ", &e), BAC_OK);
        assert_int_equal(bac_rods_of(&w)->rod_model, BAC_ROD_RINGS);
        assert_int_equal(bac_scene_set(&w, &t[8], "ring", &e), BAC_EINPUT);
        assert_non_null(strstr(e.msg, "rod-model must be one of line|rings, got 'ring'"));
        assert_int_equal(bac_scene_set(&w, &t[9], "2", &e), BAC_EINPUT);
    }

    bac_scene s;
    bac_scene_defaults(&s);
    assert_int_equal(s.nrods, 16);
    assert_true(bac_rods_of(&s)->aspect == 8.7);
    assert_true(s.nlambda == 0.2);
    assert_true(bac_sliding_of(&s)->amplitude == 0.84);
    assert_int_equal(s.samples, 0); /* auto */
    assert_int_equal(s.blobs_per_rod, 0);
    assert_true(s.blob_radius == 0);
    assert_true(s.blob_spacing == 0);
    assert_string_equal(bac_scene_body_kind(&s)->name, "colony");
    assert_true(bac_scene_value(&s, bac_param_find("wave-angle")) == 45.0);

    /* The defaults pass the whole-scene check. */
    bac_err err;
    assert_int_equal(bac_scene_layout(&s, NULL, &err), BAC_OK);
}

static void test_find_accepts_underscores(void **state)
{
    (void)state;
    assert_true(bac_param_find("blobs_per_rod") ==
                bac_param_find("blobs-per-rod"));
    assert_true(bac_param_find("blob_radius") == param("blob-radius"));
    assert_true(bac_param_find("blob_spacing") == param("blob-spacing"));
    assert_true(bac_param_find("blobs-per_rod") == param("blobs-per-rod"));
    assert_null(bac_param_find("nrod"));
    assert_null(bac_param_find("nrodss"));
    assert_null(bac_param_find(""));
    assert_null(bac_param_find("NRODS"));
    assert_null(bac_param_find(NULL));
}

/* ---- bac_scene_set: refusals ---- */

typedef struct {
    const char *name, *text;
    const char *want; /* a substring of the message beyond name and text */
} bad_case;

static const bad_case bad_cases[] = {
    {"nrods", "1", "nrods must be >= 2, got 1"},
    {"nrods", "0", "nrods must be >= 2, got 0"},
    {"nrods", "-5", "nrods must be >= 2, got -5"},
    {"nrods", "1001", "nrods must be <= 1000, got 1001"},
    {"nrods", "3.5", "nrods: not an integer: '3.5'"},
    {"nrods", "1e3", "nrods: not an integer: '1e3'"},
    {"nrods", "16x", "nrods: not an integer: '16x'"},
    {"nrods", "abc", "nrods: not an integer: 'abc'"},
    {"nrods", "", "nrods: not an integer: ''"},
    {"nrods", "   ", "nrods: not an integer"},
    {"nrods", "99999999999", "nrods: integer out of range: '99999999999'"},
    {"nrods", "99999999999999999999999", "integer out of range"},
    {"aspect", "0", "aspect must be > 0, got 0"},
    {"aspect", "-1", "aspect must be > 0, got -1"},
    {"aspect", "1000.5", "aspect must be <= 1000, got 1000.5"},
    {"aspect", "nan", "aspect: not a finite number: 'nan'"},
    {"aspect", "inf", "aspect: not a finite number: 'inf'"},
    {"aspect", "1e999", "aspect: not a finite number: '1e999'"},
    {"aspect", "", "aspect: not a number: ''"},
    {"aspect", "8.7.1", "aspect: not a number: '8.7.1'"},
    {"aspect", "8,7", "aspect: not a number: '8,7'"},
    {"nlambda", "abc", "nlambda: not a number: 'abc'"},
    {"nlambda", "101", "nlambda must be <= 100, got 101"},
    {"nlambda", "-100.5", "nlambda must be >= -100, got -100.5"},
    {"amplitude", "1.5",
     "amplitude must be < 1 (neighbours would no longer overlap), got 1.5"},
    {"amplitude", "1", "amplitude must be < 1"},
    {"amplitude", "-0.1", "amplitude must be >= 0, got -0.1"},
    {"samples", "1", "samples must be >= 2, got 1"},
    {"samples", "20001", "samples must be <= 20000, got 20001"},
    {"samples", "32.0", "samples: not an integer: '32.0'"},
    {"blobs-per-rod", "-3", "blobs-per-rod must be >= 1, got -3"},
    {"blobs-per-rod", "10001", "blobs-per-rod must be <= 10000, got 10001"},
    {"blobs-per-rod", "2.5", "blobs-per-rod: not an integer: '2.5'"},
    {"blobs-per-rod", "autox", "blobs-per-rod: not an integer: 'autox'"},
    {"blob-radius", "-1", "blob-radius must be > 0, got -1"},
    {"blob-radius", "100.5", "blob-radius must be <= 100, got 100.5"},
    {"blob-radius", "1e-400", "blob-radius: number out of range: '1e-400'"},
    {"blob-spacing", "-0.1", "blob-spacing must be > 0, got -0.1"},
    {"blob-spacing", "x", "blob-spacing: not a number: 'x'"},
};

static void test_set_rejects_bad_values(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof bad_cases / sizeof bad_cases[0]; i++) {
        const bad_case *c = &bad_cases[i];
        bac_scene s, before;
        bac_err err;
        bac_scene_defaults(&s);
        before = s;
        strcpy(err.msg, "untouched");
        bac_status st = bac_scene_set(&s, param(c->name), c->text, &err);
        if (st != BAC_EINPUT)
            fail_msg("%s = '%s': status %d, want BAC_EINPUT", c->name, c->text,
                     (int)st);
        assert_contains(err.msg, c->name);
        if (c->text[0] != '\0' && c->text[0] != ' ')
            assert_contains(err.msg, c->text);
        assert_contains(err.msg, c->want);
        /* No prefix and no newline: the caller adds context. */
        assert_null(strchr(err.msg, '\n'));
        assert_null(strstr(err.msg, "error"));
        /* A refused value is not stored. */
        assert_memory_equal(&s, &before, sizeof s);
    }
}

static void test_set_null_err_is_allowed(void **state)
{
    (void)state;
    bac_scene s;
    bac_scene_defaults(&s);
    assert_int_equal(bac_scene_set(&s, param("nrods"), "1", NULL), BAC_EINPUT);
    assert_int_equal(bac_scene_set(&s, param("nrods"), NULL, NULL),
                     BAC_EINPUT);
    assert_int_equal(s.nrods, 16);
}

/* ---- bac_scene_set: good values ---- */

static void test_set_accepts_good_values(void **state)
{
    (void)state;
    bac_scene s;
    bac_err err;
    bac_scene_defaults(&s);

    assert_int_equal(bac_scene_set(&s, param("nrods"), " 4 ", &err), BAC_OK);
    assert_int_equal(s.nrods, 4);
    assert_int_equal(bac_scene_set(&s, param("nrods"), "+1000", &err), BAC_OK);
    assert_int_equal(s.nrods, 1000);
    assert_int_equal(bac_scene_set(&s, param("nrods"), "2", &err), BAC_OK);
    assert_int_equal(s.nrods, 2);
    assert_int_equal(bac_scene_set(&s, param("aspect"), "6.075", &err),
                     BAC_OK);
    assert_true(bac_rods_of(&s)->aspect == 6.075);
    assert_int_equal(bac_scene_set(&s, param("aspect"), "1000", &err), BAC_OK);
    assert_true(bac_rods_of(&s)->aspect == 1000);
    assert_int_equal(bac_scene_set(&s, param("aspect"), "1e-3\t", &err),
                     BAC_OK);
    assert_true(bac_rods_of(&s)->aspect == 1e-3);
    assert_int_equal(bac_scene_set(&s, param("nlambda"), "-2.5", &err),
                     BAC_OK);
    assert_true(s.nlambda == -2.5);
    assert_int_equal(bac_scene_set(&s, param("nlambda"), "-100", &err),
                     BAC_OK);
    assert_true(s.nlambda == -100);
    assert_int_equal(bac_scene_set(&s, param("amplitude"), "0", &err),
                     BAC_OK);
    assert_true(bac_sliding_of(&s)->amplitude == 0);
    assert_int_equal(bac_scene_set(&s, param("amplitude"), "0.999", &err),
                     BAC_OK);
    assert_true(bac_sliding_of(&s)->amplitude == 0.999);
    assert_int_equal(bac_scene_set(&s, param("samples"), "2", &err), BAC_OK);
    assert_int_equal(s.samples, 2);
    assert_int_equal(bac_scene_set(&s, param("samples"), "20000", &err),
                     BAC_OK);
    assert_int_equal(s.samples, 20000);
    assert_int_equal(bac_scene_set(&s, param("blobs_per_rod"), "14", &err),
                     BAC_OK);
    assert_int_equal(s.blobs_per_rod, 14);
    assert_int_equal(bac_scene_set(&s, param("blob-radius"), "0.5", &err),
                     BAC_OK);
    assert_true(s.blob_radius == 0.5);
    assert_int_equal(bac_scene_set(&s, param("blob-spacing"), "0.405", &err),
                     BAC_OK);
    assert_true(s.blob_spacing == 0.405);

    /* "auto" puts a layout parameter back to automatic; 0 is out of range. */
    assert_int_equal(bac_scene_set(&s, param("blobs-per-rod"), " auto ", &err),
                     BAC_OK);
    assert_int_equal(s.blobs_per_rod, 0);
    assert_int_equal(bac_scene_set(&s, param("blob-radius"), "auto", &err),
                     BAC_OK);
    assert_true(s.blob_radius == 0);
    assert_int_equal(bac_scene_set(&s, param("blob-spacing"), "0", &err),
                     BAC_EINPUT);
    assert_contains(err.msg, "blob-spacing must be > 0, got 0");
    assert_int_equal(bac_scene_set(&s, param("blob-spacing"), "auto", &err),
                     BAC_OK);
    assert_true(s.blob_spacing == 0);
    /* ... but "auto" is not a value of the other parameters. */
    assert_int_equal(bac_scene_set(&s, param("nrods"), "auto", &err),
                     BAC_EINPUT);
    assert_contains(err.msg, "nrods: not an integer: 'auto'");
}

static void test_parsers_directly(void **state)
{
    (void)state;
    bac_err err;
    double d = 0;
    int i = 0;
    /* Offending text is shown escaped and cut, always on one line. */
    assert_int_equal(bac_parse_double("1\n2\t\x01", "w", &d, &err),
                     BAC_EINPUT);
    assert_contains(err.msg, "w: not a number: '1\\n2\\t\\x01'");
    char longtext[200];
    memset(longtext, 'x', sizeof longtext - 1);
    longtext[sizeof longtext - 1] = '\0';
    assert_int_equal(bac_parse_int(longtext, "k", &i, &err), BAC_EINPUT);
    assert_contains(err.msg, "xxx...'");
    assert_true(strlen(err.msg) < 100);
    assert_int_equal(bac_parse_double(" -0.25 ", "x", &d, &err), BAC_OK);
    assert_true(d == -0.25);
    assert_int_equal(bac_parse_double("1.5e3", "x", &d, &err), BAC_OK);
    assert_true(d == 1500);
    assert_int_equal(bac_parse_double("-inf", "width", &d, &err), BAC_EINPUT);
    assert_contains(err.msg, "width: not a finite number: '-inf'");
    assert_int_equal(bac_parse_double("1 2", "width", &d, &err), BAC_EINPUT);
    assert_contains(err.msg, "width: not a number: '1 2'");
    assert_true(d == 1500);

    assert_int_equal(bac_parse_int(" -7\n", "k", &i, &err), BAC_OK);
    assert_int_equal(i, -7);
    assert_int_equal(bac_parse_int("2147483647", "k", &i, &err), BAC_OK);
    assert_int_equal(i, 2147483647);
    assert_int_equal(bac_parse_int("2147483648", "k", &i, &err), BAC_EINPUT);
    assert_contains(err.msg, "k: integer out of range: '2147483648'");
    assert_int_equal(bac_parse_int("0x10", "k", &i, &err), BAC_EINPUT);
    assert_contains(err.msg, "k: not an integer: '0x10'");
    assert_int_equal(i, 2147483647);
}

/* A decimal-comma locale must not change how "0.84" reads. */
static void test_parse_double_ignores_locale(void **state)
{
    (void)state;
    static const char *locales[] = {"de_DE.UTF-8", "fr_FR.UTF-8", "de_DE",
                                    "C.UTF-8"};
    const char *got = NULL;
    for (size_t k = 0; k < 4 && got == NULL; k++)
        got = setlocale(LC_NUMERIC, locales[k]);
    if (got == NULL)
        skip();
    double d = 0;
    bac_err err;
    assert_int_equal(bac_parse_double("0.84", "amplitude", &d, &err), BAC_OK);
    assert_true(d == 0.84);
    setlocale(LC_NUMERIC, "C");
}

/* ---- bac_scene_layout ---- */

static void test_layout_auto_rule(void **state)
{
    (void)state;
    bac_scene s;
    bac_layout l;
    bac_err err;
    bac_scene_defaults(&s);
    assert_int_equal(bac_scene_layout(&s, &l, &err), BAC_OK);
    /* Calibrated default: n_b = ceil(8.7 / 0.55) = 16, a and s fitted to the
     * cylinder (values of assets/calibration_line.csv at p = 8.7). */
    assert_int_equal(l.rule, BAC_LAYOUT_CALIBRATED);
    assert_int_equal(l.blobs_per_rod, 16);
    assert_close(l.blob_radius, 0.515993, 1e-5);
    assert_close(l.blob_spacing, 0.551053, 1e-5);
    assert_true(fabs(l.err_par) < 0.01 && fabs(l.err_perp) < 0.01 && fabs(l.err_rot) < 0.01);
    /* The centre line is shorter than the rod. */
    assert_true((l.blobs_per_rod - 1) * l.blob_spacing < bac_rods_of(&s)->aspect);
    /* Automatic samples (standard): 8 ceil((16 + 2 * 0.84 * 16) / 8) = 48;
     * a set value is kept. */
    assert_int_equal(bac_scene_samples(&s, &l), 48);
    bac_rods_of(&s)->aspect = 20.85; /* n_b = 38: 16 + 63.8 = 79.8 -> 80 */
    assert_int_equal(bac_scene_layout(&s, &l, &err), BAC_OK);
    assert_int_equal(l.blobs_per_rod, 38);
    assert_int_equal(bac_scene_samples(&s, &l), 80);
    s.samples = 10;
    assert_int_equal(bac_scene_samples(&s, &l), 10);
    s.samples = 0;
    bac_rods_of(&s)->aspect = 8.7;

    /* A set n_b alone: still calibrated, for that n_b. */
    s.blobs_per_rod = 10;
    assert_int_equal(bac_scene_layout(&s, &l, &err), BAC_OK);
    assert_int_equal(l.rule, BAC_LAYOUT_CALIBRATED_NB);
    assert_int_equal(l.blobs_per_rod, 10);
    assert_true((l.blobs_per_rod - 1) * l.blob_spacing <= bac_rods_of(&s)->aspect);
    s.blobs_per_rod = 0;

    /* A set radius: the uncalibrated fallback; radius drives n_b, and the
     * friction errors are still reported. */
    s.blob_radius = 0.25;
    assert_int_equal(bac_scene_layout(&s, &l, &err), BAC_OK);
    assert_int_equal(l.rule, BAC_LAYOUT_FALLBACK);
    assert_int_equal(l.blobs_per_rod, 35); /* round(34.8) */
    assert_close(l.blob_spacing, 8.7 / 35, 1e-15);
    assert_true(isfinite(l.err_par) && l.err_par < 0.0);
    s.blob_radius = 0;
    s.blob_spacing = 0.87;
    s.blobs_per_rod = 10;
    assert_int_equal(bac_scene_layout(&s, &l, &err), BAC_OK);
    assert_int_equal(l.rule, BAC_LAYOUT_FALLBACK);
    assert_true(l.blob_radius == 0.5);
    s.blob_radius = 0.5;
    assert_int_equal(bac_scene_layout(&s, &l, &err), BAC_OK);
    assert_int_equal(l.rule, BAC_LAYOUT_GIVEN);

    /* A short rod gets one blob, spacing L_r (irrelevant). */
    bac_scene_defaults(&s);
    bac_rods_of(&s)->aspect = 0.2;
    assert_int_equal(bac_scene_layout(&s, &l, &err), BAC_OK);
    assert_int_equal(l.blobs_per_rod, 1);
    assert_true(l.blob_spacing == 0.2);

    /* layout may be NULL: check only. */
    assert_int_equal(bac_scene_layout(&s, NULL, &err), BAC_OK);
}

static void test_layout_explicit_accepted(void **state)
{
    (void)state;
    bac_scene s;
    bac_layout l;
    bac_err err;
    bac_scene_defaults(&s);
    assert_int_equal(bac_scene_set(&s, param("aspect"), "6.075", &err),
                     BAC_OK);
    assert_int_equal(bac_scene_set(&s, param("blobs-per-rod"), "14", &err),
                     BAC_OK);
    assert_int_equal(bac_scene_set(&s, param("blob-radius"), "0.5", &err),
                     BAC_OK);
    assert_int_equal(bac_scene_set(&s, param("blob-spacing"), "0.405", &err),
                     BAC_OK);
    assert_int_equal(bac_scene_layout(&s, &l, &err), BAC_OK);
    assert_int_equal(l.blobs_per_rod, 14);
    assert_true(l.blob_radius == 0.5);
    assert_true(l.blob_spacing == 0.405);

    /* Exactly filling the rod is fine: 14 blobs, s = L_r / 13. */
    s.blob_spacing = 6.075 / 13;
    assert_int_equal(bac_scene_layout(&s, &l, &err), BAC_OK);
}

static void test_layout_too_long_rejected(void **state)
{
    (void)state;
    bac_scene s;
    bac_layout l = {.blobs_per_rod = -1, .blob_radius = -1, .blob_spacing = -1};
    bac_err err;
    bac_scene_defaults(&s);
    bac_rods_of(&s)->aspect = 6.075;
    s.blobs_per_rod = 14;
    s.blob_spacing = 0.5; /* 13 * 0.5 = 6.5 > 6.075 */
    assert_int_equal(bac_scene_layout(&s, &l, &err), BAC_EINPUT);
    assert_contains(err.msg, "blob layout: centre line (n_b - 1) s = 6.5 h");
    assert_contains(err.msg, "rod L_r = 6.075 h");
    assert_contains(err.msg, "blobs-per-rod 14");
    assert_contains(err.msg, "blob-spacing 0.5");
    assert_int_equal(l.blobs_per_rod, -1); /* not written on error */

    /* Too many automatic blobs: 1000 / 0.001 = 1e6 > 10000. */
    bac_scene_defaults(&s);
    bac_rods_of(&s)->aspect = 1000;
    s.blob_radius = 1e-3;
    assert_int_equal(bac_scene_layout(&s, &l, &err), BAC_EINPUT);
    assert_contains(err.msg, "blob layout");
    assert_contains(err.msg, "10000");
    assert_contains(err.msg, "blob-radius 0.001");
}

/* A scene filled by hand gets the same range checks as bac_scene_set. */
static void test_layout_rechecks_ranges(void **state)
{
    (void)state;
    bac_scene s;
    bac_err err;

    bac_scene_defaults(&s);
    s.nrods = 1;
    assert_int_equal(bac_scene_layout(&s, NULL, &err), BAC_EINPUT);
    assert_contains(err.msg, "nrods must be >= 2, got 1");

    bac_scene_defaults(&s);
    bac_rods_of(&s)->aspect = 0;
    assert_int_equal(bac_scene_layout(&s, NULL, &err), BAC_EINPUT);
    assert_contains(err.msg, "aspect must be > 0, got 0");

    bac_scene_defaults(&s);
    bac_rods_of(&s)->aspect = NAN;
    assert_int_equal(bac_scene_layout(&s, NULL, &err), BAC_EINPUT);
    assert_contains(err.msg, "aspect: not a finite number");

    bac_scene_defaults(&s);
    bac_sliding_of(&s)->amplitude = 1.5;
    assert_int_equal(bac_scene_layout(&s, NULL, &err), BAC_EINPUT);
    assert_contains(err.msg, "amplitude must be < 1 (neighbours would no "
                             "longer overlap), got 1.5");

    bac_scene_defaults(&s);
    s.samples = 1;
    assert_int_equal(bac_scene_layout(&s, NULL, &err), BAC_EINPUT);
    assert_contains(err.msg, "samples must be >= 2, got 1");

    bac_scene_defaults(&s);
    s.blobs_per_rod = -2;
    assert_int_equal(bac_scene_layout(&s, NULL, &err), BAC_EINPUT);
    assert_contains(err.msg, "blobs-per-rod must be >= 1, got -2");

    bac_scene_defaults(&s);
    s.blob_radius = -1;
    assert_int_equal(bac_scene_layout(&s, NULL, &err), BAC_EINPUT);
    assert_contains(err.msg, "blob-radius must be > 0, got -1");

    bac_scene_defaults(&s);
    s.blob_spacing = INFINITY;
    assert_int_equal(bac_scene_layout(&s, NULL, &err), BAC_EINPUT);
    assert_contains(err.msg, "blob-spacing: not a finite number");
}

/* ---- scene files from memory ---- */

static void test_file_good(void **state)
{
    (void)state;
    const char *text = "\xEF\xBB\xBF# hand-written\n"
                       "; another comment\n"
                       "\n"
                       "[scene]\n"
                       "  nrods = 12\r\n"
                       "\taspect = 6.075   ; L_r / h\n"
                       "nlambda=-0.5 # wavelengths\n"
                       "amplitude : 0.5\n"
                       "blobs_per_rod = 14\n"
                       "blob-radius = auto\n"
                       "samples = 10\n"
                       "samples = 64\n"; /* duplicate: last wins */
    bac_scene s;
    bac_err err;
    bac_scene_defaults(&s);
    s.blob_spacing = 0.405; /* not in the file: persists */
    s.blob_radius = 0.3;    /* set to auto by the file */
    assert_int_equal(bac_scene_read_string(text, "scene.ini", &s, &err),
                     BAC_OK);
    assert_int_equal(s.nrods, 12);
    assert_true(bac_rods_of(&s)->aspect == 6.075);
    assert_true(s.nlambda == -0.5);
    assert_true(bac_sliding_of(&s)->amplitude == 0.5);
    assert_int_equal(s.samples, 64);
    assert_int_equal(s.blobs_per_rod, 14);
    assert_true(s.blob_radius == 0);
    assert_true(s.blob_spacing == 0.405);

    /* CR-only line ends (old Mac files) are line ends */
    bac_scene cr;
    bac_scene_defaults(&cr);
    assert_int_equal(bac_scene_read_string("[scene]\rnrods = 5\raspect = 4\r", "cr.ini", &cr,
                                           &err),
                     BAC_OK);
    assert_true(cr.nrods == 5 && bac_rods_of(&cr)->aspect == 4.0);

    /* Empty files and comment-only files change nothing. */
    bac_scene before = s;
    assert_int_equal(bac_scene_read_string("", "e.ini", &s, &err), BAC_OK);
    assert_int_equal(bac_scene_read_string("# x\n[scene]\n", "e.ini", &s,
                                           &err),
                     BAC_OK);
    assert_memory_equal(&s, &before, sizeof s);
}

typedef struct {
    const char *text;
    const char *want[3]; /* substrings of the message, NULL-terminated */
} file_case;

static const file_case file_cases[] = {
    {"[scene]\nnrods = 4\nnrod = 5\n", {"scene.ini:3: unknown key 'nrod'"}},
    {"[scene]\nnrods = 4\naspect = 5\nsamples = 1\n",
     {"scene.ini:4: samples must be >= 2, got 1"}},
    /* issue 13: text after a header, CR-only line ends */
    {"[scene] nrods = 4\n", {"scene.ini:1: text after the section header"}},
    {"[scene]\nnrods = 4\n[sliding] file = x.csv\n",
     {"scene.ini:3: text after the section header"}},
    {"[scene]\rnrods = 4\rsamples = 1\r", {"scene.ini:3: samples must be >= 2, got 1"}},
    {"[scene]\nnrods = 4\n\n# comment\nnrods 16\n",
     {"scene.ini:5: malformed line (expected key = value)", "nrods 16"}},
    {"# a comment\n[foo]\nnrods = 4\n",
     {"scene.ini:2: unknown section [foo]"}},
    /* An unknown section is an error even with no keys in it. */
    {"[scene]\nnrods = 4\n[render]\n",
     {"scene.ini:3: unknown section [render]"}},
    {"nrods = 4\n[scene]\n",
     {"scene.ini:1:", "'nrods'", "outside the [scene] section"}},
    {"[scene]\naspect = abc\n",
     {"scene.ini:2: aspect: not a number: 'abc'"}},
    {"[scene]\namplitude = 1.5 ; too much\n",
     {"scene.ini:2: amplitude must be < 1 (neighbours would no longer "
      "overlap), got 1.5"}},
    {"[scene]\nblob-radius = -1 # negative\n",
     {"scene.ini:2: blob-radius must be > 0, got -1"}},
    {"[scene]\nnrods =\n", {"scene.ini:2: nrods: not an integer: ''"}},
    {"[scene\nnrods = 4\n",
     {"scene.ini:1: malformed section header", "[scene"}},
    /* The first error in line order wins, whoever found it. */
    {"[scene]\nnrods\nnrods = 1\n", {"scene.ini:2: malformed line"}},
    {"[scene]\nnrods = 1\nnrods\n", {"scene.ini:2: nrods must be >= 2"}},
    {"[scene]\nnrod = 1\n[foo]\n", {"scene.ini:2: unknown key 'nrod'"}},
    {"[foo]\n[scene]\nnrod = 1\n", {"scene.ini:1: unknown section [foo]"}},
    /* Indented keys are keys, not continuation lines. */
    {"[scene]\n  nrods = 4\n  aspect = 0\n",
     {"scene.ini:3: aspect must be > 0, got 0"}},
    /* Control bytes in a shown line are escaped. */
    {"[scene]\nnrods\r = 4\x01\n",
     {"scene.ini:2: nrods: not an integer: '4\\x01'"}},
    {"[scene]\nnr\x01ods\n",
     {"scene.ini:2: malformed line", "'nr\\x01ods'"}},
    /* CRLF line ends count lines the same way. */
    {"[scene]\r\nnrods = 4\r\nsamples = 1\r\n",
     {"scene.ini:3: samples must be >= 2, got 1"}},
};

static void test_file_errors(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof file_cases / sizeof file_cases[0]; i++) {
        const file_case *c = &file_cases[i];
        bac_scene s, before;
        bac_err err;
        bac_scene_defaults(&s);
        before = s;
        strcpy(err.msg, "untouched");
        bac_status st = bac_scene_read_string(c->text, "scene.ini", &s, &err);
        if (st != BAC_EINPUT)
            fail_msg("case %zu: status %d, want BAC_EINPUT", i, (int)st);
        for (int k = 0; k < 3 && c->want[k] != NULL; k++)
            assert_contains(err.msg, c->want[k]);
        assert_null(strchr(err.msg, '\n'));
        /* On error the scene is untouched, even keys before the error. */
        assert_memory_equal(&s, &before, sizeof s);
    }
}

static void test_file_long_line_and_null_name(void **state)
{
    (void)state;
    /* A 300-character line would be split by inih; it is refused with its
     * own line number, and the lines after it keep theirs. */
    char text[1024];
    char pad[301];
    memset(pad, ' ', 300);
    pad[300] = '\0';
    snprintf(text, sizeof text, "[scene]\nnrods = 4\nnlambda = 1%s\n", pad);
    bac_scene s;
    bac_err err;
    bac_scene_defaults(&s);
    assert_int_equal(bac_scene_read_string(text, "long.ini", &s, &err),
                     BAC_EINPUT);
    assert_contains(err.msg, "long.ini:3: line too long");

    snprintf(text, sizeof text, "[scene]\n# %s\nnrods = 1\n", pad);
    assert_int_equal(bac_scene_read_string(text, "long.ini", &s, &err),
                     BAC_EINPUT);
    assert_contains(err.msg, "long.ini:2: line too long");

    assert_int_equal(bac_scene_read_string("[scene]\nx = 1\n", NULL, &s, &err),
                     BAC_EINPUT);
    assert_contains(err.msg, "<string>:2: unknown key 'x'");
}

/* ---- scene files on disk ---- */

static void data_path(char *out, size_t size, const char *name)
{
    const char *dir = getenv("BAC_TEST_DATA");
    if (dir != NULL) {
        snprintf(out, size, "%s/%s", dir, name);
        return;
    }
    /* __FILE__ is ".../tests/test_scene.c": use its folder. */
    const char *slash = strrchr(__FILE__, '/');
    int len = slash != NULL ? (int)(slash - __FILE__) : 0;
    if (slash != NULL)
        snprintf(out, size, "%.*s/data/%s", len, __FILE__, name);
    else
        snprintf(out, size, "data/%s", name);
}

static void test_read_file_good(void **state)
{
    (void)state;
    char path[4096];
    data_path(path, sizeof path, "scene_good.ini");
    bac_scene s;
    bac_layout l;
    bac_err err;
    bac_scene_defaults(&s);
    bac_status st = bac_scene_read_file(path, &s, &err);
    if (st != BAC_OK)
        fail_msg("%s: %s", path, err.msg);
    assert_int_equal(s.nrods, 12);
    assert_true(bac_rods_of(&s)->aspect == 6.075);
    assert_true(s.nlambda == -0.5);
    assert_true(bac_sliding_of(&s)->amplitude == 0.5);
    assert_int_equal(s.samples, 64);
    assert_int_equal(bac_scene_layout(&s, &l, &err), BAC_OK);
    assert_int_equal(l.blobs_per_rod, 14);
    assert_true(l.blob_radius == 0.5);
    assert_true(l.blob_spacing == 0.405);
}

/* Write n bytes to a fresh temporary file; its path goes to path. */
static void write_temp(char path[64], const char *bytes, size_t n)
{
    strcpy(path, "/tmp/bac_test_scene_XXXXXX");
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    FILE *f = fdopen(fd, "wb");
    assert_non_null(f);
    assert_int_equal(fwrite(bytes, 1, n, f), n);
    assert_int_equal(fclose(f), 0);
}

/* A [sliding] section names sliding data (relative to the scene file's
 * folder) with its period and units: the scene then points to the data
 * and its law is "table"; a bad section is refused with file and line and
 * leaves the scene as it was. */
static void test_sliding_section(void **state)
{
    (void)state;
    char dir[] = "/tmp/bac_slsecXXXXXX";
    assert_non_null(mkdtemp(dir));
    char data[256], ini[256];
    snprintf(data, sizeof data, "%s/stroke.csv", dir);
    snprintf(ini, sizeof ini, "%s/scene.ini", dir);
    FILE *f = fopen(data, "w");
    assert_non_null(f);
    fprintf(f, "t,L1,L2\n0,0.1,0.2\n5,0.2,-0.1\n10,-0.1,-0.2\n15,-0.2,0.1\n20,0.1,0.2\n");
    fclose(f);
    f = fopen(ini, "w");
    assert_non_null(f);
    fprintf(f, "[scene]\nnrods = 3\n\n[sliding]\nfile = stroke.csv\nperiod = 20\nunits = L_r\n");
    fclose(f);
    bac_scene s;
    bac_err err;
    bac_scene_defaults(&s);
    assert_int_equal(bac_scene_read_file(ini, &s, &err), BAC_OK);
    assert_non_null(bac_sliding_of(&s)->sliding_table);
    assert_int_equal(bac_sliding_of(&s)->sliding_table->rows, 4);
    ASSERT_ABS(bac_sliding_of(&s)->sliding_table->t[1], 0.25, 1e-15);
    ASSERT_ABS(bac_sliding_of(&s)->sliding_table->L[2], 0.2 * bac_rods_of(&s)->aspect, 1e-12);
    assert_string_equal(bac_sliding_kind_at(bac_sliding_of(&s)->sliding_law)->name, "table");

    bac_scene before = s;
    const char *bad[][2] = {
        {"[scene]\nnrods = 3\n[sliding]\nperiod = 20\n", "[sliding] needs a file = PATH key"},
        {"[scene]\nnrods = 3\n[sliding]\nfile = stroke.csv\nperiod = -1\n",
         ":5: [sliding] period must be > 0 (seconds), got -1"},
        {"[scene]\nnrods = 3\n[sliding]\nfile = stroke.csv\nunits = cm\n",
         ":5: [sliding] units: sliding-units must be one of L_r|h, got 'cm'"},
        {"[scene]\nnrods = 3\n[sliding]\nfile = stroke.csv\nfps = 3\n",
         ":5: unknown key 'fps' in [sliding]"},
        {"[scene]\nnrods = 3\n[sliding]\nfile = stroke.csv\n", "stroke.csv:3: t = 5 is outside"},
        /* the header fixes N: a scene's nrods that differs is refused */
        {"[scene]\nnrods = 4\n[sliding]\nfile = stroke.csv\nperiod = 20\n",
         "nrods 4 conflicts with the sliding data"},
        {"[scene]\n[slide]\n", ":2: unknown section [slide] (expected [scene] or [sliding])"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        f = fopen(ini, "w");
        assert_non_null(f);
        fputs(bad[i][0], f);
        fclose(f);
        if (bac_scene_read_file(ini, &s, &err) != BAC_EINPUT || !strstr(err.msg, bad[i][1])) {
            print_error("case %zu: '%s', want '%s'\n", i, err.msg, bad[i][1]);
            fail();
        }
        assert_memory_equal(&s, &before, sizeof s);
    }
    bac_scene_clear(&s); /* the data it owns (src/model/scene.h) */
    unlink(data);
    unlink(ini);
    rmdir(dir);
}

static void test_read_file_errors(void **state)
{
    (void)state;
    bac_scene s, before;
    bac_err err;
    bac_scene_defaults(&s);
    before = s;

    assert_int_equal(
        bac_scene_read_file("/nonexistent/scene.ini", &s, &err), BAC_EIO);
    assert_contains(err.msg, "scene: cannot read '/nonexistent/scene.ini': "
                             "No such file");

    /* a folder, a FIFO (which would block for a writer): not regular files */
    assert_int_equal(bac_scene_read_file("/tmp", &s, &err), BAC_EINPUT);
    assert_contains(err.msg, "scene: '/tmp' is not a regular file");
    char fifo[64];
    snprintf(fifo, sizeof fifo, "/tmp/bac_scene_fifo_%d", (int)getpid());
    assert_int_equal(mkfifo(fifo, 0600), 0);
    assert_int_equal(bac_scene_read_file(fifo, &s, &err), BAC_EINPUT);
    assert_contains(err.msg, "is not a regular file");
    remove(fifo);

    char path[64];
    write_temp(path, "[scene]\nnrods = 4\0\n", 19);
    assert_int_equal(bac_scene_read_file(path, &s, &err), BAC_EINPUT);
    assert_contains(err.msg, path);
    assert_contains(err.msg, "NUL byte");
    remove(path);

    size_t big = 1024 * 1024 + 1;
    char *buf = malloc(big);
    assert_non_null(buf);
    memset(buf, '#', big);
    write_temp(path, buf, big);
    free(buf);
    assert_int_equal(bac_scene_read_file(path, &s, &err), BAC_EINPUT);
    assert_contains(err.msg, path);
    assert_contains(err.msg, "larger than 1 MiB");
    remove(path);

    /* Errors inside a file name the path and the line. */
    write_temp(path, "[scene]\nnrods = 4\nbogus = 1\n", 28);
    assert_int_equal(bac_scene_read_file(path, &s, &err), BAC_EINPUT);
    char want[128];
    snprintf(want, sizeof want, "%s:3: unknown key 'bogus'", path);
    assert_contains(err.msg, want);
    remove(path);

    assert_memory_equal(&s, &before, sizeof s);
}

/* Malformed waveforms are refused with the term named (issue 21, item 9):
 * an empty field or term was merged away by strtok before ("1:1::0" and
 * ":1:1:0" ran as "1:1:0", "1:1:0,,3:0.2:0" as "1:1:0,3:0.2:0"), and an
 * amplitude of 1e300 reached the law's symmetry check with a message about
 * its declaration. A well-formed one still reads back. */
static void test_waveform_malformed(void **state)
{
    (void)state;
    static const char *bad[][2] = {
        {"1:1::0", "term 1 of '1:1::0' is not k:c:p"},
        {":1:1:0", "term 1 of ':1:1:0' is not k:c:p"},
        {"1:1:0:", "term 1 of '1:1:0:' is not k:c:p"},
        {"1:1:0,,3:0.2:0", "term 2 of '1:1:0,,3:0.2:0' is empty"},
        {"1:1:0,", "term 2 of '1:1:0,' is empty"},
        {",1:1:0", "term 1 of ',1:1:0' is empty"},
        {"1:1:0, ,3:0.2:0", "term 2 of '1:1:0, ,3:0.2:0' is empty"},
        {"", "term 1 of '' is empty"},
        {"1:1e300:0", "amplitude c and phase p must be in [-1e+06, 1e+06], got 1e+300 and 0"},
        {"1:1:-1e7", "got 1 and -1e+07"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        bac_waveform w;
        bac_err err = {{0}};
        assert_int_equal(bac_waveform_parse(bad[i][0], &w, &err), BAC_EINPUT);
        if (!strstr(err.msg, bad[i][1])) {
            print_error("'%s': got '%s', want '%s'\n", bad[i][0], err.msg, bad[i][1]);
            fail();
        }
    }
    bac_waveform w;
    bac_err err = {{0}};
    assert_int_equal(bac_waveform_parse(" 1:1:0 , 3 : 0.2 : 30 ", &w, &err), BAC_OK);
    assert_int_equal(w.n, 2);
    assert_int_equal(w.k[1], 3);
    assert_true(w.c[1] == 0.2 && w.p[1] == 30.0);
}

/* Issue 21, item 10: a scene file deep in folders names its [sliding] data
 * by the whole joined path, never one cut short. The old reader joined
 * into 2048 bytes: in a folder of 2038 characters 'file = good.csv.bak'
 * read good.csv (N = 4 here, where the .bak says N = 5). A join longer
 * than PATH_MAX is refused, saying so. */
static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    assert_int_equal(fclose(f), 0);
}

static void test_sliding_long_path(void **state)
{
    (void)state;
    static char deep[8192];
    char base[] = "/tmp/bac_longXXXXXX";
    assert_non_null(mkdtemp(base));
    char part[201];
    memset(part, 'd', 200);
    part[200] = '\0';
    int n = snprintf(deep, sizeof deep, "%s", base);
    int made[32], nmade = 0;
    while (n < 2038 - 201) { /* the folder: 2038 characters */
        n += snprintf(deep + n, sizeof deep - (size_t)n, "/%s", part);
        assert_int_equal(mkdir(deep, 0700), 0);
        made[nmade++] = n;
    }
    int pad = 2038 - n - 1;
    n += snprintf(deep + n, sizeof deep - (size_t)n, "/%.*s", pad, part);
    assert_int_equal(mkdir(deep, 0700), 0);
    made[nmade++] = n;
    assert_int_equal(n, 2038);
    static char path[8192 + 64];
    snprintf(path, sizeof path, "%s/good.csv", deep);
    write_text(path, "t,L1,L2,L3\n0,0,0,0\n0.25,0.1,0.1,0.1\n0.5,0,0,0\n0.75,-0.1,-0.1,-0.1\n");
    snprintf(path, sizeof path, "%s/good.csv.bak", deep);
    write_text(path, "t,L1,L2,L3,L4\n0,0,0,0,0\n0.25,0.1,0.1,0.1,0.1\n0.5,0,0,0,0\n"
                     "0.75,-0.1,-0.1,-0.1,-0.1\n");
    snprintf(path, sizeof path, "%s/s.ini", deep);
    write_text(path, "[scene]\nquality = preview\n[sliding]\nfile = good.csv.bak\n");
    bac_scene sc;
    bac_scene_defaults(&sc);
    bac_err err;
    bac_status st = bac_scene_read_file(path, &sc, &err);
    if (st)
        print_error("%s\n", err.msg + (strlen(err.msg) > 120 ? strlen(err.msg) - 120 : 0));
    assert_int_equal(st, BAC_OK);
    assert_int_equal(sc.nrods, 5);
    assert_non_null(bac_sliding_of(&sc)->sliding_table);
    assert_int_equal(bac_sliding_of(&sc)->sliding_table->interfaces, 4);

    /* deeper, and a name that takes the join past PATH_MAX: refused */
    char longname[151]; /* a scene file's line holds at most 198 characters */
    memset(longname, 'f', 150);
    longname[150] = '\0';
    while (n < 4096 - 148) {
        int k = 4096 - 148 - n < 201 ? 4096 - 148 - n - 1 : 200;
        n += snprintf(deep + n, sizeof deep - (size_t)n, "/%.*s", k, part);
        assert_int_equal(mkdir(deep, 0700), 0);
        made[nmade++] = n;
    }
    snprintf(path, sizeof path, "%s/s.ini", deep);
    char ini[512];
    snprintf(ini, sizeof ini, "[scene]\nquality = preview\n[sliding]\nfile = %s\n", longname);
    write_text(path, ini);
    bac_scene_clear(&sc);
    bac_scene_defaults(&sc);
    st = bac_scene_read_file(path, &sc, &err);
    assert_int_equal(st, BAC_EINPUT);
    assert_non_null(strstr(err.msg, "PATH_MAX"));
    assert_null(bac_sliding_of(&sc)->sliding_table);

    /* clean up, deepest first */
    unlink(path);
    for (int i = nmade - 1; i >= 0; i--) {
        deep[made[i]] = '\0';
        if (i == 0 || made[i - 1] < 2038) {
            snprintf(path, sizeof path, "%s/good.csv", deep);
            unlink(path);
            snprintf(path, sizeof path, "%s/good.csv.bak", deep);
            unlink(path);
            snprintf(path, sizeof path, "%s/s.ini", deep);
            unlink(path);
        }
        assert_int_equal(rmdir(deep), 0);
    }
    assert_int_equal(rmdir(base), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table_order_and_defaults),
        cmocka_unit_test(test_find_accepts_underscores),
        cmocka_unit_test(test_set_rejects_bad_values),
        cmocka_unit_test(test_set_null_err_is_allowed),
        cmocka_unit_test(test_set_accepts_good_values),
        cmocka_unit_test(test_parsers_directly),
        cmocka_unit_test(test_parse_double_ignores_locale),
        cmocka_unit_test(test_layout_auto_rule),
        cmocka_unit_test(test_layout_explicit_accepted),
        cmocka_unit_test(test_layout_too_long_rejected),
        cmocka_unit_test(test_layout_rechecks_ranges),
        cmocka_unit_test(test_file_good),
        cmocka_unit_test(test_file_errors),
        cmocka_unit_test(test_file_long_line_and_null_name),
        cmocka_unit_test(test_read_file_good),
        cmocka_unit_test(test_read_file_errors),
        cmocka_unit_test(test_sliding_section),
        cmocka_unit_test(test_waveform_malformed),
        cmocka_unit_test(test_sliding_long_path),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
