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
 *      still an error.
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
 * fails leaves the scene and its data untouched.
 */
#include <ctype.h>
#include <errno.h>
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

#define MAX_FILE_BYTES (1024L * 1024L)
/* inih reads a line into INI_MAX_LINE bytes: content, '\n' and NUL. */
#define MAX_LINE_CHARS (INI_MAX_LINE - 2)
/* How much of an offending line or name is quoted in a message, and the
 * size of a quote() buffer (each byte escapes to at most 4, then "..."). */
#define QUOTE_CHARS 60
#define QUOTE_SIZE (4 * QUOTE_CHARS + 4)

typedef struct {
    bac_scene scene;            /* working copy, committed on success */
    int failed;                 /* the handler refused a key */
    char msg[BAC_ERR_LEN];      /* ... with this message */
    /* [sliding]: the data file (read once the whole file is in, for its
     * nrods and aspect), its period in seconds (0: t in periods), units */
    int sliding;
    char sliding_file[1024];
    bac_sliding_opts sliding_opts; /* period and units (not the path) */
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
static int sliding_key(read_state *st, const char *name, const char *value)
{
    char q[QUOTE_SIZE];
    bac_err e;
    st->sliding = 1;
    if (strcmp(name, "file") == 0) {
        snprintf(st->sliding_file, sizeof st->sliding_file, "%s", value);
        return 1;
    }
    const char *row = !strcmp(name, "period") ? "period" : !strcmp(name, "units") ? "sliding-units"
                                                                                 : NULL;
    const bac_param *r = row ? bac_param_in(bac_sliding_rows, row) : NULL;
    if (r && bac_param_set(r, &st->sliding_opts, value, &e) == BAC_OK)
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

/* The [sliding] data file, relative to the scene file's folder, read for
 * the scene's aspect (N from its header; a given nrods that differs is
 * refused) into *tab, a new table (the caller's reference). */
static bac_status read_sliding(read_state *st, const char *fname, bac_sliding_data **tab,
                               bac_err *err)
{
    if (!st->sliding_file[0])
        return bac_fail(err, BAC_EINPUT, "%s: [sliding] needs a file = PATH key", fname);
    char path[PATH_MAX];
    const char *slash = strrchr(fname, '/');
    int n = st->sliding_file[0] != '/' && slash
                ? snprintf(path, sizeof path, "%.*s/%s", (int)(slash - fname), fname,
                           st->sliding_file)
                : snprintf(path, sizeof path, "%s", st->sliding_file);
    if (n < 0 || (size_t)n >= sizeof path) /* never a path cut short: it would name another */
        return bac_fail(err, BAC_EINPUT,
                        "scene: [sliding] file '%.60s' in the scene file's folder is a path of "
                        "%d bytes, longer than the system's PATH_MAX (%d): %s",
                        st->sliding_file, n, PATH_MAX - 1, fname);
    return bac_sliding_file_read_for(path, &st->scene, st->sliding_opts.period,
                                     st->sliding_opts.units_h, tab, err);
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
    if (strcmp(section, "sliding") == 0)
        return sliding_key(st, name, value);
    if (strcmp(section, "scene") != 0)
        return 1; /* the unknown section's header line is the error */

    const bac_param *p = bac_param_find(name);
    if (p == NULL) {
        snprintf(st->msg, sizeof st->msg, "unknown key '%s'",
                 quote(q, name, strlen(name)));
        st->failed = 1;
        return 0;
    }

    /* Strip a '#' comment (at the start or after a blank), then blanks. */
    char buf[INI_MAX_LINE];
    snprintf(buf, sizeof buf, "%s", value);
    for (char *c = buf; *c != '\0'; c++) {
        if (*c == '#' && (c == buf || isspace((unsigned char)c[-1]))) {
            *c = '\0';
            break;
        }
    }
    size_t n = strlen(buf);
    while (n > 0 && isspace((unsigned char)buf[n - 1]))
        buf[--n] = '\0';

    bac_err e;
    if (bac_scene_set(&st->scene, p, buf, &e) != BAC_OK) {
        snprintf(st->msg, sizeof st->msg, "%s", e.msg);
        st->failed = 1;
        return 0;
    }
    return 1;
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

/* Step 1 of the header comment. Writes the copy to out (room for
 * strlen(text) + 1), sets *long_line / *bad_section to the first such line
 * (0 if none) and copies that section's name, quoted, into section. */
static void prepare(const char *text, char *out, int *long_line,
                    int *bad_section, char *section, size_t section_size,
                    int *bad_header)
{
    const char *in = text;
    int lineno = 0;

    *long_line = 0;
    *bad_section = 0;
    *bad_header = 0;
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
            if (*long_line == 0)
                *long_line = lineno;
        } else {
            if (*in == '[' && *bad_section == 0) {
                const char *close = find_or_comment(in + 1, eol, "]");
                if (close < eol && *close == ']') {
                    /* after the header only blanks or a comment */
                    const char *t = close + 1;
                    while (t < eol && isspace((unsigned char)*t))
                        t++;
                    if (t < eol && *t != ';' && *t != '#' && *bad_header == 0)
                        *bad_header = lineno;
                    size_t nlen = (size_t)(close - (in + 1));
                    if (!(nlen == 5 && strncmp(in + 1, "scene", 5) == 0) &&
                        !(nlen == 7 && strncmp(in + 1, "sliding", 7) == 0)) {
                        *bad_section = lineno;
                        char q[QUOTE_SIZE];
                        snprintf(section, section_size, "%s",
                                 quote(q, in + 1, nlen));
                    }
                }
            }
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

bac_status bac_scene_read_string(const char *text, const char *filename,
                                 bac_scene *scene, bac_err *err)
{
    const char *fname = filename != NULL ? filename : "<string>";
    size_t n = strlen(text);
    char *copy = malloc(n + 1);
    if (copy == NULL)
        return bac_fail(err, BAC_ENOMEM, "scene: out of memory reading '%s'",
                        fname);

    int long_line, bad_section, bad_header;
    char section[QUOTE_SIZE] = "";
    prepare(text, copy, &long_line, &bad_section, section, sizeof section, &bad_header);

    read_state st;
    memset(&st, 0, sizeof st);
    st.scene = *scene;
    int ret = ini_parse_string(copy, on_key, &st);

    bac_status status = BAC_OK;
    if (ret < 0) {
        status = bac_fail(err, BAC_ENOMEM, "scene: out of memory reading '%s'",
                          fname);
    } else {
        /* The first error in line order. */
        int first = 0;
        int cand[4] = {long_line, bad_section, ret, bad_header};
        for (int i = 0; i < 4; i++)
            if (cand[i] > 0 && (first == 0 || cand[i] < first))
                first = cand[i];

        if (first == 0) {
            bac_sliding_data *tab = NULL;
            if (st.sliding)
                status = read_sliding(&st, fname, &tab, err);
            if (!status) {
                *scene = st.scene; /* the data it owned still its own */
                if (tab)
                    bac_scene_take_sliding(scene, tab); /* ... now these instead */
            }
        } else if (first == long_line)
            status = bac_fail(err, BAC_EINPUT,
                              "%s:%d: line too long (more than %d "
                              "characters)",
                              fname, first, MAX_LINE_CHARS);
        else if (first == bad_header)
            status = bac_fail(err, BAC_EINPUT,
                              "%s:%d: text after the section header (one key = value a "
                              "line, after the header's line)",
                              fname, first);
        else if (first == bad_section)
            status = bac_fail(err, BAC_EINPUT,
                              "%s:%d: unknown section [%s] (expected [scene] or [sliding])",
                              fname, first, section);
        else
            status = explain_line(copy, first, &st, fname, err);
    }
    free(copy);
    return status;
}

bac_status bac_scene_read_file(const char *path, bac_scene *scene,
                               bac_err *err)
{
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
        status = bac_scene_read_string(buf, path, scene, err);
    }
    free(buf);
    return status;
}
