/* test_expr.c - the expression language of src/core/expr.c: precedence and associativity, the
 * built-in functions and constants, number syntax, name binding, parse errors with their column
 * numbers, name listing, constant detection and NaN on domain errors. */
#include "check.h"
#include "core/expr.h"

#include <errno.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

static const double pi = 3.14159265358979323846;

/* The value of a constant expression, NaN when it does not parse. */
static double eval(const char *src)
{
    char err[128];
    double v;
    if (expr_eval_constant(src, &v, err, sizeof err) < 0) {
        printf("      '%s': %s\n", src, err);
        return NAN;
    }
    return v;
}

/* Does `src` fail to parse with a message that contains `want`? Prints the message if not. */
static int parse_fails(const char *src, const char *want)
{
    Expr *e = (Expr *)1;
    char err[128] = "";
    int rc = expr_parse(src, &e, err, sizeof err);
    int ok = rc == -EINVAL && e == NULL && strstr(err, want) != NULL;
    if (!ok)
        printf("      '%s': rc %d, message \"%s\", wanted \"%s\"\n", src, rc, err, want);
    if (rc == 0)
        expr_free(&e);
    return ok;
}

static void test_precedence(void)
{
    CHECK_NEAR("2^3^2 is right-associative (512)", eval("2^3^2"), 512, 0);
    CHECK_NEAR("-2^2 negates the power (-4)", eval("-2^2"), -4, 0);
    CHECK_NEAR("1-2-3 is left-associative (-4)", eval("1-2-3"), -4, 0);
    CHECK_NEAR("8/2/2 is left-associative (2)", eval("8/2/2"), 2, 0);
    CHECK_NEAR("2+3*4 = 14", eval("2+3*4"), 14, 0);
    CHECK_NEAR("(2+3)*4 = 20", eval("(2+3)*4"), 20, 0);
    CHECK_NEAR("2^3*2: power before product (16)", eval("2^3*2"), 16, 0);
    CHECK_NEAR("2^-1: unary minus in an exponent (0.5)", eval("2^-1"), 0.5, 0);
    CHECK_NEAR("2*-3 = -6", eval("2*-3"), -6, 0);
    CHECK_NEAR("--2 = 2 and +2 = 2", eval("--2") + eval("+2"), 4, 0);
    CHECK_NEAR("6/2*3 = 9 (left to right)", eval("6/2*3"), 9, 0);
    CHECK_NEAR("blanks anywhere: ' 1 +  2 * ( 3 ) '", eval(" 1 +  2 * ( 3 ) "), 7, 0);
}

