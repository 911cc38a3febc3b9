/* golden.c - golden-image baselines: FNV digests of decoded pixels, the 8x8-cell signature,
 * the baseline text format (load/save), the exact-then-fuzzy comparison and the diff image.
 * Integer arithmetic throughout the signature, so every host computes the same bytes. */
#include "output/golden.h"
#include "output/outfile.h"

#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define FILE_MAGIC "mechanim-golden 1"
#define CELLS_PER_LINE 40 /* signature cells per hex line: 8 + 80 chars */
#define FP_FIRST_CHUNK 84 /* fingerprint chars on the "# renderer: " line */
#define FP_NEXT_CHUNK 92  /* fingerprint chars on each "#   " continuation line */

static const char CHANNEL_TAGS[GOLDEN_CHANNELS + 1] = "RGBxXyY";
static const char *const CHANNEL_NAMES[GOLDEN_CHANNELS] = {
    "mean R", "mean G", "mean B", "x cos detail", "x sin detail", "y cos detail", "y sin detail",
};

/* ---- digests ---------------------------------------------------------------------------- */

/* A 128-bit FNV-1a state as four 32-bit limbs, least significant first. */
typedef struct Fnv128 {
    uint32_t w[4];
} Fnv128;

static void fnv128_init(Fnv128 *h)
{
    /* offset basis 0x6c62272e07bb014262b821756295c58d */
    h->w[3] = 0x6c62272eu;
    h->w[2] = 0x07bb0142u;
    h->w[1] = 0x62b82175u;
    h->w[0] = 0x6295c58du;
}

/* h = h * p mod 2^128 with the FNV prime p = 2^88 + 0x13b. */
static void fnv128_mul_prime(Fnv128 *h)
{
    uint32_t t[4];
    uint64_t carry = 0;
    /* h * 0x13b */
    for (int i = 0; i < 4; i++) {
        uint64_t v = (uint64_t)h->w[i] * 0x13bu + carry;
        t[i] = (uint32_t)v;
        carry = v >> 32;
    }
    /* + h << 88: the low 40 bits of h land in limbs 2 and 3 */
    uint64_t s2 = (uint64_t)t[2] + (uint32_t)(h->w[0] << 24);
    uint64_t s3 = (uint64_t)t[3] + (uint32_t)((h->w[1] << 24) | (h->w[0] >> 8)) + (s2 >> 32);
    h->w[0] = t[0];
    h->w[1] = t[1];
    h->w[2] = (uint32_t)s2;
    h->w[3] = (uint32_t)s3;
}

static void fnv128_bytes(Fnv128 *h, const uint8_t *p, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        h->w[0] ^= p[i];
        fnv128_mul_prime(h);
    }
}

static void fnv128_u32le(Fnv128 *h, uint32_t v)
{
    uint8_t b[4] = {(uint8_t)v, (uint8_t)(v >> 8), (uint8_t)(v >> 16), (uint8_t)(v >> 24)};
    fnv128_bytes(h, b, 4);
}

char *golden_digest(const Image *img, char out[33])
{
    Fnv128 h;
    fnv128_init(&h);
    fnv128_u32le(&h, (uint32_t)img->width);
    fnv128_u32le(&h, (uint32_t)img->height);
    for (int y = 0; y < img->height; y++)
        fnv128_bytes(&h, image_row(img, y), (size_t)img->width * 4);
    snprintf(out, 33, "%08lx%08lx%08lx%08lx", (unsigned long)h.w[3], (unsigned long)h.w[2],
             (unsigned long)h.w[1], (unsigned long)h.w[0]);
    return out;
}

char *golden_text_hash(const char *text, char out[17])
{
    uint64_t h = 0xcbf29ce484222325u;
    for (const unsigned char *p = (const unsigned char *)text; *p; p++) {
        h ^= *p;
        h *= 0x100000001b3u;
    }
    snprintf(out, 17, "%08lx%08lx", (unsigned long)(h >> 32), (unsigned long)(h & 0xffffffffu));
    return out;
}

/* ---- signature -------------------------------------------------------------------------- */

/* cos and sin of 2 pi (i + 0.5) / 8, times 4096 and rounded: one period per cell, so the
 * weights are the same continuous periodic functions of the image coordinate in every cell. */
