/* exprprog.c - compiling expression trees to postfix code and running it on a small stack. */
#include "core/exprprog.h"

#include "core/expr_int.h"

#include <math.h>
#include <stdlib.h>

typedef enum Code {
    C_CONST,
    C_SLOT,
    C_NEG,
    C_ADD,
    C_SUB,
    C_MUL,
    C_DIV,
    C_POW,
    C_SQUARE,
    C_CUBE,
    C_RECIP,
    C_CALL1,
    C_CALL2
} Code;

typedef struct Instr {
    Code code;
    int arg;      /* slot index or function */
    double value; /* constant */
} Instr;

struct ExprProg {
    Instr *code;
    int n, cap;
    int depth; /* stack needed */
};

/* A postfix program of a tree needs at most one stack entry per level, so every tree that can
 * exist (no deeper than EXPR_TREE_MAX_DEPTH) compiles; the array is 8 KiB of stack. */
#define STACK_MAX (EXPR_TREE_MAX_DEPTH + 1)

static int emit(ExprProg *p, Code c, int arg, double v)
{
    if (p->n == p->cap) {
        int cap = p->cap ? 2 * p->cap : 16;
        Instr *k = realloc(p->code, (size_t)cap * sizeof *k);
        if (!k)
            return -1;
        p->code = k, p->cap = cap;
    }
    p->code[p->n++] = (Instr){c, arg, v};
    return 0;
}

/* Emit e; returns the stack depth it needs, or -1. */
static int gen(ExprProg *p, const Expr *e)
{
    switch (e->op) {
    case OP_NUM: return emit(p, C_CONST, 0, e->value) ? -1 : 1;
    case OP_NAME: return e->slot < 0 || emit(p, C_SLOT, e->slot, 0) ? -1 : 1;
    case OP_NEG: {
        int d = gen(p, e->kid[0]);
        return d < 0 || emit(p, C_NEG, 0, 0) ? -1 : d;
    }
    case OP_POW:
        if (e->kid[1]->op == OP_NUM) {
            double k = e->kid[1]->value;
            Code c = k == 2 ? C_SQUARE : k == 3 ? C_CUBE : k == -1 ? C_RECIP : C_CONST;
            if (c != C_CONST) {
                int d = gen(p, e->kid[0]);
                return d < 0 || emit(p, c, 0, 0) ? -1 : d;
            }
        }
        /* fall through */
    case OP_ADD:
    case OP_SUB:
    case OP_MUL:
    case OP_DIV: {
        int a = gen(p, e->kid[0]), b = a < 0 ? -1 : gen(p, e->kid[1]);
        Code c = e->op == OP_ADD   ? C_ADD
                 : e->op == OP_SUB ? C_SUB
                 : e->op == OP_MUL ? C_MUL
                 : e->op == OP_DIV ? C_DIV
                                   : C_POW;
        if (b < 0 || emit(p, c, 0, 0))
            return -1;
        return a > b + 1 ? a : b + 1;
    }
    case OP_CALL: {
        int a = gen(p, e->kid[0]), b = e->nkids > 1 && a >= 0 ? gen(p, e->kid[1]) : 0;
        if (a < 0 || b < 0 || emit(p, e->nkids > 1 ? C_CALL2 : C_CALL1, e->func, 0))
            return -1;
        return a > b + 1 ? a : b + 1;
    }
    }
    return -1;
}

ExprProg *exprprog_compile(const Expr *e)
{
    ExprProg *p = calloc(1, sizeof *p);
    if (!p)
        return NULL;
    p->depth = gen(p, e);
    if (p->depth < 0 || p->depth > STACK_MAX)
        exprprog_free(&p);
    return p;
}

void exprprog_free(ExprProg **p)
{
    if (!p || !*p)
        return;
    free((*p)->code);
    free(*p);
    *p = NULL;
}

/* A one- or two-argument function through a tiny tree: the evaluator of expr.c. */
static double call(int f, int nargs, double a, double b)
{
    Expr ka = {.op = OP_NUM, .value = a, .slot = -1}, kb = {.op = OP_NUM, .value = b, .slot = -1};
    Expr c = {.op = OP_CALL, .func = f, .slot = -1, .nkids = nargs, .kid = {&ka, &kb}};
    return expr_eval(&c, NULL);
}

double exprprog_eval(const ExprProg *p, const double *slots)
{
    double st[STACK_MAX];
    int sp = 0;
    for (const Instr *i = p->code, *end = p->code + p->n; i < end; i++) {
        switch (i->code) {
        case C_CONST: st[sp++] = i->value; break;
        case C_SLOT: st[sp++] = slots[i->arg]; break;
        case C_NEG: st[sp - 1] = -st[sp - 1]; break;
        case C_ADD: sp--, st[sp - 1] += st[sp]; break;
        case C_SUB: sp--, st[sp - 1] -= st[sp]; break;
        case C_MUL: sp--, st[sp - 1] *= st[sp]; break;
        case C_DIV: sp--, st[sp - 1] /= st[sp]; break;
        case C_POW: sp--, st[sp - 1] = pow(st[sp - 1], st[sp]); break;
        case C_SQUARE: st[sp - 1] *= st[sp - 1]; break;
        case C_CUBE: st[sp - 1] *= st[sp - 1] * st[sp - 1]; break;
        case C_RECIP: st[sp - 1] = 1.0 / st[sp - 1]; break;
        case C_CALL1:
            st[sp - 1] = i->arg == F_SIN   ? sin(st[sp - 1])
                         : i->arg == F_COS ? cos(st[sp - 1])
                                           : call(i->arg, 1, st[sp - 1], 0);
            break;
        case C_CALL2: sp--, st[sp - 1] = call(i->arg, 2, st[sp - 1], st[sp]); break;
        }
    }
    return st[0];
}
