/*
 * sliding_file.c: sliding data from CSV, see sliding_file.h. Plain stdio
 * and the strict number parser of the scene table (bac_parse_double): the
 * format is a header and rows of numbers, no quoting, so a CSV library
 * would add a dependency for nothing.
 */
#include "io/sliding_file.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>

#include "io/text.h"
#include "model/scene.h"

#define LINE_MAX_BYTES 65536
#define CLOSE_TOL 1e-9
#define WRAP_FACTOR 4.0

static bac_status check_header(const char *path, char *line, int I, bac_err *err)
{
    char *cells[1001];
    int n = bac_text_split(line, ',', cells, 1001);
    if (n != I + 1)
        return bac_fail(err, BAC_EINPUT,
                        "%s:1: the header has %d columns (L1..L%d), but nrods %d needs %d "
                        "(t,L1,...,L%d)",
                        path, n, n - 1, I + 1, I + 1, I);
    if (strcmp(cells[0], "t") != 0)
        return bac_fail(err, BAC_EINPUT, "%s:1: the first column must be t, got '%.40s'", path,
                        cells[0]);
    for (int i = 1; i <= I; i++) {
        char want[16];
        snprintf(want, sizeof want, "L%d", i);
        if (strcmp(cells[i], want) != 0)
            return bac_fail(err, BAC_EINPUT, "%s:1: column %d must be %s, got '%.40s'", path,
                            i + 1, want, cells[i]);
    }
    return BAC_OK;
}

/* One data row into t and L (I values, in h). */
static bac_status read_row(const char *path, int lineno, char *line, int I, double to_h,
                           double *t, double *L, bac_err *err)
{
    char *cells[1001];
    int n = bac_text_split(line, ',', cells, 1001);
    if (n != I + 1)
        return bac_fail(err, BAC_EINPUT, "%s:%d: %d columns, the header has %d", path, lineno,
                        n, I + 1);
    for (int i = 0; i <= I; i++) {
        char what[64];
        snprintf(what, sizeof what, "%s:%d: column %d", path, lineno, i + 1);
        if (!cells[i][0])
            return bac_fail(err, BAC_EINPUT, "%s is empty", what);
        double v;
        bac_status st = bac_parse_double(cells[i], what, &v, err);
        if (st)
            return st;
        if (i == 0)
            *t = v;
        else
            L[i - 1] = v * to_h;
    }
    return BAC_OK;
}

/* Where row j is, for messages: "path:LINE" for a file, "sliding
 * data[j]" (row j from 0) for an array (lines NULL, path "sliding data"). */
static const char *row_at(char *buf, size_t n, const char *path, const int *lines, int j)
{
    if (lines)
        snprintf(buf, n, "%s:%d", path, lines[j]);
    else
        snprintf(buf, n, "%s[%d]", path, j);
    return buf;
}

/* The rows read (rows + 1 allowed for a closing row), checked;
 * seconds_hint: no period was given, so t past 1 is likely in seconds. */
static bac_status check_rows(const char *path, const int *lines, int rows, int I, double aspect,
                             double period, int seconds_hint, bac_sliding_data *tab,
                             bac_err *err)
{
    char at[300];
    double big = 0.0;
    for (int j = 0; j < rows; j++) {
        double t = tab->t[j];
        if (!(t >= 0.0 && t <= period) && seconds_hint && t > period)
            return bac_fail(err, BAC_EINPUT,
                            "%s: t = %g is outside one period [0, 1] (t in periods); if t "
                            "is in seconds, give the period in seconds (--period S, or "
                            "period = S in a scene file's [sliding])",
                            row_at(at, sizeof at, path, lines, j), t);
        if (!(t >= 0.0 && t <= period))
            return bac_fail(err, BAC_EINPUT, "%s: t = %g is outside one period [0, %g]",
                            row_at(at, sizeof at, path, lines, j), t, period);
        if (j && !(t > tab->t[j - 1]))
            return bac_fail(err, BAC_EINPUT, "%s: t = %g does not increase (the row before: %g)",
                            row_at(at, sizeof at, path, lines, j), t, tab->t[j - 1]);
        for (int n = 0; n < I; n++) {
            double v = fabs(tab->L[(size_t)j * I + n]);
            big = fmax(big, v);
            if (!(v < aspect))
                return bac_fail(err, BAC_EINPUT,
                                "%s: |L%d| = %g L_r: neighbouring cells would no longer "
                                "overlap (need < 1)",
                                row_at(at, sizeof at, path, lines, j), n + 1, v / aspect);
        }
    }
    return big > 0.0 ? BAC_OK
                     : bac_fail(err, BAC_EINPUT, "%s: every L is 0 (no sliding)", path);
}

