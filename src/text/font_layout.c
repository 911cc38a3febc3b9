/* font_layout.c - the label markup typesetter: a recursive-descent reader of the markup that
 * places glyphs (with kerning, italics, scripts, accents and primes) and rules (fraction bars,
 * vincula) at sub-pixel pen positions. Constructs that stack (\frac, \sqrt, accents) lay their
 * parts out first and then move them into place. The conventions are documented in README.md
 * (Scene files) and in the comments of the functions below. */
#include "text/font_layout.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define FONT_MAX_PX 2048   /* largest em size accepted, px */
#define MAX_SCRIPT_DEPTH 2 /* scripts, plus scripts inside scripts; deeper is an error */
#define MAX_NEST 16        /* braces and constructs inside each other */

/* How letters are set in a group. */
enum { MODE_AUTO, MODE_UPRIGHT, MODE_ITALIC };

/* The context of one group: size, baseline, script depth and letter mode. */
typedef struct Ctx {
    int px;     /* em size, px */
    float y;    /* baseline, px, y down */
    int sdepth; /* script nesting */
    int nest;   /* group nesting */
    int mode;   /* MODE_* */
    int script; /* 1 inside a sub- or superscript */
    int bold;   /* 1 inside \mathbf or \boldsymbol: a vector's bold face */
} Ctx;

/* The state of one font_layout call. */
typedef struct Lay {
    Font *f;
    const char *start; /* the markup, for looking behind */
    int style;         /* FONT_FACE_BOLD | FONT_FACE_SERIF */
    int base_px;       /* the label's em size */
    GlyphPlacement *g;
    int n, cap;
    RulePlacement *r;
    int nr, capr;
    double pen; /* pen x, px */
    int khave;  /* a previous glyph is there to kern against */
    int kface, kpx;
    unsigned kglyph;
    float last_ink_right; /* ink right end of the last glyph, px (for italic correction) */
    int last_italic;      /* the last glyph was italic */
    uint32_t prev;        /* what the minus and prime rules see before: PREV_* or a code point */
    int prev_run;         /* length of the letter run just set (a Greek letter counts 1), else 0 */
    int unit;             /* inside a unit (after "9.8 " or in a [m/s] group): letters upright */
    const char *unit_end; /* just past the last letter run set as a unit ("2.5 N| m") */
} Lay;

/* `prev` values that are no character. */
enum { PREV_START = 0, PREV_SCRIPT_START = 1, PREV_SCRIPT = 2, PREV_PRIME = 3 };

typedef struct Escape {
    const char *name;
    uint32_t cp;
} Escape;

/* TeX control words and their code points (TeX's shapes: \phi is U+03D5, \varphi U+03C6). */
static const Escape escapes[] = {
    {"alpha", 0x3B1},    {"beta", 0x3B2},       {"gamma", 0x3B3},       {"delta", 0x3B4},
    {"epsilon", 0x3F5},  {"varepsilon", 0x3B5}, {"zeta", 0x3B6},        {"eta", 0x3B7},
    {"theta", 0x3B8},    {"vartheta", 0x3D1},   {"iota", 0x3B9},        {"kappa", 0x3BA},
    {"lambda", 0x3BB},   {"mu", 0x3BC},         {"nu", 0x3BD},          {"xi", 0x3BE},
    {"omicron", 0x3BF},  {"pi", 0x3C0},         {"varpi", 0x3D6},       {"rho", 0x3C1},
    {"varrho", 0x3F1},   {"sigma", 0x3C3},      {"varsigma", 0x3C2},    {"tau", 0x3C4},
    {"upsilon", 0x3C5},  {"phi", 0x3D5},        {"varphi", 0x3C6},      {"chi", 0x3C7},
    {"psi", 0x3C8},      {"omega", 0x3C9},      {"Gamma", 0x393},       {"Delta", 0x394},
    {"Theta", 0x398},    {"Lambda", 0x39B},     {"Xi", 0x39E},          {"Pi", 0x3A0},
    {"Sigma", 0x3A3},    {"Upsilon", 0x3A5},    {"Phi", 0x3A6},         {"Psi", 0x3A8},
    {"Omega", 0x3A9},    {"cdot", 0x22C5},      {"times", 0xD7},        {"deg", 0xB0},
    {"pm", 0xB1},        {"mp", 0x2213},        {"approx", 0x2248},     {"infty", 0x221E},
    {"partial", 0x2202}, {"nabla", 0x2207},     {"hbar", 0x210F},       {"leq", 0x2264},
    {"le", 0x2264},      {"geq", 0x2265},       {"ge", 0x2265},         {"neq", 0x2260},
    {"ne", 0x2260},      {"to", 0x2192},        {"rightarrow", 0x2192}, {"leftarrow", 0x2190},
    {"propto", 0x221D},  {"sim", 0x223C},       {"ldots", 0x2026},      {"prime", 0x2032},
    {"minus", 0x2212},   {"ell", 0x2113},
};

/* Function names set upright as words (\sin x). */
static const char *const functions[] = {"sin",  "cos",    "tan",    "cot",    "sinh", "cosh",
                                        "tanh", "arcsin", "arccos", "arctan", "ln",   "log",
                                        "exp",  "min",    "max",    "det",    "lim"};

/* ---- characters ---------------------------------------------------------------------------- */

static int is_latin(int c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}

static int is_digit(int c)
{
    return c >= '0' && c <= '9';
}

/* Lower-case Greek (with TeX's variants): italic in math, as in TeX. */
static int is_greek_lower(uint32_t cp)
{
    return (cp >= 0x3B1 && cp <= 0x3C9) || cp == 0x3D1 || cp == 0x3D5 || cp == 0x3D6 ||
           cp == 0x3F1 || cp == 0x3F5;
}

