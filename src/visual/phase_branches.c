/* phase_branches.c - a diagram of a system's equilibria against one of its parameters
 * ([panel] equilibria = NAME, FROM, TO): a bifurcation diagram, such as the bead on the
 * spinning hoop's pitchfork at omega^2 = g/a (catalog S-49).
 *
 * The parameter is swept over SWEEP_STEPS + 1 values. At each, the equilibria are found
 * (sim/fixedpoints.h) over the coordinate's range that the panel's ylim shows (its y must be
 * linear in the coordinate) and velocities about zero, and mapped through the panel's x (which
 * may use the parameter's name) and y. Points of consecutive values join into branches when
 * they agree in stability and lie close; a branch that starts part way (an arm of a pitchfork)
 * starts from the nearest point of the value before, so that it leaves the branch it splits
 * from. Stable branches (centres, stable nodes and foci) are drawn solid, unstable ones dashed. */
#include "visual/figure_int.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define SWEEP_STEPS 240
/* Points of consecutive values closer than this fraction of the y range join. */
#define JOIN_FRACTION 0.08
/* Points of one value closer than this fraction of the y range are one. */
#define MERGE_FRACTION 0.005

typedef struct Sweep {
    const Figure *f;
    PanelState *p;
    const SceneMember *mem;
    VarEnv v;
    Expr *ex, *ey;
    double lo[2], hi[2]; /* the search window over the states */
} Sweep;

/* The coordinate's range from the panel's ylim: y at two coordinates (velocity 0) gives the
 * slope; two more check that y is linear in it. 0, or -1. */
static int search_window(Sweep *sw, const double *params)
{
    const ScenePanel *sp = sw->p->spec;
    double y[4];
    const double at[4] = {0, 1, 2.5, -3.25};
    for (int k = 0; k < 4; k++) {
        varenv_set_state(&sw->v, params, sw->f->s->t0, (double[]){at[k], 0}, 0);
        y[k] = expr_eval(sw->ey, sw->v.slots);
    }
    double slope = y[1] - y[0];
    if (!isfinite(slope) || slope == 0)
        return -1;
    for (int k = 2; k < 4; k++)
        if (!(fabs(y[k] - (y[0] + slope * at[k])) <= 1e-9 * (fabs(y[k]) + fabs(slope))))
            return -1;
    double a = (sp->ylim[0] - y[0]) / slope, b = (sp->ylim[1] - y[0]) / slope;
    double pad = 1e-6 * fabs(b - a); /* an equilibrium on the window's edge is the window's */
    sw->lo[0] = fmin(a, b) - pad, sw->hi[0] = fmax(a, b) + pad;
    sw->lo[1] = -1, sw->hi[1] = 1;
    return 0;
}

static int is_stable(FixedKind k)
{
    return k == FIXED_CENTRE || fixedpoints_stable(k) > 0;
}

/* Add point (x, y) of stability st at column col to the branches. `prev` holds the points of
 * the column before (np of them), for a new branch's first point. */
static int add_point(PanelState *p, double x, double y, int st, int col, const double (*prev)[2],
                     int np, int *last_col, int *taken)
{
    double join = JOIN_FRACTION * (p->spec->ylim[1] - p->spec->ylim[0]);
    int best = -1;
    for (int b = 0; b < p->n_branches; b++) {
        const Series *s = &p->branch[b];
        if (last_col[b] != col - 1 || taken[b] || p->branch_stable[b] != st)
            continue;
        double d = fabs(s->y[s->n - 1] - y);
        if (d < join && (best < 0 || d < fabs(p->branch[best].y[p->branch[best].n - 1] - y)))
            best = b;
    }
    if (best < 0) {
        if (p->n_branches == FIGURE_MAX_BRANCHES)
            return 0;
        best = p->n_branches++;
        Series *s = &p->branch[best];
        s->x = malloc((SWEEP_STEPS + 2) * sizeof *s->x);
        s->y = malloc((SWEEP_STEPS + 2) * sizeof *s->y);
        if (!s->x || !s->y)
            return -ENOMEM;
        s->n = 0;
        p->branch_stable[best] = st;
        int near = -1; /* where it splits from */
        for (int q = 0; q < np; q++)
            if (fabs(prev[q][1] - y) < join && (near < 0 || fabs(prev[q][1] - y) < fabs(prev[near][1] - y)))
                near = q;
        if (near >= 0)
            s->x[s->n] = prev[near][0], s->y[s->n++] = prev[near][1];
    }
    Series *s = &p->branch[best];
    s->x[s->n] = x, s->y[s->n++] = y;
    last_col[best] = col, taken[best] = 1;
    return 0;
}

