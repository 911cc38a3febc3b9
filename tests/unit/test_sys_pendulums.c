/* test_sys_pendulums.c - physics oracles for the pendulums group: Coriolis deflections (S-20 to
 * S-23) against the exact solution of the model and the first-order closed forms; the compound
 * pendulum (S-68), the spherical pendulum (S-50) and the bead on a spinning hoop (S-49). */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "simtest.h"
#include "sim/sim.h"

extern const SystemClass sys_coriolis;
extern const SystemClass sys_physical_pendulum;
extern const SystemClass sys_spherical_pendulum;
extern const SystemClass sys_bead_hoop;

static const double PI = 3.14159265358979323846;

/* Run sys from (0, y0) to the sample times with dp45 at rtol (0 = default); prints failures. */
static int run(const SystemClass *s, const double *p, const double *y0, const double *times, int nt,
               double rtol, SimResult *r)
{
    SimOptions opt = {.rtol = rtol};
    return simtest_run(s, p, y0, times, nt, &opt, r);
}

/* Complete elliptic integral of the first kind K(k) = pi / (2 AGM(1, sqrt(1 - k^2))). */
static double ellip_k(double k)
{
    double a = 1.0, b = sqrt(1.0 - k * k);
    for (int i = 0; i < 40 && fabs(a - b) > 1e-16 * a; i++) {
        double an = 0.5 * (a + b);
        b = sqrt(a * b);
        a = an;
    }
    return PI / (2.0 * a);
}

/* Period of a one-degree-of-freedom run from its "turning" events (omega = 0, both ways): the
 * time of turning point 2k - 1 (0-based) over k, from the first `pairs` full periods. */
static double period_from_turns(const SystemClass *s, const double *p, const double *y0,
                                double t_guess, int pairs)
{
    double tend = (pairs + 0.25) * t_guess;
    SimResult r;
    double T = NAN;
    if (run(s, p, y0, &tend, 1, 0.0, &r) == 0 && r.n_events >= 2 * pairs)
        T = r.events[2 * pairs - 1].t / pairs;
    sim_result_free(&r);
    return T;
}

/* ----------------------------------------------------------------------- the tables ---- */

static int is_identifier(const char *s)
{
    if (!s || !(isalpha((unsigned char)*s) || *s == '_'))
        return 0;
    for (; *s; s++)
        if (!(isalnum((unsigned char)*s) || *s == '_'))
            return 0;
    return 1;
}

/* Scene files use parameter, state and derived names as variables: identifiers, all distinct. */
static void test_names(void)
{
    const SystemClass *sys[4] = {&sys_coriolis, &sys_physical_pendulum, &sys_spherical_pendulum,
                                 &sys_bead_hoop};
    for (int k = 0; k < 4; k++) {
        const SystemClass *s = sys[k];
        const char *names[48];
        int n = 0, ok = s->n_param + s->n_state + s->n_derived <= 48;
        for (int i = 0; ok && i < s->n_param; i++)
            names[n++] = s->params[i].name;
        for (int i = 0; ok && i < s->n_state; i++)
            names[n++] = s->state[i].name;
        for (int i = 0; ok && i < s->n_derived; i++)
            names[n++] = s->derived_vars[i].name;
        for (int i = 0; ok && i < n; i++) {
            ok = is_identifier(names[i]) && strcmp(names[i], "t");
            for (int j = 0; ok && j < i; j++)
                ok = strcmp(names[i], names[j]) != 0;
        }
        char name[128];
        snprintf(name, sizeof name, "%s (%s): names are distinct identifiers, listed by name",
                 s->name, s->catalog_id);
        CHECK(name, ok && system_find(s->name) == s && s->doc && s->catalog_id);
    }
}

/* -------------------------------------------------------------------------- coriolis ---- */

static void cross(const double *a, const double *b, double *c)
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

/* (sin x - x) and (cos x - 1) without cancellation for small x (series below 0.5). */
static void sin_cos_m1(double x, double *sm, double *cm)
{
    double s = sin(0.5 * x);
    *cm = -2.0 * s * s;
    if (fabs(x) >= 0.5) {
        *sm = sin(x) - x;
        return;
    }
    double term = -x * x * x / 6.0, sum = 0.0;
    for (int k = 1; k < 12; k++) {
        sum += term;
        term *= -x * x / ((2.0 * k + 2.0) * (2.0 * k + 3.0));
    }
    *sm = sum;
}

