/* plot.c - plot panels: data limits fixed over the whole run, non-overlapping ticks, axis
 * labels and title, then the curves of every member clipped to the axes. */
#include "visual/figure_int.h"

#include <math.h>
#include <string.h>

/* Extent of finite values of one coordinate over the panel's series and overlays. */
static void data_range(const Figure *f, const PanelState *p, int ycoord, double *lo, double *hi)
{
    *lo = INFINITY, *hi = -INFINITY;
    for (int m = 0; m < f->s->n_members + f->s->n_overlays; m++) {
        const Series *s = m < f->s->n_members ? &p->series[m] : &p->overlay[m - f->s->n_members];
        const double *v = ycoord ? s->y : s->x;
        for (int i = 0; i < s->n; i++)
            if (isfinite(v[i]))
                *lo = fmin(*lo, v[i]), *hi = fmax(*hi, v[i]);
    }
    for (int b = 0; b < p->n_branches; b++) {
        const double *v = ycoord ? p->branch[b].y : p->branch[b].x;
        for (int i = 0; i < p->branch[b].n; i++)
            *lo = fmin(*lo, v[i]), *hi = fmax(*hi, v[i]);
    }
    sweep_range(f, p, ycoord, lo, hi);
}

typedef struct Measure {
    const Figure *f;
    float size;
    int height;
} Measure;

static float measure(void *ctx, const char *label)
{
    const Measure *m = ctx;
    return m->height ? figure_text_height(m->f, label, m->size)
                     : figure_text_width(m->f, label, m->size);
}

/* The tick units of a scene axis. */
static TickUnits units_of(SceneTicks t)
{
    return t == SCENE_TICKS_PI ? TICKS_PI : t == SCENE_TICKS_DEG ? TICKS_DEG : TICKS_DECIMAL;
}

/* The ticks of an axis from lo to hi over px; its label names the unit of a degree axis
 * ("θ (°)": the loader makes an axis one only then), so its tick labels are bare numbers. */
static void choose(const Figure *f, double lo, double hi, float px, int vertical, SceneTicks units,
                   const char *label, TickSet *out)
{
    Measure m = {f, 0.85f * f->fs, vertical};
    TickOptions o = {.axis_px = px,
                     .min_gap_px = vertical ? 1.4f * f->fs : 0.9f * f->fs,
                     .max_ticks = 7, /* five to seven labelled ticks, as a lecturer's axis */
                     .measure = measure,
                     .measure_ctx = &m,
                     .units = units_of(units),
                     .bare_degrees = strstr(label, "\xc2\xb0") != NULL || strstr(label, "\\deg") != NULL};
    if (ticks_choose(lo, hi, &o, out) < 0)
        memset(out, 0, sizeof *out);
}

/* Axis limits: shared with a share = x / y group, fixed by the scene, or the data range with a
 * margin (and the legend's headroom above it, when place_legends asked for one); an end of an
 * angle axis reaches out to a round angle just past the margin (ticks_angle_limits). */
static void limits(const Figure *f, PanelState *p)
{
    const ScenePanel *sp = p->spec;
    double lo, hi;
    if (p->shared_x) {
        p->xlo = p->share_x[0], p->xhi = p->share_x[1];
    } else if (sp->has_xlim) {
        p->xlo = sp->xlim[0], p->xhi = sp->xlim[1];
    } else if (sp->has_xwrap) {
        p->xlo = sp->xwrap[0], p->xhi = sp->xwrap[1];
    } else {
        data_range(f, p, 0, &lo, &hi);
        ticks_angle_limits(lo, hi, 0.05, units_of(sp->xticks), &p->xlo, &p->xhi);
    }
    if (p->shared_y) {
        p->ylo = p->share_y[0], p->yhi = p->share_y[1];
    } else if (sp->has_ylim) {
        p->ylo = sp->ylim[0], p->yhi = sp->ylim[1];
    } else if (sp->has_ywrap) {
        p->ylo = sp->ywrap[0], p->yhi = sp->ywrap[1];
    } else {
        data_range(f, p, 1, &lo, &hi);
        ticks_angle_limits(lo, hi + p->headroom * (hi - lo), 0.05, units_of(sp->yticks), &p->ylo,
                           &p->yhi);
    }
}

