/*
 * cmd_run.c: `bacillaria run`, one scene, one period (MODEL.md section 5).
 *
 * Flags are read in order: the scene parameters come from the one table in
 * src/model/scene.c (so --help, the flags and the scene-file keys always
 * agree); --scene FILE applies the file where it stands, so flags after it
 * override it. Everything is validated, and the output folder created and
 * checked, before the period is computed: bad input never costs a solve and
 * never touches existing files. Files are replaced atomically.
 */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "io/output.h"
#include "io/scene_file.h"
#include "model/scene.h"

#include "io/version.h"

enum {
    OPT_FORMAT = BAC_CLI_OPT_OWN,
    OPT_OUT,
    OPT_THREADS,
    OPT_FULL_PERIOD,
    OPT_PATH,
    OPT_PARALLEL,
    OPT_KERNEL,
    OPT_SOLVER,
    OPT_TOL,
    OPT_HELP,
    OPT_VERSION
};

int bac_cli_exit_status(bac_status st)
{
    switch (st) {
    case BAC_OK: return BAC_EXIT_OK;
    case BAC_EINPUT:
    case BAC_EIO: return BAC_EXIT_INPUT;
    default: return BAC_EXIT_NUMERIC;
    }
}

int bac_cli_error(const char *cmd, bac_status st, const char *msg)
{
    const char *kind = st == BAC_ENUM ? "numerical failure"
                       : st == BAC_ENOMEM ? "out of memory"
                                          : "error";
    fprintf(stderr, "bacillaria %s: %s: %s\n", cmd, kind, msg);
    return bac_cli_exit_status(st);
}

