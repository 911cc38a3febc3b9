/* figure.c - preparing a figure (panel series in data coordinates, limits, layout) and building
 * the draw list of one frame. The panel painters live in plot.c, world.c, legend.c, decor.c. */
#include "visual/boxes.h"
#include "visual/figure_int.h"

#include "core/angle.h"
#include "core/expr.h"
#include "visual/varenv.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void series_free(Series *s)
{
    free(s->t), free(s->x), free(s->y);
    free(s->ev_x), free(s->ev_y), free(s->ev_t), free(s->ev_which);
    memset(s, 0, sizeof *s);
}

static int series_alloc(Series *s, int n, int n_events)
{
    s->t = malloc((size_t)(n + 1) * sizeof(double));
    s->x = malloc((size_t)(n + 1) * sizeof(double));
    s->y = malloc((size_t)(n + 1) * sizeof(double));
    s->ev_x = malloc((size_t)(n_events + 1) * sizeof(double));
    s->ev_y = malloc((size_t)(n_events + 1) * sizeof(double));
    s->ev_t = malloc((size_t)(n_events + 1) * sizeof(double));
    s->ev_which = malloc((size_t)(n_events + 1) * sizeof(int));
    return s->t && s->x && s->y && s->ev_x && s->ev_y && s->ev_t && s->ev_which ? 0 : -ENOMEM;
}

/* x folded into [range[0], range[1]) (angles shown modulo a turn). */
double figure_wrap(double x, const double *range)
{
    double span = range[1] - range[0];
    double w = fmod(x - range[0], span);
    return (w < 0 ? w + span : w) + range[0];
}

/* A run's series made continuous along the axes that the panel unwraps; each event point moves
 * by whole periods onto the branch of the curve at its time. */
static void unwrap_series(Series *s, const ScenePanel *sp)
{
    angle_unwrap(s->x, (size_t)s->n, sp->xunwrap);
    angle_unwrap(s->y, (size_t)s->n, sp->yunwrap);
    for (int k = 0; k < s->n_events; k++) {
        int i = figure_series_index_at(s, s->ev_t[k]);
        if (i < 0)
            continue;
        s->ev_x[k] = angle_nearest(s->ev_x[k], s->x[i], sp->xunwrap);
        s->ev_y[k] = angle_nearest(s->ev_y[k], s->y[i], sp->yunwrap);
    }
}

/* Evaluate the panel's x, y expressions along run r of member m (unwrapped where the panel
 * says so). */
int figure_axis_exprs(const Figure *f, const ScenePanel *sp, int m, VarEnv *v, Expr **ex,
                      Expr **ey, char *err, size_t errsz)
{
    const Scene *s = f->s;
    char what[600];
    snprintf(what, sizeof what, "%s: [panel.%s]", s->path, sp->name);
    *ex = *ey = NULL;
    int rc = varenv_init(v, s->sys, s->members[m].scope, NULL);
    if (!rc)
        rc = varenv_compile(v, sp->x, what, ex, err, errsz);
    if (!rc)
        rc = varenv_compile(v, sp->y, what, ey, err, errsz);
    return rc;
}

static int member_series(Figure *f, const ScenePanel *sp, int m, Series *out, char *err,
                         size_t errsz)
{
    const Scene *s = f->s;
    const SceneMember *mem = &s->members[m];
    const SimResult *r = &f->runs[m];
    VarEnv v;
    Expr *ex, *ey;
    int rc = figure_axis_exprs(f, sp, m, &v, &ex, &ey, err, errsz);
    int stop = r->stopped && r->n_events > 0;
    if (!rc)
        rc = series_alloc(out, r->n + stop, r->n_events);
    if (!rc) {
        varenv_set_state(&v, mem->params, s->t0, mem->y0, 1);
        for (int i = 0; i < r->n + stop; i++) {
            int last = i == r->n;
            const SimEvent *ev = stop ? &r->events[r->n_events - 1] : NULL;
            double t = last ? ev->t : r->t[i];
            varenv_set_state(&v, mem->params, t, last ? ev->y : r->y + (size_t)i * r->n_state, 0);
            out->t[i] = t;
            out->x[i] = expr_eval(ex, v.slots);
            out->y[i] = expr_eval(ey, v.slots);
            if (sp->has_xwrap)
                out->x[i] = figure_wrap(out->x[i], sp->xwrap);
            if (sp->has_ywrap)
                out->y[i] = figure_wrap(out->y[i], sp->ywrap);
        }
        out->n = r->n + stop;
        out->stopped = stop;
        for (int k = 0; k < r->n_events; k++) {
            varenv_set_state(&v, mem->params, r->events[k].t, r->events[k].y, 0);
            out->ev_x[k] = expr_eval(ex, v.slots);
            out->ev_y[k] = expr_eval(ey, v.slots);
            if (sp->has_xwrap)
                out->ev_x[k] = figure_wrap(out->ev_x[k], sp->xwrap);
            if (sp->has_ywrap)
                out->ev_y[k] = figure_wrap(out->ev_y[k], sp->ywrap);
            out->ev_t[k] = r->events[k].t;
            out->ev_which[k] = r->events[k].which;
        }
        out->n_events = r->n_events;
        unwrap_series(out, sp);
    }
    expr_free(&ex), expr_free(&ey), varenv_free(&v);
    return rc;
}

