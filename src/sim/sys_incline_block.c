/* sys_incline_block.c - S-17 (with S-08): a block projected up a rough incline, kinetic friction
 * mu_k and static friction mu_s. x and v are measured UP the slope from the launch point; the
 * regime (sliding up, sliding down, at rest) is a state variable switched by the apply slot. */
#include <math.h>
#include <stdio.h>

#include "core/countof.h"
#include "sim/system.h"

enum { P_G, P_THETA, P_MUK, P_MUS };
enum { S_X, S_V, S_D, S_MODE };
enum { E_TOP, E_STOP, E_BACK };

static const SysParam block_params[] = {
    {"g", "m/s^2", 9.8, 0.0, 1e6, "gravitational acceleration"},
    {"theta", "rad", 0.5235987755982988, 0.0, 1.5, "inclination of the plane"},
    {"mu_k", "1", 0.1, 0.0, 100.0, "coefficient of kinetic friction"},
    {"mu_s", "1", 0.1, 0.0, 100.0, "coefficient of static friction (>= mu_k)"},
};

static const SysVar block_state[] = {
    {"x", "m", "position up the slope from the launch point"},
    {"v", "m/s", "velocity up the slope"},
    {"d", "m", "path length travelled (the integral of |v|)"},
    {"mode", "1",
     "regime: +1 sliding up, -1 sliding down, 0 at rest (set it to the sign of v "
     "when [initial] gives v <= 0)"},
};

static const SysVar block_derived[] = {
    {"E", "J/kg", "mechanical energy per unit mass v^2/2 + g x sin(theta)"},
    {"W", "J/kg", "work done against friction per unit mass, mu_k g cos(theta) d"},
    {"E_W", "J/kg", "E + W: constant (energy lost to friction plus what is left)"},
    {"acc", "m/s^2", "acceleration up the slope in the current regime"},
    {"xw", "m", "horizontal position in the world (slope rising to the right)"},
    {"yw", "m", "height above the launch point"},
};

static const SysEvent block_events[] = {
    {"top", -1, 0},  /* sliding up, v falls to 0: sticks or slides back (apply) */
    {"stop", -1, 0}, /* sliding down with mu_k > tan(theta), v rises to 0: sticks (apply) */
    {"back", -1, 0}, /* x falls through 0: the block passes its launch point on the way down */
};

/* The regime held in the state, rounded to -1, 0 or +1. */
static int block_mode(const double *y)
{
    return y[S_MODE] > 0.5 ? 1 : y[S_MODE] < -0.5 ? -1 : 0;
}

/* Acceleration up the slope: friction opposes the motion; none at rest. */
static double block_acc(const double *p, int mode)
{
    double g = p[P_G], st = sin(p[P_THETA]), ct = cos(p[P_THETA]);
    if (mode == 0)
        return 0.0;
    return -g * (st + mode * p[P_MUK] * ct);
}

static void block_rhs(const SystemClass *sys, const double *p, double t, const double *y,
                      double *dydt)
{
    (void)sys;
    (void)t;
    int mode = block_mode(y);
    dydt[S_X] = mode ? y[S_V] : 0.0;
    dydt[S_V] = block_acc(p, mode);
    dydt[S_D] = mode * y[S_V]; /* |v| inside a regime */
    dydt[S_MODE] = 0.0;
}

static void block_derived_fn(const SystemClass *sys, const double *p, double t, const double *y,
                             double *out)
{
    (void)sys;
    (void)t;
    double g = p[P_G], st = sin(p[P_THETA]), ct = cos(p[P_THETA]);
    out[0] = 0.5 * y[S_V] * y[S_V] + g * y[S_X] * st;
    out[1] = p[P_MUK] * g * ct * y[S_D];
    out[2] = out[0] + out[1];
    out[3] = block_acc(p, block_mode(y));
    out[4] = y[S_X] * ct;
    out[5] = y[S_X] * st;
}

/* Each regime's own zero: v in the up regime, -v in the down one; 1 (no crossing) otherwise. */
static void block_events_fn(const SystemClass *sys, const double *p, double t, const double *y,
                            double *g)
{
    (void)sys;
    (void)p;
    (void)t;
    int mode = block_mode(y);
    g[E_TOP] = mode > 0 ? y[S_V] : 1.0;
    g[E_STOP] = mode < 0 ? -y[S_V] : 1.0;
    g[E_BACK] = y[S_X];
}

/* At rest after "top" or "stop": static friction holds the block iff tan(theta) <= mu_s. */
static int block_apply(const SystemClass *sys, const double *p, double t, double *y, int which)
{
    (void)sys;
    (void)t;
    if (which == E_BACK)
        return 0;
    y[S_V] = 0.0;
    int holds = tan(p[P_THETA]) <= p[P_MUS];
    y[S_MODE] = which == E_STOP || holds ? 0.0 : -1.0;
    return 1;
}

static int block_validate(const SystemClass *sys, const double *p, char *err, size_t errsz)
{
    (void)sys;
    if (p[P_MUS] < p[P_MUK]) {
        snprintf(err, errsz, "mu_s (%.6g) must be at least mu_k (%.6g)", p[P_MUS], p[P_MUK]);
        return -1;
    }
    return 0;
}

/* Default: launched up the slope from the origin at 5 m/s. */
static void block_init(const SystemClass *sys, const double *p, double *y0)
{
    (void)sys;
    (void)p;
    y0[S_X] = 0.0;
    y0[S_V] = 5.0;
    y0[S_D] = 0.0;
    y0[S_MODE] = 1.0;
}

/* A scene that sets v but not the mode: the regime follows the sign of v; at rest the block
 * stays when static friction holds it, else it starts down. */
static void block_settle(const SystemClass *sys, const double *p, double *y0, const int *given)
{
    (void)sys;
    if (given[S_MODE] || !given[S_V])
        return;
    double v = y0[S_V];
    y0[S_MODE] = v > 0 ? 1.0 : v < 0 ? -1.0 : tan(p[P_THETA]) <= p[P_MUS] ? 0.0 : -1.0;
}

const SystemClass sys_incline_block = {
    .name = "incline_block",
    .doc = "block projected up a rough incline, stopping or sliding back (static/kinetic mu)",
    .catalog_id = "S-17",
    .n_param = COUNT_OF(block_params),
    .params = block_params,
    .n_state = COUNT_OF(block_state),
    .state = block_state,
    .n_derived = COUNT_OF(block_derived),
    .derived_vars = block_derived,
    .n_event = COUNT_OF(block_events),
    .event_defs = block_events,
    .rhs = block_rhs,
    .accel = NULL, /* the acceleration depends on the regime, i.e. on the direction of v */
    .derived = block_derived_fn,
    .events = block_events_fn,
    .validate = block_validate,
    .init = block_init,
    .settle = block_settle,
    .apply = block_apply,
    .view_x = 4 + 4,
    .view_y = 4 + 5, /* derived xw, yw */
    .phase_q = S_X,
    .phase_p = S_V,
};
