/* test_sys_oscillators.c - physics oracles for the oscillators group: the linear oscillator
 * (S-37 SHM, S-58 damped, S-59 driven), the mass-spring with an input force (S-93, S-94), the
 * rod with a torque at its pivot (S-95) and motion in a resisting medium (S-51 to S-57), each
 * against the closed forms of the physics catalog (the corrected ones where it marks an error). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "simtest.h"
#include "sim/sim.h"

extern const SystemClass sys_oscillator;
extern const SystemClass sys_spring_input;
extern const SystemClass sys_rod_torque;
extern const SystemClass sys_drag;

static const double PI = 3.14159265358979323846;

/* Run from t0 = 0 with method (NULL = dp45), fixed step dt and dp45 rtol (0 = defaults). */
static int run_opt(const SystemClass *s, const double *p, const double *y0, const double *times,
                   int nt, const char *method, double dt, double rtol, SimResult *r)
{
    SimOptions opt = {.method = method, .dt = dt, .rtol = rtol};
    return simtest_run(s, p, y0, times, nt, &opt, r);
}

/* dp45 at its default tolerances (rtol 1e-10, atol 1e-12). */
static int run(const SystemClass *s, const double *p, const double *y0, const double *times, int nt,
               SimResult *r)
{
    return run_opt(s, p, y0, times, nt, NULL, 0.0, 0.0, r);
}

/* n sample times evenly spaced over (0, t1]. */
static double *grid(int n, double t1)
{
    double *t = malloc((size_t)n * sizeof *t);
    for (int i = 0; t && i < n; i++)
        t[i] = t1 * (i + 1) / n;
    return t;
}

/* Times of the events `which` in r, at most max of them; returns their count. */
static int event_times(const SimResult *r, int which, double *t, double *x, int max)
{
    int n = 0;
    for (int i = 0; i < r->n_events && n < max; i++) {
        if (r->events[i].which != which)
            continue;
        t[n] = r->events[i].t;
        if (x)
            x[n] = r->events[i].y[0];
        n++;
    }
    return n;
}

/* Largest |y_k(t_i) - f(t_i)| over the samples of component k, scaled by `scale`. */
typedef double (*ClosedForm)(const double *q, double t);
static double worst_dev(const SimResult *r, int k, ClosedForm f, const double *q, double scale)
{
    double w = 0;
    for (int i = 0; i < r->n; i++)
        w = fmax(w, fabs(r->y[(size_t)i * r->n_state + k] - f(q, r->t[i])) / scale);
    return w;
}

/* ----------------------------------------------------------------------- oscillator ---- */

/* SHM (S-37): zero up-crossings every 2 pi / w0; x = a sin(w0 t + eps); energy w0^2 a^2 / 2.
 * 1e-9 is the brief's event target; the state's global error at rtol 1e-10 over 10 periods is
 * below 1e-9 of the amplitude (measured 6e-10), and the energy, quadratic in the state, has
 * twice that relative error: 2e-9. */
static double shm_x(const double *q, double t)
{
    return q[0] * sin(q[1] * t + q[2]);
}

static void test_shm(void)
{
    double p[4] = {2.5, 0.0, 0.0, 0.0}, y0[2] = {0.3, -0.5}, T = 2 * PI / p[0];
    double a = hypot(y0[0], y0[1] / p[0]), q[3] = {a, p[0], atan2(y0[0], y0[1] / p[0])};
    double *t = grid(400, 10 * T), tu[16], d[6], worst_e = 0;
    SimResult r;
    int rc = run(&sys_oscillator, p, y0, t, 400, &r);
    int n = rc ? 0 : event_times(&r, 2, tu, NULL, 16);
    CHECK("shm: 10 up-crossings in 10 periods", rc == 0 && n == 10);
    if (n == 10)
        CHECK_REL("shm: period 2 pi / w0 from up-crossings", (tu[9] - tu[0]) / 9, T, 1e-9);
    double dx = worst_dev(&r, 0, shm_x, q, a);
    for (int i = 0; i < r.n; i++) {
        sys_oscillator.derived(&sys_oscillator, p, r.t[i], r.y + 2 * (size_t)i, d);
        double e0 = 0.5 * p[0] * p[0] * a * a;
        worst_e = fmax(worst_e, fabs(d[0] - e0) / e0);
    }
    printf("      shm: |x - a sin(w0 t + eps)|/a = %.2g, |dE/E| = %.2g\n", dx, worst_e);
    CHECK("shm: x = a sin(w0 t + eps) (1e-9 of a)", r.n == 400 && dx < 1e-9 && dx > 0);
    CHECK("shm: energy w0^2 a^2/2 conserved (2e-9)", worst_e < 2e-9 && worst_e > 0);
    sim_result_free(&r);
    free(t);
}

/* Underdamped x = a e^{-ct/2} sin(w1 t + eps): q = {a, w1, eps, c}. */
static double damped_x(const double *q, double t)
{
    return q[0] * exp(-0.5 * q[3] * t) * sin(q[1] * t + q[2]);
}

