/*
 * test_sweep_api.c: the library's sweep (src/study/sweep.h) without the
 * command: a small sweep (N = 4, 5; L_r/h = 4; N_lambda 0:1:0.25; preview:
 * 10 rows, about 0.2 s) planned and computed in memory.
 *  - a row's values are its period's: U_swim, eta and the layout's columns
 *    equal bac_period_compute of the row's scene bit for bit, and the
 *    columns are the header's, the quantity table's BAC_IN_SWEEP keys among
 *    them;
 *  - shards 1/2 and 2/2 are the even and the odd rows, and together every
 *    row of 1/1 with the same values (bit for bit but the wall time);
 *  - resume: the text of half the rows, plus a partial last line, a row
 *    with another aspect than the plan's, a duplicate and a foreign row,
 *    keeps exactly that half (4 notices, the text rewritten), and the rows
 *    it leaves, computed and appended, give the whole sweep's text but for
 *    the wall times (a resume check of that text keeps it unchanged);
 *  - a plan refused names the flag and the value.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "period/period.h"
#include "period/quantity.h"
#include "study/sweep.h"

enum { LINE = 2048 };

static void plan_small(bac_sweep_plan *plan, int k, int m)
{
    bac_scene fixed;
    bac_scene_defaults(&fixed);
    bac_err err;
    assert_int_equal(bac_scene_set(&fixed, bac_param_find("quality"), "preview", &err), BAC_OK);
    bac_sweep_spec spec = {.shard = {k, m}};
    spec.ranges[BAC_SW_NRODS] = "4,5";
    spec.ranges[BAC_SW_ASPECT] = "4";
    spec.ranges[BAC_SW_AMPLITUDE] = "0.84";
    spec.ranges[BAC_SW_NLAMBDA] = "0:1:0.25";
    bac_status st = bac_sweep_plan_build(&spec, &fixed, plan, &err);
    if (st)
        print_error("plan: %s\n", err.msg);
    assert_int_equal(st, BAC_OK);
    assert_int_equal(plan->total, 10);
}

static void row(const bac_sweep_plan *plan, long r, bac_sweep_row *out)
{
    bac_err err;
    bac_status st = bac_sweep_row_compute(plan, r, out, NULL, NULL, &err);
    if (st)
        print_error("row %ld: %s\n", r, err.msg);
    assert_int_equal(st, BAC_OK);
    assert_int_equal(out->ncols, plan->ncols);
}

static int col(const bac_sweep_plan *plan, const char *name)
{
    for (int i = 0; i < plan->ncols; i++)
        if (!strcmp(plan->cols[i].name, name))
            return i;
    fail_msg("no column %s in %s", name, plan->header);
    return -1;
}

/* The row's line with the wall time's field cut out. */
static void timeless(const bac_sweep_plan *plan, bac_sweep_row r, char *line)
{
    r.v[col(plan, "wall_seconds")] = 0.0;
    assert_true(bac_sweep_row_format(plan, &r, line, LINE) < LINE);
}

static void test_row_is_its_period(void **state)
{
    (void)state;
    bac_sweep_plan plan;
    plan_small(&plan, 1, 1);
    char keys[512];
    bac_quantity_keys(BAC_IN_SWEEP, keys, sizeof keys);
    assert_non_null(strstr(plan.header, keys)); /* the table's columns, in order */
    assert_int_equal(plan.cols[0].role, BAC_SWEEP_ROW);
    bac_sweep_row r;
    row(&plan, 7, &r); /* N = 5, N_lambda 0.5 */
    bac_scene sc = bac_sweep_plan_scene(&plan, 7);
    assert_int_equal(sc.nrods, 5);
    assert_true(sc.nlambda == 0.5);
    bac_period p;
    bac_err err;
    assert_int_equal(bac_period_compute(&sc, NULL, &p, &err), BAC_OK);
    assert_true(r.v[col(&plan, "row")] == 7 && r.v[col(&plan, "nrods")] == 5);
    assert_memory_equal(&r.v[col(&plan, "U_swim")], &p.U_swim, sizeof(double));
    assert_memory_equal(&r.v[col(&plan, "eta")], &p.eta, sizeof(double));
    assert_memory_equal(&r.v[col(&plan, "blob_radius")], &p.layout.blob_radius, sizeof(double));
    assert_true(r.v[col(&plan, "samples")] == p.samples);
    assert_true(fabs(p.U_swim) > 1e-3); /* a swimming row, not a zero compared */
    assert_string_equal(r.quality, "preview");
    assert_string_equal(r.body, "colony");
    char line[LINE];
    bac_sweep_row_format(&plan, &r, line, sizeof line);
    assert_true(!strncmp(line, "7,5,4,0.84,0.5,", 15));
    assert_non_null(strstr(line, ",preview,colony\n"));
    bac_period_free(&p);
    bac_sweep_plan_free(&plan);
}

