/*
 * api_evolve.c: a scene integrated in time for foreign callers (api.h,
 * "Scenes that evolve in time"): `bacillaria evolve` without its folder,
 * its files' texts from the same engine (src/evolve/evolve.h) and the same
 * writers (src/io/evolve_files.h), so the numbers are the same bytes.
 * Nothing prints and no file is touched.
 */
#include "api/api.h"
#include "api/api_json.h"

#include <jansson.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/bac_err.h"
#include "evolve/evolve.h"
#include "evolve/transport.h"
#include "io/evolve_files.h"
#include "model/scene.h"

/* evolve's row called key ('_' for '-'), NULL if none. */
static const bac_param *evolve_row(const char *key)
{
    for (const bac_param *p = bac_evolve_rows; p->name; p++)
        if (bac_param_name_is(key, p->name))
            return p;
    return NULL;
}

/* A value as its flag's text; an array of numbers (a centre, an
 * orientation) as "a,b,c". */
static bac_status value_text(const char *key, const json_t *v, char *buf, size_t cap,
                             const char **text, bac_err *err)
{
    if (!json_is_array(v)) {
        char num[64];
        bac_status st = bac_api_value_text(key, v, num, text, err);
        if (!st && *text == num) {
            snprintf(buf, cap, "%s", num);
            *text = buf;
        }
        return st;
    }
    *text = buf;
    return bac_api_numbers_text(key, v, buf, cap, err);
}

/* One key onto the settings (evolve's rows) or the scene. */
static bac_status apply_key(bac_evolve_settings *es, bac_scene *scene, const char *key,
                            const json_t *v, bac_err *err)
{
    char buf[512];
    const char *text;
    bac_status st = value_text(key, v, buf, sizeof buf, &text, err);
    if (st)
        return st;
    const bac_param *row = evolve_row(key);
    if (row)
        return bac_param_set(row, es, text, err);
    const bac_param *p = bac_param_find(key);
    if (!p)
        return bac_fail(err, BAC_EINPUT,
                        "unknown parameter '%.60s' (the scene parameters of bacillaria run "
                        "--help, '_' for '-'; evolve's own of bacillaria evolve --help; or "
                        "bodies)",
                        key);
    return bac_scene_set(scene, p, text, err);
}

/* A JSON object's keys onto es and scene, "bodies" kept aside. */
static bac_status apply_object(const json_t *o, bac_evolve_settings *es, bac_scene *scene,
                               const json_t **bodies, bac_err *err)
{
    const char *key;
    json_t *v;
    json_object_foreach((json_t *)o, key, v) {
        if (bodies && !strcmp(key, "bodies")) {
            if (!json_is_array(v) || json_array_size(v) < 1 ||
                json_array_size(v) > BAC_EVOLVE_BODIES_MAX)
                return bac_fail(err, BAC_EINPUT, "bodies must be a list of 1 to %d objects",
                                BAC_EVOLVE_BODIES_MAX);
            *bodies = v;
            continue;
        }
        bac_status st = apply_key(es, scene, key, v, err);
        if (st)
            return st;
    }
    return BAC_OK;
}

/* The bodies: the top level's scene and start alone, or each of "bodies"
 * over it (scene keys, centre, orientation, phase). */
static bac_status make_bodies(const bac_scene *top, const bac_evolve_settings *es,
                              const json_t *list, bac_evolve_body *b, size_t *nb, bac_err *err)
{
    size_t n = list ? json_array_size(list) : 1;
    for (size_t k = 0; k < n; k++) {
        bac_scene s = *top;
        bac_evolve_settings mine = *es;
        const json_t *o = list ? json_array_get(list, k) : NULL;
        bac_status st = BAC_OK;
        if (o && !json_is_object(o))
            st = bac_fail(err, BAC_EINPUT, "bodies[%zu] must be an object", k);
        if (!st && o)
            st = apply_object(o, &mine, &s, NULL, err);
        if (!st)
            st = bac_scene_kind_defaults(&s, err);
        if (!st)
            st = bac_scene_layout(&s, NULL, err);
        if (st) {
            if (list) {
                bac_err inner = *err;
                return bac_fail(err, st, "bodies[%zu]: %s", k, inner.msg);
            }
            return st;
        }
        b[k] = (bac_evolve_body){.scene = s, .phase = mine.phase};
        memcpy(b[k].start.x, mine.centre, sizeof mine.centre);
        memcpy(b[k].start.q, mine.orientation, sizeof mine.orientation);
    }
    *nb = n;
    return BAC_OK;
}

static bac_status read_call(const char *params, bac_evolve_settings *es, bac_scene *top,
                            json_t **root, const json_t **bodies, bac_err *err)
{
    bac_evolve_settings_default(es);
    bac_scene_defaults(top);
    *root = NULL;
    *bodies = NULL;
    const char *t = params ? params + strspn(params, " \t\r\n") : "";
    if (*t) {
        json_error_t je;
        *root = json_loads(t, JSON_REJECT_DUPLICATES, &je);
        if (!*root)
            return bac_fail(err, BAC_EINPUT, "params: not JSON: %s (line %d, column %d)",
                            je.text, je.line, je.column);
        if (!json_is_object(*root))
            return bac_fail(err, BAC_EINPUT, "params: JSON must be an object of parameters");
        bac_status st = apply_object(*root, es, top, bodies, err);
        if (st)
            return st;
    }
    bac_evolve_settings_flow(es);
    return bac_scene_kind_defaults(top, err);
}

