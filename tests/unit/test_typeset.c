/* test_typeset.c - math typography of font_layout: which face each glyph gets (italic vs
 * upright), primes, accents over the base's ink, \sqrt and \frac rules, the minimum script size,
 * sub-pixel advances at small sizes, tick labels on one baseline, and the field number format. */
#include "check.h"
#include "fonttest.h"
#include "core/exprfmt.h"
#include "text/font_layout.h"
#include "visual/drawlist.h"

#include <math.h>
#include <string.h>

static Font *font;

/* The italic pattern of a label: one character per glyph, 'i' italic, 'u' upright (capitals
 * for the bold face: 'I', 'U'), blanks (spaces) skipped. */
static void pattern(const char *m, char *out, size_t n)
{
    TextLayout l;
    size_t k = 0;
    if (font_layout(font, m, 16, 0, &l) == 0)
        for (int i = 0; i < l.n && k + 1 < n; i++)
            if (l.glyphs[i].cp != ' ')
                out[k++] = (char)(((l.glyphs[i].face & FONT_FACE_ITALIC) ? 'i' : 'u') -
                                  ((l.glyphs[i].face & FONT_FACE_BOLD) ? 'a' - 'A' : 0));
    out[k] = 0;
    font_layout_free(&l);
}

static void test_italics(void)
{
    static const struct {
        const char *markup, *want;
    } table[] = {
        {"x", "i"},
        {"sin x", "uuui"},
        {"\\sin\\theta", "uuui"},
        {"v_t", "ii"},
        {"e^{-2gt/v_t}", "iuuiiuii"},
        {"v_{max}", "iuuu"},
        {"g = 9.8 m/s", "iuuuuuuu"},
        {"\\omega [rad/s]", "iuuuuuuu"},
        {"\\Omega t", "ui"},
        {"\\mathrm{d}x", "ui"},
        {"\\mathit{AB}", "ii"},
        {"e.g. first-order", "uuuuuuuuuuuuuuu"},
        {"\\omega^2 x", "iui"},
        {"2 m_1", "uiu"},
        {"(rad/s)", "uuuuuuu"},
        {"(l/2)", "uiuuu"},
        /* the article of prose is a word, the variable before a function is not */
        {"at a focus", "uuuuuuuu"},
        {"A ball", "uuuuu"},
        {"(a spring)", "uuuuuuuuu"},
        {"a cos x", "iuuui"},
        {"v = a t", "iuii"},
        /* a possessive s is prose; a function name after a digit stays upright */
        {"Earth's", "uuuuuuu"},
        {"3cos x", "uuuui"},
        /* a derivative's differentials are variables, a word before a slash is not */
        {"(dv/dt)", "uiiuiiu"},
        {"dx/ds", "iiuii"},
        {"and/or", "uuuuuu"},
        /* a unit symbol after a unit continues it; the possessive of a number is prose */
        {"\\tau = 2.5 N m", "iuuuuuu"},
        {"I = 3 kg m^2", "iuuuuuu"},
        {"2 m x", "uui"},
        {"disc 1's", "uuuuuuu"},
        {"\\lambda_1 (N m)", "iuuuuu"},
        {"dp_x/dt", "iiiuii"},
        /* after a number only a unit is a unit; two letters that are no word are a product */
        {"f = −8 h² a²", "iuuuiuiu"},
        {"2 k h t", "uiii"},
        {"t = 3.00 T", "iuuuuui"},
        {"(Earth's Ω: 31.8 h)", "uuuuuuuuuuuuuuuu"},
        {"Ω = 7.3×10^{-5} rad/s", "uuuuuuuuuuuuuuu"},
        {"cT/2", "iiuu"},
        {"GM", "ii"},
        {"the CM frame", "uuuuuuuuuu"},
        {"at t = 1 yr", "uuiuuuu"},
        /* a letter given a value is a variable, though h and m are unit symbols: the group of
         * coriolis_drop's title is no unit group (it set h upright) */
        {"(h = 100 m, \\lambda = 45°)", "uiuuuuuuiuuuuu"},
        {"(h \\approx 2 m)", "uiuuuu"},
        {"(m ≤ 3 kg)", "uiuuuuu"},
        {"(h)", "uuu"},
        /* the article before a number is prose too: rolling_incline's "(a 0.25 s trail" */
        {"(a 0.25 s trail)", "uuuuuuuuuuuuu"},
        {"a 2 m rod", "uuuuuu"},
        {"v = a t + 2", "iuiiuu"},
        /* vectors: \mathbf bold upright as in TeX, \boldsymbol bold with the usual italics */
        {"\\mathbf{v}", "U"},
        {"\\boldsymbol{v}", "I"},
        {"−2\\boldsymbol{Ω} × \\boldsymbol{v}", "uuUuI"},
        {"\\boldsymbol{F} = m \\boldsymbol{a}", "IuiI"},
    };
    for (size_t i = 0; i < sizeof table / sizeof table[0]; i++) {
        char got[64], name[128];
        pattern(table[i].markup, got, sizeof got);
        snprintf(name, sizeof name, "italics: \"%s\" is %s", table[i].markup, table[i].want);
        if (!CHECK(name, strcmp(got, table[i].want) == 0))
            printf("      got %s\n", got);
    }
}

