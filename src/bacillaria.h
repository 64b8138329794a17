/*
 * bacillaria.h: the public library interface of bacillaria (libbacillaria.a,
 * pkg-config bacillaria). Include this one header to compute a period
 * without the CLI:
 *
 *   bac_scene sc; bac_scene_defaults(&sc); sc.nlambda = 0.6;
 *   bac_period p; bac_err e;
 *   if (bac_period_compute(&sc, NULL, &p, &e) == BAC_OK) { use p.U_swim; }
 *   bac_period_free(&p);
 *
 * core/: the mobility kernels (rpy, stokeslet, wall) and constraint kinds
 * (free, prescribed) as tables, and the solver (blob positions and
 * velocities in, rigid motion, blob forces and rod loads out; knows nothing
 * about diatoms).
 * model/: the scene parameters, the body kinds (colony, flagellum) and the
 * sliding laws (wave, tapered, table) as tables in one registry, the
 * period analysis with the forces between cells, tracks.
 * api/api.h: bac_api_run, one period from a text of parameters to the texts
 * of summary.json and timeseries.csv, for foreign callers (Python's ctypes);
 * it is in libbacillaria.so (core, model and io), not in libbacillaria.a.
 */
#ifndef BACILLARIA_H
#define BACILLARIA_H

#include "core/bac_clock.h"
#include "core/bac_err.h"
#include "core/constraint.h"
#include "core/mobility.h"
#include "core/rpy.h"
#include "core/solver.h"
#include "core/wall.h"
#include "api/api.h"
#include "model/body.h"
#include "kinds/flagellum.h"
#include "model/frame.h"
#include "model/kinds.h"
#include "model/layout.h"
#include "period/period.h"
#include "model/rod.h"
#include "model/scene.h"
#include "model/sliding.h"
#include "kinds/sliding_table.h"
#include "period/track.h"

#endif
