/* test_render.c - renderer pixels on hand-made draw lists: colours, orientation, AA edges, clips,
 * dashes, joins that must not double-blend, discs, arrows, polygons, text, determinism, speed.
 * argv[1] picks the backend ("osmesa", "egl"; default auto); GALLIUM_DRIVER=softpipe works too.
 * With MECHANIM_RENDER_PNG=path it also writes a sample 640x360 figure there for a look. */
#include <errno.h>
#include <math.h>
#include <png.h> /* the optional sample-figure PNG */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "check.h"
#include "core/image.h"
#include "render/renderer.h"
#include "text/font_layout.h"
#include "visual/drawlist.h"

static const Color WHITE = {1, 1, 1, 1}, RED = {1, 0, 0, 1}, BLUE = {0, 0, 1, 1},
                   GREEN = {0, 0.5f, 0, 1}, BLACK = {0, 0, 0, 1};

static const uint8_t *px(const Image *im, int x, int y)
{
    return image_row(im, y) + 4 * x;
}

static int is_rgb(const Image *im, int x, int y, int r, int g, int b, int tol)
{
    const uint8_t *p = px(im, x, y);
    return abs(p[0] - r) <= tol && abs(p[1] - g) <= tol && abs(p[2] - b) <= tol;
}

static int is_white(const Image *im, int x, int y)
{
    return is_rgb(im, x, y, 255, 255, 255, 0);
}

/* Render dl into a fresh image (caller frees); returns renderer_draw's code. */
static int draw(Renderer *r, const DrawList *dl, Image *im)
{
    if (image_alloc(im, dl->width, dl->height) < 0)
        return -ENOMEM;
    int rc = renderer_draw(r, dl, im);
    if (rc < 0)
        printf("      renderer_draw: %s\n", renderer_last_error(r));
    return rc;
}

static Stroke stroke(Color c, float w)
{
    return (Stroke){c, w, 0, 0, -1};
}

/* A red line near the top-left and a blue disc near the bottom-right: colours and flips. */
static void test_basic(Renderer *r)
{
    DrawList dl;
    drawlist_init(&dl, 200, 100, WHITE);
    Vec2 line[2] = {{10, 20.25f}, {90, 20.25f}}; /* width 3: edges at y 18.75 and 21.75 */
    drawlist_polyline(&dl, line, NULL, 2, stroke(RED, 3));
    drawlist_disc(&dl, (Vec2){160, 75}, 10, BLUE, BLACK, 0, -1);
    Image im;
    CHECK("basic: draw", draw(r, &dl, &im) == 0);
    CHECK("basic: line centre is red", is_rgb(&im, 50, 20, 255, 0, 0, 0));
    CHECK("basic: line opaque", px(&im, 50, 20)[3] == 255);
    CHECK("basic: far from line is background", is_white(&im, 50, 40));
    /* row 18 (centre 18.5) is 0.25 covered, row 21 (21.5) 0.75: green = 255 * (1 - cov) */
    CHECK_NEAR("basic: AA edge row 18 partial", px(&im, 50, 18)[1], 191, 3);
    CHECK_NEAR("basic: AA edge row 21 partial", px(&im, 50, 21)[1], 64, 3);
    CHECK("basic: rows 17 and 22 untouched", is_white(&im, 50, 17) && is_white(&im, 50, 22));
    CHECK("basic: round cap reaches x=8.5 only", is_white(&im, 7, 20) && !is_white(&im, 9, 20));
    CHECK("basic: top-down (mirror row is white)", is_white(&im, 50, 79));
    CHECK("basic: disc centre blue", is_rgb(&im, 160, 75, 0, 0, 255, 0));
    CHECK("basic: disc not mirrored", is_white(&im, 160, 24) && is_white(&im, 39, 75));
    CHECK("basic: outside disc white", is_white(&im, 160, 88) && is_white(&im, 173, 75));
    image_free(&im);
    drawlist_free(&dl);
}

