/*
 * api.c: the flat entry point for foreign callers (see api.h): parameters
 * as one text, the period's summary.json and timeseries.csv as texts.
 * The parameters go through bac_scene_set one by one, in the order given,
 * exactly as `bacillaria run` applies its flags; what the CLI adds around
 * the period (the size announcement, the progress bar, the files) is left
 * out. Nothing prints.
 */
#include "api/api.h"
#include "api/api_json.h"

#include <ctype.h>
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/bac_err.h"
#include "io/output.h"
#include "io/run_opts.h"
#include "io/sliding_file.h"
#include "io/units.h"
#include "io/version.h"
#include "flow/flow.h"
#include "period/instant.h"
#include "period/period.h"
#include "model/scene.h"
#include "model/kinds.h"

/* What one call collects besides the scene: run's flags (threads, units,
 * and the sliding data's period and sliding_units) and the command line
 * that gives the same numbers (for summary.json's record). */
typedef struct {
    bac_period_opts popts;
    bac_units units; /* mu == 0: none */
    bac_sliding_opts sliding; /* period and sliding_units (no path: the data are an array) */
    int nrods_given; /* nrods was among the parameters */
    char *command;   /* "bacillaria run --nrods 8 ...", malloc'd */
    size_t len, cap;
} api_call;

/* A computed period, kept for the flow at an instant (api.h). The handle's
 * scene owns its sliding data (src/model/scene.h; none without), which the
 * period's scene borrows: bac_api_period_free clears it last. */
struct bac_api_period {
    bac_scene scene;
    bac_period p;
    bac_units units;
    char *command;
};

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

/* run's flags among the keys: the rows run reads them with (run_opts.h). */
static const bac_param call_rows[] = {
    {BAC_ROW_THREADS, .offset = offsetof(api_call, popts.threads)},
    {BAC_ROW_UNITS, .offset = offsetof(api_call, units)},
    {0}};

/* The row of run's flag key, and where its field is; NULL for a scene's. */
static const bac_param *call_row(api_call *c, const char *key, void **base)
{
    const bac_param *r = bac_param_in(call_rows, key);
    *base = c;
    if (r)
        return r;
    r = bac_param_in(bac_sliding_rows, key);
    *base = &c->sliding;
    return r && r->type != BAC_PARAM_STR ? r : NULL; /* sliding FILE: here an array */
}

/* One key and its text (NULL: the key alone, the flag's bare value). */
static bac_status apply(api_call *c, bac_scene *scene, const char *key, const char *text,
                        bac_err *err)
{
    void *base;
    const bac_param *r = call_row(c, key, &base);
    if (r) {
        bac_status st = bac_param_set(r, base, text, err);
        if (!st)
            cmd_flag(c, r->name, 0, text);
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
    if (p == bac_param_find("nrods"))
        c->nrods_given = 1;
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
        const char *val;
        if ((st = bac_api_value_text(key, v, num, &val, err)) ||
            (st = apply(c, scene, key, val, err)))
            break;
    }
    json_decref(o);
    return st;
}

bac_status bac_api_value_text(const char *key, const json_t *v, char num[64], const char **text,
                              bac_err *err)
{
    *text = num;
    if (json_is_string(v))
        *text = json_string_value(v);
    else if (json_is_integer(v))
        snprintf(num, 64, "%lld", (long long)json_integer_value(v));
    else if (json_is_real(v))
        bac_format_double(num, json_real_value(v));
    else if (json_is_true(v))
        *text = "on";
    else if (json_is_false(v))
        *text = "off";
    else if (json_is_null(v))
        *text = "auto";
    else
        return bac_fail(err, BAC_EINPUT,
                        "%.60s: a value must be a string, a number, true, false or null", key);
    return BAC_OK;
}

