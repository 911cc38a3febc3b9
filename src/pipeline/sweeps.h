/* sweeps.h - run a scene's parameter sweeps and measure each run (see sweeps.c). */
#ifndef MECHANIM_SWEEPS_H
#define MECHANIM_SWEEPS_H

#include <stddef.h>

#include "scene/scene.h"

/* Run every sweep of s: out[i] (allocated here, n_curves x count values, the caller frees
 * each) holds sweep i's measured values. Returns 0, or a negative code with a message naming
 * the scene, the sweep and the value whose run failed. */
int sweeps_run(const Scene *s, double **out, char *err, size_t errsz);

/* The measure `kind` of samples v[0..n) at times t[0..n), evenly spaced (extrema refined by a
 * parabola through their neighbours; a period from the crossings of the samples' mean, each
 * found by linear interpolation); NAN when n < 1, or for a period with fewer than two upward
 * crossings. MEASURE_EVENT is not a measure of samples: NAN (sweeps_run takes it from the
 * run's event). */
double sweeps_measure(SweepMeasure kind, const double *t, const double *v, int n);

#endif