/* aspect = equal: the axis with more px per unit has its range widened at its upper end (a
 * trajectory's launch and ground stay at the frame's lower left) until both have the same.
 * Returns 1 when the limits changed. */
static int equal_aspect(PanelState *p, float w, float h)
{
    double kx = w / (p->xhi - p->xlo), ky = h / (p->yhi - p->ylo);
    if (!(kx > 0 && ky > 0) || fabs(kx - ky) <= 1e-6 * fmax(kx, ky))
        return 0;
    if (kx > ky)
        p->xhi = p->xlo + w / ky;
    else
        p->yhi = p->ylo + h / kx;
    return 1;
}

void plot_layout(Figure *f, PanelState *p)
{
    const ScenePanel *sp = p->spec;
    float fs = f->fs, tfs = 0.85f * fs, pad = 0.6f * fs, tick = 0.35f * fs;
    limits(f, p);
    /* the title is centred over the axes and fitted to their frame's width; the frame's left
     * edge depends on the y tick labels, and they on the height the title leaves, so fit it to
     * the box first, then to the frame that gives, until it fits */
    float width = p->box.x1 - p->box.x0 - 2 * pad, top, bottom, left, right;
    for (int pass = 0; pass < 4; pass++) {
        figure_fit_panel_title(f, p, width);
        top = figure_content_top(f, p) + pad + figure_title_room(f, &p->title, 0.55f);
        bottom = p->box.y1 - pad - (sp->xlabel[0] ? 1.4f * fs : 0) -
                 (sp->inner_x ? 0 : 1.25f * tfs) - tick;
        right = p->box.x1 - pad - 0.8f * fs - p->legend_room;
        choose(f, p->ylo, p->yhi, bottom - top, 1, sp->yticks, sp->ylabel, &p->yt);
        if (p->yt.offset_label[0])
            top += 1.3f * tfs;
        float yw = 0;
        for (int i = 0; i < p->yt.n && !sp->inner_y; i++)
            yw = fmaxf(yw, figure_text_width(f, p->yt.label[i], tfs));
        left = p->box.x0 + pad + (sp->ylabel[0] ? 1.5f * fs : 0) + yw + tick +
               (sp->inner_y ? 0 : 0.35f * fs);
        if (sp->aspect_equal && equal_aspect(p, right - left, bottom - top))
            continue; /* the y ticks, and so the frame's left edge, may change with the limits */
        if (figure_title_width(f, &p->title) <= right - left)
            break;
        width = fminf(width, right - left);
    }
    choose(f, p->xlo, p->xhi, right - left, 0, sp->xticks, sp->xlabel, &p->xt);
    /* the frame's edges on pixel boundaries so that it is crisp (figure_snap) */
    float w = figure_crisp_width(f->u);
    p->axes = (Rect){figure_snap(left, w), figure_snap(top, w), figure_snap(right, w),
                     figure_snap(bottom, w)};
}

/* A crisp axis-aligned line from a to b (frame, tick, grid line): both ends snapped. */
static void line(DrawList *dl, Vec2 a, Vec2 b, Color c, float w)
{
    Vec2 pts[2] = {figure_snap2(a, w), figure_snap2(b, w)};
    drawlist_polyline(dl, pts, NULL, 2, (Stroke){.color = c, .width = w, .clip = -1});
}

/* Where the tick (or grid line) of x value v falls: snapped like the line drawn there, so that
 * every tick of an axis lights the same pixels and its label is centred on it. */
static float tick_x(const PanelState *p, double v, float w)
{
    return figure_snap(panel_map(p, v, p->ylo).x, w);
}

static float tick_y(const PanelState *p, double v, float w)
{
    return figure_snap(panel_map(p, p->xlo, v).y, w);
}

static void draw_grid(const Figure *f, const PanelState *p, DrawList *dl)
{
    float w = figure_crisp_width(f->u);
    for (int i = 0; i < p->xt.n; i++) {
        float x = tick_x(p, p->xt.value[i], w);
        line(dl, (Vec2){x, p->axes.y0}, (Vec2){x, p->axes.y1}, f->theme->grid, w);
    }
    for (int i = 0; i < p->yt.n; i++) {
        float y = tick_y(p, p->yt.value[i], w);
        line(dl, (Vec2){p->axes.x0, y}, (Vec2){p->axes.x1, y}, f->theme->grid, w);
    }
}

