/* test_sys_orbits.c - physics oracles of the orbits group (catalog chapter 9, S-61): power-law
 * central forces (S-80 apsidal angle, circular orbits, radial period, instability for n < -3),
 * f = -(h/r^2 + k/r^4) (S-83), Kepler hyperbola and parabola (S-78), Rutherford scattering (S-79),
 * the two-body problem (S-61), the logarithmic spiral (S-81) and the circle through the centre
 * (S-82). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "simtest.h"
#include "sim/sim.h"

extern const SystemClass sys_kepler;
extern const SystemClass sys_central_power;
extern const SystemClass sys_central_h_k;
extern const SystemClass sys_rutherford;
extern const SystemClass sys_two_body;
extern const SystemClass sys_log_spiral;
extern const SystemClass sys_circle_through_centre;

static const double PI = 3.14159265358979323846;

/* ------------------------------------------------------------------------- helpers ---- */

/* sim_run from t = 0 with dp45 at rtol (0 = the default 1e-10); prints a failure. */
static int run(const SystemClass *s, const double *p, const double *y0, const double *times, int nt,
               double rtol, SimResult *r)
{
    SimOptions opt = {.rtol = rtol, .atol = rtol > 0 ? 1e-2 * rtol : 0};
    return simtest_run(s, p, y0, times, nt, &opt, r);
}

/* n sample times evenly spaced on (0, tend]; caller frees. */
static double *grid(int n, double tend)
{
    double *t = malloc((size_t)n * sizeof *t);
    for (int i = 0; t && i < n; i++)
        t[i] = tend * (i + 1) / n;
    return t;
}

/* d reduced into [-pi, pi). */
static double wrap_pi(double d)
{
    return d - 2.0 * PI * floor(d / (2.0 * PI) + 0.5);
}

/* Continuous polar angle of each event of r (planar state x, y first), unwrapped along the
 * samples (which must be dense enough to turn less than pi between neighbours), from theta(0)
 * = atan2(y0). Writes r->n_events angles to th. */
static void event_angles(const SimResult *r, const double *y0, double *th)
{
    double prev = atan2(y0[1], y0[0]), acc = prev;
    int i = 0;
    for (int e = 0; e < r->n_events; e++) {
        /* Advance along the samples up to the event. */
        while (i < r->n && r->t[i] <= r->events[e].t) {
            const double *y = r->y + (size_t)i * r->n_state;
            double a = atan2(y[1], y[0]);
            acc += wrap_pi(a - prev), prev = a, i++;
        }
        const double *ye = r->events[e].y;
        th[e] = acc + wrap_pi(atan2(ye[1], ye[0]) - prev);
    }
}

/* ------------------------------------------------------------------- central_power ---- */

/* Circular orbits at r = a: h^2 = k a^(n+3) (9.28), speed sqrt(k a^(n+1)). Over three periods
 * r stays at a and the body returns to its start: dp45 at rtol 1e-12 keeps the global (mostly
 * phase) error near 1e-10 over a few periods; 1e-9 bounds it. */
static void test_power_circular(void)
{
    const double ns[5] = {-2.5, -1.0, 0.0, 1.0, 2.0};
    for (int c = 0; c < 5; c++) {
        double k = 1.7, n = ns[c], a = 1.3, p[3] = {k, n, 0.0};
        double v = sqrt(k * pow(a, n + 1)), T = 2 * PI * a / v;
        double y0[4] = {a, 0, 0, v}, worst = 0, d[6];
        double *ts = grid(300, 3 * T);
        SimResult r;
        int rc = run(&sys_central_power, p, y0, ts, 300, 1e-12, &r);
        for (int i = 0; rc == 0 && i < r.n; i++) {
            sys_central_power.derived(&sys_central_power, p, r.t[i], r.y + 4 * (size_t)i, d);
            worst = fmax(worst, fabs(d[2] - a) / a);
        }
        const double *ye = r.y + 4 * (size_t)(r.n - 1);
        double back = hypot(ye[0] - a, ye[1]) / a;
        char name[128];
        printf("      n = %4.1f circular: max |r - a|/a %.2g, return after 3 T %.2g\n", n, worst,
               back);
        snprintf(name, sizeof name, "central_power n=%.1f: circular orbit at h^2 = k a^(n+3)", n);
        CHECK(name, rc == 0 && r.n == 300 && worst <= 1e-9);
        snprintf(name, sizeof name, "central_power n=%.1f: period 2 pi a / sqrt(k a^(n+1))", n);
        CHECK(name, rc == 0 && back <= 1e-9);
        sim_result_free(&r);
        free(ts);
    }
}

/* Start at r = a, rdot = 0 with (1 + dv) times the circular speed: the start is a periapsis.
 * Measures the apsidal angle psi (periapsis to apoapsis, from the first full radial period) and
 * the radial period T_r against the linear theory about the circular orbit of the same L,
 * a_c = a (1 + dv)^(2/(n+3)): psi = pi / sqrt(n+3), T_r = 2 pi / sqrt(k (n+3) a_c^(n-1)) (9.31).
 * Returns 0 and the two relative errors, or -1. rtol 1e-12 keeps the integration error (~1e-11)
 * far below the O(dv^2) errors of the linearisation that the tests measure. */
