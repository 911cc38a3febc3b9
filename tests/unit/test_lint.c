/* test_lint.c - the layout lint (src/visual/lint.c) on purpose-made draw lists, one defect class
 * each, next to the same list without the defect (so no check passes by finding nothing or
 * everything), and its colour arithmetic against known values. */
#include "check.h"
#include "fonttest.h"
#include "text/font.h"
#include "scene/values.h"
#include "visual/lint.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define W 640
#define H 360

static Font *font;
static const Color INK = {0.1f, 0.1f, 0.1f, 1};

static Color hex(unsigned v)
{
    return (Color){((v >> 16) & 255) / 255.0f, ((v >> 8) & 255) / 255.0f, (v & 255) / 255.0f, 1};
}

/* A panel (clip 0) over most of the canvas. */
static int panel(DrawList *dl)
{
    drawlist_init(dl, W, H, (Color){1, 1, 1, 1});
    return drawlist_add_clip(dl, (Rect){40, 30, 600, 320});
}

/* A data curve across the panel at height y. */
static void curve(DrawList *dl, int clip, float y, Color c, float width, DrawRole role)
{
    Vec2 pts[50];
    for (int i = 0; i < 50; i++)
        pts[i] = (Vec2){50 + 10.0f * i, y};
    drawlist_set_role(dl, role);
    drawlist_polyline(dl, pts, NULL, 50, (Stroke){.color = c, .width = width, .clip = clip});
}

static void label(DrawList *dl, const char *text, float x, float y, float size)
{
    drawlist_set_role(dl, ROLE_LABEL);
    drawlist_text(dl, font, text, (Vec2){x, y}, size, ANCHOR_LEFT | ANCHOR_VCENTER, FONT_REGULAR, 0,
                  INK, -1);
}

/* A legend box at (x, y) with entries of the given colours. */
static void legend(DrawList *dl, float x, float y, const Color *c, const char *const *names, int n)
{
    drawlist_set_role(dl, ROLE_LEGEND);
    Vec2 box[4] = {{x, y}, {x + 150, y}, {x + 150, y + 20.0f * n + 8}, {x, y + 20.0f * n + 8}};
    drawlist_polygon(dl, box, 4, (Color){1, 1, 1, 0.9f}, -1);
    for (int i = 0; i < n; i++) {
        Vec2 seg[2] = {{x + 6, y + 14 + 20.0f * i}, {x + 30, y + 14 + 20.0f * i}};
        drawlist_polyline(dl, seg, NULL, 2, (Stroke){.color = c[i], .width = 2, .clip = -1});
        drawlist_text(dl, font, names[i], (Vec2){x + 36, y + 14 + 20.0f * i}, 12,
                      ANCHOR_LEFT | ANCHOR_VCENTER, FONT_REGULAR, 0, INK, -1);
    }
}

/* Lint dl; 1 when a finding's text holds `what` (and *n gets the number of findings). */
static int finds(const DrawList *dl, const LintOptions *opt, const char *what, int *n)
{
    LintFinding *f = NULL;
    int count = 0, hit = 0;
    if (lint_drawlist(dl, opt, &f, &count) < 0)
        return -1;
    for (int i = 0; i < count; i++)
        hit |= strstr(f[i].what, what) != NULL;
    free(f);
    if (n)
        *n = count;
    return hit;
}

static void test_clean(void)
{
    DrawList dl;
    int clip = panel(&dl), n = -1;
    curve(&dl, clip, 250, hex(0x0072B2), 2, ROLE_DATA);
    label(&dl, "a label above the curve", 60, 80, 14);
    Color c[2] = {hex(0x0072B2), hex(0xE69F00)};
    curve(&dl, clip, 200, c[1], 2, ROLE_DATA);
    const char *names[2] = {"blue run", "orange run"};
    legend(&dl, 420, 40, c, names, 2);
    CHECK("a clean figure has no finding", finds(&dl, NULL, "", &n) == 0 && n == 0);
    drawlist_free(&dl);
}

static void test_text_overlap(void)
{
    DrawList dl;
    panel(&dl);
    label(&dl, "first label", 100, 100, 14);
    label(&dl, "second label", 130, 102, 14);
    CHECK("two labels on top of each other: found", finds(&dl, NULL, "overlaps label", NULL) == 1);
    drawlist_free(&dl);
    panel(&dl);
    label(&dl, "first label", 100, 100, 14);
    label(&dl, "second label", 100, 140, 14);
    CHECK("two labels apart: nothing found", finds(&dl, NULL, "overlaps", NULL) == 0);
    drawlist_free(&dl);
}

