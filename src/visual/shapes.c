/* shapes.c - the [shape.*] items of world panels: polygons, lines, rods, springs, arrows,
 * planes, discs, boxes, pivots, wheels and angle arcs whose positions are expressions of each run's variables,
 * evaluated at the frame's time, so a mechanism moves with its coordinates. */
#include "visual/figure_int.h"

#include "visual/boxes.h"

#include "visual/varenv.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* One shape compiled for one run. */
struct ShapeRun {
    const SceneShape *shape;
    int member;
    VarEnv env;
    Expr *e[SCENE_SHAPE_EXPRS];
    Expr *size[2];
    Expr *angle, *angle_to;
    Expr *away[2]; /* label_away's point */
    int side; /* where its label goes (see LABEL_SIDES), chosen once by place.c; -1 none yet */
};

static int compile_run(Figure *f, ShapeRun *r, char *err, size_t errsz)
{
    const Scene *s = f->s;
    const SceneShape *sh = r->shape;
    const SceneMember *m = &s->members[r->member];
    char what[600];
    snprintf(what, sizeof what, "%s: [shape.%s]", s->path, sh->name);
    int rc = varenv_init(&r->env, s->sys, m->scope, NULL);
    for (int i = 0; !rc && i < sh->n_exprs; i++)
        rc = varenv_compile(&r->env, sh->expr[i], what, &r->e[i], err, errsz);
    for (int i = 0; !rc && i < 2; i++)
        if (sh->size[i][0])
            rc = varenv_compile(&r->env, sh->size[i], what, &r->size[i], err, errsz);
    if (!rc && sh->angle[0])
        rc = varenv_compile(&r->env, sh->angle, what, &r->angle, err, errsz);
    if (!rc && sh->angle_to[0])
        rc = varenv_compile(&r->env, sh->angle_to, what, &r->angle_to, err, errsz);
    for (int i = 0; !rc && i < 2 && sh->label_away[0][0]; i++)
        rc = varenv_compile(&r->env, sh->label_away[i], what, &r->away[i], err, errsz);
    if (!rc)
        varenv_set_state(&r->env, m->params, s->t0, m->y0, 1);
    return rc;
}

int shapes_prepare(Figure *f, char *err, size_t errsz)
{
    const Scene *s = f->s;
    int n = 0;
    for (int k = 0; k < s->n_shapes; k++)
        n += s->shapes[k].first_only ? 1 : s->n_members; /* at most */
    f->shape_runs = calloc((size_t)n + 1, sizeof(ShapeRun));
    if (!f->shape_runs)
        return -ENOMEM;
    for (int k = 0; k < s->n_shapes; k++) {
        const SceneShape *sh = &s->shapes[k];
        for (int m = 0, done = 0; m < s->n_members && !(sh->first_only && done); m++) {
            if (sh->families && !(sh->families & (1 << s->members[m].family)))
                continue;
            done = 1;
            ShapeRun *r = &f->shape_runs[f->n_shape_runs++];
            r->shape = &s->shapes[k], r->member = m, r->side = -1;
            int rc = compile_run(f, r, err, errsz);
            if (rc < 0)
                return rc;
        }
    }
    return 0;
}

void shapes_free(Figure *f)
{
    for (int i = 0; i < f->n_shape_runs; i++) {
        ShapeRun *r = &f->shape_runs[i];
        for (int k = 0; k < SCENE_SHAPE_EXPRS; k++)
            expr_free(&r->e[k]);
        expr_free(&r->size[0]), expr_free(&r->size[1]), expr_free(&r->angle);
        expr_free(&r->angle_to), expr_free(&r->away[0]), expr_free(&r->away[1]);
        varenv_free(&r->env);
    }
    free(f->shape_runs);
    f->shape_runs = NULL, f->n_shape_runs = 0;
}

static double value(const ShapeRun *r, const Expr *e, double def)
{
    return e ? expr_eval(e, r->env.slots) : def;
}

/* Pixels per world unit of a world panel. */
static float px_per_unit(const PanelState *p)
{
    return (float)((p->axes.x1 - p->axes.x0) / (p->xhi - p->xlo));
}

