/* font.h - FreeType faces, glyph metrics and glyph coverage bitmaps. No GL here.
 * The visual stage lays labels out with font_layout (text/font_layout.h, the markup typesetter)
 * when it adds them to the draw list, which then carries the placed glyphs; the renderer only
 * rasterises those (font_glyph_at). */
#ifndef MECHANIM_FONT_H
#define MECHANIM_FONT_H

#include <stddef.h>
#include <stdint.h>

typedef struct Font Font; /* opaque: a FreeType library plus the faces below */

/* Face indices are bit sets: FONT_FACE_BOLD | FONT_FACE_ITALIC | FONT_FACE_SERIF.
 *   0 DejaVuSans.ttf          1 DejaVuSans-Bold.ttf       (fonts-dejavu-core)
 *   2 DejaVuSans-Oblique.ttf  3 DejaVuSans-BoldOblique.ttf (fonts-dejavu-extra)
 *   4 lmroman10-regular.otf   5 lmroman10-bold.otf
 *   6 lmroman10-italic.otf    7 lmroman10-bolditalic.otf  (fonts-lmodern, optional) */
enum { FONT_FACE_BOLD = 1, FONT_FACE_ITALIC = 2, FONT_FACE_SERIF = 4, FONT_NFACES = 8 };

/* Sub-pixel phases per pixel along the reading direction: a glyph whose pen sits at x is
 * rasterised with its outline moved right by frac(x) rounded to 1/FONT_SUBPX px. */
#define FONT_SUBPX 4

/* Open the four DejaVu Sans faces from `dir` (NULL: $MECHANIM_FONT_DIR, else
 * /usr/share/fonts/truetype/dejavu) and, where installed, the four Latin Modern Roman faces from
 * $MECHANIM_SERIF_FONT_DIR, else /usr/share/texmf/fonts/opentype/public/lm. Returns 0, or a
 * negative code with a one-line message in err (a missing sans face is an error, a missing serif
 * face is not). Close with font_close. */
int font_open(Font **out, const char *dir, char *err, size_t errsz);

/* Free everything and set *f to NULL. Safe on NULL. */
void font_close(Font **f);

/* Identifies what decides the glyph pixels: FreeType version, load flags, and a digest of every
 * font file (or "absent"), e.g. "freetype 2.12.1 light-autohint subpx4; DejaVuSans.ttf 9f...;
 * ...". Borrowed, valid until font_close. */
const char *font_fingerprint(const Font *f);

/* 1 when face index `face` is open. */
int font_has_face(const Font *f, int face);

/* The glyph index of code point cp in `face`: 0, or -ENOENT when the face lacks it. */
int font_char_index(const Font *f, int face, uint32_t cp, unsigned *glyph);

/* A glyph's advance and ink box at a pixel size, phase 0 (what the renderer draws). */
typedef struct FontGlyphMetrics {
    float advance; /* unhinted advance, px */
    int ink;       /* 0 for a blank glyph (then the box is empty) */
    float x0, x1;  /* ink left and right of the pen, px */
    float top;     /* ink top above the baseline, px (y up) */
    float bottom;  /* ink bottom above the baseline, px (negative below it) */
} FontGlyphMetrics;

/* Fill m for glyph `glyph` of `face` at `pixel_size`. Returns 0 or a negative code. */
int font_glyph_metrics(Font *f, int face, unsigned glyph, int pixel_size, FontGlyphMetrics *m);

/* Kerning between two glyphs of one face (px, usually <= 0), 0 where there is none. */
float font_kerning(Font *f, int face, unsigned left, unsigned right, int pixel_size);

/* Design metrics of a face at em size size_px. */
typedef struct FontFaceMetrics {
    float ascender, descender; /* the line box above and below the baseline, px (>= 0) */
    float rule;                /* rule thickness (the underline's), px */
    float slant;               /* horizontal lean per px of height (tan of the italic angle) */
} FontFaceMetrics;

/* Fill m. Returns 0 or -EINVAL (no such face). */
int font_face_metrics(const Font *f, int face, float size_px, FontFaceMetrics *m);

/* An 8-bit coverage bitmap of one glyph. `buffer` is borrowed from the font's cache and stays
 * valid until font_close. Rows are top-down, `pitch` bytes apart. The bitmap's top-left
 * pixel sits at (pen.x + left, pen.y - top) for a glyph whose pen position is pen. */
typedef struct GlyphBitmap {
    int width, rows, pitch;
    int left, top;
    const unsigned char *buffer;
} GlyphBitmap;

/* Rasterise (or fetch from the cache) glyph `glyph` of `face` at `pixel_size`, its outline moved
 * right by sub / FONT_SUBPX px (0 <= sub < FONT_SUBPX); `left` is then relative to the whole pixel
 * left of the pen. */
int font_glyph_at(Font *f, int face, unsigned glyph, int pixel_size, int sub, GlyphBitmap *out);

/* font_glyph_at with phase 0. */
int font_glyph(Font *f, int face, unsigned glyph, int pixel_size, GlyphBitmap *out);

#endif
