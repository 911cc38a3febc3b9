/* test_sys_particles.c - physics oracles for the particles group: rocket (S-65) speed and burnout
 * against the exact logarithm, accretion (S-64) against the closed form for a constant rate,
 * 1-D (S-62) and 2-D (S-63) collisions against the lab-frame finals and scattering angles,
 * the double Atwood machine (S-89) with the corrected x1'', and gravity with height (S-11). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "simtest.h"
#include "sim/sim.h"

extern const SystemClass sys_rocket;
extern const SystemClass sys_accretion;
extern const SystemClass sys_collision_1d;
extern const SystemClass sys_collision_2d;
extern const SystemClass sys_atwood_double;
extern const SystemClass sys_gravity_height;

static const double PI = 3.14159265358979323846;

/* sim_run from t = 0 with the given method (NULL = dp45), fixed dt and dp45 rtol (0 = the
 * default 1e-10). */
static int run_tol(const SystemClass *s, const double *p, const double *y0, const double *times,
                   int nt, const char *method, double dt, double rtol, SimResult *r)
{
    SimOptions opt = {.method = method, .dt = dt, .rtol = rtol};
    return simtest_run(s, p, y0, times, nt, &opt, r);
}

/* run_tol at the default tolerances. */
static int run(const SystemClass *s, const double *p, const double *y0, const double *times, int nt,
               const char *method, double dt, SimResult *r)
{
    return run_tol(s, p, y0, times, nt, method, dt, 0.0, r);
}

/* n evenly spaced times on (0, t1]. */
static void grid(double *times, int n, double t1)
{
    for (int i = 0; i < n; i++)
        times[i] = t1 * (i + 1) / n;
}

/* ------------------------------------------------------------------------------ rocket ---- */

enum { R_C, R_VE, R_MR, R_MF, R_U0, R_G };

/* v = u0 + v_e ln(m0 / (m0 - c t)) - g t while burning (8.36, with gravity). */
static double rocket_v(const double *p, double t)
{
    double m0 = p[R_MR] + p[R_MF];
    return p[R_U0] + p[R_VE] * log(m0 / (m0 - p[R_C] * t)) - p[R_G] * t;
}

/* y = (u0 + v_e) t - (v_e m / c) ln(m0 / m) - g t^2/2, m = m0 - c t: the integral of rocket_v. */
static double rocket_y(const double *p, double t)
{
    double m0 = p[R_MR] + p[R_MF], m = m0 - p[R_C] * t;
    return (p[R_U0] + p[R_VE]) * t - p[R_VE] * m / p[R_C] * log(m0 / m) - 0.5 * p[R_G] * t * t;
}

/* Free space: v(t) during the burn, burnout at m_f/c with the exact v_max, then coasting. */
static void test_rocket_free(void)
{
    double p[6] = {30, 2500, 1000, 3000, 100, 0}, y0[4], times[150];
    sys_rocket.init(&sys_rocket, p, y0);
    grid(times, 150, 150.0);
    SimResult r;
    int rc = run(&sys_rocket, p, y0, times, 150, NULL, 0, &r);
    CHECK("rocket: free-space run succeeds", rc == 0 && r.n == 150);
    double tb = p[R_MF] / p[R_C], werr = 0;
    for (int i = 0; i < r.n && r.t[i] < tb; i++)
        werr = fmax(werr, fabs(r.y[4 * i + 1] - rocket_v(p, r.t[i])) / rocket_v(p, r.t[i]));
    /* dp45 at rtol 1e-10: the global error stays near 1e-10 over the burn */
    printf("      rocket: worst rel error of v(t) during the burn %.3g\n", werr);
    CHECK("rocket: v = u0 + v_e ln(m0/(m0 - c t)) during the burn (rel 1e-9)", werr <= 1e-9);
    const SimEvent *ev = simtest_first_event(&r, 0);
    CHECK("rocket: one burnout event", ev && simtest_count_events(&r, 0) == 1 && r.n_events == 1);
    if (!ev) {
        sim_result_free(&r);
        return;
    }
    /* event target: located to relative 1e-9 at the default tolerances */
    CHECK_REL("rocket: burnout at t = m_f / c", ev->t, tb, 1e-9);
    double vmax = p[R_U0] + p[R_VE] * log((p[R_MR] + p[R_MF]) / p[R_MR]);
    double vapprox = p[R_U0] + p[R_VE] * log(p[R_MF] / p[R_MR]);
    CHECK_REL("rocket: v_max = u0 + v_e ln((m_R + m_f)/m_R) at burnout (exact log)", ev->y[1], vmax,
              1e-9);
    /* the notes' u0 + v_e ln(m_f/m_R) is 21 % low here (m_f = 3 m_R): far outside 1e-9 */
    printf("      rocket: v_max %.6f, the approximation ln(m_f/m_R) gives %.6f\n", ev->y[1],
           vapprox);
    CHECK("rocket: the m_f >> m_R approximation misses v_max by > 10 %",
          fabs(ev->y[1] - vapprox) > 0.1 * vmax);
    /* after burnout the engine is off: the mass is m_R exactly and v stays v_max */
    const double *yl = r.y + 4 * (size_t)(r.n - 1);
    CHECK("rocket: after burnout m = m_R exactly and burn = 0", yl[2] == p[R_MR] && yl[3] == 0);
    CHECK_REL("rocket: coasting at v_max after burnout", yl[1], vmax, 1e-9);
    CHECK_REL("rocket: distance at burnout (D)", ev->y[0], rocket_y(p, tb), 1e-9);
    sim_result_free(&r);
}

