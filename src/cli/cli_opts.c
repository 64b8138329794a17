/*
 * cli_opts.c: the option-table mechanism every subcommand uses (docs/hacking.md
 * "one table per command", after redis config.c): a command describes each of its options
 * in one row of a table of bac_param (src/core/param.h, the scene
 * parameters' row type); this file turns the tables into getopt_long
 * options: the command's, then for commands that take a scene the scene's
 * parameters (src/model/scene.h), --scene FILE and the sliding data's
 * flags (src/io/run_opts.h), each table with the struct its offsets point
 * into. It reads argv in order, stores every value with the one store of
 * every row (bac_param_set; bac_scene_set for the scene's, which also
 * notes it given) and prints --help from the same rows.
 *
 * The errors are one line on stderr, exit status 2: a bad value, said as
 * "--NAME: " and the row's message ("--threads: threads must be >= 1, got
 * 0", "--format: format must be one of text|json, got 'xml'"; a CUSTOM
 * row's parser writes its whole line), a flag without its value, an
 * unknown flag, a stray argument. A command's own row named like a scene
 * parameter takes its place (sweep's ranges). An unknown flag within two
 * edits of one of the command's names is answered with that name:
 * "unknown flag '--nlamda': did you mean --nlambda?".
 * What the values mean is the commands' business, not this file's.
 */
#include <assert.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "model/kinds.h"
#include "io/version.h"

/* The tables argv is read with, in order, each with the struct its
 * offsets point into; getopt_long's value for row i of table t is
 * ROWS_PER * (t + 1) + i. */
enum { T_CMD, T_PARAMS, T_SCENE, T_SLIDING, NTABLES, ROWS_PER = 1000, MAX_OPTS = 256,
       HELP_COL = 22 };

typedef struct {
    const bac_param *rows;
    size_t n;
    void *base;
} table;

static size_t count_rows(const bac_param *rows)
{
    size_t n = 0;
    while (rows[n].name)
        n++;
    return n;
}

/* The tables of cmd; those of the scene only with_scene (else empty). */
static void tables(const bac_cli_cmd *cmd, void *settings, bac_scene *scene, int with_scene,
                   table *t)
{
    t[T_CMD] = (table){cmd->opts, count_rows(cmd->opts), settings};
    size_t np = 0;
    const bac_param *ps = bac_params(&np);
    t[T_PARAMS] = (table){ps, with_scene ? np : 0, scene};
    t[T_SCENE] = (table){bac_cli_scene_rows, with_scene ? count_rows(bac_cli_scene_rows) : 0,
                         scene};
    t[T_SLIDING] = (table){bac_sliding_rows, with_scene ? count_rows(bac_sliding_rows) : 0,
                           bac_cli_sliding()};
}

/* Whether a table before t has a row called name. */
static int taken(const table *tabs, int t, const char *name)
{
    for (int u = 0; u < t; u++)
        for (size_t i = 0; i < tabs[u].n; i++)
            if (!strcmp(tabs[u].rows[i].name, name))
                return 1;
    return 0;
}

/* The getopt_long options of every table. */
static void build_options(const table *tabs, struct option *o)
{
    size_t n = 0;
    for (int t = 0; t < NTABLES; t++)
        for (size_t i = 0; i < tabs[t].n; i++) {
            const bac_param *r = &tabs[t].rows[i];
            if (taken(tabs, t, r->name))
                continue;
            assert(n + 1 < MAX_OPTS && i < ROWS_PER && "more flags than MAX_OPTS");
            bac_param_type ty = r->type;
            int has = ty == BAC_PARAM_FLAG || ty == BAC_PARAM_HELP || ty == BAC_PARAM_VERSION
                          ? no_argument
                      : r->bare ? optional_argument
                                : required_argument;
            o[n++] = (struct option){r->name, has, NULL, ROWS_PER * (t + 1) + (int)i};
        }
    o[n] = (struct option){NULL, 0, NULL, 0};
}

const bac_param *bac_cli_row(const bac_cli_cmd *cmd, const char *name)
{
    table tabs[NTABLES];
    tables(cmd, NULL, NULL, cmd->scene != BAC_CLI_SCENE_NONE, tabs);
    for (int t = 0; t < NTABLES; t++)
        for (size_t i = 0; i < tabs[t].n; i++)
            if (!strcmp(tabs[t].rows[i].name, name))
                return &tabs[t].rows[i];
    return NULL;
}

/* Store text as row r's value in table t's struct; 0 or the error's exit
 * status (printed: "--NAME: " and the row's message). */
