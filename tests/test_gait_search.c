/*
 * test_gait_search.c: the gait search as a library call
 * (src/study/gait_search.h; issue 22, item 4).
 *
 *  - A search resumed from a truncated prior list (the first k
 *    evaluations, as a killed search's callbacks reported them) gives the
 *    same evaluations, bit for bit but the seconds, and the same best as
 *    the search in one go; the k are replayed, not computed (on_eval is
 *    called for the others only, in order), and the best and the last of
 *    them are run again (ncheck >= 1, check_max <= the tolerance).
 *  - A prior list with one number changed is refused (BAC_EINPUT, bad the
 *    evaluation's index) before any evaluation is computed.
 *  - The library's search is the command's: `bacillaria gait` with the same
 *    settings writes the library's every evaluation to gait.csv (%.17g, so
 *    bitwise) and its best to gait.json.
 *  - With pareto W: the front holds the members no evaluated member beats
 *    in both eta and |U_swim|, and every other member is beaten by one of
 *    the front; the best is the most efficient member.
 * Small searches (N = 6, preview): about 2 s together.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "study/gait_search.h"
#include "test_util.h"

static const char *bin(void)
{
    const char *b = getenv("BAC_BIN");
    return b ? b : "build/bacillaria";
}

static void small_scene(bac_scene *sc)
{
    bac_scene_defaults(sc);
    sc->nrods = 6;
    sc->quality = BAC_QUALITY_PREVIEW;
    bac_err err;
    assert_int_equal(bac_scene_layout(sc, NULL, &err), BAC_OK);
}

static void small_search(bac_gait_search_opts *o)
{
    bac_gait_search_opts_default(o);
    o->family = BAC_GAIT_PHASES;
    o->starts = 2;
    o->maxeval = 25;
}

/* What the callbacks saw: the indices of the evaluations reported, and the
 * replay's end. */
typedef struct {
    long seen[4096];
    long nseen, replay_calls;
    bac_gait_replay replay;
} watch;

static bac_status on_replay_end(void *ctx, const bac_gait_replay *r, bac_err *err)
{
    (void)err;
    watch *w = ctx;
    w->replay = *r;
    w->replay.why = NULL;
    w->replay_calls++;
    return BAC_OK;
}

static bac_status on_eval(void *ctx, long i, const bac_gait_eval *e, const double *x, double best,
                          bac_err *err)
{
    (void)e;
    (void)x;
    (void)err;
    watch *w = ctx;
    assert_true(isfinite(best));
    if (w->nseen < 4096)
        w->seen[w->nseen++] = i;
    return BAC_OK;
}

static void same_evaluations(const bac_gait_result *a, const bac_gait_result *b)
{
    assert_int_equal(a->n, b->n);
    assert_int_equal(a->nparams, b->nparams);
    for (long i = 0; i < a->n; i++) {
        assert_int_equal(a->evals[i].start, b->evals[i].start);
        assert_true(a->evals[i].obj == b->evals[i].obj);
        assert_true(a->evals[i].a == b->evals[i].a);
        assert_true(a->evals[i].b == b->evals[i].b);
    }
    assert_memory_equal(a->x, b->x, (size_t)a->n * (size_t)a->nparams * sizeof *a->x);
    assert_int_equal(a->ibest, b->ibest);
    assert_true(a->best == b->best);
}

