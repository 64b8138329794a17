/*
 * cmd_optimize.c: `bacillaria optimize`, the N_lambda that maximises eta and
 * the one that maximises |U_swim| for a colony (src/model/optimize.h): a
 * coarse scan of [0, 2] in 20 steps, then golden-section refinement to
 * 0.005 in N_lambda (0.25% of the range), instead of a dense grid.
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
    enum { O_FORMAT = BAC_CLI_OPT_OWN, O_HELP };
    struct option opts[64];
    size_t no = bac_cli_scene_options(opts, 48);
    opts[no++] = (struct option){"format", required_argument, NULL, O_FORMAT};
    opts[no++] = (struct option){"help", no_argument, NULL, O_HELP};
    opts[no++] = (struct option){NULL, 0, NULL, 0};
    bac_scene scene;
    bac_scene_defaults(&scene);
    int json = 0;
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
        case O_HELP:
            printf("usage: bacillaria optimize [scene flags, e.g. --nrods N --aspect P] "
                   "[--format text|json]\n\n"
                   "The N_lambda in [0, 2] that maximises eta, and the one that maximises\n"
                   "|U_swim|: a coarse scan in 20 steps, then golden-section refinement to\n"
                   "0.005 in N_lambda. JSON keys: nlambda_eta_max, eta_max, nlambda_speed_max,\n"
                   "U_swim_at_speed_max, evaluations.\n");
            return BAC_EXIT_OK;
        }
    }
    bac_status st;
    if ((st = bac_scene_layout(&scene, NULL, &err)))
        return bac_cli_error(cmd, st, err.msg);
    bac_optimum o;
    if ((st = bac_optimize_nlambda(&scene, 0.0, 2.0, 20, 0.005, &o, &err)))
        return bac_cli_error(cmd, st, err.msg);
    if (json) {
        json_t *j = json_object();
        json_object_set_new(j, "nlambda_eta_max", json_real(o.nlambda_eta_max));
        json_object_set_new(j, "eta_max", json_real(o.eta_max));
        json_object_set_new(j, "nlambda_speed_max", json_real(o.nlambda_speed_max));
        json_object_set_new(j, "U_swim_at_speed_max", json_real(o.U_swim_at_speed_max));
        json_object_set_new(j, "evaluations", json_integer(o.evaluations));
        json_object_set_new(j, "nrods", json_integer(scene.nrods));
        json_object_set_new(j, "aspect", json_real(scene.aspect));
        char *t = json_dumps(j, JSON_INDENT(2) | JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(17));
        if (t)
            printf("%s\n", t);
        free(t);
        json_decref(j);
    } else {
        printf("N = %d, L_r/h = %g: eta is largest, %.6e, at N_lambda = %.4f; |U_swim| is "
               "largest, U_swim = %.6e L_c/T, at N_lambda = %.4f (%d periods computed)\n",
               scene.nrods, scene.aspect, o.eta_max, o.nlambda_eta_max, o.U_swim_at_speed_max,
               o.nlambda_speed_max, o.evaluations);
    }
    return BAC_EXIT_OK;
}
