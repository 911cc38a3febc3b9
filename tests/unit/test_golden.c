/* test_golden.c - golden baselines (format 2): digests, the 32x32-cell signature with its five
 * channels, the fuzzy thresholds measured on pictures drawn by a tiny software rasteriser here
 * (an orbit figure at 480x270: +-1-level noise must pass, real changes must fail), the strict
 * rule for a known renderer, golden_update's renderer list (oldest first, at most
 * GOLDEN_MAX_RENDERERS, stale digests dropped), and the text file: round trip, corrupt files
 * named by line, a format-1 file refused with the re-record hint. Records (layer 1) come from
 * small draw lists built here by hand; test_golden_record.c tests the record itself. Writes
 * only under a mkdtemp directory in /tmp, removed at the end (GOLDEN_TEST_KEEP=1 keeps it,
 * with the diff images for people to look at). */
#include "check.h"
#include "output/golden.h"

#include <errno.h>
#include <png.h> /* to write the diff image for people to look at */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define PI 3.14159265358979323846
#define W 480
#define H 270

/* ---- a tiny rasteriser ------------------------------------------------------------------ */

/* How to draw the test figure; zero is the reference drawing (box-filter analytic coverage). */
typedef struct Look {
    double dx, dy;   /* offset of everything (px) */
    double fw;       /* antialiasing filter width (px); 0 = 1 */
    int ss;          /* > 0: ss x ss point supersampling instead of analytic coverage */
    int noise;       /* add a deterministic -1/0/+1 level: 1 to every channel (clamped, so on
                        white it only darkens: a third of the channels by 1 level); 2 to the
                        channels of pixels not equal to the background (ink and edges); 3 to
                        every channel not at 0 or 255 (so never clamped, unbiased) */
    unsigned seed;   /* varies the noise */
    double a_scale;  /* orbit semi-major axis factor; 0 = 1 */
    double e;        /* orbit eccentricity with the focus fixed; 0 = 0.6 */
    double orbit_dx; /* shift of the orbit only (px) */
    double orbit_dy;
    int background;  /* background grey level; 0 = 255 */
    int drop_frame;  /* 1: leave out the left side of the frame, a 1 px line */
    double frame_w;  /* extra width of the frame's left side (px), drawn to the right */
    double ring_hw;  /* half width of the orbit's line (px); 0 = 1 (a 2 px line) */
    int drop_dot;    /* 1: leave out the event dot, a dark disc */
    double dot_x, dot_y, dot_r; /* the dot's centre and radius (px); 0 0 0 = (337.3, 70.6), 2.5 */
    double glyph_dx; /* shift of the glyphs only (px), as a hinting change would */
    double glyph_dy;
    int drop_glyph; /* 1 + index of a glyph to leave out; 0 = none */
    int swap_rb, flip_v, flip_h;
} Look;

/* A canvas of doubles 0..255, RGB. */
typedef struct Canvas {
    double *px;
    Look look;
} Canvas;

/* Coverage of pixel (x, y) by a shape; shapes answer point queries and analytic coverage. */
typedef struct Shape {
    int kind;                /* 0 rect, 1 elliptic ring, 2 disc */
    double x0, y0, x1, y1;   /* rect */
    double cx, cy, a, b, hw; /* ring: centre, semi-axes, half line width; disc: cx, cy, a=r */
} Shape;

/* Signed distance (px, negative inside) of point (x, y) to the shape's edge: exact for rects
 * and discs, first-order (f / |grad f|) for the ring. */
static double shape_distance(const Shape *s, double x, double y)
{
    if (s->kind == 0) {
        double dx = fmax(s->x0 - x, x - s->x1), dy = fmax(s->y0 - y, y - s->y1);
        return fmax(dx, dy);
    }
    if (s->kind == 2)
        return hypot(x - s->cx, y - s->cy) - s->a;
    double u = (x - s->cx) / s->a, v = (y - s->cy) / s->b;
    double f = sqrt(u * u + v * v);
    if (f == 0)
        return s->b;
    double gx = u / (s->a * f), gy = v / (s->b * f);
    return fabs((f - 1) / hypot(gx, gy)) - s->hw;
}

/* Whether sample point (x, y) is inside: rects are half-open [x0, x1) x [y0, y1), as a GPU's
 * fill rule makes them, so a sample exactly on an edge is counted once. */
static int sample_inside(const Shape *s, double x, double y)
{
    if (s->kind == 0)
        return x >= s->x0 && x < s->x1 && y >= s->y0 && y < s->y1;
    return shape_distance(s, x, y) < 0;
}

/* Overlap of [c - fw/2, c + fw/2] with [lo, hi], divided by fw. */
static double box_overlap(double c, double fw, double lo, double hi)
{
    double o = fmin(c + fw / 2, hi) - fmax(c - fw / 2, lo);
    return o > 0 ? o / fw : 0;
}

static double coverage(const Shape *s, const Look *lk, int px, int py)
{
    double fw = lk->fw > 0 ? lk->fw : 1.0, cx = px + 0.5, cy = py + 0.5;
    if (lk->ss > 0) {
        int in = 0;
        for (int j = 0; j < lk->ss; j++)
            for (int i = 0; i < lk->ss; i++)
                in += sample_inside(s, px + (i + 0.5) / lk->ss, py + (j + 0.5) / lk->ss);
        return (double)in / (lk->ss * lk->ss);
    }
    if (s->kind == 0)
        return box_overlap(cx, fw, s->x0, s->x1) * box_overlap(cy, fw, s->y0, s->y1);
    return fmin(1, fmax(0, 0.5 - shape_distance(s, cx, cy) / fw));
}

/* The pixel rows and columns a shape can touch, with a 3 px margin for the filter. */
static void shape_bounds(const Shape *s, int *x0, int *y0, int *x1, int *y1)
{
    double bx0 = s->x0, by0 = s->y0, bx1 = s->x1, by1 = s->y1;
    if (s->kind != 0) {
        double ry = s->kind == 1 ? s->b : s->a;
        bx0 = s->cx - s->a - s->hw;
        bx1 = s->cx + s->a + s->hw;
        by0 = s->cy - ry - s->hw;
        by1 = s->cy + ry + s->hw;
    }
    *x0 = (int)fmax(0, floor(bx0) - 3);
    *y0 = (int)fmax(0, floor(by0) - 3);
    *x1 = (int)fmin(W, ceil(bx1) + 3);
    *y1 = (int)fmin(H, ceil(by1) + 3);
}

/* Blend colour (r, g, b) over the canvas with the shape's coverage. */
static void paint(Canvas *cv, const Shape *s, double r, double g, double b)
{
    int x0, y0, x1, y1;
    shape_bounds(s, &x0, &y0, &x1, &y1);
    for (int y = y0; y < y1; y++)
        for (int x = x0; x < x1; x++) {
            double c = coverage(s, &cv->look, x, y);
            double *p = cv->px + 3 * ((size_t)y * W + x);
            if (c <= 0)
                continue;
            p[0] += (r - p[0]) * c;
            p[1] += (g - p[1]) * c;
            p[2] += (b - p[2]) * c;
        }
}

static void paint_rect(Canvas *cv, double x0, double y0, double x1, double y1, double r, double g,
                       double b)
{
    Shape s = {.kind = 0,
               .x0 = x0 + cv->look.dx,
               .y0 = y0 + cv->look.dy,
               .x1 = x1 + cv->look.dx,
               .y1 = y1 + cv->look.dy};
    paint(cv, &s, r, g, b);
}

/* Glyph-like blobs, 6 x 9 px, drawn as strokes of 1.3 px: F, L, 7, E, 1, 4. */
static const double GLYPHS[6][4][4] = {
    {{0, 0, 1.3, 9}, {0, 0, 6, 1.3}, {0, 4, 4.5, 5.3}, {0, 0, 0, 0}},
    {{0, 0, 1.3, 9}, {0, 7.7, 6, 9}, {0, 0, 0, 0}, {0, 0, 0, 0}},
    {{0, 0, 6, 1.3}, {4.7, 0, 6, 9}, {0, 0, 0, 0}, {0, 0, 0, 0}},
    {{0, 0, 1.3, 9}, {0, 0, 6, 1.3}, {0, 3.9, 5, 5.2}, {0, 7.7, 6, 9}},
    {{2.5, 0, 3.8, 9}, {1, 0, 3.8, 1.3}, {0, 0, 0, 0}, {0, 0, 0, 0}},
    {{0, 0, 1.3, 6}, {0, 4.8, 6, 6.1}, {4.2, 0, 5.5, 9}, {0, 0, 0, 0}},
};

/* The n-th glyph drawn in the picture (counting all of them, for drop_glyph). */
static void paint_glyph(Canvas *cv, int *n, int which, double x, double y)
{
    (*n)++;
    if (cv->look.drop_glyph == *n)
        return;
    for (int k = 0; k < 4; k++) {
        const double *g = GLYPHS[which][k];
        double gx = x + cv->look.glyph_dx, gy = y + cv->look.glyph_dy;
        if (g[2] > g[0])
            paint_rect(cv, gx + g[0], gy + g[1], gx + g[2], gy + g[3], 20, 20, 20);
    }
}