/* Shape run r's points in panel p's pixels, as its env holds them; their count. */
static int points(const PanelState *p, const ShapeRun *r, Vec2 *pt)
{
    int n = r->shape->n_exprs / 2;
    for (int i = 0; i < n; i++)
        pt[i] = panel_map(p, value(r, r->e[2 * i], 0), value(r, r->e[2 * i + 1], 0));
    return n;
}

/* The four corners of box run r centred at o (px), k px per world unit. */
static void box_corners(const ShapeRun *r, Vec2 o, float k, Vec2 *box)
{
    double bw = value(r, r->size[0], 0) * k / 2, bh = value(r, r->size[1], 0) * k / 2;
    double a = value(r, r->angle, 0), ca = cos(a), sa = sin(a);
    for (int i = 0; i < 4; i++) {
        double x = (i == 1 || i == 2) ? bw : -bw, y = i >= 2 ? bh : -bh;
        box[i] = (Vec2){o.x + (float)(x * ca - y * sa), o.y - (float)(x * sa + y * ca)};
    }
}

static void segment(DrawList *dl, Vec2 a, Vec2 b, Color c, float w, int clip)
{
    Vec2 pts[2] = {a, b};
    drawlist_polyline(dl, pts, NULL, 2, (Stroke){.color = c, .width = w, .clip = clip});
}

/* A length from a to b, as a drawing dimensions one: the line, and a bar 9 design px long across
 * each end (where an arrow would stand for a force, not a length). */
static void dimension(DrawList *dl, Vec2 a, Vec2 b, float u, Color c, float w, int clip)
{
    float len = hypotf(b.x - a.x, b.y - a.y), h = 4.5f * u;
    segment(dl, a, b, c, w, clip);
    if (len <= 0)
        return;
    Vec2 n = {-(b.y - a.y) / len * h, (b.x - a.x) / len * h}; /* across, half a bar */
    segment(dl, (Vec2){a.x - n.x, a.y - n.y}, (Vec2){a.x + n.x, a.y + n.y}, c, w, clip);
    segment(dl, (Vec2){b.x - n.x, b.y - n.y}, (Vec2){b.x + n.x, b.y + n.y}, c, w, clip);
}

/* A zig-zag coil between a and b: straight leads, then 2 coils + 1 corners. */
static void spring(DrawList *dl, Vec2 a, Vec2 b, int coils, float amp, Color c, float w, int clip)
{
    Vec2 pts[2 * 100 + 5];
    float dx = b.x - a.x, dy = b.y - a.y, len = hypotf(dx, dy);
    if (len < 1e-3f)
        return;
    float ux = dx / len, uy = dy / len, lead = 0.12f * len;
    int n = 0;
    pts[n++] = a;
    pts[n++] = (Vec2){a.x + ux * lead, a.y + uy * lead};
    for (int k = 1; k < 2 * coils; k++) {
        float s = lead + (len - 2 * lead) * (float)k / (float)(2 * coils);
        float side = (k & 1) ? amp : -amp;
        pts[n++] = (Vec2){a.x + ux * s - uy * side, a.y + uy * s + ux * side};
    }
    pts[n++] = (Vec2){b.x - ux * lead, b.y - uy * lead};
    pts[n++] = b;
    drawlist_polyline(dl, pts, NULL, n, (Stroke){.color = c, .width = w, .clip = clip});
}

/* A surface from a to b with short hatch strokes (in theme t's muted ink) under it. */
static void plane(DrawList *dl, const Theme *t, Vec2 a, Vec2 b, float u, Color c, float w, int clip)
{
    float dx = b.x - a.x, dy = b.y - a.y, len = hypotf(dx, dy);
    if (len < 1e-3f)
        return;
    float ux = dx / len, uy = dy / len, step = 9 * u, h = 6 * u;
    /* the normal that points down the screen is "under" the surface */
    float nx = -uy, ny = ux;
    if (ny < 0)
        nx = -nx, ny = -ny;
    for (float s = 4 * u; s < len; s += step) {
        Vec2 p = {a.x + ux * s, a.y + uy * s};
        segment(dl, p, (Vec2){p.x + nx * h - ux * h, p.y + ny * h - uy * h}, t->muted, fmaxf(1, u),
                clip);
    }
    segment(dl, a, b, c, w, clip);
}

/* A hinge at o on a support that lies in direction a (rad, counter-clockwise from +x in the
 * world: -pi/2 = a support below, pi/2 = hanging from a ceiling), in theme t's colours. */
