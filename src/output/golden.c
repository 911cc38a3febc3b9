/* golden.c - golden-image baselines: the GoldenBaseline's lifetime, golden_update, and the
 * baseline text format (load/save). The digests, the signature, the comparison and the diff
 * image are in golden_digest.c, golden_sig.c, golden_compare.c and golden_report.c. */
#include "output/golden.h"
#include "output/golden_int.h"
#include "output/outfile.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define FILE_MAGIC "mechanim-golden 1"
#define CELLS_PER_LINE 40 /* signature cells per hex line: 8 + 80 chars */
#define FP_FIRST_CHUNK 84 /* fingerprint chars on the "# renderer: " line */
#define FP_NEXT_CHUNK 92  /* fingerprint chars on each "#   " continuation line */

static const char CHANNEL_TAGS[GOLDEN_CHANNELS + 1] = "RGBxXyY";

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
    GoldenTolerance t = golden_tolerance_or_default(NULL);
    GoldenSigDiff s = golden_compare_signatures(&b->sig, sig, &t);
    return golden_sig_diff_passes(&s, &t);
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
