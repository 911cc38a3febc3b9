/* sim.h - the run driver: integrate a system from t0, sample the state at exact requested times
 * from each method's dense output, and locate events (zero crossings of the system's event
 * functions) to near machine precision, stopping at terminal ones. */
#ifndef MECHANIM_SIM_H
#define MECHANIM_SIM_H

#include <stddef.h>

#include "core/errcode.h" /* the codes sim_run returns */
#include "sim/system.h"

/* The default of SimOptions.max_drift: a relative drift no shipped scene comes near (their
 * largest is 2e-9, see tests/unit/test_drift.c) and a fixed step through a singularity exceeds
 * by orders of magnitude. */
#define SIM_DEFAULT_MAX_DRIFT 1e-3

/* Run options; zero means default for every field. */
typedef struct SimOptions {
    const char *method; /* integrator name (see integrator.h); NULL or "" = "dp45" */
    double dt;          /* fixed step (s) of rk4/leapfrog/yoshida4, or dp45's first step;
                           0 = Hairer's starting-step estimate from rtol/atol (a rough guess
                           for the fixed-step methods: set dt for them) */
    double rtol, atol;  /* dp45 tolerances (and the basis of the automatic dt); 0 = 1e-10, 1e-12 */
    double max_step;    /* largest step (s); 0 = no limit */
    long max_steps;     /* most step attempts (accepted + rejected); 0 = 10 million */
    double max_drift;   /* largest drift of a conserved quantity (SystemClass.invariants) at a
                           step end, relative to the largest of |its initial value| and the sizes
                           of its terms at the start and at that step end (so never near zero);
                           0 = SIM_DEFAULT_MAX_DRIFT, < 0 = no check */
} SimOptions;

/* One located event. */
typedef struct SimEvent {
    int which; /* index into sys->event_defs */
    double t;  /* time of the crossing (s) */
    double *y; /* n_state values at t, owned by the result */
} SimEvent;

/* The output of sim_run; release with sim_result_free. */
typedef struct SimResult {
    int n_state;      /* state length */
    int n;            /* samples taken (n_times unless stopped early or failed) */
    double *t;        /* n sample times, equal to the requested times */
    double *y;        /* row-major n x n_state states */
    int n_events;     /* events located, in time order */
    SimEvent *events; /* n_events entries */
    int stopped;      /* 1 when a terminal event ended the run (the last event holds its state) */
    long n_steps;     /* accepted steps */
    long n_rejected;  /* rejected step attempts (dp45) */
    long n_evals;     /* rhs or accel calls by the integrator (event location calls events) */
    double drift;     /* largest relative drift of a conserved quantity seen (0 when none) */
    int drift_which;  /* its index among the derived quantities, or -1 when none is checked */
} SimResult;

/* Integrate `sys` with parameters p (checked with system_check_params) from (t0, y0) and sample
 * the state at times[0..n_times) (sorted, >= t0; samples equal to t0 give y0). The step sequence
 * does not depend on the sample times: dp45 samples from its 4th-order continuous extension and
 * the fixed-step methods from the cubic Hermite interpolant of each step, so output requests never
 * shrink steps (only dp45's last step is cut to end at times[n_times-1]). An event is a sign
 * change of g_i between the ends of a step in the declared direction; its time is the root of g_i
 * along the dense output. Crossings at t0 itself are not reported. At a terminal event the run
 * stops: samples after it are not taken (out->n < n_times) and out->stopped = 1.
 * All inputs are borrowed. out is overwritten (not freed first); on any return, including
 * failures, it holds what was computed so far and must be released with sim_result_free.
 * Returns 0, or a negative code (core/errcode.h) with a one-line message in err (caller-owned,
 * errsz bytes), e.g. "kepler: state vx became NaN at t = 1.25": -EINVAL a bad argument (NULL
 * pointer, unsorted or early sample times, NaN y0), -ENOMEM, ERRCODE_METHOD an unknown method or
 * a symplectic one on a system without accel, ERRCODE_PARAM a parameter out of range or
 * violating the system's constraints, ERRCODE_NONFINITE the state or its derivative became NaN
 * or infinite, ERRCODE_MAXSTEPS more than max_steps step attempts, ERRCODE_STEP an adaptive step
 * below 16 ulp of t, ERRCODE_DRIFT a conserved quantity drifted by more than max_drift. */
int sim_run(const SystemClass *sys, const double *p, double t0, const double *y0,
            const double *times, int n_times, const SimOptions *opt, SimResult *out, char *err,
            size_t errsz);

/* Free everything a SimResult owns and zero it; safe on a zeroed result. */
void sim_result_free(SimResult *r);

#endif
