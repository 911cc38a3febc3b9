/* lint.c - the layout lint of lint.h: geometric checks over the draw list's items, grouped by
 * what they find. Thresholds are in em (the text's own size) or px, and say where they come
 * from beside them. */
#include "visual/lint.h"

#include "visual/boxes.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- the findings list ---- */

typedef struct Out {
    LintFinding *v;
    int n, cap, oom;
} Out;

static void add(Out *o, int panel, DrawRole role, Vec2 at, const char *fmt, ...)
{
    if (o->oom)
        return;
    if (o->n == o->cap) {
        int cap = o->cap ? 2 * o->cap : 16;
        LintFinding *v = realloc(o->v, (size_t)cap * sizeof *v);
        if (!v) {
            o->oom = 1;
            return;
        }
        o->v = v, o->cap = cap;
    }
    LintFinding *f = &o->v[o->n++];
    f->panel = panel, f->role = role, f->x = at.x, f->y = at.y, f->frame = 0;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(f->what, sizeof f->what, fmt, ap);
    va_end(ap);
}

/* ---- geometry ---- */

static float area(Rect r)
{
    return fmaxf(0, r.x1 - r.x0) * fmaxf(0, r.y1 - r.y0);
}

static Rect shrink(Rect r, float d)
{
    return (Rect){r.x0 + d, r.y0 + d, r.x1 - d, r.y1 - d};
}

static int inside(Rect r, Vec2 p)
{
    return p.x >= r.x0 && p.x <= r.x1 && p.y >= r.y0 && p.y <= r.y1;
}

/* Distance from p to segment ab. */
static float segment_distance(Vec2 p, Vec2 a, Vec2 b)
{
    float dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
    float t = l2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / l2 : 0;
    t = fmaxf(0, fminf(1, t));
    return hypotf(p.x - a.x - t * dx, p.y - a.y - t * dy);
}

/* The box an item covers (its ink, roughly: stroke width added). */
static Rect item_box(const DrawList *dl, const DrawItem *it)
{
    if (it->kind == DRAW_TEXT)
        return it->box.bounds;
    if (it->kind == DRAW_DISC) {
        float r = it->radius + 0.5f * it->width;
        return (Rect){it->center.x - r, it->center.y - r, it->center.x + r, it->center.y + r};
    }
    Rect b = boxes_of_points(dl, it);
    float h = 0.5f * it->width;
    return (Rect){b.x0 - h, b.y0 - h, b.x1 + h, b.y1 + h};
}

/* The panel an item belongs to: its clip, else the clip whose rectangle holds its centre. */
static int panel_of(const DrawList *dl, const DrawItem *it)
{
    if (it->clip >= 0)
        return it->clip;
    Rect b = item_box(dl, it);
    Vec2 c = {0.5f * (b.x0 + b.x1), 0.5f * (b.y0 + b.y1)};
    for (int k = 0; k < dl->n_clips; k++)
        if (inside(dl->clips[k], c))
            return k;
    return -1;
}

static const char *text_of(const DrawList *dl, const DrawItem *it)
{
    return dl->text + it->text_off;
}

static int is_ink(const DrawItem *it)
{
    return it->role == ROLE_DATA || it->role == ROLE_OVERLAY || it->role == ROLE_MARK ||
           it->role == ROLE_SHAPE;
}

/* Ink segments of dl (data, overlays, marks, the mechanism) that cross r; discs count 3. */
static int ink_hits(const DrawList *dl, Rect r)
{
    int n = 0;
    for (int i = 0; i < dl->n_items; i++) {
        const DrawItem *it = &dl->items[i];
        if (!is_ink(it))
            continue;
        if (it->kind == DRAW_POLYLINE || it->kind == DRAW_ARROW) {
            for (int k = 0; k + 1 < it->count; k++)
                n += boxes_segment_hits(dl->pts[it->first + k], dl->pts[it->first + k + 1], r);
        } else if (it->kind == DRAW_DISC && boxes_disc_hits(it, r)) {
            n += 3;
        }
    }
    return n;
}

/* ---- the checks ---- */