/* (D) The exact solution of the model v' = g - W n x v (W = 2 Om, n = (0, cos lat, sin lat)):
 * the part of v along n grows with g's component along n; the rest is the drift
 * u = (g_perp x n) / W plus a circle of rate W about n. State (r, v) at time t into out. */
static void coriolis_exact(const double *p, const double *y0, double t, double *out)
{
    double g = p[0], lat = p[1], W = 2.0 * p[2];
    double n[3] = {0.0, cos(lat), sin(lat)}, gv[3] = {0.0, 0.0, -g}, gn = -g * n[2];
    double vn = y0[3] * n[0] + y0[4] * n[1] + y0[5] * n[2];
    double gp[3], vp[3], u[3], nu[3], nvp[3], sm, cm;
    for (int i = 0; i < 3; i++) {
        gp[i] = gv[i] - gn * n[i];
        vp[i] = y0[3 + i] - vn * n[i];
    }
    cross(gp, n, u);
    for (int i = 0; i < 3; i++)
        u[i] /= W;
    cross(n, u, nu);
    cross(n, vp, nvp);
    sin_cos_m1(W * t, &sm, &cm);
    double s = sin(W * t), c = cos(W * t);
    for (int i = 0; i < 3; i++) {
        double w0 = vp[i] - u[i], nw0 = nvp[i] - nu[i];
        out[i] = y0[i] + y0[3 + i] * t + 0.5 * gn * n[i] * t * t + w0 * sm / W + nw0 * cm / W;
        out[3 + i] = vn * n[i] + gn * n[i] * t + u[i] + w0 * c - nw0 * s;
    }
}

/* The exact model's landing time: Newton on z(t) = 0 from the guess t. */
static double coriolis_exact_landing(const double *p, const double *y0, double t)
{
    double s[6];
    for (int i = 0; i < 50; i++) {
        coriolis_exact(p, y0, t, s);
        double dt = s[2] / s[5];
        t -= dt;
        if (fabs(dt) < 1e-15 * t)
            break;
    }
    return t;
}

/* Terminal "ground" event of a run from y0; returns 0 and the event's time and state. */
static int coriolis_land(const double *p, const double *y0, double *t, double *y)
{
    double tend = 1e4;
    SimResult r;
    int ok = run(&sys_coriolis, p, y0, &tend, 1, 0.0, &r) == 0 && r.stopped && r.n_events == 1;
    if (ok) {
        *t = r.events[0].t;
        memcpy(y, r.events[0].y, 6 * sizeof *y);
    }
    sim_result_free(&r);
    return ok ? 0 : -1;
}

/* The integration against the exact model, at times and at the landing event. dp45 at rtol
 * 1e-10 gives a few 1e-10 of the state's scale; the event's time is the brief's 1e-9. */
static void test_coriolis_exact(void)
{
    double p[4] = {9.8, 0.7, 0.05, 0.0}; /* exaggerated Om: W t ~ 1, no small-angle luck */
    double y0[6] = {3.0, -2.0, 40.0, 12.0, 5.0, 20.0}, times[5] = {1, 2, 3, 4, 5}, ex[6];
    SimResult r;
    int rc = run(&sys_coriolis, p, y0, times, 5, 0.0, &r);
    double worst = 0;
    for (int i = 0; rc == 0 && i < r.n; i++) {
        coriolis_exact(p, y0, times[i], ex);
        double scale = 0;
        for (int k = 0; k < 6; k++)
            scale = fmax(scale, fabs(ex[k]));
        for (int k = 0; k < 6; k++)
            worst = fmax(worst, fabs(r.y[6 * i + k] - ex[k]) / scale);
    }
    printf("      exact model vs dp45: worst state error %.2g of its scale\n", worst);
    CHECK("coriolis: dp45 follows the exact solution of the model (rel 1e-8)",
          rc == 0 && r.n == 5 && worst < 1e-8 && worst > 0);
    sim_result_free(&r);

    double tl, yl[6];
    rc = coriolis_land(p, y0, &tl, yl);
    double te = coriolis_exact_landing(p, y0, 6.0);
    coriolis_exact(p, y0, te, ex);
    printf("      landing: t %.15g (exact %.15g), x %.12g (exact %.12g)\n", tl, te, yl[0], ex[0]);
    CHECK("coriolis: terminal ground event", rc == 0);
    CHECK_REL("coriolis: landing time = root of the exact z(t) (rel 1e-9)", tl, te, 1e-9);
    CHECK_REL("coriolis: landing point east (rel 1e-9)", yl[0], ex[0], 1e-9);
    CHECK_REL("coriolis: landing point north (rel 1e-9)", yl[1], ex[1], 1e-9);
    CHECK_NEAR("coriolis: on the ground at the event (1e-9 m)", yl[2], 0.0, 1e-9);
    /* The Coriolis force does no work: E is exact in the model. */
    double d0[3], d1[3];
    sys_coriolis.derived(&sys_coriolis, p, 0, y0, d0);
    sys_coriolis.derived(&sys_coriolis, p, tl, yl, d1);
    CHECK_REL("coriolis: energy conserved (rel 1e-9)", d1[0], d0[0], 1e-9);
}

