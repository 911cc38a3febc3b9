/* symbolic.c - differentiation and simplification of expression trees.
 * Simplification normalises sums into sorted lists of (coefficient, monomial) terms and
 * products into sorted lists of (base, exponent) factors, so like terms collect and equal
 * factors merge; numbers fold as it goes. */
#include "core/symbolic.h"

#include "core/expr_int.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define LN10 2.30258509299404568402

/* The budget of one operation (sym_diff, sym_simplify, sym_expand). Its recursive walks count
 * the levels they enter and the steps they take; past SYM_MAX_RECURSION levels or
 * SYM_MAX_WORK steps the operation gives up and returns NULL, so no input can overflow the
 * stack (simplification re-enters itself on exponents) or run for an exponential time
 * (expansion of nested powers of sums, re-simplification of towers of powers). The walks
 * that do not re-enter (clone, compare, depends, subst) recurse once per level of a tree no
 * deeper than EXPR_TREE_MAX_DEPTH, which every builder here enforces. */
typedef struct Sym {
    int depth;  /* recursion levels entered */
    long work;  /* steps left */
    int failed; /* a limit was passed */
} Sym;

/* Every shipped Lagrangian scene and test derives within 10^5 steps per operation; 2 x 10^6
 * leaves a wide margin and keeps a hopeless input to about a tenth of a second. The fuzz
 * build (make fuzz) lowers the work budget so that hopeless inputs, which it makes often and
 * runs 10-50x slower under ASan, give up sooner; the code paths are the same. The expression
 * harness lowers it further at run time (sym_set_work_limit). */
#define SYM_MAX_RECURSION (2 * EXPR_TREE_MAX_DEPTH)
#ifndef SYM_MAX_WORK
#define SYM_MAX_WORK 2000000L
#endif

static long work_limit = SYM_MAX_WORK;

long sym_set_work_limit(long steps)
{
    long previous = work_limit;
    work_limit = steps > 0 ? steps : SYM_MAX_WORK;
    return previous;
}

static Sym sym_budget(void)
{
    return (Sym){.depth = 0, .work = work_limit, .failed = 0};
}

/* Enter one level of a walk: 0 (and failed) once a limit is passed. */
static int enter(Sym *cx)
{
    if (!cx->failed && (++cx->depth > SYM_MAX_RECURSION || --cx->work < 0))
        cx->failed = 1;
    if (cx->failed)
        cx->depth--;
    return !cx->failed;
}

static void leave(Sym *cx)
{
    cx->depth--;
}

/* Charge n steps: 0 (and failed) once the work budget is spent. */
static int charge(Sym *cx, long n)
{
    cx->work -= n;
    if (cx->work < 0)
        cx->failed = 1;
    return !cx->failed;
}

/* --- builders ------------------------------------------------------------------------------ */

/* The one constructor of this module: NULL (freeing a and b) when out of memory or when the
 * tree would be deeper than EXPR_TREE_MAX_DEPTH. */
static Expr *node(ExprOp op, int nkids, Expr *a, Expr *b)
{
    if ((nkids > 0 && !a) || (nkids > 1 && !b) || expr_depth_of(a, b) > EXPR_TREE_MAX_DEPTH) {
        expr_free(&a), expr_free(&b);
        return NULL;
    }
    Expr *e = calloc(1, sizeof *e);
    if (!e) {
        expr_free(&a), expr_free(&b);
        return NULL;
    }
    e->op = op, e->slot = -1, e->nkids = nkids;
    e->kid[0] = a, e->kid[1] = b;
    e->depth = expr_depth_of(a, b);
    return e;
}

Expr *sym_number(double v)
{
    Expr *e = node(OP_NUM, 0, NULL, NULL);
    if (e)
        e->value = v;
    return e;
}

Expr *sym_name(const char *name)
{
    Expr *e = node(OP_NAME, 0, NULL, NULL);
    if (e && !(e->name = strdup(name)))
        expr_free(&e);
    return e;
}