static void pivot(DrawList *dl, const Theme *t, Vec2 o, double a, float u, Color c, int clip)
{
    float dx = (float)cos(a), dy = -(float)sin(a), nx = -dy, ny = dx, d = 14 * u, h = 9 * u;
    Vec2 base = {o.x + dx * d, o.y + dy * d};
    Vec2 tri[3] = {o, {base.x + nx * h, base.y + ny * h}, {base.x - nx * h, base.y - ny * h}};
    drawlist_polygon(dl, tri, 3, t->support, clip);
    Vec2 e0 = {base.x + nx * 1.6f * h, base.y + ny * 1.6f * h};
    Vec2 e1 = {base.x - nx * 1.6f * h, base.y - ny * 1.6f * h};
    /* hatching on the far side of the support line */
    for (float s = 0.1f; s < 1.0f; s += 0.18f) {
        Vec2 q = {e0.x + (e1.x - e0.x) * s, e0.y + (e1.y - e0.y) * s};
        segment(dl, q, (Vec2){q.x + dx * 6 * u + nx * 4 * u, q.y + dy * 6 * u + ny * 4 * u},
                t->muted, fmaxf(1, u), clip);
    }
    segment(dl, e0, e1, c, 1.5f * u, clip);
    drawlist_disc(dl, o, 3.5f * u, t->halo, c, 1.2f * u, clip);
}

/* A rolling body at o of radius rad px turned by a (rad, counter-clockwise): its disc, two
 * spokes and a dot on the rim at angle a, so that its turning shows against its sliding. */
static void wheel(DrawList *dl, const Theme *t, Vec2 o, float rad, double a, Color fill, Color c,
                  float w, int clip)
{
    drawlist_disc(dl, o, rad, fill, c, w, clip);
    for (int k = 0; k < 2; k++) {
        double b = a + k * 1.5707963267948966;
        float dx = (float)cos(b) * rad, dy = -(float)sin(b) * rad;
        segment(dl, (Vec2){o.x - dx, o.y - dy}, (Vec2){o.x + dx, o.y + dy}, c, fmaxf(1, 0.6f * w),
                clip);
    }
    Vec2 mark = {o.x + (float)cos(a) * 0.7f * rad, o.y - (float)sin(a) * 0.7f * rad};
    drawlist_disc(dl, mark, fmaxf(1.5f, 0.16f * rad), c, t->halo, fmaxf(1, 0.5f * w), clip);
}

/* An arrowhead's length in design px: a vector's, a curved arrow's; a label beside a tip keeps
 * clear of it, and a vector shorter than it has no direction to name. */
#define HEAD_PX 8

/* An angle from a0 to a1 (rad, counter-clockwise from +x) at vertex o, radius rad px, with its
 * label outside the arc's middle. */
static void arc(const Figure *f, DrawList *dl, Vec2 o, float rad, double a0, double a1,
                const char *label, int head, Color c, float w, int clip)
{
    Vec2 pts[49];
    for (int i = 0; i <= 48; i++) {
        double a = a0 + (a1 - a0) * i / 48;
        pts[i] = (Vec2){o.x + (float)cos(a) * rad, o.y - (float)sin(a) * rad};
    }
    /* with an arrowhead (a turning rate) the arc stops under the head, which points along the
     * arc's tangent at its end */
    float head_px = HEAD_PX * f->u, len = (float)fabs(a1 - a0) * rad;
    int n = 49;
    if (head && len > 2 * head_px) {
        double back = (a1 > a0 ? -1 : 1) * head_px / rad;
        Vec2 tip = pts[48], tail = {o.x + (float)cos(a1 + back) * rad,
                                    o.y - (float)sin(a1 + back) * rad};
        while (n > 2 && hypotf(pts[n - 1].x - tip.x, pts[n - 1].y - tip.y) < head_px)
            n--;
        drawlist_arrow(dl, tail, tip, head_px, (Stroke){.color = c, .width = w, .clip = clip});
    }
    drawlist_polyline(dl, pts, NULL, n, (Stroke){.color = c, .width = w, .clip = clip});
    if (label[0]) {
        double m = 0.5 * (a0 + a1);
        float d = rad + 0.75f * f->fs;
        drawlist_text(dl, f->font, label, (Vec2){o.x + (float)cos(m) * d, o.y - (float)sin(m) * d},
                      f->fs, ANCHOR_HCENTER | ANCHOR_VCENTER, FONT_REGULAR, 0, c, -1);
    }
}

