/* sys_two_body.c - S-61: two point masses m1, m2 attracting each other with G m1 m2 / r^2, both
 * free. State: both positions, then both velocities (separable); derived: the centre of mass,
 * the relative distance, the total energy and angular momentum; apsis events of the relative orbit.
 */
#include <math.h>
#include <stddef.h>

#include "core/countof.h"
#include "sim/system.h"

enum { P_G, P_M1, P_M2 };
enum { S_X1, S_Y1, S_X2, S_Y2, S_VX1, S_VY1, S_VX2, S_VY2 };
enum { D_XC, D_YC, D_VXC, D_VYC, D_R, D_RDOT, D_E, D_L };

static const SysParam tb_params[] = {
    {"G", "m^3/(kg s^2)", 1.0, 1e-30, 1e30, "gravitational constant"},
    {"m1", "kg", 1.0, 1e-30, 1e30, "mass of body 1"},
    {"m2", "kg", 0.5, 1e-30, 1e30, "mass of body 2"},
};

static const SysVar tb_state[] = {
    {"x1", "m", "body 1 position, x"},    {"y1", "m", "body 1 position, y"},
    {"x2", "m", "body 2 position, x"},    {"y2", "m", "body 2 position, y"},
    {"vx1", "m/s", "body 1 velocity, x"}, {"vy1", "m/s", "body 1 velocity, y"},
    {"vx2", "m/s", "body 2 velocity, x"}, {"vy2", "m/s", "body 2 velocity, y"},
};

static const SysVar tb_derived[] = {
    {"xc", "m", "centre of mass, x: (m1 x1 + m2 x2)/(m1 + m2)"},
    {"yc", "m", "centre of mass, y"},
    {"vxc", "m/s", "centre-of-mass velocity, x (constant)"},
    {"vyc", "m/s", "centre-of-mass velocity, y (constant)"},
    {"r", "m", "distance between the bodies |r2 - r1|"},
    {"rdot", "m/s", "rate of change of r"},
    {"E", "J", "total energy: kinetic energies - G m1 m2 / r"},
    {"L", "kg m^2/s", "total angular momentum about the origin, z"},
};

static const SysEvent tb_events[] = {
    {"periapsis", +1, 0},
    {"apoapsis", -1, 0},
};

/* Each body accelerates towards the other: a1 = G m2 R / r^3, a2 = -G m1 R / r^3, R = r2 - r1. */
static void tb_accel(const SystemClass *sys, const double *p, double t, const double *q, double *a)
{
    (void)sys;
    (void)t;
    double dx = q[S_X2] - q[S_X1], dy = q[S_Y2] - q[S_Y1];
    double r2 = dx * dx + dy * dy, c = p[P_G] / (r2 * sqrt(r2));
    a[S_X1] = c * p[P_M2] * dx;
    a[S_Y1] = c * p[P_M2] * dy;
    a[S_X2] = -c * p[P_M1] * dx;
    a[S_Y2] = -c * p[P_M1] * dy;
}

static void tb_rhs(const SystemClass *sys, const double *p, double t, const double *y, double *dydt)
{
    (void)sys;
    for (int i = 0; i < 4; i++)
        dydt[i] = y[4 + i];
    tb_accel(sys, p, t, y, dydt + 4);
}

static void tb_derived_fn(const SystemClass *sys, const double *p, double t, const double *y,
                          double *out)
{
    (void)sys;
    (void)t;
    double m1 = p[P_M1], m2 = p[P_M2], M = m1 + m2;
    double dx = y[S_X2] - y[S_X1], dy = y[S_Y2] - y[S_Y1];
    double dvx = y[S_VX2] - y[S_VX1], dvy = y[S_VY2] - y[S_VY1], r = hypot(dx, dy);
    double k1 = y[S_VX1] * y[S_VX1] + y[S_VY1] * y[S_VY1];
    double k2 = y[S_VX2] * y[S_VX2] + y[S_VY2] * y[S_VY2];
    out[D_XC] = (m1 * y[S_X1] + m2 * y[S_X2]) / M;
    out[D_YC] = (m1 * y[S_Y1] + m2 * y[S_Y2]) / M;
    out[D_VXC] = (m1 * y[S_VX1] + m2 * y[S_VX2]) / M;
    out[D_VYC] = (m1 * y[S_VY1] + m2 * y[S_VY2]) / M;
    out[D_R] = r;
    out[D_RDOT] = (dx * dvx + dy * dvy) / r;
    out[D_E] = 0.5 * (m1 * k1 + m2 * k2) - p[P_G] * m1 * m2 / r;
    out[D_L] = m1 * (y[S_X1] * y[S_VY1] - y[S_Y1] * y[S_VX1]) +
               m2 * (y[S_X2] * y[S_VY2] - y[S_Y2] * y[S_VX2]);
}

/* g = r' of the relative orbit: periapsis where it rises through 0, apoapsis where it falls. */
static void tb_events_fn(const SystemClass *sys, const double *p, double t, const double *y,
                         double *g)
{
    (void)sys;
    (void)p;
    (void)t;
    double dx = y[S_X2] - y[S_X1], dy = y[S_Y2] - y[S_Y1];
    double rdot = (dx * (y[S_VX2] - y[S_VX1]) + dy * (y[S_VY2] - y[S_VY1])) / hypot(dx, dy);
    g[0] = rdot;
    g[1] = rdot;
}

/* Default: the centre of mass at rest at the origin; the relative orbit R = r2 - r1 an ellipse
 * with a = 1 m, e = 0.5, starting at periapsis on the +x axis, counter-clockwise. Each body sits
 * at r_i' = -+ (m_j / M) R about the centre of mass (8.16). */
static void tb_init(const SystemClass *sys, const double *p, double *y0)
{
    (void)sys;
    double m1 = p[P_M1], m2 = p[P_M2], M = m1 + m2, e = 0.5, a = 1.0;
    double q = a * (1.0 - e), v = sqrt(p[P_G] * M * (1.0 + e) / q);
    double f1 = m2 / M, f2 = m1 / M;
    y0[S_X1] = -f1 * q;
    y0[S_Y1] = 0.0;
    y0[S_X2] = f2 * q;
    y0[S_Y2] = 0.0;
    y0[S_VX1] = 0.0;
    y0[S_VY1] = -f1 * v;
    y0[S_VX2] = 0.0;
    y0[S_VY2] = f2 * v;
}

/* The conserved energy: its scale is the larger of the kinetic and potential energies. */
static void tb_invariants(const SystemClass *sys, const double *p, double t, const double *y,
                          double *scale)
{
    scale[D_E] = system_energy_scale(sys, p, t, y, D_E, 4, 4, 0.0);
}

const SystemClass sys_two_body = {
    .name = "two_body",
    .doc = "two masses orbiting their common centre of mass under mutual gravity",
    .catalog_id = "S-61",
    .n_param = COUNT_OF(tb_params),
    .params = tb_params,
    .n_state = COUNT_OF(tb_state),
    .state = tb_state,
    .n_derived = COUNT_OF(tb_derived),
    .derived_vars = tb_derived,
    .n_event = COUNT_OF(tb_events),
    .event_defs = tb_events,
    .rhs = tb_rhs,
    .accel = tb_accel,
    .derived = tb_derived_fn,
    .invariants = tb_invariants,
    .events = tb_events_fn,
    .validate = NULL,
    .init = tb_init,
    .view_x = S_X2,
    .view_y = S_Y2, /* the lighter body by default: the larger orbit */
    .phase_q = 8 + D_R,
    .phase_p = 8 + D_RDOT, /* (r, r') of the relative orbit */
};