Expr *sym_add(Expr *a, Expr *b)
{
    return node(OP_ADD, 2, a, b);
}
Expr *sym_sub(Expr *a, Expr *b)
{
    return node(OP_SUB, 2, a, b);
}
Expr *sym_mul(Expr *a, Expr *b)
{
    return node(OP_MUL, 2, a, b);
}
Expr *sym_div(Expr *a, Expr *b)
{
    return node(OP_DIV, 2, a, b);
}
Expr *sym_neg(Expr *a)
{
    return node(OP_NEG, 1, a, NULL);
}
Expr *sym_pow(Expr *a, Expr *b)
{
    return node(OP_POW, 2, a, b);
}

static Expr *call1(int f, Expr *a)
{
    Expr *e = node(OP_CALL, 1, a, NULL);
    if (e)
        e->func = f;
    return e;
}

/* e's node alone (operator, number, name, function), without its kids. */
static Expr *copy_node(const Expr *e)
{
    Expr *c = node(e->op, 0, NULL, NULL);
    if (!c)
        return NULL;
    c->value = e->value, c->func = e->func;
    if (e->name && !(c->name = strdup(e->name)))
        expr_free(&c);
    return c;
}

/* Give c (a copy_node, owned) the kids k[0..n) (owned; NULL frees all): NULL when one is
 * missing or the tree would be deeper than EXPR_TREE_MAX_DEPTH. */
static Expr *adopt(Expr *c, int n, Expr **k)
{
    int ok = c != NULL;
    for (int i = 0; i < n; i++)
        ok &= k[i] != NULL;
    if (ok && expr_depth_of(k[0], n > 1 ? k[1] : NULL) > EXPR_TREE_MAX_DEPTH)
        ok = 0;
    if (!ok) {
        expr_free(&c);
        for (int i = 0; i < n; i++)
            expr_free(&k[i]);
        return NULL;
    }
    for (int i = 0; i < n; i++)
        c->kid[i] = k[i];
    c->nkids = n;
    c->depth = n ? expr_depth_of(k[0], n > 1 ? k[1] : NULL) : 1;
    return c;
}

/* A deep copy that adds its node count to *nodes. */
static Expr *clone_counted(const Expr *e, long *nodes)
{
    if (!e)
        return NULL;
    Expr *c = copy_node(e);
    if (!c)
        return NULL;
    ++*nodes;
    c->depth = e->depth;
    for (int i = 0; c && i < e->nkids; i++) {
        c->kid[i] = clone_counted(e->kid[i], nodes);
        c->nkids = i + 1;
        if (!c->kid[i])
            expr_free(&c);
    }
    return c;
}

Expr *sym_clone(const Expr *e)
{
    long nodes = 0;
    return clone_counted(e, &nodes);
}

/* A copy inside an operation, charged to its budget. */
static Expr *clone(Sym *cx, const Expr *e)
{
    long nodes = 0;
    Expr *c = cx->failed ? NULL : clone_counted(e, &nodes);
    if (!charge(cx, nodes))
        expr_free(&c);
    return c;
}

/* --- comparison ---------------------------------------------------------------------------- */

int sym_compare(const Expr *a, const Expr *b)
{
    if (a->op != b->op)
        return (int)a->op - (int)b->op;
    if (a->op == OP_NUM)
        return (a->value > b->value) - (a->value < b->value);
    if (a->op == OP_NAME)
        return strcmp(a->name, b->name);
    if (a->op == OP_CALL && a->func != b->func)
        return a->func - b->func;
    if (a->nkids != b->nkids)
        return a->nkids - b->nkids;
    for (int i = 0; i < a->nkids; i++) {
        int c = sym_compare(a->kid[i], b->kid[i]);
        if (c)
            return c;
    }
    return 0;
}

int sym_equal(const Expr *a, const Expr *b)
{
    return sym_compare(a, b) == 0;
}

int sym_depends(const Expr *e, const char *var)
{
    if (e->op == OP_NAME)
        return !strcmp(e->name, var);
    for (int i = 0; i < e->nkids; i++)
        if (sym_depends(e->kid[i], var))
            return 1;
    return 0;
}

int sym_is_number(const Expr *e, double v)
{
    return e && e->op == OP_NUM && e->value == v;
}

Expr *sym_subst(const Expr *e, const char *var, const Expr *with)
{
    if (e->op == OP_NAME && !strcmp(e->name, var))
        return sym_clone(with);
    Expr *k[2] = {NULL, NULL};
    for (int i = 0; i < e->nkids; i++)
        k[i] = sym_subst(e->kid[i], var, with);
    return adopt(copy_node(e), e->nkids, k);
}

