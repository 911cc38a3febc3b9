/* test_drawlist.c - the plain-data draw list of src/visual/drawlist.c: each add function stores
 * what it was given, degenerate shapes are refused, clear keeps the allocations, the digest sees
 * every field and only the content, and the dump names every item. Text is laid out with the
 * real font (its measurements are checked in test_textbox.c). */
#include "check.h"
#include "fonttest.h"
#include "text/font.h"
#include "visual/drawlist.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

static const Color RED = {1, 0, 0, 1}, BLUE = {0, 0, 1, 0.5f}, WHITE = {1, 1, 1, 1};

static Font *font; /* DejaVu, for the text items */

static int same_color(Color a, Color b)
{
    return a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a;
}

/* A list with one item of every kind, two clips and text in the pool (deterministic). */
static void build_reference(DrawList *dl)
{
    drawlist_init(dl, 320, 200, WHITE);
    int c0 = drawlist_add_clip(dl, (Rect){10, 20, 300, 180});
    drawlist_add_clip(dl, (Rect){0, 0, 160, 100});
    Vec2 line[3] = {{1, 2}, {50, 60}, {100, 20}};
    float fade[3] = {0, 0.5f, 1};
    drawlist_polyline(dl, line, fade, 3,
                      (Stroke){.color = RED, .width = 2, .dash_on = 6, .dash_off = 3, .clip = c0});
    Vec2 tri[3] = {{10, 10}, {40, 10}, {25, 35}};
    drawlist_polygon(dl, tri, 3, BLUE, 1);
    drawlist_disc(dl, (Vec2){80, 90}, 7, RED, BLUE, 1.5f, -1);
    drawlist_arrow(dl, (Vec2){5, 5}, (Vec2){60, 70}, 9,
                   (Stroke){.color = BLUE, .width = 1.5f, .clip = -1});
    drawlist_text(dl, font, "x_{max} = 3", (Vec2){150, 40}, 14, ANCHOR_HCENTER | ANCHOR_TOP,
                  FONT_BOLD, 90, RED, 0);
    Vec2 plain[2] = {{0, 0}, {319, 199}};
    drawlist_polyline(dl, plain, NULL, 2, (Stroke){.color = RED, .width = 1, .clip = -1});
}

