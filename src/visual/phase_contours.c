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
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Grid cells of about CELL_PX output pixels: linear interpolation along a 3 px edge puts a
 * level line within a small fraction of a pixel of the true curve wherever the quantity is
 * smooth on that scale. */
#define CELL_PX 3.0f

/* An automatic level closer than this fraction of the levels' spacing to a separatrix level
 * is left out: a thin line hugging the thick one reads as a blur. */
#define NEAR_SEPARATRIX 0.3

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

/* The quantity q's values at the saddles in the window, deduplicated, into lv; how many. */
static int saddle_levels(PhasePlane *pl, const Expr *q, double *lv, int max)
{
    const PanelState *p = pl->p;
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    for (int c = 0; c < 4; c++) {
        double s[2];
        phase_plane_state(pl, c & 1 ? p->xhi : p->xlo, c & 2 ? p->yhi : p->ylo, s);
        for (int k = 0; k < 2; k++)
            lo[k] = fmin(lo[k], s[k]), hi[k] = fmax(hi[k], s[k]);
    }
    /* a saddle on the window's edge (the pendulum's at theta = +-pi) is still the window's */
    for (int k = 0; k < 2; k++) {
        double pad = 1e-6 * (hi[k] - lo[k]);
        lo[k] -= pad, hi[k] += pad;
    }
    FixedPoint fp[32];
    int n = fixedpoints_find(pl->f->s->sys, pl->mem->params, pl->f->s->t0, lo, hi, fp, 32);
    int out = 0;
    for (int k = 0; k < n && out < max; k++) {
        if (fp[k].kind != FIXED_SADDLE)
            continue;
        double z = phase_plane_eval(pl, q, fp[k].x);
        int dup = !isfinite(z);
        for (int j = 0; j < out && !dup; j++)
            dup = fabs(lv[j] - z) <= 1e-9 * fmax(1, fabs(z));
        if (!dup)
            lv[out++] = z;
    }
    return out;
}

/* Trace the levels lv[0..n) of grid z (nx x ny over the window) into out, in data units. */
static int trace(const PhasePlane *pl, const double *z, int nx, int ny, const double *lv, int n,
                 ContourLines *out)
{
    for (int k = 0; k < n; k++)
        if (contour_trace(z, nx, ny, lv[k], out) < 0)
            return -ENOMEM;
    for (int q = 0; q < out->n_pts; q++)
        phase_plane_point(pl, nx, ny, out->x[q], out->y[q], &out->x[q], &out->y[q]);
    return 0;
}

/* The levels of q to draw, into lv (at most 64): the panel's list, or round levels strictly
 * inside the range [zmin, zmax] (none at a minimum or maximum, a point), leaving out those
 * beside a separatrix level sep[0..n_sep). */
static int choose_levels(const ScenePanel *sp, double zmin, double zmax, const double *sep,
                         int n_sep, double *lv)
{
    int n = 0;
    if (sp->n_levels < 0) {
        for (int k = 0; k < sp->n_level_values; k++)
            lv[n++] = sp->level[k];
        return n;
    }
    if (sp->n_levels == 0 || !(zmax > zmin))
        return 0;
    double step = round_step(zmax - zmin, sp->n_levels), r = zmax - zmin;
    for (double k = ceil(zmin / step); k * step < zmax && n < 64; k++) {
        double v = k * step;
        int near = v - zmin < 0.02 * r || zmax - v < 0.02 * r;
        for (int j = 0; j < n_sep && !near; j++)
            near = fabs(v - sep[j]) < NEAR_SEPARATRIX * step;
        if (!near)
            lv[n++] = v;
    }
    return n;
}

/* The level lines and separatrices of quantity q over the plane. */
static int contours(PhasePlane *pl, PanelState *p, const Expr *q)
{
    const ScenePanel *sp = p->spec;
    int nx, ny;
    phase_plane_grid(pl, CELL_PX, &nx, &ny);
    double *z = malloc((size_t)nx * ny * sizeof *z);
    if (!z)
        return -ENOMEM;
    double zmin = INFINITY, zmax = -INFINITY;
    for (int j = 0; j < ny; j++)
        for (int i = 0; i < nx; i++) {
            double x, y, s[2];
            phase_plane_point(pl, nx, ny, i, j, &x, &y);
            phase_plane_state(pl, x, y, s);
            double v = phase_plane_eval(pl, q, s);
            z[j * nx + i] = v;
            if (isfinite(v))
                zmin = fmin(zmin, v), zmax = fmax(zmax, v);
        }
    double sep[8], lv[64];
    int n_sep = sp->separatrix ? saddle_levels(pl, q, sep, 8) : 0;
    int n = choose_levels(sp, zmin, zmax, sep, n_sep, lv);
    int rc = trace(pl, z, nx, ny, lv, n, &p->contours);
    if (!rc)
        rc = trace(pl, z, nx, ny, sep, n_sep, &p->separatrix);
    free(z);
    if (sp->separatrix == 1 && n_sep == 0)
        figure_warn((Figure *)pl->f, "[panel.%s] separatrix: no saddle in the window", sp->name);
    return rc;
}

