/* place.c - where legends and labels go, chosen once from the still at the end of the runs (so
 * in an animation they never move) and scored on the figure's own draw list by role.
 * 'legend = best' puts a legend at the candidate place (legend.c) with the least ink under it,
 * as matplotlib's 'best' does: data and overlay curves by how many of their segments cross the
 * box, marks and texts (labels, decorations, the scale bar) heavily, fills by area.
 * A label ([label.*]) that covers data, overlay, mark or mechanism ink, or another text or a
 * legend, moves to the nearest place within its panel's axes that covers none (or the least),
 * searched on a grid of half an em up to LABEL_REACH em away. Labels one under another at the
 * same x with the same anchor (a block of lines) move together, so the block still reads in
 * order. A system decoration's text ("Sun (focus)") or a scale bar that covers ink moves the
 * same way (its painter asks place_text_shift). */
#include "visual/figure_int.h"

#include "visual/boxes.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <stdio.h>
#include <string.h>

/* How far a label may move, in em each way, and the grid it moves on (em). */
#define LABEL_REACH 12.0f
#define LABEL_STEP 0.5f

static int meets(Rect a, Rect b)
{
    return a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1;
}

/* How much of the still's ink a legend at r would cover (0: none). em is the font size;
 * boxes (or NULL) holds each item's bounding box, so that a curve nowhere near r costs one
 * test instead of one per segment. */
