/* varenv.h - the variables an expression of a run sees in the visual stage: t, the state, the
 * derived quantities, the same at t0 with a "_0" suffix, an optional curve parameter, then any
 * scene name (evaluated once from the run's scope). Expressions are compiled once per run and
 * evaluated for each sample or frame. */
#ifndef MECHANIM_VARENV_H
#define MECHANIM_VARENV_H

#include <stddef.h>

#include "core/expr.h"
#include "scene/scope.h"
#include "sim/system.h"

typedef struct VarEnv {
    const SystemClass *sys;
    Scope *scope;
    const char *param; /* overlay parameter name, or NULL */
    double *slots;     /* [t, state, derived, state_0, derived_0, param, extras...] */
    int n_fixed;       /* slots before the extras */
    int n_extra;
    char extra[32][64]; /* names of the extras */
    int failed;
    char why[192];
} VarEnv;

/* Set up v for system sys with scope (borrowed) and an optional parameter name (NULL).
 * Returns 0 or -ENOMEM. Free with varenv_free. */
int varenv_init(VarEnv *v, const SystemClass *sys, Scope *scope, const char *param);
void varenv_free(VarEnv *v);

/* Put time t and state y (and its derived values) into the slots; initial = 1 for the _0 set. */
void varenv_set_state(VarEnv *v, const double *p, double t, const double *y, int initial);

/* Parse and bind src; `what` names the scene and section in messages. */
int varenv_compile(VarEnv *v, const char *src, const char *what, Expr **out, char *err,
                   size_t errsz);

/* The slot of the curve parameter. */
int varenv_param_slot(const VarEnv *v);

#endif
