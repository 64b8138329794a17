/*
 * test_util.h: tolerance assertions shared by the cmocka test programs.
 * Include after <cmocka.h>. Each prints both values and the tolerance.
 */
#ifndef BAC_TEST_UTIL_H
#define BAC_TEST_UTIL_H

#include <math.h>

/* |got - want| / |want| <= tol */
#define ASSERT_REL(got, want, tol)                                                   \
    do {                                                                             \
        double g_ = (got), w_ = (want);                                              \
        double e_ = fabs(g_ - w_) / fmax(fabs(w_), 1e-300);                          \
        if (!(e_ <= (tol))) {                                                        \
            print_error("%s = %.15g, want %.15g: rel err %.3g > %.3g\n", #got, g_, w_, \
                        e_, (double)(tol));                                          \
            fail();                                                                  \
        }                                                                            \
    } while (0)

/* |got - want| <= tol */
#define ASSERT_ABS(got, want, tol)                                                  \
    do {                                                                            \
        double g_ = (got), w_ = (want);                                             \
        if (!(fabs(g_ - w_) <= (tol))) {                                            \
            print_error("%s = %.15g, want %.15g (tol %.3g)\n", #got, g_, w_,        \
                        (double)(tol));                                             \
            fail();                                                                 \
        }                                                                           \
    } while (0)

#endif
