/* lagrange.h - equations of motion derived from a Lagrangian. Given generalized coordinates
 * q, L(q, q', t) (or T and V), generalized forces Q and holonomic constraints f(q, t) = 0, it
 * forms the momenta dL/dq', the mass matrix d2L/dq'dq', the velocity terms and dL/dq
 * symbolically, and at any state solves
 *     M q'' = dL/dq - (d2L/dq'dq) q' - d2L/dq'dt + Q + A^T lambda,   A q'' = c
 * with A = df/dq and c from the second time derivative of the constraints; lambda are the
 * constraint forces. Names: coordinate x, its velocity x', its acceleration x'', time t, and the
 * parameters. No numbers are baked in: parameters are passed at evaluation. */
#ifndef MECHANIM_LAGRANGE_H
#define MECHANIM_LAGRANGE_H

#include <stddef.h>

#include "core/expr.h"

#define LAGRANGE_MAX_COORDS 8
#define LAGRANGE_MAX_CONSTRAINTS 4

/* What a scene declares. Strings are borrowed during lagrange_build only. */
typedef struct LagrangeSpec {
    int n_coords;
    const char *coords[LAGRANGE_MAX_COORDS]; /* e.g. "X", "s" */
    const char *L;                           /* the Lagrangian, or NULL to use T - V */
    const char *T, *V;                       /* kinetic and potential energy */
    const char *Q[LAGRANGE_MAX_COORDS];      /* generalized force of each coordinate, NULL = 0 */
    int n_constraints;
    const char *constraints[LAGRANGE_MAX_CONSTRAINTS]; /* f(q, t), meaning f = 0 */
    int n_params;                /* any number, 0 included */
    const char *const *params;   /* n_params parameter names, in the order of p[] */
} LagrangeSpec;

typedef struct LagrangeModel LagrangeModel; /* opaque, immutable once built */

/* Derive the model. Errors (a bad expression, an unknown name, a Lagrangian that does not
 * depend on a velocity) are one line in err naming the expression. Free with lagrange_free. */
int lagrange_build(LagrangeModel **out, const LagrangeSpec *spec, char *err, size_t errsz);
void lagrange_free(LagrangeModel **m);

int lagrange_coords(const LagrangeModel *m);
int lagrange_constraints(const LagrangeModel *m);

/* The accelerations q'' (n_coords values) and constraint forces lambda (n_constraints values,
 * may be NULL) at state y = [q, q'] and time t with parameters p. Returns 0, or -EDOM with
 * "the mass matrix is singular in coordinate(s) X, x" in err. */
int lagrange_accel(const LagrangeModel *m, const double *p, double t, const double *y, double *qdd,
                   double *lambda, char *err, size_t errsz);

/* Evaluate one of the model's expressions (the ones returned below) at (t, y) with
 * accelerations qdd and multipliers lambda (either may be NULL: taken as zero). */
double lagrange_eval(const LagrangeModel *m, const Expr *e, const double *p, double t,
                     const double *y, const double *qdd, const double *lambda);

/* The energy function h = sum q' dL/dq' - L at (t, y). */
double lagrange_energy(const LagrangeModel *m, const double *p, double t, const double *y);

/* 1 when h is conserved: L has no explicit t, every Q is zero and no constraint moves. */
int lagrange_conservative(const LagrangeModel *m);
/* One line saying whether h is conserved and, if not, why. Static string. */
const char *lagrange_conservation_note(const LagrangeModel *m);

/* The derived expressions, for printing (borrowed, valid until lagrange_free): equation i as
 * "lhs = rhs" with lhs = d/dt(dL/dq_i') - dL/dq_i (it holds q'') and rhs = Q_i (+ constraint
 * terms lambda_k df_k/dq_i), the momentum dL/dq_i', and h. */
const Expr *lagrange_eom_lhs(const LagrangeModel *m, int i);
const Expr *lagrange_eom_rhs(const LagrangeModel *m, int i);
const Expr *lagrange_momentum(const LagrangeModel *m, int i);
const Expr *lagrange_energy_expr(const LagrangeModel *m);
const Expr *lagrange_lagrangian(const LagrangeModel *m);
const char *lagrange_coord_name(const LagrangeModel *m, int i);

#endif
