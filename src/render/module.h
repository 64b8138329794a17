/*
 * module.h: the renderer as the program sees it, one table of functions.
 *
 * src/render (picture.c, render.c, text.c: OSMesa, OpenGL, FreeType) is
 * linked into a module of its own, bacillaria-render.so, that the program
 * loads only when a command draws (render/load.h): a command that draws
 * nothing never maps OSMesa or the LLVM it pulls in (about 30 ms of
 * relocation before main; docs/hacking.md "Building"). The module exports
 * one symbol, bac_render_module, returning this table; the module's own
 * calls into the library (bac_period_compute, bac_field_compute, ...) are
 * resolved against the program, which exports its bac_* symbols for that.
 * Every field is the function of picture.h or render.h of the same name
 * (bac_picture_new -> picture_new, bac_render_width -> render_width), and
 * module.c fills them, so the compiler checks each type.
 *
 * The library tests of the renderer (tests/test_render.c) link the objects
 * directly and call the functions by their names.
 */
#ifndef BAC_RENDER_MODULE_H
#define BAC_RENDER_MODULE_H

#include <stddef.h>

#include "render/evolve_picture.h"
#include "render/picture.h"

/* Raised whenever the table changes: a module of another build is refused
 * (with sizeof, checked by the loader). */
#define BAC_RENDER_API_VERSION 2

typedef struct {
    int version;      /* BAC_RENDER_API_VERSION */
    size_t size;      /* sizeof (bac_render_api) */
    bac_picture *(*picture_new)(const bac_scene *scene, int width, int height,
                                const char *shader_dir, const char *colormap_csv, bac_err *err);
    void (*picture_free)(bac_picture *p);
    void (*picture_set_color_by_force)(bac_picture *p, int on);
    bac_status (*picture_fit)(bac_picture *p, double t_end, bac_err *err);
    double (*picture_half_width)(const bac_picture *p);
    void (*picture_set_half_width)(bac_picture *p, double half_w);
    bac_status (*picture_color_range)(bac_picture *p, double *vmax, bac_err *err);
    void (*picture_set_color_max)(bac_picture *p, double vmax);
    double (*picture_last_color_max)(const bac_picture *p);
    void (*picture_set_label)(bac_picture *p, const char *label);
    void (*picture_set_view)(bac_picture *p, bac_picture_view view);
    void (*picture_set_units)(bac_picture *p, double lc_metres);
    void (*picture_set_color_log)(bac_picture *p, int on);
    double (*picture_last_color_min)(const bac_picture *p);
    void (*picture_set_vtk_grid)(bac_picture *p, int nx, int nz);
    bac_renderer *(*picture_renderer)(bac_picture *p);
    bac_status (*picture_draw)(bac_picture *p, double t, bac_picture_times *times,
                               bac_err *err);
    bac_status (*picture_mean_flow)(bac_picture *p, bac_err *err);
    bac_status (*picture_mean_flow_vtk)(bac_picture *p, const char *dir, const char *stem,
                                        bac_err *err);
    bac_status (*picture_vtk)(bac_picture *p, double t, const char *dir, const char *stem,
                              bac_err *err);
    const unsigned char *(*picture_pixels)(const bac_picture *p);
    void (*picture_symmetric_instants)(const bac_scene *scene, double tm[2], double tc[2]);
    bac_status (*picture_chrono)(bac_picture *p, int instants, bac_err *err);
    bac_status (*picture_chrono_owners)(bac_picture *p, int instants, int lab_frame,
                                        unsigned char *owner, bac_err *err);
    const bac_period *(*picture_period)(const bac_picture *p);
    int (*render_width)(const bac_renderer *r);
    int (*render_height)(const bac_renderer *r);
    const char *(*render_gl_version)(const bac_renderer *r);
    const char *(*render_gl_renderer)(const bac_renderer *r);
    /* evolve's pictures (render/evolve_picture.h) */
    bac_evolve_picture *(*evolve_picture_new)(int width, int height, const char *shader_dir,
                                              const char *colormap_csv,
                                              const bac_evolve_picture_opts *opts,
                                              bac_err *err);
    void (*evolve_picture_free)(bac_evolve_picture *p);
    bac_status (*evolve_picture_draw)(bac_evolve_picture *p, const bac_evolve_frame *f,
                                      bac_err *err);
    const unsigned char *(*evolve_picture_pixels)(const bac_evolve_picture *p);
} bac_render_api;

/* The module's one exported symbol (the loader's dlsym). */
#define BAC_RENDER_MODULE_SYMBOL "bac_render_module"
const bac_render_api *bac_render_module(void);

#endif
