/* test_robust.c - no crash on any input: nesting of every kind at and just past
 * EXPR_MAX_DEPTH, huge flat sums, every later walk (bind, evaluate, print, compile,
 * differentiate, simplify, expand) on trees at the limit run on a small thread stack, bounded
 * label formats, Lagrangians with many parameters, and the inputs the fuzzers found. */
#include "check.h"
#include "core/expr.h"
#include "core/exprfmt.h"
#include "core/exprprog.h"
#include "core/symbolic.h"
#include "scene/scene.h"
#include "sim/lagrange.h"

#include <errno.h>
#include <pthread.h> /* the walks run on a thread with a small stack */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* The stack the deep walks get: 1 MiB, an eighth of the default 8 MiB (ASan's instrumented
 * frames are about three times larger, so a sanitizer build gets 4 MiB). */
#if defined(__SANITIZE_ADDRESS__)
#define SMALL_STACK (4u << 20)
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SMALL_STACK (4u << 20)
#endif
#endif
#ifndef SMALL_STACK
#define SMALL_STACK (1u << 20)
#endif

/* A text of n copies of `unit` between `head` and `tail` (caller frees). */
static char *repeat(const char *head, const char *unit, size_t n, const char *mid,
                    const char *unit2, const char *tail)
{
    size_t a = strlen(unit), b = unit2 ? strlen(unit2) : 0;
    char *s = malloc(strlen(head) + n * (a + b) + strlen(mid) + strlen(tail) + 1);
    if (!s)
        return NULL;
    char *p = s + sprintf(s, "%s", head);
    for (size_t i = 0; i < n; i++, p += a)
        memcpy(p, unit, a);
    p += sprintf(p, "%s", mid);
    for (size_t i = 0; i < n && b; i++, p += b)
        memcpy(p, unit2, b);
    sprintf(p, "%s", tail);
    return s;
}

/* The nesting kinds: n levels of each, as text. */
typedef enum Kind { K_PARENS, K_MINUS, K_POW, K_SIN, K_SUM, K_PRODUCT, K_N } Kind;
static const char *const kind_name[K_N] = {"parentheses", "unary minus", "^1 chain",
                                           "nested sin(", "flat sum",  "flat product"};

/* Text whose tree (or recursion) is exactly `levels` deep for kind k. */
static char *nested(Kind k, size_t levels)
{
    switch (k) {
    case K_PARENS: return repeat("", "(", levels, "x", ")", ""); /* recursion = levels */
    case K_MINUS: return repeat("", "-", levels - 1, "x", NULL, "");
    case K_POW: return repeat("x", "^1", levels - 1, "", NULL, "");
    case K_SIN: return repeat("", "sin(", levels - 1, "x", ")", "");
    case K_SUM: return repeat("x", "+x", levels - 1, "", NULL, ""); /* left-nested chain */
    case K_PRODUCT: return repeat("x", "*y", levels - 1, "", NULL, "");
    default: return NULL;
    }
}

static int resolve_xy(void *ctx, const char *name)
{
    (void)ctx;
    return !strcmp(name, "x") ? 0 : !strcmp(name, "y") ? 1 : -1;
}

/* Every walk on one tree at the limit: none may crash; symbolic results may be NULL. */
static int walk_all(Expr *e)
{
    char err[128], buf[64];
    double slots[2] = {0.5, 0.7};
    int ok = expr_bind(e, resolve_xy, NULL, err, sizeof err) == 0;
    double v = expr_eval(e, slots);
    ExprProg *p = exprprog_compile(e);
    ok &= p != NULL && (exprprog_eval(p, slots) == v || v != v);
    exprprog_free(&p);
    ok &= exprfmt_text(e, buf, sizeof buf) > 0 && exprfmt_latex(e, buf, sizeof buf) > 0;
    Expr *d = sym_diff(e, "x"), *dd = d ? sym_diff(d, "x") : NULL;
    Expr *x = sym_expand(e), *s = sym_simplify(sym_clone(e));
    Expr *kids[] = {d, dd, x, s};
    for (int i = 0; i < 4; i++)
        if (kids[i]) { /* a result, when there is one, is a tree every walk can take */
            exprfmt_text(kids[i], buf, sizeof buf);
            ExprProg *q = expr_bind(kids[i], resolve_xy, NULL, err, sizeof err) == 0
                              ? exprprog_compile(kids[i])
                              : NULL;
            ok &= q != NULL;
            exprprog_free(&q);
        }
    expr_free(&d), expr_free(&dd), expr_free(&x), expr_free(&s);
    return ok;
}