/* Evaluate an overlay's parametric curve (member 0's scope). */
static int overlay_series(Figure *f, const SceneOverlay *o, Series *out, char *err, size_t errsz)
{
    const Scene *s = f->s;
    VarEnv v;
    Expr *ex = NULL, *ey = NULL;
    char what[600];
    snprintf(what, sizeof what, "%s: [overlay.%s]", s->path, o->name);
    int rc = varenv_init(&v, s->sys, s->members[0].scope, o->param);
    if (!rc)
        rc = varenv_compile(&v, o->x, what, &ex, err, errsz);
    if (!rc)
        rc = varenv_compile(&v, o->y, what, &ey, err, errsz);
    if (!rc)
        rc = series_alloc(out, o->samples, 0);
    if (!rc) {
        varenv_set_state(&v, s->members[0].params, s->t0, s->members[0].y0, 1);
        varenv_set_state(&v, s->members[0].params, s->t0, s->members[0].y0, 0);
        int ps = varenv_param_slot(&v);
        for (int i = 0; i < o->samples; i++) {
            v.slots[ps] = o->range[0] + (o->range[1] - o->range[0]) * i / (o->samples - 1);
            out->t[i] = o->reveal ? v.slots[ps] : NAN; /* reveal: the parameter is a time */
            out->x[i] = expr_eval(ex, v.slots);
            out->y[i] = expr_eval(ey, v.slots);
            const ScenePanel *sp = &s->panels[o->panel];
            if (sp->has_xwrap)
                out->x[i] = figure_wrap(out->x[i], sp->xwrap);
            if (sp->has_ywrap)
                out->y[i] = figure_wrap(out->y[i], sp->ywrap);
        }
        out->n = o->samples;
    }
    expr_free(&ex), expr_free(&ey), varenv_free(&v);
    return rc;
}

static int prepare_panel(Figure *f, int i, char *err, size_t errsz)
{
    const Scene *s = f->s;
    PanelState *p = &f->panels[i];
    p->spec = &s->panels[i];
    p->index = i;
    p->series = calloc((size_t)s->n_members, sizeof(Series));
    p->overlay = calloc((size_t)s->n_overlays + 1, sizeof(Series));
    if (!p->series || !p->overlay)
        return -ENOMEM;
    for (int m = 0; m < s->n_members; m++) {
        if (!(p->spec->families_mask & (1 << s->members[m].family)) ||
            !(p->spec->members_mask & ((uint64_t)1 << m)))
            continue;
        int rc = member_series(f, p->spec, m, &p->series[m], err, errsz);
        if (rc < 0)
            return rc;
    }
    for (int k = 0; k < s->n_overlays; k++) {
        if (s->overlays[k].panel != i)
            continue;
        int rc = overlay_series(f, &s->overlays[k], &p->overlay[k], err, errsz);
        if (rc < 0)
            return rc;
    }
    int rc = phase_branches_prepare(f, p, err, errsz);
    if (rc < 0)
        return rc;
    const float *r = p->spec->rect;
    p->box = (Rect){r[0] * f->width, r[1] * f->height, r[2] * f->width, r[3] * f->height};
    figure_panel_layout(f, p);
    return 0;
}

void figure_panel_layout(Figure *f, PanelState *p)
{
    if (p->spec->kind == PANEL_PLOT)
        plot_layout(f, p);
    else
        world_layout(f, p);
}

/* One size for every panel title of the figure: each title is first fitted to its own panel
 * (figure_fit_panel_title), then all take the smallest size any one needed and those panels are
 * laid out again. Before, each row matched on its own, and a figure of two rows had titles of
 * 13 and 16 px (atwood_double). Returns 1 when it laid a panel out again. */
static int match_titles(Figure *f)
{
    float least = INFINITY;
    for (int i = 0; i < f->n_panels; i++)
        if (f->panels[i].title.lines)
            least = fminf(least, f->panels[i].title.size);
    int changed = 0;
    for (int i = 0; i < f->n_panels; i++) {
        PanelState *p = &f->panels[i];
        if (p->title.lines && least < p->title.size - 1e-3f) {
            p->title_cap = least;
            figure_panel_layout(f, p);
            changed = 1;
        }
    }
    return changed;
}

/* [panel] share = x / y / scale across the laid-out panels (figure_share_panels). */
static void share_limits(Figure *f)
{
    double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY, k = INFINITY;
    for (int i = 0; i < f->n_panels; i++) {
        const PanelState *p = &f->panels[i];
        int share = p->spec->share;
        if (share & SHARE_X)
            xlo = fmin(xlo, p->xlo), xhi = fmax(xhi, p->xhi);
        if (share & SHARE_Y)
            ylo = fmin(ylo, p->ylo), yhi = fmax(yhi, p->yhi);
        if (share & SHARE_SCALE)
            k = fmin(k, (p->axes.x1 - p->axes.x0) / (p->xhi - p->xlo));
    }
    for (int i = 0; i < f->n_panels; i++) {
        PanelState *p = &f->panels[i];
        int share = p->spec->share;
        if (share & (SHARE_X | SHARE_Y)) {
            p->shared_x = (share & SHARE_X) != 0, p->shared_y = (share & SHARE_Y) != 0;
            p->share_x[0] = xlo, p->share_x[1] = xhi, p->share_y[0] = ylo, p->share_y[1] = yhi;
            figure_panel_layout(f, p);
        } else if (share & SHARE_SCALE) {
            double cx = 0.5 * (p->xlo + p->xhi), cy = 0.5 * (p->ylo + p->yhi);
            double hw = 0.5 * (p->axes.x1 - p->axes.x0) / k, hh = 0.5 * (p->axes.y1 - p->axes.y0) / k;
            p->xlo = cx - hw, p->xhi = cx + hw, p->ylo = cy - hh, p->yhi = cy + hh;
        }
    }
}

