/* sys_spherical_pendulum.c - S-50: a particle on the inside of a smooth sphere of radius a (a
 * spherical pendulum), theta from the downward vertical, phi the azimuth:
 *   theta'' = sin(theta) cos(theta) phi'^2 - (g/a) sin(theta),  phi'' = -2 cot(theta) theta' phi'.
 * Energy and Lz = a^2 sin^2(theta) phi' are conserved; seen from above, the path is a rosette. */
#include <math.h>
#include <stddef.h>

#include "core/countof.h"
#include "sim/system.h"

enum { P_G, P_A };
enum { S_THETA, S_PHI, S_WTH, S_WPH };

static const SysParam sph_params[] = {
    {"g", "m/s^2", 9.8, 0.0, 1e6, "gravitational acceleration"},
    {"a", "m", 1.0, 1e-9, 1e9, "radius of the sphere (length of the pendulum)"},
};

static const SysVar sph_state[] = {
    {"theta", "rad", "polar angle from the downward vertical"},
    {"phi", "rad", "azimuth about the vertical, counter-clockwise seen from above"},
    {"thetadot", "rad/s", "polar angular velocity theta'"},
    {"phidot", "rad/s", "azimuthal angular velocity phi'"},
};

static const SysVar sph_derived[] = {
    {"E", "J/kg",
     "energy per unit mass a^2 (theta'^2 + sin^2 theta phi'^2)/2 + g a (1 - cos theta)"},
    {"Lz", "m^2/s", "vertical angular momentum per unit mass a^2 sin^2(theta) phi'"},
    {"x", "m", "position seen from above, a sin(theta) cos(phi)"},
    {"y", "m", "position seen from above, a sin(theta) sin(phi)"},
    {"z", "m", "height relative to the sphere's centre, -a cos(theta)"},
};

static const SysEvent sph_events[] = {
    {"theta_max", -1, 0}, /* highest point of each oscillation about the steady circle */
    {"theta_min", +1, 0}, /* lowest point */
};

static void sph_rhs(const SystemClass *sys, const double *p, double t, const double *y,
                    double *dydt)
{
    (void)sys;
    (void)t;
    double s = sin(y[S_THETA]), c = cos(y[S_THETA]);
    double wth = y[S_WTH], wph = y[S_WPH];
    dydt[S_THETA] = wth;
    dydt[S_PHI] = wph;
    dydt[S_WTH] = s * c * wph * wph - (p[P_G] / p[P_A]) * s;
    /* cot(theta) is singular at the bottom; there only a plane swing (phi' = 0) can pass */
    dydt[S_WPH] = s != 0.0 ? -2.0 * c * wth * wph / s : 0.0;
}

static void sph_derived_fn(const SystemClass *sys, const double *p, double t, const double *y,
                           double *out)
{
    (void)sys;
    (void)t;
    double a = p[P_A], s = sin(y[S_THETA]), c = cos(y[S_THETA]);
    double wth = y[S_WTH], wph = y[S_WPH];
    out[0] = 0.5 * a * a * (wth * wth + s * s * wph * wph) + p[P_G] * a * (1.0 - c);
    out[1] = a * a * s * s * wph;
    out[2] = a * s * cos(y[S_PHI]);
    out[3] = a * s * sin(y[S_PHI]);
    out[4] = -a * c;
}

/* g = theta': falling through 0 at each maximum of theta, rising at each minimum. */
static void sph_events_fn(const SystemClass *sys, const double *p, double t, const double *y,
                          double *g)
{
    (void)sys;
    (void)p;
    (void)t;
    g[0] = y[S_WTH];
    g[1] = y[S_WTH];
}

/* Default: from rest in theta at 60 degrees with 0.8 of the steady circle's phi' there
 * (sqrt(g / (a cos theta))), so the path dips below the circle: a precessing rosette. */
static void sph_init(const SystemClass *sys, const double *p, double *y0)
{
    (void)sys;
    double th = 1.0471975511965976;
    y0[S_THETA] = th;
    y0[S_PHI] = 0.0;
    y0[S_WTH] = 0.0;
    y0[S_WPH] = 0.8 * sqrt(p[P_G] / (p[P_A] * cos(th)));
}

/* The conserved energy: its scale is the larger of the kinetic and potential energies,
 * at least g a (at rest at the bottom both vanish). */
static void sph_invariants(const SystemClass *sys, const double *p, double t, const double *y,
                           double *scale)
{
    scale[0] = system_energy_scale(sys, p, t, y, 0, 2, 2, p[P_G] * p[P_A]);
}

const SystemClass sys_spherical_pendulum = {
    .name = "spherical_pendulum",
    .doc = "spherical pendulum, or a particle inside a smooth sphere: steady circles and rosettes",
    .catalog_id = "S-50",
    .n_param = COUNT_OF(sph_params),
    .params = sph_params,
    .n_state = COUNT_OF(sph_state),
    .state = sph_state,
    .n_derived = COUNT_OF(sph_derived),
    .derived_vars = sph_derived,
    .n_event = COUNT_OF(sph_events),
    .event_defs = sph_events,
    .rhs = sph_rhs,
    .accel = NULL, /* theta'' depends on phi' and phi'' on both rates: not separable */
    .derived = sph_derived_fn,
    .invariants = sph_invariants,
    .events = sph_events_fn,
    .validate = NULL,
    .init = sph_init,
    .apply = NULL,
    .view_x = 4 + 2,
    .view_y = 4 + 3, /* derived x, y: the top view */
    .phase_q = S_THETA,
    .phase_p = S_WTH,
};
