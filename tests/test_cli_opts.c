/*
 * test_cli_opts.c: the option-table mechanism of src/cli/cli_opts.c, on a
 * table of its own (not a real command's): defaults are parsed before argv,
 * values land where their rows say in command-line order, every error is
 * the one line its row implies (range, words, missing value, unknown flag,
 * stray argument; a mistyped flag gets the nearest name) with exit status
 * 2, a command's row named like a scene
 * parameter takes its place, and --help is printed from the same rows.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include "cli/cli.h"

typedef struct {
    int frames, flag, word;
    double tol;
    const char *out, *table, *nrods;
    int pair[2];
} toy_settings;

/* A CUSTOM row: "K/M". */
static bac_status parse_pair(const char *text, void *field, bac_err *err)
{
    int *p = field;
    if (sscanf(text, "%d/%d", &p[0], &p[1]) != 2)
        return bac_fail(err, BAC_EINPUT, "--pair must be K/M, got '%s'", text);
    return BAC_OK;
}

#define S(f) offsetof(toy_settings, f)
static const bac_opt toy_opts[] = {
    {.name = "frames", .metavar = "K", .type = BAC_OPT_INT, .offset = S(frames), .min = 1,
     .max = 10000, .def = "48", .group = "toy", .help = "frames per period"},
    {.name = "tol", .metavar = "T", .type = BAC_OPT_DOUBLE, .offset = S(tol), .min = 0,
     .max = 1e-2, .min_open = 1, .why = "(relative)", .help = "tolerance\nsecond line"},
    {.name = "word", .type = BAC_OPT_CHOICE, .offset = S(word), .choices = "auto|samples|blas",
     .help = "a word"},
    {.name = "flag", .type = BAC_OPT_FLAG, .offset = S(flag), .help = "a flag"},
    {.name = "out", .metavar = "DIR", .type = BAC_OPT_STR, .offset = S(out), .def = "frames"},
    {.name = "table", .metavar = "[FILE]", .type = BAC_OPT_STR, .offset = S(table),
     .optional = 1, .def = "default.csv", .help = "optional value"},
    {.name = "nrods", .metavar = "R", .type = BAC_OPT_STR, .offset = S(nrods), .help = "a range"},
    {.name = "pair", .metavar = "K/M", .type = BAC_OPT_CUSTOM, .offset = S(pair),
     .parse = parse_pair, .def = "1/1", .help = "a pair"},
    {.name = "help", .type = BAC_OPT_HELP},
    {0}};
#undef S

static const bac_cli_cmd toy_cmd = {.name = "toy",
                                    .usage = "usage: toy\n",
                                    .scene = BAC_CLI_SCENE_UNLISTED,
                                    .opts = toy_opts,
                                    .epilogue = "end\n"};

/* bac_cli_parse on args (NULL-terminated, "toy" first), its stderr in err. */
static int parse(const char *const *args, toy_settings *s, bac_scene *scene, char *err,
                 size_t n)
{
    char *argv[32];
    int argc = 0;
    while (args[argc] && argc < 31) {
        argv[argc] = (char *)args[argc];
        argc++;
    }
    argv[argc] = NULL;
    memset(s, 0, sizeof *s);
    bac_scene_defaults(scene);
    char path[] = "/tmp/bac_cli_opts_XXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    fflush(stderr);
    int saved = dup(2);
    dup2(fd, 2);
    int st = bac_cli_parse(&toy_cmd, argc, argv, s, scene);
    fflush(stderr);
    dup2(saved, 2);
    close(saved);
    lseek(fd, 0, SEEK_SET);
    ssize_t r = read(fd, err, n - 1);
    err[r > 0 ? r : 0] = '\0';
    close(fd);
    unlink(path);
    return st;
}

#define PARSE(...) parse((const char *const[]){"toy", __VA_ARGS__, NULL}, &s, &scene, err, sizeof err)

static void test_defaults_and_values(void **state)
{
    (void)state;
    toy_settings s;
    bac_scene scene;
    char err[1024];
    assert_int_equal(parse((const char *const[]){"toy", NULL}, &s, &scene, err, sizeof err),
                     BAC_CLI_GO);
    assert_int_equal(s.frames, 48);
    assert_string_equal(s.out, "frames");
    assert_null(s.table); /* optional rows: NULL until given */
    assert_int_equal(s.pair[0], 1);
    assert_int_equal(s.pair[1], 1);
    assert_int_equal(PARSE("--frames", "7", "--frames=9", "--word", "blas", "--flag", "--tol",
                           "1e-3", "--out", "d", "--pair", "3/4"),
                     BAC_CLI_GO);
    assert_int_equal(s.frames, 9); /* in order: the last one counts */
    assert_int_equal(s.word, 2);
    assert_int_equal(s.flag, 1);
    assert_true(s.tol == 1e-3);
    assert_string_equal(s.out, "d");
    assert_int_equal(s.pair[0], 3);
    assert_int_equal(s.pair[1], 4);
    assert_string_equal(err, "");
}

