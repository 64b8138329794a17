/*
 * main.c: bacillaria's entry point; dispatches to one file per subcommand,
 * found in one table (which also makes the usage's list of commands).
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cmd/cmd.h"
#include "core/blas_guard.h"

#ifdef BAC_MPI
#include <mpi.h>
#endif

#include "io/version.h"

/* Every subcommand, one row each: the usage lists them, dispatch finds them. */
static const struct {
    const char *name;
    int (*run)(int argc, char **argv);
    const char *about;
} commands[] = {
    {"run", bac_cmd_run, "one scene, one period: its summary and time series"},
    {"evolve", bac_cmd_evolve, "the scene integrated in time: poses, trajectory, periods"},
    {"figures", bac_cmd_figures, "the sweep figures (gnuplot, PNG and PDF)"},
    {"optimize", bac_cmd_optimize, "the N_lambda of the largest eta and of the largest |U_swim|"},
    {"sweep", bac_cmd_sweep, "one period for every combination of parameter ranges (CSV)"},
    {"gait", bac_cmd_gait, "search a family of sliding laws for a better gait (NLopt)"},
    {"render", bac_cmd_render, "frames of the colony, its flow and streamlines (PNG)"},
    {"movie", bac_cmd_movie, "the same as an H.264 movie (ffmpeg)"},
    {"calibrate", bac_cmd_calibrate, "blob layouts that behave like the cylinder, and their errors"},
    {"bench", bac_cmd_bench, "timings and rates of the solver (blobs, unknowns, GFLOP/s)"},
    {"tui", bac_cmd_tui, "the terminal explorer: watch it swim, change the scene live"},
};
enum { NCOMMANDS = sizeof commands / sizeof commands[0] };

static void usage(FILE *f)
{
    fprintf(f, "usage: bacillaria COMMAND [flags]\n"
               "\n"
               "Swimming by sliding: a Bacillaria colony (a chain of rods gliding past\n"
               "their neighbours) in Stokes flow, with the rigid multiblob method.\n"
               "\n"
               "commands:\n");
    for (int i = 0; i < NCOMMANDS; i++)
        fprintf(f, "  %-10s %s\n", commands[i].name, commands[i].about);
    fprintf(f, "\n"
               "  bacillaria COMMAND --help   flags of a command\n"
               "  bacillaria --version\n");
}

static int dispatch(int argc, char **argv);

/* With the MPI build (make MPI=1) every rank runs the same command; only
 * rank 0 speaks (the sweep spreads its rows over the others). */
/* Everything printed must have reached standard output: a write error
 * (a full disk, /dev/full) found at the final flush or close is an error
 * with its reason, not a silent exit 0. */
static int close_stdout(int argc, char **argv, int status)
{
    errno = 0;
    int bad = fflush(stdout) != 0 || ferror(stdout);
    int e = errno;
    if (fclose(stdout) != 0 && !bad) {
        bad = 1;
        e = errno;
    }
    if (!bad)
        return status;
    fprintf(stderr, "bacillaria%s%s: error: cannot write standard output: %s\n",
            argc > 1 ? " " : "", argc > 1 ? argv[1] : "", strerror(e ? e : EIO));
    return status ? status : BAC_EXIT_INPUT;
}

/* Under an address-space limit OpenBLAS's worker threads, started as the
 * library loads, take a work buffer each whenever their thread runs: they
 * can fail to map it and then retry forever (the exit waits for them), and
 * the guard must count a buffer for each (docs/hacking.md, "Memory"). So
 * when this process may map less than BAC_BLAS_RERUN_BUFFERS buffers more
 * (1.07 GB; a period that would use OpenBLAS's threads, over 8000
 * unknowns, needs more than that for its matrix alone) and
 * OPENBLAS_NUM_THREADS is not set, it runs again with OpenBLAS on one
 * thread, which starts no worker; the samples still run in parallel on
 * OpenMP's threads, and bac_blas_set_threads starts a worker later only
 * where it fits. */
#define BAC_BLAS_RERUN_BUFFERS 8.0
static void tight_memory_rerun(char **argv)
{
    if (getenv("OPENBLAS_NUM_THREADS"))
        return;
    double room = bac_address_room();
    if (room < 0 || room > BAC_BLAS_RERUN_BUFFERS * BAC_BLAS_BUFFER_BYTES)
        return;
    if (setenv("OPENBLAS_NUM_THREADS", "1", 1) == 0)
        execv("/proc/self/exe", argv);
    /* no exec: on as we are */
}

int main(int argc, char **argv)
{
    tight_memory_rerun(argv);
#ifdef BAC_MPI
    MPI_Init(&argc, &argv);
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    if (rank > 0) {
        if (!freopen("/dev/null", "w", stdout) || !freopen("/dev/null", "w", stderr))
            return 2;
    }
    int st = close_stdout(argc, argv, dispatch(argc, argv));
    MPI_Finalize();
    return st;
#else
    return close_stdout(argc, argv, dispatch(argc, argv));
#endif
}

static int dispatch(int argc, char **argv)
{
    if (argc < 2) {
        usage(stderr);
        return BAC_EXIT_INPUT;
    }
    const char *cmd = argv[1];
    if (!strcmp(cmd, "--help") || !strcmp(cmd, "-h") || !strcmp(cmd, "help")) {
        usage(stdout);
        return BAC_EXIT_OK;
    }
    if (!strcmp(cmd, "--version")) {
        printf("bacillaria %s (commit %s)\n", BAC_VERSION, BAC_GIT);
        return BAC_EXIT_OK;
    }
    for (int i = 0; i < NCOMMANDS; i++)
        if (!strcmp(cmd, commands[i].name))
            return commands[i].run(argc - 1, argv + 1);
    fprintf(stderr, "bacillaria: error: unknown command '%s' (see bacillaria --help)\n", cmd);
    return BAC_EXIT_INPUT;
}