/* A closing row is dropped after the check; otherwise the wrap is checked. */
static bac_status check_closure(const char *path, const int *lines, int *rows, int I,
                                double period, double to_h, bac_sliding_data *tab, bac_err *err)
{
    const char *unit = to_h == 1.0 ? "h" : "L_r";
    char at[300];
    int K = *rows;
    double big = 0.0, step = 0.0;
    for (size_t i = 0; i < (size_t)K * I; i++)
        big = fmax(big, fabs(tab->L[i]));
    if (tab->t[K - 1] == period) {
        for (int n = 0; n < I; n++) {
            double jump = tab->L[(size_t)(K - 1) * I + n] - tab->L[n];
            if (fabs(jump) > CLOSE_TOL * big)
                return bac_fail(err, BAC_EINPUT,
                                "%s: the data do not close over the period: L%d jumps by %g %s "
                                "between the first row and the closing row",
                                row_at(at, sizeof at, path, lines, K - 1), n + 1, jump / to_h,
                                unit);
        }
        *rows = K - 1;
        return BAC_OK;
    }
    for (int n = 0; n < I; n++) {
        step = 0.0;
        for (int j = 1; j < K; j++)
            step = fmax(step, fabs(tab->L[(size_t)j * I + n] - tab->L[(size_t)(j - 1) * I + n]));
        double jump = tab->L[n] - tab->L[(size_t)(K - 1) * I + n];
        if (fabs(jump) > WRAP_FACTOR * step && fabs(jump) > CLOSE_TOL * big)
            return bac_fail(err, BAC_EINPUT,
                            "%s: the data do not close over the period: L%d jumps by %g %s "
                            "from the last row back to the first, more than %g times the "
                            "largest step between rows (%g %s)",
                            row_at(at, sizeof at, path, lines, K - 1), n + 1, jump / to_h, unit,
                            WRAP_FACTOR, step / to_h, unit);
    }
    return BAC_OK;
}

/* Lines of the file into vals (1 + I numbers a row) and their line numbers. */
/* Sliding data of more rows than the samples can resolve. */
static bac_status too_many_rows(const char *path, int rows, bac_err *err)
{
    return bac_fail(err, BAC_EINPUT,
                    "%s: %s%d rows, more than the %d that the at most 20000 samples of a "
                    "period resolve (4 a row): resample the data to %d rows or fewer",
                    path, rows > BAC_SLIDING_ROWS_MAX + 1 ? "" : "at least ", rows,
                    BAC_SLIDING_ROWS_MAX, BAC_SLIDING_ROWS_MAX);
}

/* The next line of f into *line (getline's buffer, *cap its size): 1, or
 * 0 at the end or on an error (*st set). A line with a NUL byte (which
 * would end the row there unseen) or longer than LINE_MAX_BYTES (which
 * fgets would split into two rows) is refused, naming the file and line. */
