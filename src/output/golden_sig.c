/* golden_sig.c - the 32x32-cell signature of a picture (see GoldenSignature in golden.h).
 * Integer arithmetic throughout, so every host computes the same bytes. */
#include "output/golden.h"
#include "output/golden_int.h"

#include <errno.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* cos and sin of 2 pi (i + 0.5) / 32, times 4096 and rounded: one period per cell, so the
 * weights are the same continuous periodic functions of the image coordinate in every cell.
 * Literal, so no libm's rounding can change a signature. */
static const int COS32[GOLDEN_CELL] = {
    4076,  3920,  3612,  3166,  2598,  1931,  1189,  401,   -401,  -1189, -1931,
    -2598, -3166, -3612, -3920, -4076, -4076, -3920, -3612, -3166, -2598, -1931,
    -1189, -401,  401,   1189,  1931,  2598,  3166,  3612,  3920,  4076};
static const int SIN32[GOLDEN_CELL] = {
    401,   1189,  1931,  2598,  3166,  3612,  3920,  4076,  4076,  3920,  3612,
    3166,  2598,  1931,  1189,  401,   -401,  -1189, -1931, -2598, -3166, -3612,
    -3920, -4076, -4076, -3920, -3612, -3166, -2598, -1931, -1189, -401};
#define WEIGHT_ONE 4096

/* Per-cell integer sums while scanning an image. S = R + G + B of a composited pixel. */
typedef struct CellSums {
    int64_t s;      /* sum of S */
    int64_t sw[4];  /* sums of S * weight for the weights x cos, x sin, y cos, y sin */
    int64_t w[4];   /* sums of the weights alone (non-zero only in partial cells) */
    int64_t n;      /* pixels */
} CellSums;

/* num / den rounded half away from zero; den > 0. */
static int64_t div_round(int64_t num, int64_t den)
{
    return num >= 0 ? (num + den / 2) / den : -((-num + den / 2) / den);
}

static int clamp_byte(int64_t v)
{
    return v < 0 ? 0 : v > 255 ? 255 : (int)v;
}

/* Straight-alpha channel c with alpha a composited over white, rounded. */
int golden_over_white(int c, int a)
{
    return (c * a + 255 * (255 - a) + 127) / 255;
}

/* Add one image row to the sums of its cell row. */
static void sum_row(const Image *img, int y, CellSums *row_cells)
{
    const uint8_t *p = image_row(img, y);
    int ly = y % GOLDEN_CELL;
    for (int x = 0; x < img->width; x++, p += 4) {
        CellSums *c = &row_cells[x / GOLDEN_CELL];
        int lx = x % GOLDEN_CELL;
        int r = golden_over_white(p[0], p[3]), g = golden_over_white(p[1], p[3]),
            b = golden_over_white(p[2], p[3]);
        int w[4] = {COS32[lx], SIN32[lx], COS32[ly], SIN32[ly]};
        c->s += r + g + b;
        for (int k = 0; k < 4; k++) {
            c->sw[k] += (int64_t)w[k] * (r + g + b);
            c->w[k] += w[k];
        }
        c->n++;
    }
}

/* Turn the sums of one cell into its GOLDEN_CHANNELS bytes (see golden.h). */
static void cell_bytes(const CellSums *c, unsigned char *out)
{
    out[0] = (unsigned char)clamp_byte(div_round(c->s, 3 * c->n));
    /* mean of (I - mean I) * weight, I = S / 3: (n sum S w - sum S sum w) / (3 * 4096 * n^2) */
    for (int k = 0; k < 4; k++) {
        int64_t num = c->n * c->sw[k] - c->s * c->w[k];
        out[1 + k] = (unsigned char)clamp_byte(128 + div_round(num, 3 * WEIGHT_ONE * c->n * c->n));
    }
}

int golden_signature(const Image *img, GoldenSignature *sig)
{
    memset(sig, 0, sizeof *sig);
    if (!img || !img->rgba || img->width <= 0 || img->height <= 0)
        return -EINVAL;
    int cell = GOLDEN_CELL;
    int cols = (img->width + cell - 1) / cell, rows = (img->height + cell - 1) / cell;
    unsigned char *data = malloc((size_t)cols * (size_t)rows * GOLDEN_CHANNELS);
    CellSums *sums = malloc((size_t)cols * sizeof *sums);
    if (!data || !sums) {
        free(data);
        free(sums);
        return -ENOMEM;
    }
    /* one cell row at a time: sum its pixels, then reduce each cell to bytes */
    for (int r = 0; r < rows; r++) {
        int y0 = r * cell, y1 = y0 + cell <= img->height ? y0 + cell : img->height;
        memset(sums, 0, (size_t)cols * sizeof *sums);
        for (int y = y0; y < y1; y++)
            sum_row(img, y, sums);
        for (int c = 0; c < cols; c++)
            cell_bytes(&sums[c], data + ((size_t)r * cols + c) * GOLDEN_CHANNELS);
    }
    free(sums);
    *sig = (GoldenSignature){.width = img->width,
                             .height = img->height,
                             .cell = cell,
                             .cols = cols,
                             .rows = rows,
                             .data = data};
    return 0;
}

void golden_signature_free(GoldenSignature *sig)
{
    free(sig->data);
    memset(sig, 0, sizeof *sig);
}
