/* golden.h - golden-image baselines: exact pixel digests per renderer, a compact downscaled
 * signature of the intended picture, a text baseline file, the exact-then-fuzzy comparison and
 * a diff image. Everything works on decoded RGBA pixels, never on encoded file bytes. One module
 * in five files, by concern: golden.c (the baseline and its file), golden_digest.c,
 * golden_sig.c, golden_compare.c and golden_report.c (the diff image); golden_int.h is what they
 * share. */
#ifndef MECHANIM_GOLDEN_H
#define MECHANIM_GOLDEN_H

#include <stddef.h>

#include "core/image.h"

/* Side of a signature cell in pixels (cells at the right and bottom edges may be smaller). */
#define GOLDEN_CELL 8

/* Bytes per signature cell: mean R, G, B, then four detail values (see GoldenSignature). */
#define GOLDEN_CHANNELS 7

/* Write into `out` the 32-hex-digit 128-bit FNV-1a digest of the image's width and height
 * (4 bytes each, little-endian) followed by its rows, top first, 4*width bytes each (stride
 * padding is ignored). Deterministic across hosts. Returns `out`. */
char *golden_digest(const Image *img, char out[33]);

/* Write into `out` the 16-hex-digit 64-bit FNV-1a hash of a NUL-terminated string (the short
 * key of a renderer fingerprint). Returns `out`. */
char *golden_text_hash(const char *text, char out[17]);

/* A downscaled description of a picture: one cell per GOLDEN_CELL x GOLDEN_CELL block, pixels
 * first composited over white. Per cell, bytes in this order (all in levels of 255):
 *   0..2  mean R, G, B, rounded;
 *   3..6  128 + the mean over the cell of (I - mean I) * wx, where I = (R + G + B) / 3 and wx
 *         is cos(2 pi (x + 0.5) / 8), sin(same), cos(2 pi (y + 0.5) / 8), sin(same) with x, y
 *         the image column and row. These say where the ink lies inside the cell, so a line
 *         moved within a cell shows; being periodic with the cell, they do not jump when ink
 *         crosses a cell border (|value| <= 84: a 1-px line of contrast C gives C / 8).
 * A plain value; `data` is owned: free with golden_signature_free. */
typedef struct GoldenSignature {
    int width, height;   /* size of the image described (px); 0 for an empty signature */
    int cell;            /* cell side (px), GOLDEN_CELL */
    int cols, rows;      /* cells across and down: ceil(width / cell), ceil(height / cell) */
    unsigned char *data; /* rows * cols * GOLDEN_CHANNELS bytes, cells row by row, top first */
} GoldenSignature;

/* Compute the signature of `img` into `sig` (overwritten; not freed first). Returns 0, -EINVAL
 * for an empty image or -ENOMEM. */
int golden_signature(const Image *img, GoldenSignature *sig);

/* Free sig->data and zero the struct. Safe on a zeroed struct. */
void golden_signature_free(GoldenSignature *sig);

/* One renderer's exact result. */
typedef struct GoldenExact {
    char fp_hash[17];  /* golden_text_hash of the fingerprint: the key */
    char *fingerprint; /* the fingerprint text, for people (owned; may be "") */
    char digest[33];   /* golden_digest of that renderer's picture */
} GoldenExact;

/* A scene's baseline: what tests/golden/<scene>.txt holds. Start from a zeroed struct; free
 * with golden_baseline_free. exact[] is kept sorted by fp_hash, hashes unique. */
typedef struct GoldenBaseline {
    char *scene;         /* scene name (owned) */
    int width, height;   /* picture size (px) */
    int n_exact;         /* entries in exact[] */
    GoldenExact *exact;  /* owned array */
    GoldenSignature sig; /* owned; shared by all renderers: it describes the intended picture */
} GoldenBaseline;

/* Read a baseline file into `b` (overwritten; zeroed on failure). Returns 0, or a negative code
 * with a one-line message "path:line: what" in err. */
int golden_load(const char *path, GoldenBaseline *b, char *err, size_t errsz);

/* Write `b` to `path` as text (via path.tmp and rename): a header, one commented renderer
 * fingerprint plus an "exact" line per renderer, then the signature as hex lines of at most
 * 40 cells of one channel of one cell row, each line under 100 characters. Returns 0, or a
 * negative code with a one-line message in err. */
