/* sys_accretion.c - S-64: a body sweeping up matter at rest at the constant rate k (dm/dt = k),
 * d(m v)/dt = F + m g along x: a raindrop growing as it falls through a cloud (F = 0), or a craft
 * pushed by a constant force F through dust (g = 0). State (x, v, m); x along the force. */
#include <math.h>
#include <stddef.h>

#include "core/countof.h"
#include "sim/system.h"

enum { P_G, P_F, P_K };
enum { S_X, S_V, S_M };

static const SysParam accretion_params[] = {
    {"g", "m/s^2", 9.8, -1e3, 1e3, "gravity along +x (down for a falling drop)"},
    {"F", "N", 0.0, -1e12, 1e12, "constant applied force along +x"},
    {"k", "kg/s", 0.5, 0.0, 1e12, "accretion rate dm/dt of matter at rest"},
};

static const SysVar accretion_state[] = {
    {"x", "m", "distance travelled along +x (fallen, for a drop)"},
    {"v", "m/s", "velocity along +x"},
    {"m", "kg", "mass, m_0 + k t"},
};

static const SysVar accretion_derived[] = {
    {"p", "kg m/s", "momentum m v; dp/dt = F + m g"},
    {"a", "m/s^2", "acceleration (F + m g - k v) / m"},
    {"K", "J", "kinetic energy m v^2 / 2"},
    {"P_heat", "W", "power k v^2 / 2 turned into heat by the sticking collisions"},
};

/* dv/dt from d(m v)/dt = F + m g with dm/dt = k: m v' = F + m g - k v. */
static double accretion_acc(const double *p, const double *y)
{
    return (p[P_F] + y[S_M] * p[P_G] - p[P_K] * y[S_V]) / y[S_M];
}

static void accretion_rhs(const SystemClass *sys, const double *p, double t, const double *y,
                          double *dydt)
{
    (void)sys;
    (void)t;
    dydt[S_X] = y[S_V];
    dydt[S_V] = accretion_acc(p, y);
    dydt[S_M] = p[P_K];
}

static void accretion_derived_fn(const SystemClass *sys, const double *p, double t, const double *y,
                                 double *out)
{
    (void)sys;
    (void)t;
    double m = y[S_M], v = y[S_V];
    out[0] = m * v;
    out[1] = accretion_acc(p, y);
    out[2] = 0.5 * m * v * v;
    out[3] = 0.5 * p[P_K] * v * v;
}

/* A 1 kg body at rest at the origin. */
static void accretion_init(const SystemClass *sys, const double *p, double *y0)
{
    (void)sys;
    (void)p;
    y0[S_X] = 0.0;
    y0[S_V] = 0.0;
    y0[S_M] = 1.0;
}

const SystemClass sys_accretion = {
    .name = "accretion",
    .doc = "body sweeping up matter at rest at a constant rate, d(m v)/dt = F + m g",
    .catalog_id = "S-64",
    .n_param = COUNT_OF(accretion_params),
    .params = accretion_params,
    .n_state = COUNT_OF(accretion_state),
    .state = accretion_state,
    .n_derived = COUNT_OF(accretion_derived),
    .derived_vars = accretion_derived,
    .n_event = 0,
    .event_defs = NULL,
    .rhs = accretion_rhs,
    .accel = NULL, /* the acceleration depends on v and m */
    .derived = accretion_derived_fn,
    .events = NULL,
    .validate = NULL,
    .init = accretion_init,
    .apply = NULL,
    .view_x = -1,
    .view_y = S_X,
    .phase_q = S_X,
    .phase_p = S_V,
};
