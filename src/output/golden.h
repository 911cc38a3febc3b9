/* golden.h - golden baselines of figures, in three layers:
 *   1. the figure's record (golden_record.h): its draw list without pixels, compared with a
 *      tolerance on any machine and with no GL driver; it says in words what changed;
 *   2. exact pixel digests of approved renderers: a renderer whose fingerprint the baseline
 *      holds must reproduce its digest (strict);
 *   3. a downscaled signature of the intended picture for any other renderer, compared with
 *      tolerances calibrated on measured cross-renderer differences.
 * The baseline is one text file per scene (golden_save/golden_load). Everything works on
 * decoded RGBA pixels, never on encoded file bytes. One module in several files, by concern:
 * golden.c (the baseline and its file), golden_digest.c, golden_sig.c, golden_compare.c,
 * golden_report.c (the diff image), golden_record*.c; golden_int.h is what they share. */
#ifndef MECHANIM_GOLDEN_H
#define MECHANIM_GOLDEN_H

#include <stddef.h>
#include <stdio.h>

#include "core/image.h"
#include "output/golden_record.h"

/* The baseline file format this build writes and reads ("mechanim-golden 2"). */
#define GOLDEN_FORMAT 2

/* Side of a signature cell in pixels (cells at the right and bottom edges may be smaller). */
#define GOLDEN_CELL 32

/* Bytes per signature cell: mean intensity, then four detail values (see GoldenSignature). */
#define GOLDEN_CHANNELS 5

/* Renderers whose exact digests one baseline holds at most (the oldest is dropped). */
#define GOLDEN_MAX_RENDERERS 3

/* Write into `out` the 32-hex-digit 128-bit FNV-1a digest of the image's width and height
 * (4 bytes each, little-endian) followed by its rows, top first, 4*width bytes each (stride
 * padding is ignored). Deterministic across hosts. Returns `out`. */
char *golden_digest(const Image *img, char out[33]);

/* Write into `out` the 16-hex-digit 64-bit FNV-1a hash of a NUL-terminated string (the short
 * key of a renderer fingerprint). Returns `out`. */
char *golden_text_hash(const char *text, char out[17]);

/* A downscaled description of a picture: one cell per GOLDEN_CELL x GOLDEN_CELL block, pixels
 * first composited over white. Per cell, bytes in this order (all in levels of 255):
 *   0     the mean of I = (R + G + B) / 3, rounded;
 *   1..4  128 + the mean over the cell of (I - mean I) * w, where w is cos(2 pi (x + 0.5) / 32),
 *         sin(same), cos(2 pi (y + 0.5) / 32), sin(same) with x, y the image column and row.
 *         These say where the ink lies inside the cell, so a line moved within a cell shows;
 *         being periodic with the cell, they do not jump when ink crosses a cell border.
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

/* One approved renderer's exact result. */
typedef struct GoldenExact {
    char fp_hash[17]; /* golden_text_hash of the renderer's fingerprint: the key */
    char *summary;    /* a short description of the renderer, for people (owned; may be "") */
    char digest[33];  /* golden_digest of that renderer's picture */
} GoldenExact;

/* A scene's baseline: what tests/golden/<scene>.txt holds. Start from a zeroed struct; free
 * with golden_baseline_free. */
typedef struct GoldenBaseline {
    char *scene;         /* scene name (owned) */
    int width, height;   /* picture size (px) */
    GoldenRecord rec;    /* layer 1: the figure's record (owned) */
    int n_exact;         /* entries in exact[], at most GOLDEN_MAX_RENDERERS */
    GoldenExact *exact;  /* layer 2: approved renderers, oldest first (owned array) */
    GoldenSignature sig; /* layer 3 (owned): shared by all renderers, the intended picture */
} GoldenBaseline;

/* Read a baseline file into `b` (overwritten; zeroed on failure). Returns 0, or a negative code
 * with a one-line message "path:line: what" in err. */
int golden_load(const char *path, GoldenBaseline *b, char *err, size_t errsz);

/* golden_load from an open stream; `name` stands for the file in messages. */
int golden_read(FILE *f, const char *name, GoldenBaseline *b, char *err, size_t errsz);

/* Write `b` to `path` as text (via path.tmp and rename), "mechanim-golden 2":
 *   scene NAME / size W H             the header
 *   background, c, s, g, t, r lines   the figure's record (golden_record.h)
 *   exact FPHASH DIGEST SUMMARY       one line per approved renderer, oldest first
 *   sig CELL COLS ROWS CHANNELS       then "z BASE64" lines: the signature's bytes, deflated
 *   end
 * Lines stay under 120 characters but for long texts of the record. Returns 0, or a negative
 * code with a one-line message in err. */
int golden_save(const char *path, const GoldenBaseline *b, char *err, size_t errsz);

/* Free everything `b` owns and zero it. Safe on a zeroed struct. */
void golden_baseline_free(GoldenBaseline *b);

