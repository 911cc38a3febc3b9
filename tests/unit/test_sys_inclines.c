/* test_sys_inclines.c - physics oracles for the inclines group: block up a rough incline and back
 * (S-17, S-08), rolling or slipping down an incline (S-69), particle on a recoiling wedge (S-86),
 * leaking sand box (S-66); plus the table's consistency for each of them. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "simtest.h"
#include "sim/sim.h"

extern const SystemClass sys_incline_block;
extern const SystemClass sys_rolling_incline;
extern const SystemClass sys_wedge;
extern const SystemClass sys_leaking_box;

static const double DEG = 3.14159265358979323846 / 180.0;

/* Run s from (0, y0) to the sample times with `method` (NULL = dp45) and step dt, default
 * tolerances (rtol 1e-10, atol 1e-12); prints failures. */
static int run(const SystemClass *s, const double *p, const double *y0, const double *times, int nt,
               const char *method, double dt, SimResult *r)
{
    SimOptions opt = {.method = method, .dt = dt};
    return simtest_run(s, p, y0, times, nt, &opt, r);
}

/* CHECK_REL that also prints the measured relative error (the numbers of the report). */
#define CHECK_REL_SHOW(name, got, want, rtol)                                                      \
    do {                                                                                           \
        double gs_ = (got), ws_ = (want);                                                          \
        printf("      rel err %.3g\n", fabs(gs_ - ws_) / (ws_ != 0 ? fabs(ws_) : 1.0));            \
        CHECK_REL(name, gs_, ws_, rtol);                                                           \
    } while (0)

/* ---------------------------------------------------------------------------- table ---- */

/* Parameter names are identifiers that clash with no state or derived name; rhs agrees with
 * accel where there is one; defaults pass; the hints index [state, derived]. */
static void check_table(const SystemClass *s)
{
    char name[128], err[256] = "";
    int clash = 0;
    for (int i = 0; i < s->n_param; i++) {
        for (int j = 0; j < s->n_state; j++)
            clash |= strcmp(s->params[i].name, s->state[j].name) == 0;
        for (int j = 0; j < s->n_derived; j++)
            clash |= strcmp(s->params[i].name, s->derived_vars[j].name) == 0;
    }
    snprintf(name, sizeof name, "%s (%s): no parameter shares a state or derived name", s->name,
             s->catalog_id);
    CHECK(name, !clash && system_find(s->name) == s);
    double p[16], y[16];
    system_defaults(s, p);
    snprintf(name, sizeof name, "%s: defaults pass the parameter check", s->name);
    CHECK(name, system_check_params(s, p, err, sizeof err) == 0);
    int nv = s->n_state + s->n_derived, h[4] = {s->view_x, s->view_y, s->phase_q, s->phase_p};
    int ok = 1;
    for (int i = 0; i < 4; i++)
        ok = ok && h[i] >= -1 && h[i] < nv;
    snprintf(name, sizeof name, "%s: hints index state or derived", s->name);
    CHECK(name, ok && s->init && s->catalog_id[0] == 'S');
    if (s->accel) {
        double f[16], a[16];
        s->init(s, p, y);
        s->rhs(s, p, 0.0, y, f);
        s->accel(s, p, 0.0, y, a);
        int m = s->n_state / 2, same = 1;
        for (int i = 0; i < m; i++)
            same = same && a[i] == f[m + i] && f[i] == y[m + i];
        snprintf(name, sizeof name, "%s: rhs = (v, accel(q))", s->name);
        CHECK(name, same);
    }
}

/* -------------------------------------------------------------------- incline_block ---- */

/* The document's case theta = 30 deg, mu = 0.1, with g = v0 so that times read in units v0/g.
 * The accelerations are constant in each regime, so dp45 is exact up to rounding and the event
 * root finder (~1e-12 relative); the document values carry 3-decimal rounding. */
