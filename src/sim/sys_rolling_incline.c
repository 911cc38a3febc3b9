/* sys_rolling_incline.c - S-69: a round body of radius a and k_c^2 = q a^2 (sphere 2/5, cylinder
 * 1/2, hoop 1) on a rough incline, friction mu. x and v point DOWN the slope; the regime (rolling,
 * slipping forward or backward) is a state variable switched by the apply slot at a grip. */
#include <math.h>
#include <stdio.h>

#include "core/countof.h"
#include "sim/system.h"

enum { P_G, P_THETA, P_MU, P_Q, P_A };
enum { S_X, S_V, S_PHI, S_OMEGA, S_MODE };
enum { D_U, D_E, D_F, D_MUC, D_XW, D_YW };

static const SysParam roll_params[] = {
    {"g", "m/s^2", 9.8, 0.0, 1e6, "gravitational acceleration"},
    {"theta", "rad", 0.5235987755982988, 0.0, 1.5, "inclination of the plane"},
    {"mu", "1", 0.3, 0.0, 100.0, "coefficient of friction (static = kinetic)"},
    {"q", "1", 0.4, 1e-3, 10.0, "k_c^2 / a^2: sphere 2/5, cylinder 1/2, hoop 1"},
    {"a", "m", 0.1, 1e-6, 1e6, "radius"},
};

static const SysVar roll_state[] = {
    {"x", "m", "centre's position down the slope"},
    {"v", "m/s", "centre's velocity down the slope"},
    {"phi", "rad", "rotation angle, positive in the sense of rolling down"},
    {"omega", "rad/s", "angular velocity, positive in the sense of rolling down"},
    {"mode", "1",
     "regime: 0 rolling, +1 slipping with v > a omega, -1 with v < a omega "
     "(default from mu and mu_crit; set it when [initial] gives v != a omega)"},
};

static const SysVar roll_derived[] = {
    {"u", "m/s", "slip velocity of the contact point, v - a omega"},
    {"E", "J/kg", "energy per unit mass v^2/2 + q a^2 omega^2/2 - g x sin(theta)"},
    {"f", "m/s^2", "friction force per unit mass, up the slope"},
    {"mu_crit", "1", "least friction for pure rolling, tan(theta) / (1 + 1/q)"},
    {"xw", "m", "centre's horizontal position in the world (slope falling to the right)"},
    {"yw", "m", "centre's height relative to its start"},
};

static const SysEvent roll_events[] = {
    {"grip", -1, 0}, /* the slip velocity reaches 0: rolling starts, or the slip reverses */
};

static int roll_mode(const double *y)
{
    return y[S_MODE] > 0.5 ? 1 : y[S_MODE] < -0.5 ? -1 : 0;
}

static double roll_mu_crit(const double *p)
{
    return tan(p[P_THETA]) / (1.0 + 1.0 / p[P_Q]);
}

/* Friction per unit mass up the slope: what rolling needs, or mu g cos(theta) against the slip. */
static double roll_friction(const double *p, int mode)
{
    double g = p[P_G], q = p[P_Q];
    if (mode == 0)
        return g * sin(p[P_THETA]) * q / (1.0 + q);
    return mode * p[P_MU] * g * cos(p[P_THETA]);
}

static void roll_rhs(const SystemClass *sys, const double *p, double t, const double *y,
                     double *dydt)
{
    (void)sys;
    (void)t;
    int mode = roll_mode(y);
    double f = roll_friction(p, mode), a = p[P_A];
    dydt[S_X] = y[S_V];
    dydt[S_V] = p[P_G] * sin(p[P_THETA]) - f;
    dydt[S_PHI] = y[S_OMEGA];
    /* rolling: omega' = v'/a exactly; slipping: the friction torque f a / (q a^2) */
    dydt[S_OMEGA] = mode == 0 ? dydt[S_V] / a : f / (p[P_Q] * a);
    dydt[S_MODE] = 0.0;
}

static void roll_derived_fn(const SystemClass *sys, const double *p, double t, const double *y,
                            double *out)
{
    (void)sys;
    (void)t;
    double a = p[P_A], w = y[S_OMEGA], v = y[S_V];
    out[D_U] = v - a * w;
    out[D_E] = 0.5 * v * v + 0.5 * p[P_Q] * a * a * w * w - p[P_G] * y[S_X] * sin(p[P_THETA]);
    out[D_F] = roll_friction(p, roll_mode(y));
    out[D_MUC] = roll_mu_crit(p);
    out[D_XW] = y[S_X] * cos(p[P_THETA]);
    out[D_YW] = -y[S_X] * sin(p[P_THETA]);
}

/* While slipping, mode * u > 0 and falls to 0 at the grip; 1 (no crossing) while rolling. */
static void roll_events_fn(const SystemClass *sys, const double *p, double t, const double *y,
                           double *g)
{
    (void)sys;
    (void)t;
    int mode = roll_mode(y);
    g[0] = mode ? mode * (y[S_V] - p[P_A] * y[S_OMEGA]) : 1.0;
}

/* At a grip the body rolls on if mu >= mu_crit; else it slips forward (u' > 0 then). */
static int roll_apply(const SystemClass *sys, const double *p, double t, double *y, int which)
{
    (void)sys;
    (void)t;
    (void)which;
    y[S_OMEGA] = y[S_V] / p[P_A];
    y[S_MODE] = p[P_MU] >= roll_mu_crit(p) ? 0.0 : 1.0;
    return 1;
}

/* Default: released from rest at the origin, rolling when friction allows it. */
static void roll_init(const SystemClass *sys, const double *p, double *y0)
{
    (void)sys;
    y0[S_X] = 0.0;
    y0[S_V] = 0.0;
    y0[S_PHI] = 0.0;
    y0[S_OMEGA] = 0.0;
    y0[S_MODE] = p[P_MU] >= roll_mu_crit(p) ? 0.0 : 1.0;
}

/* A scene that sets v or omega but not the mode: slipping in the sense of v - a omega, or
 * rolling (when friction allows it) if they match. */
static void roll_settle(const SystemClass *sys, const double *p, double *y0, const int *given)
{
    (void)sys;
    if (given[S_MODE] || (!given[S_V] && !given[S_OMEGA]))
        return;
    double u = y0[S_V] - p[P_A] * y0[S_OMEGA];
    y0[S_MODE] = u > 0 ? 1.0 : u < 0 ? -1.0 : p[P_MU] >= roll_mu_crit(p) ? 0.0 : 1.0;
}

const SystemClass sys_rolling_incline = {
    .name = "rolling_incline",
    .doc = "sphere, cylinder or hoop rolling or slipping down a rough incline",
    .catalog_id = "S-69",
    .n_param = COUNT_OF(roll_params),
    .params = roll_params,
    .n_state = COUNT_OF(roll_state),
    .state = roll_state,
    .n_derived = COUNT_OF(roll_derived),
    .derived_vars = roll_derived,
    .n_event = COUNT_OF(roll_events),
    .event_defs = roll_events,
    .rhs = roll_rhs,
    .accel = NULL, /* the friction depends on the regime, i.e. on the sign of the slip */
    .derived = roll_derived_fn,
    .events = roll_events_fn,
    .validate = NULL,
    .init = roll_init,
    .settle = roll_settle,
    .apply = roll_apply,
    .view_x = 5 + D_XW,
    .view_y = 5 + D_YW,
    .phase_q = S_X,
    .phase_p = S_V,
};