static int power_apsides(double n, double dv, double *e_psi, double *e_tr)
{
    double k = 0.8, a = 1.1, p[3] = {k, n, 0.0};
    double vc = sqrt(k * pow(a, n + 1)), y0[4] = {a, 0, 0, (1 + dv) * vc};
    double ac = a * pow(1 + dv, 2.0 / (n + 3));
    double Tr = 2 * PI / sqrt(k * (n + 3) * pow(ac, n - 1)), psi = PI / sqrt(n + 3);
    int ns = 800;
    double *ts = grid(ns, 2.2 * Tr), th[16];
    SimResult r;
    int rc = run(&sys_central_power, p, y0, ts, ns, 1e-12, &r);
    free(ts);
    /* Expect apoapsis, periapsis, apoapsis, periapsis in 2.2 radial periods. */
    if (rc || r.n_events != 4 || r.events[0].which != 1 || r.events[1].which != 0) {
        printf("      n = %g: %d events\n", n, r.n_events);
        sim_result_free(&r);
        return -1;
    }
    event_angles(&r, y0, th);
    *e_psi = fabs(th[3] / 4.0 - psi) / psi;
    *e_tr = fabs(r.events[3].t / 2.0 - Tr) / Tr;
    sim_result_free(&r);
    return 0;
}

/* Apsidal angle pi / sqrt(n + 3) (S-80 (D)) and radial period (9.31). n = 1 (centred ellipse)
 * and n = -2 (Kepler ellipse) are exact at any amplitude: only the integration error (1e-9
 * bound at rtol 1e-12). Other powers: the linear theory's error is second order in the
 * amplitude, so it is nonzero, below 1e-4 at dv = 2e-3 and grows 4x (3 to 5) when dv doubles. */
static void test_power_apsides(void)
{
    const double ns[6] = {1.0, -2.0, 0.0, -1.0, -1.5, 2.0};
    for (int c = 0; c < 6; c++) {
        double n = ns[c], ep1, et1, ep2, et2;
        char name[128];
        int ok = power_apsides(n, 2e-3, &ep1, &et1) == 0 && power_apsides(n, 4e-3, &ep2, &et2) == 0;
        printf("      n = %4.1f: psi %.2f deg; rel err psi %.2g / %.2g, T_r %.2g / %.2g "
               "(dv 2e-3 / 4e-3)\n",
               n, 180.0 / sqrt(n + 3), ep1, ep2, et1, et2);
        snprintf(name, sizeof name, "central_power n=%.1f: apsidal angle pi/sqrt(n+3) = %.2f deg",
                 n, 180.0 / sqrt(n + 3));
        if (n == 1.0 || n == -2.0) {
            CHECK(name, ok && ep1 <= 1e-9 && ep2 <= 1e-9);
        } else {
            CHECK(name, ok && ep1 > 0 && ep1 <= 1e-4 && ep2 / ep1 > 3 && ep2 / ep1 < 5);
        }
        snprintf(name, sizeof name, "central_power n=%.1f: radial period (9.31)", n);
        if (n == 1.0) {
            CHECK(name, ok && et1 <= 1e-9 && et2 <= 1e-9);
        } else {
            CHECK(name, ok && et1 > 0 && et1 <= 1e-4 && et2 / et1 > 3 && et2 / et1 < 5);
        }
    }
    /* The document's numbers: 90 deg for n = 1 and 103.92 deg for n = 0 (5 significant
     * figures). */
    CHECK_NEAR("central_power: n = 0 apsidal angle 103.92 deg", 180.0 / sqrt(3.0), 103.92, 5e-3);
}

/* Linearisation about the circular orbit at a of f = -k r^n with the circular L and r(0) =
 * a (1 + d): x = r - a obeys x'' = -k (n+3) a^(n-1) x (9.29). Returns the largest relative
 * deviation of x(t) from a d cos(w t) (stable) or a d cosh(l t) (unstable) over [0, tend]
 * and the largest |x|/(a d). rtol 1e-12 with d = 1e-6: the integration error fed into the
 * unstable mode is ~1e-6 of the perturbation. */
static double power_perturbed(double n, double d, double tend, double *grow)
{
    double k = 1.0, a = 1.0, p[3] = {k, n, 0.0};
    double w2 = k * (n + 3) * pow(a, n - 1), L = sqrt(k * pow(a, n + 3)), r0 = a * (1 + d);
    double y0[4] = {r0, 0, 0, L / r0}, dd[6], worst = 0;
    int ns = 200;
    double *ts = grid(ns, tend);
    SimResult r;
    int rc = run(&sys_central_power, p, y0, ts, ns, 1e-12, &r);
    *grow = 0;
    for (int i = 0; rc == 0 && i < r.n; i++) {
        sys_central_power.derived(&sys_central_power, p, r.t[i], r.y + 4 * (size_t)i, dd);
        double s = sqrt(fabs(w2)) * r.t[i];
        double want = a * d * (w2 > 0 ? cos(s) : cosh(s)), x = dd[2] - a;
        worst = fmax(worst, fabs(x - want) / (a * d * (w2 > 0 ? 1.0 : cosh(s))));
        *grow = fmax(*grow, fabs(x) / (a * d));
    }
    int full = rc == 0 && r.n == ns;
    free(ts);
    sim_result_free(&r);
    return full ? worst : INFINITY;
}

/* n > -3 stable, n < -3 unstable (S-80): at n = -4 the perturbation grows like cosh(l t),
 * l^2 = k |n+3| a^(n-1), by ~100x in ln(200)/l; at n = -2.5 it oscillates like cos(w t) with
 * |x| <= a d. The tolerance 1e-3 is the linearisation's O(x/a) error (x/a <= 1e-4 here). */