static void test_clip(Renderer *r)
{
    DrawList dl;
    drawlist_init(&dl, 200, 100, WHITE);
    int clip = drawlist_add_clip(&dl, (Rect){40, 0, 120, 60});
    Stroke s = stroke(GREEN, 4);
    s.clip = clip;
    Vec2 a[2] = {{0, 50}, {200, 50}}, b[2] = {{0, 80}, {200, 80}};
    drawlist_polyline(&dl, a, NULL, 2, s);
    drawlist_polyline(&dl, b, NULL, 2, s); /* entirely below the clip */
    Image im;
    CHECK("clip: draw", draw(r, &dl, &im) == 0);
    CHECK("clip: inside drawn", is_rgb(&im, 80, 50, 0, 128, 0, 1));
    CHECK("clip: left of clip empty", is_white(&im, 39, 50) && !is_white(&im, 40, 50));
    CHECK("clip: right of clip empty", is_white(&im, 120, 50) && !is_white(&im, 119, 50));
    CHECK("clip: below clip empty (y flip of scissor)", is_white(&im, 80, 80));
    image_free(&im);
    drawlist_free(&dl);
}

/* Dashes of 10 on / 10 off from s = 0, continuing round a corner at s = 80. */
static void test_dash(Renderer *r)
{
    DrawList dl;
    drawlist_init(&dl, 200, 100, WHITE);
    Vec2 p[3] = {{20, 30}, {100, 30}, {100, 90}};
    Stroke s = stroke(BLACK, 3);
    s.dash_on = 10;
    s.dash_off = 10;
    drawlist_polyline(&dl, p, NULL, 3, s);
    Image im;
    CHECK("dash: draw", draw(r, &dl, &im) == 0);
    int ok_on = 1, ok_off = 1;
    for (int k = 0; k < 4; k++) {
        ok_on &= is_rgb(&im, 20 + 20 * k + 5, 30, 0, 0, 0, 0); /* s = 20k + 5.5 */
        ok_off &= is_white(&im, 20 + 20 * k + 14, 30);         /* s = 20k + 14.5 */
    }
    CHECK("dash: on at s = 20k + 5", ok_on);
    CHECK("dash: gap at s = 20k + 14", ok_off);
    CHECK("dash: first dash ends exactly at s = 10",
          is_rgb(&im, 29, 30, 0, 0, 0, 0) && is_white(&im, 30, 30));
    /* second segment: s = 80 + (y - 30) */
    CHECK("dash: phase continues after the corner (gap at s=95)", is_white(&im, 100, 45));
    CHECK("dash: phase continues after the corner (on at s=105)", is_rgb(&im, 100, 55, 0, 0, 0, 0));
    image_free(&im);
    drawlist_free(&dl);
}

/* Translucent strokes: a sharp join and a dense circle must look uniform (blended once). */
static void test_join(Renderer *r)
{
    DrawList dl;
    drawlist_init(&dl, 200, 100, WHITE);
    Color half = {0, 0, 1, 0.5f};
    Vec2 v[3] = {{110, 80}, {150, 20}, {190, 80}};
    drawlist_polyline(&dl, v, NULL, 3, stroke(half, 6));
    Vec2 ring[200];
    for (int i = 0; i < 200; i++)
        ring[i] = (Vec2){40 + 25 * cosf(0.0314159f * i), 50 + 25 * sinf(0.0314159f * i)};
    drawlist_polyline(&dl, ring, NULL, 200, stroke(half, 8));
    Image im;
    CHECK("join: draw", draw(r, &dl, &im) == 0);
    const uint8_t *mid = px(&im, 130, 50), *join = px(&im, 150, 22);
    CHECK_NEAR("join: mid-segment is 50% blue", mid[0], 127.5, 1);
    CHECK("join: join pixel same as mid-segment", !memcmp(mid, join, 4));
    CHECK("join: where both quads overlap, same as mid-segment", !memcmp(mid, px(&im, 150, 24), 4));
    /* the ring's fully covered band: 25 +- 2.5 px from the centre, pixels all equal */
    int lo = 255, hi = 0;
    for (int y = 20; y < 80; y++)
        for (int x = 10; x < 70; x++) {
            float d = hypotf(x + 0.5f - 40, y + 0.5f - 50);
            if (fabsf(d - 25) < 3.0f) {
                lo = px(&im, x, y)[0] < lo ? px(&im, x, y)[0] : lo;
                hi = px(&im, x, y)[0] > hi ? px(&im, x, y)[0] : hi;
            }
        }
    printf("      dense ring: red channel in fully covered band %d..%d\n", lo, hi);
    CHECK("join: dense 200-point ring uniform (no darker overlaps)", hi - lo <= 2 && lo > 120);
    image_free(&im);
    drawlist_free(&dl);
}