/* Texts that overlap other texts by more than a tenth of the smaller one. */
static void check_text_overlaps(const DrawList *dl, Out *o)
{
    for (int i = 0; i < dl->n_items; i++) {
        const DrawItem *a = &dl->items[i];
        if (a->kind != DRAW_TEXT || !a->glyph_count)
            continue;
        for (int j = i + 1; j < dl->n_items; j++) {
            const DrawItem *b = &dl->items[j];
            if (b->kind != DRAW_TEXT || !b->glyph_count)
                continue;
            float ov = boxes_overlap(a->box.bounds, b->box.bounds);
            if (ov > 0.1f * fminf(area(a->box.bounds), area(b->box.bounds)))
                add(o, panel_of(dl, b), b->role, b->center, "%s '%s' overlaps %s '%s'",
                    drawlist_role_name(b->role), text_of(dl, b), drawlist_role_name(a->role),
                    text_of(dl, a));
        }
    }
}

/* Labels, decorations' texts, the scale bar's and legends over the data. A text's box is
 * shrunk by an eighth of its size first: a curve grazing the edge of the ink box is not over
 * the text. Legends count every crossing segment. */
static void check_over_ink(const DrawList *dl, Out *o)
{
    for (int i = 0; i < dl->n_items; i++) {
        const DrawItem *it = &dl->items[i];
        int legend_box = it->role == ROLE_LEGEND && it->kind == DRAW_POLYGON;
        int text = it->kind == DRAW_TEXT && it->glyph_count &&
                   (it->role == ROLE_LABEL || it->role == ROLE_DECOR ||
                    (it->role == ROLE_FRAME && panel_of(dl, it) >= 0 && it->clip < 0 &&
                     inside(dl->clips[panel_of(dl, it)], it->center)));
        if (!legend_box && !text)
            continue;
        Rect r = legend_box ? boxes_of_points(dl, it) : shrink(it->box.bounds, 0.125f * it->size);
        int hits = ink_hits(dl, r);
        Vec2 at = legend_box ? (Vec2){0.5f * (r.x0 + r.x1), 0.5f * (r.y0 + r.y1)} : it->center;
        if (hits > 0)
            add(o, panel_of(dl, it), it->role, at, "%s%s%s%s covers the data (%d segments)",
                legend_box ? "the legend" : drawlist_role_name(it->role), text ? " '" : "",
                text ? text_of(dl, it) : "", text ? "'" : "", hits);
    }
}

/* Whether a frame is drawn round area k (a plot's axes: a polyline of the frame's role whose
 * box is k's, to a pixel and a half); a world panel's area has none. */
static int framed(const DrawList *dl, Rect k)
{
    for (int i = 0; i < dl->n_items; i++) {
        const DrawItem *it = &dl->items[i];
        if (it->role != ROLE_FRAME || it->kind != DRAW_POLYLINE || it->count < 4)
            continue;
        Rect b = item_box(dl, it);
        if (fabsf(b.x0 - k.x0) < 1.5f && fabsf(b.x1 - k.x1) < 1.5f && fabsf(b.y0 - k.y0) < 1.5f &&
            fabsf(b.y1 - k.y1) < 1.5f)
            return 1;
    }
    return 0;
}

/* Anything outside the canvas, texts cut by their clip, marks cut by the frame. */
static void check_bounds(const DrawList *dl, Out *o)
{
    Rect canvas = {0, 0, (float)dl->width, (float)dl->height};
    for (int i = 0; i < dl->n_items; i++) {
        const DrawItem *it = &dl->items[i];
        if (it->kind == DRAW_TEXT && !it->glyph_count)
            continue;
        Rect b = item_box(dl, it);
        Vec2 c = {0.5f * (b.x0 + b.x1), 0.5f * (b.y0 + b.y1)};
        if (it->clip < 0 &&
            (b.x0 < -0.5f || b.y0 < -0.5f || b.x1 > canvas.x1 + 0.5f || b.y1 > canvas.y1 + 0.5f))
            add(o, panel_of(dl, it), it->role, c, "%s %s%s%s runs off the canvas",
                drawlist_role_name(it->role), it->kind == DRAW_TEXT ? "'" : "",
                it->kind == DRAW_TEXT ? text_of(dl, it) : "", it->kind == DRAW_TEXT ? "'" : "");
        if (it->clip < 0 && it->kind == DRAW_TEXT && it->role == ROLE_LABEL) {
            /* a label set inside a plot that runs out over the plot's frame */
            for (int q = 0; q < dl->n_clips; q++) {
                Rect k = dl->clips[q];
                if (framed(dl, k) && inside(k, c) && (b.x0 < k.x0 - 0.5f || b.y0 < k.y0 - 0.5f ||
                                     b.x1 > k.x1 + 0.5f || b.y1 > k.y1 + 0.5f)) {
                    add(o, q, it->role, c, "label '%s' runs over its panel's frame",
                        text_of(dl, it));
                    break;
                }
            }
        }
        if (it->clip < 0 || (it->kind != DRAW_TEXT && it->kind != DRAW_DISC))
            continue;
        Rect k = dl->clips[it->clip];
        int cut =
            b.x0 < k.x0 - 0.5f || b.y0 < k.y0 - 0.5f || b.x1 > k.x1 + 0.5f || b.y1 > k.y1 + 0.5f;
        if (cut && (it->kind == DRAW_TEXT || inside(k, it->center)))
            add(o, it->clip, it->role, c, "%s %s%s%s is cut by the panel's frame",
                drawlist_role_name(it->role), it->kind == DRAW_TEXT ? "'" : "",
                it->kind == DRAW_TEXT ? text_of(dl, it) : "", it->kind == DRAW_TEXT ? "'" : "");
    }
}

