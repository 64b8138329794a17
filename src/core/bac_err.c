/*
 * bac_err.c: the one helper behind "errors are values, with words".
 *
 * bac_fail() formats a message into the caller's bac_err (truncated to
 * BAC_ERR_LEN - 1 bytes, always NUL-terminated) and hands the status back,
 * so a failing call reads as one line:
 *     return bac_fail(err, BAC_EINPUT, "nrods must be >= 2, got %d", n);
 * It does not print, log or allocate. err may be NULL (the caller only wants
 * the status).
 */
#include <stdio.h>

#include "core/bac_err.h"

bac_status bac_fail(bac_err *err, bac_status status, const char *fmt, ...)
{
    if (err != NULL) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err->msg, sizeof err->msg, fmt, ap);
        va_end(ap);
    }
    return status;
}