/* On a transparent background polylines take the depth path and the output is straight alpha:
 * the same join and ring checks on the alpha channel, and 300 polylines (stencil wrap). */
static void test_transparent(Renderer *r)
{
    DrawList dl;
    drawlist_init(&dl, 200, 100, (Color){0, 0, 0, 0});
    Color half = {0, 0, 1, 0.5f};
    Vec2 v[3] = {{110, 80}, {150, 20}, {190, 80}};
    drawlist_polyline(&dl, v, NULL, 3, stroke(half, 6));
    Vec2 ring[200];
    for (int i = 0; i < 200; i++)
        ring[i] = (Vec2){40 + 25 * cosf(0.0314159f * i), 50 + 25 * sinf(0.0314159f * i)};
    drawlist_polyline(&dl, ring, NULL, 200, stroke(half, 8));
    for (int i = 0; i < 300; i++) { /* short translucent ticks along the bottom */
        Vec2 t[3] = {{60 + 0.3f * i, 92}, {61 + 0.3f * i, 96}, {60 + 0.3f * i, 98}};
        drawlist_polyline(&dl, t, NULL, 3, stroke((Color){1, 0, 0, 0.02f}, 2));
    }
    Image im;
    CHECK("transparent: draw", draw(r, &dl, &im) == 0);
    const uint8_t *mid = px(&im, 130, 50), *join = px(&im, 150, 22);
    CHECK("transparent: straight alpha colour", mid[0] == 0 && mid[1] == 0 && mid[2] == 255);
    CHECK_NEAR("transparent: alpha 0.5", mid[3], 127.5, 1);
    CHECK("transparent: join pixel same as mid-segment", !memcmp(mid, join, 4));
    CHECK("transparent: overlap same as mid-segment", !memcmp(mid, px(&im, 150, 24), 4));
    CHECK("transparent: untouched pixels stay 0", !memcmp(px(&im, 5, 5), "\0\0\0\0", 4));
    int lo = 255, hi = 0;
    for (int y = 20; y < 80; y++)
        for (int x = 10; x < 70; x++)
            if (fabsf(hypotf(x + 0.5f - 40, y + 0.5f - 50) - 25) < 3.0f) {
                lo = px(&im, x, y)[3] < lo ? px(&im, x, y)[3] : lo;
                hi = px(&im, x, y)[3] > hi ? px(&im, x, y)[3] : hi;
            }
    CHECK("transparent: dense ring alpha uniform", hi - lo <= 1 && lo >= 127);
    /* 300 polylines of alpha 0.02 overlap at x = 100: 1 - 0.98^n with n about 1 / 0.3 * 2 */
    CHECK("transparent: 300 polylines (stencil wraps) all drawn",
          px(&im, 100, 95)[3] > 10 && px(&im, 145, 95)[3] > 0);
    image_free(&im);
    drawlist_free(&dl);
}

