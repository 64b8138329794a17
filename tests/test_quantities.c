/*
 * test_quantities.c: every unit the program, its figures and its manual
 * print is the unit of src/period/quantity.c's table, the one place that owns
 * it (issue 20: Q_mean was printed in L_c^3/T and labelled h^3/T in a
 * figure and three docs, a factor N^3 = 4096 apart).
 *
 *   - the text summary of `run` (free and anchored, with --units): each
 *     line "NAME value UNIT ..." names a quantity of the table and carries
 *     its unit, or its SI unit in the SI block;
 *   - summary.json: `units` (by dimension) and the `si` keys' unit suffixes;
 *   - every axis label of the gnuplot scripts (assets/gnuplot) that ends in a unit in
 *     parentheses names a quantity of the table and carries its unit;
 *   - the docs' tables with a unit column, and "`KEY` (`UNIT`)" and
 *     "`KEY` in `UNIT`" in their prose.
 *
 * Runs the program ($BAC_BIN, default build/bacillaria) from the project
 * root. Units are compared with their spaces removed ("L_c / T" is
 * "L_c/T"). That the check can fail is tested too: a label in h^3/T for
 * Q_mean, and a wrong unit in a summary line, are caught.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <ctype.h>
#include <dirent.h>
#include <jansson.h>
#include <math.h>
#include <regex.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "period/period.h"
#include "period/quantity.h"
#include "model/scene.h"
#include "test_util.h"

static const char *bin(void)
{
    const char *b = getenv("BAC_BIN");
    return b ? b : "build/bacillaria";
}

/* s without spaces, into out. */
static void squeeze(const char *s, char *out, size_t cap)
{
    size_t n = 0;
    for (; *s && n + 1 < cap; s++)
        if (!isspace((unsigned char)*s) && *s != '`')
            out[n++] = *s;
    out[n] = 0;
}

static int same_unit(const char *a, const char *b)
{
    char x[128], y[128];
    squeeze(a, x, sizeof x);
    squeeze(b, y, sizeof y);
    return strcmp(x, y) == 0;
}

static char *run_out(const char *args)
{
    char cmd[1024];
    snprintf(cmd, sizeof cmd, "'%s' %s 2>&1", bin(), args);
    FILE *p = popen(cmd, "r");
    assert_non_null(p);
    size_t cap = 1 << 16, n = 0;
    char *s = malloc(cap);
    size_t got;
    while ((got = fread(s + n, 1, cap - n - 1, p)) > 0)
        n += got;
    s[n] = 0;
    assert_int_equal(pclose(p), 0);
    return s;
}

/* ---- the text summary ---- */

/* Lines that are not a quantity (the scene, layout and solve report). */
static int not_a_quantity(const char *name)
{
    static const char *words[] = {"bacillaria", "layout", "solve", "SI", "wrote", "rod",
                                  "dense", "CG", NULL};
    for (int i = 0; words[i]; i++)
        if (strcmp(name, words[i]) == 0)
            return 1;
    return 0;
}

/* Check one text summary; returns the number of wrong lines (each printed),
 * and the number of quantity lines checked in *checked. */
static int check_summary_text(const char *text, int *checked)
{
    int bad = 0, si = 0;
    *checked = 0;
    char *copy = strdup(text), *save = NULL;
    for (char *line = strtok_r(copy, "\n", &save); line; line = strtok_r(NULL, "\n", &save)) {
        if (strncmp(line, "SI ", 3) == 0) {
            si = 1;
            continue;
        }
        if (line[0] != ' ')
            si = si && 0; /* a line that starts in column 0 ends the SI block */
        char name[64];
        int used = 0;
        if (sscanf(line, " %63s %n", name, &used) != 1 || not_a_quantity(name))
            continue;
        char *end;
        strtod(line + used, &end);
        if (end == line + used)
            continue; /* no number after the name: not a quantity line */
        const bac_quantity *q = bac_quantity_find(name);
        if (!q) {
            print_error("summary line names no quantity of the table: '%s'\n", line);
            bad++;
            continue;
        }
        while (*end == ' ')
            end++;
        /* a zero by a verified symmetry, or below round-off, says so
         * before its unit */
        static const char *const zero_by[] = {"(mirror symmetry)", "(round-off)"};
        for (int z = 0; z < 2; z++)
            if (strncmp(end, zero_by[z], strlen(zero_by[z])) == 0)
                for (end += strlen(zero_by[z]); *end == ' ';)
                    end++;
        const char *want = si ? q->si : q->unit;
        int ok;
        if (strcmp(want, "1") == 0)
            ok = *end == 0 || *end == '(';
        else {
            char rest[128];
            snprintf(rest, sizeof rest, "%s", end);
            char *paren = strchr(rest, '(');
            if (paren)
                *paren = 0;
            /* "rad a period": the unit is the first words */
            size_t wl = strlen(want);
            ok = strncmp(rest, want, wl) == 0 && (rest[wl] == 0 || rest[wl] == ' ');
        }
        if (!ok) {
            print_error("'%s': want the unit %s\n", line, want);
            bad++;
        }
        (*checked)++;
    }
    free(copy);
    return bad;
}