/* The frame, tick marks with two-glyph labels, and a legend with two entries. */
static void paint_axes_and_legend(Canvas *cv)
{
    int n = 0;
    paint_rect(cv, 30, 12, 466, 13, 80, 80, 80);
    paint_rect(cv, 30, 239, 466, 240, 80, 80, 80);
    if (!cv->look.drop_frame)
        paint_rect(cv, 30, 12, 31 + cv->look.frame_w, 240, 80, 80, 80);
    paint_rect(cv, 465, 12, 466, 240, 80, 80, 80);
    for (int i = 0; i < 8; i++) {
        double x = 50 + 55 * i;
        paint_rect(cv, x, 240, x + 1, 245, 80, 80, 80);
        paint_glyph(cv, &n, i % 6, x - 7, 249);
        paint_glyph(cv, &n, (i + 2) % 6, x + 2, 249);
    }
    paint_rect(cv, 40, 20, 52, 28, 200, 30, 30);
    for (int i = 0; i < 4; i++)
        paint_glyph(cv, &n, (i + 1) % 6, 56 + 8 * i, 19.5);
    paint_rect(cv, 40, 34, 52, 42, 20, 60, 200);
    for (int i = 0; i < 3; i++)
        paint_glyph(cv, &n, (i + 3) % 6, 56 + 8 * i, 33.5);
}

/* An orbit (a ring with its focus fixed), the sun at the focus, a planet, a filled box and a
 * small dark dot (an event mark). */
static void paint_orbit(Canvas *cv)
{
    const Look *lk = &cv->look;
    double a = 130 * (lk->a_scale > 0 ? lk->a_scale : 1), e = lk->e > 0 ? lk->e : 0.6;
    double fx = 200 + lk->dx + lk->orbit_dx, fy = 126 + lk->dy + lk->orbit_dy;
    Shape ring = {.kind = 1,
                  .cx = fx + a * e,
                  .cy = fy,
                  .a = a,
                  .b = a * sqrt(1 - e * e),
                  .hw = lk->ring_hw > 0 ? lk->ring_hw : 1};
    paint(cv, &ring, 20, 60, 200);
    Shape sun = {.kind = 2, .cx = fx, .cy = fy, .a = 6};
    paint(cv, &sun, 240, 160, 0);
    Shape planet = {.kind = 2, .cx = ring.cx + a * cos(2.2), .cy = fy + ring.b * sin(2.2), .a = 4};
    paint(cv, &planet, 200, 30, 30);
    paint_rect(cv, 400, 190, 440, 225, 40, 160, 60);
    Shape dot = {.kind = 2,
                 .cx = (lk->dot_x > 0 ? lk->dot_x : 337.3) + lk->dx,
                 .cy = (lk->dot_y > 0 ? lk->dot_y : 70.6) + lk->dy,
                 .a = lk->dot_r > 0 ? lk->dot_r : 2.5};
    if (!lk->drop_dot)
        paint(cv, &dot, 20, 20, 20);
}

/* A deterministic -1, 0 or +1 for pixel channel i. */
static int noise_at(uint32_t i)
{
    uint32_t h = i * 2654435761u;
    h ^= h >> 15;
    h *= 2246822519u;
    h ^= h >> 13;
    return (int)(h % 3) - 1;
}

/* Quantise the canvas into `img`, applying noise, channel swap and flips. */
static void canvas_to_image(const Canvas *cv, Image *img)
{
    const Look *lk = &cv->look;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            int sx = lk->flip_h ? W - 1 - x : x, sy = lk->flip_v ? H - 1 - y : y;
            const double *p = cv->px + 3 * ((size_t)sy * W + sx);
            uint8_t *q = image_row(img, y) + 4 * x;
            double bg = lk->background > 0 ? lk->background : 255;
            int inked = p[0] != bg || p[1] != bg || p[2] != bg;
            for (int k = 0; k < 3; k++) {
                int v = (int)lround(p[lk->swap_rb && k != 1 ? 2 - k : k]);
                if (lk->noise == 1 || (lk->noise == 2 && inked) ||
                    (lk->noise == 3 && v > 0 && v < 255))
                    v += noise_at((uint32_t)(3 * (y * W + x) + k) + 7919u * lk->seed);
                q[k] = (uint8_t)(v < 0 ? 0 : v > 255 ? 255 : v);
            }
            q[3] = 255;
        }
}

/* Draw the test figure with look `lk` into a new W x H image (caller frees). */
static int draw_figure(const Look *lk, Image *img)
{
    Canvas cv = {.px = malloc(sizeof(double) * 3 * W * H), .look = *lk};
    if (!cv.px || image_alloc(img, W, H) < 0) {
        free(cv.px);
        return -ENOMEM;
    }
    for (size_t i = 0; i < 3 * (size_t)W * H; i++)
        cv.px[i] = lk->background > 0 ? lk->background : 255;
    paint_axes_and_legend(&cv);
    paint_orbit(&cv);
    canvas_to_image(&cv, img);
    free(cv.px);
    return 0;
}

/* ---- helpers ---------------------------------------------------------------------------- */

static char tmpdir[64]; /* the mkdtemp directory everything is written to */

static void tmp_path(char *out, size_t n, const char *name)
{
    snprintf(out, n, "%s/%s", tmpdir, name);
}

static int write_png(const char *path, const Image *img)
{
    FILE *f = fopen(path, "wb");
    if (!f)
        return -errno;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        fclose(f);
        return -EIO;
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, (png_uint_32)img->width, (png_uint_32)img->height, 8,
                 PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < img->height; y++)
        png_write_row(png, image_row(img, y));
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    return fclose(f) == 0 ? 0 : -EIO;
}

static Color grey(int v)
{
    return (Color){v / 255.0f, v / 255.0f, v / 255.0f, 1};
}

/* The figure's record (layer 1) as a draw list would hold it: the frame, ticks and their
 * two-glyph labels, the legend, the orbit as a polyline, the sun, the planet, the box, the
 * dot and a title (`title`: the variation the tests make). Texts are unmeasured (no font). */
static int figure_record(GoldenRecord *rec, const char *title)
{
    static const char LETTERS[] = "FL7E14";
    DrawList dl;
    drawlist_init(&dl, W, H, grey(255));
    drawlist_set_role(&dl, ROLE_FRAME);
    Vec2 frame[5] = {{30.5f, 12.5f}, {465.5f, 12.5f}, {465.5f, 239.5f}, {30.5f, 239.5f},
                     {30.5f, 12.5f}};
    drawlist_polyline(&dl, frame, NULL, 5, (Stroke){.color = grey(80), .width = 1, .clip = -1});
    for (int i = 0; i < 8; i++) {
        float x = 50.5f + 55 * i;
        Vec2 tick[2] = {{x, 240}, {x, 245}};
        char label[3] = {LETTERS[i % 6], LETTERS[(i + 2) % 6], 0};
        drawlist_polyline(&dl, tick, NULL, 2, (Stroke){.color = grey(80), .width = 1, .clip = -1});
        drawlist_text(&dl, NULL, label, (Vec2){x, 249}, 9, ANCHOR_HCENTER | ANCHOR_TOP,
                      FONT_REGULAR, 0, grey(20), -1);
    }
    drawlist_set_role(&dl, ROLE_LEGEND);
    Vec2 box1[4] = {{40, 20}, {52, 20}, {52, 28}, {40, 28}};
    drawlist_polygon(&dl, box1, 4, (Color){200 / 255.0f, 30 / 255.0f, 30 / 255.0f, 1}, -1);
    drawlist_text(&dl, NULL, "LE14", (Vec2){56, 19.5f}, 9, ANCHOR_LEFT | ANCHOR_TOP, FONT_REGULAR,
                  0, grey(20), -1);
    Vec2 box2[4] = {{40, 34}, {52, 34}, {52, 42}, {40, 42}};
    drawlist_polygon(&dl, box2, 4, (Color){20 / 255.0f, 60 / 255.0f, 200 / 255.0f, 1}, -1);
    drawlist_text(&dl, NULL, "E1F", (Vec2){56, 33.5f}, 9, ANCHOR_LEFT | ANCHOR_TOP, FONT_REGULAR,
                  0, grey(20), -1);
    drawlist_set_role(&dl, ROLE_DATA);
    Vec2 ring[361];
    for (int i = 0; i <= 360; i++)
        ring[i] = (Vec2){(float)(278 + 130 * cos(i * PI / 180)), (float)(126 + 104 * sin(i * PI / 180))};
    drawlist_polyline(&dl, ring, NULL, 361,
                      (Stroke){.color = {20 / 255.0f, 60 / 255.0f, 200 / 255.0f, 1}, .width = 2,
                               .clip = -1});
    drawlist_set_role(&dl, ROLE_DECOR);
    drawlist_disc(&dl, (Vec2){200, 126}, 6, (Color){240 / 255.0f, 160 / 255.0f, 0, 1}, grey(0), 0, -1);
    drawlist_set_role(&dl, ROLE_MARK);
    drawlist_disc(&dl, (Vec2){(float)(278 + 130 * cos(2.2)), (float)(126 + 104 * sin(2.2))}, 4,
                  (Color){200 / 255.0f, 30 / 255.0f, 30 / 255.0f, 1}, grey(0), 0, -1);
    drawlist_disc(&dl, (Vec2){337.3f, 70.6f}, 2.5f, grey(20), grey(0), 0, -1);
    drawlist_set_role(&dl, ROLE_SHAPE);
    Vec2 box[4] = {{400, 190}, {440, 190}, {440, 225}, {400, 225}};
    drawlist_polygon(&dl, box, 4, (Color){40 / 255.0f, 160 / 255.0f, 60 / 255.0f, 1}, -1);
    drawlist_set_role(&dl, ROLE_TITLE);
    drawlist_text(&dl, NULL, title, (Vec2){240, 2}, 10, ANCHOR_HCENTER | ANCHOR_TOP, FONT_BOLD, 0,
                  grey(20), -1);
    int rc = dl.oom ? -ENOMEM : golden_record_make(&dl, rec);
    drawlist_free(&dl);
    return rc;
}

