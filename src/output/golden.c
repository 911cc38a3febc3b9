/* golden.c - golden baselines: the GoldenBaseline's lifetime, golden_update, and the baseline
 * text format (load/save, see golden_save). The digests, the signature, the comparison, the
 * diff image and the figure's record are in golden_digest.c, golden_sig.c, golden_compare.c,
 * golden_report.c and golden_record*.c. */
#include "output/golden.h"
#include "output/golden_int.h"
#include "output/outfile.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

#define FILE_MAGIC "mechanim-golden 2"
#define B64_PER_LINE 76 /* base64 characters per "z" line of the signature */
#define SUMMARY_MAX 60  /* characters of a renderer's summary kept on its "exact" line */

/* ---- baseline lifetime and update ------------------------------------------------------ */

static void clear_exact(GoldenBaseline *b)
{
    for (int i = 0; i < b->n_exact; i++)
        free(b->exact[i].summary);
    b->n_exact = 0;
}

void golden_baseline_free(GoldenBaseline *b)
{
    free(b->scene);
    clear_exact(b);
    free(b->exact);
    golden_record_free(&b->rec);
    golden_signature_free(&b->sig);
    memset(b, 0, sizeof *b);
}

/* A summary fit for one line: control characters become spaces, at most SUMMARY_MAX chars. */
static char *dup_summary(const char *s)
{
    char *d = malloc(SUMMARY_MAX + 1);
    if (!d)
        return NULL;
    size_t n = 0;
    for (; s[n] && n < SUMMARY_MAX; n++)
        d[n] = (unsigned char)s[n] < 0x20 || s[n] == 0x7f ? ' ' : s[n];
    d[n] = '\0';
    return d;
}

/* Whether the digests of other renderers still describe the figure: the record unchanged and
 * the signature within the fuzzy tolerance. */
static int others_still_valid(const GoldenBaseline *b, const GoldenRecord *rec,
                              const GoldenSignature *sig)
{
    if (!b->sig.data || b->sig.width != sig->width || b->sig.height != sig->height)
        return 0;
    GoldenRecordDiff d;
    if (golden_record_compare(&b->rec, rec, &d) < 0 || d.n > 0)
        return 0;
    GoldenTolerance t = golden_tolerance_or_default(NULL);
    GoldenSigDiff s = golden_compare_signatures(&b->sig, sig, &t);
    return golden_sig_diff_passes(&s, &t);
}

int golden_update(GoldenBaseline *b, const char *scene, const char *fingerprint,
                  const char *summary, const GoldenRecord *rec, const Image *img)
{
    if (!b || !scene || !scene[0] || strpbrk(scene, " \t\r\n") || !rec || !img || !img->rgba ||
        img->width <= 0 || img->height <= 0 || rec->width != img->width ||
        rec->height != img->height)
        return -EINVAL;
    GoldenExact e = {0};
    GoldenSignature sig;
    GoldenRecord copy;
    int rc = golden_signature(img, &sig);
    if (rc < 0)
        return rc;
    if (golden_record_copy(rec, &copy) < 0) {
        golden_signature_free(&sig);
        return -ENOMEM;
    }
    char *name = strdup(scene);
    e.summary = dup_summary(summary ? summary : "");
    GoldenExact *grown = realloc(b->exact, (size_t)(b->n_exact + 1) * sizeof *grown);
    if (grown)
        b->exact = grown;
    if (!name || !e.summary || !grown) {
        free(name);
        free(e.summary);
        golden_signature_free(&sig);
        golden_record_free(&copy);
        return -ENOMEM;
    }
    golden_text_hash(fingerprint ? fingerprint : "", e.fp_hash);
    golden_digest(img, e.digest);
    if (!others_still_valid(b, &copy, &sig))
        clear_exact(b);
    /* drop this renderer's old entry, then the oldest beyond the limit; append the new one */
    for (int i = 0; i < b->n_exact; i++)
        if (strcmp(b->exact[i].fp_hash, e.fp_hash) == 0) {
            free(b->exact[i].summary);
            memmove(&b->exact[i], &b->exact[i + 1], (size_t)(b->n_exact - i - 1) * sizeof e);
            b->n_exact--;
            break;
        }
    while (b->n_exact >= GOLDEN_MAX_RENDERERS) {
        free(b->exact[0].summary);
        memmove(&b->exact[0], &b->exact[1], (size_t)(b->n_exact - 1) * sizeof e);
        b->n_exact--;
    }
    b->exact[b->n_exact++] = e;
    golden_signature_free(&b->sig);
    b->sig = sig;
    golden_record_free(&b->rec);
    b->rec = copy;
    free(b->scene);
    b->scene = name;
    b->width = img->width;
    b->height = img->height;
    return 0;
}

