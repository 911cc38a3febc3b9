/* sim.c - the run driver: steps an integrator from t0, takes samples at the requested times from
 * the step's dense output, detects sign changes of the event functions between step ends and
 * finds their roots along the dense output with the Illinois method (bracketing regula falsi). */
#include "sim/sim.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/integrator.h"

/* One event crossing found in the current step. */
typedef struct Crossing {
    int which;
    double t;
} Crossing;

/* Everything one sim_run call works with; the arrays live in one allocation, buf. */
typedef struct Run {
    const SystemClass *sys;
    const IntegratorClass *ic;
    IntegratorProblem pb;
    int n, ne;               /* state length, number of events */
    double t0, t_last;       /* first time, last sample time */
    double t, t_new;         /* the current step [t, t_new] */
    double hs;               /* the size passed to the method for it */
    double h;                /* fixed step, or the controller's proposal for the next step */
    double *y, *f, *y1, *f1; /* state and derivative at t and t_new */
    double *g0, *g1, *gd;    /* event functions at t, t_new and a trial point */
    double *yd, *work;       /* dense-output scratch, the method's scratch */
    double *yd_jump;         /* the state after an event's action */
    double *inv_ref;         /* n_derived: the invariants' reference values */
    double *inv_scale;       /* n_derived: their scales; < 0 for quantities not checked */
    double *inv_now;         /* n_derived: their values at the current step's end */
    double *inv_terms;       /* n_derived: the sizes of their terms there */
    int n_inv;               /* how many derived quantities are checked for drift */
    double max_drift;        /* relative; < 0 = no check */
    double *buf;
    Crossing *cross; /* ne slots */
    IntegratorControl ctl;
    long k;           /* fixed-step methods: index of the current step from tb */
    double tb;        /* fixed-step methods: start of the step grid (t0 or a restart) */
    double t_restart; /* the last (re)start time: crossings at it are not reported */
    long max_steps, attempts;
    double max_step;
    int next; /* index of the next sample to take */
    int events_cap;
    const double *times;
    int n_times;
    SimResult *out;
    char *err;
    size_t errsz;
} Run;

void sim_result_free(SimResult *r)
{
    if (!r)
        return;
    for (int i = 0; i < r->n_events; i++)
        free(r->events[i].y);
    free(r->events);
    free(r->t);
    free(r->y);
    memset(r, 0, sizeof *r);
}

/* ------------------------------------------------------------------------------ set-up ---- */

/* Arguments that need no allocation: pointers, sample times, parameters, the method. */
static int check_args(const SystemClass *sys, const double *p, double t0, const double *y0,
                      const double *times, int n_times, const IntegratorClass *ic, char *err,
                      size_t errsz)
{
    if (!sys || !sys->rhs || (sys->n_param > 0 && !p) || !y0 || n_times < 0 ||
        (n_times > 0 && !times) || !isfinite(t0)) {
        snprintf(err, errsz, "sim_run: missing system, parameters, state or times");
        return -EINVAL;
    }
    for (int i = 0; i < n_times; i++) {
        if (!isfinite(times[i]) || times[i] < (i ? times[i - 1] : t0)) {
            snprintf(err, errsz,
                     "%s: sample time %d (%.10g) is not finite, sorted and >= t0 = "
                     "%.10g",
                     sys->name, i, times[i], t0);
            return -EINVAL;
        }
    }
    if (system_check_params(sys, p, err, errsz) < 0)
        return ERRCODE_PARAM;
    if (ic->needs_accel && (!sys->accel || sys->n_state % 2)) {
        snprintf(err, errsz,
                 "%s: method %s needs a separable system (accel slot); use rk4 or "
                 "dp45",
                 sys->name, ic->name);
        return ERRCODE_METHOD;
    }
    return 0;
}

/* Index of the first non-finite value of v[0..n), or -1. */
static int first_nonfinite(int n, const double *v)
{
    for (int i = 0; i < n; i++) {
        if (!isfinite(v[i]))
            return i;
    }
    return -1;
}

