/* test_systems.c - physics oracles for the systems of src/sim: Kepler (S-78) apsides, period and
 * energy behaviour of the integrators; projectile on an incline (S-31) landing time, range and
 * maximum range; Foucault pendulum (S-29) precession rate and sense; large-amplitude pendulum
 * (S-40) period against the elliptic integral; and the table's own consistency. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "simtest.h"
#include "sim/sim.h"

/* the systems under test (each file exports one; the group tables list them) */
extern const SystemClass sys_kepler;
extern const SystemClass sys_incline_projectile;
extern const SystemClass sys_foucault;
extern const SystemClass sys_pendulum;

static const double PI = 3.14159265358979323846;

/* Run with the given method, fixed step and dp45 rtol (0 = defaults); prints failures. */
static int run_tol(const SystemClass *s, const double *p, const double *y0, const double *times,
                   int nt, const char *method, double dt, double rtol, SimResult *r)
{
    SimOptions opt = {.method = method, .dt = dt, .rtol = rtol};
    return simtest_run(s, p, y0, times, nt, &opt, r);
}

/* run_tol at the default rtol. */
static int run(const SystemClass *s, const double *p, const double *y0, const double *times, int nt,
               const char *method, double dt, SimResult *r)
{
    return run_tol(s, p, y0, times, nt, method, dt, 0.0, r);
}

/* ---------------------------------------------------------------------------- table ---- */

/* Every system: found by name, defaults in range and valid, and at its default state every slot
 * gives finite values; a separable system's rhs agrees with its accel. */
static void check_one_system(const SystemClass *s)
{
    char name[128], err[256] = "";
    double p[16], y[16], f[16], a[16], d[16], g[16];
    int ok = s->n_state > 0 && s->n_state <= 16 && s->n_param <= 16 && s->rhs && s->init;
    snprintf(name, sizeof name, "%s (%s): shape and required slots", s->name, s->catalog_id);
    CHECK(name, ok && system_find(s->name) == s);
    if (!ok)
        return;
    system_defaults(s, p);
    snprintf(name, sizeof name, "%s: defaults pass the parameter check", s->name);
    CHECK(name, system_check_params(s, p, err, sizeof err) == 0);
    s->init(s, p, y);
    s->rhs(s, p, 0.0, y, f);
    int fin = 1;
    for (int i = 0; i < s->n_state; i++)
        fin = fin && isfinite(y[i]) && isfinite(f[i]) && s->state[i].name && s->state[i].unit;
    if (s->derived) {
        s->derived(s, p, 0.0, y, d);
        for (int i = 0; i < s->n_derived; i++)
            fin = fin && isfinite(d[i]);
    }
    if (s->events) {
        s->events(s, p, 0.0, y, g);
        for (int i = 0; i < s->n_event; i++)
            fin = fin && isfinite(g[i]);
    }
    snprintf(name, sizeof name, "%s: init, rhs, derived and events are finite", s->name);
    CHECK(name, fin);
    int nv = s->n_state + s->n_derived;
    int hints[4] = {s->view_x, s->view_y, s->phase_q, s->phase_p}, hok = 1;
    for (int i = 0; i < 4; i++)
        hok = hok && hints[i] >= -1 && hints[i] < nv;
    snprintf(name, sizeof name, "%s: view and phase hints index state or derived", s->name);
    CHECK(name, hok);
    if (s->accel) {
        int m = s->n_state / 2, same = s->n_state % 2 == 0;
        s->accel(s, p, 0.0, y, a);
        for (int i = 0; i < m; i++)
            same = same && a[i] == f[m + i] && f[i] == y[m + i];
        snprintf(name, sizeof name, "%s: rhs = (v, accel(q))", s->name);
        CHECK(name, same);
    }
}