/* Decode one UTF-8 sequence (strict: no overlongs, surrogates or values past U+10FFFF). */
static int utf8_next(const char **s, uint32_t *cp)
{
    const unsigned char *p = (const unsigned char *)*s;
    int n = p[0] < 0x80   ? 0
            : p[0] < 0xC2 ? -1
            : p[0] < 0xE0 ? 1
            : p[0] < 0xF0 ? 2
            : p[0] < 0xF5 ? 3
                          : -1;
    if (n < 0)
        return -EINVAL;
    uint32_t c = n == 0 ? p[0] : (uint32_t)(p[0] & (0x3F >> n));
    for (int i = 1; i <= n; i++) {
        if ((p[i] & 0xC0) != 0x80)
            return -EINVAL;
        c = (c << 6) | (p[i] & 0x3F);
    }
    static const uint32_t min_cp[4] = {0, 0x80, 0x800, 0x10000};
    if (c < min_cp[n] || c > 0x10FFFF || (c >= 0xD800 && c <= 0xDFFF))
        return -EINVAL;
    *s += n + 1;
    *cp = c;
    return 0;
}

/* Length of the run of Latin letters at p. */
static int run_length(const char *p)
{
    int n = 0;
    while (is_latin(p[n]))
        n++;
    return n;
}

/* ---- output -------------------------------------------------------------------------------- */

/* Append one placement. */
static int push_glyph(Lay *L, GlyphPlacement gp)
{
    if (L->n == L->cap) {
        int ncap = L->cap ? L->cap * 2 : 16;
        GlyphPlacement *ng = realloc(L->g, (size_t)ncap * sizeof *ng);
        if (!ng)
            return -ENOMEM;
        L->g = ng;
        L->cap = ncap;
    }
    L->g[L->n++] = gp;
    return 0;
}

/* Append one rule. */
static int push_rule(Lay *L, RulePlacement r)
{
    if (L->nr == L->capr) {
        int ncap = L->capr ? L->capr * 2 : 4;
        RulePlacement *nr = realloc(L->r, (size_t)ncap * sizeof *nr);
        if (!nr)
            return -ENOMEM;
        L->r = nr;
        L->capr = ncap;
    }
    L->r[L->nr++] = r;
    return 0;
}

/* The glyph for cp in face `want`, else its upright, sans or regular relatives. */
static int find_glyph(const Font *f, int want, uint32_t cp, int *face, unsigned *glyph)
{
    int order[5] = {want, want & ~FONT_FACE_ITALIC, want & ~FONT_FACE_SERIF, want & FONT_FACE_BOLD,
                    0};
    for (int k = 0; k < 5; k++)
        if (font_char_index(f, order[k], cp, glyph) == 0) {
            *face = order[k];
            return 0;
        }
    return -ENOENT;
}

/* Quantise a pen x to the sub-pixel grid, so layout and renderer agree on the phase. */
static float quantise_x(double x)
{
    return (float)(floor(x * FONT_SUBPX + 0.5) / FONT_SUBPX);
}

/* Put glyph cp at (x, y) without moving the pen; its metrics go to *m. */
static int put_at(Lay *L, uint32_t cp, int italic, int px, double x, float y, FontGlyphMetrics *m,
                  int *face_out, unsigned *glyph_out)
{
    int face;
    unsigned gi;
    int rc = find_glyph(L->f, L->style | (italic ? FONT_FACE_ITALIC : 0), cp, &face, &gi);
    if (rc < 0 || (rc = font_glyph_metrics(L->f, face, gi, px, m)) < 0)
        return rc;
    GlyphPlacement gp = {
        .cp = cp, .face = face, .glyph = gi, .pixel_size = px, .x = quantise_x(x), .y = y};
    if (face_out)
        *face_out = face, *glyph_out = gi;
    return push_glyph(L, gp);
}

/* Set code point cp at the pen on the context's baseline, kerned, and advance. */
static int place(Lay *L, const Ctx *c, uint32_t cp, int italic)
{
    int face;
    unsigned gi;
    FontGlyphMetrics m;
    int style = L->style | (italic ? FONT_FACE_ITALIC : 0) | (c->bold ? FONT_FACE_BOLD : 0);
    int rc = find_glyph(L->f, style, cp, &face, &gi);
    if (rc < 0 || (rc = font_glyph_metrics(L->f, face, gi, c->px, &m)) < 0)
        return rc;
    if (L->khave && L->kface == face && L->kpx == c->px)
        L->pen += font_kerning(L->f, face, L->kglyph, gi, c->px);
    GlyphPlacement gp = {.cp = cp,
                         .face = face,
                         .glyph = gi,
                         .pixel_size = c->px,
                         .x = quantise_x(L->pen),
                         .y = c->y};
    if ((rc = push_glyph(L, gp)) < 0)
        return rc;
    L->last_ink_right = m.ink ? (float)L->pen + m.x1 : (float)(L->pen + m.advance);
    L->last_italic = (face & FONT_FACE_ITALIC) != 0;
    L->pen += m.advance;
    L->khave = 1, L->kface = face, L->kpx = c->px, L->kglyph = gi;
    return 0;
}

/* The ink box of glyphs [g0, L->n) and rules [r0, L->nr): x0..x1, and top/bottom in y down. */
typedef struct Ink {
    int any;
    float x0, x1, top, bottom;
} Ink;

static void ink_add(Ink *k, float x0, float x1, float top, float bottom)
{
    if (!k->any) {
        *k = (Ink){1, x0, x1, top, bottom};
        return;
    }
    k->x0 = fminf(k->x0, x0), k->x1 = fmaxf(k->x1, x1);
    k->top = fminf(k->top, top), k->bottom = fmaxf(k->bottom, bottom);
}

