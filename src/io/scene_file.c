/*
 * scene_file.c: INI scene files, parsed with inih (Debian libinih, r55) from
 * memory so the same code path serves files, tests and the fuzzer.
 *
 * What it does: see scene_file.h for the format. Every key is looked up in
 * the parameter table (bac_param_find) and parsed by bac_scene_set, so the
 * file accepts exactly what the CLI accepts, with the same messages,
 * prefixed by "file:line: ".
 *
 * How the line numbers are found. inih calls our handler without a line
 * number and returns only the line of the first error (its own or a handler
 * refusal). So:
 *   1. We copy the text, dropping a UTF-8 byte order mark and every line's
 *      leading blanks. That turns off inih's multi-line continuation (an
 *      indented "aspect = 5" after "nrods = 4" would otherwise be read as a
 *      second value of nrods), which scene files never need. Lines longer
 *      than inih's buffer (INI_MAX_LINE) would be split by inih and shift
 *      its line count, so they are blanked in the copy and reported by us.
 *      Section headers are checked here too, so an empty unknown section is
 *      still an error. When bodies are read, the K-th [body] header becomes
 *      [bK] in the copy and a [sliding] after it [sK] (never longer than
 *      the header it replaces but by a byte past body 999), so the handler,
 *      which inih tells only a section's name, knows whose key it is.
 *   2. The handler applies values to a working copy of the scene and
 *      records its first refusal (key and message).
 *   3. The first error in line order wins: our own (long line, unknown
 *      section) or inih's returned line. For inih's line we re-read that
 *      line of the copy: a "key = value" line means the handler refused it
 *      (inih has no other error for such lines), anything else is malformed.
 *
 * Names, values and lines shown in messages have control bytes escaped and
 * are cut at 60 bytes, so a message is always one printable line.
 *
 * Inline comments: inih strips " ;..." itself; the handler also strips
 * " #..." from values (no value ever contains '#').
 *
 * What it does not do: no cross-parameter checks (bac_scene_layout), no
 * printing, no writing of scene files.
 *
 * Memory: the text copy (and the file buffer in bac_scene_read_file) are
 * freed before return. A [sliding] section's data are handed to the scene
 * (bac_scene_take_sliding: it releases the data it owned); a file that
 * fails leaves the scene and its data untouched. Each body's scene takes
 * a reference of its own (bac_scene_copy of the data the scene had, or
 * its own data read for it), dropped by bac_scene_bodies_clear.
 */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <ini.h>

#include "io/scene_file.h"
#include "io/text.h"
#include "io/run_opts.h"
#include "io/sliding_file.h"
#include "model/kinds.h"
#include "model/sliding_data.h"

#define MAX_FILE_BYTES (1024L * 1024L)
/* inih reads a line into INI_MAX_LINE bytes: content, '\n' and NUL. */
#define MAX_LINE_CHARS (INI_MAX_LINE - 2)
/* How much of an offending line or name is quoted in a message, and the
 * size of a quote() buffer (each byte escapes to at most 4, then "..."). */
#define QUOTE_CHARS 60
#define QUOTE_SIZE (4 * QUOTE_CHARS + 4)

/* A [sliding] section as given: the data file (read once the whole file
 * is in, for its scene's nrods and aspect), its period in seconds (0: t
 * in periods) and units. */
typedef struct {
    int given;
    int line;                   /* a body's: its [body] header's line */
    char file[1024];
    bac_sliding_opts opts;      /* period and units (not the path) */
} sliding_given;

/* A [body] being read: its scene (a copy by value of the file's scene
 * when the bodies begin), its start, its own [sliding]. */
typedef struct {
    bac_scene scene;
    double centre[3], orientation[4], phase;
    sliding_given sliding;
} body_work;

typedef struct {
    bac_scene scene;            /* working copy, committed on success */
    int failed;                 /* the handler refused a key */
    char msg[BAC_ERR_LEN];      /* ... with this message */
    sliding_given sliding;      /* [sliding] above any [body] */
    body_work *bodies;          /* nbodies (bodies read: sections [bK], [sK]) */
    size_t nbodies;
    int begun;                  /* the bodies have their start scene */
} read_state;

