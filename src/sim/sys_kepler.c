/* sys_kepler.c - S-78: planar motion about a fixed centre under f = -GM m / r^2, per unit mass.
 * State (x, y, vx, vy); events at the apsides (r' = 0); separable, so the symplectic methods run
 * it. The initial state comes from the scene, or from sys_kepler_periapsis_state(GM, a, e). */
#include <math.h>
#include <stddef.h>

#include "core/countof.h"
#include "sim/system.h"

enum { P_GM };
enum { S_X, S_Y, S_VX, S_VY };

static const SysParam kepler_params[] = {
    {"GM", "m^3/s^2", 1.0, 1e-30, 1e30, "gravitational parameter of the centre"},
};

static const SysVar kepler_state[] = {
    {"x", "m", "position, x"},
    {"y", "m", "position, y"},
    {"vx", "m/s", "velocity, x"},
    {"vy", "m/s", "velocity, y"},
};

static const SysVar kepler_derived[] = {
    {"E", "J/kg", "specific energy v^2/2 - GM/r"},
    {"L", "m^2/s", "specific angular momentum x vy - y vx"},
    {"r", "m", "distance from the centre"},
    {"e", "1", "eccentricity |(v^2 - GM/r) r - (r.v) v| / GM"},
    {"rdot", "m/s", "radial velocity r.v / r"},
};

static const SysEvent kepler_events[] = {
    {"periapsis", +1, 0},
    {"apoapsis", -1, 0},
};

/* Inverse-square attraction towards the origin. */
static void kepler_accel(const SystemClass *sys, const double *p, double t, const double *q,
                         double *a)
{
    (void)sys;
    (void)t;
    double r2 = q[0] * q[0] + q[1] * q[1];
    double k = -p[P_GM] / (r2 * sqrt(r2));
    a[0] = k * q[0];
    a[1] = k * q[1];
}

static void kepler_rhs(const SystemClass *sys, const double *p, double t, const double *y,
                       double *dydt)
{
    (void)sys;
    dydt[S_X] = y[S_VX];
    dydt[S_Y] = y[S_VY];
    kepler_accel(sys, p, t, y, dydt + S_VX);
}

static void kepler_derived_fn(const SystemClass *sys, const double *p, double t, const double *y,
                              double *out)
{
    (void)sys;
    (void)t;
    double gm = p[P_GM];
    double r = hypot(y[S_X], y[S_Y]);
    double v2 = y[S_VX] * y[S_VX] + y[S_VY] * y[S_VY];
    double rv = y[S_X] * y[S_VX] + y[S_Y] * y[S_VY];
    /* Eccentricity vector (v^2 - GM/r) r - (r.v) v, over GM. */
    double ex = (v2 - gm / r) * y[S_X] - rv * y[S_VX];
    double ey = (v2 - gm / r) * y[S_Y] - rv * y[S_VY];
    out[0] = 0.5 * v2 - gm / r;
    out[1] = y[S_X] * y[S_VY] - y[S_Y] * y[S_VX];
    out[2] = r;
    out[3] = hypot(ex, ey) / gm;
    out[4] = rv / r;
}

/* g = r' for both events: periapsis where it rises through 0, apoapsis where it falls. */
static void kepler_events_fn(const SystemClass *sys, const double *p, double t, const double *y,
                             double *g)
{
    (void)sys;
    (void)p;
    (void)t;
    double rdot = (y[S_X] * y[S_VX] + y[S_Y] * y[S_VY]) / hypot(y[S_X], y[S_Y]);
    g[0] = rdot;
    g[1] = rdot;
}

int sys_kepler_periapsis_state(double GM, double a, double e, double *y0)
{
    double q = a * (1.0 - e);
    if (!(GM > 0.0) || !(e >= 0.0) || e == 1.0 || !(q > 0.0) || !isfinite(q))
        return -1;
    /* Vis-viva at r = q: v^2 = GM (2/q - 1/a) = GM (1 + e) / q. */
    y0[S_X] = q;
    y0[S_Y] = 0.0;
    y0[S_VX] = 0.0;
    y0[S_VY] = sqrt(GM * (1.0 + e) / q);
    return 0;
}

/* Default: the ellipse a = 1 m, e = 0.5, starting at periapsis. */
static void kepler_init(const SystemClass *sys, const double *p, double *y0)
{
    (void)sys;
    sys_kepler_periapsis_state(p[P_GM], 1.0, 0.5, y0);
}

/* The conserved energy: its scale is the larger of the kinetic and potential energies. */
static void kepler_invariants(const SystemClass *sys, const double *p, double t, const double *y,
                              double *scale)
{
    scale[0] = system_energy_scale(sys, p, t, y, 0, 2, 2, 0.0);
}

const SystemClass sys_kepler = {
    .name = "kepler",
    .doc = "planar Kepler orbit about a fixed centre, inverse-square attraction",
    .catalog_id = "S-78",
    .n_param = COUNT_OF(kepler_params),
    .params = kepler_params,
    .n_state = COUNT_OF(kepler_state),
    .state = kepler_state,
    .n_derived = COUNT_OF(kepler_derived),
    .derived_vars = kepler_derived,
    .n_event = COUNT_OF(kepler_events),
    .event_defs = kepler_events,
    .rhs = kepler_rhs,
    .accel = kepler_accel,
    .derived = kepler_derived_fn,
    .invariants = kepler_invariants,
    .events = kepler_events_fn,
    .validate = NULL,
    .init = kepler_init,
    .view_x = S_X,
    .view_y = S_Y,
    .phase_q = 4 + 2,
    .phase_p = 4 + 4, /* (r, r') */
};