static Ink ink_of(Lay *L, int g0, int r0)
{
    Ink k = {0, 0, 0, 0, 0};
    for (int i = g0; i < L->n; i++) {
        const GlyphPlacement *g = &L->g[i];
        FontGlyphMetrics m;
        if (font_glyph_metrics(L->f, g->face, g->glyph, g->pixel_size, &m) == 0 && m.ink)
            ink_add(&k, g->x + m.x0, g->x + m.x1, g->y - m.top, g->y - m.bottom);
    }
    for (int i = r0; i < L->nr; i++) {
        const RulePlacement *r = &L->r[i];
        ink_add(&k, r->x, r->x + r->w, r->y, r->y + r->h);
    }
    return k;
}

/* Move glyphs [g0, g1) and rules [r0, r1) by (dx, dy). */
static void shift(Lay *L, int g0, int g1, int r0, int r1, double dx, float dy)
{
    for (int i = g0; i < g1; i++) {
        L->g[i].x = quantise_x(L->g[i].x + dx);
        L->g[i].y += dy;
    }
    for (int i = r0; i < r1; i++) {
        L->r[i].x += (float)dx;
        L->r[i].y += dy;
    }
}

/* A script's em size: 70 % of its parent, at least FONT_MIN_SCRIPT_PX (or the label size). */
static int script_px(const Lay *L, int px)
{
    int s = (px * 7 + 5) / 10;
    int floor_px = L->base_px < FONT_MIN_SCRIPT_PX ? L->base_px : FONT_MIN_SCRIPT_PX;
    s = s > floor_px ? s : floor_px;
    return s < px ? s : px;
}

/* The rule thickness at em size px: whole pixels, at least 1. */
static float rule_px(const Lay *L, int px)
{
    FontFaceMetrics fm;
    float t = font_face_metrics(L->f, L->style & FONT_FACE_SERIF, (float)px, &fm) == 0
                  ? fm.rule
                  : 0.05f * (float)px;
    t = floorf(t + 0.5f);
    return t < 1.0f ? 1.0f : t;
}

/* ---- reading ------------------------------------------------------------------------------- */

static int parse_seq(Lay *L, const char **s, const Ctx *c, int braced);

/* Read a control word's name at *s (after the backslash): its length, 0 for a control symbol. */
static size_t word_length(const char *p)
{
    size_t n = 0;
    while (is_latin(p[n]))
        n++;
    return n;
}

static int name_is(const char *p, size_t n, const char *name)
{
    return strlen(name) == n && memcmp(p, name, n) == 0;
}

/* The code point of symbol escape p[0..n), or 0. */
static uint32_t escape_cp(const char *p, size_t n)
{
    for (size_t i = 0; i < sizeof escapes / sizeof escapes[0]; i++)
        if (name_is(p, n, escapes[i].name))
            return escapes[i].cp;
    return 0;
}

/* Is the letter at p the English article "a" (or "A") of prose: a word of its own (after a
 * space, an opening parenthesis or at the start), followed by a space and a word of 2+ letters
 * that is not a function name ("at a focus", but "a cos x"), or by a space and a number, as in
 * "a 0.25 s trail" (an acceleration times a number is written "2a" or "a·2", never "a 2")? */
static int is_article(const Lay *L, const char *p)
{
    if ((p[0] != 'a' && p[0] != 'A') || (p > L->start && p[-1] != ' ' && p[-1] != '(') ||
        p[1] != ' ')
        return 0;
    if (is_digit(p[2]))
        return 1;
    size_t n = 0;
    while (is_latin(p[2 + n]))
        n++;
    if (n < 2)
        return 0;
    for (size_t i = 0; i < sizeof functions / sizeof functions[0]; i++)
        if (strlen(functions[i]) == n && !memcmp(p + 2, functions[i], n))
            return 0;
    return 1;
}

/* Is the run of two letters at p a word of prose (or an abbreviation set upright)? */
static int is_two_letter_word(const char *p)
{
    static const char *const words[] = {"am", "an", "as", "at", "be", "by", "do", "go", "he",
                                        "if", "in", "is", "it", "me", "my", "no", "of", "oh",
                                        "on", "or", "so", "to", "up", "us", "we", "vs", "ok",
                                        "CM", "AU", "OK", "ln", "lg"};
    char w[3] = {p[0], p[1], 0};
    if (w[0] >= 'A' && w[0] <= 'Z' && w[1] >= 'a' && w[1] <= 'z')
        w[0] = (char)(w[0] - 'A' + 'a'); /* "In", "At" at a sentence's start */
    for (size_t i = 0; i < sizeof words / sizeof words[0]; i++)
        if (!strcmp(w, words[i]))
            return 1;
    return 0;
}

/* Is a letter at p italic? The group's mode decides, else: units and words (2+ letters) are
 * upright, single letters italic; a run right after a digit ("2gt"), a differential beside a
 * slash ("dv/dt") and, inside scripts, a run of two ("e^{-ct}") are products of single-letter
 * variables. */
