/*
 * mp4_check.c: the structural check of an MP4's top-level boxes, see
 * mp4_check.h.
 */
#include "io/mp4_check.h"

#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

static uint64_t be(const unsigned char *b, int n)
{
    uint64_t v = 0;
    for (int i = 0; i < n; i++)
        v = v << 8 | b[i];
    return v;
}

int bac_mp4_whole(const char *path, char *msg, size_t cap)
{
    struct stat sb;
    if (stat(path, &sb) != 0) {
        snprintf(msg, cap, "cannot read '%s': %s", path, strerror(errno));
        return 0;
    }
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(msg, cap, "cannot read '%s': %s", path, strerror(errno));
        return 0;
    }
    const uint64_t size = (uint64_t)sb.st_size;
    uint64_t at = 0, mdat = 0;
    int boxes = 0, moov = 0, ok = 1;
    msg[0] = '\0';
    while (ok && at < size) {
        unsigned char h[16];
        if (size - at < 8 || fseeko(f, (off_t)at, SEEK_SET) != 0 || fread(h, 1, 8, f) != 8) {
            snprintf(msg, cap, "a box header cut off at byte %llu of %llu",
                     (unsigned long long)at, (unsigned long long)size);
            ok = 0;
            break;
        }
        uint64_t len = be(h, 4), head = 8;
        char type[5] = {(char)h[4], (char)h[5], (char)h[6], (char)h[7], 0};
        if (len == 1) {
            if (size - at < 16 || fread(h + 8, 1, 8, f) != 8) {
                snprintf(msg, cap, "box '%s' cut off at byte %llu", type,
                         (unsigned long long)at);
                ok = 0;
                break;
            }
            len = be(h + 8, 8);
            head = 16;
        } else if (len == 0) {
            len = size - at; /* to the end of the file */
        }
        if (boxes == 0 && strcmp(type, "ftyp") != 0) {
            snprintf(msg, cap, "not an MP4 (it does not start with an 'ftyp' box)");
            ok = 0;
            break;
        }
        if (len < head || len > size - at) {
            snprintf(msg, cap, "box '%s' at byte %llu claims %llu bytes, %llu are left "
                     "(the file is cut off)",
                     type, (unsigned long long)at, (unsigned long long)len,
                     (unsigned long long)(size - at));
            ok = 0;
            break;
        }
        moov |= strcmp(type, "moov") == 0;
        if (strcmp(type, "mdat") == 0)
            mdat += len - head;
        boxes++;
        at += len;
    }
    fclose(f);
    if (ok && size == 0) {
        snprintf(msg, cap, "empty file");
        ok = 0;
    }
    if (ok && !moov) {
        snprintf(msg, cap, "no index ('moov' box): the writer did not finish");
        ok = 0;
    }
    if (ok && mdat == 0) {
        snprintf(msg, cap, "no frames (an empty or missing 'mdat' box)");
        ok = 0;
    }
    return ok;
}
