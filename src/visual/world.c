/* world.c - world panels: the physical picture at equal aspect, with the mechanism
 * ([shape.*]), each member's whole path drawn faintly, its (optionally fading) trail up to
 * time t, the closed-form overlays, the event marks and bodies, and the system's own
 * decorations (decor.c) under and over them. */
#include "visual/figure_int.h"

#include <math.h>

static void grow(double x, double y, double *b)
{
    if (!isfinite(x) || !isfinite(y))
        return;
    b[0] = fmin(b[0], x), b[1] = fmax(b[1], x);
    b[2] = fmin(b[2], y), b[3] = fmax(b[3], y);
}

void world_layout(Figure *f, PanelState *p)
{
    const ScenePanel *sp = p->spec;
    double b[4] = {INFINITY, -INFINITY, INFINITY, -INFINITY};
    for (int m = 0; m < f->s->n_members; m++)
        for (int i = 0; i < p->series[m].n; i++)
            grow(p->series[m].x[i], p->series[m].y[i], b);
    for (int k = 0; k < f->s->n_overlays; k++)
        for (int i = 0; i < p->overlay[k].n; i++)
            grow(p->overlay[k].x[i], p->overlay[k].y[i], b);
    decor_extent(f, &b[0], &b[1], &b[2], &b[3]);
    shapes_extent(f, p->index, b);
    if (!(b[1] >= b[0]))
        b[0] = -1, b[1] = 1;
    if (!(b[3] >= b[2]))
        b[2] = -1, b[3] = 1;
    double mx = 0.06 * fmax(b[1] - b[0], b[3] - b[2]) + 1e-12;
    b[0] -= mx, b[1] += mx, b[2] -= mx, b[3] += mx;
    b[3] += p->headroom * (b[3] - b[2]); /* a legend's room (place_legends) */
    if (sp->has_xlim)
        b[0] = sp->xlim[0], b[1] = sp->xlim[1];
    if (sp->has_ylim)
        b[2] = sp->ylim[0], b[3] = sp->ylim[1];
    p->want_w = b[1] - b[0], p->want_h = b[3] - b[2];
    float fs = f->fs, pad = 0.6f * fs;
    /* the title is centred over the axes, which span the box less its padding */
    figure_fit_panel_title(f, p, p->box.x1 - p->box.x0 - 2 * pad);
    Rect a = {p->box.x0 + pad, figure_content_top(f, p) + pad + figure_title_room(f, &p->title, 0.55f),
              p->box.x1 - pad, p->box.y1 - pad};
    /* equal aspect: one data unit is k px in both directions; centre the window */
    double k = fmin((a.x1 - a.x0) / (b[1] - b[0]), (a.y1 - a.y0) / (b[3] - b[2]));
    double cx = 0.5 * (b[0] + b[1]), cy = 0.5 * (b[2] + b[3]);
    double hw = 0.5 * (a.x1 - a.x0) / k, hh = 0.5 * (a.y1 - a.y0) / k;
    p->xlo = cx - hw, p->xhi = cx + hw, p->ylo = cy - hh, p->yhi = cy + hh;
    p->axes = a;
}

/* Each member's faint whole path and its (fading) trail up to t. */
static void draw_traces(const Figure *f, const PanelState *p, double t, int clip, DrawList *dl)
{
    const Scene *s = f->s;
    const ScenePanel *sp = p->spec;
    for (int m = 0; sp->trace && m < s->n_members; m++) {
        const Series *se = &p->series[m];
        if (se->n == 0)
            continue;
        Stroke k = figure_member_stroke(f, m, clip);
        if (sp->show_path && sp->trail > 0) {
            /* the whole path under the fading trail: light, but a line a slide shows (the
             * geometry, such as the orbit's far half, is the lesson too) */
            Stroke faint = k;
            faint.color = color_alpha(k.color, 0.38f * k.color.a);
            faint.width = fmaxf(1.2f * f->u, 0.7f * k.width);
            figure_series_draw(dl, p, se, NAN, 0, faint);
        }
        figure_series_draw(dl, p, se, t, sp->trail, k);
    }
}

/* Each member's terminal-event marks and its body at t, whole where their centre is inside
 * the axes (a landing point on the frame is not cut in half). */