/* ---- base64 ------------------------------------------------------------------------------ */

static const char B64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

static void b64_encode(FILE *f, const unsigned char *p, size_t n)
{
    int col = 0;
    for (size_t i = 0; i < n; i += 3) {
        unsigned v = (unsigned)p[i] << 16 | (i + 1 < n ? (unsigned)p[i + 1] << 8 : 0) |
                     (i + 2 < n ? p[i + 2] : 0);
        char q[4] = {B64[v >> 18 & 63], B64[v >> 12 & 63], i + 1 < n ? B64[v >> 6 & 63] : '=',
                     i + 2 < n ? B64[v & 63] : '='};
        if (col == 0)
            fputs("z ", f);
        fwrite(q, 1, 4, f);
        col += 4;
        if (col >= B64_PER_LINE || i + 3 >= n)
            fputc('\n', f), col = 0;
    }
}

/* Append the bytes of one base64 text to out (at most cap); returns the new length or -1. */
static long b64_decode(const char *s, unsigned char *out, long len, long cap)
{
    unsigned v = 0;
    int bits = 0;
    for (; *s && *s != '='; s++) {
        const char *c = strchr(B64, *s);
        if (!c || !*s)
            return -1;
        v = (v << 6 | (unsigned)(c - B64)) & 0xffffff;
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            if (len >= cap)
                return -1;
            out[len++] = (unsigned char)(v >> bits);
        }
    }
    return len;
}

/* ---- save ------------------------------------------------------------------------------- */

static int write_signature(FILE *f, const GoldenSignature *s)
{
    uLong raw = (uLong)s->cols * (uLong)s->rows * GOLDEN_CHANNELS;
    uLongf zn = compressBound(raw);
    unsigned char *z = malloc(zn);
    if (!z || compress2(z, &zn, s->data, raw, 9) != Z_OK) {
        free(z);
        return -ENOMEM;
    }
    fprintf(f, "sig %d %d %d %d\n", s->cell, s->cols, s->rows, GOLDEN_CHANNELS);
    b64_encode(f, z, zn);
    free(z);
    return 0;
}

static int write_baseline(FILE *f, const GoldenBaseline *b)
{
    fprintf(f, "%s\n", FILE_MAGIC);
    fputs("# src/output/golden.h\n", f);
    fprintf(f, "scene %s\n", b->scene);
    fprintf(f, "size %d %d\n", b->width, b->height);
    golden_record_write(f, &b->rec);
    for (int i = 0; i < b->n_exact; i++)
        fprintf(f, "exact %s %s %s\n", b->exact[i].fp_hash, b->exact[i].digest,
                b->exact[i].summary ? b->exact[i].summary : "");
    if (write_signature(f, &b->sig) < 0)
        return -ENOMEM;
    fputs("end\n", f);
    return 0;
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
    if (write_baseline(f.fp, b) < 0) {
        outfile_discard(&f);
        snprintf(err, errsz, "%s: out of memory", path);
        return -ENOMEM;
    }
    return outfile_commit(&f, err, errsz);
}

/* ---- load ------------------------------------------------------------------------------- */

/* Line reader over a baseline file: skips blank lines and comments. */
typedef struct Reader {
    FILE *f;
    const char *path;
    int line;  /* number of the line in buf (1-based) */
    char *buf; /* current line without its end of line */
    size_t cap;
    char *err;
    size_t errsz;
} Reader;

