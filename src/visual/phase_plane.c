/* phase_plane.c - the plane of a phase portrait as the tools that cover it see it (contours,
 * nullclines, the vector field): the panel's x and y are expressions of the system's two state
 * variables, and those tools need the way back, from a point of the window to its state. The
 * map must be affine (x = theta in degrees, y = a scaled velocity); it is measured from
 * differences about the first run's start and checked at two points far from it. */
#include "visual/figure_int.h"

#include <math.h>
#include <stdio.h>

static void map_state(PhasePlane *pl, const double *s, double out[2])
{
    varenv_set_state(&pl->v, pl->mem->params, pl->f->s->t0, s, 0);
    out[0] = expr_eval(pl->ex, pl->v.slots), out[1] = expr_eval(pl->ey, pl->v.slots);
}

/* Measure the affine map; 0, or -1 when it is not affine or x and y are not independent. */
static int measure(PhasePlane *pl)
{
    const double *b = pl->mem->y0;
    double h[2], p0[2], p1[2], p2[2];
    for (int k = 0; k < 2; k++)
        h[k] = fmax(1, fabs(b[k])), pl->b[k] = b[k];
    map_state(pl, b, p0);
    map_state(pl, (double[]){b[0] + h[0], b[1]}, p1);
    map_state(pl, (double[]){b[0], b[1] + h[1]}, p2);
    for (int r = 0; r < 2; r++) {
        pl->o[r] = p0[r];
        pl->a[r][0] = (p1[r] - p0[r]) / h[0], pl->a[r][1] = (p2[r] - p0[r]) / h[1];
    }
    double det = pl->a[0][0] * pl->a[1][1] - pl->a[0][1] * pl->a[1][0];
    double size = fabs(pl->a[0][0]) + fabs(pl->a[0][1]) + fabs(pl->a[1][0]) + fabs(pl->a[1][1]);
    if (!isfinite(det) || !(fabs(det) > 1e-12 * size * size))
        return -1;
    pl->inv[0][0] = pl->a[1][1] / det, pl->inv[0][1] = -pl->a[0][1] / det;
    pl->inv[1][0] = -pl->a[1][0] / det, pl->inv[1][1] = pl->a[0][0] / det;
    const double probe[2][2] = {{2.5, -3.25}, {-7.5, 11}};
    for (int k = 0; k < 2; k++) {
        double d[2] = {probe[k][0] * h[0], probe[k][1] * h[1]}, got[2];
        map_state(pl, (double[]){b[0] + d[0], b[1] + d[1]}, got);
        for (int r = 0; r < 2; r++) {
            double want = p0[r] + pl->a[r][0] * d[0] + pl->a[r][1] * d[1];
            if (!(fabs(got[r] - want) <= 1e-9 * (fabs(want) + size * (h[0] + h[1]))))
                return -1;
        }
    }
    return 0;
}

int phase_plane_open(Figure *f, const PanelState *p, PhasePlane *pl, char *err, size_t errsz)
{
    const ScenePanel *sp = p->spec;
    int m = 0;
    while (m < f->s->n_members && !p->series[m].n)
        m++;
    if (m == f->s->n_members)
        m = 0;
    *pl = (PhasePlane){.f = f, .p = p, .mem = &f->s->members[m]};
    for (int k = m + 1; k < f->s->n_members; k++)
        if (p->series[k].n && !phase_same_params(f->s, m, k)) {
            figure_warn(f, "[panel.%s]: the runs' parameters differ; its contours and field are "
                           "the first run's",
                        sp->name);
            break;
        }
    int rc = figure_axis_exprs(f, sp, m, &pl->v, &pl->ex, &pl->ey, err, errsz);
    if (rc)
        return rc;
    varenv_set_state(&pl->v, pl->mem->params, f->s->t0, pl->mem->y0, 1);
    if (measure(pl) < 0) {
        snprintf(err, errsz,
                 "%s: the panel's x and y must be independent and linear in the state variables "
                 "(as x = %s, y = %s), not x = %s, y = %s",
                 sp->plane_where, f->s->sys->state[0].name, f->s->sys->state[1].name, sp->x, sp->y);
        return -EINVAL;
    }
    return 0;
}

void phase_plane_close(PhasePlane *pl)
{
    expr_free(&pl->ex), expr_free(&pl->ey), varenv_free(&pl->v);
}

void phase_plane_state(const PhasePlane *pl, double x, double y, double s[2])
{
    double dx = x - pl->o[0], dy = y - pl->o[1];
    s[0] = pl->b[0] + pl->inv[0][0] * dx + pl->inv[0][1] * dy;
    s[1] = pl->b[1] + pl->inv[1][0] * dx + pl->inv[1][1] * dy;
}

double phase_plane_eval(PhasePlane *pl, const Expr *e, const double s[2])
{
    varenv_set_state(&pl->v, pl->mem->params, pl->f->s->t0, s, 0);
    return expr_eval(e, pl->v.slots);
}

void phase_plane_flow(const PhasePlane *pl, const double s[2], double out[2])
{
    const SystemClass *sys = pl->f->s->sys;
    double d[2];
    sys->rhs(sys, pl->mem->params, pl->f->s->t0, s, d);
    out[0] = pl->a[0][0] * d[0] + pl->a[0][1] * d[1];
    out[1] = pl->a[1][0] * d[0] + pl->a[1][1] * d[1];
}

void phase_plane_grid(const PhasePlane *pl, float cell_px, int *nx, int *ny)
{
    const Rect a = pl->p->axes;
    *nx = (int)fminf(PHASE_GRID_MAX, fmaxf(PHASE_GRID_MIN, (a.x1 - a.x0) / cell_px));
    *ny = (int)fminf(PHASE_GRID_MAX, fmaxf(PHASE_GRID_MIN, (a.y1 - a.y0) / cell_px));
}

void phase_plane_point(const PhasePlane *pl, int nx, int ny, double i, double j, double *x,
                       double *y)
{
    const PanelState *p = pl->p;
    *x = p->xlo + i * (p->xhi - p->xlo) / (nx - 1);
    *y = p->ylo + j * (p->yhi - p->ylo) / (ny - 1);
}