/* Each kind at EXPR_MAX_DEPTH parses and survives every walk; one level more fails cleanly. */
static void *nesting_limits(void *arg)
{
    (void)arg;
    for (int k = 0; k < K_N; k++) {
        char name[160], err[160];
        char *at = nested((Kind)k, EXPR_MAX_DEPTH), *past = nested((Kind)k, EXPR_MAX_DEPTH + 1);
        Expr *e = NULL;
        int rc = expr_parse(at, &e, err, sizeof err);
        snprintf(name, sizeof name, "%s: %d levels parse", kind_name[k], EXPR_MAX_DEPTH);
        if (!CHECK(name, rc == 0))
            printf("      %s\n", err);
        snprintf(name, sizeof name, "%s: %d levels: every walk runs on a %u KiB stack",
                 kind_name[k], EXPR_MAX_DEPTH, SMALL_STACK >> 10);
        CHECK(name, e && walk_all(e));
        expr_free(&e);
        rc = expr_parse(past, &e, err, sizeof err);
        snprintf(name, sizeof name, "%s: %d levels fail with 'nested deeper than %d'",
                 kind_name[k], EXPR_MAX_DEPTH + 1, EXPR_MAX_DEPTH);
        if (!CHECK(name, rc == -EINVAL && !e && strstr(err, "nested deeper than 256 levels") &&
                             !strncmp(err, "column ", 7)))
            printf("      rc %d: %s\n", rc, err);
        free(at), free(past);
    }
    return NULL;
}

/* The sizes that crashed before: each fails with the same one-line error. */
static void huge_inputs(void)
{
    static const struct {
        Kind kind;
        size_t levels;
    } cases[] = {{K_PARENS, 25000}, {K_MINUS, 200000}, {K_POW, 100000},
                 {K_SIN, 50000},    {K_SUM, 90000},    {K_SUM, 1000000}};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char *src = nested(cases[i].kind, cases[i].levels), err[160], name[160];
        Expr *e = NULL;
        int rc = expr_parse(src, &e, err, sizeof err);
        snprintf(name, sizeof name, "%s of %zu: a clean error", kind_name[cases[i].kind],
                 cases[i].levels);
        CHECK(name, rc == -EINVAL && !e && strstr(err, "nested deeper than"));
        free(src);
    }
    /* 200,000 unary plus signs build nothing and recurse nowhere */
    char *plus = repeat("", "+", 200000, "x", NULL, ""), err[160];
    Expr *e = NULL;
    CHECK("200000 unary plus signs parse as x", expr_parse(plus, &e, err, sizeof err) == 0 && e);
    expr_free(&e);
    free(plus);
}

/* A shallow but wide tree: 2^16 distinct terms in balanced parentheses (depth 17) parses; its
 * simplification would be a chain 65536 deep, so it must fail (NULL) or stay in bounds. */
static char *balanced(int lo, int hi)
{
    if (lo == hi) {
        char *s = malloc(16);
        snprintf(s, 16, "x%d", lo);
        return s;
    }
    char *a = balanced(lo, (lo + hi) / 2), *b = balanced((lo + hi) / 2 + 1, hi);
    char *s = malloc(strlen(a) + strlen(b) + 4);
    sprintf(s, "(%s+%s)", a, b);
    free(a), free(b);
    return s;
}

static void *wide_tree(void *arg)
{
    (void)arg;
    char *src = balanced(0, 65535), err[160], buf[32];
    Expr *e = NULL;
    CHECK("a balanced sum of 65536 names parses", expr_parse(src, &e, err, sizeof err) == 0);
    Expr *s = e ? sym_simplify(sym_clone(e)) : NULL;
    CHECK("its simplification fails or prints", !s || exprfmt_text(s, buf, sizeof buf) > 0);
    Expr *d = e ? sym_diff(e, "x7") : NULL;
    CHECK("its derivative is 1 or a clean failure", !d || sym_is_number(d, 1));
    expr_free(&s), expr_free(&d), expr_free(&e);
    free(src);
    return NULL;
}