static void test_resume_is_the_search(void **state)
{
    (void)state;
    bac_scene sc;
    small_scene(&sc);
    bac_gait_search_opts o;
    small_search(&o);
    watch w0 = {.nseen = 0};
    o.on_eval = on_eval;
    o.on_replay_end = on_replay_end;
    o.ctx = &w0;
    bac_gait_result a, b;
    bac_err err;
    assert_int_equal(bac_gait_search(&sc, &o, &a, &err), BAC_OK);
    print_message("gait search: %ld evaluations, best %.10g (evaluation %ld), baseline %.10g\n",
                  a.n, a.best, a.ibest + 1, a.base.value);
    assert_true(a.n > 30);
    assert_true(a.best >= a.base.value); /* the first start is the baseline */
    assert_int_equal(w0.nseen, a.n);     /* every evaluation reported, in order */
    for (long i = 0; i < a.n; i++)
        assert_int_equal(w0.seen[i], i);
    assert_int_equal(a.replayed, 0);
    /* a killed search's first k evaluations as the prior list */
    const long k = a.n / 2 + 3;
    watch w1 = {.nseen = 0};
    o.ctx = &w1;
    o.nprior = k;
    o.prior = a.evals;
    o.prior_x = a.x;
    assert_int_equal(bac_gait_search(&sc, &o, &b, &err), BAC_OK);
    same_evaluations(&a, &b);
    assert_int_equal(b.replayed, k);
    assert_int_equal(w1.replay_calls, 1);
    assert_int_equal(w1.replay.kept, k);
    assert_int_equal(w1.replay.nprior, k);
    assert_true(b.ncheck >= 1 && b.ncheck <= 2);
    assert_true(b.check_max <= BAC_GAIT_RERUN_TOL);
    assert_int_equal(w1.nseen, a.n - k); /* the rest computed, reported in order */
    for (long i = 0; i < w1.nseen; i++)
        assert_int_equal(w1.seen[i], k + i);
    print_message("resumed from %ld of %ld: %ld run again (largest difference %.1e)\n", k, a.n,
                  b.ncheck, b.check_max);
    bac_gait_result_free(&b);
    /* a prior list longer than the search (one member appended): dropped */
    bac_gait_eval *pe = malloc((size_t)(a.n + 1) * sizeof *pe);
    double *px = malloc((size_t)(a.n + 1) * (size_t)a.nparams * sizeof *px);
    assert_non_null(pe);
    assert_non_null(px);
    memcpy(pe, a.evals, (size_t)a.n * sizeof *pe);
    memcpy(px, a.x, (size_t)a.n * (size_t)a.nparams * sizeof *px);
    pe[a.n] = pe[a.n - 1];
    memcpy(px + (size_t)a.n * (size_t)a.nparams, px + (size_t)(a.n - 1) * (size_t)a.nparams,
           (size_t)a.nparams * sizeof *px);
    watch w2 = {.nseen = 0};
    o.ctx = &w2;
    o.nprior = a.n + 1;
    o.prior = pe;
    o.prior_x = px;
    assert_int_equal(bac_gait_search(&sc, &o, &b, &err), BAC_OK);
    same_evaluations(&a, &b);
    assert_int_equal(w2.nseen, 0);
    assert_int_equal(w2.replay.kept, a.n);
    assert_int_equal(w2.replay.nprior, a.n + 1);
    bac_gait_result_free(&b);
    /* the best's objective changed: refused, naming it, nothing computed */
    pe[a.ibest].obj *= 1.001;
    watch w3 = {.nseen = 0};
    o.ctx = &w3;
    o.nprior = k > a.ibest ? k : a.ibest + 1;
    bac_status st = bac_gait_search(&sc, &o, &b, &err);
    print_message("tampered: %s\n", err.msg);
    assert_int_equal(st, BAC_EINPUT);
    assert_int_equal(b.bad, a.ibest);
    assert_int_equal(b.bad_ran, 0);
    assert_non_null(strstr(err.msg, "does not reproduce"));
    assert_int_equal(w3.nseen, 0);
    assert_int_equal(w3.replay_calls, 0);
    bac_gait_result_free(&b);
    free(pe);
    free(px);
    bac_gait_result_free(&a);
}

/* The numbers of gait.csv's data lines: row i, column c (0: evaluation). */
static int csv_rows(const char *text, int cols, double *v, int cap)
{
    const char *p = strchr(text, '\n');
    int n = 0;
    while (p && p[1] && n < cap) {
        p++;
        for (int c = 0; c < cols; c++) {
            char *end;
            v[(size_t)n * cols + c] = strtod(p, &end);
            p = end + (*end == ',');
        }
        n++;
        p = strchr(p, '\n');
    }
    return n;
}

