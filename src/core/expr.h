/* expr.h - the project's small expression language: parse text to a tree, bind names to value
 * slots, evaluate. Used for every numeric value in a scene (`2*pi`, `sqrt(GM/a)`, `30*deg`) and
 * for plot axes; the tree is kept explicit so that symbolic differentiation can work on it.
 *
 * Grammar:  expr := term (('+' | '-') term)* ; term := unary (('*' | '/') unary)* ;
 *           unary := ('-' | '+') unary | power ; power := atom ('^' unary)?   (right-assoc.)
 *           atom := number | name | name '(' args ')' | '(' expr ')'
 * A name may end in primes, x' and x'', the time derivatives of a coordinate x.
 * Built-in constants: pi, deg (= pi/180). Functions: sin cos tan asin acos atan atan2 sinh cosh
 * tanh exp log log10 sqrt abs min max pow hypot floor ceil sign. */
#ifndef MECHANIM_EXPR_H
#define MECHANIM_EXPR_H

#include <stddef.h>

/* The deepest expression the parser accepts: 256 levels. Each parenthesis, unary sign, function
 * call, '^' and each operator of a chain counts one level, so a flat sum a+b+c+... (a
 * left-nested tree) may hold at most 256 terms. Every walk over a tree (parse, bind, evaluate,
 * print, compile, differentiate, simplify) recurses at most a few frames per level, so the
 * limit keeps them all to well under 1 MiB of stack (tests/unit/test_robust.c runs them at the
 * limit on a 1 MiB thread), far below the default 8 MiB stack and the fuzzers'. Deeper text
 * fails with "column C: expression nested deeper than 256 levels". */
#define EXPR_MAX_DEPTH 256

/* The deepest tree any module builds: symbolic work (core/symbolic.h) may deepen a parsed tree
 * (a derivative is up to about three times as deep), so its builders allow this fixed multiple
 * of EXPR_MAX_DEPTH and fail past it. */
#define EXPR_TREE_MAX_DEPTH (4 * EXPR_MAX_DEPTH)

typedef struct Expr Expr; /* opaque tree */

/* Parse `src`. On success *out owns a tree (free with expr_free) and 0 is returned; on error a
 * negative code and a message such as "column 7: expected ')'" in err. */
int expr_parse(const char *src, Expr **out, char *err, size_t errsz);

/* Free a tree and set *e to NULL. Safe on NULL. */
void expr_free(Expr **e);

/* Resolve a free name to a slot index >= 0, or return -1 if the name is unknown. */
typedef int (*ExprResolveFn)(void *ctx, const char *name);

/* Give every free name of `e` its slot via `resolve`. Returns 0, or -ENOENT with
 * "unknown name 'foo'" in err. A tree may be re-bound. */
int expr_bind(Expr *e, ExprResolveFn resolve, void *ctx, char *err, size_t errsz);

/* Evaluate a bound tree with slot values `slots`. NaN for domain errors (sqrt(-1)). */
double expr_eval(const Expr *e, const double *slots);

/* Call fn(ctx, name) for each distinct free name in `e` (first-appearance order). */
void expr_names(const Expr *e, void (*fn)(void *ctx, const char *name), void *ctx);

/* 1 when the tree refers to no names (only numbers, constants and functions). */
int expr_is_constant(const Expr *e);

/* Evaluate `src` with no names allowed (a literal like "2*pi/3"). Returns 0 or negative. */
int expr_eval_constant(const char *src, double *value, char *err, size_t errsz);

#endif
