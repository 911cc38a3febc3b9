/* sys_rutherford.c - S-79: Rutherford scattering, a repulsive inverse square f = +k/r^2 per unit
 * mass from a fixed centre. The default state lies exactly on the incoming hyperbola at distance
 * d0 whose asymptote is y = b travelling +x at speed v0; events: closest approach, "escaped". */
#include <math.h>
#include <stdio.h>

#include "core/countof.h"
#include "sim/system.h"

enum { P_K, P_V0, P_B, P_D0, P_FESC };
enum { S_X, S_Y, S_VX, S_VY };
enum { D_E, D_L, D_R, D_RDOT, D_DEFL, D_THETA };

static const double PI = 3.14159265358979323846;

static const SysParam ruth_params[] = {
    {"k", "m^3/s^2", 1.0, 1e-30, 1e30, "repulsion per unit mass, Qq/(4 pi eps0 m)"},
    {"v0", "m/s", 1.0, 1e-30, 1e30, "speed at infinity"},
    {"b", "m", 1.0, 0.0, 1e30, "impact parameter (incoming asymptote y = b)"},
    {"d0", "m", 100.0, 1e-30, 1e30, "distance from the centre of the initial state"},
    {"fesc", "1", 1.0, 1.0, 1e6, "the run ends at r = fesc d0, going outward"},
};

static const SysVar ruth_state[] = {
    {"x", "m", "position, x"},
    {"y", "m", "position, y"},
    {"vx", "m/s", "velocity, x"},
    {"vy", "m/s", "velocity, y"},
};

static const SysVar ruth_derived[] = {
    {"E", "J/kg", "specific energy v^2/2 + k/r (= v0^2/2)"},
    {"L", "m^2/s", "specific angular momentum x vy - y vx (= -b v0)"},
    {"r", "m", "distance from the centre"},
    {"rdot", "m/s", "radial velocity r.v / r"},
    {"defl", "rad", "direction of the velocity from +x, atan2(vy, vx): the deflection so far"},
    {"Theta", "rad", "asymptotic deflection 2 atan(k / (|L| sqrt(2E))) from the invariants"},
};

static const SysEvent ruth_events[] = {
    {"closest", +1, 0},
    {"escaped", +1, 1},
};

/* Repulsion +k/r^2 away from the origin. */
static void ruth_accel(const SystemClass *sys, const double *p, double t, const double *q,
                       double *a)
{
    (void)sys;
    (void)t;
    double r2 = q[0] * q[0] + q[1] * q[1];
    double c = p[P_K] / (r2 * sqrt(r2));
    a[0] = c * q[0];
    a[1] = c * q[1];
}

static void ruth_rhs(const SystemClass *sys, const double *p, double t, const double *y,
                     double *dydt)
{
    (void)sys;
    dydt[S_X] = y[S_VX];
    dydt[S_Y] = y[S_VY];
    ruth_accel(sys, p, t, y, dydt + S_VX);
}

static void ruth_derived_fn(const SystemClass *sys, const double *p, double t, const double *y,
                            double *out)
{
    (void)sys;
    (void)t;
    double r = hypot(y[S_X], y[S_Y]);
    double v2 = y[S_VX] * y[S_VX] + y[S_VY] * y[S_VY];
    double L = y[S_X] * y[S_VY] - y[S_Y] * y[S_VX];
    double E = 0.5 * v2 + p[P_K] / r;
    out[D_E] = E;
    out[D_L] = L;
    out[D_R] = r;
    out[D_RDOT] = (y[S_X] * y[S_VX] + y[S_Y] * y[S_VY]) / r;
    out[D_DEFL] = atan2(y[S_VY], y[S_VX]);
    out[D_THETA] = 2.0 * atan2(p[P_K], fabs(L) * sqrt(2.0 * E));
}

/* Closest approach where r' rises through 0; escape where r - fesc d0 rises through 0. */
static void ruth_events_fn(const SystemClass *sys, const double *p, double t, const double *y,
                           double *g)
{
    (void)sys;
    (void)t;
    double r = hypot(y[S_X], y[S_Y]);
    g[0] = (y[S_X] * y[S_VX] + y[S_Y] * y[S_VY]) / r;
    g[1] = r - p[P_FESC] * p[P_D0];
}

/* Closest approach (k/v0^2)(1 + e), e = sqrt(1 + (b v0^2/k)^2) = 1/sin(Theta/2). */
static double ruth_rmin(const double *p)
{
    double beta = p[P_B] * p[P_V0] * p[P_V0] / p[P_K];
    return p[P_K] / (p[P_V0] * p[P_V0]) * (1.0 + sqrt(1.0 + beta * beta));
}

static int ruth_validate(const SystemClass *sys, const double *p, char *err, size_t errsz)
{
    (void)sys;
    double rmin = ruth_rmin(p);
    if (!(p[P_D0] > rmin)) {
        snprintf(err, errsz, "d0 = %.6g m must exceed the closest approach %.6g m", p[P_D0], rmin);
        return -1;
    }
    return 0;
}

/* The point at r = d0 on the incoming branch of p/r = e cos(theta - theta_p) - 1 (p = h^2/k),
 * first for the mirror orbit y -> -y (asymptote y = -b, L = +b v0 > 0, theta_p = phi - pi,
 * cos phi = 1/e), then reflected so the particle passes above the centre. */
static void ruth_init(const SystemClass *sys, const double *p, double *y0)
{
    (void)sys;
    double k = p[P_K], v0 = p[P_V0], d0 = p[P_D0], h = p[P_B] * v0;
    double beta = p[P_B] * v0 * v0 / k, e = sqrt(1.0 + beta * beta), pl = h * h / k;
    double c = fmin(1.0, (pl / d0 + 1.0) / e);
    double th = acos(1.0 / e) - PI - acos(c);
    /* Radial speed from the energy, inward; transverse from h. */
    double vr = -sqrt(fmax(0.0, v0 * v0 - 2.0 * k / d0 - h * h / (d0 * d0))), vt = h / d0;
    double ct = cos(th), st = sin(th);
    y0[S_X] = d0 * ct;
    y0[S_Y] = -d0 * st;
    y0[S_VX] = vr * ct - vt * st;
    y0[S_VY] = -(vr * st + vt * ct);
}

/* The conserved energy: its scale is the larger of the kinetic and potential energies. */
static void ruth_invariants(const SystemClass *sys, const double *p, double t, const double *y,
                            double *scale)
{
    scale[0] = system_energy_scale(sys, p, t, y, 0, 2, 2, 0.0);
}

const SystemClass sys_rutherford = {
    .name = "rutherford",
    .doc = "Rutherford scattering: a repulsive inverse square from a fixed centre",
    .catalog_id = "S-79",
    .n_param = COUNT_OF(ruth_params),
    .params = ruth_params,
    .n_state = COUNT_OF(ruth_state),
    .state = ruth_state,
    .n_derived = COUNT_OF(ruth_derived),
    .derived_vars = ruth_derived,
    .n_event = COUNT_OF(ruth_events),
    .event_defs = ruth_events,
    .rhs = ruth_rhs,
    .accel = ruth_accel,
    .derived = ruth_derived_fn,
    .invariants = ruth_invariants,
    .events = ruth_events_fn,
    .validate = ruth_validate,
    .init = ruth_init,
    .view_x = S_X,
    .view_y = S_Y,
    .phase_q = 4 + D_R,
    .phase_p = 4 + D_RDOT, /* (r, r') */
};
