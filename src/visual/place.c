/* place.c - where 'legend = best' puts a legend: at the candidate place (legend.c) with the
 * least ink of the still under it, as matplotlib's 'best' does, but scored on the figure's
 * own draw list by role: data and overlay curves by how many of their segments cross the box,
 * marks and texts (labels, decorations, the scale bar) heavily, fills by area. The place is
 * chosen once, from the still at the end of the runs, so an animation's legend never moves. */
#include "visual/figure_int.h"

#include "visual/boxes.h"

#include <math.h>

/* How much of the still's ink a legend at r would cover (0: none). em is the font size. */
static double score(const DrawList *dl, Rect r, float em)
{
    double s = 0, em2 = (double)em * em;
    for (int i = 0; i < dl->n_items; i++) {
        const DrawItem *it = &dl->items[i];
        if (it->role == ROLE_GRID || it->role == ROLE_TITLE || it->role == ROLE_LEGEND ||
            (it->role == ROLE_FRAME && it->kind != DRAW_TEXT))
            continue;
        switch (it->kind) {
        case DRAW_POLYLINE:
        case DRAW_ARROW:
            for (int k = 0; k + 1 < it->count; k++)
                s += boxes_segment_hits(dl->pts[it->first + k], dl->pts[it->first + k + 1], r) *
                     (it->kind == DRAW_ARROW ? 5.0 : 1.0);
            break;
        case DRAW_POLYGON: s += boxes_overlap(boxes_of_points(dl, it), r) / em2; break;
        case DRAW_DISC: {
            Rect d = {it->center.x - it->radius, it->center.y - it->radius,
                      it->center.x + it->radius, it->center.y + it->radius};
            s += boxes_overlap(d, r) > 0 ? 20 : 0;
            break;
        }
        case DRAW_TEXT: s += 40 * boxes_overlap(it->box.bounds, r) / em2; break;
        }
    }
    return s;
}

/* r grown by g on every side. */
static Rect grow(Rect r, float g)
{
    return (Rect){r.x0 - g, r.y0 - g, r.x1 + g, r.y1 + g};
}

/* Choose among the candidates of panel p the one with the least ink under it, counting a
 * little room around the box (0.3 em: a curve flush against it reads as under it); between
 * equal ones, the one with the least ink in a wider margin (1.5 em: clear of the curves
 * nearby), then the first. */
static Rect best_place(const Figure *f, const PanelState *p, const DrawList *dl)
{
    Rect c[8];
    int n = legend_candidates(f, p, c);
    int best = 0;
    double best_near = INFINITY, best_far = INFINITY;
    for (int i = 0; i < n; i++) {
        double near = score(dl, grow(c[i], 0.3f * f->fs), f->fs);
        if (near > best_near)
            continue;
        double far = score(dl, grow(c[i], 1.5f * f->fs), f->fs);
        if (near < best_near || far < best_far)
            best_near = near, best_far = far, best = i;
    }
    return c[best];
}

int place_legends(Figure *f)
{
    int any_best = 0;
    for (int i = 0; i < f->n_panels; i++) {
        PanelState *p = &f->panels[i];
        float w, h;
        legend_size_of(f, p, &w, &h);
        LegendPos pos = p->spec->legend;
        p->has_legend = 0;
        if (pos == LEGEND_NONE || w <= 0)
            continue;
        if (pos == LEGEND_BEST) {
            any_best = 1;
            continue;
        }
        p->legend = legend_fixed_box(f, p);
        p->has_legend = 1;
    }
    if (!any_best)
        return 0;
    /* the still without the legends still to place, labels and fixed legends included */
    DrawList dl;
    drawlist_init(&dl, f->width, f->height, f->s->background);
    int rc = figure_frame(f, f->s->t1, 1, &dl);
    for (int i = 0; rc == 0 && i < f->n_panels; i++) {
        PanelState *p = &f->panels[i];
        float w, h;
        legend_size_of(f, p, &w, &h);
        if (p->spec->legend != LEGEND_BEST || w <= 0)
            continue;
        p->legend = best_place(f, p, &dl);
        p->has_legend = 1;
    }
    drawlist_free(&dl);
    return rc;
}
