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
 * core/: RPY kernels and the free-swimmer solver (blob positions and
 * velocities in, rigid motion out; knows nothing about diatoms).
 * model/: the scene parameters, the colony and the flagellum, the period
 * analysis.
 */
#ifndef BACILLARIA_H
#define BACILLARIA_H

#include "core/bac_clock.h"
#include "core/bac_err.h"
#include "core/rpy.h"
#include "core/solver.h"
#include "model/body.h"
#include "model/kinds.h"
#include "model/sliding.h"
#include "model/rod.h"
#include "model/layout.h"
#include "model/frame.h"
#include "model/flagellum.h"
#include "model/period.h"
#include "model/scene.h"

#endif