static void test_optional_value(void **state)
{
    (void)state;
    toy_settings s;
    bac_scene scene;
    char err[1024];
    assert_int_equal(PARSE("--table"), BAC_CLI_GO);
    assert_string_equal(s.table, "default.csv");
    assert_int_equal(PARSE("--table", "x.csv"), BAC_CLI_GO);
    assert_string_equal(s.table, "x.csv");
    assert_int_equal(PARSE("--table=y.csv"), BAC_CLI_GO);
    assert_string_equal(s.table, "y.csv");
    assert_int_equal(PARSE("--table", "--flag"), BAC_CLI_GO);
    assert_string_equal(s.table, "default.csv");
    assert_int_equal(s.flag, 1);
}

/* A row named like a scene parameter takes its place; the others stay. */
static void test_scene_and_own_rows(void **state)
{
    (void)state;
    toy_settings s;
    bac_scene scene;
    char err[1024];
    assert_int_equal(PARSE("--nrods", "10:20:5", "--aspect", "4"), BAC_CLI_GO);
    assert_string_equal(s.nrods, "10:20:5");
    assert_int_equal(scene.nrods, 16);
    assert_true(scene.aspect == 4.0);
    assert_int_equal(PARSE("--aspect", "0"), BAC_EXIT_INPUT);
    assert_non_null(strstr(err, "bacillaria toy: error: --aspect"));
}

static void expect_error(const char *const *args, const char *want)
{
    toy_settings s;
    bac_scene scene;
    char err[1024];
    assert_int_equal(parse(args, &s, &scene, err, sizeof err), BAC_EXIT_INPUT);
    if (strcmp(err, want)) {
        print_error("got '%s', want '%s'\n", err, want);
        fail();
    }
}

#define ERR(want, ...) expect_error((const char *const[]){"toy", __VA_ARGS__, NULL}, want)

static void test_errors(void **state)
{
    (void)state;
    ERR("bacillaria toy: error: --frames must be in [1, 10000], got 0\n", "--frames", "0");
    ERR("bacillaria toy: error: frames: not an integer: 'x'\n", "--frames", "x");
    ERR("bacillaria toy: error: --tol must be in (0, 1e-2] (relative), got 0\n", "--tol", "0");
    ERR("bacillaria toy: error: --word must be auto, samples or blas, got 'lu'\n", "--word",
        "lu");
    ERR("bacillaria toy: error: --pair must be K/M, got 'x'\n", "--pair", "x");
    ERR("bacillaria toy: error: flag '--out' needs a value\n", "--out");
    ERR("bacillaria toy: error: unknown flag '--frob' (see bacillaria toy --help)\n", "--frob");
    /* near one name: that name (a swap, a letter left out, one added, one
     * wrong); far from every name, or as near to two: nothing */
    ERR("bacillaria toy: error: unknown flag '--farmes': did you mean --frames? (see "
        "bacillaria toy --help)\n",
        "--farmes", "3");
    ERR("bacillaria toy: error: unknown flag '--tabe=x.csv': did you mean --table? (see "
        "bacillaria toy --help)\n",
        "--tabe=x.csv");
    ERR("bacillaria toy: error: unknown flag '--flags': did you mean --flag? (see "
        "bacillaria toy --help)\n",
        "--flags");
    ERR("bacillaria toy: error: unknown flag '--nlamda': did you mean --nlambda? (see "
        "bacillaria toy --help)\n",
        "--nlamda", "0.3"); /* a scene parameter */
    ERR("bacillaria toy: error: unknown flag '--xy' (see bacillaria toy --help)\n", "--xy");
    ERR("bacillaria toy: error: unknown flag '--pairs-of-frames' (see bacillaria toy --help)\n",
        "--pairs-of-frames");
    ERR("bacillaria toy: error: unexpected argument 'extra' (see bacillaria toy --help)\n",
        "extra");
}

static void test_help(void **state)
{
    (void)state;
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    assert_non_null(f);
    bac_cli_help(&toy_cmd, f);
    fclose(f);
    const char *want = "usage: toy\n"
                       "\n"
                       "toy:\n"
                       "  --frames K             frames per period (default 48)\n"
                       "  --tol T                tolerance\n"
                       "                         second line\n"
                       "  --word auto|samples|blas\n"
                       "                         a word\n"
                       "  --flag                 a flag\n"
                       "  --table [FILE]         optional value (default default.csv)\n"
                       "  --nrods R              a range\n"
                       "  --pair K/M             a pair (default 1/1)\n"
                       "end\n";
    if (strcmp(text, want)) {
        print_error("got:\n%s\nwant:\n%s\n", text, want);
        fail();
    }
    free(text);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_defaults_and_values), cmocka_unit_test(test_optional_value),
        cmocka_unit_test(test_scene_and_own_rows),  cmocka_unit_test(test_errors),
        cmocka_unit_test(test_help),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