/* Per-point alpha fades a trail; lines under 1 px keep 1 px with alpha scaled by width. */
static void test_alpha_and_thin(Renderer *r)
{
    DrawList dl;
    drawlist_init(&dl, 200, 100, WHITE);
    Vec2 p[3] = {{10, 20.5f}, {100, 20.5f}, {190, 20.5f}};
    float al[3] = {0, 0.5f, 1};
    drawlist_polyline(&dl, p, al, 3, stroke(BLACK, 4));
    Vec2 q[2] = {{10, 60.5f}, {190, 60.5f}};
    drawlist_polyline(&dl, q, NULL, 2, stroke(BLACK, 0.5f));
    Image im;
    CHECK("alpha: draw", draw(r, &dl, &im) == 0);
    CHECK_NEAR("alpha: trail at alpha 0.25", px(&im, 55, 20)[0], 255 * 0.75, 3);
    CHECK_NEAR("alpha: trail at alpha 0.5", px(&im, 100, 20)[0], 255 * 0.5, 3);
    CHECK_NEAR("alpha: trail end opaque", px(&im, 189, 20)[0], 0, 3);
    CHECK_NEAR("thin: 0.5 px line drawn at half alpha", px(&im, 100, 60)[0], 127.5, 2);
    CHECK("thin: 1 px only", is_white(&im, 100, 59) && is_white(&im, 100, 61));
    image_free(&im);
    drawlist_free(&dl);
}

static void test_shapes(Renderer *r)
{
    DrawList dl;
    drawlist_init(&dl, 200, 100, WHITE);
    drawlist_disc(&dl, (Vec2){50, 50}, 30, (Color){1, 1, 0, 1}, BLACK, 4, -1);
    drawlist_arrow(&dl, (Vec2){100, 50}, (Vec2){190, 50}, 20, stroke(RED, 2));
    Vec2 tri[3] = {{110, 10}, {150, 10}, {110, 40}};
    drawlist_polygon(&dl, tri, 3, GREEN, -1);
    Image im;
    CHECK("shapes: draw", draw(r, &dl, &im) == 0);
    CHECK("disc: centre is the fill", is_rgb(&im, 50, 50, 255, 255, 0, 0));
    CHECK("disc: outline ring at r",
          is_rgb(&im, 79, 50, 0, 0, 0, 0) && is_rgb(&im, 50, 20, 0, 0, 0, 0));
    CHECK("disc: fill inside ring", is_rgb(&im, 75, 50, 255, 255, 0, 0));
    CHECK("disc: outside", is_white(&im, 83, 50) && is_white(&im, 50, 16));
    CHECK("arrow: shaft red", is_rgb(&im, 140, 49, 255, 0, 0, 0));
    CHECK("arrow: shaft thin", is_white(&im, 140, 52));
    CHECK("arrow: head wide at 10 px from tip",
          is_rgb(&im, 180, 52, 255, 0, 0, 0) && is_rgb(&im, 180, 47, 255, 0, 0, 0));
    CHECK("arrow: tip reaches the end point", !is_white(&im, 188, 49));
    CHECK("arrow: nothing past the tip", is_white(&im, 191, 49) && is_white(&im, 191, 50));
    CHECK("polygon: inside", is_rgb(&im, 115, 15, 0, 128, 0, 1));
    CHECK("polygon: outside hypotenuse", is_white(&im, 140, 30));
    CHECK("polygon: edge on a pixel boundary is crisp", is_white(&im, 130, 9));
    /* hypotenuse 0.6 x + 0.8 y = 98: pixel (130, 24) has its centre 0.1 px inside */
    CHECK_NEAR("polygon: slanted edge partial", px(&im, 130, 24)[0], 255 * 0.4, 4);
    image_free(&im);
    drawlist_free(&dl);
}

