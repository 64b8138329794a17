/*
 * blas_guard.c: OpenBLAS's work buffers grown ahead of its callers, within
 * the address space this process may use (blas_guard.h).
 *
 * Why by hand: OpenBLAS has no call to size its pool or to fail instead of
 * retrying, so the pool is grown through its own exported allocator
 * (blas_memory_alloc, blas_memory_free): buffers are taken until the pool
 * holds as many as wanted, then all given back. A buffer is new when its
 * address was never seen; before each take the address space is probed
 * for one more buffer (an mmap of that size, never touched, unmapped at
 * once), so OpenBLAS's own map cannot fail. The pool is grown only while no
 * thread is inside OpenBLAS (a thread inside may take a buffer at any
 * moment, and while the grower holds the free ones it would have to map);
 * a thread that would need more waits for the ones inside to leave.
 */
#define _GNU_SOURCE
#include "core/blas_guard.h"

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/resource.h>

extern void *blas_memory_alloc(int procpos);
extern void blas_memory_free(void *buffer);
extern void openblas_set_num_threads(int threads);
extern int openblas_get_num_threads(void);

/* OpenBLAS keeps at most 2 x its build's NUM_THREADS buffers (128 on
 * Debian); past that it aborts, so the pool is never grown past this. */
#define POOL_MAX 96

static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
static pthread_cond_t idle = PTHREAD_COND_INITIALIZER;
static void *seen[POOL_MAX]; /* the pool's buffers, as taken when free */
static int nseen;
static int inside;      /* threads between enter and leave */
static int peak;        /* the most threads that wanted to be inside at once */
static int blas_most;   /* the most threads OpenBLAS has been allowed */

/* OpenBLAS's worker threads, one fewer than the threads it may use, each
 * holding a buffer of the pool for its life. When a worker takes it is
 * not ours to know: it may have mapped its own before the first call, or
 * take one of the free ones the pool was grown with (measured: a worker
 * that took a grown buffer left a caller to map, under a limit a hang).
 * So the pool counts a buffer for every worker as well as one for every
 * caller. */
static int workers(int blas_threads)
{
    if (blas_most == 0)
        blas_most = openblas_get_num_threads();
    int most = blas_threads > blas_most ? blas_threads : blas_most;
    return most > 1 ? most - 1 : 0;
}

/* A field of /proc/self/status in bytes, or -1. */
static double status_bytes(const char *key)
{
    FILE *f = fopen("/proc/self/status", "r");
    if (!f)
        return -1.0;
    char line[256];
    size_t n = strlen(key);
    double v = -1.0;
    while (fgets(line, sizeof line, f))
        if (strncmp(line, key, n) == 0 && line[n] == ':') {
            v = 1024.0 * strtod(line + n + 1, NULL);
            break;
        }
    fclose(f);
    return v;
}

double bac_address_room(void)
{
    double room = -1.0;
    struct rlimit rl;
    if (getrlimit(RLIMIT_AS, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY) {
        double used = status_bytes("VmSize");
        double r = (double)rl.rlim_cur - (used > 0 ? used : 0);
        room = r > 0 ? r : 0;
    }
    if (getrlimit(RLIMIT_DATA, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY) {
        double used = status_bytes("VmData");
        double r = (double)rl.rlim_cur - (used > 0 ? used : 0);
        if (r < 0)
            r = 0;
        if (room < 0 || r < room)
            room = r;
    }
    return room;
}

/* Could this process map n more bytes now? */
static int can_map(double n)
{
    void *p = mmap(NULL, (size_t)n, PROT_READ | PROT_WRITE,
                   MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (p == MAP_FAILED)
        return 0;
    munmap(p, (size_t)n);
    return 1;
}

/* Grow the pool to `want` buffers; called with the lock held and nobody
 * inside OpenBLAS. */
static bac_status grow(int want, bac_err *err)
{
    if (want > POOL_MAX)
        want = POOL_MAX;
    void *held[POOL_MAX];
    int nheld = 0;
    bac_status st = BAC_OK;
    while (nseen < want && nheld < POOL_MAX) {
        /* room for this buffer and for a worker that maps its own now
         * (every free one is held here) */
        if (!can_map((1 + workers(0)) * BAC_BLAS_BUFFER_BYTES)) {
            double room = bac_address_room();
            st = bac_fail(err, BAC_ENOMEM,
                          "blas: OpenBLAS needs a work buffer of %.0f MB for each of %d threads "
                          "at once and has %d; this process may map %s%.0f MB more (ulimit -v, "
                          "ulimit -d)",
                          BAC_BLAS_BUFFER_BYTES / 1e6, want, nseen, room < 0 ? "no " : "",
                          room < 0 ? 0.0 : room / 1e6);
            break;
        }
        void *b = blas_memory_alloc(1);
        held[nheld++] = b;
        int known = 0;
        for (int i = 0; i < nseen; i++)
            known |= seen[i] == b;
        if (!known)
            seen[nseen++] = b;
    }
    for (int i = 0; i < nheld; i++)
        blas_memory_free(held[i]);
    return st;
}

/* Make room for `callers` threads inside at once, waiting for the pool to
 * be idle if it must grow; called with the lock held. */
static bac_status make_room(int callers, bac_err *err)
{
    if (callers > peak)
        peak = callers;
    while (peak + workers(0) > nseen && inside > 0)
        pthread_cond_wait(&idle, &lock);
    bac_status st = BAC_OK;
    if (peak + workers(0) > nseen && (st = grow(peak + workers(0), err)))
        peak = nseen - workers(0) > 1 ? nseen - workers(0) : 1; /* what fits */
    return st;
}

bac_status bac_blas_enter(bac_err *err)
{
    pthread_mutex_lock(&lock);
    bac_status st = make_room(inside + 1, err);
    if (st == BAC_OK)
        inside++;
    pthread_mutex_unlock(&lock);
    return st;
}

bac_status bac_blas_reserve(int callers, bac_err *err)
{
    pthread_mutex_lock(&lock);
    bac_status st = make_room(callers, err);
    pthread_mutex_unlock(&lock);
    return st;
}

void bac_blas_leave(void)
{
    pthread_mutex_lock(&lock);
    if (--inside == 0)
        pthread_cond_broadcast(&idle);
    pthread_mutex_unlock(&lock);
}

double bac_blas_growth_bytes(int callers, int blas_threads)
{
    pthread_mutex_lock(&lock);
    int want = callers + workers(blas_threads) - nseen;
    pthread_mutex_unlock(&lock);
    return want > 0 ? want * BAC_BLAS_BUFFER_BYTES : 0.0;
}

void bac_blas_set_threads(int threads)
{
    pthread_mutex_lock(&lock);
    workers(threads);
    /* a worker started now takes a buffer at once, and a stack: no more
     * workers than the address space holds (a hang otherwise) */
    while (threads > blas_most &&
           !can_map((threads - blas_most) * (BAC_BLAS_BUFFER_BYTES + 8388608.0)))
        threads--;
    if (threads > blas_most)
        blas_most = threads;
    pthread_mutex_unlock(&lock);
    openblas_set_num_threads(threads);
}

int bac_blas_get_threads(void) { return openblas_get_num_threads(); }