/* Default fuzzy tolerances (levels of 255) for renderers the baseline does not hold. Measured
 * over every scene at 640x360, llvmpipe against softpipe (and GALLIUM_NOSSE=1,
 * LP_NUM_THREADS=1, builds at -O0 and -O2 -march=native): cells differ by at most 1 level,
 * 2x2 blocks by 2, the mean by 0.02. The tolerances are four times those (the mean fifteen
 * times); what they must catch differs far more (tests/cli/test_goldens.sh): a line 0.5 px
 * wider gives cells of 6, a 2 % eccentricity change 8. */
#define GOLDEN_DEFAULT_CELL_TOL 4.0
#define GOLDEN_DEFAULT_BLOCK_TOL 8.0
#define GOLDEN_DEFAULT_MEAN_TOL 0.3
/* No cell of those measurements differs by 2 levels or more; a real change moves many cells by
 * 2 or 3 (a 2 % gravity change of incline_projectile: 11 cells, worst 3), so more than 4 such
 * cells fail even when none reaches the cell tolerance. */
#define GOLDEN_SPREAD_LEVEL 2
#define GOLDEN_DEFAULT_SPREAD_TOL 4

/* Fuzzy tolerances. Zero means the default. */
typedef struct GoldenTolerance {
    double cell;  /* largest allowed difference of one cell value (levels of 255) */
    double block; /* largest allowed ink change of a 2x2-cell block: |sum of its four signed
                     mean-intensity differences| (levels of 255) */
    double mean;  /* largest allowed mean over all cells of the per-cell difference (levels of
                     255): catches faint changes everywhere */
    int spread;   /* most cells allowed to differ by GOLDEN_SPREAD_LEVEL levels or more:
                     catches small changes spread over a curve */
} GoldenTolerance;

/* Record the figure of `scene`: its record `rec` (copied) and its picture `img` from the
 * renderer `fingerprint` (NULL = ""), described for people by `summary` (NULL = ""). That
 * renderer's digest is set or replaced, and the signature replaced. Other renderers' digests
 * are kept only when the figure did not change: the record equal within tolerance and the
 * picture of the same size passing the fuzzy comparison against the old signature; else they
 * are dropped as stale. Beyond GOLDEN_MAX_RENDERERS the oldest is dropped. `scene` must be
 * non-empty without white space. Returns 0, -EINVAL or -ENOMEM (b unchanged on failure). */
int golden_update(GoldenBaseline *b, const char *scene, const char *fingerprint,
                  const char *summary, const GoldenRecord *rec, const Image *img);

/* The outcome of golden_compare (the pixel layers). */
typedef struct GoldenVerdict {
    int exact;          /* 1: the pixels equal an approved digest */
    int known;          /* 1: the baseline holds this renderer (so its digest must match) */
    int pass;           /* 1: exact, or (renderer unknown) the fuzzy comparison passed */
    int n_bad_cells;    /* cells whose difference exceeds the cell tolerance */
    int n_bad_blocks;   /* 2x2-cell blocks whose ink change exceeds the block tolerance */
    int n_spread;       /* cells that differ by GOLDEN_SPREAD_LEVEL levels or more */
    double worst;       /* largest per-cell difference (levels of 255); 0 when exact */
    double worst_block; /* largest block ink change (levels of 255); 0 when exact */
    double mean;        /* mean per-cell difference over all cells (levels of 255) */
    int worst_x, worst_y, worst_w, worst_h; /* region named in `why` (px), zero when exact */
    char why[256];                          /* one line saying why it passed or failed */
} GoldenVerdict;

/* Compare the pixels `img` with `b`: a digest equal to an approved one passes exactly. Else,
 * when the baseline holds the renderer `fingerprint` (NULL = ""), the picture fails (strict:
 * a known renderer must reproduce its pixels); else a size mismatch or a missing signature
 * fails; else the signatures are compared: the difference of a cell is the largest absolute
 * difference of its GOLDEN_CHANNELS values; the ink change of a block of 2x2 cells is
 * |sum of its four signed mean differences|. The picture fails when a cell exceeds
 * tol->cell, a block tol->block, the mean cell difference tol->mean, or more than tol->spread
 * cells differ by GOLDEN_SPREAD_LEVEL or more. `tol` NULL means
 * defaults. Returns 0 with *v filled, or -EINVAL / -ENOMEM. */
int golden_compare(const GoldenBaseline *b, const char *fingerprint, const Image *img,
                   const GoldenTolerance *tol, GoldenVerdict *v);

/* The fuzzy comparison alone (as for an unknown renderer), whatever digests the baseline
 * holds. Returns as golden_compare. */
int golden_compare_fuzzy(const GoldenBaseline *b, const Image *img, const GoldenTolerance *tol,
                         GoldenVerdict *v);

/* Make `diff` (allocated here, caller frees with image_free) the size of `actual`: the actual
 * picture greyed and faded, with each cell tinted red in proportion to its difference from the
 * baseline signature over the tolerance (cell or block, whichever is worse; full red at twice
 * the tolerance) and the cells over tolerance outlined in red. `tol` NULL means defaults.
 * Returns 0, -EINVAL (no signature or a size mismatch) or -ENOMEM. */
int golden_diff_image(const GoldenBaseline *b, const Image *actual, const GoldenTolerance *tol,
                      Image *diff);

#endif
