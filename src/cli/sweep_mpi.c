/*
 * sweep_mpi.c: a sweep's rows spread over MPI ranks (the build with make
 * MPI=1, -DBAC_MPI; src/cli/sweep.h). Rank 0 owns the files: it hands the
 * missing rows of its shard to whichever worker asks, biggest first (cost
 * ~ (nrods aspect)^3, the dense solve), and appends each line a worker
 * sends back exactly as the serial driver would; the CSV is the serial
 * one, row for row, in another order. A worker computes the rows it is
 * given (src/study/sweep.h) and stops when told. Without BAC_MPI there is one
 * rank and the functions here have nothing to do.
 */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#ifdef BAC_MPI
#include <mpi.h>
#endif

#include "cli/cli.h"
#include "cli/sweep.h"
#include "core/bac_clock.h"

#ifdef BAC_MPI
enum { TAG_REQ = 11, TAG_TASK = 12 };

int bac_sweep_mpi_size(int *rank)
{
    int on = 0, size = 1;
    *rank = 0;
    MPI_Initialized(&on);
    if (on) {
        MPI_Comm_rank(MPI_COMM_WORLD, rank);
        MPI_Comm_size(MPI_COMM_WORLD, &size);
    }
    return size;
}

/* Ask rank 0 for a row, compute it, send the line back with the next
 * request ("!" and a message on failure); stop on row -1. */
int bac_sweep_mpi_worker(const bac_sweep_plan *plan, const char *dir)
{
    char buf[1024] = "";
    int n = 1;
    for (;;) {
        MPI_Send(buf, n, MPI_CHAR, 0, TAG_REQ, MPI_COMM_WORLD);
        long task;
        MPI_Recv(&task, 1, MPI_LONG, 0, TAG_TASK, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        if (task < 0)
            return BAC_EXIT_OK;
        int len = 0;
        char msg[900];
        if (bac_sweep_row_line(plan, dir, task, buf, sizeof buf, &len, msg, sizeof msg)) {
            snprintf(buf, sizeof buf, "!%s", msg);
            len = (int)strlen(buf);
        }
        n = len + 1;
    }
}

void bac_sweep_mpi_stop_all(int workers)
{
    for (int i = 0; i < workers; i++) {
        char buf[1024];
        MPI_Status ms;
        MPI_Recv(buf, sizeof buf, MPI_CHAR, MPI_ANY_SOURCE, TAG_REQ, MPI_COMM_WORLD, &ms);
        long stop = -1;
        MPI_Send(&stop, 1, MPI_LONG, ms.MPI_SOURCE, TAG_TASK, MPI_COMM_WORLD);
    }
}

/* Bigger configurations first: cost ~ (nrods aspect)^3, the dense solve. */
static const double *cost_key;
static int by_cost(const void *a, const void *b)
{
    long ra = *(const long *)a, rb = *(const long *)b;
    double ca = cost_key[ra], cb = cost_key[rb];
    return ca < cb ? 1 : ca > cb ? -1 : (ra > rb) - (ra < rb);
}

/* The missing rows of this shard, biggest first, into pend; how many. */
static long pending_rows(const bac_sweep_plan *plan, const unsigned char *done, long *pend,
                         double *cost)
{
    long npend = 0;
    for (long row = 0; row < plan->total; row++) {
        bac_scene sc = bac_sweep_plan_scene(plan, row); /* its (nrods, aspect) */
        cost[row] = pow(sc.nrods * bac_rods_of(&sc)->aspect, 3.0);
        if (!done[row] && bac_sweep_plan_mine(plan, row))
            pend[npend++] = row;
    }
    cost_key = cost;
    qsort(pend, (size_t)npend, sizeof *pend, by_cost);
    return npend;
}

/* Rows to whoever asks, the lines they send appended, until every worker
 * is stopped; the exit status. */
static int serve(const char *cmd, const long *pend, long npend, bac_sweep_csv *csv, int workers)
{
    long next = 0;
    int active = workers, failed = 0, status = BAC_EXIT_OK;
    while (active > 0) {
        MPI_Status ms;
        int flag = 0;
        MPI_Iprobe(MPI_ANY_SOURCE, TAG_REQ, MPI_COMM_WORLD, &flag, &ms);
        if (!flag) {
            struct timespec ts = {0, 1000000}; /* no busy wait: leave the core */
            nanosleep(&ts, NULL);
            continue;
        }
        char buf[1024], msg[PATH_MAX + 128];
        int n = 0;
        MPI_Recv(buf, sizeof buf, MPI_CHAR, ms.MPI_SOURCE, TAG_REQ, MPI_COMM_WORLD, &ms);
        MPI_Get_count(&ms, MPI_CHAR, &n);
        if (n > 1 && buf[0] == '!') {
            if (!failed)
                status = bac_cli_error(cmd, BAC_ENUM, buf + 1);
            failed = 1;
        } else if (n > 1 && bac_sweep_row_append(csv, buf, (int)strlen(buf), msg, sizeof msg)) {
            if (!failed)
                status = bac_cli_error(cmd, BAC_EIO, msg);
            failed = 1;
        }
        long task = (!failed && next < npend) ? pend[next++] : -1;
        MPI_Send(&task, 1, MPI_LONG, ms.MPI_SOURCE, TAG_TASK, MPI_COMM_WORLD);
        if (task < 0)
            active--;
    }
    return status;
}

int bac_sweep_mpi_master(const char *cmd, const bac_sweep_plan *plan, const unsigned char *done,
                         bac_sweep_csv *csv, int workers)
{
    long *pend = malloc((size_t)plan->total * sizeof *pend);
    double *cost = malloc((size_t)plan->total * sizeof *cost);
    if (!pend || !cost) {
        free(pend);
        free(cost);
        bac_sweep_mpi_stop_all(workers);
        return bac_cli_error(cmd, BAC_ENOMEM, "out of memory");
    }
    long npend = pending_rows(plan, done, pend, cost);
    int status = serve(cmd, pend, npend, csv, workers);
    free(pend);
    free(cost);
    bac_sweep_csv_end(csv);
    if (!status)
        printf("wrote %s: %ld rows (%d computed now by %d ranks, %.1f s)\n", csv->path,
               csv->mine, csv->ndone - csv->first, workers, bac_clock_seconds() - csv->t0);
    return status;
}

#else /* one rank */

int bac_sweep_mpi_size(int *rank)
{
    *rank = 0;
    return 1;
}

int bac_sweep_mpi_worker(const bac_sweep_plan *plan, const char *dir)
{
    (void)plan, (void)dir;
    return BAC_EXIT_OK;
}

int bac_sweep_mpi_master(const char *cmd, const bac_sweep_plan *plan, const unsigned char *done,
                         bac_sweep_csv *csv, int workers)
{
    (void)cmd, (void)plan, (void)done, (void)csv, (void)workers;
    return BAC_EXIT_OK;
}

void bac_sweep_mpi_stop_all(int workers) { (void)workers; }

#endif