/* Allocate the run's arrays and the result's sample arrays; copy y0 in. */
static int run_alloc(Run *R, const double *y0)
{
    int n = R->n, ne = R->ne;
    int wpv = R->ic->work_per_var > 2 ? R->ic->work_per_var : 2;
    size_t nd = (size_t)n * (6 + (size_t)wpv) + 3 * (size_t)ne + 4 * (size_t)R->sys->n_derived;
    R->buf = calloc(nd ? nd : 1, sizeof *R->buf);
    R->cross = calloc(ne ? (size_t)ne : 1, sizeof *R->cross);
    R->out->t = malloc((R->n_times ? (size_t)R->n_times : 1) * sizeof *R->out->t);
    R->out->y = malloc((R->n_times ? (size_t)R->n_times : 1) * (size_t)n * sizeof *R->out->y);
    if (!R->buf || !R->cross || !R->out->t || !R->out->y) {
        snprintf(R->err, R->errsz, "%s: out of memory", R->sys->name);
        return -ENOMEM;
    }
    double *q = R->buf;
    R->y = q, q += n;
    R->f = q, q += n;
    R->y1 = q, q += n;
    R->f1 = q, q += n;
    R->yd = q, q += n;
    R->yd_jump = q, q += n;
    R->g0 = q, q += ne;
    R->g1 = q, q += ne;
    R->gd = q, q += ne;
    R->inv_ref = q, q += R->sys->n_derived;
    R->inv_scale = q, q += R->sys->n_derived;
    R->inv_now = q, q += R->sys->n_derived;
    R->inv_terms = q, q += R->sys->n_derived;
    R->work = q; /* max(work_per_var, 2) * n: the initial-step estimate borrows 2 n */
    memcpy(R->y, y0, (size_t)n * sizeof *R->y);
    return 0;
}

/* The reference of the drift check: the invariants' values and scales at (t, y). */
static void drift_reference(Run *R, double t, const double *y)
{
    const SystemClass *s = R->sys;
    R->n_inv = 0;
    if (!s->invariants || !s->derived || R->max_drift < 0.0)
        return;
    s->derived(s, R->pb.p, t, y, R->inv_ref);
    for (int j = 0; j < s->n_derived; j++)
        R->inv_scale[j] = -1.0;
    s->invariants(s, R->pb.p, t, y, R->inv_scale);
    for (int j = 0; j < s->n_derived; j++) {
        if (!(R->inv_scale[j] >= 0.0))
            continue;
        R->inv_scale[j] = fmax(R->inv_scale[j], fabs(R->inv_ref[j]));
        if (R->out->drift_which < 0)
            R->out->drift_which = j;
        R->n_inv++;
    }
}

/* "kepler: conserved E drifted from -19.74 to 3.1e+08 ..." with what to do about it. */
static int drift_error(Run *R, int j, double rel, double scale)
{
    const SystemClass *s = R->sys;
    char how[200];
    if (R->ic->adaptive)
        snprintf(how, sizeof how, "use a smaller rtol or max_step (or [integrator] max_drift)");
    else
        snprintf(how, sizeof how,
                 "%s's fixed step dt = %.3g is too coarse here (a close approach or a "
                 "singularity?): use method = dp45 or a smaller dt",
                 R->ic->name, R->h);
    snprintf(R->err, R->errsz,
             "%s: conserved %s drifted from %.6g to %.6g by t = %.6g, %.3g of its scale %.3g "
             "(max_drift = %g): %s",
             s->name, s->derived_vars[j].name, R->inv_ref[j], R->inv_now[j], R->t_new, rel, scale,
             R->max_drift, how);
    return ERRCODE_DRIFT;
}

/* After an accepted step: each invariant at t_new against its reference, relative to the larger
 * of its scale at the start and the size of its terms now. The start's scale keeps a drift
 * through small terms visible; the present terms keep the rounding of huge ones near a
 * singularity the path really passes (an orbit through the centre with dp45) from counting,
 * while a step that throws the body out still reads as a drift of order 1 once it is out. */