/* Nested powers of sums expand exponentially: the work budget stops them. */
static void *expansion_blowup(void *arg)
{
    (void)arg;
    char err[160];
    Expr *e = NULL;
    const char *src = "((((((a+b+c)^4+d)^4+e)^4+f)^4+g)^4+h)^4";
    CHECK("nested powers of sums parse", expr_parse(src, &e, err, sizeof err) == 0);
    Expr *x = e ? sym_expand(e) : NULL;
    CHECK("their expansion gives up cleanly (NULL)", !x);
    expr_free(&x), expr_free(&e);
    /* a tower of reciprocal powers re-simplifies each level: bounded too */
    char *tower = repeat("", "1/(x^(", 80, "y", "))", ""), *p;
    CHECK("a tower of 80 reciprocal powers parses",
          expr_parse(tower, &e, err, sizeof err) == 0);
    Expr *d = e ? sym_diff(e, "x") : NULL;
    CHECK("its derivative returns (a tree or NULL)", 1);
    expr_free(&d), expr_free(&e);
    (void)p;
    free(tower);
    return NULL;
}

/* Run fn on a thread with SMALL_STACK bytes of stack. */
static void on_small_stack(void *(*fn)(void *), const char *what)
{
    pthread_attr_t attr;
    pthread_t t;
    pthread_attr_init(&attr);
    pthread_attr_setstacksize(&attr, SMALL_STACK);
    int rc = pthread_create(&t, &attr, fn, NULL);
    if (rc == 0)
        pthread_join(t, NULL);
    pthread_attr_destroy(&attr);
    CHECK(what, rc == 0);
}

/* Label field formats: width <= 64, precision <= 17, one conversion. */
static void field_formats(void)
{
    static const char *const good[] = {".3g", ".1f", "8.3e", "64.17G", "g", "017.17f"};
    static const char *const bad[] = {".999999999f", "65f", ".18f", "n", "s", ".3", "",
                                      "1.2.3f",      "%d", "-5f", ".3gx"};
    char spec[24], why[96], name[96];
    for (size_t i = 0; i < sizeof good / sizeof good[0]; i++) {
        snprintf(name, sizeof name, "format '%s' accepted", good[i]);
        CHECK(name, exprfmt_number_spec(good[i], spec, sizeof spec, why, sizeof why) == 0 &&
                        spec[0] == '%' && !strcmp(spec + 1, good[i]));
    }
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        snprintf(name, sizeof name, "format '%s' rejected", bad[i]);
        CHECK(name, exprfmt_number_spec(bad[i], spec, sizeof spec, why, sizeof why) == -EINVAL);
    }
    exprfmt_number_spec(".999999999f", spec, sizeof spec, why, sizeof why);
    CHECK("the reason names the limits", strstr(why, "precision at most 17") != NULL);
    CHECK("a format longer than the spec buffer is rejected",
          exprfmt_number_spec("0000000000064.1f", spec, 16, why, sizeof why) == -EINVAL);
}

/* Inputs the fuzzers found, each once a crash. */
static void fuzz_regressions(void)
{
    /* fuzz_expr: a 63-character name ending in digits overflowed latex_name's stem when it
     * moved the digits one place right to open the subscript */
    static const char *const srcs[] = {
        "lxb3333333333333333333333333333xb333333333333333333333333333316",
        "abcdefghijklmnopqrstuvwxyzabcdefghijklmnopqrstuvwxyzabcdefghij1",
    };
    for (size_t i = 0; i < sizeof srcs / sizeof srcs[0]; i++) {
        Expr *e = NULL;
        char err[128], buf[256], name[160];
        int rc = expr_parse(srcs[i], &e, err, sizeof err);
        snprintf(name, sizeof name, "latex of the 63-character name %.12s...: subscript", srcs[i]);
        CHECK(name, rc == 0 && exprfmt_latex(e, buf, sizeof buf) > 0 && strstr(buf, "_{"));
        expr_free(&e);
    }
}

static char tmpdir[] = "/tmp/mechanim-robust.XXXXXX";