/* The frame, ticks, tick labels, axis labels, offset labels and title. */
static void draw_axes(const Figure *f, const PanelState *p, DrawList *dl)
{
    const ScenePanel *sp = p->spec;
    const Rect a = p->axes;
    const Color ink = f->theme->ink;
    float fs = f->fs, tfs = 0.85f * fs, tick = 0.35f * fs, w = figure_crisp_width(f->u);
    /* the axes' edges are snapped already (plot_layout) */
    Vec2 box[5] = {{a.x0, a.y0}, {a.x1, a.y0}, {a.x1, a.y1}, {a.x0, a.y1}, {a.x0, a.y0}};
    drawlist_polyline(dl, box, NULL, 5, (Stroke){.color = ink, .width = w, .clip = -1});
    for (int i = 0; i < p->xt.n; i++) {
        float x = tick_x(p, p->xt.value[i], w);
        line(dl, (Vec2){x, a.y1}, (Vec2){x, a.y1 + tick}, ink, w);
        if (!sp->inner_x) /* an inner cell of small multiples: the outer ones label the axis */
            drawlist_text(dl, f->font, p->xt.label[i], (Vec2){x, a.y1 + tick + 0.25f * tfs}, tfs,
                          ANCHOR_HCENTER | ANCHOR_TOP, FONT_REGULAR, 0, ink, -1);
    }
    /* minor ticks only where asked: on every axis they made the frame busy (the review) */
    for (int i = 0; sp->minor_ticks && i < p->xt.n_minor; i++) {
        float x = tick_x(p, p->xt.minor[i], w);
        line(dl, (Vec2){x, a.y1}, (Vec2){x, a.y1 + 0.55f * tick}, ink, w);
    }
    float yw = 0;
    for (int i = 0; i < p->yt.n; i++) {
        float y = tick_y(p, p->yt.value[i], w);
        line(dl, (Vec2){a.x0 - tick, y}, (Vec2){a.x0, y}, ink, w);
        if (sp->inner_y)
            continue;
        drawlist_text(dl, f->font, p->yt.label[i], (Vec2){a.x0 - tick - 0.3f * fs, y}, tfs,
                      ANCHOR_RIGHT | ANCHOR_VCENTER, FONT_REGULAR, 0, ink, -1);
        yw = fmaxf(yw, figure_text_width(f, p->yt.label[i], tfs));
    }
    for (int i = 0; sp->minor_ticks && i < p->yt.n_minor; i++) {
        float y = tick_y(p, p->yt.minor[i], w);
        line(dl, (Vec2){a.x0 - 0.55f * tick, y}, (Vec2){a.x0, y}, ink, w);
    }
    if (p->yt.offset_label[0])
        drawlist_text(dl, f->font, p->yt.offset_label, (Vec2){a.x0, a.y0 - 0.3f * tfs}, tfs,
                      ANCHOR_LEFT | ANCHOR_BOTTOM, FONT_REGULAR, 0, ink, -1);
    if (p->xt.offset_label[0])
        drawlist_text(dl, f->font, p->xt.offset_label, (Vec2){a.x1, a.y1 + tick + 1.5f * tfs}, tfs,
                      ANCHOR_RIGHT | ANCHOR_TOP, FONT_REGULAR, 0, ink, -1);
    if (sp->xlabel[0])
        drawlist_text(dl, f->font, sp->xlabel, (Vec2){0.5f * (a.x0 + a.x1), p->box.y1 - 0.6f * fs},
                      fs, ANCHOR_HCENTER | ANCHOR_BOTTOM, FONT_REGULAR, 0, ink, -1);
    if (sp->ylabel[0])
        drawlist_text(dl, f->font, sp->ylabel,
                      (Vec2){a.x0 - tick - 0.65f * fs - yw, 0.5f * (a.y0 + a.y1)}, fs,
                      ANCHOR_HCENTER | ANCHOR_BOTTOM, FONT_REGULAR, 90, ink, -1);
    drawlist_set_role(dl, ROLE_TITLE);
    figure_title_draw(f, &p->title,
                      /* 0.5 em above the top that plot_layout left for it, as a world panel's
                       * title, so the titles of a row line up; an offset label takes the 1.3 em
                       * under it */
                      (Vec2){0.5f * (a.x0 + a.x1),
                             a.y0 - 0.5f * fs - (p->yt.offset_label[0] ? 1.3f * tfs : 0)},
                      0, ink, dl);
}