/* params read into the settings and the bodies (b: malloc'd, the
 * caller frees it and root with json_decref, also on an error). */
static bac_status read_bodies(const char *params, bac_evolve_settings *es, json_t **root,
                              bac_evolve_body **b, size_t *nb, bac_err *err)
{
    bac_scene top;
    const json_t *list = NULL;
    bac_status st = read_call(params, es, &top, root, &list, err);
    if (!st && !(*b = calloc(list ? json_array_size(list) : 1, sizeof **b)))
        st = bac_fail(err, BAC_ENOMEM, "out of memory");
    if (!st)
        st = make_bodies(&top, es, list, *b, nb, err);
    return st;
}

static bac_status texts(const bac_evolve_result *r, const bac_evolve_opts *o, char **out[4],
                        bac_err *err)
{
    size_t len;
    *out[0] = bac_evolve_trajectory_csv(r, &len);
    *out[1] = bac_evolve_periods_csv(r, o->steps, &len);
    if (out[2])
        *out[2] = r->ntracers ? bac_evolve_tracers_csv(r, &len) : NULL;
    *out[3] = bac_evolve_summary_json(r, o, NULL);
    if (!*out[0] || !*out[1] || (out[2] && r->ntracers && !*out[2]) || !*out[3])
        return bac_fail(err, BAC_ENOMEM, "out of memory writing the results");
    return BAC_OK;
}

int bac_api_evolve(const char *params, const double *tracers, size_t ntracers,
                   char **trajectory_csv, char **periods_csv, char **tracers_csv,
                   char **summary_json, char *errmsg, size_t cap)
{
    bac_err err;
    if (errmsg && cap)
        errmsg[0] = '\0';
    char **out[4] = {trajectory_csv, periods_csv, tracers_csv, summary_json};
    bac_status st = BAC_OK;
    if (!trajectory_csv || !periods_csv || !summary_json)
        st = bac_fail(&err, BAC_EINPUT, "bac_api_evolve: an output pointer is NULL");
    for (int i = 0; i < 4 && !st; i++)
        if (out[i])
            *out[i] = NULL;
    bac_evolve_settings es;
    json_t *root = NULL;
    bac_evolve_body *b = NULL;
    size_t nb = 0;
    if (!st)
        st = read_bodies(params, &es, &root, &b, &nb, &err);
    es.eo.tracers = tracers;
    es.eo.ntracers = tracers ? ntracers : 0;
    bac_evolve_result r = {0};
    if (!st)
        st = bac_evolve_run(b, nb, &es.eo, &r, &err);
    if (!st)
        st = texts(&r, &es.eo, out, &err);
    bac_evolve_result_free(&r);
    free(b);
    json_decref(root);
    if (st) {
        for (int i = 0; i < 4; i++)
            if (out[i]) {
                free(*out[i]);
                *out[i] = NULL;
            }
        if (errmsg && cap)
            snprintf(errmsg, cap, "%s", err.msg);
    }
    return (int)st;
}

static char *transport_json(const bac_transport *t, const bac_transport_plane *p)
{
    json_t *o = json_object();
    json_object_set_new(o, "x", json_real(p->x));
    json_object_set_new(o, "n", json_integer(p->n));
    json_object_set_new(o, "scale", json_real(p->scale));
    json_object_set_new(o, "u_max", json_real(p->u_max));
    json_object_set_new(o, "mirror_y", json_boolean(p->mirror_y));
    json_object_set_new(o, "volume", json_real(t->volume));
    json_object_set_new(o, "patch", json_real(t->patch));
    json_object_set_new(o, "linear", json_real(t->linear));
    json_object_set_new(o, "inside", json_real(t->inside));
    json_object_set_new(o, "reach", json_real(t->reach));
    json_object_set_new(o, "tracers", json_integer((json_int_t)t->tracers));
    json_object_set_new(o, "wall_seconds", json_real(t->seconds));
    char *text = json_dumps(o, JSON_INDENT(2) | JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(17));
    json_decref(o);
    return text;
}

int bac_api_transport(const char *params, double x, int n, double scale, double u_max,
                      int mirror_y, char **json_text, char *errmsg, size_t cap)
{
    bac_err err;
    if (errmsg && cap)
        errmsg[0] = '\0';
    bac_status st = BAC_OK;
    if (!json_text)
        st = bac_fail(&err, BAC_EINPUT, "bac_api_transport: the output pointer is NULL");
    else
        *json_text = NULL;
    bac_evolve_settings es;
    json_t *root = NULL;
    bac_evolve_body *b = NULL;
    size_t nb = 0;
    if (!st)
        st = read_bodies(params, &es, &root, &b, &nb, &err);
    bac_transport_plane plane = {.x = x, .n = n, .scale = scale, .u_max = u_max,
                                 .mirror_y = mirror_y != 0};
    bac_transport t;
    if (!st)
        st = bac_evolve_transport(b, nb, &es.eo, &plane, &t, &err);
    if (!st && !(*json_text = transport_json(&t, &plane)))
        st = bac_fail(&err, BAC_ENOMEM, "out of memory writing the result");
    free(b);
    json_decref(root);
    if (st && errmsg && cap)
        snprintf(errmsg, cap, "%s", err.msg);
    return (int)st;
}