static void test_shards_make_the_whole(void **state)
{
    (void)state;
    bac_sweep_plan whole, half[2];
    plan_small(&whole, 1, 1);
    plan_small(&half[0], 1, 2);
    plan_small(&half[1], 2, 2);
    int seen = 0;
    for (long r = 0; r < whole.total; r++) {
        int k = (int)(r % 2);
        assert_true(bac_sweep_plan_mine(&half[k], r));
        assert_false(bac_sweep_plan_mine(&half[1 - k], r));
        bac_sweep_row a, b;
        row(&whole, r, &a);
        row(&half[k], r, &b);
        char la[LINE], lb[LINE];
        timeless(&whole, a, la);
        timeless(&half[k], b, lb);
        assert_string_equal(la, lb);
        seen++;
    }
    assert_int_equal(seen, 10);
    bac_sweep_plan_free(&whole);
    bac_sweep_plan_free(&half[0]);
    bac_sweep_plan_free(&half[1]);
}

/* Field i of every line of text cut out, in place. */
static void drop_field(char *text, int i)
{
    char *w = text;
    for (const char *r = text; *r;) {
        int f = 0;
        while (*r && *r != '\n') {
            if (*r == ',' && f++ == i - 1) { /* skip ",field" */
                r++;
                while (*r && *r != ',' && *r != '\n')
                    r++;
                continue;
            }
            *w++ = *r++;
        }
        if (*r == '\n')
            *w++ = *r++;
    }
    *w = '\0';
}

static int notes_seen;
static void count_note(void *ctx, const char *line)
{
    (void)ctx;
    print_message("note: %s\n", line);
    notes_seen++;
}

static void test_resume_half(void **state)
{
    (void)state;
    bac_sweep_plan plan;
    plan_small(&plan, 1, 1);
    char lines[10][LINE], whole[10 * LINE + 512], part[10 * LINE + 512];
    snprintf(whole, sizeof whole, "%s", plan.header);
    snprintf(part, sizeof part, "%s", plan.header);
    for (long r = 0; r < 10; r++) {
        bac_sweep_row x;
        row(&plan, r, &x);
        bac_sweep_row_format(&plan, &x, lines[r], LINE);
        strcat(whole, lines[r]);
        if (r < 5)
            strcat(part, lines[r]);
    }
    char bad[LINE]; /* row 7 with another aspect than the plan's */
    snprintf(bad, sizeof bad, "%s", lines[7]);
    memcpy(bad + 4, "5", 1); /* "7,5,4,..." -> "7,5,5,..." */
    strcat(part, bad);
    strcat(part, lines[2]);                 /* row 2 twice */
    strcat(part, "12,4,4,0.84,0,1\n");      /* no row of this sweep */
    strcat(part, "9,5,4,0.84,1,0.0");       /* a partial last line */
    unsigned char done[10] = {0};
    bac_sweep_kept kept;
    bac_err err;
    notes_seen = 0;
    assert_int_equal(
        bac_sweep_resume_check(&plan, part, strlen(part), done, count_note, NULL, &kept, &err),
        BAC_OK);
    assert_int_equal(kept.notes, 4);
    assert_int_equal(notes_seen, 4);
    assert_true(kept.changed);
    for (int r = 0; r < 10; r++)
        assert_int_equal(done[r], r < 5);
    /* the rows left, computed now and appended: the whole sweep's text but
     * for the wall times */
    char *text = realloc(kept.text, kept.len + 10 * LINE);
    assert_non_null(text);
    for (long r = 0; r < 10; r++)
        if (!done[r]) {
            bac_sweep_row x;
            char a[LINE];
            row(&plan, r, &x);
            bac_sweep_row_format(&plan, &x, a, LINE);
            strcat(text, a);
        }
    unsigned char again[10] = {0};
    bac_sweep_kept all;
    assert_int_equal(
        bac_sweep_resume_check(&plan, text, strlen(text), again, NULL, NULL, &all, &err),
        BAC_OK);
    assert_false(all.changed); /* every line the plan's: kept as it is */
    assert_int_equal(all.notes, 0);
    for (int r = 0; r < 10; r++)
        assert_int_equal(again[r], 1);
    int t = col(&plan, "wall_seconds");
    drop_field(all.text, t);
    drop_field(whole, t);
    assert_string_equal(all.text, whole);
    free(all.text);
    free(text);
    bac_sweep_plan_free(&plan);
}

static void test_refused(void **state)
{
    (void)state;
    bac_scene fixed;
    bac_scene_defaults(&fixed);
    bac_sweep_spec spec = {.ranges = {[BAC_SW_NLAMBDA] = "0:2:0"}};
    bac_sweep_plan plan;
    bac_err err;
    assert_int_equal(bac_sweep_plan_build(&spec, &fixed, &plan, &err), BAC_EINPUT);
    assert_string_equal(err.msg, "--nlambda: step must be > 0 in '0:2:0'");
    spec.ranges[BAC_SW_NLAMBDA] = NULL;
    spec.ranges[BAC_SW_GAP] = "1,2";
    assert_int_equal(bac_sweep_plan_build(&spec, &fixed, &plan, &err), BAC_EINPUT);
    assert_string_equal(err.msg, "--wall-gap: only with the wall (--wall)");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_row_is_its_period),
        cmocka_unit_test(test_shards_make_the_whole),
        cmocka_unit_test(test_resume_half),
        cmocka_unit_test(test_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