/* [panel] share (figure_int.h): plots of a share = x (y) group take the union of their x (y)
 * limits; world panels of the share = scale group take the smallest scale (px per data unit) of
 * the group, each keeping its window's centre, so the same length is as long in each. Then the
 * panel titles are matched (match_titles); a panel laid out again for that (its frame's width
 * depends on its ticks, and they on its limits) takes the shared limits again, and a title that
 * then needs a smaller size lowers them all once more: sizes only go down, to the floor, so a
 * few rounds settle it. */
/* Small multiples (load_multiples.c): the plot cells of a grid get frames of one size. Each
 * column's cells take the widest left and right margins of the column (the left column's
 * hold the y tick labels), each row the tallest top and bottom margins, and the frames share
 * what is left of the grid's rect equally; the cells are laid out again in their new boxes
 * (twice: a frame of another height may take other ticks, and so other margins). */
static void equal_cells(Figure *f)
{
    for (int g = 0; g < f->n_panels; g++) {
        const ScenePanel *first = f->panels[g].spec;
        if (first->cell_group != g || first->kind != PANEL_PLOT)
            continue;
        int rows = first->cell_rows, cols = first->cell_cols, end = g;
        while (end < f->n_panels && f->panels[end].spec->cell_group == g)
            end++;
        for (int pass = 0; pass < 2; pass++) {
            float left[SCENE_MAX_PANELS] = {0}, right[SCENE_MAX_PANELS] = {0};
            float top[SCENE_MAX_PANELS] = {0}, bottom[SCENE_MAX_PANELS] = {0};
            Rect grid = {INFINITY, INFINITY, -INFINITY, -INFINITY};
            for (int i = g; i < end; i++) {
                const PanelState *p = &f->panels[i];
                const float *r = p->spec->rect;
                int row = p->spec->cell_row, col = p->spec->cell_col;
                grid = (Rect){fminf(grid.x0, r[0] * f->width), fminf(grid.y0, r[1] * f->height),
                              fmaxf(grid.x1, r[2] * f->width), fmaxf(grid.y1, r[3] * f->height)};
                left[col] = fmaxf(left[col], p->axes.x0 - p->box.x0);
                right[col] = fmaxf(right[col], p->box.x1 - p->axes.x1);
                top[row] = fmaxf(top[row], p->axes.y0 - p->box.y0);
                bottom[row] = fmaxf(bottom[row], p->box.y1 - p->axes.y1);
            }
            float margins_x = 0, margins_y = 0;
            for (int c = 0; c < cols; c++)
                margins_x += left[c] + right[c];
            for (int r = 0; r < rows; r++)
                margins_y += top[r] + bottom[r];
            float fw = (grid.x1 - grid.x0 - margins_x) / (float)cols;
            float fh = (grid.y1 - grid.y0 - margins_y) / (float)rows;
            if (!(fw > 0 && fh > 0))
                break;
            for (int i = g; i < end; i++) {
                PanelState *p = &f->panels[i];
                int row = p->spec->cell_row, col = p->spec->cell_col;
                float x = grid.x0, y = grid.y0;
                for (int c = 0; c < col; c++)
                    x += left[c] + fw + right[c];
                for (int r = 0; r < row; r++)
                    y += top[r] + fh + bottom[r];
                p->box = (Rect){x, y, x + left[col] + fw + right[col], y + top[row] + fh + bottom[row]};
                figure_panel_layout(f, p);
            }
        }
    }
}

void figure_share_panels(Figure *f)
{
    share_limits(f);
    equal_cells(f);
    for (int round = 0; round < 4 && match_titles(f); round++)
        share_limits(f);
}

/* How a dash pattern reads for a stroke of width w (design px): 0 solid, 1 dotted, 2 dashed,
 * 3 long dashes (theme_curve_dash makes one of each). */
static int dash_kind(float on, float w)
{
    float r = on / fmaxf(2.0f, w);
    return !(on > 0) ? 0 : r < 1.75f ? 1 : r < 5.75f ? 2 : 3;
}

/* The grey theme's looks of a figure as they are handed out: each curve's grey and dash kind
 * so far, and the curves that took a look of the sequence, by colour and dash kind of their
 * own, with the look's index and whether they keep their own dashes. */
/* every curve that takes a look: runs, overlays and sweep curves */
#define GREY_CURVES (SCENE_MAX_MEMBERS + SCENE_MAX_OVERLAYS + SCENE_MAX_SWEEPS * SWEEP_MAX_CURVES)
typedef struct GreyLooks {
    float grey[GREY_CURVES + 1]; /* + 1: a separatrix */
    int kind[GREY_CURVES + 1];
    int n_taken;
    Color color[GREY_CURVES];
    int own_kind[GREY_CURVES];
    int look[GREY_CURVES];
    int keeps_dash[GREY_CURVES];
    int n;
} GreyLooks;

