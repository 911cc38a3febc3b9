/* bench_lagrange.c - right-hand-side evaluations per second of the pendulum derived from its
 * Lagrangian against the hand-written core (the aim: within 3x). */
#include "sim/lagsys.h"

#include <math.h>
#include <stdio.h>
#include <time.h>

extern const SystemClass sys_pendulum;

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Calls per second of s->rhs over n evaluations at varying states. */
static double rate(const SystemClass *s, const double *p, long n, double *sink)
{
    double y[2] = {0.3, 0.1}, f[2];
    double t0 = now();
    for (long i = 0; i < n; i++) {
        y[0] = 1e-7 * (double)i;
        s->rhs(s, p, 0, y, f);
        *sink += f[1];
    }
    return (double)n / (now() - t0);
}

int main(void)
{
    LagrangeSpec sp = {.n_coords = 1,
                       .coords = {"theta"},
                       .T = "m*l^2*theta'^2/2",
                       .V = "-m*g*l*cos(theta)",
                       .n_params = 3,
                       .params = {"m", "l", "g"}};
    const SystemClass *lag;
    char err[256];
    if (lagsys_create(&lag, &sp, "pendulum_L", err, sizeof err) < 0) {
        fprintf(stderr, "%s\n", err);
        return 1;
    }
    double pl[3] = {1, 1, 9.8}, pc[2] = {9.8, 1}, sink = 0;
    long n = 2000000;
    double rc = rate(&sys_pendulum, pc, n, &sink), rl = rate(lag, pl, n, &sink);
    printf("pendulum rhs: hand-written %.3g /s, from the Lagrangian %.3g /s: %.1fx slower%s\n", rc,
           rl, rc / rl, sink == 0.5 ? " " : "");
    lagsys_destroy(&lag);
    return 0;
}
