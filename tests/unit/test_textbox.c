/* test_textbox.c - text measured in the visual stage: drawlist_text lays a label out once, and
 * the item's box and glyphs are what the font says for its markup (plain text, sub- and
 * superscripts, Greek from the markup), while the box sits where the anchor puts it for every
 * anchor, upright, vertical and tilted. Oracles: font_layout, FreeType's own advances and glyph
 * indices, and the coverage bitmaps the renderer will draw (font_glyph). */
#include "check.h"
#include "fonttest.h"
#include "text/font_layout.h"
#include "visual/drawlist.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <ft2build.h> /* FreeType, as an independent oracle for advances and glyph indices */
#include FT_FREETYPE_H

static Font *font;
static FT_Library oracle_lib;
static FT_Face oracle_face[4]; /* DejaVu Sans, Bold, Oblique, Bold Oblique: face indices 0-3 */

/* A label with what is known about it. */
typedef struct Sample {
    const char *markup;
    float size; /* px */
    int face;
    int plain;         /* one size, no scripts: FreeType's advances give the width */
    uint32_t cp[2];    /* the code points of glyphs 0 and 1 */
    float script_y[2]; /* baseline shift of glyph 1 and the last glyph, px (y down) */
    int script_px[2];  /* their pixel sizes */
} Sample;

static const Sample samples[] = {
    {"Energy E", 16, FONT_REGULAR, 1, {'E', 'n'}, {0, 0}, {16, 16}},
    {"AV Wave", 20, FONT_BOLD, 1, {'A', 'V'}, {0, 0}, {20, 20}},
    /* 16 px: scripts at round(0.7 * 16) = 11 px, down round(0.2 * 16) = 3, up round(0.4 * 16) = 6
     */
    {"x_{max}^2", 16, FONT_REGULAR, 0, {'x', 'm'}, {3, -6}, {11, 11}},
    {"v^{-1}", 16, FONT_REGULAR, 0, {'v', 0x2212}, {-6, -6}, {11, 11}},
    {"\\theta_0 = \\pi", 16, FONT_REGULAR, 0, {0x3B8, '0'}, {3, 0}, {11, 16}},
    {"\\omega\\Delta", 14, FONT_BOLD, 1, {0x3C9, 0x394}, {0, 0}, {14, 14}},
};
#define N_SAMPLES ((int)(sizeof samples / sizeof samples[0]))

/* The first glyph's pen is where the main baseline starts: the layout puts it at x = 0, y = 0,
 * so the text-frame offset the anchor gave is the first glyph's pen. */
static Vec2 baseline_offset(const DrawList *dl, const DrawItem *it)
{
    const DrawGlyph *g = &dl->glyphs[it->glyph_first];
    return (Vec2){g->x, g->y};
}

/* The plain string's width from FreeType: unhinted advances plus unfitted kerning, in px. */
static double oracle_width(const Sample *s, const DrawList *dl, const DrawItem *it)
{
    double pen = 0;
    for (int i = 0; i < it->glyph_count; i++) {
        /* each glyph in its own face (italic letters are in the oblique one) */
        FT_Face fc = oracle_face[dl->glyphs[it->glyph_first + i].face & 3];
        FT_Set_Pixel_Sizes(fc, 0, (FT_UInt)(s->size + 0.5f));
        const DrawGlyph *g = &dl->glyphs[it->glyph_first + i];
        if (i > 0 && dl->glyphs[it->glyph_first + i - 1].face == g->face) {
            FT_Vector k = {0, 0};
            FT_Get_Kerning(fc, dl->glyphs[it->glyph_first + i - 1].glyph, g->glyph,
                           FT_KERNING_UNFITTED, &k);
            pen += k.x / 64.0;
        }
        FT_Load_Glyph(fc, g->glyph, FT_LOAD_NO_HINTING);
        pen += fc->glyph->linearHoriAdvance / 65536.0;
    }
    return pen;
}

