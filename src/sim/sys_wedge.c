/* sys_wedge.c - S-86: a particle (mass m) sliding down the smooth face of a wedge (mass M, slope
 * theta, height h) free to move on a smooth floor. State (X, s, VX, vs): X the wedge's recoil,
 * positive opposite to the particle's horizontal motion, s the distance down the slope. */
#include <math.h>
#include <stdio.h>

#include "core/countof.h"
#include "sim/system.h"

enum { P_G, P_THETA, P_M, P_MW, P_H };
enum { S_X, S_S, S_VX, S_VS };
enum { D_N, D_P, D_XCM, D_XP, D_YP, D_XW, D_E };

static const SysParam wedge_params[] = {
    {"g", "m/s^2", 9.8, 0.0, 1e6, "gravitational acceleration"},
    {"theta", "rad", 0.5235987755982988, 0.01, 1.5, "slope of the wedge's face"},
    {"m", "kg", 1.0, 0.0, 1e9, "mass of the particle"},
    {"M", "kg", 3.0, 1e-9, 1e9, "mass of the wedge"},
    {"h", "m", 1.0, 1e-9, 1e9, "height of the wedge (the particle starts at its top, s = 0)"},
};

static const SysVar wedge_state[] = {
    {"X", "m", "wedge's displacement, positive opposite to the particle's horizontal motion"},
    {"s", "m", "particle's distance down the slope from the top"},
    {"VX", "m/s", "wedge's velocity X'"},
    {"vs", "m/s", "particle's velocity down the slope relative to the wedge, s'"},
};

static const SysVar wedge_derived[] = {
    {"N", "N", "normal force between particle and wedge"},
    {"P", "kg m/s", "horizontal momentum m (s' cos(theta) - X') - M X' (conserved)"},
    {"x_cm", "m", "horizontal position of the centre of mass (fixed when P = 0)"},
    {"xp", "m", "particle's horizontal position in the lab (the wedge's top at first at 0)"},
    {"yp", "m", "particle's height above the floor"},
    {"xw", "m", "position of the wedge's vertical back face in the lab, -X"},
    {"E", "J", "total energy T + V, V = -m g s sin(theta) (conserved)"},
};

static const SysEvent wedge_events[] = {
    {"bottom", -1, 1}, /* the particle reaches the foot of the slope, s = h / sin(theta) */
};

/* Both accelerations are constant: X'' and s'' of S-86. */
static void wedge_accel(const SystemClass *sys, const double *p, double t, const double *q,
                        double *acc)
{
    (void)sys;
    (void)t;
    (void)q;
    double g = p[P_G], m = p[P_M], M = p[P_MW], st = sin(p[P_THETA]), ct = cos(p[P_THETA]);
    double den = M + m * st * st;
    acc[0] = m * g * st * ct / den;
    acc[1] = (M + m) * g * st / den;
}

static void wedge_rhs(const SystemClass *sys, const double *p, double t, const double *y,
                      double *dydt)
{
    (void)sys;
    dydt[S_X] = y[S_VX];
    dydt[S_S] = y[S_VS];
    wedge_accel(sys, p, t, y, dydt + S_VX);
}

static void wedge_derived_fn(const SystemClass *sys, const double *p, double t, const double *y,
                             double *out)
{
    (void)sys;
    (void)t;
    double g = p[P_G], m = p[P_M], M = p[P_MW], st = sin(p[P_THETA]), ct = cos(p[P_THETA]);
    double vx = y[S_VX], vs = y[S_VS];
    out[D_N] = M * m * g * ct / (M + m * st * st);
    out[D_P] = m * (vs * ct - vx) - M * vx;
    out[D_XP] = -y[S_X] + y[S_S] * ct;
    out[D_YP] = p[P_H] - y[S_S] * st;
    out[D_XW] = -y[S_X];
    /* the wedge's centroid lies a third of its base from the back face */
    double xw_cm = -y[S_X] + p[P_H] * ct / (3.0 * st);
    out[D_XCM] = (m * out[D_XP] + M * xw_cm) / (m + M);
    out[D_E] = 0.5 * m * (vx * vx + vs * vs - 2.0 * vx * vs * ct) + 0.5 * M * vx * vx -
               m * g * y[S_S] * st;
}

static void wedge_events_fn(const SystemClass *sys, const double *p, double t, const double *y,
                            double *g)
{
    (void)sys;
    (void)t;
    g[0] = p[P_H] / sin(p[P_THETA]) - y[S_S];
}

/* Default: released from rest at the top, the wedge at rest. */
static void wedge_init(const SystemClass *sys, const double *p, double *y0)
{
    (void)sys;
    (void)p;
    y0[S_X] = 0.0;
    y0[S_S] = 0.0;
    y0[S_VX] = 0.0;
    y0[S_VS] = 0.0;
}

/* The conserved energy: its scale is the larger of the kinetic and potential energies,
 * at least m g h. */
static void wedge_invariants(const SystemClass *sys, const double *p, double t, const double *y,
                             double *scale)
{
    scale[D_E] = system_energy_scale(sys, p, t, y, D_E, 2, 2, p[P_M] * p[P_G] * p[P_H]);
}

const SystemClass sys_wedge = {
    .name = "wedge",
    .doc = "particle sliding down a smooth wedge that recoils on a smooth floor",
    .catalog_id = "S-86",
    .n_param = COUNT_OF(wedge_params),
    .params = wedge_params,
    .n_state = COUNT_OF(wedge_state),
    .state = wedge_state,
    .n_derived = COUNT_OF(wedge_derived),
    .derived_vars = wedge_derived,
    .n_event = COUNT_OF(wedge_events),
    .event_defs = wedge_events,
    .rhs = wedge_rhs,
    .accel = wedge_accel,
    .derived = wedge_derived_fn,
    .invariants = wedge_invariants,
    .events = wedge_events_fn,
    .validate = NULL,
    .init = wedge_init,
    .view_x = 4 + D_XP,
    .view_y = 4 + D_YP,
    .phase_q = S_S,
    .phase_p = S_VS,
};