/* Colour c faded to a ghost: a quarter of its opacity. */
static Color faded(Color c, int ghost)
{
    if (ghost)
        c.a *= 0.25f;
    return c;
}

static void draw_one(const Figure *f, const PanelState *p, ShapeRun *r, int clip, int ghost,
                     DrawList *dl)
{
    const SceneShape *sh = r->shape;
    float u = f->u, w = sh->width * u, k = px_per_unit(p);
    Color ink = figure_color(f, sh->color), fill = figure_color(f, sh->fill);
    if (sh->fill_run) { /* the run's own colour, opaque: the body is its curve's */
        fill = figure_member_stroke(f, r->member, clip).color;
        fill.a = 1;
    }
    ink = faded(ink, ghost), fill = faded(fill, ghost);
    Vec2 pt[SCENE_SHAPE_EXPRS / 2];
    int n = points(p, r, pt);
    switch (sh->kind) {
    case SHAPE_POLYGON: {
        Vec2 loop[SCENE_SHAPE_EXPRS / 2 + 1];
        memcpy(loop, pt, (size_t)n * sizeof *pt);
        loop[n] = pt[0];
        drawlist_polygon(dl, pt, n, fill, clip);
        drawlist_polyline(dl, loop, NULL, n + 1, (Stroke){.color = ink, .width = w, .clip = clip});
        break;
    }
    case SHAPE_LINE: segment(dl, pt[0], pt[1], ink, w, clip); break;
    case SHAPE_DIMENSION: dimension(dl, pt[0], pt[1], u, ink, w, clip); break;
    case SHAPE_ROD: segment(dl, pt[0], pt[1], ink, fmaxf(w, 4 * u), clip); break;
    case SHAPE_SPRING: {
        float amp = r->size[0] ? (float)value(r, r->size[0], 0) * k : 6 * u;
        spring(dl, pt[0], pt[1], (int)sh->coils, amp, ink, w, clip);
        break;
    }
    case SHAPE_ARROW:
        drawlist_arrow(dl, pt[0], pt[1], HEAD_PX * u, (Stroke){.color = ink, .width = w, .clip = clip});
        break;
    case SHAPE_PLANE: plane(dl, f->theme, pt[0], pt[1], u, ink, w, clip); break;
    case SHAPE_DISC:
        drawlist_disc(dl, pt[0], (float)value(r, r->size[0], 0) * k, fill, ink, w, clip);
        break;
    case SHAPE_BOX: {
        Vec2 box[5];
        box_corners(r, pt[0], k, box);
        box[4] = box[0];
        drawlist_polygon(dl, box, 4, fill, clip);
        drawlist_polyline(dl, box, NULL, 5, (Stroke){.color = ink, .width = w, .clip = clip});
        break;
    }
    case SHAPE_PIVOT:
        pivot(dl, f->theme, pt[0], value(r, r->angle, -1.5707963267948966), u, ink, clip);
        break;
    case SHAPE_WHEEL:
        wheel(dl, f->theme, pt[0], (float)value(r, r->size[0], 0) * k, value(r, r->angle, 0), fill,
              ink, w, clip);
        break;
    case SHAPE_ARC:
        arc(f, dl, pt[0], (float)value(r, r->size[0], 0) * k, value(r, r->angle, 0),
            value(r, r->angle_to, 0), sh->label, sh->arrowhead, ink, w, clip);
        break;
    }
}

/* Whether shape sh is drawn over the runs' paths: a body (a disc, box or wheel with a fill one
 * can see, such as a particle at the end of its path), a vector or an angle; the rest
 * (supports, planes, strings, rods, springs, polygons such as a wedge, rings) lies under
 * them. */
int shapes_over_paths(const SceneShape *sh)
{
    int body = sh->kind == SHAPE_DISC || sh->kind == SHAPE_BOX || sh->kind == SHAPE_WHEEL;
    return sh->kind == SHAPE_ARROW || sh->kind == SHAPE_ARC ||
           (body && (sh->fill_run || sh->fill.a >= 0.5f));
}