static void test_power_stability(void)
{
    double grow_u, grow_s;
    double eu = power_perturbed(-4.0, 1e-6, log(200.0), &grow_u);
    double es = power_perturbed(-2.5, 1e-6, 2 * PI / sqrt(0.5) * 3, &grow_s);
    printf("      n = -4: growth %.1f, rel dev from cosh %.2g; n = -2.5: max |x|/(a d) %.3f, "
           "rel dev from cos %.2g\n",
           grow_u, eu, grow_s, es);
    CHECK("central_power n=-4: circular orbit unstable, x = a d cosh(l t)",
          grow_u > 90 && eu > 0 && eu < 1e-3);
    CHECK("central_power n=-2.5: stable, x = a d cos(w t)", grow_s < 1.001 && es < 1e-3);
}

/* Energy E = v^2/2 + V(r) is conserved to ~1e-9 relative over five radial periods of the default
 * rosette (dp45 at the default rtol); and the centre event ends a plunging orbit at r_stop. */
static void test_power_energy(void)
{
    double p[3], y0[4], d0[6], d1[6], tend = 40.0;
    system_defaults(&sys_central_power, p);
    sys_central_power.init(&sys_central_power, p, y0);
    SimResult r;
    int rc = run(&sys_central_power, p, y0, &tend, 1, 0.0, &r);
    sys_central_power.derived(&sys_central_power, p, 0, y0, d0);
    sys_central_power.derived(&sys_central_power, p, tend, r.y, d1);
    printf("      default rosette: |dE/E| %.2g, |dL/L| %.2g after t = 40\n",
           fabs(d1[0] - d0[0]) / fabs(d0[0]), fabs(d1[1] - d0[1]) / d0[1]);
    CHECK("central_power: energy and angular momentum conserved (1e-8)",
          rc == 0 && fabs(d1[0] - d0[0]) <= 1e-8 * fabs(d0[0]) &&
              fabs(d1[1] - d0[1]) <= 1e-8 * d0[1]);
    sim_result_free(&r);
    /* n = -4 with too little L (half the circular speed) falls in: terminal at r_stop. */
    double pp[3] = {1.0, -4.0, 0.05}, yy[4] = {1, 0, 0, 0.5}, te = 100.0;
    rc = run(&sys_central_power, pp, yy, &te, 1, 0.0, &r);
    double rs = rc == 0 && r.stopped
                    ? hypot(r.events[r.n_events - 1].y[0], r.events[r.n_events - 1].y[1])
                    : 0;
    CHECK("central_power: plunge ends at the centre event r = r_stop (rel 1e-9)",
          r.stopped && r.events[r.n_events - 1].which == 2 && fabs(rs - 0.05) <= 1e-9 * 0.05);
    sim_result_free(&r);
}

/* --------------------------------------------------------------------- central_h_k ---- */

/* Circular radius of f = -(h/r^2 + k/r^4) for specific angular momentum L: L^2 = h a + k/a,
 * the larger root (the stable branch) when big = 1, else the smaller one. */
static double hk_radius(double h, double k, double L, int big)
{
    double L2 = L * L, s = sqrt(L2 * L2 - 4 * h * k);
    return big ? (L2 + s) / (2 * h) : 2 * k / (L2 + s);
}

/* Radial period of a nearly circular orbit at a = 1.5 sqrt(k/h), started at periapsis with
 * (1 + dv) times the circular speed, against 2 pi / w_r, w_r^2 = h/a_c^3 - k/a_c^5 (S-83 (D))
 * at the circular radius a_c of the same L. Returns the relative error, or -1. */
static double hk_period_err(double dv)
{
    double h = 2.0, k = 0.5, a = 1.5 * sqrt(k / h), p[3] = {h, k, 0.0};
    double vc = sqrt(h / a + k / (a * a * a)), y0[4] = {a, 0, 0, (1 + dv) * vc};
    double ac = hk_radius(h, k, a * y0[3], 1);
    double Tr = 2 * PI / sqrt(h / (ac * ac * ac) - k / pow(ac, 5)), tend = 2.2 * Tr;
    SimResult r;
    int rc = run(&sys_central_h_k, p, y0, &tend, 1, 1e-12, &r);
    double err = -1;
    if (rc == 0 && r.n_events == 4 && r.events[3].which == 0)
        err = fabs(r.events[3].t / 2 - Tr) / Tr;
    sim_result_free(&r);
    return err;
}

/* As power_perturbed, for the h-k force at a with the circular L and r(0) = a (1 + d):
 * x'' = -(h/a^3 - k/a^5) x. */
static double hk_perturbed(double a, double d, double tend, double *grow)
{
    double h = 2.0, k = 0.5, p[3] = {h, k, 0.0};
    double w2 = h / (a * a * a) - k / pow(a, 5), L = sqrt(h * a + k / a), r0 = a * (1 + d);
    double y0[4] = {r0, 0, 0, L / r0}, dd[6], worst = 0;
    int ns = 200;
    double *ts = grid(ns, tend);
    SimResult r;
    int rc = run(&sys_central_h_k, p, y0, ts, ns, 1e-12, &r);
    *grow = 0;
    for (int i = 0; rc == 0 && i < r.n; i++) {
        sys_central_h_k.derived(&sys_central_h_k, p, r.t[i], r.y + 4 * (size_t)i, dd);
        double s = sqrt(fabs(w2)) * r.t[i], big = w2 > 0 ? 1.0 : cosh(s);
        double want = a * d * (w2 > 0 ? cos(s) : cosh(s));
        worst = fmax(worst, fabs(dd[2] - a - want) / (a * d * big));
        *grow = fmax(*grow, fabs(dd[2] - a) / (a * d));
    }
    int full = rc == 0 && r.n == ns;
    free(ts);
    sim_result_free(&r);
    return full ? worst : INFINITY;
}