static int check_drift(Run *R)
{
    const SystemClass *s = R->sys;
    if (!R->n_inv)
        return 0;
    for (int j = 0; j < s->n_derived; j++)
        R->inv_terms[j] = -1.0;
    s->invariants(s, R->pb.p, R->t_new, R->y1, R->inv_terms);
    s->derived(s, R->pb.p, R->t_new, R->y1, R->inv_now);
    for (int j = 0; j < s->n_derived; j++) {
        if (R->inv_scale[j] < 0.0)
            continue;
        double d = fabs(R->inv_now[j] - R->inv_ref[j]);
        double scale = fmax(R->inv_scale[j], R->inv_terms[j]);
        double rel = scale > 0.0 ? d / scale : d > 0.0 ? INFINITY : 0.0;
        if (!(rel <= R->out->drift))
            R->out->drift = rel, R->out->drift_which = j;
        if (!(rel <= R->max_drift)) /* NaN too */
            return drift_error(R, j, rel, scale);
    }
    return 0;
}

/* Derivative and events at t0, and the first step size. */
static int run_start(Run *R, const SimOptions *opt)
{
    const SystemClass *s = R->sys;
    int bad = first_nonfinite(R->n, R->y);
    if (bad >= 0) {
        snprintf(R->err, R->errsz, "%s: initial state %s is %g", s->name, s->state[bad].name,
                 R->y[bad]);
        return -EINVAL;
    }
    s->rhs(s, R->pb.p, R->t0, R->y, R->f);
    R->out->n_evals++;
    bad = first_nonfinite(R->n, R->f);
    if (bad >= 0) {
        snprintf(R->err, R->errsz, "%s: derivative of %s is %g at t = %.10g", s->name,
                 s->state[bad].name, R->f[bad], R->t0);
        return ERRCODE_NONFINITE;
    }
    if (R->ne)
        s->events(s, R->pb.p, R->t0, R->y, R->g0);
    drift_reference(R, R->t0, R->y);
    /* Step size: the caller's, else an estimate from the tolerances. */
    if (opt->dt < 0.0 || !isfinite(opt->dt) || opt->max_step < 0.0) {
        snprintf(R->err, R->errsz, "%s: dt and max_step must be >= 0", s->name);
        return -EINVAL;
    }
    R->h = opt->dt;
    if (R->h == 0.0) {
        R->h =
            integrator_initial_step(&R->pb, R->ic->order, R->t0, R->y, R->f, R->max_step, R->work);
        R->out->n_evals++;
    }
    if (R->max_step > 0.0)
        R->h = fmin(R->h, R->max_step);
    return 0;
}

/* ------------------------------------------------------------------------------ stepping ---- */

/* After a step attempt: y1 and f1 must be finite. */
static int check_finite(Run *R)
{
    const SystemClass *s = R->sys;
    int bad = first_nonfinite(R->n, R->y1);
    const char *what = "state";
    double v = bad >= 0 ? R->y1[bad] : 0.0;
    if (bad < 0) {
        bad = first_nonfinite(R->n, R->f1);
        what = "derivative of";
        v = bad >= 0 ? R->f1[bad] : 0.0;
    }
    if (bad < 0)
        return 0;
    char why[256];
    if (what[0] == 'd' && s->explain && s->explain(s, R->pb.p, R->t_new, R->y1, why, sizeof why))
        snprintf(R->err, R->errsz, "%s: %s at t = %.10g", s->name, why, R->t_new);
    else
        snprintf(R->err, R->errsz, "%s: %s %s became %s at t = %.10g", s->name, what,
                 s->state[bad].name, isnan(v) ? "NaN" : "inf", R->t_new);
    return ERRCODE_NONFINITE;
}

/* Count one attempt against max_steps. */
static int count_attempt(Run *R)
{
    if (++R->attempts <= R->max_steps)
        return 0;
    snprintf(R->err, R->errsz, "%s: more than max_steps = %ld steps before t = %.10g", R->sys->name,
             R->max_steps, R->t);
    return ERRCODE_MAXSTEPS;
}

/* Fixed-step methods: the step from t0 + k h to t0 + (k + 1) h. */
static int step_fixed(Run *R)
{
    int rc = count_attempt(R);
    if (rc)
        return rc;
    R->hs = R->h;
    R->t_new = R->tb + (double)(R->k + 1) * R->h;
    R->ic->step(&R->pb, R->t, R->hs, R->y, R->f, R->y1, R->f1, R->work);
    R->out->n_evals += R->ic->evals_per_step;
    R->out->n_steps++;
    R->k++;
    return check_finite(R);
}

