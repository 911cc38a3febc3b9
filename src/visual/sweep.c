/* sweep.c - a parameter sweep's curves in its plot panel: one polyline per value of the
 * sweep's second parameter, through the measured value of each run against its x
 * (pipeline/sweeps.c measured them), with a legend entry each, and where asked ([sweep]
 * peaks) a dot on each curve's peak, placed by the parabola through the largest point and its
 * neighbours (a resonance peak between two driving frequencies of the sweep). */
#include "visual/figure_int.h"

#include <math.h>

Series sweep_curve(const Figure *f, int i, int j)
{
    const SceneSweep *sw = &f->s->sweeps[i];
    Series se = {0};
    if (!f->sweeps || !f->sweeps[i])
        return se;
    se.n = sw->count;
    se.x = sw->x + (size_t)j * sw->count;
    se.y = (double *)(f->sweeps[i] + (size_t)j * sw->count); /* read only */
    return se;
}

void sweep_range(const Figure *f, const PanelState *p, int ycoord, double *lo, double *hi)
{
    for (int i = 0; i < f->s->n_sweeps; i++) {
        if (f->s->sweeps[i].panel != p->index)
            continue;
        for (int j = 0; j < f->s->sweeps[i].n_curves; j++) {
            Series se = sweep_curve(f, i, j);
            for (int k = 0; k < se.n; k++) {
                double v = ycoord ? se.y[k] : se.x[k];
                if (isfinite(v))
                    *lo = fmin(*lo, v), *hi = fmax(*hi, v);
            }
        }
    }
}

Stroke sweep_stroke(const Figure *f, int i, int j, int clip)
{
    const SceneSweep *sw = &f->s->sweeps[i];
    const CurveLook *l = &f->sweep_look[i][j]; /* its colour and dashes under the theme */
    return (Stroke){.color = color_alpha(l->color, sw->style.alpha),
                    .width = sw->style.width * f->u,
                    .dash_on = l->dash_on * f->u,
                    .dash_off = l->dash_off * f->u,
                    .clip = clip};
}

int sweep_peak(const Figure *f, int i, int j, double *x, double *y)
{
    Series se = sweep_curve(f, i, j);
    int k = -1;
    for (int q = 0; q < se.n; q++)
        if (isfinite(se.y[q]) && (k < 0 || se.y[q] > se.y[k]))
            k = q;
    if (k <= 0 || k >= se.n - 1 || !isfinite(se.y[k - 1]) || !isfinite(se.y[k + 1]))
        return 0; /* at an end of the sweep: no peak inside it */
    double a = se.y[k - 1], b = se.y[k], c = se.y[k + 1], d = a - 2 * b + c;
    double u = d < 0 ? 0.5 * (a - c) / d : 0; /* the vertex, in steps from point k */
    if (fabs(u) > 1)
        u = 0;
    *x = se.x[k] + u * 0.5 * (se.x[k + 1] - se.x[k - 1]);
    *y = b - 0.25 * (a - c) * u;
    return 1;
}

void sweep_draw(const Figure *f, const PanelState *p, int clip, DrawList *dl)
{
    for (int i = 0; i < f->s->n_sweeps; i++) {
        if (f->s->sweeps[i].panel != p->index)
            continue;
        for (int j = 0; j < f->s->sweeps[i].n_curves; j++) {
            Series se = sweep_curve(f, i, j);
            if (se.n >= 2)
                figure_series_draw(dl, p, &se, NAN, 0, sweep_stroke(f, i, j, clip));
        }
        double x, y;
        DrawRole was = dl->role;
        drawlist_set_role(dl, ROLE_MARK);
        for (int j = 0; f->s->sweeps[i].peaks && j < f->s->sweeps[i].n_curves; j++)
            if (sweep_peak(f, i, j, &x, &y)) {
                Color c = sweep_stroke(f, i, j, clip).color;
                c.a = 1;
                Vec2 at = panel_map(p, x, y);
                drawlist_disc(dl, at, phase_section_radius(f), c, f->theme->halo, fmaxf(1.0f, f->u),
                              figure_mark_clip(p, at, clip));
            }
        drawlist_set_role(dl, was);
    }
}
