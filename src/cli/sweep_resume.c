/*
 * sweep_resume.c: what `sweep --resume` keeps of the CSV that is there
 * (src/cli/sweep.h). A line ending in a newline is not enough: a row is
 * kept only when it is one the plan would write, i.e.
 *   - it has the header's number of columns;
 *   - every field is a number (strtod takes it whole), except the fields
 *     the rows leave empty: U1_rft for a body without rods (and only
 *     there), R_circle for a straight path, the two speed columns of
 *     --optimize --eta-only (and only there);
 *   - its row number is a row of the plan and of this shard, and not one
 *     seen already in the file (the first whole copy is kept);
 *   - its parameters (nrods, aspect, amplitude, nlambda, wall_gap, cK, pK:
 *     whichever the header has) are the plan's for that row number, read
 *     back as the writer formats them (%d, %.12g), and its quality and body
 *     words the plan's.
 * Everything else is removed: the file is rewritten atomically (a
 * temporary file, then rename) with the plan's header and the kept rows
 * in their order, and the rows removed are computed again. A trailing
 * partial line (a crash mid-write) is removed the same way. Each removal
 * is said on stderr, one line each (the first 20, then a count): these are
 * notices, not errors, and the sweep goes on.
 *
 * The driver holds the folder's lock (cmd_sweep.c) while this runs, so no
 * other sweep appends meanwhile.
 */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "cli/sweep.h"
#include "io/output.h"
#include "period/quantity.h"
#include "model/body.h"

enum { MAX_COLS = 64, MAX_NOTES = 20 };

/* A column the quantity table says may be empty (period/quantity.h). */
static int nullable(const char *name)
{
    const bac_quantity *q = bac_quantity_find(name);
    return q && (q->in & BAC_IN_NULLABLE);
}

/* What a column holds, from its name in the plan's header. */
typedef enum {
    COL_NUMBER,    /* any number */
    COL_ROW,       /* the row number */
    COL_PARAM,     /* a swept parameter: must be the plan's */
    COL_RFT,       /* U1_rft: empty for a body without rods, else a number */
    COL_MAYBE,     /* R_circle: a number or empty */
    COL_SPEED,     /* --optimize's speed columns: empty with --eta-only */
    COL_WORDS      /* quality, body: the plan's words for the row */
} col_kind;

typedef struct {
    const bac_sweep_plan *plan;
    const char *cmd;
    int ncols;
    char names[MAX_COLS][32];
    col_kind kind[MAX_COLS];
    int notes; /* notices printed */
} checker;

static void note(checker *c, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

static void note(checker *c, const char *fmt, ...)
{
    if (c->notes++ >= MAX_NOTES)
        return;
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "bacillaria %s: resume: ", c->cmd);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
}

