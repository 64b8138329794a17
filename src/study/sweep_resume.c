/*
 * sweep_resume.c: what a resumed sweep keeps of the CSV that is there
 * (src/study/sweep.h: bac_sweep_resume_check). A line ending in a newline
 * is not enough: a row is kept only when it is one the plan would write
 * (the rules are in sweep.h). Everything else is removed: the text
 * returned has the plan's header and the kept rows in their order, and the
 * rows removed are computed again. Each removal is one notice for the
 * caller (`bacillaria sweep` prints them on stderr: notices, not errors,
 * and the sweep goes on). Nothing prints here and no file is touched.
 */
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/body.h"
#include "study/sweep.h"

enum { MAX_COLS = BAC_SWEEP_COLS_MAX, MAX_NOTES = BAC_SWEEP_NOTES };

typedef struct {
    const bac_sweep_plan *plan;
    void (*say)(void *ctx, const char *line);
    void *ctx;
    int notes;  /* notices made */
    int failed; /* in time: the line's status is "failed" */
} checker;

static void note(checker *c, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

static void note(checker *c, const char *fmt, ...)
{
    if (c->notes++ >= MAX_NOTES || !c->say)
        return;
    char line[256];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(line, sizeof line, fmt, ap);
    va_end(ap);
    c->say(c->ctx, line);
}

/* The value the writer (sweep_row.c) puts in parameter column `name` of
 * row `row`, formatted as it formats it. */
static void param_text(const checker *c, const char *name, long row, char *buf, size_t cap)
{
    bac_scene sc = bac_sweep_plan_scene(c->plan, row);
    double hc = 0.0, hp = 0.0;
    if (c->plan->harmonic)
        bac_sweep_plan_harmonic(c->plan, row, &hc, &hp);
    if (!strcmp(name, "nrods"))
        snprintf(buf, cap, "%d", sc.nrods);
    else if (!strcmp(name, "aspect"))
        snprintf(buf, cap, "%.12g", bac_rods_of(&sc)->aspect);
    else if (!strcmp(name, "amplitude"))
        snprintf(buf, cap, "%.12g", bac_sliding_of(&sc)->amplitude);
    else if (!strcmp(name, "nlambda"))
        snprintf(buf, cap, "%.12g", sc.nlambda);
    else if (!strcmp(name, "wall_gap"))
        snprintf(buf, cap, "%.12g", bac_scene_get(&sc, "wall-gap"));
    else if (!strcmp(name, "start_height"))
        snprintf(buf, cap, "%.12g", bac_sweep_plan_start(c->plan, row).x[2]);
    else if (name[0] == 'c')
        snprintf(buf, cap, "%.12g", hc);
    else
        snprintf(buf, cap, "%.12g", hp);
}

/* A whole field is a number: strtod takes all of it, no blanks. */
static int is_number(const char *f, double *v)
{
    if (!*f || f[0] == ' ' || f[0] == '\t')
        return 0;
    char *end;
    errno = 0;
    *v = strtod(f, &end);
    return *end == '\0';
}

/* The start of a line as shown in a notice: printable, at most 40 chars. */
static void shown(const char *line, size_t len, char *buf, size_t cap)
{
    size_t n = 0;
    for (size_t i = 0; i < len && n + 4 < cap && i < 40; i++)
        buf[n++] = (line[i] >= 32 && line[i] < 127) ? line[i] : '?';
    if (len > 40 && n + 4 < cap) {
        memcpy(buf + n, "...", 3);
        n += 3;
    }
    buf[n] = '\0';
}

/* The line's fields, split at its commas in place: their count (fields
 * past MAX_COLS are counted, not kept). */
static int split_fields(char *line, char *fld[MAX_COLS + 1])
{
    int nf = 0;
    for (char *q = line;;) {
        if (nf <= MAX_COLS)
            fld[nf] = q;
        nf++;
        char *comma = strchr(q, ',');
        if (!comma)
            return nf;
        *comma = '\0';
        q = comma + 1;
    }
}

/* The row number of a line's first field, or -1 when it is no row of this
 * sweep's (or shard's; said on stderr). */
static long row_of(checker *c, const char *f0, long lineno, const char *show)
{
    const bac_sweep_plan *plan = c->plan;
    char *end;
    long row = strtol(f0, &end, 10);
    if (end == f0 || *end || f0[0] == '-' || f0[0] == '+' || f0[0] == ' ') {
        note(c, "line %ld is not a row ('%s'): removed", lineno, show);
        return -1;
    }
    if (row < 0 || row >= plan->total) {
        note(c, "line %ld is corrupt (row %ld is not in the sweep, 0 to %ld): removed", lineno,
             row, plan->total - 1);
        return -1;
    }
    if (!bac_sweep_plan_mine(plan, row)) {
        note(c, "line %ld is corrupt (row %ld is not shard %d/%d's): removed", lineno, row,
             plan->shard_k, plan->shard_m);
        return -1;
    }
    return row;
}

/* Field i of row's line (f) against the plan: 0 when it holds, -1 (said on
 * stderr) when the row is to be recomputed. rods: the row's body has rods
 * (else its RFT columns are empty). */
static int check_field(checker *c, long row, int i, const char *f, const bac_scene *sc,
                       int rods)
{
    const bac_sweep_plan *plan = c->plan;
    const char *name = c->plan->cols[i].name;
    bac_sweep_role role = c->plan->cols[i].role;
    double v;
    int empty_must = (role == BAC_SWEEP_RFT && !rods) ||
                     (role == BAC_SWEEP_SPEED && plan->optimize == 2) ||
                     (role == BAC_SWEEP_RESULT && c->failed);
    int empty_ok = role == BAC_SWEEP_MAYBE || empty_must;
    if (!*f && empty_ok)
        return 0;
    if (role == BAC_SWEEP_STATUS) {
        if (!strcmp(f, "ok") || !strcmp(f, "failed"))
            return 0;
        note(c, "row %ld is corrupt (%s is '%.20s', want ok or failed): recomputed", row, name,
             f);
        return -1;
    }
    if (role == BAC_SWEEP_WORDS) { /* the plan's words: ",quality,body" */
        char words[64], want[32];
        bac_sweep_plan_words(plan, sc, words, sizeof words);
        const char *w = strchr(words, ',');
        if (!strcmp(name, "body") && w)
            w = strchr(w + 1, ',');
        snprintf(want, sizeof want, "%.*s", w ? (int)strcspn(w + 1, ",") : 0, w ? w + 1 : "");
        if (strcmp(f, want) == 0)
            return 0;
        note(c, "row %ld is corrupt (%s is '%.20s', want %s): recomputed", row, name, f, want);
        return -1;
    }
    if (*f && empty_must) {
        note(c, "row %ld is corrupt (%s is '%.20s', want it empty): recomputed", row, name, f);
        return -1;
    }
    if (!is_number(f, &v)) {
        if (*f)
            note(c, "row %ld is corrupt (%s '%.20s' is not a number): recomputed", row, name, f);
        else
            note(c, "row %ld is corrupt (%s is empty): recomputed", row, name);
        return -1;
    }
    if (role == BAC_SWEEP_SWEPT) {
        char want[64];
        double w;
        param_text(c, name, row, want, sizeof want);
        if (!is_number(want, &w) || v != w) {
            note(c, "row %ld is corrupt (%s is %.20s, want %s): recomputed", row, name, f, want);
            return -1;
        }
    }
    return 0;
}

/* Line `lineno` (len bytes, its newline cut) checked against the plan: its
 * row number, or -1 when it is to go (said on stderr). done: the rows
 * already kept. */
static long check_line(checker *c, char *line, size_t len, long lineno,
                       const unsigned char *done)
{
    char show[64];
    shown(line, len, show, sizeof show);
    if (memchr(line, '\0', len)) {
        note(c, "line %ld is not a row ('%s'): removed", lineno, show);
        return -1;
    }
    char *fld[MAX_COLS + 1];
    int nf = split_fields(line, fld);
    long row = row_of(c, fld[0], lineno, show);
    if (row < 0)
        return -1;
    if (nf != c->plan->ncols) {
        note(c, "row %ld is corrupt (%d columns, want %d): recomputed", row, nf, c->plan->ncols);
        return -1;
    }
    bac_scene sc = bac_sweep_plan_scene(c->plan, row);
    const bac_body_kind *bk = bac_scene_body_kind(&sc);
    int rods = bk && (bk->flags & BAC_KIND_RODS);
    c->failed = 0; /* in time: whether its results are to be empty */
    for (int i = 1; i < nf; i++)
        if (c->plan->cols[i].role == BAC_SWEEP_STATUS)
            c->failed = !strcmp(fld[i], "failed");
    for (int i = 1; i < nf; i++)
        if (check_field(c, row, i, fld[i], &sc, rods))
            return -1;
    if (done[row]) {
        note(c, "row %ld is there twice: line %ld removed", row, lineno);
        return -1;
    }
    return row;
}

/* Line `lineno` of the text (len bytes at line, its newline cut there)
 * kept in kept->text, or not; whether it was. */
static int keep_line(checker *c, char *line, size_t len, long lineno, unsigned char *done,
                     bac_sweep_kept *kept)
{
    memcpy(kept->text + kept->len, line, len); /* before check_line cuts it into fields */
    line[len] = '\0';                          /* its newline */
    long row = check_line(c, line, len, lineno, done);
    if (row < 0)
        return 0;
    done[row] = 1;
    kept->len += len;
    kept->text[kept->len++] = '\n';
    return 1;
}

bac_status bac_sweep_resume_check(const bac_sweep_plan *plan, char *csv, size_t clen,
                                  unsigned char *done, void (*say)(void *ctx, const char *line),
                                  void *ctx, bac_sweep_kept *kept, bac_err *err)
{
    checker c = {.plan = plan, .say = say, .ctx = ctx};
    const char *header = bac_sweep_plan_header(plan);
    size_t hlen = strlen(header);
    memset(kept, 0, sizeof *kept);
    if (!(kept->text = malloc(clen + hlen + 1)))
        return bac_fail(err, BAC_ENOMEM, "out of memory");
    memcpy(kept->text, header, hlen);
    kept->len = hlen;
    size_t keep = clen; /* whole lines only */
    while (keep > 0 && csv[keep - 1] != '\n')
        keep--;
    if (keep < clen) {
        note(&c, "a partial last line (%zu bytes, no newline) removed", clen - keep);
        kept->changed = 1;
    }
    long lineno = 0;
    for (size_t at = 0; at < keep;) {
        char *line = csv + at;
        char *nl = memchr(line, '\n', keep - at);
        size_t len = (size_t)(nl - line);
        at += len + 1;
        lineno++;
        if (lineno == 1 && len + 1 == hlen && !memcmp(line, header, len))
            continue; /* the header, as the plan's */
        if (lineno == 1) {
            note(&c, "the header is missing or not this sweep's: rewritten");
            kept->changed = 1;
            if (len == 0 || line[0] < '0' || line[0] > '9')
                continue; /* a header gone wrong, not a row */
        }
        if (!keep_line(&c, line, len, lineno, done, kept))
            kept->changed = 1;
    }
    kept->text[kept->len] = '\0';
    kept->notes = c.notes;
    return BAC_OK;
}
