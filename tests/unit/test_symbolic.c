/* test_symbolic.c - symbolic differentiation checked against central differences at many
 * points, simplification to canonical forms, and the text and LaTeX printers. */
#include "check.h"
#include "core/expr.h"
#include "core/exprfmt.h"
#include "core/symbolic.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const char *const names[] = {"x", "y", "x'", "m"};

static int resolve(void *ctx, const char *name)
{
    (void)ctx;
    for (int i = 0; i < 4; i++)
        if (!strcmp(names[i], name))
            return i;
    return -1;
}

static double eval_at(Expr *e, const double *v)
{
    char err[128];
    if (expr_bind(e, resolve, NULL, err, sizeof err) < 0)
        return NAN;
    return expr_eval(e, v);
}

/* d src / d x against a central difference at several points. */
static void check_derivative(const char *src)
{
    Expr *e, *d;
    char err[128], name[200];
    expr_parse(src, &e, err, sizeof err);
    d = sym_diff(e, "x");
    double worst = 0;
    for (int k = 0; k < 7; k++) {
        double v[4] = {0.3 + 0.37 * k, -0.8 + 0.21 * k, 0.5 - 0.13 * k, 1.7};
        double h = 1e-5 * fmax(1, fabs(v[0])), vp[4], vm[4];
        memcpy(vp, v, sizeof v), memcpy(vm, v, sizeof v);
        vp[0] += h, vm[0] -= h;
        double fd = (eval_at(e, vp) - eval_at(e, vm)) / (2 * h);
        double an = eval_at(d, v);
        /* central differences: error ~ h^2 f''' ~ 1e-10 relative, plus rounding ~ eps/h */
        worst = fmax(worst, fabs(an - fd) / fmax(1, fabs(fd)));
    }
    snprintf(name, sizeof name, "d/dx %s matches central differences", src);
    CHECK_NEAR(name, worst, 0, 1e-7);
    expr_free(&e), expr_free(&d);
}

static void check_simplify(const char *src, const char *want)
{
    Expr *e;
    char err[128], got[256], name[200];
    expr_parse(src, &e, err, sizeof err);
    e = sym_simplify(e);
    exprfmt_text(e, got, sizeof got);
    snprintf(name, sizeof name, "simplify %s -> %s", src, want);
    if (!CHECK(name, !strcmp(got, want)))
        printf("      got %s\n", got);
    expr_free(&e);
}

static void check_latex(const char *src, const char *want)
{
    Expr *e;
    char err[128], got[256], name[200];
    expr_parse(src, &e, err, sizeof err);
    e = sym_simplify(e);
    exprfmt_latex(e, got, sizeof got);
    snprintf(name, sizeof name, "latex %s -> %s", src, want);
    if (!CHECK(name, !strcmp(got, want)))
        printf("      got %s\n", got);
    expr_free(&e);
}

int main(void)
{
    static const char *const derivs[] = {
        "x^3 - 2*x + 1",
        "sin(x)*cos(y*x)",
        "x/(1 + x^2)",
        "exp(-x^2/2)",
        "log(x)*sqrt(x)",
        "tan(x)",
        "atan(x) + asin(x/3) + acos(x/4)",
        "atan2(y, x) + hypot(x, y)",
        "x^y",
        "sinh(x)*cosh(x) + tanh(x)",
        "log10(x)",
        "pow(x, 2.5)",
        "m*x'^2/2 + m*x*x'*y",
        "-(x - y)^2",
        "max(x, y) + min(x, 2*y)",
        "abs(x - 1)",
        "1/x^3 + x^-2",
        "ellipk(0.9*sin(x)) + ellipe(0.9*sin(x))", /* the pendulum's period, S-40 */
    };
    for (size_t i = 0; i < sizeof derivs / sizeof derivs[0]; i++)
        check_derivative(derivs[i]);

    check_simplify("x + x", "2*x");
    check_simplify("x*x*x", "x^3");
    check_simplify("0*y + 1*x - 0", "x");
    check_simplify("x - x", "0");
    check_simplify("2*3 + 4", "10");
    check_simplify("sin(0) + cos(0)", "1");
    check_simplify("x^1 + y^0", "x + 1");
    check_simplify("-(-x)", "x");
    check_simplify("3*x*y - y*x*2", "x*y");
    check_simplify("x/x", "1");
    check_simplify("(x^2)^0.5", "(x^2)^0.5");
    check_simplify("a*b + b*a", "2*a*b");
    check_simplify("x^2/x^5", "1/x^3");
    /* the slides' mass-spring Lagrangian: dL/dx' = m x', dL/dx = -k x */
    Expr *L, *d;
    char err[128], got[128];
    expr_parse("m*x'^2/2 - k*x^2/2", &L, err, sizeof err);
    d = sym_diff(L, "x'");
    exprfmt_text(d, got, sizeof got);
    CHECK("dL/dx' of the mass-spring Lagrangian is m*x'", !strcmp(got, "m*x'"));
    expr_free(&d);
    d = sym_diff(L, "x");
    exprfmt_text(d, got, sizeof got);
    if (!CHECK("dL/dx of the mass-spring Lagrangian is -k*x", !strcmp(got, "-k*x")))
        printf("      got %s\n", got);
    expr_free(&d);
    expr_free(&L);

    check_latex("m*x'' + k*x", "m \\ddot{x} + k x");
    check_latex("theta'^2*l/2", "\\frac{l \\dot{\\theta}^{2}}{2}");
    check_latex("M1*g/(M1 + m2)", "\\frac{M_{1} g}{M_{1} + m_{2}}");
    check_latex("theta_dot*Omega", "\\Omega \\theta_{dot}");
    check_latex("sin(theta)*omega_0", "\\omega_{0} \\sin\\left(\\theta\\right)");

    /* substitution and dependence */
    expr_parse("x*y + x", &L, err, sizeof err);
    Expr *two = sym_number(2), *s = sym_simplify(sym_subst(L, "x", two));
    exprfmt_text(s, got, sizeof got);
    CHECK("substitute x = 2 into x*y + x", !strcmp(got, "2*y + 2"));
    CHECK("x*y + x depends on y", sym_depends(L, "y") && !sym_depends(L, "z"));
    expr_free(&s), expr_free(&two), expr_free(&L);
    return check_exit();
}