/* Code point of glyph i of m, 0 if none. */
static uint32_t cp_at(const char *m, int i)
{
    TextLayout l;
    uint32_t cp = font_layout(font, m, 16, 0, &l) == 0 && i < l.n ? l.glyphs[i].cp : 0;
    font_layout_free(&l);
    return cp;
}

static void test_primes(void)
{
    CHECK("primes: x' is x U+2032", cp_at("x'", 1) == 0x2032);
    CHECK("primes: x'' is one U+2033", cp_at("x''", 1) == 0x2033 && cp_at("x''", 2) == 0);
    CHECK("primes: X_1'' after a script", cp_at("X_1''", 2) == 0x2033);
    CHECK("primes: \\theta'^2", cp_at("\\theta'^2", 1) == 0x2032);
    CHECK("primes: Earth's keeps an apostrophe", cp_at("Earth's", 5) == 0x2019);
    CHECK("primes: notes' (after a word) is an apostrophe", cp_at("notes'", 5) == 0x2019);
}

/* Ink box of glyph g (x0, x1, top, bottom, y down) from the font's metrics. */
static void glyph_ink(const GlyphPlacement *g, float b[4])
{
    FontGlyphMetrics m;
    font_glyph_metrics(font, g->face, g->glyph, g->pixel_size, &m);
    b[0] = g->x + m.x0, b[1] = g->x + m.x1, b[2] = g->y - m.top, b[3] = g->y - m.bottom;
}

static void test_accents(void)
{
    const char *accents[] = {"\\dot{x}", "\\ddot{x}", "\\vec{v}", "\\hat{x}", "\\dot{\\theta}"};
    for (int a = 0; a < 5; a++) {
        TextLayout l;
        int ok = font_layout(font, accents[a], 20, 0, &l) == 0 && l.n == 2;
        float base[4], acc[4];
        if (ok) {
            glyph_ink(&l.glyphs[0], base);
            glyph_ink(&l.glyphs[1], acc);
            float ac = 0.5f * (acc[0] + acc[1]);
            /* the accent's ink centre over the base's ink, its bottom above the base's top */
            ok = ac > base[0] && ac < base[1] && acc[3] <= base[2] && acc[3] >= base[2] - 6;
            /* for an italic base, right of the ink box's centre (the slant at the top) */
            ok &= ac >= 0.5f * (base[0] + base[1]) - 0.25f;
        }
        char name[96];
        snprintf(name, sizeof name, "accent: %s sits over the base's ink", accents[a]);
        CHECK(name, ok);
        font_layout_free(&l);
    }
}