static int letter_italic(const Lay *L, const Ctx *c, const char *p, int run)
{
    if (c->mode != MODE_AUTO)
        return c->mode == MODE_ITALIC;
    if (L->unit)
        return 0;
    /* abbreviations: "e.g.", "i.e." */
    if (run == 1 &&
        ((p[1] == '.' && is_latin(p[2])) || (p - L->start >= 2 && p[-1] == '.' && is_latin(p[-2]))))
        return 0;
    /* the possessive of prose: Earth's, Lagrange's, disc 1's (after a letter or a digit) */
    if (run == 1 && p - L->start >= 2 && p[-1] == '\'' && (is_latin(p[-2]) || is_digit(p[-2])))
        return 0;
    if (run == 1)
        return !(!c->script && is_article(L, p));
    /* a function name stays upright, also right after a digit ("3cos^2 \alpha") */
    for (size_t i = 0; i < sizeof functions / sizeof functions[0]; i++)
        if (strlen(functions[i]) == (size_t)run && !memcmp(p, functions[i], (size_t)run))
            return 0;
    if (p > L->start && is_digit(p[-1]))
        return 1;
    /* a differential beside a fraction slash is two variables: dv/dt, dx/ds */
    if (run == 2 && p[0] == 'd' && (p[2] == '/' || (p > L->start && p[-1] == '/')))
        return 1;
    if (run == 2 && p[0] == 'd' && p[2] == '_' && strchr(p + 3, '/') && strchr(p + 3, '/') - p < 16)
        return 1; /* dp_φ/dt */
    if (c->script && run == 2 && !(p[0] == 'l' && (p[1] == 'n' || p[1] == 'g')))
        return 1;
    /* two letters that are no English word are a product: cT, gt, GM, mg */
    if (run == 2 && !is_two_letter_word(p))
        return 1;
    return 0;
}

static int is_unit_name(const char *p, size_t n); /* a unit symbol (below, with the groups) */

/* Does a unit start at p? A letter run after "<digit> " that is not a subscripted variable
 * ("2 m_1"), or a unit symbol one space after a unit ("2.5 N m", "3 kg m^2"). */
static int unit_starts(const Lay *L, const char *p, int run)
{
    if (p[run] == '_' || p[run] == '\'' || !is_unit_name(p, (size_t)run))
        return 0;
    /* an hour or a kelvin squared is a variable squared: "8 h²" (only lengths, times and
     * masses take powers as units here) */
    int power = p[run] == '^' || ((unsigned char)p[run] == 0xC2 &&
                                  ((unsigned char)p[run + 1] == 0xB2 ||
                                   (unsigned char)p[run + 1] == 0xB3));
    static const char *const powered[] = {"m", "s", "km", "cm", "mm", "kg"};
    int may_power = 0;
    for (size_t i = 0; i < sizeof powered / sizeof powered[0]; i++)
        may_power |= strlen(powered[i]) == (size_t)run && !memcmp(p, powered[i], (size_t)run);
    if (power && !may_power)
        return 0;
    if (p - L->start >= 1 && p[-1] == ' ' && p - 1 == L->unit_end)
        return 1;
    /* after a number: "9.8 m/s", or one with a power of ten, "7.3×10^{-5} rad/s" (not after a
     * script's digit, "\\omega^2 x") */
    int scripted = p - L->start >= 3 && (p[-3] == '^' || p[-3] == '_');
    if (p - L->start < 2 || p[-1] != ' ')
        return 0;
    if (is_digit(p[-2]))
        return !scripted;
    /* "10^{-5} rad": the group closing before the space is the exponent of a 10 */
    const char *q = p - 2;
    int depth = 0;
    for (; q >= L->start; q--) {
        depth += *q == '}', depth -= *q == '{';
        if (depth == 0)
            break;
    }
    return p[-2] == '}' && q - L->start >= 3 && !memcmp(q - 3, "10^", 3);
}

/* A run of Latin letters. */
static int parse_letters(Lay *L, const char **s, const Ctx *c)
{
    const char *p = *s;
    int run = run_length(p);
    if (c->mode == MODE_AUTO && unit_starts(L, p, run))
        L->unit = 1;
    int italic = letter_italic(L, c, p, run);
    for (int i = 0; i < run; i++) {
        int rc = place(L, c, (uint32_t)(unsigned char)p[i], italic);
        if (rc < 0)
            return rc;
    }
    *s = p + run;
    if (L->unit)
        L->unit_end = p + run;
    L->prev = (uint32_t)(unsigned char)p[run - 1];
    L->prev_run = run;
    return 0;
}

/* Is prev (a code point or PREV_*) one of the ASCII characters in set? */
static int prev_in(uint32_t prev, const char *set)
{
    return prev >= 0x20 && prev < 0x80 && strchr(set, (int)prev) != NULL;
}

/* The minus rule for a '-' at p: a hyphen between two letters where a word (2+ letters) touches
 * it ("first-order"); else a minus when it is a sign (at a group start, after a space, '(', '=',
 * '[' or ',', before a digit, a letter or a group), stands between spaces, opens a script, or
 * stands between operands ("a-b", "x-1"); else a hyphen. */
static int is_minus(const Lay *L, const char *p)
{
    char next = p[1];
    uint32_t prev = L->prev;
    int next_operand = is_latin(next) || is_digit(next) || next == '.' || next == '(' ||
                       next == '\\' || next == '{';
    if (prev == PREV_SCRIPT_START)
        return 1;
    if (L->prev_run > 0 && prev < 0x80 && is_latin((int)prev) && is_latin(next))
        return L->prev_run == 1 && run_length(p + 1) == 1;
    if (prev == ' ' && next == ' ')
        return 1;
    if ((prev == PREV_START || prev_in(prev, " (=[,")) && next_operand)
        return 1;
    int prev_operand = (prev < 0x80 && (is_latin((int)prev) || is_digit((int)prev))) ||
                       prev_in(prev, ")]}") || prev == PREV_SCRIPT || prev == PREV_PRIME ||
                       (prev >= 0x80 && prev != 0x2212 && prev != 0x2019);
    return prev_operand && next_operand;
}

/* Primes: "'" after a letter, a group or a script becomes U+2032 (two: U+2033, three: U+2034),
 * set after the italic overhang; elsewhere (Earth's, notes') it is an apostrophe U+2019. */