/* S-21: the drop from h = 100 m at 45 deg lands (Om cos lat / 3) sqrt(8 h^3 / g) east, the
 * document's 1.55e-2 m. The first-order form drops terms of relative size (Om t1)^2 = 1.1e-7. */
static void test_coriolis_drop(void)
{
    double p[4] = {9.8, PI / 4, 7.3e-5, 100.0}, y0[6], tl, yl[6];
    sys_coriolis.init(&sys_coriolis, p, y0);
    int rc = coriolis_land(p, y0, &tl, yl);
    double t1 = sqrt(2 * p[3] / p[0]), om_t = p[2] * t1;
    double x1 = p[2] * cos(p[1]) / 3.0 * sqrt(8 * pow(p[3], 3) / p[0]);
    printf("      drop: x %.10g m (first order %.10g, rel diff %.2g; (Om t1)^2 = %.2g)\n", yl[0],
           x1, fabs(yl[0] - x1) / x1, om_t * om_t);
    CHECK("coriolis drop: lands (terminal event)", rc == 0);
    CHECK_REL("coriolis drop: landing time sqrt(2h/g) to (Om t1)^2", tl, t1, om_t * om_t);
    CHECK_REL("coriolis drop: east deflection (Om cos lat/3) sqrt(8h^3/g) to (Om t1)^2", yl[0], x1,
              om_t * om_t);
    CHECK_NEAR("coriolis drop: the document's 1.55e-2 m (3 figures)", yl[0], 1.55e-2, 5e-5);
    /* y is second order (southward drift of the eastward velocity): |y| << x */
    CHECK("coriolis drop: no first-order north-south deflection", fabs(yl[1]) < om_t * yl[0]);
}

/* S-22: thrown straight up with U lands -(4/3) Om U^3 cos lat / g^2, i.e. WEST (the document
 * lost the sign). Neglected terms: relative (Om t1)^2 with t1 = 2U/g. */
static void test_coriolis_throw(void)
{
    double p[4] = {9.8, 0.6, 7.3e-5, 0.0}, U = 60.0, tl, yl[6];
    double y0[6] = {0, 0, 0, 0, 0, U};
    int rc = coriolis_land(p, y0, &tl, yl);
    double t1 = 2 * U / p[0], om_t = p[2] * t1;
    double x1 = -4.0 / 3.0 * p[2] * pow(U, 3) * cos(p[1]) / (p[0] * p[0]);
    printf("      throw: x %.10g m (first order %.10g, rel diff %.2g)\n", yl[0], x1,
           fabs(yl[0] - x1) / fabs(x1));
    CHECK("coriolis throw: lands (not at t0, terminal)", rc == 0 && tl > 1.0);
    CHECK("coriolis throw: lands to the west", rc == 0 && yl[0] < 0);
    CHECK_REL("coriolis throw: x = -(4/3) Om U^3 cos lat / g^2 to (Om t1)^2", yl[0], x1,
              om_t * om_t);
}

/* S-23: fired east with speed V at elevation alpha, the shot lands 4 Om V^3 sin^2(alpha)
 * cos(alpha) sin(lat) / g^2 to the SOUTH. The form takes the flight time t0 = 2 V sin(alpha) / g,
 * but the vertical Coriolis force 2 Om V cos(alpha) cos(lat) lengthens it to t0 / (1 - e1),
 * e1 = 2 Om V cos(alpha) cos(lat) / g, so y ~ t^2 has a relative error ~ 2 e1 (3.4e-3 here).
 * (D) With the drop of vx by 2 Om cos(lat) z(t) (which takes ~ Om t0 cos(lat) tan(alpha) / 3 off
 * the deflection) the prediction is complete to O(e1^2). */
