/* angle.h - angle-like series made continuous: unwrapping a sampled angle (or any quantity
 * defined modulo a period, like a line's direction modulo 180°) so that a curve does not jump
 * where the quantity's range folds. Plain arithmetic, no allocation. */
#ifndef MECHANIM_ANGLE_H
#define MECHANIM_ANGLE_H

#include <stddef.h>

/* Unwrap v[0..n-1] in place with the given period (> 0, in v's units: 360 for degrees, 2 pi
 * for radians, 180 for a swing plane's azimuth in degrees): wherever a value differs from the
 * previous finite one by more than half a period, it and every later value are shifted by the
 * whole periods that bring it nearest to that previous value. v[0] (the first finite value)
 * keeps its branch; non-finite values are kept and skipped. A period that is not positive and
 * finite leaves v as it is. */
void angle_unwrap(double *v, size_t n, double period);

/* v shifted by whole periods to lie nearest to ref (within half a period of it); v itself
 * when v or ref is not finite or the period is not positive and finite. For points that
 * belong to an unwrapped series (an event on a run): ref is the series' value at that time. */
double angle_nearest(double v, double ref, double period);

#endif
