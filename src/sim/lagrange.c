/* lagrange.c - symbolic derivation of the equations of motion from L, and their numerical
 * solution for q'' (and the constraint forces) at a state. */
#include "sim/lagrange.h"

#include "core/exprprog.h"
#include "core/symbolic.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define N_MAX LAGRANGE_MAX_COORDS
#define C_MAX LAGRANGE_MAX_CONSTRAINTS
#define K_MAX (N_MAX + C_MAX)

struct LagrangeModel {
    int n, nc, np;
    char coord[N_MAX][32], vel[N_MAX][34], acc[N_MAX][35], lam[C_MAX][24];
    char **param; /* np parameter names, owned */
    Expr *L, *h;
    Expr *mom[N_MAX];      /* dL/dq_i' */
    Expr *M[N_MAX][N_MAX]; /* d2L/dq_i'dq_j' */
    Expr *F[N_MAX];        /* dL/dq_i + Q_i - (d2L/dq_i'dq) q' - d2L/dq_i'dt */
    Expr *A[C_MAX][N_MAX]; /* df_k/dq_j */
    Expr *c[C_MAX];        /* A q'' = c */
    Expr *lhs[N_MAX], *rhs[N_MAX];
    int conservative;
    int explicit_t, forced, moving; /* why h is not conserved */
    /* M, F, A and c compiled for the right-hand side */
    ExprProg *pM[N_MAX][N_MAX], *pF[N_MAX], *pA[C_MAX][N_MAX], *pc[C_MAX];
};

/* Slots: t, q, q', q'', lambda, parameters. */
static int slot_of(void *ctx, const char *name)
{
    const LagrangeModel *m = ctx;
    int n = m->n;
    if (!strcmp(name, "t"))
        return 0;
    for (int i = 0; i < n; i++) {
        if (!strcmp(name, m->coord[i]))
            return 1 + i;
        if (!strcmp(name, m->vel[i]))
            return 1 + n + i;
        if (!strcmp(name, m->acc[i]))
            return 1 + 2 * n + i;
    }
    for (int k = 0; k < m->nc; k++)
        if (!strcmp(name, m->lam[k]))
            return 1 + 3 * n + k;
    for (int k = 0; k < m->np; k++)
        if (!strcmp(name, m->param[k]))
            return 1 + 3 * n + m->nc + k;
    return -1;
}

static int n_slots(const LagrangeModel *m)
{
    return 1 + 3 * m->n + m->nc + m->np;
}

/* Slot values: on the stack for up to SMALL_PARAMS parameters, else on the heap. */
#define SMALL_PARAMS 64
typedef struct Slots {
    double *s;
    double small[1 + 3 * N_MAX + C_MAX + SMALL_PARAMS];
} Slots;

/* The slot array of b for m, or NULL when out of memory. Release with slots_release. */
static double *slots_get(const LagrangeModel *m, Slots *b)
{
    size_t n = (size_t)n_slots(m);
    b->s = n <= sizeof b->small / sizeof b->small[0] ? b->small : malloc(n * sizeof *b->s);
    return b->s;
}

static void slots_release(Slots *b)
{
    if (b->s != b->small)
        free(b->s);
    b->s = NULL;
}

/* memcpy of n doubles that tolerates src == NULL when n == 0 (memcpy does not). */
static void copy_doubles(double *dst, const double *src, int n)
{
    if (n > 0)
        memcpy(dst, src, (size_t)n * sizeof *dst);
}

/* Parse src (what names it in messages) and check its names against the model. */
static int parse(LagrangeModel *m, const char *src, const char *what, Expr **out, char *err,
                 size_t errsz)
{
    char msg[192];
    if (expr_parse(src, out, msg, sizeof msg) < 0 ||
        expr_bind(*out, slot_of, m, msg, sizeof msg) < 0) {
        snprintf(err, errsz, "%s = %s: %s", what, src, msg);
        expr_free(out);
        return -EINVAL;
    }
    return 0;
}

/* sum_j d e/d q_j q_j' + d e/d t: the time derivative of e(q, q', t) along q'' = 0. */
static Expr *convective(const LagrangeModel *m, const Expr *e)
{
    Expr *s = sym_diff(e, "t");
    for (int j = 0; j < m->n && s; j++)
        s = sym_add(s, sym_mul(sym_diff(e, m->coord[j]), sym_name(m->vel[j])));
    return sym_simplify(s);
}

