/*
 * param.c: the rows' one store and one range check (param.h), and the
 * value grammars every row shares: strict numbers, the shortest
 * round-trip form of a number, word lists, waveforms.
 *
 * Messages quote the offending text with control bytes escaped and cut at
 * 64 bytes, so a message is always one line.
 *
 * Number parsing is locale independent: the C locale is used for strtod even
 * when the program has called setlocale() (the TUI does, for ncurses), so
 * "0.84" never depends on LC_NUMERIC.
 *
 * Memory: nothing here allocates except the transient C locale object in
 * bac_parse_double() and bac_format_double().
 */
#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L
#endif

#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/param.h"

const char *bac_choice_word(const char *choices, int n, char *buf, size_t cap)
{
    const char *c = choices;
    for (int k = 0; k < n && strchr(c, '|'); k++)
        c = strchr(c, '|') + 1;
    snprintf(buf, cap, "%.*s", (int)strcspn(c, "|"), c);
    return buf;
}

/* Shortest "%.*g" of v that reads back as v (15 digits usually do), in
 * the C locale whatever the caller set (the explorer calls setlocale), as
 * bac_parse_double reads it. */
const char *bac_format_double(char buf[32], double v)
{
    locale_t c_loc = newlocale(LC_NUMERIC_MASK, "C", (locale_t)0);
    locale_t old = (locale_t)0;
    if (c_loc != (locale_t)0)
        old = uselocale(c_loc);
    for (int prec = 15; prec <= 17; prec++) {
        snprintf(buf, 32, "%.*g", prec, v);
        if (strtod(buf, NULL) == v)
            break;
    }
    if (c_loc != (locale_t)0) {
        uselocale(old);
        freelocale(c_loc);
    }
    return buf;
}

/* Size of a quote() buffer: QUOTE_CHARS source bytes, each at most 4 bytes
 * escaped, plus "..." and the NUL. */
#define QUOTE_CHARS 64
#define QUOTE_SIZE (4 * QUOTE_CHARS + 4)

/* text made safe to show inside '...' in a one-line message: control bytes
 * escaped (\n, \t, \r, \xNN), cut after QUOTE_CHARS bytes with "...". */
