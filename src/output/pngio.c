/* pngio.c - libpng behind a memory buffer. libpng reports errors by longjmp; every object
 * that changes after setjmp lives in a heap context whose pointer is fixed before setjmp, so
 * nothing the error path needs is an indeterminate automatic variable. */
#include "output/pngio.h"

#include <errno.h>
#include <png.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "output/outfile.h"

/* Largest accepted side in pixels: keeps width * height * 4 far from overflow. */
#define PNGIO_MAX_SIDE 32768

/* State shared with the libpng callbacks. */
typedef struct PngCtx {
    unsigned char *buf; /* encoder output (grown) or decoder input (borrowed) */
    size_t len, cap, pos;
    Image img;     /* decoder output */
    char msg[160]; /* libpng's error message */
} PngCtx;

/* libpng error callback: keep the message, unwind to the setjmp. */
static void on_error(png_structp png, png_const_charp msg)
{
    PngCtx *ctx = png_get_error_ptr(png);
    snprintf(ctx->msg, sizeof ctx->msg, "%s", msg);
    png_longjmp(png, 1);
}

/* libpng warning callback: library code never prints. */
static void on_warning(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg;
}

/* Write callback: append to the growing buffer (doubling). */
static void on_write(png_structp png, png_bytep data, size_t n)
{
    PngCtx *ctx = png_get_io_ptr(png);
    if (ctx->len + n > ctx->cap) {
        size_t cap = ctx->cap ? ctx->cap : 65536;
        while (cap < ctx->len + n)
            cap *= 2;
        unsigned char *p = realloc(ctx->buf, cap);
        if (!p)
            png_error(png, "out of memory");
        ctx->buf = p;
        ctx->cap = cap;
    }
    memcpy(ctx->buf + ctx->len, data, n);
    ctx->len += n;
}

static void on_flush(png_structp png)
{
    (void)png;
}

/* 1 when every pixel has alpha 255. */
static int image_is_opaque(const Image *img)
{
    for (int y = 0; y < img->height; y++) {
        const uint8_t *row = image_row(img, y);
        for (int x = 0; x < img->width; x++)
            if (row[4 * x + 3] != 255)
                return 0;
    }
    return 1;
}

/* 1 when a tEXt key is valid: 1..79 printable Latin-1 characters, no leading/trailing or
 * double spaces (PNG spec 11.3.4.3). */
static int key_is_valid(const char *key)
{
    size_t n = key ? strlen(key) : 0;
    if (n < 1 || n > 79 || key[0] == ' ' || key[n - 1] == ' ')
        return 0;
    for (size_t i = 0; i < n; i++) {
        unsigned char c = (unsigned char)key[i];
        if (c < 32 || (c > 126 && c < 161) || (c == ' ' && key[i + 1] == ' '))
            return 0;
    }
    return 1;
}

/* Fill libpng text records (tEXt for ASCII values, iTXt for UTF-8); -EINVAL on a bad key. */
static int fill_text(png_text *t, const PngText *src, int n)
{
    for (int i = 0; i < n; i++) {
        if (!key_is_valid(src[i].key) || !src[i].value)
            return -EINVAL;
        int ascii = 1;
        for (const unsigned char *p = (const unsigned char *)src[i].value; *p; p++)
            ascii &= *p < 0x80;
        memset(&t[i], 0, sizeof t[i]);
        t[i].compression = ascii ? PNG_TEXT_COMPRESSION_NONE : PNG_ITXT_COMPRESSION_NONE;
        t[i].key = (char *)src[i].key;
        t[i].text = (char *)src[i].value;
        t[i].text_length = strlen(src[i].value);
    }
    return 0;
}

/* The libpng calls of one encode; may longjmp out through on_error. */
static void encode_body(png_structp png, png_infop info, const Image *img,
                        const PngWriteOptions *opt, png_text *text, int opaque)
{
    int level = opt->level ? opt->level : PNGIO_DEFAULT_LEVEL;
    png_set_write_fn(png, png_get_error_ptr(png), on_write, on_flush);
    png_set_compression_level(png, level);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, opt->filter ? PNG_ALL_FILTERS : PNG_FILTER_NONE);
    png_set_IHDR(png, info, (png_uint_32)img->width, (png_uint_32)img->height, 8,
                 opaque ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
    png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
    if (opt->n_text > 0)
        png_set_text(png, info, text, opt->n_text);
    png_write_info(png, info);
    /* RGB output from RGBA rows: the 4th byte of each pixel is a filler to drop */
    if (opaque)
        png_set_filler(png, 0, PNG_FILLER_AFTER);
    for (int y = 0; y < img->height; y++)
        png_write_row(png, image_row(img, y));
    png_write_end(png, info);
}

