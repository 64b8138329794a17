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
#include <malloc.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmocka.h>

#include <math.h>

#include "cli/cli.h"
#include "cmd/cmd.h"
#include "api/api.h"
#include "model/sliding_data.h"

#define ASSERT_REL_LOCAL(a, b, tol) assert_true(fabs((a) - (b)) <= (tol) * fabs(b))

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
static const bac_param toy_opts[] = {
    {.name = "frames", .metavar = "K", .type = BAC_PARAM_INT, .offset = S(frames), .min = 1,
     .max = 10000, .def_text = "48", .group = "toy", .help = "frames per period"},
    {.name = "tol", .metavar = "T", .type = BAC_PARAM_DOUBLE, .offset = S(tol), .min = 0,
     .max = 1e-2, .min_open = 1, .why = "(relative)", .help = "tolerance\nsecond line"},
    {.name = "word", .type = BAC_PARAM_INT, .offset = S(word), .choices = "auto|samples|blas",
     .help = "a word"},
    {.name = "flag", .type = BAC_PARAM_FLAG, .offset = S(flag), .help = "a flag"},
    {.name = "out", .metavar = "DIR", .type = BAC_PARAM_STR, .offset = S(out), .def_text = "frames"},
    {.name = "table", .metavar = "[FILE]", .type = BAC_PARAM_STR, .offset = S(table),
     .optional = 1, .bare = "default.csv", .help = "optional value"},
    {.name = "nrods", .metavar = "R", .type = BAC_PARAM_STR, .offset = S(nrods), .help = "a range"},
    {.name = "pair", .metavar = "K/M", .type = BAC_PARAM_CUSTOM, .offset = S(pair),
     .parse = parse_pair, .def_text = "1/1", .help = "a pair"},
    {.name = "help", .type = BAC_PARAM_HELP},
    {0}};
#undef S

static const bac_cli_cmd toy_cmd = {.name = "toy",
                                    .usage = "usage: toy\n",
                                    .scene = BAC_CLI_SCENE_UNLISTED,
                                    .opts = toy_opts,
                                    .epilogue = "end\n"};

/* What a call writes on stderr, into err (n bytes): fn(arg)'s status. */
typedef struct {
    int argc;
    char **argv;
    toy_settings *s;
    bac_scene *scene;
} call_args;