static void test_summary_text(void **state)
{
    (void)state;
    static const char *runs[] = {
        "run --quality preview --units mu=1e-3,h=6e-6,period=20",
        "run --quality preview --waveform 1:1:0,2:0.3:45 --amplitude 0.6 "
        "--units mu=1e-3,h=6e-6,period=20",
        "run --wall --quality preview --waveform 1:1:0,2:0.3:0 --amplitude 0.6 "
        "--units mu=1e-3,h=6e-6,period=20",
        "run --body flagellum --nrods 20 --quality preview",
        "run --wall --quality preview --units mu=1e-3,h=6e-6,period=20", /* Q_mean 0 by symmetry */
        "run --nrods 2 --quality preview --units mu=1e-3,h=6e-6,period=20", /* U_swim round-off */
    };
    for (size_t i = 0; i < sizeof runs / sizeof runs[0]; i++) {
        char *out = run_out(runs[i]);
        int checked;
        int bad = check_summary_text(out, &checked);
        print_message("%s: %d quantity lines, %d wrong\n", runs[i], checked, bad);
        assert_int_equal(bad, 0);
        assert_true(checked >= 8);
        free(out);
    }
    /* the check catches a wrong unit */
    int checked;
    assert_int_equal(check_summary_text("Q_mean      7.09e-01  h^3/T (net pumping)\n", &checked),
                     1);
    assert_int_equal(check_summary_text("U_swim     -9.7e-01  L_c/T   (along -e_z)\n", &checked),
                     0);
}

/* ---- summary.json ---- */

/* The SI suffix a unit gets in an `si` key: m/s -> m_s, N m -> N_m,
 * m^3/s -> m3_s. */
static void si_suffix(const char *unit, char *out, size_t cap)
{
    size_t n = 0;
    for (const char *s = unit; *s && n + 1 < cap; s++) {
        if (*s == '/' || *s == ' ')
            out[n++] = '_';
        else if (*s != '^')
            out[n++] = *s;
    }
    out[n] = 0;
}