static int next_line(const char *path, FILE *f, int lineno, char **line, size_t *cap,
                     bac_status *st, bac_err *err)
{
    errno = 0;
    ssize_t n = getline(line, cap, f);
    if (n < 0) {
        if (errno == ENOMEM)
            *st = bac_fail(err, BAC_ENOMEM, "sliding: out of memory reading '%s'", path);
        else if (ferror(f))
            *st = bac_fail(err, BAC_EIO, "sliding: cannot read '%s': %s", path,
                           strerror(errno ? errno : EIO));
        return 0;
    }
    if (n > LINE_MAX_BYTES) {
        *st = bac_fail(err, BAC_EINPUT, "%s:%d: line longer than %d bytes", path, lineno,
                       LINE_MAX_BYTES);
        return 0;
    }
    if (strlen(*line) != (size_t)n) {
        *st = bac_fail(err, BAC_EINPUT, "%s:%d: a NUL byte in the line (not text)", path,
                       lineno);
        return 0;
    }
    return 1;
}

static bac_status read_lines(const char *path, FILE *f, int I, double to_h, double **vals,
                             int **lines, int *rows, bac_err *err)
{
    char *line = NULL;
    size_t line_cap = 0;
    int cap = 64, header = 0, lineno = 0;
    *rows = 0;
    *vals = malloc((size_t)cap * (1 + (size_t)I) * sizeof **vals);
    *lines = malloc((size_t)cap * sizeof **lines);
    bac_status st = BAC_OK;
    if (!*vals || !*lines)
        st = bac_fail(err, BAC_ENOMEM, "sliding: out of memory reading '%s'", path);
    while (!st && next_line(path, f, lineno + 1, &line, &line_cap, &st, err)) {
        lineno++;
        char *s = bac_text_trim(line);
        if (!*s || *s == '#')
            continue;
        if (!header) {
            st = check_header(path, s, I, err);
            header = 1;
            continue;
        }
        if (*rows == BAC_SLIDING_ROWS_MAX) { /* one more: refused before reading on */
            st = too_many_rows(path, *rows + 1, err);
            break;
        }
        if (*rows == cap) {
            cap *= 2;
            double *nv = realloc(*vals, (size_t)cap * (1 + (size_t)I) * sizeof *nv);
            int *nl = nv ? realloc(*lines, (size_t)cap * sizeof *nl) : NULL;
            if (nv)
                *vals = nv;
            if (nl)
                *lines = nl;
            if (!nv || !nl) {
                st = bac_fail(err, BAC_ENOMEM, "sliding: out of memory reading '%s'", path);
                break;
            }
        }
        double *v = *vals + (size_t)*rows * (1 + (size_t)I);
        (*lines)[*rows] = lineno;
        st = read_row(path, lineno, s, I, to_h, v, v + 1, err);
        (*rows)++;
    }
    if (!st && !header)
        st = bac_fail(err, BAC_EINPUT, "%s: empty (need a header t,L1,...,L%d and rows)", path, I);
    free(line);
    return st;
}

/* A folder stands for the gait file in it (bacillaria gait --out DIR):
 * *file = DIR/best_sliding.csv, malloc'd, or an error naming the folder.
 * Anything else: *file = NULL, the path itself is read. */
static bac_status resolve(const char *path, char **file, bac_err *err)
{
    struct stat sb;
    *file = NULL;
    if (stat(path, &sb) != 0 || !S_ISDIR(sb.st_mode))
        return BAC_OK; /* fopen names what is wrong */
    size_t n = strlen(path);
    while (n > 1 && path[n - 1] == '/')
        n--;
    char *buf = malloc(n + sizeof "/" BAC_SLIDING_GAIT_FILE);
    if (!buf)
        return bac_fail(err, BAC_ENOMEM, "sliding: out of memory");
    memcpy(buf, path, n);
    memcpy(buf + n, "/" BAC_SLIDING_GAIT_FILE, sizeof "/" BAC_SLIDING_GAIT_FILE);
    if (stat(buf, &sb) != 0 || !S_ISREG(sb.st_mode)) {
        free(buf);
        return bac_fail(err, BAC_EINPUT,
                        "sliding: the folder '%s' has no " BAC_SLIDING_GAIT_FILE
                        " (a folder stands for a bacillaria gait --out DIR)",
                        path);
    }
    *file = buf;
    return BAC_OK;
}

