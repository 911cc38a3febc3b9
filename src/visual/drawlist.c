/* drawlist.c - building, dumping and digesting the plain-data draw list. Text items are laid out
 * here, through text/font.h, as they are added. */
#include "visual/drawlist.h"

#include "text/font_layout.h" /* font_layout */

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Grow an array so that it holds at least `need` elements of `size` bytes. */
static int grow(void **arr, int *cap, int need, size_t size)
{
    if (need <= *cap)
        return 0;
    int ncap = *cap ? *cap : 64;
    while (ncap < need)
        ncap *= 2;
    void *p = realloc(*arr, (size_t)ncap * size);
    if (!p)
        return -1;
    *arr = p;
    *cap = ncap;
    return 0;
}

void drawlist_init(DrawList *dl, int width, int height, Color background)
{
    memset(dl, 0, sizeof *dl);
    dl->width = width;
    dl->height = height;
    dl->background = background;
}

void drawlist_free(DrawList *dl)
{
    free(dl->items);
    free(dl->pts);
    free(dl->alphas);
    free(dl->text);
    free(dl->clips);
    free(dl->glyphs);
    free(dl->rules);
    memset(dl, 0, sizeof *dl);
}

void drawlist_clear(DrawList *dl)
{
    dl->n_items = dl->n_pts = dl->n_alphas = dl->n_text = dl->n_clips = dl->n_glyphs = 0;
    dl->n_rules = 0;
    dl->oom = 0;
    dl->role = ROLE_OTHER;
}

int drawlist_add_clip(DrawList *dl, Rect r)
{
    if (dl->oom || grow((void **)&dl->clips, &dl->cap_clips, dl->n_clips + 1, sizeof(Rect))) {
        dl->oom = 1;
        return -1;
    }
    dl->clips[dl->n_clips] = r;
    return dl->n_clips++;
}

/* Reserve a new zeroed item; NULL when out of memory. */
static DrawItem *new_item(DrawList *dl, DrawKind kind, int clip)
{
    if (dl->oom || grow((void **)&dl->items, &dl->cap_items, dl->n_items + 1, sizeof(DrawItem))) {
        dl->oom = 1;
        return NULL;
    }
    DrawItem *it = &dl->items[dl->n_items++];
    memset(it, 0, sizeof *it);
    it->kind = kind;
    it->role = dl->role;
    it->clip = clip;
    it->alpha_first = -1;
    return it;
}

void drawlist_set_role(DrawList *dl, DrawRole role)
{
    dl->role = role;
}

const char *drawlist_role_name(DrawRole role)
{
    static const char *const names[ROLE_COUNT] = {
        "other", "frame", "grid", "data", "overlay", "mark", "shape", "decoration",
        "legend", "label", "title"};
    return role >= 0 && role < ROLE_COUNT ? names[role] : "?";
}

/* Copy n points into the point pool; returns the first index or -1. */
static int push_points(DrawList *dl, const Vec2 *p, int n)
{
    if (dl->oom || grow((void **)&dl->pts, &dl->cap_pts, dl->n_pts + n, sizeof(Vec2))) {
        dl->oom = 1;
        return -1;
    }
    memcpy(dl->pts + dl->n_pts, p, (size_t)n * sizeof(Vec2));
    dl->n_pts += n;
    return dl->n_pts - n;
}

int drawlist_polyline(DrawList *dl, const Vec2 *p, const float *alphas, int n, Stroke s)
{
    if (n < 2)
        return -1;
    int first = push_points(dl, p, n);
    int afirst = -1;
    if (first >= 0 && alphas) {
        if (grow((void **)&dl->alphas, &dl->cap_alphas, dl->n_alphas + n, sizeof(float))) {
            dl->oom = 1;
            return -1;
        }
        memcpy(dl->alphas + dl->n_alphas, alphas, (size_t)n * sizeof(float));
        afirst = dl->n_alphas;
        dl->n_alphas += n;
    }
    DrawItem *it = first >= 0 ? new_item(dl, DRAW_POLYLINE, s.clip) : NULL;
    if (!it)
        return -1;
    it->color = s.color;
    it->width = s.width;
    it->dash_on = s.dash_on;
    it->dash_off = s.dash_off;
    it->first = first;
    it->count = n;
    it->alpha_first = afirst;
    return dl->n_items - 1;
}

int drawlist_polygon(DrawList *dl, const Vec2 *p, int n, Color fill, int clip)
{
    if (n < 3)
        return -1;
    int first = push_points(dl, p, n);
    DrawItem *it = first >= 0 ? new_item(dl, DRAW_POLYGON, clip) : NULL;
    if (!it)
        return -1;
    it->color = fill;
    it->first = first;
    it->count = n;
    return dl->n_items - 1;
}

int drawlist_disc(DrawList *dl, Vec2 c, float radius, Color fill, Color outline,
                  float outline_width, int clip)
{
    DrawItem *it = new_item(dl, DRAW_DISC, clip);
    if (!it)
        return -1;
    it->center = c;
    it->radius = radius;
    it->color = fill;
    it->color2 = outline;
    it->width = outline_width;
    return dl->n_items - 1;
}