static void check_summary_json(const char *dir)
{
    char path[512];
    snprintf(path, sizeof path, "%s/summary.json", dir);
    json_error_t e;
    json_t *root = json_load_file(path, 0, &e);
    assert_non_null(root);
    /* units: one word per dimension, each the unit of a quantity */
    static const char *dims[][2] = {{"velocity", "U_swim"}, {"Omega_max", "Omega_max"},
                                    {"power", "P_swim"},    {"dtheta", "dtheta"},
                                    {"force", "S_max"},     {"moment", "T_anchor_max"},
                                    {"flux", "Q_mean"},     {"time", "t"}};
    static const char *not_quantities[] = {"length", "blob_layout", "wall_gap", NULL};
    json_t *units = json_object_get(root, "units");
    assert_non_null(units);
    const char *k;
    json_t *v;
    json_object_foreach(units, k, v)
    {
        int found = 0;
        for (size_t i = 0; i < sizeof dims / sizeof dims[0]; i++)
            if (strcmp(k, dims[i][0]) == 0) {
                found = 1;
                if (!same_unit(json_string_value(v), bac_quantity_unit(dims[i][1]))) {
                    print_error("%s: units.%s is '%s', the table says %s\n", path, k,
                                json_string_value(v), bac_quantity_unit(dims[i][1]));
                    fail();
                }
            }
        for (int i = 0; not_quantities[i]; i++)
            found |= strcmp(k, not_quantities[i]) == 0;
        if (!found) {
            print_error("%s: units.%s is a dimension the test does not know\n", path, k);
            fail();
        }
    }
    /* si: every key is a quantity's key and its SI unit */
    json_t *si = json_object_get(root, "si");
    assert_non_null(si);
    int n_si = 0;
    json_object_foreach(si, k, v)
    {
        if (!strcmp(k, "mu_Pa_s") || !strcmp(k, "h_m") || !strcmp(k, "period_s") ||
            !strcmp(k, "L_c_m"))
            continue;
        int n;
        const bac_quantity *q = bac_quantities(&n);
        int ok = 0;
        for (int i = 0; i < n && !ok; i++) {
            size_t kl = strlen(q[i].key);
            char suf[64];
            si_suffix(q[i].si, suf, sizeof suf);
            ok = strncmp(k, q[i].key, kl) == 0 && k[kl] == '_' && strcmp(k + kl + 1, suf) == 0;
        }
        if (!ok) {
            print_error("%s: si.%s is no quantity's key with its SI unit\n", path, k);
            fail();
        }
        n_si++;
    }
    print_message("%s: units and %d si keys match the table\n", path, n_si);
    assert_true(n_si >= 5);
    json_decref(root);
}

static void test_summary_json(void **state)
{
    (void)state;
    char dir[] = "/tmp/bac_quantities_XXXXXX";
    assert_non_null(mkdtemp(dir));
    char args[700];
    snprintf(args, sizeof args,
             "run --quality preview --units mu=1e-3,h=6e-6,period=20 --out '%s/free' > /dev/null",
             dir);
    free(run_out(args));
    check_summary_json(strcat(strcpy(args, dir), "/free"));
    snprintf(args, sizeof args,
             "run --wall --quality preview --units mu=1e-3,h=6e-6,period=20 --out '%s/wall' "
             "> /dev/null",
             dir);
    free(run_out(args));
    check_summary_json(strcat(strcpy(args, dir), "/wall"));
    snprintf(args, sizeof args, "rm -rf '%s'", dir);
    assert_int_equal(system(args), 0);
}

/* ---- the figures' axes ---- */

/* A gnuplot label's name with the enhanced-text markup taken off:
 * {/Symbol W} -> Omega, {/Symbol h} -> eta, {/Symbol g} -> gamma,
 * {/Symbol l} -> lambda, braces dropped ("U_{swim}" -> "U_swim"). */
static void strip_markup(const char *s, char *out, size_t cap)
{
    static const char *sym[][2] = {{"{/Symbol W}", "Omega"}, {"{/Symbol h}", "eta"},
                                   {"{/Symbol g}", "gamma"}, {"{/Symbol l}", "lambda"},
                                   {"{/Symbol e}", "epsilon"}};
    size_t n = 0;
    while (*s && n + 1 < cap) {
        int done = 0;
        for (size_t i = 0; i < sizeof sym / sizeof sym[0] && !done; i++) {
            size_t l = strlen(sym[i][0]);
            if (strncmp(s, sym[i][0], l) == 0) {
                for (const char *r = sym[i][1]; *r && n + 1 < cap; r++)
                    out[n++] = *r;
                s += l;
                done = 1;
            }
        }
        if (done)
            continue;
        if (*s != '{' && *s != '}')
            out[n++] = *s;
        s++;
    }
    out[n] = 0;
    while (n > 0 && out[n - 1] == ' ')
        out[--n] = 0;
}

/* Does the parenthesised text look like a unit of the program's? */
static int unit_like(const char *u)
{
    return strstr(u, "L_c") || strstr(u, "/T") || strstr(u, "h^") || strncmp(u, "mu ", 3) == 0 ||
           strcmp(u, "L_r") == 0;
}

