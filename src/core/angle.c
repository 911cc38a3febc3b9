/* angle.c - unwrapping angle-like series (angle.h). The shift is kept as a whole number of
 * periods and applied as k x period, so that rounding does not build up along a long run. */
#include "core/angle.h"

#include <math.h>

static int period_ok(double period)
{
    return period > 0 && isfinite(period);
}

double angle_nearest(double v, double ref, double period)
{
    if (!period_ok(period) || !isfinite(v) || !isfinite(ref))
        return v;
    double k = round((ref - v) / period);
    return v + k * period;
}

void angle_unwrap(double *v, size_t n, double period)
{
    if (!period_ok(period))
        return;
    double turns = 0, prev = 0; /* the shift in periods; the previous finite unwrapped value */
    int have_prev = 0;
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(v[i]))
            continue;
        double u = v[i] + turns * period;
        /* a jump of more than half a period: take the branch nearest the previous value */
        if (have_prev && fabs(u - prev) > 0.5 * period) {
            turns += round((prev - u) / period);
            u = v[i] + turns * period;
        }
        v[i] = u;
        prev = u;
        have_prev = 1;
    }
}
