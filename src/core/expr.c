/* expr.c - recursive-descent parser, name binding and tree evaluation for expr.h.
 * The parser keeps its cursor in a local struct (no globals), so it is re-entrant. */
#include "core/expr.h"
#include "core/expr_int.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define EXPR_PI 3.14159265358979323846

const ExprFuncInfo expr_func_info[] = {
    [F_SIN] = {"sin", 1},     [F_COS] = {"cos", 1},     [F_TAN] = {"tan", 1},
    [F_ASIN] = {"asin", 1},   [F_ACOS] = {"acos", 1},   [F_ATAN] = {"atan", 1},
    [F_ATAN2] = {"atan2", 2}, [F_SINH] = {"sinh", 1},   [F_COSH] = {"cosh", 1},
    [F_TANH] = {"tanh", 1},   [F_EXP] = {"exp", 1},     [F_LOG] = {"log", 1},
    [F_LOG10] = {"log10", 1}, [F_SQRT] = {"sqrt", 1},   [F_ABS] = {"abs", 1},
    [F_MIN] = {"min", 2},     [F_MAX] = {"max", 2},     [F_POW] = {"pow", 2},
    [F_HYPOT] = {"hypot", 2}, [F_FLOOR] = {"floor", 1}, [F_CEIL] = {"ceil", 1},
    [F_SIGN] = {"sign", 1},   [F_ELLIPK] = {"ellipk", 1}, [F_ELLIPE] = {"ellipe", 1},
};

/* The complete elliptic integrals of the first (which 0) and second kind of modulus k, by the
 * arithmetic-geometric mean: a0 = 1, b0 = sqrt(1 - k^2), c0 = k; K = pi / (2 a_n) and
 * E = K (1 - sum 2^(n-1) c_n^2), converging quadratically (to rounding in about 6 rounds for
 * k < 0.99999). K(1) is infinite; |k| > 1 gives NaN. */
static double elliptic(double k, int which)
{
    if (!(fabs(k) <= 1))
        return NAN;
    if (fabs(k) == 1)
        return which ? 1 : INFINITY;
    double a = 1, b = sqrt(1 - k * k), c = k, sum = 0.5 * c * c, w = 0.5;
    for (int i = 0; i < 40 && fabs(a - b) > 1e-16 * a; i++) {
        double an = 0.5 * (a + b);
        c = 0.5 * (a - b), b = sqrt(a * b), a = an, w *= 2;
        sum += w * c * c;
    }
    double K = EXPR_PI / (2 * a);
    return which ? K * (1 - sum) : K;
}

/* Parser state: the text, the cursor, the nesting depth, and the first error. */
typedef struct Parser {
    const char *src;
    const char *p;
    char *err;
    size_t errsz;
    int failed;
    int depth; /* recursion levels entered (parentheses, signs, calls, exponents) */
} Parser;

static Expr *parse_expr(Parser *ps);

static void fail(Parser *ps, const char *msg)
{
    if (ps->failed)
        return;
    ps->failed = 1;
    snprintf(ps->err, ps->errsz, "column %d: %s", (int)(ps->p - ps->src) + 1, msg);
}

static void fail_depth(Parser *ps)
{
    char msg[64];
    snprintf(msg, sizeof msg, "expression nested deeper than %d levels", EXPR_MAX_DEPTH);
    fail(ps, msg);
}

/* Enter one level of recursion; 0 (and the error) past EXPR_MAX_DEPTH. */
static int enter(Parser *ps)
{
    if (++ps->depth <= EXPR_MAX_DEPTH)
        return 1;
    fail_depth(ps);
    return 0;
}

/* A node of e's kind is complete: NULL (freeing it) when its tree is too deep. */
static Expr *check_depth(Parser *ps, Expr *e)
{
    if (e && e->depth > EXPR_MAX_DEPTH) {
        fail_depth(ps);
        expr_free(&e);
    }
    return e;
}

static void skip_space(Parser *ps)
{
    while (isspace((unsigned char)*ps->p))
        ps->p++;
}

static Expr *node(ExprOp op)
{
    Expr *e = calloc(1, sizeof *e);
    if (e) {
        e->op = op;
        e->slot = -1;
        e->depth = 1;
    }
    return e;
}

