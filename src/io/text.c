/*
 * text.c: trim, split and open a regular file, see text.h.
 */
#include "io/text.h"

#include <ctype.h>
#include <errno.h>
#include <fcntl.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

char *bac_text_trim(char *s)
{
    while (isspace((unsigned char)*s))
        s++;
    size_t n = strlen(s);
    while (n > 0 && isspace((unsigned char)s[n - 1]))
        s[--n] = '\0';
    return s;
}

int bac_text_split(char *s, char sep, char **cells, int cap)
{
    int n = 0;
    for (char *p = s;;) {
        char *c = strchr(p, sep);
        if (n < cap)
            cells[n] = p;
        n++;
        if (!c)
            break;
        *c = '\0';
        p = c + 1;
    }
    for (int i = 0; i < n && i < cap; i++)
        cells[i] = bac_text_trim(cells[i]);
    return n;
}

bac_status bac_text_open_regular(const char *path, const char *what, bac_status cannot_open,
                                 FILE **out, bac_err *err)
{
    *out = NULL;
    int fd = open(path, O_RDONLY | O_NONBLOCK);
    if (fd < 0)
        return bac_fail(err, cannot_open, "%s: cannot read '%s': %s", what, path,
                        strerror(errno));
    struct stat sb;
    if (fstat(fd, &sb) != 0 || !S_ISREG(sb.st_mode)) {
        close(fd);
        return bac_fail(err, BAC_EINPUT, "%s: '%s' is not a regular file", what, path);
    }
    int fl = fcntl(fd, F_GETFL);
    if (fl >= 0)
        fcntl(fd, F_SETFL, fl & ~O_NONBLOCK);
    FILE *f = fdopen(fd, "rb");
    if (!f) {
        int e = errno;
        close(fd);
        return bac_fail(err, cannot_open, "%s: cannot read '%s': %s", what, path, strerror(e));
    }
    *out = f;
    return BAC_OK;
}