bac_status bac_scene_file_sliding_final(bac_scene *scene, bac_err *err)
{
    const bac_sliding_data *old = bac_sliding_of(scene)->sliding_table;
    if (!old || !old->from.path[0] || old->from.aspect == bac_rods_of(scene)->aspect)
        return BAC_OK; /* none, not a file's, or read with this aspect */
    bac_sliding_data *tab;
    bac_status st = bac_sliding_file_read(old->from.path, scene->nrods, bac_rods_of(scene)->aspect,
                                          old->from.period_s, old->from.units_h, &tab, err);
    if (!st)
        bac_scene_take_sliding(scene, tab); /* the old data released */
    return st;
}

/* The first len bytes of s (stopping at a NUL) made safe to show in a
 * one-line message: control bytes escaped (\n, \t, \r, \xNN), cut after
 * QUOTE_CHARS bytes with "...". */
static const char *quote(char out[QUOTE_SIZE], const char *s, size_t len)
{
    static const char hex[] = "0123456789abcdef";
    char *o = out;
    size_t i;
    for (i = 0; i < len && s[i] != '\0' && i < QUOTE_CHARS; i++) {
        unsigned char c = (unsigned char)s[i];
        if (c == '\n' || c == '\t' || c == '\r') {
            *o++ = '\\';
            *o++ = c == '\n' ? 'n' : c == '\t' ? 't' : 'r';
        } else if (c < 0x20 || c == 0x7f) {
            *o++ = '\\';
            *o++ = 'x';
            *o++ = hex[c >> 4];
            *o++ = hex[c & 15];
        } else {
            *o++ = (char)c;
        }
    }
    if (i < len && s[i] != '\0') {
        memcpy(o, "...", 3);
        o += 3;
    }
    *o = '\0';
    return out;
}

/* [sliding] file = PATH, period = S, units = L_r|h: period and units read
 * by the rows of --period and --sliding-units (src/io/run_opts.h), so
 * they take and refuse the same values. Returns 0 to refuse. */
static int sliding_key(read_state *st, sliding_given *sg, const char *name, const char *value)
{
    char q[QUOTE_SIZE];
    bac_err e;
    sg->given = 1;
    if (strcmp(name, "file") == 0) {
        for (const char *c = value; *c; c++)
            if ((unsigned char)*c < 0x20 || *c == 0x7f) { /* never echoed raw by the reader */
                snprintf(st->msg, sizeof st->msg,
                         "[sliding] file: a path with a control byte, got '%s'",
                         quote(q, value, strlen(value)));
                st->failed = 1;
                return 0;
            }
        snprintf(sg->file, sizeof sg->file, "%s", value);
        return 1;
    }
    const char *row = !strcmp(name, "period") ? "period" : !strcmp(name, "units") ? "sliding-units"
                                                                                 : NULL;
    const bac_param *r = row ? bac_param_in(bac_sliding_rows, row) : NULL;
    if (r && bac_param_set(r, &sg->opts, value, &e) == BAC_OK)
        return 1;
    if (r && strcmp(r->name, name) == 0)
        snprintf(st->msg, sizeof st->msg, "[sliding] %.400s", e.msg);
    else if (r)
        snprintf(st->msg, sizeof st->msg, "[sliding] %s: %.400s", name, e.msg);
    else
        snprintf(st->msg, sizeof st->msg,
                 "unknown key '%s' in [sliding] (file, period, units)",
                 quote(q, name, strlen(name)));
    st->failed = 1;
    return 0;
}

/* The [sliding] data file sg names, relative to the scene file's folder,
 * read for scene's aspect (N from its header, set in scene; a given nrods
 * that differs is refused) into *tab, a new table (the caller's
 * reference). A body's (sg->line > 0) messages name its [body]. */
