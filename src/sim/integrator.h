/* integrator.h - one-step integrators as a const table type, plus the adaptive step controller.
 * Entries: rk4 (fixed step), dp45 (Dormand-Prince 5(4), adaptive, FSAL, 4th-order dense output),
 * leapfrog (velocity Verlet, kick-drift-kick) and yoshida4 (4th-order composition of leapfrog). */
#ifndef MECHANIM_INTEGRATOR_H
#define MECHANIM_INTEGRATOR_H

#include "sim/system.h"

/* The problem a step works on. All pointers borrowed for the duration of the call. */
typedef struct IntegratorProblem {
    const SystemClass *sys; /* the system; sys->n_state is the state length n */
    const double *p;        /* its parameters, sys->n_param values */
    double rtol, atol;      /* error scaling of adaptive methods: sc_i = atol + rtol max|y_i| */
} IntegratorProblem;

/* An integrator. Every method keeps the derivative at both ends of a step (f0 = rhs(t, y0),
 * f1 = rhs(t + h, y1)), so the driver reuses f1 as the next f0 and can always build a cubic
 * Hermite interpolant. Fixed-step methods use exactly that interpolant as their dense output:
 * samples and events never change the step sequence, which keeps the symplectic methods'
 * long-time behaviour independent of where output is requested. */
typedef struct IntegratorClass {
    const char *name;   /* "rk4", "dp45", "leapfrog", "yoshida4" */
    const char *doc;    /* one-line description */
    int order;          /* global order of the solution y1 */
    int adaptive;       /* 1: step() returns an error estimate for integrator_control() */
    int needs_accel;    /* 1: needs sys->accel (state = positions, then velocities; n even) */
    int work_per_var;   /* step() and dense() need work_per_var * n doubles of scratch */
    int evals_per_step; /* rhs or accel calls per accepted step (reusing f0) */

    /* One step of size h from (t, y0), with f0 = rhs(t, y0). Writes y1 = y(t + h) and
     * f1 = rhs(t + h, y1) (n values each, distinct from the inputs), leaves in work what dense()
     * needs, and returns the RMS error norm scaled by sc_i (accept when <= 1; NaN or inf when a
     * stage was not finite). Fixed-step methods return 0; the caller checks y1 and f1. */
    double (*step)(const IntegratorProblem *pb, double t, double h, const double *y0,
                   const double *f0, double *y1, double *f1, double *work);
    /* The continuous extension of the last step at t + theta h, 0 <= theta <= 1, into y (n).
     * y0, f0, y1, f1 and work must be those of that step, unchanged. */
    void (*dense)(const IntegratorProblem *pb, double h, double theta, const double *y0,
                  const double *f0, const double *y1, const double *f1, const double *work,
                  double *y);
} IntegratorClass;

extern const IntegratorClass integrator_rk4;
extern const IntegratorClass integrator_dp45;
extern const IntegratorClass integrator_leapfrog;
extern const IntegratorClass integrator_yoshida4;

/* Every integrator, terminated by NULL. */
extern const IntegratorClass *const integrator_table[];

/* The integrator called `name`, or NULL. NULL or "" selects dp45. */
const IntegratorClass *integrator_find(const char *name);

/* The names of every integrator, "rk4, dp45, ..." (table order), for messages and help. */
void integrator_names(char *buf, size_t n);

/* Cubic Hermite interpolant on [t, t + h] through (y0, f0) and (y1, f1) at t + theta h: the dense
 * output of the fixed-step methods (local error O(h^4)). theta 0 and 1 return y0 and y1 exactly. */
void integrator_hermite(int n, double h, double theta, const double *y0, const double *f0,
                        const double *y1, const double *f1, double *y);

/* State of the PI step-size controller between steps; zero-initialise before the first step. */
typedef struct IntegratorControl {
    double err_prev; /* error norm of the last accepted step (0 = none yet) */
    int rejected;    /* 1 when the previous attempt was rejected */
} IntegratorControl;

/* PI controller (Gustafsson): given the error norm err of an attempted step of size h of a method
 * whose error estimate has order `order` (4 for dp45), sets *accept (err <= 1) and returns the
 * next step size. The growth factor is limited to [0.2, 10], and to at most 1 right after a
 * rejection. A non-finite err rejects with a factor of 0.2. */
double integrator_control(IntegratorControl *c, int order, double h, double err, int *accept);

/* A starting step for (t, y0, f0) from the norms of y, f and a trial Euler step (Hairer-Norsett-
 * Wanner's heuristic) for a method of the given order, scaled by the tolerances of pb. work holds
 * 2 n doubles. Returns a positive step, capped at hmax when hmax > 0. */
double integrator_initial_step(const IntegratorProblem *pb, int order, double t, const double *y0,
                               const double *f0, double hmax, double *work);

#endif