static void test_functions(void)
{
    CHECK_NEAR("atan2(1, -1) = 3 pi / 4", eval("atan2(1, -1)"), 0.75 * pi, 1e-15);
    CHECK_NEAR("atan2 takes (y, x): atan2(-1, 0) = -pi/2", eval("atan2(-1, 0)"), -0.5 * pi, 1e-15);
    CHECK_NEAR("hypot(3, 4) = 5", eval("hypot(3, 4)"), 5, 0);
    CHECK_NEAR("min(2, -1) = -1", eval("min(2, -1)"), -1, 0);
    CHECK_NEAR("max(2, -1) = 2", eval("max(2, -1)"), 2, 0);
    CHECK("sign: -1, 0, +1",
          eval("sign(-3)") == -1 && eval("sign(0)") == 0 && eval("sign(2.5)") == 1);
    CHECK_NEAR("pow(2, 10) = 1024", eval("pow(2, 10)"), 1024, 0);
    CHECK("floor(-1.5) = -2, ceil(-1.5) = -1",
          eval("floor(-1.5)") == -2 && eval("ceil(-1.5)") == -1);
    CHECK_NEAR("abs(-2.5) = 2.5", eval("abs(-2.5)"), 2.5, 0);
    /* complete elliptic integrals (the pendulum's period, catalog S-40): K(0) = E(0) = pi/2;
     * at k = 1/sqrt(2), K = Gamma(1/4)^2 / (4 sqrt(pi)) = 1.854074677301372 and
     * E = 1.350643881047675 (Abramowitz and Stegun 17.3.11, 17.3.13); Legendre's relation
     * E K' + E' K - K K' = pi/2 for k = 0.6, k' = 0.8 ties the two kinds together */
    CHECK_NEAR("ellipk(0) = ellipe(0) = pi/2", eval("ellipk(0) - pi/2") + eval("ellipe(0) - pi/2"), 0, 1e-15);
    CHECK_NEAR("ellipk(1/sqrt(2))", eval("ellipk(1/sqrt(2))"), 1.854074677301372, 1e-14);
    CHECK_NEAR("ellipe(1/sqrt(2))", eval("ellipe(1/sqrt(2))"), 1.350643881047675, 1e-14);
    CHECK_NEAR("Legendre's relation at k = 0.6",
               eval("ellipe(0.6)*ellipk(0.8) + ellipe(0.8)*ellipk(0.6) - ellipk(0.6)*ellipk(0.8)"),
               pi / 2, 1e-14);
    CHECK("ellipk(1) is infinite, ellipk(2) NaN", isinf(eval("ellipk(1)")) && isnan(eval("ellipk(2)")));
    CHECK_NEAR("log10(1000) = 3", eval("log10(1000)"), 3, 1e-15);
    CHECK_NEAR("log(exp(2)) = 2", eval("log(exp(2))"), 2, 1e-15);
    CHECK_NEAR("sqrt(2)^2 = 2", eval("sqrt(2)^2"), 2, 1e-15);
    CHECK_NEAR("sin(pi/6) = 0.5", eval("sin(pi/6)"), 0.5, 1e-15);
    CHECK_NEAR("cos(pi) = -1", eval("cos(pi)"), -1, 0);
    CHECK_NEAR("tan(pi/4) = 1", eval("tan(pi/4)"), 1, 1e-15);
    CHECK_NEAR("asin(1) + acos(1) + atan(1) = 3 pi / 4", eval("asin(1) + acos(1) + atan(1)"),
               0.75 * pi, 1e-15);
    CHECK_NEAR("cosh(1)^2 - sinh(1)^2 = 1", eval("cosh(1)^2 - sinh(1)^2"), 1, 1e-14);
    CHECK_NEAR("tanh(0.5) = sinh/cosh", eval("tanh(0.5)"), sinh(0.5) / cosh(0.5), 1e-16);
    CHECK_NEAR("nested calls: max(min(1, 2), hypot(0, -3))", eval("max(min(1, 2), hypot(0, -3))"),
               3, 0);
}

static void test_constants_and_numbers(void)
{
    CHECK_NEAR("pi", eval("pi"), pi, 0);
    CHECK_NEAR("deg = pi / 180", eval("deg"), pi / 180, 0);
    CHECK_NEAR("90*deg = pi / 2", eval("90*deg"), pi / 2, 1e-16);
    CHECK_NEAR("1.5e-3", eval("1.5e-3"), 1.5e-3, 0);
    CHECK_NEAR("2E+2 = 200", eval("2E+2"), 200, 0);
    CHECK_NEAR(".5 = 0.5", eval(".5"), 0.5, 0);
    CHECK_NEAR("1e3*2 = 2000 (exponent ends the number)", eval("1e3*2"), 2000, 0);
    CHECK_NEAR("1-1e-3 = 0.999", eval("1-1e-3"), 0.999, 1e-16);
}

/* Resolver: x -> 0, y -> 1, long_name_2 -> 2, everything else unknown. */
static int resolve_xy(void *ctx, const char *name)
{
    (void)ctx;
    if (!strcmp(name, "x"))
        return 0;
    if (!strcmp(name, "y"))
        return 1;
    if (!strcmp(name, "long_name_2"))
        return 2;
    return -1;
}

/* Resolver that swaps x and y. */
static int resolve_yx(void *ctx, const char *name)
{
    int i = resolve_xy(ctx, name);
    return i == 0 ? 1 : i == 1 ? 0 : i;
}