/* S-58 underdamped: maxima every T = 2 pi / w1 (7.29), successive ones in the ratio e^{-cT/2}
 * (log decrement c T / 2), the first where tan(w1 t) = 2 w1 / c. Events to 1e-9. */
static void test_damped(void)
{
    double p[4] = {2.0, 0.3, 0.0, 0.0}, y0[2] = {0.0, 1.0};
    double w1 = sqrt(p[0] * p[0] - p[1] * p[1] / 4), T = 2 * PI / w1;
    /* From x(0) = 0, v(0) = 1: eps = 0, a = 1 / w1. */
    double q[4] = {1 / w1, w1, 0.0, p[1]};
    double *t = grid(500, 6 * T), tm[8], xm[8];
    SimResult r;
    int rc = run(&sys_oscillator, p, y0, t, 500, &r);
    int n = rc ? 0 : event_times(&r, 0, tm, xm, 8);
    CHECK("damped: 6 maxima in 6 periods", n == 6);
    if (n == 6) {
        CHECK_REL("damped: period 2 pi / sqrt(w0^2 - c^2/4) from maxima", (tm[4] - tm[0]) / 4, T,
                  1e-9);
        CHECK_REL("damped: log decrement ln(x_k / x_k+1) = c T / 2", log(xm[0] / xm[1]),
                  0.5 * p[1] * T, 1e-9);
        CHECK_REL("damped: first maximum where tan(w1 t) = 2 w1 / c", tm[0],
                  atan2(2 * w1, p[1]) / w1, 1e-9);
    }
    double dx = worst_dev(&r, 0, damped_x, q, 1.0);
    printf("      damped: |x - closed form| = %.2g\n", dx);
    CHECK("damped: x = a e^{-ct/2} sin(w1 t + eps) (1e-9)", dx < 1e-9 && dx > 0);
    sim_result_free(&r);
    free(t);
}

/* Critical (7.30) x = e^{-ct/2}(A + B t) and overdamped (7.31) x = e^{-ct/2}(A e^{bt} + B e^{-bt}):
 * q = {c, A, B, beta} with beta = 0 for the critical case. */
static double node_x(const double *q, double t)
{
    if (q[3] == 0.0)
        return exp(-0.5 * q[0] * t) * (q[1] + q[2] * t);
    return exp(-0.5 * q[0] * t) * (q[1] * exp(q[3] * t) + q[2] * exp(-q[3] * t));
}

/* Both from x0 = 1, v0 = 0.5 over 10 s; x decays monotonically, so the 1e-9 bound (absolute, of
 * x0) comes from the integration tolerance as above. No maximum after t0 for the critical case. */
static void test_nodes(void)
{
    double w0 = 1.5, y0[2] = {1.0, 0.5}, *t = grid(300, 10.0);
    const double cs[2] = {2 * w0, 5.0};
    for (int k = 0; k < 2; k++) {
        double p[4] = {w0, cs[k], 0.0, 0.0}, c = cs[k], q[4] = {c, 0, 0, 0};
        SimResult r;
        char name[128];
        if (k == 0) {
            q[1] = y0[0], q[2] = y0[1] + 0.5 * c * y0[0];
        } else {
            double b = sqrt(c * c / 4 - w0 * w0), s = (y0[1] + 0.5 * c * y0[0]) / b;
            q[3] = b, q[1] = 0.5 * (y0[0] + s), q[2] = 0.5 * (y0[0] - s);
        }
        int rc = run(&sys_oscillator, p, y0, t, 300, &r);
        double dx = worst_dev(&r, 0, node_x, q, 1.0);
        printf("      %s: |x - closed form| = %.2g, %d events\n", k ? "overdamped" : "critical", dx,
               r.n_events);
        snprintf(name, sizeof name, "%s: x = (7.%d) (1e-9)", k ? "overdamped" : "critical",
                 k ? 31 : 30);
        CHECK(name, rc == 0 && r.n == 300 && dx < 1e-9 && dx > 0);
        /* one maximum (v falls through 0 once), never an up-crossing of x = 0 */
        snprintf(name, sizeof name, "%s: one maximum, no oscillation",
                 k ? "overdamped" : "critical");
        CHECK(name, r.n_events == 1 && r.events[0].which == 0);
        sim_result_free(&r);
    }
    free(t);
}

/* Steady-state amplitude of the driven run from its last maxima (events) after the transient
 * e^{-ct/2} has decayed below 1e-13; also the phase error of the last maximum, which sits at
 * p t - phi = 0 (mod 2 pi). */
static double forced_amplitude(const double *p, double *phase_err)
{
    double y0[2] = {0.0, 0.0}, tend = 64.0 / p[1] + 4 * PI / p[3], tm[4096], xm[4096];
    SimResult r;
    int rc = run(&sys_oscillator, p, y0, &tend, 1, &r);
    int n = rc ? 0 : event_times(&r, 0, tm, xm, 4096);
    double A = n ? xm[n - 1] : NAN, d[6];
    if (n) {
        sys_oscillator.derived(&sys_oscillator, p, tm[n - 1], y0, d); /* phi: a constant */
        double ph = p[3] * tm[n - 1] - d[2];
        *phase_err = fabs(ph - 2 * PI * floor(ph / (2 * PI) + 0.5));
    }
    sim_result_free(&r);
    return A;
}