/* Vertical launch against g: v and y at burnout, then the coasting apex and the landing. */
static void test_rocket_gravity(void)
{
    double p[6] = {30, 2500, 1000, 3000, 0, 9.8}, y0[4], t1 = 1000;
    sys_rocket.init(&sys_rocket, p, y0);
    SimResult r;
    int rc = run(&sys_rocket, p, y0, &t1, 1, NULL, 0, &r);
    const SimEvent *eb = simtest_first_event(&r, 0), *ea = simtest_first_event(&r, 1),
                   *el = simtest_first_event(&r, 2);
    CHECK("rocket g: burnout, apex and landing, then stops",
          rc == 0 && eb && ea && el && r.stopped && r.n_events == 3);
    if (!(eb && ea && el)) {
        sim_result_free(&r);
        return;
    }
    double tb = p[R_MF] / p[R_C], vb = rocket_v(p, tb), yb = rocket_y(p, tb), g = p[R_G];
    CHECK_REL("rocket g: burnout at m_f / c", eb->t, tb, 1e-9);
    CHECK_REL("rocket g: v_max = v_e ln(m0/m_R) - g t_b", eb->y[1], vb, 1e-9);
    CHECK_REL("rocket g: height at burnout", eb->y[0], yb, 1e-9);
    /* coasting: a projectile from (yb, vb) */
    double ymax = yb + vb * vb / (2 * g);
    CHECK_REL("rocket g: apex time t_b + v_b/g", ea->t, tb + vb / g, 1e-9);
    CHECK_REL("rocket g: apex height y_b + v_b^2/(2g)", ea->y[0], ymax, 1e-9);
    CHECK_REL("rocket g: landing at t_apex + sqrt(2 y_max/g)", el->t,
              tb + vb / g + sqrt(2 * ymax / g), 1e-9);
    sim_result_free(&r);
    /* a thrust below the weight cannot lift off from rest */
    char err[256] = "";
    double weak[6] = {30, 2500, 10000, 3000, 0, 9.8};
    CHECK("rocket: validate refuses thrust < weight",
          system_check_params(&sys_rocket, weak, err, sizeof err) < 0 && strstr(err, "thrust"));
}

/* --------------------------------------------------------------------------- accretion ---- */

/* Constant rate k, m = m0 + k t: m v = m0 v0 + F t + g (m0 t + k t^2/2), so with u = m0 + k t,
 * v = [m0 v0 + F t]/u + (g/2k)(u - m0^2/u) and x = (m0 v0/k) ln(u/m0) + (F/k)(t - (m0/k) ln(u/m0))
 * + (g/2k^2)((u^2 - m0^2)/2 - m0^2 ln(u/m0)). */
static void accretion_exact(const double *p, double m0, double v0, double t, double *x, double *v)
{
    double g = p[0], F = p[1], k = p[2], u = m0 + k * t, L = log(u / m0);
    *v = (m0 * v0 + F * t) / u + g / (2 * k) * (u - m0 * m0 / u);
    *x = m0 * v0 / k * L + F / k * (t - m0 / k * L) +
         g / (2 * k * k) * (0.5 * (u * u - m0 * m0) - m0 * m0 * L);
}

