/* test_font.c - text layout and glyph cache of src/text/font.c: markup, scripts, the minus rule,
 * kerning, faces, errors and determinism. Glyph indices are checked against FreeType directly. */
#include "check.h"
#include "text/font_layout.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <ft2build.h> /* FreeType, as an independent oracle for glyph indices */
#include FT_FREETYPE_H

static FT_Library oracle_lib;
static FT_Face oracle_face;

/* Glyph index of code point cp in DejaVu Sans, looked up by FreeType itself. */
static unsigned oracle_glyph(unsigned long cp)
{
    return FT_Get_Char_Index(oracle_face, cp);
}

/* Lay out at 16 px in the regular face; aborts the check run on failure. */
static TextLayout lay(Font *f, const char *m)
{
    TextLayout l;
    int rc = font_layout(f, m, 16.0f, 0, &l);
    if (rc != 0)
        printf("      layout of \"%s\" failed: %d\n", m, rc);
    return l;
}

static float width_of(Font *f, const char *m, float px, int face)
{
    TextLayout l;
    float w = font_layout(f, m, px, face, &l) == 0 ? l.width : -1.0f;
    font_layout_free(&l);
    return w;
}

static void test_open(Font **f)
{
    char err[256] = "";
    Font *bad = (Font *)&err; /* any non-NULL value, must come back NULL */
    CHECK("open: missing dir fails", font_open(&bad, "/nonexistent/fonts", err, sizeof err) < 0);
    CHECK("open: missing dir NULLs the handle", bad == NULL);
    CHECK("open: missing dir writes a message", strstr(err, "DejaVuSans.ttf") != NULL);
    setenv("MECHANIM_FONT_DIR", "/nonexistent/env", 1);
    CHECK("open: $MECHANIM_FONT_DIR is used",
          font_open(&bad, NULL, err, sizeof err) < 0 && strstr(err, "/nonexistent/env") != NULL);
    unsetenv("MECHANIM_FONT_DIR");
    CHECK("open: default dir", font_open(f, NULL, err, sizeof err) == 0 && *f);
    const char *fp = font_fingerprint(*f);
    CHECK("fingerprint: names FreeType, flags and both files",
          strncmp(fp, "freetype 2.", 11) == 0 && strstr(fp, "light") &&
              strstr(fp, "DejaVuSans.ttf ") && strstr(fp, "DejaVuSans-Bold.ttf "));
    printf("      %s\n", fp);
}

static void test_widths(Font *f)
{
    float a = width_of(f, "a", 16, 0), ab = width_of(f, "ab", 16, 0);
    float abc = width_of(f, "abc", 16, 0);
    CHECK("width: grows with text", 0 < a && a < ab && ab < abc);
    CHECK("width: grows with size", width_of(f, "abc", 24, 0) > abc);
    CHECK("width: empty label is 0", width_of(f, "", 16, 0) == 0.0f);
    CHECK("width: bold is wider",
          width_of(f, "Hello world", 16, 1) > width_of(f, "Hello world", 16, 0));
    /* DejaVu Sans has a kern table with an A-V pair: the pair is narrower than its parts */
    CHECK("kerning: AV < A + V",
          width_of(f, "AV", 20, 0) < width_of(f, "A", 20, 0) + width_of(f, "V", 20, 0) - 0.5f);
    CHECK("kerning: none across a space",
          width_of(f, "A V", 20, 0) > width_of(f, "A", 20, 0) + width_of(f, "V", 20, 0));
}

static void test_escapes(Font *f)
{
    TextLayout l = lay(f, "\\theta"), u = lay(f, "\xce\xb8");
    CHECK("\\theta: one glyph", l.n == 1);
    CHECK("\\theta: the glyph of U+03B8",
          l.n == 1 && l.glyphs[0].cp == 0x3B8 && l.glyphs[0].face == FONT_FACE_ITALIC);
    CHECK("\\theta: same as literal UTF-8",
          u.n == 1 && l.n == 1 && u.glyphs[0].glyph == l.glyphs[0].glyph);
    font_layout_free(&l);
    font_layout_free(&u);
    l = lay(f, "\\varphi\\vartheta\\Omega\\cdot\\\\");
    CHECK("escapes: varphi vartheta Omega cdot backslash",
          l.n == 5 && l.glyphs[0].glyph == oracle_glyph(0x3C6) &&
              l.glyphs[1].glyph == oracle_glyph(0x3D1) &&
              l.glyphs[2].glyph == oracle_glyph(0x3A9) &&
              l.glyphs[3].glyph == oracle_glyph(0x22C5) && l.glyphs[4].glyph == oracle_glyph('\\'));
    font_layout_free(&l);
    l = lay(f, "\\{x\\}");
    CHECK("escapes: literal braces", l.n == 3 && l.glyphs[0].glyph == oracle_glyph('{'));
    font_layout_free(&l);
    l = lay(f, "{ab}c");
    CHECK("braces: group without glyphs", l.n == 3);
    font_layout_free(&l);
}

