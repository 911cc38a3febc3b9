/* bench_integrators.c - steps per second of each integrator on Kepler (e = 0.5) and the pendulum
 * (90 degree amplitude), through sim_run with one sample at the end. Fixed-step methods use
 * h = T/1000; dp45 runs at its default tolerances (rtol 1e-10, atol 1e-12). */
#include <math.h>
#include <stdio.h>
#include <time.h>

#include "sim/integrator.h"
#include "sim/sim.h"

/* the systems under test (each file exports one; the group tables list them) */
extern const SystemClass sys_kepler;
extern const SystemClass sys_pendulum;

static const double PI = 3.14159265358979323846;

/* Monotonic wall-clock seconds (timing only; nothing in the library reads a clock). */
static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Run `method` over `periods` periods of length T, repeating until 0.3 s have passed; prints
 * accepted steps per second and rhs/accel evaluations per second. Returns 0 or the sim_run code. */
static int bench_one(const SystemClass *s, const double *p, const double *y0, double T,
                     double periods, const char *method)
{
    const IntegratorClass *ic = integrator_find(method);
    SimOptions opt = {.method = method, .dt = ic->adaptive ? 0.0 : T / 1000};
    double tend = periods * T, t_start = now_s(), elapsed = 0;
    long steps = 0, evals = 0;
    char err[256] = "";
    int reps = 0;
    while (elapsed < 0.3) {
        SimResult r;
        int rc = sim_run(s, p, 0.0, y0, &tend, 1, &opt, &r, err, sizeof err);
        steps += r.n_steps;
        evals += r.n_evals;
        sim_result_free(&r);
        if (rc) {
            fprintf(stderr, "bench: %s\n", err);
            return rc;
        }
        reps++;
        elapsed = now_s() - t_start;
    }
    printf("  %-10s %-9s %10.3g steps/s  %10.3g evals/s  (%ld steps per run, %d runs)\n", s->name,
           method, steps / elapsed, evals / elapsed, steps / reps, reps);
    return 0;
}

int main(void)
{
    const char *methods[] = {"rk4", "dp45", "leapfrog", "yoshida4"};
    double gm = 1.0, yk[4], pp[2] = {9.8, 1.0}, yp[2] = {PI / 2, 0.0};
    sys_kepler_periapsis_state(gm, 1.0, 0.5, yk);
    /* Pendulum period at 90 degrees: 4 sqrt(l/g) K(sin 45 deg), K = 1.8540746773013719. */
    double tp = 4.0 * sqrt(pp[1] / pp[0]) * 1.8540746773013719;
    printf("bench_integrators: sim_run throughput\n");
    for (int m = 0; m < 4; m++) {
        if (bench_one(&sys_kepler, &gm, yk, 2 * PI, 100.0, methods[m]))
            return 1;
    }
    for (int m = 0; m < 4; m++) {
        if (bench_one(&sys_pendulum, pp, yp, tp, 100.0, methods[m]))
            return 1;
    }
    return 0;
}
