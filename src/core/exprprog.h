/* exprprog.h - a bound expression tree (core/expr.h) compiled to a flat postfix program, for
 * evaluation in hot loops (the Lagrangian right-hand side): no recursion, no pointer chasing,
 * squares and small whole powers as multiplications. */
#ifndef MECHANIM_EXPRPROG_H
#define MECHANIM_EXPRPROG_H

#include "core/expr.h"

typedef struct ExprProg ExprProg; /* opaque */

/* Compile a bound tree (every name has a slot). NULL when out of memory or when a name is
 * unbound. Free with exprprog_free. */
ExprProg *exprprog_compile(const Expr *e);
void exprprog_free(ExprProg **p);

/* The value with slot values `slots`; equal to expr_eval of the tree up to the rounding of
 * x^2 computed as x*x. */
double exprprog_eval(const ExprProg *p, const double *slots);

#endif