static int store(const char *cmd, const table *t, int is_scene, const bac_param *r,
                 const char *text)
{
    bac_err err;
    bac_status st = is_scene ? bac_scene_set(t->base, r, text, &err)
                             : bac_param_set(r, t->base, text, &err);
    if (!st)
        return BAC_EXIT_OK;
    if (r->type == BAC_PARAM_CUSTOM) /* its parser wrote the whole line */
        return bac_cli_error(cmd, st, err.msg);
    char msg[BAC_ERR_LEN + 128];
    snprintf(msg, sizeof msg, "--%s: %s", r->name, err.msg);
    return bac_cli_error(cmd, st, msg);
}

/* One option getopt_long returned: BAC_CLI_GO, or the exit status. */
static int one_option(const bac_cli_cmd *cmd, const table *tabs, int c, int argc, char **argv)
{
    int t = c / ROWS_PER - 1;
    const bac_param *r = &tabs[t].rows[c % ROWS_PER];
    if (r->type == BAC_PARAM_HELP) {
        bac_cli_help(cmd, stdout);
        return BAC_EXIT_OK;
    }
    if (r->type == BAC_PARAM_VERSION) {
        printf("bacillaria %s\n", BAC_VERSION);
        return BAC_EXIT_OK;
    }
    const char *text = optarg;
    if (r->optional && !text && optind < argc && argv[optind][0] != '-')
        text = argv[optind++]; /* --table FILE as well as --table=FILE */
    int st = store(cmd->name, &tabs[t], t == T_PARAMS, r, text);
    return st ? st : BAC_CLI_GO;
}

/* The edit distance between a and b[0..nb) (optimal string alignment:
 * insertions, deletions, substitutions and swaps of two neighbours each
 * cost 1), capped at 9 for names longer than 63 characters. */
static int edit_distance(const char *a, const char *b, size_t nb)
{
    size_t na = strlen(a);
    if (na > 63 || nb > 63)
        return 9;
    int d[64][64];
    for (size_t i = 0; i <= na; i++)
        d[i][0] = (int)i;
    for (size_t j = 0; j <= nb; j++)
        d[0][j] = (int)j;
    for (size_t i = 1; i <= na; i++)
        for (size_t j = 1; j <= nb; j++) {
            int sub = d[i - 1][j - 1] + (a[i - 1] != b[j - 1]);
            int del = d[i - 1][j] + 1, ins = d[i][j - 1] + 1;
            int v = sub < del ? sub : del;
            v = v < ins ? v : ins;
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] &&
                d[i - 2][j - 2] + 1 < v)
                v = d[i - 2][j - 2] + 1;
            d[i][j] = v;
        }
    return d[na][nb];
}

/* The option nearest to the mistyped flag given ("--nlamda=0.3"): within
 * 2 edits and at most a third of its letters, so "--frob" suggests
 * nothing; NULL when none is that near or two are equally near. */
static const char *nearest_flag(const struct option *o, const char *given)
{
    if (strncmp(given, "--", 2) != 0)
        return NULL;
    given += 2;
    size_t n = strcspn(given, "=");
    const char *best = NULL;
    int best_d = 99, ties = 0;
    for (size_t i = 0; o[i].name; i++) {
        int d = edit_distance(o[i].name, given, n);
        if (d < best_d) {
            best = o[i].name;
            best_d = d;
            ties = 0;
        } else if (d == best_d) {
            ties++;
        }
    }
    if (!best || ties || best_d > 2 || 3 * best_d > (int)strlen(best))
        return NULL;
    return best;
}

static int bad_flag(const char *cmd, int c, char **argv, const struct option *o)
{
    char msg[512];
    const char *near = c == ':' ? NULL : nearest_flag(o, argv[optind - 1]);
    if (c == ':')
        snprintf(msg, sizeof msg, "flag '%.200s' needs a value", argv[optind - 1]);
    else if (near)
        snprintf(msg, sizeof msg,
                 "unknown flag '%.200s': did you mean --%s? (see bacillaria %s --help)",
                 argv[optind - 1], near, cmd);
    else
        snprintf(msg, sizeof msg, "unknown flag '%.200s' (see bacillaria %s --help)",
                 argv[optind - 1], cmd);
    return bac_cli_error(cmd, BAC_EINPUT, msg);
}

/* After the flags: the body kind's own defaults for what was not given, a
 * note for given flags the body ignores, then the sliding data. */