/* --- differentiation ----------------------------------------------------------------------- */

#define C(e) clone(cx, e)

/* Derivative of f(u) with respect to u, for a one-argument function. */
static Expr *dcall1(Sym *cx, int f, const Expr *u)
{
    switch ((ExprFunc)f) {
    case F_SIN: return call1(F_COS, C(u));
    case F_COS: return sym_neg(call1(F_SIN, C(u)));
    case F_TAN: return sym_pow(call1(F_COS, C(u)), sym_number(-2));
    case F_ASIN:
        return sym_pow(sym_sub(sym_number(1), sym_pow(C(u), sym_number(2))), sym_number(-0.5));
    case F_ACOS:
        return sym_neg(
            sym_pow(sym_sub(sym_number(1), sym_pow(C(u), sym_number(2))), sym_number(-0.5)));
    case F_ATAN:
        return sym_pow(sym_add(sym_number(1), sym_pow(C(u), sym_number(2))), sym_number(-1));
    case F_SINH: return call1(F_COSH, C(u));
    case F_COSH: return call1(F_SINH, C(u));
    case F_TANH: return sym_pow(call1(F_COSH, C(u)), sym_number(-2));
    case F_EXP: return call1(F_EXP, C(u));
    case F_LOG: return sym_pow(C(u), sym_number(-1));
    case F_LOG10: return sym_div(sym_number(1), sym_mul(C(u), sym_number(LN10)));
    case F_SQRT: return sym_div(sym_number(0.5), call1(F_SQRT, C(u)));
    case F_ABS: return call1(F_SIGN, C(u));
    case F_ELLIPK: /* E / (k (1 - k^2)) - K / k */
        return sym_sub(sym_div(call1(F_ELLIPE, C(u)),
                               sym_mul(C(u), sym_sub(sym_number(1), sym_pow(C(u), sym_number(2))))),
                       sym_div(call1(F_ELLIPK, C(u)), C(u)));
    case F_ELLIPE: /* (E - K) / k */
        return sym_div(sym_sub(call1(F_ELLIPE, C(u)), call1(F_ELLIPK, C(u))), C(u));
    default: return sym_number(0); /* floor, ceil, sign: zero almost everywhere */
    }
}

static Expr *diff(Sym *cx, const Expr *e, const char *v);

/* Two-argument functions by their partial derivatives. */
static Expr *dcall2(Sym *cx, const Expr *e, const char *v)
{
    const Expr *a = e->kid[0], *b = e->kid[1];
    Expr *da = diff(cx, a, v), *db = diff(cx, b, v);
    Expr *r;
    switch ((ExprFunc)e->func) {
    case F_ATAN2: /* (b a' - a b') / (a^2 + b^2) */
        r = sym_div(sym_sub(sym_mul(C(b), da), sym_mul(C(a), db)),
                    sym_add(sym_pow(C(a), sym_number(2)), sym_pow(C(b), sym_number(2))));
        return r;
    case F_HYPOT: /* (a a' + b b') / hypot(a, b) */
        return sym_div(sym_add(sym_mul(C(a), da), sym_mul(C(b), db)), C(e));
    case F_POW: {
        Expr *p = sym_pow(C(a), C(b));
        r = diff(cx, p, v);
        expr_free(&p), expr_free(&da), expr_free(&db);
        return r;
    }
    default: { /* min, max: the derivative of the chosen branch, via sign(a - b) */
        Expr *s = call1(F_SIGN, sym_sub(C(a), C(b)));
        double k = e->func == F_MAX ? 0.5 : -0.5;
        Expr *half = sym_mul(sym_number(0.5), sym_add(C(da), C(db)));
        r = sym_add(half, sym_mul(sym_mul(sym_number(k), s), sym_sub(da, db)));
        return r;
    }
    }
}