/* The table from rows of 1 + I numbers (vals: t, then L already in h),
 * checked (check_rows, check_closure, at least 4 rows) and with t in T;
 * lines: each row's line in the file, or NULL for an array. */
static bac_status make_table(const char *path, const int *lines, const double *vals, int rows,
                             int I, double aspect, double period, double to_h, int seconds_hint,
                             const char *source, bac_sliding_data **out, bac_err *err)
{
    if (rows > BAC_SLIDING_ROWS_MAX)
        return too_many_rows(path, rows, err);
    bac_sliding_data *tab = bac_sliding_data_new(rows, I); /* ours until *out */
    if (!tab)
        return bac_fail(err, BAC_ENOMEM, "sliding: out of memory reading '%s'", path);
    for (int j = 0; j < rows; j++) {
        const double *v = vals + (size_t)j * (1 + (size_t)I);
        tab->t[j] = v[0];
        memcpy(tab->L + (size_t)j * I, v + 1, (size_t)I * sizeof *v);
    }
    snprintf(tab->source, sizeof tab->source, "%s", source);
    bac_status st = check_rows(path, lines, rows, I, aspect, period, seconds_hint, tab, err);
    if (!st)
        st = check_closure(path, lines, &rows, I, period, to_h, tab, err);
    if (!st && rows < 4)
        st = bac_fail(err, BAC_EINPUT, "%s: %d rows of one period, need at least 4", path, rows);
    if (st) {
        bac_sliding_data_release(tab);
        return st;
    }
    tab->rows = rows;
    for (int j = 0; j < rows; j++)
        tab->t[j] /= period; /* in T */
    /* L follows the (possibly dropped) rows: move it up to t + rows */
    memmove(tab->t + rows, tab->L, (size_t)rows * I * sizeof *tab->L);
    tab->L = tab->t + rows;
    *out = tab;
    return BAC_OK;
}

/* The data file given names (a folder: its gait file, resolve), opened as
 * a regular file: *f, *path (given or *in_folder, which the caller frees),
 * or an error with nothing left open or allocated. */
static bac_status open_data(const char *given, char **in_folder, const char **path, FILE **f,
                            bac_err *err)
{
    bac_status st = resolve(given, in_folder, err);
    if (st)
        return st;
    *path = *in_folder ? *in_folder : given;
    if ((st = bac_text_open_regular(*path, "sliding", BAC_EINPUT, f, err))) {
        free(*in_folder);
        *in_folder = NULL;
    }
    return st;
}

bac_status bac_sliding_file_read(const char *given, int nrods, double aspect, double period_s,
                                 int units_h, bac_sliding_data **out, bac_err *err)
{
    *out = NULL;
    char *in_folder;
    const char *path;
    FILE *f;
    bac_status rs = open_data(given, &in_folder, &path, &f, err);
    if (rs)
        return rs;
    const int I = nrods - 1;
    const double period = period_s > 0.0 ? period_s : 1.0, to_h = units_h ? 1.0 : aspect;
    double *vals = NULL;
    int *lines = NULL, rows = 0;
    bac_status st = read_lines(path, f, I, to_h, &vals, &lines, &rows, err);
    fclose(f);
    if (!st) {
        const char *base = strrchr(path, '/');
        st = make_table(path, lines, vals, rows, I, aspect, period, to_h, !(period_s > 0.0),
                        base ? base + 1 : path, out, err);
    }
    if (!st) { /* how, so that a scene file's data can be read again (sliding.h) */
        bac_sliding_data *tab = *out;
        snprintf(tab->from.path, sizeof tab->from.path, "%s", given);
        tab->from.period_s = period_s;
        tab->from.aspect = aspect;
        tab->from.units_h = units_h;
    }
    free(vals);
    free(lines);
    free(in_folder);
    return st;
}