/* Ink ascent and descent from the bitmaps the renderer draws, around the main baseline. */
static void bitmap_extent(const DrawList *dl, const DrawItem *it, float *ascent, float *descent)
{
    Vec2 o = baseline_offset(dl, it);
    *ascent = *descent = -1e9f;
    for (int i = 0; i < it->glyph_count; i++) {
        const DrawGlyph *g = &dl->glyphs[it->glyph_first + i];
        GlyphBitmap bm;
        if (font_glyph(font, g->face, g->glyph, g->pixel_size, &bm) < 0 || bm.rows == 0 ||
            bm.width == 0)
            continue;
        float y = g->y - o.y; /* the glyph's baseline below the main one */
        *ascent = fmaxf(*ascent, (float)bm.top - y);
        *descent = fmaxf(*descent, (float)(bm.rows - bm.top) + y);
    }
}

/* Box and glyphs of a label at LEFT | BASELINE, upright, against the font. */
static void check_sample(const Sample *s)
{
    char name[160];
    DrawList dl;
    drawlist_init(&dl, 400, 200, (Color){1, 1, 1, 1});
    drawlist_text(&dl, font, s->markup, (Vec2){100.25f, 60.5f}, s->size,
                  ANCHOR_LEFT | ANCHOR_BASELINE, s->face, 0, (Color){0, 0, 0, 1}, -1);
    const DrawItem *it = &dl.items[0];
    TextLayout lay;
    int rc = font_layout(font, s->markup, s->size, s->face, &lay);
    snprintf(name, sizeof name, "\"%s\": laid out when added, as font_layout lays it out",
             s->markup);
    int ok = rc == 0 && !dl.oom && it->text_error == 0 && it->glyph_count == lay.n && lay.n >= 2;
    for (int i = 0; ok && i < lay.n; i++) {
        const DrawGlyph *g = &dl.glyphs[it->glyph_first + i];
        const GlyphPlacement *p = &lay.glyphs[i];
        ok = g->cp == p->cp && g->glyph == p->glyph && g->face == p->face &&
             g->pixel_size == p->pixel_size && g->x == p->x && g->y == p->y;
    }
    CHECK(name, ok);
    snprintf(name, sizeof name, "\"%s\": width %.0f, ascent %.0f, descent %.0f as the font says",
             s->markup, it->box.width, it->box.ascent, it->box.descent);
    CHECK(name, rc == 0 && it->box.width == lay.width && it->box.ascent == lay.ascent &&
                    it->box.descent == lay.descent && it->box.width > 0 && it->box.ascent > 0);
    if (!ok) {
        font_layout_free(&lay);
        drawlist_free(&dl);
        return;
    }
    /* the box holds the ink of every bitmap and touches it at the top and the bottom */
    float a, d;
    bitmap_extent(&dl, it, &a, &d);
    snprintf(name, sizeof name, "\"%s\": ascent and descent are the bitmaps' ink extent",
             s->markup);
    CHECK(name, a == it->box.ascent && fmaxf(d, 0) == it->box.descent);
    const DrawGlyph *g = &dl.glyphs[it->glyph_first];
    const DrawGlyph *last = &dl.glyphs[it->glyph_first + it->glyph_count - 1];
    snprintf(name, sizeof name, "\"%s\": code points and glyph indices from the markup", s->markup);
    CHECK(name, g[0].cp == s->cp[0] && g[1].cp == s->cp[1] &&
                    g[0].glyph == FT_Get_Char_Index(oracle_face[g[0].face], g[0].cp) &&
                    g[1].glyph == FT_Get_Char_Index(oracle_face[g[1].face], g[1].cp));
    snprintf(name, sizeof name, "\"%s\": script shifts and sizes", s->markup);
    CHECK(name, g[1].y - g[0].y == s->script_y[0] && last->y - g[0].y == s->script_y[1] &&
                    g[1].pixel_size == s->script_px[0] && last->pixel_size == s->script_px[1]);
    if (s->plain) {
        /* each advance is kept to 1/128 px (26.6, rounded) and the sum rounded to a pixel */
        double want = oracle_width(s, &dl, it);
        snprintf(name, sizeof name, "\"%s\": width = FreeType's advances and kerning", s->markup);
        CHECK_NEAR(name, it->box.width, want, 0.5 + it->glyph_count / 128.0);
    }
    font_layout_free(&lay);
    drawlist_free(&dl);
}

