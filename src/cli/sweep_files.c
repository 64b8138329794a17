/*
 * sweep_files.c: the files of `bacillaria sweep` (src/cli/sweep.h) around
 * the library's engine (src/study/sweep.h): the record DIR/sweep.json, the
 * CSV read back for --resume and rewritten atomically when lines go (each
 * removal said on stderr), a row's line appended whole (one write(2) on an
 * O_APPEND file, then fsync; a write that fails part-way, e.g. a full
 * disk, is cut back off the file, so the CSV still ends with a whole row,
 * and the error named is the failing call's), its time series written to
 * DIR/series/row_R.csv when --series asks (in time: its periods.csv, as
 * bacillaria evolve writes it), and the progress bar.
 */
#include <jansson.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "cli/sweep.h"
#include "io/output.h"
#include "kinds/sliding_table.h"
#include "model/kinds.h"
#include "period/period.h"

#define NSWEPT BAC_SWEEP_NSWEPT

json_t *bac_sweep_scene_record(const bac_scene *sc, int legacy, int skip_swept)
{
    json_t *f = json_object();
    size_t np;
    const bac_param *ps = bac_params(&np);
    for (size_t i = 0; i < np; i++) {
        const char *base = (const char *)sc + ps[i].offset;
        int swept = 0;
        for (int k = 0; k < NSWEPT; k++)
            swept |= skip_swept && !strcmp(ps[i].name, bac_sweep_names[k]);
        if (swept)
            continue;
        if (ps[i].quiet && ps[i].type != BAC_PARAM_WAVEFORM &&
            (ps[i].type == BAC_PARAM_INT ? *(const int *)(const void *)base == (int)ps[i].def
                                         : *(const double *)(const void *)base == ps[i].def))
            continue; /* added later: at its default, the record is as it was */
        int iv = ps[i].type == BAC_PARAM_INT ? *(const int *)(const void *)base : 0;
        double dv = ps[i].type == BAC_PARAM_DOUBLE ? *(const double *)(const void *)base : 0.0;
        if (ps[i].type == BAC_PARAM_WAVEFORM) {
            char w[256];
            bac_waveform_format((const bac_waveform *)(const void *)base, w, sizeof w);
            json_object_set_new(f, ps[i].name, json_string(w));
        } else if (!legacy && ps[i].choices) { /* words read as words */
            char w[64];
            json_object_set_new(f, ps[i].name, json_string(bac_choice_word(ps[i].choices, iv, w, sizeof w)));
        } else if (!legacy && ps[i].auto_allowed &&
                   (ps[i].type == BAC_PARAM_INT ? iv == 0 : dv == 0.0)) {
            json_object_set_new(f, ps[i].name, json_string("auto"));
        } else if (ps[i].type == BAC_PARAM_INT) {
            json_object_set_new(f, ps[i].name, json_integer(*(const int *)(const void *)base));
        } else {
            json_object_set_new(f, ps[i].name, json_real(*(const double *)(const void *)base));
        }
    }
    /* sliding data: which file, so a resume with other data is refused */
    if (bac_sliding_of(sc)->sliding_table)
        json_object_set_new(f, "sliding-data",
                            json_string(bac_sliding_of(sc)->sliding_table->source));
    return f;
}

/* In time: the integration's settings and the start, all that makes the
 * rows' numbers (threads too: their last bits depend on it). */
static json_t *evolve_record(const bac_sweep_evolve *ev)
{
    const bac_evolve_opts *o = &ev->opts;
    json_t *e = json_object(), *g = json_array(), *c = json_array(), *q = json_array();
    for (int i = 0; i < 9; i++)
        json_array_append_new(g, json_real(o->grad[i]));
    for (int i = 0; i < 3; i++)
        json_array_append_new(c, json_real(ev->start.x[i]));
    for (int i = 0; i < 4; i++)
        json_array_append_new(q, json_real(ev->start.q[i]));
    json_object_set_new(e, "integrator", json_string(bac_integrator_name(o->method)));
    json_object_set_new(e, "steps", json_integer(o->steps));
    json_object_set_new(e, "periods", json_real(o->periods));
    json_object_set_new(e, "tol", json_real(o->tol));
    json_object_set_new(e, "gradient", g);
    json_object_set_new(e, "above_wall", json_boolean(o->above_wall));
    json_object_set_new(e, "lab_frame", json_boolean(o->lab_frame));
    json_object_set_new(e, "steric_strength", json_real(o->steric.strength));
    json_object_set_new(e, "steric_range", json_real(o->steric.range));
    json_object_set_new(e, "steric_contact", json_real(o->steric.contact));
    json_object_set_new(e, "steric_cutoff", json_real(o->steric.cutoff));
    json_object_set_new(e, "no_steric", json_boolean(o->no_steric));
    json_object_set_new(e, "threads", json_integer(o->threads));
    json_object_set_new(e, "centre", c);
    json_object_set_new(e, "orientation", q);
    json_object_set_new(e, "phase", json_real(ev->phase));
    return e;
}

