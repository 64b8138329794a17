/*
 * cmd_figures.c: `bacillaria figures [--from DIR] [--quality Q] --out DIR`,
 * the sweep figures of MODEL.md section 8 (PNG and PDF) drawn by gnuplot
 * from a sweep's CSV with assets/gnuplot/figures.gp (restyle it there).
 *
 * With --from, DIR/sweep.csv is plotted as it is. Without, the sweep the
 * figures need is run first into OUT/sweep (N_lambda 0:2:0.05 for N = 10,
 * 16, 20, 30, 40, 50, 60 at L_r/h = 8.7, at the given quality; restartable
 * like any sweep). Figures so far: 1 (Omega_max), 2 (U_swim with the
 * backward and forward ranges shaded), 3a (U_swim, U1_swim, U2_swim and
 * RFT's U1 for N = 16) and 4a (eta); the insets, the eta_max map and the
 * aspect-ratio and flagellum curves of figure 4 are still to come.
 */
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli/cli.h"
#include "io/output.h"

int bac_cmd_figures(int argc, char **argv)
{
    const char *cmd = "figures";
    const char *from = NULL, *out = NULL, *quality = "standard";
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--from") && i + 1 < argc)
            from = argv[++i];
        else if (!strcmp(argv[i], "--out") && i + 1 < argc)
            out = argv[++i];
        else if (!strcmp(argv[i], "--quality") && i + 1 < argc)
            quality = argv[++i];
        else if (!strcmp(argv[i], "--help")) {
            printf("usage: bacillaria figures [--from DIR] [--quality preview|standard|fine] "
                   "--out DIR\n\n"
                   "The figures of the model's section 8 as PNG and PDF, drawn by gnuplot with\n"
                   "assets/gnuplot/figures.gp from DIR/sweep.csv (--from), or from a sweep run\n"
                   "first into OUT/sweep (N_lambda 0:2:0.05, N = 10, 16, 20..60 step 10,\n"
                   "L_r/h = 8.7).\n");
            return BAC_EXIT_OK;
        } else {
            char msg[600];
            snprintf(msg, sizeof msg, "unknown flag or missing value '%.500s'", argv[i]);
            return bac_cli_error(cmd, BAC_EINPUT, msg);
        }
    }
    if (!out)
        return bac_cli_error(cmd, BAC_EINPUT, "--out DIR is required");
    bac_err err;
    if (bac_out_prepare_dir(out, &err))
        return bac_cli_error(cmd, BAC_EINPUT, err.msg);
    char data[PATH_MAX], csv[PATH_MAX + 16], script[PATH_MAX];
    if (from) {
        snprintf(data, sizeof data, "%s", from);
    } else {
        snprintf(data, sizeof data, "%s/sweep", out);
        struct stat sb;
        char json[PATH_MAX + 16];
        snprintf(json, sizeof json, "%s/sweep.json", data);
        int resume = stat(json, &sb) == 0;
        char *args[] = {"sweep", "--nlambda", "0:2:0.05", "--nrods", "10,16,20:60:10",
                        "--aspect", "8.7", "--quality", (char *)quality, "--out", data,
                        resume ? "--resume" : NULL, NULL};
        int n = resume ? 12 : 11;
        int st = bac_cmd_sweep(n, args);
        if (st)
            return st;
    }
    snprintf(csv, sizeof csv, "%s/sweep.csv", data);
    if (access(csv, R_OK) != 0) {
        char msg[PATH_MAX + 64];
        snprintf(msg, sizeof msg, "cannot read '%s'", csv);
        return bac_cli_error(cmd, BAC_EINPUT, msg);
    }
    if (!bac_cli_find_data("assets/gnuplot/figures.gp", script, sizeof script))
        return bac_cli_error(cmd, BAC_EINPUT,
                             "cannot find assets/gnuplot/figures.gp (set BAC_DATA)");
    char expr[2 * PATH_MAX + 32];
    snprintf(expr, sizeof expr, "dir='%s'; out='%s'", data, out);
    int code = bac_cli_gnuplot(script, expr);
    if (code != 0) {
        char msg[128];
        snprintf(msg, sizeof msg, "gnuplot failed (status %d; is gnuplot installed? "
                                  "scripts/install-deps)",
                 code);
        return bac_cli_error(cmd, code == -1 || code == 127 ? BAC_EINPUT : BAC_EIO, msg);
    }
    printf("wrote %s/fig1_omega_max, fig2_u_swim, fig3_decomposition, fig4_eta (.png, .pdf) "
           "from %s\n",
           out, csv);
    return BAC_EXIT_OK;
}