static bac_status read_sliding(const sliding_given *sg, const char *fname, bac_scene *scene,
                               bac_sliding_data **tab, bac_err *err)
{
    char of[64] = "";
    if (sg->line > 0)
        snprintf(of, sizeof of, " of the [body] at line %d", sg->line);
    if (!sg->file[0])
        return bac_fail(err, BAC_EINPUT, "%s: [sliding]%s needs a file = PATH key", fname, of);
    char path[PATH_MAX];
    const char *slash = strrchr(fname, '/');
    int n = sg->file[0] != '/' && slash
                ? snprintf(path, sizeof path, "%.*s/%s", (int)(slash - fname), fname, sg->file)
                : snprintf(path, sizeof path, "%s", sg->file);
    if (n < 0 || (size_t)n >= sizeof path) /* never a path cut short: it would name another */
        return bac_fail(err, BAC_EINPUT,
                        "scene: [sliding] file '%.60s' in the scene file's folder is a path of "
                        "%d bytes, longer than the system's PATH_MAX (%d): %s",
                        sg->file, n, PATH_MAX - 1, fname);
    bac_status st = bac_sliding_file_read_for(path, scene, sg->opts.period, sg->opts.units_h,
                                              tab, err);
    if (st && sg->line > 0) {
        char msg[BAC_ERR_LEN];
        snprintf(msg, sizeof msg, "%s", err->msg);
        bac_fail(err, st, "%s: the [body] at line %d: %.400s", fname, sg->line, msg);
    }
    return st;
}

/* A value with a '#' comment (at the start or after a blank) and the
 * blanks before it stripped, into buf (INI_MAX_LINE bytes). */
static char *strip_comment(char *buf, const char *value)
{
    snprintf(buf, INI_MAX_LINE, "%s", value);
    for (char *c = buf; *c != '\0'; c++) {
        if (*c == '#' && (c == buf || isspace((unsigned char)c[-1]))) {
            *c = '\0';
            break;
        }
    }
    size_t n = strlen(buf);
    while (n > 0 && isspace((unsigned char)buf[n - 1]))
        buf[--n] = '\0';
    return buf;
}

/* A scene parameter's key onto sc. Returns 0 to refuse. */
static int scene_key(read_state *st, bac_scene *sc, const char *name, const char *value)
{
    char q[QUOTE_SIZE];
    const bac_param *p = bac_param_find(name);
    if (p == NULL) {
        snprintf(st->msg, sizeof st->msg, "unknown key '%s'", quote(q, name, strlen(name)));
        st->failed = 1;
        return 0;
    }
    char buf[INI_MAX_LINE];
    bac_err e;
    if (bac_scene_set(sc, p, strip_comment(buf, value), &e) != BAC_OK) {
        snprintf(st->msg, sizeof st->msg, "%s", e.msg);
        st->failed = 1;
        return 0;
    }
    return 1;
}

bac_status bac_scene_parse_numbers(const char *s, int n, const char *what, double *out,
                                   bac_err *err)
{
    char buf[256], q[QUOTE_SIZE];
    if (strlen(s) >= sizeof buf)
        return bac_fail(err, BAC_EINPUT, "%s: too long, got '%s'", what,
                        quote(q, s, strlen(s)));
    strcpy(buf, s);
    char *cell = buf;
    for (int i = 0; i < n; i++) {
        char *comma = strchr(cell, ',');
        if ((comma == NULL) != (i == n - 1))
            return bac_fail(err, BAC_EINPUT, "%s must be %d numbers %s, got '%s'", what, n,
                            n == 3 ? "x,y,z" : "w,x,y,z", quote(q, s, strlen(s)));
        if (comma)
            *comma = '\0';
        if (bac_parse_double(cell, what, &out[i], err))
            return BAC_EINPUT;
        cell = comma ? comma + 1 : cell;
    }
    return BAC_OK;
}

bac_status bac_scene_parse_orientation(const char *s, const char *what, double q[4],
                                       bac_err *err)
{
    bac_status st = bac_scene_parse_numbers(s, 4, what, q, err);
    double n = st ? 0 : sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    char qs[QUOTE_SIZE];
    if (!st && !(n > 0 && isfinite(n)))
        return bac_fail(err, BAC_EINPUT, "%s: the quaternion '%s' has length 0", what,
                        quote(qs, s, strlen(s)));
    return st;
}

/* The phase's row: the range of evolve's --phase. */
static const bac_param phase_row = {.name = "phase", .type = BAC_PARAM_DOUBLE,
                                    .offset = offsetof(body_work, phase), .min = -1e6,
                                    .max = 1e6, .why = "(in T)"};

/* The first key of any body: every body starts from the scene as the
 * file's [scene] left it (a [scene] after a [body] is refused). */
static void begin_bodies(read_state *st)
{
    for (size_t k = 0; k < st->nbodies && !st->begun; k++)
        st->bodies[k].scene = st->scene;
    st->begun = 1;
}