static void test_adds(void)
{
    DrawList dl;
    drawlist_init(&dl, 64, 48, BLUE);
    CHECK("init: size, background, empty", dl.width == 64 && dl.height == 48 &&
                                               same_color(dl.background, BLUE) && dl.n_items == 0 &&
                                               dl.n_pts == 0);
    int c0 = drawlist_add_clip(&dl, (Rect){1, 2, 30, 40});
    int c1 = drawlist_add_clip(&dl, (Rect){5, 6, 7, 8});
    CHECK("clip: indices 0, 1 in order", c0 == 0 && c1 == 1 && dl.n_clips == 2);
    CHECK("clip: rectangle stored",
          dl.clips[1].x0 == 5 && dl.clips[1].y0 == 6 && dl.clips[1].x1 == 7 && dl.clips[1].y1 == 8);

    /* polyline without alphas */
    Vec2 p[4] = {{1, 2}, {3, 4}, {5, 6}, {7, 8}};
    int i0 = drawlist_polyline(
        &dl, p, NULL, 4,
        (Stroke){.color = RED, .width = 2.5f, .dash_on = 4, .dash_off = 2, .clip = c1});
    p[0].x = 99; /* the list holds a copy */
    const DrawItem *it = &dl.items[0];
    CHECK("polyline: index 0", i0 == 0 && dl.n_items == 1);
    CHECK("polyline: kind, colour, width, dashes",
          it->kind == DRAW_POLYLINE && same_color(it->color, RED) && it->width == 2.5f &&
              it->dash_on == 4 && it->dash_off == 2);
    CHECK("polyline: clip index stored", it->clip == c1);
    CHECK("polyline: points copied", it->count == 4 && it->first == 0 && dl.n_pts == 4 &&
                                         dl.pts[0].x == 1 && dl.pts[0].y == 2 && dl.pts[3].x == 7 &&
                                         dl.pts[3].y == 8);
    CHECK("polyline: no alphas -> alpha_first -1", it->alpha_first == -1 && dl.n_alphas == 0);

    /* polyline with alphas */
    float a[3] = {0.25f, 0.5f, 1};
    Vec2 q[3] = {{10, 11}, {12, 13}, {14, 15}};
    int i1 = drawlist_polyline(&dl, q, a, 3, (Stroke){.color = BLUE, .width = 1, .clip = -1});
    a[0] = 7;
    it = &dl.items[1];
    CHECK("polyline+alpha: index 1, appended points", i1 == 1 && it->first == 4 && it->count == 3 &&
                                                          dl.n_pts == 7 && dl.pts[4].x == 10 &&
                                                          dl.pts[6].y == 15);
    CHECK("polyline+alpha: alphas copied",
          it->alpha_first == 0 && dl.n_alphas == 3 && dl.alphas[0] == 0.25f && dl.alphas[2] == 1);
    CHECK("polyline+alpha: clip -1 stored", it->clip == -1);

    /* degenerate shapes */
    int n_items = dl.n_items, n_pts = dl.n_pts;
    CHECK("polyline: 1 point refused",
          drawlist_polyline(&dl, q, NULL, 1, (Stroke){.width = 1, .clip = -1}) == -1);
    CHECK("polyline: 0 points refused",
          drawlist_polyline(&dl, q, NULL, 0, (Stroke){.width = 1, .clip = -1}) == -1);
    CHECK("polygon: 2 points refused", drawlist_polygon(&dl, q, 2, RED, -1) == -1);
    CHECK("refused shapes add nothing",
          dl.n_items == n_items && dl.n_pts == n_pts && dl.n_alphas == 3 && !dl.oom);

    /* polygon */
    Vec2 tri[3] = {{0, 0}, {10, 0}, {0, 10}};
    int i2 = drawlist_polygon(&dl, tri, 3, BLUE, c0);
    tri[1].x = -5;
    it = &dl.items[2];
    CHECK("polygon: kind, fill, clip",
          i2 == 2 && it->kind == DRAW_POLYGON && same_color(it->color, BLUE) && it->clip == c0);
    CHECK("polygon: points copied", it->first == 7 && it->count == 3 && dl.pts[8].x == 10 &&
                                        dl.pts[9].y == 10 && it->alpha_first == -1);

    /* disc */
    int i3 = drawlist_disc(&dl, (Vec2){20, 30}, 4.5f, RED, BLUE, 1.25f, c1);
    it = &dl.items[3];
    CHECK("disc: centre, radius, fill, outline, width, clip",
          i3 == 3 && it->kind == DRAW_DISC && it->center.x == 20 && it->center.y == 30 &&
              it->radius == 4.5f && same_color(it->color, RED) && same_color(it->color2, BLUE) &&
              it->width == 1.25f && it->clip == c1);
    CHECK("disc: uses no points", it->count == 0 && dl.n_pts == 10);

    /* arrow */
    int i4 = drawlist_arrow(
        &dl, (Vec2){1, 1}, (Vec2){9, 5}, 6,
        (Stroke){.color = BLUE, .width = 2, .dash_on = 3, .dash_off = 1, .clip = -1});
    it = &dl.items[4];
    CHECK("arrow: two points a, b", i4 == 4 && it->kind == DRAW_ARROW && it->count == 2 &&
                                        dl.pts[it->first].x == 1 && dl.pts[it->first + 1].x == 9 &&
                                        dl.pts[it->first + 1].y == 5);
    CHECK("arrow: head length, stroke", it->radius == 6 && it->width == 2 && it->dash_on == 3 &&
                                            it->dash_off == 1 && same_color(it->color, BLUE));

    /* text */
    char label[] = "\\theta_0 = 1";
    int i5 = drawlist_text(&dl, font, label, (Vec2){32, 24}, 13, ANCHOR_RIGHT | ANCHOR_BOTTOM,
                           FONT_BOLD, 90, RED, c0);
    label[0] = 'X';
    int i6 = drawlist_text(&dl, font, "second", (Vec2){1, 2}, 10, 0, FONT_REGULAR, 0, BLUE, -1);
    it = &dl.items[5];
    const DrawItem *it2 = &dl.items[6];
    CHECK("text: anchor point, size, anchor, font, angle, colour, clip",
          i5 == 5 && it->kind == DRAW_TEXT && it->center.x == 32 && it->center.y == 24 &&
              it->size == 13 && it->anchor == (ANCHOR_RIGHT | ANCHOR_BOTTOM) &&
              it->font == FONT_BOLD && it->angle == 90 && same_color(it->color, RED) &&
              it->clip == c0);
    CHECK("text: markup copied into the pool", !strcmp(dl.text + it->text_off, "\\theta_0 = 1"));
    CHECK("text: NUL-terminated, next label right after",
          i6 == 6 && dl.text[it->text_off + 12] == 0 && it2->text_off == it->text_off + 13 &&
              !strcmp(dl.text + it2->text_off, "second") && dl.n_text == 13 + 7);
    CHECK("text: empty markup is a valid label",
          drawlist_text(&dl, font, "", (Vec2){0, 0}, 10, 0, 0, 0, RED, -1) == 7 &&
              dl.text[dl.items[7].text_off] == 0);
    CHECK("text: laid out when added, glyphs contiguous in the pool",
          it->glyph_first == 0 && it->glyph_count == 6 && it2->glyph_first == 6 &&
              it2->glyph_count == 6 && dl.n_glyphs == 12 && it->text_error == 0 &&
              dl.glyphs[0].cp == 0x3B8 && dl.glyphs[11].cp == 'd');
    CHECK("text: measured box", it->box.width > 0 && it->box.ascent > 0 && it2->box.width > 0);
    int i8 = drawlist_text(&dl, font, "a \\bogus b", (Vec2){3, 4}, 10, 0, 0, 0, RED, -1);
    CHECK("text: markup that does not lay out is kept with its code, no glyphs, zero box",
          i8 == 8 && dl.items[8].text_error == -EINVAL && dl.items[8].glyph_count == 0 &&
              dl.items[8].box.width == 0 && dl.items[8].box.top_left.x == 3 &&
              dl.items[8].box.top_left.y == 4 && dl.n_glyphs == 12 &&
              !strcmp(dl.text + dl.items[8].text_off, "a \\bogus b"));
    int i9 = drawlist_text(&dl, NULL, "no font", (Vec2){5, 6}, 10, 0, 0, 0, RED, -1);
    int i10 = drawlist_text(&dl, font, "size 0", (Vec2){5, 6}, 0, 0, 0, 0, RED, -1);
    CHECK("text: without a font or a size it is unmeasured, not an error",
          i9 == 9 && i10 == 10 && dl.items[9].glyph_count == 0 && dl.items[10].glyph_count == 0 &&
              dl.items[9].text_error == 0 && dl.items[10].text_error == 0 &&
              dl.items[9].box.bounds.x0 == 5 && dl.items[9].box.bounds.y1 == 6 &&
              dl.n_glyphs == 12);
    CHECK("no allocation failure", !dl.oom);

    /* many items: growth keeps earlier content */
    for (int k = 0; k < 500; k++)
        drawlist_disc(&dl, (Vec2){(float)k, 0}, 1, RED, RED, 0, -1);
    CHECK("growth: 511 items, earlier ones intact",
          dl.n_items == 511 && dl.items[5].kind == DRAW_TEXT &&
              !strcmp(dl.text + dl.items[5].text_off, "\\theta_0 = 1") &&
              dl.items[510].center.x == 499);
    drawlist_free(&dl);
    CHECK("free: zeroes the struct", dl.items == NULL && dl.pts == NULL && dl.text == NULL &&
                                         dl.n_items == 0 && dl.cap_items == 0);
}

