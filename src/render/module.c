/*
 * module.c: the table of module.h, the one symbol bacillaria-render.so
 * exports (the rest of the module is built with hidden visibility).
 */
#include "render/module.h"

static const bac_render_api api = {
    .version = BAC_RENDER_API_VERSION,
    .size = sizeof(bac_render_api),
    .picture_new = bac_picture_new,
    .picture_free = bac_picture_free,
    .picture_set_color_by_force = bac_picture_set_color_by_force,
    .picture_fit = bac_picture_fit,
    .picture_half_width = bac_picture_half_width,
    .picture_set_half_width = bac_picture_set_half_width,
    .picture_color_range = bac_picture_color_range,
    .picture_set_color_max = bac_picture_set_color_max,
    .picture_last_color_max = bac_picture_last_color_max,
    .picture_set_label = bac_picture_set_label,
    .picture_set_view = bac_picture_set_view,
    .picture_set_units = bac_picture_set_units,
    .picture_set_color_log = bac_picture_set_color_log,
    .picture_last_color_min = bac_picture_last_color_min,
    .picture_set_vtk_grid = bac_picture_set_vtk_grid,
    .picture_renderer = bac_picture_renderer,
    .picture_draw = bac_picture_draw,
    .picture_mean_flow = bac_picture_mean_flow,
    .picture_mean_flow_vtk = bac_picture_mean_flow_vtk,
    .picture_vtk = bac_picture_vtk,
    .picture_pixels = bac_picture_pixels,
    .picture_symmetric_instants = bac_picture_symmetric_instants,
    .picture_chrono = bac_picture_chrono,
    .picture_chrono_owners = bac_picture_chrono_owners,
    .picture_period = bac_picture_period,
    .render_width = bac_render_width,
    .render_height = bac_render_height,
    .render_gl_version = bac_render_gl_version,
    .render_gl_renderer = bac_render_gl_renderer,
    .evolve_picture_new = bac_evolve_picture_new,
    .evolve_picture_free = bac_evolve_picture_free,
    .evolve_picture_draw = bac_evolve_picture_draw,
    .evolve_picture_pixels = bac_evolve_picture_pixels,
};

__attribute__((visibility("default"))) const bac_render_api *bac_render_module(void)
{
    return &api;
}