static void test_library_is_the_command(void **state)
{
    (void)state;
    char dir[] = "/tmp/bac_gait_search_XXXXXX";
    assert_non_null(mkdtemp(dir));
    char cmd[1024];
    snprintf(cmd, sizeof cmd,
             "%s gait --family phases --nrods 6 --quality preview --starts 2 --maxeval 25 "
             "--out %s/s >/dev/null 2>&1",
             bin(), dir);
    assert_int_equal(system(cmd), 0);
    bac_scene sc;
    small_scene(&sc);
    bac_gait_search_opts o;
    small_search(&o);
    bac_gait_result a;
    bac_err err;
    assert_int_equal(bac_gait_search(&sc, &o, &a, &err), BAC_OK);
    char path[512];
    snprintf(path, sizeof path, "%s/s/gait.csv", dir);
    char *csv = test_slurp(path);
    assert_non_null(csv);
    const int cols = 6 + a.nparams;
    double *v = malloc(4096 * (size_t)cols * sizeof *v);
    assert_non_null(v);
    int n = csv_rows(csv, cols, v, 4096);
    assert_int_equal(n, a.n);
    for (long i = 0; i < a.n; i++) {
        const double *r = v + (size_t)i * cols;
        assert_true(r[0] == i + 1);
        assert_true(r[1] == a.evals[i].start);
        assert_true(r[2] == a.evals[i].obj);
        assert_true(r[4] == a.evals[i].a);
        assert_true(r[5] == a.evals[i].b);
        for (int k = 0; k < a.nparams; k++)
            assert_true(r[6 + k] == a.x[(size_t)i * a.nparams + k]);
    }
    snprintf(path, sizeof path, "%s/s/gait.json", dir);
    char *js = test_slurp(path);
    assert_non_null(js);
    char want[64];
    snprintf(want, sizeof want, "\"evaluation_of_best\": %ld,", a.ibest + 1);
    assert_non_null(strstr(js, want));
    double best = strtod(strstr(js, "\"best\": ") + 8, NULL);
    print_message("command's best %.17g, library's %.17g\n", best, a.best);
    assert_true(best == a.best);
    free(js);
    free(v);
    free(csv);
    bac_gait_result_free(&a);
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    assert_int_equal(system(cmd), 0);
}

static void test_pareto_front(void **state)
{
    (void)state;
    bac_scene sc;
    small_scene(&sc);
    bac_gait_search_opts o;
    small_search(&o);
    o.pareto = 3;
    o.starts = 1;
    o.maxeval = 15;
    bac_gait_result a;
    bac_err err;
    assert_int_equal(bac_gait_search(&sc, &o, &a, &err), BAC_OK);
    print_message("pareto 3: %ld evaluations, %ld on the front, best eta %.10g\n", a.n, a.nfront,
                  a.best);
    assert_true(a.nfront >= 1);
    unsigned char *on = calloc((size_t)a.n, 1);
    assert_non_null(on);
    for (long k = 0; k < a.nfront; k++) {
        on[a.front[k]] = 1;
        if (k)
            assert_true(a.evals[a.front[k]].a >= a.evals[a.front[k - 1]].a);
    }
    for (long i = 0; i < a.n; i++) {
        const bac_gait_eval *e = &a.evals[i];
        assert_true(a.best >= e->a); /* the best is the most efficient */
        int beaten = 0, covered = 0;
        for (long j = 0; j < a.n; j++) {
            const bac_gait_eval *f = &a.evals[j];
            int weak = f->a >= e->a && fabs(f->b) >= fabs(e->b);
            beaten |= weak && (f->a > e->a || fabs(f->b) > fabs(e->b));
            covered |= weak && on[j] && j != i;
        }
        /* a front member is beaten by none; any other is at best equalled
         * by one of the front (beaten, or the same member met again) */
        if (on[i])
            assert_false(beaten);
        else
            assert_true(covered);
    }
    /* the sine curve: 61 N_lambda in order, eta at most the best sine's */
    for (int k = 0; k < BAC_GAIT_SINE_POINTS; k++) {
        if (k)
            assert_true(a.sine[3 * k] > a.sine[3 * (k - 1)]);
        assert_true(a.sine[3 * k + 1] <= a.base.eta_max * (1 + 1e-12));
    }
    free(on);
    bac_gait_result_free(&a);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_resume_is_the_search),
        cmocka_unit_test(test_library_is_the_command),
        cmocka_unit_test(test_pareto_front),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