int drawlist_arrow(DrawList *dl, Vec2 a, Vec2 b, float head_px, Stroke s)
{
    Vec2 ab[2] = {a, b};
    int first = push_points(dl, ab, 2);
    DrawItem *it = first >= 0 ? new_item(dl, DRAW_ARROW, s.clip) : NULL;
    if (!it)
        return -1;
    it->color = s.color;
    it->width = s.width;
    it->dash_on = s.dash_on;
    it->dash_off = s.dash_off;
    it->first = first;
    it->count = 2;
    it->radius = head_px;
    return dl->n_items - 1;
}

int drawlist_text_axes(float angle_deg, Vec2 *ex, Vec2 *ey)
{
    /* quarter turns get exact axes, so upright and vertical labels stay on the pixel grid */
    double quarters = angle_deg / 90.0;
    double k = floor(quarters + 0.5);
    if (fabs(quarters - k) < 1e-6) {
        static const float cs[4] = {1, 0, -1, 0}, sn[4] = {0, 1, 0, -1};
        int q = (int)(((long)k % 4 + 4) % 4);
        *ex = (Vec2){cs[q], -sn[q]};
        *ey = (Vec2){sn[q], cs[q]};
        return 1;
    }
    double r = angle_deg * 3.14159265358979323846 / 180.0;
    *ex = (Vec2){(float)cos(r), (float)-sin(r)};
    *ey = (Vec2){(float)sin(r), (float)cos(r)};
    return 0;
}

/* The left end of the main baseline relative to the anchor point, in the text frame. */
static Vec2 anchor_offset(int anchor, const TextLayout *lay)
{
    int h = anchor & 3, vpart = anchor & 12;
    float ox = h == ANCHOR_HCENTER ? -0.5f * lay->width : h == ANCHOR_RIGHT ? -lay->width : 0.0f;
    /* the line box, not the ink: "-\pi" and "-3\pi/4" anchored alike share a baseline */
    float asc = lay->line_ascent, desc = lay->line_descent;
    float oy = vpart == ANCHOR_TOP       ? asc
               : vpart == ANCHOR_VCENTER ? floorf(0.5f * (asc - desc) + 0.5f)
               : vpart == ANCHOR_BOTTOM  ? -desc
                                         : 0.0f;
    return (Vec2){ox, oy};
}

/* Text-frame point (lx, ly) of an item anchored at `at` with axes ex, ey, in device px. */
static Vec2 frame_point(Vec2 at, Vec2 ex, Vec2 ey, float lx, float ly)
{
    return (Vec2){at.x + lx * ex.x + ly * ey.x, at.y + lx * ex.y + ly * ey.y};
}

/* The box of a layout whose baseline starts at text-frame point o of item `it`. */
static TextBox text_box(const DrawItem *it, const TextLayout *lay, Vec2 o)
{
    Vec2 ex, ey;
    drawlist_text_axes(it->angle, &ex, &ey);
    TextBox b = {.width = lay->width,
                 .ascent = lay->ascent,
                 .descent = lay->descent,
                 .line_ascent = lay->line_ascent,
                 .line_descent = lay->line_descent};
    b.baseline = frame_point(it->center, ex, ey, o.x, o.y);
    b.top_left = frame_point(it->center, ex, ey, o.x, o.y - lay->ascent);
    b.bounds = (Rect){b.top_left.x, b.top_left.y, b.top_left.x, b.top_left.y};
    /* the hull of the four corners */
    for (int k = 1; k < 4; k++) {
        Vec2 c = frame_point(it->center, ex, ey, o.x + (k & 1 ? lay->width : 0.0f),
                             o.y + (k & 2 ? lay->descent : -lay->ascent));
        b.bounds.x0 = fminf(b.bounds.x0, c.x), b.bounds.x1 = fmaxf(b.bounds.x1, c.x);
        b.bounds.y0 = fminf(b.bounds.y0, c.y), b.bounds.y1 = fmaxf(b.bounds.y1, c.y);
    }
    return b;
}

/* Copy a layout's glyphs into the pool for `it`, moved by the anchor offset o. */
static int push_glyphs(DrawList *dl, DrawItem *it, const TextLayout *lay, Vec2 o)
{
    if (grow((void **)&dl->glyphs, &dl->cap_glyphs, dl->n_glyphs + lay->n, sizeof(DrawGlyph)))
        return -ENOMEM;
    it->glyph_first = dl->n_glyphs;
    it->glyph_count = lay->n;
    for (int i = 0; i < lay->n; i++) {
        const GlyphPlacement *g = &lay->glyphs[i];
        /* the renderer adds the bitmap bearing to these sums, as it did to o + g before */
        dl->glyphs[dl->n_glyphs++] = (DrawGlyph){.cp = g->cp,
                                                 .glyph = g->glyph,
                                                 .face = g->face,
                                                 .pixel_size = g->pixel_size,
                                                 .x = o.x + g->x,
                                                 .y = o.y + g->y};
    }
    if (grow((void **)&dl->rules, &dl->cap_rules, dl->n_rules + lay->n_rules, sizeof(DrawRule)))
        return -ENOMEM;
    it->rule_first = dl->n_rules;
    it->rule_count = lay->n_rules;
    for (int i = 0; i < lay->n_rules; i++) {
        const RulePlacement *r = &lay->rules[i];
        dl->rules[dl->n_rules++] = (DrawRule){o.x + r->x, o.y + r->y, r->w, r->h};
    }
    return 0;
}

