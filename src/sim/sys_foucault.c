/* sys_foucault.c - S-29: the Foucault pendulum in the Earth's rotating frame, full equations.
 * x east, y north, z up from the bob's equilibrium; pivot at (0, 0, L); gravity -g z (centrifugal
 * absorbed into g); Coriolis -2 Omega x v with Omega = Om (0, cos lat, sin lat); rod tension from
 * the constraint. The state is the horizontal position and velocity (x, y, vx, vy): the bob's
 * height z = L - sqrt(L^2 - x^2 - y^2) and vz follow from the constraint, so it cannot drift. */
#include <math.h>
#include <stdio.h>

#include "core/countof.h"
#include "sim/system.h"

enum { P_G, P_L, P_LAT, P_OM };
enum { S_X, S_Y, S_VX, S_VY };

static const SysParam foucault_params[] = {
    {"g", "m/s^2", 9.8, 1e-9, 1e6, "effective gravity (centrifugal term included)"},
    {"L", "m", 67.0, 1e-6, 1e6, "length of the rod or string"},
    {"lat", "rad", 0.8526, -1.5707963267948966, 1.5707963267948966, "latitude"},
    {"Om", "rad/s", 7.292115e-5, 0.0, 1e3, "Earth's rotation rate (exaggerate it to show)"},
};

static const SysVar foucault_state[] = {
    {"x", "m", "bob position, east"},
    {"y", "m", "bob position, north"},
    {"vx", "m/s", "bob velocity, east (rotating frame)"},
    {"vy", "m/s", "bob velocity, north (rotating frame)"},
};

static const SysVar foucault_derived[] = {
    {"z", "m", "bob height above its equilibrium"},
    {"vz", "m/s", "bob vertical velocity"},
    {"E", "J/kg", "specific energy |v|^2/2 + g z (Coriolis does no work)"},
    {"rho", "m", "horizontal distance from the equilibrium point"},
    {"azimuth", "rad", "swing-plane azimuth from east, counter-clockwise, in (-pi/2, pi/2]"},
};

static const SysEvent foucault_events[] = {
    {"extreme", -1, 0},
};

/* Height below the pivot w = sqrt(L^2 - x^2 - y^2), and the full velocity (vx, vy, vz). */
static double foucault_w(const double *p, const double *y, double *vz)
{
    double w = sqrt(p[P_L] * p[P_L] - y[S_X] * y[S_X] - y[S_Y] * y[S_Y]);
    *vz = (y[S_X] * y[S_VX] + y[S_Y] * y[S_VY]) / w;
    return w;
}

static void foucault_rhs(const SystemClass *sys, const double *p, double t, const double *y,
                         double *dydt)
{
    (void)sys;
    (void)t;
    double L = p[P_L], vz, w = foucault_w(p, y, &vz);
    double om = p[P_OM], sl = sin(p[P_LAT]), cl = cos(p[P_LAT]);
    double vx = y[S_VX], vy = y[S_VY];
    /* Applied force per unit mass: gravity plus Coriolis -2 Omega x v. */
    double fx = 2.0 * om * (sl * vy - cl * vz);
    double fy = -2.0 * om * sl * vx;
    double fz = -p[P_G] + 2.0 * om * cl * vx;
    /* Tension T/m along n = (pivot - r)/L = (-x, -y, w)/L, from n.a = |v|^2/L, which is the
     * second time derivative of |r - pivot|^2 = L^2. */
    double nx = -y[S_X] / L, ny = -y[S_Y] / L, nz = w / L;
    double tension = (vx * vx + vy * vy + vz * vz) / L - (nx * fx + ny * fy + nz * fz);
    dydt[S_X] = vx;
    dydt[S_Y] = vy;
    dydt[S_VX] = fx + tension * nx;
    dydt[S_VY] = fy + tension * ny;
}

/* Swing-plane azimuth: the major axis of M = w0^2 r r^T + v v^T (horizontal parts), which is the
 * displacement's direction at an extreme and the line of a planar swing at every instant. */
static double foucault_azimuth(const double *p, const double *y)
{
    double w02 = p[P_G] / p[P_L];
    double mxx = w02 * y[S_X] * y[S_X] + y[S_VX] * y[S_VX];
    double myy = w02 * y[S_Y] * y[S_Y] + y[S_VY] * y[S_VY];
    double mxy = w02 * y[S_X] * y[S_Y] + y[S_VX] * y[S_VY];
    const double pi = 3.14159265358979323846;
    double psi = 0.5 * atan2(2.0 * mxy, mxx - myy);
    return psi <= -0.5 * pi ? psi + pi : psi;
}

static void foucault_derived_fn(const SystemClass *sys, const double *p, double t, const double *y,
                                double *out)
{
    (void)sys;
    (void)t;
    double vz, w = foucault_w(p, y, &vz);
    double z = p[P_L] - w;
    out[0] = z;
    out[1] = vz;
    out[2] = 0.5 * (y[S_VX] * y[S_VX] + y[S_VY] * y[S_VY] + vz * vz) + p[P_G] * z;
    out[3] = hypot(y[S_X], y[S_Y]);
    out[4] = foucault_azimuth(p, y);
}

/* g = x vx + y vy = (1/2) d(rho^2)/dt: falling through 0 at each maximum of rho. */
static void foucault_events_fn(const SystemClass *sys, const double *p, double t, const double *y,
                               double *g)
{
    (void)sys;
    (void)p;
    (void)t;
    g[0] = y[S_X] * y[S_VX] + y[S_Y] * y[S_VY];
}

/* Default: released at rest, displaced 5 % of L to the east. */
static void foucault_init(const SystemClass *sys, const double *p, double *y0)
{
    (void)sys;
    y0[S_X] = 0.05 * p[P_L];
    y0[S_Y] = 0.0;
    y0[S_VX] = 0.0;
    y0[S_VY] = 0.0;
}

/* The conserved energy: its scale is the larger of the kinetic and potential energies,
 * at least g l. */
static void foucault_invariants(const SystemClass *sys, const double *p, double t, const double *y,
                                double *scale)
{
    scale[2] = system_energy_scale(sys, p, t, y, 2, 2, 2, p[P_G] * p[P_L]);
}

const SystemClass sys_foucault = {
    .name = "foucault",
    .doc = "Foucault pendulum in the rotating Earth frame (full constrained equations)",
    .catalog_id = "S-29",
    .n_param = COUNT_OF(foucault_params),
    .params = foucault_params,
    .n_state = COUNT_OF(foucault_state),
    .state = foucault_state,
    .n_derived = COUNT_OF(foucault_derived),
    .derived_vars = foucault_derived,
    .n_event = COUNT_OF(foucault_events),
    .event_defs = foucault_events,
    .rhs = foucault_rhs,
    .accel = NULL, /* Coriolis depends on velocity: not separable */
    .derived = foucault_derived_fn,
    .invariants = foucault_invariants,
    .events = foucault_events_fn,
    .validate = NULL,
    .init = foucault_init,
    .view_x = S_X,
    .view_y = S_Y, /* the top view */
    .phase_q = S_X,
    .phase_p = S_VX,
};
