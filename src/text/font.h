/* font.h - text with FreeType: label markup to placed glyphs, and glyph coverage bitmaps.
 * The visual stage lays labels out (font_layout) when it adds them to the draw list, which then
 * carries the placed glyphs; the renderer only rasterises those (font_glyph). No GL here.
 *
 * Label markup: UTF-8 text plus TeX-like escapes:
 *   \alpha \beta \gamma \delta \epsilon \theta \lambda \mu \nu \pi \rho \sigma \tau \phi \omega
 *   (and the other lower-case Greek letters), \Delta \Theta \Lambda \Sigma \Phi \Omega (upper),
 *   \cdot \times \deg \pm \approx \infty \partial \sqrt, and \\ for a backslash;
 *   x_0 and x^2 (one character) or x_{max} and v^{-1} (braced group): sub- and superscripts
 *   at 70 % size; a '-' that starts a number or stands between spaces is set as U+2212 MINUS. */
#ifndef MECHANIM_FONT_H
#define MECHANIM_FONT_H

#include <stddef.h>
#include <stdint.h>

typedef struct Font Font; /* opaque: a FreeType library plus the regular and bold faces */

/* Open DejaVu Sans (DejaVuSans.ttf) and DejaVu Sans Bold (DejaVuSans-Bold.ttf) from `dir`
 * (NULL: $MECHANIM_FONT_DIR, else /usr/share/fonts/truetype/dejavu). Returns 0, or a negative
 * code with a one-line message in err. Close with font_close. */
int font_open(Font **out, const char *dir, char *err, size_t errsz);

/* Free everything and set *f to NULL. Safe on NULL. */
void font_close(Font **f);

/* Identifies what decides the glyph pixels: FreeType version, load flags, and a digest of each
 * font file, e.g. "freetype 2.12.1 light; DejaVuSans.ttf 9f...; DejaVuSans-Bold.ttf 3a...".
 * Borrowed, valid until font_close. */
const char *font_fingerprint(const Font *f);

/* One glyph of a laid-out label. */
typedef struct GlyphPlacement {
    uint32_t cp;    /* the Unicode code point it sets (escapes and the minus rule resolved) */
    int face;       /* 0 regular, 1 bold */
    unsigned glyph; /* FreeType glyph index in that face */
    int pixel_size; /* the integer em size the glyph is rasterised at */
    float x, y;     /* pen position (baseline origin) relative to the label origin, in px,
                       y down; sub/superscripts are shifted in y */
} GlyphPlacement;

/* A laid-out label. The label origin is the left end of the main baseline. */
typedef struct TextLayout {
    GlyphPlacement *glyphs; /* owned; free with font_layout_free */
    int n;
    float width;   /* advance width in px */
    float ascent;  /* px above the baseline reached by the ink box of the label (>= 0) */
    float descent; /* px below the baseline (>= 0) */
} TextLayout;

/* Lay out `markup` at em size `size_px` (rounded to whole pixels; scripts at 70 %) in face
 * 0 or 1. Returns 0 or a negative code (bad UTF-8 or unknown escape: -EINVAL). */
int font_layout(Font *f, const char *markup, float size_px, int face, TextLayout *out);

/* Free a layout's glyphs and zero it. */
void font_layout_free(TextLayout *l);

/* An 8-bit coverage bitmap of one glyph. `buffer` is borrowed from the font's cache and stays
 * valid until font_close. Rows are top-down, `pitch` bytes apart. The bitmap's top-left
 * pixel sits at (pen.x + left, pen.y - top) for a glyph whose pen position is pen. */
typedef struct GlyphBitmap {
    int width, rows, pitch;
    int left, top;
    const unsigned char *buffer;
} GlyphBitmap;

/* Rasterise (or fetch from the cache) glyph `glyph` of `face` at `pixel_size`. */
int font_glyph(Font *f, int face, unsigned glyph, int pixel_size, GlyphBitmap *out);

#endif