/* Glyphs set smaller than the minimum size. */
static void check_min_size(const DrawList *dl, float min_px, Out *o)
{
    for (int i = 0; i < dl->n_items; i++) {
        const DrawItem *it = &dl->items[i];
        if (it->kind != DRAW_TEXT)
            continue;
        int smallest = 0;
        for (int g = 0; g < it->glyph_count; g++) {
            int px = dl->glyphs[it->glyph_first + g].pixel_size;
            if (px > 0 && (smallest == 0 || px < smallest))
                smallest = px;
        }
        if (smallest > 0 && smallest < min_px)
            add(o, panel_of(dl, it), it->role, it->center,
                "%s '%s' has glyphs of %d px (at least %.0f px)", drawlist_role_name(it->role),
                text_of(dl, it), smallest, min_px);
    }
}

/* ---- colour ---- */

static double srgb_to_linear(double c)
{
    return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4);
}

static double linear_to_srgb(double c)
{
    c = fmax(0, fmin(1, c));
    return c <= 0.0031308 ? 12.92 * c : 1.055 * pow(c, 1 / 2.4) - 0.055;
}

/* CIE L*a*b* (D65) of an sRGB colour. */
static void to_lab(Color c, double lab[3])
{
    double r = srgb_to_linear(c.r), g = srgb_to_linear(c.g), b = srgb_to_linear(c.b);
    double x = (0.4124564 * r + 0.3575761 * g + 0.1804375 * b) / 0.95047;
    double y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b;
    double z = (0.0193339 * r + 0.1191920 * g + 0.9503041 * b) / 1.08883;
    double v[3] = {x, y, z};
    for (int i = 0; i < 3; i++)
        v[i] = v[i] > 216.0 / 24389 ? cbrt(v[i]) : (24389.0 / 27 * v[i] + 16) / 116;
    lab[0] = 116 * v[1] - 16, lab[1] = 500 * (v[0] - v[1]), lab[2] = 200 * (v[1] - v[2]);
}

static double deg(double rad)
{
    return rad * 180 / 3.14159265358979323846;
}

static double rad(double d)
{
    return d * 3.14159265358979323846 / 180;
}

