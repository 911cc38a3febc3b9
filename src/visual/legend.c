/* legend.c - a panel's legend (one entry per labelled family, member or overlay, in a box in a
 * corner or at the side of the data area, where 'best' puts it with the least data under it:
 * see place.c) and its free text labels. */
#include "visual/figure_int.h"

#include <math.h>
#include <string.h>

#define MAX_ENTRIES 24

typedef struct Entry {
    const char *label;
    Color color;
    float width, dash_on, dash_off;
    int glyph; /* 0: a line sample; else 1 + the FixedKind whose glyph is the sample */
    int dot;   /* 1: a dot in ink (a Poincare section's) is the sample */
    Series curve[LEGEND_MAX_CURVES]; /* the curves it names (a run's, an overlay's, a sweep's,
                                        or two bodies' of one look), n_curves of them */
    int n_curves;
    float mark; /* px: the radius of the dot that runs along the curves in frames, or 0 */
    int family; /* the family of a run's entry, or -1 */
    int closed; /* 1: a closed form's (an overlay's) */
} Entry;

/* The entry of a curve of look l and style st (its width and opacity). */
static Entry style_entry(const char *label, const CurveLook *l, const SceneStyle *st, float u)
{
    Entry e = {label, color_alpha(l->color, st->alpha), fmaxf(1.0f, st->width * u), l->dash_on * u,
               l->dash_off * u, 0, 0, {{0}}, 0, 0, -1, 0};
    return e;
}

/* One entry per kind of equilibrium marked (bit k of `kinds`: FixedKind k; phase.c), in
 * FixedKind order, after the n entries of out; a focus and a node of the same stability have
 * one glyph (filled or open), so together they share one entry. The new count. */
static int glyph_entries(int kinds, Entry *out, int n)
{
    static const char *const both[2] = {"unstable focus or node", "stable focus or node"};
    for (int kind = 0; kind < FIXED_KIND_COUNT && n < MAX_ENTRIES; kind++) {
        if (!(kinds & (1 << kind)))
            continue;
        int focus = kind == FIXED_STABLE_FOCUS || kind == FIXED_UNSTABLE_FOCUS;
        int node = kind == FIXED_STABLE_NODE ? FIXED_STABLE_FOCUS
                   : kind == FIXED_UNSTABLE_NODE ? FIXED_UNSTABLE_FOCUS : -1;
        if (node >= 0 && (kinds & (1 << node)))
            continue; /* named with its focus */
        int pair = kind == FIXED_STABLE_FOCUS ? FIXED_STABLE_NODE : FIXED_UNSTABLE_NODE;
        const char *label = focus && (kinds & (1 << pair)) ? both[kind == FIXED_STABLE_FOCUS]
                                                          : fixedpoints_kind_name((FixedKind)kind);
        out[n++] = (Entry){.label = label, .glyph = 1 + kind, .family = -1};
    }
    return n;
}

/* Whether entries a and b say and show the same (two families drawing one run's two bodies in
 * one look): the legend lists such a pair once. */
static int same_entry(const Entry *a, const Entry *b)
{
    return !strcmp(a->label, b->label) && a->color.r == b->color.r && a->color.g == b->color.g &&
           a->color.b == b->color.b && a->color.a == b->color.a && a->width == b->width &&
           a->dash_on == b->dash_on && a->dash_off == b->dash_off && a->glyph == b->glyph &&
           a->dot == b->dot;
}