/* S-59: A = f0 / sqrt((w0^2 - p^2)^2 + p^2 c^2), tan phi = p c / (w0^2 - p^2) in [0, pi]. The
 * maxima are located to ~1e-12 in time where x is stationary, so x_max has the state's error
 * (~1e-10 relative at rtol 1e-10 over ~20 periods): 1e-9. The phase is a time error times p:
 * the event's 1e-12 plus the integration's 1e-10, so 1e-8 rad. */
static void test_forced(void)
{
    const double ps[3] = {0.5, 1.0, 1.7};
    for (int k = 0; k < 3; k++) {
        double p[4] = {1.2, 0.5, 0.8, ps[k]}, ph = 1, d[6], y[2] = {0, 0};
        double dw = p[0] * p[0] - ps[k] * ps[k];
        double A = p[2] / sqrt(dw * dw + ps[k] * ps[k] * p[1] * p[1]);
        char name[128];
        double got = forced_amplitude(p, &ph);
        printf("      forced p = %.2f: A = %.12g (want %.12g), phase error %.2g rad\n", ps[k], got,
               A, ph);
        snprintf(name, sizeof name, "forced p = %.2f: steady amplitude after the transient", ps[k]);
        CHECK_REL(name, got, A, 1e-9);
        snprintf(name, sizeof name, "forced p = %.2f: maxima at p t = phi (mod 2 pi)", ps[k]);
        CHECK(name, ph < 1e-8);
        sys_oscillator.derived(&sys_oscillator, p, 0.0, y, d);
        snprintf(name, sizeof name, "forced p = %.2f: derived A and phi in [0, pi]", ps[k]);
        CHECK(name, fabs(d[1] - A) <= 1e-15 * A && d[2] >= 0 && d[2] <= PI &&
                        fabs(tan(d[2]) - ps[k] * p[1] / dw) <= 1e-12 * fabs(tan(d[2])));
    }
}

/* Resonance (7.37), (7.38): at p_r^2 = w0^2 - c^2/2 the simulated amplitude is
 * A_max = f0 / (c sqrt(w0^2 - c^2/4)) (1e-9 as above), and 5 % either side of p_r it is lower
 * by ~1e-3 relative, far above that accuracy. */
static void test_resonance(void)
{
    double w0 = 1.2, c = 0.5, f0 = 0.8, pr = sqrt(w0 * w0 - c * c / 2), ph;
    double p[4] = {w0, c, f0, pr};
    double amax = f0 / (c * sqrt(w0 * w0 - c * c / 4));
    double got = forced_amplitude(p, &ph);
    CHECK_REL("resonance: amplitude at p_r^2 = w0^2 - c^2/2 is f0/(c sqrt(w0^2 - c^2/4))", got,
              amax, 1e-9);
    p[3] = 0.95 * pr;
    double lo = forced_amplitude(p, &ph);
    p[3] = 1.05 * pr;
    double hi = forced_amplitude(p, &ph);
    printf("      resonance: A(0.95 p_r)/A_max - 1 = %.3g, A(1.05 p_r)/A_max - 1 = %.3g\n",
           lo / amax - 1, hi / amax - 1);
    CHECK("resonance: p_r is the peak (5 % off is lower by > 1e-4)",
          lo < amax * (1 - 1e-4) && hi < amax * (1 - 1e-4));
    /* Undamped resonance: the secular particular solution (f0/(2 w0)) t sin(w0 t) from rest. */
    double pu[4] = {w0, 0.0, f0, w0}, y0[2] = {0, 0}, tend = 30.0, d[6];
    SimResult r;
    int rc = run(&sys_oscillator, pu, y0, &tend, 1, &r);
    sys_oscillator.derived(&sys_oscillator, pu, tend, r.y, d);
    printf("      undamped resonance: x(30) = %.12g, x_ss = %.12g\n", r.y[0], d[3]);
    /* x_ss also solves the equation and starts at rest at 0, so x = x_ss; the amplitude grows
     * to A ~ 10 m, and 1e-9 of it is the integration's relative error (v ~ w0 A: 1e-8 A). */
    CHECK("undamped resonance: x = (f0/(2 w0)) t sin(w0 t)",
          rc == 0 && r.n == 1 && fabs(r.y[0] - d[3]) < 1e-9 * d[1] &&
              fabs(r.y[1] - d[4]) < 1e-8 * d[1]);
    sim_result_free(&r);
}

/* --------------------------------------------------------------------- spring_input ---- */

/* Step response (u0/k)(1 - cos wn t): q = {u0/k, wn}. */
static double step_x(const double *q, double t)
{
    return q[0] * (1 - cos(q[1] * t));
}

/* Sinusoidal input from rest: (u0/m)/(wn^2 - wu^2) [sin wu t - (wu/wn) sin wn t], or at
 * resonance (u0/m)/(2 wn^2) [sin wn t - wn t cos wn t]: q = {u0/m, wn, wu}. */
