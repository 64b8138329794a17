/*
 * cli_opts.c: the option-table mechanism every subcommand uses (docs/hacking.md
 * "one table per command", after redis config.c): a command describes each of its options
 * in one row of a bac_opt table (cli.h); this file turns the table into
 * getopt_long options (adding the scene parameters of src/model/scene.h and
 * --scene FILE for commands that take a scene), reads argv in order into
 * the command's settings struct, checks every value against its row and
 * prints the range errors and --help from the same rows.
 *
 * The errors are one line on stderr, exit status 2: a value out of its
 * row's range ("--threads must be in [1, 1024], got 0"), a word not among a
 * row's choices ("--format must be text or json, got 'xml'"), a flag
 * without its value, an unknown flag, a stray argument. A command's own
 * row named like a scene parameter takes its place (sweep's ranges). An
 * unknown flag within two edits of one of the command's names is answered
 * with that name: "unknown flag '--nlamda': did you mean --nlambda?".
 * What the values mean is the commands' business, not this file's.
 */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "model/kinds.h"
#include "io/version.h"

/* getopt_long values: a row of the command's table, a scene parameter
 * (index into bac_params()), --scene. */
enum {
    OPT_OWN = 1000,
    OPT_PARAM = 2000,
    OPT_SCENE = 3000,
    OPT_SLIDING,       /* --sliding FILE, --period S, --sliding-units U: the  */
    OPT_PERIOD,        /* sliding data, read once every flag is in (nrods may */
    OPT_SLIDING_UNITS, /* come later): bac_cli_sliding_attach */
    MAX_OPTS = 128,
    HELP_COL = 22
};

static int own_row(const bac_opt *opts, const char *name)
{
    for (size_t i = 0; opts[i].name; i++)
        if (!strcmp(opts[i].name, name))
            return 1;
    return 0;
}

/* The getopt_long options of the table, then of the scene (with_scene). */
static void build_options(const bac_opt *opts, int with_scene, struct option *o)
{
    size_t n = 0;
    for (size_t i = 0; opts[i].name && n + 3 < MAX_OPTS; i++) {
        bac_opt_type t = opts[i].type;
        int has = t == BAC_OPT_FLAG || t == BAC_OPT_HELP || t == BAC_OPT_VERSION
                      ? no_argument
                  : opts[i].optional ? optional_argument
                                     : required_argument;
        o[n++] = (struct option){opts[i].name, has, NULL, OPT_OWN + (int)i};
    }
    if (with_scene) {
        size_t np;
        const bac_param *ps = bac_params(&np);
        for (size_t i = 0; i < np && n + 2 < MAX_OPTS; i++)
            if (!own_row(opts, ps[i].name))
                o[n++] = (struct option){ps[i].name,
                                         ps[i].bare ? optional_argument : required_argument,
                                         NULL, OPT_PARAM + (int)i};
        o[n++] = (struct option){"scene", required_argument, NULL, OPT_SCENE};
        o[n++] = (struct option){"sliding", required_argument, NULL, OPT_SLIDING};
        o[n++] = (struct option){"period", required_argument, NULL, OPT_PERIOD};
        o[n++] = (struct option){"sliding-units", required_argument, NULL, OPT_SLIDING_UNITS};
    }
    o[n] = (struct option){NULL, 0, NULL, 0};
}

/* A bound as people write it: 2, 0.5, 1e-2, 1e6. */
static void fmt_bound(double v, char *buf, size_t n)
{
    snprintf(buf, n, "%g", v);
    if (v != 0 && fabs(v) < 0.1 && !strchr(buf, 'e')) {
        int e = (int)floor(log10(fabs(v)));
        snprintf(buf, n, "%ge%d", v / pow(10, e), e);
        return;
    }
    char *e = strchr(buf, 'e');
    if (!e)
        return;
    /* "1e+06" -> "1e6", "1e-05" -> "1e-5" */
    char *d = e + 1, *s = e + 1;
    if (*s == '+')
        s++;
    else if (*s == '-')
        *d++ = *s++;
    while (*s == '0' && s[1])
        s++;
    memmove(d, s, strlen(s) + 1);
}

static int range_error(const char *cmd, const bac_opt *r, const char *text)
{
    char lo[32], hi[32], msg[512];
    fmt_bound(r->min, lo, sizeof lo);
    fmt_bound(r->max, hi, sizeof hi);
    snprintf(msg, sizeof msg, "--%s must be in %c%s, %s%c%s%s, got %.200s", r->name,
             r->min_open ? '(' : '[', lo, hi, r->max_open ? ')' : ']', r->why ? " " : "",
             r->why ? r->why : "", text);
    return bac_cli_error(cmd, BAC_EINPUT, msg);
}

static int in_range(const bac_opt *r, double v)
{
    return (r->min_open ? v > r->min : v >= r->min) && (r->max_open ? v < r->max : v <= r->max);
}

/* The index of text among the row's words, or the error "a, b or c". */
static int choose(const char *cmd, const bac_opt *r, const char *text, int *index)
{
    char words[256] = "";
    const char *w = r->choices;
    for (int k = 0;; k++) {
        size_t len = strcspn(w, "|");
        if (len == strlen(text) && !strncmp(w, text, len)) {
            *index = k;
            return BAC_EXIT_OK;
        }
        size_t used = strlen(words);
        snprintf(words + used, sizeof words - used, "%s%.*s",
                 k == 0 ? "" : w[len] ? ", " : " or ", (int)len, w);
        if (!w[len])
            break;
        w += len + 1;
    }
    char msg[512];
    snprintf(msg, sizeof msg, "--%s must be %s, got '%.200s'", r->name, words, text);
    return bac_cli_error(cmd, BAC_EINPUT, msg);
}