char *bac_sweep_plan_manifest(const bac_sweep_plan *plan)
{
    json_t *o = json_object(), *r = json_object();
    for (int i = 0; i < NSWEPT; i++)
        if (plan->ranges[i]) /* the harmonic's only when swept: older records still match */
            json_object_set_new(r, bac_sweep_names[i], json_string(plan->ranges[i]));
    if (plan->harmonic)
        json_object_set_new(o, "harmonic", json_integer(plan->harmonic));
    json_t *f = bac_sweep_scene_record(&plan->fixed, plan->legacy, 1);
    json_object_set_new(o, "program", json_string("bacillaria sweep"));
    json_object_set_new(o, "ranges", r);
    json_object_set_new(o, "fixed", f);
    json_object_set_new(o, "columns", json_string(bac_sweep_plan_header(plan)));
    json_object_set_new(o, "shard", json_pack("[ii]", plan->shard_k, plan->shard_m));
    if (plan->evolve)
        json_object_set_new(o, "evolve", evolve_record(&plan->ev));
    char *t = json_dumps(o, JSON_INDENT(2) | JSON_SORT_KEYS | JSON_REAL_PRECISION(17));
    json_decref(o);
    return t;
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

/* A notice of the resume check, on stderr. */
static void say_note(void *ctx, const char *line)
{
    fprintf(stderr, "bacillaria %s: resume: %s\n", (const char *)ctx, line);
}

int bac_sweep_resume_read(const char *cmd, const bac_sweep_plan *plan, const char *dir,
                          const char *cpath, const char *name, unsigned char *done)
{
    size_t clen = 0;
    char *csv = bac_sweep_read_all(cpath, &clen);
    if (!csv)
        return BAC_EXIT_OK; /* not there: every row to do */
    bac_sweep_kept kept;
    bac_err err;
    bac_status st = bac_sweep_resume_check(plan, csv, clen, done, say_note, (void *)cmd, &kept,
                                           &err);
    free(csv);
    if (st)
        return bac_cli_error(cmd, st, err.msg);
    if (kept.notes > BAC_SWEEP_NOTES)
        fprintf(stderr, "bacillaria %s: resume: and %d more lines removed\n", cmd,
                kept.notes - BAC_SWEEP_NOTES);
    int status = BAC_EXIT_OK;
    if (kept.changed && bac_out_write_atomic(dir, name, kept.text, kept.len, &err))
        status = bac_cli_error(cmd, BAC_EIO, err.msg);
    free(kept.text);
    return status;
}

/* DIR/series/row_R.csv: the row's time series. */
static bac_status write_series(const char *dir, long row, const bac_period *p, bac_err *err)
{
    char sdir[PATH_MAX], name[64];
    snprintf(sdir, sizeof sdir, "%s/series", dir);
    snprintf(name, sizeof name, "row_%ld.csv", row);
    size_t clen = 0;
    char *csv = bac_timeseries_csv(p, &clen);
    bac_status st = !csv ? bac_fail(err, BAC_ENOMEM, "out of memory for the time series")
                         : bac_out_prepare_dir(sdir, err);
    if (!st)
        st = bac_out_write_atomic(sdir, name, csv, clen, err);
    free(csv);
    return st;
}

/* In time: DIR/series/row_R.csv, the row's periods.csv (evolve's). */
static bac_status write_periods(const char *dir, long row, const bac_evolve_result *run,
                                int steps, bac_err *err)
{
    char sdir[PATH_MAX], name[64];
    snprintf(sdir, sizeof sdir, "%s/series", dir);
    snprintf(name, sizeof name, "row_%ld.csv", row);
    size_t clen = 0;
    char *csv = bac_evolve_periods_csv(run, steps, &clen);
    bac_status st = !csv ? bac_fail(err, BAC_ENOMEM, "out of memory for the periods")
                         : bac_out_prepare_dir(sdir, err);
    if (!st)
        st = bac_out_write_atomic(sdir, name, csv, clen, err);
    free(csv);
    return st;
}

bac_status bac_sweep_row_line(const bac_sweep_plan *plan, const char *dir, long row,
                              char *line, size_t cap, int *len, char *msg, size_t msgcap)
{
    bac_sweep_row r;
    bac_period p;
    bac_evolve_result run;
    int kept = 0;
    bac_err err;
    bac_status st = plan->evolve ? bac_sweep_row_compute_run(plan, row, &r, &run, &kept, &err)
                                 : bac_sweep_row_compute(plan, row, &r, &p, &kept, &err);
    if (st) {
        snprintf(msg, msgcap, "%s", err.msg);
        return st;
    }
    if (r.status && !strcmp(r.status, "failed")) /* in time: a result, said */
        fprintf(stderr, "bacillaria sweep: %s: the row says failed\n", r.failure);
    if (kept) {
        if (plan->evolve) {
            st = write_periods(dir, row, &run, plan->ev.opts.steps, &err);
            bac_evolve_result_free(&run);
        } else {
            st = write_series(dir, row, &p, &err);
            bac_period_free(&p);
        }
        if (st) {
            bac_scene sc = bac_sweep_plan_scene(plan, row);
            snprintf(msg, msgcap, "row %ld (nrods %d, aspect %g, amplitude %g, nlambda %g): %s",
                     row, sc.nrods, bac_rods_of(&sc)->aspect, bac_sliding_of(&sc)->amplitude,
                     sc.nlambda, err.msg);
            return st;
        }
    }
    *len = bac_sweep_row_format(plan, &r, line, cap);
    if ((size_t)*len >= cap) {
        snprintf(msg, msgcap, "row %ld: its line is longer than %zu bytes", row, cap);
        return BAC_ENOMEM;
    }
    return BAC_OK;
}

bac_status bac_sweep_row_append(bac_sweep_csv *csv, const char *line, int len, char *msg,
                                size_t msgcap)
{
    char why[256];
    if (bac_cli_write_whole(csv->fd, line, (size_t)len, 1, why, sizeof why)) {
        snprintf(msg, msgcap, "output: cannot append to '%s': %s", csv->path, why);
        return BAC_EIO;
    }
    csv->ndone++;
    if (csv->rows) { /* the line starts with its row: the bar's item */
        long row = strtol(line, NULL, 10), lo = 0, hi = csv->bar.total - 1;
        while (lo < hi) {
            long mid = (lo + hi) / 2;
            if (csv->rows[mid] < row)
                lo = mid + 1;
            else
                hi = mid;
        }
        bac_cli_bar_step(&csv->bar, (int)lo, -1.0);
    }
    return BAC_OK;
}

void bac_sweep_csv_bar(bac_sweep_csv *csv, const bac_sweep_plan *plan,
                       const unsigned char *done)
{
    long n = 0;
    for (long row = 0; row < plan->total; row++)
        n += !done[row] && bac_sweep_plan_mine(plan, row);
    csv->rows = n > 0 ? malloc((size_t)n * sizeof *csv->rows) : NULL;
    double *size = n > 0 ? malloc((size_t)n * sizeof *size) : NULL;
    if (!csv->rows || !size) {
        free(csv->rows);
        free(size);
        csv->rows = NULL;
        return;
    }
    n = 0;
    double all = 0.0, most = 0.0;
    long big = -1;
    for (long row = 0; row < plan->total; row++)
        if (!done[row] && bac_sweep_plan_mine(plan, row)) {
            csv->rows[n] = row;
            size[n] = bac_sweep_plan_row_size(plan, row);
            all += size[n];
            if (size[n] > most) {
                most = size[n];
                big = row;
            }
            n++;
        }
    /* what it will take, when that is long: the rows' periods estimated
     * (bac_period_estimate_scene), the largest one's scene */
    bac_period_estimate e;
    bac_err err;
    bac_scene sc;
    if (plan->evolve && all > 10.0) /* in time: the rows' seconds (sweep.c) */
        fprintf(stderr, "bacillaria sweep: about %.0f %s for %ld rows in time (%.2g s the "
                "largest)\n", all < 120 ? all : all / 60.0, all < 120 ? "s" : "min", n, most);
    else if (!plan->evolve && big >= 0 && (sc = bac_sweep_plan_scene(plan, big), 1) &&
        bac_period_estimate_scene(&sc, NULL, &e, &err) == BAC_OK) {
        char what[96];
        snprintf(what, sizeof what, "for %ld rows (the largest row's scene)", n);
        bac_cli_say_large("sweep", &e, e.seconds < 0 ? -1.0 : all, what);
    }
    bac_cli_bar_begin(&csv->bar, "rows", (int)n, size);
    free(size);
}

void bac_sweep_csv_end(bac_sweep_csv *csv)
{
    if (csv->rows)
        bac_cli_bar_end(&csv->bar);
    free(csv->rows);
    csv->rows = NULL;
}