/* One key of body b: its start, or a scene parameter. Returns 0 to refuse. */
static int body_key(read_state *st, body_work *b, const char *name, const char *value)
{
    begin_bodies(st);
    char buf[INI_MAX_LINE];
    strip_comment(buf, value);
    bac_err e;
    bac_status s;
    if (!strcmp(name, "centre"))
        s = bac_scene_parse_numbers(buf, 3, "centre", b->centre, &e);
    else if (!strcmp(name, "orientation"))
        s = bac_scene_parse_orientation(buf, "orientation", b->orientation, &e);
    else if (!strcmp(name, "phase"))
        s = bac_param_set(&phase_row, b, buf, &e);
    else
        return scene_key(st, &b->scene, name, value);
    if (!s)
        return 1;
    snprintf(st->msg, sizeof st->msg, "%s", e.msg);
    st->failed = 1;
    return 0;
}

/* The body a section of the prepared copy is ([bK] its keys, [sK] its
 * [sliding]: prepare's names), or NULL. */
static body_work *body_of(const read_state *st, const char *section, char which)
{
    if (!st->bodies || section[0] != which || !isdigit((unsigned char)section[1]))
        return NULL;
    char *end;
    unsigned long k = strtoul(section + 1, &end, 10);
    return *end == '\0' && k >= 1 && k <= st->nbodies ? &st->bodies[k - 1] : NULL;
}

/* inih handler: one "name = value" in section. Returns 0 to refuse. */
static int on_key(void *user, const char *section, const char *name,
                  const char *value)
{
    read_state *st = user;
    char q[QUOTE_SIZE];
    if (st->failed)
        return 0;

    if (section[0] == '\0') {
        snprintf(st->msg, sizeof st->msg,
                 "key '%s' outside the [scene] section",
                 quote(q, name, strlen(name)));
        st->failed = 1;
        return 0;
    }
    body_work *b;
    if (strcmp(section, "sliding") == 0)
        return sliding_key(st, &st->sliding, name, value);
    if ((b = body_of(st, section, 's')))
        return sliding_key(st, &b->sliding, name, value);
    if ((b = body_of(st, section, 'b')))
        return body_key(st, b, name, value);
    if (strcmp(section, "scene") != 0)
        return 1; /* the unknown section's header line is the error */
    return scene_key(st, &st->scene, name, value);
}

/* The first of s (up to the NUL) or an inline ';' comment after a blank, as
 * inih's ini_find_chars_or_comment finds it, within [s, end). */
static const char *find_or_comment(const char *s, const char *end,
                                   const char *chars)
{
    int was_space = 0;
    while (s < end && strchr(chars, *s) == NULL &&
           !(was_space && *s == ';')) {
        was_space = isspace((unsigned char)*s);
        s++;
    }
    return s;
}

/* What prepare finds: the first line of each error (0: none), the name of
 * the first unknown section, and the [body] headers. */
typedef struct {
    size_t max;        /* bodies read: at most max; 0: a [body] is an error */
    int long_line, bad_section, bad_header;
    int body_line;     /* max 0: the first [body] */
    int scene_after;   /* the first [scene] after a [body] */
    int too_many;      /* the header of body max + 1 */
    char section[QUOTE_SIZE];
    size_t nbodies;    /* headers up to max */
    int *lines;        /* max: each body's header line */
} prep;

/* A section header line [in, eol) of line lineno: its errors noted in p;
 * a [body] (when bodies are read) written to *out as [bK] and a [sliding]
 * after one as [sK] (K its number from 1: on_key's body_of), returning 1;
 * 0 when the caller is to copy the line as it is. */