static void test_over_data(void)
{
    DrawList dl;
    int clip = panel(&dl);
    curve(&dl, clip, 150, hex(0x0072B2), 2, ROLE_DATA);
    label(&dl, "a label on the curve", 200, 150, 14);
    CHECK("a label on a curve: found", finds(&dl, NULL, "covers the data", NULL) == 1);
    drawlist_free(&dl);
    clip = panel(&dl);
    curve(&dl, clip, 150, hex(0x0072B2), 2, ROLE_DATA);
    Color c[1] = {hex(0x0072B2)};
    const char *names[1] = {"run"};
    legend(&dl, 200, 130, c, names, 1);
    CHECK("a legend on a curve: found", finds(&dl, NULL, "the legend covers the data", NULL) == 1);
    drawlist_free(&dl);
    clip = panel(&dl);
    curve(&dl, clip, 150, hex(0x0072B2), 2, ROLE_GRID);
    label(&dl, "a label on a grid line", 200, 150, 14);
    CHECK("a label on a grid line: nothing found", finds(&dl, NULL, "covers", NULL) == 0);
    drawlist_free(&dl);
}

static void test_bounds(void)
{
    DrawList dl;
    int clip = panel(&dl);
    label(&dl, "a label past the right edge", 560, 100, 14);
    CHECK("a label off the canvas: found", finds(&dl, NULL, "runs off the canvas", NULL) == 1);
    drawlist_free(&dl);
    clip = panel(&dl);
    drawlist_set_role(&dl, ROLE_MARK);
    drawlist_disc(&dl, (Vec2){300, 320}, 5, INK, INK, 0, clip);
    CHECK("a mark cut by the frame: found",
          finds(&dl, NULL, "cut by the panel's frame", NULL) == 1);
    drawlist_free(&dl);
    panel(&dl);
    drawlist_set_role(&dl, ROLE_MARK);
    drawlist_disc(&dl, (Vec2){300, 320}, 5, INK, INK, 0, -1);
    CHECK("a mark drawn whole on the frame: nothing found", finds(&dl, NULL, "cut by", NULL) == 0);
    drawlist_free(&dl);
}

static void test_min_size(void)
{
    DrawList dl;
    panel(&dl);
    label(&dl, "small print", 100, 100, 7);
    LintOptions on = {.check_min_size = 1}, off = {0};
    CHECK("7 px text: found", finds(&dl, &on, "glyphs of 7 px", NULL) == 1);
    CHECK("7 px text where the size rule is off: nothing found",
          finds(&dl, &off, "glyphs of", NULL) == 0);
    drawlist_free(&dl);
}

static void test_colours(void)
{
    /* values of the header comment, to a tenth */
    Color orange = hex(0xE69F00), vermillion = hex(0xD55E00), blue = hex(0x0072B2);
    Color sky = hex(0x56B4E9), green = hex(0x009E73);
    CHECK_NEAR("CIEDE2000 orange-vermillion", lint_delta_e(orange, vermillion), 22.2, 0.05);
    CHECK_NEAR("orange-vermillion as a deuteranope sees them",
               lint_delta_e(lint_simulate_cvd(orange, 'd'), lint_simulate_cvd(vermillion, 'd')),
               12.5, 0.05);
    CHECK_NEAR("CIEDE2000 of a colour with itself", lint_delta_e(blue, blue), 0, 1e-9);
    CHECK_NEAR("CIEDE2000 is symmetric", lint_delta_e(blue, sky) - lint_delta_e(sky, blue), 0,
               1e-9);
    /* Sharma, Wu and Dalal's test data pair 1 in sRGB is not given; black and white are 100 */
    CHECK_NEAR("CIEDE2000 black-white", lint_delta_e((Color){0, 0, 0, 1}, (Color){1, 1, 1, 1}), 100,
               0.01);
    Color grey = lint_simulate_cvd((Color){0.5f, 0.5f, 0.5f, 1}, 'p');
    CHECK_NEAR("a grey stays grey for a protanope", grey.r - grey.g, 0, 0.01);

    DrawList dl;
    int clip = panel(&dl);
    Color c[2] = {orange, vermillion};
    curve(&dl, clip, 200, orange, 2, ROLE_DATA);
    curve(&dl, clip, 250, vermillion, 2, ROLE_DATA);
    const char *names[2] = {"orange run", "vermillion run"};
    legend(&dl, 420, 40, c, names, 2);
    CHECK("orange and vermillion entries: found", finds(&dl, NULL, "too close", NULL) == 1);
    drawlist_free(&dl);
    clip = panel(&dl);
    Color d[2] = {blue, green};
    curve(&dl, clip, 200, blue, 2, ROLE_DATA);
    curve(&dl, clip, 250, green, 2, ROLE_DATA);
    legend(&dl, 420, 40, d, names, 2);
    CHECK("blue and green entries: nothing found", finds(&dl, NULL, "too close", NULL) == 0);
    drawlist_free(&dl);
    /* a wide translucent run shows as its tint: blue at 30 % over white is close to sky */
    clip = panel(&dl);
    Color tint[2] = {{blue.r, blue.g, blue.b, 0.3f}, hex(0xA0A0A0)};
    curve(&dl, clip, 200, tint[0], 8, ROLE_DATA);
    curve(&dl, clip, 250, tint[1], 2, ROLE_DATA);
    legend(&dl, 420, 40, tint, names, 2);
    CHECK("a 30 % blue tint and a light grey: found", finds(&dl, NULL, "too close", NULL) == 1);
    drawlist_free(&dl);
    clip = panel(&dl);
    Color e[1] = {sky};
    legend(&dl, 420, 40, e, names, 1);
    CHECK("a legend entry whose colour no curve has: found",
          finds(&dl, NULL, "has no curve of its colour", NULL) == 1);
    drawlist_free(&dl);
}

