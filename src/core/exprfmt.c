/* exprfmt.c - printing expression trees as plain text or LaTeX, by operator precedence. */
#include "core/exprfmt.h"

#include "core/expr_int.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h> /* strtol, strtod: exponents, rounded values */
#include <string.h>

/* An output buffer that counts what it would have needed. */
typedef struct Out {
    char *buf;
    size_t n, len;
    int latex;
} Out;

static void put(Out *o, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    size_t room = o->len < o->n ? o->n - o->len : 0;
    int k = vsnprintf(room ? o->buf + o->len : NULL, room, fmt, ap);
    va_end(ap);
    if (k > 0)
        o->len += (size_t)k;
}

enum { P_SUM = 1, P_NEG = 2, P_PRODUCT = 3, P_POWER = 4, P_ATOM = 5 };

static int prec(const Expr *e)
{
    switch (e->op) {
    case OP_ADD:
    case OP_SUB: return P_SUM;
    case OP_NEG: return P_NEG;
    case OP_MUL:
    case OP_DIV: return P_PRODUCT;
    case OP_POW: return P_POWER;
    case OP_NUM: return e->value < 0 ? P_NEG : P_ATOM;
    default: return P_ATOM;
    }
}

static void emit(Out *o, const Expr *e, int min_prec);

static void number(Out *o, double v)
{
    if (v == floor(v) && fabs(v) < 1e15)
        put(o, "%.0f", v);
    else
        put(o, "%.6g", v);
}

static const char *const greek[] = {"alpha", "beta",  "gamma", "delta",  "epsilon", "zeta",   "eta",
                                    "theta", "iota",  "kappa", "lambda", "mu",      "nu",     "xi",
                                    "pi",    "rho",   "sigma", "tau",    "upsilon", "phi",    "chi",
                                    "psi",   "omega", "Gamma", "Delta",  "Theta",   "Lambda", "Xi",
                                    "Pi",    "Sigma", "Phi",   "Psi",    "Omega",   NULL};

/* A LaTeX name: primes as dots, a Greek stem as its letter, a trailing part as subscript. */
static void latex_name(Out *o, const char *name)
{
    char stem[64 + 2]; /* a stem of at most 63 characters, and room to open the subscript */
    size_t n = strcspn(name, "'");
    int primes = (int)strlen(name + n);
    snprintf(stem, sizeof stem - 2, "%.*s", (int)n, name);
    char *us = strchr(stem, '_'), *sub = NULL;
    if (us)
        *us = 0, sub = us + 1;
    else {
        size_t k = strlen(stem);
        while (k > 1 && stem[k - 1] >= '0' && stem[k - 1] <= '9')
            k--;
        if (stem[k])
            sub = stem + k + 1, memmove(stem + k + 1, stem + k, strlen(stem + k) + 1), stem[k] = 0;
    }
    const char *acc = primes == 1 ? "\\dot{" : primes == 2 ? "\\ddot{" : NULL;
    if (acc)
        put(o, "%s", acc);
    int is_greek = 0;
    for (int i = 0; greek[i]; i++)
        is_greek |= !strcmp(stem, greek[i]);
    put(o, is_greek ? "\\%s" : strlen(stem) > 1 ? "\\mathrm{%s}" : "%s", stem);
    if (acc)
        put(o, "}");
    if (sub && *sub)
        put(o, "_{%s}", sub);
}

static void call(Out *o, const Expr *e)
{
    const char *f = expr_func_info[e->func].name;
    if (o->latex && e->func == F_SQRT) {
        put(o, "\\sqrt{");
        emit(o, e->kid[0], 0);
        put(o, "}");
        return;
    }
    int known = o->latex && (e->func <= F_ATAN || (e->func >= F_SINH && e->func <= F_LOG));
    put(o, o->latex ? (known ? "\\%s" : "\\operatorname{%s}") : "%s", f);
    put(o, o->latex ? "\\left(" : "(");
    for (int i = 0; i < e->nkids; i++) {
        if (i)
            put(o, ", ");
        emit(o, e->kid[i], 0);
    }
    put(o, o->latex ? "\\right)" : ")");
}

/* A negative power a^-k, shown as a denominator. */
static int is_reciprocal(const Expr *e)
{
    return e->op == OP_POW && e->kid[1]->op == OP_NUM && e->kid[1]->value < 0;
}

/* The denominator of a reciprocal factor, a^k for a^-k. */
static void denominator(Out *o, const Expr *e, int min_prec)
{
    double k = -e->kid[1]->value;
    if (k == 1) {
        emit(o, e->kid[0], min_prec);
        return;
    }
    emit(o, e->kid[0], P_ATOM);
    put(o, "^");
    put(o, o->latex ? "{" : "");
    number(o, k);
    put(o, o->latex ? "}" : "");
}

static void product(Out *o, const Expr *e)
{
    const Expr *a = e->kid[0], *b = e->kid[1];
    if (o->latex && (e->op == OP_DIV || is_reciprocal(b))) {
        put(o, "\\frac{");
        emit(o, a, 0);
        put(o, "}{");
        if (e->op == OP_DIV)
            emit(o, b, 0);
        else
            denominator(o, b, 0);
        put(o, "}");
        return;
    }
    emit(o, a, P_PRODUCT);
    if (e->op == OP_DIV || is_reciprocal(b)) {
        put(o, "/");
        if (e->op == OP_DIV)
            emit(o, b, P_POWER);
        else
            denominator(o, b, P_POWER);
        return;
    }
    if (o->latex)
        put(o, a->op == OP_NUM && b->op == OP_NUM ? " \\cdot " : " ");
    else
        put(o, "*");
    emit(o, b, P_PRODUCT); /* a*(b*c) reads as a*b*c */
}

