/* sweeps.h - run a scene's parameter sweeps and measure each run (see sweeps.c). */
#ifndef MECHANIM_SWEEPS_H
#define MECHANIM_SWEEPS_H

#include <stddef.h>

#include "scene/scene.h"

/* Run every sweep of s: out[i] (allocated here, n_curves x count values, the caller frees
 * each) holds sweep i's measured values. Returns 0, or a negative code with a message naming
 * the scene, the sweep and the value whose run failed. */
int sweeps_run(const Scene *s, double **out, char *err, size_t errsz);

/* The measure `kind` of samples v[0..n), evenly spaced in time (extrema refined by a parabola
 * through their neighbours); NAN when n < 1. */
double sweeps_measure(SweepMeasure kind, const double *v, int n);

#endif