static void test_clear(void)
{
    DrawList dl;
    build_reference(&dl);
    uint64_t before = drawlist_digest(&dl);
    DrawItem *items = dl.items;
    Vec2 *pts = dl.pts;
    int cap_items = dl.cap_items, cap_pts = dl.cap_pts, cap_text = dl.cap_text;
    int cap_clips = dl.cap_clips, cap_alphas = dl.cap_alphas;
    drawlist_clear(&dl);
    CHECK("clear: no items, points, alphas, text or clips", dl.n_items == 0 && dl.n_pts == 0 &&
                                                                dl.n_alphas == 0 &&
                                                                dl.n_text == 0 && dl.n_clips == 0);
    CHECK("clear: keeps the allocations",
          dl.items == items && dl.pts == pts && dl.cap_items == cap_items &&
              dl.cap_pts == cap_pts && dl.cap_text == cap_text && dl.cap_clips == cap_clips &&
              dl.cap_alphas == cap_alphas);
    CHECK("clear: keeps size and background",
          dl.width == 320 && dl.height == 200 && same_color(dl.background, WHITE));
    uint64_t empty = drawlist_digest(&dl);
    CHECK("clear: an empty list digests differently", empty != before);
    drawlist_free(&dl);
    build_reference(&dl);
    drawlist_clear(&dl);
    drawlist_free(&dl);

    /* rebuilding the same content after clear gives the same digest as a fresh list */
    DrawList a, b;
    build_reference(&a);
    drawlist_clear(&a);
    Vec2 junk[5] = {{9, 9}, {8, 8}, {7, 7}, {6, 6}, {5, 5}};
    drawlist_polyline(&a, junk, NULL, 5, (Stroke){.width = 3, .clip = -1});
    drawlist_clear(&a);
    /* refill the cleared list the way build_reference does, without re-initialising */
    int c0 = drawlist_add_clip(&a, (Rect){10, 20, 300, 180});
    drawlist_add_clip(&a, (Rect){0, 0, 160, 100});
    Vec2 line[3] = {{1, 2}, {50, 60}, {100, 20}};
    float fade[3] = {0, 0.5f, 1};
    drawlist_polyline(&a, line, fade, 3,
                      (Stroke){.color = RED, .width = 2, .dash_on = 6, .dash_off = 3, .clip = c0});
    Vec2 tri[3] = {{10, 10}, {40, 10}, {25, 35}};
    drawlist_polygon(&a, tri, 3, BLUE, 1);
    drawlist_disc(&a, (Vec2){80, 90}, 7, RED, BLUE, 1.5f, -1);
    drawlist_arrow(&a, (Vec2){5, 5}, (Vec2){60, 70}, 9,
                   (Stroke){.color = BLUE, .width = 1.5f, .clip = -1});
    drawlist_text(&a, font, "x_{max} = 3", (Vec2){150, 40}, 14, ANCHOR_HCENTER | ANCHOR_TOP,
                  FONT_BOLD, 90, RED, 0);
    Vec2 plain[2] = {{0, 0}, {319, 199}};
    drawlist_polyline(&a, plain, NULL, 2, (Stroke){.color = RED, .width = 1, .clip = -1});
    build_reference(&b);
    CHECK("digest: a refilled list equals a fresh one (stale capacity is not hashed)",
          drawlist_digest(&a) == drawlist_digest(&b) && drawlist_digest(&b) == before);
    drawlist_free(&a);
    drawlist_free(&b);
}