static double sine_x(const double *q, double t)
{
    double f = q[0], wn = q[1], wu = q[2];
    if (wu == wn)
        return f / (2 * wn * wn) * (sin(wn * t) - wn * t * cos(wn * t));
    return f / (wn * wn - wu * wu) * (sin(wu * t) - (wu / wn) * sin(wn * t));
}

/* S-94 step: the peak 2 u0 / k at pi / wn (events, 1e-9); the samples within 1e-9 of u0/k
 * (integration error); the energy about the shifted equilibrium conserved. Also with yoshida4
 * at h = T/2000: its 4th-order error (h wn)^4 ~ 2.4e-12 per unit time sets 1e-8. */
static void test_step(void)
{
    double p[4] = {2.0, 8.0, 3.0, 0.0}, y0[2] = {0, 0}, wn = 2.0, T = 2 * PI / wn;
    double q[2] = {p[2] / p[1], wn}, *t = grid(300, 3 * T), tp[4], xp[4];
    SimResult r;
    int rc = run(&sys_spring_input, p, y0, t, 300, &r);
    int n = rc ? 0 : event_times(&r, 0, tp, xp, 4);
    CHECK("step: 3 peaks in 3 periods", n == 3);
    if (n == 3) {
        CHECK_REL("step: first peak at pi / wn", tp[0], PI / wn, 1e-9);
        CHECK_REL("step: peak displacement 2 u0 / k", xp[0], 2 * p[2] / p[1], 1e-9);
    }
    double dx = worst_dev(&r, 0, step_x, q, q[0]);
    printf("      step dp45: |x - (u0/k)(1 - cos wn t)| k/u0 = %.2g\n", dx);
    CHECK("step: x = (u0/k)(1 - cos wn t) (1e-9 of u0/k)", dx < 1e-9 && dx > 0);
    sim_result_free(&r);
    rc = run_opt(&sys_spring_input, p, y0, t, 300, "yoshida4", T / 2000, 0, &r);
    dx = worst_dev(&r, 0, step_x, q, q[0]);
    printf("      step yoshida4: |x - closed form| k/u0 = %.2g\n", dx);
    CHECK("step: yoshida4 (separable) agrees (1e-8)", rc == 0 && dx < 1e-8 && dx > 0);
    sim_result_free(&r);
    free(t);
}

/* Sinusoidal input, off and at resonance; 1e-9 of the largest |x| of the run (at resonance it
 * grows linearly, and so does the error) from the integration tolerance as above. */
static void test_sine_input(void)
{
    const double wus[2] = {1.3, 2.0};
    double *t = grid(400, 20.0);
    for (int k = 0; k < 2; k++) {
        double p[4] = {2.0, 8.0, 3.0, wus[k]}, y0[2] = {0, 0}, wn = 2.0;
        double q[3] = {p[2] / p[0], wn, wus[k]}, scale = 0;
        for (int i = 0; i < 400; i++)
            scale = fmax(scale, fabs(sine_x(q, t[i])));
        SimResult r;
        char name[128];
        int rc = run(&sys_spring_input, p, y0, t, 400, &r);
        double dx = worst_dev(&r, 0, sine_x, q, scale);
        printf("      sine input wu = %.1f: |x - closed form| / scale = %.2g\n", wus[k], dx);
        snprintf(name, sizeof name, "sine input wu = %.1f%s: closed-form forced solution", wus[k],
                 k ? " (resonance)" : "");
        CHECK(name, rc == 0 && r.n == 400 && dx < 1e-9 && dx > 0);
        sim_result_free(&r);
    }
    free(t);
}

/* S-93 (u0 = 0): m x'' + k x = 0, the corrected sign. From x0 the motion is x0 cos(wn t):
 * bounded by x0 and at -x0 after half a period, where the printed "m x'' - k x = 0" would give
 * x0 cosh(wn t) > 11 x0. Period 2 pi sqrt(m/k) from the peaks (events, 1e-9). Leapfrog (h =
 * T/200) keeps the energy error bounded over 200 periods: it oscillates at ~(h wn)^2/8 ~ 1e-4. */
static void test_free_spring(void)
{
    double p[4] = {0.5, 12.5, 0.0, 0.0}, y0[2] = {0.1, 0.0}, wn = 5.0, T = 2 * PI / wn;
    double ts[2] = {0.5 * T, 5.25 * T}, tp[8];
    SimResult r;
    int rc = run(&sys_spring_input, p, y0, ts, 2, &r);
    int n = rc ? 0 : event_times(&r, 0, tp, NULL, 8);
    CHECK("S-93: x(T/2) = -x0 (the corrected sign; cosh would give +11.6 x0)",
          rc == 0 && fabs(r.y[0] + y0[0]) < 1e-9 * y0[0]);
    CHECK("S-93: 5 peaks in 5.25 periods", n == 5);
    if (n == 5)
        CHECK_REL("S-93: period 2 pi sqrt(m/k)", (tp[4] - tp[0]) / 4, 2 * PI * sqrt(0.5 / 12.5),
                  1e-9);
    sim_result_free(&r);
    double *t = grid(4000, 200 * T), d[4], e0 = 0.5 * p[1] * y0[0] * y0[0], lo = 0, hi = 0;
    rc = run_opt(&sys_spring_input, p, y0, t, 4000, "leapfrog", T / 200, 0, &r);
    for (int i = 0; rc == 0 && i < r.n; i++) {
        sys_spring_input.derived(&sys_spring_input, p, r.t[i], r.y + 2 * (size_t)i, d);
        double e = fabs(d[0] - e0) / e0;
        if (i < r.n / 10)
            lo = fmax(lo, e);
        if (i >= r.n - r.n / 10)
            hi = fmax(hi, e);
    }
    printf("      S-93 leapfrog: |dE/E| first 20 periods %.3g, last 20 %.3g\n", lo, hi);
    CHECK("S-93 leapfrog: energy error nonzero, bounded (last <= 1.5 first, < 1e-3)",
          lo > 0 && hi <= 1.5 * lo && hi < 1e-3);
    sim_result_free(&r);
    free(t);
}