/* Check one label; 0 when it is no unit label or right, 1 when wrong. */
static int check_label(const char *file, int line, const char *label, int *checked)
{
    size_t len = strlen(label);
    while (len > 0 && label[len - 1] == ' ')
        len--;
    if (len < 3 || label[len - 1] != ')')
        return 0;
    /* the last parenthesised group */
    size_t open = len - 1;
    int depth = 0;
    for (size_t i = len; i-- > 0;) {
        if (label[i] == ')')
            depth++;
        else if (label[i] == '(' && --depth == 0) {
            open = i;
            break;
        }
    }
    char unit[128];
    snprintf(unit, sizeof unit, "%.*s", (int)(len - 1 - open - 1), label + open + 1);
    if (!unit_like(unit))
        return 0;
    char name[256], raw[256];
    snprintf(raw, sizeof raw, "%.*s", (int)open, label);
    strip_markup(raw, name, sizeof name);
    /* the name, else its first word, else its last */
    const bac_quantity *q = bac_quantity_find(name);
    char word[256];
    if (!q && sscanf(name, "%255s", word) == 1)
        q = bac_quantity_find(word);
    if (!q) {
        const char *sp = strrchr(name, ' ');
        if (sp)
            q = bac_quantity_find(sp + 1);
    }
    static const char *generic[][2] = {{"velocity", "L_c/T"}};
    const char *want = q ? q->unit : NULL;
    for (size_t i = 0; !want && i < sizeof generic / sizeof generic[0]; i++)
        if (strcmp(name, generic[i][0]) == 0)
            want = generic[i][1];
    (*checked)++;
    if (!want) {
        print_error("%s:%d: the label \"%s\" has a unit but names no quantity of the table\n",
                    file, line, label);
        return 1;
    }
    if (!same_unit(unit, want)) {
        print_error("%s:%d: the label \"%s\": %s is in %s\n", file, line, label, name, want);
        return 1;
    }
    return 0;
}

/* Every string literal of a gnuplot script. */
static int check_script(const char *path, int *checked)
{
    char *s = test_slurp(path);
    assert_non_null(s);
    int bad = 0, line = 1;
    for (char *p = s; *p; p++) {
        if (*p == '\n')
            line++;
        if (*p == '#') { /* a comment, to the end of the line */
            while (p[1] && p[1] != '\n')
                p++;
            continue;
        }
        if (*p != '"')
            continue;
        char *q = p + 1;
        while (*q && *q != '"' && *q != '\n')
            q += (*q == '\\' && q[1]) ? 2 : 1;
        if (*q != '"')
            break;
        char lit[512];
        snprintf(lit, sizeof lit, "%.*s", (int)(q - p - 1), p + 1);
        bad += check_label(path, line, lit, checked);
        p = q;
    }
    free(s);
    return bad;
}

static void test_figure_labels(void **state)
{
    (void)state;
    DIR *d = opendir("assets/gnuplot");
    assert_non_null(d);
    struct dirent *e;
    int bad = 0, checked = 0, files = 0;
    while ((e = readdir(d))) {
        size_t l = strlen(e->d_name);
        if (l < 4 || strcmp(e->d_name + l - 3, ".gp") != 0)
            continue;
        char path[512];
        snprintf(path, sizeof path, "assets/gnuplot/%s", e->d_name);
        bad += check_script(path, &checked);
        files++;
    }
    closedir(d);
    print_message("%d gnuplot scripts, %d labels with units, %d wrong\n", files, checked, bad);
    assert_int_equal(bad, 0);
    assert_true(checked >= 10);
    /* the check catches the label of issue 20 */
    int c = 0;
    assert_int_equal(check_label("x", 1, "|<Q>|  (h^3/T)", &c), 1);
    assert_int_equal(check_label("x", 1, "|<Q>|  (L_c^3/T)", &c), 0);
    assert_int_equal(check_label("x", 1, "{/Symbol W}_{max} (1/T)", &c), 0);
    assert_int_equal(check_label("x", 1, "{/Symbol W}_{max} (L_c/T)", &c), 1);
}

/* ---- the docs ---- */

/* The backticked words of s, into w[] (at most cap). */
static int backticked(const char *s, char w[][96], int cap)
{
    int n = 0;
    for (const char *p = strchr(s, '`'); p && n < cap; p = strchr(p, '`')) {
        const char *q = strchr(p + 1, '`');
        if (!q)
            break;
        snprintf(w[n++], 96, "%.*s", (int)(q - p - 1), p + 1);
        p = q + 1;
    }
    return n;
}