/* A stable and an unstable branch that both end at one value, close together, meet at a fold
 * (a saddle-node: the two equilibria merge and vanish) between that value and the next: each
 * is carried on to the point midway between their ends, so that the curve turns there rather
 * than stopping short in two ends; when one stops a value before the other, it runs on to the
 * other's end. (The buffers hold SWEEP_STEPS + 2 points: a branch holds at
 * most one point per value, one it starts from, and this one.) */
static void close_folds(PanelState *p, const int *last_col)
{
    double join = JOIN_FRACTION * (p->spec->ylim[1] - p->spec->ylim[0]);
    int done[FIGURE_MAX_BRANCHES] = {0}; /* each end meets one other */
    for (int a = 0; a < p->n_branches; a++)
        for (int b = 0; b < p->n_branches; b++) {
            Series *sa = &p->branch[a], *sb = &p->branch[b];
            if (done[a] || done[b] || !p->branch_stable[a] || p->branch_stable[b] ||
                abs(last_col[a] - last_col[b]) > 1 || last_col[a] == SWEEP_STEPS ||
                last_col[b] == SWEEP_STEPS || sa->n < 2 || sb->n < 2)
                continue;
            double ya = sa->y[sa->n - 1], yb = sb->y[sb->n - 1];
            if (fabs(ya - yb) >= 2 * join)
                continue;
            if (last_col[a] == last_col[b]) { /* both to the point midway */
                double x = 0.5 * (sa->x[sa->n - 1] + sb->x[sb->n - 1]), y = 0.5 * (ya + yb);
                sa->x[sa->n] = x, sa->y[sa->n++] = y;
                sb->x[sb->n] = x, sb->y[sb->n++] = y;
            } else { /* the one that stops a value sooner runs on to the other's end (the
                        fold point itself, found as one of them) */
                Series *early = last_col[a] < last_col[b] ? sa : sb, *late = early == sa ? sb : sa;
                early->x[early->n] = late->x[late->n - 1];
                early->y[early->n] = late->y[late->n - 1], early->n++;
            }
            done[a] = done[b] = 1;
        }
}

