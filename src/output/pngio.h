/* pngio.h - PNG encode/decode with libpng, stb style: an in-memory core plus thin file
 * wrappers. Images are core/image.h RGBA8: rows top-down (row 0 = top of the picture),
 * `stride` bytes apart, straight alpha. Output is deterministic: fixed options, no tIME. */
#ifndef MECHANIM_PNGIO_H
#define MECHANIM_PNGIO_H

#include <stddef.h>

#include "core/image.h"

/* One text chunk: key 1..79 printable Latin-1 characters (e.g. "Software", "Title",
 * "mechanim:scene", "mechanim:params"); value any NUL-terminated string. An ASCII value is
 * written as tEXt, one with bytes >= 0x80 as uncompressed iTXt (UTF-8). Strings borrowed. */
typedef struct PngText {
    const char *key, *value;
} PngText;

/* Default zlib level (1..9) used when PngWriteOptions.level is 0. Measured on 1600x1200
 * line art, filter NONE (tests/bench/bench_output.c, 2 cores, 4 runs): levels 1-3 (zlib's
 * fast matcher) all take 11-17 ms and give 103/97/94 kB; level 4 takes 1.7x as long for
 * 77 kB, level 9 6x for 58 kB. Level 3 is the smallest output of the fast group. */
#define PNGIO_DEFAULT_LEVEL 3

/* Encoder options; zero (or a NULL pointer) means all defaults. */
typedef struct PngWriteOptions {
    int filter;          /* 0 = NONE (default: fastest, good for line art), 1 = libpng's
                            adaptive choice among all five filters per row */
    int level;           /* zlib level 1..9, 0 = PNGIO_DEFAULT_LEVEL */
    const PngText *text; /* n_text text chunks, written before the image data; borrowed */
    int n_text;
} PngWriteOptions;

/* Encode img to a PNG in memory. A fully opaque image is stored as RGB (8 bit), any other
 * as RGBA; an sRGB chunk is written. On success *out is a malloc'd buffer of *len bytes that
 * the caller frees with free(). Returns 0, -EINVAL (bad image, options or text key),
 * -ENOMEM, or -EIO (libpng error); on failure *out is NULL. */
int pngio_write_mem(const Image *img, const PngWriteOptions *opt, unsigned char **out, size_t *len);

/* Encode img and write it to `path` through a temp file in the same directory that is
 * renamed into place (no partial file is ever visible, none is left on failure).
 * Returns 0 or a negative code with a one-line message naming the path in err. */
int pngio_write_file(const char *path, const Image *img, const PngWriteOptions *opt, char *err,
                     size_t errsz);

/* Decode any PNG held in memory (palette, gray, gray+alpha, RGB, RGBA; 1..16 bit;
 * interlaced; tRNS) to RGBA8 with stride 4*width. No gamma correction is applied. On success
 * *out is image_alloc'd (free with image_free). If `text` is not NULL, *text receives the
 * tEXt/zTXt/iTXt chunks (one malloc'd block; free with pngio_text_free) and *n_text their
 * count; n_text may be NULL only when text is. Returns 0 or a negative code with a message. */
int pngio_read_mem(const unsigned char *data, size_t len, Image *out, PngText **text, int *n_text,
                   char *err, size_t errsz);

/* Read and decode the PNG file at `path` as pngio_read_mem does; messages name the path. */
int pngio_read_file(const char *path, Image *out, PngText **text, int *n_text, char *err,
                    size_t errsz);

/* Free a text array returned by pngio_read_* and set *text to NULL. Safe on NULL. */
void pngio_text_free(PngText **text);

#endif
