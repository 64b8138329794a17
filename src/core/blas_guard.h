/*
 * blas_guard.h: OpenBLAS within the address space this process may use
 * (docs/hacking.md, "Memory").
 *
 * OpenBLAS gives every thread inside a BLAS or LAPACK call a work buffer
 * from a pool, and each of its own worker threads holds one for its life.
 * When the pool is short it maps a new buffer (BAC_BLAS_BUFFER_BYTES), and
 * when that map fails (ulimit -v, ulimit -d) OpenBLAS 0.3.21 retries it
 * forever: the program hangs. So every call into OpenBLAS is bracketed by
 * bac_blas_enter and bac_blas_leave. Enter counts the threads inside and
 * grows the pool ahead of them, one buffer at a time under a lock, each
 * after checking that the address space can take it, and returns
 * BAC_ENOMEM when it cannot; the pool never shrinks, so a thread inside
 * never makes OpenBLAS map. OpenBLAS's own worker threads hold a buffer
 * each, taken when OpenBLAS's thread schedules it (before main, or from
 * the grown pool): the pool counts one for each worker too.
 *
 * bac_address_room tells how much more this process may map, for a plan
 * that wants to fit (fewer threads) before it has to fail.
 */
#ifndef BAC_BLAS_GUARD_H
#define BAC_BLAS_GUARD_H

#include "core/bac_err.h"

/* One OpenBLAS work buffer (measured on 0.3.21: each new one grows the
 * address space by 128 MiB and a page). */
#define BAC_BLAS_BUFFER_BYTES (128.0 * 1048576.0 + 8192.0)

/* Before a call into OpenBLAS from this thread: BAC_OK, or BAC_ENOMEM (err
 * says how much was wanted and what is left) and the call must not be made.
 * After BAC_OK, bac_blas_leave once the call returns. */
bac_status bac_blas_enter(bac_err *err);
void bac_blas_leave(void);

/* Grow the pool now for `callers` threads inside at once (before a
 * parallel region, so that its threads need not wait for each other to
 * grow it): BAC_OK or BAC_ENOMEM. */
bac_status bac_blas_reserve(int callers, bac_err *err);

/* What `callers` threads inside OpenBLAS at once, with OpenBLAS allowed
 * `blas_threads` of its own, would add to the pool's buffers, in bytes
 * (0 when the pool holds them already). */
double bac_blas_growth_bytes(int callers, int blas_threads);

/* How many bytes more this process may map (the least of ulimit -v and
 * ulimit -d less what is mapped); a negative value: no limit. */
double bac_address_room(void);

/* OpenBLAS's own threads; set counts them for the pool. */
void bac_blas_set_threads(int threads);
int bac_blas_get_threads(void);

#endif
