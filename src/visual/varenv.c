/* varenv.c - variable slots of a run for the visual stage's expressions. */
#include "visual/varenv.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { SLOT_T = 0 };

/* The variables an axis expression of member m sees: t, the state, the derived quantities, the
 * same at t0 with a "_0" suffix, then any scope name (evaluated once). */

static int resolve(void *ctx, const char *name)
{
    VarEnv *v = ctx;
    const SystemClass *sys = v->sys;
    int ns = sys->n_state, nd = sys->n_derived;
    char base[64];
    snprintf(base, sizeof base, "%s", name);
    size_t n = strlen(base);
    int initial = n > 2 && !strcmp(base + n - 2, "_0");
    if (initial)
        base[n - 2] = 0;
    if (!strcmp(name, "t"))
        return SLOT_T;
    if (v->param && !strcmp(name, v->param))
        return 1 + 2 * (ns + nd);
    for (int i = 0; i < ns; i++)
        if (!strcmp(sys->state[i].name, base))
            return 1 + i + (initial ? ns + nd : 0);
    for (int j = 0; j < nd; j++)
        if (!strcmp(sys->derived_vars[j].name, base))
            return 1 + ns + j + (initial ? ns + nd : 0);
    for (int k = 0; k < v->n_extra; k++)
        if (!strcmp(v->extra[k], name))
            return v->n_fixed + k;
    if (v->n_extra == 32)
        return -1;
    double val;
    if (scope_get(v->scope, name, &val, v->why, sizeof v->why) < 0)
        return -1;
    snprintf(v->extra[v->n_extra], sizeof v->extra[0], "%s", name);
    v->slots[v->n_fixed + v->n_extra] = val;
    return v->n_fixed + v->n_extra++;
}

int varenv_init(VarEnv *v, const SystemClass *sys, Scope *scope, const char *param)
{
    memset(v, 0, sizeof *v);
    v->sys = sys, v->scope = scope, v->param = param;
    v->n_fixed = 2 + 2 * (sys->n_state + sys->n_derived);
    v->slots = calloc((size_t)v->n_fixed + 32, sizeof(double));
    return v->slots ? 0 : -ENOMEM;
}

/* Put time t and state y (with its derived values) into the slots; `initial` for the _0 set. */
void varenv_set_state(VarEnv *v, const double *p, double t, const double *y, int initial)
{
    const SystemClass *sys = v->sys;
    int ns = sys->n_state, nd = sys->n_derived, off = 1 + (initial ? ns + nd : 0);
    if (!initial)
        v->slots[SLOT_T] = t;
    memcpy(v->slots + off, y, (size_t)ns * sizeof(double));
    if (sys->derived)
        sys->derived(sys, p, t, y, v->slots + off + ns);
}

/* Parse and bind an expression in env; message names the scene and panel. */
int varenv_compile(VarEnv *v, const char *src, const char *what, Expr **out, char *err,
                   size_t errsz)
{
    char msg[192];
    if (expr_parse(src, out, msg, sizeof msg) < 0 ||
        expr_bind(*out, resolve, v, msg, sizeof msg) < 0) {
        snprintf(err, errsz, "%s: '%s': %s%s%s", what, src, msg, v->why[0] ? ": " : "", v->why);
        expr_free(out);
        return -EINVAL;
    }
    return 0;
}

void varenv_free(VarEnv *v)
{
    free(v->slots);
    v->slots = NULL;
}

int varenv_param_slot(const VarEnv *v)
{
    return 1 + 2 * (v->sys->n_state + v->sys->n_derived);
}