static void checker_init(checker *c, const char *cmd, const bac_sweep_plan *plan)
{
    memset(c, 0, sizeof *c);
    c->plan = plan;
    c->cmd = cmd;
    const char *h = bac_sweep_plan_header(plan);
    char hk[16] = "", hp[16] = "";
    if (plan->harmonic) {
        snprintf(hk, sizeof hk, "c%d", plan->harmonic);
        snprintf(hp, sizeof hp, "p%d", plan->harmonic);
    }
    while (*h && *h != '\n' && c->ncols < MAX_COLS) {
        size_t n = strcspn(h, ",\n");
        char *name = c->names[c->ncols];
        snprintf(name, sizeof c->names[0], "%.*s", (int)n, h);
        col_kind k = COL_NUMBER;
        if (!strcmp(name, "row"))
            k = COL_ROW;
        else if (!strcmp(name, "nrods") || !strcmp(name, "aspect") ||
                 !strcmp(name, "amplitude") || !strcmp(name, "nlambda") ||
                 !strcmp(name, "wall_gap") || (hk[0] && !strcmp(name, hk)) ||
                 (hp[0] && !strcmp(name, hp)))
            k = COL_PARAM;
        else if (!strcmp(name, "U1_rft"))
            k = COL_RFT;
        else if (nullable(name)) /* R_circle: a number or empty */
            k = COL_MAYBE;
        else if (!strcmp(name, "nlambda_speed_max") || !strcmp(name, "U_swim_at_speed_max"))
            k = COL_SPEED;
        else if (!strcmp(name, "quality") || !strcmp(name, "body"))
            k = COL_WORDS;
        c->kind[c->ncols++] = k;
        h += n;
        if (*h == ',')
            h++;
    }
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
        snprintf(buf, cap, "%.12g", sc.aspect);
    else if (!strcmp(name, "amplitude"))
        snprintf(buf, cap, "%.12g", sc.amplitude);
    else if (!strcmp(name, "nlambda"))
        snprintf(buf, cap, "%.12g", sc.nlambda);
    else if (!strcmp(name, "wall_gap"))
        snprintf(buf, cap, "%.12g", sc.wall_gap);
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
    const char *name = c->names[i];
    double v;
    int empty_must = (c->kind[i] == COL_RFT && !rods) ||
                     (c->kind[i] == COL_SPEED && plan->optimize == 2);
    int empty_ok = c->kind[i] == COL_MAYBE || empty_must;
    if (!*f && empty_ok)
        return 0;
    if (c->kind[i] == COL_WORDS) { /* the plan's words: ",quality,body" */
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
    if (c->kind[i] == COL_PARAM) {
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
    if (nf != c->ncols) {
        note(c, "row %ld is corrupt (%d columns, want %d): recomputed", row, nf, c->ncols);
        return -1;
    }
    bac_scene sc = bac_sweep_plan_scene(c->plan, row);
    const bac_body_kind *bk = bac_scene_body_kind(&sc);
    int rods = bk && (bk->flags & BAC_KIND_RODS);
    for (int i = 1; i < nf; i++)
        if (check_field(c, row, i, fld[i], &sc, rods))
            return -1;
    if (done[row]) {
        note(c, "row %ld is there twice: line %ld removed", row, lineno);
        return -1;
    }
    return row;
}

char *bac_sweep_read_all(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    char *buf = NULL;
    size_t cap = 0, n = 0;
    for (;;) {
        if (n + 4096 > cap) {
            cap = cap ? 2 * cap : 65536;
            char *nb = realloc(buf, cap + 1);
            if (!nb) {
                free(buf);
                fclose(f);
                return NULL;
            }
            buf = nb;
        }
        size_t r = fread(buf + n, 1, cap - n, f);
        n += r;
        if (r == 0)
            break;
    }
    fclose(f);
    buf[n] = '\0';
    *len = n;
    return buf;
}

int bac_sweep_resume_read(const char *cmd, const bac_sweep_plan *plan, const char *cpath,
                          const char *name, unsigned char *done)
{
    size_t clen = 0;
    char *csv = bac_sweep_read_all(cpath, &clen);
    if (!csv)
        return BAC_EXIT_OK; /* not there: every row to do */
    checker c;
    checker_init(&c, cmd, plan);
    const char *header = bac_sweep_plan_header(plan);
    size_t hlen = strlen(header);
    char *out = malloc(clen + hlen + 1);
    if (!out) {
        free(csv);
        return bac_cli_error(cmd, BAC_ENOMEM, "out of memory");
    }
    memcpy(out, header, hlen);
    size_t olen = hlen;
    int changed = 0;
    size_t keep = clen; /* whole lines only */
    while (keep > 0 && csv[keep - 1] != '\n')
        keep--;
    if (keep < clen) {
        note(&c, "a partial last line (%zu bytes, no newline) removed", clen - keep);
        changed = 1;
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
            changed = 1;
            if (len == 0 || line[0] < '0' || line[0] > '9')
                continue; /* a header gone wrong, not a row */
        }
        memcpy(out + olen, line, len); /* before check_line cuts it into fields */
        line[len] = '\0';                /* its newline */
        long row = check_line(&c, line, len, lineno, done);
        if (row < 0) {
            changed = 1;
            continue;
        }
        done[row] = 1;
        olen += len;
        out[olen++] = '\n';
    }
    if (c.notes > MAX_NOTES)
        fprintf(stderr, "bacillaria %s: resume: and %d more lines removed\n", cmd,
                c.notes - MAX_NOTES);
    int status = BAC_EXIT_OK;
    bac_err err;
    if (changed && bac_out_write_atomic(plan->out, name, out, olen, &err))
        status = bac_cli_error(cmd, BAC_EIO, err.msg);
    free(out);
    free(csv);
    return status;
}
