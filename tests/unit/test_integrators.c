/* test_integrators.c - integrators and the run driver on problems with exact solutions:
 * convergence orders, dense output, exact sample times, event location, and the error paths
 * (NaN, max_steps, step underflow, bad method or parameters). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "core/errcode.h"
#include "sim/integrator.h"
#include "sim/sim.h"

static const double PI = 3.14159265358979323846;

/* ------------------------------------------------------------- test systems (oracles) ---- */

/* Harmonic oscillator x'' = -x: from (1, 0), x = cos t and v = -sin t. */
static void osc_accel(const SystemClass *sys, const double *p, double t, const double *q, double *a)
{
    (void)sys;
    (void)p, (void)t;
    a[0] = -q[0];
}
static void osc_rhs(const SystemClass *sys, const double *p, double t, const double *y, double *f)
{
    (void)sys;
    f[0] = y[1];
    osc_accel(sys, p, t, y, f + 1);
}
static void osc_events(const SystemClass *sys, const double *p, double t, const double *y,
                       double *g)
{
    (void)sys;
    (void)p, (void)t;
    g[0] = y[0]; /* "down": x falls through 0 */
    g[1] = y[0]; /* "any": x crosses 0 either way */
}
static const SysVar osc_state[] = {{"x", "m", "position"}, {"v", "m/s", "velocity"}};
static const SysEvent osc_ev[] = {{"down", -1, 0}, {"any", 0, 0}};
static const SysEvent osc_ev_terminal[] = {{"down", -1, 1}, {"any", 0, 0}};
static const SystemClass osc = {
    .name = "osc",
    .doc = "x'' = -x",
    .catalog_id = "test",
    .n_state = 2,
    .state = osc_state,
    .n_event = 2,
    .event_defs = osc_ev,
    .rhs = osc_rhs,
    .accel = osc_accel,
    .events = osc_events,
    .view_x = -1,
    .view_y = -1,
    .phase_q = 0,
    .phase_p = 1,
};

/* y' = sqrt(1 - t): the derivative is NaN after t = 1. */
static void sqrt_rhs(const SystemClass *sys, const double *p, double t, const double *y, double *f)
{
    (void)sys;
    (void)p, (void)y;
    f[0] = sqrt(1.0 - t);
}
static const SysVar sqrt_state[] = {{"y", "1", "value"}};
static const SystemClass sqrtsys = {
    .name = "sqrtsys",
    .doc = "y' = sqrt(1 - t)",
    .n_state = 1,
    .state = sqrt_state,
    .rhs = sqrt_rhs,
    .view_x = -1,
    .view_y = -1,
    .phase_q = -1,
    .phase_p = -1,
};

/* y' = y^2 from y(0) = 1: y = 1 / (1 - t) blows up at t = 1. */
static void blow_rhs(const SystemClass *sys, const double *p, double t, const double *y, double *f)
{
    (void)sys;
    (void)p, (void)t;
    f[0] = y[0] * y[0];
}
static const SystemClass blowsys = {
    .name = "blowup",
    .doc = "y' = y^2",
    .n_state = 1,
    .state = sqrt_state,
    .rhs = blow_rhs,
    .view_x = -1,
    .view_y = -1,
    .phase_q = -1,
    .phase_p = -1,
};

/* ------------------------------------------------------------------------- helpers ---- */

/* Least-squares slope of log(err) against log(h). */
static double fit_slope(int m, const double *h, const double *err)
{
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (int i = 0; i < m; i++) {
        double x = log(h[i]), y = log(err[i]);
        sx += x, sy += y, sxx += x * x, sxy += x * y;
    }
    return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}

/* Error at t = T of N fixed steps of `ic` (calling its step slot directly) on the oscillator. */
static double fixed_error(const IntegratorClass *ic, double T, int N)
{
    IntegratorProblem pb = {.sys = &osc, .p = NULL, .rtol = 1e-10, .atol = 1e-12};
    double y[2] = {1, 0}, f[2], y1[2], f1[2], work[16];
    double h = T / N;
    osc_rhs(&osc, NULL, 0, y, f);
    for (int k = 0; k < N; k++) {
        ic->step(&pb, k * h, h, y, f, y1, f1, work);
        memcpy(y, y1, sizeof y), memcpy(f, f1, sizeof f);
    }
    return hypot(y[0] - cos(T), y[1] + sin(T));
}