void shapes_draw(const Figure *f, const PanelState *p, double t, int clip, int over, DrawList *dl)
{
    for (int i = 0; i < f->n_shape_runs; i++) {
        ShapeRun *r = &f->shape_runs[i];
        if (r->shape->panel != p->index || shapes_over_paths(r->shape) != over)
            continue;
        figure_env_at(f, r->member, t, &r->env);
        draw_one(f, p, r, clip, 0, dl);
    }
}

/* Whether run r's shape moves over the run: its points at the start and the end differ by a
 * pixel or more (a floor, a support, a fixed pulley do not). */
static int moves(const Figure *f, const PanelState *p, ShapeRun *r)
{
    Vec2 a[SCENE_SHAPE_EXPRS / 2 + 4], b[SCENE_SHAPE_EXPRS / 2 + 4];
    figure_env_at(f, r->member, f->s->t0, &r->env);
    int n = points(p, r, a);
    double a0 = value(r, r->angle, 0);
    figure_env_at(f, r->member, f->s->t1, &r->env);
    points(p, r, b);
    int moved = fabs(value(r, r->angle, 0) - a0) > 1e-3;
    for (int i = 0; i < n && !moved; i++)
        moved = hypotf(a[i].x - b[i].x, a[i].y - b[i].y) >= 1;
    return moved;
}

void shapes_draw_ghosts(const Figure *f, const PanelState *p, double t, int clip, DrawList *dl)
{
    for (int i = 0; i < f->n_shape_runs; i++) {
        ShapeRun *r = &f->shape_runs[i];
        if (r->shape->panel != p->index || r->shape->kind == SHAPE_ARC || !moves(f, p, r))
            continue;
        figure_env_at(f, r->member, t, &r->env);
        draw_one(f, p, r, clip, 1, dl);
    }
}

void shapes_extent(const Figure *f, int panel, double *b)
{
    for (int i = 0; i < f->n_shape_runs; i++) {
        ShapeRun *r = &f->shape_runs[i];
        const SimResult *run = &f->runs[r->member];
        if (r->shape->panel != panel)
            continue;
        /* the shape's points over the run, every 16th sample and the last */
        for (int k = 0;; k += 16) {
            int last = k >= run->n;
            figure_env_at(f, r->member, last ? INFINITY : run->t[k], &r->env);
            int round = r->shape->kind == SHAPE_DISC || r->shape->kind == SHAPE_WHEEL;
            double rad = r->size[0] && round ? value(r, r->size[0], 0) : 0;
            for (int j = 0; j + 1 < r->shape->n_exprs; j += 2) {
                double x = value(r, r->e[j], 0), y = value(r, r->e[j + 1], 0);
                if (!isfinite(x) || !isfinite(y))
                    continue;
                b[0] = fmin(b[0], x - rad), b[1] = fmax(b[1], x + rad);
                b[2] = fmin(b[2], y - rad), b[3] = fmax(b[3], y + rad);
            }
            if (last)
                break;
        }
    }
}

/* ---- bodies' labels in place ----
 * A body ([shape] label = M_1) is named beside itself rather than by a colour key: the text
 * sits a third of an em off the body's pixel box, on the side place.c finds clearest in the
 * still (right, left, above, below, then the corners), and keeps that side as the body moves.
 * Where every side is taken (bodies side by side) it goes further out, 1.6 or 3 em, with a
 * leader line to the body. A string, rod or spring is named beside its middle, a vector beside
 * its tip: first on a side that turns with it on each frame, ahead of the tip or to its left
 * or right (a velocity's "ahead" lies on its own path), so that a turning vector never runs
 * its shaft through its name. A place k is side k % LABEL_SIDES of ring k / LABEL_SIDES.
 * Placed clear of ink, and often on a body's fill (inside), a body's label has no backing. */

#define LABEL_SIDES 8 /* places around a body, per distance */
#define LABEL_RINGS 3
static const float ring_gap[LABEL_RINGS] = {0.35f, 1.6f, 3.0f}; /* em */
#define PLACE_INSIDE (LABEL_SIDES * LABEL_RINGS) /* on the body's centre */
/* a vector's places that turn with it: beyond its tip, to the left of it, to the right */
#define PLACE_AHEAD (PLACE_INSIDE + 1)
#define VECTOR_PLACES 3
#define PLACE_AWAY (PLACE_AHEAD + VECTOR_PLACES) /* label_away: the side away from a point */