static const char *quote(char out[QUOTE_SIZE], const char *text)
{
    static const char hex[] = "0123456789abcdef";
    char *o = out;
    size_t i;
    for (i = 0; text[i] != '\0' && i < QUOTE_CHARS; i++) {
        unsigned char c = (unsigned char)text[i];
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
    if (text[i] != '\0') {
        memcpy(o, "...", 3);
        o += 3;
    }
    *o = '\0';
    return out;
}

static int only_blanks(const char *s)
{
    while (*s != '\0' && isspace((unsigned char)*s))
        s++;
    return *s == '\0';
}

/* One decimal number, blanks around it: [+-] digits [. digits] [e [+-]
 * digits] (a leading or trailing point allowed, "0.5", ".5", "5."). The
 * one grammar of every number flag and key: strtod alone also takes
 * hexadecimal ("0x10" would be 16 where the integer flags refuse it),
 * "inf" and "nan". */
static int decimal_syntax(const char *t)
{
    while (isspace((unsigned char)*t))
        t++;
    if (*t == '+' || *t == '-')
        t++;
    int digits = 0;
    while (isdigit((unsigned char)*t)) {
        t++;
        digits++;
    }
    if (*t == '.') {
        t++;
        while (isdigit((unsigned char)*t)) {
            t++;
            digits++;
        }
    }
    if (!digits)
        return 0;
    if (*t == 'e' || *t == 'E') {
        t++;
        if (*t == '+' || *t == '-')
            t++;
        if (!isdigit((unsigned char)*t))
            return 0;
        while (isdigit((unsigned char)*t))
            t++;
    }
    return only_blanks(t);
}

bac_status bac_parse_double(const char *text, const char *what, double *out,
                            bac_err *err)
{
    char q[QUOTE_SIZE];
    if (what == NULL)
        what = "value";
    if (text == NULL || only_blanks(text))
        return bac_fail(err, BAC_EINPUT, "%s: not a number: '%s'", what,
                        quote(q, text == NULL ? "" : text));

    /* strtod obeys LC_NUMERIC; parse in the C locale whatever the caller
     * set. If the locale object cannot be made, fall back to the current
     * locale (correct unless the program changed LC_NUMERIC). */
    locale_t c_loc = newlocale(LC_NUMERIC_MASK, "C", (locale_t)0);
    locale_t old = (locale_t)0;
    if (c_loc != (locale_t)0)
        old = uselocale(c_loc);

    char *end = NULL;
    errno = 0;
    double v = strtod(text, &end);
    int saved_errno = errno;

    if (c_loc != (locale_t)0) {
        uselocale(old);
        freelocale(c_loc);
    }

    if (end == text || !only_blanks(end))
        return bac_fail(err, BAC_EINPUT, "%s: not a number: '%s'", what,
                        quote(q, text));
    if (!isfinite(v))
        return bac_fail(err, BAC_EINPUT, "%s: not a finite number: '%s'",
                        what, quote(q, text));
    if (!decimal_syntax(text))
        return bac_fail(err, BAC_EINPUT, "%s: not a decimal number: '%s'", what,
                        quote(q, text));
    /* ERANGE: overflow (already caught as inf on glibc) or underflow to a
     * subnormal or zero; neither is a sensible scene value, and a silent
     * "1e-400" -> 0 would turn a layout parameter into "auto". */
    if (saved_errno == ERANGE)
        return bac_fail(err, BAC_EINPUT, "%s: number out of range: '%s'",
                        what, quote(q, text));
    *out = v;
    return BAC_OK;
}

bac_status bac_parse_int(const char *text, const char *what, int *out,
                         bac_err *err)
{
    char q[QUOTE_SIZE];
    if (what == NULL)
        what = "value";
    if (text == NULL || only_blanks(text))
        return bac_fail(err, BAC_EINPUT, "%s: not an integer: '%s'", what,
                        quote(q, text == NULL ? "" : text));

    char *end = NULL;
    errno = 0;
    long v = strtol(text, &end, 10);
    if (end == text || !only_blanks(end))
        return bac_fail(err, BAC_EINPUT, "%s: not an integer: '%s'", what,
                        quote(q, text));
    if (errno == ERANGE || v < INT_MIN || v > INT_MAX)
        return bac_fail(err, BAC_EINPUT, "%s: integer out of range: '%s'",
                        what, quote(q, text));
    *out = (int)v;
    return BAC_OK;
}

/* The one range check. v is the value (ints converted exactly to double).
 * A scene's layout field of 0 means auto, which bac_scene_layout lets
 * pass before asking; a user's text "0" is out of range like any other
 * non-positive value (issue 2: radius and spacing must be positive), and
 * only the word "auto" asks for the automatic value. */
bac_status bac_param_check(const bac_param *p, double v, bac_err *err)
{
    char got[32], lim[32];

    if (!isfinite(v))
        return bac_fail(err, BAC_EINPUT, "%s: not a finite number: %s",
                        p->name, bac_format_double(got, v));

    const char *op = NULL;
    double bound = 0;
    int open = 0;
    if (p->min_open ? !(v > p->min) : !(v >= p->min)) {
        op = p->min_open ? ">" : ">=";
        bound = p->min;
        open = p->min_open;
    } else if (p->max_open ? !(v < p->max) : !(v <= p->max)) {
        op = p->max_open ? "<" : "<=";
        bound = p->max;
        open = p->max_open;
    }
    if (op == NULL)
        return BAC_OK;

    bac_format_double(lim, bound);
    if (p->type == BAC_PARAM_INT)
        snprintf(got, sizeof got, "%d", (int)v);
    else
        bac_format_double(got, v);
    /* why says what the value is in ("(in T)"), at either end; why_range
     * explains an excluded end (amplitude < 1), so it is said there only:
     * amplitude -0.1 just gets "must be >= 0". */
    const char *why = p->why ? p->why : "";
    if (p->why_range != NULL && open)
        return bac_fail(err, BAC_EINPUT, "%s must be %s %s%s%s (%s), got %s", p->name, op,
                        lim, *why ? " " : "", why, p->why_range, got);
    return bac_fail(err, BAC_EINPUT, "%s must be %s %s%s%s, got %s", p->name, op, lim,
                    *why ? " " : "", why, got);
}

/* ---- the waveform ------------------------------------------------------ */

#define WAVEFORM_K_MAX 64

/* A waveform filled by hand (a library user's) obeys the parser's rules. */
bac_status bac_waveform_check(const bac_waveform *w, bac_err *err)
{
    if (w->n < 1 || w->n > BAC_WAVEFORM_MAX)
        return bac_fail(err, BAC_EINPUT, "waveform: %d harmonics, need 1 to %d", w->n,
                        BAC_WAVEFORM_MAX);
    int any = 0;
    for (int j = 0; j < w->n; j++) {
        if (w->k[j] < 1 || w->k[j] > WAVEFORM_K_MAX)
            return bac_fail(err, BAC_EINPUT, "waveform: harmonic %d: k must be in [1, %d], got %d",
                            j + 1, WAVEFORM_K_MAX, w->k[j]);
        if (!isfinite(w->c[j]) || !isfinite(w->p[j]))
            return bac_fail(err, BAC_EINPUT, "waveform: harmonic %d: not finite", j + 1);
        for (int i = 0; i < j; i++)
            if (w->k[i] == w->k[j])
                return bac_fail(err, BAC_EINPUT, "waveform: harmonic k = %d given twice",
                                w->k[j]);
        any = any || w->c[j] != 0.0;
    }
    if (!any)
        return bac_fail(err, BAC_EINPUT, "waveform: every amplitude is 0 (no sliding)");
    return BAC_OK;
}

/* The largest |c| and |p| (degrees) a waveform term may have: beyond them
 * the wave's samples overflow long before any check of the law could say
 * why. */
#define WAVEFORM_VALUE_MAX 1e6

bac_status bac_waveform_parse(const char *text, bac_waveform *out, bac_err *err)
{
    char q[QUOTE_SIZE], buf[1024];
    if (strlen(text) >= sizeof buf)
        return bac_fail(err, BAC_EINPUT, "waveform: too long: '%s'", quote(q, text));
    snprintf(buf, sizeof buf, "%s", text);
    bac_waveform w = {0};
    /* terms split at every comma, fields at every colon: an empty term or
     * field is an error, never skipped (strtok would merge "1:1::0" into
     * "1:1:0" and drop the empty term of "1:1:0,,3:0.2:0") */
    int term_no = 0;
    for (char *term = buf; term;) {
        char *next = strchr(term, ',');
        if (next)
            *next++ = '\0';
        term_no++;
        if (only_blanks(term))
            return bac_fail(err, BAC_EINPUT, "waveform: term %d of '%s' is empty (k:c:p,...)",
                            term_no, quote(q, text));
        if (w.n == BAC_WAVEFORM_MAX)
            return bac_fail(err, BAC_EINPUT, "waveform: more than %d harmonics in '%s'",
                            BAC_WAVEFORM_MAX, quote(q, text));
        char *f[3] = {NULL, NULL, NULL};
        int nf = 0, empty = 0;
        for (char *x = term; x;) {
            char *colon = strchr(x, ':');
            if (colon)
                *colon++ = '\0';
            empty |= only_blanks(x);
            if (nf < 3)
                f[nf] = x;
            nf++;
            x = colon;
        }
        if (nf != 3 || empty)
            return bac_fail(err, BAC_EINPUT,
                            "waveform: term %d of '%s' is not k:c:p (harmonic:amplitude:phase)",
                            term_no, quote(q, text));
        bac_status st;
        if ((st = bac_parse_int(f[0], "waveform harmonic k", &w.k[w.n], err)) ||
            (st = bac_parse_double(f[1], "waveform amplitude c", &w.c[w.n], err)) ||
            (st = bac_parse_double(f[2], "waveform phase p", &w.p[w.n], err)))
            return st;
        if (!(fabs(w.c[w.n]) <= WAVEFORM_VALUE_MAX) || !(fabs(w.p[w.n]) <= WAVEFORM_VALUE_MAX))
            return bac_fail(err, BAC_EINPUT,
                            "waveform: term %d of '%s': amplitude c and phase p must be in "
                            "[-%g, %g], got %g and %g",
                            term_no, quote(q, text), WAVEFORM_VALUE_MAX, WAVEFORM_VALUE_MAX,
                            w.c[w.n], w.p[w.n]);
        w.n++;
        term = next;
    }
    bac_status st = bac_waveform_check(&w, err); /* every term is one harmonic: n >= 1 */
    if (!st)
        *out = w;
    return st;
}

void bac_waveform_format(const bac_waveform *w, char *buf, size_t cap)
{
    size_t n = 0;
    buf[0] = '\0';
    for (int j = 0; j < w->n && n < cap; j++) {
        char c[32], p[32];
        int m = snprintf(buf + n, cap - n, "%s%d:%s:%s", j ? "," : "", w->k[j],
                         bac_format_double(c, w->c[j]), bac_format_double(p, w->p[j]));
        n += m > 0 ? (size_t)m : 0;
    }
}

int bac_waveform_is_sine(const bac_waveform *w)
{
    return w->n == 1 && w->k[0] == 1 && w->c[0] == 1.0 && w->p[0] == 0.0;
}

/* "auto" with optional surrounding blanks. */
static int is_auto(const char *text)
{
    while (isspace((unsigned char)*text))
        text++;
    if (strncmp(text, "auto", 4) != 0)
        return 0;
    return only_blanks(text + 4);
}

/* A word of p's choices (blanks around text allowed): its index. */
static bac_status set_word(const bac_param *p, int *field, const char *text, bac_err *err)
{
    const char *t = text ? text : "";
    while (isspace((unsigned char)*t))
        t++;
    size_t tl = strlen(t);
    while (tl > 0 && isspace((unsigned char)t[tl - 1]))
        tl--;
    int idx = 0;
    for (const char *c = p->choices; *c; idx++) {
        size_t wl = strcspn(c, "|");
        if (wl == tl && tl > 0 && strncmp(c, t, tl) == 0) {
            *field = idx;
            return BAC_OK;
        }
        c += wl;
        if (*c == '|')
            c++;
    }
    char q[QUOTE_SIZE];
    return bac_fail(err, BAC_EINPUT, "%s must be one of %s, got '%s'", p->name, p->choices,
                    quote(q, text ? text : ""));
}

/* A number row: "auto" where allowed, else one number in the row's range. */
static bac_status set_number(const bac_param *p, void *field, const char *text, bac_err *err)
{
    bac_status st;
    if (text != NULL && p->auto_allowed && is_auto(text)) {
        if (p->type == BAC_PARAM_INT)
            *(int *)field = 0;
        else
            *(double *)field = 0;
        return BAC_OK;
    }
    if (p->type == BAC_PARAM_INT) {
        int v = 0;
        if ((st = bac_parse_int(text, p->name, &v, err)) != BAC_OK)
            return st;
        if ((st = bac_param_check(p, (double)v, err)) != BAC_OK)
            return st;
        *(int *)field = v;
        return BAC_OK;
    }
    double v = 0;
    if ((st = bac_parse_double(text, p->name, &v, err)) != BAC_OK)
        return st;
    if ((st = bac_param_check(p, v, err)) != BAC_OK)
        return st;
    *(double *)field = v;
    return BAC_OK;
}

bac_status bac_param_set(const bac_param *p, void *base, const char *text, bac_err *err)
{
    void *field = (char *)base + p->offset;
    if (text == NULL && p->bare != NULL)
        text = p->bare;
    switch (p->type) {
    case BAC_PARAM_WAVEFORM:
        return bac_waveform_parse(text ? text : "", field, err);
    case BAC_PARAM_FLAG:
        *(int *)field = 1;
        return BAC_OK;
    case BAC_PARAM_STR:
        *(const char **)field = text;
        return BAC_OK;
    case BAC_PARAM_CUSTOM:
        return p->parse(text ? text : "", field, err);
    case BAC_PARAM_HELP:
    case BAC_PARAM_VERSION:
        return BAC_OK;
    case BAC_PARAM_INT:
    case BAC_PARAM_DOUBLE:
        break;
    }
    if (p->choices != NULL)
        return set_word(p, field, text, err);
    return set_number(p, field, text, err);
}

int bac_param_name_is(const char *name, const char *want)
{
    for (; *name != '\0' && *want != '\0'; name++, want++) {
        char c = *name == '_' ? '-' : *name;
        if (c != *want)
            return 0;
    }
    return *name == '\0' && *want == '\0';
}

const bac_param *bac_param_in(const bac_param *rows, const char *name)
{
    for (; rows && rows->name && name; rows++)
        if (bac_param_name_is(name, rows->name))
            return rows;
    return NULL;
}
