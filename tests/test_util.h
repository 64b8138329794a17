/*
 * test_util.h: tolerance assertions shared by the cmocka test programs.
 * Include after <cmocka.h>. Each prints both values and the tolerance.
 * And test_slurp, a file read whole.
 */
#ifndef BAC_TEST_UTIL_H
#define BAC_TEST_UTIL_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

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

/* The whole of a file as a string (malloc'd, the caller frees), or NULL
 * when it cannot be read. */
static inline char *test_slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *s = n >= 0 ? malloc((size_t)n + 1) : NULL;
    if (s && fread(s, 1, (size_t)n, f) != (size_t)n) {
        free(s);
        s = NULL;
    }
    if (s)
        s[n] = '\0';
    fclose(f);
    return s;
}

#endif