static Expr *diff_node(Sym *cx, const Expr *e, const char *v)
{
    const Expr *a = e->kid[0], *b = e->kid[1];
    switch (e->op) {
    case OP_NUM: return sym_number(0);
    case OP_NAME: return sym_number(!strcmp(e->name, v));
    case OP_NEG: return sym_neg(diff(cx, a, v));
    case OP_ADD: return sym_add(diff(cx, a, v), diff(cx, b, v));
    case OP_SUB: return sym_sub(diff(cx, a, v), diff(cx, b, v));
    case OP_MUL: return sym_add(sym_mul(diff(cx, a, v), C(b)), sym_mul(C(a), diff(cx, b, v)));
    case OP_DIV: /* a'/b - a b' / b^2 */
        return sym_sub(sym_div(diff(cx, a, v), C(b)),
                       sym_div(sym_mul(C(a), diff(cx, b, v)), sym_pow(C(b), sym_number(2))));
    case OP_POW:
        if (!sym_depends(b, v)) /* b a^(b-1) a' */
            return sym_mul(sym_mul(C(b), sym_pow(C(a), sym_sub(C(b), sym_number(1)))), diff(cx, a, v));
        /* a^b (b' log a + b a'/a) */
        return sym_mul(C(e), sym_add(sym_mul(diff(cx, b, v), call1(F_LOG, C(a))),
                                     sym_div(sym_mul(C(b), diff(cx, a, v)), C(a))));
    case OP_CALL:
        if (expr_func_info[e->func].nargs == 2)
            return dcall2(cx, e, v);
        return sym_mul(dcall1(cx, e->func, a), diff(cx, a, v));
    }
    return NULL;
}

/* d e / d v, within the budget. */
static Expr *diff(Sym *cx, const Expr *e, const char *v)
{
    if (!enter(cx))
        return NULL;
    Expr *r = diff_node(cx, e, v);
    leave(cx);
    if (cx->failed)
        expr_free(&r);
    return r;
}

static Expr *simp(Sym *cx, Expr *e);

Expr *sym_diff(const Expr *e, const char *var)
{
    Sym cx = sym_budget();
    Expr *d = diff(&cx, e, var);
    return simp(&cx, d);
}

/* --- simplification ------------------------------------------------------------------------ */

/* A product as coef * prod(base_i ^ exp_i), bases sorted, each base once. */
typedef struct Factor {
    Expr *base;
    Expr *exp;
} Factor;

typedef struct Product {
    double coef;
    Factor *f;
    int n, cap;
    int oom;
} Product;

/* A sum as the list of its terms coef_i * mono_i (mono NULL: a pure number). */
typedef struct Term {
    double coef;
    Expr *mono;
} Term;

typedef struct Sum {
    Term *t;
    int n, cap;
    int oom;
} Sum;

static Expr *simp(Sym *cx, Expr *e);

/* Add base^exp (both owned) to the product, merging an equal base. */
static void product_put(Sym *cx, Product *p, Expr *base, Expr *exp)
{
    if (!base || !exp) {
        expr_free(&base), expr_free(&exp);
        p->oom = 1;
        return;
    }
    if (!charge(cx, p->n)) {
        expr_free(&base), expr_free(&exp);
        p->oom = 1;
        return;
    }
    for (int i = 0; i < p->n; i++) {
        if (sym_equal(p->f[i].base, base)) {
            p->f[i].exp = simp(cx, sym_add(p->f[i].exp, exp));
            expr_free(&base);
            if (!p->f[i].exp)
                p->oom = 1;
            return;
        }
    }
    if (p->n == p->cap) {
        int cap = p->cap ? 2 * p->cap : 8;
        Factor *f = realloc(p->f, (size_t)cap * sizeof *f);
        if (!f) {
            expr_free(&base), expr_free(&exp);
            p->oom = 1;
            return;
        }
        p->f = f, p->cap = cap;
    }
    p->f[p->n++] = (Factor){base, exp};
}

static void product_collect(Sym *cx, Product *p, const Expr *e, double k);

/* Multiply the product by e^k (e borrowed, already simplified). */
static void product_collect_node(Sym *cx, Product *p, const Expr *e, double k)
{
    if (e->op == OP_NUM) {
        p->coef *= pow(e->value, k);
    } else if (e->op == OP_NEG) {
        p->coef *= pow(-1.0, k);
        product_collect(cx, p, e->kid[0], k);
    } else if (e->op == OP_MUL) {
        product_collect(cx, p, e->kid[0], k);
        product_collect(cx, p, e->kid[1], k);
    } else if (e->op == OP_DIV) {
        product_collect(cx, p, e->kid[0], k);
        product_collect(cx, p, e->kid[1], -k);
    } else if (e->op == OP_POW && k == floor(k) && e->kid[1]->op == OP_NUM) {
        /* (a^b)^k = a^(b k) for a whole k; (x^2)^0.5 is |x|, so a fractional k stays outside */
        product_collect(cx, p, e->kid[0], k * e->kid[1]->value);
    } else if (e->op == OP_POW && k == floor(k)) {
        product_put(cx, p, clone(cx, e->kid[0]),
                    simp(cx, sym_mul(sym_number(k), clone(cx, e->kid[1]))));
    } else {
        product_put(cx, p, clone(cx, e), sym_number(k));
    }
}