static void emit(Out *o, const Expr *e, int min_prec)
{
    int paren = prec(e) < min_prec;
    if (paren)
        put(o, o->latex ? "\\left(" : "(");
    switch (e->op) {
    case OP_NUM: number(o, e->value); break;
    case OP_NAME:
        if (o->latex)
            latex_name(o, e->name);
        else
            put(o, "%s", e->name);
        break;
    case OP_NEG:
        put(o, "-");
        emit(o, e->kid[0], P_PRODUCT);
        break;
    case OP_ADD:
    case OP_SUB:
        emit(o, e->kid[0], P_SUM);
        put(o, e->op == OP_ADD ? " + " : " - ");
        emit(o, e->kid[1], P_SUM + 1);
        break;
    case OP_MUL:
    case OP_DIV: product(o, e); break;
    case OP_POW:
        if (is_reciprocal(e) && !o->latex) {
            put(o, "1/");
            denominator(o, e, P_POWER);
            break;
        }
        if (is_reciprocal(e)) {
            put(o, "\\frac{1}{");
            denominator(o, e, 0);
            put(o, "}");
            break;
        }
        emit(o, e->kid[0], P_ATOM);
        put(o, o->latex ? "^{" : "^");
        emit(o, e->kid[1], o->latex ? 0 : P_POWER);
        put(o, o->latex ? "}" : "");
        break;
    case OP_CALL: call(o, e); break;
    }
    if (paren)
        put(o, o->latex ? "\\right)" : ")");
}

static size_t format(const Expr *e, char *buf, size_t n, int latex)
{
    Out o = {buf, n, 0, latex};
    if (n)
        buf[0] = 0;
    emit(&o, e, 0);
    if (n)
        buf[o.len < n ? o.len : n - 1] = 0;
    return o.len;
}

size_t exprfmt_text(const Expr *e, char *buf, size_t n)
{
    return format(e, buf, n, 0);
}

size_t exprfmt_latex(const Expr *e, char *buf, size_t n)
{
    return format(e, buf, n, 1);
}

/* Read the decimal digits at *p (advancing it) into *v, saturating at 10^6. */
static void small_number(const char **p, int *v)
{
    *v = 0;
    for (; **p >= '0' && **p <= '9'; ++*p)
        *v = *v >= 100000 ? 1000000 : 10 * *v + (**p - '0');
}

int exprfmt_number_spec(const char *fmt, char *spec, size_t specsz, char *why, size_t whysz)
{
    const char *p = fmt;
    int width, prec = 0;
    small_number(&p, &width);
    if (*p == '.') {
        p++;
        small_number(&p, &prec);
    }
    if (!*p || !strchr("fegG", *p) || p[1]) {
        snprintf(why, whysz, "use e.g. .3g or .1f");
        return -EINVAL;
    }
    if (width > EXPRFMT_MAX_WIDTH || prec > EXPRFMT_MAX_PRECISION) {
        snprintf(why, whysz, "width at most %d, precision at most %d", EXPRFMT_MAX_WIDTH,
                 EXPRFMT_MAX_PRECISION);
        return -EINVAL;
    }
    if ((size_t)snprintf(spec, specsz, "%%%s", fmt) >= specsz) {
        snprintf(why, whysz, "format too long");
        return -EINVAL;
    }
    return 0;
}

/* A g conversion (spec "%[W][.P]g") of v that printf would write with an exponent though v,
 * rounded to P significant figures, is a whole number from 10^P up to 10^6 (1234.5 at .3g:
 * 1.23e+03): write it whole instead, "1230", into num and return 1; else 0. matplotlib's
 * default formatter likewise writes numbers below 10^6 without a power of ten, and a slide
 * reads "6400 km" more easily than 6.4×10³ km. */
static int whole_g(double v, const char *spec, char *num, size_t n)
{
    char *p;
    int width = (int)strtol(spec + 1, &p, 10), prec = 6;
    if (*p == '.')
        prec = (int)strtol(p + 1, &p, 10);
    if ((*p != 'g' && *p != 'G') || !isfinite(v))
        return 0;
    prec = prec > 0 ? prec : 1;
    char e[64];
    snprintf(e, sizeof e, "%.*e", prec - 1, v);
    double r = strtod(e, NULL);
    if (!(fabs(r) >= pow(10.0, prec) && fabs(r) < 1e6))
        return 0;
    snprintf(num, n, "%*.0f", width, r);
    return 1;
}

size_t exprfmt_number(double v, const char *spec, char *buf, size_t n)
{
    char num[96];
    /* spec comes from exprfmt_number_spec: one conversion of one double */
    if (whole_g(v, spec, num, sizeof num))
        return (size_t)snprintf(buf, n, "%s", num);
    int k = snprintf(num, sizeof num, spec, v);
    if (k < 0)
        num[0] = 0;
    char *e = isfinite(v) ? strpbrk(num, "eE") : NULL;
    if (!e)
        return (size_t)snprintf(buf, n, "%s", num);
    /* mantissa and exponent: "7.3e-05" -> "7.3", -5 */
    *e = 0;
    long ex = strtol(e + 1, NULL, 10);
    const char *mant = num;
    int sign = *mant == '-';
    if (!strcmp(mant + sign, "1"))
        return (size_t)snprintf(buf, n, "%s10^{%ld}", sign ? "-" : "", ex);
    return (size_t)snprintf(buf, n, "%s\\times10^{%ld}", mant, ex);
}