static void test_block_slides_back(void)
{
    double th = 30 * DEG, mu = 0.1, g = 9.8, v0 = 9.8;
    double p[4] = {g, th, mu, 0.2}, y0[4] = {0, v0, 0, 1}, tend = 6.0;
    double up = sin(th) + mu * cos(th), dn = sin(th) - mu * cos(th);
    double t1 = v0 / (g * up), x1 = v0 * v0 / (2 * g * up), t2 = sqrt(2 * x1 / (g * dn));
    SimResult r;
    int rc = run(&sys_incline_block, p, y0, &tend, 1, NULL, 0, &r);
    const SimEvent *top = simtest_first_event(&r, 0), *back = simtest_first_event(&r, 2);
    CHECK("incline_block: run with a top and a return to the start", rc == 0 && top && back);
    if (!top || !back) {
        sim_result_free(&r);
        return;
    }
    /* 1e-12: event location on an exact (linear in t) v */
    CHECK_REL_SHOW("incline_block: up time t1 = v0/(g (sin + mu cos))", top->t, t1, 1e-12);
    CHECK_REL_SHOW("incline_block: stopping distance v0^2/(2 g (sin + mu cos))", top->y[0], x1,
                   1e-12);
    CHECK_REL_SHOW("incline_block: return time t1 + t2", back->t, t1 + t2, 1e-12);
    CHECK_REL_SHOW("incline_block: down time t2 = sqrt(2 x1/(g (sin - mu cos)))", back->t - top->t,
                   t2, 1e-11);
    /* the document's numbers: three decimals, 1.704 and 2.032 (exact 1.70473, 2.03069): its
     * rounding is up to 1.3e-3; the catalog's exact total 3.735424 has 7 digits */
    CHECK_NEAR("incline_block: document t1 = 1.704 v0/g", top->t * g / v0, 1.704, 1e-3);
    CHECK_NEAR("incline_block: document t2 = 2.032 v0/g", (back->t - top->t) * g / v0, 2.032,
               1.5e-3);
    CHECK_NEAR("incline_block: total 3.735424 v0/g", back->t * g / v0, 3.735424, 5e-7);
    CHECK_REL_SHOW("incline_block: return speed v0 sqrt((sin - mu cos)/(sin + mu cos))",
                   -back->y[1], v0 * sqrt(dn / up), 1e-12);
    CHECK("incline_block: slides back (mode -1 after the top)", back->y[3] == -1.0);
    /* energy lost = mu_k m g cos(theta) x path (2 x1 at the return), per unit mass */
    double d0[6], d1[6];
    sys_incline_block.derived(&sys_incline_block, p, 0, y0, d0);
    sys_incline_block.derived(&sys_incline_block, p, back->t, back->y, d1);
    double lost = d0[0] - d1[0];
    CHECK("incline_block: friction loses energy (nonzero)", lost > 0.1 * d0[0]);
    CHECK_REL_SHOW("incline_block: energy lost = mu_k g cos(theta) x 2 x1", lost,
                   mu * g * cos(th) * 2 * x1, 1e-11);
    CHECK_REL_SHOW("incline_block: E + W conserved", d1[2], d0[2], 1e-12);
    sim_result_free(&r);
}

/* tan(30 deg) = 0.577 <= mu_s = 0.6: the block stops at the top and stays there, at every
 * integrator (the motion is piecewise linear in v, so rk4 is exact too). */
static void test_block_sticks(void)
{
    const char *methods[2] = {"dp45", "rk4"};
    for (int k = 0; k < 2; k++) {
        double th = 30 * DEG, g = 9.8, v0 = 4.0, mu_k = 0.5;
        double p[4] = {g, th, mu_k, 0.6}, y0[4] = {0, v0, 0, 1}, times[3] = {0.5, 2.0, 5.0};
        double x1 = v0 * v0 / (2 * g * (sin(th) + mu_k * cos(th)));
        SimResult r;
        char name[128];
        int rc = run(&sys_incline_block, p, y0, times, 3, methods[k], 1e-2, &r);
        const SimEvent *top = simtest_first_event(&r, 0);
        snprintf(name, sizeof name, "incline_block %s: sticks at the top (one top, no return)",
                 methods[k]);
        CHECK(name, rc == 0 && r.n == 3 && top && simtest_count_events(&r, 0) == 1 &&
                        simtest_count_events(&r, 2) == 0);
        if (rc || r.n != 3 || !top) {
            sim_result_free(&r);
            continue;
        }
        /* 1e-12: the position is frozen at the located top */
        snprintf(name, sizeof name, "incline_block %s: rests at x1 = v0^2/(2g(sin+mu cos))",
                 methods[k]);
        CHECK_REL_SHOW(name, r.y[2 * 4 + 0], x1, 1e-12);
        snprintf(name, sizeof name, "incline_block %s: at rest at t = 5", methods[k]);
        CHECK(name, r.y[2 * 4 + 1] == 0.0 && r.y[2 * 4 + 3] == 0.0);
        sim_result_free(&r);
    }
    /* mu_s just below tan(theta): it slides back */
    double p[4] = {9.8, 30 * DEG, 0.5, 0.57}, y0[4] = {0, 4, 0, 1}, tend = 5;
    SimResult r;
    int rc = run(&sys_incline_block, p, y0, &tend, 1, NULL, 0, &r);
    CHECK("incline_block: mu_s = 0.57 < tan 30 deg slides back",
          rc == 0 && simtest_count_events(&r, 0) == 1 && simtest_count_events(&r, 2) == 1 &&
              r.y[3] == -1.0);
    sim_result_free(&r);
    char err[128];
    double bad[4] = {9.8, 0.5, 0.3, 0.2};
    CHECK("incline_block: mu_s < mu_k is refused",
          system_check_params(&sys_incline_block, bad, err, sizeof err) == -1);
}

