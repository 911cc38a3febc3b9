/* sys_rocket.c - S-65: a rocket burning fuel at the constant rate c (dm/dt = -c) with exhaust speed
 * v_e relative to it, m dv/dt = c v_e - m g, optionally launched vertically against gravity g.
 * State (y, v, m, burn); the event "burnout" (m = m_R) switches the engine off through apply. */
#include <math.h>
#include <stdio.h>

#include "core/countof.h"
#include "sim/system.h"

enum { P_C, P_VE, P_MR, P_MF, P_U0, P_G };
enum { S_Y, S_V, S_M, S_BURN };
enum { E_BURNOUT, E_APEX, E_LANDING };

static const SysParam rocket_params[] = {
    {"c", "kg/s", 30.0, 1e-12, 1e12, "fuel burn rate, dm/dt = -c while the engine fires"},
    {"v_e", "m/s", 2500.0, 0.0, 1e6, "exhaust speed relative to the rocket"},
    {"m_R", "kg", 1000.0, 1e-9, 1e12, "mass of the empty rocket (payload and structure)"},
    {"m_f", "kg", 3000.0, 0.0, 1e12, "mass of the fuel at t = 0"},
    {"u0", "m/s", 0.0, -1e8, 1e8, "initial speed (the default state's v)"},
    {"g", "m/s^2", 0.0, 0.0, 1e3, "gravity against the motion (vertical launch); 0 = free space"},
};

static const SysVar rocket_state[] = {
    {"y", "m", "distance travelled (height for a vertical launch)"},
    {"v", "m/s", "velocity"},
    {"m", "kg", "mass, m_R + m_f - c t until burnout, then m_R"},
    {"burn", "1", "1 while the engine fires, 0 after burnout"},
};

static const SysVar rocket_derived[] = {
    {"thrust", "N", "engine thrust c v_e while it fires, else 0"},
    {"a", "m/s^2", "acceleration (thrust - m g) / m"},
    {"p", "kg m/s", "momentum of the rocket m v"},
    {"K", "J", "kinetic energy of the rocket m v^2 / 2"},
    {"dv", "m/s", "ideal speed gain so far, v_e ln((m_R + m_f)/m)"},
};

static const SysEvent rocket_events[] = {
    {"burnout", -1, 0},
    {"apex", -1, 0},
    {"landing", -1, 1},
};

/* Acceleration (c v_e burn - m g) / m. Past burnout the integrator may try stages with m < m_R
 * before the event is located; the floor m_R / 2 keeps them finite and is never reached on the
 * accepted path, which stops burning at m = m_R exactly. */
static double rocket_acc(const double *p, const double *y)
{
    double m = fmax(y[S_M], 0.5 * p[P_MR]);
    return y[S_BURN] * p[P_C] * p[P_VE] / m - p[P_G];
}

static void rocket_rhs(const SystemClass *sys, const double *p, double t, const double *y,
                       double *dydt)
{
    (void)sys;
    (void)t;
    dydt[S_Y] = y[S_V];
    dydt[S_V] = rocket_acc(p, y);
    dydt[S_M] = -p[P_C] * y[S_BURN];
    dydt[S_BURN] = 0.0;
}

static void rocket_derived_fn(const SystemClass *sys, const double *p, double t, const double *y,
                              double *out)
{
    (void)sys;
    (void)t;
    double m = y[S_M], v = y[S_V];
    out[0] = y[S_BURN] * p[P_C] * p[P_VE];
    out[1] = rocket_acc(p, y);
    out[2] = m * v;
    out[3] = 0.5 * m * v * v;
    out[4] = p[P_VE] * log((p[P_MR] + p[P_MF]) / m);
}

/* burnout: m - m_R (the mass reaches the empty rocket's); apex: v; landing: y. */
static void rocket_events_fn(const SystemClass *sys, const double *p, double t, const double *y,
                             double *g)
{
    (void)sys;
    (void)t;
    g[E_BURNOUT] = y[S_M] - p[P_MR];
    g[E_APEX] = y[S_V];
    g[E_LANDING] = y[S_Y];
}

/* At burnout the engine stops: burn = 0, and the mass is set to m_R exactly. */
static int rocket_apply(const SystemClass *sys, const double *p, double t, double *y, int which)
{
    (void)sys;
    (void)t;
    if (which != E_BURNOUT || y[S_BURN] == 0.0)
        return 0;
    y[S_BURN] = 0.0;
    y[S_M] = p[P_MR];
    return 1;
}

/* A launch from rest against gravity needs a thrust above the initial weight. */
static int rocket_validate(const SystemClass *sys, const double *p, char *err, size_t errsz)
{
    (void)sys;
    double w = (p[P_MR] + p[P_MF]) * p[P_G], thrust = p[P_C] * p[P_VE];
    if (p[P_G] > 0.0 && p[P_U0] <= 0.0 && p[P_MF] > 0.0 && !(thrust > w)) {
        snprintf(err, errsz,
                 "thrust c v_e = %.6g N does not exceed the initial weight "
                 "(m_R + m_f) g = %.6g N: the rocket cannot lift off",
                 thrust, w);
        return -1;
    }
    return 0;
}

/* Start at y = 0 with speed u0, full of fuel, the engine firing (if there is fuel). */
static void rocket_init(const SystemClass *sys, const double *p, double *y0)
{
    (void)sys;
    y0[S_Y] = 0.0;
    y0[S_V] = p[P_U0];
    y0[S_M] = p[P_MR] + p[P_MF];
    y0[S_BURN] = p[P_MF] > 0.0 ? 1.0 : 0.0;
}

const SystemClass sys_rocket = {
    .name = "rocket",
    .doc = "rocket with constant burn rate and exhaust speed, optionally against gravity",
    .catalog_id = "S-65",
    .n_param = COUNT_OF(rocket_params),
    .params = rocket_params,
    .n_state = COUNT_OF(rocket_state),
    .state = rocket_state,
    .n_derived = COUNT_OF(rocket_derived),
    .derived_vars = rocket_derived,
    .n_event = COUNT_OF(rocket_events),
    .event_defs = rocket_events,
    .rhs = rocket_rhs,
    .accel = NULL, /* the acceleration depends on the mass, a state variable */
    .derived = rocket_derived_fn,
    .events = rocket_events_fn,
    .validate = rocket_validate,
    .init = rocket_init,
    .apply = rocket_apply,
    .view_x = -1,
    .view_y = S_Y,
    .phase_q = S_Y,
    .phase_p = S_V,
};
