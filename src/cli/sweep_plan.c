/*
 * sweep_plan.c: the plan of a sweep (src/cli/sweep.h), made before any
 * row runs or any file is touched: each swept parameter's range parsed
 * (src/model/range.h) and every value in it checked against the scene
 * table, --optimize and --series checked against each other, the rows
 * counted (at most 1e7), and the record of the plan that DIR/sweep.json
 * keeps so a --resume with other parameters is refused. Errors are one
 * line, exit status 2. Nothing is computed here.
 */
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "cli/sweep.h"
#include "model/sliding_table.h"
#include "model/range.h"

#define NSWEPT BAC_SWEEP_NSWEPT

const char *const bac_sweep_names[NSWEPT] = {"nrods", "aspect", "amplitude", "nlambda"};

static const char *HEADER = "row,nrods,aspect,amplitude,nlambda,U_swim,U_x,U1_swim,U2_swim,eta,"
                            "P_swim,P_pull,Omega_max,samples,blobs_per_rod,blob_radius,"
                            "blob_spacing,wall_seconds,U1_rft\n";

static const char *HEADER_OPT = "row,nrods,aspect,amplitude,nlambda_eta_max,eta_max,"
                                "nlambda_speed_max,U_swim_at_speed_max,evaluations,"
                                "coarse_evaluations,seconds_coarse,seconds_refine\n";

/* Parameter k's values, each one the scene table accepts; 0 or the exit status. */
static int plan_range(const char *cmd, bac_sweep_plan *plan, int k)
{
    char flag[32], msg[BAC_ERR_LEN + 64];
    bac_err err;
    bac_status st;
    snprintf(flag, sizeof flag, "--%s", bac_sweep_names[k]);
    if ((st = bac_range_parse(plan->ranges[k], flag, &plan->vals[k], &plan->nv[k], &err)))
        return bac_cli_error(cmd, st, err.msg);
    const bac_param *p = bac_param_find(bac_sweep_names[k]);
    for (int i = 0; i < plan->nv[k]; i++) {
        bac_scene probe = plan->fixed;
        char text[64];
        snprintf(text, sizeof text, "%.17g", plan->vals[k][i]);
        if ((st = bac_scene_set(&probe, p, text, &err))) {
            snprintf(msg, sizeof msg, "%s: %s", flag, err.msg);
            return bac_cli_error(cmd, st, msg);
        }
    }
    return BAC_EXIT_OK;
}

/* --series ROWS: the rows whose time series are kept; 0 or the exit status. */
static int plan_series(const char *cmd, bac_sweep_plan *plan, const char *text)
{
    if (plan->optimize)
        return bac_cli_error(cmd, BAC_EINPUT,
                             "--series: an optimisation has no time series (drop --optimize)");
    long total = plan->total;
    plan->series = calloc((size_t)total, 1);
    if (!plan->series)
        return bac_cli_error(cmd, BAC_ENOMEM, "out of memory");
    if (!strcmp(text, "all")) {
        memset(plan->series, 1, (size_t)total);
        return BAC_EXIT_OK;
    }
    double *rv = NULL;
    int nr = 0;
    bac_err err;
    bac_status st;
    if ((st = bac_range_parse(text, "--series", &rv, &nr, &err)))
        return bac_cli_error(cmd, st, err.msg);
    for (int i = 0; i < nr; i++) {
        if (!(rv[i] >= 0 && rv[i] < total && rv[i] == floor(rv[i]))) {
            char msg[128];
            snprintf(msg, sizeof msg, "--series: %.17g is not a row number (0 to %ld)", rv[i],
                     total - 1);
            free(rv);
            return bac_cli_error(cmd, BAC_EINPUT, msg);
        }
        plan->series[(long)rv[i]] = 1;
    }
    free(rv);
    return BAC_EXIT_OK;
}