static void test_scripts(Font *f)
{
    TextLayout l = lay(f, "x^2");
    CHECK("x^2: two glyphs", l.n == 2);
    if (l.n == 2) {
        /* 16 px em: script at round(0.7 * 16) = 11 px, raised round(0.4 * 16) = 6 px */
        CHECK("x^2: script is smaller",
              l.glyphs[1].pixel_size == 11 && l.glyphs[0].pixel_size == 16);
        CHECK("x^2: script is raised", l.glyphs[1].y == -6.0f && l.glyphs[0].y == 0.0f);
        CHECK("x^2: script follows the base", l.glyphs[1].x > l.glyphs[0].x);
    }
    TextLayout x = lay(f, "x");
    CHECK("x^2: ascent grows", l.ascent > x.ascent && x.ascent > 0);
    font_layout_free(&l);
    font_layout_free(&x);

    l = lay(f, "v_{max}");
    int ok = l.n == 4;
    for (int i = 1; ok && i < 4; i++)
        ok = l.glyphs[i].y == 3.0f && l.glyphs[i].pixel_size == 11 &&
             l.glyphs[i].x > l.glyphs[i - 1].x;
    /* lowered round(0.2 * 16) = 3 px */
    CHECK("v_{max}: three lowered smaller glyphs", ok && l.glyphs[0].y == 0.0f);
    CHECK("v_{max}: descent from the subscript", l.descent > 0);
    font_layout_free(&l);

    l = lay(f, "x_0^2");
    /* the superscript starts past the italic x's overhang (italic correction: its slant, 0.2,
       times its height, about 9 px, so under 2.5 px) */
    CHECK("x_0^2: scripts stacked, the superscript after the italic correction",
          l.n == 3 && l.glyphs[2].x >= l.glyphs[1].x && l.glyphs[2].x <= l.glyphs[1].x + 2.5f &&
              l.glyphs[1].y > 0 && l.glyphs[2].y < 0);
    font_layout_free(&l);
    CHECK("x_0^2: advance is the wider script",
          width_of(f, "x_0^2", 16, 0) <= width_of(f, "x_0", 16, 0) + 2.5f);
    CHECK("x^{22}_0: wider superscript sets the advance",
          width_of(f, "x^{22}_0", 16, 0) == width_of(f, "x^{22}", 16, 0));

    l = lay(f, "e^{x_0}");
    /* nested: 16 -> 11 -> max(8, 9) px; the inner subscript is 0.2 * 11 = 2 px below */
    CHECK("e^{x_0}: nested script, never below the minimum size",
          l.n == 3 && l.glyphs[2].pixel_size == FONT_MIN_SCRIPT_PX && l.glyphs[2].y == l.glyphs[1].y + 2.0f);
    font_layout_free(&l);
}

/* Does layout of m have glyph[i] equal to code point cp? */
static int glyph_is(Font *f, const char *m, int i, unsigned long cp)
{
    TextLayout l = lay(f, m);
    int ok = i < l.n && l.glyphs[i].glyph == oracle_glyph(cp);
    font_layout_free(&l);
    return ok;
}

static void test_minus(Font *f)
{
    CHECK("minus: \"-1\" starts with U+2212", glyph_is(f, "-1", 0, 0x2212));
    CHECK("minus: \"a-b\" between operands", glyph_is(f, "a-b", 1, 0x2212));
    CHECK("minus: \"first-order\" keeps the hyphen", glyph_is(f, "first-order", 5, '-'));
    CHECK("minus: \"e.g. x-ray\" keeps the hyphen", glyph_is(f, "x-ray", 1, '-'));
    CHECK("minus: \"E - E_0\"", glyph_is(f, "E - E_0", 2, 0x2212));
    CHECK("minus: \"(-2\" and \"x=-.5\"",
          glyph_is(f, "(-2", 1, 0x2212) && glyph_is(f, "x=-.5", 2, 0x2212));
    CHECK("minus: \"10^{-3}\"", glyph_is(f, "10^{-3}", 2, 0x2212));
    CHECK("minus: \"e^{-x}\" opens a script group", glyph_is(f, "e^{-x}", 1, 0x2212));
    CHECK("minus: \"x-1\" between operands", glyph_is(f, "x-1", 1, 0x2212));
    CHECK("minus: \"-x\" is a sign", glyph_is(f, "-x", 0, 0x2212));
    CHECK("minus: \"--\" stays hyphens", glyph_is(f, "a --", 2, '-'));
    CHECK("minus: literal U+2212 accepted", glyph_is(f,
                                                     "\xe2\x88\x92"
                                                     "1",
                                                     0, 0x2212));
}

