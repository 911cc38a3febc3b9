/* lagsys.c - the run-time SystemClass of a Lagrangian model. The table is the first member of
 * LagSystem, so a slot that receives the table reaches the model through it. */
#include "sim/lagsys.h"

#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define N_MAX LAGRANGE_MAX_COORDS
#define C_MAX LAGRANGE_MAX_CONSTRAINTS
#define D_MAX (1 + 2 * N_MAX + C_MAX)

typedef struct LagSystem {
    SystemClass cls; /* first: the slots get &cls and convert it back */
    LagrangeModel *model;
    char name[64];
    SysParam *params;   /* n_param entries, owned */
    char **param_names; /* n_param names, owned */
    SysVar state[2 * N_MAX];
    char state_names[2 * N_MAX][36];
    SysVar derived[D_MAX];
    char derived_names[D_MAX][40];
} LagSystem;

static const LagSystem *self(const SystemClass *sys)
{
    return (const LagSystem *)sys;
}

/* y' = (q', q''); a singular mass matrix gives NaN, which the driver reports. */
static void lag_rhs(const SystemClass *sys, const double *p, double t, const double *y,
                    double *dydt)
{
    const LagSystem *ls = self(sys);
    int n = lagrange_coords(ls->model);
    char err[8];
    memmove(dydt, y + n, (size_t)n * sizeof *dydt);
    if (lagrange_accel(ls->model, p, t, y, dydt + n, NULL, err, sizeof err) < 0)
        for (int i = 0; i < n; i++)
            dydt[n + i] = NAN;
}

/* h, the momenta, the accelerations, the multipliers. */
static void lag_derived(const SystemClass *sys, const double *p, double t, const double *y,
                        double *out)
{
    const LagrangeModel *m = self(sys)->model;
    int n = lagrange_coords(m), nc = lagrange_constraints(m);
    double qdd[N_MAX], lam[C_MAX];
    char err[8];
    if (lagrange_accel(m, p, t, y, qdd, lam, err, sizeof err) < 0)
        for (int i = 0; i < N_MAX; i++)
            qdd[i] = NAN, lam[i < C_MAX ? i : 0] = NAN;
    out[0] = lagrange_energy(m, p, t, y);
    for (int i = 0; i < n; i++) {
        out[1 + i] = lagrange_eval(m, lagrange_momentum(m, i), p, t, y, qdd, lam);
        out[1 + n + i] = qdd[i];
    }
    for (int k = 0; k < nc; k++)
        out[1 + 2 * n + k] = lam[k];
}

/* Why the derivative is not finite: a singular mass matrix, named by its coordinates. */
static int lag_explain(const SystemClass *sys, const double *p, double t, const double *y,
                       char *err, size_t errsz)
{
    double qdd[N_MAX], lam[C_MAX];
    return lagrange_accel(self(sys)->model, p, t, y, qdd, lam, err, errsz) < 0;
}

/* h is conserved when L has no explicit t, every Q is zero and no constraint moves; its scale is
 * the larger of |V| and |h - V|, V being h with the velocities at rest. */
static void lag_invariants(const SystemClass *sys, const double *p, double t, const double *y,
                           double *scale)
{
    const LagrangeModel *m = self(sys)->model;
    int n = lagrange_coords(m);
    if (lagrange_conservative(m))
        scale[0] = system_energy_scale(sys, p, t, y, 0, n, n, 0.0);
}

static void name_vars(LagSystem *ls, const LagrangeSpec *sp)
{
    int n = sp->n_coords, nc = sp->n_constraints, d = 0;
    for (int i = 0; i < 2 * n; i++) {
        snprintf(ls->state_names[i], sizeof ls->state_names[i], "%s%s", sp->coords[i % n],
                 i < n ? "" : "'");
        ls->state[i] = (SysVar){ls->state_names[i], "", i < n ? "coordinate" : "velocity"};
    }
    snprintf(ls->derived_names[d], sizeof ls->derived_names[d], "h");
    ls->derived[d++] = (SysVar){ls->derived_names[0], "", "energy function sum q' dL/dq' - L"};
    for (int i = 0; i < n; i++) {
        snprintf(ls->derived_names[d], sizeof ls->derived_names[d], "p_%s", sp->coords[i]);
        ls->derived[d] = (SysVar){ls->derived_names[d], "", "generalized momentum dL/dq'"};
        d++;
    }
    for (int i = 0; i < n; i++) {
        snprintf(ls->derived_names[d], sizeof ls->derived_names[d], "%s''", sp->coords[i]);
        ls->derived[d] = (SysVar){ls->derived_names[d], "", "generalized acceleration"};
        d++;
    }
    for (int k = 0; k < nc; k++) {
        snprintf(ls->derived_names[d], sizeof ls->derived_names[d], "lambda_%d", k + 1);
        ls->derived[d] = (SysVar){ls->derived_names[d], "", "constraint force multiplier"};
        d++;
    }
    ls->cls.n_derived = d;
}

int lagsys_create(const SystemClass **out, const LagrangeSpec *sp, const char *name, char *err,
                  size_t errsz)
{
    *out = NULL;
    LagSystem *ls = calloc(1, sizeof *ls);
    if (!ls) {
        snprintf(err, errsz, "out of memory");
        return -ENOMEM;
    }
    int rc = lagrange_build(&ls->model, sp, err, errsz);
    if (rc < 0) {
        free(ls);
        return rc;
    }
    snprintf(ls->name, sizeof ls->name, "%s", name);
    ls->cls.n_param = sp->n_params;
    ls->params = calloc((size_t)sp->n_params + 1, sizeof *ls->params);
    ls->param_names = calloc((size_t)sp->n_params + 1, sizeof *ls->param_names);
    for (int i = 0; ls->params && ls->param_names && i < sp->n_params; i++)
        if (!(ls->param_names[i] = strdup(sp->params[i])))
            break;
    if (!ls->params || !ls->param_names ||
        (sp->n_params > 0 && !ls->param_names[sp->n_params - 1])) {
        snprintf(err, errsz, "out of memory");
        const SystemClass *c = &ls->cls;
        lagsys_destroy(&c);
        return -ENOMEM;
    }
    for (int i = 0; i < sp->n_params; i++) {
        ls->params[i] =
            (SysParam){ls->param_names[i], "",      0,
                       -DBL_MAX,           DBL_MAX, "a parameter of the Lagrangian ([params])"};
    }
    name_vars(ls, sp);
    SystemClass *c = &ls->cls;
    c->name = ls->name, c->doc = "equations of motion derived from the scene's Lagrangian";
    c->catalog_id = "L";
    c->n_param = sp->n_params, c->params = ls->params;
    c->n_state = 2 * sp->n_coords, c->state = ls->state;
    c->derived_vars = ls->derived;
    c->rhs = lag_rhs, c->derived = lag_derived, c->explain = lag_explain;
    c->invariants = lag_invariants;
    c->view_x = -1, c->view_y = -1, c->phase_q = 0, c->phase_p = sp->n_coords;
    *out = c;
    return 0;
}

void lagsys_destroy(const SystemClass **sys)
{
    if (!sys || !*sys)
        return;
    LagSystem *ls = (LagSystem *)*sys;
    lagrange_free(&ls->model);
    for (int i = 0; ls->param_names && i < ls->cls.n_param; i++)
        free(ls->param_names[i]);
    free(ls->param_names);
    free(ls->params);
    free(ls);
    *sys = NULL;
}

const LagrangeModel *lagsys_model(const SystemClass *sys)
{
    return sys && sys->rhs == lag_rhs ? self(sys)->model : NULL;
}
