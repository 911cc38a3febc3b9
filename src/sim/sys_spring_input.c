/* sys_spring_input.c - S-94 (and S-93 with u0 = 0): the slides' mass-spring with an input force,
 * m x'' + k x = u(t), u a constant step u0 or a sinusoid u0 sin(wu t). State (x, v); separable,
 * so the symplectic methods run it. S-93's printed "m x'' - k x = 0" is corrected to + k x. */
#include <math.h>
#include <stddef.h>

#include "core/countof.h"
#include "sim/system.h"

enum { P_M, P_K, P_U0, P_WU };
enum { S_X, S_V };

static const SysParam spring_params[] = {
    {"m", "kg", 1.0, 1e-12, 1e12, "mass"},
    {"k", "N/m", 4.0, 1e-12, 1e12, "spring constant"},
    {"u0", "N", 1.0, -1e12, 1e12, "input force: step height, or sinusoid amplitude (0: S-93)"},
    {"wu", "rad/s", 0.0, 0.0, 1e6, "input angular frequency: u = u0 sin(wu t); 0 = a step u0"},
};

static const SysVar spring_state[] = {
    {"x", "m", "displacement from the unstretched length"},
    {"v", "m/s", "velocity"},
};

static const SysVar spring_derived[] = {
    {"E", "J", "energy m v^2/2 + k x^2/2 (changes by the input's work)"},
    {"u", "N", "input force u(t)"},
    {"x_eq", "m", "instantaneous equilibrium u(t)/k"},
    {"E_eq", "J",
     "energy about the shifted equilibrium, m v^2/2 + k (x - u/k)^2/2 "
     "(conserved for a step)"},
};

static const SysEvent spring_events[] = {
    {"peak", -1, 0}, /* v falls through 0: a maximum of x */
};

/* The input force at t: the constant u0 (a step applied at the start of the run) when wu = 0. */
static double spring_u(const double *p, double t)
{
    return p[P_WU] == 0.0 ? p[P_U0] : p[P_U0] * sin(p[P_WU] * t);
}

static void spring_accel(const SystemClass *sys, const double *p, double t, const double *q,
                         double *a)
{
    (void)sys;
    a[0] = (spring_u(p, t) - p[P_K] * q[S_X]) / p[P_M];
}

static void spring_rhs(const SystemClass *sys, const double *p, double t, const double *y,
                       double *dydt)
{
    (void)sys;
    dydt[S_X] = y[S_V];
    spring_accel(sys, p, t, y, dydt + S_V);
}

static void spring_derived_fn(const SystemClass *sys, const double *p, double t, const double *y,
                              double *out)
{
    (void)sys;
    double m = p[P_M], k = p[P_K], u = spring_u(p, t), x = y[S_X], v = y[S_V];
    double xe = u / k;
    out[0] = 0.5 * m * v * v + 0.5 * k * x * x;
    out[1] = u;
    out[2] = xe;
    out[3] = 0.5 * m * v * v + 0.5 * k * (x - xe) * (x - xe);
}

static void spring_events_fn(const SystemClass *sys, const double *p, double t, const double *y,
                             double *g)
{
    (void)sys;
    (void)p;
    (void)t;
    g[0] = y[S_V];
}

/* Default: at rest at the unstretched length when the input starts. */
static void spring_init(const SystemClass *sys, const double *p, double *y0)
{
    (void)sys;
    (void)p;
    y0[S_X] = 0.0;
    y0[S_V] = 0.0;
}

const SystemClass sys_spring_input = {
    .name = "spring_input",
    .doc = "mass-spring m x'' + k x = u(t) with a step or sinusoidal input force (S-93: u0 = 0)",
    .catalog_id = "S-94",
    .n_param = COUNT_OF(spring_params),
    .params = spring_params,
    .n_state = COUNT_OF(spring_state),
    .state = spring_state,
    .n_derived = COUNT_OF(spring_derived),
    .derived_vars = spring_derived,
    .n_event = COUNT_OF(spring_events),
    .event_defs = spring_events,
    .rhs = spring_rhs,
    .accel = spring_accel,
    .derived = spring_derived_fn,
    .events = spring_events_fn,
    .validate = NULL,
    .init = spring_init,
    .view_x = S_X,
    .view_y = -1,
    .phase_q = S_X,
    .phase_p = S_V,
};
