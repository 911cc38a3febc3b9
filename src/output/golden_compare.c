/* golden_compare.c - the exact-then-fuzzy comparison of a picture with a baseline: a stored
 * digest passes at once, else the signatures are compared cell by cell and block by block. */
#include "output/golden.h"
#include "output/golden_int.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const CHANNEL_NAMES[GOLDEN_CHANNELS] = {
    "mean intensity", "x cos detail", "x sin detail", "y cos detail", "y sin detail",
};

GoldenTolerance golden_tolerance_or_default(const GoldenTolerance *tol)
{
    GoldenTolerance t = tol ? *tol : (GoldenTolerance){0};
    if (t.cell <= 0)
        t.cell = GOLDEN_DEFAULT_CELL_TOL;
    if (t.block <= 0)
        t.block = GOLDEN_DEFAULT_BLOCK_TOL;
    if (t.mean <= 0)
        t.mean = GOLDEN_DEFAULT_MEAN_TOL;
    if (t.spread <= 0)
        t.spread = GOLDEN_DEFAULT_SPREAD_TOL;
    return t;
}

/* Difference of one cell in levels of 255: the largest over its values; *channel says which. */
double golden_cell_diff(const GoldenSignature *want, const GoldenSignature *got, int i,
                        int *channel)
{
    const unsigned char *a = want->data + (size_t)i * GOLDEN_CHANNELS;
    const unsigned char *b = got->data + (size_t)i * GOLDEN_CHANNELS;
    double worst = -1;
    for (int k = 0; k < GOLDEN_CHANNELS; k++) {
        double d = abs((int)a[k] - (int)b[k]);
        if (d > worst) {
            worst = d;
            *channel = k;
        }
    }
    return worst;
}

/* Difference of the 2x2-cell block whose top-left cell is i (clipped at the edges):
 * |sum of the four signed mean-intensity differences|, i.e. how much ink appeared or vanished
 * there, in units of one cell's mean. Ink that only moves within the block cancels, so a small
 * label that straddles cells shows at full strength. *channel is 0 (the mean). */
double golden_block_diff(const GoldenSignature *want, const GoldenSignature *got, int i,
                         int *channel)
{
    int c0 = i % want->cols, r0 = i / want->cols, sum = 0;
    for (int r = r0; r < r0 + 2 && r < want->rows; r++)
        for (int c = c0; c < c0 + 2 && c < want->cols; c++) {
            size_t at = ((size_t)r * want->cols + c) * GOLDEN_CHANNELS;
            sum += (int)got->data[at] - (int)want->data[at];
        }
    *channel = 0;
    return abs(sum);
}

GoldenSigDiff golden_compare_signatures(const GoldenSignature *want, const GoldenSignature *got,
                                        const GoldenTolerance *t)
{
    GoldenSigDiff s = {.cell_at = -1, .block_at = -1};
    int n = want->cols * want->rows;
    double total = 0;
    for (int i = 0; i < n; i++) {
        int ch = 0, bch = 0;
        double d = golden_cell_diff(want, got, i, &ch), bd = golden_block_diff(want, got, i, &bch);
        total += d;
        s.n_bad_cells += d > t->cell;
        s.n_spread += d >= GOLDEN_SPREAD_LEVEL;
        s.n_bad_blocks += bd > t->block;
        if (d > s.worst_cell) {
            s.worst_cell = d;
            s.cell_at = i;
            s.cell_channel = ch;
        }
        if (bd > s.worst_block) {
            s.worst_block = bd;
            s.block_at = i;
            s.block_channel = bch;
        }
    }
    s.mean = n ? total / n : 0;
    return s;
}

int golden_sig_diff_passes(const GoldenSigDiff *s, const GoldenTolerance *t)
{
    return s->n_bad_cells == 0 && s->n_bad_blocks == 0 && s->mean <= t->mean &&
           s->n_spread <= t->spread;
}

/* The pixel rectangle of cells i .. i + (span - 1) * (cols + 1) of `sig`, clipped. */
void golden_cell_rect(const GoldenSignature *sig, int i, int span, int *x, int *y, int *w, int *h)
{
    *x = (i % sig->cols) * sig->cell;
    *y = (i / sig->cols) * sig->cell;
    *w = *x + span * sig->cell <= sig->width ? span * sig->cell : sig->width - *x;
    *h = *y + span * sig->cell <= sig->height ? span * sig->cell : sig->height - *y;
}

/* Fill the fuzzy part of a verdict from a signature comparison; the message names the region
 * of the first failed criterion (cells, blocks, mean), or the worst cell when it passes. */
