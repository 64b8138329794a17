/*
 * scene_flags.c: the scene parameters as command-line flags, for every
 * subcommand that takes a scene. The parameters come from the one table in
 * src/model/scene.c (bac_params: name, unit, range, default, help), so the
 * flags, the scene-file keys and --help always agree. This file holds the
 * row of --scene FILE (applied where it stands in argv, so flags after it
 * override it) and where the sliding data's rows (src/io/run_opts.h) are
 * stored while the option parser of cli_opts.c reads argv; it attaches
 * the sliding data once every flag is in (handed to the scene, which owns
 * them: src/model/scene.h), and prints the scene's part of --help from
 * those rows. It parses no argv itself.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "io/sliding_file.h"
#include "io/scene_file.h"
#include "model/kinds.h"
#include "model/sliding.h"

/* ---- sliding data (--sliding FILE|DIR, --period S, --sliding-units U) -- */

/* The rows' storage (src/io/run_opts.h), set while argv is read: the
 * flags as given, never data (the data go to the scene, which owns them). */
static struct {
    bac_sliding_opts given;
} sliding;

bac_sliding_opts *bac_cli_sliding(void) { return &sliding.given; }

/* --scene FILE: the file applied to the scene (field) where it stands. */
static bac_status read_scene(const char *text, void *field, bac_err *err)
{
    bac_status st = bac_scene_read_file(text, field, err);
    return st == BAC_EIO ? BAC_EINPUT : st;
}

const bac_param bac_cli_scene_rows[] = {
    {.name = "scene", .metavar = "FILE", .type = BAC_PARAM_CUSTOM, .parse = read_scene,
     .help = "read scene parameters from an INI file; flags after it\n"
             "override it"},
    {0}};

int bac_cli_sliding_attach(const char *cmd, bac_scene *scene)
{
    if (!sliding.given.path) {
        if (sliding.given.period > 0.0 || sliding.given.units_h)
            return bac_cli_error(cmd, BAC_EINPUT,
                                 "--period and --sliding-units describe a --sliding FILE, and "
                                 "none was given");
        if (bac_scene_sliding_data(scene) &&
            bac_sliding_of(scene)->sliding_table->interfaces != scene->nrods - 1) {
            /* a scene file's [sliding] data, and --nrods after it */
            char msg[BAC_ERR_LEN + 160];
            snprintf(msg, sizeof msg,
                     "nrods %d conflicts with the scene file's sliding data '%.300s', whose "
                     "header fixes N = %d (leave nrods out)",
                     scene->nrods, bac_sliding_of(scene)->sliding_table->source,
                     bac_sliding_of(scene)->sliding_table->interfaces + 1);
            return bac_cli_error(cmd, BAC_EINPUT, msg);
        }
        bac_err err;
        bac_status st = bac_scene_file_sliding_final(scene, &err); /* for the final aspect */
        return st ? bac_cli_error(cmd, st, err.msg) : BAC_CLI_GO;
    }
    bac_err err;
    bac_sliding_data *tab;
    /* N from the file's header; a --nrods that differs is refused */
    bac_status st = bac_sliding_file_read_for(sliding.given.path, scene, sliding.given.period,
                                              sliding.given.units_h, &tab, &err);
    if (st)
        return bac_cli_error(cmd, st, err.msg);
    bac_scene_take_sliding(scene, tab); /* a scene file's data, if any, released */
    return BAC_CLI_GO;
}