double lint_delta_e(Color c1, Color c2)
{
    /* Sharma, Wu and Dalal (2005), the CIEDE2000 formula with kL = kC = kH = 1 */
    double l1[3], l2[3];
    to_lab(c1, l1), to_lab(c2, l2);
    double C1 = hypot(l1[1], l1[2]), C2 = hypot(l2[1], l2[2]), Cb = 0.5 * (C1 + C2);
    double G = 0.5 * (1 - sqrt(pow(Cb, 7) / (pow(Cb, 7) + pow(25, 7))));
    double a1 = (1 + G) * l1[1], a2 = (1 + G) * l2[1];
    double Cp1 = hypot(a1, l1[2]), Cp2 = hypot(a2, l2[2]);
    double h1 = (a1 == 0 && l1[2] == 0) ? 0 : fmod(deg(atan2(l1[2], a1)) + 360, 360);
    double h2 = (a2 == 0 && l2[2] == 0) ? 0 : fmod(deg(atan2(l2[2], a2)) + 360, 360);
    double dL = l2[0] - l1[0], dC = Cp2 - Cp1, dh = 0;
    if (Cp1 * Cp2 != 0)
        dh = fabs(h2 - h1) <= 180 ? h2 - h1 : (h2 - h1 > 180 ? h2 - h1 - 360 : h2 - h1 + 360);
    double dH = 2 * sqrt(Cp1 * Cp2) * sin(rad(dh / 2));
    double Lb = 0.5 * (l1[0] + l2[0]), Cpb = 0.5 * (Cp1 + Cp2), hb = h1 + h2;
    if (Cp1 * Cp2 != 0)
        hb = fabs(h1 - h2) <= 180 ? 0.5 * (h1 + h2)
                                  : (h1 + h2 < 360 ? 0.5 * (h1 + h2 + 360) : 0.5 * (h1 + h2 - 360));
    double T = 1 - 0.17 * cos(rad(hb - 30)) + 0.24 * cos(rad(2 * hb)) +
               0.32 * cos(rad(3 * hb + 6)) - 0.20 * cos(rad(4 * hb - 63));
    double dTheta = 30 * exp(-pow((hb - 275) / 25, 2));
    double Rc = 2 * sqrt(pow(Cpb, 7) / (pow(Cpb, 7) + pow(25, 7)));
    double Sl = 1 + 0.015 * pow(Lb - 50, 2) / sqrt(20 + pow(Lb - 50, 2));
    double Sc = 1 + 0.045 * Cpb, Sh = 1 + 0.015 * Cpb * T, Rt = -sin(rad(2 * dTheta)) * Rc;
    return sqrt(pow(dL / Sl, 2) + pow(dC / Sc, 2) + pow(dH / Sh, 2) + Rt * (dC / Sc) * (dH / Sh));
}

Color lint_simulate_cvd(Color c, char kind)
{
    /* Machado, Oliveira and Fernandes (2009), severity 1.0, on linear RGB */
    static const double deutan[9] = {0.367322, 0.860646,  -0.227968, 0.280085, 0.672501,
                                     0.047413, -0.011820, 0.042940,  0.968881};
    static const double protan[9] = {0.152286, 1.052583,  -0.204868, 0.114503, 0.786281,
                                     0.099216, -0.003882, -0.048116, 1.051998};
    const double *m = kind == 'p' ? protan : deutan;
    double v[3] = {srgb_to_linear(c.r), srgb_to_linear(c.g), srgb_to_linear(c.b)}, w[3];
    for (int i = 0; i < 3; i++)
        w[i] = m[3 * i] * v[0] + m[3 * i + 1] * v[1] + m[3 * i + 2] * v[2];
    return (Color){(float)linear_to_srgb(w[0]), (float)linear_to_srgb(w[1]),
                   (float)linear_to_srgb(w[2]), c.a};
}

/* The legend entries of dl: each sample with the text that follows it. A sample is a stroke,
 * or a glyph (a disc, with lines drawn on it: an equilibrium's mark), which its shape tells
 * apart from the others rather than its colour. */
typedef struct Entry {
    const DrawItem *sample, *text;
    int glyph;
} Entry;

static int legend_entries(const DrawList *dl, int from, Entry *e, int max, int *next)
{
    int n = 0, i = from;
    const DrawItem *disc = NULL, *stroke = NULL; /* since the last text */
    /* a legend is its box (polygon), frame, then sample/text pairs until another role */
    for (; i < dl->n_items && dl->items[i].role == ROLE_LEGEND; i++) {
        const DrawItem *it = &dl->items[i];
        if (it->kind == DRAW_DISC && !disc)
            disc = it;
        else if (it->kind == DRAW_POLYLINE && it->count == 2)
            stroke = it;
        else if (it->kind == DRAW_TEXT) {
            if ((disc || stroke) && n < max)
                e[n].sample = disc ? disc : stroke, e[n].text = it, e[n].glyph = disc != NULL, n++;
            disc = stroke = NULL;
        }
    }
    *next = i;
    return n;
}

/* Whether a mark of the figure has glyph g's shape: its size, and filled or open as g is (the
 * marks may take their runs' colours where the key is in ink). */
static int glyph_drawn(const DrawList *dl, const DrawItem *g)
{
    int open = !memcmp(&g->color, &dl->background, sizeof g->color);
    for (int k = 0; k < dl->n_items; k++) {
        const DrawItem *it = &dl->items[k];
        if (it->role == ROLE_MARK && it->kind == DRAW_DISC && it->radius == g->radius &&
            open == !memcmp(&it->color, &dl->background, sizeof it->color))
            return 1;
    }
    return 0;
}