/* Adaptive methods: attempts until one is accepted; the last one is cut to end at t_last.
 * A trial that leaves the finite numbers (a stage past a singularity the true path avoids)
 * is rejected with a quarter of the step; only a run of such rejections is an error. */
static int step_adaptive(Run *R)
{
    int nonfinite = 0;
    for (;;) {
        int accept = 0, rc = count_attempt(R);
        if (rc)
            return rc;
        if (!(R->h > 0.0 && R->h >= 16.0 * DBL_EPSILON * fabs(R->t))) {
            if (nonfinite) /* shrinking did not get past it: the state itself blows up */
                return check_finite(R);
            snprintf(R->err, R->errsz, "%s: step size underflow (h = %.3g) at t = %.10g",
                     R->sys->name, R->h, R->t);
            return ERRCODE_STEP;
        }
        R->hs = R->h;
        R->t_new = R->t + R->h;
        if (R->t_new >= R->t_last) {
            R->t_new = R->t_last;
            R->hs = R->t_last - R->t;
        }
        double e = R->ic->step(&R->pb, R->t, R->hs, R->y, R->f, R->y1, R->f1, R->work);
        R->out->n_evals += R->ic->evals_per_step;
        if (first_nonfinite(R->n, R->y1) >= 0 || first_nonfinite(R->n, R->f1) >= 0) {
            if (++nonfinite > 40)
                return check_finite(R);
            R->h = 0.25 * R->hs;
            R->out->n_rejected++;
            R->ctl.rejected = 1;
            continue;
        }
        /* The error estimate of dp45 is of order 4, one below the solution's. */
        double hn = integrator_control(&R->ctl, R->ic->order - 1, R->hs, e, &accept);
        R->h = R->max_step > 0.0 ? fmin(hn, R->max_step) : hn;
        if (accept) {
            R->out->n_steps++;
            return 0;
        }
        R->out->n_rejected++;
    }
}

/* The state at time tt in [t, t_new] from the last step's dense output, into y. */
static void dense_at(const Run *R, double tt, double *y)
{
    double theta = (tt - R->t) / (R->t_new - R->t);
    if (tt >= R->t_new)
        theta = 1.0;
    else if (tt <= R->t)
        theta = 0.0;
    R->ic->dense(&R->pb, R->hs, theta, R->y, R->f, R->y1, R->f1, R->work, y);
}

/* ------------------------------------------------------------------------------ events ---- */

/* Whether g going from a to b is a crossing in direction dir (+1 rising, -1 falling, 0 both).
 * The new side may be exactly zero; the old one may not, so a root at a step end (or at t0)
 * is reported once. */
static int is_crossing(int dir, double a, double b)
{
    int rising = a < 0.0 && b >= 0.0, falling = a > 0.0 && b <= 0.0;
    return dir > 0 ? rising : dir < 0 ? falling : rising || falling;
}

/* Event function i at time tt along the dense output. */
static double g_at(const Run *R, int i, double tt)
{
    dense_at(R, tt, R->yd);
    R->sys->events(R->sys, R->pb.p, tt, R->yd, R->gd);
    return R->gd[i];
}

/* Root of event i in [t, t_new] (ga = g(t), gb = g(t_new) of opposite signs, or gb = 0) by the
 * Illinois method with a bisection guard; returns a time at which g has already crossed. */
static double locate(const Run *R, int i, double ga, double gb)
{
    double a = R->t, b = R->t_new;
    double tol = 2.0 * DBL_EPSILON * (fabs(a) + fabs(b));
    int side = 0;
    if (gb == 0.0)
        return b;
    for (int it = 0; it < 200 && b - a > tol; it++) {
        /* Secant point of the bracket, or the midpoint when rounding puts it outside. */
        double c = b - gb * (b - a) / (gb - ga);
        if (!(c > a && c < b))
            c = 0.5 * (a + b);
        double gc = g_at(R, i, c);
        if (gc == 0.0)
            return c;
        /* Keep the bracket; halve a stale end's value when the same end is kept twice. */
        if ((gc > 0.0) == (gb > 0.0)) {
            b = c, gb = gc;
            if (side == 1)
                ga *= 0.5;
            side = 1;
        } else {
            a = c, ga = gc;
            if (side == -1)
                gb *= 0.5;
            side = -1;
        }
    }
    return b;
}

