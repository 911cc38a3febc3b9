/* phase_contours.c - level sets of a quantity over a phase portrait's plane ([panel] contours):
 * the energy contours, which are the trajectories of a conservative system, and the
 * separatrix, the level through the saddles, which divides motions of different kinds (a
 * pendulum's swings from its rotations).
 *
 * The quantity is sampled on a grid over the panel's window. The window is in the panel's
 * coordinates (its x and y expressions of the two state variables), so the panel's map from
 * states to the plane must be affine (x = theta in degrees, y = a scaled velocity): each grid
 * point is turned back into a state, and the quantity evaluated there. The levels are traced
 * by marching squares (core/contour.h). The separatrix levels are the quantity's values at the
 * saddles the window holds (sim/fixedpoints.h). Every run's parameters must be the first
 * drawn run's for the levels to be its trajectories; the first run's are used. */
#include "visual/figure_int.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Grid cells of about CELL_PX output pixels: linear interpolation along a 3 px edge puts a
 * level line within a small fraction of a pixel of the true curve wherever the quantity is
 * smooth on that scale. */
#define CELL_PX 3.0f
#define GRID_MIN 24
#define GRID_MAX 400

/* An automatic level closer than this fraction of the levels' spacing to a separatrix level
 * is left out: a thin line hugging the thick one reads as a blur. */
#define NEAR_SEPARATRIX 0.3

/* The affine map from states s to the plane: (x, y) = o + A (s - b). */
typedef struct Plane {
    double b[2], o[2], a[2][2], inv[2][2];
} Plane;

typedef struct Quantity {
    const Figure *f;
    const SceneMember *mem;
    VarEnv v;
    Expr *ex, *ey, *q;
} Quantity;

static void map_state(Quantity *qt, const double *s, double out[2])
{
    varenv_set_state(&qt->v, qt->mem->params, qt->f->s->t0, s, 0);
    out[0] = expr_eval(qt->ex, qt->v.slots), out[1] = expr_eval(qt->ey, qt->v.slots);
}

static double value_at(Quantity *qt, const double *s)
{
    varenv_set_state(&qt->v, qt->mem->params, qt->f->s->t0, s, 0);
    return expr_eval(qt->q, qt->v.slots);
}

/* The panel's map as an affine Plane, measured from differences about the run's start and
 * checked at two points far from it. Returns 0, or -1 (not affine, or x and y not independent). */
static int measure_plane(Quantity *qt, Plane *pl)
{
    const double *b = qt->mem->y0;
    double h[2], p0[2], p1[2], p2[2];
    for (int k = 0; k < 2; k++)
        h[k] = fmax(1, fabs(b[k])), pl->b[k] = b[k];
    map_state(qt, b, p0);
    map_state(qt, (double[]){b[0] + h[0], b[1]}, p1);
    map_state(qt, (double[]){b[0], b[1] + h[1]}, p2);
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
        map_state(qt, (double[]){b[0] + d[0], b[1] + d[1]}, got);
        for (int r = 0; r < 2; r++) {
            double want = p0[r] + pl->a[r][0] * d[0] + pl->a[r][1] * d[1];
            if (!(fabs(got[r] - want) <= 1e-9 * (fabs(want) + size * (h[0] + h[1]))))
                return -1;
        }
    }
    return 0;
}

static void plane_to_state(const Plane *pl, double x, double y, double s[2])
{
    double dx = x - pl->o[0], dy = y - pl->o[1];
    s[0] = pl->b[0] + pl->inv[0][0] * dx + pl->inv[0][1] * dy;
    s[1] = pl->b[1] + pl->inv[1][0] * dx + pl->inv[1][1] * dy;
}

/* The name of the system's conserved quantity with member m's parameters (the first derived
 * quantity its invariants slot names), or NULL. */
static const char *conserved_name(const Figure *f, const SceneMember *mem)
{
    const SystemClass *sys = f->s->sys;
    if (!sys->invariants || sys->n_derived < 1 || sys->n_derived > 64)
        return NULL;
    double scale[64];
    for (int j = 0; j < sys->n_derived; j++)
        scale[j] = -1;
    sys->invariants(sys, mem->params, f->s->t0, mem->y0, scale);
    for (int j = 0; j < sys->n_derived; j++)
        if (scale[j] >= 0)
            return sys->derived_vars[j].name;
    return NULL;
}

