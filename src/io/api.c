/*
 * api.c: the flat entry point for foreign callers (see api.h): parameters
 * as one text, the period's summary.json and timeseries.csv as texts.
 * The parameters go through bac_scene_set one by one, in the order given,
 * exactly as `bacillaria run` applies its flags; what the CLI adds around
 * the period (the size announcement, the progress bar, the files) is left
 * out. Nothing prints.
 */
#include "io/api.h"

#include <ctype.h>
#include <jansson.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/bac_err.h"
#include "io/output.h"
#include "io/units.h"
#include "io/version.h"
#include "model/period.h"
#include "model/scene.h"

/* What one call collects besides the scene: run's two flags and the
 * command line that gives the same numbers (for summary.json's record). */
typedef struct {
    bac_period_opts popts;
    bac_units units; /* mu == 0: none */
    char *command;   /* "bacillaria run --nrods 8 ...", malloc'd */
    size_t len, cap;
} api_call;

/* Append text to the command (a failed realloc leaves it shorter: the
 * record is then incomplete, the numbers are not affected). */
static void cmd_add(api_call *c, const char *text)
{
    size_t n = strlen(text);
    if (c->len + n + 1 > c->cap) {
        size_t cap = 2 * (c->len + n + 1);
        char *p = realloc(c->command, cap);
        if (!p)
            return;
        c->command = p;
        c->cap = cap;
    }
    memcpy(c->command + c->len, text, n + 1);
    c->len += n;
}

/* " --name value" (" --name=value" for a flag that may stand alone, as
 * --wall: its value must be joined to it), the value in single quotes
 * unless it is a plain word. */
static void cmd_flag(api_call *c, const char *name, int joined, const char *value)
{
    cmd_add(c, " --");
    cmd_add(c, name);
    if (!value)
        return;
    int plain = *value != '\0';
    for (const char *v = value; *v; v++)
        if (!isalnum((unsigned char)*v) && !strchr("._:,+-=/", *v))
            plain = 0;
    cmd_add(c, joined ? "=" : " ");
    if (plain) {
        cmd_add(c, value);
        return;
    }
    cmd_add(c, "'");
    for (const char *v = value; *v; v++) {
        char one[2] = {*v, '\0'};
        cmd_add(c, *v == '\'' ? "'\\''" : one);
    }
    cmd_add(c, "'");
}

/* One key and its text (NULL: the key alone, the flag's bare value). */
static bac_status apply(api_call *c, bac_scene *scene, const char *key, const char *text,
                        bac_err *err)
{
    if (!strcmp(key, "threads")) {
        int t = 0;
        bac_status st = bac_parse_int(text ? text : "", "threads", &t, err);
        if (st)
            return st;
        if (t < 1 || t > 1024)
            return bac_fail(err, BAC_EINPUT, "threads must be in [1, 1024], got %d", t);
        c->popts.threads = t;
        cmd_flag(c, "threads", 0, text);
        return BAC_OK;
    }
    if (!strcmp(key, "units")) {
        bac_status st = bac_units_parse(text ? text : "", "units", &c->units, err);
        if (!st)
            cmd_flag(c, "units", 0, text);
        return st;
    }
    const bac_param *p = bac_param_find(key);
    if (!p)
        return bac_fail(err, BAC_EINPUT,
                        "unknown parameter '%.60s' (the scene parameters of bacillaria run "
                        "--help, '_' for '-'; or threads, units)",
                        key);
    bac_status st = bac_scene_set(scene, p, text, err);
    if (!st)
        cmd_flag(c, p->name, p->bare != NULL, text);
    return st;
}

static int is_name_start(int ch) { return isalpha((unsigned char)ch); }
static int is_name_char(int ch) { return isalnum((unsigned char)ch) || ch == '-' || ch == '_'; }

/* Whether s (just after a ',') begins a new pair: blanks, a name, blanks,
 * then '=', ',' or the end; or only blanks (a trailing ',' ends the list). */
static int starts_pair(const char *s)
{
    while (isspace((unsigned char)*s))
        s++;
    if (*s == '\0')
        return 1;
    if (!is_name_start(*s))
        return 0;
    while (is_name_char(*s))
        s++;
    while (isspace((unsigned char)*s))
        s++;
    return *s == '=' || *s == ',' || *s == '\0';
}

/* [s, e) with the blanks at both ends dropped, into a new string. */
static char *trimmed(const char *s, const char *e)
{
    while (s < e && isspace((unsigned char)*s))
        s++;
    while (e > s && isspace((unsigned char)e[-1]))
        e--;
    char *out = malloc((size_t)(e - s) + 1);
    if (out) {
        memcpy(out, s, (size_t)(e - s));
        out[e - s] = '\0';
    }
    return out;
}

static bac_status apply_pairs(api_call *c, bac_scene *scene, const char *text, bac_err *err)
{
    const char *s = text;
    while (*s) {
        /* the pair runs to the next ',' that starts a pair, or the end */
        const char *e = s;
        while (*e && !(*e == ',' && starts_pair(e + 1)))
            e++;
        const char *eq = memchr(s, '=', (size_t)(e - s));
        char *key = trimmed(s, eq ? eq : e);
        char *val = eq ? trimmed(eq + 1, e) : NULL;
        bac_status st = BAC_OK;
        if (!key || (eq && !val))
            st = bac_fail(err, BAC_ENOMEM, "params: out of memory");
        else if (!*key && (eq || e > s))
            st = bac_fail(err, BAC_EINPUT, "params: a value without a key: '%.60s'",
                          val ? val : "");
        else if (*key)
            st = apply(c, scene, key, val, err);
        free(key);
        free(val);
        if (st)
            return st;
        s = *e ? e + 1 : e;
    }
    return BAC_OK;
}