static const int side_anchor[LABEL_SIDES] = {
    ANCHOR_LEFT | ANCHOR_VCENTER,  ANCHOR_RIGHT | ANCHOR_VCENTER, ANCHOR_HCENTER | ANCHOR_BOTTOM,
    ANCHOR_HCENTER | ANCHOR_TOP,   ANCHOR_LEFT | ANCHOR_BOTTOM,   ANCHOR_RIGHT | ANCHOR_BOTTOM,
    ANCHOR_LEFT | ANCHOR_TOP,      ANCHOR_RIGHT | ANCHOR_TOP,
};
/* each side's direction from the box: x, y in -1, 0, 1 (y down) */
static const signed char side_dir[LABEL_SIDES][2] = {{1, 0},  {-1, 0}, {0, -1}, {0, 1},
                                                     {1, -1}, {-1, -1}, {1, 1},  {-1, 1}};

/* The pixel box that run r's label keeps clear of, as its env holds it, and its centre (a
 * polygon's: the mean of its corners, inside a triangle). */
static Rect body_box(const Figure *f, const PanelState *p, const ShapeRun *r, Vec2 *centre)
{
    const SceneShape *sh = r->shape;
    float k = px_per_unit(p), w = 0.5f * sh->width * f->u;
    Vec2 pt[SCENE_SHAPE_EXPRS / 2 + 4];
    int n = points(p, r, pt);
    float grow = w;
    switch (sh->kind) {
    case SHAPE_DISC:
    case SHAPE_WHEEL: grow += (float)value(r, r->size[0], 0) * k; break;
    case SHAPE_BOX: box_corners(r, pt[0], k, pt), n = 4; break;
    case SHAPE_PIVOT: grow += 3.5f * f->u; break;
    case SHAPE_ARROW: /* its tip, and the head round it */
        pt[0] = pt[1], n = 1, grow += HEAD_PX * f->u;
        break;
    case SHAPE_POLYGON: break;
    default: /* a string, rod, spring or plane: its middle */
        pt[0] = (Vec2){0.5f * (pt[0].x + pt[1].x), 0.5f * (pt[0].y + pt[1].y)}, n = 1;
        grow += sh->kind == SHAPE_ROD ? 2 * f->u : sh->kind == SHAPE_SPRING ? 6 * f->u : 0;
        break;
    }
    Rect b = {pt[0].x, pt[0].y, pt[0].x, pt[0].y};
    Vec2 sum = {0, 0};
    for (int i = 0; i < n; i++) {
        b = (Rect){fminf(b.x0, pt[i].x), fminf(b.y0, pt[i].y), fmaxf(b.x1, pt[i].x),
                   fmaxf(b.y1, pt[i].y)};
        sum.x += pt[i].x, sum.y += pt[i].y;
    }
    *centre = (Vec2){sum.x / (float)n, sum.y / (float)n};
    return (Rect){b.x0 - grow, b.y0 - grow, b.x1 + grow, b.y1 + grow};
}

/* Where label place k of body box b (centre c) sets its text's anchor point. */
static Vec2 side_at(const Figure *f, Rect b, Vec2 c, int k)
{
    if (k == PLACE_INSIDE)
        return c;
    int side = k % LABEL_SIDES;
    float g = ring_gap[k / LABEL_SIDES] * f->fs, cx = 0.5f * (b.x0 + b.x1), cy = 0.5f * (b.y0 + b.y1);
    int dx = side_dir[side][0], dy = side_dir[side][1];
    /* a corner place is pulled in a little: the text's corner, not its edge, meets the box */
    float gd = dx && dy ? 0.5f * g : g;
    return (Vec2){dx > 0 ? b.x1 + gd : dx < 0 ? b.x0 - gd : cx,
                  dy > 0 ? b.y1 + gd : dy < 0 ? b.y0 - gd : cy};
}

static int has_label(const ShapeRun *r)
{
    return r->shape->label[0] && r->shape->kind != SHAPE_ARC;
}

static int is_vector(const ShapeRun *r)
{
    return r->shape->kind == SHAPE_ARROW;
}

