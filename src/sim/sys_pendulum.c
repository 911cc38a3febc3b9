/* sys_pendulum.c - S-40: the simple pendulum at any amplitude, theta'' = -(g/l) sin theta.
 * State (theta, omega), theta from the downward vertical; separable, so the symplectic methods
 * run it. Derived: energy per unit mass and its separatrix value, and the bob's position. */
#include <math.h>
#include <stddef.h>

#include "core/countof.h"
#include "sim/system.h"

enum { P_G, P_L };
enum { S_THETA, S_OMEGA };

static const SysParam pendulum_params[] = {
    {"g", "m/s^2", 9.8, 0.0, 1e6, "gravitational acceleration"},
    {"l", "m", 1.0, 1e-9, 1e9, "length"},
};

static const SysVar pendulum_state[] = {
    {"theta", "rad", "angle from the downward vertical, counter-clockwise"},
    {"omega", "rad/s", "angular velocity"},
};

static const SysVar pendulum_derived[] = {
    {"E", "J/kg", "energy per unit mass omega^2 l^2/2 - g l cos theta"},
    {"E_sep", "J/kg", "energy of the separatrix, g l (libration below, rotation above)"},
    {"x", "m", "bob position from the pivot, horizontal"},
    {"y", "m", "bob position from the pivot, vertical (up)"},
};

static const SysEvent pendulum_events[] = {
    {"turning", 0, 0},
};

static void pendulum_accel(const SystemClass *sys, const double *p, double t, const double *q,
                           double *a)
{
    (void)sys;
    (void)t;
    a[0] = -(p[P_G] / p[P_L]) * sin(q[S_THETA]);
}

static void pendulum_rhs(const SystemClass *sys, const double *p, double t, const double *y,
                         double *dydt)
{
    (void)sys;
    dydt[S_THETA] = y[S_OMEGA];
    pendulum_accel(sys, p, t, y, dydt + S_OMEGA);
}

static void pendulum_derived_fn(const SystemClass *sys, const double *p, double t, const double *y,
                                double *out)
{
    (void)sys;
    (void)t;
    double g = p[P_G], l = p[P_L], w = y[S_OMEGA];
    out[0] = 0.5 * w * w * l * l - g * l * cos(y[S_THETA]);
    out[1] = g * l;
    out[2] = l * sin(y[S_THETA]);
    out[3] = -l * cos(y[S_THETA]);
}

/* g = omega: a turning point each time it crosses zero, either way. */
static void pendulum_events_fn(const SystemClass *sys, const double *p, double t, const double *y,
                               double *g)
{
    (void)sys;
    (void)p;
    (void)t;
    g[0] = y[S_OMEGA];
}

/* Default: released from rest at 60 degrees. */
static void pendulum_init(const SystemClass *sys, const double *p, double *y0)
{
    (void)sys;
    (void)p;
    y0[S_THETA] = 1.0471975511965976;
    y0[S_OMEGA] = 0.0;
}

/* The conserved energy: its scale is the larger of the kinetic and potential energies,
 * at least g l (at rest level with the pivot both vanish). */
static void pendulum_invariants(const SystemClass *sys, const double *p, double t, const double *y,
                                double *scale)
{
    scale[0] = system_energy_scale(sys, p, t, y, 0, 1, 1, p[P_G] * p[P_L]);
}

const SystemClass sys_pendulum = {
    .name = "pendulum",
    .doc = "simple pendulum at any amplitude",
    .catalog_id = "S-40",
    .n_param = COUNT_OF(pendulum_params),
    .params = pendulum_params,
    .n_state = COUNT_OF(pendulum_state),
    .state = pendulum_state,
    .n_derived = COUNT_OF(pendulum_derived),
    .derived_vars = pendulum_derived,
    .n_event = COUNT_OF(pendulum_events),
    .event_defs = pendulum_events,
    .rhs = pendulum_rhs,
    .accel = pendulum_accel,
    .derived = pendulum_derived_fn,
    .invariants = pendulum_invariants,
    .events = pendulum_events_fn,
    .validate = NULL,
    .init = pendulum_init,
    .view_x = 2 + 2,
    .view_y = 2 + 3, /* derived x, y */
    .phase_q = S_THETA,
    .phase_p = S_OMEGA,
};