static void test_rules(void)
{
    TextLayout l, x;
    int ok = font_layout(font, "\\sqrt{2gh}", 20, 0, &l) == 0 && l.n_rules == 1 &&
             font_layout(font, "2gh", 20, 0, &x) == 0;
    if (CHECK("sqrt: one radical and one vinculum", ok && l.n == 4 && l.glyphs[0].cp == 0x221A)) {
        const RulePlacement *r = &l.rules[0];
        float rad[4], last[4];
        glyph_ink(&l.glyphs[0], rad);
        glyph_ink(&l.glyphs[3], last);
        /* the rule starts at the radical's top right and spans the radicand */
        CHECK("sqrt: the vinculum joins the radical's top",
              fabsf(r->x - rad[1]) <= 1.0f && fabsf(r->y - rad[2]) <= 1.0f);
        CHECK("sqrt: the vinculum covers the radicand",
              r->x + r->w >= last[1] && r->w >= x.width && r->h >= 1.0f);
        CHECK("sqrt: above the radicand's ink", r->y + r->h <= -x.ascent);
    }
    font_layout_free(&l);
    font_layout_free(&x);
    ok = font_layout(font, "\\frac{a}{bcd}", 20, 0, &l) == 0 && l.n_rules == 1 && l.n == 4;
    if (CHECK("frac: a rule and four glyphs", ok)) {
        const RulePlacement *r = &l.rules[0];
        float num[4], d0[4], d2[4];
        glyph_ink(&l.glyphs[0], num);
        glyph_ink(&l.glyphs[1], d0);
        glyph_ink(&l.glyphs[3], d2);
        CHECK("frac: numerator above the rule, denominator below",
              num[3] <= r->y && d0[2] >= r->y + r->h);
        CHECK("frac: the rule spans the wider part, inside the advance",
              r->x <= d0[0] && r->x + r->w >= d2[1] && r->x >= 0 && r->x + r->w <= l.width);
        CHECK("frac: numerator centred over the rule",
              fabsf(0.5f * (num[0] + num[1]) - (r->x + 0.5f * r->w)) < 1.5f);
        CHECK("frac: parts at script size", l.glyphs[0].pixel_size == 14);
    }
    font_layout_free(&l);
    /* \dfrac: the same stack at the text's own size, for an equation on a line of its own */
    ok = font_layout(font, "\\dfrac{a}{bcd}", 20, 0, &l) == 0 && l.n_rules == 1 && l.n == 4;
    if (CHECK("dfrac: a rule and four glyphs", ok)) {
        float num[4], d0[4];
        glyph_ink(&l.glyphs[0], num);
        glyph_ink(&l.glyphs[1], d0);
        CHECK("dfrac: parts at the text's size, numerator over the rule, denominator under",
              l.glyphs[0].pixel_size == 20 && l.glyphs[3].pixel_size == 20 &&
                  num[3] <= l.rules[0].y && d0[2] >= l.rules[0].y + l.rules[0].h);
    }
    font_layout_free(&l);
    CHECK("frac: inline a/b stays as typed", cp_at("a/b", 1) == '/');
}

static void test_min_script(void)
{
    static const float sizes[] = {8, 10, 12, 16, 24};
    int ok = 1;
    for (int s = 0; s < 5; s++) {
        TextLayout l;
        if (font_layout(font, "e^{-2gt/v_t}", sizes[s], 0, &l) != 0) {
            ok = 0;
            continue;
        }
        int floor_px = sizes[s] < FONT_MIN_SCRIPT_PX ? (int)sizes[s] : FONT_MIN_SCRIPT_PX;
        for (int i = 0; i < l.n; i++)
            ok &= l.glyphs[i].pixel_size >= floor_px;
        font_layout_free(&l);
    }
    CHECK("scripts: nested scripts never below the minimum size", ok);
}

static void test_small_advances(void)
{
    /* at 9 px, each pen is the sum of unrounded advances: the last pen and the width stay within
       0.5 px of the sum of the unhinted advances (quantised to 1/4 px, so 0.125 px at most) */
    const char *words[] = {"periapsis", "apoapsis", "libration"};
    for (int w = 0; w < 3; w++) {
        TextLayout l;
        int ok = font_layout(font, words[w], 9, 0, &l) == 0;
        double sum = 0;
        for (int i = 0; ok && i < l.n; i++) {
            FontGlyphMetrics m;
            font_glyph_metrics(font, l.glyphs[i].face, l.glyphs[i].glyph, 9, &m);
            if (i > 0)
                sum += font_kerning(font, l.glyphs[i].face, l.glyphs[i - 1].glyph,
                                    l.glyphs[i].glyph, 9);
            ok &= fabs(l.glyphs[i].x - sum) <= 0.5;
            sum += m.advance;
        }
        char name[96];
        snprintf(name, sizeof name, "advances: \"%s\" at 9 px keeps unrounded pens", words[w]);
        CHECK(name, ok && fabs(l.width - sum) <= 0.5);
        font_layout_free(&l);
    }
}

static void test_tick_baseline(void)
{
    DrawList dl;
    drawlist_init(&dl, 400, 100, (Color){1, 1, 1, 1});
    /* tick labels as the plot draws them: HCENTER | TOP at one y */
    drawlist_text(&dl, font, "\xe2\x88\x92\xcf\x80", (Vec2){100, 40.3f}, 14,
                  ANCHOR_HCENTER | ANCHOR_TOP, FONT_REGULAR, 0, (Color){0, 0, 0, 1}, -1);
    drawlist_text(&dl, font,
                  "\xe2\x88\x92"
                  "3\xcf\x80/4",
                  (Vec2){200, 40.3f}, 14, ANCHOR_HCENTER | ANCHOR_TOP, FONT_REGULAR, 0,
                  (Color){0, 0, 0, 1}, -1);
    CHECK("ticks: -pi and -3pi/4 have different ink tops",
          dl.items[0].box.ascent != dl.items[1].box.ascent);
    CHECK("ticks: -pi and -3pi/4 share a baseline",
          dl.n_items == 2 && dl.items[0].box.baseline.y == dl.items[1].box.baseline.y);
    drawlist_free(&dl);
}