void bac_cli_sliding_args(char *buf, size_t cap)
{
    if (!cap)
        return;
    buf[0] = '\0';
    if (!sliding.given.path)
        return;
    /* a path of plain characters as it is, any other in single quotes */
    const char *safe = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_./-+,:=@%";
    char q[4200];
    size_t n = 0;
    if (*sliding.given.path && strspn(sliding.given.path, safe) == strlen(sliding.given.path)) {
        n = (size_t)snprintf(q, sizeof q, "%s", sliding.given.path);
    } else {
        q[n++] = '\'';
        for (const char *c = sliding.given.path; *c && n + 6 < sizeof q; c++) {
            if (*c == '\'') {
                memcpy(q + n, "'\\''", 4);
                n += 4;
            } else {
                q[n++] = *c;
            }
        }
        q[n++] = '\'';
        q[n] = '\0';
    }
    char num[32];
    int k = snprintf(buf, cap, "--sliding %s", q);
    if (k > 0 && (size_t)k < cap && sliding.given.period > 0.0)
        k += snprintf(buf + k, cap - (size_t)k, " --period %s",
                      bac_format_double(num, sliding.given.period));
    if (k > 0 && (size_t)k < cap && sliding.given.units_h)
        snprintf(buf + k, cap - (size_t)k, " --sliding-units h");
}

/* One parameter's help: its text, unit, default and range in one line. */
static void param_text(const bac_param *p, char *text, size_t n)
{
    char def[64], range[80];
    if (p->type == BAC_PARAM_WAVEFORM) {
        snprintf(def, sizeof def, "%s", p->def_text);
        snprintf(range, sizeof range, "at most %d harmonics", BAC_WAVEFORM_MAX);
    } else if (p->choices) {
        /* the default is a word of the list */
        bac_choice_word(p->choices, (int)p->def, def, sizeof def);
        snprintf(range, sizeof range, "one of %s", p->choices);
    } else {
        if (p->auto_allowed)
            snprintf(def, sizeof def, "auto");
        else
            snprintf(def, sizeof def, "%g", p->def);
        snprintf(range, sizeof range, "range %c%.10g, %.10g%c", p->min_open ? '(' : '[',
                 p->min, p->max, p->max_open ? ')' : ']');
    }
    char unit[32] = "";
    if (strcmp(p->unit, "1"))
        snprintf(unit, sizeof unit, ", in %s", p->unit);
    snprintf(text, n, "%s%s; default %s, %s", p->help, unit, def, range);
}

/* The flag on its own line, the text wrapped at 78 columns below it. */
static void print_wrapped(FILE *f, const char *flag, const char *t)
{
    fprintf(f, "  %s\n", flag);
    while (*t) {
        int w = (int)strlen(t);
        if (w > 53) {
            w = 53;
            while (w > 0 && t[w] != ' ')
                w--;
            if (w == 0)
                w = 53;
        }
        fprintf(f, "  %-22s %.*s\n", "", w, t);
        t += w;
        while (*t == ' ')
            t++;
    }
}

void bac_cli_scene_help_print(bac_cli_scene_help how, FILE *f)
{
    size_t np;
    const bac_param *ps = bac_params(&np);
    if (how == BAC_CLI_SCENE_FULL) {
        fprintf(f, "scene (also keys of a --scene file, in a [scene] section):\n");
        for (size_t i = 0; i < np; i++) {
            char flag[64], text[512];
            if (ps[i].bare)
                snprintf(flag, sizeof flag, "--%s[=%s]", ps[i].name, ps[i].metavar);
            else
                snprintf(flag, sizeof flag, "--%s %s", ps[i].name, ps[i].metavar);
            param_text(&ps[i], text, sizeof text);
            print_wrapped(f, flag, text);
        }
        fprintf(f, "\n");
    } else if (how == BAC_CLI_SCENE_BRIEF) {
        fprintf(f, "scene (as bacillaria run; see bacillaria run --help for ranges):\n");
        for (size_t i = 0; i < np; i++)
            fprintf(f, "  --%-20s %s\n", ps[i].name, ps[i].help);
    } else {
        return;
    }
    for (const bac_param *r = bac_cli_scene_rows; r->name; r++)
        bac_cli_help_row(f, r);
    for (const bac_param *r = bac_sliding_rows; r->name; r++)
        bac_cli_help_row(f, r);
}