static int header(prep *p, const char *in, const char *eol, int lineno, char **out)
{
    const char *close = find_or_comment(in + 1, eol, "]");
    if (!(close < eol && *close == ']'))
        return 0; /* malformed: inih's error */
    /* after the header only blanks or a comment */
    const char *t = close + 1;
    while (t < eol && isspace((unsigned char)*t))
        t++;
    if (t < eol && *t != ';' && *t != '#' && p->bad_header == 0)
        p->bad_header = lineno;
    const char *name = in + 1;
    size_t nlen = (size_t)(close - name);
    int scene = nlen == 5 && !strncmp(name, "scene", 5);
    int sliding = nlen == 7 && !strncmp(name, "sliding", 7);
    int body = nlen == 4 && !strncmp(name, "body", 4);
    if (body && p->max == 0 && p->body_line == 0)
        p->body_line = lineno;
    if (body && p->max > 0 && p->nbodies == p->max && p->too_many == 0)
        p->too_many = lineno;
    if (body && p->nbodies < p->max) {
        p->lines[p->nbodies++] = lineno;
        *out += sprintf(*out, "[b%zu]", p->nbodies);
        return 1;
    }
    if (scene && p->nbodies > 0 && p->scene_after == 0)
        p->scene_after = lineno;
    if (sliding && p->nbodies > 0) {
        *out += sprintf(*out, "[s%zu]", p->nbodies);
        return 1;
    }
    if (!scene && !sliding && !body && p->bad_section == 0) {
        p->bad_section = lineno;
        char q[QUOTE_SIZE];
        snprintf(p->section, sizeof p->section, "%s", quote(q, name, nlen));
    }
    return 0;
}

/* Step 1 of the header comment. Writes the copy to out (room for
 * strlen(text) + 1, and 1 byte more a [body] header with max > 999),
 * noting in p what header() notes and the first line too long. */
static void prepare(const char *text, char *out, prep *p)
{
    const char *in = text;
    int lineno = 0;
    const int cr_only = strchr(text, '\n') == NULL;
    if ((unsigned char)in[0] == 0xEF && (unsigned char)in[1] == 0xBB &&
        (unsigned char)in[2] == 0xBF)
        in += 3;

    while (*in != '\0') {
        lineno++;
        /* a line ends at LF (a CR before it is a blank), or in a file
         * without any LF at a CR (old Mac files) */
        const char *eol = in + strcspn(in, cr_only ? "\r" : "\n");
        const char *next = *eol == '\0' ? eol : eol + 1;

        while (in < eol && isspace((unsigned char)*in))
            in++;
        size_t len = (size_t)(eol - in);

        if (len > MAX_LINE_CHARS) {
            if (p->long_line == 0)
                p->long_line = lineno;
        } else if (*in != '[' || !header(p, in, eol, lineno, &out)) {
            memcpy(out, in, len);
            out += len;
        }
        if (*eol != '\0')
            *out++ = '\n';
        in = next;
    }
    *out = '\0';
}

/* Line lineno (1-based) of the prepared copy, as [*start, *end), trailing
 * blanks dropped. Returns 0 if there is no such line. */
static int get_line(const char *text, int lineno, const char **start,
                    const char **end)
{
    const char *s = text;
    for (int i = 1; i < lineno; i++) {
        s = strchr(s, '\n');
        if (s == NULL)
            return 0;
        s++;
    }
    const char *e = strchr(s, '\n');
    if (e == NULL)
        e = s + strlen(s);
    while (e > s && isspace((unsigned char)e[-1]))
        e--;
    *start = s;
    *end = e;
    return 1;
}

/* Step 3 for inih's error line. */
static bac_status explain_line(const char *copy, int lineno,
                               const read_state *st, const char *fname,
                               bac_err *err)
{
    const char *s, *e;
    if (!get_line(copy, lineno, &s, &e))
        return bac_fail(err, BAC_EINPUT, "%s:%d: %s", fname, lineno,
                        st->failed ? st->msg : "malformed line");

    char q[QUOTE_SIZE];
    quote(q, s, (size_t)(e - s));

    if (*s == '[')
        return bac_fail(err, BAC_EINPUT,
                        "%s:%d: malformed section header (expected [scene]): "
                        "'%s'",
                        fname, lineno, q);

    const char *sep = find_or_comment(s, e, "=:");
    if (sep < e && (*sep == '=' || *sep == ':') && st->failed)
        return bac_fail(err, BAC_EINPUT, "%s:%d: %s", fname, lineno, st->msg);

    return bac_fail(err, BAC_EINPUT,
                    "%s:%d: malformed line (expected key = value): '%s'",
                    fname, lineno, q);
}