/* Load a scene text; returns scene_load's code, message in err. */
static int load_text(const char *text, char *err, size_t errsz)
{
    char path[128];
    static int n;
    snprintf(path, sizeof path, "%s/r%d.scene", tmpdir, n++);
    FILE *fp = fopen(path, "w");
    if (!fp)
        return -EIO;
    fputs(text, fp);
    fclose(fp);
    Scene *s = NULL;
    int rc = scene_load(&s, path, NULL, 0, err, errsz);
    scene_free(&s);
    return rc;
}

/* The sections a scene needs besides its system: a time span and a panel. */
#define SCENE_TAIL "[time]\nt1 = 1\n[panel.p]\nkind = plot\nx = t\ny = t\n"

static const char label_scene[] = "[system]\nname = kepler\n" SCENE_TAIL
                                  "[label.t]\npanel = p\ntext = t = {t:%s}\n"
                                  "[label.k]\npanel = p\ntext = GM = {GM:%s}\n";

/* Static and per-frame label fields: a bad format fails at load, naming the field. */
static void label_formats(void)
{
    char text[512], err[600];
    snprintf(text, sizeof text, label_scene, ".2f", ".3g");
    int rc = load_text(text, err, sizeof err);
    if (!CHECK("labels with .2f and .3g load", rc == 0))
        printf("      %s\n", err);
    snprintf(text, sizeof text, label_scene, ".999999999f", ".3g");
    rc = load_text(text, err, sizeof err);
    CHECK("a per-frame field {t:.999999999f} fails at load, naming it",
          rc == -EINVAL && strstr(err, "{t:.999999999f}") && strstr(err, "precision at most"));
    snprintf(text, sizeof text, label_scene, "n", ".3g");
    rc = load_text(text, err, sizeof err);
    CHECK("a per-frame field {t:n} fails at load", rc == -EINVAL && strstr(err, "{t:n}"));
    snprintf(text, sizeof text, label_scene, ".2f", "99.3g");
    rc = load_text(text, err, sizeof err);
    CHECK("a static field {GM:99.3g} fails, naming it",
          rc == -EINVAL && strstr(err, "{GM:99.3g}") && strstr(err, "width at most 64"));
}

/* A Lagrangian with n parameters k1..kn: V = (k1 + ... + kn) x^2/2 (dense, in parenthesised
 * groups of 100 so the chain of '+' stays under the depth limit) or (k1 + kn) x^2/2. */
static void many_params(int n, int dense)
{
    char **names = calloc((size_t)n, sizeof *names);
    double *p = calloc((size_t)n, sizeof *p);
    size_t cap = 64 + 16 * (size_t)n;
    char *V = malloc(cap), name[96], err[300];
    size_t len = (size_t)snprintf(V, cap, "x^2/2*(0");
    for (int i = 0; i < n; i++) {
        names[i] = malloc(16);
        snprintf(names[i], 16, "k%d", i + 1);
        p[i] = dense ? 1.0 / n : i == 0 || i == n - 1 ? 0.5 : 7;
        if (dense)
            len += (size_t)snprintf(V + len, cap - len, "%s%s", i % 100 ? "+" : "+(", names[i]);
        if (dense && (i % 100 == 99 || i == n - 1))
            len += (size_t)snprintf(V + len, cap - len, ")");
    }
    if (!dense)
        len += (size_t)snprintf(V + len, cap - len, "+k1+k%d", n);
    snprintf(V + len, cap - len, ")");
    LagrangeSpec sp = {.n_coords = 1, .coords = {"x"}, .T = "x'^2/2", .V = V, .n_params = n,
                       .params = (const char *const *)names};
    LagrangeModel *m = NULL;
    int rc = lagrange_build(&m, &sp, err, sizeof err);
    snprintf(name, sizeof name, "a Lagrangian with %d parameters (%s) builds", n,
             dense ? "all in V" : "two in V");
    if (!CHECK(name, rc == 0))
        printf("      %s\n", err);
    double y[2] = {0.5, 0}, qdd = 0;
    if (m)
        lagrange_accel(m, p, 0, y, &qdd, NULL, err, sizeof err);
    snprintf(name, sizeof name, "%d parameters (%s): x'' = -(sum k) x = -0.5", n,
             dense ? "all in V" : "two in V");
    /* the sum of n values 1/n: rounding of n additions, far under 1e-12 */
    CHECK_NEAR(name, qdd, -0.5, 1e-12);
    lagrange_free(&m);
    for (int i = 0; i < n; i++)
        free(names[i]);
    free(names), free(p), free(V);
}