static void test_binding(void)
{
    Expr *e = NULL;
    char err[128] = "";
    double slots[3] = {3, 4, 10};
    int rc = expr_parse("x^2 + y*long_name_2 - x", &e, err, sizeof err);
    CHECK("bind: parses", rc == 0 && e != NULL);
    if (!e)
        return;
    CHECK("bind: unbound names evaluate to NaN", isnan(expr_eval(e, slots)));
    CHECK("bind: known names bind", expr_bind(e, resolve_xy, NULL, err, sizeof err) == 0);
    CHECK_NEAR("bind: x^2 + y*long_name_2 - x with x=3 y=4", expr_eval(e, slots), 9 + 40 - 3, 0);
    slots[0] = -1;
    CHECK_NEAR("bind: slots are read at evaluation time", expr_eval(e, slots), 1 + 40 + 1, 0);
    CHECK("bind: re-binding is allowed", expr_bind(e, resolve_yx, NULL, err, sizeof err) == 0);
    CHECK_NEAR("bind: re-bound slots swap x and y", expr_eval(e, slots), 16 - 10 - 4, 0);
    expr_free(&e);
    CHECK("free: sets the pointer to NULL", e == NULL);
    expr_free(&e);
    expr_free(NULL);
    CHECK("free: safe on NULL", 1);

    rc = expr_parse("x + 2*qq", &e, err, sizeof err);
    err[0] = 0;
    int brc = rc == 0 ? expr_bind(e, resolve_xy, NULL, err, sizeof err) : 0;
    CHECK("bind: unknown name gives -ENOENT", brc == -ENOENT);
    CHECK("bind: the message names it: unknown name 'qq'", strstr(err, "unknown name 'qq'"));
    expr_free(&e);
}

static void test_parse_errors(void)
{
    CHECK("error: '2*(' ends early at column 4", parse_fails("2*(", "column 4: unexpected end"));
    CHECK("error: 'sin(1,2)' wrong argument count",
          parse_fails("sin(1,2)", "sin() takes 1 argument"));
    CHECK("error: 'sin(1,2)' names a column", parse_fails("sin(1,2)", "column "));
    CHECK("error: 'atan2(1)' wants 2 arguments",
          parse_fails("atan2(1)", "atan2() takes 2 arguments"));
    CHECK("error: 'atan2(1,2,3)' too many arguments",
          parse_fails("atan2(1,2,3)", "too many arguments"));
    CHECK("error: 'sin()' needs its argument", parse_fails("sin()", "takes 1 argument"));
    CHECK("error: 'foo(1)' unknown function at column 4",
          parse_fails("foo(1)", "column 4: unknown function 'foo'"));
    CHECK("error: '1 2' trailing text at column 3",
          parse_fails("1 2", "column 3: unexpected text"));
    CHECK("error: ')' at column 1", parse_fails(")", "column 1: "));
    CHECK("error: '1)' unbalanced at column 2", parse_fails("1)", "column 2: unbalanced ')'"));
    CHECK("error: '(1' expects ')' at column 3", parse_fails("(1", "column 3: expected ')'"));
    CHECK("error: empty text", parse_fails("", "column 1: unexpected end of expression"));
    CHECK("error: '1 +' at column 4", parse_fails("1 +", "column 4: unexpected end"));
    CHECK("error: '2 $ 3' at column 3", parse_fails("2 $ 3", "column 3: unexpected text"));
    CHECK("error: '3*#' unexpected character at column 3",
          parse_fails("3*#", "column 3: unexpected character"));
    char longname[80];
    memset(longname, 'a', 70);
    longname[70] = 0;
    CHECK("error: a 70-character name is too long", parse_fails(longname, "name too long"));
}

/* Parse `src` placed at the very end of a readable page followed by an inaccessible one, in a
 * child process: 1 when the parser read no byte past the terminating NUL (no crash). */