static void fuzzy_verdict(const GoldenSignature *want, const GoldenSigDiff *s,
                          const GoldenTolerance *t, GoldenVerdict *v)
{
    v->n_bad_cells = s->n_bad_cells;
    v->n_bad_blocks = s->n_bad_blocks;
    v->n_spread = s->n_spread;
    v->worst = s->worst_cell;
    v->worst_block = s->worst_block;
    v->mean = s->mean;
    v->pass = golden_sig_diff_passes(s, t);
    if (s->cell_at < 0 || s->worst_cell == 0) {
        snprintf(v->why, sizeof v->why, "fuzzy pass: signature identical");
        return;
    }
    int by_block = s->n_bad_cells == 0 && s->n_bad_blocks > 0;
    golden_cell_rect(want, by_block ? s->block_at : s->cell_at, by_block ? 2 : 1, &v->worst_x,
                     &v->worst_y, &v->worst_w, &v->worst_h);
    char where[64];
    snprintf(where, sizeof where, "x %d..%d, y %d..%d px", v->worst_x, v->worst_x + v->worst_w - 1,
             v->worst_y, v->worst_y + v->worst_h - 1);
    if (by_block)
        snprintf(v->why, sizeof v->why,
                 "fuzzy mismatch: %d block(s) over %.0f; worst at %s: ink of %s changed by %.0f "
                 "cell-levels",
                 s->n_bad_blocks, t->block, where, CHANNEL_NAMES[s->block_channel], s->worst_block);
    else if (s->n_bad_cells > 0 || v->pass)
        snprintf(v->why, sizeof v->why,
                 "fuzzy %s: %d cell(s) over %.0f levels; worst at %s: %s differs by %.0f "
                 "(blocks worst %.0f, mean %.2f, %d cell(s) off by %d+)",
                 v->pass ? "pass" : "mismatch", s->n_bad_cells, t->cell, where,
                 CHANNEL_NAMES[s->cell_channel], s->worst_cell, s->worst_block, s->mean,
                 s->n_spread, GOLDEN_SPREAD_LEVEL);
    else if (s->n_spread > t->spread)
        snprintf(v->why, sizeof v->why,
                 "fuzzy mismatch: %d cells differ by %d levels or more (a renderer change moves "
                 "at most %d); worst at %s: %s differs by %.0f",
                 s->n_spread, GOLDEN_SPREAD_LEVEL, t->spread, where,
                 CHANNEL_NAMES[s->cell_channel], s->worst_cell);
    else
        snprintf(v->why, sizeof v->why,
                 "fuzzy mismatch: mean cell difference %.2f levels over %.2f (a change all over "
                 "the picture; worst at %s: %s differs by %.0f)",
                 s->mean, t->mean, where, CHANNEL_NAMES[s->cell_channel], s->worst_cell);
}

/* The index of the exact entry whose digest is `digest`, or -1. */
static int find_digest(const GoldenBaseline *b, const char *digest)
{
    for (int i = 0; i < b->n_exact; i++)
        if (strcmp(b->exact[i].digest, digest) == 0)
            return i;
    return -1;
}

int golden_compare_fuzzy(const GoldenBaseline *b, const Image *img, const GoldenTolerance *tol,
                         GoldenVerdict *v)
{
    memset(v, 0, sizeof *v);
    if (!b || !img || !img->rgba || img->width <= 0 || img->height <= 0)
        return -EINVAL;
    if (!b->sig.data) {
        snprintf(v->why, sizeof v->why, "no match: the baseline has no signature");
        return 0;
    }
    if (img->width != b->sig.width || img->height != b->sig.height) {
        snprintf(v->why, sizeof v->why, "no match: size %dx%d differs from the baseline's %dx%d",
                 img->width, img->height, b->sig.width, b->sig.height);
        return 0;
    }
    GoldenSignature got;
    int rc = golden_signature(img, &got);
    if (rc < 0)
        return rc;
    GoldenTolerance t = golden_tolerance_or_default(tol);
    GoldenSigDiff s = golden_compare_signatures(&b->sig, &got, &t);
    fuzzy_verdict(&b->sig, &s, &t, v);
    golden_signature_free(&got);
    return 0;
}

int golden_compare(const GoldenBaseline *b, const char *fingerprint, const Image *img,
                   const GoldenTolerance *tol, GoldenVerdict *v)
{
    char digest[33], mine[17];
    memset(v, 0, sizeof *v);
    if (!b || !img || !img->rgba || img->width <= 0 || img->height <= 0)
        return -EINVAL;
    golden_text_hash(fingerprint ? fingerprint : "", mine);
    int hit = find_digest(b, golden_digest(img, digest));
    int known = -1;
    for (int i = 0; i < b->n_exact; i++)
        if (strcmp(b->exact[i].fp_hash, mine) == 0)
            known = i;
    if (hit >= 0) {
        v->exact = v->pass = 1;
        v->known = known >= 0;
        snprintf(v->why, sizeof v->why, "pixels exact (renderer %s%s)", b->exact[hit].fp_hash,
                 hit == known ? "" : ", not this one");
        return 0;
    }
    if (known >= 0) {
        v->known = 1;
        int rc = golden_compare_fuzzy(b, img, tol, v);
        if (rc < 0)
            return rc;
        char fuzzy[sizeof v->why];
        memcpy(fuzzy, v->why, sizeof fuzzy);
        v->pass = 0;
        v->known = 1;
        snprintf(v->why, sizeof v->why,
                 "pixels differ from what this renderer (%s) reproduced before; %.160s", mine,
                 fuzzy);
        return 0;
    }
    return golden_compare_fuzzy(b, img, tol, v);
}