bac_status bac_api_numbers_text(const char *key, const json_t *v, char *buf, size_t cap,
                                bac_err *err)
{
    size_t n = json_array_size(v), len = 0;
    if (n == 0)
        return bac_fail(err, BAC_EINPUT, "%.60s: empty list", key);
    buf[0] = '\0';
    for (size_t i = 0; i < n; i++) {
        const json_t *e = json_array_get(v, i);
        char num[64];
        if (!json_is_number(e))
            return bac_fail(err, BAC_EINPUT, "%.60s[%zu]: not a number", key, i);
        bac_format_double(num, json_number_value(e));
        len += (size_t)snprintf(buf + len, cap - len, "%s%s", i ? "," : "", num);
        if (len >= cap)
            return bac_fail(err, BAC_EINPUT, "%.60s: too many numbers", key);
    }
    return BAC_OK;
}

/* Copy the error into the caller's buffer; the status. */
static int fail_out(bac_status st, const bac_err *err, char *errmsg, size_t cap)
{
    if (errmsg && cap)
        snprintf(errmsg, cap, "%s", err->msg);
    return (int)st;
}

/* The sliding data of the call (rows x cols, row-major) attached to the
 * scene as run's --sliding attaches a file's: nrods is the columns' N
 * (a conflicting nrods is refused), the law that takes data. */
static bac_status attach_array(api_call *c, bac_api_period *h, const double *sliding, int rows,
                               int cols, bac_err *err)
{
    if (c->nrods_given && cols != h->scene.nrods)
        return bac_fail(err, BAC_EINPUT,
                        "nrods %d, but the sliding data have %d columns (t,L1,...,L%d: nrods %d)",
                        h->scene.nrods, cols, cols - 1, cols);
    bac_sliding_data *tab;
    bac_status st = bac_sliding_data_from_array(sliding, rows, cols,
                                                bac_rods_of(&h->scene)->aspect, c->sliding.period,
                                                c->sliding.units_h, &tab, err);
    if (st)
        return st;
    h->scene.nrods = cols;
    bac_scene_take_sliding(&h->scene, tab); /* the handle's scene owns them */
    char what[64];
    snprintf(what, sizeof what, "ARRAY(%dx%d)", rows, cols);
    cmd_flag(c, "sliding", 0, what);
    return BAC_OK;
}

int bac_api_period_new(const char *params, const double *sliding, int rows, int cols,
                       bac_api_period **out, char *errmsg, size_t cap)
{
    if (errmsg && cap)
        errmsg[0] = '\0';
    bac_err err;
    if (!out)
        return fail_out(bac_fail(&err, BAC_EINPUT, "bac_api_period_new: out is NULL"), &err,
                        errmsg, cap);
    *out = NULL;
    bac_api_period *h = calloc(1, sizeof *h);
    if (!h)
        return fail_out(bac_fail(&err, BAC_ENOMEM, "out of memory"), &err, errmsg, cap);
    bac_scene_defaults(&h->scene);
    api_call c = {.command = NULL};
    bac_period_opts_default(&c.popts);
    cmd_add(&c, "bacillaria run");

    const char *t = params ? params : "";
    while (isspace((unsigned char)*t))
        t++;
    bac_status st = *t == '{' ? apply_json(&c, &h->scene, t, &err)
                              : apply_pairs(&c, &h->scene, t, &err);
    if (!st && sliding)
        st = attach_array(&c, h, sliding, rows, cols, &err);
    else if (!st && (c.sliding.period > 0.0 || c.sliding.units_h))
        st = bac_fail(&err, BAC_EINPUT,
                      "period and sliding_units describe sliding data, and none were given");
    if (!st)
        st = bac_scene_layout(&h->scene, NULL, &err);
    if (!st)
        st = bac_period_compute(&h->scene, &c.popts, &h->p, &err);
    if (st) {
        free(c.command);
        bac_scene_clear(&h->scene);
        free(h);
        return fail_out(st, &err, errmsg, cap);
    }
    h->units = c.units;
    h->command = c.command;
    *out = h;
    return BAC_OK;
}

void bac_api_period_free(bac_api_period *h)
{
    if (!h)
        return;
    bac_period_free(&h->p);
    bac_scene_clear(&h->scene); /* after the period, which borrowed its data */
    free(h->command);
    free(h);
}

