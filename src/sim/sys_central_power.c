/* sys_central_power.c - S-77, S-80: planar motion about a fixed centre under any power-law force
 * f = -k r^n per unit mass. State (x, y, vx, vy); events at the apsides and a terminal "centre"
 * inside r_stop. Nearly circular orbits precess with apsidal angle pi / sqrt(n + 3). */
#include <math.h>
#include <stddef.h>

#include "core/countof.h"
#include "sim/planar.h"
#include "sim/system.h"

enum { P_K, P_N, P_RSTOP };
enum { S_X, S_Y, S_VX, S_VY };
enum { D_E, D_L, D_R, D_RDOT, D_THETA, D_VEFF };

static const SysParam power_params[] = {
    {"k", "m^(1-n)/s^2", 1.0, 1e-30, 1e30, "strength: attraction k r^n per unit mass"},
    {"n", "1", -1.0, -10.0, 10.0, "power of r in the force (-2: Kepler, 1: isotropic spring)"},
    {"r_stop", "m", 1e-3, 0.0, 1e30, "radius of the terminal event 'centre' (0: none)"},
};

static const SysVar power_state[] = {
    {"x", "m", "position, x"},
    {"y", "m", "position, y"},
    {"vx", "m/s", "velocity, x"},
    {"vy", "m/s", "velocity, y"},
};

static const SysVar power_derived[] = {
    {"E", "J/kg", "specific energy v^2/2 + V, V = k (r^(n+1) - 1)/(n+1) (k ln r at n = -1)"},
    {"L", "m^2/s", "specific angular momentum x vy - y vx"},
    {"r", "m", "distance from the centre"},
    {"rdot", "m/s", "radial velocity r.v / r"},
    {"theta", "rad", "polar angle atan2(y, x) in (-pi, pi]"},
    {"Veff", "J/kg", "effective potential V + L^2 / (2 r^2); E = rdot^2/2 + Veff"},
};

static const SysEvent power_events[] = {
    {"periapsis", +1, 0},
    {"apoapsis", -1, 0},
    {"centre", -1, 1},
};

/* Attraction k r^n towards the origin: a = -k r^(n-1) (x, y). */
static void power_accel(const SystemClass *sys, const double *p, double t, const double *q,
                        double *a)
{
    (void)sys;
    (void)t;
    double r = hypot(q[0], q[1]);
    double c = -p[P_K] * pow(r, p[P_N] - 1.0);
    a[0] = c * q[0];
    a[1] = c * q[1];
}

static void power_rhs(const SystemClass *sys, const double *p, double t, const double *y,
                      double *dydt)
{
    (void)sys;
    dydt[S_X] = y[S_VX];
    dydt[S_Y] = y[S_VY];
    power_accel(sys, p, t, y, dydt + S_VX);
}

/* V(r) = k (r^(n+1) - 1)/(n+1): zero at r = 1 m and continuous through n = -1 (k ln r). */
static double power_potential(double k, double n, double r)
{
    double m = n + 1.0, lr = log(r);
    return m == 0.0 ? k * lr : k * expm1(m * lr) / m;
}

static void power_derived_fn(const SystemClass *sys, const double *p, double t, const double *y,
                             double *out)
{
    (void)sys;
    (void)t;
    double r = hypot(y[S_X], y[S_Y]);
    planar_central_derived(y, power_potential(p[P_K], p[P_N], r), out);
}

/* r' rising through 0 at periapsis, falling at apoapsis; r - r_stop falling at the centre. */
static void power_events_fn(const SystemClass *sys, const double *p, double t, const double *y,
                            double *g)
{
    (void)sys;
    (void)t;
    planar_apsis_events(y, p[P_RSTOP], g);
}

/* Default: at r = 1 m on the +x axis, moving counter-clockwise at 0.9 of the circular speed
 * sqrt(k) there, so the orbit is a visibly non-circular rosette. */
static void power_init(const SystemClass *sys, const double *p, double *y0)
{
    (void)sys;
    y0[S_X] = 1.0;
    y0[S_Y] = 0.0;
    y0[S_VX] = 0.0;
    y0[S_VY] = 0.9 * sqrt(p[P_K]);
}

/* The conserved energy: its scale is the larger of the kinetic and potential energies,
 * at least |k| (V is zero at r = 1). */
static void power_invariants(const SystemClass *sys, const double *p, double t, const double *y,
                             double *scale)
{
    scale[0] = system_energy_scale(sys, p, t, y, 0, 2, 2, fabs(p[P_K]));
}

const SystemClass sys_central_power = {
    .name = "central_power",
    .doc = "planar orbit under a power-law central attraction k r^n per unit mass",
    .catalog_id = "S-80",
    .n_param = COUNT_OF(power_params),
    .params = power_params,
    .n_state = COUNT_OF(power_state),
    .state = power_state,
    .n_derived = COUNT_OF(power_derived),
    .derived_vars = power_derived,
    .n_event = COUNT_OF(power_events),
    .event_defs = power_events,
    .rhs = power_rhs,
    .accel = power_accel,
    .derived = power_derived_fn,
    .invariants = power_invariants,
    .events = power_events_fn,
    .validate = NULL,
    .init = power_init,
    .view_x = S_X,
    .view_y = S_Y,
    .phase_q = 4 + D_R,
    .phase_p = 4 + D_RDOT, /* (r, r') */
};
