/* test_events.c - event actions: a state that jumps at an event (a bouncing ball with a
 * coefficient of restitution) restarts the integration exactly at the event, with every
 * integrator; the bounce times follow the closed form. */
#include "check.h"
#include "sim/sim.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* A ball dropped from height h (p[1]) under gravity g (p[0]), restitution e (p[2]). */
static void ball_rhs(const SystemClass *sys, const double *p, double t, const double *y, double *dy)
{
    (void)sys;
    (void)t;
    dy[0] = y[1];
    dy[1] = -p[0];
}

static void ball_accel(const SystemClass *sys, const double *p, double t, const double *q,
                       double *a)
{
    (void)sys;
    (void)t, (void)q;
    a[0] = -p[0];
}

static void ball_events(const SystemClass *sys, const double *p, double t, const double *y,
                        double *g)
{
    (void)sys;
    (void)p, (void)t;
    g[0] = y[0];
}

static int ball_apply(const SystemClass *sys, const double *p, double t, double *y, int which)
{
    (void)sys;
    (void)t, (void)which;
    y[0] = 0;
    y[1] = -p[2] * y[1];
    return 1;
}

static const SysParam ball_params[] = {
    {"g", "m/s^2", 9.8, 0, 100, "gravity"},
    {"h", "m", 1, 0, 100, "drop height"},
    {"e", "1", 0.8, 0, 1, "restitution"},
};
static const SysVar ball_state[] = {{"y", "m", "height"}, {"v", "m/s", "velocity"}};
static const SysEvent ball_event_defs[] = {{"bounce", -1, 0}};

static const SystemClass ball = {
    .name = "ball",
    .doc = "bouncing ball",
    .catalog_id = "test",
    .n_param = 3,
    .params = ball_params,
    .n_state = 2,
    .state = ball_state,
    .n_event = 1,
    .event_defs = ball_event_defs,
    .rhs = ball_rhs,
    .accel = ball_accel,
    .events = ball_events,
    .apply = ball_apply,
    .view_x = -1,
    .view_y = 0,
    .phase_q = 0,
    .phase_p = 1,
};

/* Bounce k (0-based) happens at t1 (1 + 2 e (1 - e^k) / (1 - e)), t1 = sqrt(2h/g). */
static double bounce_time(const double *p, int k)
{
    double t1 = sqrt(2 * p[1] / p[0]), e = p[2];
    return t1 * (1 + 2 * e * (1 - pow(e, k)) / (1 - e));
}

static void run_method(const char *method, double dt, double tol)
{
    double p[3] = {9.8, 1, 0.8}, y0[2] = {1, 0}, times[200];
    for (int i = 0; i < 200; i++)
        times[i] = 0.02 * i;
    SimOptions o = {.method = method, .dt = dt};
    SimResult r;
    char err[256], name[128];
    int rc = sim_run(&ball, p, 0, y0, times, 200, &o, &r, err, sizeof err);
    snprintf(name, sizeof name, "%s: bouncing ball runs", method);
    CHECK(name, rc == 0);
    snprintf(name, sizeof name, "%s: at least 6 bounces in 4 s", method);
    CHECK(name, r.n_events >= 6);
    /* the flight between bounces is an exact parabola, so every integrator of order >= 2 is
     * exact up to rounding; tol covers the root finder (1e-12) and the Hermite samples */
    double worst = 0;
    for (int k = 0; k < r.n_events && k < 6; k++)
        worst = fmax(worst, fabs(r.events[k].t - bounce_time(p, k)));
    snprintf(name, sizeof name, "%s: bounce times match t1 (1 + 2e(1 - e^k)/(1 - e))", method);
    CHECK_NEAR(name, worst, 0, tol);
    /* after a bounce the ball rises: no sample below the floor */
    double lowest = 0;
    for (int i = 0; i < r.n; i++)
        lowest = fmin(lowest, r.y[2 * i]);
    snprintf(name, sizeof name, "%s: never below the floor", method);
    CHECK_NEAR(name, lowest, 0, 1e-9);
    /* the rebound speed after bounce k is e^(k+1) sqrt(2 g h) */
    double v_after = -p[2] * r.events[2].y[1];
    snprintf(name, sizeof name, "%s: rebound speed after the third bounce", method);
    CHECK_REL(name, v_after, pow(p[2], 3) * sqrt(2 * p[0] * p[1]), 1e-9);
    sim_result_free(&r);
}

int main(void)
{
    run_method("dp45", 0, 1e-9);
    run_method("rk4", 1e-3, 1e-9);
    run_method("yoshida4", 1e-3, 1e-9);
    return check_exit();
}