static void draw_marks(const Figure *f, const PanelState *p, double t, int clip, DrawList *dl)
{
    const Scene *s = f->s;
    const ScenePanel *sp = p->spec;
    for (int m = 0; m < s->n_members; m++) {
        const Series *se = &p->series[m];
        if (se->n == 0)
            continue;
        Color c = figure_member_stroke(f, m, clip).color;
        if (sp->trace) /* an event is a point of the path; a panel that draws none has none */
            figure_event_marks(f, p, m, t, clip, dl);
        int i = figure_series_index_at(se, t);
        if (i >= 0 && sp->body_radius > 0) {
            Vec2 at = panel_map(p, se->x[i], se->y[i]);
            drawlist_disc(dl, at, sp->body_radius * f->u, c, color_alpha(f->theme->ink, 0.9f),
                          fmaxf(1.0f, 1.2f * f->u), figure_mark_clip(p, at, clip));
        }
    }
}

/* A scale bar in the lower-left corner, an em inside the axes: `scalebar` data units long,
 * labelled. */
static void scale_bar(const Figure *f, const PanelState *p, DrawList *dl)
{
    const ScenePanel *sp = p->spec;
    float u = f->u, len = (float)(sp->scalebar / (p->xhi - p->xlo) * (p->axes.x1 - p->axes.x0));
    Vec2 shift = place_text_shift(f, p, sp->scalebar_label);
    float x0 = p->axes.x0 + f->fs + shift.x, y = p->axes.y1 - f->fs + shift.y, tick = 4 * u;
    Vec2 bar[4] = {{x0, y - tick}, {x0, y}, {x0 + len, y}, {x0 + len, y - tick}};
    /* crisp like the plots' frames (figure_snap): each end moves by half a pixel at most */
    float w = figure_crisp_width(1.5f * u);
    for (int i = 0; i < 4; i++)
        bar[i] = figure_snap2(bar[i], w);
    drawlist_polyline(dl, bar, NULL, 4, (Stroke){.color = f->theme->ink, .width = w, .clip = -1});
    drawlist_text(dl, f->font, sp->scalebar_label, (Vec2){x0 + 0.5f * len, y - 3 * u},
                  0.85f * f->fs, ANCHOR_HCENTER | ANCHOR_BOTTOM, FONT_REGULAR, 0, f->theme->ink,
                  -1);
}

void world_draw(const Figure *f, const PanelState *p, double t, int still, DrawList *dl)
{
    int clip = drawlist_add_clip(dl, p->axes);
    /* semantic order: the mechanism under the paths it makes, the closed forms over the runs,
     * the bodies and vectors over the paths that lead to them, the marks over everything that
     * is data (figure_int.h) */
    decor_draw(f, p, t, 0, dl);
    figure_overlays_draw(f, p, 0, t, still, clip, dl);
    drawlist_set_role(dl, ROLE_SHAPE);
    if (still && p->spec->ghost) /* where the mechanism started, faded, under it */
        shapes_draw_ghosts(f, p, f->s->t0, clip, dl);
    for (int i = 0; still && i < p->spec->n_snapshots; i++) /* and where it stood on its way */
        shapes_draw_ghosts(f, p, p->spec->snapshot[i], clip, dl);
    shapes_draw(f, p, t, clip, 0, dl);
    drawlist_set_role(dl, ROLE_DATA);
    draw_traces(f, p, t, clip, dl);
    figure_overlays_draw(f, p, 1, t, still, clip, dl);
    drawlist_set_role(dl, ROLE_SHAPE);
    shapes_draw(f, p, t, clip, 1, dl);
    drawlist_set_role(dl, ROLE_MARK);
    draw_marks(f, p, t, clip, dl);
    decor_draw(f, p, t, 1, dl);
    drawlist_set_role(dl, ROLE_FRAME);
    if (p->spec->scalebar > 0)
        scale_bar(f, p, dl);
    drawlist_set_role(dl, ROLE_TITLE);
    figure_title_draw(f, &p->title,
                      (Vec2){0.5f * (p->axes.x0 + p->axes.x1), p->axes.y0 - 0.5f * f->fs}, 0, f->theme->ink, dl);
}
