/*
 * text.c: trim and split, see text.h.
 */
#include "io/text.h"

#include <ctype.h>
#include <string.h>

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