static Expr *binary(Parser *ps, ExprOp op, Expr *a, Expr *b)
{
    Expr *e = (a && b) ? node(op) : NULL;
    if (!e) {
        expr_free(&a);
        expr_free(&b);
        return NULL;
    }
    e->nkids = 2;
    e->kid[0] = a;
    e->kid[1] = b;
    e->depth = expr_depth_of(a, b);
    return check_depth(ps, e);
}

static Expr *number(Parser *ps)
{
    char *end;
    if (ps->p[0] == '0' && (ps->p[1] == 'x' || ps->p[1] == 'X')) {
        fail(ps, "hexadecimal numbers are not accepted");
        return NULL;
    }
    double v = strtod(ps->p, &end);
    if (end == ps->p) {
        fail(ps, "expected a number");
        return NULL;
    }
    ps->p = end;
    Expr *e = node(OP_NUM);
    if (e)
        e->value = v;
    return e;
}

static int find_func(const char *name)
{
    for (int i = 0; i < EXPR_N_FUNCS; i++)
        if (!strcmp(expr_func_info[i].name, name))
            return i;
    return -1;
}

/* Parse "(" args ")" after a function name. */
static Expr *call(Parser *ps, const char *name)
{
    int f = find_func(name);
    if (f < 0) {
        char msg[96];
        snprintf(msg, sizeof msg, "unknown function '%s'", name);
        fail(ps, msg);
        return NULL;
    }
    Expr *e = node(OP_CALL);
    if (!e)
        return NULL;
    e->func = f;
    ps->p++; /* '(' */
    for (;;) {
        skip_space(ps);
        if (*ps->p == ')' && e->nkids == 0)
            break;
        Expr *arg = enter(ps) ? parse_expr(ps) : NULL;
        ps->depth--;
        if (!arg || e->nkids == 2) {
            expr_free(&arg);
            if (e->nkids == 2)
                fail(ps, "too many arguments");
            expr_free(&e);
            return NULL;
        }
        e->kid[e->nkids++] = arg;
        skip_space(ps);
        if (*ps->p != ',')
            break;
        ps->p++;
    }
    if (*ps->p != ')') {
        fail(ps, "expected ')' after the arguments");
        expr_free(&e);
        return NULL;
    }
    ps->p++;
    if (e->nkids != expr_func_info[f].nargs) {
        char msg[96];
        snprintf(msg, sizeof msg, "%s() takes %d argument%s", name, expr_func_info[f].nargs,
                 expr_func_info[f].nargs == 1 ? "" : "s");
        fail(ps, msg);
        expr_free(&e);
    }
    if (e)
        e->depth = expr_depth_of(e->kid[0], e->kid[1]);
    return check_depth(ps, e);
}

/* A name: a constant, a function call, or a free name. */
static Expr *name_or_call(Parser *ps)
{
    const char *start = ps->p;
    while (isalnum((unsigned char)*ps->p) || *ps->p == '_')
        ps->p++;
    /* a time derivative: x' and x'' (Lagrangian coordinates' velocities and accelerations) */
    while (*ps->p == '\'')
        ps->p++;
    size_t len = (size_t)(ps->p - start);
    char name[64];
    if (len >= sizeof name) {
        fail(ps, "name too long");
        return NULL;
    }
    memcpy(name, start, len);
    name[len] = 0;
    skip_space(ps);
    if (*ps->p == '(')
        return call(ps, name);
    Expr *e = node(OP_NUM);
    if (!e)
        return NULL;
    if (!strcmp(name, "pi")) {
        e->value = EXPR_PI;
    } else if (!strcmp(name, "deg")) {
        e->value = EXPR_PI / 180.0;
    } else {
        e->op = OP_NAME;
        e->name = strdup(name);
        if (!e->name)
            expr_free(&e);
    }
    return e;
}

static Expr *atom(Parser *ps)
{
    skip_space(ps);
    char c = *ps->p;
    if (isdigit((unsigned char)c) || (c == '.' && isdigit((unsigned char)ps->p[1])))
        return number(ps);
    if (isalpha((unsigned char)c) || c == '_')
        return name_or_call(ps);
    if (c == '(') {
        ps->p++;
        Expr *e = enter(ps) ? parse_expr(ps) : NULL;
        ps->depth--;
        skip_space(ps);
        if (e && *ps->p != ')') {
            fail(ps, "expected ')'");
            expr_free(&e);
        }
        if (e)
            ps->p++;
        return e;
    }
    fail(ps, c ? "unexpected character" : "unexpected end of expression");
    return NULL;
}