/* Stable iff a^2 > k/h (S-83, the corrected reading of "a2 h k"). On both sides of
 * a* = sqrt(k/h): 1.5 a* oscillates (cos, w_r^2 = h/a^3 - k/a^5), 0.7 a* grows (cosh,
 * l^2 = k/a^5 - h/a^3). 1e-3: the linearisation's O(x/a) with x/a <= 1e-4. The radial period
 * error is the O(dv^2) of the linear theory: nonzero, < 1e-4 at dv = 1e-3, x4 when dv doubles
 * (this a is near the critical radius, where the anharmonic terms are large). */
static void test_hk(void)
{
    double h = 2.0, k = 0.5, as = sqrt(k / h), gs, gu;
    double wu = sqrt(k / pow(0.7 * as, 5) - h / pow(0.7 * as, 3));
    double ws = sqrt(h / pow(1.5 * as, 3) - k / pow(1.5 * as, 5));
    double es = hk_perturbed(1.5 * as, 1e-6, 3 * 2 * PI / ws, &gs);
    double eu = hk_perturbed(0.7 * as, 1e-6, log(200.0) / wu, &gu);
    printf("      a = 1.5 a*: max |x|/(a d) %.4f, dev %.2g; a = 0.7 a*: growth %.1f, dev %.2g\n",
           gs, es, gu, eu);
    CHECK("central_h_k a^2 > k/h: stable, x = a d cos(w_r t)", gs < 1.001 && es < 1e-3);
    CHECK("central_h_k a^2 < k/h: unstable, x = a d cosh(l t)", gu > 90 && eu > 0 && eu < 1e-3);
    double e1 = hk_period_err(1e-3), e2 = hk_period_err(2e-3);
    printf("      radial period rel err %.2g (dv 1e-3), %.2g (dv 2e-3)\n", e1, e2);
    CHECK("central_h_k: radial period 2 pi / sqrt(h/a^3 - k/a^5)",
          e1 > 0 && e1 <= 1e-4 && e2 / e1 > 3 && e2 / e1 < 5);
    /* The two circular radii for one L: the inner one is inside a*, the outer one outside. */
    double L = 1.2 * sqrt(2 * sqrt(h * k));
    CHECK("central_h_k: the two circular radii of one L lie on both sides of sqrt(k/h)",
          hk_radius(h, k, L, 0) < as && hk_radius(h, k, L, 1) > as);
}

/* -------------------------------------------------------------------- kepler conics ---- */

/* State at true anomaly th on the conic l/r = 1 + e cos(th) with periapsis on +x (9.10):
 * v_r = sqrt(GM/l) e sin th, v_th = sqrt(GM/l) (1 + e cos th). */
static void conic_state(double GM, double l, double e, double th, double *y)
{
    double r = l / (1 + e * cos(th)), s = sqrt(GM / l);
    double vr = s * e * sin(th), vt = s * (1 + e * cos(th)), c = cos(th), sn = sin(th);
    y[0] = r * c, y[1] = r * sn;
    y[2] = vr * c - vt * sn, y[3] = vr * sn + vt * c;
}

/* Time from periapsis to true anomaly th: Barker's equation for e = 1,
 * t = sqrt(2 q^3/GM) (D + D^3/3), D = tan(th/2); for e > 1, t = sqrt(-a^3/GM) (e sinh F - F),
 * tanh(F/2) = sqrt((e-1)/(e+1)) tan(th/2), a = q/(1-e). */
static double conic_time(double GM, double q, double e, double th)
{
    if (e == 1.0) {
        double D = tan(0.5 * th);
        return sqrt(2 * q * q * q / GM) * (D + D * D * D / 3);
    }
    double am = q / (e - 1), F = 2 * atanh(sqrt((e - 1) / (e + 1)) * tan(0.5 * th));
    return sqrt(am * am * am / GM) * (e * sinh(F) - F);
}

/* The existing kepler system on open orbits, started before periapsis at true anomaly -th0:
 * the orbit equation l/r = 1 + e cos(theta) (9.10) at 60 points, e = sqrt(1 + 2 E h^2/GM^2)
 * (9.22) at each, and the periapsis event: distance q = l/(1 + e) (9.12) and the time of
 * flight. 1e-9: dp45's global error at the default rtol over the pass. */
