/*
 * layout.h: the blob layout rules the bodies share (docs/model.md sections 2
 * and 3): given the scene's layout parameters and the length of the line
 * of blobs, resolve a rod's bac_layout (src/model/rod.h).
 *
 * A body kind (src/model/body.h) calls bac_layout_resolve with its target:
 * the colony with its rod, L_r = aspect h; the flagellum with its whole
 * length L = N h, a finer spacing and the rule for lines longer than the
 * cylinder reference. The rules themselves are in layout.c.
 *
 * Nothing here prints; errors come back in bac_err.
 */
#ifndef BAC_LAYOUT_H
#define BAC_LAYOUT_H

#include "model/rod.h"
#include "model/scene.h"

/* What a body asks of the layout rules. */
typedef struct {
    double len;          /* length of the line of blobs, h */
    const char *what;    /* its name in messages: "rod L_r", "flagellum L" */
    const char *symbol;  /* its symbol: "L_r", "L" */
    double refine;       /* the preset's spacing target is divided by this */
    int long_rule;       /* lines longer than the reference: a and s of the
                            calibrated line at 30 h (BAC_LAYOUT_FLAGELLUM_LONG) */
} bac_layout_target;

/* Resolve the layout of scene (ranges already checked) for target into
 * *layout (may be NULL: check only). */
bac_status bac_layout_resolve(const bac_scene *scene, const bac_layout_target *target,
                              bac_layout *layout, bac_err *err);

#endif