/* Sliding down with mu_k > tan(theta) decelerates and stops: the "stop" event at
 * t = |v0| / (g (mu cos - sin)) after a distance v0^2 / (2 g (mu cos - sin)) (S-08). */
static void test_block_stops_downhill(void)
{
    double th = 20 * DEG, g = 9.8, mu = 0.6, v0 = -3.0;
    double p[4] = {g, th, mu, mu}, y0[4] = {0, v0, 0, -1}, tend = 3.0;
    double dec = g * (mu * cos(th) - sin(th));
    SimResult r;
    int rc = run(&sys_incline_block, p, y0, &tend, 1, NULL, 0, &r);
    const SimEvent *stop = simtest_first_event(&r, 1);
    CHECK("incline_block: sliding down with mu > tan(theta) stops", rc == 0 && stop);
    if (stop) {
        /* 1e-12: event location on a linear v(t) */
        CHECK_REL_SHOW("incline_block: stop time |v0| / (g (mu cos - sin))", stop->t, -v0 / dec,
                       1e-12);
        CHECK_REL_SHOW("incline_block: stop distance v0^2 / (2 g (mu cos - sin))", -stop->y[0],
                       v0 * v0 / (2 * dec), 1e-12);
        CHECK_REL_SHOW("incline_block: stays where it stopped", r.y[0], stop->y[0], 1e-15);
    }
    sim_result_free(&r);
}

/* ------------------------------------------------------------------ rolling_incline ---- */

/* Pure rolling from rest (mu = 1 >> mu_crit): x = g sin(theta) t^2 / (2 (1 + q)), i.e. 5/7,
 * 2/3 and 1/2 of g sin(theta) for sphere, cylinder and hoop; energy conserved; no slip. The
 * acceleration is constant, so the errors are rounding (1e-12). */
static void test_rolling(void)
{
    const double qs[3] = {0.4, 0.5, 1.0}, frac[3] = {5.0 / 7.0, 2.0 / 3.0, 0.5};
    const char *body[3] = {"sphere", "cylinder", "hoop"};
    for (int k = 0; k < 3; k++) {
        double th = 25 * DEG, g = 9.8, T = 2.0;
        double p[5] = {g, th, 1.0, qs[k], 0.1}, y0[5], d0[6], d1[6];
        sys_rolling_incline.init(&sys_rolling_incline, p, y0);
        SimResult r;
        char name[128];
        int rc = run(&sys_rolling_incline, p, y0, &T, 1, NULL, 0, &r);
        CHECK("rolling_incline: rolling run succeeds", rc == 0 && r.n == 1 && y0[4] == 0.0);
        if (rc || r.n != 1) {
            sim_result_free(&r);
            continue;
        }
        const double *y = r.y;
        snprintf(name, sizeof name, "rolling_incline %s: x'' = %.4g g sin(theta)", body[k],
                 frac[k]);
        CHECK_REL_SHOW(name, y[1] / T, frac[k] * g * sin(th), 1e-12);
        snprintf(name, sizeof name, "rolling_incline %s: x = x'' t^2/2", body[k]);
        CHECK_REL_SHOW(name, y[0], 0.5 * frac[k] * g * sin(th) * T * T, 1e-12);
        sys_rolling_incline.derived(&sys_rolling_incline, p, 0, y0, d0);
        sys_rolling_incline.derived(&sys_rolling_incline, p, T, y, d1);
        snprintf(name, sizeof name, "rolling_incline %s: no slip, energy conserved", body[k]);
        CHECK(name, fabs(d1[0]) < 1e-12 * y[1] && fabs(d1[1] - d0[1]) < 1e-12 * g * y[0]);
        snprintf(name, sizeof name, "rolling_incline %s: rolling friction g sin q/(1+q)", body[k]);
        CHECK_REL_SHOW(name, d1[2], g * sin(th) - frac[k] * g * sin(th), 1e-12);
        sim_result_free(&r);
    }
    double p[5] = {9.8, 25 * DEG, 1.0, 0.4, 0.1}, d[6], y[5] = {0};
    sys_rolling_incline.derived(&sys_rolling_incline, p, 0, y, d);
    CHECK_REL_SHOW("rolling_incline: sphere mu_crit = (2/7) tan(theta)", d[3],
                   2.0 / 7.0 * tan(p[1]), 1e-15);
    p[3] = 0.5;
    sys_rolling_incline.derived(&sys_rolling_incline, p, 0, y, d);
    CHECK_REL_SHOW("rolling_incline: cylinder mu_crit = tan(theta)/3", d[3], tan(p[1]) / 3.0,
                   1e-15);
}