int shapes_label_places(const Figure *f, int i)
{
    const ShapeRun *r = &f->shape_runs[i];
    return !has_label(r)                                         ? 0
           : r->shape->label_side >= 0 || r->shape->label_away[0][0] ? 1
                                        : LABEL_SIDES * LABEL_RINGS + VECTOR_PLACES * is_vector(r);
}

/* The place of candidate k: the side a scene fixed, else k (a vector's candidates 0..2 are
 * those that turn with it, PLACE_AHEAD + k, and k its place k - VECTOR_PLACES). The scene's
 * sides right, left, above, below are places 0..3; inside is PLACE_INSIDE. */
static int side_of(const ShapeRun *r, int k)
{
    int fixed = r->shape->label_side;
    if (r->shape->label_away[0][0])
        return PLACE_AWAY;
    if (fixed >= 0)
        return fixed == 4 ? PLACE_INSIDE : fixed;
    return !is_vector(r) ? k : k < VECTOR_PLACES ? PLACE_AHEAD + k : k - VECTOR_PLACES;
}

int shapes_label_ring(const Figure *f, int i, int k)
{
    int place = side_of(&f->shape_runs[i], k);
    return place >= PLACE_INSIDE ? 0 : place / LABEL_SIDES;
}

static int place_anchor(int place);
static Vec2 side_at(const Figure *f, Rect b, Vec2 c, int k);

/* Place `place` on this frame: a place that turns with a vector is the side (of ring 0)
 * whose direction is nearest the vector's, turned a quarter to its left or right; away from
 * a point, the side nearest the direction from the point to the body's centre c (box b).
 * Where that side would put the text off the canvas, the next nearest that does not. */
static int resolve(const Figure *f, const PanelState *p, const ShapeRun *r, int place, Rect b,
                   Vec2 c)
{
    if (place < PLACE_AHEAD)
        return place;
    Vec2 pt[SCENE_SHAPE_EXPRS / 2 + 4];
    points(p, r, pt);
    if (place == PLACE_AWAY)
        pt[0] = panel_map(p, value(r, r->away[0], 0), value(r, r->away[1], 0)), pt[1] = c;
    float dx = pt[1].x - pt[0].x, dy = pt[1].y - pt[0].y;
    if (place != PLACE_AHEAD && place != PLACE_AWAY) { /* left on the screen (y down) is (dy, -dx) */
        float turn = place == PLACE_AHEAD + 1 ? 1.0f : -1.0f, x = dx;
        dx = turn * dy, dy = -turn * x;
    }
    if (!(hypotf(dx, dy) > 1e-3f))
        return 0;
    float cosine[LABEL_SIDES];
    for (int k = 0; k < LABEL_SIDES; k++) {
        float sx = side_dir[k][0], sy = side_dir[k][1];
        cosine[k] = (dx * sx + dy * sy) / (hypotf(dx, dy) * hypotf(sx, sy));
    }
    int first = -1;
    for (int tried = 0; tried < LABEL_SIDES; tried++) {
        int side = -1;
        for (int k = 0; k < LABEL_SIDES; k++) /* the nearest not yet tried */
            if (cosine[k] > -2 && (side < 0 || cosine[k] > cosine[side]))
                side = k;
        cosine[side] = -3;
        if (first < 0)
            first = side;
        Rect box;
        float pad = 0.25f * f->fs;
        if (figure_text_box(f, r->shape->label, side_at(f, b, c, side), f->fs, place_anchor(side),
                            &box) &&
            box.x0 >= pad && box.y0 >= pad && box.x1 <= (float)f->width - pad &&
            box.y1 <= (float)f->height - pad)
            return side;
    }
    return first;
}

static int place_anchor(int place)
{
    return place == PLACE_INSIDE ? ANCHOR_HCENTER | ANCHOR_VCENTER : side_anchor[place % LABEL_SIDES];
}

/* A vector shorter than its own head (a velocity through zero) has no direction to name: its
 * label is left out on that frame. */
static int too_short(const Figure *f, const PanelState *p, const ShapeRun *r)
{
    if (!is_vector(r))
        return 0;
    Vec2 pt[SCENE_SHAPE_EXPRS / 2 + 4];
    points(p, r, pt);
    return !(hypotf(pt[1].x - pt[0].x, pt[1].y - pt[0].y) >= HEAD_PX * f->u);
}