/* c as it shows over bg: blended by its alpha in sRGB values, as the renderer blends. A wide
 * translucent run reads as its light tint, which is what must differ from its neighbours. */
static Color seen(Color c, Color bg)
{
    return (Color){c.a * c.r + (1 - c.a) * bg.r, c.a * c.g + (1 - c.a) * bg.g,
                   c.a * c.b + (1 - c.a) * bg.b, 1};
}

/* A background line: a phase portrait's level lines, drawn with the grid (polylines of more
 * than two points, where grid lines have two). */
static int background_line(const DrawItem *it)
{
    return it->role == ROLE_GRID && it->kind == DRAW_POLYLINE && it->count > 2;
}

/* Whether legend sample s names background lines: its colour is drawn by them and by no run
 * or overlay. */
static int background_entry(const DrawList *dl, const DrawItem *s)
{
    int bg = 0;
    for (int k = 0; k < dl->n_items; k++) {
        const DrawItem *it = &dl->items[k];
        if (it->color.r != s->color.r || it->color.g != s->color.g || it->color.b != s->color.b)
            continue;
        if (it->role == ROLE_DATA || it->role == ROLE_OVERLAY)
            return 0;
        bg |= background_line(it);
    }
    return bg;
}

/* Two entries of one legend whose colours are too close (in any of three visions), and
 * entries whose colour no curve of the plot has. */
static void check_legends(const DrawList *dl, double min_de, double min_cvd, int frame, Out *o)
{
    for (int i = 0; i < dl->n_items;) {
        if (dl->items[i].role != ROLE_LEGEND || dl->items[i].kind != DRAW_POLYGON) {
            i++;
            continue;
        }
        Entry e[32];
        int next, n = legend_entries(dl, i, e, 32, &next);
        int panel = panel_of(dl, &dl->items[i]);
        for (int a = 0; a < n; a++) {
            Color ca = e[a].sample->color;
            if (e[a].glyph) {
                if (!frame && !glyph_drawn(dl, e[a].sample))
                    add(o, panel, ROLE_LEGEND, e[a].text->center,
                        "legend entry '%s' has no mark of its sample's shape in the figure",
                        text_of(dl, e[a].text));
                continue; /* a glyph is told apart by its shape */
            }
            int drawn = 0;
            for (int k = 0; k < dl->n_items && !drawn; k++) {
                const DrawItem *it = &dl->items[k];
                drawn = (it->role == ROLE_DATA || it->role == ROLE_OVERLAY ||
                         background_line(it)) &&
                        it->color.r == ca.r && it->color.g == ca.g && it->color.b == ca.b;
            }
            if (!drawn && !frame) /* a frame may come before the curve's first point */
                add(o, panel, ROLE_LEGEND, e[a].text->center,
                    "legend entry '%s' has no curve of its colour in the figure",
                    text_of(dl, e[a].text));
            /* the level lines of a phase portrait are background, drawn with the grid over
             * the whole plane in a hairline: no object that a run's colour could be taken for */
            if (background_entry(dl, e[a].sample))
                continue;
            for (int b = a + 1; b < n; b++) {
                if (!e[b].glyph && background_entry(dl, e[b].sample))
                    continue;
                /* the same colour with another dash pattern is told apart by the dashes, and a
                 * line of twice the width or more (a hairline of level lines beside a run)
                 * by its weight */
                float wa = e[a].sample->width, wb = e[b].sample->width;
                if (e[b].glyph || e[a].sample->dash_on != e[b].sample->dash_on ||
                    fmaxf(wa, wb) >= 1.8f * fminf(wa, wb))
                    continue;
                Color sa = seen(ca, dl->background), cb = seen(e[b].sample->color, dl->background);
                double d[3] = {
                    lint_delta_e(sa, cb),
                    lint_delta_e(lint_simulate_cvd(sa, 'd'), lint_simulate_cvd(cb, 'd')),
                    lint_delta_e(lint_simulate_cvd(sa, 'p'), lint_simulate_cvd(cb, 'p'))};
                if (d[0] < min_de || fmin(d[1], d[2]) < min_cvd)
                    add(o, panel, ROLE_LEGEND, e[b].text->center,
                        "legend entries '%s' and '%s' have colours too close to tell apart "
                        "(CIEDE2000 %.1f, deuteranopia %.1f, protanopia %.1f; at least %.0f, "
                        "%.0f as a dichromat)",
                        text_of(dl, e[a].text), text_of(dl, e[b].text), d[0], d[1], d[2], min_de,
                        min_cvd);
            }
        }
        i = next > i ? next : i + 1;
    }
}

