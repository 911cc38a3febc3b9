/* sweeps.c - the runs of a scene's parameter sweeps ([sweep.*]) and what is measured of each:
 * one run per point, sampled from `after` to the end, and the measure (the amplitude, largest,
 * smallest, mean or last value, or the period, of an expression of the run's variables) over
 * those samples, or the expression at the run's first terminal event (found by the
 * integrator's root finder, not between samples).
 *
 * The samples are the integrator's dense output at requested times (sim_run), 2000 over the
 * measured span or the scene's `samples` if more. An extremum between samples is found from
 * the parabola through the largest (or smallest) sample and its neighbours: for a sinusoid
 * sampled at 40 points a period, the peak's error falls from 3e-3 of the amplitude (the
 * sample itself) to about 1e-6. */
#include "pipeline/sweeps.h"

#include "core/expr.h"
#include "sim/sim.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SWEEP_SAMPLES 2000

/* The measured expression's names: t, then the state, then the derived quantities. */
static int resolve(void *ctx, const char *name)
{
    const SystemClass *sys = ctx;
    if (!strcmp(name, "t"))
        return 0;
    int i = system_state_index(sys, name);
    if (i >= 0)
        return 1 + i;
    for (int j = 0; j < sys->n_derived; j++)
        if (!strcmp(sys->derived_vars[j].name, name))
            return 1 + sys->n_state + j;
    return -1;
}

/* The vertex of the parabola through (-1, a), (0, b), (1, c): its value (b when flat). */
static double vertex(double a, double b, double c)
{
    double d = a - 2 * b + c;
    if (!(fabs(d) > 0))
        return b;
    double u = 0.5 * (a - c) / d;
    if (fabs(u) > 1)
        return b; /* not an interior extremum */
    return b - 0.25 * (a - c) * u;
}

/* The largest (sign 1) or smallest (sign -1) of v[0..n), refined by a parabola through its
 * neighbours when it is interior (samples evenly spaced). */
static double extremum(const double *v, int n, int sign)
{
    int k = 0;
    for (int i = 1; i < n; i++)
        if (sign * v[i] > sign * v[k])
            k = i;
    if (k == 0 || k == n - 1)
        return v[k];
    return vertex(v[k - 1], v[k], v[k + 1]);
}

/* The mean time between upward crossings of v's mean level m, each crossing placed by linear
 * interpolation between the samples around it: for a smooth signal sampled finely the error is
 * second order in the step at a crossing, where the signal is straightest. */
static double period(const double *t, const double *v, int n)
{
    double m = 0;
    for (int i = 0; i < n; i++)
        m += v[i];
    m /= n;
    double first = NAN, last = NAN;
    int crossings = 0;
    for (int i = 1; i < n; i++)
        if (v[i - 1] < m && v[i] >= m) {
            double c = t[i - 1] + (t[i] - t[i - 1]) * (m - v[i - 1]) / (v[i] - v[i - 1]);
            if (crossings++ == 0)
                first = c;
            last = c;
        }
    return crossings >= 2 ? (last - first) / (crossings - 1) : NAN;
}

double sweeps_measure(SweepMeasure kind, const double *t, const double *v, int n)
{
    if (n < 1)
        return NAN;
    switch (kind) {
    case MEASURE_PERIOD: return period(t, v, n);
    case MEASURE_EVENT: return NAN;
    case MEASURE_AMPLITUDE: return 0.5 * (extremum(v, n, 1) - extremum(v, n, -1));
    case MEASURE_MAX: return extremum(v, n, 1);
    case MEASURE_MIN: return extremum(v, n, -1);
    case MEASURE_MEAN: {
        double s = 0;
        for (int i = 0; i < n; i++)
            s += v[i];
        return s / n;
    }
    case MEASURE_FINAL:
    default: return v[n - 1];
    }
}