/* The first run the panel draws (its parameters are the contours'), or 0. */
static int first_member(const Figure *f, const PanelState *p)
{
    for (int m = 0; m < f->s->n_members; m++)
        if (p->series[m].n)
            return m;
    return 0;
}

/* A round spacing (1, 2, 2.5 or 5 times a power of ten) that puts about n levels in range r. */
static double round_step(double r, int n)
{
    double raw = r / (n + 1), p = pow(10, floor(log10(raw))), best = p;
    const double m[5] = {1, 2, 2.5, 5, 10};
    for (int i = 0; i < 5; i++)
        if (fabs(log(m[i] * p / raw)) < fabs(log(best / raw)))
            best = m[i] * p;
    return best;
}

/* The quantity's values at the saddles in the window, deduplicated, into lv; how many. */
static int saddle_levels(Quantity *qt, const PanelState *p, const Plane *pl, double *lv, int max)
{
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    for (int c = 0; c < 4; c++) {
        double s[2];
        plane_to_state(pl, c & 1 ? p->xhi : p->xlo, c & 2 ? p->yhi : p->ylo, s);
        for (int k = 0; k < 2; k++)
            lo[k] = fmin(lo[k], s[k]), hi[k] = fmax(hi[k], s[k]);
    }
    /* a saddle on the window's edge (the pendulum's at theta = +-pi) is still the window's */
    for (int k = 0; k < 2; k++) {
        double pad = 1e-6 * (hi[k] - lo[k]);
        lo[k] -= pad, hi[k] += pad;
    }
    FixedPoint fp[32];
    int n = fixedpoints_find(qt->f->s->sys, qt->mem->params, qt->f->s->t0, lo, hi, fp, 32), out = 0;
    for (int k = 0; k < n && out < max; k++) {
        if (fp[k].kind != FIXED_SADDLE)
            continue;
        double z = value_at(qt, fp[k].x);
        int dup = !isfinite(z);
        for (int j = 0; j < out && !dup; j++)
            dup = fabs(lv[j] - z) <= 1e-9 * fmax(1, fabs(z));
        if (!dup)
            lv[out++] = z;
    }
    return out;
}

/* Trace the levels lv[0..n) of grid z (nx x ny over the window) into out, in data units. */
static int trace(const PanelState *p, const double *z, int nx, int ny, const double *lv, int n,
                 ContourLines *out)
{
    for (int k = 0; k < n; k++)
        if (contour_trace(z, nx, ny, lv[k], out) < 0)
            return -ENOMEM;
    for (int q = 0; q < out->n_pts; q++) {
        out->x[q] = p->xlo + out->x[q] * (p->xhi - p->xlo) / (nx - 1);
        out->y[q] = p->ylo + out->y[q] * (p->yhi - p->ylo) / (ny - 1);
    }
    return 0;
}

/* The grid, its levels and their lines. */
static int contour_panel(Quantity *qt, PanelState *p, const Plane *pl)
{
    const ScenePanel *sp = p->spec;
    int nx = (int)fminf(GRID_MAX, fmaxf(GRID_MIN, (p->axes.x1 - p->axes.x0) / CELL_PX));
    int ny = (int)fminf(GRID_MAX, fmaxf(GRID_MIN, (p->axes.y1 - p->axes.y0) / CELL_PX));
    double *z = malloc((size_t)nx * ny * sizeof *z);
    if (!z)
        return -ENOMEM;
    double zmin = INFINITY, zmax = -INFINITY;
    for (int j = 0; j < ny; j++)
        for (int i = 0; i < nx; i++) {
            double s[2];
            plane_to_state(pl, p->xlo + i * (p->xhi - p->xlo) / (nx - 1),
                           p->ylo + j * (p->yhi - p->ylo) / (ny - 1), s);
            double v = value_at(qt, s);
            z[j * nx + i] = v;
            if (isfinite(v))
                zmin = fmin(zmin, v), zmax = fmax(zmax, v);
        }
    double sep[8], lv[64];
    int n_sep = sp->separatrix ? saddle_levels(qt, p, pl, sep, 8) : 0, n = 0;
    if (sp->n_levels < 0) {
        for (int k = 0; k < sp->n_level_values; k++)
            lv[n++] = sp->level[k];
    } else if (sp->n_levels > 0 && zmax > zmin) {
        /* round levels strictly inside the range, none at a minimum or maximum (a point) */
        double step = round_step(zmax - zmin, sp->n_levels);
        for (double k = ceil(zmin / step); k * step < zmax && n < 64; k++) {
            double v = k * step;
            int near = v - zmin < 0.02 * (zmax - zmin) || zmax - v < 0.02 * (zmax - zmin);
            for (int j = 0; j < n_sep && !near; j++)
                near = fabs(v - sep[j]) < NEAR_SEPARATRIX * step;
            if (!near)
                lv[n++] = v;
        }
    }
    int rc = trace(p, z, nx, ny, lv, n, &p->contours);
    if (!rc)
        rc = trace(p, z, nx, ny, sep, n_sep, &p->separatrix);
    free(z);
    if (sp->separatrix == 1 && n_sep == 0)
        figure_warn((Figure *)qt->f, "[panel.%s] separatrix: no saddle in the window",
                    sp->name);
    return rc;
}