static void product_collect(Sym *cx, Product *p, const Expr *e, double k)
{
    if (!enter(cx)) {
        p->oom = 1;
        return;
    }
    product_collect_node(cx, p, e, k);
    leave(cx);
}

/* Display rank: constants and parameters first, then functions, then velocities and
 * accelerations (names ending in primes), so "m*cos(theta)*x''" reads as on a slide. */
static int rank(const Expr *e)
{
    if (e->op == OP_NAME)
        return strchr(e->name, '\'') ? 3 - (int)(strchr(e->name, '\'')[1] == '\'') : 0;
    if (e->op == OP_CALL)
        return 1;
    int r = 0;
    for (int i = 0; i < e->nkids; i++) { /* once per kid: twice made it 2^depth */
        int k = rank(e->kid[i]);
        r = r > k ? r : k;
    }
    return r;
}

static int factor_cmp(const void *a, const void *b)
{
    const Expr *x = ((const Factor *)a)->base, *y = ((const Factor *)b)->base;
    int rx = rank(x), ry = rank(y);
    return rx != ry ? rx - ry : sym_compare(x, y);
}

/* Rebuild prod(base^exp) without the coefficient (NULL for an empty product). */
static Expr *product_monomial(Product *p)
{
    if (p->n > 1) /* qsort wants a valid array even for no elements */
        qsort(p->f, (size_t)p->n, sizeof *p->f, factor_cmp);
    Expr *m = NULL;
    for (int i = 0; i < p->n; i++) {
        Expr *b = p->f[i].base, *x = p->f[i].exp;
        p->f[i].base = p->f[i].exp = NULL;
        Expr *fct;
        if (sym_is_number(x, 0)) {
            expr_free(&b), expr_free(&x);
            continue;
        }
        if (sym_is_number(x, 1))
            fct = b, expr_free(&x);
        else
            fct = sym_pow(b, x);
        m = m ? sym_mul(m, fct) : fct;
        if (!m)
            p->oom = 1;
    }
    return m;
}

static void product_free(Product *p)
{
    for (int i = 0; i < p->n; i++)
        expr_free(&p->f[i].base), expr_free(&p->f[i].exp);
    free(p->f);
}

/* Split a simplified e into coef * monomial (a number divisor folds into the coefficient). */
static double split_term(Sym *cx, const Expr *e, Expr **mono, int *oom)
{
    Product p = {.coef = 1};
    product_collect(cx, &p, e, 1);
    *mono = p.coef != 0 ? product_monomial(&p) : NULL;
    *oom |= p.oom;
    product_free(&p);
    return p.coef;
}

static void sum_put(Sym *cx, Sum *s, double coef, Expr *mono)
{
    if (coef == 0 || !charge(cx, s->n)) {
        s->oom |= cx->failed;
        expr_free(&mono);
        return;
    }
    for (int i = 0; i < s->n; i++) {
        int same =
            (!mono && !s->t[i].mono) || (mono && s->t[i].mono && sym_equal(mono, s->t[i].mono));
        if (same) {
            s->t[i].coef += coef;
            expr_free(&mono);
            return;
        }
    }
    if (s->n == s->cap) {
        int cap = s->cap ? 2 * s->cap : 8;
        Term *t = realloc(s->t, (size_t)cap * sizeof *t);
        if (!t) {
            expr_free(&mono);
            s->oom = 1;
            return;
        }
        s->t = t, s->cap = cap;
    }
    s->t[s->n++] = (Term){coef, mono};
}

static void sum_collect(Sym *cx, Sum *s, const Expr *e, double k);