/* Worst relative errors of x, v and the derived a over a run of 200 samples to t1; a's error is
 * relative to the largest of its terms (F + m g - k v)/m, which cancel as v nears F/k. */
static int accretion_case(const double *p, double m0, double v0, double t1, double *ex, double *ev,
                          double *ea, double *v_end)
{
    double y0[3] = {0, v0, m0}, times[200], d[4];
    grid(times, 200, t1);
    SimResult r;
    int rc = run(&sys_accretion, p, y0, times, 200, NULL, 0, &r);
    *ex = *ev = *ea = 0;
    for (int i = 0; !rc && i < r.n; i++) {
        const double *y = r.y + 3 * (size_t)i;
        double x, v, u = m0 + p[2] * r.t[i];
        accretion_exact(p, m0, v0, r.t[i], &x, &v);
        /* dv/dt = (F + m g - k v)/m with the exact v */
        double a = (p[1] + u * p[0] - p[2] * v) / u;
        sys_accretion.derived(&sys_accretion, p, r.t[i], y, d);
        *ex = fmax(*ex, fabs(y[0] - x) / fabs(x));
        *ev = fmax(*ev, fabs(y[1] - v) / fabs(v));
        double scale = (fabs(p[1]) + u * fabs(p[0]) + p[2] * fabs(v)) / u;
        *ea = fmax(*ea, fabs(d[1] - a) / scale);
        *v_end = y[1];
    }
    sim_result_free(&r);
    return rc;
}

static void test_accretion(void)
{
    /* a raindrop through a cloud: m0 = 1 kg, k = 0.5 kg/s, from rest, 40 time constants */
    double rain[3] = {9.8, 0, 0.5}, ex, ev, ea, vend;
    int rc = accretion_case(rain, 1.0, 0.0, 80.0, &ex, &ev, &ea, &vend);
    printf("      accretion rain: worst rel errors x %.3g, v %.3g, a %.3g\n", ex, ev, ea);
    /* dp45 at rtol 1e-10 on a smooth problem: global errors ~1e-10 */
    CHECK("accretion rain: run succeeds", rc == 0);
    CHECK("accretion rain: v = g (m0 t + k t^2/2)/(m0 + k t) (rel 1e-9)", ev <= 1e-9);
    CHECK("accretion rain: x(t) closed form (rel 1e-9)", ex <= 1e-9);
    CHECK("accretion rain: derived a = (g/2)(1 + m0^2/m^2) (rel 1e-9)", ea <= 1e-9);
    /* the acceleration falls from g to g/2; at t = 80 s it is g/2 (1 + 1/41^2) */
    double d[4], y[3] = {0, vend, 1 + 0.5 * 80};
    sys_accretion.derived(&sys_accretion, rain, 80, y, d);
    CHECK("accretion rain: the acceleration tends to g/2", fabs(d[1] - 4.9) < 0.01 && d[1] > 4.9);
    /* a craft pushed through dust by F = 2 N, v0 = 1 m/s: v -> F/k = 8 m/s */
    double dust[3] = {0, 2, 0.25};
    rc = accretion_case(dust, 1.0, 1.0, 400.0, &ex, &ev, &ea, &vend);
    printf("      accretion dust: worst rel errors x %.3g, v %.3g, a %.3g\n", ex, ev, ea);
    CHECK("accretion dust: v = (m0 v0 + F t)/(m0 + k t), x closed form (rel 1e-9)",
          rc == 0 && ev <= 1e-9 && ex <= 1e-9 && ea <= 1e-9);
    CHECK("accretion dust: the speed approaches F/k from below", vend < 8 && vend > 7.9);
}

/* ------------------------------------------------------------------------ collision 1-D ---- */