static Expr *unary(Parser *ps);

static Expr *power(Parser *ps)
{
    Expr *base = atom(ps);
    skip_space(ps);
    if (!base || *ps->p != '^')
        return base;
    ps->p++;
    Expr *exponent = enter(ps) ? unary(ps) : NULL;
    ps->depth--;
    return binary(ps, OP_POW, base, exponent);
}

static Expr *unary(Parser *ps)
{
    skip_space(ps);
    while (*ps->p == '+') { /* a plus sign changes nothing: no node, no recursion */
        ps->p++;
        skip_space(ps);
    }
    if (*ps->p != '-')
        return power(ps);
    ps->p++;
    Expr *a = enter(ps) ? unary(ps) : NULL;
    ps->depth--;
    Expr *e = a ? node(OP_NEG) : NULL;
    if (!e) {
        expr_free(&a);
        return NULL;
    }
    e->nkids = 1;
    e->kid[0] = a;
    e->depth = expr_depth_of(a, NULL);
    return check_depth(ps, e);
}

static Expr *term(Parser *ps)
{
    Expr *e = unary(ps);
    for (;;) {
        skip_space(ps);
        char c = *ps->p;
        if (!e || (c != '*' && c != '/'))
            return e;
        ps->p++;
        e = binary(ps, c == '*' ? OP_MUL : OP_DIV, e, unary(ps));
    }
}

static Expr *parse_expr(Parser *ps)
{
    Expr *e = term(ps);
    for (;;) {
        skip_space(ps);
        char c = *ps->p;
        if (!e || (c != '+' && c != '-'))
            return e;
        ps->p++;
        e = binary(ps, c == '+' ? OP_ADD : OP_SUB, e, term(ps));
    }
}

int expr_parse(const char *src, Expr **out, char *err, size_t errsz)
{
    Parser ps = {.src = src, .p = src, .err = err, .errsz = errsz};
    *out = NULL;
    Expr *e = parse_expr(&ps);
    skip_space(&ps);
    if (e && *ps.p) {
        fail(&ps, *ps.p == ')' ? "unbalanced ')'" : "unexpected text after the expression");
        expr_free(&e);
    }
    if (!e) {
        if (!ps.failed)
            snprintf(err, errsz, "out of memory");
        return ps.failed ? -EINVAL : -ENOMEM;
    }
    *out = e;
    return 0;
}

void expr_free(Expr **e)
{
    if (!e || !*e)
        return;
    for (int i = 0; i < (*e)->nkids; i++)
        expr_free(&(*e)->kid[i]);
    free((*e)->name);
    free(*e);
    *e = NULL;
}

int expr_bind(Expr *e, ExprResolveFn resolve, void *ctx, char *err, size_t errsz)
{
    if (e->op == OP_NAME) {
        e->slot = resolve(ctx, e->name);
        if (e->slot < 0) {
            snprintf(err, errsz, "unknown name '%s'", e->name);
            return -ENOENT;
        }
    }
    for (int i = 0; i < e->nkids; i++) {
        int rc = expr_bind(e->kid[i], resolve, ctx, err, errsz);
        if (rc < 0)
            return rc;
    }
    return 0;
}

static double call_eval(int f, double a, double b)
{
    switch ((ExprFunc)f) {
    case F_SIN: return sin(a);
    case F_COS: return cos(a);
    case F_TAN: return tan(a);
    case F_ASIN: return asin(a);
    case F_ACOS: return acos(a);
    case F_ATAN: return atan(a);
    case F_ATAN2: return atan2(a, b);
    case F_SINH: return sinh(a);
    case F_COSH: return cosh(a);
    case F_TANH: return tanh(a);
    case F_EXP: return exp(a);
    case F_LOG: return log(a);
    case F_LOG10: return log10(a);
    case F_SQRT: return sqrt(a);
    case F_ABS: return fabs(a);
    case F_MIN: return fmin(a, b);
    case F_MAX: return fmax(a, b);
    case F_POW: return pow(a, b);
    case F_HYPOT: return hypot(a, b);
    case F_FLOOR: return floor(a);
    case F_CEIL: return ceil(a);
    case F_SIGN: return (a > 0) - (a < 0);
    case F_ELLIPK: return elliptic(a, 0);
    case F_ELLIPE: return elliptic(a, 1);
    }
    return NAN;
}