/* The first terminal event of run r (a landing, a collision), or NULL. */
static const SimEvent *first_terminal(const SystemClass *sys, const SimResult *r)
{
    for (int i = 0; i < r->n_events; i++)
        if (sys->event_defs[r->events[i].which].terminal)
            return &r->events[i];
    return NULL;
}

/* Run and measure sweep sw's points into out (n_curves x count values). */
static int sweep_one(const Scene *s, const SceneSweep *sw, double *out, char *err, size_t errsz)
{
    const SystemClass *sys = s->sys;
    int n = s->samples > SWEEP_SAMPLES ? s->samples : SWEEP_SAMPLES;
    double *times = malloc((size_t)n * sizeof *times), *v = malloc((size_t)n * sizeof *v);
    double *slots = calloc((size_t)(1 + sys->n_state + sys->n_derived), sizeof *slots);
    Expr *e = NULL;
    char msg[384];
    int rc = !times || !v || !slots ? -ENOMEM : 0;
    for (int i = 0; !rc && i < n; i++)
        times[i] = i == n - 1 ? s->t1 : sw->after + (s->t1 - sw->after) * i / (n - 1);
    if (!rc && (expr_parse(sw->expr, &e, msg, sizeof msg) < 0 ||
                expr_bind(e, resolve, (void *)sys, msg, sizeof msg) < 0)) {
        snprintf(err, errsz, "%s: [sweep.%s] measure: '%s': %s (it may use t, the state and "
                             "derived variables)",
                 s->path, sw->name, sw->expr, msg);
        rc = -EINVAL;
    }
    for (int j = 0; !rc && j < sw->n_curves; j++)
        for (int k = 0; !rc && k < sw->count; k++) {
            size_t at = (size_t)j * sw->count + k;
            const double *p = &sw->params[at * sys->n_param], *y0 = &sw->y0[at * sys->n_state];
            SimResult r;
            rc = sim_run(sys, p, s->t0, y0, times, n, &s->sim, &r, msg, sizeof msg);
            if (rc < 0) {
                snprintf(err, errsz, "%s: [sweep.%s] %s = %.6g: %s", s->path, sw->name, sw->vary,
                         sw->range[0] + (sw->range[1] - sw->range[0]) * k / (sw->count - 1), msg);
            } else {
                for (int i = 0; i < r.n; i++) {
                    slots[0] = r.t[i];
                    memcpy(slots + 1, &r.y[(size_t)i * sys->n_state],
                           (size_t)sys->n_state * sizeof *slots);
                    if (sys->derived)
                        sys->derived(sys, p, r.t[i], slots + 1, slots + 1 + sys->n_state);
                    v[i] = expr_eval(e, slots);
                }
                out[at] = sweeps_measure(sw->measure, r.t, v, r.n);
                const SimEvent *ev = first_terminal(sys, &r);
                if (sw->measure == MEASURE_EVENT && ev) {
                    slots[0] = ev->t;
                    memcpy(slots + 1, ev->y, (size_t)sys->n_state * sizeof *slots);
                    if (sys->derived)
                        sys->derived(sys, p, ev->t, slots + 1, slots + 1 + sys->n_state);
                    out[at] = expr_eval(e, slots);
                }
            }
            sim_result_free(&r);
        }
    expr_free(&e);
    free(times), free(v), free(slots);
    if (rc == -ENOMEM)
        snprintf(err, errsz, "out of memory");
    return rc;
}

int sweeps_run(const Scene *s, double **out, char *err, size_t errsz)
{
    for (int i = 0; i < s->n_sweeps; i++) {
        const SceneSweep *sw = &s->sweeps[i];
        out[i] = malloc((size_t)sw->n_curves * sw->count * sizeof **out);
        if (!out[i]) {
            snprintf(err, errsz, "out of memory");
            return -ENOMEM;
        }
        int rc = sweep_one(s, sw, out[i], err, errsz);
        if (rc < 0)
            return rc;
    }
    return 0;
}