/* Encode into ctx->buf; on failure a message is left in ctx->msg. */
static int encode(PngCtx *ctx, const Image *img, const PngWriteOptions *opt)
{
    /* locals read after a longjmp are volatile (C11 7.13.2.1) */
    png_text *volatile text = NULL;
    if (opt->n_text > 0) {
        text = calloc((size_t)opt->n_text, sizeof *text);
        if (!text)
            return -ENOMEM;
        if (fill_text(text, opt->text, opt->n_text) < 0) {
            free(text);
            snprintf(ctx->msg, sizeof ctx->msg, "invalid PNG text key");
            return -EINVAL;
        }
    }
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, ctx, on_error, on_warning);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    volatile int rc = -ENOMEM;
    if (info) {
        volatile int opaque = image_is_opaque(img);
        rc = -EIO;
        if (setjmp(png_jmpbuf(png)) == 0) {
            encode_body(png, info, img, opt, text, opaque);
            rc = 0;
        }
    }
    png_destroy_write_struct(&png, &info);
    free(text);
    return rc;
}

/* Encode with a message buffer: the common core of write_mem and write_file. */
static int write_mem_msg(const Image *img, const PngWriteOptions *opt, unsigned char **out,
                         size_t *len, char *msg, size_t msgsz)
{
    static const PngWriteOptions defaults = {0};
    *out = NULL;
    *len = 0;
    if (!opt)
        opt = &defaults;
    if (!img || !img->rgba || img->width <= 0 || img->height <= 0 || img->width > PNGIO_MAX_SIDE ||
        img->height > PNGIO_MAX_SIDE || img->stride < 4 * img->width || opt->level < 0 ||
        opt->level > 9 || opt->n_text < 0 || (opt->n_text > 0 && !opt->text)) {
        snprintf(msg, msgsz, "invalid image or PNG options");
        return -EINVAL;
    }
    PngCtx *ctx = calloc(1, sizeof *ctx);
    if (!ctx)
        return -ENOMEM;
    int rc = encode(ctx, img, opt);
    if (rc == 0) {
        *out = ctx->buf;
        *len = ctx->len;
    } else {
        free(ctx->buf);
        snprintf(msg, msgsz, "%s", ctx->msg[0] ? ctx->msg : strerror(-rc));
    }
    free(ctx);
    return rc;
}

int pngio_write_mem(const Image *img, const PngWriteOptions *opt, unsigned char **out, size_t *len)
{
    char msg[160];
    return write_mem_msg(img, opt, out, len, msg, sizeof msg);
}

int pngio_write_file(const char *path, const Image *img, const PngWriteOptions *opt, char *err,
                     size_t errsz)
{
    unsigned char *buf;
    size_t len;
    char msg[160];
    int rc = write_mem_msg(img, opt, &buf, &len, msg, sizeof msg);
    if (rc < 0) {
        if (err && errsz)
            snprintf(err, errsz, "cannot encode PNG '%s': %s", path, msg);
        return rc;
    }
    rc = outfile_write_mem(path, buf, len, err, errsz);
    free(buf);
    return rc;
}

/* ---- decoding ---- */

/* Read callback: copy from the borrowed input buffer. */
static void on_read(png_structp png, png_bytep data, size_t n)
{
    PngCtx *ctx = png_get_io_ptr(png);
    if (n > ctx->len - ctx->pos)
        png_error(png, "truncated PNG data");
    memcpy(data, ctx->buf + ctx->pos, n);
    ctx->pos += n;
}

/* Ask libpng for RGBA8 whatever the stored format; returns the number of interlace passes. */
static int set_rgba8_transforms(png_structp png, png_infop info)
{
    int color = png_get_color_type(png, info);
    if (png_get_bit_depth(png, info) == 16)
        png_set_scale_16(png);
    /* palette -> RGB, gray < 8 bit -> 8 bit, tRNS -> alpha channel */
    png_set_expand(png);
    if (color == PNG_COLOR_TYPE_GRAY || color == PNG_COLOR_TYPE_GRAY_ALPHA)
        png_set_gray_to_rgb(png);
    png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
    int passes = png_set_interlace_handling(png);
    png_read_update_info(png, info);
    return passes;
}

/* The libpng calls of one decode; may longjmp out through on_error. */
static void decode_body(png_structp png, png_infop info, PngCtx *ctx)
{
    png_set_read_fn(png, ctx, on_read);
    png_set_user_limits(png, PNGIO_MAX_SIDE, PNGIO_MAX_SIDE);
    png_read_info(png, info);
    int passes = set_rgba8_transforms(png, info);
    int w = (int)png_get_image_width(png, info), h = (int)png_get_image_height(png, info);
    if (png_get_rowbytes(png, info) != (size_t)w * 4)
        png_error(png, "unexpected row size after RGBA8 conversion");
    if (image_alloc(&ctx->img, w, h) < 0)
        png_error(png, "out of memory");
    for (int pass = 0; pass < passes; pass++)
        for (int y = 0; y < h; y++)
            png_read_row(png, image_row(&ctx->img, y), NULL);
    png_read_end(png, info);
}