static int parse_quote(Lay *L, const char **s, const Ctx *c)
{
    const char *p = *s;
    int k = 0;
    while (p[k] == '\'')
        k++;
    int after_base =
        L->prev == PREV_SCRIPT || L->prev == PREV_PRIME || L->prev == '}' || (L->prev_run == 1);
    if (!after_base || is_latin(p[k])) {
        *s = p + 1;
        L->prev = 0x2019;
        L->prev_run = 0;
        return place(L, c, 0x2019, 0);
    }
    *s = p + (k > 3 ? 3 : k);
    k = k > 3 ? 3 : k;
    static const uint32_t primes[3] = {0x2032, 0x2033, 0x2034};
    if (L->last_italic && L->last_ink_right > L->pen)
        L->pen = L->last_ink_right;
    L->khave = 0;
    int rc = place(L, c, primes[k - 1], 0);
    L->prev = PREV_PRIME;
    L->prev_run = 0;
    return rc;
}

/* The argument of a command or script: a braced group or one atom, laid out in context c. */
static int parse_arg(Lay *L, const char **s, const Ctx *c)
{
    if (c->nest >= MAX_NEST)
        return -EINVAL;
    /* as in TeX, spaces before an argument are skipped: "\\vec v", "\\frac 1 2" */
    while (**s == ' ')
        (*s)++;
    if (**s == '{') {
        (*s)++;
        return parse_seq(L, s, c, 1);
    }
    if (!**s || strchr("}_^", **s))
        return -EINVAL;
    /* one atom: a single letter, escape or character, read by a one-step sequence */
    const char *p = *s;
    char one[32] = {0};
    size_t n = 1;
    if (*p == '\\') {
        n = 1 + word_length(p + 1);
        if (n == 1 && p[1])
            n = 2;
    } else if ((unsigned char)*p >= 0x80) {
        uint32_t cp;
        const char *q = p;
        if (utf8_next(&q, &cp) < 0)
            return -EINVAL;
        n = (size_t)(q - p);
    }
    if (n >= sizeof one)
        return -EINVAL;
    memcpy(one, p, n);
    const char *q = one;
    const char *saved = L->start;
    L->start = one;
    int rc = parse_seq(L, &q, c, 0);
    L->start = saved;
    *s = p + n;
    return rc;
}

/* A subscript, a superscript, or both stacked, after a base. Scripts are script_px of the base
 * size; a superscript after an italic letter starts past its overhang (italic correction). */
static int parse_scripts(Lay *L, const char **s, const Ctx *c)
{
    if (c->sdepth >= MAX_SCRIPT_DEPTH)
        return -EINVAL;
    Ctx sc = *c;
    sc.px = script_px(L, c->px);
    sc.sdepth++, sc.nest++, sc.script = 1;
    double start = L->pen, end = L->pen;
    double sup_start = L->last_italic && L->last_ink_right > start ? L->last_ink_right : start;
    int seen[2] = {0, 0};
    while (**s == '_' || **s == '^') {
        int sup = **s == '^';
        if (seen[sup]++)
            return -EINVAL; /* a double subscript or superscript */
        (*s)++;
        /* subscript 0.2 em down, superscript 0.4 em up, in the base's em, whole pixels */
        sc.y = sup ? c->y - (float)((c->px * 4 + 5) / 10) : c->y + (float)((c->px * 2 + 5) / 10);
        L->pen = sup ? sup_start : start;
        L->khave = 0;
        L->prev = PREV_SCRIPT_START;
        L->prev_run = 0;
        int unit = L->unit;
        int rc = parse_arg(L, s, &sc);
        L->unit = unit;
        if (rc < 0)
            return rc;
        end = L->pen > end ? L->pen : end;
    }
    L->pen = end;
    L->khave = 0;
    L->last_italic = 0;
    L->prev = PREV_SCRIPT;
    L->prev_run = 0;
    return 0;
}

/* An accent over its argument: the accent glyph's ink is centred over the base's ink (moved
 * right by the slant at the top for an italic base) and sits 0.1 em above it. */
static int parse_accent(Lay *L, const char **s, const Ctx *c, uint32_t accent, int small)
{
    int g0 = L->n, r0 = L->nr;
    Ctx ac = *c;
    ac.nest++;
    int rc = parse_arg(L, s, &ac);
    if (rc < 0)
        return rc;
    Ink k = ink_of(L, g0, r0);
    if (!k.any)
        return 0;
    double cx = 0.5 * (k.x0 + k.x1);
    if (L->n == g0 + 1 && (L->g[g0].face & FONT_FACE_ITALIC)) {
        FontFaceMetrics fm;
        if (font_face_metrics(L->f, L->g[g0].face, (float)c->px, &fm) == 0)
            cx += fm.slant * 0.5 * (k.bottom - k.top);
    }
    int apx = small ? script_px(L, c->px) : c->px;
    FontGlyphMetrics m;
    int face;
    unsigned gi;
    /* measure the accent, then put it where its ink belongs */
    if ((rc = put_at(L, accent, 0, apx, 0, 0, &m, &face, &gi)) < 0)
        return rc;
    float gap = fmaxf(1.0f, floorf(0.1f * (float)c->px + 0.5f));
    GlyphPlacement *a = &L->g[L->n - 1];
    a->x = quantise_x(cx - 0.5 * (m.x0 + m.x1));
    a->y = floorf(k.top - gap + m.bottom + 0.5f);
    L->khave = 0;
    L->prev = '}';
    L->prev_run = 0;
    return 0;
}

/* \sqrt{x}: a radical sign tall enough for the radicand, and a vinculum (a rule) from its top
 * over the radicand. */
