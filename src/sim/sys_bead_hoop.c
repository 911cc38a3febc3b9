/* sys_bead_hoop.c - S-49: a bead on a smooth circular hoop of radius a spinning at omega about its
 * vertical diameter, theta from the downward vertical, in the hoop's rotating frame:
 *   a theta'' = omega^2 a sin(theta) cos(theta) - g sin(theta).
 * Above omega^2 = g/a the bottom turns unstable and two off-axis equilibria appear (a pitchfork).
 * State (theta, thetadot); separable. The Jacobi energy of the rotating frame is conserved. */
#include <math.h>
#include <stddef.h>

#include "core/countof.h"
#include "sim/system.h"

enum { P_G, P_A, P_OMEGA };
enum { S_THETA, S_WTH };

static const SysParam hoop_params[] = {
    {"g", "m/s^2", 9.8, 0.0, 1e6, "gravitational acceleration"},
    {"a", "m", 1.0, 1e-9, 1e9, "radius of the hoop"},
    {"omega", "rad/s", 5.0, 0.0, 1e6, "spin rate of the hoop about its vertical diameter"},
};

static const SysVar hoop_state[] = {
    {"theta", "rad", "bead angle from the downward vertical, in the hoop's plane"},
    {"thetadot", "rad/s", "angular velocity along the hoop (rotating frame)"},
};

static const SysVar hoop_derived[] = {
    {"J", "J/kg", "Jacobi energy per unit mass a^2 theta'^2/2 + Veff (conserved)"},
    {"Veff", "J/kg", "effective potential -omega^2 a^2 sin^2(theta)/2 - g a cos(theta)"},
    {"x", "m", "bead position from the centre along the hoop's plane, horizontal"},
    {"y", "m", "bead position from the centre, vertical (up)"},
};

static const SysEvent hoop_events[] = {
    {"turning", 0, 0},
};

static void hoop_accel(const SystemClass *sys, const double *p, double t, const double *q,
                       double *a)
{
    (void)sys;
    (void)t;
    double s = sin(q[S_THETA]), c = cos(q[S_THETA]);
    a[0] = (p[P_OMEGA] * p[P_OMEGA] * c - p[P_G] / p[P_A]) * s;
}

static void hoop_rhs(const SystemClass *sys, const double *p, double t, const double *y,
                     double *dydt)
{
    (void)sys;
    dydt[S_THETA] = y[S_WTH];
    hoop_accel(sys, p, t, y, dydt + S_WTH);
}

static void hoop_derived_fn(const SystemClass *sys, const double *p, double t, const double *y,
                            double *out)
{
    (void)sys;
    (void)t;
    double a = p[P_A], w = p[P_OMEGA], s = sin(y[S_THETA]), c = cos(y[S_THETA]);
    double veff = -0.5 * w * w * a * a * s * s - p[P_G] * a * c;
    out[0] = 0.5 * a * a * y[S_WTH] * y[S_WTH] + veff;
    out[1] = veff;
    out[2] = a * s;
    out[3] = -a * c;
}

/* g = theta': a turning point each time it crosses zero, either way. */
static void hoop_events_fn(const SystemClass *sys, const double *p, double t, const double *y,
                           double *g)
{
    (void)sys;
    (void)p;
    (void)t;
    g[0] = y[S_WTH];
}

/* Default: released at rest (relative to the hoop) 0.3 rad from the bottom. */
static void hoop_init(const SystemClass *sys, const double *p, double *y0)
{
    (void)sys;
    (void)p;
    y0[S_THETA] = 0.3;
    y0[S_WTH] = 0.0;
}

/* The conserved energy: its scale is the larger of the kinetic and potential energies,
 * at least g a + omega^2 a^2 / 2 (both vanish together only at rest
 * at the top of a hoop that does not turn). */
static void hoop_invariants(const SystemClass *sys, const double *p, double t, const double *y,
                            double *scale)
{
    scale[0] = system_energy_scale(
        sys, p, t, y, 0, 1, 1, p[P_G] * p[P_A] + 0.5 * p[P_OMEGA] * p[P_OMEGA] * p[P_A] * p[P_A]);
}

const SystemClass sys_bead_hoop = {
    .name = "bead_hoop",
    .doc = "bead on a hoop spinning about its vertical diameter: the pitchfork at omega^2 = g/a",
    .catalog_id = "S-49",
    .n_param = COUNT_OF(hoop_params),
    .params = hoop_params,
    .n_state = COUNT_OF(hoop_state),
    .state = hoop_state,
    .n_derived = COUNT_OF(hoop_derived),
    .derived_vars = hoop_derived,
    .n_event = COUNT_OF(hoop_events),
    .event_defs = hoop_events,
    .rhs = hoop_rhs,
    .accel = hoop_accel,
    .derived = hoop_derived_fn,
    .invariants = hoop_invariants,
    .events = hoop_events_fn,
    .validate = NULL,
    .init = hoop_init,
    .apply = NULL,
    .view_x = 2 + 2,
    .view_y = 2 + 3, /* derived x, y: the bead in the hoop's plane */
    .phase_q = S_THETA,
    .phase_p = S_WTH,
};