double expr_eval(const Expr *e, const double *slots)
{
    double a = e->nkids > 0 ? expr_eval(e->kid[0], slots) : 0;
    double b = e->nkids > 1 ? expr_eval(e->kid[1], slots) : 0;
    switch (e->op) {
    case OP_NUM: return e->value;
    case OP_NAME: return e->slot >= 0 && slots ? slots[e->slot] : NAN;
    case OP_NEG: return -a;
    case OP_ADD: return a + b;
    case OP_SUB: return a - b;
    case OP_MUL: return a * b;
    case OP_DIV: return a / b;
    case OP_POW: return pow(a, b);
    case OP_CALL: return call_eval(e->func, a, b);
    }
    return NAN;
}

/* The distinct names of a tree, in first-appearance order (borrowed from the tree), with a
 * hash set of their indices (open addressing, size a power of two at least twice n). */
typedef struct NameList {
    const char **name;
    int n, cap;
    int *set, setsz; /* index + 1 into name, 0 = empty */
    int oom;
} NameList;

static unsigned name_hash(const char *s)
{
    unsigned h = 2166136261u; /* FNV-1a */
    for (; *s; s++)
        h = (h ^ (unsigned char)*s) * 16777619u;
    return h;
}

/* The set slot holding `name`, or the empty slot where it would go. */
static int *names_slot(NameList *l, const char *name)
{
    unsigned mask = (unsigned)l->setsz - 1, i = name_hash(name) & mask;
    while (l->set[i] && strcmp(l->name[l->set[i] - 1], name))
        i = (i + 1) & mask;
    return &l->set[i];
}

/* Grow the list and the set so one more name fits; 0 when out of memory. */
static int names_grow(NameList *l)
{
    if (l->n < l->cap)
        return 1;
    int cap = l->cap ? 2 * l->cap : 16;
    const char **k = realloc(l->name, (size_t)cap * sizeof *k);
    int *set = calloc(2 * (size_t)cap, sizeof *set);
    if (k)
        l->name = k;
    if (!k || !set) {
        free(set);
        return 0;
    }
    free(l->set);
    l->set = set, l->setsz = 2 * cap, l->cap = cap;
    for (int i = 0; i < l->n; i++)
        *names_slot(l, l->name[i]) = i + 1;
    return 1;
}

static void names_add(NameList *l, const char *name)
{
    if (l->oom || (l->set && *names_slot(l, name)))
        return;
    if (!names_grow(l)) {
        l->oom = 1;
        return;
    }
    l->name[l->n++] = name;
    *names_slot(l, name) = l->n;
}

/* Collect the names of e (recursion: one frame per level of a tree <= EXPR_TREE_MAX_DEPTH). */
static void names_walk(const Expr *e, NameList *l)
{
    if (e->op == OP_NAME)
        names_add(l, e->name);
    for (int i = 0; i < e->nkids; i++)
        names_walk(e->kid[i], l);
}

/* The fallback when out of memory: fn for every occurrence, repeats included. */
static void names_each(const Expr *e, void (*fn)(void *, const char *), void *ctx)
{
    if (e->op == OP_NAME)
        fn(ctx, e->name);
    for (int i = 0; i < e->nkids; i++)
        names_each(e->kid[i], fn, ctx);
}

/* fn runs after the walk, not inside it, so a callback that evaluates other trees (scope.c's
 * dependencies) does not stack its walks on top of this one's. */
void expr_names(const Expr *e, void (*fn)(void *ctx, const char *name), void *ctx)
{
    NameList l = {0};
    names_walk(e, &l);
    if (l.oom)
        names_each(e, fn, ctx);
    else
        for (int i = 0; i < l.n; i++)
            fn(ctx, l.name[i]);
    free(l.name);
    free(l.set);
}

int expr_is_constant(const Expr *e)
{
    if (e->op == OP_NAME)
        return 0;
    for (int i = 0; i < e->nkids; i++)
        if (!expr_is_constant(e->kid[i]))
            return 0;
    return 1;
}

int expr_eval_constant(const char *src, double *value, char *err, size_t errsz)
{
    Expr *e;
    int rc = expr_parse(src, &e, err, errsz);
    if (rc < 0)
        return rc;
    if (!expr_is_constant(e)) {
        snprintf(err, errsz, "a constant is needed here, not names");
        expr_free(&e);
        return -EINVAL;
    }
    *value = expr_eval(e, NULL);
    expr_free(&e);
    return 0;
}
