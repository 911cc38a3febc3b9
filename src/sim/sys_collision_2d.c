/* sys_collision_2d.c - S-63 (with S-62's rule): an oblique collision of two smooth discs in a
 * plane. Disc 1 comes in along +x with speed u at impact parameter b; disc 2 is at rest. At the
 * event "contact" the apply slot gives both the impulse along the line of centres (restitution e).
 */
#include <math.h>
#include <stddef.h>

#include "core/countof.h"
#include "sim/system.h"

enum { P_M1, P_M2, P_E, P_R1, P_R2, P_U, P_B };
enum { S_X1, S_Y1, S_X2, S_Y2, S_VX1, S_VY1, S_VX2, S_VY2 };

static const SysParam c2d_params[] = {
    {"m1", "kg", 1.0, 1e-30, 1e30, "mass of the incoming disc 1"},
    {"m2", "kg", 2.0, 1e-30, 1e30, "mass of the target disc 2 (initially at rest)"},
    {"e", "1", 1.0, 0.0, 1.0, "coefficient of restitution along the line of centres"},
    {"r1", "m", 0.5, 1e-9, 1e9, "radius of disc 1"},
    {"r2", "m", 0.5, 1e-9, 1e9, "radius of disc 2"},
    {"u", "m/s", 1.0, 0.0, 1e8, "initial speed of disc 1, along +x (the default state)"},
    {"b", "m", 0.5, -1e9, 1e9, "impact parameter: disc 1's initial height above disc 2"},
};

static const SysVar c2d_state[] = {
    {"x1", "m", "centre of disc 1, x"},      {"y1", "m", "centre of disc 1, y"},
    {"x2", "m", "centre of disc 2, x"},      {"y2", "m", "centre of disc 2, y"},
    {"vx1", "m/s", "velocity of disc 1, x"}, {"vy1", "m/s", "velocity of disc 1, y"},
    {"vx2", "m/s", "velocity of disc 2, x"}, {"vy2", "m/s", "velocity of disc 2, y"},
};

static const SysVar c2d_derived[] = {
    {"Px", "kg m/s", "total momentum, x"},
    {"Py", "kg m/s", "total momentum, y"},
    {"T", "J", "total kinetic energy"},
    {"x_cm", "m", "centre of mass, x"},
    {"y_cm", "m", "centre of mass, y"},
    {"dist", "m", "distance between the centres (contact at r1 + r2)"},
    {"theta1", "rad", "direction of disc 1's velocity from +x (its lab scattering angle)"},
    {"theta2", "rad", "direction of disc 2's velocity from +x (0 while at rest)"},
};

static const SysEvent c2d_events[] = {
    {"contact", -1, 0},
};

/* Free motion between collisions. */
static void c2d_accel(const SystemClass *sys, const double *p, double t, const double *q, double *a)
{
    (void)sys;
    (void)p, (void)t, (void)q;
    for (int i = 0; i < 4; i++)
        a[i] = 0.0;
}

static void c2d_rhs(const SystemClass *sys, const double *p, double t, const double *y,
                    double *dydt)
{
    (void)sys;
    for (int i = 0; i < 4; i++)
        dydt[i] = y[4 + i];
    c2d_accel(sys, p, t, y, dydt + 4);
}

static void c2d_derived_fn(const SystemClass *sys, const double *p, double t, const double *y,
                           double *out)
{
    (void)sys;
    (void)t;
    double m1 = p[P_M1], m2 = p[P_M2];
    double vx1 = y[S_VX1], vy1 = y[S_VY1], vx2 = y[S_VX2], vy2 = y[S_VY2];
    out[0] = m1 * vx1 + m2 * vx2;
    out[1] = m1 * vy1 + m2 * vy2;
    out[2] = 0.5 * (m1 * (vx1 * vx1 + vy1 * vy1) + m2 * (vx2 * vx2 + vy2 * vy2));
    out[3] = (m1 * y[S_X1] + m2 * y[S_X2]) / (m1 + m2);
    out[4] = (m1 * y[S_Y1] + m2 * y[S_Y2]) / (m1 + m2);
    out[5] = hypot(y[S_X2] - y[S_X1], y[S_Y2] - y[S_Y1]);
    out[6] = atan2(vy1, vx1);
    out[7] = atan2(vy2, vx2);
}