static void test_table(void)
{
    const char *want[] = {"kepler", "incline_projectile", "foucault", "pendulum"};
    for (int i = 0; i < 4; i++) {
        char name[64];
        snprintf(name, sizeof name, "system_find(\"%s\")", want[i]);
        CHECK(name, system_find(want[i]) != NULL);
    }
    CHECK("system_count counts the table", system_count() >= 4);
    CHECK("unknown system gives NULL", system_find("no_such") == NULL);
    for (int i = 0; system_at(i); i++)
        check_one_system(system_at(i));
    CHECK("param and state lookup by name",
          system_param_index(&sys_incline_projectile, "alpha") == 3 &&
              system_state_index(&sys_kepler, "vy") == 3 &&
              system_param_index(&sys_kepler, "nope") == -1);
}

/* --------------------------------------------------------------------------- kepler ---- */

/* Apsides r = a(1 -+ e) and period 2 pi sqrt(a^3 / GM) from the events. 1e-9 is the brief's
 * target; r is stationary at the apsides, so its error is the state error. e = 0.5 runs at the
 * default rtol 1e-10 (errors ~4e-10). At e = 0.9 the global error of the default tolerance
 * reaches 1.2e-9 in three orbits (integration, not event location), so it runs at rtol 1e-12. */
static void test_kepler_events(void)
{
    const double es[2] = {0.5, 0.9}, rtols[2] = {0.0, 1e-12};
    for (int k = 0; k < 2; k++) {
        double GM = 1.5, a = 2.0, e = es[k], y0[4];
        double T = 2 * PI * sqrt(a * a * a / GM), tend = 3.25 * T;
        char name[128];
        CHECK("periapsis state helper accepts an ellipse",
              sys_kepler_periapsis_state(GM, a, e, y0) == 0);
        SimResult r;
        int rc = run_tol(&sys_kepler, &GM, y0, &tend, 1, NULL, 0.0, rtols[k], &r);
        int np = 0, na = 0;
        double tp[8], ta[8], werr_r = 0, d[5];
        for (int i = 0; rc == 0 && i < r.n_events && np < 8 && na < 8; i++) {
            const SimEvent *ev = &r.events[i];
            sys_kepler.derived(&sys_kepler, &GM, ev->t, ev->y, d);
            double want = ev->which == 0 ? a * (1 - e) : a * (1 + e);
            werr_r = fmax(werr_r, fabs(d[2] - want) / want);
            if (ev->which == 0)
                tp[np++] = ev->t;
            else
                ta[na++] = ev->t;
        }
        snprintf(name, sizeof name, "kepler e=%.1f: 3 periapsis (not t0) and 3 apoapsis events", e);
        CHECK(name, rc == 0 && np == 3 && na == 3 && r.n_events == 6);
        if (np != 3 || na != 3) {
            sim_result_free(&r);
            continue;
        }
        snprintf(name, sizeof name, "kepler e=%.1f: apsidal radii a(1-e), a(1+e) (rel %.2g)", e,
                 werr_r);
        CHECK(name, werr_r <= 1e-9);
        snprintf(name, sizeof name, "kepler e=%.1f: period from periapsis events", e);
        CHECK_REL(name, tp[2] / 3.0, T, 1e-9);
        snprintf(name, sizeof name, "kepler e=%.1f: first apoapsis at T/2", e);
        CHECK_REL(name, ta[0], 0.5 * T, 1e-9);
        snprintf(name, sizeof name, "kepler e=%.1f: period from apoapsis spacing", e);
        CHECK_REL(name, 0.5 * (ta[2] - ta[0]), T, 1e-9);
        sim_result_free(&r);
    }
    double y0[4];
    CHECK("periapsis state helper refuses a(1-e) <= 0",
          sys_kepler_periapsis_state(1.0, 1.0, 1.5, y0) == -1 &&
              sys_kepler_periapsis_state(1.0, -1.0, 1.5, y0) == 0);
}

/* Largest relative energy error over the orbits [o0, o1) of a run sampled `per` times per orbit. */
static double energy_err(const SimResult *r, double GM, double E0, int per, int o0, int o1)
{
    double worst = 0, d[5];
    for (int i = o0 * per; i < o1 * per && i < r->n; i++) {
        sys_kepler.derived(&sys_kepler, &GM, r->t[i], r->y + 4 * (size_t)i, d);
        worst = fmax(worst, fabs(d[0] - E0) / fabs(E0));
    }
    return worst;
}