/* The nullclines: the zero levels of the flow's two components over the plane. */
static int nullclines(PhasePlane *pl, PanelState *p)
{
    int nx, ny;
    phase_plane_grid(pl, CELL_PX, &nx, &ny);
    double *z = malloc((size_t)nx * ny * 2 * sizeof *z), zero = 0;
    if (!z)
        return -ENOMEM;
    for (int j = 0; j < ny; j++)
        for (int i = 0; i < nx; i++) {
            double x, y, s[2], v[2];
            phase_plane_point(pl, nx, ny, i, j, &x, &y);
            phase_plane_state(pl, x, y, s);
            phase_plane_flow(pl, s, v);
            z[j * nx + i] = v[0], z[(size_t)nx * ny + j * nx + i] = v[1];
        }
    int rc = trace(pl, z, nx, ny, &zero, 1, &p->nullcline[0]);
    if (!rc)
        rc = trace(pl, z + (size_t)nx * ny, nx, ny, &zero, 1, &p->nullcline[1]);
    free(z);
    return rc;
}

int phase_contours_prepare(Figure *f, PanelState *p, char *err, size_t errsz)
{
    const ScenePanel *sp = p->spec;
    contour_free(&p->contours), contour_free(&p->separatrix);
    contour_free(&p->nullcline[0]), contour_free(&p->nullcline[1]);
    if ((!sp->contours[0] && !sp->nullclines) || f->s->n_members == 0)
        return 0;
    PhasePlane pl;
    Expr *q = NULL;
    int rc = phase_plane_open(f, p, &pl, err, errsz);
    const char *src = sp->contours;
    if (!rc && !strcmp(src, "yes") && !(src = conserved_name(f, pl.mem))) {
        snprintf(err, errsz,
                 "%s: %s conserves nothing with these parameters; give the quantity as an "
                 "expression",
                 sp->plane_where, f->s->sys->name);
        rc = -EINVAL;
    }
    /* the legend names the quantity when it is the system's own (E = const); an expression
     * of the scene's is named by its levels only */
    p->contours_label[0] = 0;
    const char *unit = "";
    for (int j = 0; !rc && src != sp->contours && j < f->s->sys->n_derived; j++)
        if (!strcmp(f->s->sys->derived_vars[j].name, src))
            unit = f->s->sys->derived_vars[j].unit;
    if (!rc && src != sp->contours && sp->level_labels && unit[0])
        /* the values on the lines are in the quantity's unit: say which */
        snprintf(p->contours_label, sizeof p->contours_label, "%s = const (%s)", src, unit);
    else if (!rc && src != sp->contours)
        snprintf(p->contours_label, sizeof p->contours_label, "%s = const", src);
    else if (!rc && src[0])
        snprintf(p->contours_label, sizeof p->contours_label, "level lines");
    if (!rc && src[0])
        rc = varenv_compile(&pl.v, src, sp->plane_where, &q, err, errsz);
    if (!rc && q)
        rc = contours(&pl, p, q);
    if (!rc && sp->nullclines)
        rc = nullclines(&pl, p);
    expr_free(&q);
    phase_plane_close(&pl);
    return rc;
}

float phase_contours_separatrix_width(const Figure *f)
{
    return fmaxf(1.5f, 2.5f * f->u);
}

/* Lines c of panel p, left out where they pass under boxes cut[0..n_cut) (a level's label). */
static void draw_lines(DrawList *dl, const PanelState *p, const ContourLines *c, Stroke st,
                       const Rect *cut, int n_cut)
{
    for (int k = 0; k < c->n; k++) {
        Vec2 pts[1024];
        int n = 0;
        for (int q = c->first[k]; q < c->first[k] + c->count[k]; q++) {
            Vec2 v = panel_map(p, c->x[q], c->y[q]);
            int under = 0;
            for (int b = 0; b < n_cut && !under; b++)
                under = v.x > cut[b].x0 && v.x < cut[b].x1 && v.y > cut[b].y0 && v.y < cut[b].y1;
            if (under) { /* the line stops at the box and goes on past it */
                if (n >= 2)
                    drawlist_polyline(dl, pts, NULL, n, st);
                n = 0;
                continue;
            }
            pts[n++] = v;
            if (n == 1024) { /* a long line goes out in pieces that share their ends */
                drawlist_polyline(dl, pts, NULL, n, st);
                pts[0] = pts[n - 1], n = 1;
            }
        }
        if (n >= 2)
            drawlist_polyline(dl, pts, NULL, n, st);
    }
}

float phase_contours_label_size(const Figure *f)
{
    return fmaxf(0.8f * f->fs, FIGURE_MIN_TEXT_PX);
}

