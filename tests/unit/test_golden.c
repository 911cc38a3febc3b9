/* test_golden.c - golden baselines: digests, save/load, and the fuzzy thresholds measured on
 * pictures drawn by a tiny software rasteriser here: an orbit figure at 480x270 redrawn with
 * other antialiasing (must pass) and with real changes (must fail). Writes one diff image PNG. */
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
    int noise;       /* 1: add a deterministic -1/0/+1 level to every channel */
    double a_scale;  /* orbit semi-major axis factor; 0 = 1 */
    double e;        /* orbit eccentricity with the focus fixed; 0 = 0.6 */
    double orbit_dx; /* shift of the orbit only (px) */
    double orbit_dy;
    int background;  /* background grey level; 0 = 255 */
    int drop_frame;  /* 1: leave out the left side of the frame, a 1 px line */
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
        paint_rect(cv, 30, 12, 31, 240, 80, 80, 80);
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

/* An orbit (a ring with its focus fixed), the sun at the focus, a planet and a filled box. */
static void paint_orbit(Canvas *cv)
{
    const Look *lk = &cv->look;
    double a = 130 * (lk->a_scale > 0 ? lk->a_scale : 1), e = lk->e > 0 ? lk->e : 0.6;
    double fx = 200 + lk->dx + lk->orbit_dx, fy = 126 + lk->dy + lk->orbit_dy;
    Shape ring = {.kind = 1, .cx = fx + a * e, .cy = fy, .a = a, .b = a * sqrt(1 - e * e), .hw = 1};
    paint(cv, &ring, 20, 60, 200);
    Shape sun = {.kind = 2, .cx = fx, .cy = fy, .a = 6};
    paint(cv, &sun, 240, 160, 0);
    Shape planet = {.kind = 2, .cx = ring.cx + a * cos(2.2), .cy = fy + ring.b * sin(2.2), .a = 4};
    paint(cv, &planet, 200, 30, 30);
    paint_rect(cv, 400, 190, 440, 225, 40, 160, 60);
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
            for (int k = 0; k < 3; k++) {
                int v = (int)lround(p[lk->swap_rb && k != 1 ? 2 - k : k]);
                if (lk->noise)
                    v += noise_at((uint32_t)(3 * (y * W + x) + k));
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

/* Compare look `lk` with baseline `b` and report the verdict as a check. */
static void check_look(const GoldenBaseline *b, const char *name, const Look *lk, int want_pass)
{
    Image img;
    GoldenVerdict v = {0};
    int rc = draw_figure(lk, &img);
    if (rc == 0)
        rc = golden_compare(b, "test renderer", &img, NULL, &v);
    printf("      %-26s worst %5.1f  mean %5.2f  bad %4d  %s\n", name, v.worst, v.mean,
           v.n_bad_cells, v.why);
    char label[96];
    snprintf(label, sizeof label, "golden fuzzy %s: %s", want_pass ? "passes" : "fails", name);
    CHECK(label, rc == 0 && v.pass == want_pass && !v.exact);
    image_free(&img);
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

static void test_signature_values(void)
{
    /* white 8x8 cell with one black column at x = 1 in an 11 x 9 image (partial edge cells) */
    Image img;
    GoldenSignature s;
    image_alloc(&img, 11, 9);
    memset(img.rgba, 255, (size_t)img.stride * 9);
    for (int y = 0; y < 8; y++)
        memset(image_row(&img, y) + 4, 0, 3);
    int rc = golden_signature(&img, &s);
    CHECK("golden signature of 11x9 has 2x2 cells", rc == 0 && s.cols == 2 && s.rows == 2);
    /* mean 255 * 7/8 = 223.1; x details: -255 * cos|sin(2 pi 1.5 / 8) / 8 = -12.2 | -29.4,
     * stored as 128 + that: 116 | 99; y details 0 -> 128 */
    const unsigned char *c0 = s.data;
    CHECK("golden signature cell mean", rc == 0 && c0[0] == 223 && c0[2] == 223);
    CHECK("golden signature x detail", rc == 0 && c0[3] == 116 && c0[4] == 99);
    CHECK("golden signature y detail", rc == 0 && c0[5] == 128 && c0[6] == 128);
    const unsigned char *c1 = s.data + GOLDEN_CHANNELS;
    CHECK("golden signature blank edge cell", rc == 0 && c1[0] == 255 && c1[3] == 128);
    /* a transparent pixel counts as white */
    memset(image_row(&img, 8), 0, 4 * 11);
    golden_signature_free(&s);
    golden_signature(&img, &s);
    CHECK("golden signature composites over white", s.data[2 * GOLDEN_CHANNELS] == 255);
    golden_signature_free(&s);
    CHECK("golden signature free zeroes", s.data == NULL && s.cols == 0);
    image_free(&img);
}

/* The thresholds: pictures that differ only in how coverage is computed must pass, real
 * changes must fail. The measured numbers are printed for the record. */
static void test_fuzzy_thresholds(const GoldenBaseline *b)
{
    struct {
        const char *name;
        Look look;
        int pass;
    } cases[] = {
        {"AA filter width 1.5 px", {.fw = 1.5}, 1},
        {"AA filter width 0.7 px", {.fw = 0.7}, 1},
        {"4x4 supersampling", {.ss = 4}, 1},
        {"3x3 supersampling", {.ss = 3}, 1},
        {"offset 0.25 px", {.dx = 0.25, .dy = 0.25}, 1},
        {"offset 0.4 px in x", {.dx = 0.4}, 1},
        {"noise +-1 level", {.noise = 1}, 1},
        {"ss 3 + offset 0.25 + noise", {.ss = 3, .dx = 0.25, .dy = -0.25, .noise = 1}, 1},
        {"glyphs 0.5 px (hinting)", {.glyph_dx = 0.5}, 1},
        {"orbit shifted 2 px", {.orbit_dx = 2}, 0},
        {"orbit shifted 3 px", {.orbit_dx = 3}, 0},
        {"orbit axis +2 %", {.a_scale = 1.02}, 0},
        {"eccentricity 0.62", {.e = 0.62}, 0},
        {"tick label glyph missing", {.drop_glyph = 5}, 0},
        {"legend glyph missing", {.drop_glyph = 19}, 0},
        {"frame side (1 px) missing", {.drop_frame = 1}, 0},
        {"background 5 levels darker", {.background = 250}, 0},
        {"glyphs 0.5 px down", {.glyph_dy = 0.5}, 1},
        {"R and B swapped", {.swap_rb = 1}, 0},
        {"flipped vertically", {.flip_v = 1}, 0},
        {"flipped horizontally", {.flip_h = 1}, 0},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
        check_look(b, cases[i].name, &cases[i].look, cases[i].pass);
}

/* Compare look `lk` with baseline `b`; returns how close it came to the limits: the largest
 * of cell / cell tolerance, block / block tolerance, mean / mean tolerance (default
 * tolerances), so < 1 passes. The raw numbers go to *v. */
static double measure(const GoldenBaseline *b, const Look *lk, GoldenVerdict *v)
{
    Image img;
    memset(v, 0, sizeof *v);
    if (draw_figure(lk, &img) == 0)
        golden_compare(b, NULL, &img, NULL, v);
    image_free(&img);
    return fmax(fmax(v->worst / GOLDEN_DEFAULT_CELL_TOL, v->worst_block / GOLDEN_DEFAULT_BLOCK_TOL),
                v->mean / GOLDEN_DEFAULT_MEAN_TOL);
}

/* The extremes of a sweep. */
typedef struct Sweep {
    double ratio, cell, block, mean; /* max (passing sweeps) or min (failing sweeps) */
    int n, wrong;                    /* cases, and cases with the wrong verdict */
} Sweep;

static void sweep_add(Sweep *sw, const GoldenVerdict *v, double ratio, int want_pass)
{
    double (*pick)(double, double) = want_pass ? fmax : fmin;
    if (sw->n == 0)
        *sw = (Sweep){ratio, v->worst, v->worst_block, v->mean, 0, 0};
    sw->ratio = pick(sw->ratio, ratio);
    sw->cell = pick(sw->cell, v->worst);
    sw->block = pick(sw->block, v->worst_block);
    sw->mean = pick(sw->mean, v->mean);
    sw->n++;
    sw->wrong += v->pass != want_pass;
}

static void sweep_report(const char *name, const Sweep *sw, int want_pass)
{
    printf("      sweep %-34s %3d cases, %s cell %3.0f block %3.0f mean %4.2f ratio %4.2f\n", name,
           sw->n, want_pass ? "max" : "min", sw->cell, sw->block, sw->mean, sw->ratio);
    char label[96];
    snprintf(label, sizeof label, "golden sweep %s: all %s", name, want_pass ? "pass" : "fail");
    CHECK(label, sw->n > 0 && sw->wrong == 0);
}

/* Renderings that must pass: four antialiasing methods x offsets up to 0.25 px, and glyphs
 * moved up to 0.5 px as a FreeType hinting change might. */
static void sweep_passing(const GoldenBaseline *b)
{
    Sweep aa = {0}, hint = {0};
    GoldenVerdict v;
    const double fws[4] = {0.7, 1.0, 1.5, 0};
    for (int m = 0; m < 6; m++)
        for (int j = -2; j <= 2; j++)
            for (int i = -2; i <= 2; i++) {
                Look lk = {.dx = 0.125 * i, .dy = 0.125 * j, .noise = (i + j) & 1};
                if (m < 3)
                    lk.fw = fws[m];
                else
                    lk.ss = m;
                sweep_add(&aa, &v, measure(b, &lk, &v), 1);
            }
    /* for the record only: beyond what a rasteriser change does (a coarse 2x2 grid whose
     * samples sit on the edges, or half-pixel offsets: the old pixel-centre bug) */
    Sweep coarse = {0};
    for (int j = -4; j <= 4; j++)
        for (int i = -4; i <= 4; i++) {
            Look lk = {.dx = 0.125 * i, .dy = 0.125 * j, .ss = abs(i) <= 2 && abs(j) <= 2 ? 2 : 0};
            sweep_add(&coarse, &v, measure(b, &lk, &v), 1);
        }
    printf("      (record: 2x2 grid x 0.25 px, or offsets up to 0.5 px: max cell %.0f block %.0f "
           "mean %.2f ratio %.2f; %d of %d fail)\n",
           coarse.cell, coarse.block, coarse.mean, coarse.ratio, coarse.wrong, coarse.n);
    for (int j = -2; j <= 2; j++)
        for (int i = -2; i <= 2; i++) {
            Look lk = {.glyph_dx = 0.25 * i, .glyph_dy = 0.25 * j};
            sweep_add(&hint, &v, measure(b, &lk, &v), 1);
        }
    sweep_report("AA method x offset <= 0.25 px", &aa, 1);
    sweep_report("glyphs moved <= 0.5 px", &hint, 1);
}

/* Changes that must fail: every glyph removed in turn; the orbit moved 2 px in eight
 * directions, from four sub-pixel starting positions (each with its own baseline). */
static void sweep_failing(void)
{
    Sweep glyph = {0}, orbit = {0};
    GoldenVerdict v;
    for (int ph = 0; ph < 4; ph++) {
        Image img;
        GoldenBaseline b = {0};
        Look base = {.orbit_dx = 0.25 * ph, .orbit_dy = 0.25 * ph};
        draw_figure(&base, &img);
        golden_update(&b, "sweep", NULL, &img);
        image_free(&img);
        for (int d = 0; d < 8; d++) {
            Look lk = base;
            lk.orbit_dx += 2 * cos(d * PI / 4);
            lk.orbit_dy += 2 * sin(d * PI / 4);
            sweep_add(&orbit, &v, measure(&b, &lk, &v), 0);
        }
        for (int g = 1; ph == 0 && g <= 23; g++) {
            Look lk = base;
            lk.drop_glyph = g;
            sweep_add(&glyph, &v, measure(&b, &lk, &v), 0);
        }
        golden_baseline_free(&b);
    }
    sweep_report("each of 23 glyphs removed", &glyph, 0);
    sweep_report("orbit moved 2 px, 8 dirs x 4 phases", &orbit, 0);
}

/* Exact matches say exact = 1, fuzzy ones exact = 0; a size change fails. */
static void test_exact_and_fuzzy(const GoldenBaseline *b, const Image *ref)
{
    GoldenVerdict v;
    int rc = golden_compare(b, "test renderer", ref, NULL, &v);
    CHECK("golden compare: same pixels pass exactly", rc == 0 && v.exact && v.pass);
    rc = golden_compare(b, "another renderer", ref, NULL, &v);
    CHECK("golden compare: another renderer's digest counts",
          rc == 0 && v.exact && v.pass && strstr(v.why, "not this renderer"));
    Image alt;
    draw_figure(&(Look){.ss = 4}, &alt);
    rc = golden_compare(b, "test renderer", &alt, NULL, &v);
    CHECK("golden compare: other AA passes fuzzily", rc == 0 && !v.exact && v.pass);
    image_free(&alt);
    Image small;
    image_alloc(&small, W, H - 1);
    rc = golden_compare(b, "test renderer", &small, NULL, &v);
    CHECK("golden compare: size mismatch fails", rc == 0 && !v.pass && strstr(v.why, "size"));
    image_free(&small);
    GoldenTolerance strict = {.cell = 2, .block = 2, .mean = 0.01};
    draw_figure(&(Look){.ss = 4}, &alt);
    rc = golden_compare(b, NULL, &alt, &strict, &v);
    CHECK("golden compare: tolerances are honoured", rc == 0 && !v.pass && v.n_bad_cells > 0);
    image_free(&alt);
}

/* A second renderer's digest is kept while the picture stays the same, dropped when the
 * intended picture changes. */
static void test_update(const Image *ref)
{
    GoldenBaseline b = {0};
    Image alt, moved;
    GoldenVerdict v;
    draw_figure(&(Look){.fw = 1.5}, &alt);
    draw_figure(&(Look){.orbit_dx = 3}, &moved);
    golden_update(&b, "u", "renderer A", ref);
    golden_update(&b, "u", "renderer B", &alt);
    CHECK("golden update: two renderers kept", b.n_exact == 2);
    CHECK("golden update: sorted by hash",
          b.n_exact == 2 && strcmp(b.exact[0].fp_hash, b.exact[1].fp_hash) < 0);
    golden_compare(&b, "renderer B", &alt, NULL, &v);
    CHECK("golden update: B's pixels match exactly", v.exact);
    golden_update(&b, "u", "renderer B", &alt);
    CHECK("golden update: same renderer replaces", b.n_exact == 2);
    golden_update(&b, "u", "renderer A", &moved);
    CHECK("golden update: a changed picture drops stale digests",
          b.n_exact == 1 && strcmp(b.exact[0].fingerprint, "renderer A") == 0);
    golden_compare(&b, "renderer B", &alt, NULL, &v);
    CHECK("golden update: old picture now fails", !v.exact && !v.pass);
    CHECK("golden update rejects NULL image", golden_update(&b, "u", "A", NULL) == -EINVAL);
    CHECK("golden update rejects a scene name with a space",
          golden_update(&b, "a b", "A", ref) == -EINVAL && strcmp(b.scene, "u") == 0);
    golden_baseline_free(&b);
    CHECK("golden baseline free zeroes", b.exact == NULL && b.n_exact == 0 && !b.sig.data);
    image_free(&alt);
    image_free(&moved);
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

/* The longest line of a text. */
static size_t longest_line(const char *text)
{
    size_t best = 0, cur = 0;
    for (const char *p = text; *p; p++) {
        cur = *p == '\n' ? 0 : cur + 1;
        best = cur > best ? cur : best;
    }
    return best;
}

static int baselines_equal(const GoldenBaseline *a, const GoldenBaseline *b)
{
    if (strcmp(a->scene, b->scene) || a->width != b->width || a->height != b->height ||
        a->n_exact != b->n_exact || a->sig.cols != b->sig.cols || a->sig.rows != b->sig.rows)
        return 0;
    for (int i = 0; i < a->n_exact; i++)
        if (strcmp(a->exact[i].fp_hash, b->exact[i].fp_hash) ||
            strcmp(a->exact[i].digest, b->exact[i].digest) ||
            strcmp(a->exact[i].fingerprint, b->exact[i].fingerprint))
            return 0;
    return memcmp(a->sig.data, b->sig.data, (size_t)a->sig.cols * a->sig.rows * GOLDEN_CHANNELS) ==
           0;
}

/* Corrupt the text of a saved baseline at line `line` with `with` and check the loader names
 * that line. */
static void check_corrupt(const char *path, const char *text, int line, const char *with,
                          int want_line, const char *name)
{
    const char *p = text;
    for (int i = 1; i < line && p; i++)
        p = strchr(p, '\n') ? strchr(p, '\n') + 1 : NULL;
    if (!p) {
        CHECK(name, 0);
        return;
    }
    const char *end = strchr(p, '\n');
    size_t head = (size_t)(p - text), tail_at = end ? (size_t)(end - text) : strlen(text);
    size_t n = head + strlen(with) + strlen(text + tail_at);
    char *bad = malloc(n + 1), want[300], err[300] = "";
    memcpy(bad, text, head);
    strcpy(bad + head, with);
    strcat(bad, text + tail_at);
    write_all(path, bad, n);
    GoldenBaseline b;
    int rc = golden_load(path, &b, err, sizeof err);
    snprintf(want, sizeof want, "%s:%d: ", path, want_line);
    if (!CHECK(name, rc < 0 && strncmp(err, want, strlen(want)) == 0 && b.scene == NULL))
        printf("      rc %d err '%s' want prefix '%s'\n", rc, err, want);
    free(bad);
}

static void test_save_load(const Image *ref)
{
    const char *dir = getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
    char path[512], path2[512], err[300] = "";
    snprintf(path, sizeof path, "%s/test_golden_%ld.txt", dir, (long)getpid());
    snprintf(path2, sizeof path2, "%s/test_golden_%ld_2.txt", dir, (long)getpid());
    GoldenBaseline b = {0}, c = {0};
    Image alt;
    draw_figure(&(Look){.ss = 3}, &alt);
    golden_update(&b, "orbit_test",
                  "Mesa 22.3.6 llvmpipe (LLVM 15.0.6, 256 bits); freetype "
                  "2.12.1 light; DejaVuSans.ttf 9f3a77c2d1e0b4a6; DejaVuSans-Bold.ttf "
                  "3a0c55e19b7d2f48; and more text so that it wraps twice over the limit",
                  ref);
    golden_update(&b, "orbit_test", "softpipe", &alt);
    golden_update(&b, "orbit_test", NULL, &alt);
    int rc = golden_save(path, &b, err, sizeof err);
    CHECK("golden save", rc == 0);
    rc = golden_load(path, &c, err, sizeof err);
    if (!CHECK("golden load", rc == 0))
        printf("      %s\n", err);
    CHECK("golden save/load round trip", rc == 0 && baselines_equal(&b, &c));
    golden_save(path2, &c, err, sizeof err);
    golden_baseline_free(&c);
    long n1 = 0, n2 = 0;
    char *t1 = read_all(path, &n1), *t2 = read_all(path2, &n2);
    CHECK("golden save is stable (load + save gives the same bytes)",
          t1 && t2 && n1 == n2 && memcmp(t1, t2, (size_t)n1) == 0);
    printf("      baseline file for %dx%d with 3 renderers: %ld bytes, longest line %zu\n", W, H,
           n1, t1 ? longest_line(t1) : 0);
    CHECK("golden file lines stay under 100 chars", t1 && longest_line(t1) < 100);
    CHECK("golden file has no trailing spaces", t1 && !strstr(t1, " \n"));
    CHECK("golden file is a few tens of KB", n1 > 10000 && n1 < 50000);
    /* corruptions name their line; line 1 is the magic, 5 the scene, 9 the first exact */
    if (t1) {
        check_corrupt(path, t1, 1, "mechanim-golden 2", 1, "golden load: bad magic, line 1");
        check_corrupt(path, t1, 5, "scene two words", 5, "golden load: bad scene names its line");
        check_corrupt(path, t1, 9, "exact 12 34", 9, "golden load: bad exact names its line");
        check_corrupt(path, t1, 40, "G 1 0 zz", 40, "golden load: bad hex names its line");
        check_corrupt(path, t1, 41, "", 42, "golden load: a blank line is skipped, the next named");
        check_corrupt(path, t1, 41, "# a comment", 42, "golden load: missing line noticed");
        const char *cut = t1 + n1 / 2;
        while (cut > t1 && cut[-1] != '\n')
            cut--;
        write_all(path, t1, (size_t)(cut - t1));
        rc = golden_load(path, &c, err, sizeof err);
        CHECK("golden load: truncated file fails with file:line",
              rc < 0 && strstr(err, "file ends inside the signature") && strstr(err, path));
    }
    remove(path);
    rc = golden_load(path, &c, err, sizeof err);
    CHECK("golden load: missing file fails", rc < 0 && strstr(err, path));
    free(t1);
    free(t2);
    remove(path2);
    golden_baseline_free(&b);
    image_free(&alt);
}

/* The diff image of a failing case is red where the picture changed and grey elsewhere;
 * written to $TMPDIR/golden_diff_*.png for people to look at. */
static void test_diff_image(const GoldenBaseline *b)
{
    const char *dir = getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
    const struct {
        const char *file;
        Look look;
    } cases[] = {{"golden_diff_orbit_3px.png", {.orbit_dx = 3}},
                 {"golden_diff_glyph_removed.png", {.drop_glyph = 12}}};
    for (int k = 0; k < 2; k++) {
        Image img, diff;
        GoldenVerdict v;
        draw_figure(&cases[k].look, &img);
        golden_compare(b, NULL, &img, NULL, &v);
        int rc = golden_diff_image(b, &img, NULL, &diff);
        CHECK("golden diff image", rc == 0 && diff.width == W && diff.height == H);
        /* the named worst region is outlined in red; the legend (40..100, 16..45) stays grey */
        const uint8_t *corner = image_row(&diff, v.worst_y) + 4 * v.worst_x;
        int red_in_legend = 0;
        for (int y = 16; rc == 0 && y < 45; y++)
            for (int x = 40; x < 100; x++) {
                const uint8_t *p = image_row(&diff, y) + 4 * x;
                red_in_legend += p[0] > p[1] + 40;
            }
        CHECK("golden diff image marks the change",
              rc == 0 && corner[0] == 255 && corner[1] == 0 && red_in_legend == 0);
        char path[512];
        snprintf(path, sizeof path, "%s/%s", dir, cases[k].file);
        CHECK("golden diff image written as PNG", rc == 0 && write_png(path, &diff) == 0);
        printf("      wrote %s (%s)\n", path, v.why);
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
    test_digests();
    test_signature_values();

    Image ref;
    GoldenBaseline b = {0};
    draw_figure(&(Look){0}, &ref);
    CHECK("golden update", golden_update(&b, "orbit_test", "test renderer", &ref) == 0);
    test_fuzzy_thresholds(&b);
    sweep_passing(&b);
    sweep_failing();
    test_exact_and_fuzzy(&b, &ref);
    test_diff_image(&b);
    test_update(&ref);
    test_save_load(&ref);
    golden_baseline_free(&b);
    image_free(&ref);
    return check_exit();
}