/* The entries of panel p, in scene order, each look and label once. */
static int collect_panel(const Figure *f, const PanelState *p, Entry *out)
{
    const Scene *s = f->s;
    int n = 0;
    for (int m = 0; m < s->n_members && n < MAX_ENTRIES; m++) {
        const SceneMember *mem = &s->members[m];
        const SceneFamily *fam = &s->families[mem->family];
        /* small multiples of families: a cell's title names its family's runs */
        int titled = p->spec->cell_group >= 0 && !strcmp(p->spec->multiples, "family");
        /* a plot with trace = no draws its runs as dots only, keyed by a panel that draws
         * their curves */
        if (p->series[m].n == 0 || !mem->label[0] || titled || !p->spec->trace)
            continue;
        if (fam->legend_once && mem->index > 0) { /* the family's entry names this run too */
            for (int q = n - 1; q >= 0; q--)
                if (out[q].family == mem->family) {
                    if (out[q].n_curves < LEGEND_MAX_CURVES)
                        out[q].curve[out[q].n_curves++] = p->series[m];
                    break;
                }
            continue;
        }
        Entry e = style_entry(mem->label, &f->member_look[m], &fam->style, f->u);
        e.family = mem->family;
        /* an entry for several runs of different values (legend = once) names them all: its
         * name goes beside one of them, in their colour */
        int seen = -1;
        for (int q = 0; q < n && seen < 0; q++)
            if (same_entry(&out[q], &e))
                seen = q;
        if (fam->style.marker || fam->style.mark_end) /* the dot that runs along the run in
                                                          an animation's frames */
            e.mark = p->spec->kind == PANEL_WORLD ? p->spec->body_radius * f->u
                                                  : figure_mark_radius(f, &fam->style);
        if (seen < 0) {
            e.curve[0] = p->series[m], e.n_curves = 1;
            out[n++] = e;
        } else if (out[seen].n_curves > 0 && out[seen].n_curves < LEGEND_MAX_CURVES) {
            out[seen].curve[out[seen].n_curves++] = p->series[m]; /* two bodies, one look */
        }
    }
    for (int i = 0; i < s->n_sweeps; i++)
        for (int j = 0; s->sweeps[i].panel == p->index && j < s->sweeps[i].n_curves; j++)
            if (s->sweeps[i].label[j][0] && n < MAX_ENTRIES) {
                Stroke st = sweep_stroke(f, i, j, -1);
                out[n++] = (Entry){s->sweeps[i].label[j], st.color, fmaxf(1.0f, st.width),
                                   st.dash_on, st.dash_off, 0, 0, {sweep_curve(f, i, j)}, 1, 0, -1, 0};
            }
    for (int i = 0; i < s->n_sweeps && n < MAX_ENTRIES; i++)
        if (s->sweeps[i].panel == p->index && s->sweeps[i].peaks) {
            out[n++] = (Entry){.label = s->sweeps[i].peaks_label, .color = f->theme->ink, .dot = 1,
                               .family = -1};
            break; /* one entry for the dots of every sweep in the panel */
        }
    for (int k = 0; k < s->n_overlays && n < MAX_ENTRIES; k++)
        if (p->overlay[k].n && s->overlays[k].label[0])
            out[n] = style_entry(s->overlays[k].label, &f->overlay_look[k], &s->overlays[k].style,
                                 f->u),
            out[n].curve[0] = p->overlay[k], out[n].closed = 1, out[n++].n_curves = 1;
    for (int st = 1; st >= 0 && n < MAX_ENTRIES; st--) {
        int present = 0;
        for (int b = 0; b < p->n_branches; b++)
            present |= p->branch_stable[b] == st && p->branch[b].n >= 2;
        if (present) {
            Stroke k;
            phase_branches_look(f, st, &k);
            Entry e = {st ? "stable" : "unstable", k.color, k.width, k.dash_on, k.dash_off, 0, 0,
                       {{0}}, 0, 0, -1, 0};
            for (int b = 0; b < p->n_branches && e.n_curves < LEGEND_MAX_CURVES; b++)
                if (p->branch_stable[b] == st && p->branch[b].n >= 2)
                    e.curve[e.n_curves++] = p->branch[b]; /* named beside a branch */
            out[n++] = e;
        }
    }
    static const char *const null_names[2] = {"nullcline: flow vertical",
                                              "nullcline: flow horizontal"};
    for (int k = 0; k < 2 && n < MAX_ENTRIES; k++)
        if (p->nullcline[k].n) {
            Stroke st;
            phase_contours_nullcline_look(f, k, &st);
            out[n++] = (Entry){null_names[k], st.color, st.width, st.dash_on, st.dash_off, 0, 0,
                               {{0}}, 0, 0, -1, 0};
        }
    if (p->separatrix.n && n < MAX_ENTRIES)
        out[n++] = (Entry){.label = p->spec->separatrix_label,
                           .color = f->theme->ink,
                           .width = phase_contours_separatrix_width(f),
                           .family = -1};
    if (n < MAX_ENTRIES && p->section_label[0]) {
        out[n++] = (Entry){.label = p->section_label, .color = f->theme->ink, .dot = 1, .family = -1};
    }
    if (n < MAX_ENTRIES && p->contours.n && p->contours_label[0])
        out[n++] = (Entry){.label = p->contours_label,
                           .color = phase_contours_color(f),
                           .width = fmaxf(1.0f, f->u),
                           .family = -1};
    int kinds = 0;
    for (int k = 0; k < p->n_fixed; k++)
        kinds |= 1 << p->fixed[k].kind;
    return glyph_entries(kinds, out, n);
}

