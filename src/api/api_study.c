/*
 * api_study.c: the studies over many periods for foreign callers (api.h,
 * "Studies"): a sweep as the text of its sweep.csv, an optimum as the text
 * of `optimize --format json`, from the library's engines (src/study/
 * sweep.h, src/study/optimize.h) exactly as the commands run them, so the
 * numbers are the same bytes. Nothing prints and no file is touched.
 */
#include "api/api.h"
#include "api/api_json.h"
#include "io/run_opts.h"

#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/bac_err.h"
#include "io/evolve_files.h"
#include "io/study_text.h"
#include "model/scene.h"
#include "study/optimize.h"
#include "study/sweep.h"

enum { STUDY_SWEEP, STUDY_OPTIMIZE };

/* What one call collects besides the scene: the sweep's spec (its range
 * texts owned here) or optimize's options. */
typedef struct {
    int which;
    bac_sweep_spec spec;
    char *ranges[BAC_SWEEP_NSWEPT];
    char shard[32];
    bac_optimize_opts oo;
    int evolve;             /* "evolve": true, each row in time */
    bac_evolve_settings ev; /* evolve's keys (io/evolve_files.h) */
    const char *ev_given;   /* the first of them given (a row's name), or NULL */
} study_call;

/* evolve's key ('_' for '-') onto c->ev; *mine whether key was one. A
 * centre or an orientation may be an array of numbers. */
static bac_status evolve_key(study_call *c, const char *name, const json_t *v, int *mine,
                             bac_err *err)
{
    const bac_param *row = NULL;
    for (const bac_param *p = bac_evolve_rows; p->name && !row; p++)
        if (bac_param_name_is(name, p->name))
            row = p;
    if (!(*mine = row != NULL))
        return BAC_OK;
    char buf[512], num[64];
    const char *text = buf;
    bac_status st = json_is_array(v) ? bac_api_numbers_text(name, v, buf, sizeof buf, err)
                                     : bac_api_value_text(name, v, num, &text, err);
    if (!c->ev_given)
        c->ev_given = row->name;
    return st ? st : bac_param_set(row, &c->ev, text, err);
}

/* key with '_' for '-', into buf. */
static const char *dashed(const char *key, char *buf, size_t cap)
{
    snprintf(buf, cap, "%s", key);
    for (char *c = buf; *c; c++)
        if (*c == '_')
            *c = '-';
    return buf;
}

/* A swept parameter's range: a range's text, one number, or an array of
 * numbers (a list: "8,10,12"); malloc'd into *out. */
static bac_status range_text(const char *key, const json_t *v, char **out, bac_err *err)
{
    char num[64];
    const char *text;
    if (!json_is_array(v)) {
        bac_status st = json_is_boolean(v) || json_is_null(v)
                            ? bac_fail(err, BAC_EINPUT,
                                       "%.60s: a range must be a text, a number or a list of "
                                       "numbers", key)
                            : bac_api_value_text(key, v, num, &text, err);
        if (!st && !(*out = strdup(text)))
            st = bac_fail(err, BAC_ENOMEM, "out of memory");
        return st;
    }
    size_t cap = json_array_size(v) * 33 + 1; /* a shortest form is at most 32 */
    if (!(*out = malloc(cap)))
        return bac_fail(err, BAC_ENOMEM, "out of memory");
    return bac_api_numbers_text(key, v, *out, cap, err);
}

/* The sweep's own keys (bacillaria sweep's flags); *mine whether key was one. */
static bac_status sweep_key(study_call *c, const char *name, const json_t *v, int *mine,
                            bac_err *err)
{
    *mine = 1;
    for (int k = 0; k < BAC_SWEEP_NSWEPT; k++)
        if (!strcmp(name, bac_sweep_names[k])) {
            free(c->ranges[k]);
            c->ranges[k] = NULL;
            bac_status st = range_text(name, v, &c->ranges[k], err);
            c->spec.ranges[k] = c->ranges[k];
            return st;
        }
    if (!strcmp(name, "harmonic")) {
        if (!json_is_integer(v) || json_integer_value(v) < 1 || json_integer_value(v) > 64)
            return bac_fail(err, BAC_EINPUT, "harmonic must be an integer in [1, 64]");
        c->spec.harmonic = (int)json_integer_value(v);
    } else if (!strcmp(name, "optimize") || !strcmp(name, "eta-only")) {
        if (!json_is_boolean(v))
            return bac_fail(err, BAC_EINPUT, "%s must be true or false", name);
        *(name[0] == 'o' ? &c->spec.optimize : &c->spec.eta_only) = json_is_true(v);
    } else if (!strcmp(name, "evolve")) {
        if (!json_is_boolean(v))
            return bac_fail(err, BAC_EINPUT, "evolve must be true or false");
        c->evolve = json_is_true(v);
    } else if (!strcmp(name, "shard")) {
        static const bac_param row = {BAC_ROW_SHARD, .offset = offsetof(study_call, spec.shard)};
        return bac_param_set(&row, c, json_is_string(v) ? json_string_value(v) : "", err);
    } else {
        return evolve_key(c, name, v, mine, err);
    }
    return BAC_OK;
}

