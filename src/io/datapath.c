/*
 * datapath.c: where the program's data (assets/, shaders/) are, for every
 * front end (the CLI, the explorer). See datapath.h.
 */
#include "io/datapath.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int bac_data_find(const char *rel, char *path, size_t n)
{
    struct stat sb;
    const char *env = getenv("BAC_DATA");
    if (env && *env) {
        snprintf(path, n, "%s/%s", env, rel);
        if (!stat(path, &sb))
            return 1;
    }
    snprintf(path, n, "%s", rel);
    if (!stat(path, &sb))
        return 1;
    char exe[PATH_MAX];
    ssize_t k = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (k > 0) {
        exe[k] = '\0';
        char *slash = strrchr(exe, '/');
        if (slash) {
            *slash = '\0';
            /* the source tree of build/bacillaria, then the install
             * prefix's share folder of PREFIX/bin/bacillaria */
            const char *up[2] = {"..", "../share/bacillaria"};
            for (int i = 0; i < 2; i++) {
                int w = snprintf(path, n, "%s/%s/%s", exe, up[i], rel);
                if (w > 0 && (size_t)w < n && !stat(path, &sb))
                    return 1;
            }
        }
    }
    return 0;
}