/* The entries of p's legend: its own; for a cell of small multiples (which holds the grid's one
 * legend), those of every cell of its grid, each once, the kinds of equilibria last in their
 * order. */
static int collect(const Figure *f, const PanelState *p, Entry *out)
{
    int g = p->spec->cell_group;
    if (g < 0)
        return collect_panel(f, p, out);
    int n = 0, glyphs = 0;
    for (int i = g; i < f->n_panels && f->panels[i].spec->cell_group == g; i++) {
        Entry e[MAX_ENTRIES];
        int k = collect_panel(f, &f->panels[i], e);
        for (int j = 0; j < k; j++) {
            int seen = 0;
            for (int q = 0; q < n && !seen; q++)
                seen = !strcmp(out[q].label, e[j].label);
            e[j].n_curves = 0; /* one legend for the grid's cells */
            if (e[j].glyph)
                glyphs |= 1 << (e[j].glyph - 1);
            else if (!seen && n < MAX_ENTRIES)
                out[n++] = e[j];
        }
    }
    return glyph_entries(glyphs, out, n);
}

/* Whether panel q's legend box lists entry e (with its look). */
static int boxes_entry(const Figure *f, const PanelState *q, const Entry *e)
{
    Entry o[MAX_ENTRIES];
    int n = q->spec->legend == LEGEND_NONE ? 0 : collect(f, q, o);
    for (int k = 0; k < n; k++)
        if (!(k < 32 && q->curve_mask >> k & 1) && same_entry(&o[k], e))
            return 1;
    return 0;
}

/* The entries p's legend box lists: those not written beside their curves, nor listed by the
 * box of a later panel too (the separatrix and the glyphs of two phase portraits side by side
 * are keyed once, in the last). A run's entry is keyed with the panel's other runs, so that a
 * panel's box never lacks one run that its neighbour's box holds. */
static int collect_boxed(const Figure *f, const PanelState *p, Entry *out)
{
    int n = collect(f, p, out), kept = 0;
    for (int i = 0; i < n; i++) {
        int later = 0;
        for (int q = p->index + 1; q < f->n_panels && !later && p->spec->cell_group < 0 &&
                                   out[i].family < 0;
             q++)
            later = f->panels[q].spec->cell_group < 0 && boxes_entry(f, &f->panels[q], &out[i]);
        if (!(i < 32 && p->curve_mask >> i & 1) && !later)
            out[kept++] = out[i];
    }
    return kept;
}

/* WCAG's relative luminance of an sRGB colour. */
static double luminance(Color c)
{
    double v[3] = {c.r, c.g, c.b}, l[3];
    for (int i = 0; i < 3; i++)
        l[i] = v[i] <= 0.04045 ? v[i] / 12.92 : pow((v[i] + 0.055) / 1.055, 2.4);
    return 0.2126 * l[0] + 0.7152 * l[1] + 0.0722 * l[2];
}

/* Curve colour c as text on the background: c itself where it reads (a contrast of 3:1, the
 * WCAG floor for large text), else mixed towards the ink, a tenth at a time, until it does (a
 * light grey band's name in a darker grey). */
static Color readable(const Figure *f, Color c)
{
    double bg = luminance(f->s->background);
    Color ink = f->theme->ink, out = c;
    for (int k = 1; k <= 10; k++) {
        double l = luminance(out), hi = fmax(l, bg), lo = fmin(l, bg);
        if ((hi + 0.05) / (lo + 0.05) >= 3.0)
            break;
        float w = 0.1f * (float)k;
        out = (Color){c.r + w * (ink.r - c.r), c.g + w * (ink.g - c.g), c.b + w * (ink.b - c.b), 1};
    }
    out.a = 1;
    return out;
}