static int parse_sqrt(Lay *L, const char **s, const Ctx *c)
{
    double pen0 = L->pen;
    FontGlyphMetrics rm;
    int rface;
    unsigned rgi;
    int rc = put_at(L, 0x221A, 0, c->px, pen0, c->y, &rm, &rface, &rgi);
    if (rc < 0)
        return rc;
    int gr = L->n - 1, g0 = L->n, r0 = L->nr;
    float adv0 = rm.advance;
    L->pen = pen0 + adv0;
    L->khave = 0;
    Ctx ac = *c;
    ac.nest++;
    if ((rc = parse_arg(L, s, &ac)) < 0)
        return rc;
    Ink k = ink_of(L, g0, r0);
    float gap = fmaxf(1.0f, floorf(0.12f * (float)c->px + 0.5f));
    float need_top = k.any ? c->y - k.top + gap : rm.top; /* y up from the baseline */
    if (need_top > rm.top && rm.top > rm.bottom) {
        /* a taller radical, scaled so that its top clears the radicand; the radicand moves by
           the growth of its advance */
        int px = (int)ceilf((float)c->px * (need_top - rm.bottom) / (rm.top - rm.bottom));
        px = px > 3 * c->px ? 3 * c->px : px;
        if ((rc = font_glyph_metrics(L->f, rface, rgi, px, &rm)) < 0)
            return rc;
        L->g[gr].pixel_size = px;
        shift(L, g0, L->n, r0, L->nr, rm.advance - adv0, 0.0f);
        L->pen += rm.advance - adv0;
        k = ink_of(L, g0, r0);
    }
    float th = rule_px(L, c->px);
    float top = floorf(c->y - rm.top + 0.5f);
    double x0 = pen0 + rm.x1 - 0.6;
    double x1 = (k.any ? fmax(L->pen, k.x1) : L->pen) + 0.08 * c->px;
    if ((rc = push_rule(L, (RulePlacement){(float)x0, top, (float)(x1 - x0), th})) < 0)
        return rc;
    L->pen = x1 + 0.05 * c->px;
    L->khave = 0;
    L->last_italic = 0;
    L->prev = '}';
    L->prev_run = 0;
    return 0;
}

/* \frac{a}{b}: numerator over denominator at script size, centred, with a fraction rule on the
 * math axis (the middle of the minus sign); \dfrac (display, 1) keeps the text's own size, for
 * an equation set on a line of its own. */
static int parse_frac(Lay *L, const char **s, const Ctx *c, int display)
{
    double pen0 = L->pen;
    Ctx fc = *c;
    fc.px = display ? c->px : script_px(L, c->px);
    fc.nest++;
    int g[3], r[3];
    double w[2];
    Ink k[2];
    for (int part = 0; part < 2; part++) {
        g[part] = L->n, r[part] = L->nr;
        L->pen = pen0;
        L->khave = 0;
        L->prev = PREV_START;
        L->prev_run = 0;
        int rc = parse_arg(L, s, &fc);
        if (rc < 0)
            return rc;
        w[part] = L->pen - pen0;
        k[part] = ink_of(L, g[part], r[part]);
    }
    g[2] = L->n, r[2] = L->nr;
    /* the axis and the rule */
    int mface;
    unsigned mgi;
    FontGlyphMetrics mm;
    float axis = 0.25f * (float)c->px;
    if (find_glyph(L->f, L->style, 0x2212, &mface, &mgi) == 0 &&
        font_glyph_metrics(L->f, mface, mgi, c->px, &mm) == 0 && mm.ink)
        axis = 0.5f * (mm.top + mm.bottom);
    float th = rule_px(L, c->px);
    float rule_top = floorf(c->y - axis - 0.5f * th + 0.5f);
    float gap = fmaxf(1.0f, floorf(0.1f * (float)c->px + 0.5f));
    double pad = 0.12 * c->px, wide = fmax(w[0], w[1]);
    /* numerator ink ends a gap above the rule, denominator ink starts a gap below it */
    float dy0 = k[0].any ? rule_top - gap - k[0].bottom : 0.0f;
    float dy1 = k[1].any ? rule_top + th + gap - k[1].top : 0.0f;
    shift(L, g[0], g[1], r[0], r[1], pad + 0.5 * (wide - w[0]), floorf(dy0 + 0.5f));
    shift(L, g[1], g[2], r[1], r[2], pad + 0.5 * (wide - w[1]), floorf(dy1 + 0.5f));
    int rc =
        push_rule(L, (RulePlacement){(float)(pen0 + 0.5 * pad), rule_top, (float)(wide + pad), th});
    L->pen = pen0 + wide + 2.0 * pad;
    L->khave = 0;
    L->last_italic = 0;
    L->prev = '}';
    L->prev_run = 0;
    return rc;
}

/* A braced argument set in a letter mode (\mathrm, \text, \mathit; \mathbf bold upright,
 * \boldsymbol bold with the usual italics: a vector). */
static int parse_mode(Lay *L, const char **s, const Ctx *c, int mode, int bold)
{
    Ctx mc = *c;
    mc.mode = mode;
    mc.bold = mc.bold || bold;
    mc.nest++;
    int unit = L->unit;
    L->unit = 0;
    int rc = parse_arg(L, s, &mc);
    L->unit = unit;
    L->prev = '}';
    L->prev_run = 0;
    return rc;
}

/* Set a symbol: lower-case Greek in italic (unless upright is asked for), the rest upright. */
static int put_symbol(Lay *L, const Ctx *c, uint32_t cp)
{
    int greek = is_greek_lower(cp);
    int rc = place(L, c, cp, greek && c->mode != MODE_UPRIGHT);
    L->prev = cp;
    L->prev_run = greek;
    return rc;
}