/* Ink bounding box of non-background pixels. */
static void ink_box(const Image *im, int box[4])
{
    box[0] = im->width, box[1] = im->height, box[2] = -1, box[3] = -1;
    for (int y = 0; y < im->height; y++)
        for (int x = 0; x < im->width; x++)
            if (!is_white(im, x, y)) {
                box[0] = x < box[0] ? x : box[0];
                box[1] = y < box[1] ? y : box[1];
                box[2] = x > box[2] ? x : box[2];
                box[3] = y > box[3] ? y : box[3];
            }
}

static Font *font; /* DejaVu: text items are laid out with it, the renderers draw with it */

static void test_text(Renderer *r)
{
    TextLayout lay;
    CHECK("text: layout", font && font_layout(font, "Fy", 20, 0, &lay) == 0);
    if (!font)
        return;
    DrawList dl;
    drawlist_init(&dl, 200, 100, WHITE);
    drawlist_text(&dl, font, "Fy", (Vec2){40, 50}, 20, ANCHOR_LEFT | ANCHOR_BASELINE, FONT_REGULAR,
                  0, BLACK, -1);
    Image im;
    CHECK("text: draw", draw(r, &dl, &im) == 0);
    int b[4];
    ink_box(&im, b);
    printf("      ink x %d..%d y %d..%d; layout w %.1f asc %.1f desc %.1f\n", b[0], b[2], b[1],
           b[3], lay.width, lay.ascent, lay.descent);
    CHECK("text: has ink", b[2] >= 0);
    CHECK("text: ink inside the layout box", b[0] >= 39 && b[2] <= 40 + lay.width + 1 &&
                                                 b[1] >= 50 - lay.ascent - 1 &&
                                                 b[3] <= 50 + lay.descent + 1);
    CHECK("text: ink reaches the box top and bottom",
          b[1] <= 50 - lay.ascent + 1 && b[3] >= 50 + lay.descent - 1);
    const Rect bx = dl.items[0].box.bounds;
    CHECK("text: ink inside the draw list's box",
          b[0] >= bx.x0 - 1 && b[2] < bx.x1 + 1 && b[1] >= bx.y0 && b[3] < bx.y1);
    image_free(&im);
    /* the renderer draws the glyphs the list carries: moved glyphs move the ink */
    for (int i = 0; i < dl.n_glyphs; i++)
        dl.glyphs[i].x += 7, dl.glyphs[i].y -= 5;
    int moved[4];
    CHECK("text: draw moved glyphs", draw(r, &dl, &im) == 0);
    ink_box(&im, moved);
    CHECK("text: the ink follows the list's glyphs, not a layout of the markup",
          moved[0] == b[0] + 7 && moved[2] == b[2] + 7 && moved[1] == b[1] - 5 &&
              moved[3] == b[3] - 5);
    image_free(&im);
    /* markup the visual stage could not lay out fails the draw and names the label */
    drawlist_clear(&dl);
    drawlist_text(&dl, font, "F \\nosuch", (Vec2){40, 50}, 20, 0, FONT_REGULAR, 0, BLACK, -1);
    CHECK("text: a label that did not lay out fails the draw, naming it",
          image_alloc(&im, dl.width, dl.height) == 0 && renderer_draw(r, &dl, &im) == -EINVAL &&
              strstr(renderer_last_error(r), "\\nosuch") != NULL);
    image_free(&im);
    /* centred both ways: the ink box's middle sits on the anchor */
    drawlist_clear(&dl);
    drawlist_text(&dl, font, "Fy", (Vec2){100, 50}, 20, ANCHOR_HCENTER | ANCHOR_VCENTER,
                  FONT_REGULAR, 0, BLACK, -1);
    CHECK("text centred: draw", draw(r, &dl, &im) == 0);
    ink_box(&im, b);
    /* ink vs advance box: side bearings of 'F' and 'y' are about 1-2 px at 20 px */
    CHECK_NEAR("text centred: ink centre x", 0.5 * (b[0] + b[2] + 1), 100, 2.0);
    /* vertically the line box (ascender..descender) is centred: the baseline sits at 50 plus
       half its height above the baseline, rounded, and the ink around that baseline */
    double base = 50 + floor(0.5 * (lay.line_ascent - lay.line_descent) + 0.5);
    CHECK_NEAR("text centred: ink centre y", 0.5 * (b[1] + b[3] + 1),
               base - 0.5 * (lay.ascent - lay.descent), 1.0);
    image_free(&im);
    /* the same label rotated 90 degrees about a TOP|RIGHT anchor: reads upward */
    drawlist_clear(&dl);
    drawlist_text(&dl, font, "Fy", (Vec2){100, 60}, 20, ANCHOR_RIGHT | ANCHOR_TOP, FONT_BOLD, 90,
                  BLACK, -1);
    CHECK("text90: draw", draw(r, &dl, &im) == 0);
    ink_box(&im, b);
    TextLayout lb;
    font_layout(font, "Fy", 20, 1, &lb);
    printf("      90 deg ink x %d..%d y %d..%d\n", b[0], b[2], b[1], b[3]);
    /* top of the ink box at the anchor: the ascent side faces left, so x >= 100; right end of
     * the text (reading up) at the anchor, so the text spans y from 60 up to 60 + width */
    float gap = lb.line_ascent - lb.ascent; /* the line box's top is at the anchor */
    CHECK("text90: ink right of the anchor, as wide as the ink box",
          b[0] >= 99 + gap && b[0] <= 101 + gap && b[2] <= 100 + gap + lb.ascent + lb.descent + 1);
    CHECK("text90: reads upward from the anchor",
          b[1] >= 59 && b[3] <= 60 + lb.width + 1 && b[3] > 60 + lb.width / 2);
    /* 'F' is at the reading start: bottom end, its stem on the left=top side of the glyphs */
    font_layout_free(&lb);
    font_layout_free(&lay);
    image_free(&im);
    drawlist_free(&dl);
}