/* golden_update with a fresh record of the figure titled `title`. */
static int update_with(GoldenBaseline *b, const char *scene, const char *fp, const char *summary,
                       const char *title, const Image *img)
{
    GoldenRecord rec;
    int rc = figure_record(&rec, title);
    rec.width = img->width, rec.height = img->height; /* the figure's canvas is the picture's */
    if (rc == 0)
        rc = golden_update(b, scene, fp, summary, &rec, img);
    golden_record_free(&rec);
    return rc;
}

/* Compare look `lk` with baseline `b` as an unknown renderer and report the verdict. */
static void check_look(const GoldenBaseline *b, const char *name, const Look *lk, int want_pass)
{
    Image img;
    GoldenVerdict v = {0};
    int rc = draw_figure(lk, &img);
    if (rc == 0)
        rc = golden_compare(b, NULL, &img, NULL, &v);
    printf("      %-28s cell %3.0f block %3.0f mean %4.2f spread %2d: %s\n", name, v.worst,
           v.worst_block, v.mean, v.n_spread, v.why);
    char label[96];
    snprintf(label, sizeof label, "golden fuzzy %s: %s", want_pass ? "passes" : "fails", name);
    CHECK(label, rc == 0 && v.pass == want_pass && !v.exact && !v.known);
    image_free(&img);
}

/* Compare look `lk` with baseline `b`; returns how close it came to the limits: the largest
 * of cell / cell tolerance, block / block tolerance, mean / mean tolerance and cells off by
 * GOLDEN_SPREAD_LEVEL / spread tolerance (default tolerances), so <= 1 passes. The raw numbers
 * go to *v. */
static double measure(const GoldenBaseline *b, const Look *lk, GoldenVerdict *v)
{
    Image img;
    memset(v, 0, sizeof *v);
    if (draw_figure(lk, &img) == 0)
        golden_compare_fuzzy(b, &img, NULL, v);
    image_free(&img);
    return fmax(fmax(v->worst / GOLDEN_DEFAULT_CELL_TOL, v->worst_block / GOLDEN_DEFAULT_BLOCK_TOL),
                fmax(v->mean / GOLDEN_DEFAULT_MEAN_TOL,
                     v->n_spread / (double)GOLDEN_DEFAULT_SPREAD_TOL));
}

/* The extremes of a sweep. */
typedef struct Sweep {
    double ratio, cell, block, mean, spread; /* max (passing sweeps) or min (failing ones) */
    int n, wrong;                    /* cases, and cases with the wrong verdict */
} Sweep;

/* For a failing sweep the minimum of the ratio says how clearly the least visible case
 * failed; the other minima are each over all cases (a case may fail by one measure only). */
static void sweep_add(Sweep *sw, const GoldenVerdict *v, double ratio, int want_pass)
{
    double (*pick)(double, double) = want_pass ? fmax : fmin;
    if (sw->n == 0)
        *sw = (Sweep){ratio, v->worst, v->worst_block, v->mean, v->n_spread, 0, 0};
    sw->ratio = pick(sw->ratio, ratio);
    sw->cell = pick(sw->cell, v->worst);
    sw->block = pick(sw->block, v->worst_block);
    sw->mean = pick(sw->mean, v->mean);
    sw->spread = pick(sw->spread, v->n_spread);
    sw->n++;
    sw->wrong += v->pass != want_pass;
}

static void sweep_report(const char *name, const Sweep *sw, int want_pass)
{
    printf("      sweep %-36s %3d cases, %s cell %2.0f block %2.0f mean %4.2f spread %2.0f ratio "
           "%4.2f\n",
           name, sw->n, want_pass ? "max" : "min", sw->cell, sw->block, sw->mean, sw->spread,
           sw->ratio);
    char label[96];
    snprintf(label, sizeof label, "golden sweep %s: all %s", name, want_pass ? "pass" : "fail");
    CHECK(label, sw->n > 0 && sw->wrong == 0);
}

/* ---- tests ------------------------------------------------------------------------------ */

static void test_digests(void)
{
    char d[33], t[17];
    uint8_t px[4] = {1, 2, 3, 4};
    Image one = {.width = 1, .height = 1, .stride = 4, .rgba = px};
    /* reference values from an independent big-integer FNV-1a in Python */
    CHECK("golden digest of a 1x1 image matches FNV-1a 128",
          strcmp(golden_digest(&one, d), "b38305a9579ee37badb28d49c42bf395") == 0);
    CHECK("golden text hash of \"\" is the FNV-1a 64 basis",
          strcmp(golden_text_hash("", t), "cbf29ce484222325") == 0);
    CHECK("golden text hash of \"a\"", strcmp(golden_text_hash("a", t), "af63dc4c8601ec8c") == 0);

    /* stride padding is ignored; any pixel change is not */
    Image a, padded = {.width = 3, .height = 2, .stride = 16};
    uint8_t buf[32];
    image_alloc(&a, 3, 2);
    for (int i = 0; i < 24; i++)
        a.rgba[i] = (uint8_t)(7 * i + 1);
    memset(buf, 0xee, sizeof buf);
    for (int y = 0; y < 2; y++)
        memcpy(buf + 16 * y, a.rgba + 12 * y, 12);
    padded.rgba = buf;
    char d2[33];
    golden_digest(&a, d);
    CHECK("golden digest ignores stride padding", strcmp(d, golden_digest(&padded, d2)) == 0);
    a.rgba[13] ^= 1;
    CHECK("golden digest changes with one bit", strcmp(d, golden_digest(&a, d2)) != 0);
    a.rgba[13] ^= 1;
    Image transposed = {.width = 2, .height = 3, .stride = 8, .rgba = a.rgba};
    CHECK("golden digest covers the size", strcmp(d, golden_digest(&transposed, d2)) != 0);
    image_free(&a);
}

/* Signature values of a 40x33 image (2x2 cells; the right column of cells is 8 px wide, the
 * bottom row 1 px tall), worked out by hand from the formula of golden.h. With n pixels in a
 * cell and the weights w = COS32 / 4096 or SIN32 / 4096 (golden_sig.c's tables), a detail
 * value is 128 + round(mean((I - mean I) w)). The weights of one full period sum to zero, so
 * for ink of intensity 0 on white covering pixels P the detail is
 * 128 + round(-255 * sum over P of w / n) whenever the weights of the other axis sum to zero
 * over P's rows or columns too. */