/* After a backslash: a control symbol, a construct, a function name or a symbol escape. */
static int parse_command(Lay *L, const char **s, const Ctx *c)
{
    const char *p = *s;
    size_t n = word_length(p);
    if (n == 0) {
        *s = p + 1;
        if (*p == ',') {
            L->pen += c->px / 6.0; /* a thin space */
            L->khave = 0;
            return 0;
        }
        if (!*p || !strchr("\\{}_^ ", *p))
            return -EINVAL;
        return put_symbol(L, c, (uint32_t)(unsigned char)*p);
    }
    *s = p + n;
    static const struct {
        const char *name;
        uint32_t cp;
        int small;
    } accents[] = {{"dot", 0x2D9, 0}, {"ddot", 0xA8, 0}, {"hat", 0x2C6, 0}, {"vec", 0x2192, 1}};
    for (size_t i = 0; i < sizeof accents / sizeof accents[0]; i++)
        if (name_is(p, n, accents[i].name))
            return parse_accent(L, s, c, accents[i].cp, accents[i].small);
    if (name_is(p, n, "frac") || name_is(p, n, "dfrac"))
        return parse_frac(L, s, c, p[0] == 'd');
    if (name_is(p, n, "sqrt"))
        return parse_sqrt(L, s, c);
    if (name_is(p, n, "mathrm") || name_is(p, n, "text"))
        return parse_mode(L, s, c, MODE_UPRIGHT, 0);
    if (name_is(p, n, "mathit"))
        return parse_mode(L, s, c, MODE_ITALIC, 0);
    if (name_is(p, n, "mathbf"))
        return parse_mode(L, s, c, MODE_UPRIGHT, 1);
    if (name_is(p, n, "boldsymbol"))
        return parse_mode(L, s, c, c->mode, 1);
    for (size_t i = 0; i < sizeof functions / sizeof functions[0]; i++)
        if (name_is(p, n, functions[i])) {
            for (size_t j = 0; j < n; j++) {
                int rc = place(L, c, (uint32_t)(unsigned char)p[j], 0);
                if (rc < 0)
                    return rc;
            }
            L->prev = (uint32_t)(unsigned char)p[n - 1];
            L->prev_run = (int)n;
            /* a thin space before an argument that follows directly: \\sin\\theta */
            if (**s == '\\' || is_latin(**s) || (unsigned char)**s >= 0x80)
                L->pen += c->px / 6.0, L->khave = 0;
            return 0;
        }
    uint32_t cp = escape_cp(p, n);
    return cp ? put_symbol(L, c, cp) : -EINVAL;
}

/* Unit symbols that make a parenthesised group such as "(rad/s)" a unit group. */
/* (not g, A, V, C, T: after a number in mechanics they are the variables, "2 g", "3.00 T") */
static const char *const unit_names[] = {"m",  "s",  "kg", "N",  "J",   "W",   "Hz", "rad", "km",
                                         "cm", "mm", "h",  "K",  "Pa",  "deg", "min", "mol",
                                         "AU", "yr"};

static int is_unit_name(const char *p, size_t n)
{
    for (size_t i = 0; i < sizeof unit_names / sizeof unit_names[0]; i++)
        if (name_is(p, n, unit_names[i]))
            return 1;
    return 0;
}

/* Does a relation sign start at p, after any spaces: = < > ≈ ≤ ≥ ≠ ∼ ∝ ≡, or their escapes? */
static int relation_at(const char *p)
{
    static const uint32_t signs[] = {0x2248, 0x2264, 0x2265, 0x2260, 0x223C, 0x221D, 0x2261};
    while (*p == ' ')
        p++;
    if (*p == '=' || *p == '<' || *p == '>')
        return 1;
    uint32_t cp = 0;
    if (*p == '\\')
        cp = escape_cp(p + 1, word_length(p + 1));
    else if ((unsigned char)*p >= 0x80 && utf8_next(&p, &cp) < 0)
        cp = 0;
    for (size_t i = 0; i < sizeof signs / sizeof signs[0]; i++)
        if (cp == signs[i])
            return 1;
    return 0;
}

/* Does the bracket at p open a unit group? "[m/s]": no space or '_' before its ']'; "(rad/s)",
 * "(N m)": every letter run a unit symbol, spaces allowed between them. A letter run before a
 * relation sign is a variable being given a value, never a unit: "(h = 100 m, λ = 45°)" is no
 * unit group, though h and m are both unit symbols. */
static int unit_group(const char *p)
{
    char close = *p == '[' ? ']' : ')';
    int letters = 0;
    for (const char *q = p + 1; *q != close; q++) {
        if (!*q || (*q == ' ' && close == ']') || *q == '_' || *q == *p)
            return 0;
        if (is_latin(*q) && !is_latin(q[-1])) {
            size_t n = word_length(q);
            if ((close == ')' && !is_unit_name(q, n)) || relation_at(q + n))
                return 0;
            letters = 1;
        }
    }
    return letters;
}

/* Any other character: '-' by the minus rule, brackets and separators for units, UTF-8. */
static int parse_char(Lay *L, const char **s, const Ctx *c)
{
    const char *p = *s;
    if ((unsigned char)*p < 0x20 || *p == 0x7F)
        return -EINVAL; /* control characters (newline, tab) are not supported */
    if (*p == '-') {
        uint32_t cp = is_minus(L, p) ? 0x2212 : '-';
        *s = p + 1;
        int rc = place(L, c, cp, 0);
        L->prev = '-';
        L->prev_run = 0;
        return rc;
    }
    if (*p == '[' || *p == '(')
        L->unit = unit_group(p);
    else if (strchr(" ,;:)=]", *p))
        L->unit = 0;
    uint32_t cp;
    int rc = utf8_next(s, &cp);
    return rc < 0 ? rc : put_symbol(L, c, cp);
}

