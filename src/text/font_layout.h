/* font_layout.h - the label markup typesetter: markup -> placed glyphs and rules.
 * Markup is UTF-8 text read as math by default, with TeX's conventions (the README's Scene files
 * section has the table):
 *   letters: a single letter (v_t; also letters right after a digit, 2gt, and two-letter runs in
 *     scripts, e^{-ct}) and lowercase Greek are italic; words of 2+ letters, digits, units (a run
 *     after "<number> ", a [m/s] group without spaces, a (rad/s) group of unit symbols), function
 *     names and Greek capitals are upright; \mathrm{..} / \text{..} force upright, \mathit{..}
 *     italic;
 *   x_0, x^2, x_{max}, x_0^2: scripts at max(70 %, FONT_MIN_SCRIPT_PX) of their parent, 2 levels;
 *     Unicode super- and subscripts (m/s², 10⁻¹¹, x₁) are set as these scripts;
 *   x' x'' X_1'': primes U+2032/U+2033 after a letter, group or script (else ' is U+2019);
 *   \dot \ddot \vec \hat{..}: accents; \sqrt{..}: radical and vinculum; \frac{a}{b}: stacked;
 *   symbols \alpha..\omega \Gamma..\Omega \approx \le(q) \ge(q) \times \cdot \propto \infty
 *     \partial \nabla \to \rightarrow \ne(q) \pm \mp \deg \prime \hbar \ell \sim \ldots;
 *   '-': a minus U+2212 as a sign, between spaces, opening a script or between operands (a-b,
 *     x-1); a hyphen between letters where a word touches it (first-order);
 *   \, thin space; \\ \{ \} \_ \^ \<space> literal characters. */
#ifndef MECHANIM_FONT_LAYOUT_H
#define MECHANIM_FONT_LAYOUT_H

#include <stddef.h>
#include <stdint.h>

#include "text/font.h"

/* Smallest script em size, px: scripts are max(70 % of their parent, this), never larger than
 * the label's own size (so a 7 px label keeps 7 px scripts). */
#define FONT_MIN_SCRIPT_PX 9

/* One glyph of a laid-out label. */
typedef struct GlyphPlacement {
    uint32_t cp;    /* the Unicode code point it sets (escapes, minus and primes resolved) */
    int face;       /* face index, FONT_FACE_* bits (see text/font.h) */
    unsigned glyph; /* FreeType glyph index in that face */
    int pixel_size; /* the integer em size the glyph is rasterised at */
    float x, y;     /* pen position (baseline origin) relative to the label origin, in px, y down;
                       x is fractional (sub-pixel), y whole pixels */
} GlyphPlacement;

/* A filled rectangle of a label (fraction rule, vinculum, vector bar), same frame as glyphs. */
typedef struct RulePlacement {
    float x, y; /* top-left corner, px, y down */
    float w, h; /* size, px */
} RulePlacement;

/* A laid-out label. The label origin is the left end of the main baseline. */
typedef struct TextLayout {
    GlyphPlacement *glyphs; /* owned; free with font_layout_free */
    int n;
    RulePlacement *rules; /* owned */
    int n_rules;
    float width;        /* advance width in px (fractional) */
    float ascent;       /* px above the baseline reached by the ink of the label (>= 0) */
    float descent;      /* px below the baseline (>= 0) */
    float line_ascent;  /* max(the face's ascender, ascent): what vertical anchors use */
    float line_descent; /* max(the face's descender, descent) */
} TextLayout;

/* Lay out `markup` at em size `size_px` (rounded to whole pixels) in `style`: 0, or
 * FONT_FACE_BOLD and/or FONT_FACE_SERIF (italics are chosen by the markup). Returns 0 or a
 * negative code: -EINVAL for bad UTF-8, an unknown escape or unbalanced braces, -ENOENT for a
 * character no face has (or serif asked for and not installed). Free with font_layout_free. */
int font_layout(Font *f, const char *markup, float size_px, int style, TextLayout *out);

/* Free a layout's arrays and zero it. Safe on a zeroed layout. */
void font_layout_free(TextLayout *l);

#endif