/* Step 3: the first error in line order (BAC_OK if none), ret inih's. */
static bac_status first_error(const prep *p, int ret, const char *copy, const read_state *st,
                              const char *fname, bac_err *err)
{
    int first = 0;
    int cand[7] = {p->long_line, p->bad_section, ret, p->bad_header, p->body_line,
                   p->scene_after, p->too_many};
    for (int i = 0; i < 7; i++)
        if (cand[i] > 0 && (first == 0 || cand[i] < first))
            first = cand[i];
    if (first == 0)
        return BAC_OK;
    if (first == p->long_line)
        return bac_fail(err, BAC_EINPUT, "%s:%d: line too long (more than %d characters)",
                        fname, first, MAX_LINE_CHARS);
    if (first == p->bad_header)
        return bac_fail(err, BAC_EINPUT,
                        "%s:%d: text after the section header (one key = value a "
                        "line, after the header's line)",
                        fname, first);
    if (first == p->bad_section)
        return bac_fail(err, BAC_EINPUT, "%s:%d: unknown section [%s] (expected [scene]%s)",
                        fname, first, p->section,
                        p->max ? ", [sliding] or [body]" : " or [sliding]");
    if (first == p->body_line)
        return bac_fail(err, BAC_EINPUT,
                        "%s:%d: a [body] section: a scene of several bodies is read by "
                        "bacillaria evolve only (this command takes one scene)",
                        fname, first);
    if (first == p->scene_after)
        return bac_fail(err, BAC_EINPUT,
                        "%s:%d: [scene] after a [body] section (the values the bodies share "
                        "go above the first [body])",
                        fname, first);
    if (first == p->too_many)
        return bac_fail(err, BAC_EINPUT, "%s:%d: more than %zu bodies (at most %zu)", fname,
                        first, p->max, p->max);
    return explain_line(copy, first, st, fname, err);
}

/* Every body's sliding data (its own [sliding], else the file's), read
 * for its scene into tabs[k]. */
static bac_status read_bodies_sliding(read_state *st, const prep *p, const char *fname,
                                      bac_sliding_data **tabs, bac_err *err)
{
    for (size_t k = 0; k < st->nbodies; k++) {
        body_work *b = &st->bodies[k];
        sliding_given g = b->sliding.given ? b->sliding : st->sliding;
        g.line = p->lines[k];
        bac_status s = g.given ? read_sliding(&g, fname, &b->scene, &tabs[k], err) : BAC_OK;
        if (s)
            return s;
    }
    return BAC_OK;
}

/* The whole file is in, without error: the data read, then the scene and
 * the bodies committed (each body's scene a reference of its own). */
static bac_status commit(read_state *st, const prep *p, const char *fname, bac_scene *scene,
                         bac_scene_bodies *bodies, bac_err *err)
{
    begin_bodies(st);
    size_t n = st->nbodies;
    bac_sliding_data *tab = NULL, **tabs = n ? calloc(n, sizeof *tabs) : NULL;
    bac_scene_body *out = n ? calloc(n, sizeof *out) : NULL;
    bac_status s = BAC_OK;
    if (n && (!tabs || !out))
        s = bac_fail(err, BAC_ENOMEM, "scene: out of memory reading '%s'", fname);
    if (!s && st->sliding.given)
        s = read_sliding(&st->sliding, fname, &st->scene, &tab, err);
    if (!s)
        s = read_bodies_sliding(st, p, fname, tabs, err);
    for (size_t k = 0; k < n && !s; k++) {
        const body_work *b = &st->bodies[k];
        memcpy(out[k].centre, b->centre, sizeof b->centre);
        memcpy(out[k].orientation, b->orientation, sizeof b->orientation);
        out[k].phase = b->phase;
        out[k].line = p->lines[k];
        bac_scene_copy(&out[k].scene, &b->scene); /* the data it borrowed, retained */
        if (tabs[k])
            bac_scene_take_sliding(&out[k].scene, tabs[k]); /* ... or its own instead */
    }
    if (!s) {
        *scene = st->scene; /* the data it owned still its own */
        if (tab)
            bac_scene_take_sliding(scene, tab); /* ... now these instead */
        if (bodies)
            *bodies = (bac_scene_bodies){.n = n, .body = out};
    } else {
        bac_sliding_data_release(tab);
        for (size_t k = 0; k < n && tabs; k++)
            bac_sliding_data_release(tabs[k]);
        free(out);
    }
    free(tabs);
    return s;
}

