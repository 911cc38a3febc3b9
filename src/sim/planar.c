/* planar.c - shared kinematics of the planar central-force systems. */
#include "sim/planar.h"

#include <math.h>

Planar planar_of(const double *y)
{
    Planar k;
    k.r = hypot(y[0], y[1]);
    k.rdot = (y[0] * y[2] + y[1] * y[3]) / k.r;
    k.L = y[0] * y[3] - y[1] * y[2];
    k.v2 = y[2] * y[2] + y[3] * y[3];
    k.theta = atan2(y[1], y[0]);
    return k;
}

void planar_central_derived(const double *y, double V, double *out)
{
    Planar k = planar_of(y);
    out[0] = 0.5 * k.v2 + V;
    out[1] = k.L;
    out[2] = k.r;
    out[3] = k.rdot;
    out[4] = k.theta;
    out[5] = V + 0.5 * k.L * k.L / (k.r * k.r);
}

void planar_apsis_events(const double *y, double r_stop, double *g)
{
    Planar k = planar_of(y);
    g[0] = k.rdot;
    g[1] = k.rdot;
    g[2] = k.r - r_stop;
}