/* Whether a curve already looks like grey level `grey` with dashes of kind `kind`. */
static int look_taken(const GreyLooks *g, float grey, int kind)
{
    for (int i = 0; i < g->n_taken; i++)
        if (fabsf(g->grey[i] - grey) < 0.2f && g->kind[i] == kind)
            return 1;
    return 0;
}

static void take_look(GreyLooks *g, float grey, int kind)
{
    g->grey[g->n_taken] = grey, g->kind[g->n_taken++] = kind;
}

/* Hand curve i of g (style st) the first look of the grey sequence that no curve has yet:
 * with its own dashes when it has some and one of the two greys is free for them, else the
 * look's own dashes. When every look is taken, it goes round the sequence again. */
static void free_look(GreyLooks *g, int i, const SceneStyle *st)
{
    for (int pass = st->dash_on > 0 ? 0 : 1; pass < 2; pass++)
        for (int k = 0; k < 8; k++) {
            float d[2];
            theme_curve_dash(k, st->width, d);
            float grey = theme_curve_grey(k).r;
            int kind = pass == 0 ? g->own_kind[i] : dash_kind(d[0], st->width);
            if (!look_taken(g, grey, kind)) {
                take_look(g, grey, kind);
                g->look[i] = k, g->keeps_dash[i] = pass == 0;
                return;
            }
        }
    g->look[i] = i, g->keeps_dash[i] = st->dash_on > 0;
}

/* The look of a curve of colour c and style st. In grey, a curve drawn in a grey keeps it and
 * its dashes; the others, by colour and kind of dashes of their own, take in turn (runs, then
 * overlays) the first look of the grey sequence (a grey level and a dash kind) that no curve
 * has yet: curves that differed only by hue then differ by grey level and dashes. */
static CurveLook curve_look(const Figure *f, Color c, const SceneStyle *st, GreyLooks *g)
{
    CurveLook l = {theme_map(f->theme, c), st->dash_on, st->dash_off};
    if (f->theme->map != THEME_MAP_GREY || theme_is_neutral(c))
        return l;
    int own = dash_kind(st->dash_on, st->width), i = 0;
    while (i < g->n && (g->color[i].r != c.r || g->color[i].g != c.g || g->color[i].b != c.b ||
                        g->own_kind[i] != own))
        i++;
    if (i == g->n) {
        g->color[i] = c, g->own_kind[i] = own, g->n++;
        free_look(g, i, st);
    }
    Color grey = theme_curve_grey(g->look[i]);
    l.color = (Color){grey.r, grey.g, grey.b, c.a};
    if (!g->keeps_dash[i]) {
        float d[2];
        theme_curve_dash(g->look[i], st->width, d);
        l.dash_on = d[0], l.dash_off = d[1];
    }
    return l;
}

/* Every run's and overlay's look under the figure's theme; in grey, the curves drawn in a
 * grey as written take their looks first. */
static void prepare_looks(Figure *f)
{
    const Scene *s = f->s;
    GreyLooks g = {.n = 0};
    const Theme *grey = theme_get(THEME_GREY);
    for (int i = 0; i < s->n_members + s->n_overlays; i++) {
        const SceneStyle *st = i < s->n_members ? &s->families[s->members[i].family].style
                                                : &s->overlays[i - s->n_members].style;
        Color c = i < s->n_members ? s->members[i].color : st->color;
        if (theme_is_neutral(c))
            take_look(&g, theme_map(grey, c).r, dash_kind(st->dash_on, st->width));
    }
    /* a phase portrait's separatrix is solid ink (phase_contours.c): its look is taken too */
    for (int i = 0; i < s->n_panels; i++)
        if (s->panels[i].separatrix) {
            take_look(&g, grey->ink.r, 0);
            break;
        }
    for (int m = 0; m < s->n_members; m++)
        f->member_look[m] =
            curve_look(f, s->members[m].color, &s->families[s->members[m].family].style, &g);
    for (int k = 0; k < s->n_overlays; k++)
        f->overlay_look[k] = curve_look(f, s->overlays[k].style.color, &s->overlays[k].style, &g);
    for (int i = 0; i < s->n_sweeps; i++)
        for (int j = 0; j < s->sweeps[i].n_curves; j++)
            f->sweep_look[i][j] = curve_look(f, s->sweeps[i].color[j], &s->sweeps[i].style, &g);
}

/* How much more than the lines the text of a picture at u times the design size grows: none at
 * the design size or larger, 0.6 (1 - u) down to 3/4 of it (960x540 for 1280x720: text at 0.86
 * of its size, lines at 0.75, so that a slide's small figure stays readable), tapering to none
 * at half of it, where the floor FIGURE_MIN_TEXT_PX holds text up and the layout is tight. */
static float text_boost(float u)
{
    if (u >= 1 || u <= 0.5f)
        return 0;
    return u >= 0.75f ? 0.6f * (1 - u) : 0.15f * (u - 0.5f) / 0.25f;
}