/* Measured global order of `ic` over step sizes T/N0, T/(2 N0), ... (m of them). */
static double measured_order(const IntegratorClass *ic, double T, int N0, int m)
{
    double h[8], e[8];
    for (int i = 0; i < m; i++) {
        int N = N0 << i;
        h[i] = T / N;
        e[i] = fixed_error(ic, T, N);
    }
    return fit_slope(m, h, e);
}

/* Dense-output error at the middle of one step of size h from (1, 0). */
static double dense_mid_error(const IntegratorClass *ic, double h)
{
    IntegratorProblem pb = {.sys = &osc, .p = NULL, .rtol = 1e-10, .atol = 1e-12};
    double y0[2] = {1, 0}, f0[2], y1[2], f1[2], work[16], ym[2];
    osc_rhs(&osc, NULL, 0, y0, f0);
    ic->step(&pb, 0, h, y0, f0, y1, f1, work);
    ic->dense(&pb, h, 0.5, y0, f0, y1, f1, work, ym);
    return hypot(ym[0] - cos(0.5 * h), ym[1] + sin(0.5 * h));
}

/* ---------------------------------------------------------------------------- tests ---- */

static void test_table(void)
{
    CHECK("find rk4", integrator_find("rk4") == &integrator_rk4);
    CHECK("find dp45", integrator_find("dp45") == &integrator_dp45);
    CHECK("find leapfrog", integrator_find("leapfrog") == &integrator_leapfrog);
    CHECK("find yoshida4", integrator_find("yoshida4") == &integrator_yoshida4);
    CHECK("NULL and empty select dp45",
          integrator_find(NULL) == &integrator_dp45 && integrator_find("") == &integrator_dp45);
    CHECK("unknown name gives NULL", integrator_find("euler") == NULL);
    CHECK("only dp45 is adaptive", integrator_dp45.adaptive && !integrator_rk4.adaptive &&
                                       !integrator_leapfrog.adaptive &&
                                       !integrator_yoshida4.adaptive);
    CHECK("symplectic methods need accel", integrator_leapfrog.needs_accel &&
                                               integrator_yoshida4.needs_accel &&
                                               !integrator_rk4.needs_accel);
}

/* Slopes of log error vs log h; +-0.3 is the brief's band around the theoretical order, and the
 * step ranges keep every error far above rounding (>= 1e-12) and inside the asymptotic range. */
static void test_orders(void)
{
    double o;
    o = measured_order(&integrator_rk4, 10.0, 50, 4);
    printf("      rk4 order %.3f\n", o);
    CHECK_NEAR("rk4 converges with order 4", o, 4.0, 0.3);
    o = measured_order(&integrator_dp45, 10.0, 20, 4);
    printf("      dp45 order %.3f\n", o);
    CHECK_NEAR("dp45 (fixed steps) converges with order 5", o, 5.0, 0.3);
    o = measured_order(&integrator_leapfrog, 10.0, 100, 4);
    printf("      leapfrog order %.3f\n", o);
    CHECK_NEAR("leapfrog converges with order 2", o, 2.0, 0.3);
    o = measured_order(&integrator_yoshida4, 10.0, 50, 4);
    printf("      yoshida4 order %.3f\n", o);
    CHECK_NEAR("yoshida4 converges with order 4", o, 4.0, 0.3);
}

/* The local error of a continuous extension of order p is O(h^(p+1)): 5 for dp45's 4th-order
 * extension, 4 for the cubic Hermite of the fixed-step methods. Wrong dense coefficients would
 * drop the slope to 1-3. */