/* A figure-like list: grid, axes, a curve, a dashed curve, a fading trail, bodies, labels. */
static void sample_figure(DrawList *dl, int w, int h, int n_curves, int pts_per_curve)
{
    float sx = w / 640.0f, sy = h / 360.0f;
    drawlist_init(dl, w, h, WHITE);
    int clip = drawlist_add_clip(dl, (Rect){60 * sx, 20 * sy, 620 * sx, 320 * sy});
    for (int i = 0; i <= 10; i++) {
        Vec2 g[2] = {{(60 + 56 * i) * sx, 20 * sy}, {(60 + 56 * i) * sx, 320 * sy}};
        drawlist_polyline(dl, g, NULL, 2, stroke((Color){0.85f, 0.85f, 0.85f, 1}, 1));
    }
    Vec2 ax[3] = {{60 * sx, 20 * sy}, {60 * sx, 320 * sy}, {620 * sx, 320 * sy}};
    drawlist_polyline(dl, ax, NULL, 3, stroke(BLACK, 1.5f));
    Vec2 *p = malloc(sizeof *p * (size_t)pts_per_curve);
    float *al = malloc(sizeof *al * (size_t)pts_per_curve);
    for (int c = 0; c < n_curves; c++) {
        for (int i = 0; i < pts_per_curve; i++) {
            float t = (float)i / (pts_per_curve - 1);
            p[i] = (Vec2){(40 + 600 * t) * sx,
                          (170 + 120 * sinf(9 * t + c * 0.7f) * expf(-1.2f * t) - 4 * c) * sy};
            al[i] = t;
        }
        Stroke s = stroke((Color){0.1f + 0.04f * c, 0.3f, 0.8f - 0.03f * c, 0.8f}, 2.5f);
        s.clip = clip;
        if (c % 3 == 1)
            s.dash_on = 8, s.dash_off = 5;
        drawlist_polyline(dl, p, c % 3 == 2 ? al : NULL, pts_per_curve, s);
    }
    for (int i = 0; i < 10; i++)
        drawlist_disc(dl, (Vec2){(100 + 50 * i) * sx, (60 + 8 * i) * sy}, 4 + i, RED, BLACK, 1.5f,
                      -1);
    Vec2 tri[4] = {
        {500 * sx, 250 * sy}, {600 * sx, 250 * sy}, {600 * sx, 300 * sy}, {500 * sx, 300 * sy}};
    drawlist_polygon(dl, tri, 4, (Color){0.2f, 0.7f, 0.3f, 0.6f}, -1);
    drawlist_arrow(dl, (Vec2){300 * sx, 100 * sy}, (Vec2){380 * sx, 60 * sy}, 14,
                   stroke((Color){0.8f, 0.1f, 0.1f, 1}, 2));
    for (int i = 0; i < 30; i++) {
        char label[32];
        snprintf(label, sizeof label, i % 2 ? "%d.%d" : "x_%d = v^2", i, i % 7);
        drawlist_text(dl, font, label, (Vec2){(60 + 18.5f * i) * sx, 335 * sy}, 12,
                      ANCHOR_HCENTER | ANCHOR_TOP, FONT_REGULAR, 0, BLACK, -1);
    }
    drawlist_text(dl, font, "\\theta(t) / rad", (Vec2){25 * sx, 170 * sy}, 14,
                  ANCHOR_HCENTER | ANCHOR_VCENTER, FONT_REGULAR, 90, BLACK, -1);
    drawlist_text(dl, font, "Damped pendulum, \\omega_0 = 2\\pi", (Vec2){340 * sx, 14 * sy}, 16,
                  ANCHOR_HCENTER | ANCHOR_BASELINE, FONT_BOLD, 0, BLACK, -1);
    drawlist_text(dl, font, "tilted 30\\deg", (Vec2){420 * sx, 200 * sy}, 14, ANCHOR_LEFT,
                  FONT_REGULAR, 30, (Color){0.5f, 0, 0.5f, 1}, -1);
    free(p);
    free(al);
}

