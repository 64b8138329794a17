/*
 * api_gait.c: the gait search for foreign callers (api.h, bac_api_gait):
 * the settings and the scene as one JSON object, the results as JSON text
 * (src/study/gait_search.h computes them). The prior evaluations, for a
 * resumed search, come as the numbers of gait.csv's rows. Nothing prints
 * and nothing is written.
 */
#include "api/api.h"
#include "api/api_json.h"

#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/bac_err.h"
#include "model/scene.h"
#include "study/gait.h"
#include "study/gait_search.h"
#include "io/study_text.h"

/* A search setting: its key, where it goes, its range (the CLI's). */
typedef struct {
    const char *key;
    size_t offset;
    int min, max;
    const char *choices; /* a word of these instead of a number */
} gait_key;

#define O(f) offsetof(bac_gait_search_opts, f)
static const gait_key gait_keys[] = {
    {"family", O(family), 0, 3, BAC_GAIT_FAMILIES},
    {"harmonics", O(harmonics), 1, 8, NULL},
    {"objective", O(objective), 0, 4, BAC_GAIT_OBJECTIVES},
    {"pareto", O(pareto), 0, 101, NULL},
    {"starts", O(starts), 1, 100, NULL},
    {"maxeval", O(maxeval), 2, 100000, NULL},
    {"seed", O(seed), 0, 1000000000, NULL},
    {NULL, 0, 0, 0, NULL}};
#undef O

/* One search setting from its JSON value. */
static bac_status set_key(const gait_key *k, json_t *v, bac_gait_search_opts *o, bac_err *err)
{
    int *dst = (int *)((char *)o + k->offset);
    char w[32];
    if (k->choices) {
        const char *s = json_string_value(v);
        for (int i = 0; s && i <= k->max; i++)
            if (!strcmp(s, bac_choice_word(k->choices, i, w, sizeof w))) {
                *dst = i;
                return BAC_OK;
            }
        return bac_fail(err, BAC_EINPUT, "%s must be one of %s, got '%.60s'", k->key, k->choices,
                        s ? s : "(not a string)");
    }
    if (!json_is_integer(v) || json_integer_value(v) < k->min ||
        json_integer_value(v) > k->max)
        return bac_fail(err, BAC_EINPUT, "%s must be an integer in [%d, %d]", k->key, k->min,
                        k->max);
    *dst = (int)json_integer_value(v);
    return BAC_OK;
}

/* A scene parameter from its JSON value, as the CLI's flag's text. */
static bac_status set_param(bac_scene *sc, const char *key, json_t *v, bac_err *err)
{
    char name[64], num[64];
    snprintf(name, sizeof name, "%s", key);
    for (char *c = name; *c; c++)
        *c = *c == '_' ? '-' : *c;
    const bac_param *p = bac_param_find(name);
    if (!p)
        return bac_fail(err, BAC_EINPUT,
                        "unknown parameter '%.60s' (the scene parameters of bacillaria run "
                        "--help, '_' for '-', or family, harmonics, objective, pareto, starts, "
                        "maxeval, seed)",
                        key);
    const char *val;
    bac_status st = bac_api_value_text(key, v, num, &val, err);
    return st ? st : bac_scene_set(sc, p, val, err);
}

/* The settings and the scene from params (a JSON object; NULL: defaults). */
static bac_status read_params(const char *params, bac_scene *sc, bac_gait_search_opts *o,
                              bac_err *err)
{
    bac_scene_defaults(sc);
    bac_gait_search_opts_default(o);
    json_error_t je;
    json_t *j = json_loads(params && *params ? params : "{}", JSON_REJECT_DUPLICATES, &je);
    if (!j || !json_is_object(j)) {
        json_decref(j);
        return bac_fail(err, BAC_EINPUT, "gait: params must be a JSON object of settings and "
                                         "scene parameters");
    }
    const char *key;
    json_t *v;
    bac_status st = BAC_OK;
    json_object_foreach(j, key, v) {
        const gait_key *k = gait_keys;
        while (k->key && strcmp(k->key, key))
            k++;
        st = k->key ? set_key(k, v, o, err) : set_param(sc, key, v, err);
        if (st)
            break;
    }
    json_decref(j);
    if (!st)
        st = bac_scene_kind_defaults(sc, err);
    return st ? st : bac_scene_layout(sc, NULL, err);
}

