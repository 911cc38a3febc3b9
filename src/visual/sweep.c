/* sweep.c - a parameter sweep's curves in its plot panel: one polyline per value of the
 * sweep's second parameter, through the measured value of each run against its x
 * (pipeline/sweeps.c measured them), with a legend entry each. */
#include "visual/figure_int.h"

#include <math.h>

/* Curve j of sweep i as a series (x, y only). */
static Series curve(const Figure *f, int i, int j)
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
            Series se = curve(f, i, j);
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

void sweep_draw(const Figure *f, const PanelState *p, int clip, DrawList *dl)
{
    for (int i = 0; i < f->s->n_sweeps; i++) {
        if (f->s->sweeps[i].panel != p->index)
            continue;
        for (int j = 0; j < f->s->sweeps[i].n_curves; j++) {
            Series se = curve(f, i, j);
            if (se.n >= 2)
                figure_series_draw(dl, p, &se, NAN, 0, sweep_stroke(f, i, j, clip));
        }
    }
}
