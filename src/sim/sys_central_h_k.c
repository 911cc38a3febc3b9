/* sys_central_h_k.c - S-83: planar motion under the attraction f = -(h/r^2 + k/r^4) per unit
 * mass (h, k > 0 constants, not the angular momentum). A circular orbit of radius a is stable iff
 * a^2 > k/h. State (x, y, vx, vy); apsis events and a terminal "centre" inside r_stop. */
#include <math.h>
#include <stddef.h>

#include "core/countof.h"
#include "sim/planar.h"
#include "sim/system.h"

enum { P_H, P_K, P_RSTOP };
enum { S_X, S_Y, S_VX, S_VY };
enum { D_E, D_L, D_R, D_RDOT, D_THETA, D_VEFF };

static const SysParam hk_params[] = {
    {"h", "m^3/s^2", 1.0, 1e-30, 1e30, "strength of the inverse-square part h/r^2"},
    {"k", "m^5/s^2", 1.0, 0.0, 1e30, "strength of the inverse-fourth part k/r^4"},
    {"r_stop", "m", 1e-2, 0.0, 1e30, "radius of the terminal event 'centre' (0: none)"},
};

static const SysVar hk_state[] = {
    {"x", "m", "position, x"},
    {"y", "m", "position, y"},
    {"vx", "m/s", "velocity, x"},
    {"vy", "m/s", "velocity, y"},
};

static const SysVar hk_derived[] = {
    {"E", "J/kg", "specific energy v^2/2 - h/r - k/(3 r^3)"},
    {"L", "m^2/s", "specific angular momentum x vy - y vx"},
    {"r", "m", "distance from the centre"},
    {"rdot", "m/s", "radial velocity r.v / r"},
    {"theta", "rad", "polar angle atan2(y, x) in (-pi, pi]"},
    {"Veff", "J/kg", "effective potential -h/r - k/(3 r^3) + L^2/(2 r^2)"},
};

static const SysEvent hk_events[] = {
    {"periapsis", +1, 0},
    {"apoapsis", -1, 0},
    {"centre", -1, 1},
};

/* a = -(h/r^2 + k/r^4) (x, y)/r. */
static void hk_accel(const SystemClass *sys, const double *p, double t, const double *q, double *a)
{
    (void)sys;
    (void)t;
    double r2 = q[0] * q[0] + q[1] * q[1], r = sqrt(r2);
    double c = -(p[P_H] + p[P_K] / r2) / (r2 * r);
    a[0] = c * q[0];
    a[1] = c * q[1];
}

static void hk_rhs(const SystemClass *sys, const double *p, double t, const double *y, double *dydt)
{
    (void)sys;
    dydt[S_X] = y[S_VX];
    dydt[S_Y] = y[S_VY];
    hk_accel(sys, p, t, y, dydt + S_VX);
}

static void hk_derived_fn(const SystemClass *sys, const double *p, double t, const double *y,
                          double *out)
{
    (void)sys;
    (void)t;
    double r = hypot(y[S_X], y[S_Y]);
    planar_central_derived(y, -p[P_H] / r - p[P_K] / (3.0 * r * r * r), out);
}

/* r' rising through 0 at periapsis, falling at apoapsis; r - r_stop falling at the centre. */
static void hk_events_fn(const SystemClass *sys, const double *p, double t, const double *y,
                         double *g)
{
    (void)sys;
    (void)t;
    planar_apsis_events(y, p[P_RSTOP], g);
}

/* Default: on the +x axis at a = 2 sqrt(k/h) (the stable side; a = 1 m when k = 0), moving
 * counter-clockwise at 0.97 of the circular speed sqrt(h/a + k/a^3). */
static void hk_init(const SystemClass *sys, const double *p, double *y0)
{
    (void)sys;
    double h = p[P_H], k = p[P_K];
    double a = k > 0.0 ? 2.0 * sqrt(k / h) : 1.0;
    y0[S_X] = a;
    y0[S_Y] = 0.0;
    y0[S_VX] = 0.0;
    y0[S_VY] = 0.97 * sqrt(h / a + k / (a * a * a));
}

/* The conserved energy: its scale is the larger of the kinetic and potential energies. */
static void hk_invariants(const SystemClass *sys, const double *p, double t, const double *y,
                          double *scale)
{
    scale[0] = system_energy_scale(sys, p, t, y, 0, 2, 2, 0.0);
}

const SystemClass sys_central_h_k = {
    .name = "central_h_k",
    .doc = "planar orbit under the attraction h/r^2 + k/r^4 per unit mass",
    .catalog_id = "S-83",
    .n_param = COUNT_OF(hk_params),
    .params = hk_params,
    .n_state = COUNT_OF(hk_state),
    .state = hk_state,
    .n_derived = COUNT_OF(hk_derived),
    .derived_vars = hk_derived,
    .n_event = COUNT_OF(hk_events),
    .event_defs = hk_events,
    .rhs = hk_rhs,
    .accel = hk_accel,
    .derived = hk_derived_fn,
    .invariants = hk_invariants,
    .events = hk_events_fn,
    .validate = NULL,
    .init = hk_init,
    .view_x = S_X,
    .view_y = S_Y,
    .phase_q = 4 + D_R,
    .phase_p = 4 + D_RDOT, /* (r, r') */
};
