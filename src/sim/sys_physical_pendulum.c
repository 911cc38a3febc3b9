/* sys_physical_pendulum.c - S-68: a compound pendulum, I theta'' + m g L sin theta = 0 with
 * I = m (kc^2 + L^2) about the pivot (L pivot to centre of mass, kc the radius of gyration about
 * the centre of mass). State (theta, omega); separable. Same motion as a simple pendulum of the
 * equivalent length (kc^2 + L^2) / L. */
#include <math.h>
#include <stddef.h>

#include "core/countof.h"
#include "sim/system.h"

enum { P_G, P_L, P_KC };
enum { S_THETA, S_OMEGA };

static const SysParam phys_params[] = {
    {"g", "m/s^2", 9.8, 1e-9, 1e6, "gravitational acceleration (> 0: T0 is finite)"},
    {"L", "m", 0.5, 1e-9, 1e9, "distance from the pivot to the centre of mass"},
    {"kc", "m", 0.28867513459481287, 0.0, 1e9,
     "radius of gyration about the centre of mass (a 1 m rod: 1/sqrt(12) m)"},
};

static const SysVar phys_state[] = {
    {"theta", "rad", "angle of the pivot-to-CM line from the downward vertical, counter-clockwise"},
    {"omega", "rad/s", "angular velocity"},
};

static const SysVar phys_derived[] = {
    {"E", "J/kg", "energy per unit mass (kc^2 + L^2) omega^2/2 - g L cos theta"},
    {"E_sep", "J/kg", "energy of the separatrix, g L (libration below, rotation above)"},
    {"leq", "m", "equivalent simple-pendulum length (kc^2 + L^2) / L"},
    {"T0", "s", "small-amplitude period 2 pi sqrt(leq / g) (least at L = kc)"},
    {"x", "m", "centre of mass from the pivot, horizontal"},
    {"y", "m", "centre of mass from the pivot, vertical (up)"},
};

static const SysEvent phys_events[] = {
    {"turning", 0, 0},
};

static double phys_leq(const double *p)
{
    return (p[P_KC] * p[P_KC] + p[P_L] * p[P_L]) / p[P_L];
}

static void phys_accel(const SystemClass *sys, const double *p, double t, const double *q,
                       double *a)
{
    (void)sys;
    (void)t;
    a[0] = -(p[P_G] / phys_leq(p)) * sin(q[S_THETA]);
}

static void phys_rhs(const SystemClass *sys, const double *p, double t, const double *y,
                     double *dydt)
{
    (void)sys;
    dydt[S_THETA] = y[S_OMEGA];
    phys_accel(sys, p, t, y, dydt + S_OMEGA);
}

static void phys_derived_fn(const SystemClass *sys, const double *p, double t, const double *y,
                            double *out)
{
    (void)sys;
    (void)t;
    double g = p[P_G], L = p[P_L], k2 = p[P_KC] * p[P_KC] + L * L, w = y[S_OMEGA];
    out[0] = 0.5 * k2 * w * w - g * L * cos(y[S_THETA]);
    out[1] = g * L;
    out[2] = phys_leq(p);
    out[3] = 2.0 * 3.14159265358979323846 * sqrt(out[2] / g);
    out[4] = L * sin(y[S_THETA]);
    out[5] = -L * cos(y[S_THETA]);
}

/* g = omega: a turning point each time it crosses zero, either way. */
static void phys_events_fn(const SystemClass *sys, const double *p, double t, const double *y,
                           double *g)
{
    (void)sys;
    (void)p;
    (void)t;
    g[0] = y[S_OMEGA];
}

/* Default: released from rest at 30 degrees. */
static void phys_init(const SystemClass *sys, const double *p, double *y0)
{
    (void)sys;
    (void)p;
    y0[S_THETA] = 0.5235987755982988;
    y0[S_OMEGA] = 0.0;
}

/* The conserved energy: its scale is the larger of the kinetic and potential energies,
 * at least g L (at rest level with the pivot both vanish). */
static void phys_invariants(const SystemClass *sys, const double *p, double t, const double *y,
                            double *scale)
{
    scale[0] = system_energy_scale(sys, p, t, y, 0, 1, 1, p[P_G] * p[P_L]);
}

const SystemClass sys_physical_pendulum = {
    .name = "physical_pendulum",
    .doc = "compound pendulum: pivot distance L, radius of gyration kc about the centre of mass",
    .catalog_id = "S-68",
    .n_param = COUNT_OF(phys_params),
    .params = phys_params,
    .n_state = COUNT_OF(phys_state),
    .state = phys_state,
    .n_derived = COUNT_OF(phys_derived),
    .derived_vars = phys_derived,
    .n_event = COUNT_OF(phys_events),
    .event_defs = phys_events,
    .rhs = phys_rhs,
    .accel = phys_accel,
    .derived = phys_derived_fn,
    .invariants = phys_invariants,
    .events = phys_events_fn,
    .validate = NULL,
    .init = phys_init,
    .apply = NULL,
    .view_x = 2 + 4,
    .view_y = 2 + 5, /* derived x, y */
    .phase_q = S_THETA,
    .phase_p = S_OMEGA,
};
