/* fit.c - world panels that fill their boxes. A world panel shows its window at equal aspect,
 * so a picture wider than its box leaves bands above and below it, and one taller leaves
 * bands at its sides (the wedge's lab frame: a third of its box empty). Here the edge a world
 * panel shares with its neighbours moves so that it takes what it lacks from them, or hands
 * them what it does not need: a plot beside it gives width down to a floor, another world
 * panel gives only its own spare. Panels with `fit = no`, and the cells of small multiples
 * (laid out by equal_cells), keep their rects. */
#include "visual/figure_int.h"

#include <math.h>

/* A plot keeps at least this share of the figure along the axis that moves, and this share of
 * the extent its rect gave it: a time series stays readable beside a wide picture. */
#define PLOT_MIN_FIGURE 0.25f
#define PLOT_MIN_OWN 0.75f

static float lo_edge(const Rect *r, int ax) { return ax ? r->y0 : r->x0; }
static float hi_edge(const Rect *r, int ax) { return ax ? r->y1 : r->x1; }

/* px that world panel p lacks along axis ax (0 x, 1 y) to show its window at the scale its
 * other axis allows; negative: px it has to spare. */
static float world_want(const Figure *f, const PanelState *p, int ax)
{
    double aw = p->axes.x1 - p->axes.x0, ah = p->axes.y1 - p->axes.y0;
    if (!(aw > 0 && ah > 0 && p->want_w > 0 && p->want_h > 0))
        return 0;
    double k = ax ? aw / p->want_w : ah / p->want_h; /* the other axis's scale */
    double need = k * (ax ? p->want_h : p->want_w), have = ax ? ah : aw;
    if (!ax && need < have) /* narrower than its title, the title would wrap or shrink */
        need = fmax(need, figure_title_width(f, &p->title));
    return (float)(need - have);
}

/* The widest of the scene's labels set in panel q, px: a plot keeps its frame wider. */
static float widest_label(const Figure *f, const PanelState *q)
{
    float w = 0;
    for (int i = 0; i < f->s->n_labels; i++) {
        const SceneLabel *lb = &f->s->labels[i];
        if (lb->panel != q->index)
            continue;
        char text[512];
        labels_text(f, i, f->s->t0, text, sizeof text);
        w = fmaxf(w, figure_text_width(f, text, lb->size * f->tu));
    }
    return w;
}

/* Whether the scene sets labels of its own in panel q. */
static int has_labels(const Figure *f, const PanelState *q)
{
    for (int i = 0; i < f->s->n_labels; i++)
        if (f->s->labels[i].panel == q->index)
            return 1;
    return 0;
}

/* px neighbour q can give up along axis ax. */
static float can_give(const Figure *f, const PanelState *q, int ax)
{
    float extent = hi_edge(&q->box, ax) - lo_edge(&q->box, ax);
    if (q->spec->kind == PANEL_PLOT) {
        float floor_px = fmaxf(PLOT_MIN_FIGURE * (ax ? (float)f->height : (float)f->width),
                               PLOT_MIN_OWN * extent);
        if (!ax) { /* its labels inside the frame with room to move aside, and its legend */
            float lw, lh, margins = (q->box.x1 - q->box.x0) - (q->axes.x1 - q->axes.x0);
            legend_size_of(f, q, &lw, &lh);
            floor_px = fmaxf(floor_px, 1.15f * fmaxf(widest_label(f, q), lw) + 3 * f->fs + margins);
        }
        return fmaxf(0, extent - floor_px);
    }
    return fmaxf(0, -world_want(f, q, ax));
}

static int movable(const PanelState *p)
{
    return p->spec->fit && p->spec->cell_group < 0;
}

/* The panels across the edge of p on side hi (1: its right or bottom edge) along axis ax: each
 * touches that edge and lies within p's span along it, so that the edge can move without
 * opening a gap beside another panel. Returns their count, or -1 when some panel touches the
 * edge but reaches past p's span, or may not move. */
static int across(const Figure *f, const PanelState *p, int ax, int hi, int *out)
{
    const float tol = 1.0f;
    float line = hi ? hi_edge(&p->box, ax) : lo_edge(&p->box, ax);
    float s0 = lo_edge(&p->box, !ax), s1 = hi_edge(&p->box, !ax);
    int n = 0;
    for (int i = 0; i < f->n_panels; i++) {
        const PanelState *q = &f->panels[i];
        if (q == p)
            continue;
        float facing = hi ? lo_edge(&q->box, ax) : hi_edge(&q->box, ax);
        float q0 = lo_edge(&q->box, !ax), q1 = hi_edge(&q->box, !ax);
        if (fabsf(facing - line) > tol || q1 <= s0 + tol || q0 >= s1 - tol)
            continue;
        if (q0 < s0 - tol || q1 > s1 + tol || !movable(q))
            return -1;
        out[n++] = i;
    }
    return n;
}

/* Moves the edge of p on side hi along axis ax by d px (positive: p grows) and lays the
 * panels on both sides out again. */
static void move_edge(Figure *f, PanelState *p, int ax, int hi, const int *q, int n, float d)
{
    float *pe = ax ? (hi ? &p->box.y1 : &p->box.y0) : (hi ? &p->box.x1 : &p->box.x0);
    *pe += hi ? d : -d;
    for (int i = 0; i < n; i++) {
        Rect *r = &f->panels[q[i]].box;
        float *qe = ax ? (hi ? &r->y0 : &r->y1) : (hi ? &r->x0 : &r->x1);
        *qe = *pe;
    }
    figure_panel_layout(f, p);
    for (int i = 0; i < n; i++)
        figure_panel_layout(f, &f->panels[q[i]]);
}

/* One world panel along one axis: grows into its neighbours on one side when it lacks room,
 * or, when it has room to spare, hands it to plots beside it. */
static void fit_axis(Figure *f, PanelState *p, int ax)
{
    for (int hi = 1; hi >= 0; hi--) {
        float want = world_want(f, p, ax);
        if (fabsf(want) < 1.0f)
            return;
        int q[SCENE_MAX_PANELS], n = across(f, p, ax, hi, q);
        if (n <= 0)
            continue;
        float d = want;
        for (int i = 0; i < n; i++) {
            const PanelState *o = &f->panels[q[i]];
            if (want > 0)
                d = fminf(d, can_give(f, o, ax));
            else if (o->spec->kind != PANEL_PLOT || has_labels(f, p))
                d = 0; /* spare goes to plots (a world panel takes its own share itself), and
                          not from under the scene's labels, set at fractions of the box */
        }
        if (fabsf(d) >= 1.0f)
            move_edge(f, p, ax, hi, q, n, d);
    }
}

void fit_panels(Figure *f)
{
    for (int i = 0; i < f->n_panels; i++) {
        PanelState *p = &f->panels[i];
        if (p->spec->kind != PANEL_WORLD || !movable(p))
            continue;
        fit_axis(f, p, 0);
        fit_axis(f, p, 1);
    }
}