static void test_coriolis_shot(void)
{
    double p[4] = {9.8, 0.8, 7.3e-5, 0.0}, V = 200.0, al = 0.6, tl, yl[6];
    double y0[6] = {0, 0, 0, V * cos(al), 0, V * sin(al)};
    int rc = coriolis_land(p, y0, &tl, yl);
    double y1 = -4.0 * p[2] * pow(V, 3) * pow(sin(al), 2) * cos(al) * sin(p[1]) / (p[0] * p[0]);
    double e1 = 2.0 * p[2] * V * cos(al) * cos(p[1]) / p[0], t0 = 2 * V * sin(al) / p[0];
    double pred = 1.0 / ((1 - e1) * (1 - e1)) - 1 - p[2] * t0 * cos(p[1]) * tan(al) / 3.0;
    double rel = (yl[1] - y1) / y1;
    printf("      shot: y %.10g m (first order %.10g, rel diff %.6g, 2 e1 %.4g, predicted %.6g)\n",
           yl[1], y1, rel, 2 * e1, pred);
    CHECK("coriolis shot: lands to the south", rc == 0 && yl[1] < 0);
    /* the first-order form holds to the size of its first neglected term, 2 e1 */
    CHECK("coriolis shot: y = -4 Om V^3 sin^2 a cos a sin lat / g^2 to 2 e1",
          fabs(rel) < 2 * e1 && fabs(rel) > 0.5 * e1);
    /* the second-order prediction leaves the next order, products like e1^2 and e1 Om t0 (each
     * ~3e-6; measured 2.8e-6), against 2.6e-4 for the flight-time term alone */
    CHECK_NEAR("coriolis shot: its error is the longer flight and the slower vx", rel, pred,
               3 * e1 * e1);
}

/* (4.29), first order in Om, with the printed spurious "2 Om x0 t cos lat" term optionally. */
static void coriolis_first_order(const double *p, const double *y0, double t, int spurious,
                                 double *r)
{
    double om = p[2], cl = cos(p[1]), sl = sin(p[1]), g = p[0];
    double vx = y0[3], vy = y0[4], vz = y0[5];
    r[0] = om * g * t * t * t * cl / 3.0 - om * t * t * (vz * cl - vy * sl) + vx * t + y0[0];
    r[1] = vy * t - om * vx * t * t * sl + y0[1];
    r[2] = -0.5 * g * t * t + vz * t + om * vx * t * t * cl + y0[2];
    if (spurious)
        r[2] += 2.0 * om * y0[0] * t * cl;
}

/* Largest position error of (4.29) against the integration at t = 1..4 s. */
static double coriolis_fo_error(double om, int spurious)
{
    double p[4] = {9.8, 0.9, om, 0.0}, y0[6] = {50.0, -20.0, 100.0, 15.0, -10.0, 25.0};
    double times[4] = {1, 2, 3, 4}, fo[3], worst = 0;
    SimResult r;
    int rc = run(&sys_coriolis, p, y0, times, 4, 1e-12, &r);
    for (int i = 0; rc == 0 && i < r.n; i++) {
        coriolis_first_order(p, y0, times[i], spurious, fo);
        for (int k = 0; k < 3; k++)
            worst = fmax(worst, fabs(r.y[6 * i + k] - fo[k]));
    }
    sim_result_free(&r);
    return rc == 0 ? worst : NAN;
}

/* The remainder of (4.29) is second order: halving Om quarters it (ratio 4 within the O(Om^3)
 * share, 10 %). With the spurious term it is first order (ratio 2). rtol 1e-12 keeps the
 * integration error (~1e-10 m) far below the smallest remainder (~1e-5 m). */
static void test_coriolis_first_order(void)
{
    double e1 = coriolis_fo_error(2e-3, 0), e2 = coriolis_fo_error(1e-3, 0);
    double s1 = coriolis_fo_error(2e-3, 1), s2 = coriolis_fo_error(1e-3, 1);
    printf("      (4.29) error: Om 2e-3 %.3g m, 1e-3 %.3g m (ratio %.3f); printed term: %.3g, "
           "%.3g (ratio %.3f)\n",
           e1, e2, e1 / e2, s1, s2, s1 / s2);
    CHECK("coriolis (4.29): remainder nonzero", e2 > 1e-7);
    CHECK_REL("coriolis (4.29): remainder is O(Om^2) (halving Om quarters it)", e1 / e2, 4.0, 0.1);
    CHECK_REL("coriolis (4.29) with the printed 2 Om x0 t cos lat: O(Om), ratio 2", s1 / s2, 2.0,
              0.1);
    /* (Om t)^2 g t^2 at t = 4 s, Om = 1e-3: the scale of the neglected terms */
    CHECK("coriolis (4.29): remainder below (Om t)^2 g t^2", e2 < pow(1e-3 * 4, 2) * 9.8 * 16);
}

/* ----------------------------------------------------------------- physical pendulum ---- */