static void print_help(void)
{
    size_t np;
    const bac_param *ps = bac_params(&np);
    printf("usage: bacillaria run [flags]\n\n"
           "One period of a sliding colony (or, with --body flagellum, of a flagellum\n"
           "carrying a travelling wave): swimming speed, rotation, power, efficiency.\n\n"
           "scene (also keys of a --scene file, in a [scene] section):\n");
    for (size_t i = 0; i < np; i++) {
        const bac_param *p = &ps[i];
        char flag[64], def[64], range[80], text[512];
        snprintf(flag, sizeof flag, "--%s %s", p->name, p->metavar);
        if (p->choices) {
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
        snprintf(text, sizeof text, "%s%s; default %s, %s", p->help, unit, def, range);
        /* flag on its own line, the text wrapped at 78 columns below it */
        printf("  %s\n", flag);
        const char *t = text;
        while (*t) {
            int w = (int)strlen(t);
            if (w > 53) {
                w = 53;
                while (w > 0 && t[w] != ' ')
                    w--;
                if (w == 0)
                    w = 53;
            }
            printf("  %-22s %.*s\n", "", w, t);
            t += w;
            while (*t == ' ')
                t++;
        }
    }
    printf("\n"
           "  --scene FILE           read scene parameters from an INI file; flags after it\n"
           "                         override it\n"
           "\n"
           "output:\n"
           "  --format text|json     summary on standard output (default text)\n"
           "  --out DIR              write DIR/summary.json and DIR/timeseries.csv\n"
           "\n"
           "solver:\n"
           "  --threads T            threads (default: OMP_NUM_THREADS or all cores)\n"
           "  --parallel auto|samples|blas\n"
           "                         solve samples in parallel (1 BLAS thread each) or in\n"
           "                         turn with threaded BLAS (default auto: by size)\n"
           "  --full-period          solve every sample (default: solve half a period and\n"
           "                         use the mirror symmetry, when samples is even)\n"
           "  --path auto|3d         3d forces the general path (default: planar when planar)\n"
           "  --solver auto|dense|iterative\n"
           "                         dense Cholesky, or matrix-free CG with the rod\n"
           "                         block-diagonal preconditioner (default auto: dense\n"
           "                         while its matrix fits in half the memory; measured\n"
           "                         faster at every size that fits)\n"
           "  --tol T                iterative: CG relative residual (default 1e-8)\n"
           "  --kernel rpy|stokeslet pair kernel (default rpy); the singular Stokeslet is for\n"
           "                         showing what regularisation prevents: with close blobs\n"
           "                         its matrix is not positive definite (exit status 3)\n"
           "\n"
           "  --help, --version\n"
           "\n"
           "Units: lengths L_c = N h, times T (the sliding period), forces mu L_c^2/T,\n"
           "power mu L_c^3/T^2; blob layout in rod diameters h. The flagellum (length\n"
           "L = N h, diameter h) uses the same units, L_c = L, T the wave's period; its\n"
           "gamma_dot column is 0 (the mean shear is the colony's). Exit status 2 for\n"
           "bad input, 3 for a numerical failure.\n");
}

static void print_text(const bac_period *p)
{
    const bac_scene *s = &p->scene;
    const int flag = s->body == BAC_BODY_FLAGELLUM;
    if (flag)
        printf("bacillaria %s: flagellum L = %d h, diameter h, N_lambda = %g, psi0 = %g deg\n",
               BAC_VERSION, s->nrods, s->nlambda, s->wave_angle);
    else
        printf("bacillaria %s: N = %d rods, L_r/h = %g, N_lambda = %g, alpha = %g\n",
               BAC_VERSION, s->nrods, s->aspect, s->nlambda, s->amplitude);
    static const char *rules[] = {"calibrated", "calibrated for this n_b", "given",
                                  "uncalibrated", "a, s calibrated at L/h = 30"};
    const bac_layout *l = &p->layout;
    int rule = l->rule >= 0 && l->rule < (int)(sizeof rules / sizeof rules[0]) ? (int)l->rule
                                                                                 : 3;
    printf("layout     %d blobs %s, a = %.6g h, s = %.6g h (%s)\n", l->blobs_per_rod,
           flag ? "along the flagellum" : "per rod", l->blob_radius, l->blob_spacing,
           rules[rule]);
    if (isfinite(l->err_par))
        printf("           %s friction against the cylinder: parallel %+.2f%%, "
               "perpendicular %+.2f%%, rotation %+.2f%%\n", flag ? "straight line's" : "rod",
               100 * l->err_par, 100 * l->err_perp, 100 * l->err_rot);
    printf("solve      %d blobs, %d unknowns (%s), %d samples per period, %d solved%s\n",
           p->blobs, p->unknowns, p->planar ? "planar" : "3D", p->samples, p->solves,
           p->solves * 2 == p->samples ? " (half-period mirror symmetry)" : "");
    printf("           %s; %d threads, %s\n", bac_solver_description(p->method, p->mixed), p->threads,
           bac_parallel_name(p->parallel));
    if (p->method == BAC_METHOD_ITERATIVE)
        printf("           CG tolerance %.1e: %.1f iterations a solve on average, %d at most\n",
               p->tol, p->iterations_mean, p->iterations_max);
    printf("U_swim     % .10e  L_c/T   (negative: backward, the way the wave goes)\n",
           p->U_swim);
    printf("U1_swim    % .10e  L_c/T   (rotation suppressed)\n", p->U1_swim);
    printf("U2_swim    % .10e  L_c/T   (from the rotation)\n", p->U2_swim);
    printf("U_x        % .10e  L_c/T   (across the mean frame; 0 by symmetry)\n", p->U_x);
    printf("Omega_max  % .10e  1/T     (at t = %.6f T)\n", p->Omega_max, p->t_Omega_max);
    printf("P_swim     % .10e  mu L_c^3/T^2\n", p->P_swim);
    printf("P_pull     % .10e  mu L_c^3/T^2\n", p->P_pull);
    printf("eta        % .10e\n", p->eta);
    printf("wall       %.4f s\n", p->wall_seconds);
}

int bac_cmd_run(int argc, char **argv)
{
    const char *cmd = "run";
    struct option opts[64];
    size_t no = bac_cli_scene_options(opts, 48);
    opts[no++] = (struct option){"format", required_argument, NULL, OPT_FORMAT};
    opts[no++] = (struct option){"out", required_argument, NULL, OPT_OUT};
    opts[no++] = (struct option){"threads", required_argument, NULL, OPT_THREADS};
    opts[no++] = (struct option){"full-period", no_argument, NULL, OPT_FULL_PERIOD};
    opts[no++] = (struct option){"path", required_argument, NULL, OPT_PATH};
    opts[no++] = (struct option){"parallel", required_argument, NULL, OPT_PARALLEL};
    opts[no++] = (struct option){"kernel", required_argument, NULL, OPT_KERNEL};
    opts[no++] = (struct option){"solver", required_argument, NULL, OPT_SOLVER};
    opts[no++] = (struct option){"tol", required_argument, NULL, OPT_TOL};
    opts[no++] = (struct option){"help", no_argument, NULL, OPT_HELP};
    opts[no++] = (struct option){"version", no_argument, NULL, OPT_VERSION};
    opts[no++] = (struct option){NULL, 0, NULL, 0};

    bac_scene scene;
    bac_scene_defaults(&scene);
    bac_period_opts popts;
    bac_period_opts_default(&popts);
    const char *out_dir = NULL;
    int json = 0;
    bac_err err;
    bac_status st;
    char msg[BAC_ERR_LEN + 128];

    bac_cli_getopt_start();
    int c, fst;
    while ((c = bac_cli_next(cmd, argc, argv, opts, &scene, &fst)) != -1) {
        if (c == BAC_CLI_FAIL)
            return fst;
        switch (c) {
        case OPT_FORMAT:
            if (!strcmp(optarg, "json"))
                json = 1;
            else if (!strcmp(optarg, "text"))
                json = 0;
            else {
                snprintf(msg, sizeof msg, "--format must be text or json, got '%s'", optarg);
                return bac_cli_error(cmd, BAC_EINPUT, msg);
            }
            break;
        case OPT_OUT:
            out_dir = optarg;
            break;
        case OPT_THREADS:
            if ((st = bac_parse_int(optarg, "threads", &popts.threads, &err)))
                return bac_cli_error(cmd, st, err.msg);
            if (popts.threads < 1 || popts.threads > 1024) {
                snprintf(msg, sizeof msg, "--threads must be in [1, 1024], got %s", optarg);
                return bac_cli_error(cmd, BAC_EINPUT, msg);
            }
            break;
        case OPT_FULL_PERIOD:
            popts.full_period = 1;
            break;
        case OPT_PATH:
            if (!strcmp(optarg, "3d"))
                popts.path = BAC_PATH_3D;
            else if (!strcmp(optarg, "auto"))
                popts.path = BAC_PATH_AUTO;
            else {
                snprintf(msg, sizeof msg, "--path must be auto or 3d, got '%s'", optarg);
                return bac_cli_error(cmd, BAC_EINPUT, msg);
            }
            break;
        case OPT_PARALLEL:
            if (!strcmp(optarg, "auto"))
                popts.parallel = BAC_PAR_AUTO;
            else if (!strcmp(optarg, "samples"))
                popts.parallel = BAC_PAR_SAMPLES;
            else if (!strcmp(optarg, "blas"))
                popts.parallel = BAC_PAR_BLAS;
            else {
                snprintf(msg, sizeof msg, "--parallel must be auto, samples or blas, got '%s'",
                         optarg);
                return bac_cli_error(cmd, BAC_EINPUT, msg);
            }
            break;
        case OPT_KERNEL:
            popts.kernel = bac_mobility_find(optarg);
            if (!popts.kernel) {
                char names[128];
                bac_mobility_names(names, sizeof names, ", ", " or ");
                snprintf(msg, sizeof msg, "--kernel must be %s, got '%s'", names, optarg);
                return bac_cli_error(cmd, BAC_EINPUT, msg);
            }
            break;
        case OPT_SOLVER:
            if (!strcmp(optarg, "auto"))
                popts.solver = BAC_SOLVER_AUTO;
            else if (!strcmp(optarg, "dense"))
                popts.solver = BAC_SOLVER_DENSE;
            else if (!strcmp(optarg, "iterative"))
                popts.solver = BAC_SOLVER_ITERATIVE;
            else {
                snprintf(msg, sizeof msg, "--solver must be auto, dense or iterative, got '%s'",
                         optarg);
                return bac_cli_error(cmd, BAC_EINPUT, msg);
            }
            break;
        case OPT_TOL:
            if ((st = bac_parse_double(optarg, "tol", &popts.tol, &err)))
                return bac_cli_error(cmd, st, err.msg);
            if (!(popts.tol >= 1e-15 && popts.tol <= 1e-2)) {
                snprintf(msg, sizeof msg, "--tol must be in [1e-15, 1e-2], got %s", optarg);
                return bac_cli_error(cmd, BAC_EINPUT, msg);
            }
            break;
        case OPT_HELP:
            print_help();
            return BAC_EXIT_OK;
        case OPT_VERSION:
            printf("bacillaria %s\n", BAC_VERSION);
            return BAC_EXIT_OK;
        }
    }
    if ((st = bac_scene_layout(&scene, NULL, &err)))
        return bac_cli_error(cmd, st, err.msg);
    if (out_dir && (st = bac_out_prepare_dir(out_dir, &err)))
        return bac_cli_error(cmd, BAC_EINPUT, err.msg);

    bac_period p;
    if ((st = bac_period_compute(&scene, &popts, &p, &err)))
        return bac_cli_error(cmd, st, err.msg);

    char *command = bac_cli_join_args(argc, argv); /* argv[0] is "run" */
    bac_provenance prov = {.command = command};
    int status = BAC_EXIT_OK;
    char *summary = bac_summary_json(&p, &prov);
    if (!summary) {
        status = bac_cli_error(cmd, BAC_ENOMEM, "out of memory writing the summary");
        goto done;
    }
    if (out_dir) {
        size_t len;
        char *csv = bac_timeseries_csv(&p, &len);
        st = csv ? bac_out_write_atomic(out_dir, "timeseries.csv", csv, len, &err)
                 : bac_fail(&err, BAC_ENOMEM, "out of memory writing the time series");
        if (!st)
            st = bac_out_write_atomic(out_dir, "summary.json", summary, strlen(summary), &err);
        free(csv);
        if (st) {
            status = bac_cli_error(cmd, st, err.msg);
            goto done;
        }
    }
    if (json)
        fputs(summary, stdout);
    else
        print_text(&p);
    if (out_dir && !json)
        printf("wrote      %s/summary.json, %s/timeseries.csv\n", out_dir, out_dir);
done:
    free(summary);
    free(command);
    bac_period_free(&p);
    return status;
}
