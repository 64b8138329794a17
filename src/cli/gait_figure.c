/*
 * gait_figure.c: runs gnuplot on assets/gnuplot/gait.gp (and gait_pareto.gp)
 * for the figures of `bacillaria gait` (gait_figure.h), the way
 * cmd_stability.c draws its figure: the script found through $BAC_ASSETS or
 * bac_cli_find_data, run without a shell (bac_cli_gnuplot) with the folder
 * and the search's numbers in one -e expression, e.g.
 *
 *   dir='D'; family='phases'; objective='eta'; baseline=0.00985;
 *   best=0.0102; nlambda=0.1936; alpha=0.6; nrods=16
 *
 * Numbers are written %.10g; one that is not finite is passed as gnuplot's
 * NaN. A folder, family or objective with a single quote cannot be quoted
 * for gnuplot: that figure is skipped and the output says so. One line on
 * stdout per figure; a missing gnuplot or script, or a failing gnuplot, is
 * reported and never fails the command (the CSVs are written already).
 */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli/cli.h"
#include "cli/gait_figure.h"

/* The gnuplot script NAME, found like every data file (bac_cli_find_data;
 * $BAC_ASSETS is still honoured for the assets folder). */
static int find_script(const char *name, char *path, size_t n)
{
    const char *env = getenv("BAC_ASSETS");
    struct stat sb;
    if (env && *env) {
        snprintf(path, n, "%s/gnuplot/%s", env, name);
        if (!stat(path, &sb))
            return 1;
    }
    char rel[128];
    snprintf(rel, sizeof rel, "assets/gnuplot/%s", name);
    return bac_cli_find_data(rel, path, n);
}

/* "name=value; " with %.10g, or NaN for a value gnuplot cannot read. */
static size_t put_number(char *s, size_t n, const char *name, double v)
{
    int k = isfinite(v) ? snprintf(s, n, "; %s=%.10g", name, v) : snprintf(s, n, "; %s=NaN", name);
    return k < 0 ? 0 : (size_t)k < n ? (size_t)k : n - 1;
}

/* One figure: SCRIPT on DIR, writing DIR/OUT.png and DIR/OUT.pdf. */
static void figure(const char *dir, const bac_gait_figure *f, const char *script_name,
                   const char *out)
{
    const char *family = f->family ? f->family : "";
    const char *objective = f->objective ? f->objective : "";
    char script[PATH_MAX + 64];
    if (strchr(dir, '\'') || strchr(family, '\'') || strchr(objective, '\'')) {
        printf("figure: SKIPPED (%s: the folder, family or objective name contains a quote "
               "gnuplot cannot take); the CSVs are written\n", out);
        return;
    }
    if (!find_script(script_name, script, sizeof script)) {
        printf("figure: SKIPPED (assets/gnuplot/%s not found; set BAC_ASSETS); "
               "the CSVs are written\n", script_name);
        return;
    }
    char expr[PATH_MAX + 512];
    size_t k = (size_t)snprintf(expr, sizeof expr, "dir='%s'; family='%s'; objective='%s'", dir,
                                family, objective);
    if (k >= sizeof expr) {
        printf("figure: SKIPPED (%s: the folder name is too long); the CSVs are written\n", out);
        return;
    }
    k += put_number(expr + k, sizeof expr - k, "baseline", f->baseline);
    k += put_number(expr + k, sizeof expr - k, "best", f->best);
    k += put_number(expr + k, sizeof expr - k, "nlambda", f->nlambda);
    k += put_number(expr + k, sizeof expr - k, "alpha", f->alpha);
    snprintf(expr + k, sizeof expr - k, "; nrods=%d; from=%d", f->nrods, f->from ? 1 : 0);
    bac_cli_gnuplot_figure(script, expr, "", dir, out);
}

void bac_gait_figures(const char *dir, const bac_gait_figure *f)
{
    figure(dir, f, "gait.gp", "gait");
    if (f->pareto)
        figure(dir, f, "gait_pareto.gp", "pareto");
}