static int set_names(LagrangeModel *m, const LagrangeSpec *sp, char *err, size_t errsz)
{
    if (sp->n_coords < 1 || sp->n_coords > N_MAX || sp->n_constraints < 0 ||
        sp->n_constraints > C_MAX || sp->n_params < 0 || (sp->n_params > 0 && !sp->params)) {
        snprintf(err, errsz, "1 to %d coordinates and at most %d constraints", N_MAX, C_MAX);
        return -EINVAL;
    }
    m->n = sp->n_coords, m->nc = sp->n_constraints, m->np = sp->n_params;
    for (int i = 0; i < m->n; i++) {
        if (strlen(sp->coords[i]) > 30)
            return snprintf(err, errsz, "coordinate name too long"), -EINVAL;
        snprintf(m->coord[i], sizeof m->coord[i], "%s", sp->coords[i]);
        snprintf(m->vel[i], sizeof m->vel[i], "%s'", sp->coords[i]);
        snprintf(m->acc[i], sizeof m->acc[i], "%s''", sp->coords[i]);
    }
    for (int k = 0; k < m->nc; k++)
        snprintf(m->lam[k], sizeof m->lam[k], "lambda_%d", k + 1);
    m->param = calloc((size_t)m->np + 1, sizeof *m->param);
    for (int k = 0; m->param && k < m->np; k++)
        if (!(m->param[k] = strdup(sp->params[k])))
            break;
    if (!m->param || (m->np > 0 && !m->param[m->np - 1])) {
        snprintf(err, errsz, "out of memory");
        return -ENOMEM;
    }
    return 0;
}

/* L itself: the given one, or T - V. */
static int build_L(LagrangeModel *m, const LagrangeSpec *sp, char *err, size_t errsz)
{
    if (sp->L)
        return parse(m, sp->L, "L", &m->L, err, errsz);
    if (!sp->T) {
        snprintf(err, errsz, "give L, or T (and V)");
        return -EINVAL;
    }
    Expr *T, *V = NULL;
    int rc = parse(m, sp->T, "T", &T, err, errsz);
    if (!rc && sp->V && (rc = parse(m, sp->V, "V", &V, err, errsz)) < 0)
        expr_free(&T);
    if (rc)
        return rc;
    Expr *L = V ? sym_sub(T, V) : T;
    m->L = L ? sym_expand(L) : NULL;
    expr_free(&L);
    return m->L ? 0 : -ENOMEM;
}

/* Momenta, mass matrix, force terms, printed equations. */
static int build_dynamics(LagrangeModel *m, const LagrangeSpec *sp, char *err, size_t errsz)
{
    int n = m->n, forced = 0;
    for (int i = 0; i < n; i++) {
        Expr *Q = NULL;
        char what[48];
        snprintf(what, sizeof what, "Q_%s", m->coord[i]);
        if (sp->Q[i] && parse(m, sp->Q[i], what, &Q, err, errsz) < 0)
            return -EINVAL;
        Q = Q ? sym_simplify(Q) : sym_number(0);
        forced |= !sym_is_number(Q, 0);
        Expr *mom = sym_diff(m->L, m->vel[i]);
        m->mom[i] = mom ? sym_expand(mom) : NULL;
        expr_free(&mom);
        Expr *dLdq = sym_diff(m->L, m->coord[i]);
        Expr *b = m->mom[i] ? convective(m, m->mom[i]) : NULL;
        Expr *acc_terms = sym_number(0);
        for (int j = 0; j < n; j++) {
            m->M[i][j] = m->mom[i] ? sym_diff(m->mom[i], m->vel[j]) : NULL;
            acc_terms = sym_add(acc_terms, sym_mul(sym_clone(m->M[i][j]), sym_name(m->acc[j])));
        }
        m->F[i] = sym_simplify(sym_sub(sym_add(sym_clone(dLdq), sym_clone(Q)), sym_clone(b)));
        Expr *lhs = sym_sub(sym_add(acc_terms, b), dLdq);
        m->lhs[i] = lhs ? sym_expand(lhs) : NULL; /* expanded: the form printed on a slide */
        expr_free(&lhs);
        m->rhs[i] = Q;
        if (!m->F[i] || !m->lhs[i])
            return -ENOMEM;
    }
    m->forced = forced, m->explicit_t = sym_depends(m->L, "t");
    m->conservative = !forced && !m->explicit_t;
    return 0;
}