/* Small-amplitude period 2 pi sqrt((kc^2 + L^2) / (g L)) of the compound pendulum. */
static double phys_t0(double g, double L, double kc)
{
    return 2 * PI * sqrt((kc * kc + L * L) / (g * L));
}

/* Period at amplitude th0 from the turning events (two full periods); the run's length comes
 * from the elliptic-integral period, so a wrong period shows up as a wrong event count. */
static double phys_period(double g, double L, double kc, double th0)
{
    double p[3] = {g, L, kc}, y0[2] = {th0, 0.0};
    double guess = phys_t0(g, L, kc) * ellip_k(sin(0.5 * th0)) / (0.5 * PI);
    return period_from_turns(&sys_physical_pendulum, p, y0, guess, 2);
}

static void test_physical_pendulum(void)
{
    double g = 9.8, L = 0.3, kc = 0.2, th = 1e-3;
    /* The amplitude lengthens the period by th0^2/16 (6.25e-8 here): the error must be that. */
    double T = phys_period(g, L, kc, th), T0 = phys_t0(g, L, kc);
    double rel = (T - T0) / T0;
    printf("      small amplitude: T %.12g, 2 pi sqrt((kc^2+L^2)/(gL)) %.12g, rel %.3g "
           "(th0^2/16 = %.3g)\n",
           T, T0, rel, th * th / 16);
    CHECK_NEAR("physical pendulum: small-amplitude period, excess th0^2/16 (to 1e-9)", rel,
               th * th / 16, 1e-9);
    /* Large amplitude: T = 4 sqrt(leq/g) K(sin(th0/2)), leq = (kc^2 + L^2)/L; 1e-9 as for the
     * simple pendulum at default tolerances. */
    const double amps[2] = {PI / 2, 2.8};
    for (int i = 0; i < 2; i++) {
        double leq = (kc * kc + L * L) / L, th0 = amps[i];
        double Te = 4 * sqrt(leq / g) * ellip_k(sin(0.5 * th0));
        char name[128];
        snprintf(name, sizeof name,
                 "physical pendulum %.0f deg: period 4 sqrt(leq/g) K(sin(th0/2))", th0 * 180 / PI);
        CHECK_REL(name, phys_period(g, L, kc, th0), Te, 1e-9);
    }
    /* Kater: pivots at L and L' = kc^2 / L have equal periods at every amplitude (equal leq). */
    double Lp = kc * kc / L, Ta = phys_period(g, L, kc, 0.7), Tb = phys_period(g, Lp, kc, 0.7);
    double Tc = phys_period(g, kc, kc, 0.7);
    printf("      Kater: T(L = %.4g) %.12g, T(L' = %.4g) %.12g, T(kc) %.12g\n", L, Ta, Lp, Tb, Tc);
    CHECK_REL("physical pendulum: Kater, equal periods for L L' = kc^2 (40 deg)", Ta, Tb, 1e-9);
    /* leq = L + kc^2/L is least at L = kc: there the period is shorter (by 4 % here) */
    CHECK("physical pendulum: the period is least at L = kc", Tc < 0.97 * Ta);
    /* A uniform rod of length l about an end: L = l/2, kc^2 = l^2/12, T = 2 pi sqrt(2l/(3g)). */
    double l = 1.2, Tr = phys_period(g, 0.5 * l, l / sqrt(12.0), th);
    CHECK_REL("physical pendulum: rod about an end 2 pi sqrt(2l/(3g)), th0^2/16 excess", Tr,
              2 * PI * sqrt(2 * l / (3 * g)) * (1 + th * th / 16), 1e-9);
    /* Energy: dp45 at rtol 1e-10 over two periods, the default state. */
    double p[3] = {g, L, kc}, y0[2], d0[6], d1[6], tend = 2 * T0;
    SimResult r;
    sys_physical_pendulum.init(&sys_physical_pendulum, p, y0);
    int rc = run(&sys_physical_pendulum, p, y0, &tend, 1, 0.0, &r);
    sys_physical_pendulum.derived(&sys_physical_pendulum, p, 0, y0, d0);
    if (rc == 0)
        sys_physical_pendulum.derived(&sys_physical_pendulum, p, tend, r.y, d1);
    CHECK("physical pendulum: energy conserved (rel 1e-9)",
          rc == 0 && fabs(d1[0] - d0[0]) < 1e-9 * fabs(d0[0]));
    /* the derived leq and T0 are the closed forms, to rounding */
    CHECK("physical pendulum: derived leq = (kc^2 + L^2)/L and T0 = 2 pi sqrt(leq/g)",
          fabs(d0[2] - (L + kc * kc / L)) < 1e-15 && fabs(d0[3] - T0) < 1e-15);
    sim_result_free(&r);
}