/* mu below mu_crit: slipping from rest, x'' = g (sin - mu cos), omega' = mu g cos/(q a), and
 * the slip grows; just above mu_crit the body rolls. Constant accelerations: rounding only. */
static void test_slipping(void)
{
    double th = 30 * DEG, g = 9.8, q = 0.4, a = 0.2, T = 1.5;
    double muc = tan(th) / (1 + 1 / q), mu = 0.5 * muc;
    double p[5] = {g, th, mu, q, a}, y0[5], d[6];
    sys_rolling_incline.init(&sys_rolling_incline, p, y0);
    SimResult r;
    int rc = run(&sys_rolling_incline, p, y0, &T, 1, NULL, 0, &r);
    CHECK("rolling_incline: mu = mu_crit/2 slips from rest, no grip",
          rc == 0 && y0[4] == 1.0 && r.n_events == 0 && r.n == 1);
    if (r.n == 1) {
        CHECK_REL_SHOW("rolling_incline: slipping x'' = g (sin - mu cos)", r.y[1] / T,
                       g * (sin(th) - mu * cos(th)), 1e-12);
        CHECK_REL_SHOW("rolling_incline: slipping omega' = mu g cos / (q a)", r.y[3] / T,
                       mu * g * cos(th) / (q * a), 1e-12);
        sys_rolling_incline.derived(&sys_rolling_incline, p, T, r.y, d);
        CHECK_REL_SHOW("rolling_incline: slip u = g (sin - mu cos (1 + 1/q)) t", d[0],
                       g * (sin(th) - mu * cos(th) * (1 + 1 / q)) * T, 1e-12);
    }
    sim_result_free(&r);
    p[2] = muc * (1 + 1e-9);
    sys_rolling_incline.init(&sys_rolling_incline, p, y0);
    double m_lo = y0[4];
    p[2] = muc * (1 - 1e-9);
    sys_rolling_incline.init(&sys_rolling_incline, p, y0);
    CHECK("rolling_incline: rolls just above mu_crit, slips just below",
          m_lo == 0.0 && y0[4] == 1.0);
}

/* A sphere launched sliding without spin (v0, omega = 0) on a level floor: the slip decays at
 * mu g (1 + 1/q), the grip comes at t* = v0 / (mu g (1 + 1/q)), then it rolls at v0/(1 + q) =
 * 5 v0/7 (D). On a 10 deg slope with mu > mu_crit the grip is at u0 / (mu g cos (1+1/q) - g sin)
 * and the rolling acceleration 5/7 g sin(theta) follows. Event location: 1e-12. */
static void test_grip(void)
{
    double g = 9.8, q = 0.4, a = 0.11, v0 = 5.0, mu = 0.2, T = 3.0;
    double p[5] = {g, 0.0, mu, q, a}, y0[5] = {0, v0, 0, 0, 1};
    SimResult r;
    int rc = run(&sys_rolling_incline, p, y0, &T, 1, NULL, 0, &r);
    const SimEvent *gr = simtest_first_event(&r, 0);
    CHECK("rolling_incline: sliding sphere grips once", rc == 0 && gr && r.n_events == 1);
    if (gr) {
        CHECK_REL_SHOW("rolling_incline: grip at v0 / (mu g (1 + 1/q))", gr->t,
                       v0 / (mu * g * (1 + 1 / q)), 1e-12);
        CHECK_REL_SHOW("rolling_incline: then rolls at 5 v0 / 7", r.y[1], v0 / (1 + q), 1e-12);
        CHECK("rolling_incline: rolling after the grip", r.y[4] == 0.0);
    }
    sim_result_free(&r);
    double th = 10 * DEG, p2[5] = {g, th, 0.4, q, a}, y2[5] = {0, v0, 0, 0, 1};
    double decay = g * (0.4 * cos(th) * (1 + 1 / q) - sin(th)), ts = v0 / decay;
    rc = run(&sys_rolling_incline, p2, y2, &T, 1, NULL, 0, &r);
    gr = simtest_first_event(&r, 0);
    CHECK("rolling_incline: on a slope the slip decays and grips", rc == 0 && gr);
    if (gr) {
        CHECK_REL_SHOW("rolling_incline: slope grip time u0 / (mu g cos (1+1/q) - g sin)", gr->t,
                       ts, 1e-12);
        double vs = v0 + g * (sin(th) - 0.4 * cos(th)) * ts;
        CHECK_REL_SHOW("rolling_incline: then accelerates at 5/7 g sin(theta)", r.y[1],
                       vs + 5.0 / 7.0 * g * sin(th) * (T - ts), 1e-12);
    }
    sim_result_free(&r);
}