int figure_prepare(Figure **out, const Scene *s, const SimResult *runs,
                   const double *const *sweeps, Font *font, int width, int height, char *err,
                   size_t errsz)
{
    Figure *f = calloc(1, sizeof *f);
    *out = NULL;
    if (!f) {
        snprintf(err, errsz, "out of memory");
        return -ENOMEM;
    }
    f->s = s, f->runs = runs, f->sweeps = sweeps, f->font = font;
    f->theme = theme_get(s->theme);
    prepare_looks(f);
    f->width = width, f->height = height;
    f->u = fminf((float)width / (float)s->width, (float)height / (float)s->height);
    f->tu = f->u * (1 + text_boost(f->u));
    f->fs = fmaxf(s->font_size * f->tu, FIGURE_MIN_TEXT_PX / 0.85f);
    figure_fit_title(f, s->title, 1.2f * f->fs, (float)width - 1.2f * f->fs, &f->title);
    f->n_panels = s->n_panels;
    int rc0 = decor_check(s->sys, err, errsz);
    if (rc0 == 0)
        rc0 = shapes_prepare(f, err, errsz);
    if (rc0 == 0)
        rc0 = labels_prepare(f, err, errsz);
    if (rc0 < 0) {
        if (rc0 == -ENOMEM)
            snprintf(err, errsz, "out of memory");
        figure_free(&f);
        return rc0;
    }
    for (int i = 0; i < s->n_panels; i++) {
        int rc = prepare_panel(f, i, err, errsz);
        if (rc < 0) {
            if (rc == -ENOMEM)
                snprintf(err, errsz, "out of memory");
            figure_free(&f);
            return rc;
        }
    }
    fit_panels(f);
    figure_share_panels(f);
    int rc = phase_prepare(f, err, errsz);
    if (rc < 0) {
        if (rc == -ENOMEM)
            snprintf(err, errsz, "out of memory");
        figure_free(&f);
        return rc;
    }
    if (place_legends(f) < 0 || clock_prepare(f) < 0) {
        snprintf(err, errsz, "out of memory");
        figure_free(&f);
        return -ENOMEM;
    }
    *out = f;
    return 0;
}

void figure_free(Figure **fp)
{
    if (!fp || !*fp)
        return;
    Figure *f = *fp;
    for (int i = 0; i < f->n_panels; i++) {
        PanelState *p = &f->panels[i];
        for (int m = 0; p->series && m < f->s->n_members; m++)
            series_free(&p->series[m]);
        for (int k = 0; p->overlay && k < f->s->n_overlays; k++)
            series_free(&p->overlay[k]);
        free(p->series);
        free(p->overlay);
        contour_free(&p->contours), contour_free(&p->separatrix);
        contour_free(&p->nullcline[0]), contour_free(&p->nullcline[1]);
        free(p->field);
        contour_free(&p->streams);
        phase_branches_free(p);
    }
    shapes_free(f);
    labels_free(f);
    free(f);
    *fp = NULL;
}

int figure_frame(const Figure *f, double t, int still, DrawList *dl)
{
    const Scene *s = f->s;
    drawlist_clear(dl);
    t = fmax(s->t0, fmin(t, s->t1));
    dl->width = f->width, dl->height = f->height;
    dl->background = s->background;
    dl->font_family = s->serif ? FONT_SERIF : 0;
    for (int i = 0; i < f->n_panels; i++) {
        const PanelState *p = &f->panels[i];
        drawlist_set_role(dl, ROLE_FRAME);
        if (p->spec->kind == PANEL_PLOT)
            plot_draw(f, p, t, still, dl);
        else
            world_draw(f, p, t, still, dl);
        legend_draw(f, p, t, still, dl);
        shapes_labels_draw(f, p, t, still, dl);
    }
    drawlist_set_role(dl, ROLE_TITLE);
    figure_title_draw(f, &f->title, (Vec2){f->width * 0.5f, 0.6f * f->fs}, 1, f->theme->title, dl);
    if (!still)
        clock_draw(f, t, dl);
    return dl->oom ? -ENOMEM : 0;
}

/* --- shared helpers ------------------------------------------------------------------------ */

/* The width of a title's markup at size px, in bold or regular (t->bold); its ink above and
 * below the baseline in *up, *down (either may be NULL). */
static float title_measure(const Figure *f, const TitleFit *t, const char *markup, float size,
                           float *up, float *down)
{
    TextLayout l;
    if (up)
        *up = 0;
    if (down)
        *down = 0;
    int face = (t->bold ? FONT_BOLD : FONT_REGULAR) | (f->s->serif ? FONT_SERIF : 0);
    if (!f->font || !markup[0] || font_layout(f->font, markup, size, face, &l) < 0)
        return 0;
    float w = l.width;
    if (up)
        *up = l.ascent;
    if (down)
        *down = l.descent;
    font_layout_free(&l);
    return w;
}

static float title_width_of(const Figure *f, const TitleFit *t, const char *markup, float size)
{
    return title_measure(f, t, markup, size, NULL, NULL);
}

