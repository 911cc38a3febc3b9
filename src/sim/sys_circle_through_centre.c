/* sys_circle_through_centre.c - S-82: the circular orbit r = 2a cos(theta) through the force
 * centre, under the attraction f = -8 h^2 a^2 / r^5 per unit mass (h the angular momentum per
 * unit mass). Starts at (2a, 0); the terminal event "centre" ends the run at r = r_stop. */
#include <math.h>
#include <stdio.h>

#include "core/countof.h"
#include "sim/system.h"

enum { P_A, P_H, P_RSTOP };
enum { S_X, S_Y, S_VX, S_VY };
enum { D_E, D_L, D_R, D_RDOT, D_THETA, D_DEV };

static const SysParam ctc_params[] = {
    {"a", "m", 1.0, 1e-30, 1e30, "radius of the circle (centred at (a, 0))"},
    {"h", "m^2/s", 1.0, 1e-30, 1e30, "angular momentum per unit mass r^2 theta'"},
    {"r_stop", "m", 0.02, 1e-30, 1e30, "radius of the terminal event 'centre' (> 0)"},
};

static const SysVar ctc_state[] = {
    {"x", "m", "position, x"},
    {"y", "m", "position, y"},
    {"vx", "m/s", "velocity, x"},
    {"vy", "m/s", "velocity, y"},
};

static const SysVar ctc_derived[] = {
    {"E", "J/kg", "specific energy v^2/2 - 2 h^2 a^2 / r^4 (zero on the circle)"},
    {"L", "m^2/s", "specific angular momentum x vy - y vx (= h)"},
    {"r", "m", "distance from the force centre"},
    {"rdot", "m/s", "radial velocity r.v / r"},
    {"theta", "rad", "polar angle atan2(y, x)"},
    {"dev", "m", "distance from the circle: |(x - a, y)| - a"},
};

static const SysEvent ctc_events[] = {
    {"centre", -1, 1},
};

/* a = -8 h^2 a^2 (x, y) / r^6. */
static void ctc_accel(const SystemClass *sys, const double *p, double t, const double *q,
                      double *acc)
{
    (void)sys;
    (void)t;
    double a = p[P_A], h = p[P_H], r2 = q[0] * q[0] + q[1] * q[1];
    double c = -8.0 * h * h * a * a / (r2 * r2 * r2);
    acc[0] = c * q[0];
    acc[1] = c * q[1];
}

static void ctc_rhs(const SystemClass *sys, const double *p, double t, const double *y,
                    double *dydt)
{
    (void)sys;
    dydt[S_X] = y[S_VX];
    dydt[S_Y] = y[S_VY];
    ctc_accel(sys, p, t, y, dydt + S_VX);
}

static void ctc_derived_fn(const SystemClass *sys, const double *p, double t, const double *y,
                           double *out)
{
    (void)sys;
    (void)t;
    double a = p[P_A], h = p[P_H], r = hypot(y[S_X], y[S_Y]), r2 = r * r;
    double v2 = y[S_VX] * y[S_VX] + y[S_VY] * y[S_VY];
    out[D_E] = 0.5 * v2 - 2.0 * h * h * a * a / (r2 * r2);
    out[D_L] = y[S_X] * y[S_VY] - y[S_Y] * y[S_VX];
    out[D_R] = r;
    out[D_RDOT] = (y[S_X] * y[S_VX] + y[S_Y] * y[S_VY]) / r;
    out[D_THETA] = atan2(y[S_Y], y[S_X]);
    out[D_DEV] = hypot(y[S_X] - a, y[S_Y]) - a;
}

/* r - r_stop falling through 0: the particle nears the force centre. */
static void ctc_events_fn(const SystemClass *sys, const double *p, double t, const double *y,
                          double *g)
{
    (void)sys;
    (void)t;
    g[0] = hypot(y[S_X], y[S_Y]) - p[P_RSTOP];
}

static int ctc_validate(const SystemClass *sys, const double *p, char *err, size_t errsz)
{
    (void)sys;
    if (!(p[P_RSTOP] < 2.0 * p[P_A])) {
        snprintf(err, errsz, "r_stop = %.6g m must be below the diameter 2a = %.6g m", p[P_RSTOP],
                 2.0 * p[P_A]);
        return -1;
    }
    return 0;
}

/* At the far point (2a, 0) moving counter-clockwise: theta' = h/(2a)^2, so v = h/(2a). */
static void ctc_init(const SystemClass *sys, const double *p, double *y0)
{
    (void)sys;
    y0[S_X] = 2.0 * p[P_A];
    y0[S_Y] = 0.0;
    y0[S_VX] = 0.0;
    y0[S_VY] = p[P_H] / (2.0 * p[P_A]);
}

/* The conserved energy: its scale is the larger of the kinetic and potential energies,
 * at least h^2 / (8 a^2), the potential at the far side r = 2a. */
static void ctc_invariants(const SystemClass *sys, const double *p, double t, const double *y,
                           double *scale)
{
    scale[0] =
        system_energy_scale(sys, p, t, y, 0, 2, 2, p[P_H] * p[P_H] / (8.0 * p[P_A] * p[P_A]));
}

const SystemClass sys_circle_through_centre = {
    .name = "circle_through_centre",
    .doc = "circular orbit through the force centre under an inverse-fifth attraction",
    .catalog_id = "S-82",
    .n_param = COUNT_OF(ctc_params),
    .params = ctc_params,
    .n_state = COUNT_OF(ctc_state),
    .state = ctc_state,
    .n_derived = COUNT_OF(ctc_derived),
    .derived_vars = ctc_derived,
    .n_event = COUNT_OF(ctc_events),
    .event_defs = ctc_events,
    .rhs = ctc_rhs,
    .accel = ctc_accel,
    .derived = ctc_derived_fn,
    .invariants = ctc_invariants,
    .events = ctc_events_fn,
    .validate = ctc_validate,
    .init = ctc_init,
    .view_x = S_X,
    .view_y = S_Y,
    .phase_q = 4 + D_R,
    .phase_p = 4 + D_RDOT, /* (r, r') */
};