/* A deep copy of src into dst (same counts; capacities = counts). */
static void copy_list(DrawList *dst, const DrawList *src)
{
    *dst = *src;
    dst->items = malloc((size_t)(src->n_items + 1) * sizeof(DrawItem));
    dst->pts = malloc((size_t)(src->n_pts + 1) * sizeof(Vec2));
    dst->alphas = malloc((size_t)(src->n_alphas + 1) * sizeof(float));
    dst->text = malloc((size_t)src->n_text + 1);
    dst->clips = malloc((size_t)(src->n_clips + 1) * sizeof(Rect));
    dst->glyphs = malloc((size_t)(src->n_glyphs + 1) * sizeof(DrawGlyph));
    memcpy(dst->items, src->items, (size_t)src->n_items * sizeof(DrawItem));
    memcpy(dst->pts, src->pts, (size_t)src->n_pts * sizeof(Vec2));
    memcpy(dst->alphas, src->alphas, (size_t)src->n_alphas * sizeof(float));
    memcpy(dst->text, src->text, (size_t)src->n_text);
    memcpy(dst->clips, src->clips, (size_t)src->n_clips * sizeof(Rect));
    memcpy(dst->glyphs, src->glyphs, (size_t)src->n_glyphs * sizeof(DrawGlyph));
    dst->cap_items = src->n_items + 1, dst->cap_pts = src->n_pts + 1;
    dst->cap_alphas = src->n_alphas + 1, dst->cap_text = src->n_text + 1;
    dst->cap_clips = src->n_clips + 1, dst->cap_glyphs = src->n_glyphs + 1;
}

