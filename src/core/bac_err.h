/*
 * bac_err.h: error values with words, shared by every layer of bacillaria.
 *
 * Fallible calls return a bac_status and, when it is not BAC_OK, fill the
 * caller's bac_err with one line naming the layer and the offending value,
 * e.g. "scene: nrods must be >= 2, got 1" or
 * "lapack: dpotrf failed at column 412 (matrix not positive definite)".
 * Nothing in src/core or src/model prints: only src/cli (and later src/tui)
 * turns a bac_err into text for the user.
 *
 * The status says who is at fault, and the CLI maps it to the exit status:
 *   BAC_EINPUT  bad input (flag, scene file, output folder)   -> exit 2
 *   BAC_EIO     a file could not be read or written            -> exit 2
 *   BAC_ENUM    a numerical failure (factorisation, non-finite)-> exit 3
 *   BAC_ENOMEM  out of memory (also an address-space limit)    -> exit 4
 */
#ifndef BAC_ERR_H
#define BAC_ERR_H

#include <stdarg.h>

typedef enum {
    BAC_OK = 0,
    BAC_EINPUT = 1,
    BAC_EIO = 2,
    BAC_ENUM = 3,
    BAC_ENOMEM = 4
} bac_status;

#define BAC_ERR_LEN 512

typedef struct {
    char msg[BAC_ERR_LEN];
} bac_err;

/* Fill err (if not NULL) with a printf-style message and return status.
 * Lets a failing call read as: return bac_fail(err, BAC_EINPUT, "...", x); */
bac_status bac_fail(bac_err *err, bac_status status, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

#endif