/* Constraint rows: A = df/dq and c = -d/dt(A q' + df/dt) without its q'' part. */
static int build_constraints(LagrangeModel *m, const LagrangeSpec *sp, char *err, size_t errsz)
{
    for (int k = 0; k < m->nc; k++) {
        Expr *f;
        char what[32];
        snprintf(what, sizeof what, "constraint %d", k + 1);
        if (parse(m, sp->constraints[k], what, &f, err, errsz) < 0)
            return -EINVAL;
        m->moving |= sym_depends(f, "t");
        m->conservative &= !m->moving;
        Expr *g = sym_diff(f, "t");
        for (int j = 0; j < m->n; j++) {
            m->A[k][j] = sym_diff(f, m->coord[j]);
            g = sym_add(g, sym_mul(sym_clone(m->A[k][j]), sym_name(m->vel[j])));
            /* the multiplier's force on coordinate j appears on the equation's right side */
            m->rhs[j] = sym_simplify(
                sym_add(m->rhs[j], sym_mul(sym_name(m->lam[k]), sym_clone(m->A[k][j]))));
        }
        g = sym_simplify(g);
        m->c[k] = sym_simplify(sym_neg(convective(m, g)));
        expr_free(&g), expr_free(&f);
        if (!m->c[k])
            return -ENOMEM;
    }
    return 0;
}

/* h = sum q' dL/dq' - L. */
static int build_energy(LagrangeModel *m)
{
    Expr *h = sym_neg(sym_clone(m->L));
    for (int i = 0; i < m->n; i++)
        h = sym_add(h, sym_mul(sym_name(m->vel[i]), sym_clone(m->mom[i])));
    m->h = h ? sym_expand(h) : NULL;
    expr_free(&h);
    for (int i = 0; m->h && i < m->n; i++) { /* printed forms */
        Expr *r = sym_expand(m->rhs[i]);
        expr_free(&m->rhs[i]);
        m->rhs[i] = r;
    }
    return m->h ? 0 : -ENOMEM;
}

/* Compile what the right-hand side evaluates. */
static int compile_all(LagrangeModel *m, char *err, size_t errsz)
{
    int ok = 1;
    for (int i = 0; i < m->n; i++) {
        ok &= (m->pF[i] = exprprog_compile(m->F[i])) != NULL;
        for (int j = 0; j < m->n; j++)
            ok &= (m->pM[i][j] = exprprog_compile(m->M[i][j])) != NULL;
    }
    for (int c = 0; c < m->nc; c++) {
        ok &= (m->pc[c] = exprprog_compile(m->c[c])) != NULL;
        for (int j = 0; j < m->n; j++)
            ok &= (m->pA[c][j] = exprprog_compile(m->A[c][j])) != NULL;
    }
    if (!ok)
        snprintf(err, errsz, "out of memory");
    return ok ? 0 : -ENOMEM;
}

/* Bind every derived tree to the slot layout. */
static int bind_all(LagrangeModel *m, char *err, size_t errsz)
{
    Expr *all[N_MAX * N_MAX + 4 * N_MAX + C_MAX * (N_MAX + 1) + 2];
    int k = 0;
    all[k++] = m->L, all[k++] = m->h;
    for (int i = 0; i < m->n; i++) {
        all[k++] = m->mom[i], all[k++] = m->F[i], all[k++] = m->lhs[i], all[k++] = m->rhs[i];
        for (int j = 0; j < m->n; j++)
            all[k++] = m->M[i][j];
    }
    for (int c = 0; c < m->nc; c++) {
        all[k++] = m->c[c];
        for (int j = 0; j < m->n; j++)
            all[k++] = m->A[c][j];
    }
    for (int i = 0; i < k; i++) {
        if (!all[i]) {
            snprintf(err, errsz, "out of memory");
            return -ENOMEM;
        }
        if (expr_bind(all[i], slot_of, m, err, errsz) < 0)
            return -EINVAL;
    }
    return compile_all(m, err, errsz);
}