/* A closed-form overlay of which nine tenths of the points lie under later opaque ink. */
static void check_hidden_overlays(const DrawList *dl, Out *o)
{
    for (int i = 0; i < dl->n_items; i++) {
        const DrawItem *ov = &dl->items[i];
        if (ov->role != ROLE_OVERLAY || ov->kind != DRAW_POLYLINE || ov->count < 2)
            continue;
        int hidden = 0;
        for (int k = 0; k < ov->count; k++) {
            Vec2 p = dl->pts[ov->first + k];
            int under = 0;
            for (int j = i + 1; j < dl->n_items && !under; j++) {
                const DrawItem *it = &dl->items[j];
                if (it->clip != ov->clip || it->color.a < 0.9f || !is_ink(it))
                    continue;
                if (it->kind == DRAW_POLYLINE && it->width >= ov->width) {
                    float reach = 0.5f * (it->width - ov->width) + 0.25f;
                    for (int q = 0; q + 1 < it->count && !under; q++)
                        under = segment_distance(p, dl->pts[it->first + q],
                                                 dl->pts[it->first + q + 1]) <= reach;
                } else if (it->kind == DRAW_DISC) {
                    under = hypotf(p.x - it->center.x, p.y - it->center.y) <= it->radius;
                }
            }
            hidden += under;
        }
        if (hidden >= 0.9 * ov->count)
            add(o, ov->clip, ROLE_OVERLAY, dl->pts[ov->first],
                "an overlay curve is hidden under later ink (%d of %d points)", hidden, ov->count);
    }
}

/* The significant figures of the number that starts at p (digits with at most one decimal
 * point; leading zeros do not count, nor an integer's trailing zeros: 6400 has 2); its end
 * goes to *end. */
static int significant(const char *p, const char **end)
{
    int sig = 0, zeros = 0, started = 0, point = 0;
    for (; (*p >= '0' && *p <= '9') || (*p == '.' && !point && p[1] >= '0' && p[1] <= '9'); p++) {
        if (*p == '.') {
            point = 1;
            sig += started ? zeros : 0, zeros = 0;
            continue;
        }
        if (*p == '0' && !started)
            continue;
        if (*p == '0') {
            zeros++;
            continue;
        }
        started = 1, sig += zeros + 1, zeros = 0;
    }
    if (point)
        sig += started ? zeros : 0;
    *end = p;
    return sig;
}

/* Texts that print a number to more than LINT_MAX_FIGURES significant figures (a slide is
 * not a log: "25.689956 N"). Tick labels are the tick chooser's and are left out, as are
 * numbers in a script (10^{-11}) or glued to letters (an equation number or a name: S-78). */
static void check_precision(const DrawList *dl, Out *o)
{
    for (int i = 0; i < dl->n_items; i++) {
        const DrawItem *it = &dl->items[i];
        if (it->kind != DRAW_TEXT || !it->glyph_count || it->role == ROLE_FRAME ||
            it->role == ROLE_GRID)
            continue;
        const char *t = text_of(dl, it);
        for (const char *p = t; *p;) {
            int lead = p == t || !((p[-1] >= 'A' && p[-1] <= 'Z') || (p[-1] >= 'a' && p[-1] <= 'z') ||
                                   p[-1] == '-' || p[-1] == '_' || p[-1] == '^' || p[-1] == '{');
            if (*p < '0' || *p > '9') {
                p++;
                continue;
            }
            if (!lead) { /* the rest of this number is not one either */
                while ((*p >= '0' && *p <= '9') || *p == '.')
                    p++;
                continue;
            }
            const char *end;
            int sig = significant(p, &end);
            if (sig > LINT_MAX_FIGURES) {
                add(o, panel_of(dl, it), it->role, it->center,
                    "%s '%s' prints %.*s with %d significant figures (at most %d read on a "
                    "slide)",
                    drawlist_role_name(it->role), t, (int)(end - p), p, sig, LINT_MAX_FIGURES);
                break;
            }
            while (*end >= '0' && *end <= '9')
                end++;
            p = end;
        }
    }
}