static int scene_done(const char *cmd, bac_scene *scene)
{
    bac_err err;
    if (bac_scene_kind_defaults(scene, &err))
        return bac_cli_error(cmd, BAC_EINPUT, err.msg);
    char unused[256];
    bac_scene_unused(scene, unused, sizeof unused);
    if (unused[0]) {
        const bac_body_kind *k = bac_scene_kind(scene);
        fprintf(stderr, "bacillaria %s: note: body %s does not use %s (ignored)\n", cmd,
                k ? k->name : "?", unused);
    }
    return bac_cli_sliding_attach(cmd, scene);
}

/* The defaults of the rows that have them as text, before argv (the
 * scene's own come from bac_scene_defaults, the caller's). */
static int defaults(const char *cmd, const table *tabs)
{
    *bac_cli_sliding() = (bac_sliding_opts){0}; /* forget an earlier parse's */
    for (int t = 0; t < NTABLES; t++)
        for (size_t i = 0; i < tabs[t].n && t != T_PARAMS; i++) {
            const bac_param *r = &tabs[t].rows[i];
            int st = r->def_text ? store(cmd, &tabs[t], 0, r, r->def_text) : 0;
            if (st)
                return st;
        }
    return BAC_EXIT_OK;
}

static int parse_argv(const bac_cli_cmd *cmd, int argc, char **argv, void *settings,
                      bac_scene *scene)
{
    struct option o[MAX_OPTS];
    table tabs[NTABLES];
    tables(cmd, settings, scene, scene != NULL, tabs);
    build_options(tabs, o);
    int st = defaults(cmd->name, tabs);
    if (st)
        return st;
    opterr = 0;
    optind = 1;
    for (;;) {
        int c = getopt_long(argc, argv, ":", o, NULL);
        if (c == ':' || c == '?')
            return bad_flag(cmd->name, c, argv, o);
        if (c != -1) {
            st = one_option(cmd, tabs, c, argc, argv);
            if (st != BAC_CLI_GO)
                return st;
            continue;
        }
        if (optind >= argc)
            return scene ? scene_done(cmd->name, scene) : BAC_CLI_GO;
        char msg[512];
        snprintf(msg, sizeof msg, "unexpected argument '%.200s' (see bacillaria %s --help)",
                 argv[optind], cmd->name);
        return bac_cli_error(cmd->name, BAC_EINPUT, msg);
    }
}

int bac_cli_parse(const bac_cli_cmd *cmd, int argc, char **argv, void *settings,
                  bac_scene *scene)
{
    int st = parse_argv(cmd, argc, argv, settings, scene);
    if (scene && st != BAC_CLI_GO)
        bac_scene_clear(scene); /* the command stops here: it keeps no data */
    return st;
}

/* One row of --help: the flag, then its lines (and default) in a column. */
void bac_cli_help_row(FILE *f, const bac_param *r)
{
    char flag[128], text[1024];
    const char *value = r->metavar ? r->metavar : r->choices;
    const char *def = r->def_text ? r->def_text : r->optional ? r->bare : NULL;
    snprintf(flag, sizeof flag, "--%s%s%s", r->name, value ? " " : "", value ? value : "");
    if (!*r->help) {
        fprintf(f, "  %s\n", flag);
        return;
    }
    snprintf(text, sizeof text, "%s", r->help);
    if (def) {
        const char *last = strrchr(text, '\n');
        size_t len = strlen(last ? last + 1 : text) + strlen(def) + 11;
        size_t used = strlen(text);
        snprintf(text + used, sizeof text - used, "%s(default %s)", len > 53 ? "\n" : " ",
                 def);
    }
    const char *t = text;
    if (strlen(flag) > HELP_COL)
        fprintf(f, "  %s\n", flag);
    for (int first = strlen(flag) <= HELP_COL; *t; first = 0) {
        int w = (int)strcspn(t, "\n");
        fprintf(f, "  %-*s %.*s\n", HELP_COL, first ? flag : "", w, t);
        t += w + (t[w] == '\n');
    }
}

void bac_cli_help(const bac_cli_cmd *cmd, FILE *f)
{
    fputs(cmd->usage, f);
    bac_cli_scene_help_print(cmd->scene, f);
    for (size_t i = 0; cmd->opts[i].name; i++) {
        if (!cmd->opts[i].help)
            continue;
        if (cmd->opts[i].group)
            fprintf(f, "\n%s:\n", cmd->opts[i].group);
        bac_cli_help_row(f, &cmd->opts[i]);
    }
    if (cmd->epilogue)
        fputs(cmd->epilogue, f);
}