/* Add k * e (e borrowed, simplified) to the sum. */
static void sum_collect_node(Sym *cx, Sum *s, const Expr *e, double k)
{
    if (e->op == OP_ADD || e->op == OP_SUB) {
        sum_collect(cx, s, e->kid[0], k);
        sum_collect(cx, s, e->kid[1], e->op == OP_SUB ? -k : k);
    } else if (e->op == OP_NEG) {
        sum_collect(cx, s, e->kid[0], -k);
    } else {
        Expr *mono;
        double c = split_term(cx, e, &mono, &s->oom);
        sum_put(cx, s, k * c, mono);
    }
}

static void sum_collect(Sym *cx, Sum *s, const Expr *e, double k)
{
    if (!enter(cx)) {
        s->oom = 1;
        return;
    }
    sum_collect_node(cx, s, e, k);
    leave(cx);
}

/* 2 when e holds an acceleration (x''), 1 a velocity, else 0. */
static int order_of(const Expr *e)
{
    if (e->op == OP_NAME) {
        const char *q = strchr(e->name, '\'');
        return q ? (q[1] == '\'' ? 2 : 1) : 0;
    }
    int r = 0;
    for (int i = 0; i < e->nkids; i++) { /* once per kid: twice made it 2^depth */
        int k = order_of(e->kid[i]);
        r = r > k ? r : k;
    }
    return r;
}

/* Terms with accelerations first, then velocities, then the rest; the number last. */
static int term_cmp(const void *a, const void *b)
{
    const Term *x = a, *y = b;
    if (!x->mono || !y->mono)
        return (!x->mono) - (!y->mono);
    int ox = order_of(x->mono), oy = order_of(y->mono);
    return ox != oy ? oy - ox : sym_compare(x->mono, y->mono);
}

/* c * m, with c = +-1 folded away and a simple fraction c = p/q shown as (p m)/q. */
static Expr *scaled(double c, Expr *m)
{
    if (!m)
        return sym_number(c);
    if (c == 1)
        return m;
    if (c == -1)
        return sym_neg(m);
    for (int q = 2; q <= 12 && c != floor(c); q++) {
        double p = c * q;
        if (fabs(p - nearbyint(p)) < 1e-12 * fabs(p) && fabs(p) < 1e6) {
            p = nearbyint(p);
            Expr *top = p == 1 ? m : p == -1 ? sym_neg(m) : sym_mul(sym_number(p), m);
            return sym_div(top, sym_number(q));
        }
    }
    return sym_mul(sym_number(c), m);
}

/* Rebuild the sum: positive terms added, negative ones subtracted. */
static Expr *sum_build(Sum *s)
{
    if (s->n > 1) /* qsort wants a valid array even for no elements */
        qsort(s->t, (size_t)s->n, sizeof *s->t, term_cmp);
    Expr *r = NULL;
    for (int i = 0; i < s->n; i++) {
        double c = s->t[i].coef;
        Expr *m = s->t[i].mono;
        s->t[i].mono = NULL;
        if (c == 0) {
            expr_free(&m);
            continue;
        }
        if (!r)
            r = c < 0 && m ? sym_neg(scaled(-c, m)) : scaled(c, m);
        else if (c < 0)
            r = sym_sub(r, scaled(-c, m));
        else
            r = sym_add(r, scaled(c, m));
        if (!r)
            s->oom = 1;
    }
    return r ? r : sym_number(0);
}

static Expr *simp_sum(Sym *cx, Expr *e)
{
    Sum s = {0};
    sum_collect(cx, &s, e, 1);
    expr_free(&e);
    Expr *r = s.oom ? NULL : sum_build(&s);
    for (int i = 0; i < s.n; i++)
        expr_free(&s.t[i].mono);
    free(s.t);
    return r;
}

static Expr *simp_product(Sym *cx, Expr *e)
{
    Expr *mono;
    int oom = 0;
    double c = split_term(cx, e, &mono, &oom);
    expr_free(&e);
    if (oom) {
        expr_free(&mono);
        return NULL;
    }
    return c == 0 ? (expr_free(&mono), sym_number(0)) : scaled(c, mono);
}

/* Fold a call whose arguments are all numbers. */
static Expr *fold_call(Expr *e)
{
    for (int i = 0; i < e->nkids; i++)
        if (e->kid[i]->op != OP_NUM)
            return e;
    double v = expr_eval(e, NULL);
    expr_free(&e);
    return sym_number(v);
}