/* One head-on collision: contact time, lab-frame finals (S-62), energy loss, P and v_cm. */
static void c1d_case(double m1, double m2, double e, const char *method)
{
    double p[5] = {m1, m2, e, 0.1, 0.15}, v1 = 1.5, v2 = -0.5;
    double y0[4] = {0, 1.0 + p[3] + p[4], v1, v2}, times[40], d0[5], d1[5];
    grid(times, 40, 2.0);
    SimResult r;
    char name[160];
    int rc = run(&sys_collision_1d, p, y0, times, 40, method, 0.01, &r);
    snprintf(name, sizeof name, "collision_1d %s m1=%g m2=%g e=%g: one contact", method, m1, m2, e);
    CHECK(name, rc == 0 && r.n == 40 && r.n_events == 1);
    if (rc || r.n_events != 1) {
        sim_result_free(&r);
        return;
    }
    const double *yf = r.y + 4 * (size_t)(r.n - 1);
    double M = m1 + m2, mu = m1 * m2 / M;
    double v1f = ((m1 - e * m2) * v1 + (1 + e) * m2 * v2) / M;
    double v2f = ((1 + e) * m1 * v1 + (m2 - e * m1) * v2) / M;
    sys_collision_1d.derived(&sys_collision_1d, p, 0, y0, d0);
    sys_collision_1d.derived(&sys_collision_1d, p, 2.0, yf, d1);
    /* free flight is linear in t, so every method is exact up to rounding (~1e-15); the root
     * finder leaves ~1e-16 relative in the contact time: 1e-12 covers both with margin */
    snprintf(name, sizeof name, "collision_1d %s e=%g: contact at gap0/(v1 - v2)", method, e);
    CHECK_REL(name, r.events[0].t, 1.0 / (v1 - v2), 1e-12);
    snprintf(name, sizeof name, "collision_1d %s e=%g: lab-frame v1f and v2f", method, e);
    CHECK(name, fabs(yf[2] - v1f) <= 1e-12 && fabs(yf[3] - v2f) <= 1e-12);
    snprintf(name, sizeof name, "collision_1d %s e=%g: momentum and v_cm unchanged", method, e);
    CHECK(name, fabs(d1[0] - d0[0]) <= 1e-12 * fabs(d0[0]) && fabs(d1[3] - d0[3]) <= 1e-12);
    snprintf(name, sizeof name, "collision_1d %s e=%g: x_cm moves uniformly through it", method, e);
    CHECK_NEAR(name, d1[2], d0[2] + 2.0 * d0[3], 1e-12);
    double loss = 0.5 * (1 - e * e) * mu * (v1 - v2) * (v1 - v2);
    snprintf(name, sizeof name, "collision_1d %s e=%g: T loss (1 - e^2) mu (v1 - v2)^2/2", method,
             e);
    CHECK_NEAR(name, d0[1] - d1[1], loss, 1e-12 * d0[1]);
    if (e < 1) {
        snprintf(name, sizeof name, "collision_1d %s e=%g: the loss is not zero", method, e);
        CHECK(name, d0[1] - d1[1] > 1e-3 * d0[1]);
    }
    sim_result_free(&r);
}

static void test_collision_1d(void)
{
    c1d_case(1, 2, 0.8, "dp45");
    c1d_case(3, 1, 0.5, "dp45");
    c1d_case(1, 1, 1.0, "dp45");
    c1d_case(2, 3, 0.0, "dp45");
    c1d_case(1, 2, 0.8, "yoshida4");
    c1d_case(2, 3, 0.0, "rk4");
    /* receding spheres never touch */
    double p[5] = {1, 2, 0.8, 0.1, 0.15}, y0[4] = {0, 1, -1, 1}, t1 = 5;
    SimResult r;
    int rc = run(&sys_collision_1d, p, y0, &t1, 1, NULL, 0, &r);
    CHECK("collision_1d: receding spheres give no contact", rc == 0 && r.n_events == 0);
    sim_result_free(&r);
}

/* ------------------------------------------------------------------------ collision 2-D ---- */

