/* runs.h - simulate every member of a scene on one shared time grid: uniform curve samples
 * over [t0, t1] merged with the exact times the outputs need (frame times, a still's time). */
#ifndef MECHANIM_RUNS_H
#define MECHANIM_RUNS_H

#include <stddef.h>

#include "scene/scene.h"
#include "sim/sim.h"

typedef struct SceneRuns {
    int n;         /* = scene->n_members */
    SimResult *r;  /* one result per member */
    double *times; /* the sorted, distinct sample times */
    int n_times;
    double *sweep[SCENE_MAX_SWEEPS]; /* each [sweep.*]'s measured values (pipeline/sweeps.h) */
} SceneRuns;

/* Run every member of s (and every point of its sweeps), sampling at the uniform grid plus extra[0..n_extra) (any order; values
 * outside [t0, t1] are ignored). Errors name the scene file, the member and the simulator's
 * message. Free with runs_free, also after a failure. */
int runs_simulate(const Scene *s, const double *extra, int n_extra, SceneRuns *out, char *err,
                  size_t errsz);
void runs_free(SceneRuns *r);

#endif