static int with_stderr(int (*fn)(call_args *), call_args *a, char *err, size_t n)
{
    char path[] = "/tmp/bac_cli_opts_XXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    fflush(stderr);
    int saved = dup(2);
    dup2(fd, 2);
    int st = fn(a);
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

/* args (NULL-terminated, at most max - 1) as an argv. */
static int to_argv(const char *const *args, char **argv, int max)
{
    int argc = 0;
    while (args[argc] && argc < max - 1) {
        argv[argc] = (char *)args[argc];
        argc++;
    }
    argv[argc] = NULL;
    return argc;
}

static int call_parse(call_args *a)
{
    return bac_cli_parse(&toy_cmd, a->argc, a->argv, a->s, a->scene);
}

/* bac_cli_parse on args (NULL-terminated, "toy" first), its stderr in err. */
static int parse(const char *const *args, toy_settings *s, bac_scene *scene, char *err,
                 size_t n)
{
    char *argv[32];
    call_args a = {.argc = to_argv(args, argv, 32), .argv = argv, .s = s, .scene = scene};
    memset(s, 0, sizeof *s);
    bac_scene_defaults(scene);
    return with_stderr(call_parse, &a, err, n);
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
    assert_true(bac_rods_of(&scene)->aspect == 4.0);
    assert_int_equal(PARSE("--aspect", "0"), BAC_EXIT_INPUT);
    assert_non_null(strstr(err, "bacillaria toy: error: --aspect"));
}

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

/* Heap bytes in use (glibc's arena; the tables are small blocks there). */
static size_t heap_in_use(void) { return mallinfo2().uordblks; }

/* The sliding data a parse reads belong to the scene alone (src/model/
 * scene.h): one reference, the scene's, whichever way they came (a scene
 * file's [sliding], read again for the final aspect, --sliding after it);
 * bac_scene_clear frees them; a parse that fails keeps none. Before, the
 * scene-file reader and --sliding kept every table they read in static
 * lists freed by atexit: 200 parses grew the heap by 1751744 bytes (each
 * of the 400 tables kept to the exit; measured on 0b93d4a with this loop,
 * which had no bac_scene_clear), where the scene's ownership leaves it
 * flat (0 bytes). */
static void test_sliding_owned_by_scene(void **state)
{
    (void)state;
    char dir[] = "/tmp/bac_owner_XXXXXX", csv[64], ini[64];
    assert_non_null(mkdtemp(dir));
    snprintf(csv, sizeof csv, "%s/data.csv", dir);
    snprintf(ini, sizeof ini, "%s/scene.ini", dir);
    /* 4 rods, 8 rows of a travelling sine of 0.3 L_r, t in T */
    char text[2048] = "t,L1,L2,L3\n";
    for (int j = 0; j < 8; j++) {
        size_t n = strlen(text);
        snprintf(text + n, sizeof text - n, "%.17g,%.17g,%.17g,%.17g\n", j / 8.0,
                 0.3 * sin(2 * M_PI * j / 8.0), 0.3 * sin(2 * M_PI * j / 8.0 + 1.0),
                 0.3 * sin(2 * M_PI * j / 8.0 + 2.0));
    }
    write_text(csv, text);
    write_text(ini, "[scene]\naspect = 5\n[sliding]\nfile = data.csv\n");
    toy_settings s;
    bac_scene scene;
    char err[1024];

    assert_int_equal(PARSE("--scene", ini), BAC_CLI_GO);
    const bac_sliding_data *tab = bac_sliding_of(&scene)->sliding_table;
    assert_non_null(tab);
    assert_int_equal(bac_sliding_data_refs(tab), 1); /* the scene's, nobody else's */
    assert_int_equal(scene.nrods, 4);
    assert_true(tab->from.aspect == 5.0);
    assert_true(tab->L[1] == 0.3 * sin(1.0) * 5.0); /* L_2(0) in h */
    bac_scene_clear(&scene);
    assert_null(bac_sliding_of(&scene)->sliding_table);

    /* read again for the final aspect: the scene holds the new data only */
    assert_int_equal(PARSE("--scene", ini, "--aspect", "6"), BAC_CLI_GO);
    tab = bac_sliding_of(&scene)->sliding_table;
    assert_true(tab->from.aspect == 6.0);
    assert_true(tab->L[1] == 0.3 * sin(1.0) * 6.0);
    assert_int_equal(bac_sliding_data_refs(tab), 1);
    bac_scene_clear(&scene);

    /* --sliding after the scene file: its data replace the file's */
    assert_int_equal(PARSE("--scene", ini, "--sliding", csv, "--sliding-units", "h"), BAC_CLI_GO);
    tab = bac_sliding_of(&scene)->sliding_table;
    assert_string_equal(tab->from.path, csv);
    assert_true(tab->from.units_h && tab->L[1] == 0.3 * sin(1.0));
    assert_int_equal(bac_sliding_data_refs(tab), 1);
    bac_scene_clear(&scene);

    /* a parse that stops the command leaves the scene holding nothing */
    assert_int_equal(PARSE("--scene", ini, "--frames", "0"), BAC_EXIT_INPUT);
    assert_null(bac_sliding_of(&scene)->sliding_table);

    /* every table freed by its owner: the heap stays where it was */
    assert_int_equal(PARSE("--scene", ini, "--aspect", "6"), BAC_CLI_GO);
    bac_scene_clear(&scene);
    size_t before = heap_in_use();
    for (int i = 0; i < 200; i++) {
        assert_int_equal(PARSE("--scene", ini, "--aspect", "6"), BAC_CLI_GO);
        bac_scene_clear(&scene);
    }
    size_t after = heap_in_use();
    print_message("200 parses of a scene file with sliding data (2 tables each, %zu bytes "
                  "a table): the heap grew by %td bytes\n",
                  sizeof *tab, (ptrdiff_t)(after - before));
#ifndef __SANITIZE_ADDRESS__ /* under ASan mallinfo2 sees nothing; LeakSanitizer checks instead */
    assert_true(after < before + sizeof *tab);
#endif
    unlink(csv);
    unlink(ini);
    rmdir(dir);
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
    ERR("bacillaria toy: error: --frames: frames must be >= 1, got 0\n", "--frames", "0");
    ERR("bacillaria toy: error: --frames: frames: not an integer: 'x'\n", "--frames", "x");
    ERR("bacillaria toy: error: --tol: tol must be > 0 (relative), got 0\n", "--tol", "0");
    ERR("bacillaria toy: error: --tol: tol must be <= 0.01 (relative), got 0.5\n", "--tol",
        "0.5");
    ERR("bacillaria toy: error: --word: word must be one of auto|samples|blas, got 'lu'\n",
        "--word", "lu");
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

/* Issue 22 item 5: one option mechanism. A command's row and a scene
 * parameter out of range, or given a word not among theirs, are said by
 * the same check in the same shape: "--NAME: NAME must be >= 2, got 1". */
static void test_one_message_style(void **state)
{
    (void)state;
    ERR("bacillaria toy: error: --frames: frames must be >= 1, got 0\n", "--frames", "0");
    ERR("bacillaria toy: error: --aspect: aspect must be > 0, got 0\n", "--aspect", "0");
    ERR("bacillaria toy: error: --frames: frames must be <= 10000, got 10001\n", "--frames",
        "10001");
    ERR("bacillaria toy: error: --nlambda: nlambda must be <= 100, got 101\n", "--nlambda",
        "101");
    ERR("bacillaria toy: error: --word: word must be one of auto|samples|blas, got 'lu'\n",
        "--word", "lu");
    ERR("bacillaria toy: error: --rod-model: rod-model must be one of line|rings, got 'x'\n",
        "--rod-model", "x");
    ERR("bacillaria toy: error: --frames: frames: not an integer: 'x'\n", "--frames", "x");
    ERR("bacillaria toy: error: --samples: samples: not an integer: 'x'\n", "--samples", "x");
}

/* The same rows: a command's row and a scene parameter are one type,
 * stored by one function at any base (a command's settings, a scene) with
 * the one range check; the CLI's message is "--NAME: " and that
 * function's. --scene, --sliding, --period and --sliding-units are rows of
 * tables the parser reads (with help, printed by the flags' printer), and
 * --period and --sliding-units the very rows the API reads its keys with. */
static void test_one_row_type(void **state)
{
    (void)state;
    toy_settings s = {0};
    bac_scene scene;
    bac_scene_defaults(&scene);
    bac_err e1, e2;
    assert_int_equal(bac_param_set(&toy_opts[0], &s, "0", &e1), BAC_EINPUT);
    assert_int_equal(bac_param_set(bac_param_find("nrods"), &scene, "1", &e2), BAC_EINPUT);
    assert_string_equal(e1.msg, "frames must be >= 1, got 0");
    assert_string_equal(e2.msg, "nrods must be >= 2, got 1");
    assert_int_equal(bac_param_set(&toy_opts[0], &s, "12", &e1), BAC_OK);
    assert_int_equal(s.frames, 12);
    assert_int_equal(bac_param_set(bac_param_find("nrods"), &scene, "12", &e2), BAC_OK);
    assert_int_equal(scene.nrods, 12);
    /* the check alone, for a command's row and a scene's: one shape */
    assert_int_equal(bac_param_check(&toy_opts[1], 1.0, &e1), BAC_EINPUT);
    assert_string_equal(e1.msg, "tol must be <= 0.01 (relative), got 1");
    assert_int_equal(bac_param_check(bac_param_find("amplitude"), 1.0, &e2), BAC_EINPUT);
    assert_string_equal(e2.msg, "amplitude must be < 1 (neighbours would no longer overlap), "
                                "got 1");

    static const char *four[] = {"scene", "sliding", "period", "sliding-units"};
    for (int i = 0; i < 4; i++) {
        const bac_param *r = bac_cli_row(&toy_cmd, four[i]);
        assert_non_null(r);
        assert_non_null(r->help);
        assert_true(strlen(r->help) > 10);
        char *text = NULL;
        size_t len = 0;
        FILE *f = open_memstream(&text, &len);
        bac_cli_help_row(f, r);
        fclose(f);
        char flag[64];
        snprintf(flag, sizeof flag, "  --%s ", four[i]);
        assert_int_equal(strncmp(text, flag, strlen(flag)), 0);
        free(text);
    }
    assert_ptr_equal(bac_cli_row(&toy_cmd, "period"), bac_param_in(bac_sliding_rows, "period"));
    assert_ptr_equal(bac_cli_row(&toy_cmd, "sliding-units"),
                     bac_param_in(bac_sliding_rows, "sliding_units"));
    assert_ptr_equal(bac_cli_row(&toy_cmd, "nrods"), &toy_opts[6]); /* the command's own first */
    assert_ptr_equal(bac_cli_row(&toy_cmd, "aspect"), bac_param_find("aspect"));
    assert_null(bac_cli_row(&toy_cmd, "nosuch"));
    /* stored where the rows say; without --sliding FILE they are refused
     * once every flag is in */
    char err[1024];
    assert_int_equal(PARSE("--sliding-units", "h", "--period", "20"), BAC_EXIT_INPUT);
    assert_int_equal(bac_cli_sliding()->units_h, 1);
    assert_true(bac_cli_sliding()->period == 20.0);
    assert_non_null(strstr(err, "describe a --sliding FILE"));
    assert_int_equal(PARSE("--nrods", "x"), BAC_CLI_GO);
    assert_int_equal(bac_cli_sliding()->units_h, 0); /* each parse starts from the defaults */
    assert_true(bac_cli_sliding()->period == 0.0);
}

static int call_run(call_args *a) { return bac_cmd_run(a->argc, a->argv); }

/* args' stderr ("run" first) through bac_cmd_run, which stops at the bad flag. */
static int run_stderr(const char *const *args, char *err, size_t n)
{
    char *argv[16];
    call_args a = {.argc = to_argv(args, argv, 16), .argv = argv};
    return with_stderr(call_run, &a, err, n);
}

/* Python's keys period, sliding_units and threads (src/api/api.c) are run's
 * flags: the same rows, so the same message, which the command line says
 * after "--NAME: ". */
static void test_api_says_what_run_says(void **state)
{
    (void)state;
    static const char *cases[][4] = {
        {"--period", "-1", "period=-1", "period"},
        {"--period", "abc", "period=abc", "period"},
        {"--sliding-units", "cm", "sliding_units=cm", "sliding-units"},
        {"--threads", "0", "threads=0", "threads"},
        {"--threads", "2000", "threads=2000", "threads"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char api[512], cli[1024], want[1024];
        bac_api_period *h = NULL;
        assert_int_equal(bac_api_period_new(cases[i][2], NULL, 0, 0, &h, api, sizeof api),
                         BAC_EINPUT);
        assert_int_equal(run_stderr((const char *const[]){"run", cases[i][0], cases[i][1], NULL},
                                    cli, sizeof cli),
                         BAC_EXIT_INPUT);
        snprintf(want, sizeof want, "bacillaria run: error: --%s: %s\n", cases[i][3], api);
        if (strcmp(cli, want)) {
            print_error("%s %s: got '%s', want '%s'\n", cases[i][0], cases[i][1], cli, want);
            fail();
        }
    }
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

/* The time left of a progress bar (cli_util.c): rows whose cost grows as
 * size^3 (a sweep over N, the dense solve), done smallest first as a sweep
 * does them. After 60% of the rows, the model fitted to the rows done
 * predicts the rest to 10% (synthetic costs with +-5% noise); the plain
 * mean of the rows done (what the sweep said before: "36 s left" that
 * took 140 s) is off by more than half. Equal sizes give the plain mean,
 * and no row done gives no estimate. */
static void test_cost_model(void **state)
{
    (void)state;
    enum { ROWS = 40, DONE = 24 };
    double size[ROWS], secs[ROWS];
    double truth = 0.0, mean = 0.0;
    unsigned r = 12345u;
    for (int i = 0; i < ROWS; i++) {
        size[i] = 4 + i; /* N = 4 .. 43 */
        r = r * 1103515245u + 12345u;
        double noise = 1.0 + 0.05 * (2.0 * ((r >> 8) & 0xffff) / 65535.0 - 1.0);
        secs[i] = 2e-4 * size[i] * size[i] * size[i] * noise + 0.01;
        if (i >= DONE)
            truth += secs[i];
        else
            mean += secs[i] / DONE;
    }
    bac_cli_cost c = bac_cli_cost_fit(DONE, size, secs);
    double fitted = bac_cli_cost_predict(&c, ROWS - DONE, size + DONE);
    double plain = mean * (ROWS - DONE);
    print_message("cost model: p = %.3f; left %.2f s, predicted %.2f s (model), %.2f s (mean)\n",
                  c.p, truth, fitted, plain);
    assert_int_equal(c.n, DONE);
    assert_true(c.p > 2.0 && c.p <= 3.0);
    assert_true(fabs(fitted - truth) < 0.10 * truth);
    assert_true(fabs(plain - truth) > 0.5 * truth);
    assert_true(fabs(fitted - truth) < 0.2 * fabs(plain - truth));

    /* the bar's own estimate is the same model over its items */
    bac_cli_bar b;
    bac_cli_bar_begin(&b, "rows", ROWS, size);
    assert_true(bac_cli_bar_left(&b) < 0); /* nothing done: no estimate */
    for (int i = 0; i < DONE; i++)
        bac_cli_bar_step(&b, i, secs[i]);
    ASSERT_REL_LOCAL(bac_cli_bar_left(&b), fitted, 1e-12);
    bac_cli_bar_end(&b);

    /* equal sizes: the mean of the items done times the items left */
    double one[5] = {1, 1, 1, 1, 1}, t[3] = {2.0, 3.0, 4.0};
    c = bac_cli_cost_fit(3, one, t);
    ASSERT_REL_LOCAL(bac_cli_cost_predict(&c, 2, one), 6.0, 1e-12);
    bac_cli_bar_begin(&b, "frames", 5, NULL);
    for (int i = 0; i < 3; i++)
        bac_cli_bar_step(&b, i, t[i]);
    ASSERT_REL_LOCAL(bac_cli_bar_left(&b), 6.0, 1e-12);
    bac_cli_bar_end(&b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_defaults_and_values), cmocka_unit_test(test_optional_value),
        cmocka_unit_test(test_scene_and_own_rows),  cmocka_unit_test(test_errors),
        cmocka_unit_test(test_help),          cmocka_unit_test(test_cost_model),
        cmocka_unit_test(test_one_message_style), cmocka_unit_test(test_api_says_what_run_says),
        cmocka_unit_test(test_one_row_type),      cmocka_unit_test(test_sliding_owned_by_scene),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