int legend_curves(const Figure *f, const PanelState *p, LegendCurve *out, int max)
{
    Entry e[MAX_ENTRIES];
    int n = collect(f, p, e), k = 0;
    for (int i = 0; i < n && i < 32 && k < max; i++)
        if (e[i].n_curves > 0 && e[i].curve[0].n >= 2 && !e[i].glyph && !e[i].dot) {
            out[k] = (LegendCurve){i, e[i].label, readable(f, e[i].color), {{0}}, e[i].n_curves,
                                   e[i].mark, e[i].closed};
            memcpy(out[k++].curve, e[i].curve, sizeof e[i].curve);
        }
    return k;
}

/* The height of entry e's row: 1.35 em of the legend's text, or more when its ink is taller
 * (a script on a script, a stacked fraction), so that rows never touch. */
static float legend_row(const Figure *f, const Entry *e)
{
    float tfs = 0.85f * f->fs;
    return fmaxf(1.35f * tfs, figure_text_height(f, e->label, tfs) + 0.3f * tfs);
}

/* The legend's size for entries e[0..n). */
static void legend_size(const Figure *f, const Entry *e, int n, float *w, float *h)
{
    float tfs = 0.85f * f->fs, swatch = 1.8f * f->fs, pad = 0.45f * f->fs, rows = 0;
    float tw = 0;
    for (int i = 0; i < n; i++) {
        tw = fmaxf(tw, figure_text_width(f, e[i].label, tfs));
        rows += legend_row(f, &e[i]);
    }
    *w = pad + swatch + 0.5f * f->fs + tw + pad, *h = 2 * pad + rows - 0.2f * tfs;
}

/* The candidate places of a legend of size w x h in panel p, in the order ties go (as
 * matplotlib's 'best'): upper right, upper left, lower left, lower right, centre right,
 * centre left, lower centre, upper centre. Returns how many; top-left corners in at[]. The
 * legend stays 0.5 em inside the axes and 0.6 em inside the canvas. */
static int candidates(const Figure *f, const PanelState *p, float w, float h, Vec2 *at)
{
    float m = 0.5f * f->fs, x0 = p->axes.x0 + m, x1 = p->axes.x1 - m - w;
    float y0 = p->axes.y0 + m, y1 = p->axes.y1 - m - h;
    float xc = 0.5f * (x0 + x1), yc = 0.5f * (y0 + y1);
    Vec2 c[8] = {{x1, y0}, {x0, y0}, {x0, y1}, {x1, y1}, {x1, yc}, {x0, yc}, {xc, y1}, {xc, y0}};
    float e = 0.6f * f->fs;
    for (int i = 0; i < 8; i++) {
        at[i].x = fmaxf(e, fminf(c[i].x, (float)f->width - e - w));
        at[i].y = fmaxf(e, fminf(c[i].y, (float)f->height - e - h));
    }
    return 8;
}

/* The legend's top-left corner for a fixed position. */
static Vec2 fixed_place(const Figure *f, const PanelState *p, LegendPos pos, float w, float h)
{
    Vec2 at[8];
    candidates(f, p, w, h, at);
    switch (pos) {
    case LEGEND_UPPER_LEFT: return at[1];
    case LEGEND_LOWER_LEFT: return at[2];
    case LEGEND_LOWER_RIGHT: return at[3];
    default: return at[0];
    }
}

void legend_size_of(const Figure *f, const PanelState *p, float *w, float *h)
{
    Entry e[MAX_ENTRIES];
    int n = collect_boxed(f, p, e);
    if (n == 0) {
        *w = *h = 0;
        return;
    }
    legend_size(f, e, n, w, h);
}

Rect legend_fixed_box(const Figure *f, const PanelState *p)
{
    float w, h;
    legend_size_of(f, p, &w, &h);
    Vec2 at = fixed_place(f, p, p->spec->legend, w, h);
    return (Rect){at.x, at.y, at.x + w, at.y + h};
}

int legend_candidates(const Figure *f, const PanelState *p, Rect *out)
{
    float w, h;
    Vec2 at[8];
    legend_size_of(f, p, &w, &h);
    if (w <= 0)
        return 0;
    int n = candidates(f, p, w, h, at);
    for (int i = 0; i < n; i++)
        out[i] = (Rect){at[i].x, at[i].y, at[i].x + w, at[i].y + h};
    return n;
}

/* A label's backing: the background, nearly opaque, under its ink box grown by 0.2 em, so
 * that grid lines, level lines and a field's arrows do not run through its letters (the
 * labels are placed clear of the data; what they may sit on is background). */
