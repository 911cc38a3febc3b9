/* fixedpoints.c - equilibria of planar systems (fixedpoints.h). */
#include "sim/fixedpoints.h"

#include <math.h>
#include <stdlib.h>

#define SEEDS 17         /* seeds per axis */
#define MAX_STEPS 60     /* Newton steps per seed */
#define RESIDUAL 1e-9    /* a root's residual, relative to the typical right-hand side */
#define SAME 1e-6        /* roots closer than this (relative to the window) are one */
#define FD_STEP 1e-6     /* central-difference step, relative to the window */
#define CENTRE_TR 1e-6   /* |tr| below this times sqrt(det): a centre */
#define DEGENERATE 1e-9  /* |det| below this times (|tr| + sqrt|det|)^2: degenerate */

static const char *const NAMES[FIXED_KIND_COUNT] = {
    "saddle",        "centre",      "stable focus", "unstable focus",
    "stable node",   "unstable node", "degenerate",
};

const char *fixedpoints_kind_name(FixedKind k)
{
    return (unsigned)k < FIXED_KIND_COUNT ? NAMES[k] : "?";
}

int fixedpoints_stable(FixedKind k)
{
    return k == FIXED_STABLE_FOCUS || k == FIXED_STABLE_NODE ? 1
           : k == FIXED_SADDLE || k == FIXED_UNSTABLE_FOCUS || k == FIXED_UNSTABLE_NODE ? -1
                                                                                     : 0;
}

FixedKind fixedpoints_classify(double tr, double det)
{
    double scale = fabs(tr) + sqrt(fabs(det));
    if (scale == 0 || fabs(det) <= DEGENERATE * scale * scale)
        return FIXED_DEGENERATE;
    if (det < 0)
        return FIXED_SADDLE;
    if (fabs(tr) <= CENTRE_TR * sqrt(det))
        return FIXED_CENTRE;
    int focus = tr * tr < 4 * det;
    if (tr < 0)
        return focus ? FIXED_STABLE_FOCUS : FIXED_STABLE_NODE;
    return focus ? FIXED_UNSTABLE_FOCUS : FIXED_UNSTABLE_NODE;
}

/* One problem: the system, its parameters and time, and the window's scales. */
typedef struct Problem {
    const SystemClass *sys;
    const double *p;
    double t;
    double scale[2];
} Problem;

static void rhs(const Problem *q, const double x[2], double f[2])
{
    q->sys->rhs(q->sys, q->p, q->t, x, f);
}

/* The size of f measured in window units per unit time. */
static double size_of(const Problem *q, const double f[2])
{
    return hypot(f[0] / q->scale[0], f[1] / q->scale[1]);
}

/* The Jacobian at x by central differences: j[r][c] = d f_r / d x_c. */
static void jacobian(const Problem *q, const double x[2], double j[2][2])
{
    for (int c = 0; c < 2; c++) {
        double h = FD_STEP * q->scale[c], a[2] = {x[0], x[1]}, b[2] = {x[0], x[1]}, fa[2], fb[2];
        a[c] += h, b[c] -= h;
        rhs(q, a, fa);
        rhs(q, b, fb);
        for (int r = 0; r < 2; r++)
            j[r][c] = (fa[r] - fb[r]) / (2 * h);
    }
}

/* Newton's method from x (overwritten); returns 1 when it converged to a residual below tol. */
static int newton(const Problem *q, double x[2], double tol)
{
    double f[2];
    rhs(q, x, f);
    double r = size_of(q, f);
    for (int step = 0; step < MAX_STEPS && isfinite(r); step++) {
        if (r <= tol)
            return 1;
        double j[2][2];
        jacobian(q, x, j);
        double det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        double norm = fabs(j[0][0]) + fabs(j[0][1]) + fabs(j[1][0]) + fabs(j[1][1]);
        if (!isfinite(det) || fabs(det) <= 1e-14 * norm * norm)
            return 0; /* a singular Jacobian: this seed leads nowhere definite */
        double d[2] = {(-f[0] * j[1][1] + f[1] * j[0][1]) / det,
                       (-f[1] * j[0][0] + f[0] * j[1][0]) / det};
        /* halve the step until the residual falls (a damped Newton step) */
        double lam = 1, y[2], fy[2], ry = INFINITY;
        for (int k = 0; k < 14; k++, lam *= 0.5) {
            y[0] = x[0] + lam * d[0], y[1] = x[1] + lam * d[1];
            rhs(q, y, fy);
            ry = size_of(q, fy);
            if (ry < r)
                break;
        }
        if (!(ry < r))
            return 0;
        x[0] = y[0], x[1] = y[1], f[0] = fy[0], f[1] = fy[1], r = ry;
    }
    return r <= tol;
}

static int cmp_points(const void *a, const void *b)
{
    const FixedPoint *u = a, *v = b;
    if (u->x[0] != v->x[0])
        return u->x[0] < v->x[0] ? -1 : 1;
    return u->x[1] < v->x[1] ? -1 : u->x[1] > v->x[1];
}

int fixedpoints_find(const SystemClass *sys, const double *p, double t, const double lo[2],
                     const double hi[2], FixedPoint *out, int max)
{
    if (!sys || sys->n_state != 2 || !(hi[0] > lo[0]) || !(hi[1] > lo[1]) || max < 0)
        return -1;
    Problem q = {sys, p, t, {hi[0] - lo[0], hi[1] - lo[1]}};
    /* the right-hand side's typical size over the window sets what counts as zero */
    double typical = 0;
    int counted = 0;
    for (int a = 0; a < SEEDS; a++)
        for (int b = 0; b < SEEDS; b++) {
            double x[2] = {lo[0] + q.scale[0] * (a + 0.5) / SEEDS,
                           lo[1] + q.scale[1] * (b + 0.5) / SEEDS},
                   f[2];
            rhs(&q, x, f);
            double s = size_of(&q, f);
            if (isfinite(s))
                typical += s, counted++;
        }
    typical = counted ? typical / counted : 0;
    double tol = RESIDUAL * (typical > 0 ? typical : 1);
    int n = 0;
    for (int a = 0; a < SEEDS; a++)
        for (int b = 0; b < SEEDS; b++) {
            double x[2] = {lo[0] + q.scale[0] * a / (SEEDS - 1),
                           lo[1] + q.scale[1] * b / (SEEDS - 1)};
            if (!newton(&q, x, tol))
                continue;
            int inside = 1, dup = 0;
            for (int i = 0; i < 2; i++)
                inside &= x[i] >= lo[i] - 1e-9 * q.scale[i] && x[i] <= hi[i] + 1e-9 * q.scale[i];
            for (int k = 0; k < n && !dup; k++)
                dup = fabs(out[k].x[0] - x[0]) < SAME * q.scale[0] &&
                      fabs(out[k].x[1] - x[1]) < SAME * q.scale[1];
            if (!inside || dup || n >= max)
                continue;
            double j[2][2];
            jacobian(&q, x, j);
            FixedPoint *fp = &out[n++];
            fp->x[0] = x[0], fp->x[1] = x[1];
            fp->trace = j[0][0] + j[1][1];
            fp->det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
            fp->kind = fixedpoints_classify(fp->trace, fp->det);
        }
    qsort(out, (size_t)n, sizeof *out, cmp_points);
    return n;
}