/* The cells of a markdown table row ("| a | b |"), split at unescaped |. */
static int cells(const char *row, char c[][512], int cap)
{
    int n = 0;
    const char *p = strchr(row, '|');
    while (p && n < cap) {
        const char *q = p + 1;
        while (*q && !(*q == '|' && q[-1] != '\\'))
            q++;
        if (!*q)
            break;
        snprintf(c[n++], 512, "%.*s", (int)(q - p - 1), p + 1);
        p = q;
    }
    return n;
}

/* The (key, unit) pairs of a page's tables with a unit column, as
 * check_doc reads them (NULL: not kept). */
typedef struct {
    int n;
    char key[256][96], unit[256][96];
} doc_pairs;

static int check_doc_pairs(const char *path, int *checked, doc_pairs *found);

static int check_doc(const char *path, int *checked)
{
    return check_doc_pairs(path, checked, NULL);
}

static int check_doc_pairs(const char *path, int *checked, doc_pairs *found)
{
    char *s = test_slurp(path);
    assert_non_null(s);
    int bad = 0, lineno = 0, unit_col = -1;
    regex_t paren, in;
    assert_int_equal(regcomp(&paren, "`([A-Za-z_'|<>]+)` \\(`([^`]+)`\\)", REG_EXTENDED), 0);
    assert_int_equal(regcomp(&in, "`([A-Za-z_'|<>]+)` in `([^`]+)`", REG_EXTENDED), 0);
    for (char *line = s, *next; line; line = next) {
        next = strchr(line, '\n');
        if (next)
            *next++ = 0;
        lineno++;
        static char c[16][512];
        if (line[0] == '|') {
            int n = cells(line, c, 16);
            if (unit_col < 0) { /* a header: is there a unit column? */
                unit_col = -2;
                for (int i = 0; i < n; i++)
                    if (strstr(c[i], "unit"))
                        unit_col = i;
                continue;
            }
            if (unit_col < 0 || n <= unit_col || strstr(c[0], "---"))
                continue;
            char keys[16][96], units[16][96];
            int nk = backticked(c[0], keys, 16);
            /* the unit cell, split at commas outside backticks */
            int nu = 0, tick = 0;
            size_t ul = 0;
            for (const char *p = c[unit_col];; p++) {
                if (*p == '`')
                    tick = !tick;
                if (!*p || (*p == ',' && !tick)) {
                    units[nu][ul] = 0;
                    if (ul && nu < 15)
                        nu++;
                    ul = 0;
                    if (!*p)
                        break;
                    continue;
                }
                if (ul < 95)
                    units[nu][ul++] = *p;
            }
            for (int i = 0; i < nk; i++) {
                const char *unit = nu == 1 ? units[0] : (nu == nk ? units[i] : NULL);
                const bac_quantity *q = bac_quantity_find(keys[i]);
                char u[96];
                if (!q || !unit)
                    continue;
                squeeze(unit, u, sizeof u);
                if (found && found->n < 256) {
                    snprintf(found->key[found->n], 96, "%s", keys[i]);
                    snprintf(found->unit[found->n++], 96, "%s", u);
                }
                if (!u[0] || !strcmp(u, "1") || !strcmp(u, "unit"))
                    continue;
                (*checked)++;
                if (!same_unit(u, q->unit) && !same_unit(u, q->si)) {
                    print_error("%s:%d: `%s` is in %s, the table row says %s\n", path, lineno,
                                keys[i], q->unit, unit);
                    bad++;
                }
            }
            continue;
        }
        unit_col = -1;
        regex_t *res[2] = {&paren, &in};
        for (int r = 0; r < 2; r++) {
            regmatch_t m[3];
            for (const char *p = line; regexec(res[r], p, 3, m, 0) == 0; p += m[0].rm_eo) {
                char key[96], unit[96];
                snprintf(key, sizeof key, "%.*s", (int)(m[1].rm_eo - m[1].rm_so), p + m[1].rm_so);
                snprintf(unit, sizeof unit, "%.*s", (int)(m[2].rm_eo - m[2].rm_so),
                         p + m[2].rm_so);
                const bac_quantity *q = bac_quantity_find(key);
                if (!q || !unit_like(unit))
                    continue;
                (*checked)++;
                if (!same_unit(unit, q->unit)) {
                    print_error("%s:%d: `%s` is in %s, the text says %s\n", path, lineno, key,
                                q->unit, unit);
                    bad++;
                }
            }
        }
    }
    regfree(&paren);
    regfree(&in);
    free(s);
    return bad;
}