/* The parse of both entry points: max 0 for one scene ([body] refused). */
static bac_status read_text(const char *text, const char *filename, size_t max,
                            bac_scene *scene, bac_scene_bodies *bodies, bac_err *err)
{
    const char *fname = filename != NULL ? filename : "<string>";
    if (bodies)
        *bodies = (bac_scene_bodies){0};
    size_t n = strlen(text);
    prep p = {.max = max > BAC_SCENE_BODIES_LIMIT ? BAC_SCENE_BODIES_LIMIT : max};
    read_state st;
    memset(&st, 0, sizeof st);
    char *copy = malloc(n + n / 6 + 2); /* a [body] line of 6 bytes may grow by 1 */
    p.lines = p.max ? calloc(p.max, sizeof *p.lines) : NULL;
    bac_status status = BAC_OK;
    if (copy == NULL || (p.max && !p.lines))
        status = bac_fail(err, BAC_ENOMEM, "scene: out of memory reading '%s'", fname);
    if (!status)
        prepare(text, copy, &p);
    st.nbodies = p.nbodies;
    st.bodies = !status && p.nbodies ? calloc(p.nbodies, sizeof *st.bodies) : NULL;
    if (!status && p.nbodies && !st.bodies)
        status = bac_fail(err, BAC_ENOMEM, "scene: out of memory reading '%s'", fname);
    for (size_t k = 0; k < st.nbodies && st.bodies; k++)
        st.bodies[k].orientation[0] = 1.0;
    st.scene = *scene;
    int ret = status ? 0 : ini_parse_string(copy, on_key, &st);
    if (!status && ret < 0)
        status = bac_fail(err, BAC_ENOMEM, "scene: out of memory reading '%s'", fname);
    if (!status)
        status = first_error(&p, ret, copy, &st, fname, err);
    if (!status)
        status = commit(&st, &p, fname, scene, bodies, err);
    free(st.bodies);
    free(p.lines);
    free(copy);
    return status;
}

bac_status bac_scene_read_string(const char *text, const char *filename,
                                 bac_scene *scene, bac_err *err)
{
    return read_text(text, filename, 0, scene, NULL, err);
}

bac_status bac_scene_read_bodies_string(const char *text, const char *filename, size_t max,
                                        bac_scene *scene, bac_scene_bodies *bodies,
                                        bac_err *err)
{
    return read_text(text, filename, max ? max : 1, scene, bodies, err);
}

void bac_scene_bodies_clear(bac_scene_bodies *b)
{
    for (size_t k = 0; k < b->n; k++)
        bac_scene_clear(&b->body[k].scene);
    free(b->body);
    *b = (bac_scene_bodies){0};
}

/* The file at path read whole and parsed by read_text. */
static bac_status read_path(const char *path, size_t max, bac_scene *scene,
                            bac_scene_bodies *bodies, bac_err *err)
{
    if (bodies)
        *bodies = (bac_scene_bodies){0};
    FILE *f;
    bac_status ost = bac_text_open_regular(path, "scene", BAC_EIO, &f, err);
    if (ost)
        return ost;

    char *buf = malloc((size_t)MAX_FILE_BYTES + 2);
    if (buf == NULL) {
        fclose(f);
        return bac_fail(err, BAC_ENOMEM, "scene: out of memory reading '%s'",
                        path);
    }

    errno = 0;
    size_t n = fread(buf, 1, (size_t)MAX_FILE_BYTES + 1, f);
    int read_errno = errno;
    int failed = ferror(f);
    fclose(f);

    bac_status status;
    if (failed)
        status = bac_fail(err, BAC_EIO, "scene: cannot read '%s': %s", path,
                          strerror(read_errno != 0 ? read_errno : EIO));
    else if (n > (size_t)MAX_FILE_BYTES)
        status = bac_fail(err, BAC_EINPUT,
                          "scene: '%s' is larger than 1 MiB (not a scene "
                          "file?)",
                          path);
    else if (memchr(buf, '\0', n) != NULL)
        status = bac_fail(err, BAC_EINPUT,
                          "scene: '%s' contains a NUL byte (not a text file)",
                          path);
    else {
        buf[n] = '\0';
        status = read_text(buf, path, max, scene, bodies, err);
    }
    free(buf);
    return status;
}

bac_status bac_scene_read_file(const char *path, bac_scene *scene, bac_err *err)
{
    return read_path(path, 0, scene, NULL, err);
}

bac_status bac_scene_read_bodies_file(const char *path, size_t max, bac_scene *scene,
                                      bac_scene_bodies *bodies, bac_err *err)
{
    return read_path(path, max ? max : 1, scene, bodies, err);
}