static void test_signature_values(void)
{
    Image img;
    GoldenSignature s;
    image_alloc(&img, 40, 33);
    memset(img.rgba, 255, (size_t)img.stride * 33);
    /* cell (0, 0): a black column at x = 1, y 0..31 */
    for (int y = 0; y < 32; y++)
        memset(image_row(&img, y) + 4 * 1, 0, 3);
    /* cell (1, 0), 8 x 32 px: a black row at y = 5, x 32..39 */
    memset(image_row(&img, 5) + 4 * 32, 0, 4 * 8);
    for (int x = 32; x < 40; x++)
        image_row(&img, 5)[4 * x + 3] = 255;
    /* cell (0, 1), 32 x 1 px: transparent black; cell (1, 1), 8 x 1 px: black at alpha 128 */
    for (int x = 0; x < 40; x++) {
        uint8_t *p = image_row(&img, 32) + 4 * x;
        p[0] = p[1] = p[2] = 0;
        p[3] = x < 32 ? 0 : 128;
    }
    int rc = golden_signature(&img, &s);
    CHECK("golden signature of 40x33 has 2x2 cells of 32 px",
          rc == 0 && s.cols == 2 && s.rows == 2 && s.cell == 32 && s.width == 40 && s.height == 33);
    if (rc != 0) {
        image_free(&img);
        return;
    }
    const unsigned char *c = s.data;
    printf("      cells: %d %d %d %d %d | %d %d %d %d %d | %d %d %d %d %d | %d %d %d %d %d\n", c[0],
           c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8], c[9], c[10], c[11], c[12], c[13], c[14],
           c[15], c[16], c[17], c[18], c[19]);
    /* cell (0, 0): mean 255 * 31/32 = 247.03 -> 247; x cos: -255 * (3920 / 4096) / 32 = -7.63
     * -> 120; x sin: -255 * (1189 / 4096) / 32 = -2.31 -> 126; the column spans every row,
     * whose y weights sum to zero: y details 128 */
    CHECK("golden signature: cell 0 mean", c[0] == 247);
    CHECK("golden signature: cell 0 x details", c[1] == 120 && c[2] == 126);
    CHECK("golden signature: cell 0 y details", c[3] == 128 && c[4] == 128);
    /* cell (1, 0), n = 256: mean 255 * 31/32 -> 247; the row fills the cell's width, so the x
     * details stay 128 although the partial cell's x weights do not sum to zero; y cos:
     * -255 * 8 * (1931 / 4096) / 256 = -3.76 -> 124; y sin: -255 * (3612 / 4096) / 32 = -7.03
     * -> 121 */
    c = s.data + GOLDEN_CHANNELS;
    CHECK("golden signature: partial cell, values in channel order",
          c[0] == 247 && c[1] == 128 && c[2] == 128 && c[3] == 124 && c[4] == 121);
    /* transparent counts as white; alpha 128 over white: (255 * 127 + 127) / 255 = 127 */
    c = s.data + 2 * GOLDEN_CHANNELS;
    CHECK("golden signature composites over white",
          c[0] == 255 && c[1] == 128 && c[2] == 128 && c[3] == 128 && c[4] == 128);
    c = s.data + 3 * GOLDEN_CHANNELS;
    CHECK("golden signature of half-transparent black", c[0] == 127 && c[1] == 128 && c[4] == 128);
    golden_signature_free(&s);
    CHECK("golden signature free zeroes", s.data == NULL && s.cols == 0);
    image_free(&img);

    /* the detail weights are periodic with the cell: a column at x = 31 (last of cell 0) and
     * one at x = 32 (first of cell 1) both give x cos 128 + round(-255 * 4076 / 4096 / 32)
     * = 120 and x sin 128 + round(-/+255 * 401 / 4096 / 32) = 127 or 129, in their cells */
    image_alloc(&img, 64, 32);
    int ok = 1;
    for (int k = 0; k < 2; k++) {
        memset(img.rgba, 255, (size_t)img.stride * 32);
        for (int y = 0; y < 32; y++)
            memset(image_row(&img, y) + 4 * (31 + k), 0, 3);
        ok &= golden_signature(&img, &s) == 0;
        const unsigned char *in = s.data ? s.data + k * GOLDEN_CHANNELS : NULL;
        const unsigned char *other = s.data ? s.data + (1 - k) * GOLDEN_CHANNELS : NULL;
        ok &= in && in[0] == 247 && in[1] == 120 && in[2] == (k ? 127 : 129) && in[3] == 128 &&
              other[0] == 255 && other[1] == 128 && other[2] == 128;
        golden_signature_free(&s);
    }
    CHECK("golden signature: a line crossing a cell border keeps its x cos detail", ok);
    image_free(&img);
    Image empty = {0};
    CHECK("golden signature of an empty image is refused",
          golden_signature(&empty, &s) == -EINVAL && s.data == NULL);
}

/* The thresholds on single cases (numbers printed for the record). What the design promises
 * (golden.h): pictures equal up to +-1-level noise pass; real changes fail, down to a line
 * 1 px wider, a shape moved by 2 px, a glyph-sized blob removed, the background a level
 * darker all over. Measured (default tolerances: cell 4, block 8, mean 0.3, more than 4 cells
 * off by 2 or more), as cell / block / mean / cells off by 2+:
 *   noise on ink, unclamped noise     1 / 1 / 0.01 / 0   pass
 *   orbit 2 px right                  4 / 2 / 0.33 / 9   fails (mean, spread)
 *   orbit 2 px down                   4 / 3 / 0.42 / 15  fails (mean, spread)
 *   orbit line 2 -> 3 px              6 / 13 / 0.90 / 26 fails
 *   frame side 1 -> 2 px              6 / 12 / 0.31 / 8  fails
 *   frame side missing                5 / 10 / 0.27 / 8  fails
 *   dot r 2.5 px missing (in a cell)  5 / 5 / 0.04 / 1   fails (cell)
 *   glyph E missing (tick, legend)    5 / 9, 7 / 7       fails
 *   background 255 -> 254             1 / 4 / 0.99 / 0   fails (mean)
 *   orbit axis +2 %, e 0.62           8, 5 / 4 / 0.6 / 22 fails
 *   everything 2 px right             11 / 12 / 1.39 / 42 fails
 *   flips                             126 / 233          fail */