static Expr *simp_node(Sym *cx, Expr *e)
{
    Expr *k[2] = {NULL, NULL};
    int n = e->nkids;
    for (int i = 0; i < n; i++) {
        k[i] = simp(cx, e->kid[i]);
        e->kid[i] = NULL;
    }
    e->nkids = 0;
    e = adopt(e, n, k); /* simplified kids may be deeper */
    if (!e)
        return NULL;
    switch (e->op) {
    case OP_NUM:
    case OP_NAME: return e;
    case OP_NEG:
    case OP_ADD:
    case OP_SUB: return simp_sum(cx, e);
    case OP_MUL:
    case OP_DIV:
    case OP_POW: {
        Expr *p = simp_product(cx, e);
        return p ? simp_sum(cx, p) : NULL;
    }
    case OP_CALL: return fold_call(e);
    }
    return e;
}

/* A simplified equivalent of e (owned), within the budget. */
static Expr *simp(Sym *cx, Expr *e)
{
    if (!e)
        return NULL;
    if (!enter(cx)) {
        expr_free(&e);
        return NULL;
    }
    Expr *r = simp_node(cx, e);
    leave(cx);
    if (cx->failed)
        expr_free(&r);
    return r;
}

Expr *sym_simplify(Expr *e)
{
    Sym cx = sym_budget();
    return simp(&cx, e);
}

/* --- expansion ----------------------------------------------------------------------------- */

static Expr *distribute(Sym *cx, Expr *a, Expr *b);

/* Distribute a product over the sums among its two (expanded) factors. */
static Expr *distribute_node(Sym *cx, Expr *a, Expr *b)
{
    if (!a || !b) {
        expr_free(&a), expr_free(&b);
        return NULL;
    }
    if (a->op == OP_ADD || a->op == OP_SUB) {
        ExprOp op = a->op;
        Expr *l = a->kid[0], *r = a->kid[1];
        a->kid[0] = a->kid[1] = NULL;
        expr_free(&a);
        Expr *b2 = clone(cx, b);
        return node(op, 2, distribute(cx, l, b), distribute(cx, r, b2));
    }
    if (b->op == OP_ADD || b->op == OP_SUB)
        return distribute(cx, b, a);
    return sym_mul(a, b);
}

static Expr *distribute(Sym *cx, Expr *a, Expr *b)
{
    if (!enter(cx)) {
        expr_free(&a), expr_free(&b);
        return NULL;
    }
    Expr *r = distribute_node(cx, a, b);
    leave(cx);
    return r;
}

static Expr *expand(Sym *cx, const Expr *e);

static Expr *expand_node(Sym *cx, const Expr *e)
{
    switch (e->op) {
    case OP_MUL: return distribute(cx, expand(cx, e->kid[0]), expand(cx, e->kid[1]));
    case OP_DIV: return distribute(cx, expand(cx, e->kid[0]),
                          sym_pow(expand(cx, e->kid[1]), sym_number(-1)));
    case OP_POW: {
        const Expr *k = e->kid[1];
        int whole =
            k->op == OP_NUM && k->value >= 2 && k->value <= 4 && k->value == floor(k->value);
        Expr *base = expand(cx, e->kid[0]);
        if (!whole || !base || (base->op != OP_ADD && base->op != OP_SUB))
            return sym_pow(base, clone(cx, k));
        Expr *r = clone(cx, base);
        for (int i = 1; i < (int)k->value; i++)
            r = distribute(cx, r, clone(cx, base));
        expr_free(&base);
        return r;
    }
    default: {
        Expr *k[2] = {NULL, NULL};
        for (int i = 0; i < e->nkids; i++)
            k[i] = expand(cx, e->kid[i]);
        return adopt(copy_node(e), e->nkids, k);
    }
    }
}

/* e expanded, within the budget. */
static Expr *expand(Sym *cx, const Expr *e)
{
    if (!enter(cx))
        return NULL;
    Expr *r = expand_node(cx, e);
    leave(cx);
    if (cx->failed)
        expr_free(&r);
    return r;
}

Expr *sym_expand(const Expr *e)
{
    Sym cx = sym_budget();
    Expr *x = expand(&cx, e);
    return simp(&cx, x);
}