static double score(const DrawList *dl, const Rect *boxes, Rect r, float em)
{
    double s = 0, em2 = (double)em * em;
    for (int i = 0; i < dl->n_items; i++) {
        const DrawItem *it = &dl->items[i];
        if (it->role == ROLE_GRID || it->role == ROLE_TITLE || it->role == ROLE_LEGEND ||
            (it->role == ROLE_FRAME && it->kind != DRAW_TEXT))
            continue;
        if (boxes && (it->kind == DRAW_POLYLINE || it->kind == DRAW_ARROW) && !meets(boxes[i], r))
            continue;
        switch (it->kind) {
        case DRAW_POLYLINE:
        case DRAW_ARROW:
            for (int k = 0; k + 1 < it->count; k++)
                s += boxes_segment_hits(dl->pts[it->first + k], dl->pts[it->first + k + 1], r) *
                     (it->kind == DRAW_ARROW ? 5.0 : 1.0);
            break;
        case DRAW_POLYGON: s += boxes_overlap(boxes_of_points(dl, it), r) / em2; break;
        case DRAW_DISC: s += boxes_disc_hits(it, r) ? 20 : 0; break;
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
static Rect best_place(const Figure *f, const PanelState *p, const DrawList *dl, const Rect *boxes,
                       double *score_near)
{
    Rect c[8];
    int n = legend_candidates(f, p, c);
    int best = 0;
    double best_near = INFINITY, best_far = INFINITY;
    for (int i = 0; i < n; i++) {
        double near = score(dl, boxes, grow(c[i], 0.3f * f->fs), f->fs);
        if (near > best_near)
            continue;
        double far = score(dl, boxes, grow(c[i], 1.5f * f->fs), f->fs);
        if (near < best_near || far < best_far)
            best_near = near, best_far = far, best = i;
    }
    *score_near = best_near;
    return c[best];
}

/* ---- labels ---- */

/* An obstacle a label must not cover: a segment of ink, or a box (texts, legends, discs). */
typedef struct Obstacles {
    Vec2 *seg; /* pairs a, b */
    int n_seg, cap_seg;
    const DrawItem **disc; /* discs of the still (into its draw list) */
    int n_disc, cap_disc;
    Rect *box;
    int n_box, cap_box;
} Obstacles;

static int push_seg(Obstacles *o, Vec2 a, Vec2 b)
{
    if (o->n_seg == o->cap_seg) {
        int cap = o->cap_seg ? 2 * o->cap_seg : 1024;
        Vec2 *grown = realloc(o->seg, 2 * (size_t)cap * sizeof *grown);
        if (!grown)
            return -ENOMEM;
        o->seg = grown, o->cap_seg = cap;
    }
    o->seg[2 * o->n_seg] = a, o->seg[2 * o->n_seg + 1] = b, o->n_seg++;
    return 0;
}

static int push_disc(Obstacles *o, const DrawItem *d)
{
    if (o->n_disc == o->cap_disc) {
        int cap = o->cap_disc ? 2 * o->cap_disc : 64;
        const DrawItem **grown = realloc(o->disc, (size_t)cap * sizeof *grown);
        if (!grown)
            return -ENOMEM;
        o->disc = grown, o->cap_disc = cap;
    }
    o->disc[o->n_disc++] = d;
    return 0;
}

static int push_box(Obstacles *o, Rect r)
{
    if (o->n_box == o->cap_box) {
        int cap = o->cap_box ? 2 * o->cap_box : 64;
        Rect *grown = realloc(o->box, (size_t)cap * sizeof *grown);
        if (!grown)
            return -ENOMEM;
        o->box = grown, o->cap_box = cap;
    }
    o->box[o->n_box++] = r;
    return 0;
}

/* The obstacles of dl that lie in region: ink segments (data, overlays, marks, the mechanism),
 * discs, and every text and legend box but the labels' own and items skip0..skip1. */
static int gather(const DrawList *dl, Rect region, int skip0, int skip1, Obstacles *o)
{
    for (int i = 0; i < dl->n_items; i++) {
        const DrawItem *it = &dl->items[i];
        if (i >= skip0 && i <= skip1)
            continue;
        int ink = it->role == ROLE_DATA || it->role == ROLE_OVERLAY || it->role == ROLE_MARK ||
                  it->role == ROLE_SHAPE;
        int rc = 0;
        if (it->kind == DRAW_TEXT && it->glyph_count && it->role != ROLE_LABEL) {
            if (meets(it->box.bounds, region))
                rc = push_box(o, it->box.bounds);
        } else if (it->role == ROLE_LEGEND && it->kind == DRAW_POLYGON) {
            Rect r = boxes_of_points(dl, it);
            if (meets(r, region))
                rc = push_box(o, r);
        } else if (ink && it->kind == DRAW_DISC) {
            if (boxes_disc_hits(it, region))
                rc = push_disc(o, it);
        } else if (ink && (it->kind == DRAW_POLYLINE || it->kind == DRAW_ARROW)) {
            for (int k = 0; rc == 0 && k + 1 < it->count; k++) {
                Vec2 a = dl->pts[it->first + k], b = dl->pts[it->first + k + 1];
                if (boxes_segment_hits(a, b, region))
                    rc = push_seg(o, a, b);
            }
        }
        if (rc < 0)
            return rc;
    }
    return 0;
}

/* What a label block at r covers: segments crossing it, boxes meeting it (20 each) and discs
 * (3 each); counting stops once it passes `enough` (the best so far: more is as bad). */
static int covered(const Obstacles *o, Rect r, int enough)
{
    int n = 0;
    for (int i = 0; i < o->n_box && n <= enough; i++)
        n += boxes_overlap(o->box[i], r) > 0 ? 20 : 0;
    for (int i = 0; i < o->n_disc && n <= enough; i++)
        n += boxes_disc_hits(o->disc[i], r) ? 3 : 0;
    for (int i = 0; i < o->n_seg && n <= enough; i++)
        n += boxes_segment_hits(o->seg[2 * i], o->seg[2 * i + 1], r);
    return n;
}

static Rect shifted(Rect r, float dx, float dy)
{
    return (Rect){r.x0 + dx, r.y0 + dy, r.x1 + dx, r.y1 + dy};
}

static Rect united(Rect a, Rect b)
{
    return (Rect){fminf(a.x0, b.x0), fminf(a.y0, b.y0), fmaxf(a.x1, b.x1), fmaxf(a.y1, b.y1)};
}

Vec2 place_label_anchor(const Figure *f, const PanelState *p, int i)
{
    const SceneLabel *lb = &f->s->labels[i];
    return (Vec2){p->axes.x0 + lb->at[0] * (p->axes.x1 - p->axes.x0) + f->label_shift[i].x,
                  p->axes.y0 + lb->at[1] * (p->axes.y1 - p->axes.y0) + f->label_shift[i].y};
}

/* The ink box of label i as the still shows it, at its shift so far (see figure_int.h). */
int place_label_box(const Figure *f, const PanelState *p, int i, Rect *out)
{
    const SceneLabel *lb = &f->s->labels[i];
    char text[512];
    labels_text(f, i, f->s->t1, text, sizeof text);
    return figure_text_box(f, text, place_label_anchor(f, p, i), lb->size * f->tu, lb->anchor, out);
}

/* Labels i.. that form a block with label i: the next labels of the same panel, each with the
 * same x and anchor and starting within two of its lines below the one before. Their count. */
static int label_block(const Figure *f, int i, const Rect *box, const int *has)
{
    const SceneLabel *a = &f->s->labels[i];
    int n = 1;
    for (int j = i + 1; j < f->s->n_labels && has[j]; j++) {
        const SceneLabel *b = &f->s->labels[j];
        float gap = box[j].y0 - box[j - 1].y1, line = box[j - 1].y1 - box[j - 1].y0;
        if (b->panel != a->panel || b->at[0] != a->at[0] || b->anchor != a->anchor ||
            gap < -0.5f || gap > 2 * line)
            break;
        n++;
    }
    return n;
}

/* The shift that moves r (an ink box in panel p) to the nearest place that covers nothing of
 * dl but items skip0..skip1, else the least; between places that cover as little of the still,
 * the one that covers least of the frames more[0..n_more) (a trail passing by). The box placed
 * is added to o; *left_over is what it covers of the still. */
static int nudge(const Figure *f, const PanelState *p, const DrawList *dl, const DrawList *more,
                 int n_more, Rect r, int skip0, int skip1, Obstacles *o, Vec2 *shift,
                 int *left_over)
{
    float step = LABEL_STEP * f->fs, reach = LABEL_REACH * f->fs, pad = 0.25f * f->fs;
    Rect region = {r.x0 - reach - pad, r.y0 - reach - pad, r.x1 + reach + pad, r.y1 + reach + pad};
    int keep_seg = o->n_seg, keep_box = o->n_box, keep_disc = o->n_disc;
    Obstacles later = {0};
    int rc = gather(dl, region, skip0, skip1, o);
    for (int j = 0; rc == 0 && j < n_more; j++)
        rc = gather(&more[j], region, -1, -1, &later);
    if (rc < 0) {
        free(later.seg), free(later.box), free(later.disc);
        return rc;
    }
    /* it stays inside the axes it starts in; a text set outside them (notes under a plot) may
     * go anywhere on the canvas */
    Vec2 c0 = {0.5f * (r.x0 + r.x1), 0.5f * (r.y0 + r.y1)};
    int in_axes = c0.x > p->axes.x0 && c0.x < p->axes.x1 && c0.y > p->axes.y0 && c0.y < p->axes.y1;
    Rect room = in_axes ? (Rect){p->axes.x0 + pad, p->axes.y0 + pad, p->axes.x1 - pad,
                                 p->axes.y1 - pad}
                        : (Rect){pad, pad, (float)f->width - pad, (float)f->height - pad};
    /* ranked by what the box covers of the still with a quarter em around it, then of the
     * frames, then whether it is clear by a whole em (so it does not sit flush against a
     * curve), then by the distance moved */
    int best = covered(o, grow(r, pad), INT_MAX), best_f = covered(&later, grow(r, pad), INT_MAX);
    int best_wide = covered(o, grow(r, 4 * pad), 0) > 0;
    float best_dx = 0, best_dy = 0, best_d2 = 0;
    int steps = (int)(LABEL_REACH / LABEL_STEP);
    /* a clear text stays put, unless it runs out of its room (over a plot's frame) */
    int out = r.x0 < room.x0 || r.y0 < room.y0 || r.x1 > room.x1 || r.y1 > room.y1;
    if (out)
        best = best_f = INT_MAX, best_wide = 1;
    int moving = best > 0 || best_f > 0;
    for (int iy = -steps; moving && iy <= steps; iy++)
        for (int ix = -steps; ix <= steps; ix++) {
            float dx = ix * step, dy = iy * step, d2 = dx * dx + dy * dy;
            Rect c = shifted(r, dx, dy);
            if (c.x0 < room.x0 || c.y0 < room.y0 || c.x1 > room.x1 || c.y1 > room.y1)
                continue;
            int hits = covered(o, grow(c, pad), best);
            if (hits > best)
                continue;
            int hf = covered(&later, grow(c, pad), hits < best ? INT_MAX : best_f);
            if (hits == best && hf > best_f)
                continue;
            int wide = covered(o, grow(c, 4 * pad), 0) > 0;
            if (hits < best || hf < best_f || wide < best_wide ||
                (wide == best_wide && d2 < best_d2))
                best = hits, best_f = hf, best_wide = wide, best_dx = dx, best_dy = dy,
                best_d2 = d2;
        }
    free(later.seg), free(later.box), free(later.disc);
    *shift = (Vec2){best_dx, best_dy};
    if (left_over)
        *left_over = best;
    /* the region's ink goes; the placed box stays */
    o->n_seg = keep_seg, o->n_box = keep_box, o->n_disc = keep_disc;
    return push_box(o, shifted(r, best_dx, best_dy));
}

Vec2 place_text_shift(const Figure *f, const PanelState *p, const char *text)
{
    for (int i = 0; i < f->n_text_shifts; i++)
        if (f->text_shift[i].panel == p->index && !strcmp(f->text_shift[i].text, text))
            return f->text_shift[i].shift;
    return (Vec2){0, 0};
}

/* Decorations' texts and scale bars (a frame text inside a panel's axes, drawn after its bar)
 * that cover ink: moved, bar and all. */
static int place_texts(Figure *f, const DrawList *dl, Obstacles *o)
{
    f->n_text_shifts = 0;
    for (int i = 0; i < dl->n_items && f->n_text_shifts < FIGURE_MAX_TEXT_SHIFTS; i++) {
        const DrawItem *it = &dl->items[i];
        if (it->kind != DRAW_TEXT || !it->glyph_count || it->clip >= 0 ||
            (it->role != ROLE_DECOR && it->role != ROLE_FRAME))
            continue;
        int panel = -1;
        for (int k = 0; k < f->n_panels && panel < 0; k++) {
            Rect a = f->panels[k].axes;
            if (it->center.x > a.x0 && it->center.x < a.x1 && it->center.y > a.y0 &&
                it->center.y < a.y1)
                panel = k;
        }
        const char *text = dl->text + it->text_off;
        if (panel < 0 || strlen(text) >= sizeof f->text_shift[0].text)
            continue;
        Rect r = it->box.bounds;
        int first = i;
        const DrawItem *bar = i > 0 ? &dl->items[i - 1] : NULL;
        if (it->role == ROLE_FRAME && bar && bar->role == ROLE_FRAME &&
            bar->kind == DRAW_POLYLINE && bar->clip < 0)
            r = united(r, boxes_of_points(dl, bar)), first = i - 1;
        const PanelState *p = &f->panels[panel];
        float pad = 0.25f * f->fs;
        /* what r covers where it is (its own items skipped), gathered into o for the test
         * and dropped again */
        int keep_seg = o->n_seg, keep_box = o->n_box, keep_disc = o->n_disc;
        Rect near = grow(r, pad);
        int rc = gather(dl, near, first, i, o);
        int hits = rc < 0 ? 0 : covered(o, near, 0);
        o->n_seg = keep_seg, o->n_box = keep_box, o->n_disc = keep_disc;
        if (rc < 0)
            return rc;
        if (hits == 0)
            continue;
        Vec2 shift;
        if ((rc = nudge(f, p, dl, NULL, 0, r, first, i, o, &shift, NULL)) < 0)
            return rc;
        f->text_shift[f->n_text_shifts].panel = panel;
        snprintf(f->text_shift[f->n_text_shifts].text, sizeof f->text_shift[0].text, "%s", text);
        f->text_shift[f->n_text_shifts++].shift = shift;
    }
    return 0;
}

/* Bodies' labels ([shape] label): each on the side of its body that covers the least, by a
 * quarter em around it, then clear by a whole em, then the first in order (right), inside
 * the canvas. A body moves, so between sides equally clear in the still, the one clearest
 * over earlier frames of the run (PLACE_TIMES - 1 of them from its start) wins: it keeps clear
 * of the mechanism all the way where it can. Placed before the free labels, which then keep
 * clear of them. dl is the still. */
#define PLACE_TIMES 11

/* Side k of shape run i's label: in frame j of dls (at times[j]) what it covers (hits[j]) and
 * whether something lies within an em (wide[j]). 0 when a frame puts it off the canvas. */
static int body_side_score(const Figure *f, const DrawList *dls, const double *times, int i, int k,
                           Obstacles *o, int *hits, int *wide)
{
    float pad = 0.25f * f->fs;
    for (int j = 0; j < PLACE_TIMES; j++) {
        Rect c;
        if (!shapes_label_box(f, i, k, times[j], &c))
            return 0;
        if (c.x0 < pad || c.y0 < pad || c.x1 > (float)f->width - pad ||
            c.y1 > (float)f->height - pad)
            return 0;
        int keep_seg = o->n_seg, keep_box = o->n_box, keep_disc = o->n_disc;
        int rc = gather(&dls[j], grow(c, 4 * pad), -1, -1, o);
        if (rc == 0)
            hits[j] = covered(o, grow(c, pad), INT_MAX), wide[j] = covered(o, grow(c, 4 * pad), 0);
        o->n_seg = keep_seg, o->n_box = keep_box, o->n_disc = keep_disc;
        if (rc < 0)
            return rc;
    }
    return 1;
}

static int place_body_labels(Figure *f, const DrawList *dls, const double *times, Obstacles *o)
{
    int rc = 0;
    for (int i = 0; rc == 0 && i < f->n_shape_runs; i++) {
        int n = shapes_label_places(f, i), best = -1, best_key[4] = {0};
        for (int k = 0; rc == 0 && k < n; k++) {
            int hits[PLACE_TIMES] = {0}, wide[PLACE_TIMES] = {0};
            rc = body_side_score(f, dls, times, i, k, o, hits, wide);
            if (rc <= 0)
                continue;
            rc = 0;
            /* ranked by: covering in the still, how far out (its ring of places: beside the
             * body reads best, a leader line is a cost), covering in earlier frames, near ink
             * in the still */
            int key[4] = {0, shapes_label_ring(f, i, k), 0, 0}, better = 0;
            if (shapes_label_shown(f, i, 1)) /* a label of animations only: the still aside */
                key[0] = hits[PLACE_TIMES - 1], key[3] = wide[PLACE_TIMES - 1] > 0;
            for (int j = 0; j < PLACE_TIMES - 1 && shapes_label_shown(f, i, 0); j++)
                key[2] += hits[j];
            for (int q = 0; q < 4 && best >= 0; q++)
                if (key[q] != best_key[q]) {
                    better = key[q] < best_key[q];
                    break;
                }
            if (best < 0 || better)
                best = k, memcpy(best_key, key, sizeof key);
        }
        if (best < 0)
            best = 0;
        if (rc < 0)
            break;
        if (n == 0)
            continue;
        /* text raised to the minimum size (a small canvas): a label with no clear place, in
         * the still or over the run, goes, as a free label does */
        if (best_key[0] + best_key[2] > 0 && f->s->font_size * f->tu < FIGURE_MIN_TEXT_PX / 0.85f) {
            figure_warn(f, "[shape.%s] label left out: no room for it at %dx%d with text of at "
                           "least %.0f px",
                        shapes_name(f, i), f->width, f->height, FIGURE_MIN_TEXT_PX);
            continue;
        }
        shapes_label_keep(f, i, best);
        Rect c;
        if (shapes_label_shown(f, i, 1) && shapes_label_box(f, i, best, f->s->t1, &c))
            rc = push_box(o, c);
    }
    /* where each goes over the run: the free labels keep clear of all of it */
    for (int i = 0; rc == 0 && i < f->n_shape_runs; i++)
        for (int j = 0; rc == 0 && shapes_label_places(f, i) > 0 && shapes_label_shown(f, i, 0) &&
                        j < PLACE_TIMES - 1;
             j++) {
            Rect c;
            if (shapes_label_box(f, i, -1, times[j], &c))
                rc = push_box(o, c);
        }
    return rc;
}

/* Level labels ([panel] level_labels): each level's value on one of its lines, at the place
 * (phase_contours_label_places: from each line's middle out) that covers no ink of the still
 * (runs, separatrix, marks, texts, the legend) and has the least within an em; a level with no
 * clear place goes unlabelled. The line is cut under the text when it is drawn. */
static int place_level_labels(Figure *f, const DrawList *dl, Obstacles *o)
{
    float pad = 0.25f * f->fs, size = phase_contours_label_size(f);
    for (int i = 0; i < f->n_panels; i++) {
        PanelState *p = &f->panels[i];
        p->n_level_labels = 0;
        if (!p->spec->level_labels || p->contours.n == 0)
            continue;
        int n_levels = 1;
        for (int k = 0; k < n_levels && p->n_level_labels < FIGURE_MAX_LEVEL_LABELS; k++) {
            Vec2 at[32];
            double level;
            int n = phase_contours_label_places(f, p, k, &n_levels, &level, at, 32);
            struct LevelLabel best;
            memset(&best, 0, sizeof best);
            int best_hits = INT_MAX, best_wide = INT_MAX;
            phase_contours_level_text(level, best.text, sizeof best.text);
            for (int c = 0; c < n; c++) {
                Rect box;
                if (!figure_text_box(f, best.text, at[c], size, ANCHOR_HCENTER | ANCHOR_VCENTER,
                                     &box))
                    continue;
                int keep_seg = o->n_seg, keep_box = o->n_box, keep_disc = o->n_disc;
                int rc = gather(dl, grow(box, 4 * pad), -1, -1, o);
                int hits = rc < 0 ? 0 : covered(o, grow(box, pad), INT_MAX);
                int wide = rc < 0 ? 0 : covered(o, grow(box, 4 * pad), INT_MAX);
                o->n_seg = keep_seg, o->n_box = keep_box, o->n_disc = keep_disc;
                if (rc < 0)
                    return rc;
                if (hits < best_hits || (hits == best_hits && wide < best_wide))
                    best_hits = hits, best_wide = wide, best.at = at[c], best.box = box;
            }
            if (best_hits != 0)
                continue;
            p->level_label[p->n_level_labels++] = best;
            int rc = push_box(o, best.box);
            if (rc < 0)
                return rc;
        }
    }
    return 0;
}

/* legend = curves: each of panel p's entries that names a curve is written beside it, in its
 * colour, where the text covers no ink of the still (runs, closed forms, marks, texts, the
 * labels placed before it) with a quarter of an em clear around it, and where no other named
 * curve comes nearer to it than 1.5 times its own (so that it reads as its own curve's). The
 * candidates are 48 points evenly spaced along the curve's length inside the axes, with the
 * text on 8 sides of each (right, above, below, left, the corners), 0.4 or 1.2 em off (and
 * clear of the dot that runs along the curve in an animation); the
 * choice weighs the ink within an em of the text, the distance from the curve's end (where
 * the eye arrives, and where a lecturer writes the name) and the farther offset. An entry
 * with no such place is set farther off, 2.5 to 9 em, with a leader line to its curve: the
 * line crosses no ink, leaves the curve at 30 degrees or more, and ends at a point of the
 * curve that no other curve comes within 1.2 em of (so that the name needs no 1.5-times
 * rule). Only an entry with no place of
 * either kind stays in the legend's box: a figure names its curves one way where it can,
 * not some by their side and one by a key. The texts chosen are added to dl, so that what
 * is placed after them keeps clear. */
#define CURVE_SPOTS 48
#define LEADER_GAP_EM 0.3f /* a leader stops this far short of its curve */
#define LEADER_MAX_CROSSINGS 0
#define CURVE_CANDIDATES (CURVE_SPOTS * 24 * LEGEND_MAX_CURVES)

typedef struct CurveSpot {
    double cost;
    int order; /* found order: ties go to the first */
    Vec2 at;
    int anchor;
    Rect box;
    Vec2 on; /* the curve's point it is set beside (a leader's end) */
} CurveSpot;

static int by_cost(const void *a, const void *b)
{
    const CurveSpot *x = a, *y = b;
    if (x->cost != y->cost)
        return (x->cost > y->cost) - (x->cost < y->cost);
    return (x->order > y->order) - (x->order < y->order);
}

/* Whether segment ab crosses segment cd. */
static int segments_cross(Vec2 a, Vec2 b, Vec2 c, Vec2 d)
{
    float d1 = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    float d2 = (b.x - a.x) * (d.y - a.y) - (b.y - a.y) * (d.x - a.x);
    float d3 = (d.x - c.x) * (a.y - c.y) - (d.y - c.y) * (a.x - c.x);
    float d4 = (d.x - c.x) * (b.y - c.y) - (d.y - c.y) * (b.x - c.x);
    return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0;
}

/* The leader line figure_leader draws from text box r to curve point on: its two ends, 0.3 em
 * off the curve and 0.2 em off the text. Returns 0 when it would be too short to draw. */
static int leader_ends(const Figure *f, Rect r, Vec2 on, Vec2 *a, Vec2 *b)
{
    Vec2 q = {fmaxf(r.x0, fminf(on.x, r.x1)), fmaxf(r.y0, fminf(on.y, r.y1))};
    float dx = q.x - on.x, dy = q.y - on.y, d = hypotf(dx, dy);
    float gap = LEADER_GAP_EM * f->fs, end = 0.2f * f->fs;
    if (d < gap + f->fs)
        return 0;
    *a = (Vec2){on.x + dx / d * gap, on.y + dy / d * gap};
    *b = (Vec2){q.x - dx / d * end, q.y - dy / d * end};
    return 1;
}

/* How many ink segments of o the leader from box r to point on crosses (a line and the band
 * under it count as two), or -1 when it would be too short or cross a text or a disc. */
static int leader_crossings(const Figure *f, const Obstacles *o, Rect r, Vec2 on)
{
    Vec2 a, b;
    if (!leader_ends(f, r, on, &a, &b))
        return -1;
    for (int i = 0; i < o->n_box; i++)
        if (boxes_segment_hits(a, b, o->box[i]))
            return -1;
    for (int i = 0; i < o->n_disc; i++)
        if (boxes_segment_hits(a, b, o->disc[i]->box.bounds))
            return -1;
    int n = 0;
    for (int i = 0; i < o->n_seg; i++)
        n += segments_cross(a, b, o->seg[2 * i], o->seg[2 * i + 1]);
    return n;
}

/* Whether a leader from point on of segment ab to box r would run within 30 degrees of the
 * segment's direction. */
static int along(Rect r, Vec2 on, Vec2 a, Vec2 b)
{
    Vec2 q = {fmaxf(r.x0, fminf(on.x, r.x1)), fmaxf(r.y0, fminf(on.y, r.y1))};
    float lx = q.x - on.x, ly = q.y - on.y, tx = b.x - a.x, ty = b.y - a.y;
    float l = hypotf(lx, ly), t = hypotf(tx, ty);
    return l > 0 && t > 0 && fabsf(lx * tx + ly * ty) > 0.866f * l * t;
}

/* The places beside curve se (data coordinates of panel p) for the text `label` that are
 * clear of the obstacles o, appended to out[*n..max): near it (0.4 or 1.2 em off), or, with
 * `leader`, 2.5 to 6 em off with a clear leader line back to it. */
static void curve_spots(const Figure *f, const PanelState *p, const Series *se, const char *label,
                        float mark, const Obstacles *o, int leader, CurveSpot *out, int *n, int max)
{
    /* right, above, below, left; then the corners: above right, above left, below right,
     * below left */
    static const int anchors[8] = {ANCHOR_LEFT | ANCHOR_VCENTER,   ANCHOR_HCENTER | ANCHOR_BOTTOM,
                                   ANCHOR_HCENTER | ANCHOR_TOP,    ANCHOR_RIGHT | ANCHOR_VCENTER,
                                   ANCHOR_LEFT | ANCHOR_BOTTOM,    ANCHOR_RIGHT | ANCHOR_BOTTOM,
                                   ANCHOR_LEFT | ANCHOR_TOP,       ANCHOR_RIGHT | ANCHOR_TOP};
    static const float dx[8] = {1, 0, 0, -1, 0.7f, -0.7f, 0.7f, -0.7f};
    static const float dy[8] = {0, -1, 1, 0, -0.7f, -0.7f, 0.7f, 0.7f};
    static const float near[2] = {0.4f, 1.2f};     /* em: beside the line, or a little off it */
    static const float far[3] = {2.5f, 5.0f, 9.0f}; /* em: off it, with a leader */
    const float *offs = leader ? far : near;
    int n_offs = leader ? 3 : 2;
    float size = 0.85f * f->fs, pad = 0.25f * f->fs;
    Rect inner = grow(p->axes, -0.3f * f->fs);
    double len = 0, walked = 0; /* the curve's length in px inside the axes; so far */
    for (int j = 1; j < se->n; j++) {
        Vec2 a = panel_map(p, se->x[j - 1], se->y[j - 1]), b = panel_map(p, se->x[j], se->y[j]);
        if (isfinite(a.x + a.y + b.x + b.y) && boxes_segment_hits(a, b, p->axes))
            len += hypotf(b.x - a.x, b.y - a.y);
    }
    int spot = 0;
    for (int j = 1; j < se->n && spot < CURVE_SPOTS && len > 0; j++) {
        Vec2 a = panel_map(p, se->x[j - 1], se->y[j - 1]), b = panel_map(p, se->x[j], se->y[j]);
        if (!isfinite(a.x + a.y + b.x + b.y) || !boxes_segment_hits(a, b, p->axes))
            continue;
        double seg = hypotf(b.x - a.x, b.y - a.y);
        /* the spots on this segment, at lengths (spot + 1/2) len / CURVE_SPOTS */
        while (spot < CURVE_SPOTS && (spot + 0.5) * len / CURVE_SPOTS <= walked + seg) {
            double u = seg > 0 ? ((spot + 0.5) * len / CURVE_SPOTS - walked) / seg : 0;
            Vec2 at = {a.x + (float)u * (b.x - a.x), a.y + (float)u * (b.y - a.y)};
            double from_end = 1 - (spot + 0.5) / CURVE_SPOTS;
            spot++;
            for (int k = 0; k < 8 * n_offs && *n < max; k++) {
                /* clear of the dot that runs along the curve in the frames, too */
                float off = fmaxf(offs[k / 8] * f->fs, mark + 0.35f * f->fs);
                Vec2 q = {at.x + dx[k % 8] * off, at.y + dy[k % 8] * off};
                Rect box;
                if (!figure_text_box(f, label, q, size, anchors[k % 8], &box) ||
                    box.x0 < inner.x0 || box.x1 > inner.x1 || box.y0 < inner.y0 ||
                    box.y1 > inner.y1 || covered(o, grow(box, pad), 0) > 0)
                    continue;
                /* a leader crosses no line (one that did read as pointing past it, at the
                 * curve beyond: the review), and leaves its curve at 30 degrees or more, so
                 * that it never reads as a curve itself */
                int crossings = leader ? leader_crossings(f, o, box, at) : 0;
                if (crossings < 0 || crossings > LEADER_MAX_CROSSINGS ||
                    (leader && along(box, at, a, b)))
                    continue;
                double cost = covered(o, grow(box, f->fs), INT_MAX) + 8 * from_end + 3 * (k / 8) +
                              6 * crossings;
                out[*n] = (CurveSpot){cost, *n, q, anchors[k % 8], box, at};
                (*n)++;
            }
        }
        walked += seg;
    }
}

/* Distance from point q to box r, px (0 inside). */
static float point_box(Vec2 q, Rect r)
{
    return hypotf(fmaxf(0, fmaxf(r.x0 - q.x, q.x - r.x1)), fmaxf(0, fmaxf(r.y0 - q.y, q.y - r.y1)));
}

/* Distance from point q to segment ab, px; the segment's nearest point into *at. */
static float point_segment(Vec2 q, Vec2 a, Vec2 b, Vec2 *at)
{
    float dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
    float u = l2 > 0 ? ((q.x - a.x) * dx + (q.y - a.y) * dy) / l2 : 0;
    u = fmaxf(0, fminf(1, u));
    *at = (Vec2){a.x + u * dx, a.y + u * dy};
    return hypotf(q.x - at->x, q.y - at->y);
}

/* How near curve se (panel p's data coordinates) comes to box r, px, along its segments (a
 * sweep's curve has a vertex per run, far apart); its point nearest to r into *at. */
static float curve_distance(const PanelState *p, const Series *se, Rect r, Vec2 *at)
{
    float d = INFINITY;
    Vec2 corner[4] = {{r.x0, r.y0}, {r.x1, r.y0}, {r.x0, r.y1}, {r.x1, r.y1}}, c;
    Vec2 prev = {NAN, NAN};
    for (int j = 0; j < se->n; j++) {
        Vec2 q = panel_map(p, se->x[j], se->y[j]);
        if (!isfinite(q.x + q.y)) {
            prev = q;
            continue;
        }
        if (point_box(q, r) < d)
            d = point_box(q, r), *at = q;
        if (isfinite(prev.x + prev.y)) {
            if (boxes_segment_hits(prev, q, r)) {
                Vec2 mid = {0.5f * (r.x0 + r.x1), 0.5f * (r.y0 + r.y1)};
                point_segment(mid, prev, q, at);
                return 0;
            }
            for (int k = 0; k < 4; k++)
                if (point_segment(corner[k], prev, q, &c) < d)
                    d = point_segment(corner[k], prev, q, &c), *at = c;
        }
        prev = q;
    }
    return d;
}

/* Whether curve se (panel p's data coordinates) has a point in box r; the first such into *at. */
static int curve_within(const PanelState *p, const Series *se, Rect r, Vec2 *at)
{
    /* r in data coordinates, so that most points are rejected before they are mapped */
    double xa = p->xlo + (r.x0 - p->axes.x0) / (p->axes.x1 - p->axes.x0) * (p->xhi - p->xlo);
    double xb = p->xlo + (r.x1 - p->axes.x0) / (p->axes.x1 - p->axes.x0) * (p->xhi - p->xlo);
    double ya = p->yhi - (r.y1 - p->axes.y0) / (p->axes.y1 - p->axes.y0) * (p->yhi - p->ylo);
    double yb = p->yhi - (r.y0 - p->axes.y0) / (p->axes.y1 - p->axes.y0) * (p->yhi - p->ylo);
    double x0 = fmin(xa, xb), x1 = fmax(xa, xb), y0 = fmin(ya, yb), y1 = fmax(ya, yb);
    for (int j = 0; j < se->n; j++)
        if (se->x[j] >= x0 && se->x[j] <= x1 && se->y[j] >= y0 && se->y[j] <= y1) {
            *at = panel_map(p, se->x[j], se->y[j]);
            return 1;
        }
    return 0;
}

/* Whether curve `other` (closed: a closed form's) leaves a name at box r, `own` px from its own
 * curves c->curve, reading as their name: it is no nearer than 1.5 times that; or, where
 * `shared` allows, it is nearer only where it runs on them (within 2 px) and is of the other
 * kind (a closed form on a run, or a run on a closed form), which the name's colour tells. */
static int clear_of(const PanelState *p, const LegendCurve *c, const Series *other, int closed,
                    Rect r, float own, int shared)
{
    Vec2 at;
    for (int j = 0; j < c->n_curves; j++)
        if (c->curve[j].x == other->x)
            return 1; /* its own */
    if (other->n < 2 || !curve_within(p, other, grow(r, 1.5f * own), &at))
        return 1;
    if (!shared || closed == c->closed)
        return 0;
    Rect pt = {at.x, at.y, at.x, at.y};
    float on = INFINITY;
    for (int q = 0; q < c->n_curves; q++)
        on = fminf(on, curve_distance(p, &c->curve[q], pt, &at));
    return on <= 2;
}

/* Whether a name at box r reads as entry c[i]'s: clear of every other curve the panel draws,
 * named or not (the runs, the closed forms, the sweeps' curves, the branches), as clear_of
 * says. Runs that coincide (where every case starts alike) leave a name there ambiguous. */
static int reads_as_own(const Figure *f, const PanelState *p, const LegendCurve *c, int n, int i,
                        Rect r, int shared)
{
    float own = INFINITY;
    Vec2 at;
    for (int j = 0; j < c[i].n_curves; j++)
        own = fminf(own, curve_distance(p, &c[i].curve[j], r, &at));
    for (int k = 0; k < n; k++) /* the named: sweeps' curves and branches among them */
        for (int j = 0; k != i && j < c[k].n_curves; j++)
            if (!clear_of(p, &c[i], &c[k].curve[j], c[k].closed, r, own, shared))
                return 0;
    for (int m = 0; m < f->s->n_members; m++) /* and the unnamed */
        if (p->spec->trace && !clear_of(p, &c[i], &p->series[m], 0, r, own, shared))
            return 0;
    for (int k = 0; k < f->s->n_overlays; k++)
        if (!clear_of(p, &c[i], &p->overlay[k], 1, r, own, shared))
            return 0;
    return 1;
}

/* Whether point `on` (px) of entry c[i]'s curve has no other curve the panel draws within
 * 1.2 em, but for one of the other kind that runs on it (clear_of): a leader ending there
 * points at that curve alone, not at a place where curves meet. */
static int target_alone(const Figure *f, const PanelState *p, const LegendCurve *c, int n, int i,
                        Vec2 on)
{
    float r = 1.2f * f->fs;
    Rect near = {on.x - r, on.y - r, on.x + r, on.y + r};
    for (int k = 0; k < n; k++)
        for (int j = 0; k != i && j < c[k].n_curves; j++)
            if (!clear_of(p, &c[i], &c[k].curve[j], c[k].closed, near, 0, 1))
                return 0;
    for (int m = 0; m < f->s->n_members; m++)
        if (p->spec->trace && !clear_of(p, &c[i], &p->series[m], 0, near, 0, 1))
            return 0;
    for (int k = 0; k < f->s->n_overlays; k++)
        if (!clear_of(p, &c[i], &p->overlay[k], 1, near, 0, 1))
            return 0;
    return 1;
}

/* Entries c[order[0..n)] named where they read as their curve's (place_curve_labels), each
 * added to o as it is placed; *missed counts those with no place. */
static int name_curves(Figure *f, PanelState *p, const LegendCurve *c, int n, const int *order,
                       float mark, Obstacles *o, CurveSpot *spots, int *missed)
{
    *missed = 0;
    for (int oi = 0; oi < n; oi++) {
        int i = order[oi], n_spots = 0, chosen = -1, leader = 0;
        for (int j = 0; j < c[i].n_curves; j++)
            curve_spots(f, p, &c[i].curve[j], c[i].label, mark, o, 0, spots, &n_spots,
                        CURVE_CANDIDATES);
        qsort(spots, (size_t)n_spots, sizeof *spots, by_cost);
        /* the cheapest place with no other curve near; else one where only a curve that runs
         * on this one is */
        for (int shared = 0; shared < 2 && chosen < 0; shared++)
            for (int k = 0; k < n_spots && chosen < 0; k++)
                if (reads_as_own(f, p, c, n, i, spots[k].box, shared))
                    chosen = k;
        if (chosen < 0) { /* else off the curve, with a leader to a point only it passes */
            n_spots = 0, leader = 1;
            for (int j = 0; j < c[i].n_curves; j++)
                curve_spots(f, p, &c[i].curve[j], c[i].label, mark, o, 1, spots, &n_spots,
                            CURVE_CANDIDATES);
            qsort(spots, (size_t)n_spots, sizeof *spots, by_cost);
            for (int k = 0; k < n_spots && chosen < 0; k++)
                if (target_alone(f, p, c, n, i, spots[k].on))
                    chosen = k;
        }
        if (chosen < 0) {
            (*missed)++;
            continue;
        }
        const CurveSpot *best = &spots[chosen];
        p->curve_label[p->n_curve_labels++] =
            (struct CurveLabel){c[i].label, best->at, best->anchor, c[i].color, best->box,
                                leader, best->on, c[i].entry, -1};
        p->curve_mask |= 1u << c[i].entry;
        int rc = push_box(o, best->box);
        Vec2 a, b;
        if (rc == 0 && leader && leader_ends(f, best->box, best->on, &a, &b))
            rc = push_seg(o, a, b);
        if (rc < 0)
            return rc;
    }
    return 0;
}

static int place_curve_labels(Figure *f, PanelState *p, DrawList *dl, const DrawList *frames,
                              int n_frames)
{
    LegendCurve c[FIGURE_MAX_CURVE_LABELS];
    int n = legend_curves(f, p, c, FIGURE_MAX_CURVE_LABELS), rc = 0;
    Obstacles o = {0};
    CurveSpot *spots = n > 0 ? malloc(CURVE_CANDIDATES * sizeof *spots) : NULL;
    p->curve_mask = 0, p->n_curve_labels = 0;
    if (n > 0)
        rc = spots ? gather(dl, p->axes, -1, -1, &o) : -ENOMEM;
    /* and what the frames draw where the still has nothing: moving bodies, a run's dot */
    for (int j = 0; rc == 0 && n > 0 && j < n_frames; j++)
        rc = gather(&frames[j], p->axes, -1, -1, &o);
    /* the scene's own labels stay where they are: the names keep clear of them */
    for (int i = 0; rc == 0 && i < dl->n_items; i++) {
        const DrawItem *it = &dl->items[i];
        if (it->kind == DRAW_TEXT && it->role == ROLE_LABEL && it->glyph_count &&
            meets(it->box.bounds, p->axes))
            rc = push_box(&o, it->box.bounds);
    }
    /* a dot that runs along one curve in the frames passes every curve it meets */
    float mark = 0;
    for (int i = 0; i < n; i++)
        mark = fmaxf(mark, c[i].mark);
    /* in order; when some entry finds no place, once more with those first (an entry before
     * them may have taken the only place they had); when one still finds none, all go in the
     * box, so that a panel names its curves one way */
    int order[FIGURE_MAX_CURVE_LABELS], n_seg = o.n_seg, n_box = o.n_box, missed = 0;
    p->n_curve_missed = 0;
    for (int i = 0; i < n; i++)
        order[i] = i;
    for (int attempt = 0; rc == 0 && n > 0 && attempt < 2; attempt++) {
        o.n_seg = n_seg, o.n_box = n_box, p->curve_mask = 0, p->n_curve_labels = 0;
        rc = name_curves(f, p, c, n, order, mark, &o, spots, &missed);
        if (rc < 0 || missed == 0)
            break;
        int k = 0;
        for (int i = 0; i < n; i++)
            if (!(p->curve_mask >> c[i].entry & 1))
                order[k++] = i;
        for (int i = 0; i < n; i++)
            if (p->curve_mask >> c[i].entry & 1)
                order[k++] = i;
    }
    p->n_curve_missed = missed;
    /* in the still being placed each is a label (which a legend box shuns, unless it takes it
     * in: names_taken); added once all are placed, since o points into dl's items */
    DrawRole was = dl->role;
    drawlist_set_role(dl, ROLE_LABEL);
    for (int k = 0; rc == 0 && k < p->n_curve_labels; k++) {
        struct CurveLabel *cl = &p->curve_label[k];
        cl->item = dl->n_items;
        drawlist_text(dl, f->font, cl->text, cl->at, 0.85f * f->fs, cl->anchor, FONT_REGULAR, 0,
                      cl->color, -1);
        if (cl->leader)
            figure_leader(f, dl, cl->item, cl->target, LEADER_GAP_EM * f->fs);
    }
    drawlist_set_role(dl, was);
    free(spots);
    free(o.seg);
    free(o.box);
    free(o.disc);
    return rc;
}

static int place_labels(Figure *f, const DrawList *dl)
{
    Rect box[SCENE_MAX_LABELS];
    int has[SCENE_MAX_LABELS] = {0};
    memset(f->label_shift, 0, sizeof f->label_shift);
    memset(f->label_dropped, 0, sizeof f->label_dropped);
    for (int i = 0; i < f->s->n_labels; i++)
        has[i] = place_label_box(f, &f->panels[f->s->labels[i].panel], i, &box[i]);
    Obstacles o = {0};
    int rc = 0;
    /* frames of the animation besides the still (evenly spaced from its start), whose trails and
     * moving bodies the labels also keep clear of: they are placed once for the whole clip */
    double times[PLACE_TIMES];
    for (int j = 0; j < PLACE_TIMES; j++)
        times[j] = f->s->t0 + (f->s->t1 - f->s->t0) * j / (PLACE_TIMES - 1);
    DrawList frames[PLACE_TIMES];
    /* only a world panel has things that go where the still has none (bodies, trails); a
     * plot's frames are parts of its still */
    int moves = 0;
    for (int i = 0; i < f->n_panels; i++)
        moves |= f->panels[i].spec->kind == PANEL_WORLD;
    for (int j = 0; j < PLACE_TIMES - 1; j++) {
        drawlist_init(&frames[j], f->width, f->height, f->s->background);
        if (rc == 0 && moves)
            rc = figure_frame(f, times[j], 0, &frames[j]);
    }
    frames[PLACE_TIMES - 1] = *dl;
    /* the legends of 'best', placed but not yet in the still */
    for (int i = 0; rc == 0 && i < f->n_panels; i++)
        if (f->panels[i].has_legend && f->panels[i].spec->legend >= LEGEND_BEST)
            rc = push_box(&o, f->panels[i].legend);
    /* and the entries beside their curves, which cannot move now (their box was made without
     * them): a label that moves onto one pays for ten boxes, so it sooner stays on a line */
    for (int i = 0; rc == 0 && i < f->n_panels; i++)
        for (int k = 0; rc == 0 && k < f->panels[i].n_curve_labels; k++)
            for (int w = 0; rc == 0 && w < 10; w++)
                rc = push_box(&o, f->panels[i].curve_label[k].box);
    if (rc == 0)
        rc = place_body_labels(f, frames, times, &o);
    if (rc == 0)
        rc = place_level_labels(f, dl, &o);
    for (int i = 0; rc == 0 && i < f->s->n_labels;) {
        if (!has[i]) {
            i++;
            continue;
        }
        int n = label_block(f, i, box, has);
        Rect r = box[i];
        for (int k = i + 1; k < i + n; k++)
            r = united(r, box[k]);
        Vec2 shift;
        int left_over = 0;
        rc = nudge(f, &f->panels[f->s->labels[i].panel], dl, frames, PLACE_TIMES - 1, r, -1, -1, &o,
                   &shift, &left_over);
        for (int k = i; k < i + n; k++) {
            f->label_shift[k] = shift;
            /* a label that text raised to the minimum size made too big for any clear place */
            const SceneLabel *lb = &f->s->labels[k];
            if (rc == 0 && left_over > 0 && lb->size * f->tu < FIGURE_MIN_TEXT_PX) {
                f->label_dropped[k] = 1;
                figure_warn(f, "[label.%s] left out: no room for it at %dx%d with text of at "
                               "least %.0f px",
                            lb->name, f->width, f->height, FIGURE_MIN_TEXT_PX);
            }
        }
        i += n;
    }
    if (rc == 0)
        rc = place_texts(f, dl, &o);
    for (int j = 0; j < PLACE_TIMES - 1; j++)
        drawlist_free(&frames[j]);
    free(o.seg);
    free(o.box);
    free(o.disc);
    return rc;
}

/* The names beside curves that panel p's legend box (just placed) covers, given back to the box:
 * how many. */
static int drop_covered_names(const Figure *f, PanelState *p)
{
    int kept = 0, n = p->n_curve_labels;
    for (int k = 0; k < n; k++) {
        const struct CurveLabel *c = &p->curve_label[k];
        if (meets(grow(p->legend, 0.25f * f->fs), c->box))
            p->curve_mask &= ~(1u << c->entry);
        else
            p->curve_label[kept++] = *c;
    }
    p->n_curve_labels = kept;
    return n - kept;
}

/* The names beside curves of panel p given a role in still dl: ROLE_LABEL, which a legend box
 * shuns, or ROLE_LEGEND, which it may sit on. */
static void names_role(PanelState *p, DrawList *dl, DrawRole role)
{
    for (int k = 0; k < p->n_curve_labels; k++)
        if (p->curve_label[k].item >= 0 && p->curve_label[k].item < dl->n_items)
            dl->items[p->curve_label[k].item].role = role;
}

/* Panel p's legend box was placed (p->legend, with *near ink near it) shunning the names
 * beside its curves. Where it still covers ink, it is placed again as if they were not there,
 * taking in each it then covers (and again, grown, until it covers none): kept if it then
 * covers nothing, else undone. A box that still sits on names takes them in. */
/* Panel p's box holds names of curves that found no place beside them while others did: all
 * go in the box instead, when the box with all of them has a place that covers nothing, or,
 * with `roomy`, when the panel is to get headroom above its data for
 * the box (place_legends' first pass): a panel names its curves one way, and a key beside
 * names reads as a fault. */
static void names_to_box(const Figure *f, PanelState *p, DrawList *dl, const Rect *boxes,
                         int roomy, double *near, float *w, float *h)
{
    if (p->n_curve_missed == 0 || p->n_curve_labels == 0)
        return;
    unsigned mask = p->curve_mask;
    Rect box = p->legend;
    double was = *near;
    names_role(p, dl, ROLE_LEGEND); /* the names are not ink the box must shun */
    p->curve_mask = 0;
    legend_size_of(f, p, w, h);
    p->legend = best_place(f, p, dl, boxes, near);
    roomy = roomy && *h + 1.5f * f->fs < 0.5f * (p->axes.y1 - p->axes.y0); /* as place_legends */
    if (*near > 0 && !roomy) { /* no clear place: as it was */
        names_role(p, dl, ROLE_LABEL);
        p->curve_mask = mask, p->legend = box, *near = was;
        legend_size_of(f, p, w, h);
        return;
    }
    for (int k = 0; k < p->n_curve_labels; k++) { /* the names go, from the still too */
        DrawItem *it = &dl->items[p->curve_label[k].item];
        it->role = ROLE_GRID, it->glyph_count = 0;
    }
    p->n_curve_labels = 0;
}

static void names_taken(const Figure *f, PanelState *p, DrawList *dl, const Rect *boxes,
                        double *near, float *w, float *h)
{
    if (*near > 0 && p->n_curve_labels > 0) {
        struct CurveLabel kept[FIGURE_MAX_CURVE_LABELS];
        int n_kept = p->n_curve_labels;
        unsigned mask = p->curve_mask;
        Rect box = p->legend;
        double was = *near;
        memcpy(kept, p->curve_label, sizeof kept);
        names_role(p, dl, ROLE_LEGEND);
        p->legend = best_place(f, p, dl, boxes, near);
        for (int k = 0; k < FIGURE_MAX_CURVE_LABELS && drop_covered_names(f, p) > 0; k++) {
            legend_size_of(f, p, w, h);
            p->legend = best_place(f, p, dl, boxes, near);
        }
        p->n_curve_labels = n_kept; /* the roles back, on every name */
        memcpy(p->curve_label, kept, sizeof kept);
        names_role(p, dl, ROLE_LABEL);
        if (*near > 0) { /* no clear place even so: as it was */
            p->curve_mask = mask, p->legend = box, *near = was;
            legend_size_of(f, p, w, h);
        } else { /* clear: the names it took in go, from the still too */
            int j = 0;
            for (int k = 0; k < n_kept; k++)
                if (p->curve_mask >> kept[k].entry & 1) {
                    p->curve_label[j++] = kept[k];
                } else {
                    DrawItem *it = &dl->items[kept[k].item];
                    it->role = ROLE_GRID, it->glyph_count = 0; /* ink of nothing */
                }
            p->n_curve_labels = j;
        }
    }
    for (int k = 0; k < FIGURE_MAX_CURVE_LABELS && drop_covered_names(f, p) > 0; k++) {
        legend_size_of(f, p, w, h);
        p->legend = best_place(f, p, dl, boxes, near);
    }
}

/* Whether panel p's y limits are the data's (so a legend may widen them). */
static int auto_y(const PanelState *p)
{
    return !p->spec->has_ylim && !p->spec->has_ywrap;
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
        p->n_curve_labels = 0, p->curve_mask = 0;
        if (pos == LEGEND_NONE || w <= 0)
            continue;
        if (pos == LEGEND_BEST || pos == LEGEND_CURVES) {
            any_best = 1;
            continue;
        }
        p->legend = legend_fixed_box(f, p);
        p->has_legend = 1;
    }
    int body_labels = 0;
    for (int i = 0; i < f->n_shape_runs; i++)
        body_labels += shapes_label_places(f, i) > 0;
    for (int i = 0; i < f->n_panels; i++)
        body_labels += f->panels[i].spec->level_labels;
    if (!any_best && f->s->n_labels == 0 && body_labels == 0)
        return 0;
    /* The still without the legends still to place, labels and fixed legends included. When a
     * 'best' legend finds no clear place in a panel whose y limits are automatic, the panel is
     * laid out again with headroom above the data for the legend's height; in a plot whose
     * limits are fixed, with its frame narrowed by the legend's width, the legend beside it.
     * The still is drawn again: one more pass. */
    DrawList dl;
    drawlist_init(&dl, f->width, f->height, f->s->background);
    int rc = 0;
    double full_headroom[SCENE_MAX_PANELS] = {0};
    for (int pass = 0; pass < 4; pass++) {
        for (int i = 0; i < f->n_panels; i++) /* laid out afresh: placed afresh */
            if (f->panels[i].spec->legend == LEGEND_CURVES)
                f->panels[i].n_curve_labels = 0, f->panels[i].curve_mask = 0,
                f->panels[i].has_legend = 0;
        drawlist_clear(&dl);
        rc = figure_frame(f, f->s->t1, 1, &dl);
        /* frames of the animation (as place_labels takes them), for the names beside curves */
        int curves = 0, n_frames = 0;
        for (int i = 0; i < f->n_panels; i++)
            curves |= f->panels[i].spec->legend == LEGEND_CURVES;
        DrawList frames[PLACE_TIMES - 1];
        for (int j = 0; rc == 0 && curves && j < PLACE_TIMES - 1; j++) {
            drawlist_init(&frames[j], f->width, f->height, f->s->background);
            n_frames++;
            rc = figure_frame(f, f->s->t0 + (f->s->t1 - f->s->t0) * j / (PLACE_TIMES - 1), 0,
                              &frames[j]);
        }
        for (int i = 0; rc == 0 && i < f->n_panels; i++)
            if (f->panels[i].spec->legend == LEGEND_CURVES)
                rc = place_curve_labels(f, &f->panels[i], &dl, frames, n_frames);
        for (int j = 0; j < n_frames; j++)
            drawlist_free(&frames[j]);
        /* each item's bounding box, once per still (NULL when out of memory: slower, same) */
        Rect *boxes = rc == 0 ? malloc((size_t)(dl.n_items ? dl.n_items : 1) * sizeof *boxes) : NULL;
        for (int i = 0; boxes && i < dl.n_items; i++)
            if (dl.items[i].kind == DRAW_POLYLINE || dl.items[i].kind == DRAW_ARROW)
                boxes[i] = boxes_of_points(&dl, &dl.items[i]);
        int again = 0;
        for (int i = 0; rc == 0 && i < f->n_panels; i++) {
            PanelState *p = &f->panels[i];
            float w, h;
            legend_size_of(f, p, &w, &h);
            if ((p->spec->legend != LEGEND_BEST && p->spec->legend != LEGEND_CURVES) || w <= 0)
                continue;
            double near;
            if (p->legend_room > 0) { /* beside the frame, at its top */
                float x0 = p->axes.x1 + 0.6f * f->fs;
                p->legend = (Rect){x0, p->axes.y0, x0 + w, p->axes.y0 + h};
                p->has_legend = 1;
                continue;
            }
            p->legend = best_place(f, p, &dl, boxes, &near);
            if (p->spec->legend == LEGEND_CURVES) {
                names_taken(f, p, &dl, boxes, &near, &w, &h);
                names_to_box(f, p, &dl, boxes, pass == 0 && auto_y(p), &near, &w, &h);
            }
            p->has_legend = 1;
            float axes_h = p->axes.y1 - p->axes.y0, need = h + 1.5f * f->fs;
            float box_w = p->box.x1 - p->box.x0;
            if (pass == 0 && near > 0 && auto_y(p) && need < 0.5f * axes_h) {
                p->headroom = need / (axes_h - need);
                p->has_legend = 0;
                figure_panel_layout(f, p);
                again = 1;
            } else if (pass == 0 && p->spec->kind == PANEL_PLOT && w + 0.6f * f->fs < 0.3f * box_w &&
                       h < axes_h && score(&dl, boxes, p->legend, f->fs) > 0) {
                /* fixed limits, or no headroom to be had, and the best place still covers
                 * data: the frame narrows and the legend goes beside it, as matplotlib's
                 * bbox_to_anchor does by hand */
                p->legend_room = w + 0.6f * f->fs;
                p->has_legend = 0;
                figure_panel_layout(f, p);
                again = 1;
            } else if (near > 0 && f->s->font_size * f->tu < FIGURE_MIN_TEXT_PX / 0.85f) {
                /* text raised to the minimum size: a legend with no clear place goes */
                p->has_legend = 0;
                figure_warn(f, "[panel.%s] legend left out: no room for it at %dx%d with text of "
                               "at least %.0f px",
                            p->spec->name, f->width, f->height, FIGURE_MIN_TEXT_PX);
            }
        }
        /* a box that a later panel's box took an entry from (keyed once, there) shrinks to
         * what it lists */
        for (int i = 0; rc == 0 && i < f->n_panels; i++) {
            PanelState *p = &f->panels[i];
            float w, h;
            if (!p->has_legend || p->spec->legend < LEGEND_BEST || p->legend_room > 0)
                continue;
            legend_size_of(f, p, &w, &h);
            if (w <= 0)
                p->has_legend = 0;
            p->legend.x1 = fminf(p->legend.x1, p->legend.x0 + w);
            p->legend.y1 = fminf(p->legend.y1, p->legend.y0 + h);
        }
        /* A panel given headroom for a box that its curves' names then emptied: laid out
         * again with only the room a name needs above the data, one more pass; and if a
         * name then finds no place, with the whole headroom back, a last pass. */
        for (int i = 0; rc == 0 && (pass == 1 || pass == 2) && i < f->n_panels; i++) {
            PanelState *p = &f->panels[i];
            float w, h, axes_h = p->axes.y1 - p->axes.y0, name = 1.6f * f->fs;
            legend_size_of(f, p, &w, &h);
            if (p->spec->legend != LEGEND_CURVES || p->headroom <= 0)
                continue;
            if (pass == 1 && w <= 0 && name < 0.5f * axes_h) {
                full_headroom[i] = p->headroom;
                p->headroom = fmin(p->headroom, name / (axes_h - name));
            } else if (pass == 2 && w > 0 && full_headroom[i] > p->headroom) {
                p->headroom = full_headroom[i];
            } else {
                continue;
            }
            figure_panel_layout(f, p);
            again = 1;
        }
        free(boxes);
        if (rc || !again)
            break;
        figure_share_panels(f);
    }
    if (rc == 0)
        rc = place_labels(f, &dl);
    drawlist_free(&dl);
    return rc;
}