/* figure_fit_title with the floor `least` (px) it may shrink to. */
static void fit_title(const Figure *f, const char *text, float size, float least, float width,
                      int bold, TitleFit *out)
{
    memset(out, 0, sizeof *out);
    out->bold = bold;
    least = fminf(least, size);
    out->size = size, out->lines = text[0] ? 1 : 0, out->leading = 1.2f * size;
    snprintf(out->line[0], sizeof out->line[0], "%s", text);
    if (!text[0] || title_width_of(f, out, text, size) <= width)
        return;
    /* shrink, down to the floor */
    float s = fmaxf(least, size * width / title_width_of(f, out, text, size));
    while (s - 0.5f >= least && title_width_of(f, out, text, s) > width)
        s -= 0.5f; /* glyphs are set at whole-pixel sizes: the estimate can fall just over */
    out->size = s;
    if (title_width_of(f, out, text, s) <= width)
        return;
    /* else two lines, split at the space (outside braces) that makes the longer one shortest */
    size_t n = strlen(text);
    int best = -1;
    float best_w = INFINITY;
    char a[160], b[160];
    for (size_t i = 1, depth = 0; i + 1 < n && n < sizeof a; i++) {
        depth += text[i] == '{', depth -= text[i] == '}' && depth > 0;
        if (text[i] != ' ' || depth)
            continue;
        snprintf(a, sizeof a, "%.*s", (int)i, text);
        snprintf(b, sizeof b, "%s", text + i + 1);
        float w = fmaxf(title_width_of(f, out, a, size), title_width_of(f, out, b, size));
        if (w < best_w)
            best_w = w, best = (int)i;
    }
    if (best < 0)
        return; /* one word: it stays one (over-long) line */
    out->lines = 2;
    snprintf(out->line[0], sizeof out->line[0], "%.*s", best, text);
    snprintf(out->line[1], sizeof out->line[1], "%s", text + best + 1);
    /* as on one line, the estimate can fall just over: step down to the floor until it fits */
    out->size = fmaxf(least, fminf(size, size * width / best_w));
    while (out->size - 0.5f >= least && figure_title_width(f, out) > width)
        out->size -= 0.5f;
    float down, up;
    title_measure(f, out, out->line[0], out->size, NULL, &down);
    title_measure(f, out, out->line[1], out->size, &up, NULL);
    out->leading = fmaxf(1.2f * out->size, down + up + 0.2f * out->size);
}

void figure_fit_title(const Figure *f, const char *text, float size, float width, TitleFit *out)
{
    /* down to 0.8 of the size and never below the minimum text size */
    fit_title(f, text, size, fmaxf(FIGURE_MIN_TEXT_PX, 0.8f * size), width, 1, out);
}

void figure_fit_panel_title(const Figure *f, PanelState *p, float width)
{
    /* the floor is that of the panel titles' own size, 1.05 em, whatever the cap: a title that
     * takes a smaller one's size may still shrink from there to the same floor */
    float size = 1.05f * f->fs, least = fmaxf(FIGURE_MIN_TEXT_PX, 0.8f * size);
    fit_title(f, p->spec->title, p->title_cap > 0 ? fminf(size, p->title_cap) : size, least, width,
              0, &p->title);
}

float figure_title_width(const Figure *f, const TitleFit *t)
{
    float w = 0;
    for (int i = 0; i < t->lines; i++)
        w = fmaxf(w, title_width_of(f, t, t->line[i], t->size));
    return w;
}

float figure_title_room(const Figure *f, const TitleFit *t, float gap_em)
{
    if (t->lines == 0)
        return 0;
    /* a line whose ink is much taller than plain text's (a fraction, a radical over one; not
     * a script, which the size's room holds) takes the difference on top of its size */
    float plain = 1.3f * figure_text_height(f, "Ag", t->size), extra = 0;
    for (int i = 0; i < t->lines && plain > 0; i++)
        extra = fmaxf(extra, figure_text_height(f, t->line[i], t->size) - plain);
    return gap_em * f->fs + t->size + extra + (float)(t->lines - 1) * t->leading;
}

void figure_title_draw(const Figure *f, const TitleFit *t, Vec2 at, int top, Color c, DrawList *dl)
{
    for (int i = 0; i < t->lines; i++) {
        float dy = top ? t->leading * (float)i : -t->leading * (float)(t->lines - 1 - i);
        drawlist_text(dl, f->font, t->line[i], (Vec2){at.x, at.y + dy}, t->size,
                      ANCHOR_HCENTER | (top ? ANCHOR_TOP : ANCHOR_BOTTOM),
                      t->bold ? FONT_BOLD : FONT_REGULAR, 0, c, -1);
    }
}

void figure_leader(const Figure *f, DrawList *dl, int text_item, Vec2 target, float gap)
{
    if (text_item < 0 || text_item >= dl->n_items)
        return;
    Rect b = dl->items[text_item].box.bounds;
    Vec2 q = {fmaxf(b.x0, fminf(target.x, b.x1)), fmaxf(b.y0, fminf(target.y, b.y1))};
    float dx = q.x - target.x, dy = q.y - target.y, d = hypotf(dx, dy), end = 0.2f * f->fs;
    if (d < gap + f->fs)
        return;
    Vec2 line[2] = {{target.x + dx / d * gap, target.y + dy / d * gap},
                    {q.x - dx / d * end, q.y - dy / d * end}};
    drawlist_polyline(dl, line, NULL, 2,
                      (Stroke){.color = f->theme->muted, .width = fmaxf(1.0f, 0.8f * f->u), .clip = -1});
}

float figure_content_top(const Figure *f, const PanelState *p)
{
    return fmaxf(p->box.y0, figure_title_room(f, &f->title, 0.8f));
}

void figure_warn(Figure *f, const char *fmt, ...)
{
    char msg[sizeof f->warnings[0]];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    for (int i = 0; i < f->n_warnings; i++)
        if (!strcmp(f->warnings[i], msg))
            return;
    if (f->n_warnings < FIGURE_MAX_WARNINGS)
        memcpy(f->warnings[f->n_warnings++], msg, sizeof msg);
}