int shapes_label_box(const Figure *f, int i, int k, double t, Rect *out)
{
    ShapeRun *r = &f->shape_runs[i];
    const PanelState *p = &f->panels[r->shape->panel];
    figure_env_at(f, r->member, t, &r->env);
    int place = k < 0 ? r->side : side_of(r, k);
    if (place < 0)
        return 0;
    if (too_short(f, p, r)) { /* not drawn on this frame: an empty box at the tip */
        Vec2 pt[SCENE_SHAPE_EXPRS / 2 + 4];
        points(p, r, pt);
        *out = (Rect){pt[1].x, pt[1].y, pt[1].x, pt[1].y};
        return 1;
    }
    Vec2 c;
    Rect b = body_box(f, p, r, &c);
    place = resolve(f, p, r, place, b, c);
    return figure_text_box(f, r->shape->label, side_at(f, b, c, place), f->fs, place_anchor(place),
                           out);
}

const char *shapes_name(const Figure *f, int i)
{
    return f->shape_runs[i].shape->name;
}

void shapes_label_keep(Figure *f, int i, int k)
{
    f->shape_runs[i].side = side_of(&f->shape_runs[i], k);
}

int shapes_label_shown(const Figure *f, int i, int still)
{
    int show = f->shape_runs[i].shape->label_show;
    return show == LABEL_SHOW_ALWAYS || show == (still ? LABEL_SHOW_STILL : LABEL_SHOW_ANIMATION);
}

void shapes_labels_draw(const Figure *f, const PanelState *p, double t, int still, DrawList *dl)
{
    DrawRole was = dl->role;
    drawlist_set_role(dl, ROLE_LABEL);
    /* bodies that stand on one another (a race at its start) would stack their labels: of
     * bodies whose boxes are more than half the same (their intersection over their union; a
     * block on a wedge is not), the label of the one drawn last, on top, is shown; and of
     * labels that would overlap, the later body's */
    Rect drawn[SCENE_MAX_SHAPES], bodies[SCENE_MAX_SHAPES];
    int n_drawn = 0;
    /* the last drawn first: of bodies on one another, the one on top is the one seen */
    for (int i = f->n_shape_runs - 1; i >= 0; i--) {
        ShapeRun *r = &f->shape_runs[i];
        if (r->shape->panel != p->index || r->side < 0 || !has_label(r) ||
            !shapes_label_shown(f, i, still))
            continue;
        figure_env_at(f, r->member, t, &r->env);
        if (too_short(f, p, r))
            continue;
        Vec2 c;
        Rect b = body_box(f, p, r, &c);
        int place = resolve(f, p, r, r->side, b, c);
        Vec2 at = side_at(f, b, c, place);
        int anchor = place_anchor(place), overlaps = 0;
        Rect box;
        if (figure_text_box(f, r->shape->label, at, f->fs, anchor, &box)) {
            for (int k = 0; k < n_drawn && !overlaps; k++) {
                float bw = fminf(b.x1, bodies[k].x1) - fmaxf(b.x0, bodies[k].x0);
                float bh = fminf(b.y1, bodies[k].y1) - fmaxf(b.y0, bodies[k].y0);
                float both = (b.x1 - b.x0) * (b.y1 - b.y0) +
                             (bodies[k].x1 - bodies[k].x0) * (bodies[k].y1 - bodies[k].y0);
                overlaps = boxes_overlap(box, drawn[k]) > 0 ||
                           (bw > 0 && bh > 0 && bw * bh > 0.5f * (both - bw * bh));
            }
            if (overlaps)
                continue;
            if (n_drawn < SCENE_MAX_SHAPES)
                drawn[n_drawn] = box, bodies[n_drawn++] = b;
        }
        drawlist_text(dl, f->font, r->shape->label, at, f->fs, anchor, FONT_REGULAR, 0,
                      f->theme->ink, -1);
        if (place >= LABEL_SIDES && place != PLACE_INSIDE) /* set off: a leader to the body */
            figure_leader(f, dl, dl->n_items - 1, c,
                          0.5f * hypotf(b.x1 - b.x0, b.y1 - b.y0) + 2 * f->u);
    }
    drawlist_set_role(dl, was);
}