static void test_dense_orders(void)
{
    double h[4], e[4], e2[4];
    for (int i = 0; i < 4; i++) {
        h[i] = 0.4 / (1 << i);
        e[i] = dense_mid_error(&integrator_dp45, h[i]);
        e2[i] = dense_mid_error(&integrator_rk4, h[i]);
    }
    double o = fit_slope(4, h, e), o2 = fit_slope(4, h, e2);
    printf("      dp45 dense local order %.3f, hermite %.3f\n", o, o2);
    CHECK_NEAR("dp45 dense output has local error O(h^5)", o, 5.0, 0.3);
    CHECK_NEAR("hermite dense output has local error O(h^4)", o2, 4.0, 0.3);
}

/* Irregular sample times come back bit for bit, with accurate states, and asking for 2000
 * samples takes exactly as many steps as asking for one. */
static void test_samples(void)
{
    enum { NS = 2000 };
    static double times[NS];
    for (int i = 0; i < NS; i++)
        times[i] = 0.01 * i + 0.003 * sin(i) + 0.004;
    double y0[2] = {1, 0};
    const char *methods[] = {"dp45", "rk4", "yoshida4"};
    for (int m = 0; m < 3; m++) {
        SimOptions opt = {.method = methods[m], .dt = m ? 0.01 : 0.0};
        SimResult r, r1;
        char err[256] = "", name[96];
        int rc = sim_run(&osc, NULL, 0.0, y0, times, NS, &opt, &r, err, sizeof err);
        int rc1 = sim_run(&osc, NULL, 0.0, y0, times + NS - 1, 1, &opt, &r1, err, sizeof err);
        int same = rc == 0 && r.n == NS && memcmp(r.t, times, sizeof times) == 0;
        double emax = 0;
        for (int i = 0; rc == 0 && i < r.n; i++)
            emax = fmax(emax, fabs(r.y[2 * i] - cos(times[i])));
        snprintf(name, sizeof name, "%s: sample times equal the requested times", methods[m]);
        CHECK(name, same);
        snprintf(name, sizeof name, "%s: sampling does not change the step count (%ld)", methods[m],
                 r.n_steps);
        CHECK(name, rc1 == 0 && r1.n_steps == r.n_steps && r.n_steps > 100);
        /* dp45 at rtol 1e-10 over ~3 periods: the global error stays within 1e2 rtol; rk4 and
         * yoshida4 at h = 0.01: global error ~ T h^4 = 2e-7 times a constant below 1. */
        snprintf(name, sizeof name, "%s: samples match cos t (max err %.2g)", methods[m], emax);
        CHECK(name, rc == 0 && emax < (m ? 2e-8 : 1e-8) && emax > 0.0);
        snprintf(name, sizeof name, "%s: last sample equals the 1-sample run", methods[m]);
        CHECK(name, rc == 0 && rc1 == 0 && r1.y[0] == r.y[2 * (NS - 1)]);
        sim_result_free(&r);
        sim_result_free(&r1);
    }
}

/* Zero crossings of x = cos t at (k + 1/2) pi, located along the dense output. The brief's
 * target is 1e-9 relative at default tolerances; rk4 (h = 0.01) is limited by its own global
 * error, ~1e-9 absolute here, hence 1e-8. */
static void test_events(void)
{
    double y0[2] = {1, 0}, tend = 20.0;
    const char *methods[] = {"dp45", "rk4"};
    for (int m = 0; m < 2; m++) {
        SimOptions opt = {.method = methods[m], .dt = m ? 0.01 : 0.0};
        SimResult r;
        char err[256], name[96];
        int rc = sim_run(&osc, NULL, 0.0, y0, &tend, 1, &opt, &r, err, sizeof err);
        int n_down = 0, n_any = 0, order_ok = 1;
        double worst = 0;
        for (int i = 0; rc == 0 && i < r.n_events; i++) {
            const SimEvent *ev = &r.events[i];
            int k = ev->which == 0 ? 4 * n_down++ + 1 : 2 * n_any++ + 1; /* in units of pi/2 */
            worst = fmax(worst, fabs(ev->t - k * PI / 2) / (k * PI / 2));
            if (i && ev->t < r.events[i - 1].t)
                order_ok = 0;
        }
        snprintf(name, sizeof name, "%s: 3 falling and 6 total crossings of x in [0, 20]",
                 methods[m]);
        CHECK(name, rc == 0 && n_down == 3 && n_any == 6 && r.n_events == 9 && order_ok);
        snprintf(name, sizeof name, "%s: event times match (k+1/2) pi (worst rel %.2g)", methods[m],
                 worst);
        CHECK(name, rc == 0 && worst <= (m ? 1e-8 : 1e-9));
        sim_result_free(&r);
    }
}