static void test_determinism_and_resize(Renderer *r)
{
    DrawList dl;
    sample_figure(&dl, 320, 180, 6, 300);
    Image a, b, c;
    CHECK("determinism: first draw", draw(r, &dl, &a) == 0);
    DrawList small;
    drawlist_init(&small, 64, 48, BLUE);
    CHECK("resize: smaller frame", draw(r, &small, &c) == 0 && is_rgb(&c, 63, 47, 0, 0, 255, 0));
    CHECK("determinism: second draw after a resize", draw(r, &dl, &b) == 0);
    CHECK("determinism: byte-identical", !memcmp(a.rgba, b.rgba, (size_t)a.stride * a.height));
    Image bad;
    image_alloc(&bad, 10, 10);
    CHECK("draw: wrong image size is -EINVAL",
          renderer_draw(r, &dl, &bad) == -EINVAL && renderer_last_error(r)[0]);
    image_free(&bad);
    image_free(&a);
    image_free(&b);
    image_free(&c);
    drawlist_free(&small);
    drawlist_free(&dl);
}

/* A second renderer on the same backend, alive at the same time, draws the same bytes. */
static void test_two_renderers(Renderer *r, const char *backend)
{
    char err[512];
    Renderer *r2 = NULL;
    RendererConfig cfg = {.backend = backend, .font = font};
    CHECK("two renderers: create second", renderer_create(&r2, &cfg, err, sizeof err) == 0);
    if (!r2) {
        printf("      %s\n", err);
        return;
    }
    DrawList dl;
    sample_figure(&dl, 320, 180, 4, 200);
    Image a, b, c;
    int ok = draw(r, &dl, &a) == 0 && draw(r2, &dl, &b) == 0 && draw(r, &dl, &c) == 0;
    CHECK("two renderers: both draw", ok);
    CHECK("two renderers: same pixels", ok &&
                                            !memcmp(a.rgba, b.rgba, (size_t)a.stride * a.height) &&
                                            !memcmp(a.rgba, c.rgba, (size_t)a.stride * a.height));
    renderer_destroy(&r2);
    image_free(&a);
    image_free(&b);
    image_free(&c);
    CHECK("two renderers: first still draws after the second is gone", draw(r, &dl, &a) == 0);
    image_free(&a);
    drawlist_free(&dl);
}

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

