/* fixedpoints.h - the equilibria of a planar autonomous system (two state variables, such as a
 * one-degree-of-freedom mechanism's coordinate and velocity), found from its own right-hand
 * side and classified from the eigenvalues of its Jacobian, for phase portraits: Newton's
 * method from a grid of seeds over a window, duplicates merged. */
#ifndef MECHANIM_FIXEDPOINTS_H
#define MECHANIM_FIXEDPOINTS_H

#include "sim/system.h"

/* What an equilibrium is, from the Jacobian's trace tr and determinant det. */
typedef enum FixedKind {
    FIXED_SADDLE,          /* det < 0: real eigenvalues of both signs */
    FIXED_CENTRE,          /* det > 0, tr = 0: purely imaginary eigenvalues */
    FIXED_STABLE_FOCUS,    /* det > 0, tr < 0, tr^2 < 4 det: spirals in */
    FIXED_UNSTABLE_FOCUS,  /* det > 0, tr > 0, tr^2 < 4 det: spirals out */
    FIXED_STABLE_NODE,     /* det > 0, tr < 0, tr^2 >= 4 det */
    FIXED_UNSTABLE_NODE,   /* det > 0, tr > 0, tr^2 >= 4 det */
    FIXED_DEGENERATE,      /* det = 0: a zero eigenvalue (a pitchfork's bifurcation point) */
    FIXED_KIND_COUNT
} FixedKind;

typedef struct FixedPoint {
    double x[2];      /* the state (state variables 0 and 1 of the system) */
    double trace, det; /* of the Jacobian there */
    FixedKind kind;
} FixedPoint;

/* "saddle", "centre", "stable focus", ... Static. */
const char *fixedpoints_kind_name(FixedKind k);

/* Whether a kind attracts (stable node or focus) or repels (saddle, unstable node or focus);
 * centres and degenerate points are neither. */
int fixedpoints_stable(FixedKind k);

/* The equilibria of sys (which must have two state variables) with parameters p at time t,
 * inside the window lo[i] <= x[i] <= hi[i], into out (at most max), ordered by x[0] then x[1].
 * Returns how many were found (0 to max), or -1 when sys has not two state variables or the
 * window is empty. The search: Newton's method with a central-difference Jacobian from a
 * 17 x 17 grid of seeds; a root counts when its residual is below 1e-9 of the right-hand
 * side's typical size over the window; roots within 1e-6 of the window's size are one. */
int fixedpoints_find(const SystemClass *sys, const double *p, double t, const double lo[2],
                     const double hi[2], FixedPoint *out, int max);

/* Classify an equilibrium from its Jacobian's trace and determinant (both finite). */
FixedKind fixedpoints_classify(double trace, double det);

#endif
