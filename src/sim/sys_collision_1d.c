/* sys_collision_1d.c - S-60, S-62: two spheres moving freely on a line collide with restitution
 * coefficient e. State (x1, x2, v1, v2); at the event "contact" (the gap closes) the apply slot
 * applies Newton's rule v1f - v2f = -e (v1i - v2i) with the momentum conserved. */
#include <math.h>
#include <stddef.h>

#include "core/countof.h"
#include "sim/system.h"

enum { P_M1, P_M2, P_E, P_R1, P_R2 };
enum { S_X1, S_X2, S_V1, S_V2 };

static const SysParam c1d_params[] = {
    {"m1", "kg", 1.0, 1e-30, 1e30, "mass of sphere 1"},
    {"m2", "kg", 2.0, 1e-30, 1e30, "mass of sphere 2"},
    {"e", "1", 0.8, 0.0, 1.0, "coefficient of restitution (1 elastic, 0 perfectly inelastic)"},
    {"r1", "m", 0.1, 0.0, 1e9, "radius of sphere 1"},
    {"r2", "m", 0.15, 0.0, 1e9, "radius of sphere 2"},
};

static const SysVar c1d_state[] = {
    {"x1", "m", "centre of sphere 1"},
    {"x2", "m", "centre of sphere 2"},
    {"v1", "m/s", "velocity of sphere 1"},
    {"v2", "m/s", "velocity of sphere 2"},
};

static const SysVar c1d_derived[] = {
    {"P", "kg m/s", "total momentum m1 v1 + m2 v2"},
    {"T", "J", "total kinetic energy"},
    {"x_cm", "m", "centre of mass"},
    {"v_cm", "m/s", "velocity of the centre of mass"},
    {"gap", "m", "distance between the surfaces, x2 - x1 - r1 - r2 (sphere 1 on the left)"},
};

static const SysEvent c1d_events[] = {
    {"contact", -1, 0},
};

/* Free motion between collisions. */
static void c1d_accel(const SystemClass *sys, const double *p, double t, const double *q, double *a)
{
    (void)sys;
    (void)p, (void)t, (void)q;
    a[0] = 0.0;
    a[1] = 0.0;
}

static void c1d_rhs(const SystemClass *sys, const double *p, double t, const double *y,
                    double *dydt)
{
    (void)sys;
    dydt[S_X1] = y[S_V1];
    dydt[S_X2] = y[S_V2];
    c1d_accel(sys, p, t, y, dydt + S_V1);
}

static void c1d_derived_fn(const SystemClass *sys, const double *p, double t, const double *y,
                           double *out)
{
    (void)sys;
    (void)t;
    double m1 = p[P_M1], m2 = p[P_M2], v1 = y[S_V1], v2 = y[S_V2];
    out[0] = m1 * v1 + m2 * v2;
    out[1] = 0.5 * (m1 * v1 * v1 + m2 * v2 * v2);
    out[2] = (m1 * y[S_X1] + m2 * y[S_X2]) / (m1 + m2);
    out[3] = out[0] / (m1 + m2);
    out[4] = y[S_X2] - y[S_X1] - p[P_R1] - p[P_R2];
}

/* g = the gap; it falls through 0 when the spheres touch. */
static void c1d_events_fn(const SystemClass *sys, const double *p, double t, const double *y,
                          double *g)
{
    (void)sys;
    (void)t;
    g[0] = y[S_X2] - y[S_X1] - p[P_R1] - p[P_R2];
}

/* Newton's rule with momentum conservation: in the CM frame each velocity reverses and shrinks by
 * e, v_if = v_cm - e (v_ii - v_cm). Only an approaching pair (v1 > v2) collides. */
static int c1d_apply(const SystemClass *sys, const double *p, double t, double *y, int which)
{
    (void)sys;
    (void)t, (void)which;
    double m1 = p[P_M1], m2 = p[P_M2], e = p[P_E];
    double v1 = y[S_V1], v2 = y[S_V2];
    if (!(v1 > v2))
        return 0;
    double vc = (m1 * v1 + m2 * v2) / (m1 + m2);
    y[S_V1] = vc - e * (v1 - vc);
    y[S_V2] = vc - e * (v2 - vc);
    return 1;
}

/* Sphere 1 at the origin moving at 1 m/s towards sphere 2 at rest, 1 m away. */
static void c1d_init(const SystemClass *sys, const double *p, double *y0)
{
    (void)sys;
    y0[S_X1] = 0.0;
    y0[S_X2] = 1.0 + p[P_R1] + p[P_R2];
    y0[S_V1] = 1.0;
    y0[S_V2] = 0.0;
}

const SystemClass sys_collision_1d = {
    .name = "collision_1d",
    .doc = "two spheres on a line colliding with restitution coefficient e",
    .catalog_id = "S-62",
    .n_param = COUNT_OF(c1d_params),
    .params = c1d_params,
    .n_state = COUNT_OF(c1d_state),
    .state = c1d_state,
    .n_derived = COUNT_OF(c1d_derived),
    .derived_vars = c1d_derived,
    .n_event = COUNT_OF(c1d_events),
    .event_defs = c1d_events,
    .rhs = c1d_rhs,
    .accel = c1d_accel,
    .derived = c1d_derived_fn,
    .events = c1d_events_fn,
    .validate = NULL,
    .init = c1d_init,
    .apply = c1d_apply,
    .view_x = S_X1,
    .view_y = -1,
    .phase_q = S_X1,
    .phase_p = S_V1,
};