/* Disc 1 (speed u = 1 along +x, height b) hits disc 2 at rest; r1 = r2 = 0.5 (D = 1). */
static void c2d_case(double m1, double m2, double e, double b)
{
    double p[7] = {m1, m2, e, 0.5, 0.5, 1.0, b}, y0[8], t1 = 6, d0[8], d1[8];
    sys_collision_2d.init(&sys_collision_2d, p, y0);
    SimResult r;
    char name[160];
    int rc = run(&sys_collision_2d, p, y0, &t1, 1, NULL, 0, &r);
    snprintf(name, sizeof name, "collision_2d m1/m2=%g e=%g b=%g: one contact", m1 / m2, e, b);
    CHECK(name, rc == 0 && r.n == 1 && r.n_events == 1);
    if (rc || r.n_events != 1) {
        sim_result_free(&r);
        return;
    }
    const double *yf = r.y;
    double M = m1 + m2, mu = m1 * m2 / M, phi = asin(b), vc = m1 / M;
    sys_collision_2d.derived(&sys_collision_2d, p, 0, y0, d0);
    sys_collision_2d.derived(&sys_collision_2d, p, t1, yf, d1);
    /* contact when the centres are D = 1 apart: x1 = -sqrt(1 - b^2), from x1(0) = -2; the
     * hypot event function is smooth, so the root is good to ~1e-15 */
    snprintf(name, sizeof name, "collision_2d b=%g e=%g: contact at (2 - sqrt(1 - b^2))/u", b, e);
    CHECK_REL(name, r.events[0].t, 2 - sqrt(1 - b * b), 1e-12);
    /* CM-frame angle of disc 1 after the collision */
    double thc = atan2(yf[5], yf[4] - vc), v1fp = hypot(yf[4] - vc, yf[5]);
    double gamma = e == 1 ? m1 / m2 : vc / v1fp;
    snprintf(name, sizeof name, "collision_2d b=%g e=%g: tan th1 = sin thc/(cos thc + gamma)", b,
             e);
    CHECK_NEAR(name, d1[6], atan2(sin(thc), cos(thc) + gamma), 1e-12);
    /* the impulse is along the line of centres, at -phi (sin phi = b/D), whatever e */
    snprintf(name, sizeof name, "collision_2d b=%g e=%g: th2 = -asin(b/D)", b, e);
    CHECK_NEAR(name, d1[7], -phi, 1e-12);
    snprintf(name, sizeof name, "collision_2d b=%g e=%g: momentum conserved", b, e);
    CHECK(name, fabs(d1[0] - m1) <= 1e-13 && fabs(d1[1]) <= 1e-13);
    double loss = 0.5 * (1 - e * e) * mu * cos(phi) * cos(phi);
    snprintf(name, sizeof name, "collision_2d b=%g e=%g: T loss (1 - e^2) mu (u cos phi)^2/2", b,
             e);
    CHECK_NEAR(name, d0[2] - d1[2], loss, 1e-13);
    if (e == 1) {
        /* elastic hard discs: the CM angle is pi - 2 phi, and th2 = (pi - thc)/2 (S-63) */
        snprintf(name, sizeof name, "collision_2d b=%g: elastic thc = pi - 2 asin(b/D)", b);
        CHECK_NEAR(name, thc, PI - 2 * phi, 1e-12);
        snprintf(name, sizeof name, "collision_2d b=%g: elastic |th2| = (pi - thc)/2", b);
        CHECK_NEAR(name, -d1[7], 0.5 * (PI - thc), 1e-12);
    }
    sim_result_free(&r);
}

static void test_collision_2d(void)
{
    c2d_case(1, 2, 1.0, 0.2);
    c2d_case(1, 2, 1.0, 0.5);
    c2d_case(1, 2, 1.0, 0.9);
    c2d_case(3, 1, 1.0, 0.6);
    c2d_case(1, 2, 0.5, 0.5);
    /* equal masses, elastic: the discs leave at right angles */
    double p[7] = {1, 1, 1, 0.5, 0.5, 1, 0.4}, y0[8], t1 = 6;
    sys_collision_2d.init(&sys_collision_2d, p, y0);
    SimResult r;
    int rc = run(&sys_collision_2d, p, y0, &t1, 1, NULL, 0, &r);
    CHECK("collision_2d equal masses: one contact", rc == 0 && r.n_events == 1 && r.n == 1);
    if (!rc && r.n == 1) {
        double dot = r.y[4] * r.y[6] + r.y[5] * r.y[7];
        CHECK_NEAR("collision_2d equal masses: final velocities perpendicular", dot, 0, 1e-14);
        CHECK("collision_2d equal masses: both move", hypot(r.y[4], r.y[5]) > 0.1);
    }
    sim_result_free(&r);
    /* fixed steps of 1 s, longer than the 0.87 s for which the straight paths at b = 0.9 would
     * overlap: the event function decreases linearly to contact, so no step jumps over it */
    double pt[7] = {1, 2, 1, 0.5, 0.5, 1, 0.9};
    sys_collision_2d.init(&sys_collision_2d, pt, y0);
    rc = run(&sys_collision_2d, pt, y0, &t1, 1, "rk4", 1.0, &r);
    CHECK("collision_2d rk4 dt = 1 s: contact found despite the short overlap",
          rc == 0 && r.n_events == 1);
    if (r.n_events == 1)
        CHECK_REL("collision_2d rk4 dt = 1 s: contact time", r.events[0].t, 2 - sqrt(1 - 0.81),
                  1e-12);
    sim_result_free(&r);
    /* a miss: b > r1 + r2 */
    double pm[7] = {1, 2, 1, 0.5, 0.5, 1, 1.2};
    sys_collision_2d.init(&sys_collision_2d, pm, y0);
    rc = run(&sys_collision_2d, pm, y0, &t1, 1, NULL, 0, &r);
    CHECK("collision_2d: b > r1 + r2 misses", rc == 0 && r.n_events == 0);
    sim_result_free(&r);
}