/* optimize's own keys (its flags --coarse-quality, --tol). */
static bac_status optimize_key(study_call *c, const char *name, const char *text, int *mine,
                               bac_err *err)
{
    *mine = 1;
    /* the rows of optimize's --coarse-quality and --tol (run_opts.h) */
    static const bac_param coarse = {BAC_ROW_COARSE_QUALITY,
                                     .offset = offsetof(study_call, oo.coarse_quality)};
    static const bac_param tol = {BAC_ROW_TOL, .offset = offsetof(study_call, oo.tol_rel)};
    if (!strcmp(name, "coarse-quality"))
        return bac_param_set(&coarse, c, text, err);
    if (!strcmp(name, "tol"))
        return bac_param_set(&tol, c, text, err);
    *mine = 0;
    return BAC_OK;
}

/* One key of the object: the study's own, or a scene parameter. */
static bac_status apply_key(study_call *c, bac_scene *scene, const char *key, const json_t *v,
                            bac_err *err)
{
    char name[64], num[64];
    const char *text;
    int mine = 0;
    dashed(key, name, sizeof name);
    bac_status st = c->which == STUDY_SWEEP ? sweep_key(c, name, v, &mine, err) : BAC_OK;
    if (st || mine)
        return st;
    if ((st = bac_api_value_text(key, v, num, &text, err)))
        return st;
    if (c->which == STUDY_OPTIMIZE && ((st = optimize_key(c, name, text, &mine, err)) || mine))
        return st;
    const bac_param *p = bac_param_find(key);
    if (!p)
        return bac_fail(err, BAC_EINPUT,
                        "unknown parameter '%.60s' (the scene parameters of bacillaria run "
                        "--help, '_' for '-'; or %s's own: %s)",
                        key, c->which == STUDY_SWEEP ? "sweep" : "optimize",
                        c->which == STUDY_SWEEP ? "the swept ranges, harmonic, optimize, "
                                                  "eta_only, shard, evolve and evolve's"
                                                : "coarse_quality, tol");
    return bac_scene_set(scene, p, text, err);
}

/* The parameters (a JSON object, or NULL or blanks: none) onto the default
 * scene, then its body kind's defaults, as a command's flags are applied. */
static bac_status read_params(const char *params, study_call *c, bac_scene *scene,
                              bac_err *err)
{
    bac_scene_defaults(scene);
    const char *t = params ? params : "";
    t += strspn(t, " \t\r\n");
    bac_status st = BAC_OK;
    if (*t) {
        json_error_t je;
        json_t *o = json_loads(t, JSON_REJECT_DUPLICATES, &je);
        if (!o)
            return bac_fail(err, BAC_EINPUT, "params: not JSON: %s (line %d, column %d)",
                            je.text, je.line, je.column);
        const char *key;
        json_t *v;
        if (!json_is_object(o))
            st = bac_fail(err, BAC_EINPUT, "params: JSON must be an object of parameters");
        else
            json_object_foreach(o, key, v) {
                if ((st = apply_key(c, scene, key, v, err)))
                    break;
            }
        json_decref(o);
    }
    return st ? st : bac_scene_kind_defaults(scene, err);
}

/* Text grown by appending (a failed realloc: BAC_ENOMEM). */
static bac_status append(char **buf, size_t *len, size_t *cap, const char *s, size_t n,
                         bac_err *err)
{
    if (*len + n + 1 > *cap) {
        size_t nc = 2 * (*len + n + 1);
        char *nb = realloc(*buf, nc);
        if (!nb)
            return bac_fail(err, BAC_ENOMEM, "out of memory for the sweep's rows");
        *buf = nb;
        *cap = nc;
    }
    memcpy(*buf + *len, s, n);
    *len += n;
    (*buf)[*len] = '\0';
    return BAC_OK;
}