static void test_conic(double e, double th0)
{
    double GM = 1.5, q = 0.8, l = q * (1 + e), y0[4], d[5];
    conic_state(GM, l, e, -th0, y0);
    double tp = conic_time(GM, q, e, th0), worst_orb = 0, worst_e = 0, worst_ev = 0, worst_E = 0;
    double *ts = grid(60, 2 * tp);
    SimResult r;
    int rc = run(&sys_kepler, &GM, y0, ts, 60, 0.0, &r);
    for (int i = 0; rc == 0 && i < r.n; i++) {
        const double *y = r.y + 4 * (size_t)i;
        sys_kepler.derived(&sys_kepler, &GM, r.t[i], y, d);
        double th = atan2(y[1], y[0]);
        worst_orb = fmax(worst_orb, fabs(l / d[2] - (1 + e * cos(th))) / (1 + e * cos(th)));
        double e922 = sqrt(fmax(0.0, 1 + 2 * d[0] * d[1] * d[1] / (GM * GM)));
        worst_e = fmax(worst_e, fabs(e922 - e) / e);
        worst_ev = fmax(worst_ev, fabs(d[3] - e) / e);
        worst_E = fmax(worst_E, fabs(d[0] - GM * (e - 1) / (2 * q)) / (GM / q));
    }
    char name[128];
    const char *kind = e == 1.0 ? "parabola" : "hyperbola";
    printf("      %s e = %g: orbit eq %.2g, e(E, h) %.2g, e vector %.2g, E %.2g\n", kind, e,
           worst_orb, worst_e, worst_ev, worst_E);
    snprintf(name, sizeof name, "kepler %s e=%g: l/r = 1 + e cos(theta) at 60 points", kind, e);
    CHECK(name, rc == 0 && r.n == 60 && worst_orb <= 1e-9);
    snprintf(name, sizeof name, "kepler %s e=%g: e = sqrt(1 + 2 E h^2 / GM^2) (9.22)", kind, e);
    CHECK(name, rc == 0 && worst_e <= 1e-9 && worst_ev <= 1e-9);
    snprintf(name, sizeof name, "kepler %s e=%g: E = GM (e - 1)/(2 q) (E %s 0)", kind, e,
             e == 1.0 ? "=" : ">");
    CHECK(name, rc == 0 && worst_E <= 1e-9);
    int ok = rc == 0 && r.n_events == 1 && r.events[0].which == 0;
    snprintf(name, sizeof name, "kepler %s e=%g: one periapsis event, r = l/(1 + e)", kind, e);
    CHECK(name, ok && fabs(hypot(r.events[0].y[0], r.events[0].y[1]) - q) <= 1e-9 * q);
    snprintf(name, sizeof name, "kepler %s e=%g: periapsis time of flight", kind, e);
    CHECK_REL(name, ok ? r.events[0].t : 0, tp, 1e-9);
    free(ts);
    sim_result_free(&r);
}

static void test_kepler_conics(void)
{
    test_conic(1.0, 120 * PI / 180);
    test_conic(1.5, 110 * PI / 180); /* asymptote at 131.8 deg */
    test_conic(3.0, 100 * PI / 180); /* asymptote at 109.5 deg */
}

/* ---------------------------------------------------------------------- rutherford ---- */

/* Velocity direction at distance R on the outgoing branch for (k, v0, b), from the conic: in
 * the mirror frame (L > 0) theta = theta_p + acos((p/R + 1)/e), theta_p = acos(1/e) - pi,
 * v_r = +sqrt(v0^2 - 2k/R - h^2/R^2), v_th = h/R; reflected to the system's frame. */
static double ruth_dir_at(double k, double v0, double b, double R)
{
    double h = b * v0, beta = b * v0 * v0 / k, e = sqrt(1 + beta * beta), pl = h * h / k;
    double th = acos(1 / e) - PI + acos(fmin(1.0, (pl / R + 1) / e));
    double vr = sqrt(fmax(0.0, v0 * v0 - 2 * k / R - h * h / (R * R))), vt = h / R;
    return -atan2(vr * sin(th) + vt * cos(th), vr * cos(th) - vt * sin(th));
}

/* One scattering: Theta from cot(Theta/2) = b v0^2/k (9.25-9.26), r_min = (k/v0^2)(1 + 1/sin
 * (Theta/2)); the deflection at the escape event r = fesc d0 plus the analytic finite-distance
 * correction (Theta - direction at R on the exact hyperbola, O((b/R)^2): ~1e-4 rad at d0 = 20
 * (k/v0^2 + b), so needed at this tolerance); the closest approach at half the
 * d0-to-d0 time (symmetry). 1e-9: the brief's event target; r is stationary at the closest
 * approach and the escape event is a transversal crossing located to ~1e-12. */
static void test_ruth_case(double k, double v0, double b, double *rmin_out)
{
    double d0 = 20 * (k / (v0 * v0) + b), p[5] = {k, v0, b, d0, 1.0}, y0[4], dd[6];
    double Th = 2 * atan2(k, b * v0 * v0), rmin = k / (v0 * v0) * (1 + 1 / sin(Th / 2));
    sys_rutherford.init(&sys_rutherford, p, y0);
    sys_rutherford.derived(&sys_rutherford, p, 0, y0, dd);
    char name[160];
    snprintf(name, sizeof name, "rutherford b=%g: init on the hyperbola, E = v0^2/2, L = -b v0", b);
    CHECK(name, fabs(hypot(y0[0], y0[1]) - d0) <= 1e-13 * d0 &&
                    fabs(dd[0] - 0.5 * v0 * v0) <= 1e-13 * v0 * v0 &&
                    fabs(dd[1] + b * v0) <= 1e-12 * (b * v0 + k / v0) && fabs(dd[5] - Th) <= 1e-12);
    double tend = 1e3 * d0 / v0;
    SimResult r;
    int rc = run(&sys_rutherford, p, y0, &tend, 1, 0.0, &r);
    int ok =
        rc == 0 && r.stopped && r.n_events == 2 && r.events[0].which == 0 && r.events[1].which == 1;
    snprintf(name, sizeof name, "rutherford b=%g: closest approach, then escaped (terminal)", b);
    CHECK(name, ok);
    if (!ok) {
        sim_result_free(&r);
        return;
    }
    const double *yc = r.events[0].y, *ye = r.events[1].y;
    *rmin_out = hypot(yc[0], yc[1]);
    double defl = atan2(ye[3], ye[2]), corr = Th - ruth_dir_at(k, v0, b, d0);
    printf("      b = %g: Theta %.6f deg, r_min err %.2g, deflection err %.2g (finite-R "
           "correction %.3g rad), t_closest/t_esc - 1/2 = %.2g\n",
           b, Th * 180 / PI, fabs(*rmin_out - rmin) / rmin, fabs(defl + corr - Th) / Th, corr,
           r.events[0].t / r.events[1].t - 0.5);
    snprintf(name, sizeof name, "rutherford b=%g: r_min = (k/v0^2)(1 + 1/sin(Theta/2))", b);
    CHECK_REL(name, *rmin_out, rmin, 1e-9);
    snprintf(name, sizeof name, "rutherford b=%g: cot(Theta/2) = b v0^2/k (corrected at r = d0)",
             b);
    CHECK(name, fabs(defl + corr - Th) <= 1e-9 * Th && (b == 0 || fabs(corr) > 1e-6 * Th));
    snprintf(name, sizeof name, "rutherford b=%g: closest approach half-way in time", b);
    CHECK_REL(name, r.events[0].t, 0.5 * r.events[1].t, 1e-9);
    sim_result_free(&r);
}