void legend_backing(const Figure *f, DrawList *dl, const char *text, Vec2 at, float size,
                    int anchor)
{
    Rect b;
    if (!figure_text_box(f, text, at, size, anchor, &b))
        return;
    float g = 0.2f * size;
    Vec2 q[4] = {{b.x0 - g, b.y0 - g}, {b.x1 + g, b.y0 - g}, {b.x1 + g, b.y1 + g},
                 {b.x0 - g, b.y1 + g}};
    drawlist_polygon(dl, q, 4, color_alpha(f->s->background, 0.85f), -1);
}

void legend_draw(const Figure *f, const PanelState *p, double t, int still, DrawList *dl)
{
    Entry e[MAX_ENTRIES];
    int n = p->has_legend ? collect_boxed(f, p, e) : 0;
    float tfs = 0.85f * f->fs, swatch = 1.8f * f->fs, pad = 0.45f * f->fs, top = 0;
    drawlist_set_role(dl, ROLE_LEGEND);
    if (n > 0) {
        float x0 = p->legend.x0, y0 = p->legend.y0, w = p->legend.x1 - x0, h = p->legend.y1 - y0;
        /* the box's edge is crisp like the plots' frames (figure_snap), its fill under it */
        float ew = figure_crisp_width(f->u);
        Vec2 box[4] = {{x0, y0}, {x0 + w, y0}, {x0 + w, y0 + h}, {x0, y0 + h}};
        for (int i = 0; i < 4; i++)
            box[i] = figure_snap2(box[i], ew);
        drawlist_polygon(dl, box, 4, f->theme->legend_fill, -1);
        Vec2 frame[5] = {box[0], box[1], box[2], box[3], box[0]};
        drawlist_polyline(dl, frame, NULL, 5,
                          (Stroke){.color = f->theme->legend_edge, .width = ew, .clip = -1});
        for (int i = 0; i < n; i++) {
            float row = legend_row(f, &e[i]);
            float y = y0 + pad + top + 0.5f * row - 0.1f * tfs;
            top += row;
            Vec2 seg[2] = {{x0 + pad, y}, {x0 + pad + swatch, y}};
            if (e[i].dot)
                drawlist_disc(dl, (Vec2){x0 + pad + 0.5f * swatch, y}, phase_section_radius(f),
                              e[i].color, f->theme->halo, fmaxf(1.0f, 0.8f * f->u), -1);
            else if (e[i].glyph)
                phase_glyph(f, dl, (FixedKind)(e[i].glyph - 1),
                            (Vec2){x0 + pad + 0.5f * swatch, y}, f->theme->ink, -1);
            else
                drawlist_polyline(dl, seg, NULL, 2,
                                  (Stroke){.color = e[i].color,
                                           .width = e[i].width,
                                           .dash_on = e[i].dash_on,
                                           .dash_off = e[i].dash_off,
                                           .clip = -1});
            drawlist_text(dl, f->font, e[i].label, (Vec2){x0 + pad + swatch + 0.5f * f->fs, y}, tfs,
                          ANCHOR_LEFT | ANCHOR_VCENTER, FONT_REGULAR, 0, f->theme->ink, -1);
        }
    }
    drawlist_set_role(dl, ROLE_LABEL);
    for (int i = 0; i < p->n_curve_labels; i++) { /* legend = curves: beside each curve */
        const struct CurveLabel *c = &p->curve_label[i];
        legend_backing(f, dl, c->text, c->at, tfs, c->anchor);
        drawlist_text(dl, f->font, c->text, c->at, tfs, c->anchor, FONT_REGULAR, 0, c->color, -1);
        if (c->leader)
            figure_leader(f, dl, dl->n_items - 1, c->target, 0.3f * f->fs);
    }
    for (int i = 0; i < f->s->n_labels; i++) {
        const SceneLabel *lb = &f->s->labels[i];
        if (lb->panel != p->index || f->label_dropped[i] ||
            lb->show == (still ? LABEL_SHOW_ANIMATION : LABEL_SHOW_STILL))
            continue;
        char text[512];
        labels_text(f, i, t, text, sizeof text);
        legend_backing(f, dl, text, place_label_anchor(f, p, i), lb->size * f->tu, lb->anchor);
        drawlist_text(dl, f->font, text, place_label_anchor(f, p, i), lb->size * f->tu, lb->anchor,
                      FONT_REGULAR, 0, figure_color(f, lb->color), -1);
    }
}
