/* sys_drag.c - S-51 to S-57: a particle in a resisting medium, per unit mass, with the drag
 * R/m = c |v|^n against the velocity (n = 1 linear, c in 1/s; n = 2 quadratic, c in 1/m) and
 * gravity -g y (g = 0 for horizontal motion). State (x, y, vx, vy); events at the apex (vy falls
 * through 0) and the landing (y falls through 0, terminal). Not separable: drag needs v. */
#include <math.h>

#include "core/countof.h"
#include "sim/system.h"

enum { P_C, P_N, P_G, P_U, P_ALPHA };
enum { S_X, S_Y, S_VX, S_VY };

static const SysParam drag_params[] = {
    {"c", "1/s, 1/m", 0.1, 0.0, 1e6,
     "drag per unit mass and speed^n: 1/s for n = 1, 1/m for n = 2"},
    {"n", "1", 1.0, 1.0, 3.0, "drag law exponent: 1 linear (R = m c v), 2 quadratic (m c v^2)"},
    {"g", "m/s^2", 9.8, 0.0, 1e6, "gravitational acceleration (along -y; 0 = horizontal)"},
    {"u", "m/s", 20.0, 0.0, 1e8, "launch speed of the default initial state"},
    {"alpha", "rad", 0.7853981633974483, -1.5707963267948966, 1.5707963267948966,
     "launch elevation above the horizontal of the default initial state"},
};

static const SysVar drag_state[] = {
    {"x", "m", "horizontal position"},
    {"y", "m", "height above the launch point"},
    {"vx", "m/s", "horizontal velocity"},
    {"vy", "m/s", "vertical velocity"},
};

static const SysVar drag_derived[] = {
    {"speed", "m/s", "speed |v|"},
    {"E", "J/kg", "specific mechanical energy |v|^2/2 + g y (dissipated by drag)"},
    {"vt", "m/s", "terminal speed (g/c)^(1/n) (inf when c = 0)"},
    {"Pd", "W/kg", "drag power per unit mass -c |v|^(n+1), the rate of change of E"},
};

static const SysEvent drag_events[] = {
    {"apex", -1, 0},    /* vy falls through 0 */
    {"landing", -1, 1}, /* y falls through 0: back at the launch height */
};

/* c |v|^(n-1): the drag deceleration per unit velocity; exact for n = 1 and n = 2. */
static double drag_k(const double *p, double speed)
{
    double n = p[P_N];
    if (n == 1.0)
        return p[P_C];
    if (n == 2.0)
        return p[P_C] * speed;
    return p[P_C] * pow(speed, n - 1.0);
}

static void drag_rhs(const SystemClass *sys, const double *p, double t, const double *y,
                     double *dydt)
{
    (void)sys;
    (void)t;
    double k = drag_k(p, hypot(y[S_VX], y[S_VY]));
    dydt[S_X] = y[S_VX];
    dydt[S_Y] = y[S_VY];
    dydt[S_VX] = -k * y[S_VX];
    dydt[S_VY] = -p[P_G] - k * y[S_VY];
}

static void drag_derived_fn(const SystemClass *sys, const double *p, double t, const double *y,
                            double *out)
{
    (void)sys;
    (void)t;
    double s = hypot(y[S_VX], y[S_VY]), c = p[P_C];
    out[0] = s;
    out[1] = 0.5 * s * s + p[P_G] * y[S_Y];
    out[2] = c > 0.0 ? pow(p[P_G] / c, 1.0 / p[P_N]) : INFINITY;
    out[3] = -drag_k(p, s) * s * s;
}

static void drag_events_fn(const SystemClass *sys, const double *p, double t, const double *y,
                           double *g)
{
    (void)sys;
    (void)p;
    (void)t;
    g[0] = y[S_VY];
    g[1] = y[S_Y];
}

/* Launch from the origin with speed u at elevation alpha. */
static void drag_init(const SystemClass *sys, const double *p, double *y0)
{
    (void)sys;
    y0[S_X] = 0.0;
    y0[S_Y] = 0.0;
    y0[S_VX] = p[P_U] * cos(p[P_ALPHA]);
    y0[S_VY] = p[P_U] * sin(p[P_ALPHA]);
}

const SystemClass sys_drag = {
    .name = "drag",
    .doc = "motion under gravity in a resisting medium, linear or quadratic drag",
    .catalog_id = "S-57",
    .n_param = COUNT_OF(drag_params),
    .params = drag_params,
    .n_state = COUNT_OF(drag_state),
    .state = drag_state,
    .n_derived = COUNT_OF(drag_derived),
    .derived_vars = drag_derived,
    .n_event = COUNT_OF(drag_events),
    .event_defs = drag_events,
    .rhs = drag_rhs,
    .accel = NULL, /* the drag force depends on v */
    .derived = drag_derived_fn,
    .events = drag_events_fn,
    .validate = NULL,
    .init = drag_init,
    .view_x = S_X,
    .view_y = S_Y,
    .phase_q = -1,
    .phase_p = -1, /* a 2-D path; plot v against t or x instead */
};
