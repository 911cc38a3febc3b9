/* symbolic.h - symbolic work on expression trees (core/expr.h): differentiation, simplification
 * (constant folding, 0/1 identities, collecting like terms and powers of equal factors), exact
 * structural comparison and substitution. The Lagrangian engine derives equations of motion
 * with it. Every function returns a new tree the caller frees with expr_free (NULL when out of
 * memory) and leaves its arguments unchanged unless it says it takes ownership. */
#ifndef MECHANIM_SYMBOLIC_H
#define MECHANIM_SYMBOLIC_H

#include "core/expr.h"

/* A deep copy (names unbound). */
Expr *sym_clone(const Expr *e);

/* The work budget of one sym_diff, sym_simplify or sym_expand, in steps (the default, SYM_MAX_WORK
 * of symbolic.c, is 2 x 10^6); past it the operation returns NULL. The previous limit is
 * returned. For test and fuzz harnesses that want hopeless inputs to give up sooner; 0 or less
 * restores the default. Not thread-safe: set it before any symbolic work starts. */
long sym_set_work_limit(long steps);

/* Leaf and operator builders; the operator builders take ownership of their arguments (and
 * free them when out of memory). */
Expr *sym_number(double v);
Expr *sym_name(const char *name);
Expr *sym_add(Expr *a, Expr *b);
Expr *sym_sub(Expr *a, Expr *b);
Expr *sym_mul(Expr *a, Expr *b);
Expr *sym_div(Expr *a, Expr *b);
Expr *sym_neg(Expr *a);
Expr *sym_pow(Expr *a, Expr *b);

/* d e / d var, where var is a free name (other names are constants), simplified. Functions
 * that are not differentiable everywhere (abs, min, max, floor, ceil, sign) get their
 * derivative almost everywhere (sign(u) u', 0 for the step functions). */
Expr *sym_diff(const Expr *e, const char *var);

/* A simplified equivalent of e. Takes ownership of e. */
Expr *sym_simplify(Expr *e);

/* e with products distributed over sums (and whole powers 2 to 4 of sums multiplied out),
 * then simplified, so like terms collect: the form printed on a slide. */
Expr *sym_expand(const Expr *e);

/* Replace every occurrence of the name `var` by a copy of `with`. */
Expr *sym_subst(const Expr *e, const char *var, const Expr *with);

/* 1 when the trees are the same (numbers equal, names equal), else 0. */
int sym_equal(const Expr *a, const Expr *b);

/* A total order on trees (negative, 0, positive), used to sort terms canonically. */
int sym_compare(const Expr *a, const Expr *b);

/* 1 when `var` occurs in e. */
int sym_depends(const Expr *e, const char *var);

/* 1 when e is the number v. */
int sym_is_number(const Expr *e, double v);

#endif