static const int COS8[GOLDEN_CELL] = {3784, 1567, -1567, -3784, -3784, -1567, 1567, 3784};
static const int SIN8[GOLDEN_CELL] = {1567, 3784, 3784, 1567, -1567, -3784, -3784, -1567};
#define WEIGHT_ONE 4096

/* Per-cell integer sums while scanning an image. S = R + G + B of a composited pixel. */
typedef struct CellSums {
    int64_t rgb[3]; /* sums of composited R, G, B */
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
static int over_white(int c, int a)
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
        int r = over_white(p[0], p[3]), g = over_white(p[1], p[3]), b = over_white(p[2], p[3]);
        int w[4] = {COS8[lx], SIN8[lx], COS8[ly], SIN8[ly]};
        c->rgb[0] += r;
        c->rgb[1] += g;
        c->rgb[2] += b;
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
    for (int k = 0; k < 3; k++)
        out[k] = (unsigned char)clamp_byte(div_round(c->rgb[k], c->n));
    /* mean of (I - mean I) * weight, I = S / 3: (n sum S w - sum S sum w) / (3 * 4096 * n^2) */
    for (int k = 0; k < 4; k++) {
        int64_t num = c->n * c->sw[k] - c->s * c->w[k];
        out[3 + k] = (unsigned char)clamp_byte(128 + div_round(num, 3 * WEIGHT_ONE * c->n * c->n));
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

/* ---- fuzzy comparison ------------------------------------------------------------------- */

/* Results of comparing two signatures of the same geometry. */
typedef struct SigDiff {
    int n_bad_cells, n_bad_blocks;
    double worst_cell, worst_block, mean; /* levels of 255 */
    int cell_at, cell_channel;            /* the worst cell and its channel; -1 if all equal */
    int block_at, block_channel;          /* the worst block's top-left cell and its channel */
} SigDiff;

static GoldenTolerance tolerance_or_default(const GoldenTolerance *tol)
{
    GoldenTolerance t = tol ? *tol : (GoldenTolerance){0};
    if (t.cell <= 0)
        t.cell = GOLDEN_DEFAULT_CELL_TOL;
    if (t.block <= 0)
        t.block = GOLDEN_DEFAULT_BLOCK_TOL;
    if (t.mean <= 0)
        t.mean = GOLDEN_DEFAULT_MEAN_TOL;
    return t;
}

/* Difference of one cell in levels of 255: the largest over its values; *channel says which. */
static double cell_diff(const GoldenSignature *want, const GoldenSignature *got, int i,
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

/* Difference of the 2x2-cell block whose top-left cell is i (clipped at the edges): the
 * largest over R, G, B of |sum of the four signed mean differences|, i.e. how much ink of one
 * colour appeared or vanished there, in units of one cell's mean. Ink that only moves within
 * the block cancels, so a small label that straddles cells shows at full strength. */
static double block_diff(const GoldenSignature *want, const GoldenSignature *got, int i,
                         int *channel)
{
    int c0 = i % want->cols, r0 = i / want->cols;
    double worst = -1;
    for (int k = 0; k < 3; k++) {
        int sum = 0;
        for (int r = r0; r < r0 + 2 && r < want->rows; r++)
            for (int c = c0; c < c0 + 2 && c < want->cols; c++) {
                size_t at = ((size_t)r * want->cols + c) * GOLDEN_CHANNELS + k;
                sum += (int)got->data[at] - (int)want->data[at];
            }
        if (abs(sum) > worst) {
            worst = abs(sum);
            *channel = k;
        }
    }
    return worst;
}

static SigDiff compare_signatures(const GoldenSignature *want, const GoldenSignature *got,
                                  const GoldenTolerance *t)
{
    SigDiff s = {.cell_at = -1, .block_at = -1};
    int n = want->cols * want->rows;
    double total = 0;
    for (int i = 0; i < n; i++) {
        int ch = 0, bch = 0;
        double d = cell_diff(want, got, i, &ch), bd = block_diff(want, got, i, &bch);
        total += d;
        s.n_bad_cells += d > t->cell;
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

static int sig_diff_passes(const SigDiff *s, const GoldenTolerance *t)
{
    return s->n_bad_cells == 0 && s->n_bad_blocks == 0 && s->mean <= t->mean;
}

/* The pixel rectangle of cells i .. i + (span - 1) * (cols + 1) of `sig`, clipped. */
static void cell_rect(const GoldenSignature *sig, int i, int span, int *x, int *y, int *w, int *h)
{
    *x = (i % sig->cols) * sig->cell;
    *y = (i / sig->cols) * sig->cell;
    *w = *x + span * sig->cell <= sig->width ? span * sig->cell : sig->width - *x;
    *h = *y + span * sig->cell <= sig->height ? span * sig->cell : sig->height - *y;
}

/* Fill the fuzzy part of a verdict from a signature comparison; the message names the region
 * of the first failed criterion (cells, blocks, mean), or the worst cell when it passes. */
static void fuzzy_verdict(const GoldenSignature *want, const SigDiff *s, const GoldenTolerance *t,
                          GoldenVerdict *v)
{
    v->n_bad_cells = s->n_bad_cells;
    v->n_bad_blocks = s->n_bad_blocks;
    v->worst = s->worst_cell;
    v->worst_block = s->worst_block;
    v->mean = s->mean;
    v->pass = sig_diff_passes(s, t);
    if (s->cell_at < 0 || s->worst_cell == 0) {
        snprintf(v->why, sizeof v->why, "fuzzy pass: signature identical");
        return;
    }
    int by_block = s->n_bad_cells == 0 && s->n_bad_blocks > 0;
    cell_rect(want, by_block ? s->block_at : s->cell_at, by_block ? 2 : 1, &v->worst_x, &v->worst_y,
              &v->worst_w, &v->worst_h);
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
                 "(blocks worst %.0f, mean %.2f)",
                 v->pass ? "pass" : "mismatch", s->n_bad_cells, t->cell, where,
                 CHANNEL_NAMES[s->cell_channel], s->worst_cell, s->worst_block, s->mean);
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

int golden_compare(const GoldenBaseline *b, const char *fingerprint, const Image *img,
                   const GoldenTolerance *tol, GoldenVerdict *v)
{
    char digest[33], mine[17];
    memset(v, 0, sizeof *v);
    if (!b || !img || !img->rgba || img->width <= 0 || img->height <= 0)
        return -EINVAL;
    golden_text_hash(fingerprint ? fingerprint : "", mine);
    int hit = find_digest(b, golden_digest(img, digest));
    if (hit >= 0) {
        const char *who = b->exact[hit].fp_hash;
        v->exact = v->pass = 1;
        snprintf(v->why, sizeof v->why, "exact match (digest of renderer %s%s)", who,
                 strcmp(who, mine) ? ", not this renderer" : "");
        return 0;
    }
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
    GoldenTolerance t = tolerance_or_default(tol);
    SigDiff s = compare_signatures(&b->sig, &got, &t);
    fuzzy_verdict(&b->sig, &s, &t, v);
    golden_signature_free(&got);
    return 0;
}

/* ---- baseline lifetime and update ------------------------------------------------------ */

static void exact_free(GoldenExact *e)
{
    free(e->fingerprint);
    e->fingerprint = NULL;
}

/* Drop every exact entry (the array stays allocated). */
static void clear_exact(GoldenBaseline *b)
{
    for (int i = 0; i < b->n_exact; i++)
        exact_free(&b->exact[i]);
    b->n_exact = 0;
}

void golden_baseline_free(GoldenBaseline *b)
{
    free(b->scene);
    clear_exact(b);
    free(b->exact);
    golden_signature_free(&b->sig);
    memset(b, 0, sizeof *b);
}

static char *dup_string(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d)
        memcpy(d, s, n);
    return d;
}

/* Whether the digests of other renderers still describe the picture `sig` describes. */
static int others_still_valid(const GoldenBaseline *b, const GoldenSignature *sig)
{
    if (!b->sig.data || b->sig.width != sig->width || b->sig.height != sig->height)
        return 0;
    GoldenTolerance t = tolerance_or_default(NULL);
    SigDiff s = compare_signatures(&b->sig, sig, &t);
    return sig_diff_passes(&s, &t);
}

/* Make room for one more exact entry. Returns 0 or -ENOMEM (b unchanged). */
static int reserve_exact(GoldenBaseline *b)
{
    GoldenExact *grown = realloc(b->exact, (size_t)(b->n_exact + 1) * sizeof *grown);
    if (!grown)
        return -ENOMEM;
    b->exact = grown;
    return 0;
}

/* Insert or replace entry `e` (taking ownership of its text) keeping exact[] sorted; the
 * caller has reserved room with reserve_exact. */
static void put_exact(GoldenBaseline *b, const GoldenExact *e)
{
    int i = 0;
    while (i < b->n_exact && strcmp(b->exact[i].fp_hash, e->fp_hash) < 0)
        i++;
    if (i < b->n_exact && strcmp(b->exact[i].fp_hash, e->fp_hash) == 0) {
        exact_free(&b->exact[i]);
        b->exact[i] = *e;
        return;
    }
    memmove(&b->exact[i + 1], &b->exact[i], (size_t)(b->n_exact - i) * sizeof *b->exact);
    b->exact[i] = *e;
    b->n_exact++;
}

int golden_update(GoldenBaseline *b, const char *scene, const char *fingerprint, const Image *img)
{
    if (!b || !scene || !scene[0] || strpbrk(scene, " \t\r\n") || !img || !img->rgba ||
        img->width <= 0 || img->height <= 0)
        return -EINVAL;
    const char *fp = fingerprint ? fingerprint : "";
    GoldenExact e = {0};
    GoldenSignature sig;
    int rc = golden_signature(img, &sig);
    if (rc < 0)
        return rc;
    char *name = dup_string(scene);
    e.fingerprint = dup_string(fp);
    /* make sure the array can grow before anything changes */
    if (!name || !e.fingerprint || reserve_exact(b) < 0) {
        free(name);
        free(e.fingerprint);
        golden_signature_free(&sig);
        return -ENOMEM;
    }
    golden_text_hash(fp, e.fp_hash);
    golden_digest(img, e.digest);
    if (!others_still_valid(b, &sig))
        clear_exact(b);
    put_exact(b, &e);
    golden_signature_free(&b->sig);
    b->sig = sig;
    free(b->scene);
    b->scene = name;
    b->width = img->width;
    b->height = img->height;
    return 0;
}

/* ---- save ------------------------------------------------------------------------------- */

/* Where to end the chunk of fp that starts at `at` with at most `max` chars: before the last
 * space that fits, so no line ends in whitespace; else at the limit. */
static size_t chunk_end(const char *fp, size_t n, size_t at, size_t max)
{
    if (n - at <= max)
        return n;
    for (size_t e = at + max; e > at + 1; e--)
        if (fp[e] == ' ')
            return e;
    return at + max;
}

/* Write a fingerprint as "# renderer: ..." plus "#   ..." continuation lines, broken before
 * spaces; control characters become spaces. */
static void write_fingerprint(FILE *f, const char *fp)
{
    size_t n = strlen(fp), at = 0, max = FP_FIRST_CHUNK;
    fputs(n ? "# renderer: " : "# renderer:", f);
    do {
        size_t end = chunk_end(fp, n, at, max);
        if (at > 0)
            fputs("#   ", f);
        for (size_t i = at; i < end; i++)
            fputc((unsigned char)fp[i] < 0x20 || fp[i] == 0x7f ? ' ' : fp[i], f);
        fputc('\n', f);
        at = end;
        max = FP_NEXT_CHUNK;
    } while (at < n);
}

/* Write the signature: per cell row, per channel, lines of up to CELLS_PER_LINE cells. */
static void write_signature(FILE *f, const GoldenSignature *s)
{
    fprintf(f, "signature cell %d cols %d rows %d channels %s\n", s->cell, s->cols, s->rows,
            CHANNEL_TAGS);
    for (int r = 0; r < s->rows; r++) {
        for (int k = 0; k < GOLDEN_CHANNELS; k++) {
            for (int c0 = 0; c0 < s->cols; c0 += CELLS_PER_LINE) {
                fprintf(f, "%c %d %d ", CHANNEL_TAGS[k], r, c0);
                for (int c = c0; c < s->cols && c < c0 + CELLS_PER_LINE; c++)
                    fprintf(f, "%02x", s->data[((size_t)r * s->cols + c) * GOLDEN_CHANNELS + k]);
                fputc('\n', f);
            }
        }
    }
}

static void write_baseline(FILE *f, const GoldenBaseline *b)
{
    fprintf(f, "%s\n", FILE_MAGIC);
    fputs("# Golden baseline of a mechanim scene: exact digests of the decoded RGBA pixels per\n"
          "# renderer, then an 8x8-cell signature of the intended picture (see golden.h).\n"
          "# Regenerate with mechanim; do not edit by hand.\n",
          f);
    fprintf(f, "scene %s\n", b->scene);
    fprintf(f, "size %d %d\n", b->width, b->height);
    for (int i = 0; i < b->n_exact; i++) {
        write_fingerprint(f, b->exact[i].fingerprint ? b->exact[i].fingerprint : "");
        fprintf(f, "exact %s %s\n", b->exact[i].fp_hash, b->exact[i].digest);
    }
    write_signature(f, &b->sig);
    fputs("end\n", f);
}

int golden_save(const char *path, const GoldenBaseline *b, char *err, size_t errsz)
{
    if (!b->scene || !b->scene[0] || strpbrk(b->scene, " \t\r\n") || !b->sig.data) {
        snprintf(err, errsz, "%s: baseline has no scene name (without spaces) or signature", path);
        return -EINVAL;
    }
    OutFile f;
    int rc = outfile_open(&f, path, err, errsz);
    if (rc < 0)
        return rc;
    write_baseline(f.fp, b);
    return outfile_commit(&f, err, errsz);
}

/* ---- load ------------------------------------------------------------------------------- */

/* Line reader over a baseline file: skips blank lines and comments, but collects a
 * "# renderer:" comment (and its continuations) for the next "exact" line. */
typedef struct Reader {
    FILE *f;
    const char *path;
    int line;  /* number of the line in buf (1-based) */
    char *buf; /* current line without its end of line */
    size_t cap;
    char *fp;    /* pending fingerprint text, owned, or NULL */
    int fp_open; /* 1 while continuation lines may extend fp */
    char *err;
    size_t errsz;
} Reader;

static int reader_fail(Reader *r, const char *what)
{
    snprintf(r->err, r->errsz, "%s:%d: %s", r->path, r->line, what);
    return -EINVAL;
}

/* Append `s` to the pending fingerprint. */
static int reader_add_fp(Reader *r, const char *s)
{
    size_t old = r->fp ? strlen(r->fp) : 0, n = strlen(s);
    char *grown = realloc(r->fp, old + n + 1);
    if (!grown)
        return -ENOMEM;
    memcpy(grown + old, s, n + 1);
    r->fp = grown;
    return 0;
}

/* Handle a comment line: collect renderer fingerprints, ignore the rest. */
static int reader_comment(Reader *r)
{
    if (strncmp(r->buf, "# renderer:", 11) == 0) {
        free(r->fp);
        r->fp = NULL;
        r->fp_open = 1;
        return reader_add_fp(r, r->buf + (r->buf[11] == ' ' ? 12 : 11));
    }
    if (r->fp_open && strncmp(r->buf, "#   ", 4) == 0)
        return reader_add_fp(r, r->buf + 4);
    r->fp_open = 0;
    return 0;
}

/* Read the next meaningful line into r->buf. Returns 1, 0 at end of file, or < 0. */
static int reader_next(Reader *r)
{
    for (;;) {
        ssize_t n = getline(&r->buf, &r->cap, r->f);
        if (n < 0)
            return ferror(r->f) ? -EIO : 0;
        r->line++;
        while (n > 0 && (r->buf[n - 1] == '\n' || r->buf[n - 1] == '\r'))
            r->buf[--n] = '\0';
        if (r->buf[0] == '#') {
            if (reader_comment(r) < 0)
                return -ENOMEM;
            continue;
        }
        r->fp_open = 0;
        if (n > 0)
            return 1;
    }
}

/* Read the next line, which must exist. */
static int reader_expect(Reader *r, const char *what)
{
    int rc = reader_next(r);
    if (rc < 0)
        return rc == -ENOMEM ? reader_fail(r, "out of memory") : reader_fail(r, "read error");
    if (rc == 0)
        return reader_fail(r, what);
    return 0;
}

static int parse_header(Reader *r, GoldenBaseline *b)
{
    char name[256], extra;
    if (reader_expect(r, "empty file") < 0)
        return -EINVAL;
    if (strcmp(r->buf, FILE_MAGIC) != 0)
        return reader_fail(r, "not a mechanim golden baseline (expected '" FILE_MAGIC "')");
    if (reader_expect(r, "missing 'scene NAME'") < 0)
        return -EINVAL;
    if (sscanf(r->buf, "scene %255s %c", name, &extra) != 1)
        return reader_fail(r, "expected 'scene NAME'");
    if (!(b->scene = dup_string(name)))
        return reader_fail(r, "out of memory");
    if (reader_expect(r, "missing 'size W H'") < 0)
        return -EINVAL;
    if (sscanf(r->buf, "size %d %d %c", &b->width, &b->height, &extra) != 2 || b->width <= 0 ||
        b->height <= 0 || b->width > 65536 || b->height > 65536)
        return reader_fail(r, "expected 'size W H' with positive W and H");
    return 0;
}

/* Whether s is exactly n lower-case hex digits. */
static int is_hex(const char *s, size_t n)
{
    return strlen(s) == n && strspn(s, "0123456789abcdef") == n;
}

/* Parse an "exact HASH DIGEST" line in r->buf and add it. */
static int parse_exact(Reader *r, GoldenBaseline *b)
{
    char hash[32], digest[64], extra;
    if (sscanf(r->buf, "exact %31s %63s %c", hash, digest, &extra) != 2 || !is_hex(hash, 16) ||
        !is_hex(digest, 32))
        return reader_fail(r, "expected 'exact <16 hex> <32 hex>'");
    for (int i = 0; i < b->n_exact; i++)
        if (strcmp(b->exact[i].fp_hash, hash) == 0)
            return reader_fail(r, "duplicate renderer hash");
    GoldenExact e = {0};
    memcpy(e.fp_hash, hash, 17);
    memcpy(e.digest, digest, 33);
    e.fingerprint = r->fp ? r->fp : dup_string("");
    r->fp = NULL;
    if (!e.fingerprint || reserve_exact(b) < 0) {
        free(e.fingerprint);
        return reader_fail(r, "out of memory");
    }
    put_exact(b, &e);
    return 0;
}

/* Parse "signature cell C cols N rows M channels RGBxXyY" in r->buf and allocate the data. */
static int parse_signature_header(Reader *r, GoldenBaseline *b)
{
    GoldenSignature *s = &b->sig;
    char tags[16], extra;
    int cell, cols, rows;
    if (sscanf(r->buf, "signature cell %d cols %d rows %d channels %15s %c", &cell, &cols, &rows,
               tags, &extra) != 4)
        return reader_fail(r, "expected 'signature cell C cols N rows M channels RGBxXyY'");
    if (cell != GOLDEN_CELL || strcmp(tags, CHANNEL_TAGS) != 0)
        return reader_fail(r, "unsupported signature cell size or channels");
    if (cols != (b->width + cell - 1) / cell || rows != (b->height + cell - 1) / cell)
        return reader_fail(r, "signature cols/rows do not match the size");
    s->data = malloc((size_t)cols * (size_t)rows * GOLDEN_CHANNELS);
    if (!s->data)
        return reader_fail(r, "out of memory");
    s->width = b->width;
    s->height = b->height;
    s->cell = cell;
    s->cols = cols;
    s->rows = rows;
    return 0;
}

/* Parse one hex line "<tag> <row> <col0> <hex>" of the signature, which must be the one for
 * channel k, cell row `row`, starting at column c0. */
static int parse_sig_line(Reader *r, GoldenSignature *s, int k, int row, int c0)
{
    char tag, msg[96];
    int got_row, got_c0, used = 0;
    int n = s->cols - c0 < CELLS_PER_LINE ? s->cols - c0 : CELLS_PER_LINE;
    snprintf(msg, sizeof msg, "expected signature line '%c %d %d' with %d hex digits",
             CHANNEL_TAGS[k], row, c0, 2 * n);
    if (sscanf(r->buf, "%c %d %d %n", &tag, &got_row, &got_c0, &used) != 3 ||
        tag != CHANNEL_TAGS[k] || got_row != row || got_c0 != c0 ||
        !is_hex(r->buf + used, (size_t)(2 * n)))
        return reader_fail(r, msg);
    const char *hex = r->buf + used;
    for (int i = 0; i < n; i++) {
        unsigned v;
        sscanf(hex + 2 * i, "%2x", &v);
        s->data[((size_t)row * s->cols + c0 + i) * GOLDEN_CHANNELS + k] = (unsigned char)v;
    }
    return 0;
}

/* Parse all signature hex lines, in the order golden_save writes them. */
static int parse_signature_body(Reader *r, GoldenSignature *s)
{
    for (int row = 0; row < s->rows; row++)
        for (int k = 0; k < GOLDEN_CHANNELS; k++)
            for (int c0 = 0; c0 < s->cols; c0 += CELLS_PER_LINE) {
                if (reader_expect(r, "file ends inside the signature") < 0 ||
                    parse_sig_line(r, s, k, row, c0) < 0)
                    return -EINVAL;
            }
    return 0;
}

/* Everything after the header: exact lines, the signature, "end", nothing after. */
static int parse_body(Reader *r, GoldenBaseline *b)
{
    for (;;) {
        if (reader_expect(r, "missing 'signature' line") < 0)
            return -EINVAL;
        if (strncmp(r->buf, "exact ", 6) != 0)
            break;
        if (parse_exact(r, b) < 0)
            return -EINVAL;
    }
    if (parse_signature_header(r, b) < 0 || parse_signature_body(r, &b->sig) < 0)
        return -EINVAL;
    if (reader_expect(r, "missing 'end'") < 0)
        return -EINVAL;
    if (strcmp(r->buf, "end") != 0)
        return reader_fail(r, "expected 'end'");
    int rc = reader_next(r);
    if (rc != 0)
        return reader_fail(r, rc > 0 ? "text after 'end'" : "read error");
    return 0;
}

int golden_load(const char *path, GoldenBaseline *b, char *err, size_t errsz)
{
    memset(b, 0, sizeof *b);
    Reader r = {.path = path, .err = err, .errsz = errsz};
    r.f = fopen(path, "r");
    if (!r.f) {
        int e = errno;
        snprintf(err, errsz, "%s: cannot open: %s", path, strerror(e));
        return -e;
    }
    int rc = parse_header(&r, b);
    if (rc == 0)
        rc = parse_body(&r, b);
    fclose(r.f);
    free(r.buf);
    free(r.fp);
    if (rc < 0)
        golden_baseline_free(b);
    return rc;
}

/* ---- diff image ------------------------------------------------------------------------- */

/* Grey and fade one pixel of `src` into `dst` (both RGBA). */
static void fade_pixel(const uint8_t *src, uint8_t *dst)
{
    int a = src[3];
    int i = (over_white(src[0], a) + over_white(src[1], a) + over_white(src[2], a)) / 3;
    uint8_t g = (uint8_t)(150 + i * 90 / 255);
    dst[0] = dst[1] = dst[2] = g;
    dst[3] = 255;
}

/* Tint cell i of `diff` red with opacity `alpha` (0..1); outline it if `bad`. */
static void tint_cell(Image *diff, const GoldenSignature *sig, int i, double alpha, int bad)
{
    int x0, y0, w, h;
    cell_rect(sig, i, 1, &x0, &y0, &w, &h);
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
    double worst = cell_diff(want, got, i, &ch) / t->cell;
    for (int dr = 0; dr < 2; dr++)
        for (int dc = 0; dc < 2; dc++)
            if (r - dr >= 0 && c - dc >= 0) {
                double bd = block_diff(want, got, (r - dr) * want->cols + c - dc, &ch);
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
    GoldenTolerance t = tolerance_or_default(tol);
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