/* The fan of impact parameters, the document's number r_min = (1 + sqrt 2) b at Theta = 90 deg,
 * head-on b = 0 (r_min = 2k/v0^2, back-scattered), and the uncorrected deflection far away. */
static void test_rutherford(void)
{
    double k = 2.0, v0 = 1.3, b90 = k / (v0 * v0), rm;
    test_ruth_case(k, v0, b90, &rm);
    CHECK_REL("rutherford Theta = 90 deg: r_min = (1 + sqrt 2) b (document: 2.41 b)", rm,
              (1 + sqrt(2.0)) * b90, 1e-9);
    test_ruth_case(k, v0, 0.3 * b90, &rm);
    test_ruth_case(k, v0, 4.0 * b90, &rm);
    test_ruth_case(k, v0, 0.0, &rm);
    CHECK_REL("rutherford b=0: head-on r_min = 2 k / v0^2", rm, 2 * k / (v0 * v0), 1e-9);
    /* Without the correction: the escape at R = 1e4 d0 sees the asymptote to O((b/R)^2) ~ 1e-12,
     * below dp45's error at the default rtol, so 1e-9 (the brief's) holds uncorrected. */
    double p[5] = {k, v0, b90, 100 * b90, 1e4}, y0[4], tend = 1e9;
    sys_rutherford.init(&sys_rutherford, p, y0);
    SimResult r;
    int rc = run(&sys_rutherford, p, y0, &tend, 1, 0.0, &r);
    double defl = rc == 0 && r.stopped
                      ? atan2(r.events[r.n_events - 1].y[3], r.events[r.n_events - 1].y[2])
                      : 0;
    printf("      R = 1e6 b: uncorrected deflection error %.2g rad\n", fabs(defl - PI / 2));
    CHECK("rutherford: far escape (R = 1e6 b) sees Theta = 90 deg to 1e-9 uncorrected",
          r.stopped && fabs(defl - PI / 2) < 1e-9 * PI / 2);
    sim_result_free(&r);
    char err[256];
    double bad[5] = {k, v0, b90, 1.0, 1.0};
    CHECK("rutherford: d0 inside the closest approach is refused",
          system_check_params(&sys_rutherford, bad, err, sizeof err) < 0);
}

/* ------------------------------------------------------------------------ two_body ---- */

/* Unequal masses, the centre of mass drifting: the relative orbit R = r2 - r1 an ellipse
 * (a = 1.2, e = 0.4) from periapsis. */
static void two_body_state(const double *p, double a, double e, double *y)
{
    double m1 = p[1], m2 = p[2], M = m1 + m2, q = a * (1 - e);
    double v = sqrt(p[0] * M * (1 + e) / q), rc[2] = {0.3, -0.2}, vc[2] = {0.05, 0.02};
    double R[2] = {q, 0}, V[2] = {0, v};
    for (int i = 0; i < 2; i++) {
        y[0 + i] = rc[i] - m2 / M * R[i];
        y[2 + i] = rc[i] + m1 / M * R[i];
        y[4 + i] = vc[i] - m2 / M * V[i];
        y[6 + i] = vc[i] + m1 / M * V[i];
    }
}

/* Largest deviations over the samples: CM from uniform motion, |m1 r1' + m2 r2'| (8.14),
 * R against (M/m1) r2' and -(M/m2) r1' (8.16), R against a kepler run with GM = G M, and
 * E against the closed form; all relative to a. */
static void two_body_devs(const double *p, const double *y0, const SimResult *r,
                          const SimResult *rk, double a, double *dev)
{
    double m1 = p[1], m2 = p[2], M = m1 + m2, d0[8], d[8];
    double E = 0.5 * M * (0.05 * 0.05 + 0.02 * 0.02) - p[0] * m1 * m2 / (2 * a);
    sys_two_body.derived(&sys_two_body, p, 0, y0, d0);
    for (int i = 0; i < r->n && i < rk->n; i++) {
        const double *y = r->y + 8 * (size_t)i, *yk = rk->y + 4 * (size_t)i;
        double t = r->t[i];
        sys_two_body.derived(&sys_two_body, p, t, y, d);
        dev[0] = fmax(dev[0], hypot(d[0] - d0[0] - d0[2] * t, d[1] - d0[1] - d0[3] * t) / a);
        double r1[2] = {y[0] - d[0], y[1] - d[1]}, r2[2] = {y[2] - d[0], y[3] - d[1]};
        double R[2] = {y[2] - y[0], y[3] - y[1]};
        dev[1] = fmax(dev[1], hypot(m1 * r1[0] + m2 * r2[0], m1 * r1[1] + m2 * r2[1]) / (M * a));
        dev[2] = fmax(dev[2], fmax(hypot(R[0] - M / m1 * r2[0], R[1] - M / m1 * r2[1]),
                                   hypot(R[0] + M / m2 * r1[0], R[1] + M / m2 * r1[1])) /
                                  a);
        dev[3] = fmax(dev[3], hypot(R[0] - yk[0], R[1] - yk[1]) / a);
        dev[4] = fmax(dev[4], fabs(d[6] - E) / fabs(E));
    }
}