static int reader_fail(Reader *r, const char *what)
{
    snprintf(r->err, r->errsz, "%s:%d: %s", r->path, r->line, what);
    return -EINVAL;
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
        if (n > 0 && r->buf[0] != '#')
            return 1;
    }
}

/* Read the next line, which must exist. */
static int reader_expect(Reader *r, const char *what)
{
    int rc = reader_next(r);
    if (rc < 0)
        return reader_fail(r, "read error");
    if (rc == 0) {
        if (r->line == 0)
            r->line = 1; /* an empty file: its first line is what is missing */
        return reader_fail(r, what);
    }
    return 0;
}

static int parse_header(Reader *r, GoldenBaseline *b)
{
    char name[256], extra;
    int version;
    if (reader_expect(r, "empty file") < 0)
        return -EINVAL;
    if (sscanf(r->buf, "mechanim-golden %d %c", &version, &extra) == 1 && version != GOLDEN_FORMAT)
        return reader_fail(r, version < GOLDEN_FORMAT
                                  ? "a baseline of an older format (mechanim-golden 1): re-record "
                                    "it with `make golden-update` (or `mechanim check --update`)"
                                  : "a baseline of a newer format than this mechanim reads");
    if (strcmp(r->buf, FILE_MAGIC) != 0)
        return reader_fail(r, "not a mechanim golden baseline (expected '" FILE_MAGIC "')");
    if (reader_expect(r, "missing 'scene NAME'") < 0)
        return -EINVAL;
    if (sscanf(r->buf, "scene %255s %c", name, &extra) != 1)
        return reader_fail(r, "expected 'scene NAME'");
    if (!(b->scene = strdup(name)))
        return reader_fail(r, "out of memory");
    if (reader_expect(r, "missing 'size W H'") < 0)
        return -EINVAL;
    if (sscanf(r->buf, "size %d %d %c", &b->width, &b->height, &extra) != 2 || b->width <= 0 ||
        b->height <= 0 || b->width > 65536 || b->height > 65536)
        return reader_fail(r, "expected 'size W H' with positive W and H");
    golden_record_init(&b->rec, b->width, b->height);
    return 0;
}

/* Whether s is exactly n lower-case hex digits. */
static int is_hex(const char *s, size_t n)
{
    return strlen(s) == n && strspn(s, "0123456789abcdef") == n;
}

/* Parse an "exact HASH DIGEST SUMMARY" line in r->buf and append it. */
static int parse_exact(Reader *r, GoldenBaseline *b)
{
    char hash[32], digest[64];
    int used = 0;
    if (sscanf(r->buf, "exact %31s %63s%n", hash, digest, &used) != 2 || !is_hex(hash, 16) ||
        !is_hex(digest, 32))
        return reader_fail(r, "expected 'exact <16 hex> <32 hex> SUMMARY'");
    if (b->n_exact >= GOLDEN_MAX_RENDERERS)
        return reader_fail(r, "more 'exact' lines than a baseline holds");
    for (int i = 0; i < b->n_exact; i++)
        if (strcmp(b->exact[i].fp_hash, hash) == 0)
            return reader_fail(r, "duplicate renderer hash");
    GoldenExact e = {0};
    memcpy(e.fp_hash, hash, 17);
    memcpy(e.digest, digest, 33);
    const char *summary = r->buf + used;
    e.summary = dup_summary(summary + (*summary == ' '));
    GoldenExact *grown = e.summary ? realloc(b->exact, (size_t)(b->n_exact + 1) * sizeof *grown)
                                   : NULL;
    if (!grown) { /* b->exact is still the old array, which golden_baseline_free releases */
        free(e.summary);
        return reader_fail(r, "out of memory");
    }
    b->exact = grown;
    b->exact[b->n_exact++] = e;
    return 0;
}

