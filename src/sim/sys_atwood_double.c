/* sys_atwood_double.c - S-89: the double Atwood machine. A fixed pulley carries M2 on one side and
 * a movable pulley of mass M1 on the other; the movable pulley carries m1 and m2. Coordinates X1
 * (M1 below the fixed pulley) and x1 (m1 below the movable pulley), both down; separable. */
#include <math.h>
#include <stdio.h>

#include "core/countof.h"
#include "sim/system.h"

enum { P_M1, P_M2, P_SM1, P_SM2, P_G, P_K1, P_K2 };
enum { S_X1, S_XS1, S_V1, S_VS1 };

static const SysParam atwood_params[] = {
    {"M1", "kg", 3.0, 0.0, 1e12, "mass of the movable pulley"},
    {"M2", "kg", 4.0, 0.0, 1e12, "mass hanging from the fixed pulley"},
    {"m1", "kg", 1.0, 0.0, 1e12, "mass on the movable pulley, coordinate x1"},
    {"m2", "kg", 2.0, 0.0, 1e12, "mass on the movable pulley, x2 = k2 - x1"},
    {"g", "m/s^2", 9.8, 0.0, 1e6, "gravitational acceleration"},
    {"k1", "m", 2.0, 0.0, 1e9, "length of the upper string, X1 + X2 = k1"},
    {"k2", "m", 1.0, 0.0, 1e9, "length of the lower string, x1 + x2 = k2"},
};

static const SysVar atwood_state[] = {
    {"X1", "m", "depth of the movable pulley M1 below the fixed pulley"},
    {"x1", "m", "depth of m1 below the movable pulley"},
    {"X1dot", "m/s", "velocity of M1, down"},
    {"x1dot", "m/s", "velocity of m1 relative to the movable pulley, down"},
};

static const SysVar atwood_derived[] = {
    {"X2", "m", "depth of M2 below the fixed pulley, k1 - X1"},
    {"x2", "m", "depth of m2 below the movable pulley, k2 - x1"},
    {"y_M1", "m", "height of M1 above the fixed pulley, -X1"},
    {"y_M2", "m", "height of M2, -(k1 - X1)"},
    {"y_m1", "m", "height of m1, -(X1 + x1)"},
    {"y_m2", "m", "height of m2, -(X1 + k2 - x1)"},
    {"E", "J", "energy T + V"},
    {"F_up", "N", "tension of the upper string, M2 (g + X1'')"},
    {"F_low", "N", "tension of the lower string, m1 (g - X1'' - x1'')"},
};

static const SysEvent atwood_events[] = {
    {"M1_top", -1, 1},
    {"M2_top", -1, 1},
    {"m1_top", -1, 1},
    {"m2_top", -1, 1},
};

/* D = (M1 + M2)(m1 + m2) + 4 m1 m2, the determinant of the mass matrix. */
static double atwood_det(const double *p)
{
    double sm = p[P_SM1] + p[P_SM2];
    return (p[P_M1] + p[P_M2]) * sm + 4.0 * p[P_SM1] * p[P_SM2];
}

/* Constant accelerations: X1'' = g [(M1 - M2)(m1 + m2) + 4 m1 m2] / D, x1'' = 2 M2 (m1 - m2) g
 * / D (the notes print 2 M1 here, which is wrong: with M2 = 0 all falls freely and x1'' = 0). */
static void atwood_accel(const SystemClass *sys, const double *p, double t, const double *q,
                         double *a)
{
    (void)sys;
    (void)t, (void)q;
    double M1 = p[P_M1], M2 = p[P_M2], m1 = p[P_SM1], m2 = p[P_SM2], g = p[P_G];
    double D = atwood_det(p);
    a[0] = g * ((M1 - M2) * (m1 + m2) + 4.0 * m1 * m2) / D;
    a[1] = 2.0 * M2 * (m1 - m2) * g / D;
}

static void atwood_rhs(const SystemClass *sys, const double *p, double t, const double *y,
                       double *dydt)
{
    (void)sys;
    dydt[S_X1] = y[S_V1];
    dydt[S_XS1] = y[S_VS1];
    atwood_accel(sys, p, t, y, dydt + S_V1);
}

static void atwood_derived_fn(const SystemClass *sys, const double *p, double t, const double *y,
                              double *out)
{
    (void)sys;
    double M1 = p[P_M1], M2 = p[P_M2], m1 = p[P_SM1], m2 = p[P_SM2], g = p[P_G];
    double X = y[S_X1], x = y[S_XS1], V = y[S_V1], v = y[S_VS1], a[2];
    atwood_accel(sys, p, t, y, a);
    out[0] = p[P_K1] - X;
    out[1] = p[P_K2] - x;
    out[2] = -X;
    out[3] = -(p[P_K1] - X);
    out[4] = -(X + x);
    out[5] = -(X + p[P_K2] - x);
    double T = 0.5 * ((M1 + M2) * V * V + m1 * (V + v) * (V + v) + m2 * (V - v) * (V - v));
    double U = -g * (M1 * X + M2 * (p[P_K1] - X) + m1 * (X + x) + m2 * (X + p[P_K2] - x));
    out[6] = T + U;
    out[7] = M2 * (g + a[0]);
    out[8] = m1 * (g - a[0] - a[1]);
}

/* A mass reaching its pulley: X1 (M1), k1 - X1 (M2), x1 (m1), k2 - x1 (m2) falling to 0. */
static void atwood_events_fn(const SystemClass *sys, const double *p, double t, const double *y,
                             double *g)
{
    (void)sys;
    (void)t;
    g[0] = y[S_X1];
    g[1] = p[P_K1] - y[S_X1];
    g[2] = y[S_XS1];
    g[3] = p[P_K2] - y[S_XS1];
}

/* The mass matrix must be invertible: some mass on each side of it. */
static int atwood_validate(const SystemClass *sys, const double *p, char *err, size_t errsz)
{
    (void)sys;
    if (!(atwood_det(p) > 0.0)) {
        snprintf(err, errsz,
                 "(M1 + M2)(m1 + m2) + 4 m1 m2 must be positive: give the movable "
                 "pulley or its masses some mass");
        return -1;
    }
    return 0;
}

/* At rest, each pulley in the middle of its string. */
static void atwood_init(const SystemClass *sys, const double *p, double *y0)
{
    (void)sys;
    y0[S_X1] = 0.5 * p[P_K1];
    y0[S_XS1] = 0.5 * p[P_K2];
    y0[S_V1] = 0.0;
    y0[S_VS1] = 0.0;
}

const SystemClass sys_atwood_double = {
    .name = "atwood_double",
    .doc = "double Atwood machine: a movable pulley with two masses against a third mass",
    .catalog_id = "S-89",
    .n_param = COUNT_OF(atwood_params),
    .params = atwood_params,
    .n_state = COUNT_OF(atwood_state),
    .state = atwood_state,
    .n_derived = COUNT_OF(atwood_derived),
    .derived_vars = atwood_derived,
    .n_event = COUNT_OF(atwood_events),
    .event_defs = atwood_events,
    .rhs = atwood_rhs,
    .accel = atwood_accel,
    .derived = atwood_derived_fn,
    .events = atwood_events_fn,
    .validate = atwood_validate,
    .init = atwood_init,
    .apply = NULL,
    .view_x = -1,
    .view_y = 4 + 4, /* m1's height */
    .phase_q = S_XS1,
    .phase_p = S_VS1,
};