/* g: the distance left along the straight relative path to the contact point, s - sqrt(D^2 -
 * b^2), with rho = r1 - r2, w = v1 - v2, s = -rho.w/|w| (ahead of the closest approach) and b =
 * |rho x w|/|w| (the relative impact parameter), D = r1 + r2. It falls linearly through 0 at
 * contact and stays negative, so no step can jump over a short overlap (the gap |rho| - D would
 * turn positive again past the chord); a pair that misses (b >= D) or does not move relative to
 * the other keeps the true gap |rho| - D >= 0. */
static void c2d_events_fn(const SystemClass *sys, const double *p, double t, const double *y,
                          double *g)
{
    (void)sys;
    (void)t;
    double rx = y[S_X1] - y[S_X2], ry = y[S_Y1] - y[S_Y2];
    double wx = y[S_VX1] - y[S_VX2], wy = y[S_VY1] - y[S_VY2];
    double D = p[P_R1] + p[P_R2], w = hypot(wx, wy);
    double b = w > 0.0 ? fabs(rx * wy - ry * wx) / w : INFINITY;
    if (!(b < D)) {
        g[0] = hypot(rx, ry) - D;
        return;
    }
    g[0] = -(rx * wx + ry * wy) / w - sqrt(D * D - b * b);
}

/* The impulse J n along the unit vector n from centre 1 to centre 2: the normal relative velocity
 * w = (v1 - v2).n becomes -e w (Newton's rule), so J = (1 + e) mu w; the tangential components of
 * smooth discs do not change. Only an approaching pair (w > 0) collides. */
static int c2d_apply(const SystemClass *sys, const double *p, double t, double *y, int which)
{
    (void)sys;
    (void)t, (void)which;
    double m1 = p[P_M1], m2 = p[P_M2];
    double dx = y[S_X2] - y[S_X1], dy = y[S_Y2] - y[S_Y1], d = hypot(dx, dy);
    if (!(d > 0.0))
        return 0;
    double nx = dx / d, ny = dy / d;
    double w = (y[S_VX1] - y[S_VX2]) * nx + (y[S_VY1] - y[S_VY2]) * ny;
    if (!(w > 0.0))
        return 0;
    double J = (1.0 + p[P_E]) * m1 * m2 / (m1 + m2) * w;
    y[S_VX1] -= J / m1 * nx;
    y[S_VY1] -= J / m1 * ny;
    y[S_VX2] += J / m2 * nx;
    y[S_VY2] += J / m2 * ny;
    return 1;
}

/* Disc 2 at rest at the origin; disc 1 at height b, 2 (r1 + r2) to the left, moving at u. */
static void c2d_init(const SystemClass *sys, const double *p, double *y0)
{
    (void)sys;
    y0[S_X1] = -2.0 * (p[P_R1] + p[P_R2]);
    y0[S_Y1] = p[P_B];
    y0[S_X2] = 0.0;
    y0[S_Y2] = 0.0;
    y0[S_VX1] = p[P_U];
    y0[S_VY1] = 0.0;
    y0[S_VX2] = 0.0;
    y0[S_VY2] = 0.0;
}

const SystemClass sys_collision_2d = {
    .name = "collision_2d",
    .doc = "oblique collision of two smooth discs, the target at rest, impulse along the centres",
    .catalog_id = "S-63",
    .n_param = COUNT_OF(c2d_params),
    .params = c2d_params,
    .n_state = COUNT_OF(c2d_state),
    .state = c2d_state,
    .n_derived = COUNT_OF(c2d_derived),
    .derived_vars = c2d_derived,
    .n_event = COUNT_OF(c2d_events),
    .event_defs = c2d_events,
    .rhs = c2d_rhs,
    .accel = c2d_accel,
    .derived = c2d_derived_fn,
    .events = c2d_events_fn,
    .validate = NULL,
    .init = c2d_init,
    .apply = c2d_apply,
    .view_x = S_X1,
    .view_y = S_Y1,
    .phase_q = -1,
    .phase_p = -1, /* no phase portrait */
};
