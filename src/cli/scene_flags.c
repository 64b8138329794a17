/*
 * scene_flags.c: the scene parameters as command-line flags, for every
 * subcommand that takes a scene. The parameters come from the one table in
 * src/model/scene.c (bac_params: name, unit, range, default, help), so the
 * flags, the scene-file keys and --help always agree; this file applies one
 * flag or one --scene FILE to a scene (the option parser of cli_opts.c
 * calls it in command-line order, so flags after --scene override it) and
 * prints the scene's part of --help. It parses no argv itself.
 */
#include <stdio.h>
#include <string.h>

#include "cli/cli.h"
#include "io/scene_file.h"

int bac_cli_scene_set(const char *cmd, const bac_param *p, const char *text, bac_scene *scene)
{
    bac_err err;
    bac_status st = bac_scene_set(scene, p, text, &err);
    if (!st)
        return BAC_EXIT_OK;
    char msg[BAC_ERR_LEN + 128];
    snprintf(msg, sizeof msg, "--%s: %s", p->name, err.msg);
    return bac_cli_error(cmd, st, msg);
}

int bac_cli_scene_file(const char *cmd, const char *path, bac_scene *scene)
{
    bac_err err;
    bac_status st = bac_scene_read_file(path, scene, &err);
    return st ? bac_cli_error(cmd, st == BAC_EIO ? BAC_EINPUT : st, err.msg) : BAC_EXIT_OK;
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
        const char *c = p->choices;
        for (int k = 0; k < (int)p->def && strchr(c, '|'); k++)
            c = strchr(c, '|') + 1;
        snprintf(def, sizeof def, "%.*s", (int)strcspn(c, "|"), c);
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
            snprintf(flag, sizeof flag, "--%s %s", ps[i].name, ps[i].metavar);
            param_text(&ps[i], text, sizeof text);
            print_wrapped(f, flag, text);
        }
        fprintf(f, "\n"
                   "  --scene FILE           read scene parameters from an INI file; flags "
                   "after it\n"
                   "                         override it\n");
    } else if (how == BAC_CLI_SCENE_BRIEF) {
        fprintf(f, "scene (as bacillaria run; see bacillaria run --help for ranges):\n");
        for (size_t i = 0; i < np; i++)
            fprintf(f, "  --%-20s %s\n", ps[i].name, ps[i].help);
        fprintf(f, "  --%-20s read scene parameters from an INI file; later flags override "
                   "it\n",
                "scene FILE");
    }
}