/* Append event `which` at time tt (state from the dense output) to the result. */
static int record_event(Run *R, int which, double tt)
{
    SimResult *o = R->out;
    if (o->n_events == R->events_cap) {
        int cap = R->events_cap ? 2 * R->events_cap : 16;
        SimEvent *ev = realloc(o->events, (size_t)cap * sizeof *ev);
        if (!ev)
            goto nomem;
        o->events = ev;
        R->events_cap = cap;
    }
    double *y = malloc((size_t)R->n * sizeof *y);
    if (!y)
        goto nomem;
    dense_at(R, tt, y);
    o->events[o->n_events++] = (SimEvent){.which = which, .t = tt, .y = y};
    return 0;
nomem:
    snprintf(R->err, R->errsz, "%s: out of memory", R->sys->name);
    return -ENOMEM;
}

/* Crossings of the current step, located and sorted by time (ties by event index). Crossings
 * within rounding of t0 (g(t0) = 0 up to rounding) and after the last sample are dropped. */
static int find_crossings(Run *R)
{
    const SystemClass *s = R->sys;
    double t_min =
        R->t_restart + 16.0 * DBL_EPSILON * fmax(fabs(R->t_restart), R->t_new - R->t_restart);
    int nc = 0;
    for (int i = 0; i < R->ne; i++) {
        if (!is_crossing(s->event_defs[i].direction, R->g0[i], R->g1[i]))
            continue;
        double tt = locate(R, i, R->g0[i], R->g1[i]);
        if ((R->t == R->t_restart && tt <= t_min) || tt > R->t_last)
            continue;
        /* Insertion keeps the list sorted; equal times stay in event order. */
        int j = nc++;
        while (j > 0 && R->cross[j - 1].t > tt) {
            R->cross[j] = R->cross[j - 1];
            j--;
        }
        R->cross[j] = (Crossing){.which = i, .t = tt};
    }
    return nc;
}

/* Events of the current step, in time order. Sets *t_stop to the time of the first terminal
 * one; or, when the system's apply slot changes the state at an event, *t_jump to its time and
 * y_jump to the new state (later crossings of the step are then not reported). */
static int run_events(Run *R, double *t_stop, double *t_jump, double *y_jump)
{
    if (!R->ne)
        return 0;
    R->sys->events(R->sys, R->pb.p, R->t_new, R->y1, R->g1);
    int nc = find_crossings(R);
    for (int c = 0; c < nc; c++) {
        int which = R->cross[c].which, rc = record_event(R, which, R->cross[c].t);
        if (rc)
            return rc;
        if (R->sys->event_defs[which].terminal) {
            *t_stop = R->cross[c].t;
            break;
        }
        if (R->sys->apply) {
            memcpy(y_jump, R->out->events[R->out->n_events - 1].y, (size_t)R->n * sizeof *y_jump);
            if (R->sys->apply(R->sys, R->pb.p, R->cross[c].t, y_jump, which)) {
                *t_jump = R->cross[c].t;
                break;
            }
        }
    }
    return 0;
}

/* Continue from the state y_jump at time tj: it replaces the end of the current step. */
static int restart_at(Run *R, double tj, const double *y_jump)
{
    const SystemClass *s = R->sys;
    memcpy(R->y1, y_jump, (size_t)R->n * sizeof *R->y1);
    R->t_new = tj;
    s->rhs(s, R->pb.p, tj, R->y1, R->f1);
    R->out->n_evals++;
    if (R->ne) {
        s->events(s, R->pb.p, tj, R->y1, R->g1);
        /* An event function left at exactly zero (a ball put back on the floor) takes the
         * sign it has just after the restart, so that its next crossing is seen. */
        double dt = 1e-9 * fmax(fabs(tj), R->h > 0.0 ? R->h : 1.0);
        for (int i = 0; i < R->n; i++)
            R->yd[i] = R->y1[i] + dt * R->f1[i];
        s->events(s, R->pb.p, tj + dt, R->yd, R->gd);
        for (int i = 0; i < R->ne; i++)
            if (R->g1[i] == 0.0)
                R->g1[i] = R->gd[i];
    }
    R->tb = tj, R->k = 0, R->t_restart = tj;
    R->ctl = (IntegratorControl){0}; /* the error history belongs to the old trajectory */
    int rc = check_finite(R);
    if (!rc) /* the event's action changes the invariants: measure from here */
        drift_reference(R, tj, R->y1);
    return rc;
}

