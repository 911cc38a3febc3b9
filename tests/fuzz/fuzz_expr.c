/* fuzz_expr.c - libFuzzer harness for the expression core: parse, bind, evaluate, print (text
 * and LaTeX), compile and run, differentiate, simplify and expand any text, and check the
 * number formats of label fields. Build and run with `make fuzz`. */
#include "fuzz_input.h"
#include "core/expr.h"
#include "core/exprfmt.h"
#include "core/exprprog.h"
#include "core/symbolic.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define N_SLOTS 16

/* The work budget of each symbolic operation here: 2 x 10^4 steps. The budget's code paths are
 * the same at any size, and an input that spends it (a tower of powers expanded, say) costs
 * about 30 ms under ASan instead of the 300 ms of the fuzz build's 2 x 10^5. */
#define FUZZ_SYM_WORK 20000L

/* The symbolic operations run only on inputs up to this size. Their walks are bounded by depth
 * (SYM_MAX_RECURSION) and work (SYM_MAX_WORK); a tree as deep as the parser allows fits in a
 * few kilobytes, so both bounds are still reached, while the long flat inputs that only spend
 * the work budget (10-50 ms each under ASan) no longer hold the harness to ~200 runs/s. Parse,
 * bind, evaluate, print and compile see every input. */
#define SYMBOLIC_MAX_INPUT 16384

/* Names get slots in order of first request; past N_SLOTS they are unknown. */
typedef struct Names {
    char name[N_SLOTS][64];
    int n;
} Names;

static int resolve(void *ctx, const char *name)
{
    Names *ns = ctx;
    for (int i = 0; i < ns->n; i++)
        if (!strcmp(ns->name[i], name))
            return i;
    if (ns->n == N_SLOTS || strlen(name) >= sizeof ns->name[0])
        return -1;
    snprintf(ns->name[ns->n], sizeof ns->name[0], "%s", name);
    return ns->n++;
}

static void note_name(void *ctx, const char *name)
{
    *(const char **)ctx = name;
}

/* Print, bind, evaluate and compile one tree (NULL is fine: a failed symbolic step). */
static void exercise(Expr *e, const double *slots)
{
    if (!e)
        return;
    char buf[256], err[256];
    exprfmt_text(e, buf, sizeof buf);
    exprfmt_latex(e, buf, sizeof buf);
    Names ns = {.n = 0};
    if (expr_bind(e, resolve, &ns, err, sizeof err) == 0) {
        volatile double v = expr_eval(e, slots);
        ExprProg *p = exprprog_compile(e);
        if (p)
            v = exprprog_eval(p, slots);
        (void)v;
        exprprog_free(&p);
    }
}

int LLVMFuzzerInitialize(int *argc, char ***argv);

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc, (void)argv;
    sym_set_work_limit(FUZZ_SYM_WORK);
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = fuzz_text(data, size);
    if (!text)
        return 0;
    char err[256], spec[24];
    exprfmt_number_spec(text, spec, sizeof spec, err, sizeof err);
    double slots[N_SLOTS];
    for (int i = 0; i < N_SLOTS; i++)
        slots[i] = 0.5 + 0.25 * i;
    Expr *e = NULL;
    if (expr_parse(text, &e, err, sizeof err) == 0) {
        const char *var = "x";
        expr_names(e, note_name, &var); /* the last name it holds */
        expr_is_constant(e);
        exercise(e, slots);
        if (size > SYMBOLIC_MAX_INPUT) {
            expr_free(&e);
            free(text);
            return 0;
        }
        Expr *d = sym_diff(e, var);
        exercise(d, slots);
        Expr *dd = d ? sym_diff(d, var) : NULL;
        exercise(dd, slots);
        Expr *x = sym_expand(e);
        exercise(x, slots);
        Expr *s = sym_simplify(sym_clone(e));
        exercise(s, slots);
        Expr *one = sym_number(1);
        Expr *sub = sym_subst(e, var, one);
        exercise(sub, slots);
        expr_free(&one), expr_free(&sub), expr_free(&s), expr_free(&x);
        expr_free(&dd), expr_free(&d), expr_free(&e);
    }
    free(text);
    return 0;
}