/* Where the anchor point sits in the box, from its top-left corner, in the text frame. */
static Vec2 anchor_in_box(int anchor, const TextBox *b)
{
    int h = anchor & 3, v = anchor & 12;
    float u = h == ANCHOR_HCENTER ? 0.5f * b->width : h == ANCHOR_RIGHT ? b->width : 0.0f;
    /* vertical anchors use the line box: the face's ascender and descender (or the ink) */
    float w = v == ANCHOR_TOP       ? b->ascent - b->line_ascent
              : v == ANCHOR_VCENTER ? b->ascent - floorf(0.5f * (b->line_ascent - b->line_descent) + 0.5f)
              : v == ANCHOR_BOTTOM  ? b->ascent + b->line_descent
                                    : b->ascent;
    return (Vec2){u, w};
}

/* Text-frame point (u, v) from the box's top-left corner, in device px. */
static Vec2 box_point(const TextBox *b, Vec2 ex, Vec2 ey, float u, float v)
{
    return (Vec2){b->top_left.x + u * ex.x + v * ey.x, b->top_left.y + u * ex.y + v * ey.y};
}

/* The item's box is consistent with its anchor, axes and glyphs. */
static int box_consistent(const DrawList *dl, const DrawItem *it, const TextLayout *lay)
{
    /* coordinates near 100 px after a few float operations: rounding stays far below 1e-3 px */
    const float tol = 1e-3f;
    const TextBox *b = &it->box;
    Vec2 ex, ey;
    drawlist_text_axes(it->angle, &ex, &ey);
    Vec2 in = anchor_in_box(it->anchor, b);
    Vec2 at = box_point(b, ex, ey, in.x, in.y);
    Vec2 base = box_point(b, ex, ey, 0, b->ascent);
    int ok = fabsf(at.x - it->center.x) <= tol && fabsf(at.y - it->center.y) <= tol &&
             fabsf(base.x - b->baseline.x) <= tol && fabsf(base.y - b->baseline.y) <= tol &&
             b->width == lay->width && b->ascent == lay->ascent && b->descent == lay->descent;
    /* the bounds are the hull of the four corners */
    Rect hull = {INFINITY, INFINITY, -INFINITY, -INFINITY};
    for (int k = 0; k < 4; k++) {
        Vec2 c = box_point(b, ex, ey, k & 1 ? b->width : 0, k & 2 ? b->ascent + b->descent : 0);
        hull.x0 = fminf(hull.x0, c.x), hull.y0 = fminf(hull.y0, c.y);
        hull.x1 = fmaxf(hull.x1, c.x), hull.y1 = fmaxf(hull.y1, c.y);
    }
    ok &= fabsf(hull.x0 - b->bounds.x0) <= tol && fabsf(hull.y0 - b->bounds.y0) <= tol &&
          fabsf(hull.x1 - b->bounds.x1) <= tol && fabsf(hull.y1 - b->bounds.y1) <= tol;
    /* the glyphs are the layout's, moved by the baseline's offset from the anchor point */
    Vec2 o = {-in.x, b->ascent - in.y};
    for (int i = 0; ok && i < lay->n; i++) {
        const DrawGlyph *g = &dl->glyphs[it->glyph_first + i];
        ok = g->x - o.x == lay->glyphs[i].x && g->y - o.y == lay->glyphs[i].y;
    }
    return ok && it->glyph_count == lay->n;
}