int lagrange_build(LagrangeModel **out, const LagrangeSpec *spec, char *err, size_t errsz)
{
    LagrangeModel *m = calloc(1, sizeof *m);
    *out = NULL;
    if (!m) {
        snprintf(err, errsz, "out of memory");
        return -ENOMEM;
    }
    int rc = set_names(m, spec, err, errsz);
    if (!rc)
        rc = build_L(m, spec, err, errsz);
    if (!rc)
        rc = build_dynamics(m, spec, err, errsz);
    if (!rc)
        rc = build_constraints(m, spec, err, errsz);
    if (!rc)
        rc = build_energy(m);
    if (!rc)
        rc = bind_all(m, err, errsz);
    if (rc < 0) {
        if (rc == -ENOMEM) /* the symbolic stage returns NULL for both */
            snprintf(err, errsz,
                     "the derived equations are too large (nested deeper than %d levels or "
                     "too many terms), or out of memory",
                     EXPR_TREE_MAX_DEPTH);
        lagrange_free(&m);
        return rc;
    }
    *out = m;
    return 0;
}

void lagrange_free(LagrangeModel **mp)
{
    if (!mp || !*mp)
        return;
    LagrangeModel *m = *mp;
    expr_free(&m->L), expr_free(&m->h);
    for (int i = 0; i < N_MAX; i++) {
        expr_free(&m->mom[i]), expr_free(&m->F[i]), expr_free(&m->lhs[i]), expr_free(&m->rhs[i]);
        exprprog_free(&m->pF[i]);
        for (int j = 0; j < N_MAX; j++)
            expr_free(&m->M[i][j]), exprprog_free(&m->pM[i][j]);
    }
    for (int k = 0; k < C_MAX; k++) {
        expr_free(&m->c[k]), exprprog_free(&m->pc[k]);
        for (int j = 0; j < N_MAX; j++)
            expr_free(&m->A[k][j]), exprprog_free(&m->pA[k][j]);
    }
    for (int k = 0; m->param && k < m->np; k++)
        free(m->param[k]);
    free(m->param);
    free(m);
    *mp = NULL;
}

static void singular_message(const LagrangeModel *m, const double *s, int col, char *err,
                             size_t errsz);

/* Fill the slots for (t, y, p); accelerations and multipliers zero. */
static void fill(const LagrangeModel *m, const double *p, double t, const double *y, double *s)
{
    int n = m->n;
    memset(s, 0, (size_t)n_slots(m) * sizeof *s);
    s[0] = t;
    copy_doubles(s + 1, y, 2 * n);
    copy_doubles(s + 1 + 3 * n + m->nc, p, m->np);
}

/* Solve K x = r (k x k, row-major, destroyed) by Gaussian elimination with partial pivoting.
 * Returns -1 - col for a (numerically) singular column. */
static int solve(int k, double *K, double *r, double *x)
{
    double scale = 0;
    for (int i = 0; i < k * k; i++)
        scale = fmax(scale, fabs(K[i]));
    for (int c = 0; c < k; c++) {
        int piv = c;
        for (int i = c + 1; i < k; i++)
            if (fabs(K[i * k + c]) > fabs(K[piv * k + c]))
                piv = i;
        if (!(fabs(K[piv * k + c]) > 1e-12 * scale))
            return -1 - c;
        for (int j = 0; piv != c && j < k; j++) {
            double tmp = K[c * k + j];
            K[c * k + j] = K[piv * k + j], K[piv * k + j] = tmp;
        }
        double tr = r[c];
        r[c] = r[piv], r[piv] = tr;
        for (int i = c + 1; i < k; i++) {
            double f = K[i * k + c] / K[c * k + c];
            for (int j = c; j < k; j++)
                K[i * k + j] -= f * K[c * k + j];
            r[i] -= f * r[c];
        }
    }
    for (int i = k - 1; i >= 0; i--) {
        double v = r[i];
        for (int j = i + 1; j < k; j++)
            v -= K[i * k + j] * x[j];
        x[i] = v / K[i * k + i];
    }
    return 0;
}

/* "the mass matrix is singular in coordinate(s) X, x": the coordinates whose column failed
 * and every coordinate with a zero mass-matrix row. */
static void singular_message(const LagrangeModel *m, const double *s, int col, char *err,
                             size_t errsz)
{
    char names[256] = "";
    size_t len = 0;
    for (int i = 0; i < m->n; i++) {
        double row = 0;
        for (int j = 0; j < m->n; j++)
            row = fmax(row, fabs(expr_eval(m->M[i][j], s)));
        if (i == col || row == 0)
            len += (size_t)snprintf(names + len, sizeof names - len, "%s%s", len ? ", " : "",
                                    m->coord[i]);
    }
    if (col >= m->n && !len) { /* no coordinate is at fault: the constraint's gradient is */
        snprintf(err, errsz,
                 "constraint %d depends on the others (the constraints are redundant or "
                 "contradictory)",
                 col - m->n + 1);
        return;
    }
    snprintf(err, errsz, "the mass matrix is singular in coordinate(s) %s", names);
}