static int sweep_branches(Sweep *sw)
{
    const Scene *s = sw->f->s;
    const ScenePanel *sp = sw->p->spec;
    double params[64];
    int last_col[FIGURE_MAX_BRANCHES], np = 0, slot = varenv_param_slot(&sw->v);
    double prev[32][2], cur[32][2];
    memcpy(params, sw->mem->params, (size_t)s->sys->n_param * sizeof *params);
    for (int col = 0; col <= SWEEP_STEPS; col++) {
        double value = sp->sweep[0] + (sp->sweep[1] - sp->sweep[0]) * col / SWEEP_STEPS;
        params[sp->sweep_index] = value;
        FixedPoint fp[32];
        int n = fixedpoints_find(s->sys, params, s->t0, sw->lo, sw->hi, fp, 32), nc = 0;
        int taken[FIGURE_MAX_BRANCHES] = {0};
        for (int k = 0; k < n; k++) {
            if (fp[k].kind == FIXED_DEGENERATE)
                continue; /* the bifurcation point itself: its neighbours meet there */
            varenv_set_state(&sw->v, params, s->t0, fp[k].x, 0);
            sw->v.slots[slot] = value;
            double x = expr_eval(sw->ex, sw->v.slots), y = expr_eval(sw->ey, sw->v.slots);
            /* near a degenerate point (the pitchfork itself) the search stops at many roots
             * of a flat residual: one point of a column per MERGE_FRACTION of the y range */
            int dup = !isfinite(x) || !isfinite(y);
            for (int q = 0; q < nc && !dup; q++)
                dup = fabs(cur[q][1] - y) < MERGE_FRACTION * (sp->ylim[1] - sp->ylim[0]);
            if (dup)
                continue;
            int rc = add_point(sw->p, x, y, is_stable(fp[k].kind), col, (const double (*)[2])prev, np,
                               last_col, taken);
            if (rc < 0)
                return rc;
            if (nc < 32)
                cur[nc][0] = x, cur[nc++][1] = y;
        }
        memcpy(prev, cur, (size_t)nc * sizeof prev[0]);
        np = nc;
    }
    close_folds(sw->p, last_col);
    return 0;
}

int phase_branches_prepare(Figure *f, PanelState *p, char *err, size_t errsz)
{
    const ScenePanel *sp = p->spec;
    p->n_branches = 0;
    if (!sp->sweep_param[0] || f->s->n_members == 0)
        return 0;
    Sweep sw = {.f = f, .p = p, .mem = &f->s->members[0]};
    char what[600];
    snprintf(what, sizeof what, "%s: [panel.%s]", f->s->path, sp->name);
    int rc = varenv_init(&sw.v, f->s->sys, sw.mem->scope, sp->sweep_param);
    if (!rc)
        rc = varenv_compile(&sw.v, sp->x, what, &sw.ex, err, errsz);
    if (!rc)
        rc = varenv_compile(&sw.v, sp->y, what, &sw.ey, err, errsz);
    if (!rc) {
        varenv_set_state(&sw.v, sw.mem->params, f->s->t0, sw.mem->y0, 1);
        sw.v.slots[varenv_param_slot(&sw.v)] = sp->sweep[0];
        if (search_window(&sw, sw.mem->params) < 0) {
            snprintf(err, errsz,
                     "%s: the panel's y must be linear in the coordinate %s, which its ylim "
                     "bounds for the search, not y = %s",
                     sp->plane_where, f->s->sys->state[0].name, sp->y);
            rc = -EINVAL;
        }
    }
    if (!rc)
        rc = sweep_branches(&sw);
    expr_free(&sw.ex), expr_free(&sw.ey), varenv_free(&sw.v);
    return rc;
}

void phase_branches_free(PanelState *p)
{
    for (int b = 0; b < p->n_branches; b++)
        free(p->branch[b].x), free(p->branch[b].y);
    p->n_branches = 0;
}

void phase_branches_look(const Figure *f, int stable, Stroke *st)
{
    float w = fmaxf(1.0f, 2.2f * f->u);
    *st = (Stroke){.color = f->theme->ink, .width = w, .clip = -1};
    if (!stable)
        st->dash_on = 3.0f * w, st->dash_off = 2.0f * w;
}

void phase_branches_draw(const Figure *f, const PanelState *p, int clip, DrawList *dl)
{
    for (int b = 0; b < p->n_branches; b++) {
        const Series *s = &p->branch[b];
        if (s->n < 2)
            continue;
        Vec2 *pts = malloc((size_t)s->n * sizeof *pts);
        if (!pts) {
            dl->oom = 1;
            return;
        }
        for (int i = 0; i < s->n; i++)
            pts[i] = panel_map(p, s->x[i], s->y[i]);
        Stroke st;
        phase_branches_look(f, p->branch_stable[b], &st);
        st.clip = clip;
        drawlist_polyline(dl, pts, NULL, s->n, st);
        free(pts);
    }
}
