/*
 * load.h: the program's side of the renderer module (render/module.h).
 * The one file of src/render linked into the program rather than into
 * bacillaria-render.so; every caller that draws (render, movie, bench
 * --render, the explorer's render key) gets the module's table here, and
 * nothing else of the program loads OSMesa, OpenGL or FreeType.
 *
 * The module is the first of these that exists:
 *
 *   $BAC_RENDER_MODULE                       the file the user names (only it)
 *   BIN/bacillaria-render.so                 the build tree (build/bacillaria)
 *   BIN/../lib/bacillaria/bacillaria-render.so   an installed program: `make
 *                                            install PREFIX=P` puts it in
 *                                            P/lib/bacillaria
 *
 * where BIN is the folder of the running program (/proc/self/exe, links
 * resolved), as src/io/datapath.h finds the data. Loaded once a process
 * (thread-safe), never unloaded. Nothing prints.
 */
#ifndef BAC_RENDER_LOAD_H
#define BAC_RENDER_LOAD_H

#include "core/bac_err.h"
#include "render/module.h"

#define BAC_RENDER_MODULE_FILE "bacillaria-render.so"

/* The renderer's table, or NULL and err (to be reported as BAC_EINPUT, one
 * line: "renderer module bacillaria-render.so not loaded: tried PATH (why),
 * ...; set BAC_RENDER_MODULE to its path"). */
const bac_render_api *bac_render_load(bac_err *err);

#endif