int figure_warning_count(const Figure *f)
{
    return f ? f->n_warnings : 0;
}

const char *figure_warning(const Figure *f, int i)
{
    return f && i >= 0 && i < f->n_warnings ? f->warnings[i] : "";
}

float figure_text_width(const Figure *f, const char *markup, float size)
{
    TextLayout l;
    if (!f->font || !markup[0] || font_layout(f->font, markup, size, f->s->serif ? FONT_SERIF : 0, &l) < 0)
        return 0;
    float w = l.width;
    font_layout_free(&l);
    return w;
}

float figure_text_height(const Figure *f, const char *markup, float size)
{
    TextLayout l;
    if (!f->font || !markup[0] || font_layout(f->font, markup, size, f->s->serif ? FONT_SERIF : 0, &l) < 0)
        return 0;
    float h = l.ascent + l.descent;
    font_layout_free(&l);
    return h;
}

int figure_text_box(const Figure *f, const char *text, Vec2 at, float size, int anchor, Rect *out)
{
    DrawList one;
    drawlist_init(&one, f->width, f->height, f->s->background);
    int ok = drawlist_text(&one, f->font, text, at, size, anchor, FONT_REGULAR, 0, f->theme->ink,
                           -1) == 0 &&
             one.n_items == 1 && one.items[0].glyph_count > 0;
    if (ok)
        *out = one.items[0].box.bounds;
    drawlist_free(&one);
    return ok;
}

int figure_series_index_at(const Series *s, double t)
{
    if (s->n == 0 || !(s->t[0] <= t))
        return isnan(t) ? s->n - 1 : -1;
    int lo = 0, hi = s->n - 1;
    while (lo < hi) {
        int mid = (lo + hi + 1) / 2;
        if (s->t[mid] <= t)
            lo = mid;
        else
            hi = mid - 1;
    }
    return lo;
}

/* Emit the points [a, b] of s as polylines (with trail alphas when fade > 0), cut where they
 * leave the stroke's clip rectangle: a curve that runs out of a plot's window ends on its
 * frame, and no point of the draw list lies outside the area it may paint (a steep potential
 * near r = 0 reached 10^4 px above the frame). */
static void emit_run(DrawList *dl, const PanelState *p, const Series *s, int a, int b, double t,
                     double fade, Stroke st, Vec2 *pts, float *alpha)
{
    int n = 0;
    for (int i = a; i <= b; i++) {
        pts[n] = panel_map(p, s->x[i], s->y[i]);
        alpha[n] = fade > 0 ? (float)fmax(0.0, 1.0 - (t - s->t[i]) / fade) : 1;
        n++;
    }
    if (st.clip < 0 || st.clip >= dl->n_clips) {
        drawlist_polyline(dl, pts, fade > 0 ? alpha : NULL, n, st);
        return;
    }
    const Rect r = dl->clips[st.clip];
    Vec2 *out = malloc((size_t)2 * n * sizeof *out);
    float *oa = malloc((size_t)2 * n * sizeof *oa);
    if (!out || !oa) {
        free(out), free(oa);
        dl->oom = 1;
        return;
    }
    int w = 0; /* points of the run being cut out */
    for (int i = 0; i + 1 < n; i++) {
        float u0, u1;
        Vec2 pa = pts[i], pb = pts[i + 1];
        float aa = alpha[i], ab = alpha[i + 1];
        if (!boxes_clip_segment(pa, pb, r, &u0, &u1)) {
            if (w >= 2)
                drawlist_polyline(dl, out, fade > 0 ? oa : NULL, w, st);
            w = 0;
            continue;
        }
        Vec2 ca = u0 > 0 ? (Vec2){pa.x + u0 * (pb.x - pa.x), pa.y + u0 * (pb.y - pa.y)} : pa;
        Vec2 cb = u1 < 1 ? (Vec2){pa.x + u1 * (pb.x - pa.x), pa.y + u1 * (pb.y - pa.y)} : pb;
        if (w == 0 || u0 > 0) { /* a run begins where this segment enters */
            if (w >= 2)
                drawlist_polyline(dl, out, fade > 0 ? oa : NULL, w, st);
            out[0] = ca, oa[0] = aa + u0 * (ab - aa), w = 1;
        }
        out[w] = cb, oa[w] = aa + u1 * (ab - aa), w++;
        if (u1 < 1) { /* and ends where it leaves */
            drawlist_polyline(dl, out, fade > 0 ? oa : NULL, w, st);
            w = 0;
        }
    }
    if (w >= 2)
        drawlist_polyline(dl, out, fade > 0 ? oa : NULL, w, st);
    free(out), free(oa);
}