/* ----------------------------------------------------------------------- rod_torque ---- */

/* S-95 from rest at the horizontal: reaches the hanging position theta = -pi/2 with
 * (1/6) m l^2 w^2 = m g l/2 - tau pi/2 (event, 1e-9). With the slides' wrong sign the rod
 * would rise, not fall. */
static void test_rod_hanging(void)
{
    double p[4] = {1.5, 0.8, 9.8, 1.2}, y0[2] = {0, 0}, tend = 5.0, m = 1.5, l = 0.8;
    double w2 = (m * 9.8 * l / 2 - 1.2 * PI / 2) * 6 / (m * l * l);
    SimResult r;
    int rc = run(&sys_rod_torque, p, y0, &tend, 1, &r);
    int hang = -1;
    for (int i = 0; rc == 0 && i < r.n_events && hang < 0; i++)
        if (r.events[i].which == 0)
            hang = i;
    CHECK("rod: falls and reaches the hanging position", hang >= 0);
    if (hang < 0) {
        sim_result_free(&r);
        return;
    }
    const double *y = r.events[hang].y;
    printf("      rod: hanging at t = %.9g, omega = %.12g (want -%.12g)\n", r.events[hang].t, y[1],
           sqrt(w2));
    CHECK_REL("rod: hanging at theta = -pi/2", y[0], -PI / 2, 1e-9);
    CHECK_REL("rod: omega^2 = 3 g / l - 3 pi tau / (m l^2) there", y[1] * y[1], w2, 1e-9);
    CHECK("rod: turning clockwise there (falling)", y[1] < 0);
    sim_result_free(&r);
}

/* The energy relation with constant torque (1/6) m l^2 theta'^2 = tau (theta - theta0)
 * - m g (l/2)(sin theta - sin theta0) at every sample, from rest at theta0 = 0.3, swinging about
 * the stable equilibrium cos theta_e = 2 tau / (m g l), theta_e < 0; 1e-9 of m g l from the
 * integration tolerance. Also yoshida4 (separable) at h = 1e-3, whose error (h w)^4 ~ 1e-10. */
static void test_rod_energy(void)
{
    double m = 2.0, l = 1.2, g = 9.8, tau = 6.0, th0 = 0.3;
    double p[4] = {m, l, g, tau}, y0[2] = {th0, 0}, *t = grid(500, 6.0);
    const char *meth[2] = {NULL, "yoshida4"};
    for (int k = 0; k < 2; k++) {
        SimResult r;
        double worst = 0, scale = m * g * l;
        int rc = run_opt(&sys_rod_torque, p, y0, t, 500, meth[k], k ? 1e-3 : 0, 0, &r);
        for (int i = 0; rc == 0 && i < r.n; i++) {
            double th = r.y[2 * i], w = r.y[2 * i + 1];
            double lhs = m * l * l * w * w / 6;
            double rhs = tau * (th - th0) - m * g * l / 2 * (sin(th) - sin(th0));
            worst = fmax(worst, fabs(lhs - rhs) / scale);
        }
        char name[128];
        double lo = th0;
        for (int i = 0; rc == 0 && i < r.n; i++)
            lo = fmin(lo, r.y[2 * i]);
        printf("      rod %s: energy relation worst %.2g of m g l, lowest theta %.4g\n",
               k ? "yoshida4" : "dp45", worst, lo);
        snprintf(name, sizeof name, "rod %s: (1/6) m l^2 w^2 = tau dtheta - m g (l/2) dsin",
                 k ? "yoshida4" : "dp45");
        CHECK(name, rc == 0 && r.n == 500 && worst < 1e-9 && worst > 0 && lo < -2.0);
        sim_result_free(&r);
    }
    free(t);
}

/* Released at rest hanging (theta = -pi/2), the rod passes the unstable equilibrium
 * theta_u = arccos(q), q = tau / tau_c, tau_c = m g l / 2, when q (theta_u + pi/2) > 1 +
 * sin(theta_u) (the energy relation above at theta_u): from q = 0.7247 on (rod_torque's
 * title). At q = 0.72 it turns back below theta_u; at 0.73 it goes over the top (theta past
 * pi/2 + 1). Over 20 s: a turning run has turned several times by then. */