/* How a title's first word starts: 1 capitalised ("Phase"), 0 lower case ("the"), -1 neither
 * (a symbol, a variable, an acronym, markup: "θ(t)", "x", "CM"). */
static int title_case(const char *t)
{
    int n = 0, upper = 0;
    for (; t[n] && t[n] != ' ' && t[n] != ':' && t[n] != ','; n++) {
        char c = t[n];
        if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z')))
            return -1;
        upper += c >= 'A' && c <= 'Z';
    }
    if (n < 2)
        return -1;
    if (upper == 0)
        return 0;
    return upper == 1 && t[0] >= 'A' && t[0] <= 'Z' ? 1 : -1;
}

/* Panel titles that start some with a capital and some in lower case ("Phase portraits ..."
 * beside "the four rods ..."): one style per figure. The figure's own title is bold and left
 * out, and so is a title's second line. */
static void check_title_case(const DrawList *dl, Out *o)
{
    int first[2] = {-1, -1};
    const DrawItem *prev = NULL;
    for (int i = 0; i < dl->n_items; i++) {
        const DrawItem *it = &dl->items[i];
        if (it->kind != DRAW_TEXT || !it->glyph_count || it->role != ROLE_TITLE)
            continue;
        int bold = it->font & FONT_BOLD;
        int second_line = prev && fabsf(prev->center.x - it->center.x) < 1 &&
                          it->center.y > prev->center.y &&
                          it->center.y - prev->center.y < 2.0f * it->size; /* a root's line */
        prev = it;
        int c = bold || second_line ? -1 : title_case(text_of(dl, it));
        if (c >= 0 && first[c] < 0)
            first[c] = i;
    }
    if (first[0] >= 0 && first[1] >= 0)
        add(o, -1, ROLE_TITLE, dl->items[first[0]].center,
            "panel titles start some capitalised, some in lower case ('%s', '%s')",
            text_of(dl, &dl->items[first[1]]), text_of(dl, &dl->items[first[0]]));
}

int lint_drawlist(const DrawList *dl, const LintOptions *opt, LintFinding **out, int *n)
{
    LintOptions d = {0};
    if (!opt)
        opt = &d;
    Out o = {.v = *out, .n = *n, .cap = *n};
    int before = o.n;
    check_text_overlaps(dl, &o);
    check_over_ink(dl, &o);
    check_bounds(dl, &o);
    if (opt->check_min_size)
        check_min_size(dl, opt->min_text_px > 0 ? opt->min_text_px : 9, &o);
    check_legends(dl, opt->min_delta_e > 0 ? opt->min_delta_e : LINT_MIN_DELTA_E,
                  opt->min_delta_e_cvd > 0 ? opt->min_delta_e_cvd : LINT_MIN_DELTA_E_CVD, opt->frame,
                  &o);
    check_hidden_overlays(dl, &o);
    check_precision(dl, &o);
    check_title_case(dl, &o);
    *out = o.v, *n = o.n;
    return o.oom ? -ENOMEM : o.n - before;
}

/* Whether two findings' texts name the same fault: equal but for their numbers. */
static int same_fault(const char *a, const char *b)
{
    for (;;) {
        while (*a >= '0' && *a <= '9')
            a++;
        while (*b >= '0' && *b <= '9')
            b++;
        if (*a != *b)
            return 0;
        if (!*a)
            return 1;
        a++, b++;
    }
}

int lint_frames(const DrawList *dls, int n, const LintOptions *opt, LintFinding **out, int *n_out)
{
    LintOptions o = opt ? *opt : (LintOptions){0};
    int start = *n_out;
    for (int k = 0; k < n; k++) {
        int before = *n_out;
        o.frame = k > 0;
        int rc = lint_drawlist(&dls[k], &o, out, n_out);
        if (rc < 0)
            return rc;
        /* keep the new ones that no earlier list had */
        int kept = before;
        for (int i = before; i < *n_out; i++) {
            LintFinding *g = &(*out)[i];
            int dup = 0;
            for (int j = start; j < before && !dup; j++) {
                const LintFinding *h = &(*out)[j];
                dup = h->panel == g->panel && h->role == g->role && same_fault(h->what, g->what);
            }
            if (!dup) {
                g->frame = k;
                (*out)[kept++] = *g;
            }
        }
        *n_out = kept;
    }
    return *n_out - start;
}