/* A large outlined disc (a bowl's rim, a sphere) is ink along its ring, not over its square:
 * a label inside the ring or in the corner outside it covers nothing; one across it does. */
static void test_disc_ink(void)
{
    DrawList dl;
    int clip = panel(&dl);
    drawlist_set_role(&dl, ROLE_SHAPE);
    drawlist_disc(&dl, (Vec2){320, 180}, 140, (Color){0.3f, 0.7f, 0.9f, 0.08f}, INK, 2, clip);
    label(&dl, "inside the rim", 320, 180, 14);
    label(&dl, "in the corner", 110, 50, 14);
    CHECK("texts inside a ring and in its corner: nothing over the data",
          finds(&dl, NULL, "covers the data", NULL) == 0);
    label(&dl, "on the rim", 320, 40, 14);
    CHECK("a text across the ring: found", finds(&dl, NULL, "covers the data", NULL) == 1);
    drawlist_free(&dl);
}

/* Numbers past four significant figures in labels; tick labels, scripts and names are not
 * numbers of the figure's. */
static void test_precision(void)
{
    DrawList dl;
    panel(&dl);
    label(&dl, "T = 1.0728 s", 60, 60, 14);
    CHECK("a label printing 1.0728: found", finds(&dl, NULL, "1.0728 with 5 significant", NULL) == 1);
    drawlist_free(&dl);
    panel(&dl);
    label(&dl, "T = 1.073 s, R = 6400 km, 0.00731 rad, 10^{-11}, S-7812345", 60, 60, 14);
    drawlist_set_role(&dl, ROLE_FRAME);
    drawlist_text(&dl, font, "0.12345", (Vec2){300, 300}, 12, ANCHOR_LEFT | ANCHOR_VCENTER,
                  FONT_REGULAR, 0, INK, -1);
    CHECK("4 figures, trailing zeros, leading zeros, a script, a name, a tick: nothing found",
          finds(&dl, NULL, "significant figures", NULL) == 0);
    drawlist_free(&dl);
}

/* Panel titles in one style: a capitalised one beside a lower-case one is found; titles that
 * start with a symbol, a variable or an acronym, the bold figure title and a title's second
 * line do not count. */
static void title(DrawList *dl, const char *text, float x, float y, int face)
{
    drawlist_set_role(dl, ROLE_TITLE);
    drawlist_text(dl, font, text, (Vec2){x, y}, 14, ANCHOR_HCENTER | ANCHOR_BOTTOM, face, 0, INK, -1);
}

static void test_title_case(void)
{
    DrawList dl;
    panel(&dl);
    title(&dl, "Phase portraits", 200, 25, FONT_REGULAR);
    title(&dl, "the four rods", 450, 25, FONT_REGULAR);
    CHECK("titles 'Phase portraits' and 'the four rods': found",
          finds(&dl, NULL, "panel titles start some capitalised", NULL) == 1);
    drawlist_free(&dl);
    panel(&dl);
    title(&dl, "Rod with a torque", 320, 12, FONT_BOLD);
    title(&dl, "the swings straddle the", 200, 25, FONT_REGULAR);
    title(&dl, "Stable equilibrium", 200, 25 + 17, FONT_REGULAR); /* its second line */
    title(&dl, "θ(t): from rest", 450, 25, FONT_REGULAR);
    title(&dl, "CM frame", 560, 25, FONT_REGULAR);
    CHECK("a bold figure title, a second line, a symbol, an acronym: nothing found",
          finds(&dl, NULL, "panel titles start", NULL) == 0);
    drawlist_free(&dl);
}

