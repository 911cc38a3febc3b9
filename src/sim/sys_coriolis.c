/* sys_coriolis.c - S-20 to S-23: a body moving freely near the rotating Earth's surface.
 * x east, y north, z up; Omega = Om (0, cos lat, sin lat); r'' = -g z_hat - 2 Omega x r' with
 * the centrifugal term absorbed into g. The terminal event "ground" is the fall through z = 0. */
#include <math.h>
#include <stddef.h>

#include "core/countof.h"
#include "sim/system.h"

enum { P_G, P_LAT, P_OM, P_H };
enum { S_X, S_Y, S_Z, S_VX, S_VY, S_VZ };

static const SysParam coriolis_params[] = {
    {"g", "m/s^2", 9.8, 0.0, 1e6, "effective gravity (centrifugal term included)"},
    {"lat", "rad", 0.7853981633974483, -1.5707963267948966, 1.5707963267948966, "latitude"},
    {"Om", "rad/s", 7.3e-5, 0.0, 1e3, "Earth's rotation rate (exaggerate it to show)"},
    {"h", "m", 100.0, 0.0, 1e9, "drop height of the default state (released at rest)"},
};

static const SysVar coriolis_state[] = {
    {"x", "m", "position, east"},
    {"y", "m", "position, north"},
    {"z", "m", "height above the ground"},
    {"vx", "m/s", "velocity, east (rotating frame)"},
    {"vy", "m/s", "velocity, north (rotating frame)"},
    {"vz", "m/s", "velocity, up (rotating frame)"},
};

static const SysVar coriolis_derived[] = {
    {"E", "J/kg", "specific energy |v|^2/2 + g z (the Coriolis force does no work)"},
    {"speed", "m/s", "speed |v| in the rotating frame"},
    {"rho", "m", "horizontal distance from the origin, hypot(x, y)"},
};

static const SysEvent coriolis_events[] = {
    {"ground", -1, 1},
};

/* a = -g z_hat - 2 Omega x v, Omega = Om (0, cos lat, sin lat). */
static void coriolis_rhs(const SystemClass *sys, const double *p, double t, const double *y,
                         double *dydt)
{
    (void)sys;
    (void)t;
    double om = p[P_OM], cl = cos(p[P_LAT]), sl = sin(p[P_LAT]);
    double vx = y[S_VX], vy = y[S_VY], vz = y[S_VZ];
    dydt[S_X] = vx;
    dydt[S_Y] = vy;
    dydt[S_Z] = vz;
    dydt[S_VX] = -2.0 * om * (cl * vz - sl * vy);
    dydt[S_VY] = -2.0 * om * sl * vx;
    dydt[S_VZ] = -p[P_G] + 2.0 * om * cl * vx;
}

static void coriolis_derived_fn(const SystemClass *sys, const double *p, double t, const double *y,
                                double *out)
{
    (void)sys;
    (void)t;
    double v2 = y[S_VX] * y[S_VX] + y[S_VY] * y[S_VY] + y[S_VZ] * y[S_VZ];
    out[0] = 0.5 * v2 + p[P_G] * y[S_Z];
    out[1] = sqrt(v2);
    out[2] = hypot(y[S_X], y[S_Y]);
}

/* g = z: falling through 0 when the body reaches the ground. */
static void coriolis_events_fn(const SystemClass *sys, const double *p, double t, const double *y,
                               double *g)
{
    (void)sys;
    (void)p;
    (void)t;
    g[0] = y[S_Z];
}

/* Default: dropped from rest at height h above the origin (S-21). */
static void coriolis_init(const SystemClass *sys, const double *p, double *y0)
{
    (void)sys;
    y0[S_X] = 0.0;
    y0[S_Y] = 0.0;
    y0[S_Z] = p[P_H];
    y0[S_VX] = 0.0;
    y0[S_VY] = 0.0;
    y0[S_VZ] = 0.0;
}

/* The conserved energy: its scale is the larger of the kinetic and potential energies,
 * at least g |h| (a drop from height h). */
static void coriolis_invariants(const SystemClass *sys, const double *p, double t, const double *y,
                                double *scale)
{
    scale[0] = system_energy_scale(sys, p, t, y, 0, 3, 3, p[P_G] * fabs(p[P_H]));
}

const SystemClass sys_coriolis = {
    .name = "coriolis",
    .doc = "free body near the rotating Earth's surface: Coriolis deflection of drops and shots",
    .catalog_id = "S-20",
    .n_param = COUNT_OF(coriolis_params),
    .params = coriolis_params,
    .n_state = COUNT_OF(coriolis_state),
    .state = coriolis_state,
    .n_derived = COUNT_OF(coriolis_derived),
    .derived_vars = coriolis_derived,
    .n_event = COUNT_OF(coriolis_events),
    .event_defs = coriolis_events,
    .rhs = coriolis_rhs,
    .accel = NULL, /* the Coriolis force depends on velocity: not separable */
    .derived = coriolis_derived_fn,
    .invariants = coriolis_invariants,
    .events = coriolis_events_fn,
    .validate = NULL,
    .init = coriolis_init,
    .apply = NULL,
    .view_x = S_X,
    .view_y = S_Z, /* side view from the south: east to the right, up */
    .phase_q = S_Z,
    .phase_p = S_VZ,
};