/* ---------------------------------------------------------------- spherical pendulum ---- */

/* Steady circle at alpha: phi' = sqrt(g / (a cos alpha)) keeps theta = alpha; 1 % more spin
 * takes it visibly off (the test is not vacuous). Worst |theta - alpha| over 5 revolutions. */
static double sph_circle_dev(double spin)
{
    double g = 9.8, a = 0.8, al = 0.9, p[2] = {g, a}, times[50];
    double y0[4] = {al, 0.0, 0.0, spin * sqrt(g / (a * cos(al)))}, worst = 0;
    for (int i = 0; i < 50; i++)
        times[i] = (i + 1) * 0.1 * 2 * PI / y0[3];
    SimResult r;
    int rc = run(&sys_spherical_pendulum, p, y0, times, 50, 0.0, &r);
    for (int i = 0; rc == 0 && i < r.n; i++)
        worst = fmax(worst, fabs(r.y[4 * i] - al));
    sim_result_free(&r);
    return rc == 0 ? worst : NAN;
}

static void test_spherical_circle(void)
{
    double d0 = sph_circle_dev(1.0), d1 = sph_circle_dev(1.01);
    printf("      steady circle: |theta - alpha| %.2g (1 %% more spin: %.2g)\n", d0, d1);
    /* the equilibrium's error is the integration's, well under 1e-9 (here exactly 0: the
     * right-hand side rounds to zero on the circle) */
    CHECK("spherical pendulum: steady circle a cos(alpha) = g / omega^2 stays put", d0 < 1e-9);
    CHECK("spherical pendulum: off the steady spin it does not", d1 > 1e-3);
}

/* Small oscillation about the steady circle: a kick eps in theta' at constant Lz oscillates
 * about alpha exactly with period 2 pi sqrt(a cos(alpha) / (g (1 + 3 cos^2 alpha))); the
 * amplitude shifts it by O(eps^2) (the next term of the effective potential). */
static double sph_osc_period(double al, double kick)
{
    double g = 9.8, a = 0.8, p[2] = {g, a}, w = sqrt(g / (a * cos(al)));
    double y0[4] = {al, 0.0, kick * w, w};
    double T = 2 * PI * sqrt(a * cos(al) / (g * (1 + 3 * cos(al) * cos(al))));
    double tend = 3.5 * T; /* maxima at T/4 + kT, k = 0..3 */
    SimResult r;
    int rc = run(&sys_spherical_pendulum, p, y0, &tend, 1, 0.0, &r);
    double tmax[4];
    int n = 0;
    for (int i = 0; rc == 0 && i < r.n_events && n < 4; i++)
        if (r.events[i].which == 0)
            tmax[n++] = r.events[i].t;
    sim_result_free(&r);
    return n >= 4 ? (tmax[3] - tmax[0]) / 3.0 : NAN;
}

static void test_spherical_oscillation(void)
{
    const double als[3] = {0.3, 0.9, 1.3};
    for (int i = 0; i < 3; i++) {
        double al = als[i], ca = cos(al);
        double Te = 2 * PI * sqrt(0.8 * ca / (9.8 * (1 + 3 * ca * ca)));
        double T = sph_osc_period(al, 1e-4);
        char name[128];
        snprintf(name, sizeof name,
                 "spherical pendulum alpha=%.1f: period 2 pi sqrt(a cos a / "
                 "(g (1 + 3 cos^2 a))) (rel 1e-8)",
                 al);
        printf("      alpha %.1f: T %.13g, closed form %.13g\n", al, T, Te);
        /* eps = 1e-4 makes the amplitude's O(eps^2) shift ~1e-9 (measured 2e-10 to 1.5e-9,
         * growing with alpha); event times carry ~1e-10 */
        CHECK_REL(name, T, Te, 1e-8);
    }
    /* the same with a 100 times larger kick: the shift grows (about 1e4-fold), so it is seen */
    double al = 0.9, ca = cos(al), Te = 2 * PI * sqrt(0.8 * ca / (9.8 * (1 + 3 * ca * ca)));
    double big = fabs(sph_osc_period(al, 1e-2) - Te) / Te;
    double small = fabs(sph_osc_period(al, 1e-4) - Te) / Te;
    printf("      oscillation period shift: kick 1e-4 %.2g, 1e-2 %.2g\n", small, big);
    CHECK("spherical pendulum: period shift grows with the amplitude",
          big > 1e-6 && big > 100 * small);
}