/* Solve for q'' and lambda with the slot values s (t, q, q' and the parameters filled). */
static int accel_at(const LagrangeModel *m, double *s, double *qdd, double *lambda, char *err,
                    size_t errsz)
{
    int n = m->n, k = n + m->nc;
    double K[K_MAX * K_MAX], r[K_MAX], x[K_MAX];
    if (k == 1) { /* one coordinate, no constraint: q'' = F / M */
        double M = exprprog_eval(m->pM[0][0], s);
        if (!(fabs(M) > 0)) {
            singular_message(m, s, 0, err, errsz);
            return -EDOM;
        }
        qdd[0] = exprprog_eval(m->pF[0], s) / M;
        return 0;
    }
    memset(K, 0, (size_t)(k * k) * sizeof *K);
    for (int i = 0; i < n; i++) {
        r[i] = exprprog_eval(m->pF[i], s);
        for (int j = 0; j < n; j++)
            K[i * k + j] = exprprog_eval(m->pM[i][j], s);
    }
    for (int c = 0; c < m->nc; c++) {
        r[n + c] = exprprog_eval(m->pc[c], s);
        for (int j = 0; j < n; j++) {
            double a = exprprog_eval(m->pA[c][j], s);
            K[(n + c) * k + j] = a; /* A q'' = c */
            K[j * k + n + c] = -a;  /* M q'' - A^T lambda = F */
        }
    }
    int rc = solve(k, K, r, x);
    if (rc < 0) {
        singular_message(m, s, -1 - rc, err, errsz);
        return -EDOM;
    }
    copy_doubles(qdd, x, n);
    if (lambda)
        copy_doubles(lambda, x + n, m->nc);
    return 0;
}

int lagrange_accel(const LagrangeModel *m, const double *p, double t, const double *y, double *qdd,
                   double *lambda, char *err, size_t errsz)
{
    Slots b;
    double *s = slots_get(m, &b);
    if (!s) {
        snprintf(err, errsz, "out of memory");
        return -ENOMEM;
    }
    /* zero accelerations and multipliers: the singular-matrix message evaluates M with them */
    fill(m, p, t, y, s);
    int rc = accel_at(m, s, qdd, lambda, err, errsz);
    slots_release(&b);
    return rc;
}

double lagrange_eval(const LagrangeModel *m, const Expr *e, const double *p, double t,
                     const double *y, const double *qdd, const double *lambda)
{
    Slots b;
    double *s = slots_get(m, &b);
    if (!s)
        return NAN;
    fill(m, p, t, y, s);
    if (qdd)
        copy_doubles(s + 1 + 2 * m->n, qdd, m->n);
    if (lambda)
        copy_doubles(s + 1 + 3 * m->n, lambda, m->nc);
    double v = expr_eval(e, s);
    slots_release(&b);
    return v;
}

double lagrange_energy(const LagrangeModel *m, const double *p, double t, const double *y)
{
    return lagrange_eval(m, m->h, p, t, y, NULL, NULL);
}

int lagrange_coords(const LagrangeModel *m)
{
    return m->n;
}
int lagrange_constraints(const LagrangeModel *m)
{
    return m->nc;
}
int lagrange_conservative(const LagrangeModel *m)
{
    return m->conservative;
}

const char *lagrange_conservation_note(const LagrangeModel *m)
{
    if (m->conservative)
        return "conserved: L has no explicit t, every Q is zero and no constraint moves";
    if (m->moving)
        return "not conserved: a constraint moves with t (it does work)";
    if (m->forced)
        return "not conserved: a generalized force Q acts";
    return "not conserved: L depends on t explicitly";
}
const Expr *lagrange_eom_lhs(const LagrangeModel *m, int i)
{
    return m->lhs[i];
}
const Expr *lagrange_eom_rhs(const LagrangeModel *m, int i)
{
    return m->rhs[i];
}
const Expr *lagrange_momentum(const LagrangeModel *m, int i)
{
    return m->mom[i];
}
const Expr *lagrange_energy_expr(const LagrangeModel *m)
{
    return m->h;
}
const Expr *lagrange_lagrangian(const LagrangeModel *m)
{
    return m->L;
}
const char *lagrange_coord_name(const LagrangeModel *m, int i)
{
    return m->coord[i];
}
