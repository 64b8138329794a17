/*
 * cmd_optimize.c: `bacillaria optimize`, the N_lambda that maximises eta and
 * the one that maximises |U_swim| for a colony (src/model/optimize.h): a
 * coarse scan of [0, 2] in 20 steps at preview quality (--coarse-quality),
 * then, at the scene's quality, a bracket on that grid and Brent's method
 * until the maximum is located to 1% of N_lambda (--tol), instead of a
 * dense grid. Every reported number is at the scene's quality.
 */
#include <getopt.h>
#include <jansson.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "model/optimize.h"

int bac_cmd_optimize(int argc, char **argv)
{
    const char *cmd = "optimize";
    enum { O_FORMAT = BAC_CLI_OPT_OWN, O_HELP, O_COARSE, O_TOL };
    struct option opts[64];
    size_t no = bac_cli_scene_options(opts, 48);
    opts[no++] = (struct option){"format", required_argument, NULL, O_FORMAT};
    opts[no++] = (struct option){"help", no_argument, NULL, O_HELP};
    opts[no++] = (struct option){"coarse-quality", required_argument, NULL, O_COARSE};
    opts[no++] = (struct option){"tol", required_argument, NULL, O_TOL};
    opts[no++] = (struct option){NULL, 0, NULL, 0};
    bac_scene scene;
    bac_scene_defaults(&scene);
    int json = 0;
    bac_optimize_opts oo;
    bac_optimize_opts_default(&oo);
    char msg[BAC_ERR_LEN + 128];
    bac_err err;
    bac_cli_getopt_start();
    int c, fst;
    while ((c = bac_cli_next(cmd, argc, argv, opts, &scene, &fst)) != -1) {
        if (c == BAC_CLI_FAIL)
            return fst;
        switch (c) {
        case O_FORMAT:
            if (strcmp(optarg, "json") && strcmp(optarg, "text")) {
                snprintf(msg, sizeof msg, "--format must be text or json, got '%s'", optarg);
                return bac_cli_error(cmd, BAC_EINPUT, msg);
            }
            json = !strcmp(optarg, "json");
            break;
        case O_COARSE: { /* a quality's word from the scene table, or same */
            bac_scene probe;
            bac_scene_defaults(&probe);
            if (!strcmp(optarg, "same")) {
                oo.coarse_quality = -1;
            } else if (bac_scene_set(&probe, bac_param_find("quality"), optarg, &err)) {
                snprintf(msg, sizeof msg, "--coarse-quality: %s (or same)", err.msg);
                return bac_cli_error(cmd, BAC_EINPUT, msg);
            } else {
                oo.coarse_quality = probe.quality;
            }
            break;
        }
        case O_TOL: {
            double t;
            if (bac_parse_double(optarg, "--tol", &t, &err))
                return bac_cli_error(cmd, BAC_EINPUT, err.msg);
            if (!(t > 0.0 && t <= 0.5)) {
                snprintf(msg, sizeof msg, "--tol must be in (0, 0.5], got %.64s", optarg);
                return bac_cli_error(cmd, BAC_EINPUT, msg);
            }
            oo.tol_rel = t;
            break;
        }
        case O_HELP:
            printf("usage: bacillaria optimize [scene flags, e.g. --nrods N --aspect P] "
                   "[--coarse-quality preview|standard|fine|same] [--tol REL] [--format text|json]\n\n"
                   "The N_lambda in [0, 2] that maximises eta, and the one that maximises\n"
                   "|U_swim|: a scan in 20 steps at the coarse quality (default preview; same:\n"
                   "the scene's), then at the scene's --quality a bracket on that grid and\n"
                   "Brent's method until the maximum is located to REL of N_lambda (default\n"
                   "0.01). JSON keys: nlambda_eta_max, eta_max, nlambda_speed_max,\n"
                   "U_swim_at_speed_max, evaluations, coarse_evaluations, nrods, aspect, seconds.\n");
            return BAC_EXIT_OK;
        }
    }
    bac_status st;
    if ((st = bac_scene_layout(&scene, NULL, &err)))
        return bac_cli_error(cmd, st, err.msg);
    bac_optimum o;
    if ((st = bac_optimize(&scene, &oo, &o, &err)))
        return bac_cli_error(cmd, st, err.msg);
    if (json) {
        json_t *j = json_object();
        json_object_set_new(j, "nlambda_eta_max", json_real(o.nlambda_eta_max));
        json_object_set_new(j, "eta_max", json_real(o.eta_max));
        json_object_set_new(j, "nlambda_speed_max", json_real(o.nlambda_speed_max));
        json_object_set_new(j, "U_swim_at_speed_max", json_real(o.U_swim_at_speed_max));
        json_object_set_new(j, "evaluations", json_integer(o.evaluations));
        json_object_set_new(j, "coarse_evaluations", json_integer(o.coarse_evaluations));
        json_object_set_new(j, "nrods", json_integer(scene.nrods));
        json_object_set_new(j, "aspect", json_real(scene.aspect));
        json_object_set_new(j, "seconds", json_real(o.seconds_coarse + o.seconds_refine));
        char *t = json_dumps(j, JSON_INDENT(2) | JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(17));
        if (t)
            printf("%s\n", t);
        free(t);
        json_decref(j);
    } else {
        printf("N = %d, L_r/h = %g: eta is largest, %.6e, at N_lambda = %.4f; |U_swim| is "
               "largest, U_swim = %.6e L_c/T, at N_lambda = %.4f (%d periods computed, %d of "
               "them at the coarse quality; %.2f s)\n",
               scene.nrods, scene.aspect, o.eta_max, o.nlambda_eta_max, o.U_swim_at_speed_max,
               o.nlambda_speed_max, o.evaluations, o.coarse_evaluations,
               o.seconds_coarse + o.seconds_refine);
    }
    return BAC_EXIT_OK;
}