/* Energy over 1000 orbits (a = 1, e = 0.5, GM = 1) with fixed steps, sampled 50 times an orbit
 * so that periapsis passages, where the error peaks, are seen. */
static void test_kepler_energy(void)
{
    enum { ORBITS = 1000, PER = 50, NS = ORBITS * PER };
    double GM = 1.0, y0[4], T = 2 * PI, E0 = -0.5;
    double *times = malloc(NS * sizeof *times);
    sys_kepler_periapsis_state(GM, 1.0, 0.5, y0);
    for (int i = 0; i < NS; i++)
        times[i] = (i + 1) * (T / PER);
    const char *m[3] = {"rk4", "leapfrog", "yoshida4"};
    double first[3], last[3], all[3];
    int rc = 0;
    for (int k = 0; k < 3; k++) {
        SimResult r;
        rc |= run(&sys_kepler, &GM, y0, times, NS, m[k], T / 1000, &r);
        first[k] = energy_err(&r, GM, E0, PER, 0, 100);
        last[k] = energy_err(&r, GM, E0, PER, ORBITS - 100, ORBITS);
        all[k] = energy_err(&r, GM, E0, PER, 0, ORBITS);
        printf("      %-8s h = T/1000: |dE/E| first 100 orbits %.3g, last 100 %.3g\n", m[k],
               first[k], last[k]);
        sim_result_free(&r);
    }
    CHECK("kepler energy runs succeed", rc == 0);
    CHECK("energy errors are nonzero", first[0] > 0 && first[1] > 0 && first[2] > 0);
    /* RK4's error is secular (grows ~linearly: x10 from orbit 100 to 1000); a symplectic
     * method's oscillates with a bounded amplitude (the same in the first and last 100 orbits). */
    CHECK("rk4 energy drifts (last/first > 5)", last[0] > 5.0 * first[0]);
    CHECK("leapfrog energy error stays bounded", last[1] < 1.5 * first[1]);
    CHECK("yoshida4 energy error stays bounded", last[2] < 1.5 * first[2]);
    /* Leapfrog is 2nd order: ~(h/tau_peri)^2 with h/tau ~ 0.02 gives ~1e-4. */
    CHECK("leapfrog energy error is small (< 1e-3)", all[1] < 1e-3);
    CHECK("ordering after 1000 orbits: yoshida4 < rk4", all[2] < all[0]);

    /* yoshida4 at h = T/5000: the brief's bound 1e-10 (measured ~5e-11, error ~ h^4). */
    SimResult r;
    rc = run(&sys_kepler, &GM, y0, times, NS, "yoshida4", T / 5000, &r);
    double ey = energy_err(&r, GM, E0, PER, 0, ORBITS);
    printf("      yoshida4 h = T/5000: |dE/E| over 1000 orbits %.3g\n", ey);
    CHECK("yoshida4 energy error over 1000 orbits < 1e-10 at h = T/5000",
          rc == 0 && ey < 1e-10 && ey > 0);
    sim_result_free(&r);
    free(times);
}

/* -------------------------------------------------------------------------- incline ---- */

/* Landing time T = 2u sin(a-b)/(g cos b) and range r = 2u^2 cos a sin(a-b)/(g cos^2 b). The
 * motion is quadratic in t, which dp45 and its dense output reproduce exactly, so 1e-9 (the
 * brief's) has a wide margin. Returns the range, or -1. */
