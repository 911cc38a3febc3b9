/* expr_int.h - the expression tree's node layout, shared by the modules that work on trees
 * (expr.c parses and evaluates, symbolic.c differentiates and simplifies, exprfmt.c prints).
 * Not part of the public interface: other code uses core/expr.h. */
#ifndef MECHANIM_EXPR_INT_H
#define MECHANIM_EXPR_INT_H

#include "core/expr.h"

typedef enum ExprOp {
    OP_NUM,
    OP_NAME,
    OP_NEG,
    OP_ADD,
    OP_SUB,
    OP_MUL,
    OP_DIV,
    OP_POW,
    OP_CALL
} ExprOp;

typedef enum ExprFunc {
    F_SIN,
    F_COS,
    F_TAN,
    F_ASIN,
    F_ACOS,
    F_ATAN,
    F_ATAN2,
    F_SINH,
    F_COSH,
    F_TANH,
    F_EXP,
    F_LOG,
    F_LOG10,
    F_SQRT,
    F_ABS,
    F_MIN,
    F_MAX,
    F_POW,
    F_HYPOT,
    F_FLOOR,
    F_CEIL,
    F_SIGN,
    F_ELLIPK,
    F_ELLIPE
} ExprFunc;

struct Expr {
    ExprOp op;
    double value; /* OP_NUM */
    char *name;   /* OP_NAME */
    int slot;     /* OP_NAME after binding, else -1 */
    int func;     /* OP_CALL: an ExprFunc */
    int nkids;
    Expr *kid[2];
    int depth; /* height of the tree: 1 for a leaf, 1 + the deepest kid's otherwise; every
                  builder keeps it, and none builds past EXPR_TREE_MAX_DEPTH (expr.h) */
};

/* The height a node with kids a and b (either may be NULL) would have. */
static inline int expr_depth_of(const Expr *a, const Expr *b)
{
    int da = a ? a->depth : 0, db = b ? b->depth : 0;
    return 1 + (da > db ? da : db);
}

/* Name and argument count of each function, indexed by ExprFunc. */
typedef struct ExprFuncInfo {
    const char *name;
    int nargs;
} ExprFuncInfo;
extern const ExprFuncInfo expr_func_info[];
#define EXPR_N_FUNCS (F_ELLIPE + 1)

#endif