/* Lay out the markup of text item `it` once and store its glyphs and box. */
static int measure_text(DrawList *dl, DrawItem *it, Font *font, const char *markup)
{
    TextLayout lay;
    memset(&lay, 0, sizeof lay);
    it->glyph_first = dl->n_glyphs;
    it->rule_first = dl->n_rules;
    if (font && it->size > 0.0f)
        it->text_error = font_layout(font, markup, it->size, it->font, &lay);
    if (it->text_error == -ENOMEM)
        return -ENOMEM;
    Vec2 o = anchor_offset(it->anchor, &lay);
    int rc = push_glyphs(dl, it, &lay, o);
    it->box = text_box(it, &lay, o);
    font_layout_free(&lay);
    return rc;
}

int drawlist_text(DrawList *dl, Font *font, const char *markup, Vec2 at, float size_px, int anchor,
                  int face, float angle_deg, Color color, int clip)
{
    int len = (int)strlen(markup) + 1;
    if (dl->oom || grow((void **)&dl->text, &dl->cap_text, dl->n_text + len, 1)) {
        dl->oom = 1;
        return -1;
    }
    memcpy(dl->text + dl->n_text, markup, (size_t)len);
    DrawItem *it = new_item(dl, DRAW_TEXT, clip);
    if (!it)
        return -1;
    it->text_off = dl->n_text;
    dl->n_text += len;
    it->center = at;
    it->size = size_px;
    it->anchor = anchor;
    it->font = (face & FONT_BOLD) | dl->font_family;
    it->angle = angle_deg;
    it->color = color;
    if (measure_text(dl, it, font, dl->text + it->text_off) < 0) {
        dl->oom = 1;
        return -1;
    }
    return dl->n_items - 1;
}

static const char *kind_name(DrawKind k)
{
    static const char *names[] = {"polyline", "polygon", "disc", "arrow", "text"};
    return (unsigned)k < sizeof names / sizeof names[0] ? names[k] : "?";
}

void drawlist_dump(const DrawList *dl, FILE *out)
{
    fprintf(out, "drawlist %dx%d items=%d\n", dl->width, dl->height, dl->n_items);
    for (int i = 0; i < dl->n_items; i++) {
        const DrawItem *it = &dl->items[i];
        fprintf(out, "%4d %-8s clip=%d rgba=(%.3f %.3f %.3f %.3f) w=%.2f", i, kind_name(it->kind),
                it->clip, it->color.r, it->color.g, it->color.b, it->color.a, it->width);
        if (it->kind == DRAW_TEXT)
            fprintf(out,
                    " at=(%.1f %.1f) size=%.1f box=(%.1f %.1f %.1f %.1f) glyphs=%d rules=%d err=%d \"%s\"",
                    it->center.x, it->center.y, it->size, it->box.bounds.x0, it->box.bounds.y0,
                    it->box.bounds.x1, it->box.bounds.y1, it->glyph_count, it->rule_count,
                    it->text_error,
                    dl->text + it->text_off);
        else if (it->kind == DRAW_DISC)
            fprintf(out, " c=(%.1f %.1f) r=%.2f", it->center.x, it->center.y, it->radius);
        else
            fprintf(out, " n=%d p0=(%.1f %.1f)", it->count, dl->pts[it->first].x,
                    dl->pts[it->first].y);
        fputc('\n', out);
    }
}

/* FNV-1a over a byte range, continuing from h. */
static uint64_t fnv(uint64_t h, const void *data, size_t n)
{
    const unsigned char *p = data;
    for (size_t i = 0; i < n; i++) {
        h ^= p[i];
        h *= 1099511628211ull;
    }
    return h;
}

uint64_t drawlist_digest(const DrawList *dl)
{
    uint64_t h = 1469598103934665603ull;
    h = fnv(h, &dl->width, sizeof dl->width);
    h = fnv(h, &dl->height, sizeof dl->height);
    h = fnv(h, &dl->background, sizeof dl->background);
    /* items are memset before being filled, so padding bytes are zero and hash stably */
    h = fnv(h, dl->items, (size_t)dl->n_items * sizeof(DrawItem));
    h = fnv(h, dl->pts, (size_t)dl->n_pts * sizeof(Vec2));
    h = fnv(h, dl->alphas, (size_t)dl->n_alphas * sizeof(float));
    h = fnv(h, dl->text, (size_t)dl->n_text);
    h = fnv(h, dl->clips, (size_t)dl->n_clips * sizeof(Rect));
    h = fnv(h, dl->glyphs, (size_t)dl->n_glyphs * sizeof(DrawGlyph));
    h = fnv(h, dl->rules, (size_t)dl->n_rules * sizeof(DrawRule));
    return h;
}