/* 1280x720 with 20 polylines of 500 points, 30 labels, 10 discs: draw + readback per frame. */
static void bench(Renderer *r)
{
    DrawList dl;
    sample_figure(&dl, 1280, 720, 20, 500);
    Image im;
    int ok = draw(r, &dl, &im) == 0;
    /* wall time per frame: the minimum shows the cost on a quiet machine, the median the rest */
    enum { N = 15 };
    double ms[N];
    int n = strstr(renderer_fingerprint(r), "softpipe") ? 2 : N; /* softpipe is ~20x slower */
    for (int i = 0; i < n && ok; i++) {
        double t0 = now_ms();
        ok = renderer_draw(r, &dl, &im) == 0;
        ms[i] = now_ms() - t0;
        for (int j = i; j > 0 && ms[j] < ms[j - 1]; j--) {
            double t = ms[j];
            ms[j] = ms[j - 1];
            ms[j - 1] = t;
        }
    }
    CHECK("bench: 1280x720 frames draw", ok);
    printf("      1280x720, %d items, %d points: min %.2f ms, median %.2f ms per frame "
           "(draw + readback)\n",
           dl.n_items, dl.n_pts, ms[0], ms[n / 2]);
    image_free(&im);
    drawlist_free(&dl);
}

static int write_png(const char *path, const Image *im)
{
    png_image p;
    memset(&p, 0, sizeof p);
    p.version = PNG_IMAGE_VERSION;
    p.width = (png_uint_32)im->width;
    p.height = (png_uint_32)im->height;
    p.format = PNG_FORMAT_RGBA;
    return png_image_write_to_file(&p, path, 0, im->rgba, im->stride, NULL) ? 0 : -1;
}

static void sample_png(Renderer *r, const char *path)
{
    DrawList dl;
    sample_figure(&dl, 640, 360, 6, 400);
    Image im;
    CHECK("sample: draw", draw(r, &dl, &im) == 0);
    CHECK("sample: png written", write_png(path, &im) == 0);
    image_free(&im);
    drawlist_free(&dl);
}

int main(int argc, char **argv)
{
    const char *backend = argc > 1 ? argv[1] : "auto";
    char err[512] = "";
    Renderer *bad = NULL;
    CHECK("create: unknown backend fails",
          renderer_create(&bad, &(RendererConfig){.backend = "x"}, err, sizeof err) == -EINVAL &&
              !bad && err[0]);
    int frc = font_open(&font, NULL, err, sizeof err);
    CHECK("font: open", frc == 0);
    if (frc < 0)
        printf("      %s\n", err);
    Renderer *r = NULL;
    RendererConfig cfg = {.backend = backend, .font = font};
    int rc = renderer_create(&r, &cfg, err, sizeof err);
    CHECK("create", rc == 0);
    if (rc < 0) {
        printf("      %s\n", err);
        font_close(&font);
        return check_exit();
    }
    printf("      %s: %s\n", renderer_backend_name(r), renderer_fingerprint(r));
    test_basic(r);
    test_clip(r);
    test_dash(r);
    test_join(r);
    test_transparent(r);
    test_alpha_and_thin(r);
    test_shapes(r);
    test_text(r);
    test_determinism_and_resize(r);
    test_two_renderers(r, backend);
    bench(r);
    const char *png = getenv("MECHANIM_RENDER_PNG");
    if (png && png[0])
        sample_png(r, png);
    renderer_destroy(&r);
    CHECK("destroy NULLs the pointer", r == NULL);
    font_close(&font);
    return check_exit();
}
