/*
 * load.c: finding and loading bacillaria-render.so (see load.h).
 */
#include "render/load.h"

#include <dlfcn.h>
#include <limits.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static pthread_once_t once = PTHREAD_ONCE_INIT;
static const bac_render_api *loaded;
static char why[BAC_ERR_LEN];

/* Append "PATH (reason)" to the list of what was tried. */
static void tried(char *list, size_t cap, const char *path, const char *reason)
{
    size_t n = strlen(list);
    if (n < cap)
        snprintf(list + n, cap - n, "%s%s (%s)", n ? ", " : "", path, reason);
}

/* 1 and the table if path is a module of this build; else 0 and why in list. */
static int try_path(const char *path, char *list, size_t cap)
{
    struct stat sb;
    if (stat(path, &sb)) {
        tried(list, cap, path, "not found");
        return 0;
    }
    void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        const char *e = dlerror();
        tried(list, cap, path, e ? e : "dlopen failed");
        return 0;
    }
    const bac_render_api *(*get)(void) = (const bac_render_api *(*)(void))dlsym(
        h, BAC_RENDER_MODULE_SYMBOL);
    const bac_render_api *api = get ? get() : NULL;
    if (!api || api->version != BAC_RENDER_API_VERSION || api->size != sizeof *api) {
        tried(list, cap, path, get ? "a module of another build" : "no " BAC_RENDER_MODULE_SYMBOL);
        dlclose(h);
        return 0;
    }
    loaded = api; /* never unloaded: Mesa keeps state for the process */
    return 1;
}

static void load_once(void)
{
    char list[BAC_ERR_LEN] = "";
    const char *env = getenv("BAC_RENDER_MODULE");
    if (env && *env) {
        if (!try_path(env, list, sizeof list))
            snprintf(why, sizeof why,
                     "renderer module " BAC_RENDER_MODULE_FILE
                     " not loaded: tried BAC_RENDER_MODULE=%s",
                     list);
        return;
    }
    char exe[PATH_MAX], path[PATH_MAX + 64];
    ssize_t k = readlink("/proc/self/exe", exe, sizeof exe - 1);
    char *slash = k > 0 ? (exe[k] = '\0', strrchr(exe, '/')) : NULL;
    if (slash) {
        *slash = '\0';
        /* the build tree's build/bacillaria, then PREFIX/bin/bacillaria's
         * PREFIX/lib/bacillaria */
        const char *where[2] = {"", "/../lib/bacillaria"};
        for (int i = 0; i < 2; i++) {
            snprintf(path, sizeof path, "%s%s/" BAC_RENDER_MODULE_FILE, exe, where[i]);
            if (try_path(path, list, sizeof list))
                return;
        }
    } else {
        tried(list, sizeof list, "/proc/self/exe", "cannot read the program's folder");
    }
    snprintf(why, sizeof why,
             "renderer module " BAC_RENDER_MODULE_FILE " not loaded: tried %s; set "
             "BAC_RENDER_MODULE to its path",
             list);
}

const bac_render_api *bac_render_load(bac_err *err)
{
    pthread_once(&once, load_once);
    if (!loaded)
        bac_fail(err, BAC_EINPUT, "%s", why);
    return loaded;
}
