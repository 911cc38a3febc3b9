/* golden_report.c - the diff image written beside a failed picture: the actual picture greyed
 * and faded, each cell tinted red by how far it is from passing, failing cells outlined. */
#include "output/golden.h"
#include "output/golden_int.h"

#include <errno.h>
#include <stdint.h>
#include <string.h>

/* Grey and fade one pixel of `src` into `dst` (both RGBA). */
static void fade_pixel(const uint8_t *src, uint8_t *dst)
{
    int a = src[3];
    int i = (golden_over_white(src[0], a) + golden_over_white(src[1], a) +
             golden_over_white(src[2], a)) /
            3;
    uint8_t g = (uint8_t)(150 + i * 90 / 255);
    dst[0] = dst[1] = dst[2] = g;
    dst[3] = 255;
}

/* Tint cell i of `diff` red with opacity `alpha` (0..1); outline it if `bad`. */
static void tint_cell(Image *diff, const GoldenSignature *sig, int i, double alpha, int bad)
{
    int x0, y0, w, h;
    golden_cell_rect(sig, i, 1, &x0, &y0, &w, &h);
    int a = (int)(alpha * 256 + 0.5);
    for (int y = y0; y < y0 + h; y++) {
        uint8_t *p = image_row(diff, y) + (size_t)x0 * 4;
        for (int x = 0; x < w; x++, p += 4) {
            int edge = bad && (x == 0 || y == y0 || x == w - 1 || y == y0 + h - 1);
            p[0] = edge ? 255 : (uint8_t)((p[0] * (256 - a) + 230 * a) >> 8);
            p[1] = edge ? 0 : (uint8_t)((p[1] * (256 - a)) >> 8);
            p[2] = edge ? 0 : (uint8_t)((p[2] * (256 - a)) >> 8);
        }
    }
}

/* How far cell i is from passing: the largest of its cell difference over the cell tolerance
 * and the differences of the (up to four) blocks containing it over the block tolerance. */
static double cell_badness(const GoldenSignature *want, const GoldenSignature *got, int i,
                           const GoldenTolerance *t)
{
    int ch, c = i % want->cols, r = i / want->cols;
    double worst = golden_cell_diff(want, got, i, &ch) / t->cell;
    for (int dr = 0; dr < 2; dr++)
        for (int dc = 0; dc < 2; dc++)
            if (r - dr >= 0 && c - dc >= 0) {
                double bd = golden_block_diff(want, got, (r - dr) * want->cols + c - dc, &ch);
                worst = bd / t->block > worst ? bd / t->block : worst;
            }
    return worst;
}

int golden_diff_image(const GoldenBaseline *b, const Image *actual, const GoldenTolerance *tol,
                      Image *diff)
{
    memset(diff, 0, sizeof *diff);
    if (!b || !b->sig.data || !actual || !actual->rgba || actual->width != b->sig.width ||
        actual->height != b->sig.height)
        return -EINVAL;
    GoldenSignature got;
    int rc = golden_signature(actual, &got);
    if (rc == 0 && (rc = image_alloc(diff, actual->width, actual->height)) < 0)
        golden_signature_free(&got);
    if (rc < 0)
        return rc;
    GoldenTolerance t = golden_tolerance_or_default(tol);
    for (int y = 0; y < actual->height; y++)
        for (int x = 0; x < actual->width; x++)
            fade_pixel(image_row(actual, y) + 4 * x, image_row(diff, y) + 4 * x);
    /* red in proportion to the badness, full strength at twice the tolerance */
    for (int i = 0; i < got.cols * got.rows; i++) {
        double bad = cell_badness(&b->sig, &got, i, &t);
        if (bad > 0)
            tint_cell(diff, &b->sig, i, bad > 2 ? 0.85 : 0.425 * bad, bad > 1);
    }
    golden_signature_free(&got);
    return 0;
}