/* E and Lz of the default rosette over 20 s; dp45 at rtol 1e-10 keeps both to ~1e-9. */
static void test_spherical_invariants(void)
{
    double p[2] = {9.8, 1.0}, y0[4], times[200], d0[5], d[5], we = 0, wl = 0, zmin = 0;
    for (int i = 0; i < 200; i++)
        times[i] = 0.1 * (i + 1);
    sys_spherical_pendulum.init(&sys_spherical_pendulum, p, y0);
    sys_spherical_pendulum.derived(&sys_spherical_pendulum, p, 0, y0, d0);
    SimResult r;
    int rc = run(&sys_spherical_pendulum, p, y0, times, 200, 0.0, &r);
    for (int i = 0; rc == 0 && i < r.n; i++) {
        sys_spherical_pendulum.derived(&sys_spherical_pendulum, p, r.t[i], r.y + 4 * i, d);
        we = fmax(we, fabs(d[0] - d0[0]) / d0[0]);
        wl = fmax(wl, fabs(d[1] - d0[1]) / d0[1]);
        zmin = fmin(zmin, r.y[4 * i] - y0[0]);
    }
    printf("      rosette: |dE/E| %.2g, |dLz/Lz| %.2g, theta dips %.3g rad\n", we, wl, zmin);
    CHECK("spherical pendulum: energy conserved (rel 1e-8)", rc == 0 && r.n == 200 && we < 1e-8);
    CHECK("spherical pendulum: Lz conserved (rel 1e-8)", rc == 0 && wl < 1e-8);
    CHECK("spherical pendulum: the default rosette is not a circle", zmin < -0.1);
    /* released with theta' = 0, each theta_max is theta0 again and each theta_min the other
     * root of Lz^2 / (2 a^2 sin^2 theta) + g a (1 - cos theta) = E: the located events to the
     * brief's 1e-9. theta is stationary there, so this is the state's global error after up to
     * 18 oscillations at rtol 1e-10 (measured 5e-10 and 2e-10), not the event time's. */
    int nmax = 0, nmin = 0;
    double wmax = 0, wmin = 0;
    for (int i = 0; rc == 0 && i < r.n_events; i++) {
        double th = r.events[i].y[0], st = sin(th);
        if (r.events[i].which == 0) {
            nmax++;
            wmax = fmax(wmax, fabs(th - y0[0]) / y0[0]);
        } else {
            nmin++;
            double e = d0[1] * d0[1] / (2 * p[1] * p[1] * st * st) + p[0] * p[1] * (1 - cos(th));
            wmin = fmax(wmin, fabs(e - d0[0]) / d0[0]);
        }
    }
    printf("      rosette turning points: %d highest (theta0 to %.2g), %d lowest (E to %.2g)\n",
           nmax, wmax, nmin, wmin);
    CHECK("spherical pendulum: theta_max events return to theta0 (rel 1e-9)",
          nmax >= 5 && wmax < 1e-9);
    CHECK("spherical pendulum: theta_min events on the turning-point equation (rel 1e-9)",
          nmin >= 5 && wmin < 1e-9);
    sim_result_free(&r);
}

/* ------------------------------------------------------------------------- bead hoop ---- */