static int plan_checked(const char *cmd, const bac_sweep_args *args, bac_sweep_plan *plan)
{
    int status;
    for (int k = 0; k < NSWEPT; k++)
        if ((status = plan_range(cmd, plan, k)))
            return status;
    if (args->eta_only && !args->optimize)
        return bac_cli_error(cmd, BAC_EINPUT, "--eta-only needs --optimize");
    if (args->optimize) { /* N_lambda is what is optimised: not swept */
        plan->nv[3] = 1;
        plan->ranges[3] = args->eta_only ? "optimised in [0, 2], eta only" : "optimised in [0, 2]";
        plan->optimize = args->eta_only ? 2 : 1;
    }
    plan->total = 1;
    for (int k = 0; k < NSWEPT; k++)
        plan->total *= plan->nv[k];
    if (plan->total > 10000000) {
        char msg[64];
        snprintf(msg, sizeof msg, "%ld combinations is more than 1e7", plan->total);
        return bac_cli_error(cmd, BAC_EINPUT, msg);
    }
    return args->series ? plan_series(cmd, plan, args->series) : BAC_EXIT_OK;
}

int bac_sweep_plan_build(const char *cmd, const bac_sweep_args *args, const bac_scene *fixed,
                         bac_sweep_plan *plan)
{
    memset(plan, 0, sizeof *plan);
    plan->fixed = *fixed;
    for (int k = 0; k < NSWEPT; k++)
        plan->ranges[k] = args->ranges[k];
    plan->shard_k = args->shard[0];
    plan->shard_m = args->shard[1];
    plan->out = args->out;
    int status = plan_checked(cmd, args, plan);
    if (status)
        bac_sweep_plan_free(plan);
    return status;
}

void bac_sweep_plan_free(bac_sweep_plan *plan)
{
    for (int k = 0; k < NSWEPT; k++) {
        free(plan->vals[k]);
        plan->vals[k] = NULL;
    }
    free(plan->series);
    plan->series = NULL;
}

const char *bac_sweep_plan_header(const bac_sweep_plan *plan)
{
    return plan->optimize ? HEADER_OPT : HEADER;
}

int bac_sweep_plan_mine(const bac_sweep_plan *plan, long row)
{
    return row % plan->shard_m == plan->shard_k - 1;
}

char *bac_sweep_plan_manifest(const bac_sweep_plan *plan)
{
    json_t *o = json_object(), *r = json_object(), *f = json_object();
    for (int i = 0; i < NSWEPT; i++)
        json_object_set_new(r, bac_sweep_names[i], json_string(plan->ranges[i]));
    size_t np;
    const bac_param *ps = bac_params(&np);
    for (size_t i = 0; i < np; i++) {
        const char *base = (const char *)&plan->fixed + ps[i].offset;
        int swept = 0;
        for (int k = 0; k < NSWEPT; k++)
            swept |= !strcmp(ps[i].name, bac_sweep_names[k]);
        if (swept)
            continue;
        if (ps[i].type == BAC_PARAM_WAVEFORM) {
            char w[256];
            bac_waveform_format((const bac_waveform *)(const void *)base, w, sizeof w);
            json_object_set_new(f, ps[i].name, json_string(w));
        } else if (ps[i].type == BAC_PARAM_INT) {
            json_object_set_new(f, ps[i].name, json_integer(*(const int *)(const void *)base));
        } else {
            json_object_set_new(f, ps[i].name, json_real(*(const double *)(const void *)base));
        }
    }
    /* sliding data: which file, so a resume with other data is refused */
    if (plan->fixed.sliding_table)
        json_object_set_new(f, "sliding-data", json_string(plan->fixed.sliding_table->source));
    json_object_set_new(o, "program", json_string("bacillaria sweep"));
    json_object_set_new(o, "ranges", r);
    json_object_set_new(o, "fixed", f);
    json_object_set_new(o, "columns", json_string(bac_sweep_plan_header(plan)));
    json_object_set_new(o, "shard", json_pack("[ii]", plan->shard_k, plan->shard_m));
    char *t = json_dumps(o, JSON_INDENT(2) | JSON_SORT_KEYS | JSON_REAL_PRECISION(17));
    json_decref(o);
    return t;
}