/* S-61: the CM moves uniformly, m1 r1' + m2 r2' = 0 and R = (M/m1) r2' = -(M/m2) r1' in the CM
 * frame (8.14-8.16), the relative orbit is the Kepler orbit of GM = G (m1 + m2) with period
 * 2 pi sqrt(a^3/(G M)), E = M vc^2/2 - G m1 m2/(2a). Linear invariants (momentum, so the CM) are
 * kept exactly by Runge-Kutta methods: 1e-12 is rounding. The relative orbit against an
 * independent kepler run and the energy: dp45's global error, 1e-8 over three orbits. */
static void test_two_body(void)
{
    double p[3] = {1.0, 3.0, 1.0}, a = 1.2, e = 0.4, y0[8], yk[4], GM = 4.0;
    double T = 2 * PI * sqrt(a * a * a / GM);
    two_body_state(p, a, e, y0);
    sys_kepler_periapsis_state(GM, a, e, yk);
    double *ts = grid(300, 3.1 * T), dev[5] = {0};
    SimResult r, rk;
    int rc = run(&sys_two_body, p, y0, ts, 300, 0.0, &r);
    rc |= run(&sys_kepler, &GM, yk, ts, 300, 0.0, &rk);
    two_body_devs(p, y0, &r, &rk, a, dev);
    printf("      CM %.2g, m1 r1' + m2 r2' %.2g, (8.16) %.2g, R vs kepler %.2g, E %.2g\n", dev[0],
           dev[1], dev[2], dev[3], dev[4]);
    CHECK("two_body: the centre of mass moves uniformly", rc == 0 && r.n == 300 && dev[0] <= 1e-12);
    CHECK("two_body: m1 r1' + m2 r2' = 0 in the CM frame (8.14)", rc == 0 && dev[1] <= 1e-12);
    CHECK("two_body: R = (M/m1) r2' = -(M/m2) r1' (8.16)", rc == 0 && dev[2] <= 1e-12);
    CHECK("two_body: R(t) is the kepler orbit of GM = G (m1 + m2)", rc == 0 && dev[3] <= 1e-8);
    CHECK("two_body: E = M vc^2/2 - G m1 m2 / (2a)", rc == 0 && dev[4] <= 1e-8 && dev[4] > 0);
    /* Periapsis events of the relative orbit every T; apoapsis at T/2 with the lighter body at
     * (m1/M) a (1 + e) from the CM. 1e-9: the brief's event target. */
    int np = 0;
    double tp[4] = {0}, ra = 0;
    for (int i = 0; rc == 0 && i < r.n_events; i++) {
        if (r.events[i].which == 0 && np < 4)
            tp[np++] = r.events[i].t;
        if (r.events[i].which == 1 && ra == 0) {
            double d[8], *y = r.events[i].y;
            sys_two_body.derived(&sys_two_body, p, r.events[i].t, y, d);
            ra = hypot(y[2] - d[0], y[3] - d[1]);
        }
    }
    CHECK("two_body: three periapsis events in 3.1 T", np == 3);
    CHECK_REL("two_body: period 2 pi sqrt(a^3 / (G (m1 + m2)))", tp[2] / 3, T, 1e-9);
    CHECK_REL("two_body: body 2 at apoapsis (m1/M) a (1 + e) from the CM", ra, 0.75 * a * (1 + e),
              1e-9);
    free(ts);
    sim_result_free(&r);
    sim_result_free(&rk);
}

/* ---------------------------------------------------------------------- log_spiral ---- */

/* S-81 on both windings: r(theta) = r0 e^(k theta); e^(2 k theta) = 2 k h t / r0^2 + 1, checked
 * as the time t(theta) = r0^2 (e^(2 k theta) - 1)/(2 k h) at which the orbit reaches each
 * sampled angle, against the sample time (relative to the run's length: near the centre theta'
 * = h/r^2 is large, so theta itself is sensitive to tiny time errors); E = 0; and for k < 0 the
 * centre event at t = (r_stop^2 - r0^2)/(2 k h). 1e-8: dp45's global error at the default rtol
 * (the orbit is neutrally stable: errors grow only polynomially), for the time check too;
 * the event 1e-9. */
