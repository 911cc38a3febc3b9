/* sys_leaking_box.c - S-66: a box of sand sliding down a smooth incline while the sand leaks
 * out at the rate c. model 1: the sand leaves with the box's velocity (m v' = m g sin(theta));
 * model 2: the sand is left at rest on the ground (d(m v)/dt = m g sin(theta)). x points down. */
#include <math.h>
#include <stdio.h>

#include "core/countof.h"
#include "sim/system.h"

enum { P_G, P_THETA, P_M0, P_MBOX, P_C, P_MODEL };
enum { S_X, S_V, S_M };
enum { D_P, D_K, D_SAND, D_XW, D_YW };

static const SysParam leak_params[] = {
    {"g", "m/s^2", 9.8, 0.0, 1e6, "gravitational acceleration"},
    {"theta", "rad", 0.5235987755982988, 0.0, 1.5707963267948966, "inclination of the plane"},
    {"m0", "kg", 10.0, 1e-9, 1e9, "initial mass, box and sand (the default initial m)"},
    {"m_box", "kg", 2.0, 1e-9, 1e9, "mass of the empty box (< m0)"},
    {"c", "kg/s", 2.0, 0.0, 1e9, "rate at which the sand leaks out"},
    {"model", "1", 2.0, 1.0, 2.0,
     "1: sand leaves with the box's velocity; 2: sand is left at rest in the ground frame"},
};

static const SysVar leak_state[] = {
    {"x", "m", "distance down the slope"},
    {"v", "m/s", "velocity down the slope"},
    {"m", "kg", "mass of the box and the sand still in it"},
};

static const SysVar leak_derived[] = {
    {"p", "kg m/s", "momentum of the box and its sand, m v"},
    {"K", "J", "kinetic energy of the box and its sand, m v^2/2"},
    {"sand", "kg", "sand left in the box, m - m_box"},
    {"xw", "m", "horizontal position in the world (slope falling to the right)"},
    {"yw", "m", "height relative to the start"},
};

static const SysEvent leak_events[] = {
    {"empty", -1, 1}, /* the last sand leaves: m falls to m_box */
};

static void leak_rhs(const SystemClass *sys, const double *p, double t, const double *y,
                     double *dydt)
{
    (void)sys;
    (void)t;
    double c = p[P_C], m = y[S_M];
    dydt[S_X] = y[S_V];
    dydt[S_V] = p[P_G] * sin(p[P_THETA]);
    /* model 2: the sand, brought to rest, pushes the box forward with the thrust c v */
    if (p[P_MODEL] > 1.5)
        dydt[S_V] += c * y[S_V] / m;
    dydt[S_M] = -c; /* the terminal event "empty" ends the run at m = m_box */
}

static void leak_derived_fn(const SystemClass *sys, const double *p, double t, const double *y,
                            double *out)
{
    (void)sys;
    (void)t;
    double m = y[S_M], v = y[S_V];
    out[D_P] = m * v;
    out[D_K] = 0.5 * m * v * v;
    out[D_SAND] = m - p[P_MBOX];
    out[D_XW] = y[S_X] * cos(p[P_THETA]);
    out[D_YW] = -y[S_X] * sin(p[P_THETA]);
}

static void leak_events_fn(const SystemClass *sys, const double *p, double t, const double *y,
                           double *g)
{
    (void)sys;
    (void)t;
    g[0] = y[S_M] - p[P_MBOX];
}

static int leak_validate(const SystemClass *sys, const double *p, char *err, size_t errsz)
{
    (void)sys;
    if (!(p[P_M0] > p[P_MBOX])) {
        snprintf(err, errsz, "m0 (%.6g kg) must exceed m_box (%.6g kg)", p[P_M0], p[P_MBOX]);
        return -1;
    }
    if (p[P_MODEL] != 1.0 && p[P_MODEL] != 2.0) {
        snprintf(err, errsz, "model must be 1 or 2, not %.6g", p[P_MODEL]);
        return -1;
    }
    return 0;
}

/* Default: from rest at the origin, full. */
static void leak_init(const SystemClass *sys, const double *p, double *y0)
{
    (void)sys;
    y0[S_X] = 0.0;
    y0[S_V] = 0.0;
    y0[S_M] = p[P_M0];
}

const SystemClass sys_leaking_box = {
    .name = "leaking_box",
    .doc = "box of sand leaking while it slides down a smooth incline, two leakage models",
    .catalog_id = "S-66",
    .n_param = COUNT_OF(leak_params),
    .params = leak_params,
    .n_state = COUNT_OF(leak_state),
    .state = leak_state,
    .n_derived = COUNT_OF(leak_derived),
    .derived_vars = leak_derived,
    .n_event = COUNT_OF(leak_events),
    .event_defs = leak_events,
    .rhs = leak_rhs,
    .accel = NULL, /* model 2's thrust c v / m depends on the velocity */
    .derived = leak_derived_fn,
    .events = leak_events_fn,
    .validate = leak_validate,
    .init = leak_init,
    .view_x = 3 + D_XW,
    .view_y = 3 + D_YW,
    .phase_q = S_X,
    .phase_p = S_V,
};