/* ---------------------------------------------------------------------------- wedge ---- */

/* From rest at the top to the terminal "bottom" event. Constant accelerations, so dp45 and
 * yoshida4 are exact up to rounding; the event is located to ~1e-12. N is checked against the
 * wedge's own equation M X'' = N sin(theta), not against the derived formula alone. */
static void test_wedge(const char *method, double dt)
{
    double g = 9.8, th = 35 * DEG, m = 2.0, M = 5.0, h = 1.2, tend = 10;
    double p[5] = {g, th, m, M, h}, y0[4], d0[7], d1[7];
    double den = M + m * sin(th) * sin(th);
    double Xdd = m * g * sin(th) * cos(th) / den, sdd = (M + m) * g * sin(th) / den;
    double L = h / sin(th), tb = sqrt(2 * L / sdd);
    char name[128];
    sys_wedge.init(&sys_wedge, p, y0);
    SimResult r;
    int rc = run(&sys_wedge, p, y0, &tend, 1, method, dt, &r);
    const SimEvent *b = simtest_first_event(&r, 0);
    snprintf(name, sizeof name, "wedge %s: reaches the bottom and stops", method);
    CHECK(name, rc == 0 && b && r.stopped && r.n == 0);
    if (!b) {
        sim_result_free(&r);
        return;
    }
    const double *y = b->y;
    snprintf(name, sizeof name, "wedge %s: bottom at sqrt(2 L / s'')", method);
    CHECK_REL_SHOW(name, b->t, tb, 1e-12);
    snprintf(name, sizeof name, "wedge %s: X'' = m g sin cos / (M + m sin^2)", method);
    CHECK_REL_SHOW(name, y[2] / b->t, Xdd, 1e-12);
    snprintf(name, sizeof name, "wedge %s: s'' = (M + m) g sin / (M + m sin^2)", method);
    CHECK_REL_SHOW(name, y[3] / b->t, sdd, 1e-12);
    sys_wedge.derived(&sys_wedge, p, 0, y0, d0);
    sys_wedge.derived(&sys_wedge, p, b->t, y, d1);
    snprintf(name, sizeof name, "wedge %s: N = M m g cos / (M + m sin^2) = M X''/sin", method);
    CHECK(name, fabs(d1[0] - M * m * g * cos(th) / den) <= 1e-12 * d1[0] &&
                    fabs(d1[0] - M * (y[2] / b->t) / sin(th)) <= 1e-12 * d1[0]);
    /* momentum and CM: the terms are O(m v) ~ 10, rounding 1e-14 relative */
    double scale = m * y[3];
    snprintf(name, sizeof name, "wedge %s: horizontal momentum stays 0", method);
    CHECK(name, fabs(d1[1]) <= 1e-12 * scale && scale > 1);
    snprintf(name, sizeof name, "wedge %s: CM x fixed while the wedge recoils", method);
    CHECK(name, fabs(d1[2] - d0[2]) <= 1e-12 * L && y[0] > 0.05 * L);
    snprintf(name, sizeof name, "wedge %s: energy conserved", method);
    CHECK(name, fabs(d1[6] - d0[6]) <= 1e-12 * m * g * h);
    /* (D) the lab path is a straight line of slope (1 + m/M) tan(theta), steeper than the face */
    double slope = (h - d1[4]) / (d1[3] - d0[3]);
    snprintf(name, sizeof name, "wedge %s: lab path slope (1 + m/M) tan(theta)", method);
    CHECK_REL_SHOW(name, slope, (1 + m / M) * tan(th), 1e-12);
    sim_result_free(&r);
}