/* Store text as row r's value in settings; 0 or the error's exit status. */
static int store(const char *cmd, const bac_opt *r, const char *text, void *settings)
{
    void *field = (char *)settings + r->offset;
    bac_err err;
    bac_status st = BAC_OK;
    int iv;
    double dv;
    switch (r->type) {
    case BAC_OPT_FLAG:
        *(int *)field = 1;
        break;
    case BAC_OPT_STR:
        *(const char **)field = text;
        break;
    case BAC_OPT_INT:
        if ((st = bac_parse_int(text, r->name, &iv, &err)))
            break;
        if (!in_range(r, iv))
            return range_error(cmd, r, text);
        *(int *)field = iv;
        break;
    case BAC_OPT_DOUBLE:
        if ((st = bac_parse_double(text, r->name, &dv, &err)))
            break;
        if (!in_range(r, dv))
            return range_error(cmd, r, text);
        *(double *)field = dv;
        break;
    case BAC_OPT_CHOICE:
        if (choose(cmd, r, text, &iv))
            return BAC_EXIT_INPUT;
        *(int *)field = iv;
        break;
    case BAC_OPT_CUSTOM:
        st = r->parse(text, field, &err);
        break;
    case BAC_OPT_HELP:
    case BAC_OPT_VERSION:
        break;
    }
    return st ? bac_cli_error(cmd, st, err.msg) : BAC_EXIT_OK;
}

/* A row of the command's own: BAC_CLI_GO, or the exit status. */
static int own_option(const bac_cli_cmd *cmd, const bac_opt *r, int argc, char **argv,
                      void *settings)
{
    if (r->type == BAC_OPT_HELP) {
        bac_cli_help(cmd, stdout);
        return BAC_EXIT_OK;
    }
    if (r->type == BAC_OPT_VERSION) {
        printf("bacillaria %s\n", BAC_VERSION);
        return BAC_EXIT_OK;
    }
    const char *text = optarg;
    if (r->optional && !text) /* --table FILE as well as --table=FILE */
        text = optind < argc && argv[optind][0] != '-' ? argv[optind++] : r->def;
    int st = store(cmd->name, r, text, settings);
    return st ? st : BAC_CLI_GO;
}

/* One option getopt_long returned: BAC_CLI_GO, or the exit status. */
static int one_option(const bac_cli_cmd *cmd, int c, int argc, char **argv, void *settings,
                      bac_scene *scene)
{
    size_t np;
    int st;
    if (c >= OPT_PARAM && c < OPT_SCENE)
        st = bac_cli_scene_set(cmd->name, &bac_params(&np)[c - OPT_PARAM], optarg, scene);
    else if (c == OPT_SCENE)
        st = bac_cli_scene_file(cmd->name, optarg, scene);
    else if (c >= OPT_SLIDING && c <= OPT_SLIDING_UNITS)
        st = bac_cli_sliding_flag(cmd->name, c - OPT_SLIDING, optarg);
    else
        return own_option(cmd, &cmd->opts[c - OPT_OWN], argc, argv, settings);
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

int bac_cli_parse(const bac_cli_cmd *cmd, int argc, char **argv, void *settings,
                  bac_scene *scene)
{
    struct option o[MAX_OPTS];
    build_options(cmd->opts, scene != NULL, o);
    for (size_t i = 0; cmd->opts[i].name; i++) {
        const bac_opt *r = &cmd->opts[i];
        int st = r->def && !r->optional ? store(cmd->name, r, r->def, settings) : 0;
        if (st)
            return st;
    }
    opterr = 0;
    optind = 1;
    bac_cli_sliding_flag(NULL, -1, NULL); /* forget an earlier parse's */
    for (;;) {
        int c = getopt_long(argc, argv, ":", o, NULL);
        if (c == ':' || c == '?')
            return bad_flag(cmd->name, c, argv, o);
        if (c != -1) {
            int st = one_option(cmd, c, argc, argv, settings, scene);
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

/* One row of --help: the flag, then its lines (and default) in a column. */
static void print_row(FILE *f, const bac_opt *r)
{
    char flag[128], text[1024];
    const char *value = r->metavar ? r->metavar : r->type == BAC_OPT_CHOICE ? r->choices : NULL;
    snprintf(flag, sizeof flag, "--%s%s%s", r->name, value ? " " : "", value ? value : "");
    if (!*r->help) {
        fprintf(f, "  %s\n", flag);
        return;
    }
    snprintf(text, sizeof text, "%s", r->help);
    if (r->def) {
        const char *last = strrchr(text, '\n');
        size_t len = strlen(last ? last + 1 : text) + strlen(r->def) + 11;
        size_t used = strlen(text);
        snprintf(text + used, sizeof text - used, "%s(default %s)", len > 53 ? "\n" : " ",
                 r->def);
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
        print_row(f, &cmd->opts[i]);
    }
    if (cmd->epilogue)
        fputs(cmd->epilogue, f);
}