/* ------------------------------------------------------------------------ double Atwood ---- */

enum { A_M1, A_M2, A_SM1, A_SM2, A_G, A_K1, A_K2 };

/* The catalog's accelerations with the corrected x1'' (2 M2; the notes print 2 M1). */
static void atwood_exact(const double *p, double *A, double *a, double *a_doc)
{
    double M1 = p[A_M1], M2 = p[A_M2], m1 = p[A_SM1], m2 = p[A_SM2], g = p[A_G];
    double D = (M1 + M2) * (m1 + m2) + 4 * m1 * m2;
    *A = g * ((M1 - M2) * (m1 + m2) + 4 * m1 * m2) / D;
    *a = 2 * M2 * (m1 - m2) * g / D;
    *a_doc = 2 * M1 * (m1 - m2) * g / D;
}

/* Energy T + V of the catalog's Lagrangian at (X, x, V, v). */
static double atwood_energy(const double *p, double X, double x, double V, double v)
{
    double M1 = p[A_M1], M2 = p[A_M2], m1 = p[A_SM1], m2 = p[A_SM2], g = p[A_G];
    double T = 0.5 * ((M1 + M2) * V * V + m1 * (V + v) * (V + v) + m2 * (V - v) * (V - v));
    return T - g * (M1 * X + M2 * (p[A_K1] - X) + m1 * (X + x) + m2 * (X + p[A_K2] - x));
}

static void test_atwood_defaults(void)
{
    double p[7] = {3, 4, 1, 2, 9.8, 2, 1}, y0[4], t1 = 5, A, a, a_doc, d[9];
    sys_atwood_double.init(&sys_atwood_double, p, y0);
    atwood_exact(p, &A, &a, &a_doc);
    SimResult r;
    int rc = run(&sys_atwood_double, p, y0, &t1, 1, NULL, 0, &r);
    /* m1 rises to its pulley first: x1 = x1_0 + a t^2/2 = 0 */
    const SimEvent *ev = simtest_first_event(&r, 2);
    CHECK("atwood_double: stops when m1 reaches the movable pulley",
          rc == 0 && r.stopped && ev && r.n_events == 1);
    if (!ev) {
        sim_result_free(&r);
        return;
    }
    double tc = sqrt(2 * y0[1] / -a);
    CHECK_REL("atwood_double: m1_top at sqrt(2 x1_0 / |x1''|)", ev->t, tc, 1e-9);
    /* quadratic motion: dp45 is exact up to rounding */
    CHECK_REL("atwood_double: X1'' = g[(M1 - M2)(m1 + m2) + 4 m1 m2]/D", ev->y[2] / ev->t, A,
              1e-12);
    CHECK_REL("atwood_double: x1'' = 2 M2 (m1 - m2) g / D", ev->y[3] / ev->t, a, 1e-12);
    CHECK("atwood_double: the printed 2 M1 form differs by > 10 %",
          fabs(ev->y[3] / ev->t - a_doc) > 0.1 * fabs(a));
    sys_atwood_double.derived(&sys_atwood_double, p, ev->t, ev->y, d);
    CHECK("atwood_double: string lengths X1 + X2 = k1, x1 + x2 = k2",
          fabs(ev->y[0] + d[0] - p[A_K1]) < 1e-15 && fabs(ev->y[1] + d[1] - p[A_K2]) < 1e-15);
    double E0 = atwood_energy(p, y0[0], y0[1], 0, 0);
    CHECK_NEAR("atwood_double: energy conserved", d[6], E0, 1e-12 * fabs(E0));
    /* with the printed x1'' the energy would not be conserved */
    double t = ev->t, Ed = atwood_energy(p, y0[0] + A * t * t / 2, y0[1] + a_doc * t * t / 2, A * t,
                                         a_doc * t);
    CHECK("atwood_double: the printed 2 M1 would violate energy conservation",
          fabs(Ed - E0) > 1e-3 * fabs(E0));
    /* Newton for the movable pulley and for m2, with the derived tensions */
    double Fu = d[7], Fl = d[8];
    CHECK_REL("atwood_double: M1 X1'' = M1 g + 2 F_low - F_up", p[A_M1] * A,
              p[A_M1] * p[A_G] + 2 * Fl - Fu, 1e-12);
    CHECK_REL("atwood_double: m2 (X1'' - x1'') = m2 g - F_low", p[A_SM2] * (A - a),
              p[A_SM2] * p[A_G] - Fl, 1e-12);
    sim_result_free(&r);
}