static double incline_range(double beta, double alpha, double *t_land)
{
    double p[4] = {9.8, beta, 25.0, alpha}, y0[4], tend = 1e3, d[3];
    SimResult r;
    sys_incline_projectile.init(&sys_incline_projectile, p, y0);
    int rc = run(&sys_incline_projectile, p, y0, &tend, 1, NULL, 0.0, &r);
    double range = -1;
    if (rc == 0 && r.stopped && r.n_events == 1 && r.n == 0) {
        sys_incline_projectile.derived(&sys_incline_projectile, p, r.events[0].t, r.events[0].y, d);
        range = d[0];
        *t_land = r.events[0].t;
    }
    sim_result_free(&r);
    return range;
}

static void test_incline(void)
{
    const double cases[4][2] = {{0.5235987755982988, 1.0471975511965976},
                                {0.3, 0.7},
                                {-0.4, 0.6},
                                {0.0, 0.25 * 3.14159265358979323846}};
    double g = 9.8, u = 25.0;
    for (int c = 0; c < 4; c++) {
        double b = cases[c][0], a = cases[c][1], tl = 0;
        double rr = incline_range(b, a, &tl);
        char name[128];
        snprintf(name, sizeof name, "incline beta=%.2f alpha=%.2f: landing is terminal", b, a);
        CHECK(name, rr > 0);
        snprintf(name, sizeof name, "incline beta=%.2f alpha=%.2f: landing time", b, a);
        CHECK_REL(name, tl, 2 * u * sin(a - b) / (g * cos(b)), 1e-9);
        snprintf(name, sizeof name, "incline beta=%.2f alpha=%.2f: range along the plane", b, a);
        CHECK_REL(name, rr, 2 * u * u * cos(a) * sin(a - b) / (g * cos(b) * cos(b)), 1e-9);
    }
    /* Maximum range u^2 / (g (1 + sin b)) at alpha* = pi/4 + b/2; 0.05 rad either side is
     * shorter by ~0.5 %, far above the 1e-9 accuracy. */
    double b = 0.4, as = 0.25 * PI + 0.5 * b, tl;
    double rmax = incline_range(b, as, &tl);
    CHECK_REL("incline: maximum range at alpha* = pi/4 + beta/2", rmax, u * u / (g * (1 + sin(b))),
              1e-9);
    CHECK("incline: alpha* +- 0.05 gives a shorter range",
          incline_range(b, as - 0.05, &tl) < rmax * (1 - 1e-4) &&
              incline_range(b, as + 0.05, &tl) < rmax * (1 - 1e-4));

    double p[4] = {9.8, 0.6, 20.0, 0.5}, y0[4] = {0, 0, 1, 1}, tend = 1;
    char err[256] = "";
    SimResult r;
    int rc = sim_run(&sys_incline_projectile, p, 0.0, y0, &tend, 1, NULL, &r, err, sizeof err);
    printf("      %s\n", err);
    CHECK("incline: alpha <= beta is refused", rc == ERRCODE_PARAM && strstr(err, "alpha"));
    sim_result_free(&r);
}

/* -------------------------------------------------------------------------- foucault ---- */

static double ellip_k(double k);

/* Precession rate (rad/s, counter-clockwise positive) of the swing plane from the azimuths of the
 * displacement at successive extremes, unwrapped modulo pi, by a least-squares line. Also the mean
 * spacing of the extremes (half a swing period). */