static void test_fuzzy_thresholds(const GoldenBaseline *b)
{
    struct {
        const char *name;
        Look look;
        int pass;
    } cases[] = {
        {"noise +-1 level on ink", {.noise = 2}, 1},
        {"noise +-1 level, unclamped", {.noise = 3}, 1},
        {"orbit shifted 2 px", {.orbit_dx = 2}, 0},
        {"orbit shifted 2 px down", {.orbit_dy = 2}, 0},
        {"orbit line 1 px wider", {.ring_hw = 1.5}, 0},
        {"frame side 1 px wider", {.frame_w = 1}, 0},
        {"frame side (1 px) missing", {.drop_frame = 1}, 0},
        {"dot (r 2.5 px) missing", {.drop_dot = 1}, 0},
        {"tick label glyph E missing", {.drop_glyph = 4}, 0},
        {"legend glyph E missing", {.drop_glyph = 19}, 0},
        {"background 1 level darker", {.background = 254}, 0},
        {"orbit axis +2 %", {.a_scale = 1.02}, 0},
        {"eccentricity 0.62", {.e = 0.62}, 0},
        {"everything 2 px right", {.dx = 2}, 0},
        {"flipped vertically", {.flip_v = 1}, 0},
        {"flipped horizontally", {.flip_h = 1}, 0},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
        check_look(b, cases[i].name, &cases[i].look, cases[i].pass);
    /* for the record only, no verdict asserted. Noise clamped at white darkens the background
     * by a third of a level on average (1 / 3 / 0.32: fails by the mean, see the sweeps); the
     * thin glyph 7 (18 px^2 of ink) removed passes (4 / 5 / 0.04 / 1), see the sweeps; another
     * antialiasing (1 / 2 / 0.14 at most) passes; the whole figure 0.25 px off fails by the
     * mean (2 / 4 / 0.35), a change the real renderers do not make; the signature holds
     * intensity only, so swapping R and B (0 / 0 / 0) is for layer 1, the record, to see */
    struct {
        const char *name;
        Look look;
    } record[] = {
        {"noise clamped at white", {.noise = 1}},
        {"tick label glyph 7 missing", {.drop_glyph = 5}},
        {"AA filter width 1.5 px", {.fw = 1.5}},
        {"AA filter width 0.7 px", {.fw = 0.7}},
        {"4x4 supersampling", {.ss = 4}},
        {"offset 0.25 px", {.dx = 0.25, .dy = 0.25}},
        {"glyphs 0.5 px (hinting)", {.glyph_dx = 0.5}},
        {"R and B swapped", {.swap_rb = 1}},
    };
    for (size_t i = 0; i < sizeof record / sizeof record[0]; i++) {
        GoldenVerdict v;
        measure(b, &record[i].look, &v);
        printf("      (record) %-26s cell %3.0f block %3.0f mean %4.2f spread %2d: %s\n",
               record[i].name, v.worst, v.worst_block, v.mean, v.n_spread,
               v.pass ? "passes" : "fails");
    }
}

/* Sweeps of the promise, each failing case from 4 sub-pixel placements of the whole figure
 * (each with its own baseline) and with unbiased noise on top. */
static void sweeps(void)
{
    Sweep noise = {0}, orbit = {0}, wider = {0}, bg = {0}, blob = {0};
    int clamped_fail = 0, glyph_pass = 0, glyph_n = 0;
    double clamped_mean = 0;
    GoldenVerdict v;
    for (int ph = 0; ph < 4; ph++) {
        Image img;
        GoldenBaseline b = {0};
        Look base = {.dx = 0.25 * ph, .dy = 0.3 * ph};
        draw_figure(&base, &img);
        update_with(&b, "sweep", "painter", "", "Orbit", &img);
        image_free(&img);
        for (unsigned seed = 0; seed < 25; seed++)
            for (int mode = 1; mode <= 3; mode++) {
                Look lk = base;
                lk.noise = mode, lk.seed = seed;
                if (mode > 1) {
                    sweep_add(&noise, &v, measure(&b, &lk, &v), 1);
                    continue;
                }
                measure(&b, &lk, &v);
                clamped_fail += !v.pass;
                clamped_mean = fmax(clamped_mean, v.mean);
            }
        for (int n = 0; n < 2; n++) {
            Look nb = base;
            nb.noise = n ? 3 : 0, nb.seed = 99;
            for (int d = 0; d < 8; d++) {
                Look lk = nb;
                lk.orbit_dx += 2 * cos(d * PI / 4);
                lk.orbit_dy += 2 * sin(d * PI / 4);
                sweep_add(&orbit, &v, measure(&b, &lk, &v), 0);
            }
            Look lk = nb;
            lk.ring_hw = 1.5;
            sweep_add(&wider, &v, measure(&b, &lk, &v), 0);
            lk = nb;
            lk.frame_w = 1;
            sweep_add(&wider, &v, measure(&b, &lk, &v), 0);
            lk = nb;
            lk.background = 254;
            sweep_add(&bg, &v, measure(&b, &lk, &v), 0);
            for (int g = 1; g <= 23; g++) {
                lk = nb;
                lk.drop_glyph = g;
                measure(&b, &lk, &v);
                glyph_pass += v.pass;
                glyph_n++;
            }
        }
        golden_baseline_free(&b);
    }
    /* a dark disc of 8 px across (a 9 px glyph's box) removed, centred at 81 places over a
     * cell corner (x 316..324, y 60..68: the cells meet at 320, 64) */
    for (int iy = 0; iy < 9; iy++)
        for (int ix = 0; ix < 9; ix++) {
            Image img;
            GoldenBaseline b = {0};
            Look base = {.dot_x = 316 + ix, .dot_y = 60 + iy, .dot_r = 4};
            draw_figure(&base, &img);
            update_with(&b, "blob", "painter", "", "Orbit", &img);
            image_free(&img);
            Look lk = base;
            lk.drop_dot = 1;
            sweep_add(&blob, &v, measure(&b, &lk, &v), 0);
            golden_baseline_free(&b);
        }
    /* measured, as cell / block / mean / cells off by 2+ (the maxima for noise, the minima for
     * the changes, each over all cases) and the ratio to the limits (<= 1 passes, see
     * measure): noise 1 / 1 / 0.03 / 0, ratio 0.25; orbit moved 3 / 1 / 0.32 / 8, 2.0 (the
     * weakest cases fail by the mean and the spread, not by one cell); a line 1 px wider
     * 3 / 12 / 0.31 / 8, 2.0; background 1 / 4 / 0.96 / 0, 3.2; blob 3 / 11 / 0.08 / 1, 1.38
     * (by the block: the least is 11 levels of ink for 8 allowed) */
    sweep_report("noise +-1 on ink or unclamped", &noise, 1);
    sweep_report("orbit moved 2 px, 8 dirs", &orbit, 0);
    sweep_report("orbit or frame line 1 px wider", &wider, 0);
    sweep_report("background 1 level darker", &bg, 0);
    sweep_report("blob of 8 px removed, 81 places", &blob, 0);
    /* For the record, no verdict asserted. Noise clamped at white darkens the background by a
     * third of a level on average: a change all over the picture, which the mean tolerance
     * (0.3) is there to catch; it fails that way about half the time (measured: 44 of 100,
     * mean up to 0.35). A glyph of this painter is 14 to 29 px^2 of ink, 3 to 6.6 levels of
     * one cell's mean: its removal fails only when over 4 levels of it fall in one cell
     * (measured: 105 of 184 removals pass); text changes are for layer 1, the
     * record, to say. A disc of radius 2.5 px removed fails in 20 of the 81 places above,
     * radius 3 in 52, radius 3.5 in 77. */
    printf("      (record) noise clamped at white: %d of 100 fail, mean up to %.2f\n", clamped_fail,
           clamped_mean);
    printf("      (record) a glyph removed: %d of %d pass\n", glyph_pass, glyph_n);
}

/* The renderer rules of golden_compare: any approved digest passes exactly; a known
 * renderer with other pixels fails however close they are (strict); an unknown one is
 * compared fuzzily; golden_compare_fuzzy always compares fuzzily. */
static void test_compare_rules(const Image *ref)
{
    GoldenBaseline b = {0};
    GoldenVerdict v;
    Image noisy, noisy2, moved;
    draw_figure(&(Look){.noise = 3, .seed = 1}, &noisy);
    draw_figure(&(Look){.noise = 3, .seed = 2}, &noisy2);
    draw_figure(&(Look){.orbit_dx = 3}, &moved);
    update_with(&b, "rules", "renderer A", "A", "Orbit", ref);
    int rc = golden_compare(&b, "renderer A", ref, NULL, &v);
    CHECK("golden compare: a known renderer's own pixels pass exactly",
          rc == 0 && v.exact && v.pass && v.known && v.worst == 0 && strstr(v.why, "pixels exact"));
    rc = golden_compare(&b, "renderer A", &noisy, NULL, &v);
    if (!CHECK("golden compare: a known renderer must reproduce its pixels (strict)",
               rc == 0 && !v.exact && !v.pass && v.known &&
                   strstr(v.why, "pixels differ from what this renderer") &&
                   strstr(v.why, "fuzzy pass")))
        printf("      %s\n", v.why);
    printf("      %s\n", v.why);
    rc = golden_compare_fuzzy(&b, &noisy, NULL, &v);
    CHECK("golden compare fuzzy: the same pixels pass for the known renderer",
          rc == 0 && !v.exact && v.pass && !v.known && v.worst <= 1);
    rc = golden_compare(&b, "renderer Z", &noisy, NULL, &v);
    CHECK("golden compare: an unknown renderer passes fuzzily",
          rc == 0 && !v.exact && v.pass && !v.known && strstr(v.why, "fuzzy pass"));
    rc = golden_compare(&b, NULL, &noisy, NULL, &v);
    CHECK("golden compare: a NULL fingerprint is an unknown renderer", rc == 0 && v.pass && !v.known);
    rc = golden_compare(&b, "renderer Z", &moved, NULL, &v);
    CHECK("golden compare: an unknown renderer fails on a real change", rc == 0 && !v.pass && !v.known);
    rc = golden_compare_fuzzy(&b, &moved, NULL, &v);
    CHECK("golden compare fuzzy: a real change fails", rc == 0 && !v.pass);
    /* a second approved renderer: its digest passes for anyone, the first one included */
    update_with(&b, "rules", "renderer B", "B", "Orbit", &noisy);
    CHECK("golden compare rules: two renderers", b.n_exact == 2);
    rc = golden_compare(&b, "renderer A", &noisy, NULL, &v);
    CHECK("golden compare: another approved renderer's digest passes",
          rc == 0 && v.exact && v.pass && v.known && strstr(v.why, ", not this one"));
    rc = golden_compare(&b, "renderer Z", ref, NULL, &v);
    CHECK("golden compare: an approved digest passes for an unknown renderer",
          rc == 0 && v.exact && v.pass && !v.known);
    rc = golden_compare(&b, "renderer B", &noisy2, NULL, &v);
    CHECK("golden compare: the second known renderer is strict too", rc == 0 && !v.pass && v.known);
    /* tolerances are honoured: the noise differs by 1 level in some cells */
    GoldenTolerance tight = {.cell = 0.5};
    rc = golden_compare(&b, NULL, &noisy2, &tight, &v);
    CHECK("golden compare: a tighter cell tolerance is honoured",
          rc == 0 && !v.pass && v.n_bad_cells > 0 && strstr(v.why, "over 0 levels"));
    GoldenTolerance loose = {.cell = 20, .block = 40, .mean = 2, .spread = 1000};
    rc = golden_compare(&b, NULL, &moved, &loose, &v);
    CHECK("golden compare: looser tolerances are honoured", rc == 0 && v.pass);
    Image small;
    image_alloc(&small, W, H - 1);
    rc = golden_compare(&b, NULL, &small, NULL, &v);
    CHECK("golden compare: a size mismatch fails", rc == 0 && !v.pass && strstr(v.why, "size"));
    image_free(&small);
    CHECK("golden compare rejects a NULL image", golden_compare(&b, NULL, NULL, NULL, &v) == -EINVAL);
    CHECK("golden compare fuzzy rejects a NULL baseline",
          golden_compare_fuzzy(NULL, ref, NULL, &v) == -EINVAL);
    GoldenBaseline none = {0};
    rc = golden_compare(&none, NULL, ref, NULL, &v);
    CHECK("golden compare: no signature fails", rc == 0 && !v.pass && strstr(v.why, "no signature"));
    golden_baseline_free(&b);
    image_free(&noisy);
    image_free(&noisy2);
    image_free(&moved);
}

/* Whether the baseline's renderers are, oldest first, those named (NULL-terminated). */
static int renderers_are(const GoldenBaseline *b, const char *const *fps)
{
    int n = 0;
    for (; fps[n]; n++) {
        char h[17];
        if (n >= b->n_exact || strcmp(b->exact[n].fp_hash, golden_text_hash(fps[n], h)) != 0)
            return 0;
    }
    return n == b->n_exact;
}

/* Whether the record holds a text `t`. */
static int find_title(const GoldenRecord *r, const char *t)
{
    for (int i = 0; i < r->n_entries; i++)
        if (r->entries[i].text && strcmp(r->entries[i].text, t) == 0)
            return 1;
    return 0;
}

/* golden_update: renderers kept oldest first, at most GOLDEN_MAX_RENDERERS; other renderers'
 * digests dropped when the record changed or the picture fails the fuzzy test. */
static void test_update(const Image *ref)
{
    GoldenBaseline b = {0};
    Image nz[4], moved, small;
    GoldenVerdict v;
    char d[33];
    for (int i = 0; i < 4; i++)
        draw_figure(&(Look){.noise = 3, .seed = 10 + (unsigned)i}, &nz[i]);
    draw_figure(&(Look){.orbit_dx = 3}, &moved);
    image_alloc(&small, W / 2, H / 2);
    memset(small.rgba, 255, (size_t)small.stride * small.height);
    int rc = update_with(&b, "u", "renderer A", "Mesa llvmpipe", "Orbit", ref);
    CHECK("golden update: first renderer", rc == 0 && renderers_are(&b, (const char *[]){"renderer A", NULL}) &&
                                               !strcmp(b.scene, "u") && b.width == W &&
                                               b.height == H && b.sig.cols == 15 && b.sig.rows == 9);
    CHECK("golden update: digest and summary stored",
          b.n_exact == 1 && !strcmp(b.exact[0].digest, golden_digest(ref, d)) &&
              !strcmp(b.exact[0].summary, "Mesa llvmpipe"));
    GoldenRecord rec;
    figure_record(&rec, "Orbit");
    GoldenRecordDiff rd;
    golden_record_compare(&rec, &b.rec, &rd);
    CHECK("golden update: the record is copied", rd.n == 0 && b.rec.n_entries == rec.n_entries &&
                                                     b.rec.entries != rec.entries);
    golden_record_free(&rec);
    /* the hashes of renderers A, B, C, D sort as B C A D, so the order checked here is the
     * order of recording, not of hashes */
    update_with(&b, "u", "renderer B", "B", "Orbit", &nz[0]);
    update_with(&b, "u", "renderer C", "C", "Orbit", &nz[1]);
    CHECK("golden update: three renderers kept oldest first",
          renderers_are(&b, (const char *[]){"renderer A", "renderer B", "renderer C", NULL}));
    CHECK("golden update: the signature is the newest picture's",
          golden_compare_fuzzy(&b, &nz[1], NULL, &v) == 0 && v.worst == 0);
    update_with(&b, "u", "renderer D", "D", "Orbit", &nz[2]);
    CHECK("golden update: a fourth renderer drops the oldest",
          renderers_are(&b, (const char *[]){"renderer B", "renderer C", "renderer D", NULL}));
    rc = golden_compare(&b, "renderer A", ref, NULL, &v);
    CHECK("golden update: the dropped renderer is unknown again, compared fuzzily",
          rc == 0 && !v.exact && !v.known && v.pass);
    update_with(&b, "u", "renderer B", "B again", "Orbit", &nz[3]);
    CHECK("golden update: re-recording a renderer replaces it and makes it the newest",
          renderers_are(&b, (const char *[]){"renderer C", "renderer D", "renderer B", NULL}) &&
              !strcmp(b.exact[2].digest, golden_digest(&nz[3], d)) &&
              !strcmp(b.exact[2].summary, "B again"));
    rc = golden_compare(&b, "renderer B", &nz[0], NULL, &v);
    CHECK("golden update: the replaced digest no longer passes its renderer", rc == 0 && !v.pass && v.known);
    /* the record changed, the picture the same: the others are stale */
    update_with(&b, "u", "renderer D", "D", "Orbit 2", &nz[2]);
    CHECK("golden update: a changed record drops the other renderers",
          renderers_are(&b, (const char *[]){"renderer D", NULL}) && find_title(&b.rec, "Orbit 2"));
    /* the same record and a picture within the fuzzy tolerance keep the others; a picture
     * beyond it (the orbit moved 3 px) drops them */
    update_with(&b, "u", "renderer C", "C", "Orbit 2", &nz[1]);
    CHECK("golden update: an unchanged figure keeps the others",
          renderers_are(&b, (const char *[]){"renderer D", "renderer C", NULL}));
    update_with(&b, "u", "renderer C", "C", "Orbit 2", &moved);
    CHECK("golden update: a picture failing the fuzzy test drops the others",
          renderers_are(&b, (const char *[]){"renderer C", NULL}));
    rc = golden_compare(&b, "renderer D", &nz[2], NULL, &v);
    CHECK("golden update: the stale picture now fails", rc == 0 && !v.exact && !v.pass && !v.known);
    update_with(&b, "u", "renderer D", "D", "Orbit 2", &moved);
    update_with(&b, "u", "renderer C", "C", "Orbit 2", &small);
    CHECK("golden update: a new size drops the others",
          renderers_are(&b, (const char *[]){"renderer C", NULL}) && b.width == W / 2 &&
              b.sig.cols == 8 && b.sig.rows == 5);
    /* summaries: control characters become spaces, at most 60 characters; NULL is "" */
    update_with(&b, "u", NULL, NULL, "Orbit 2", &small);
    update_with(&b, "u", "renderer E",
                "tab\there, newline\nthere; and then a long tail that goes past sixty characters",
                "Orbit 2", &small);
    CHECK("golden update: a NULL fingerprint is the empty one, its summary empty",
          b.n_exact == 3 && !strcmp(b.exact[1].fp_hash, "cbf29ce484222325") &&
              !strcmp(b.exact[1].summary, ""));
    CHECK("golden update: summary cleaned and cut to 60 characters",
          b.n_exact == 3 &&
              !strcmp(b.exact[2].summary, "tab here, newline there; and then a long tail that goes past"));
    /* refusals leave the baseline as it was */
    char before[33];
    snprintf(before, sizeof before, "%s", b.exact[2].digest);
    figure_record(&rec, "Orbit 2");
    CHECK("golden update rejects a NULL image", golden_update(&b, "u", "A", "", &rec, NULL) == -EINVAL);
    CHECK("golden update rejects a NULL record", golden_update(&b, "u", "A", "", NULL, ref) == -EINVAL);
    CHECK("golden update rejects an empty scene name", golden_update(&b, "", "A", "", &rec, ref) == -EINVAL);
    CHECK("golden update rejects a scene name with a space",
          golden_update(&b, "a b", "A", "", &rec, ref) == -EINVAL);
    CHECK("golden update: a refusal changes nothing",
          b.n_exact == 3 && !strcmp(b.scene, "u") && b.width == W / 2 &&
              !strcmp(b.exact[2].digest, before));
    golden_record_free(&rec);
    golden_baseline_free(&b);
    CHECK("golden baseline free zeroes",
          b.exact == NULL && b.n_exact == 0 && !b.sig.data && !b.scene && !b.rec.entries);
    golden_baseline_free(&b);
    for (int i = 0; i < 4; i++)
        image_free(&nz[i]);
    image_free(&moved);
    image_free(&small);
}

static char *read_all(const char *path, long *len)
{
    FILE *f = fopen(path, "rb");
    char *buf = NULL;
    if (f && fseek(f, 0, SEEK_END) == 0 && (*len = ftell(f)) >= 0 && fseek(f, 0, SEEK_SET) == 0 &&
        (buf = malloc((size_t)*len + 1)) && fread(buf, 1, (size_t)*len, f) == (size_t)*len)
        buf[*len] = '\0';
    else {
        free(buf);
        buf = NULL;
    }
    if (f)
        fclose(f);
    return buf;
}

static void write_all(const char *path, const char *text, size_t n)
{
    FILE *f = fopen(path, "wb");
    if (f) {
        fwrite(text, 1, n, f);
        fclose(f);
    }
}

/* The longest line of a text whose first characters are not one of the prefixes `skip`
 * (NULL-terminated; NULL: none skipped). */
static size_t longest_line(const char *text, const char *const *skip)
{
    size_t best = 0;
    for (const char *p = text; p && *p;) {
        const char *end = strchr(p, '\n');
        size_t len = end ? (size_t)(end - p) : strlen(p);
        int skipped = 0;
        for (int i = 0; skip && skip[i]; i++)
            skipped |= strncmp(p, skip[i], strlen(skip[i])) == 0;
        if (!skipped && len > best)
            best = len;
        p = end ? end + 1 : NULL;
    }
    return best;
}

/* The number (1-based) of the first line of `text` that starts with `prefix`, or 0. */
static int line_of(const char *text, const char *prefix)
{
    int n = 1;
    for (const char *p = text; p && *p; n++) {
        if (strncmp(p, prefix, strlen(prefix)) == 0)
            return n;
        p = strchr(p, '\n');
        p = p ? p + 1 : NULL;
    }
    return 0;
}

static int baselines_equal(const GoldenBaseline *a, const GoldenBaseline *b)
{
    if (strcmp(a->scene, b->scene) || a->width != b->width || a->height != b->height ||
        a->n_exact != b->n_exact || a->sig.cols != b->sig.cols || a->sig.rows != b->sig.rows ||
        a->sig.cell != b->sig.cell || a->sig.width != b->sig.width)
        return 0;
    for (int i = 0; i < a->n_exact; i++)
        if (strcmp(a->exact[i].fp_hash, b->exact[i].fp_hash) ||
            strcmp(a->exact[i].digest, b->exact[i].digest) ||
            strcmp(a->exact[i].summary, b->exact[i].summary))
            return 0;
    GoldenRecordDiff d;
    if (golden_record_compare(&a->rec, &b->rec, &d) != 0 || d.n != 0 ||
        a->rec.n_entries != b->rec.n_entries || a->rec.n_styles != b->rec.n_styles)
        return 0;
    return memcmp(a->sig.data, b->sig.data, (size_t)a->sig.cols * a->sig.rows * GOLDEN_CHANNELS) ==
           0;
}

/* Replace line `line` (1-based) of `text` by `with` (several lines, or none when ""), write
 * it to `path`, load it, and check that loading fails with "path:want_line: " and a message
 * holding `what`, the baseline left zeroed. */
static void check_corrupt(const char *path, const char *text, int line, const char *with,
                          int want_line, const char *what, const char *name)
{
    const char *p = text;
    for (int i = 1; i < line && p; i++)
        p = strchr(p, '\n') ? strchr(p, '\n') + 1 : NULL;
    if (line < 1 || !p) {
        CHECK(name, 0);
        return;
    }
    const char *end = strchr(p, '\n');
    size_t head = (size_t)(p - text), tail_at = end ? (size_t)(end + 1 - text) : strlen(text);
    size_t n = head + strlen(with) + strlen(text + tail_at);
    char *bad = malloc(n + 1), want[600], err[600] = "";
    memcpy(bad, text, head);
    strcpy(bad + head, with);
    strcat(bad, text + tail_at);
    write_all(path, bad, n);
    GoldenBaseline b;
    int rc = golden_load(path, &b, err, sizeof err);
    snprintf(want, sizeof want, "%s:%d: ", path, want_line);
    if (!CHECK(name, rc == -EINVAL && strncmp(err, want, strlen(want)) == 0 && strstr(err, what) &&
                         b.scene == NULL && b.n_exact == 0 && b.sig.data == NULL))
        printf("      rc %d err '%s' want prefix '%s' and '%s'\n", rc, err, want, what);
    free(bad);
}

static void test_save_load(const Image *ref)
{
    char path[128], path2[128], err[600] = "";
    tmp_path(path, sizeof path, "orbit_test.txt");
    tmp_path(path2, sizeof path2, "orbit_test_2.txt");
    GoldenBaseline b = {0}, c = {0};
    Image alt, alt2;
    draw_figure(&(Look){.noise = 3, .seed = 5}, &alt);
    draw_figure(&(Look){.noise = 2, .seed = 6}, &alt2);
    update_with(&b, "orbit_test", "Mesa 22.3.6 llvmpipe (LLVM 15.0.6, 256 bits); freetype 2.12.1",
                "llvmpipe (LLVM 15.0.6, 256 bits), Mesa 22.3.6; freetype 2.12.1 light hinting",
                "Orbit", ref);
    update_with(&b, "orbit_test", "softpipe", "softpipe, Mesa 22.3.6", "Orbit", &alt);
    update_with(&b, "orbit_test", "other", "  two leading spaces", "Orbit", &alt2);
    int rc = golden_save(path, &b, err, sizeof err);
    if (!CHECK("golden save", rc == 0))
        printf("      %s\n", err);
    rc = golden_load(path, &c, err, sizeof err);
    if (!CHECK("golden load", rc == 0))
        printf("      %s\n", err);
    CHECK("golden save/load round trip (record, renderers, signature)", rc == 0 && baselines_equal(&b, &c));
    GoldenVerdict v;
    CHECK("golden load: a loaded baseline passes its renderer's pixels exactly",
          rc == 0 && golden_compare(&c, "softpipe", &alt, NULL, &v) == 0 && v.exact && v.known);
    golden_save(path2, &c, err, sizeof err);
    golden_baseline_free(&c);
    long n1 = 0, n2 = 0;
    char *t1 = read_all(path, &n1), *t2 = read_all(path2, &n2);
    if (getenv("GOLDEN_TEST_DUMP") && t1)
        fputs(t1, stdout);
    CHECK("golden save is stable (load + save gives the same bytes)",
          t1 && t2 && n1 == n2 && memcmp(t1, t2, (size_t)n1) == 0);
    static const char *const record_and_exact[] = {"t ", "r ", "exact ", NULL};
    printf("      baseline file for %dx%d with 3 renderers: %ld bytes, longest line %zu, longest "
           "but texts and exact lines %zu\n",
           W, H, n1, t1 ? longest_line(t1, NULL) : 0, t1 ? longest_line(t1, record_and_exact) : 0);
    /* the record of a white figure has no background line: its styles follow the size */
    CHECK("golden file starts with the format 2 header",
          t1 && !strncmp(t1, "mechanim-golden 2\n# ", 20) && line_of(t1, "scene orbit_test\n") == 3 &&
              line_of(t1, "size 480 270\n") == 4 && line_of(t1, "s line frame 505050 1") == 5);
    CHECK("golden file: renderers oldest first, then the signature and end",
          t1 && line_of(t1, "exact ") > 5 &&
              strstr(t1, " llvmpipe (LLVM 15.0.6, 256 bits), Mesa 22.3.6; freetype 2.12\n") &&
              strstr(t1, " softpipe, Mesa 22.3.6\nexact ") && strstr(t1, "   two leading spaces\nsig 32 15 9 5\nz ") &&
              n1 > 4 && !strcmp(t1 + n1 - 4, "end\n"));
    /* lines stay under 100 characters but for the record's texts and the exact lines:
     * golden_save's comment says only texts go over, but an exact line with a summary of the
     * 60 characters kept is 6 + 16 + 1 + 32 + 1 + 60 = 116 long (tests/golden/ has lines of
     * 101) */
    CHECK("golden file lines other than texts and exact lines stay under 100 chars",
          t1 && longest_line(t1, record_and_exact) < 100);
    CHECK("golden file exact lines are at most 6 + 16 + 1 + 32 + 1 + 60 = 116 chars",
          t1 && longest_line(t1, NULL) <= 116);
    CHECK("golden file has no trailing spaces", t1 && !strstr(t1, " \n"));
    CHECK("golden file is a few KB (the signature deflated)", n1 > 1000 && n1 < 8000);
    /* a record with a dark background, a clip and texts that need escapes or look like other
     * lines of the file round-trips through the file too */
    {
        DrawList dl;
        GoldenRecord rec;
        GoldenBaseline s = {0}, t = {0};
        Image small;
        image_alloc(&small, 40, 20);
        memset(small.rgba, 30, (size_t)small.stride * small.height);
        drawlist_init(&dl, 40, 20, grey(32));
        int clip = drawlist_add_clip(&dl, (Rect){1, 2, 39, 18});
        const char *texts[4] = {"50% | x\ty", "exact 0 0 x", "# not a comment", "end"};
        for (int i = 0; i < 4; i++)
            drawlist_text(&dl, NULL, texts[i], (Vec2){2.0f + 3 * i * i, 10}, 9, 0, 0, 0, grey(250), clip);
        golden_record_make(&dl, &rec);
        rc = golden_update(&s, "dark", "r", "", &rec, &small);
        if (rc == 0)
            rc = golden_save(path2, &s, err, sizeof err);
        if (rc == 0)
            rc = golden_load(path2, &t, err, sizeof err);
        if (!CHECK("golden save/load: background, clip and odd texts round-trip",
                   rc == 0 && baselines_equal(&s, &t) && t.rec.background == 0x202020ffu &&
                       t.rec.n_clips == 1 && t.rec.n_entries == 4 &&
                       !strcmp(t.rec.entries[0].text, texts[0]) &&
                       !strcmp(t.rec.entries[3].text, "end")))
            printf("      rc %d %s\n", rc, err);
        golden_baseline_free(&s);
        golden_baseline_free(&t);
        golden_record_free(&rec);
        drawlist_free(&dl);
        image_free(&small);
    }
    GoldenBaseline bare = {0};
    rc = golden_save(path2, &bare, err, sizeof err);
    CHECK("golden save refuses a baseline without scene or signature",
          rc == -EINVAL && strstr(err, path2));
    char nowhere[160];
    tmp_path(nowhere, sizeof nowhere, "no/such/dir/x.txt");
    rc = golden_save(nowhere, &b, err, sizeof err);
    CHECK("golden save into a missing directory fails naming the path", rc < 0 && strstr(err, nowhere));

    if (t1 && !CHECK("golden file has 3 exact lines", line_of(t1, "exact ") > 0 &&
                                                          strstr(t1, "\nexact ") &&
                                                          strstr(strstr(t1, "\nexact ") + 1, "\nexact ")))
        t1[0] = '\0';
    if (t1 && t1[0]) {
        int first_s = line_of(t1, "s "), first_g = line_of(t1, "g "), first_t = line_of(t1, "t ");
        int first_exact = line_of(t1, "exact "), sig = line_of(t1, "sig "), z = line_of(t1, "z ");
        int end = line_of(t1, "end");
        char second_exact[200] = "";
        const char *e2 = strstr(strstr(t1, "\nexact ") + 1, "\nexact ");
        if (e2)
            snprintf(second_exact, sizeof second_exact, "%.*s\n",
                     (int)(strchr(e2 + 1, '\n') - e2 - 1), e2 + 1);
        const char *e1 = strstr(t1, "\nexact ") + 1;
        char first_exact_text[200];
        snprintf(first_exact_text, sizeof first_exact_text, "%.*s\n", (int)(strchr(e1, '\n') - e1), e1);
        printf("      lines: s %d, g %d, t %d, exact %d, sig %d, z %d, end %d\n", first_s, first_g,
               first_t, first_exact, sig, z, end);
        check_corrupt(path, t1, 1, "mechanim-golden 3\n", 1, "newer format",
                      "golden load: a newer format is refused on line 1");
        check_corrupt(path, t1, 1, "mechanim golden\n", 1, "not a mechanim golden baseline",
                      "golden load: bad magic, line 1");
        check_corrupt(path, t1, 3, "scene two words\n", 3, "expected 'scene NAME'",
                      "golden load: bad scene names its line");
        check_corrupt(path, t1, 4, "size 0 270\n", 4, "positive W and H",
                      "golden load: bad size names its line");
        /* comments and blank lines count as lines: the error still names the right one */
        check_corrupt(path, t1, 3, "# a comment\n\nscene two words\n", 5, "expected 'scene NAME'",
                      "golden load: comments and blank lines are counted");
        check_corrupt(path, t1, first_s, "s blob data 0072b2 1 - -\n", first_s,
                      "unknown kind or role", "golden load: a bad style names its line");
        check_corrupt(path, t1, first_s, "s line data 00zz00 1 - -\n", first_s,
                      "expected 's KIND ROLE COLOUR WIDTH ...'",
                      "golden load: a bad colour names its line");
        check_corrupt(path, t1, first_g, "g 0 5 1 2\n", first_g, "expected 'g STYLE",
                      "golden load: a short geometry line names its line");
        check_corrupt(path, t1, first_t, "t 0 1\n", first_t, "expected 't STYLE X Y TEXT'",
                      "golden load: a bad text line names its line");
        /* an index out of range is refused on its own line */
        check_corrupt(path, t1, first_g, "g 999 5 1 2 3\n", first_g, "style that does not exist",
                      "golden load: a style index out of range is refused");
        check_corrupt(path, t1, first_exact, "exact 12 34\n", first_exact, "expected 'exact <16 hex>",
                      "golden load: bad exact names its line");
        check_corrupt(path, t1, first_exact + 1, first_exact_text, first_exact + 1,
                      "duplicate renderer hash", "golden load: a duplicate renderer names its line");
        char four[600];
        snprintf(four, sizeof four, "%sexact 0123456789abcdef 0123456789abcdef0123456789abcdef x\n",
                 second_exact);
        check_corrupt(path, t1, first_exact + 1, four, first_exact + 3,
                      "more 'exact' lines than a baseline holds",
                      "golden load: a fourth renderer names its line");
        check_corrupt(path, t1, sig, "sig 16 30 17 5\n", sig, "unsupported signature",
                      "golden load: another cell size names its line");
        check_corrupt(path, t1, sig, "sig 32 15 9 4\n", sig, "unsupported signature",
                      "golden load: another channel count names its line");
        check_corrupt(path, t1, sig, "sig 32 14 9 5\n", sig, "do not match the size",
                      "golden load: signature cols not matching the size name its line");
        check_corrupt(path, t1, z, "z ab*d\n", z, "bad base64", "golden load: bad base64 names its line");
        check_corrupt(path, t1, z, "z AAAA\n", end, "do not inflate",
                      "golden load: data that do not inflate are refused");
        check_corrupt(path, t1, end, "fin\n", end, "expected 'end'",
                      "golden load: a missing 'end' names the line in its place");
        check_corrupt(path, t1, end, "end\nmore\n", end + 1, "text after 'end'",
                      "golden load: text after 'end' names its line");
        check_corrupt(path, t1, sig, "", sig, "expected a record line, 'exact' or 'sig'",
                      "golden load: a missing 'sig' line is noticed");
        /* a file cut inside the signature */
        const char *cut = t1 + n1;
        for (int k = 0; k < 3 && cut > t1; k++)
            for (cut--; cut > t1 && cut[-1] != '\n'; cut--)
                ;
        write_all(path, t1, (size_t)(cut - t1));
        rc = golden_load(path, &c, err, sizeof err);
        char want[300];
        snprintf(want, sizeof want, "%s:%d: missing 'end'", path, end - 3);
        if (!CHECK("golden load: a truncated file fails naming its last line",
                   rc == -EINVAL && strcmp(err, want) == 0 && c.scene == NULL))
            printf("      rc %d err '%s' want '%s'\n", rc, err, want);
        write_all(path, "", 0);
        rc = golden_load(path, &c, err, sizeof err);
        CHECK("golden load: an empty file fails", rc == -EINVAL && strstr(err, path) && strstr(err, "empty file"));
        printf("      (%s)\n", err);
    }
    /* a format-1 baseline (as this project wrote them before) is refused with the way out */
    const char *v1 = "mechanim-golden 1\nscene orbit_test\nsize 480 270\nexact 16b424d8476182e9 "
                     "b78d6a68503cbf475ce05f637e2fae7e llvmpipe\nsig 8 60 34 3\nz eJzt\nend\n";
    write_all(path, v1, strlen(v1));
    rc = golden_load(path, &c, err, sizeof err);
    char want1[300];
    snprintf(want1, sizeof want1, "%s:1: ", path);
    if (!CHECK("golden load: a format-1 file is refused on line 1 with the re-record hint",
               rc == -EINVAL && !strncmp(err, want1, strlen(want1)) && strstr(err, "older format") &&
                   strstr(err, "re-record") && strstr(err, "make golden-update") && c.scene == NULL))
        printf("      %s\n", err);
    printf("      (%s)\n", err);
    remove(path);
    rc = golden_load(path, &c, err, sizeof err);
    CHECK("golden load: a missing file fails", rc == -ENOENT && strstr(err, path) && strstr(err, "cannot open"));
    free(t1);
    free(t2);
    remove(path2);
    golden_baseline_free(&b);
    image_free(&alt);
    image_free(&alt2);
}

/* The diff image of a failing case is red where the picture changed and grey elsewhere;
 * written to the test directory (kept with GOLDEN_TEST_KEEP=1) for people to look at. */
static void test_diff_image(const GoldenBaseline *b)
{
    const struct {
        const char *file;
        Look look;
    } cases[] = {{"golden_diff_orbit_wider.png", {.ring_hw = 1.5}},
                 {"golden_diff_glyph_removed.png", {.drop_glyph = 4}}};
    for (int k = 0; k < 2; k++) {
        Image img, diff;
        GoldenVerdict v;
        draw_figure(&cases[k].look, &img);
        golden_compare(b, NULL, &img, NULL, &v);
        int rc = golden_diff_image(b, &img, NULL, &diff);
        CHECK("golden diff image", rc == 0 && diff.width == W && diff.height == H && !v.pass);
        /* the named worst region is outlined in red; the legend (40..100, 16..45) stays grey */
        const uint8_t *corner = rc == 0 ? image_row(&diff, v.worst_y) + 4 * v.worst_x : NULL;
        int red_in_legend = 0;
        for (int y = 16; rc == 0 && y < 45; y++)
            for (int x = 40; x < 100; x++) {
                const uint8_t *p = image_row(&diff, y) + 4 * x;
                red_in_legend += p[0] > p[1] + 40;
            }
        CHECK("golden diff image marks the change",
              rc == 0 && corner[0] == 255 && corner[1] == 0 && red_in_legend == 0);
        char path[160];
        tmp_path(path, sizeof path, cases[k].file);
        CHECK("golden diff image written as PNG", rc == 0 && write_png(path, &diff) == 0);
        printf("      wrote %s (%s)\n", path, v.why);
        if (!getenv("GOLDEN_TEST_KEEP"))
            remove(path);
        image_free(&diff);
        image_free(&img);
    }
    Image tiny;
    image_alloc(&tiny, 4, 4);
    Image none;
    CHECK("golden diff image rejects a size mismatch",
          golden_diff_image(b, &tiny, NULL, &none) == -EINVAL && none.rgba == NULL);
    image_free(&tiny);
}

int main(void)
{
    snprintf(tmpdir, sizeof tmpdir, "/tmp/test_golden_XXXXXX");
    if (!mkdtemp(tmpdir)) {
        CHECK("mkdtemp", 0);
        return check_exit();
    }
    test_digests();
    test_signature_values();
    Image ref;
    GoldenBaseline b = {0};
    draw_figure(&(Look){0}, &ref);
    CHECK("golden update", update_with(&b, "orbit_test", "test renderer", "test", "Orbit", &ref) == 0);
    test_fuzzy_thresholds(&b);
    sweeps();
    test_compare_rules(&ref);
    test_update(&ref);
    test_save_load(&ref);
    test_diff_image(&b);
    golden_baseline_free(&b);
    image_free(&ref);
    if (!getenv("GOLDEN_TEST_KEEP"))
        rmdir(tmpdir);
    return check_exit();
}