static void number(double v, const char *spec, const char *want)
{
    char buf[64], name[128];
    exprfmt_number(v, spec, buf, sizeof buf);
    snprintf(name, sizeof name, "number: %g as %s is %s", v, spec, want);
    if (!CHECK(name, strcmp(buf, want) == 0))
        printf("      got %s\n", buf);
}

static void test_numbers(void)
{
    char spec[16], why[64];
    CHECK("number: the default spec",
          exprfmt_number_spec(EXPRFMT_DEFAULT_FORMAT, spec, sizeof spec, why, sizeof why) == 0);
    number(7.3e-05, spec, "7.3\\times10^{-5}");
    /* 3 significant figures by default (the review's 0.7854 s); a whole number below 10^6 is
     * written whole where printf's %g would give it an exponent (1.23e+03) */
    number(0.785398, spec, "0.785");
    number(1234.5678, spec, "1230");
    number(6400, spec, "6400");
    number(999.6, spec, "1000");
    number(-123456.7, spec, "-123000");
    number(12345.6, "%.4g", "12350");
    number(1234.5, "%6.3g", "  1230");
    number(999999.0, spec, "10^{6}");
    number(0.5, spec, "0.5");
    number(-2.5e7, spec, "-2.5\\times10^{7}");
    number(1e6, spec, "10^{6}");
    number(3.0, spec, "3");
    number(7.3e-05, "%.2e", "7.30\\times10^{-5}");
    number(12.25, "%.1f", "12.2");
    TextLayout l;
    CHECK("number: the markup lays out with a true minus in the exponent",
          font_layout(font, "7.3\\times10^{-5}", 16, 0, &l) == 0 && l.n == 8 &&
              l.glyphs[3].cp == 0xD7 && l.glyphs[6].cp == 0x2212);
    font_layout_free(&l);
}

static void test_serif(void)
{
    TextLayout l;
    if (!font_has_face(font, FONT_FACE_SERIF)) {
        CHECK("serif: not installed gives -ENOENT",
              font_layout(font, "x", 16, FONT_FACE_SERIF, &l) < 0);
        return;
    }
    CHECK("serif: x in Latin Modern italic, 2 upright",
          font_layout(font, "x2", 16, FONT_FACE_SERIF, &l) == 0 && l.n == 2 &&
              l.glyphs[0].face == (FONT_FACE_SERIF | FONT_FACE_ITALIC) &&
              l.glyphs[1].face == FONT_FACE_SERIF);
    font_layout_free(&l);
    CHECK("serif: the fingerprint names the serif file",
          strstr(font_fingerprint(font), "lmroman10-italic.otf ") != NULL &&
              strstr(font_fingerprint(font), "DejaVuSans-Oblique.ttf ") != NULL);
}

/* 1 when a and b lay out to the same glyphs at the same places. */
static int same_layout(const char *a, const char *b)
{
    TextLayout la, lb;
    int ok = font_layout(font, a, 16, 0, &la) == 0 && font_layout(font, b, 16, 0, &lb) == 0 &&
             la.n == lb.n;
    for (int i = 0; ok && i < la.n; i++)
        ok = la.glyphs[i].cp == lb.glyphs[i].cp && la.glyphs[i].pixel_size == lb.glyphs[i].pixel_size &&
             la.glyphs[i].x == lb.glyphs[i].x && la.glyphs[i].y == lb.glyphs[i].y;
    font_layout_free(&la);
    font_layout_free(&lb);
    return ok;
}

/* Unicode super- and subscripts set as the markup's scripts, so a label mixing both reads as
 * one (the review's "r² = r_0^2"). */
static void test_unicode_scripts(void)
{
    CHECK("m/s² sets as m/s^2", same_layout("g = 9.8 m/s²", "g = 9.8 m/s^2"));
    CHECK("10⁻¹¹ sets as 10^{-11}", same_layout("10⁻¹¹", "10^{-11}"));
    CHECK("x₁² sets as x_1^2", same_layout("x₁²", "x_{1}^{2}"));
    CHECK("r³ beside r_0^3", same_layout("r³ = r_0^3", "r^{3} = r_0^3"));
    CHECK("a ² after markup is no parse error", same_layout("(m²)", "(m^2)"));
}

int main(void)
{
    if (!fonttest_open(&font))
        return check_exit();
    test_italics();
    test_unicode_scripts();
    test_primes();
    test_accents();
    test_rules();
    test_min_script();
    test_small_advances();
    test_tick_baseline();
    test_numbers();
    test_serif();
    font_close(&font);
    return check_exit();
}