/* ------------------------------------------------------------------------------ driver ---- */

/* Samples with times <= t_end inside the current step. */
static void take_samples(Run *R, double t_end)
{
    SimResult *o = R->out;
    while (R->next < R->n_times && R->times[R->next] <= t_end) {
        double tt = R->times[R->next];
        dense_at(R, tt, o->y + (size_t)o->n * R->n);
        o->t[o->n++] = tt;
        R->next++;
    }
}

/* Samples at t0 itself are y0. */
static void take_initial_samples(Run *R)
{
    SimResult *o = R->out;
    while (R->next < R->n_times && R->times[R->next] <= R->t0) {
        memcpy(o->y + (size_t)o->n * R->n, R->y, (size_t)R->n * sizeof *R->y);
        o->t[o->n++] = R->times[R->next];
        R->next++;
    }
}

/* Step until every sample is taken or a terminal event stops the run. */
static int run_loop(Run *R)
{
    while (R->next < R->n_times) {
        int rc = R->ic->adaptive ? step_adaptive(R) : step_fixed(R);
        double t_stop = INFINITY, t_jump = INFINITY;
        if (!rc)
            rc = check_drift(R);
        if (!rc)
            rc = run_events(R, &t_stop, &t_jump, R->yd_jump);
        if (rc)
            return rc;
        take_samples(R, fmin(fmin(t_stop, t_jump), R->t_new));
        if (t_stop < INFINITY) {
            R->out->stopped = 1;
            return 0;
        }
        if (t_jump < INFINITY && (rc = restart_at(R, t_jump, R->yd_jump)))
            return rc;
        /* The end of this step starts the next. */
        double *sw;
        sw = R->y, R->y = R->y1, R->y1 = sw;
        sw = R->f, R->f = R->f1, R->f1 = sw;
        sw = R->g0, R->g0 = R->g1, R->g1 = sw;
        R->t = R->t_new;
    }
    return 0;
}

int sim_run(const SystemClass *sys, const double *p, double t0, const double *y0,
            const double *times, int n_times, const SimOptions *opt, SimResult *out, char *err,
            size_t errsz)
{
    static const SimOptions defaults = {0};
    if (!out)
        return -EINVAL;
    memset(out, 0, sizeof *out);
    if (!opt)
        opt = &defaults;
    const IntegratorClass *ic = integrator_find(opt->method);
    if (!ic) {
        snprintf(err, errsz, "%s: unknown integration method \"%s\"", sys ? sys->name : "sim",
                 opt->method);
        return ERRCODE_METHOD;
    }
    int rc = check_args(sys, p, t0, y0, times, n_times, ic, err, errsz);
    if (rc)
        return rc;

    Run R = {
        .sys = sys,
        .ic = ic,
        .n = sys->n_state,
        .ne = sys->events ? sys->n_event : 0,
        .pb = {.sys = sys,
               .p = p,
               .rtol = opt->rtol > 0.0 ? opt->rtol : 1e-10,
               .atol = opt->atol > 0.0 ? opt->atol : 1e-12},
        .t0 = t0,
        .t = t0,
        .tb = t0,
        .t_restart = t0,
        .t_last = n_times ? times[n_times - 1] : t0,
        .max_steps = opt->max_steps > 0 ? opt->max_steps : 10000000L,
        .max_step = opt->max_step,
        .max_drift = opt->max_drift == 0.0 ? SIM_DEFAULT_MAX_DRIFT : opt->max_drift,
        .times = times,
        .n_times = n_times,
        .out = out,
        .err = err,
        .errsz = errsz,
    };
    out->n_state = R.n;
    out->drift_which = -1;
    rc = run_alloc(&R, y0);
    if (!rc)
        rc = run_start(&R, opt);
    if (!rc) {
        take_initial_samples(&R);
        rc = run_loop(&R);
    }
    free(R.buf);
    free(R.cross);
    return rc;
}