void figure_series_draw(DrawList *dl, const PanelState *p, const Series *s, double t, double fade,
                        Stroke st)
{
    int last = isnan(t) ? s->n - 1 : figure_series_index_at(s, t);
    int first = 0;
    if (last < 1)
        return;
    if (fade > 0)
        while (first < last && s->t[first] < t - fade)
            first++;
    if (first > 0)
        first--;
    Vec2 *pts = malloc((size_t)(last - first + 1) * sizeof(Vec2));
    float *alpha = malloc((size_t)(last - first + 1) * sizeof(float));
    if (!pts || !alpha) {
        free(pts), free(alpha);
        dl->oom = 1;
        return;
    }
    double wrap = p->spec->has_xwrap ? p->spec->xwrap[1] - p->spec->xwrap[0] : 0;
    double ywrap = p->spec->has_ywrap ? p->spec->ywrap[1] - p->spec->ywrap[0] : 0;
    int a = first;
    for (int i = first + 1; i <= last; i++) {
        int jump = !isfinite(s->x[i]) || !isfinite(s->y[i]) ||
                   (wrap > 0 && fabs(s->x[i] - s->x[i - 1]) > 0.5 * wrap) ||
                   (ywrap > 0 && fabs(s->y[i] - s->y[i - 1]) > 0.5 * ywrap);
        if (jump) {
            if (i - 1 > a)
                emit_run(dl, p, s, a, i - 1, t, fade, st, pts, alpha);
            a = isfinite(s->x[i]) && isfinite(s->y[i]) ? i : i + 1;
        }
    }
    if (last > a)
        emit_run(dl, p, s, a, last, t, fade, st, pts, alpha);
    free(pts), free(alpha);
}

Stroke figure_member_stroke(const Figure *f, int m, int clip)
{
    const Scene *s = f->s;
    const SceneStyle *st = &s->families[s->members[m].family].style;
    const CurveLook *l = &f->member_look[m];
    return (Stroke){.color = color_alpha(l->color, st->alpha),
                    .width = st->width * f->u,
                    .dash_on = l->dash_on * f->u,
                    .dash_off = l->dash_off * f->u,
                    .clip = clip};
}

float figure_mark_radius(const Figure *f, const SceneStyle *st)
{
    /* at least 8 px across at 960x540 (issue 11's phase points), and grows with the line up
     * to 1.6x: a wide translucent band's mark stays a dot */
    return fmaxf(4.0f, 5.4f * f->u) * fminf(1.6f, fmaxf(1.0f, st->width / 2.0f));
}

int figure_mark_clip(const PanelState *p, Vec2 at, int clip)
{
    const float eps = 0.5f;
    int inside = at.x >= p->axes.x0 - eps && at.x <= p->axes.x1 + eps && at.y >= p->axes.y0 - eps &&
                 at.y <= p->axes.y1 + eps;
    return inside ? -1 : clip;
}

void figure_event_marks(const Figure *f, const PanelState *p, int m, double t, int clip,
                        DrawList *dl)
{
    const Scene *s = f->s;
    const Series *se = &p->series[m];
    const SceneStyle *st = &s->families[s->members[m].family].style;
    Color c = figure_member_stroke(f, m, clip).color;
    c.a = 1; /* an event mark is opaque, also on a translucent run */
    for (int e = 0; st->mark_events && e < se->n_events; e++) {
        if (se->ev_t[e] > t || !(st->mark_events >> se->ev_which[e] & 1))
            continue;
        Vec2 at = panel_map(p, se->ev_x[e], se->ev_y[e]);
        drawlist_disc(dl, at, figure_mark_radius(f, st), c, f->theme->halo, fmaxf(1.0f, f->u),
                      figure_mark_clip(p, at, clip));
    }
}

void figure_overlays_draw(const Figure *f, const PanelState *p, int above, double t, int still,
                          int clip, DrawList *dl)
{
    DrawRole was = dl->role;
    drawlist_set_role(dl, ROLE_OVERLAY);
    const Scene *s = f->s;
    for (int k = 0; k < s->n_overlays; k++) {
        const SceneStyle *st = &s->overlays[k].style;
        const CurveLook *l = &f->overlay_look[k];
        if (!p->overlay[k].n || s->overlays[k].above != above)
            continue;
        double until = s->overlays[k].reveal && !still ? t : NAN;
        Stroke line = {.color = color_alpha(l->color, st->alpha),
                       .width = st->width * f->u,
                       .dash_on = l->dash_on * f->u,
                       .dash_off = l->dash_off * f->u,
                       .clip = clip};
        if (above && line.dash_on > 0) {
            /* a dashed closed form over the runs it matches (a limit a run settles onto): each
             * dash edged in the background, half a px each side, so that it reads over a curve of
             * any colour and about its width */
            Stroke edge = line;
            edge.color = f->theme->halo;
            edge.width += f->u;
            figure_series_draw(dl, p, &p->overlay[k], until, 0, edge);
        }
        figure_series_draw(dl, p, &p->overlay[k], until, 0, line);
    }
    drawlist_set_role(dl, was);
}

void figure_env_at(const Figure *f, int member, double t, VarEnv *env)
{
    const SimResult *run = &f->runs[member];
    const double *p = f->s->members[member].params;
    int lo = 0, hi = run->n - 1;
    if (run->stopped && run->n_events > 0 &&
        (run->n == 0 || t >= run->events[run->n_events - 1].t)) {
        const SimEvent *ev = &run->events[run->n_events - 1];
        varenv_set_state(env, p, ev->t, ev->y, 0);
        return;
    }
    if (run->n == 0)
        return;
    while (lo < hi) {
        int mid = (lo + hi + 1) / 2;
        if (run->t[mid] <= t)
            lo = mid;
        else
            hi = mid - 1;
    }
    varenv_set_state(env, p, run->t[lo], run->y + (size_t)lo * run->n_state, 0);
}