/* M2 = 0: everything falls freely; x1'' = 0 and X1'' = g, until M1 passes the string's end. */
static void test_atwood_free_fall(void)
{
    double p[7] = {3, 0, 1, 2, 9.8, 2, 1}, y0[4], times[20], A, a, a_doc;
    sys_atwood_double.init(&sys_atwood_double, p, y0);
    atwood_exact(p, &A, &a, &a_doc);
    grid(times, 20, 0.6);
    SimResult r;
    int rc = run(&sys_atwood_double, p, y0, times, 20, NULL, 0, &r);
    double wx = 0, wX = 0;
    for (int i = 0; !rc && i < r.n; i++) {
        double t = r.t[i];
        wx = fmax(wx, fabs(r.y[4 * i + 1] - y0[1]));
        wX = fmax(wX, fabs(r.y[4 * i] - (y0[0] + 0.5 * p[A_G] * t * t)));
    }
    CHECK("atwood_double M2 = 0: run succeeds", rc == 0 && r.n > 0);
    CHECK("atwood_double M2 = 0: x1'' = 0 exactly, the printed 2 M1 form is not",
          a == 0 && fabs(a_doc) > 1);
    CHECK_NEAR("atwood_double M2 = 0: x1 stays constant", wx, 0, 1e-12);
    CHECK_NEAR("atwood_double M2 = 0: X1 falls freely, X1_0 + g t^2/2", wX, 0, 1e-12);
    /* M2 reaches the fixed pulley when X1 = k1: t = sqrt(2 (k1 - X1_0)/g) */
    const SimEvent *ev = simtest_first_event(&r, 1);
    CHECK("atwood_double M2 = 0: M2_top stops the run", ev && r.stopped);
    if (ev)
        CHECK_REL("atwood_double M2 = 0: M2_top at sqrt(2 (k1 - X1_0)/g)", ev->t,
                  sqrt(2 * (p[A_K1] - y0[0]) / p[A_G]), 1e-9);
    sim_result_free(&r);
}

/* ------------------------------------------------------------------------ gravity height ---- */

/* Time from the surface to the apex for speed v0 < v_esc: the radial Kepler orbit r = a(1 -
 * cos eta), t = sqrt(a^3/mu)(eta - sin eta), apex at eta = pi (D). */
static double gh_apex_time(double gs, double R, double v0)
{
    double mu = gs * R * R, E = 0.5 * v0 * v0 - mu / R, a = mu / (-2 * E);
    double eta0 = acos(1 - R / a);
    return sqrt(a * a * a / mu) * (PI - (eta0 - sin(eta0)));
}