static void test_spiral_case(double k, double tend, int inward)
{
    double p[4] = {1.3, k, 0.9, 0.05}, y0[4], d[5];
    sys_log_spiral.init(&sys_log_spiral, p, y0);
    int ns = 3000;
    double *ts = grid(ns, tend);
    SimResult r;
    int rc = run(&sys_log_spiral, p, y0, ts, ns, 0.0, &r);
    double prev = 0, acc = 0, w_th = 0, w_t = 0, w_E = 0;
    for (int i = 0; rc == 0 && i < r.n; i++) {
        const double *y = r.y + 4 * (size_t)i;
        double a = atan2(y[1], y[0]);
        acc += wrap_pi(a - prev), prev = a;
        sys_log_spiral.derived(&sys_log_spiral, p, r.t[i], y, d);
        w_th = fmax(w_th, fabs(d[2] / (p[0] * exp(k * acc)) - 1));
        double t_th = p[0] * p[0] * expm1(2 * k * acc) / (2 * k * p[2]);
        w_t = fmax(w_t, fabs(t_th - r.t[i]) / tend);
        w_E = fmax(w_E, fabs(d[0]) / (p[2] * p[2] / (d[2] * d[2])));
    }
    char name[128];
    printf("      k = %g: %d samples, turns %.2f, r(theta) %.2g, theta(t) %.2g, E %.2g\n", k, r.n,
           acc / (2 * PI), w_th, w_t, w_E);
    snprintf(name, sizeof name, "log_spiral k=%g: r = r0 e^(k theta)", k);
    CHECK(name, rc == 0 && r.n > 100 && w_th <= 1e-8 && fabs(acc) > 2 * PI);
    snprintf(name, sizeof name, "log_spiral k=%g: e^(2 k theta) = 2 k h t / r0^2 + 1", k);
    CHECK(name, rc == 0 && w_t <= 1e-8);
    snprintf(name, sizeof name, "log_spiral k=%g: energy zero on the spiral", k);
    CHECK(name, rc == 0 && w_E <= 1e-8);
    if (inward) {
        double tc = (p[3] * p[3] - p[0] * p[0]) / (2 * k * p[2]);
        int ok = rc == 0 && r.stopped && r.n_events == 1;
        snprintf(name, sizeof name, "log_spiral k=%g: centre event at (r_stop^2 - r0^2)/(2 k h)",
                 k);
        CHECK_REL(name, ok ? r.events[0].t : 0, tc, 1e-9);
    }
    free(ts);
    sim_result_free(&r);
}

static void test_log_spiral(void)
{
    /* inward: reaches r_stop at t = (0.05^2 - 1.3^2)/(2 (-0.15) 0.9) = 6.25 */
    test_spiral_case(-0.15, 10.0, 1);
    test_spiral_case(0.1, 60.0, 0);
    double bad[4] = {1.0, 0.1, 1.0, 2.0};
    char err[256];
    CHECK("log_spiral: r_stop >= r0 is refused",
          system_check_params(&sys_log_spiral, bad, err, sizeof err) < 0);
}

/* ----------------------------------------------------------- circle_through_centre ---- */

/* S-82: the orbit stays on r = 2a cos(theta) until the centre event at r_stop, reached at
 * t = (2 a^2/h)(th_s + sin th_s cos th_s), cos th_s = r_stop/(2a) (equal areas: the area
 * a^2 (th + sin th cos th) is swept at h/2), with E = 0. 1e-8 of a: dp45's global error at the
 * default rtol while the speed grows as 2 h a / r^2; the event 1e-9 (the brief's target). */
static void test_circle(void)
{
    double p[3] = {1.4, 0.7, 0.03}, y0[4], d[6];
    sys_circle_through_centre.init(&sys_circle_through_centre, p, y0);
    double ths = acos(p[2] / (2 * p[0]));
    double tc = 2 * p[0] * p[0] / p[1] * (ths + sin(ths) * cos(ths));
    int ns = 500;
    double *ts = grid(ns, 1.5 * tc), w_dev = 0, w_E = 0;
    SimResult r;
    int rc = run(&sys_circle_through_centre, p, y0, ts, ns, 0.0, &r);
    for (int i = 0; rc == 0 && i < r.n; i++) {
        sys_circle_through_centre.derived(&sys_circle_through_centre, p, r.t[i],
                                          r.y + 4 * (size_t)i, d);
        w_dev = fmax(w_dev, fabs(d[5]) / p[0]);
        w_E = fmax(w_E, fabs(d[0]) / (2 * p[1] * p[1] * p[0] * p[0] / pow(d[2], 4)));
    }
    int ok = rc == 0 && r.stopped && r.n_events == 1;
    double dev_ev = 0, th_ev = 0;
    if (ok) {
        sys_circle_through_centre.derived(&sys_circle_through_centre, p, r.events[0].t,
                                          r.events[0].y, d);
        dev_ev = fabs(d[5]) / p[0], th_ev = d[4];
    }
    printf("      %d samples before the centre, max |dev|/a %.2g (at the event %.2g), E %.2g\n",
           r.n, w_dev, dev_ev, w_E);
    CHECK("circle_through_centre: stays on r = 2a cos(theta)",
          ok && r.n > 200 && r.n < ns && w_dev <= 1e-8 && dev_ev <= 1e-8);
    CHECK("circle_through_centre: energy zero on the orbit", ok && w_E <= 1e-8);
    CHECK_REL("circle_through_centre: centre event at (2a^2/h)(th + sin th cos th)",
              ok ? r.events[0].t : 0, tc, 1e-9);
    CHECK_REL("circle_through_centre: ... at polar angle acos(r_stop / 2a)", th_ev, ths, 1e-9);
    free(ts);
    sim_result_free(&r);
}

int main(void)
{
    test_power_circular();
    test_power_apsides();
    test_power_stability();
    test_power_energy();
    test_hk();
    test_kepler_conics();
    test_rutherford();
    test_two_body();
    test_log_spiral();
    test_circle();
    return check_exit();
}