static void test_rod_over_the_top(void)
{
    const double qs[2] = {0.72, 0.73};
    for (int k = 0; k < 2; k++) {
        double m = 1, l = 1, g = 9.8, q = qs[k], p[4] = {m, l, g, q * m * g * l / 2};
        double y0[2] = {-PI / 2, 0}, *t = grid(4000, 20.0), top = -10;
        SimResult r;
        int rc = run(&sys_rod_torque, p, y0, t, 4000, &r);
        for (int i = 0; rc == 0 && i < r.n; i++)
            top = fmax(top, r.y[i * 2]);
        char what[96];
        snprintf(what, sizeof what, "rod: from rest hanging at tau = %.2f tau_c, %s", q,
                 k ? "over the top" : "back below theta_u");
        CHECK(what, rc == 0 && (k ? top > PI / 2 + 1 : top < acos(q)));
        if (rc == 0)
            sim_result_free(&r);
        free(t);
    }
}

/* Without torque from the horizontal the rod swings through the bottom to the horizontal on the
 * other side (turning at theta = -pi, energy); with tau = m g (l/2) cos theta_e it rests at
 * theta_e (exactly: the acceleration there is rounding). */
static void test_rod_swing(void)
{
    double p[4] = {1.0, 1.0, 9.8, 0.0}, y0[2] = {0, 0}, tend = 3.0, tt[2];
    SimResult r;
    int rc = run(&sys_rod_torque, p, y0, &tend, 1, &r);
    double th = NAN;
    for (int i = 0; rc == 0 && i < r.n_events; i++)
        if (r.events[i].which == 1 && isnan(th))
            th = r.events[i].y[0];
    CHECK_REL("rod tau = 0: turns at theta = -pi (the other horizontal)", th, -PI, 1e-9);
    sim_result_free(&r);
    double the = 0.6, pe[4] = {1.0, 1.0, 9.8, 9.8 * 0.5 * cos(0.6)}, ye[2] = {the, 0};
    tt[0] = 1.0, tt[1] = 10.0;
    rc = run(&sys_rod_torque, pe, ye, tt, 2, &r);
    CHECK("rod: rests at tau = m g (l/2) cos theta_e",
          rc == 0 && r.n == 2 && fabs(r.y[2] - the) < 1e-12);
    sim_result_free(&r);
}

/* ----------------------------------------------------------------------------- drag ---- */

/* Horizontal motion (g = 0) from v0 = 12 m/s. Linear (S-51): x = (v0/c)(1 - e^{-ct}) -> v0/c
 * and v = v0 - c x; quadratic (S-52): x = ln(1 + c v0 t)/c and v = v0 e^{-c x}. Samples to
 * 1e-9 of the scale (v0/c, v0): integration error. */
static double lin_x(const double *q, double t)
{
    return q[0] / q[1] * (1 - exp(-q[1] * t));
}

static double quad_x(const double *q, double t)
{
    return log1p(q[1] * q[0] * t) / q[1];
}

static void test_drag_horizontal(void)
{
    double v0 = 12.0, *t = grid(300, 30.0);
    for (int law = 1; law <= 2; law++) {
        double c = law == 1 ? 0.4 : 0.05, p[5] = {c, law, 0.0, v0, 0.0}, y0[4], q[2] = {v0, c};
        double dv = 0, xs = law == 1 ? v0 / c : 1.0 / c;
        SimResult r;
        sys_drag.init(&sys_drag, p, y0);
        int rc = run(&sys_drag, p, y0, t, 300, &r);
        double dx = worst_dev(&r, 0, law == 1 ? lin_x : quad_x, q, xs);
        for (int i = 0; rc == 0 && i < r.n; i++) {
            double x = r.y[4 * i], v = r.y[4 * i + 2];
            dv = fmax(dv, fabs(v - (law == 1 ? v0 - c * x : v0 * exp(-c * x))) / v0);
        }
        printf("      horizontal n=%d: x error %.2g, v(x) error %.2g, events %d\n", law, dx, dv,
               r.n_events);
        CHECK(law == 1 ? "drag S-51: x = (v0/c)(1 - e^{-ct}) and v = v0 - c x"
                       : "drag S-52: x = ln(1 + c v0 t)/c and v = v0 e^{-c x}",
              rc == 0 && r.n == 300 && dx < 1e-9 && dv < 1e-9 && dx > 0 && r.n_events == 0);
        if (law == 1)
            CHECK_REL("drag S-51: x -> v0/c (e^{-12} left at ct = 12)", r.y[4 * 299],
                      v0 / c * (1 - exp(-12.0)), 1e-9);
        sim_result_free(&r);
    }
    free(t);
}

/* Falls from rest at y = 0 (no landing: y starts at the ground and goes down). Linear (S-53):
 * v = -(g/c)(1 - e^{-ct}), y = -(g/c) t + (g/c^2)(1 - e^{-ct}); quadratic (S-55):
 * v = -v_t tanh(g t/v_t), y = -(v_t^2/g) ln cosh(g t/v_t).
 * Both approach the terminal speeds g/c and sqrt(g/c), which the derived vt reports. */