/* The prior rows (gait.csv's numbers) as evaluations and parameters. */
static bac_status read_prior(const double *rows, int nrows, int cols, int n,
                             bac_gait_search_opts *o, bac_gait_eval **pe, double **px,
                             bac_err *err)
{
    *pe = NULL;
    *px = NULL;
    if (nrows <= 0)
        return BAC_OK;
    if (!rows || cols != 6 + n)
        return bac_fail(err, BAC_EINPUT,
                        "gait: prior rows must have gait.csv's %d columns (evaluation, start, "
                        "objective, seconds, two numbers, %d parameters), got %d",
                        6 + n, n, cols);
    *pe = malloc((size_t)nrows * sizeof **pe);
    *px = malloc((size_t)nrows * (size_t)n * sizeof **px);
    if (!*pe || !*px)
        return bac_fail(err, BAC_ENOMEM, "out of memory for the prior evaluations");
    for (int i = 0; i < nrows; i++) {
        const double *r = rows + (size_t)i * (size_t)cols;
        if (r[0] != i + 1 || r[1] != floor(r[1]) || !(fabs(r[1]) < 1e9))
            return bac_fail(err, BAC_EINPUT,
                            "gait: prior row %d: evaluation %g, start %g (the evaluations must "
                            "be 1, 2, ... and the starts integers)",
                            i + 1, r[0], r[1]);
        (*pe)[i] = (bac_gait_eval){.start = (int)r[1], .obj = r[2], .secs = r[3], .a = r[4],
                                   .b = r[5]};
        memcpy(*px + (size_t)i * (size_t)n, r + 6, (size_t)n * sizeof **px);
    }
    o->nprior = nrows;
    o->prior = *pe;
    o->prior_x = *px;
    return BAC_OK;
}

static json_t *numbers(const double *v, long n, size_t stride)
{
    json_t *a = json_array();
    for (long i = 0; i < n; i++)
        json_array_append_new(a, json_real(v[(size_t)i * stride]));
    return a;
}

/* Field k of an evaluation: objective, seconds, a, b. */
static double field(const bac_gait_eval *e, int k)
{
    return k == 0 ? e->obj : k == 1 ? e->secs : k == 2 ? e->a : e->b;
}

/* gait.csv's columns as arrays, by their names, and the names in order
 * ("columns"). */
static json_t *evaluations(const bac_gait_result *r, int wall)
{
    json_t *e = json_object(), *cols = json_array(), *ev = json_array(), *st = json_array();
    char pair[32];
    snprintf(pair, sizeof pair, "%s", bac_gait_pair_names(wall));
    char *comma = strchr(pair, ',');
    *comma = '\0';
    const char *names[4] = {"objective", "seconds", pair, comma + 1};
    for (long i = 0; i < r->n; i++) {
        json_array_append_new(ev, json_integer(i + 1));
        json_array_append_new(st, json_integer(r->evals[i].start));
    }
    json_array_append_new(cols, json_string("evaluation"));
    json_array_append_new(cols, json_string("start"));
    json_object_set_new(e, "evaluation", ev);
    json_object_set_new(e, "start", st);
    for (int k = 0; k < 4; k++) {
        json_t *a = json_array();
        for (long i = 0; i < r->n; i++)
            json_array_append_new(a, json_real(field(&r->evals[i], k)));
        json_array_append_new(cols, json_string(names[k]));
        json_object_set_new(e, names[k], a);
    }
    for (int k = 0; k < r->nparams; k++) {
        char x[16];
        snprintf(x, sizeof x, "x%d", k + 1);
        json_array_append_new(cols, json_string(x));
        json_object_set_new(e, x, numbers(r->x + k, r->n, (size_t)r->nparams));
    }
    json_object_set_new(e, "columns", cols);
    return e;
}