static void test_docs_units(void **state)
{
    (void)state;
    int bad = 0, checked = 0, files = 0;
    bad += check_doc("README.md", &checked);
    files++;
    DIR *d = opendir("docs");
    assert_non_null(d);
    struct dirent *e;
    while ((e = readdir(d))) {
        size_t l = strlen(e->d_name);
        if (l < 4 || strcmp(e->d_name + l - 3, ".md") != 0)
            continue;
        char path[512];
        snprintf(path, sizeof path, "docs/%s", e->d_name);
        bad += check_doc(path, &checked);
        files++;
    }
    closedir(d);
    print_message("%d pages, %d units of quantities, %d wrong\n", files, checked, bad);
    assert_int_equal(bad, 0);
    assert_true(checked >= 20);
    /* the check catches the text of issue 20 */
    FILE *f = fopen("/tmp/bac_quantities_doc.md", "w");
    assert_non_null(f);
    fputs("then `Q_mean,epsilon` (`--wall`, `Q_mean` in `h^3/T`)\n"
          "| key | meaning | unit |\n|---|---|---|\n| `Q_mean` | net pumping | `h^3/T` |\n",
          f);
    fclose(f);
    int c = 0;
    assert_int_equal(check_doc("/tmp/bac_quantities_doc.md", &c), 2);
    remove("/tmp/bac_quantities_doc.md");
}

/* Every row of the table is in one of docs/commands.md's tables of
 * outputs (a row whose first cell names its key, or an alias, in
 * backticks) with its unit (or its SI unit; a pure number "1" or none):
 * a new result without its line in the docs fails here. */
static void test_every_row_documented(void **state)
{
    (void)state;
    static doc_pairs found;
    int checked = 0, bad = 0, n;
    found.n = 0;
    assert_int_equal(check_doc_pairs("docs/commands.md", &checked, &found), 0);
    const bac_quantity *q = bac_quantities(&n);
    for (int i = 0; i < n; i++) {
        int at = -1;
        for (int k = 0; k < found.n && at < 0; k++)
            if (bac_quantity_find(found.key[k]) == &q[i])
                at = k;
        if (at < 0) {
            print_error("docs/commands.md: no table of outputs has `%s` (%s)\n", q[i].key,
                        q[i].unit);
            bad++;
            continue;
        }
        const char *u = found.unit[at];
        int pure = !strcmp(q[i].unit, "1") && (!u[0] || !strcmp(u, "1"));
        if (!pure && !same_unit(u, q[i].unit) && !same_unit(u, q[i].si)) {
            print_error("docs/commands.md: `%s` is in %s, its table says '%s'\n", q[i].key,
                        q[i].unit, u);
            bad++;
        }
    }
    print_message("%d rows, %d documented with their units, %d missing or wrong\n", n,
                  n - bad, bad);
    assert_int_equal(bad, 0);
}

/* ---- a result: gamma_dot_max ---- */

/* One period of the colony N rods of L_r/h = aspect, N_lambda nlambda,
 * K samples (the default sine law, alpha 0.84), or of the flagellum. */
static void period_of(int N, double aspect, double nlambda, int K, int flagellum, bac_period *p)
{
    bac_scene s;
    bac_scene_defaults(&s);
    s.nrods = N;
    bac_rods_of(&s)->aspect = aspect;
    s.nlambda = nlambda;
    s.samples = K;
    s.quality = BAC_QUALITY_PREVIEW; /* the kinematics do not depend on it */
    bac_err err;
    if (flagellum)
        assert_int_equal(bac_scene_set(&s, bac_param_find("body"), "flagellum", &err), BAC_OK);
    bac_period_opts o;
    bac_period_opts_default(&o);
    o.threads = 1;
    if (bac_period_compute(&s, &o, p, &err) != BAC_OK) {
        print_error("%s\n", err.msg);
        fail();
    }
}

