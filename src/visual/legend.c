/* legend.c - a panel's legend (one entry per labelled family, member or overlay, in a box in a
 * corner of the data area) and its free text labels. */
#include "visual/figure_int.h"

#include <math.h>

#define MAX_ENTRIES 24

static const Color INK = {0.15f, 0.15f, 0.15f, 1};

typedef struct Entry {
    const char *label;
    Color color;
    float width, dash_on, dash_off;
} Entry;

static Entry style_entry(const char *label, Color c, const SceneStyle *st, float u)
{
    Entry e = {label, color_alpha(c, st->alpha), fmaxf(1.0f, st->width * u), st->dash_on * u,
               st->dash_off * u};
    return e;
}

/* The entries of panel p, in scene order. */
static int collect(const Figure *f, const PanelState *p, Entry *out)
{
    const Scene *s = f->s;
    int n = 0;
    for (int m = 0; m < s->n_members && n < MAX_ENTRIES; m++) {
        const SceneMember *mem = &s->members[m];
        const SceneFamily *fam = &s->families[mem->family];
        if (p->series[m].n == 0 || !mem->label[0] || (fam->legend_once && mem->index > 0))
            continue;
        out[n++] = style_entry(mem->label, mem->color, &fam->style, f->u);
    }
    for (int k = 0; k < s->n_overlays && n < MAX_ENTRIES; k++)
        if (p->overlay[k].n && s->overlays[k].label[0])
            out[n++] = style_entry(s->overlays[k].label, s->overlays[k].style.color,
                                   &s->overlays[k].style, f->u);
    return n;
}

void legend_draw(const Figure *f, const PanelState *p, double t, DrawList *dl)
{
    Entry e[MAX_ENTRIES];
    int n = p->spec->legend != LEGEND_NONE ? collect(f, p, e) : 0;
    float tfs = 0.85f * f->fs, swatch = 1.8f * f->fs, pad = 0.45f * f->fs, row = 1.35f * tfs;
    float tw = 0;
    for (int i = 0; i < n; i++)
        tw = fmaxf(tw, figure_text_width(f, e[i].label, tfs));
    if (n > 0) {
        float w = pad + swatch + 0.5f * f->fs + tw + pad, h = 2 * pad + n * row - 0.2f * tfs;
        float m = 0.5f * f->fs;
        LegendPos pos = p->spec->legend;
        int right = pos == LEGEND_UPPER_RIGHT || pos == LEGEND_LOWER_RIGHT;
        int upper = pos == LEGEND_UPPER_RIGHT || pos == LEGEND_UPPER_LEFT;
        float x0 = right ? p->axes.x1 - m - w : p->axes.x0 + m;
        float y0 = upper ? p->axes.y0 + m : p->axes.y1 - m - h;
        Vec2 box[4] = {{x0, y0}, {x0 + w, y0}, {x0 + w, y0 + h}, {x0, y0 + h}};
        drawlist_polygon(dl, box, 4, (Color){1, 1, 1, 0.88f}, -1);
        Vec2 frame[5] = {box[0], box[1], box[2], box[3], box[0]};
        drawlist_polyline(
            dl, frame, NULL, 5,
            (Stroke){.color = {0.8f, 0.8f, 0.8f, 1}, .width = fmaxf(1, f->u), .clip = -1});
        for (int i = 0; i < n; i++) {
            float y = y0 + pad + (i + 0.5f) * row - 0.1f * tfs;
            Vec2 seg[2] = {{x0 + pad, y}, {x0 + pad + swatch, y}};
            drawlist_polyline(dl, seg, NULL, 2,
                              (Stroke){.color = e[i].color,
                                       .width = e[i].width,
                                       .dash_on = e[i].dash_on,
                                       .dash_off = e[i].dash_off,
                                       .clip = -1});
            drawlist_text(dl, f->font, e[i].label, (Vec2){x0 + pad + swatch + 0.5f * f->fs, y}, tfs,
                          ANCHOR_LEFT | ANCHOR_VCENTER, FONT_REGULAR, 0, INK, -1);
        }
    }
    for (int i = 0; i < f->s->n_labels; i++) {
        const SceneLabel *lb = &f->s->labels[i];
        if (lb->panel != p->index)
            continue;
        char text[512];
        labels_text(f, i, t, text, sizeof text);
        Vec2 at = {p->axes.x0 + lb->at[0] * (p->axes.x1 - p->axes.x0),
                   p->axes.y0 + lb->at[1] * (p->axes.y1 - p->axes.y0)};
        drawlist_text(dl, f->font, text, at, lb->size * f->u, lb->anchor, FONT_REGULAR, 0,
                      lb->color, -1);
    }
}