int phase_contours_prepare(Figure *f, PanelState *p, char *err, size_t errsz)
{
    const ScenePanel *sp = p->spec;
    contour_free(&p->contours), contour_free(&p->separatrix);
    if (!sp->contours[0] || f->s->n_members == 0)
        return 0;
    int m = first_member(f, p);
    for (int k = m + 1; k < f->s->n_members; k++)
        if (p->series[k].n && !phase_same_params(f->s, m, k)) {
            figure_warn(f, "[panel.%s] contours: the runs' parameters differ; the levels are "
                           "the first run's",
                        sp->name);
            break;
        }
    Quantity qt = {.f = f, .mem = &f->s->members[m]};
    int rc = figure_axis_exprs(f, sp, m, &qt.v, &qt.ex, &qt.ey, err, errsz);
    const char *src = sp->contours;
    if (!rc && !strcmp(src, "yes") && !(src = conserved_name(f, qt.mem))) {
        snprintf(err, errsz,
                 "%s: %s conserves nothing with these parameters; give the quantity as an "
                 "expression",
                 sp->contours_where, f->s->sys->name);
        rc = -EINVAL;
    }
    if (!rc) {
        rc = varenv_compile(&qt.v, src, sp->contours_where, &qt.q, err, errsz);
    }
    Plane pl;
    if (!rc) {
        varenv_set_state(&qt.v, qt.mem->params, f->s->t0, qt.mem->y0, 1);
        if (measure_plane(&qt, &pl) < 0) {
            snprintf(err, errsz,
                     "%s: the panel's x and y must be independent and linear in the state "
                     "variables (as x = %s, y = %s), not x = %s, y = %s",
                     sp->contours_where, f->s->sys->state[0].name, f->s->sys->state[1].name,
                     sp->x, sp->y);
            rc = -EINVAL;
        }
    }
    if (!rc)
        rc = contour_panel(&qt, p, &pl);
    expr_free(&qt.ex), expr_free(&qt.ey), expr_free(&qt.q), varenv_free(&qt.v);
    return rc;
}

float phase_contours_separatrix_width(const Figure *f)
{
    return fmaxf(1.5f, 2.5f * f->u);
}

static void draw_lines(DrawList *dl, const PanelState *p, const ContourLines *c, Stroke st)
{
    for (int k = 0; k < c->n; k++) {
        Vec2 pts[1024];
        int n = 0;
        for (int q = c->first[k]; q < c->first[k] + c->count[k]; q++) {
            pts[n++] = panel_map(p, c->x[q], c->y[q]);
            if (n == 1024) { /* a long line goes out in pieces that share their ends */
                drawlist_polyline(dl, pts, NULL, n, st);
                pts[0] = pts[n - 1], n = 1;
            }
        }
        if (n >= 2)
            drawlist_polyline(dl, pts, NULL, n, st);
    }
}

void phase_contours_draw(const Figure *f, const PanelState *p, int separatrix, int clip,
                         DrawList *dl)
{
    const Theme *th = f->theme;
    if (separatrix) {
        draw_lines(dl, p, &p->separatrix,
                   (Stroke){.color = th->ink, .width = phase_contours_separatrix_width(f), .clip = clip});
        return;
    }
    /* halfway between the grid's grey and the muted ink: under the runs, over the grid */
    Color c = {0.5f * (th->grid.r + th->muted.r), 0.5f * (th->grid.g + th->muted.g),
               0.5f * (th->grid.b + th->muted.b), 1};
    draw_lines(dl, p, &p->contours, (Stroke){.color = c, .width = fmaxf(1.0f, f->u), .clip = clip});
}