/* A bound launch: apex height (3.28), apex and return times, energy (3.26), at dp45 rtol. */
static void gh_bound(double v0, double rtol)
{
    double p[2] = {9.8, 6.4e6}, y0[2] = {0, v0}, times[200], gs = p[0], R = p[1];
    double ta = gh_apex_time(gs, R, v0);
    grid(times, 200, 2.5 * ta);
    SimResult r;
    char name[160];
    int rc = run_tol(&sys_gravity_height, p, y0, times, 200, NULL, 0, rtol, &r);
    const SimEvent *ea = simtest_first_event(&r, 0), *es = simtest_first_event(&r, 1);
    snprintf(name, sizeof name, "gravity_height v0=%g: apex, then the surface stops the run", v0);
    CHECK(name, rc == 0 && ea && es && r.stopped && r.n_events == 2);
    if (!(ea && es)) {
        sim_result_free(&r);
        return;
    }
    double ymax = v0 * v0 * R / (2 * gs * R - v0 * v0), hconst = v0 * v0 / (2 * gs);
    snprintf(name, sizeof name, "gravity_height v0=%g: y_max = v0^2 R/(2 g_s R - v0^2)", v0);
    CHECK_REL(name, ea->y[0], ymax, 1e-9);
    snprintf(name, sizeof name, "gravity_height v0=%g: apex time (radial Kepler, D)", v0);
    CHECK_REL(name, ea->t, ta, 1e-9);
    snprintf(name, sizeof name, "gravity_height v0=%g: back at 2 t_apex with speed v0", v0);
    CHECK(name, fabs(es->t - 2 * ta) <= 1e-9 * ta && fabs(es->y[1] + v0) <= 1e-9 * v0);
    /* higher than the constant-g v0^2/2g by the factor 1/(1 - v0^2/(2 g_s R)) */
    snprintf(name, sizeof name, "gravity_height v0=%g: y_max / (v0^2/2g) = 1/(1 - v0^2/v_esc^2)",
             v0);
    CHECK_REL(name, ea->y[0] / hconst, 1 / (1 - v0 * v0 / (2 * gs * R)), 1e-9);
    double werr = 0;
    for (int i = 0; i < r.n; i++) {
        double y = r.y[2 * i], v = r.y[2 * i + 1];
        double lhs = 0.5 * v * v - 0.5 * v0 * v0, rhs = gs * R * R * (1 / (R + y) - 1 / R);
        werr = fmax(werr, fabs(lhs - rhs) / (0.5 * v0 * v0));
    }
    snprintf(name, sizeof name, "gravity_height v0=%g: energy relation (3.26) (rel 1e-9)", v0);
    CHECK(name, werr <= 1e-9 && r.n > 10);
    sim_result_free(&r);
}

static void test_gravity_height(void)
{
    double gs = 9.8, R = 6.4e6, vesc = sqrt(2 * gs * R);
    CHECK_REL("gravity_height: v_esc = sqrt(2 g_s R) = 11.2 km/s", vesc, 11200.0, 1e-15);
    gh_bound(500, 0);
    gh_bound(5000, 0);
    /* near escape y_max = v0^2 R/(v_esc^2 - v0^2) amplifies an energy error 1/(1 - 0.99^2) = 50
     * times: at the default rtol the apex is off by 1.3e-9 (integration, not event location), so
     * this case runs at rtol 1e-12 */
    gh_bound(0.99 * vesc, 1e-12);
    /* escape at 1.02 v_esc: no apex; v^2 - v_esc(y)^2 stays v0^2 - v_esc^2 > 0 */
    double p[2] = {gs, R}, v0 = 1.02 * vesc, y0[2] = {0, v0}, times[50], d[4];
    grid(times, 50, 1e7);
    SimResult r;
    int rc = run(&sys_gravity_height, p, y0, times, 50, NULL, 0, &r);
    CHECK("gravity_height escape: no apex and no return", rc == 0 && r.n == 50 && r.n_events == 0);
    double vinf2 = v0 * v0 - vesc * vesc, werr = 0, vmin = INFINITY;
    for (int i = 0; i < r.n; i++) {
        sys_gravity_height.derived(&sys_gravity_height, p, r.t[i], r.y + 2 * (size_t)i, d);
        double v = r.y[2 * i + 1];
        werr = fmax(werr, fabs(v * v - d[2] * d[2] - vinf2) / vinf2);
        vmin = fmin(vmin, v);
    }
    printf("      gravity_height escape: v(1e7 s) = %.2f m/s, v_inf = %.2f m/s\n",
           r.n ? r.y[2 * r.n - 1] : NAN, sqrt(vinf2));
    /* vinf2 is 4 % of v0^2: the 1e-10 energy accuracy becomes ~3e-9 of it */
    CHECK("gravity_height escape: v^2 - v_esc(y)^2 = v0^2 - v_esc^2 (rel 1e-8)", werr <= 1e-8);
    CHECK("gravity_height escape: v stays above v_inf", vmin > sqrt(vinf2));
    sim_result_free(&r);
}

int main(void)
{
    test_rocket_free();
    test_rocket_gravity();
    test_accretion();
    test_collision_1d();
    test_collision_2d();
    test_atwood_defaults();
    test_atwood_free_fall();
    test_gravity_height();
    return check_exit();
}