/* Change one field of item i. */
typedef void (*Mutate)(DrawItem *it);
static void m_kind(DrawItem *it)
{
    it->kind = it->kind == DRAW_TEXT ? DRAW_DISC : DRAW_TEXT;
}
static void m_clip(DrawItem *it)
{
    it->clip += 1;
}
static void m_r(DrawItem *it)
{
    it->color.r += 0.125f;
}
static void m_g(DrawItem *it)
{
    it->color.g += 0.125f;
}
static void m_b(DrawItem *it)
{
    it->color.b += 0.125f;
}
static void m_a(DrawItem *it)
{
    it->color.a -= 0.125f;
}
static void m_color2(DrawItem *it)
{
    it->color2.g += 0.125f;
}
static void m_width(DrawItem *it)
{
    it->width += 0.5f;
}
static void m_dash_on(DrawItem *it)
{
    it->dash_on += 1;
}
static void m_dash_off(DrawItem *it)
{
    it->dash_off += 1;
}
static void m_first(DrawItem *it)
{
    it->first += 1;
}
static void m_count(DrawItem *it)
{
    it->count += 1;
}
static void m_alpha_first(DrawItem *it)
{
    it->alpha_first += 1;
}
static void m_cx(DrawItem *it)
{
    it->center.x += 0.25f;
}
static void m_cy(DrawItem *it)
{
    it->center.y += 0.25f;
}
static void m_radius(DrawItem *it)
{
    it->radius += 0.25f;
}
static void m_text_off(DrawItem *it)
{
    it->text_off += 1;
}
static void m_size(DrawItem *it)
{
    it->size += 1;
}
static void m_anchor(DrawItem *it)
{
    it->anchor ^= ANCHOR_RIGHT;
}
static void m_font(DrawItem *it)
{
    it->font ^= 1;
}
static void m_angle(DrawItem *it)
{
    it->angle += 1;
}
static void m_glyph_first(DrawItem *it)
{
    it->glyph_first += 1;
}
static void m_glyph_count(DrawItem *it)
{
    it->glyph_count += 1;
}
static void m_text_error(DrawItem *it)
{
    it->text_error -= 1;
}
static void m_box_width(DrawItem *it)
{
    it->box.width += 0.5f;
}
static void m_box_top_left(DrawItem *it)
{
    it->box.top_left.y += 0.5f;
}
static void m_box_bounds(DrawItem *it)
{
    it->box.bounds.x1 += 0.5f;
}

