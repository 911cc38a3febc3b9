/* golden_int.h - what the parts of the golden module share (output/golden*.c), not for other
 * modules: compositing over white, and the signature comparison that golden_compare, the diff
 * image and golden_update's stale-digest test all use. The public API is output/golden.h. */
#ifndef MECHANIM_GOLDEN_INT_H
#define MECHANIM_GOLDEN_INT_H

#include "output/golden.h"

/* golden_sig.c: straight-alpha channel c with alpha a composited over white, rounded (0..255). */
int golden_over_white(int c, int a);

/* Results of comparing two signatures of the same geometry. */
typedef struct GoldenSigDiff {
    int n_bad_cells, n_bad_blocks, n_spread;
    double worst_cell, worst_block, mean; /* levels of 255 */
    int cell_at, cell_channel;            /* the worst cell and its channel; -1 if all equal */
    int block_at, block_channel;          /* the worst block's top-left cell and its channel */
} GoldenSigDiff;

/* golden_compare.c: `tol` with each zero (or negative) field replaced by its default; NULL means
 * all defaults. */
GoldenTolerance golden_tolerance_or_default(const GoldenTolerance *tol);

/* golden_compare.c: the difference of cell i in levels of 255, the largest over its
 * GOLDEN_CHANNELS values; *channel says which. */
double golden_cell_diff(const GoldenSignature *want, const GoldenSignature *got, int i,
                        int *channel);

/* golden_compare.c: the ink change of the 2x2-cell block whose top-left cell is i (clipped at
 * the edges): the largest over R, G, B of |sum of the four signed mean differences|; *channel
 * says which colour. */
double golden_block_diff(const GoldenSignature *want, const GoldenSignature *got, int i,
                         int *channel);

/* golden_compare.c: compare two signatures of the same geometry under tolerance t. */
GoldenSigDiff golden_compare_signatures(const GoldenSignature *want, const GoldenSignature *got,
                                        const GoldenTolerance *t);

/* golden_compare.c: whether a comparison passes: no cell or block over tolerance, the mean
 * cell difference within t->mean. */
int golden_sig_diff_passes(const GoldenSigDiff *s, const GoldenTolerance *t);

/* golden_compare.c: the pixel rectangle of cells i .. i + (span - 1) * (cols + 1) of `sig`,
 * clipped to the image. */
void golden_cell_rect(const GoldenSignature *sig, int i, int span, int *x, int *y, int *w, int *h);

#endif