bac_status bac_sliding_data_from_array(const double *v, int rows, int cols, double aspect,
                                       double period_s, int units_h,
                                       bac_sliding_data **out, bac_err *err)
{
    *out = NULL;
    const char *path = "sliding data";
    if (cols < 2 || cols > 1000)
        return bac_fail(err, BAC_EINPUT,
                        "%s: %d columns, need t,L1,...,L{N-1}: N columns, 2 <= N <= 1000 "
                        "(N is nrods)",
                        path, cols);
    if (rows < 1 || !v)
        return bac_fail(err, BAC_EINPUT, "%s: no rows (need at least 4)", path);
    const int I = cols - 1;
    const double period = period_s > 0.0 ? period_s : 1.0, to_h = units_h ? 1.0 : aspect;
    double *vals = malloc((size_t)rows * cols * sizeof *vals);
    if (!vals)
        return bac_fail(err, BAC_ENOMEM, "sliding: out of memory copying the %s", path);
    bac_status st = BAC_OK;
    for (size_t k = 0; k < (size_t)rows * cols && !st; k++) {
        if (!isfinite(v[k]))
            st = bac_fail(err, BAC_EINPUT, "%s[%zu, %zu]: %g is not a finite number", path,
                          k / (size_t)cols, k % (size_t)cols, v[k]);
        vals[k] = k % (size_t)cols ? v[k] * to_h : v[k]; /* L in h, as read_row does */
    }
    if (!st)
        st = make_table(path, NULL, vals, rows, I, aspect, period, to_h, 0, "array", out, err);
    free(vals);
    return st;
}

bac_status bac_sliding_file_nrods(const char *given, int *nrods, bac_err *err)
{
    *nrods = 0;
    char *in_folder;
    const char *path;
    FILE *f;
    bac_status st = open_data(given, &in_folder, &path, &f, err);
    if (st)
        return st;
    char *line = NULL;
    size_t line_cap = 0;
    char *s = NULL;
    for (int lineno = 1; !st && next_line(path, f, lineno, &line, &line_cap, &st, err);
         lineno++) {
        s = bac_text_trim(line);
        if (*s && *s != '#')
            break;
        s = NULL;
    }
    if (!st && !s)
        st = bac_fail(err, BAC_EINPUT, "%s: empty (need a header t,L1,...,L{N-1} and rows)",
                      path);
    if (!st) {
        /* the columns, counted on a copy: check_header splits in place */
        int columns = 1;
        for (const char *c = s; *c; c++)
            columns += *c == ',';
        if (columns < 2)
            st = bac_fail(err, BAC_EINPUT,
                          "%s:1: the header has %d column; it needs t,L1,...,L{N-1} (N >= 2)",
                          path, columns);
        else if (!(st = check_header(path, s, columns - 1, err)))
            *nrods = columns;
    }
    free(line);
    fclose(f);
    free(in_folder);
    return st;
}

bac_status bac_sliding_file_read_for(const char *path, bac_scene *scene, double period_s,
                                     int units_h, bac_sliding_data **out, bac_err *err)
{
    *out = NULL;
    int n;
    char *in_folder;
    bac_status st = resolve(path, &in_folder, err);
    if (st)
        return st;
    const char *file = in_folder ? in_folder : path; /* the messages name the file */
    st = bac_sliding_file_nrods(file, &n, err);
    if (!st && bac_scene_given(scene, "nrods") && scene->nrods != n)
        st = bac_fail(err, BAC_EINPUT,
                      "nrods %d conflicts with the sliding data '%s', whose header "
                      "t,L1,...,L%d fixes N = %d (leave nrods out)",
                      scene->nrods, file, n - 1, n);
    if (!st) {
        scene->nrods = n;
        st = bac_sliding_file_read(file, n, bac_rods_of(scene)->aspect, period_s, units_h, out,
                                   err);
    }
    free(in_folder);
    return st;
}
