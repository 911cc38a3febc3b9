/* sys_incline_projectile.c - S-31: a projectile launched from the origin with speed u at elevation
 * alpha over a plane through the origin inclined at beta (alpha > beta), no air resistance.
 * State (x, y, vx, vy) with y up; the terminal event "landing" is the return to the plane. */
#include <math.h>
#include <stdio.h>

#include "core/countof.h"
#include "sim/system.h"

enum { P_G, P_BETA, P_U, P_ALPHA };
enum { S_X, S_Y, S_VX, S_VY };

static const SysParam incline_params[] = {
    {"g", "m/s^2", 9.8, 0.0, 1e6, "gravitational acceleration"},
    {"beta", "rad", 0.5235987755982988, -1.5, 1.5, "inclination of the plane (up the +x slope)"},
    {"u", "m/s", 20.0, 0.0, 1e8, "launch speed"},
    {"alpha", "rad", 1.0471975511965976, -1.5, 1.5707963267948966,
     "launch elevation above the horizontal (> beta)"},
};

static const SysVar incline_state[] = {
    {"x", "m", "horizontal position"},
    {"y", "m", "height above the launch point"},
    {"vx", "m/s", "horizontal velocity"},
    {"vy", "m/s", "vertical velocity"},
};

static const SysVar incline_derived[] = {
    {"s", "m", "distance along the plane of the point's projection (the range r at landing)"},
    {"h", "m", "height above the plane, perpendicular to it"},
    {"E", "J/kg", "specific energy v^2/2 + g y"},
};

static const SysEvent incline_events[] = {
    {"landing", -1, 1},
};

static void incline_accel(const SystemClass *sys, const double *p, double t, const double *q,
                          double *a)
{
    (void)sys;
    (void)t;
    (void)q;
    a[0] = 0.0;
    a[1] = -p[P_G];
}

static void incline_rhs(const SystemClass *sys, const double *p, double t, const double *y,
                        double *dydt)
{
    (void)sys;
    dydt[S_X] = y[S_VX];
    dydt[S_Y] = y[S_VY];
    incline_accel(sys, p, t, y, dydt + S_VX);
}

static void incline_derived_fn(const SystemClass *sys, const double *p, double t, const double *y,
                               double *out)
{
    (void)sys;
    (void)t;
    double cb = cos(p[P_BETA]), sb = sin(p[P_BETA]);
    out[0] = y[S_X] * cb + y[S_Y] * sb;
    out[1] = y[S_Y] * cb - y[S_X] * sb;
    out[2] = 0.5 * (y[S_VX] * y[S_VX] + y[S_VY] * y[S_VY]) + p[P_G] * y[S_Y];
}

/* The perpendicular height y cos(beta) - x sin(beta): the same zero as y - x tan(beta), but
 * without the 1/cos(beta) growth of the slope form near beta = +-pi/2. */
static void incline_events_fn(const SystemClass *sys, const double *p, double t, const double *y,
                              double *g)
{
    (void)sys;
    (void)t;
    g[0] = y[S_Y] * cos(p[P_BETA]) - y[S_X] * sin(p[P_BETA]);
}

static int incline_validate(const SystemClass *sys, const double *p, char *err, size_t errsz)
{
    (void)sys;
    if (!(p[P_ALPHA] > p[P_BETA])) {
        snprintf(err, errsz, "alpha (%.6g rad) must exceed beta (%.6g rad) to leave the plane",
                 p[P_ALPHA], p[P_BETA]);
        return -1;
    }
    return 0;
}

/* Launch from the origin with speed u at elevation alpha. */
static void incline_init(const SystemClass *sys, const double *p, double *y0)
{
    (void)sys;
    y0[S_X] = 0.0;
    y0[S_Y] = 0.0;
    y0[S_VX] = p[P_U] * cos(p[P_ALPHA]);
    y0[S_VY] = p[P_U] * sin(p[P_ALPHA]);
}

/* The conserved energy: its scale is the larger of the kinetic and potential energies,
 * at least u^2 / 2 (the launch speed's). */
static void incline_invariants(const SystemClass *sys, const double *p, double t, const double *y,
                               double *scale)
{
    scale[2] = system_energy_scale(sys, p, t, y, 2, 2, 2, 0.5 * p[P_U] * p[P_U]);
}

const SystemClass sys_incline_projectile = {
    .name = "incline_projectile",
    .doc = "projectile from the origin over an inclined plane, landing on it",
    .catalog_id = "S-31",
    .n_param = COUNT_OF(incline_params),
    .params = incline_params,
    .n_state = COUNT_OF(incline_state),
    .state = incline_state,
    .n_derived = COUNT_OF(incline_derived),
    .derived_vars = incline_derived,
    .n_event = COUNT_OF(incline_events),
    .event_defs = incline_events,
    .rhs = incline_rhs,
    .accel = incline_accel,
    .derived = incline_derived_fn,
    .invariants = incline_invariants,
    .events = incline_events_fn,
    .validate = incline_validate,
    .init = incline_init,
    .view_x = S_X,
    .view_y = S_Y,
    .phase_q = -1,
    .phase_p = -1, /* no phase portrait */
};