/* Lay out a sequence up to the end of the string, or up to its '}' when braced. */
static int parse_seq(Lay *L, const char **s, const Ctx *c, int braced)
{
    for (;;) {
        char ch = **s;
        int rc = 0;
        if (ch == '\0' || ch == '}') {
            if ((ch == '}') != (braced != 0))
                return -EINVAL; /* unbalanced braces */
            *s += ch == '}';
            return 0;
        }
        if (ch == '{') {
            Ctx g = *c;
            if (++g.nest > MAX_NEST)
                return -EINVAL;
            (*s)++;
            rc = parse_seq(L, s, &g, 1);
            L->prev = '}';
            L->prev_run = 0;
        } else if (ch == '_' || ch == '^') {
            rc = parse_scripts(L, s, c);
        } else if (ch == '\'') {
            rc = parse_quote(L, s, c);
        } else if (ch == '\\') {
            (*s)++;
            rc = parse_command(L, s, c);
        } else if (is_latin(ch)) {
            rc = parse_letters(L, s, c);
        } else {
            rc = parse_char(L, s, c);
        }
        if (rc < 0)
            return rc;
    }
}

/* The ASCII a Unicode super- or subscript character at p stands for, and its kind ('^', '_'),
 * with its length in *len; 0 when p starts none. */
static char script_char(const unsigned char *p, int *kind, int *len)
{
    *len = 2;
    if (p[0] == 0xC2 && (p[1] == 0xB2 || p[1] == 0xB3 || p[1] == 0xB9)) {
        *kind = '^';
        return p[1] == 0xB2 ? '2' : p[1] == 0xB3 ? '3' : '1';
    }
    *len = 3;
    if (p[0] == 0xE2 && p[1] == 0x81 && (p[2] == 0xB0 || (p[2] >= 0xB4 && p[2] <= 0xBB) ||
                                         p[2] == 0xBF)) {
        *kind = '^';
        return p[2] == 0xB0 ? '0' : p[2] <= 0xB9 ? (char)('4' + p[2] - 0xB4)
               : p[2] == 0xBA ? '+' : p[2] == 0xBB ? '-' : 'n';
    }
    if (p[0] == 0xE2 && p[1] == 0x82 && p[2] >= 0x80 && p[2] <= 0x8B) {
        *kind = '_';
        return p[2] <= 0x89 ? (char)('0' + p[2] - 0x80) : p[2] == 0x8A ? '+' : '-';
    }
    return 0;
}

/* markup with each run of Unicode superscripts (m/s², 10⁻¹¹) or subscripts (x₁) written as a
 * script group (m/s^{2}, 10^{-11}, x_{1}), so both spellings set alike; malloc'd, or NULL when
 * markup has none (or out of memory: then it is set as it is). */
static char *scripts_from_unicode(const char *markup)
{
    const unsigned char *m = (const unsigned char *)markup;
    int kind, len, any = 0;
    for (size_t i = 0; m[i] && !any; i++)
        any = script_char(m + i, &kind, &len) != 0;
    if (!any)
        return NULL;
    size_t n = strlen(markup);
    char *out = malloc(3 * n + 1); /* each 2-3 byte character becomes at most 4 bytes */
    if (!out)
        return NULL;
    size_t o = 0;
    for (size_t i = 0; m[i];) {
        char c = script_char(m + i, &kind, &len);
        if (!c) {
            out[o++] = (char)m[i++];
            continue;
        }
        int group = kind;
        out[o++] = (char)group, out[o++] = '{';
        while ((c = script_char(m + i, &kind, &len)) && kind == group)
            out[o++] = c, i += (size_t)len;
        out[o++] = '}';
    }
    out[o] = 0;
    return out;
}

int font_layout(Font *f, const char *markup, float size_px, int style, TextLayout *out)
{
    if (!out)
        return -EINVAL;
    memset(out, 0, sizeof *out);
    if (!f || !markup || (style & ~(FONT_FACE_BOLD | FONT_FACE_SERIF)) ||
        !(size_px >= 0.5f && size_px <= FONT_MAX_PX))
        return -EINVAL;
    if (!font_has_face(f, style))
        return -ENOENT;
    char *scripted = scripts_from_unicode(markup);
    if (scripted)
        markup = scripted;
    Lay L;
    memset(&L, 0, sizeof L);
    L.f = f;
    L.start = markup;
    L.style = style;
    L.base_px = (int)(size_px + 0.5f);
    Ctx c = {.px = L.base_px, .y = 0.0f, .mode = MODE_AUTO};
    const char *s = markup;
    int rc = parse_seq(&L, &s, &c, 0);
    free(scripted);
    if (rc < 0) {
        free(L.g);
        free(L.r);
        return rc;
    }
    Ink k = ink_of(&L, 0, 0);
    FontFaceMetrics fm;
    font_face_metrics(f, style, (float)L.base_px, &fm);
    out->glyphs = L.g;
    out->n = L.n;
    out->rules = L.r;
    out->n_rules = L.nr;
    out->width = (float)L.pen;
    out->ascent = k.any && k.top < 0.0f ? -k.top : 0.0f;
    out->descent = k.any && k.bottom > 0.0f ? k.bottom : 0.0f;
    out->line_ascent = fmaxf(ceilf(fm.ascender), out->ascent);
    out->line_descent = fmaxf(ceilf(fm.descender), out->descent);
    return 0;
}

void font_layout_free(TextLayout *l)
{
    if (!l)
        return;
    free(l->glyphs);
    free(l->rules);
    memset(l, 0, sizeof *l);
}