/* pareto: the front (as pareto.csv's columns) and the sine curve. */
static void pareto_parts(json_t *j, const bac_gait_result *r, const bac_gait_search_opts *o)
{
    json_t *f = json_object(), *ev = json_array(), *eta = json_array(), *sp = json_array(),
           *w = json_array();
    for (long k = 0; k < r->nfront; k++) {
        const bac_gait_eval *e = &r->evals[r->front[k]];
        json_array_append_new(ev, json_integer(r->front[k] + 1));
        json_array_append_new(eta, json_real(e->a));
        json_array_append_new(sp, json_real(fabs(e->b)));
        json_array_append_new(w, json_real(bac_gait_run_weight(e->start / o->starts, o->pareto)));
    }
    json_object_set_new(f, "evaluation", ev);
    json_object_set_new(f, "eta", eta);
    json_object_set_new(f, "speed", sp);
    json_object_set_new(f, "weight", w);
    json_object_set_new(j, "front", f);
    json_object_set_new(j, "sine", json_pack("{s:o, s:o, s:o}", "nlambda",
                                             numbers(r->sine, BAC_GAIT_SINE_POINTS, 3), "eta",
                                             numbers(r->sine + 1, BAC_GAIT_SINE_POINTS, 3),
                                             "speed", numbers(r->sine + 2, BAC_GAIT_SINE_POINTS,
                                                              3)));
}

/* The result as JSON: gait.json's object (study_text.h; no re-run from a
 * file), speed_max, the baseline sines, the evaluations (in place of
 * their count), with pareto the front and sine curve. */
static char *result_text(const bac_gait_result *r, const bac_gait_search_opts *o, int wall)
{
    const bac_gait_baseline *bl = &r->base;
    json_t *j = bac_gait_json(r, o, NULL);
    if (!j)
        return NULL;
    if (!o->pareto)
        json_object_set_new(j, "speed_max", json_real(r->umax));
    json_object_set_new(j, "sine_baseline",
                        json_pack("{s:f, s:f, s:f, s:f, s:f, s:f, s:f, s:f}", "dphi", bl->dphi,
                                  "value", bl->value, "power", bl->power, "nlambda", bl->nlambda,
                                  "eta_max", bl->eta_max, "nlambda_eta_max", bl->nl_eta,
                                  "speed_max", bl->speed_max, "nlambda_speed_max",
                                  bl->nl_speed));
    json_object_set_new(j, "evaluations", evaluations(r, wall));
    if (o->pareto)
        pareto_parts(j, r, o);
    char *t = json_dumps(j, JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(17));
    json_decref(j);
    return t;
}

int bac_api_gait(const char *params, const double *prior, int rows, int cols, char **result_json,
                 char *errmsg, size_t cap)
{
    if (errmsg && cap)
        errmsg[0] = '\0';
    if (result_json)
        *result_json = NULL;
    bac_err err;
    bac_scene sc;
    bac_gait_search_opts o;
    bac_gait_eval *pe = NULL;
    double *px = NULL;
    bac_gait_result r = {.ibest = -1, .bad = -1};
    bac_status st = read_params(params, &sc, &o, &err);
    if (!st && !(st = bac_gait_search_check(&sc, &o, &err))) {
        bac_gait g = {.family = o.family, .harmonics = o.harmonics, .objective = o.objective};
        st = read_prior(prior, rows, cols, bac_gait_nparams(&g, sc.nrods), &o, &pe, &px, &err);
    }
    if (!st)
        st = bac_gait_search(&sc, &o, &r, &err);
    if (!st && result_json && !(*result_json = result_text(&r, &o, sc.wall)))
        st = bac_fail(&err, BAC_ENOMEM, "out of memory for the result");
    bac_gait_result_free(&r);
    free(pe);
    free(px);
    if (st && errmsg && cap)
        snprintf(errmsg, cap, "%s", err.msg);
    return (int)st;
}