/* x = sin t from (0, 1): g(t0) = 0, so the first crossing is at pi, also when t0 != 0 and when
 * g(t0) is off zero by rounding (-1e-18). */
static void test_event_at_t0(void)
{
    double starts[3][3] = {{0.0, 0.0, 1.0}, {5.0, 0.0, 1.0}, {0.0, -1e-18, 1.0}};
    for (int s = 0; s < 3; s++) {
        double t0 = starts[s][0], tend = t0 + 10.0;
        SimResult r;
        char err[256], name[96];
        int rc = sim_run(&osc, NULL, t0, starts[s] + 1, &tend, 1, NULL, &r, err, sizeof err);
        snprintf(name, sizeof name, "event at t0 = %g (x0 = %g) is not reported", t0, starts[s][1]);
        int n_any = 0;
        double first_any = -1;
        for (int i = 0; rc == 0 && i < r.n_events; i++) {
            if (r.events[i].which == 1 && n_any++ == 0)
                first_any = r.events[i].t;
        }
        /* Crossings of "any" at t0 + pi, 2 pi, 3 pi; 1e-9: the dp45 default tolerance. */
        CHECK(name, rc == 0 && n_any == 3 && fabs(first_any - t0 - PI) < 1e-9);
        sim_result_free(&r);
    }
}

/* A terminal event stops the run with the exact stop state in the last event. */
static void test_terminal(void)
{
    SystemClass term = osc;
    term.event_defs = osc_ev_terminal;
    double times[4] = {0.5, 1.0, 1.5, 2.0}, y0[2] = {1, 0};
    SimResult r;
    char err[256];
    int rc = sim_run(&term, NULL, 0.0, y0, times, 4, NULL, &r, err, sizeof err);
    const SimEvent *ev = rc == 0 && r.n_events ? &r.events[r.n_events - 1] : NULL;
    CHECK("terminal event stops the run (3 of 4 samples, stopped = 1)",
          rc == 0 && r.stopped == 1 && r.n == 3);
    /* Errors at the dp45 default tolerance 1e-10 with margin. */
    CHECK("stop event at pi/2 with state (0, -1)",
          ev && ev->which == 0 && fabs(ev->t - PI / 2) < 1e-9 && fabs(ev->y[0]) < 1e-9 &&
              fabs(ev->y[1] + 1) < 1e-9);
    sim_result_free(&r);
}

