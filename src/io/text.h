/*
 * text.h: the two string helpers the readers of small text formats share
 * (sliding data, tracks, --units): trim blanks in place, split at a
 * separator in place. Nothing allocates.
 */
#ifndef BAC_TEXT_H
#define BAC_TEXT_H

/* s without its leading and trailing white space (isspace), in place. */
char *bac_text_trim(char *s);

/* Split s at every sep into cells (at most cap stored, each trimmed);
 * returns the number of cells s has, which may exceed cap. */
int bac_text_split(char *s, char sep, char **cells, int cap);

#endif