static double foucault_rate(double lat, double *half_period, double *e_drift)
{
    double p[4] = {1.0, 1.0, lat, 0.05}; /* g/L = 1, exaggerated Om */
    double wz = 0.05 * sin(lat), tend = 3 * 2 * PI / fmax(fabs(wz), 0.01);
    double y0[4] = {0.01, 0, 0, 0}, d[5], dend[5];
    SimResult r;
    int rc = run(&sys_foucault, p, y0, &tend, 1, NULL, 0.0, &r);
    if (rc || r.n_events < 20) {
        sim_result_free(&r);
        return NAN;
    }
    double sx = 0, sy = 0, sxx = 0, sxy = 0, phi = 0, prev = 0;
    int n = r.n_events;
    for (int i = 0; i < n; i++) {
        const double *y = r.events[i].y;
        double az = atan2(y[1], y[0]);
        if (i) {
            double dd = az - prev;
            dd -= PI * floor(dd / PI + 0.5); /* into [-pi/2, pi/2) */
            phi += dd;
        } else {
            phi = az;
        }
        prev = az;
        double t = r.events[i].t;
        sx += t, sy += phi, sxx += t * t, sxy += t * phi;
    }
    *half_period = (r.events[n - 1].t - r.events[0].t) / (n - 1);
    sys_foucault.derived(&sys_foucault, p, 0, y0, d);
    sys_foucault.derived(&sys_foucault, p, tend, r.y, dend);
    *e_drift = fabs(dend[2] - d[2]) / d[2];
    sim_result_free(&r);
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

static void test_foucault(void)
{
    double lat = PI / 4, hp, ed;
    double wz = 0.05 * sin(lat);
    double rate = foucault_rate(lat, &hp, &ed);
    printf("      lat 45: rate %.9g (want %.9g), half period %.9g, energy drift %.2g\n", rate, -wz,
           hp, ed);
    /* 0.1 % is the brief's; the amplitude 0.01 L keeps the spherical-pendulum correction
     * (3/8)(x0/L)^2 ~ 4e-5 relative well inside it. Negative: clockwise seen from above. */
    CHECK_REL("foucault 45N: precession rate = Om sin(lat) within 0.1 %", -rate, wz, 1e-3);
    CHECK("foucault 45N: clockwise seen from above", rate < 0);
    /* Swing frequency sqrt(w0^2 + wz^2) exactly in the linear model; the finite-amplitude
     * correction (x0/L)^2 / 16 ~ 6e-6 sets the 1e-4. */
    CHECK_REL("foucault 45N: extremes every pi / sqrt(w0^2 + wz^2)", hp, PI / sqrt(1 + wz * wz),
              1e-4);
    /* dp45 at rtol 1e-10: the energy (conserved: Coriolis does no work) to 1e-7 relative of the
     * small E0 = g (L - sqrt(L^2 - x0^2)) ~ 5e-5. */
    CHECK("foucault: energy conserved (rel 1e-7)", ed < 1e-7);

    double rs = foucault_rate(-PI / 6, &hp, &ed);
    printf("      lat -30: rate %.9g (want %.9g)\n", rs, 0.05 * 0.5);
    CHECK_REL("foucault 30S: counter-clockwise at Om sin|lat|", rs, 0.05 * 0.5, 1e-3);
    double re = foucault_rate(0.0, &hp, &ed);
    printf("      lat 0: rate %.3g\n", re);
    /* At the equator Omega is horizontal: the east-west swing keeps its plane (the Coriolis
     * force is vertical), so the rate is zero to the accuracy of the fit. */
    CHECK("foucault equator: no precession (|rate| < 1e-3 Om)", fabs(re) < 5e-5);

    /* The derived swing-plane azimuth equals the displacement's direction (mod pi) at the
     * extremes: there v is perpendicular to r, so r is an exact eigenvector of w0^2 r r^T + v v^T
     * (the major one while |v| < w0 |r|), and only rounding separates them. */
    double pa[4] = {1.0, 1.0, lat, 0.05}, ya[4] = {0.01, 0, 0, 0}, ta = 200.0, worst = 0;
    SimResult ra;
    int rca = run(&sys_foucault, pa, ya, &ta, 1, NULL, 0.0, &ra);
    for (int i = 0; rca == 0 && i < ra.n_events; i++) {
        double dv[5], *yy = ra.events[i].y;
        sys_foucault.derived(&sys_foucault, pa, ra.events[i].t, yy, dv);
        double dd = dv[4] - atan2(yy[1], yy[0]);
        dd -= PI * floor(dd / PI + 0.5);
        worst = fmax(worst, fabs(dd));
    }
    printf("      derived azimuth vs displacement at extremes: worst %.2g rad\n", worst);
    CHECK("foucault: derived azimuth follows the swing plane",
          rca == 0 && ra.n_events > 50 && worst < 1e-9);
    sim_result_free(&ra);

    /* Om = 0 and a 60 degree release: a plane pendulum at large amplitude, which checks the
     * tension from the constraint. Extremes every T/2 with T = 4 sqrt(L/g) K(sin 30 deg); 1e-9
     * as for the pendulum system. */
    double p[4] = {9.8, 2.0, 0.7, 0.0}, th0 = PI / 3, y0[4] = {2.0 * sin(PI / 3), 0, 0, 0};
    double T = 4 * sqrt(2.0 / 9.8) * ellip_k(sin(th0 / 2)), tend = 2.2 * T;
    SimResult r;
    int rc = run(&sys_foucault, p, y0, &tend, 1, NULL, 0.0, &r);
    CHECK("foucault Om=0, 60 deg: 4 extremes in 2.2 periods", rc == 0 && r.n_events == 4);
    if (rc == 0 && r.n_events == 4) {
        CHECK_REL("foucault Om=0, 60 deg: large-amplitude period from the constraint force",
                  r.events[3].t, 2 * T, 1e-9);
        CHECK_REL("foucault Om=0, 60 deg: first extreme at -x0 after T/2", r.events[0].y[0], -y0[0],
                  1e-9);
    }
    sim_result_free(&r);
}

/* ------------------------------------------------------------------------- pendulum ---- */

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

/* Period at amplitude theta0 from the turning events: T = 4 sqrt(l/g) K(sin(theta0/2)); 1e-9 is
 * the brief's target at default dp45 tolerances. */
static void test_pendulum(void)
{
    const double deg[3] = {30.0, 90.0, 170.0};
    double p[2] = {9.8, 0.75};
    CHECK_REL("AGM K(0) = pi/2", ellip_k(0.0), PI / 2, 1e-15);
    CHECK_REL("AGM K(1/sqrt 2) = 1.8540746773013719", ellip_k(sqrt(0.5)), 1.8540746773013719,
              1e-14);
    for (int c = 0; c < 3; c++) {
        double th0 = deg[c] * PI / 180.0, y0[2] = {th0, 0.0};
        double T = 4.0 * sqrt(p[1] / p[0]) * ellip_k(sin(0.5 * th0)), tend = 2.2 * T;
        SimResult r;
        char name[96];
        int rc = run(&sys_pendulum, p, y0, &tend, 1, NULL, 0.0, &r);
        snprintf(name, sizeof name, "pendulum %g deg: 4 turning points in 2.2 periods", deg[c]);
        CHECK(name, rc == 0 && r.n_events == 4);
        if (rc || r.n_events != 4) {
            sim_result_free(&r);
            continue;
        }
        snprintf(name, sizeof name, "pendulum %g deg: period = 4 sqrt(l/g) K(sin(theta0/2))",
                 deg[c]);
        CHECK_REL(name, r.events[1].t, T, 1e-9);
        snprintf(name, sizeof name, "pendulum %g deg: two periods", deg[c]);
        CHECK_REL(name, r.events[3].t, 2 * T, 1e-9);
        snprintf(name, sizeof name, "pendulum %g deg: turns at -theta0 after T/2", deg[c]);
        CHECK_REL(name, r.events[0].y[0], -th0, 1e-9);
        double d[4];
        sys_pendulum.derived(&sys_pendulum, p, 0, y0, d);
        snprintf(name, sizeof name, "pendulum %g deg: libration, E below the separatrix", deg[c]);
        CHECK(name, d[0] < d[1]);
        sim_result_free(&r);
    }
    /* The small-angle limit is the harmonic period, and the amplitude lengthens it. */
    CHECK("pendulum: period grows with amplitude",
          4 * ellip_k(sin(PI / 12)) < 4 * ellip_k(sin(PI / 4)) &&
              4 * ellip_k(sin(PI / 12)) > 2 * PI);
}

int main(void)
{
    test_table();
    test_kepler_events();
    test_kepler_energy();
    test_incline();
    test_foucault();
    test_pendulum();
    return check_exit();
}