/* The peak mean shear against the sliding law's kinematics (docs/model.md
 * section 1): L_n = x'_{n+1} - x'_n = A sin(2 pi t + (n - 1) dphi), so
 * gamma_dot = (v_N - v_1) / ((N - 1) h) = sum_n dL_n/dt / ((N - 1) h)
 * = 2 pi (A/h) Re(e^{2 pi i t} sum_{n<N} e^{i (n-1) dphi}) / (N - 1), whose
 * largest modulus is 2 pi alpha (L_r/h) |sin(pi N_lambda)| /
 * ((N - 1) |sin(pi N_lambda / (N - 1))|) (N_lambda = (N - 1) dphi / 2 pi;
 * 2 pi alpha L_r/h when it is 0: the interfaces in phase). A pure first
 * harmonic: its interpolant is exact from K >= 3 samples, so the two agree
 * to round-off (measured: 4.4e-16 at most; tolerance 1e-12). The flagellum,
 * which has no rods, has none (null in summary.json). */
static void test_gamma_dot_max(void **state)
{
    (void)state;
    const double PI = 3.14159265358979323846, alpha = 0.84;
    const struct {
        int N;
        double aspect, nlambda;
        int K;
    } c[] = {{16, 8.7, 0.2, 16}, {6, 4.0, 0.3, 8}, {10, 6.0, 0.0, 8}, {8, 5.0, 1.5, 12},
             {5, 3.0, -0.7, 7}};
    const bac_quantity *q = bac_quantity_find("gamma_dot_max");
    assert_non_null(q);
    assert_non_null(q->value);
    assert_true((q->in & BAC_IN_FREE) && (q->in & BAC_IN_SI));
    assert_string_equal(q->unit, "1/T");
    double worst = 0.0;
    for (size_t i = 0; i < sizeof c / sizeof c[0]; i++) {
        bac_period p;
        period_of(c[i].N, c[i].aspect, c[i].nlambda, c[i].K, 0, &p);
        double x = PI * c[i].nlambda, m = c[i].N - 1;
        double sum = c[i].nlambda == 0.0 ? m : fabs(sin(x) / sin(x / m));
        double want = 2.0 * PI * alpha * c[i].aspect * sum / m, got = q->value(&p);
        double rel = fabs(got - want) / want;
        print_message("N %d, L_r/h %g, N_lambda %g: gamma_dot_max %.15g, the law %.15g, "
                      "relative %.1e\n", c[i].N, c[i].aspect, c[i].nlambda, got, want, rel);
        worst = fmax(worst, rel);
        assert_false(bac_quantity_absent(q, &p, got));
        bac_period_free(&p);
    }
    assert_true(worst < 1e-12);
    bac_period f;
    period_of(20, 8.7, 1.0, 8, 1, &f);
    assert_true(bac_quantity_absent(q, &f, q->value(&f)));
    bac_period_free(&f);
}

static void test_table_itself(void **state)
{
    (void)state;
    int n;
    const bac_quantity *q = bac_quantities(&n);
    assert_true(n > 20);
    for (int i = 0; i < n; i++) {
        assert_non_null(q[i].unit);
        assert_true(q[i].unit[0] && q[i].si[0] && q[i].meaning[0]);
        /* keys and aliases are unique across the table */
        assert_ptr_equal(bac_quantity_find(q[i].key), &q[i]);
        /* a text line's label names a quantity in the row's unit, and a
         * line is a summary number's */
        if (q[i].text.line) {
            const char *label = q[i].text.label ? q[i].text.label : q[i].key;
            assert_non_null(bac_quantity_find(label));
            assert_string_equal(bac_quantity_find(label)->unit, q[i].unit);
            assert_non_null(q[i].value);
        }
    }
    assert_string_equal(bac_quantity_unit("Q_mean"), "L_c^3/T");
    assert_string_equal(bac_quantity_unit("Q_amp"), "L_c^3/T");
    assert_null(bac_quantity_find("Q_mea"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table_itself),     cmocka_unit_test(test_summary_text),
        cmocka_unit_test(test_summary_json),     cmocka_unit_test(test_figure_labels),
        cmocka_unit_test(test_docs_units),       cmocka_unit_test(test_every_row_documented),
        cmocka_unit_test(test_gamma_dot_max),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
