/*
 * datapath.h: finding the program's data files by their path relative to
 * the project root (e.g. "shaders", "assets/colormap_viridis.csv"):
 * $BAC_DATA/rel, ./rel, <program dir>/../rel, <program dir>/../share/
 * bacillaria/rel, the first that exists. Nothing prints.
 */
#ifndef BAC_DATAPATH_H
#define BAC_DATAPATH_H

#include <stddef.h>

/* 1 and the path in path (n bytes), or 0 if not found. */
int bac_data_find(const char *rel, char *path, size_t n);

#endif
