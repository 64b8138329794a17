/*
 * datapath.h: finding the program's data files (shaders/, the colormaps,
 * calibration table and gnuplot scripts of assets/) by their path relative
 * to the project root, e.g. "shaders" or "assets/colormap_viridis.csv".
 * The first of these that exists:
 *
 *   $BAC_DATA/rel                    a folder the user names
 *   ./rel                            run from the source tree's root
 *   BIN/../rel                       the source tree of build/bacillaria
 *   BIN/../share/bacillaria/rel      an installed program: `make install
 *                                    PREFIX=P` puts the program in P/bin and
 *                                    the data in P/share/bacillaria
 *
 * where BIN is the folder of the running program (/proc/self/exe, links
 * resolved), so an installed program finds its data from any folder, and a
 * prefix moved whole (or installed with DESTDIR) still works. Nothing
 * prints.
 */
#ifndef BAC_DATAPATH_H
#define BAC_DATAPATH_H

#include <stddef.h>

/* 1 and the path in path (n bytes), or 0 if not found. */
int bac_data_find(const char *rel, char *path, size_t n);

#endif