static void test_digest(void)
{
    static const struct {
        const char *name;
        Mutate fn;
    } fields[] = {
        {"digest: item kind", m_kind},
        {"digest: item clip", m_clip},
        {"digest: item color.r", m_r},
        {"digest: item color.g", m_g},
        {"digest: item color.b", m_b},
        {"digest: item color.a", m_a},
        {"digest: item color2", m_color2},
        {"digest: item width", m_width},
        {"digest: item dash_on", m_dash_on},
        {"digest: item dash_off", m_dash_off},
        {"digest: item first", m_first},
        {"digest: item count", m_count},
        {"digest: item alpha_first", m_alpha_first},
        {"digest: item center.x", m_cx},
        {"digest: item center.y", m_cy},
        {"digest: item radius", m_radius},
        {"digest: item text_off", m_text_off},
        {"digest: item size", m_size},
        {"digest: item anchor", m_anchor},
        {"digest: item font", m_font},
        {"digest: item angle", m_angle},
        {"digest: item glyph_first", m_glyph_first},
        {"digest: item glyph_count", m_glyph_count},
        {"digest: item text_error", m_text_error},
        {"digest: item box.width", m_box_width},
        {"digest: item box.top_left", m_box_top_left},
        {"digest: item box.bounds", m_box_bounds},
    };
    DrawList ref, again;
    build_reference(&ref);
    build_reference(&again);
    uint64_t h = drawlist_digest(&ref);
    CHECK("digest: equal for equal lists", h == drawlist_digest(&again));
    CHECK("digest: does not change the list", h == drawlist_digest(&ref));
    drawlist_free(&again);

    /* every field of every item */
    for (size_t f = 0; f < sizeof fields / sizeof fields[0]; f++) {
        int all = 1;
        for (int i = 0; i < ref.n_items; i++) {
            DrawList c;
            copy_list(&c, &ref);
            fields[f].fn(&c.items[i]);
            if (drawlist_digest(&c) == h) {
                printf("      item %d: digest unchanged\n", i);
                all = 0;
            }
            drawlist_free(&c);
        }
        CHECK(fields[f].name, all);
    }

    /* the pools and the header */
    DrawList c;
    int ok = 1;
    for (int k = 0; k < ref.n_pts; k++) {
        copy_list(&c, &ref);
        c.pts[k].y += 0.5f;
        ok &= drawlist_digest(&c) != h;
        drawlist_free(&c);
    }
    CHECK("digest: every point", ok);
    ok = 1;
    for (int k = 0; k < ref.n_alphas; k++) {
        copy_list(&c, &ref);
        c.alphas[k] += 0.125f;
        ok &= drawlist_digest(&c) != h;
        drawlist_free(&c);
    }
    CHECK("digest: every alpha", ok && ref.n_alphas == 3);
    ok = 1;
    for (int k = 0; k < ref.n_text; k++) {
        copy_list(&c, &ref);
        c.text[k] ^= 0x20;
        ok &= drawlist_digest(&c) != h;
        drawlist_free(&c);
    }
    CHECK("digest: every text byte", ok && ref.n_text > 0);
    ok = 1;
    for (int k = 0; k < ref.n_clips; k++) {
        copy_list(&c, &ref);
        c.clips[k].x1 -= 1;
        ok &= drawlist_digest(&c) != h;
        drawlist_free(&c);
    }
    CHECK("digest: every clip rectangle", ok);
    ok = 1;
    for (int k = 0; k < ref.n_glyphs; k++) {
        copy_list(&c, &ref);
        c.glyphs[k].x += 1;
        ok &= drawlist_digest(&c) != h;
        c.glyphs[k].x -= 1, c.glyphs[k].glyph ^= 1;
        ok &= drawlist_digest(&c) != h;
        drawlist_free(&c);
    }
    CHECK("digest: every glyph", ok && ref.n_glyphs == 8);
    copy_list(&c, &ref);
    c.width++;
    ok = drawlist_digest(&c) != h;
    c.width--, c.height--;
    ok &= drawlist_digest(&c) != h;
    c.height++, c.background.b = 0.5f;
    ok &= drawlist_digest(&c) != h;
    drawlist_free(&c);
    CHECK("digest: width, height, background", ok);
    copy_list(&c, &ref);
    c.n_items--;
    CHECK("digest: dropping the last item", drawlist_digest(&c) != h);
    drawlist_free(&c);

    /* order matters (painter's algorithm) */
    DrawList x, y;
    drawlist_init(&x, 10, 10, WHITE);
    drawlist_init(&y, 10, 10, WHITE);
    drawlist_disc(&x, (Vec2){1, 1}, 1, RED, RED, 0, -1);
    drawlist_disc(&x, (Vec2){2, 2}, 1, RED, RED, 0, -1);
    drawlist_disc(&y, (Vec2){2, 2}, 1, RED, RED, 0, -1);
    drawlist_disc(&y, (Vec2){1, 1}, 1, RED, RED, 0, -1);
    CHECK("digest: item order matters", drawlist_digest(&x) != drawlist_digest(&y));
    drawlist_free(&x);
    drawlist_free(&y);
    drawlist_free(&ref);
}

static void test_dump(void)
{
    DrawList dl;
    build_reference(&dl);
    char *buf = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&buf, &len);
    if (!fp) {
        CHECK("dump: open_memstream", 0);
        drawlist_free(&dl);
        return;
    }
    drawlist_dump(&dl, fp);
    fclose(fp);
    int lines = 0;
    for (size_t i = 0; i < len; i++)
        lines += buf[i] == '\n';
    CHECK("dump: a header line and one line per item", lines == dl.n_items + 1);
    CHECK("dump: header gives size and count", strstr(buf, "320x200") && strstr(buf, "items=6"));
    CHECK("dump: names every kind", strstr(buf, "polyline") && strstr(buf, "polygon") &&
                                        strstr(buf, "disc") && strstr(buf, "arrow") &&
                                        strstr(buf, "text"));
    CHECK("dump: shows the label markup", strstr(buf, "\"x_{max} = 3\"") != NULL);
    CHECK("dump: shows the disc centre and radius", strstr(buf, "c=(80.0 90.0) r=7.00") != NULL);
    CHECK("dump: shows point counts", strstr(buf, "n=3 p0=(1.0 2.0)") && strstr(buf, "n=2"));
    /* each item line starts with its index */
    int indexed = 1;
    for (int i = 0; i < dl.n_items; i++) {
        char tag[32];
        snprintf(tag, sizeof tag, "\n%4d ", i);
        indexed &= strstr(buf, tag) != NULL;
    }
    CHECK("dump: every item index appears", indexed);
    free(buf);
    drawlist_free(&dl);
}

int main(void)
{
    if (!fonttest_open(&font))
        return check_exit();
    test_adds();
    test_clear();
    test_digest();
    test_dump();
    font_close(&font);
    return check_exit();
}