static void test_errors(Font *f)
{
    const char *bad[] = {"\\foo", "x_",       "x^",   "{ab",         "ab}", "x_1_2",
                         "\xff",  "\xc0\xaf", "a\nb", "e^{x^{y^z}}", "\\"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        TextLayout l;
        int rc = font_layout(f, bad[i], 16, 0, &l);
        char name[64];
        snprintf(name, sizeof name, "error: bad markup #%zu is -EINVAL", i);
        if (!CHECK(name, rc == -EINVAL && l.glyphs == NULL && l.n == 0))
            printf("      markup #%zu gave %d\n", i, rc);
    }
    TextLayout l;
    CHECK("error: glyph in neither face is -ENOENT",
          font_layout(f, "\xe4\xb8\xad", 16, 0, &l) == -ENOENT);
    CHECK("error: bad face", font_layout(f, "a", 16, 2, &l) == -EINVAL);
    CHECK("error: bad size", font_layout(f, "a", 0.0f, 0, &l) == -EINVAL);
    GlyphBitmap b;
    CHECK("error: glyph index out of range", font_glyph(f, 0, 1u << 30, 16, &b) == -EINVAL);
}

static void test_glyphs(Font *f)
{
    GlyphBitmap a, sp, again;
    CHECK("glyph: 'A' ok", font_glyph(f, 0, oracle_glyph('A'), 16, &a) == 0);
    long ink = 0;
    for (int r = 0; r < a.rows; r++)
        for (int c = 0; c < a.width; c++)
            ink += a.buffer[r * a.pitch + c];
    CHECK("glyph: 'A' has ink", a.width > 4 && a.rows > 8 && a.top > 8 && ink > 255 * 10);
    CHECK("glyph: space is empty but valid", font_glyph(f, 0, oracle_glyph(' '), 16, &sp) == 0 &&
                                                 sp.width * sp.rows == 0 && sp.buffer != NULL);
    /* fill the cache past several rehashes; the first buffer must stay put and unchanged */
    unsigned char copy[4096];
    size_t n = (size_t)a.rows * (size_t)a.pitch;
    memcpy(copy, a.buffer, n < sizeof copy ? n : sizeof copy);
    int ok = 1;
    for (int px = 8; px < 14 && ok; px++)
        for (unsigned g = 1; g < 200 && ok; g++)
            ok = font_glyph(f, (int)(g & 1), g, px, &again) == 0;
    CHECK("glyph: 1200 more glyphs cached", ok);
    CHECK("glyph: cached buffer is stable", font_glyph(f, 0, oracle_glyph('A'), 16, &again) == 0 &&
                                                again.buffer == a.buffer &&
                                                memcmp(copy, a.buffer, n) == 0);
}

static void test_determinism(Font *f)
{
    const char *m = "E_{kin} = \\Delta 1/2 m v^2, \\omega_0 = -3.25 s^{-1}, AVATAR";
    TextLayout l1 = lay(f, m), l2 = lay(f, m);
    CHECK("determinism: same layout twice",
          l1.n > 20 && l1.n == l2.n && l1.width == l2.width && l1.ascent == l2.ascent &&
              l1.descent == l2.descent &&
              memcmp(l1.glyphs, l2.glyphs, (size_t)l1.n * sizeof *l1.glyphs) == 0);
    int quarter = 1;
    for (int i = 0; i < l1.n; i++)
        quarter &= l1.glyphs[i].x * FONT_SUBPX == floorf(l1.glyphs[i].x * FONT_SUBPX) &&
                   l1.glyphs[i].y == floorf(l1.glyphs[i].y);
    CHECK("layout: pens on the sub-pixel grid in x, whole pixels in y", quarter);
    font_layout_free(&l1);
    CHECK("layout_free: zeroes", l1.glyphs == NULL && l1.n == 0);
    font_layout_free(&l2);
}

int main(void)
{
    if (FT_Init_FreeType(&oracle_lib) ||
        FT_New_Face(oracle_lib, "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", 0,
                    &oracle_face)) {
        CHECK("oracle: FreeType opens DejaVu Sans", 0);
        return check_exit();
    }
    Font *f = NULL;
    test_open(&f);
    if (f) {
        test_widths(f);
        test_escapes(f);
        test_scripts(f);
        test_minus(f);
        test_errors(f);
        test_glyphs(f);
        test_determinism(f);
    }
    font_close(&f);
    CHECK("close: NULLs the handle", f == NULL);
    font_close(&f); /* safe on NULL */
    FT_Done_Face(oracle_face);
    FT_Done_FreeType(oracle_lib);
    return check_exit();
}