static void test_bead_hoop(void)
{
    double g = 9.8, a = 0.5, w = 6.0, p[3] = {g, a, w}, al = acos(g / (w * w * a));
    /* relative rest at cos(alpha) = g / (omega^2 a): the acceleration vanishes to rounding */
    double q[1] = {al}, acc[1];
    sys_bead_hoop.accel(&sys_bead_hoop, p, 0, q, acc);
    CHECK_NEAR("bead hoop: relative rest at cos(alpha) = g/(omega^2 a)", acc[0], 0.0, 1e-13);
    /* oscillation about alpha: T = 2 pi / (omega sin alpha); an amplitude eps = 1e-4 shifts
     * it by O(eps^2) ~ 1e-8 (measured 5e-9) */
    double y0[2] = {al + 1e-4, 0.0}, Te = 2 * PI / (w * sin(al));
    double T = period_from_turns(&sys_bead_hoop, p, y0, Te, 2);
    printf("      above critical: T %.12g, 2 pi/(omega sin alpha) %.12g\n", T, Te);
    CHECK_REL("bead hoop: period about alpha 2 pi / (omega sin alpha) (rel 1e-7)", T, Te, 1e-7);
    /* the bottom is unstable: theta grows as eps cosh(sqrt(omega^2 - g/a) t) while linear.
     * eps = 1e-6 grows to 1e-3, where the cubic term of the force, (2 omega^2/3 - g/(6a))
     * theta^3 against lambda^2 theta, leaves a relative ~(theta/2)^2 ~ 3e-7 */
    double y1[2] = {1e-6, 0.0}, lam = sqrt(w * w - g / a), tg = log(2e3) / lam;
    SimResult r;
    int rc = run(&sys_bead_hoop, p, y1, &tg, 1, 0.0, &r);
    double lin = rc == 0 ? r.y[0] / (1e-6 * cosh(lam * tg)) - 1 : NAN;
    printf("      unstable bottom: theta %.6g at t %.4g, vs eps cosh(lambda t): rel %.2g\n",
           rc == 0 ? r.y[0] : NAN, tg, lin);
    CHECK("bead hoop: above critical the bottom is unstable, theta = eps cosh(lambda t)",
          fabs(lin) < 1e-6);
    sim_result_free(&r);
    /* below critical: the bottom is stable with omega_small^2 = g/a - omega^2 */
    double pb[3] = {g, a, 3.0}, yb[2] = {1e-4, 0.0}, Tb = 2 * PI / sqrt(g / a - 9.0);
    double Tm = period_from_turns(&sys_bead_hoop, pb, yb, Tb, 2);
    printf("      below critical: T %.12g, 2 pi/sqrt(g/a - omega^2) %.12g\n", Tm, Tb);
    /* the cubic term's O(eps^2) shift again, ~1e-9 at eps = 1e-4 */
    CHECK_REL("bead hoop: below critical, period 2 pi / sqrt(g/a - omega^2) (rel 1e-7)", Tm, Tb,
              1e-7);
}

/* The Jacobi energy is conserved; the lab-frame energy (which adds omega^2 a^2 sin^2 theta of
 * the hoop's motion) is not: the motor works on the bead. */
static void test_bead_hoop_invariants(void)
{
    double g = 9.8, a = 0.5, w = 6.0, p[3] = {g, a, w};
    double yj[2] = {2.0, 0.0}, times[100], d0[4], d[4], wj = 0, wlab = 0;
    SimResult r;
    int rc;
    for (int i = 0; i < 100; i++)
        times[i] = 0.05 * (i + 1);
    sys_bead_hoop.derived(&sys_bead_hoop, p, 0, yj, d0);
    double lab0 = d0[0] + w * w * a * a * sin(yj[0]) * sin(yj[0]);
    rc = run(&sys_bead_hoop, p, yj, times, 100, 0.0, &r);
    for (int i = 0; rc == 0 && i < r.n; i++) {
        sys_bead_hoop.derived(&sys_bead_hoop, p, r.t[i], r.y + 2 * i, d);
        double s = sin(r.y[2 * i]);
        wj = fmax(wj, fabs(d[0] - d0[0]) / fabs(d0[0]));
        wlab = fmax(wlab, fabs(d[0] + w * w * a * a * s * s - lab0) / fabs(lab0));
    }
    printf("      Jacobi energy drift %.2g, lab-frame energy change %.2g\n", wj, wlab);
    /* dp45 at rtol 1e-10 over about five large swings (measured 3e-9) */
    CHECK("bead hoop: Jacobi energy conserved (rel 1e-8)", rc == 0 && r.n == 100 && wj < 1e-8);
    CHECK("bead hoop: lab-frame energy is not (rel change > 0.1)", wlab > 0.1);
    /* from rest at 2 rad, beyond the separatrix (84.9 deg here), the bead goes round both
     * equilibria and turns at -2, +2, ... by symmetry: the located turning points to 1e-9 */
    double wt = 0;
    for (int i = 0; rc == 0 && i < r.n_events; i++)
        wt = fmax(wt, fabs(r.events[i].y[0] - (i % 2 ? 2.0 : -2.0)) / 2.0);
    printf("      turning points of the large orbit: %d, worst %.2g\n", r.n_events, wt);
    CHECK("bead hoop: large orbit turns at -theta0, +theta0 (rel 1e-9)",
          rc == 0 && r.n_events >= 4 && wt < 1e-9);
    sim_result_free(&r);
}

int main(void)
{
    test_names();
    test_coriolis_exact();
    test_coriolis_drop();
    test_coriolis_throw();
    test_coriolis_shot();
    test_coriolis_first_order();
    test_physical_pendulum();
    test_spherical_circle();
    test_spherical_oscillation();
    test_spherical_invariants();
    test_bead_hoop();
    test_bead_hoop_invariants();
    return check_exit();
}