/* Every member's curve, clipped to the axes (none with trace = no: the marks alone). */
static void draw_curves(const Figure *f, const PanelState *p, double t, int clip, DrawList *dl)
{
    int first = dl->n_items;
    for (int m = 0; p->spec->trace && m < f->s->n_members; m++)
        if (p->series[m].n)
            figure_series_draw(dl, p, &p->series[m], t, 0, figure_member_stroke(f, m, clip));
    /* the arrows of every run at once, so that runs that start together (or meet) do not
     * stack their arrowheads there */
    if (p->spec->arrows)
        phase_arrows(f, dl, first);
}

/* Every member's event marks, start circles (mark_start) and (in animations) its moving
 * marker, drawn whole where their centre is inside the axes. */
static void draw_marks(const Figure *f, const PanelState *p, double t, int still, int clip,
                       DrawList *dl)
{
    const Scene *s = f->s;
    for (int m = 0; m < s->n_members; m++) {
        const Series *se = &p->series[m];
        const SceneStyle *st = &s->families[s->members[m].family].style;
        if (se->n == 0)
            continue;
        figure_event_marks(f, p, m, t, clip, dl);
        if (st->mark_start && isfinite(se->x[0]) && isfinite(se->y[0])) {
            /* where the run starts: an open circle in its colour, under the moving marker */
            Vec2 at = panel_map(p, se->x[0], se->y[0]);
            Color c = figure_member_stroke(f, m, clip).color;
            c.a = 1;
            drawlist_disc(dl, at, 0.8f * figure_mark_radius(f, st), f->s->background, c,
                          fmaxf(1.0f, 1.2f * f->u), figure_mark_clip(p, at, clip));
        }
        int i = figure_series_index_at(se, t);
        /* a run that a marked terminal event stopped has its dot there already */
        int last = se->n_events - 1;
        int stopped = se->n_events > 0 && st->mark_events >> se->ev_which[last] & 1 &&
                      s->sys->event_defs[se->ev_which[last]].terminal &&
                      se->ev_t[last] <= t;
        if (st->mark_end && i >= 0 && (still || !st->marker) && !stopped) {
            /* where the run ends (in a frame, where it is now): a dot in its colour */
            Vec2 at = panel_map(p, se->x[i], se->y[i]);
            Color c = figure_member_stroke(f, m, clip).color;
            c.a = 1;
            drawlist_disc(dl, at, figure_mark_radius(f, st), c, f->theme->halo, fmaxf(1.0f, f->u),
                          figure_mark_clip(p, at, clip));
        }
        if (!still && st->marker && i >= 0) {
            Vec2 at = panel_map(p, se->x[i], se->y[i]);
            drawlist_disc(dl, at, figure_mark_radius(f, st), figure_member_stroke(f, m, clip).color,
                          f->theme->halo, fmaxf(1.0f, f->u), figure_mark_clip(p, at, clip));
        }
    }
}

void plot_draw(const Figure *f, const PanelState *p, double t, int still, DrawList *dl)
{
    int clip = drawlist_add_clip(dl, p->axes);
    drawlist_set_role(dl, ROLE_GRID);
    if (p->spec->grid)
        draw_grid(f, p, dl);
    /* the level lines and the flow's arrows of a phase portrait are background, as the grid is */
    phase_contours_draw(f, p, 0, clip, dl);
    phase_field_draw(f, p, clip, dl);
    /* semantic order: closed forms over the runs, marks over both and over the frame
     * (figure_int.h) */
    figure_overlays_draw(f, p, 0, t, still, clip, dl);
    drawlist_set_role(dl, ROLE_DATA);
    phase_branches_draw(f, p, clip, dl);
    sweep_draw(f, p, clip, dl);
    draw_curves(f, p, t, clip, dl);
    figure_overlays_draw(f, p, 1, t, still, clip, dl);
    drawlist_set_role(dl, ROLE_OVERLAY);
    phase_contours_draw(f, p, 1, clip, dl);
    drawlist_set_role(dl, ROLE_FRAME);
    draw_axes(f, p, dl);
    drawlist_set_role(dl, ROLE_MARK);
    phase_fixed_draw(f, p, clip, dl);
    phase_section_draw(f, p, t, clip, dl);
    draw_marks(f, p, t, still, clip, dl);
}