/* A derivative with 2000 distinct terms would be a chain 2000 deep: a clean error. */
static void too_many_terms(void)
{
    size_t cap = 64 + 16 * 2000, len = (size_t)snprintf(NULL, 0, "0");
    char *V = malloc(cap), err[300];
    snprintf(V, cap, "0");
    for (int i = 0; i < 2000; i++)
        len += (size_t)snprintf(V + len, cap - len, "%s(sin(%d*x)+y)", i % 100 ? "+" : "+(", i);
    for (int g = 0; g < 20; g++)
        strcat(V, ")");
    LagrangeSpec sp = {.n_coords = 2, .coords = {"x", "y"}, .T = "(x'^2 + y'^2)/2", .V = V};
    LagrangeModel *m = NULL;
    int rc = lagrange_build(&m, &sp, err, sizeof err);
    CHECK("a Lagrangian whose derivative has 2000 terms fails cleanly",
          rc == -ENOMEM && !m && strstr(err, "too large"));
    lagrange_free(&m);
    free(V);
}

/* The same through a scene file: [params] past the 48th reach [lagrangian]. */
static void many_params_scene(int n)
{
    size_t cap = 256 + 24 * (size_t)n;
    char *text = malloc(cap), err[600], name[96];
    size_t len = (size_t)snprintf(text, cap, "[params]\n");
    for (int i = 1; i <= n; i++)
        len += (size_t)snprintf(text + len, cap - len, "k%d = %d\n", i, i);
    snprintf(text + len, cap - len,
             "[lagrangian]\ncoords = x\nT = x'^2/2\nV = k%d*x^2/2\n[initial]\nx = 1\nx' = 0\n"
             SCENE_TAIL,
             n);
    int rc = load_text(text, err, sizeof err);
    snprintf(name, sizeof name, "a scene with %d [params] uses k%d in V", n, n);
    if (!CHECK(name, rc == 0))
        printf("      %s\n", err);
    free(text);
}

/* A chain of definitions a1 = a2 + 1, a2 = a3 + 1, ...: bounded, with a clear error. */
static void definition_chains(void)
{
    char err[600];
    for (int n = 100; n <= 5000; n += 4900) {
        size_t cap = 64 + 32 * (size_t)n, len = 0;
        char *text = malloc(cap);
        len += (size_t)snprintf(text, cap,
                                "[system]\nname = kepler\nGM = a1\n" SCENE_TAIL "[params]\n");
        for (int i = 1; i < n; i++)
            len += (size_t)snprintf(text + len, cap - len, "a%d = a%d + 1\n", i, i + 1);
        snprintf(text + len, cap - len, "a%d = 1\n", n);
        int rc = load_text(text, err, sizeof err);
        if (n == 100 && !CHECK("a chain of 100 definitions loads", rc == 0))
            printf("      %s\n", err);
        if (n > 100 && !CHECK("a chain of 5000 definitions fails cleanly",
                              rc < 0 && strstr(err, "definitions nested deeper than")))
            printf("      rc %d: %s\n", rc, err);
        free(text);
    }
}

int main(void)
{
    if (!mkdtemp(tmpdir))
        return CHECK("temp directory", 0), check_exit();
    on_small_stack(nesting_limits, "nesting limits ran on the small stack");
    huge_inputs();
    on_small_stack(wide_tree, "a wide tree ran on the small stack");
    on_small_stack(expansion_blowup, "expansion blow-up ran on the small stack");
    field_formats();
    label_formats();
    many_params(49, 1);
    many_params(200, 1);
    many_params(4096, 0);
    too_many_terms();
    many_params_scene(60);
    many_params_scene(5000);
    definition_chains();
    fuzz_regressions();
    char cmd[160];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpdir);
    if (system(cmd) != 0)
        printf("      could not remove %s\n", tmpdir);
    return check_exit();
}
