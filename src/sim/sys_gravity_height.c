/* sys_gravity_height.c - S-11: vertical motion above a planet's surface with gravity falling off
 * with height, y'' = -g_s R^2 / (y + R)^2. State (y, v); events at the apex (v = 0) and the return
 * to the surface (terminal). Escape for v0 >= sqrt(2 g_s R); separable. */
#include <math.h>
#include <stddef.h>

#include "core/countof.h"
#include "sim/system.h"

enum { P_GS, P_R };
enum { S_Y, S_V };

static const SysParam gh_params[] = {
    {"g_s", "m/s^2", 9.8, 1e-12, 1e12, "gravity at the surface, G M / R^2"},
    {"R", "m", 6.4e6, 1e-9, 1e15, "radius of the planet"},
};

static const SysVar gh_state[] = {
    {"y", "m", "height above the surface"},
    {"v", "m/s", "vertical velocity, up"},
};

static const SysVar gh_derived[] = {
    {"E", "J/kg", "energy per unit mass v^2/2 - g_s R^2 / (R + y)"},
    {"g_y", "m/s^2", "gravity at height y, g_s R^2 / (R + y)^2"},
    {"v_esc", "m/s", "escape speed from height y, sqrt(2 g_s R^2 / (R + y))"},
    {"r", "m", "distance from the planet's centre, R + y"},
};

static const SysEvent gh_events[] = {
    {"apex", -1, 0},
    {"surface", -1, 1},
};

static void gh_accel(const SystemClass *sys, const double *p, double t, const double *q, double *a)
{
    (void)sys;
    (void)t;
    double r = q[S_Y] + p[P_R];
    a[0] = -p[P_GS] * p[P_R] * p[P_R] / (r * r);
}

static void gh_rhs(const SystemClass *sys, const double *p, double t, const double *y, double *dydt)
{
    (void)sys;
    dydt[S_Y] = y[S_V];
    gh_accel(sys, p, t, y, dydt + S_V);
}

static void gh_derived_fn(const SystemClass *sys, const double *p, double t, const double *y,
                          double *out)
{
    (void)sys;
    (void)t;
    double R = p[P_R], mu = p[P_GS] * R * R, r = R + y[S_Y];
    out[0] = 0.5 * y[S_V] * y[S_V] - mu / r;
    out[1] = mu / (r * r);
    out[2] = sqrt(2.0 * mu / r);
    out[3] = r;
}

/* apex: v falls through 0; surface: y falls through 0. */
static void gh_events_fn(const SystemClass *sys, const double *p, double t, const double *y,
                         double *g)
{
    (void)sys;
    (void)p, (void)t;
    g[0] = y[S_V];
    g[1] = y[S_Y];
}

/* Launched from the surface at 5 km/s (below the escape speed 11.2 km/s of the defaults). */
static void gh_init(const SystemClass *sys, const double *p, double *y0)
{
    (void)sys;
    (void)p;
    y0[S_Y] = 0.0;
    y0[S_V] = 5000.0;
}

/* The conserved energy: its scale is the larger of the kinetic and potential energies. */
static void gh_invariants(const SystemClass *sys, const double *p, double t, const double *y,
                          double *scale)
{
    scale[0] = system_energy_scale(sys, p, t, y, 0, 1, 1, 0.0);
}

const SystemClass sys_gravity_height = {
    .name = "gravity_height",
    .doc = "vertical launch with gravity varying with height, apex and escape speed",
    .catalog_id = "S-11",
    .n_param = COUNT_OF(gh_params),
    .params = gh_params,
    .n_state = COUNT_OF(gh_state),
    .state = gh_state,
    .n_derived = COUNT_OF(gh_derived),
    .derived_vars = gh_derived,
    .n_event = COUNT_OF(gh_events),
    .event_defs = gh_events,
    .rhs = gh_rhs,
    .accel = gh_accel,
    .derived = gh_derived_fn,
    .invariants = gh_invariants,
    .events = gh_events_fn,
    .validate = NULL,
    .init = gh_init,
    .apply = NULL,
    .view_x = -1,
    .view_y = S_Y,
    .phase_q = S_Y,
    .phase_p = S_V,
};