static double fall_lin_v(const double *q, double t)
{
    return -q[0] / q[1] * (1 - exp(-q[1] * t));
}

static double fall_lin_y(const double *q, double t)
{
    return -(q[0] / q[1] * t - q[0] / (q[1] * q[1]) * (1 - exp(-q[1] * t)));
}

static double fall_quad_v(const double *q, double t)
{
    double vt = sqrt(q[0] / q[1]);
    return -vt * tanh(q[0] * t / vt);
}

static double fall_quad_y(const double *q, double t)
{
    double vt = sqrt(q[0] / q[1]);
    return -vt * vt / q[0] * log(cosh(q[0] * t / vt));
}

static void test_drag_fall(void)
{
    double g = 9.8, *t = grid(300, 20.0), y0[4] = {0, 0, 0, 0};
    for (int law = 1; law <= 2; law++) {
        double c = law == 1 ? 0.5 : 0.02, p[5] = {c, law, g, 0, 0}, q[2] = {g, c}, d[4];
        double vt = law == 1 ? g / c : sqrt(g / c);
        SimResult r;
        int rc = run(&sys_drag, p, y0, t, 300, &r);
        double dv = worst_dev(&r, 3, law == 1 ? fall_lin_v : fall_quad_v, q, vt);
        double dy = worst_dev(&r, 1, law == 1 ? fall_lin_y : fall_quad_y, q, vt * vt / g);
        sys_drag.derived(&sys_drag, p, 0, y0, d);
        printf("      fall n=%d: v error %.2g, y error %.2g of the scales, v(20) = %.12g\n", law,
               dv, dy, r.y[4 * 299 + 3]);
        CHECK(law == 1 ? "drag S-53: v = (g/c)(1 - e^{-ct}), y from (7.13) (1e-9)"
                       : "drag S-55: v = v_t tanh(g t/v_t), fallen (v_t^2/g) ln cosh (1e-9)",
              rc == 0 && r.n == 300 && !r.stopped && dv < 1e-9 && dv > 0 && dy < 1e-9);
        CHECK_REL(law == 1 ? "drag: terminal speed g/c (derived vt)"
                           : "drag: terminal speed sqrt(g/c) (derived vt)",
                  d[2], vt, 1e-15);
        /* The approach: the gap to vt after 20 s is vt e^{-ct} (linear: tol 1e-5, the state
         * error 3e-11 vt over a 4.5e-5 vt gap) or ~2 vt e^{-2gt/vt} (quadratic: tol 2e-3, the
         * state error over a 4e-8 vt gap, plus the expansion's e^{-2gt/vt} ~ 2e-8). */
        double gap = vt + r.y[4 * 299 + 3];
        double want = law == 1 ? vt * exp(-c * 20) : 2 * vt * exp(-2 * g * 20 / vt);
        CHECK_REL(law == 1 ? "drag: the gap to g/c closes as e^{-ct}"
                           : "drag: the gap to sqrt(g/c) closes as 2 e^{-2gt/v_t}",
                  gap, want, law == 1 ? 1e-5 : 2e-3);
        sim_result_free(&r);
    }
    free(t);
}

/* Vertical rise from v0 = 30 m/s: the apex event at t_top = ln(1 + c v0/g)/c (linear, S-54)
 * or (v_t/g) atan(v0/v_t) (quadratic, S-56), y_max = ln(1 + v0^2/v_t^2)/(2c) (S-56) or (7.16)
 * at t_top (S-54); the landing (terminal) follows. Event targets 1e-9. */
static void test_drag_rise(void)
{
    double g = 9.8, v0 = 30.0, tend = 60.0;
    for (int law = 1; law <= 2; law++) {
        double c = law == 1 ? 0.3 : 0.01, p[5] = {c, law, g, v0, PI / 2}, y0[4];
        double vt = law == 1 ? g / c : sqrt(g / c), ttop, ymax;
        if (law == 1) {
            ttop = log1p(c * v0 / g) / c;
            ymax = -g * ttop / c + (v0 + g / c) * (1 - exp(-c * ttop)) / c;
        } else {
            ttop = vt / g * atan(v0 / vt);
            ymax = log1p(v0 * v0 / (vt * vt)) / (2 * c);
        }
        SimResult r;
        sys_drag.init(&sys_drag, p, y0);
        int rc = run(&sys_drag, p, y0, &tend, 1, &r);
        int ok = rc == 0 && r.n_events == 2 && r.events[0].which == 0 && r.stopped;
        CHECK(law == 1 ? "drag S-54: apex then landing (terminal)"
                       : "drag S-56: apex then landing (terminal)",
              ok);
        if (!ok) {
            sim_result_free(&r);
            continue;
        }
        printf("      rise n=%d: t_top %.12g (want %.12g), y_max %.12g (want %.12g)\n", law,
               r.events[0].t, ttop, r.events[0].y[1], ymax);
        CHECK_REL(law == 1 ? "drag S-54: t_top = ln(1 + c v0/g)/c"
                           : "drag S-56: t_top = (v_t/g) atan(v0/v_t)",
                  r.events[0].t, ttop, 1e-9);
        CHECK_REL(law == 1 ? "drag S-54: y_max from (7.16) at t_top"
                           : "drag S-56: y_max = ln(1 + v0^2/v_t^2)/(2c)",
                  r.events[0].y[1], ymax, 1e-9);
        /* The fall is longer than the rise and the return speed below v0 (energy lost). */
        double tfall = r.events[1].t - ttop, vret = -r.events[1].y[3];
        CHECK("drag: the fall takes longer than the rise, lands slower than v0",
              tfall > 1.01 * ttop && vret < 0.99 * v0);
        sim_result_free(&r);
    }
}

