/* sys_log_spiral.c - S-81: the logarithmic-spiral orbit r = r0 e^(k theta) under the inverse-cube
 * attraction f = -h^2 (1 + k^2)/r^3 per unit mass, h the angular momentum per unit mass. The
 * default state starts on the spiral at theta = 0; its energy is exactly zero, r^2 = r0^2 + 2 k h
 * t. */
#include <math.h>
#include <stdio.h>

#include "core/countof.h"
#include "sim/system.h"

enum { P_R0, P_K, P_H, P_RSTOP };
enum { S_X, S_Y, S_VX, S_VY };
enum { D_E, D_L, D_R, D_RDOT, D_THETA };

static const SysParam spiral_params[] = {
    {"r0", "m", 1.0, 1e-30, 1e30, "radius of the spiral at theta = 0"},
    {"k", "1", -0.15, -20.0, 20.0, "spiral rate d ln r / d theta (< 0 winds inward)"},
    {"h", "m^2/s", 1.0, 1e-30, 1e30, "angular momentum per unit mass r^2 theta' (> 0)"},
    {"r_stop", "m", 0.02, 0.0, 1e30, "radius of the terminal event 'centre' (0: none)"},
};

static const SysVar spiral_state[] = {
    {"x", "m", "position, x"},
    {"y", "m", "position, y"},
    {"vx", "m/s", "velocity, x"},
    {"vy", "m/s", "velocity, y"},
};

static const SysVar spiral_derived[] = {
    {"E", "J/kg", "specific energy v^2/2 - h^2 (1 + k^2)/(2 r^2) (zero on the spiral)"},
    {"L", "m^2/s", "specific angular momentum x vy - y vx (= h)"},
    {"r", "m", "distance from the centre"},
    {"rdot", "m/s", "radial velocity r.v / r (= k h / r on the spiral)"},
    {"theta", "rad", "polar angle atan2(y, x) in (-pi, pi]"},
};

static const SysEvent spiral_events[] = {
    {"centre", -1, 1},
};

/* a = -h^2 (1 + k^2) (x, y) / r^4. */
static void spiral_accel(const SystemClass *sys, const double *p, double t, const double *q,
                         double *a)
{
    (void)sys;
    (void)t;
    double h = p[P_H], k = p[P_K], r2 = q[0] * q[0] + q[1] * q[1];
    double c = -h * h * (1.0 + k * k) / (r2 * r2);
    a[0] = c * q[0];
    a[1] = c * q[1];
}

static void spiral_rhs(const SystemClass *sys, const double *p, double t, const double *y,
                       double *dydt)
{
    (void)sys;
    dydt[S_X] = y[S_VX];
    dydt[S_Y] = y[S_VY];
    spiral_accel(sys, p, t, y, dydt + S_VX);
}

static void spiral_derived_fn(const SystemClass *sys, const double *p, double t, const double *y,
                              double *out)
{
    (void)sys;
    (void)t;
    double h = p[P_H], k = p[P_K], r = hypot(y[S_X], y[S_Y]);
    double v2 = y[S_VX] * y[S_VX] + y[S_VY] * y[S_VY];
    out[D_E] = 0.5 * v2 - 0.5 * h * h * (1.0 + k * k) / (r * r);
    out[D_L] = y[S_X] * y[S_VY] - y[S_Y] * y[S_VX];
    out[D_R] = r;
    out[D_RDOT] = (y[S_X] * y[S_VX] + y[S_Y] * y[S_VY]) / r;
    out[D_THETA] = atan2(y[S_Y], y[S_X]);
}

/* r - r_stop falling through 0: the inward spiral nears the centre. */
static void spiral_events_fn(const SystemClass *sys, const double *p, double t, const double *y,
                             double *g)
{
    (void)sys;
    (void)t;
    g[0] = hypot(y[S_X], y[S_Y]) - p[P_RSTOP];
}

static int spiral_validate(const SystemClass *sys, const double *p, char *err, size_t errsz)
{
    (void)sys;
    if (!(p[P_RSTOP] < p[P_R0])) {
        snprintf(err, errsz, "r_stop = %.6g m must be below r0 = %.6g m", p[P_RSTOP], p[P_R0]);
        return -1;
    }
    return 0;
}

/* On the spiral at theta = 0: r = r0, theta' = h/r0^2, r' = k r theta' = k h / r0. */
static void spiral_init(const SystemClass *sys, const double *p, double *y0)
{
    (void)sys;
    y0[S_X] = p[P_R0];
    y0[S_Y] = 0.0;
    y0[S_VX] = p[P_K] * p[P_H] / p[P_R0];
    y0[S_VY] = p[P_H] / p[P_R0];
}

/* The conserved energy: its scale is the larger of the kinetic and potential energies. */
static void spiral_invariants(const SystemClass *sys, const double *p, double t, const double *y,
                              double *scale)
{
    scale[0] = system_energy_scale(sys, p, t, y, 0, 2, 2, 0.0);
}

const SystemClass sys_log_spiral = {
    .name = "log_spiral",
    .doc = "logarithmic-spiral orbit under an inverse-cube central attraction",
    .catalog_id = "S-81",
    .n_param = COUNT_OF(spiral_params),
    .params = spiral_params,
    .n_state = COUNT_OF(spiral_state),
    .state = spiral_state,
    .n_derived = COUNT_OF(spiral_derived),
    .derived_vars = spiral_derived,
    .n_event = COUNT_OF(spiral_events),
    .event_defs = spiral_events,
    .rhs = spiral_rhs,
    .accel = spiral_accel,
    .derived = spiral_derived_fn,
    .invariants = spiral_invariants,
    .events = spiral_events_fn,
    .validate = spiral_validate,
    .init = spiral_init,
    .view_x = S_X,
    .view_y = S_Y,
    .phase_q = 4 + D_R,
    .phase_p = 4 + D_RDOT, /* (r, r') */
};