static int parse_stays_in_bounds(const char *src)
{
    long page = sysconf(_SC_PAGESIZE);
    size_t n = strlen(src) + 1;
    char *mem = NULL;
    if (page <= 0 || posix_memalign((void **)&mem, (size_t)page, 2 * (size_t)page) != 0)
        return 0;
    char *text = mem + page - n;
    memcpy(text, src, n);
    fflush(stdout);
    pid_t pid = fork();
    if (pid == 0) {
        Expr *e;
        char err[128];
        mprotect(mem + page, (size_t)page, PROT_NONE);
        int rc = expr_parse(text, &e, err, sizeof err);
        expr_free(&e);
        _exit(rc == -EINVAL ? 0 : 3);
    }
    int status = 0;
    int ok =
        pid > 0 && waitpid(pid, &status, 0) == pid && WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (!ok && pid > 0 && WIFSIGNALED(status))
        printf("      '%s': the parser died of signal %d (read past the NUL)\n", src,
               WTERMSIG(status));
    free(mem);
    return ok;
}

static void test_bounds(void)
{
    /* an unclosed '(' must not step the cursor over the terminating NUL */
    CHECK("bounds: '2*(' is not read past its end", parse_stays_in_bounds("2*("));
    CHECK("bounds: '(1' is not read past its end", parse_stays_in_bounds("(1"));
    CHECK("bounds: 'sin(1' is not read past its end", parse_stays_in_bounds("sin(1"));
    CHECK("bounds: '1 +' is not read past its end", parse_stays_in_bounds("1 +"));
}

static void collect_name(void *ctx, const char *name)
{
    char *buf = ctx;
    strcat(buf, name);
    strcat(buf, ",");
}

static void test_names(void)
{
    Expr *e = NULL;
    char err[128], got[256] = "";
    if (expr_parse("b + a*b + sin(c)^b - a + theta_0", &e, err, sizeof err) == 0)
        expr_names(e, collect_name, got);
    CHECK("names: distinct, in first-appearance order", !strcmp(got, "b,a,c,theta_0,"));
    if (strcmp(got, "b,a,c,theta_0,"))
        printf("      got %s\n", got);
    CHECK("is_constant: 0 with names", e && !expr_is_constant(e));
    expr_free(&e);

    got[0] = 0;
    if (expr_parse("2*pi + sin(deg) + hypot(3, 4)", &e, err, sizeof err) == 0)
        expr_names(e, collect_name, got);
    CHECK("names: none in a constant (pi and deg are not names)", e && got[0] == 0);
    CHECK("is_constant: 1 for numbers, constants, functions", e && expr_is_constant(e));
    expr_free(&e);

    CHECK("is_constant: a name deep inside a call counts",
          expr_parse("max(1, -sqrt(2 + x^2))", &e, err, sizeof err) == 0 && !expr_is_constant(e));
    expr_free(&e);
}

static void test_eval_constant(void)
{
    double v = 0;
    char err[128] = "";
    CHECK("eval_constant: 2*pi/3",
          expr_eval_constant("2*pi/3", &v, err, sizeof err) == 0 && fabs(v - 2 * pi / 3) < 1e-15);
    v = 42;
    int rc = expr_eval_constant("2*x", &v, err, sizeof err);
    CHECK("eval_constant: names are refused with -EINVAL", rc == -EINVAL && v == 42);
    CHECK("eval_constant: ... and a message", strstr(err, "constant") != NULL);
    rc = expr_eval_constant("2*(", &v, err, sizeof err);
    CHECK("eval_constant: parse error passes through", rc == -EINVAL && strstr(err, "column"));
    CHECK("eval_constant: sqrt(-1) is NaN",
          expr_eval_constant("sqrt(-1)", &v, err, sizeof err) == 0 && isnan(v));
    CHECK("eval: log(0) is -inf, 1/0 is +inf",
          isinf(eval("log(0)")) && eval("log(0)") < 0 && isinf(eval("1/0")) && eval("1/0") > 0);
    CHECK("eval: acos(2) is NaN", isnan(eval("acos(2)")));
}

int main(void)
{
    test_precedence();
    test_functions();
    test_constants_and_numbers();
    test_binding();
    test_parse_errors();
    test_bounds();
    test_names();
    test_eval_constant();
    return check_exit();
}