/* Every anchor at four angles: the box lands where the anchor says. */
static void test_anchors(void)
{
    static const int h[3] = {ANCHOR_LEFT, ANCHOR_HCENTER, ANCHOR_RIGHT};
    static const int v[4] = {ANCHOR_BASELINE, ANCHOR_TOP, ANCHOR_VCENTER, ANCHOR_BOTTOM};
    static const float angles[4] = {0, 90, -90, 30};
    for (int s = 0; s < N_SAMPLES; s++) {
        TextLayout lay;
        if (font_layout(font, samples[s].markup, samples[s].size, samples[s].face, &lay) < 0)
            continue;
        DrawList dl;
        drawlist_init(&dl, 400, 200, (Color){1, 1, 1, 1});
        for (int k = 0; k < 4; k++)
            for (int i = 0; i < 3; i++)
                for (int j = 0; j < 4; j++)
                    drawlist_text(&dl, font, samples[s].markup, (Vec2){150.5f + i, 80.25f - j},
                                  samples[s].size, h[i] | v[j], samples[s].face, angles[k],
                                  (Color){0, 0, 0, 1}, -1);
        int ok = dl.n_items == 48 && !dl.oom;
        for (int n = 0; ok && n < dl.n_items; n++)
            ok = box_consistent(&dl, &dl.items[n], &lay);
        char name[160];
        snprintf(name, sizeof name, "\"%s\": 12 anchors x 4 angles, box consistent with each",
                 samples[s].markup);
        CHECK(name, ok);
        font_layout_free(&lay);
        drawlist_free(&dl);
    }
    /* upright text: the box edges are exactly where the anchor says */
    DrawList dl;
    drawlist_init(&dl, 400, 200, (Color){1, 1, 1, 1});
    drawlist_text(&dl, font, "x_{max}^2", (Vec2){50, 40}, 16, ANCHOR_RIGHT | ANCHOR_BOTTOM,
                  FONT_REGULAR, 0, (Color){0, 0, 0, 1}, -1);
    drawlist_text(&dl, font, "x_{max}^2", (Vec2){50, 40}, 16, ANCHOR_HCENTER | ANCHOR_TOP,
                  FONT_REGULAR, 0, (Color){0, 0, 0, 1}, -1);
    const TextBox *a = &dl.items[0].box, *b = &dl.items[1].box;
    CHECK("RIGHT|BOTTOM: the line box's bottom-right corner is the anchor point",
          a->bounds.x1 == 50 && a->bounds.y1 == 40 - a->line_descent + a->descent &&
              a->top_left.x == a->bounds.x0 &&
              a->bounds.y1 - a->bounds.y0 == a->ascent + a->descent &&
              a->baseline.y == 40 - a->line_descent);
    CHECK("HCENTER|TOP: the line box hangs from the anchor, centred on it",
          b->bounds.y0 == 40 + b->line_ascent - b->ascent && b->bounds.x0 + 0.5f * b->width == 50 &&
              b->baseline.y == 40 + b->line_ascent && b->bounds.x1 - b->bounds.x0 == b->width);
    drawlist_free(&dl);
}

int main(void)
{
    if (!fonttest_open(&font))
        return check_exit();
    static const char *files[4] = {"DejaVuSans.ttf", "DejaVuSans-Bold.ttf",
                                   "DejaVuSans-Oblique.ttf", "DejaVuSans-BoldOblique.ttf"};
    const char *dir = getenv("MECHANIM_FONT_DIR");
    char path[1024];
    int ok = FT_Init_FreeType(&oracle_lib) == 0;
    for (int i = 0; ok && i < 4; i++) {
        snprintf(path, sizeof path, "%s/%s", dir && *dir ? dir : "/usr/share/fonts/truetype/dejavu",
                 files[i]);
        ok = FT_New_Face(oracle_lib, path, 0, &oracle_face[i]) == 0;
    }
    if (CHECK("oracle: FreeType opens both faces", ok)) {
        for (int s = 0; s < N_SAMPLES; s++)
            check_sample(&samples[s]);
        test_anchors();
    }
    for (int i = 0; i < 4; i++)
        if (oracle_face[i])
            FT_Done_Face(oracle_face[i]);
    if (oracle_lib)
        FT_Done_FreeType(oracle_lib);
    font_close(&font);
    return check_exit();
}
