/* sys_rod_torque.c - S-95: a uniform rod (mass m, length l) pivoted at one end, a torque tau at
 * the pivot, gravity -y: (1/3) m l^2 theta'' + m g (l/2) cos theta = tau, theta from the
 * horizontal (the corrected form; the slides' Lagrangian sign is wrong). State (theta, omega);
 * separable. Derived: energies, the first integral with constant torque, the tip position. */
#include <math.h>
#include <stddef.h>

#include "core/countof.h"
#include "sim/system.h"

enum { P_M, P_L, P_G, P_TAU };
enum { S_THETA, S_OMEGA };

static const SysParam rod_params[] = {
    {"m", "kg", 1.0, 1e-12, 1e12, "mass of the rod"},
    {"l", "m", 1.0, 1e-9, 1e9, "length of the rod"},
    {"g", "m/s^2", 9.8, 0.0, 1e6, "gravitational acceleration (along -y)"},
    {"tau", "N m", 2.0, -1e12, 1e12, "constant torque at the pivot, counter-clockwise positive"},
};

static const SysVar rod_state[] = {
    {"theta", "rad", "angle of the rod above the horizontal +x axis, counter-clockwise"},
    {"omega", "rad/s", "angular velocity"},
};

static const SysVar rod_derived[] = {
    {"K", "J", "kinetic energy m l^2 omega^2/6"},
    {"V", "J", "gravitational potential energy m g (l/2) sin theta"},
    {"E", "J", "mechanical energy K + V (changes by the torque's work)"},
    {"H", "J", "first integral K + V - tau theta (conserved: the torque is constant)"},
    {"x_tip", "m", "free end, horizontal position from the pivot"},
    {"y_tip", "m", "free end, height above the pivot"},
};

static const SysEvent rod_events[] = {
    {"hanging", 0, 0}, /* theta passes -pi/2 (mod 2 pi): the rod hangs straight down */
    {"turning", 0, 0}, /* omega = 0 */
};

static void rod_accel(const SystemClass *sys, const double *p, double t, const double *q, double *a)
{
    (void)sys;
    (void)t;
    double m = p[P_M], l = p[P_L];
    a[0] = 3.0 * p[P_TAU] / (m * l * l) - 1.5 * (p[P_G] / l) * cos(q[S_THETA]);
}

static void rod_rhs(const SystemClass *sys, const double *p, double t, const double *y,
                    double *dydt)
{
    (void)sys;
    dydt[S_THETA] = y[S_OMEGA];
    rod_accel(sys, p, t, y, dydt + S_OMEGA);
}

static void rod_derived_fn(const SystemClass *sys, const double *p, double t, const double *y,
                           double *out)
{
    (void)sys;
    (void)t;
    double m = p[P_M], l = p[P_L], th = y[S_THETA], w = y[S_OMEGA];
    out[0] = m * l * l * w * w / 6.0;
    out[1] = 0.5 * m * p[P_G] * l * sin(th);
    out[2] = out[0] + out[1];
    out[3] = out[2] - p[P_TAU] * th;
    out[4] = l * cos(th);
    out[5] = l * sin(th);
}

/* sin((theta + pi/2)/2) vanishes, with a sign change, exactly at theta = -pi/2 + 2 pi k. */
static void rod_events_fn(const SystemClass *sys, const double *p, double t, const double *y,
                          double *g)
{
    (void)sys;
    (void)p;
    (void)t;
    g[0] = sin(0.5 * y[S_THETA] + 0.25 * 3.14159265358979323846);
    g[1] = y[S_OMEGA];
}

/* Default: released from rest at the horizontal. */
static void rod_init(const SystemClass *sys, const double *p, double *y0)
{
    (void)sys;
    (void)p;
    y0[S_THETA] = 0.0;
    y0[S_OMEGA] = 0.0;
}

/* The conserved energy: its scale is the larger of the kinetic and potential energies,
 * at least m g l / 2. */
static void rod_invariants(const SystemClass *sys, const double *p, double t, const double *y,
                           double *scale)
{
    scale[3] = system_energy_scale(sys, p, t, y, 3, 1, 1, 0.5 * p[P_M] * p[P_G] * p[P_L]);
}

const SystemClass sys_rod_torque = {
    .name = "rod_torque",
    .doc = "rod pivoted at one end with a constant torque at the pivot, under gravity",
    .catalog_id = "S-95",
    .n_param = COUNT_OF(rod_params),
    .params = rod_params,
    .n_state = COUNT_OF(rod_state),
    .state = rod_state,
    .n_derived = COUNT_OF(rod_derived),
    .derived_vars = rod_derived,
    .n_event = COUNT_OF(rod_events),
    .event_defs = rod_events,
    .rhs = rod_rhs,
    .accel = rod_accel,
    .derived = rod_derived_fn,
    .invariants = rod_invariants,
    .events = rod_events_fn,
    .validate = NULL,
    .init = rod_init,
    .view_x = 2 + 4,
    .view_y = 2 + 5, /* derived x_tip, y_tip */
    .phase_q = S_THETA,
    .phase_p = S_OMEGA,
};