/* The linear-drag projectile (7.23)-(7.26): q = {ux, uy, c, g}. */
static double proj_x(const double *q, double t)
{
    return q[0] / q[2] * (1 - exp(-q[2] * t));
}

static double proj_y(const double *q, double t)
{
    return -q[3] * t / q[2] + (q[1] / q[2] + q[3] / (q[2] * q[2])) * (1 - exp(-q[2] * t));
}

/* Landing time: the root of (7.26) after the apex by Newton's method, a slow obvious oracle. */
static double proj_landing(const double *q)
{
    double t = 2 * q[1] / q[3];
    for (int i = 0; i < 60; i++) {
        double vy = (q[1] + q[3] / q[2]) * exp(-q[2] * t) - q[3] / q[2];
        t -= proj_y(q, t) / vy;
    }
    return t;
}

static void test_drag_projectile(void)
{
    double c = 0.25, g = 9.8, u = 40.0, al = 50 * PI / 180, p[5] = {c, 1, g, u, al}, y0[4];
    double q[4] = {u * cos(al), u * sin(al), c, g}, *t = grid(400, 20.0);
    SimResult r;
    sys_drag.init(&sys_drag, p, y0);
    int rc = run(&sys_drag, p, y0, t, 400, &r);
    double dx = worst_dev(&r, 0, proj_x, q, u / c), dy = worst_dev(&r, 1, proj_y, q, u / c);
    double tl = proj_landing(q), tt = log1p(c * q[1] / g) / c;
    int ok = rc == 0 && r.stopped && r.n_events == 2 && r.n > 10;
    printf("      projectile: x, y errors %.2g, %.2g of u/c; landing %.12g (want %.12g)\n", dx, dy,
           ok ? r.events[1].t : NAN, tl);
    CHECK("drag S-57: x, y = (7.25), (7.26) up to the landing (1e-9 of u/c)",
          ok && dx < 1e-9 && dy < 1e-9 && dx > 0);
    if (ok) {
        CHECK_REL("drag S-57: apex at ln(1 + c u_y/g)/c", r.events[0].t, tt, 1e-9);
        CHECK_REL("drag S-57: landing time, root of (7.26)", r.events[1].t, tl, 1e-9);
        CHECK_REL("drag S-57: range (7.25) at the landing", r.events[1].y[0], proj_x(q, tl), 1e-9);
        CHECK("drag S-57: range below the asymptote u_x/c and the drag-free range",
              r.events[1].y[0] < q[0] / c && r.events[1].y[0] < u * u * sin(2 * al) / g);
        /* (7.23), (7.24): the velocities at the landing */
        CHECK_REL("drag S-57: x' = u_x e^{-ct} at the landing", r.events[1].y[2],
                  q[0] * exp(-c * tl), 1e-9);
    }
    sim_result_free(&r);
    free(t);
}

/* The energy E is dissipated at the rate Pd (derived): dE/dt = Pd, checked by a central
 * difference over 1e-4 s (error ~(h^2/6) E''' ~ 1e-8 relative) for a non-integer law n = 1.5. */
static void test_drag_power(void)
{
    double p[5] = {0.02, 1.5, 9.8, 25, 0.6}, y0[4], ts[3] = {1.0 - 1e-4, 1.0, 1.0 + 1e-4}, d[3][4];
    SimResult r;
    sys_drag.init(&sys_drag, p, y0);
    int rc = run_opt(&sys_drag, p, y0, ts, 3, NULL, 0, 1e-13, &r);
    for (int i = 0; rc == 0 && i < 3; i++)
        sys_drag.derived(&sys_drag, p, ts[i], r.y + 4 * i, d[i]);
    double dedt = (d[2][1] - d[0][1]) / 2e-4;
    printf("      power: dE/dt %.10g, Pd %.10g\n", dedt, d[1][3]);
    CHECK("drag n = 1.5: dE/dt = Pd = -c |v|^(n+1) (1e-6)",
          rc == 0 && r.n == 3 && fabs(dedt - d[1][3]) < 1e-6 * fabs(d[1][3]) && d[1][3] < 0);
    sim_result_free(&r);
}

int main(void)
{
    test_shm();
    test_damped();
    test_nodes();
    test_forced();
    test_resonance();
    test_step();
    test_sine_input();
    test_free_spring();
    test_rod_hanging();
    test_rod_energy();
    test_rod_swing();
    test_rod_over_the_top();
    test_drag_horizontal();
    test_drag_fall();
    test_drag_rise();
    test_drag_projectile();
    test_drag_power();
    return check_exit();
}