static void test_errors(void)
{
    char err[256] = "";
    double y0[1] = {0}, tend = 2.0, y2[2] = {1, 0};
    SimResult r;

    /* rk4 from 0 with h = 0.25: the step from 1.0 to 1.25 evaluates sqrt(1 - 1.125). */
    SimOptions rk = {.method = "rk4", .dt = 0.25};
    int rc = sim_run(&sqrtsys, NULL, 0.0, y0, &tend, 1, &rk, &r, err, sizeof err);
    printf("      %s\n", err);
    CHECK("NaN state stops with ERRCODE_NONFINITE", rc == ERRCODE_NONFINITE);
    CHECK("NaN message names system, variable and time",
          strcmp(err, "sqrtsys: state y became NaN at t = 1.25") == 0);
    sim_result_free(&r);

    rc = sim_run(&sqrtsys, NULL, 0.0, y0, &tend, 1, NULL, &r, err, sizeof err);
    printf("      %s\n", err);
    /* dp45 rejects non-finite trials and shrinks the step until it cannot pass t = 1: the
     * error then names the variable that becomes NaN there */
    CHECK("dp45 NaN message names system and variable, t >= 1",
          rc == ERRCODE_NONFINITE && strncmp(err, "sqrtsys: state y became NaN at t = ", 35) == 0 &&
              atof(err + 35) >= 1.0 && atof(err + 35) <= 2.0);
    sim_result_free(&r);

    rc = sim_run(&blowsys, NULL, 0.0, y2, &tend, 1, NULL, &r, err, sizeof err);
    printf("      %s\n", err);
    CHECK("y' = y^2 runs into step size underflow near t = 1",
          rc == ERRCODE_STEP && strstr(err, "blowup: step size underflow") &&
              fabs(atof(strstr(err, "t = ") + 4) - 1.0) < 1e-6);
    sim_result_free(&r);

    SimOptions few = {.max_steps = 10};
    tend = 100.0;
    rc = sim_run(&osc, NULL, 0.0, y2, &tend, 1, &few, &r, err, sizeof err);
    CHECK("max_steps is enforced", rc == ERRCODE_MAXSTEPS && strstr(err, "max_steps = 10"));
    sim_result_free(&r);

    SimOptions bad = {.method = "euler"};
    rc = sim_run(&osc, NULL, 0.0, y2, &tend, 1, &bad, &r, err, sizeof err);
    CHECK("unknown method is refused", rc == ERRCODE_METHOD && strstr(err, "euler"));
    SimOptions lf = {.method = "leapfrog", .dt = 0.1};
    rc = sim_run(&sqrtsys, NULL, 0.0, y0, &tend, 1, &lf, &r, err, sizeof err);
    CHECK("leapfrog on a system without accel is refused", rc == ERRCODE_METHOD);

    double times[2] = {1.0, 0.5};
    rc = sim_run(&osc, NULL, 0.0, y2, times, 2, NULL, &r, err, sizeof err);
    CHECK("unsorted sample times are refused", rc == -EINVAL);
    rc = sim_run(&osc, NULL, 2.0, y2, times, 1, NULL, &r, err, sizeof err);
    CHECK("sample times before t0 are refused", rc == -EINVAL);
    CHECK("errcode_strerror names codes",
          strcmp(errcode_strerror(ERRCODE_NONFINITE), "state became NaN or infinite") == 0 &&
              strcmp(errcode_strerror(0), "success") == 0);
    /* the run driver's codes are outside errno's range: SIM_ENOMEM was once -2 = -ENOENT */
    CHECK("errcode: errno codes keep the C library's text",
          strcmp(errcode_strerror(-ENOMEM), strerror(ENOMEM)) == 0 &&
              strcmp(errcode_strerror(-ENOENT), strerror(ENOENT)) == 0);
    CHECK("errcode: project codes lie past errno's range and are named",
          ERRCODE_METHOD < -4095 && ERRCODE_DRIFT < -4095 &&
              strcmp(errcode_strerror(ERRCODE_DRIFT), "a conserved quantity drifted") == 0 &&
              strcmp(errcode_strerror(ERRCODE_METHOD - 100), "unknown error") == 0 &&
              strcmp(errcode_strerror(1), "unknown error") == 0);
    sim_result_free(&r);
    CHECK("sim_result_free zeroes", r.n == 0 && r.t == NULL && r.events == NULL);
}

/* The controller accepts at err <= 1, rejects above, and limits growth after a rejection. */
static void test_controller(void)
{
    IntegratorControl c = {0};
    int acc;
    double h = integrator_control(&c, 4, 1.0, 2.0, &acc);
    CHECK("err 2 rejects and shrinks", !acc && h < 1.0 && h >= 0.2);
    h = integrator_control(&c, 4, 1.0, 1e-8, &acc);
    CHECK("after a rejection the step does not grow", acc && h <= 1.0);
    h = integrator_control(&c, 4, 1.0, 1e-8, &acc);
    CHECK("small error grows the step, at most 10x", acc && h > 1.0 && h <= 10.0);
    h = integrator_control(&c, 4, 1.0, NAN, &acc);
    CHECK("NaN error rejects with factor 0.2", !acc && h == 0.2);
}

int main(void)
{
    test_table();
    test_orders();
    test_dense_orders();
    test_samples();
    test_events();
    test_event_at_t0();
    test_terminal();
    test_errors();
    test_controller();
    return check_exit();
}