/* The first five colours that families take by default are told apart by the lint itself. */
static void test_cycle(void)
{
    int close = 0;
    for (int a = 0; a < 5; a++)
        for (int b = a + 1; b < 5; b++) {
            Color ca = values_cycle(a), cb = values_cycle(b);
            double d = lint_delta_e(ca, cb);
            double dd = lint_delta_e(lint_simulate_cvd(ca, 'd'), lint_simulate_cvd(cb, 'd'));
            double dp = lint_delta_e(lint_simulate_cvd(ca, 'p'), lint_simulate_cvd(cb, 'p'));
            close += d < LINT_MIN_DELTA_E || fmin(dd, dp) < LINT_MIN_DELTA_E_CVD;
        }
    CHECK("the first five cycle colours: no pair too close", close == 0);
    Color c5 = values_cycle(5);
    CHECK("the sixth (vermillion) is too close to the second (orange)",
          lint_delta_e(values_cycle(1), c5) < LINT_MIN_DELTA_E);
}

static void test_hidden_overlay(void)
{
    DrawList dl;
    int clip = panel(&dl);
    curve(&dl, clip, 150, hex(0x000000), 1.5f, ROLE_OVERLAY);
    curve(&dl, clip, 150, hex(0x009E73), 3, ROLE_DATA);
    CHECK("an overlay under a wider run: found", finds(&dl, NULL, "hidden", NULL) == 1);
    drawlist_free(&dl);
    clip = panel(&dl);
    curve(&dl, clip, 150, hex(0x009E73), 3, ROLE_DATA);
    curve(&dl, clip, 150, hex(0x000000), 1.5f, ROLE_OVERLAY);
    CHECK("the same overlay drawn over the run: nothing found",
          finds(&dl, NULL, "hidden", NULL) == 0);
    drawlist_free(&dl);
}

/* lint_frames: a still and the frames of its animation. A trail that crosses a label only
 * in frames 2 and 3 (over 3 segments, then 5) is one finding, from frame 2; a fault the still
 * has is reported from the still only; a legend entry whose curve has not begun in a frame is
 * no fault there, while the still without it is. */
static void frame_list(DrawList *dl, float trail_y, int trail_n, int with_curve)
{
    int clip = panel(dl);
    Color c[1] = {hex(0x0072B2)};
    const char *names[1] = {"run"};
    if (with_curve)
        curve(dl, clip, 250, c[0], 2, ROLE_DATA);
    if (trail_n > 0) {
        Vec2 pts[8];
        for (int i = 0; i < trail_n; i++)
            pts[i] = (Vec2){200 + 10.0f * i, trail_y};
        drawlist_set_role(dl, ROLE_DATA);
        drawlist_polyline(dl, pts, NULL, trail_n, (Stroke){.color = c[0], .width = 2, .clip = clip});
    }
    label(dl, "a note", 205, 100, 14);
    legend(dl, 420, 40, c, names, 1);
}

static void test_frames(void)
{
    DrawList dls[4];
    frame_list(&dls[0], 0, 0, 1);   /* the still: the curve, no trail */
    frame_list(&dls[1], 0, 0, 0);   /* the first frame: nothing drawn yet */
    frame_list(&dls[2], 100, 4, 0); /* the trail through the note */
    frame_list(&dls[3], 100, 6, 0);
    LintFinding *f = NULL;
    int n = 0, rc = lint_frames(dls, 4, NULL, &f, &n);
    CHECK("frames: the trail under a note in frames 2 and 3 is one finding, from frame 2",
          rc == 1 && n == 1 && f[0].frame == 2 && strstr(f[0].what, "covers the data"));
    free(f), f = NULL, n = 0;
    CHECK("frames: the still alone is clean", lint_frames(dls, 1, NULL, &f, &n) == 0);
    free(f), f = NULL, n = 0;
    /* the still without its curve: its legend entry names nothing, found in the still */
    rc = lint_frames(&dls[1], 1, NULL, &f, &n);
    CHECK("frames: a legend entry with no curve is a fault in a still", rc == 1 && f[0].frame == 0);
    free(f), f = NULL, n = 0;
    DrawList pair[2] = {dls[0], dls[1]};
    CHECK("frames: ... and none in a frame before its curve begins",
          lint_frames(pair, 2, NULL, &f, &n) == 0);
    free(f);
    for (int k = 0; k < 4; k++)
        drawlist_free(&dls[k]);
}

int main(void)
{
    if (!fonttest_open(&font))
        return check_exit();
    test_clean();
    test_text_overlap();
    test_over_data();
    test_bounds();
    test_min_size();
    test_colours();
    test_cycle();
    test_disc_ink();
    test_precision();
    test_title_case();
    test_hidden_overlay();
    test_frames();
    font_close(&font);
    return check_exit();
}
