/*
 * lib_consumer.c: a C program that knows bacillaria only as an installed
 * library (make install; pkg-config --cflags --libs --static bacillaria),
 * computing a period and one instant without the CLI. Built by the
 * Makefile as build/tests/test_library.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <math.h>
#include <stdlib.h>

#include <bacillaria.h>

static void test_period_through_library(void **state)
{
    (void)state;
    bac_scene sc;
    bac_scene_defaults(&sc);
    sc.nrods = 5;
    bac_rods_of(&sc)->aspect = 4.0;
    sc.samples = 16;
    bac_period p;
    bac_err err;
    assert_int_equal(bac_period_compute(&sc, NULL, &p, &err), BAC_OK);
    assert_int_equal(p.samples, 16);
    assert_true(isfinite(p.U_swim) && p.U_swim != 0.0);
    assert_true(p.eta > 0.0 && p.eta < 1.0);
    bac_period_free(&p);
}

static void test_instant_through_library(void **state)
{
    (void)state;
    /* Two blobs pushed apart along x: a force-free pair does not translate. */
    double pos[6] = {-1, 0, 0, 1, 0, 0}, w[6] = {-1, 0, 0, 1, 0, 0};
    bac_err err;
    bac_solver *s = bac_solver_new(2, 0.3, 1.0, &err);
    assert_non_null(s);
    bac_rigid r;
    assert_int_equal(bac_solver_solve(s, 2, pos, w, &r, &err), BAC_OK);
    assert_true(fabs(r.U[0]) < 1e-14 && fabs(r.U[2]) < 1e-14);
    assert_true(r.power > 0.0);
    bac_solver_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_period_through_library),
        cmocka_unit_test(test_instant_through_library),
    };
    return cmocka_run_group_tests_name("library", tests, NULL, NULL);
}