int golden_save(const char *path, const GoldenBaseline *b, char *err, size_t errsz);

/* Free everything `b` owns and zero it. Safe on a zeroed struct. */
void golden_baseline_free(GoldenBaseline *b);

/* Default fuzzy tolerances (levels of 255), from the measurements printed by
 * tests/unit/test_golden.c on a 480x270 figure. Must pass: other antialiasing (box filter 0.7
 * to 1.5 px wide, 3x3 to 5x5 supersampling) x offsets up to 0.25 px x +-1 level noise gave
 * cells <= 16, blocks <= 29, mean <= 1.2; labels moved up to 0.5 px (hinting) cells <= 25,
 * blocks <= 29. Must fail: a 2 px orbit shift gave cells >= 49; one 6x9 px glyph removed,
 * blocks >= 51; a background 5 levels darker, mean 4.8. */
#define GOLDEN_DEFAULT_CELL_TOL 32.0
#define GOLDEN_DEFAULT_BLOCK_TOL 40.0
#define GOLDEN_DEFAULT_MEAN_TOL 3.0

/* Fuzzy tolerances. Zero means the default. */
typedef struct GoldenTolerance {
    double cell;  /* largest allowed difference of one cell value (levels of 255); default 32 */
    double block; /* largest allowed ink change of a 2x2-cell block (levels of 255 summed over
                     its cells); default 40 */
    double mean;  /* largest allowed mean over all cells of the per-cell difference (levels of
                     255): catches faint changes everywhere, e.g. a background 3+ levels off;
                     default 3 */
} GoldenTolerance;

/* Record `img` as the picture of `scene` for renderer `fingerprint` (NULL = ""): set or
 * replace that renderer's exact digest and replace the signature. Other renderers' digests are
 * kept only when `img` has the same size and passes the fuzzy comparison (default tolerance)
 * against the old signature, i.e. the intended picture did not change; else they are dropped
 * as stale. `scene` must be non-empty without white space. Returns 0, -EINVAL or -ENOMEM
 * (b unchanged on failure). */
int golden_update(GoldenBaseline *b, const char *scene, const char *fingerprint, const Image *img);

/* The outcome of golden_compare. */
typedef struct GoldenVerdict {
    int exact;          /* 1: the pixels equal a stored digest */
    int pass;           /* 1: exact, or the fuzzy comparison passed */
    int n_bad_cells;    /* cells whose difference exceeds the cell tolerance */
    int n_bad_blocks;   /* 2x2-cell blocks whose ink change exceeds the block tolerance */
    double worst;       /* largest per-cell difference (levels of 255); 0 when exact */
    double worst_block; /* largest block ink change (levels of 255); 0 when exact */
    double mean;        /* mean per-cell difference over all cells (levels of 255) */
    int worst_x, worst_y, worst_w, worst_h; /* region named in `why` (px), zero when exact */
    char why[256];                          /* one line saying why it passed or failed */
} GoldenVerdict;

/* Compare `img` with `b`: a digest equal to any renderer's stored digest passes exactly (the
 * renderer `fingerprint` (NULL = "") is only named in the message); else a size mismatch or a
 * missing signature fails; else the signatures are compared: the difference of a cell is
 * the largest absolute difference of its GOLDEN_CHANNELS values; the ink change of a block of
 * 2x2 cells is, per colour, |sum of its four signed mean differences|. The picture fails when
 * a cell exceeds tol->cell, a block exceeds tol->block, or the mean cell difference exceeds
 * tol->mean. `tol` NULL means defaults. Returns 0 with *v filled, or -EINVAL / -ENOMEM. */
int golden_compare(const GoldenBaseline *b, const char *fingerprint, const Image *img,
                   const GoldenTolerance *tol, GoldenVerdict *v);

/* Make `diff` (allocated here, caller frees with image_free) the size of `actual`: the actual
 * picture greyed and faded, with each cell tinted red in proportion to its difference from the
 * baseline signature over the tolerance (cell or block, whichever is worse; full red at twice
 * the tolerance) and the cells over tolerance outlined in red. `tol` NULL means defaults.
 * Returns 0, -EINVAL (no signature or a size mismatch) or -ENOMEM. */
int golden_diff_image(const GoldenBaseline *b, const Image *actual, const GoldenTolerance *tol,
                      Image *diff);

#endif