static bac_status apply_json(api_call *c, bac_scene *scene, const char *text, bac_err *err)
{
    json_error_t je;
    json_t *o = json_loads(text, JSON_REJECT_DUPLICATES, &je);
    if (!o)
        return bac_fail(err, BAC_EINPUT, "params: not JSON: %s (line %d, column %d)", je.text,
                        je.line, je.column);
    if (!json_is_object(o)) {
        json_decref(o);
        return bac_fail(err, BAC_EINPUT, "params: JSON must be an object of parameters");
    }
    const char *key;
    json_t *v;
    bac_status st = BAC_OK;
    json_object_foreach(o, key, v) {
        char num[64];
        const char *val = num;
        if (json_is_string(v))
            val = json_string_value(v);
        else if (json_is_integer(v))
            snprintf(num, sizeof num, "%lld", (long long)json_integer_value(v));
        else if (json_is_real(v))
            bac_format_double(num, json_real_value(v));
        else if (json_is_true(v))
            val = "on";
        else if (json_is_false(v))
            val = "off";
        else if (json_is_null(v))
            val = "auto";
        else {
            st = bac_fail(err, BAC_EINPUT,
                          "%.60s: a value must be a string, a number, true, false or null",
                          key);
            break;
        }
        if ((st = apply(c, scene, key, val, err)))
            break;
    }
    json_decref(o);
    return st;
}

int bac_api_run(const char *params, char **summary_json, char **timeseries_csv, char *errmsg,
                size_t cap)
{
    if (summary_json)
        *summary_json = NULL;
    if (timeseries_csv)
        *timeseries_csv = NULL;
    if (errmsg && cap)
        errmsg[0] = '\0';

    bac_err err;
    bac_scene scene;
    bac_scene_defaults(&scene);
    api_call c = {.command = NULL};
    bac_period_opts_default(&c.popts);
    cmd_add(&c, "bacillaria run");

    const char *t = params ? params : "";
    while (isspace((unsigned char)*t))
        t++;
    bac_status st = *t == '{' ? apply_json(&c, &scene, t, &err) : apply_pairs(&c, &scene, t, &err);
    if (!st)
        st = bac_scene_layout(&scene, NULL, &err);
    bac_period p;
    int have_p = 0;
    if (!st && !(st = bac_period_compute(&scene, &c.popts, &p, &err)))
        have_p = 1;
    char *summary = NULL, *series = NULL;
    if (!st) {
        bac_provenance prov = {.command = c.command};
        size_t len = 0;
        summary = bac_summary_json_si(&p, &prov, c.units.mu > 0 ? &c.units : NULL);
        series = bac_timeseries_csv(&p, &len);
        if (!summary || !series)
            st = bac_fail(&err, BAC_ENOMEM, "out of memory writing the results");
    }
    if (have_p)
        bac_period_free(&p);
    free(c.command);
    if (st) {
        free(summary);
        free(series);
        if (errmsg && cap)
            snprintf(errmsg, cap, "%s", err.msg);
        return (int)st;
    }
    if (summary_json)
        *summary_json = summary;
    else
        free(summary);
    if (timeseries_csv)
        *timeseries_csv = series;
    else
        free(series);
    return BAC_OK;
}

void bac_api_free(char *text) { free(text); }

const char *bac_api_version(void) { return BAC_VERSION; }

static const char *type_name(bac_param_type t)
{
    return t == BAC_PARAM_INT ? "int" : t == BAC_PARAM_WAVEFORM ? "waveform" : "double";
}

/* The default as JSON: a number, or a word of the choices, the waveform's
 * text, "auto". */
static json_t *default_value(const bac_param *p)
{
    if (p->type == BAC_PARAM_WAVEFORM)
        return json_string(p->def_text ? p->def_text : "");
    if (p->auto_allowed)
        return json_string("auto");
    if (p->choices) {
        char w[64];
        return json_string(bac_choice_word(p->choices, (int)p->def, w, sizeof w));
    }
    return p->type == BAC_PARAM_INT ? json_integer((json_int_t)p->def) : json_real(p->def);
}

char *bac_api_params(void)
{
    size_t n;
    const bac_param *ps = bac_params(&n);
    json_t *a = json_array();
    if (!a)
        return NULL;
    for (size_t i = 0; i < n; i++) {
        const bac_param *p = &ps[i];
        json_t *o = json_object();
        json_object_set_new(o, "name", json_string(p->name));
        json_object_set_new(o, "unit", json_string(p->unit));
        json_object_set_new(o, "type", json_string(type_name(p->type)));
        json_object_set_new(o, "min", json_real(p->min));
        json_object_set_new(o, "max", json_real(p->max));
        json_object_set_new(o, "min_open", json_boolean(p->min_open));
        json_object_set_new(o, "max_open", json_boolean(p->max_open));
        json_object_set_new(o, "default", default_value(p));
        json_object_set_new(o, "choices", p->choices ? json_string(p->choices) : json_null());
        json_object_set_new(o, "help", json_string(p->help));
        json_array_append_new(a, o);
    }
    char *text = json_dumps(a, JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(17));
    json_decref(a);
    return text;
}