/* ---------------------------------------------------------------------- leaking_box ---- */

/* Model 1 is a solid block, v = g sin(theta) t; model 2 gains speed faster:
 * m v = g sin(theta) (m0 t - c t^2/2), so v = g sin (m0 t - c t^2/2)/(m0 - c t), and with
 * tau = m0 - c t, x = g sin / (2 c^2) (m0^2 ln(m0/tau) - (m0^2 - tau^2)/2) (D). Model 1 is
 * exact up to rounding; model 2's 1e-9 is the default rtol 1e-10 accumulated over the run. */
static void test_leaking(void)
{
    double g = 9.8, th = 30 * DEG, m0 = 10, mb = 2, c = 2, te = (m0 - mb) / c;
    double times[4] = {1.0, 2.0, 3.5, 10.0}, gs = g * sin(th);
    double v1[4] = {0}, v2[4] = {0};
    for (int model = 1; model <= 2; model++) {
        double p[6] = {g, th, m0, mb, c, model}, y0[3];
        char name[128];
        sys_leaking_box.init(&sys_leaking_box, p, y0);
        SimResult r;
        int rc = run(&sys_leaking_box, p, y0, times, 4, NULL, 0, &r);
        const SimEvent *e = simtest_first_event(&r, 0);
        snprintf(name, sizeof name, "leaking_box model %d: empties, stops before t = 10", model);
        CHECK(name, rc == 0 && e && r.stopped && r.n == 3);
        if (!e || r.n != 3) {
            sim_result_free(&r);
            continue;
        }
        snprintf(name, sizeof name, "leaking_box model %d: empty at (m0 - m_box)/c", model);
        CHECK_REL_SHOW(name, e->t, te, 1e-12);
        double ev = 0, ex = 0;
        for (int i = 0; i < 4; i++) {
            double t = i < 3 ? times[i] : e->t, tau = m0 - c * t;
            const double *y = i < 3 ? r.y + 3 * i : e->y;
            double v = model == 1 ? gs * t : gs * (m0 * t - 0.5 * c * t * t) / tau;
            double x = model == 1 ? 0.5 * gs * t * t
                                  : gs / (2 * c * c) *
                                        (m0 * m0 * log(m0 / tau) - 0.5 * (m0 * m0 - tau * tau));
            ev = fmax(ev, fabs(y[1] - v) / v);
            ex = fmax(ex, fabs(y[0] - x) / x);
            (model == 1 ? v1 : v2)[i] = y[1];
        }
        printf("      model %d: worst relative error v %.3g, x %.3g\n", model, ev, ex);
        snprintf(name, sizeof name, "leaking_box model %d: v(t) closed form", model);
        CHECK(name, ev <= (model == 1 ? 1e-12 : 1e-9));
        snprintf(name, sizeof name, "leaking_box model %d: x(t) closed form", model);
        CHECK(name, ex <= (model == 1 ? 1e-12 : 1e-9));
        sim_result_free(&r);
    }
    /* at emptying, model 2 is faster than the solid block by the factor (m0 - c t/2)/m_box */
    CHECK("leaking_box: sand left at rest speeds the box up (v2 > 1.5 v1)", v2[3] > 1.5 * v1[3]);
    CHECK_REL_SHOW("leaking_box: v2/v1 = (m0 - c t/2)/(m0 - c t) at emptying", v2[3] / v1[3],
                   (m0 - 0.5 * c * te) / mb, 1e-9);
    char err[128];
    double bad[6] = {g, th, 2, 3, c, 1}, bad2[6] = {g, th, m0, mb, c, 1.5};
    CHECK("leaking_box: m0 <= m_box and model 1.5 are refused",
          system_check_params(&sys_leaking_box, bad, err, sizeof err) == -1 &&
              system_check_params(&sys_leaking_box, bad2, err, sizeof err) == -1);
}

int main(void)
{
    const SystemClass *mine[4] = {&sys_incline_block, &sys_rolling_incline, &sys_wedge,
                                  &sys_leaking_box};
    for (int i = 0; i < 4; i++)
        check_table(mine[i]);
    test_block_slides_back();
    test_block_sticks();
    test_block_stops_downhill();
    test_rolling();
    test_slipping();
    test_grip();
    test_wedge("dp45", 0);
    test_wedge("yoshida4", 1e-2);
    test_leaking();
    return check_exit();
}