void phase_contours_level_text(double v, char *buf, size_t n)
{
    char num[32];
    snprintf(num, sizeof num, "%.3g", fabs(v) < 1e-12 ? 0.0 : v);
    snprintf(buf, n, "%s%s", num[0] == '-' ? "\xe2\x88\x92" : "", num + (num[0] == '-'));
}

int phase_contours_label_places(const Figure *f, const PanelState *p, int k, int *n_levels,
                                double *level, Vec2 *out, int max)
{
    const ContourLines *c = &p->contours;
    /* the distinct levels, in the order they were traced (ascending) */
    int which = -1, count = 0;
    for (int i = 0; i < c->n; i++)
        if (i == 0 || c->level[i] != c->level[i - 1]) {
            if (count == k)
                which = i;
            count++;
        }
    *n_levels = count;
    if (which < 0)
        return 0;
    *level = c->level[which];
    float em = f->fs, in = 1.5f * em;
    Rect room = {p->axes.x0 + in, p->axes.y0 + in, p->axes.x1 - in, p->axes.y1 - in};
    int n = 0;
    for (int i = which; i < c->n && c->level[i] == *level && n < max; i++) {
        int m = c->count[i], a = c->first[i];
        float *len = malloc((size_t)m * sizeof *len);
        Vec2 *pt = malloc((size_t)m * sizeof *pt);
        if (!len || !pt) {
            free(len), free(pt);
            return n;
        }
        for (int q = 0; q < m; q++) {
            pt[q] = panel_map(p, c->x[a + q], c->y[a + q]);
            len[q] = q ? len[q - 1] + hypotf(pt[q].x - pt[q - 1].x, pt[q].y - pt[q - 1].y) : 0;
        }
        float total = m ? len[m - 1] : 0;
        /* from the middle outwards, every 3 em */
        for (int step = 0; total > 6 * em && n < max && step < 64; step++) {
            float off = 3 * em * (float)((step + 1) / 2) * (step % 2 ? 1 : -1);
            float want = 0.5f * total + off;
            if (want < in || want > total - in) {
                if (fabsf(off) > 0.5f * total)
                    break;
                continue;
            }
            int q = 0;
            while (q + 1 < m && len[q + 1] < want)
                q++;
            Vec2 v = pt[q];
            if (v.x > room.x0 && v.x < room.x1 && v.y > room.y0 && v.y < room.y1)
                out[n++] = v;
        }
        free(len), free(pt);
    }
    return n;
}

Color phase_contours_color(const Figure *f)
{
    /* halfway between the grid's grey and the muted ink: under the runs, over the grid */
    const Theme *th = f->theme;
    return (Color){0.5f * (th->grid.r + th->muted.r), 0.5f * (th->grid.g + th->muted.g),
                   0.5f * (th->grid.b + th->muted.b), 1};
}

void phase_contours_nullcline_look(const Figure *f, int which, Stroke *st)
{
    /* in the muted ink, told apart by their dashes: dashed where the flow is vertical, dotted
     * where it is horizontal */
    float w = fmaxf(1.0f, 1.5f * f->u);
    *st = (Stroke){.color = f->theme->muted, .width = w, .clip = -1};
    st->dash_on = which ? 1.2f * w : 4.0f * w;
    st->dash_off = which ? 2.4f * w : 3.0f * w;
}

void phase_contours_draw(const Figure *f, const PanelState *p, int layer, int clip, DrawList *dl)
{
    const Theme *th = f->theme;
    if (layer == 0) {
        Rect cut[FIGURE_MAX_LEVEL_LABELS];
        float g = 0.2f * f->fs;
        for (int i = 0; i < p->n_level_labels; i++) {
            Rect b = p->level_label[i].box;
            cut[i] = (Rect){b.x0 - g, b.y0 - g, b.x1 + g, b.y1 + g};
        }
        draw_lines(dl, p, &p->contours,
                   (Stroke){.color = phase_contours_color(f), .width = fmaxf(1.0f, f->u),
                            .clip = clip},
                   cut, p->n_level_labels);
        DrawRole was = dl->role;
        drawlist_set_role(dl, ROLE_LABEL);
        for (int i = 0; i < p->n_level_labels; i++)
            drawlist_text(dl, f->font, p->level_label[i].text, p->level_label[i].at,
                          phase_contours_label_size(f), ANCHOR_HCENTER | ANCHOR_VCENTER,
                          FONT_REGULAR, 0, th->muted, -1);
        drawlist_set_role(dl, was);
        return;
    }
    for (int k = 0; k < 2; k++) {
        Stroke st;
        phase_contours_nullcline_look(f, k, &st);
        st.clip = clip;
        draw_lines(dl, p, &p->nullcline[k], st, NULL, 0);
    }
    draw_lines(dl, p, &p->separatrix,
               (Stroke){.color = th->ink, .width = phase_contours_separatrix_width(f), .clip = clip},
               NULL, 0);
}