/* Copy libpng's text records into one malloc'd block: the array, then the strings. */
static int copy_text(png_structp png, png_infop info, PngText **text, int *n_text)
{
    png_textp t = NULL;
    int n = 0;
    png_get_text(png, info, &t, &n);
    size_t size = (size_t)n * sizeof(PngText) + 1;
    for (int i = 0; i < n; i++)
        size += strlen(t[i].key) + 1 + (t[i].text ? strlen(t[i].text) : 0) + 1;
    PngText *out = malloc(size);
    if (!out)
        return -ENOMEM;
    char *p = (char *)(out + n);
    for (int i = 0; i < n; i++) {
        size_t kl = strlen(t[i].key) + 1, vl = (t[i].text ? strlen(t[i].text) : 0) + 1;
        memcpy(p, t[i].key, kl);
        out[i].key = p;
        p += kl;
        memcpy(p, t[i].text ? t[i].text : "", vl);
        out[i].value = p;
        p += vl;
    }
    *text = out;
    *n_text = n;
    return 0;
}

/* Decode ctx->buf into ctx->img (and the text); on failure a message is left in ctx->msg. */
static int decode(PngCtx *ctx, PngText **text, int *n_text)
{
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, ctx, on_error, on_warning);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    volatile int rc = -ENOMEM;
    if (info) {
        rc = -EIO;
        if (setjmp(png_jmpbuf(png)) == 0) {
            decode_body(png, info, ctx);
            rc = text ? copy_text(png, info, text, n_text) : 0;
        }
    }
    png_destroy_read_struct(&png, &info, NULL);
    if (rc < 0)
        image_free(&ctx->img);
    return rc;
}

int pngio_read_mem(const unsigned char *data, size_t len, Image *out, PngText **text, int *n_text,
                   char *err, size_t errsz)
{
    memset(out, 0, sizeof *out);
    if (text) {
        *text = NULL;
        *n_text = 0;
    }
    if (len < 8 || png_sig_cmp(data, 0, 8) != 0) {
        if (err && errsz)
            snprintf(err, errsz, "not a PNG file");
        return -EINVAL;
    }
    PngCtx *ctx = calloc(1, sizeof *ctx);
    if (!ctx)
        return -ENOMEM;
    ctx->buf = (unsigned char *)data; /* only read */
    ctx->len = len;
    int rc = decode(ctx, text, n_text);
    if (rc == 0)
        *out = ctx->img;
    else if (err && errsz)
        snprintf(err, errsz, "%s", ctx->msg[0] ? ctx->msg : strerror(-rc));
    free(ctx);
    return rc;
}

/* Read a whole file into a malloc'd buffer. Returns 0 or -errno. */
static int slurp(const char *path, unsigned char **data, size_t *len)
{
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return -errno;
    unsigned char *buf = NULL;
    size_t n = 0, cap = 0;
    int rc = 0;
    for (;;) {
        if (n == cap) {
            cap = cap ? cap * 2 : 65536;
            unsigned char *p = realloc(buf, cap);
            if (!p) {
                rc = -ENOMEM;
                break;
            }
            buf = p;
        }
        size_t got = fread(buf + n, 1, cap - n, fp);
        n += got;
        if (got == 0) {
            rc = ferror(fp) ? -EIO : 0;
            break;
        }
    }
    fclose(fp);
    if (rc < 0) {
        free(buf);
        return rc;
    }
    *data = buf;
    *len = n;
    return 0;
}

int pngio_read_file(const char *path, Image *out, PngText **text, int *n_text, char *err,
                    size_t errsz)
{
    unsigned char *data = NULL;
    size_t len = 0;
    char msg[200];
    memset(out, 0, sizeof *out);
    if (text) {
        *text = NULL;
        *n_text = 0;
    }
    int rc = slurp(path, &data, &len);
    if (rc == 0) {
        rc = pngio_read_mem(data, len, out, text, n_text, msg, sizeof msg);
        free(data);
    } else {
        snprintf(msg, sizeof msg, "%s", strerror(-rc));
    }
    if (rc < 0 && err && errsz)
        snprintf(err, errsz, "cannot read '%s': %s", path, msg);
    return rc;
}

void pngio_text_free(PngText **text)
{
    if (!text)
        return;
    free(*text);
    *text = NULL;
}