/* Parse "sig CELL COLS ROWS CHANNELS" in r->buf and its "z" lines after it. */
static int parse_signature(Reader *r, GoldenBaseline *b)
{
    GoldenSignature *s = &b->sig;
    char extra;
    int cell, cols, rows, channels;
    if (sscanf(r->buf, "sig %d %d %d %d %c", &cell, &cols, &rows, &channels, &extra) != 4)
        return reader_fail(r, "expected 'sig CELL COLS ROWS CHANNELS'");
    if (cell != GOLDEN_CELL || channels != GOLDEN_CHANNELS)
        return reader_fail(r, "unsupported signature cell size or channels");
    if (cols != (b->width + cell - 1) / cell || rows != (b->height + cell - 1) / cell)
        return reader_fail(r, "signature cols/rows do not match the size");
    uLong raw = (uLong)cols * (uLong)rows * GOLDEN_CHANNELS;
    long cap = (long)compressBound(raw), len = 0;
    unsigned char *z = malloc((size_t)cap);
    s->data = malloc(raw);
    if (!z || !s->data) {
        free(z);
        return reader_fail(r, "out of memory");
    }
    int rc;
    while ((rc = reader_expect(r, "missing 'end'")) == 0 && !strncmp(r->buf, "z ", 2))
        if ((len = b64_decode(r->buf + 2, z, len, cap)) < 0) {
            free(z);
            return reader_fail(r, "bad base64 in the signature");
        }
    uLongf out = raw;
    if (rc == 0 && (uncompress(s->data, &out, z, (uLong)len) != Z_OK || out != raw)) {
        free(z);
        return reader_fail(r, "the signature's data do not inflate to its size");
    }
    free(z);
    s->width = b->width, s->height = b->height, s->cell = cell, s->cols = cols, s->rows = rows;
    return rc;
}

/* Everything after the header: the record, exact lines, the signature, "end", nothing after. */
static int parse_body(Reader *r, GoldenBaseline *b)
{
    char msg[200];
    if (reader_expect(r, "missing 'sig' line") < 0)
        return -EINVAL;
    while (golden_record_is_line(r->buf)) {
        int rc = golden_record_parse_line(&b->rec, r->buf, msg, sizeof msg);
        if (rc < 0)
            return rc == -ENOMEM ? reader_fail(r, "out of memory") : reader_fail(r, msg);
        if (reader_expect(r, "missing 'sig' line") < 0)
            return -EINVAL;
    }
    if (golden_record_validate(&b->rec, msg, sizeof msg) < 0)
        return reader_fail(r, msg);
    while (!strncmp(r->buf, "exact ", 6)) {
        if (parse_exact(r, b) < 0 || reader_expect(r, "missing 'sig' line") < 0)
            return -EINVAL;
    }
    if (strncmp(r->buf, "sig ", 4) != 0)
        return reader_fail(r, "expected a record line, 'exact' or 'sig'");
    if (parse_signature(r, b) < 0)
        return -EINVAL;
    if (strcmp(r->buf, "end") != 0)
        return reader_fail(r, "expected 'end'");
    int rc = reader_next(r);
    if (rc != 0)
        return reader_fail(r, rc > 0 ? "text after 'end'" : "read error");
    return 0;
}

int golden_read(FILE *f, const char *name, GoldenBaseline *b, char *err, size_t errsz)
{
    memset(b, 0, sizeof *b);
    Reader r = {.f = f, .path = name, .err = err, .errsz = errsz};
    int rc = parse_header(&r, b);
    if (rc == 0)
        rc = parse_body(&r, b);
    free(r.buf);
    if (rc < 0)
        golden_baseline_free(b);
    return rc;
}

int golden_load(const char *path, GoldenBaseline *b, char *err, size_t errsz)
{
    memset(b, 0, sizeof *b);
    FILE *f = fopen(path, "r");
    if (!f) {
        int e = errno;
        snprintf(err, errsz, "%s: cannot open: %s", path, strerror(e));
        return -e;
    }
    int rc = golden_read(f, path, b, err, errsz);
    fclose(f);
    return rc;
}
