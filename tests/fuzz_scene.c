/*
 * fuzz_scene.c: libFuzzer target for the scene-file reader and the strict
 * number parsers (src/io/scene_file.c, src/model/scene.c).
 *
 * Each input is copied and NUL-terminated (libFuzzer's data is not), then
 * read as a scene file onto the defaults (and as a file of at most 4
 * bodies), given to bac_parse_double and
 * bac_parse_int, and set as the value of every parameter. A parsed scene is
 * also checked with bac_scene_layout. Beyond the sanitizers, it checks the
 * error contract: a failing call returns a known status and leaves a
 * non-empty message free of control bytes; after a successful read only the
 * blob layout rule may still refuse the scene.
 *
 * Build (from the repository root):
 *   clang -g -O1 -fsanitize=fuzzer,address,undefined -Isrc \
 *     tests/fuzz_scene.c src/model/scene.c src/io/scene_file.c \
 *     src/core/bac_err.c \
 *     $(pkg-config --cflags --libs inih) -lm -o fuzz
 *   ./fuzz -max_total_time=60 tests/fuzz_corpus
 * Not part of "make test".
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "core/bac_err.h"
#include "io/scene_file.h"
#include "model/scene.h"

/* An error must come with words: non-empty, one line, terminated. */
static void check_err(bac_status st, const bac_err *err)
{
    if (st == BAC_OK)
        return;
    if (st != BAC_EINPUT && st != BAC_EIO && st != BAC_ENUM &&
        st != BAC_ENOMEM)
        abort();
    if (memchr(err->msg, '\0', sizeof err->msg) == NULL)
        abort();
    if (err->msg[0] == '\0')
        abort();
    for (const char *c = err->msg; *c != '\0'; c++)
        if ((unsigned char)*c < 0x20 || *c == 0x7f)
            abort(); /* control bytes in the input must come out escaped */
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = malloc(size + 1);
    if (text == NULL)
        return 0;
    memcpy(text, data, size);
    text[size] = '\0';

    bac_err err;
    bac_scene scene;
    bac_scene_defaults(&scene);
    err.msg[0] = '\0';
    bac_status st = bac_scene_read_string(text, "fuzz.ini", &scene, &err);
    check_err(st, &err);
    if (st == BAC_OK) {
        /* Every value came through bac_scene_set, so only the
         * cross-parameter layout rule may still refuse the scene. */
        bac_layout layout;
        err.msg[0] = '\0';
        st = bac_scene_layout(&scene, &layout, &err);
        check_err(st, &err);
        if (st != BAC_OK && strncmp(err.msg, "blob layout:", 12) != 0)
            abort();
    }
    bac_scene_clear(&scene); /* sliding data a [sliding] section read are the scene's */

    /* The same text as bodies (at most 4): on success every body's scene
     * owns its data; on failure no bodies. */
    bac_scene_bodies bodies;
    bac_scene_defaults(&scene);
    err.msg[0] = '\0';
    st = bac_scene_read_bodies_string(text, "fuzz.ini", 4, &scene, &bodies, &err);
    check_err(st, &err);
    if ((st != BAC_OK && bodies.n != 0) || bodies.n > 4)
        abort();
    bac_scene_bodies_clear(&bodies);
    bac_scene_clear(&scene);

    double d;
    int i;
    err.msg[0] = '\0';
    check_err(bac_parse_double(text, "value", &d, &err), &err);
    err.msg[0] = '\0';
    check_err(bac_parse_int(text, "value", &i, &err), &err);

    size_t n;
    const bac_param *params = bac_params(&n);
    for (size_t k = 0; k < n; k++) {
        bac_scene_defaults(&scene);
        err.msg[0] = '\0';
        check_err(bac_scene_set(&scene, &params[k], text, &err), &err);
    }
    (void)bac_param_find(text);

    free(text);
    return 0;
}
