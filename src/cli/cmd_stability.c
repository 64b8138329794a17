/*
 * cmd_stability.c: `bacillaria bench --stability` (placeholder until the
 * stability study lands: says so and fails, never pretends).
 */
#include <stdio.h>

#include "cli/cli.h"

int bac_bench_stability(const char *out_dir)
{
    (void)out_dir;
    fprintf(stderr, "bacillaria bench: error: --stability is not built yet\n");
    return BAC_EXIT_INPUT;
}
