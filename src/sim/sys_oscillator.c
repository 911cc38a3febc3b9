/* sys_oscillator.c - S-37, S-58, S-59: the linear oscillator x'' + c x' + w0^2 x = f0 cos(p t),
 * per unit mass: SHM (c = 0, f0 = 0), damped (c > 0) and driven (f0 != 0). State (x, v). Not
 * separable (the damping term needs v), so it runs with rk4 and dp45 only. Derived: the energy,
 * the steady-state amplitude and phase, the steady-state motion and the damped frequency. */
#include <math.h>
#include <stddef.h>

#include "core/countof.h"
#include "sim/system.h"

enum { P_W0, P_C, P_F0, P_P };
enum { S_X, S_V };
enum { D_E, D_A, D_PHI, D_XSS, D_VSS, D_W1 };

static const SysParam osc_params[] = {
    {"w0", "rad/s", 1.0, 1e-9, 1e6, "natural angular frequency sqrt(k/m)"},
    {"c", "1/s", 0.2, 0.0, 1e6, "damping per unit mass (resistance m c v)"},
    {"f0", "m/s^2", 0.0, -1e9, 1e9, "driving force per unit mass, F0/m"},
    {"p", "rad/s", 0.8, 0.0, 1e6, "driving angular frequency"},
};

static const SysVar osc_state[] = {
    {"x", "m", "displacement from equilibrium"},
    {"v", "m/s", "velocity"},
};

static const SysVar osc_derived[] = {
    {"E", "J/kg", "energy per unit mass v^2/2 + w0^2 x^2/2"},
    {"A", "m",
     "steady-state amplitude f0/sqrt((w0^2-p^2)^2 + p^2 c^2) (f0 t/(2 w0) at "
     "undamped resonance)"},
    {"phi", "rad", "steady-state phase lag in [0, pi]: tan phi = p c/(w0^2 - p^2)"},
    {"x_ss", "m", "steady-state motion A cos(p t - phi)"},
    {"v_ss", "m/s", "steady-state velocity"},
    {"w1", "rad/s", "damped angular frequency sqrt(w0^2 - c^2/4) (0 unless underdamped)"},
};

static const SysEvent osc_events[] = {
    {"xmax", -1, 0},    /* v falls through 0: a maximum of x */
    {"xmin", +1, 0},    /* v rises through 0: a minimum of x */
    {"upcross", +1, 0}, /* x rises through 0 */
};

static void osc_rhs(const SystemClass *sys, const double *p, double t, const double *y,
                    double *dydt)
{
    (void)sys;
    double w0 = p[P_W0];
    dydt[S_X] = y[S_V];
    dydt[S_V] = p[P_F0] * cos(p[P_P] * t) - p[P_C] * y[S_V] - w0 * w0 * y[S_X];
}

/* The particular (steady-state) solution at t: amplitude, phase lag, x and v. At undamped
 * resonance (c = 0, p = w0) it is the secular (f0/(2 w0)) t sin(w0 t). */
static void osc_steady(const double *p, double t, double *out)
{
    double w0 = p[P_W0], c = p[P_C], f0 = p[P_F0], w = p[P_P];
    double dw = w0 * w0 - w * w;
    if (c == 0.0 && dw == 0.0) {
        double k = f0 / (2.0 * w0);
        out[D_A] = k * t;
        out[D_PHI] = 0.5 * 3.14159265358979323846;
        out[D_XSS] = k * t * sin(w0 * t);
        out[D_VSS] = k * (sin(w0 * t) + w0 * t * cos(w0 * t));
        return;
    }
    double a = f0 / sqrt(dw * dw + w * w * c * c), phi = atan2(w * c, dw);
    out[D_A] = a;
    out[D_PHI] = phi;
    out[D_XSS] = a * cos(w * t - phi);
    out[D_VSS] = -a * w * sin(w * t - phi);
}

static void osc_derived_fn(const SystemClass *sys, const double *p, double t, const double *y,
                           double *out)
{
    (void)sys;
    double w0 = p[P_W0], c = p[P_C];
    out[D_E] = 0.5 * y[S_V] * y[S_V] + 0.5 * w0 * w0 * y[S_X] * y[S_X];
    osc_steady(p, t, out);
    double d = w0 * w0 - 0.25 * c * c;
    out[D_W1] = d > 0.0 ? sqrt(d) : 0.0;
}

/* Extremes of x where v crosses 0, and the upward zero crossings of x. */
static void osc_events_fn(const SystemClass *sys, const double *p, double t, const double *y,
                          double *g)
{
    (void)sys;
    (void)p;
    (void)t;
    g[0] = y[S_V];
    g[1] = y[S_V];
    g[2] = y[S_X];
}

/* Default: released from rest at x = 1 m. */
static void osc_init(const SystemClass *sys, const double *p, double *y0)
{
    (void)sys;
    (void)p;
    y0[S_X] = 1.0;
    y0[S_V] = 0.0;
}

/* The energy is conserved only without damping and driving: its scale is the larger of the
 * kinetic and potential energies. */
static void osc_invariants(const SystemClass *sys, const double *p, double t, const double *y,
                           double *scale)
{
    if (p[P_C] == 0.0 && p[P_F0] == 0.0)
        scale[D_E] = system_energy_scale(sys, p, t, y, D_E, 1, 1, 0.0);
}

const SystemClass sys_oscillator = {
    .name = "oscillator",
    .doc = "linear oscillator: SHM (S-37), damped (S-58) or driven (S-59)",
    .catalog_id = "S-58",
    .n_param = COUNT_OF(osc_params),
    .params = osc_params,
    .n_state = COUNT_OF(osc_state),
    .state = osc_state,
    .n_derived = COUNT_OF(osc_derived),
    .derived_vars = osc_derived,
    .n_event = COUNT_OF(osc_events),
    .event_defs = osc_events,
    .rhs = osc_rhs,
    .accel = NULL, /* the damping force depends on v */
    .derived = osc_derived_fn,
    .invariants = osc_invariants,
    .events = osc_events_fn,
    .validate = NULL,
    .init = osc_init,
    .view_x = S_X,
    .view_y = -1,
    .phase_q = S_X,
    .phase_p = S_V,
};