int bac_api_period_texts(const bac_api_period *h, char **summary_json, char **timeseries_csv,
                         char **forces_csv, char *errmsg, size_t cap)
{
    char **outs[3] = {summary_json, timeseries_csv, forces_csv};
    for (int i = 0; i < 3; i++)
        if (outs[i])
            *outs[i] = NULL;
    if (errmsg && cap)
        errmsg[0] = '\0';
    bac_err err;
    if (!h)
        return fail_out(bac_fail(&err, BAC_EINPUT, "bac_api_period_texts: no period (NULL)"),
                        &err, errmsg, cap);
    const bac_period *p = &h->p;
    bac_provenance prov = {.command = h->command};
    size_t len = 0;
    char *text[3] = {NULL, NULL, NULL};
    int missing = 0;
    if (summary_json && !(text[0] = bac_summary_json_si(p, &prov,
                                                        h->units.mu > 0 ? &h->units : NULL)))
        missing = 1;
    if (timeseries_csv && !(text[1] = bac_timeseries_csv(p, &len)))
        missing = 1;
    if (forces_csv && p->forces && !(text[2] = bac_forces_csv(p, &len)))
        missing = 1;
    if (missing) {
        for (int i = 0; i < 3; i++)
            free(text[i]);
        return fail_out(bac_fail(&err, BAC_ENOMEM, "out of memory writing the results"), &err,
                        errmsg, cap);
    }
    for (int i = 0; i < 3; i++)
        if (outs[i])
            *outs[i] = text[i];
    return BAC_OK;
}

int bac_api_flow(const bac_api_period *h, double t, size_t npts, const double *pts, double *u,
                 char *errmsg, size_t cap)
{
    if (errmsg && cap)
        errmsg[0] = '\0';
    bac_err err;
    if (!h)
        return fail_out(bac_fail(&err, BAC_EINPUT, "flow: no period (NULL)"), &err, errmsg, cap);
    if (!(t >= 0.0 && isfinite(t)))
        return fail_out(bac_fail(&err, BAC_EINPUT, "flow: t must be a finite time >= 0 (T), "
                                                   "got %g",
                                 t),
                        &err, errmsg, cap);
    if (npts && (!pts || !u))
        return fail_out(bac_fail(&err, BAC_EINPUT, "flow: points or velocities NULL"), &err,
                        errmsg, cap);
    for (size_t k = 0; k < npts; k++) {
        const double *x = pts + 3 * k;
        if (!isfinite(x[0]) || !isfinite(x[1]) || !isfinite(x[2]))
            return fail_out(bac_fail(&err, BAC_EINPUT,
                                     "flow: point %zu (%g, %g, %g) is not finite", k, x[0],
                                     x[1], x[2]),
                            &err, errmsg, cap);
        if (h->p.held && x[2] < 0.0)
            return fail_out(bac_fail(&err, BAC_EINPUT,
                                     "flow: point %zu (%g, %g, %g) is below the wall (z = 0): "
                                     "no fluid there",
                                     k, x[0], x[1], x[2]),
                            &err, errmsg, cap);
    }
    bac_instant in;
    bac_status st = bac_instant_at(&h->scene, &h->p, t, &in, &err);
    if (st)
        return fail_out(st, &err, errmsg, cap);
    bac_flow_velocity(in.kernel, (size_t)in.nblobs, in.pos, in.lambda, in.blob_radius, 1.0, npts,
                      pts, u);
    bac_instant_free(&in);
    for (size_t k = 0; k < 3 * npts; k++)
        if (!isfinite(u[k]))
            return fail_out(bac_fail(&err, BAC_ENUM, "flow: the velocity at point %zu is not "
                                                     "finite",
                                     k / 3),
                            &err, errmsg, cap);
    return BAC_OK;
}

int bac_api_run(const char *params, char **summary_json, char **timeseries_csv, char *errmsg,
                size_t cap)
{
    if (summary_json)
        *summary_json = NULL;
    if (timeseries_csv)
        *timeseries_csv = NULL;
    bac_api_period *h;
    int st = bac_api_period_new(params, NULL, 0, 0, &h, errmsg, cap);
    if (st)
        return st;
    st = bac_api_period_texts(h, summary_json, timeseries_csv, NULL, errmsg, cap);
    bac_api_period_free(h);
    return st;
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