/* The plan's rows of its shard, in order, after its header. */
static bac_status sweep_rows(const bac_sweep_plan *plan, char **csv, bac_err *err)
{
    size_t len = 0, cap = 0;
    const char *h = bac_sweep_plan_header(plan);
    bac_status st = append(csv, &len, &cap, h, strlen(h), err);
    for (long row = 0; !st && row < plan->total; row++) {
        if (!bac_sweep_plan_mine(plan, row))
            continue;
        bac_sweep_row r;
        char line[2048];
        if ((st = bac_sweep_row_compute(plan, row, &r, NULL, NULL, err)))
            break;
        int n = bac_sweep_row_format(plan, &r, line, sizeof line);
        st = n < (int)sizeof line
                 ? append(csv, &len, &cap, line, (size_t)n, err)
                 : bac_fail(err, BAC_ENOMEM, "row %ld: its line is longer than %zu bytes", row,
                            sizeof line);
    }
    return st;
}

/* The call's error into the caller's buffer; the status. */
static int study_fail(bac_status st, const bac_err *err, char *errmsg, size_t cap)
{
    if (errmsg && cap)
        snprintf(errmsg, cap, "%s", err->msg);
    return (int)st;
}

/* The sweep's spec in time from evolve's keys, as `sweep --evolve` makes
 * it (cmd_sweep.c); BAC_OK or an evolve key given without evolve. */
static bac_status evolve_spec(study_call *c, bac_sweep_evolve *ev, bac_err *err)
{
    if (!c->evolve)
        return c->ev_given ? bac_fail(err, BAC_EINPUT,
                                      "%s: a setting of the integration in time (give "
                                      "evolve=true)", c->ev_given)
                           : BAC_OK;
    bac_evolve_settings s = c->ev;
    bac_evolve_settings_flow(&s);
    *ev = (bac_sweep_evolve){.opts = s.eo, .phase = s.phase};
    memcpy(ev->start.x, s.centre, sizeof s.centre);
    memcpy(ev->start.q, s.orientation, sizeof s.orientation);
    c->spec.evolve = ev;
    return BAC_OK;
}

int bac_api_sweep(const char *params, char **csv, char *errmsg, size_t cap)
{
    bac_err err;
    if (errmsg && cap)
        errmsg[0] = '\0';
    if (!csv)
        return study_fail(bac_fail(&err, BAC_EINPUT, "bac_api_sweep: csv is NULL"), &err,
                          errmsg, cap);
    *csv = NULL;
    study_call c = {.which = STUDY_SWEEP};
    c.spec.ranges[BAC_SW_ASPECT] = "8.7"; /* sweep's defaults (cmd_sweep.c) */
    c.spec.ranges[BAC_SW_AMPLITUDE] = "0.84";
    bac_evolve_settings_default(&c.ev);
    bac_scene fixed;
    bac_sweep_plan plan;
    bac_sweep_evolve ev;
    bac_status st = read_params(params, &c, &fixed, &err);
    if (!st)
        st = evolve_spec(&c, &ev, &err);
    if (!st && !(st = bac_sweep_plan_build(&c.spec, &fixed, &plan, &err))) {
        st = bac_sweep_plan_check_starts(&plan, &err); /* in time: every start first */
        if (!st)
            st = sweep_rows(&plan, csv, &err);
        bac_sweep_plan_free(&plan);
    }
    for (int k = 0; k < BAC_SWEEP_NSWEPT; k++)
        free(c.ranges[k]);
    if (st) {
        free(*csv);
        *csv = NULL;
        return study_fail(st, &err, errmsg, cap);
    }
    return BAC_OK;
}

int bac_api_optimize(const char *params, char **json, char *errmsg, size_t cap)
{
    bac_err err;
    if (errmsg && cap)
        errmsg[0] = '\0';
    if (!json)
        return study_fail(bac_fail(&err, BAC_EINPUT, "bac_api_optimize: json is NULL"), &err,
                          errmsg, cap);
    *json = NULL;
    study_call c = {.which = STUDY_OPTIMIZE};
    bac_optimize_opts_default(&c.oo);
    bac_scene scene;
    bac_optimum o;
    bac_status st = read_params(params, &c, &scene, &err);
    if (!st)
        st = bac_scene_layout(&scene, NULL, &err);
    if (!st)
        st = bac_optimize(&scene, &c.oo, &o, &err);
    if (!st && !(*json = bac_optimum_json(&scene, &o)))
        st = bac_fail(&err, BAC_ENOMEM, "out of memory");
    return st ? study_fail(st, &err, errmsg, cap) : BAC_OK;
}
