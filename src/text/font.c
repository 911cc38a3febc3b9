/* font.c - FreeType text: label markup -> placed glyphs (with kerning and scripts), and a cache
 * of 8-bit coverage bitmaps keyed by (face, glyph, pixel size). Pen positions are kept in 26.6
 * fixed point and each glyph is placed on a whole pixel, so layout is exact and repeatable. */
#include "text/font.h"

#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <ft2build.h> /* FreeType's include-path bootstrap */
#include FT_FREETYPE_H

/* Hinting: FreeType's auto-hinter in light mode. It snaps stems and the x-height/baseline to the
 * pixel grid vertically only, so 10-20 px labels get crisp baselines and evenly dark horizontal
 * strokes without the horizontal distortion (and changed spacing) of full hinting; unhinted
 * outlines look noticeably blurrier at these sizes. Forcing the auto-hinter makes the choice
 * independent of the font's own bytecode. Advances come from the unhinted outline. */
#define FONT_LOAD_FLAGS (FT_LOAD_TARGET_LIGHT | FT_LOAD_FORCE_AUTOHINT | FT_LOAD_NO_BITMAP)
#define FONT_LOAD_FLAGS_NAME "light-autohint"
#define FONT_DEFAULT_DIR "/usr/share/fonts/truetype/dejavu"
#define FONT_MAX_PX 2048 /* largest em size accepted, px */
#define FONT_MAX_DEPTH 2 /* scripts, plus scripts inside scripts; deeper is an error */

static const char *const font_file_names[2] = {"DejaVuSans.ttf", "DejaVuSans-Bold.ttf"};

/* One cached glyph: key, unhinted advance and the coverage bitmap (pixels owned). */
typedef struct CacheEntry {
    int used;
    int face;
    unsigned glyph;
    int px;
    long adv26; /* advance in 26.6 px */
    GlyphBitmap bm;
    unsigned char *pixels;
} CacheEntry;

struct Font {
    FT_Library lib;
    FT_Face face[2];
    unsigned char *data[2]; /* font file bytes, must outlive the faces */
    size_t data_size[2];
    int cur_px[2];     /* pixel size currently set on each face, 0 = none */
    CacheEntry *slots; /* open-addressing hash table, cap a power of two */
    size_t cap, count;
    char fingerprint[256];
};

/* A non-NULL buffer for empty bitmaps (space), so callers never see NULL. */
static const unsigned char empty_pixel[1] = {0};

/* ---- opening and closing ---------------------------------------------------------------- */

/* 64-bit FNV-1a digest of a byte string. */
static uint64_t fnv1a64(const unsigned char *p, size_t n)
{
    uint64_t h = 0xcbf29ce484222325ull;
    for (size_t i = 0; i < n; i++) {
        h ^= p[i];
        h *= 0x100000001b3ull;
    }
    return h;
}

/* Read a whole file into a malloc'd buffer. Returns 0 or a negative errno. */
static int read_file(const char *path, unsigned char **data, size_t *size)
{
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return errno ? -errno : -ENOENT;
    int rc = 0;
    long n = -1;
    if (fseek(fp, 0, SEEK_END) == 0)
        n = ftell(fp);
    if (n <= 0 || fseek(fp, 0, SEEK_SET) != 0) {
        fclose(fp);
        return -EIO;
    }
    *data = malloc((size_t)n);
    if (!*data) {
        rc = -ENOMEM;
    } else if (fread(*data, 1, (size_t)n, fp) != (size_t)n) {
        free(*data);
        *data = NULL;
        rc = -EIO;
    }
    fclose(fp);
    *size = (size_t)n;
    return rc;
}

/* Load face i from `dir` into f. */
static int open_face(Font *f, int i, const char *dir, char *err, size_t errsz)
{
    char path[1024];
    int len = snprintf(path, sizeof path, "%s/%s", dir, font_file_names[i]);
    if (len < 0 || (size_t)len >= sizeof path) {
        snprintf(err, errsz, "font: directory name too long: %s", dir);
        return -ENAMETOOLONG;
    }
    int rc = read_file(path, &f->data[i], &f->data_size[i]);
    if (rc < 0) {
        snprintf(err, errsz, "font: cannot read %s: %s", path, strerror(-rc));
        return rc;
    }
    FT_Error fe = FT_New_Memory_Face(f->lib, f->data[i], (FT_Long)f->data_size[i], 0, &f->face[i]);
    if (fe || !FT_IS_SCALABLE(f->face[i])) {
        snprintf(err, errsz, "font: %s is not a scalable font (FreeType error %d)", path, fe);
        return -EINVAL;
    }
    return 0;
}

/* Fill f->fingerprint from the FreeType version, the load flags and the file digests. */
static void make_fingerprint(Font *f)
{
    FT_Int major = 0, minor = 0, patch = 0;
    FT_Library_Version(f->lib, &major, &minor, &patch);
    snprintf(f->fingerprint, sizeof f->fingerprint, "freetype %d.%d.%d %s; %s %016llx; %s %016llx",
             (int)major, (int)minor, (int)patch, FONT_LOAD_FLAGS_NAME, font_file_names[0],
             (unsigned long long)fnv1a64(f->data[0], f->data_size[0]), font_file_names[1],
             (unsigned long long)fnv1a64(f->data[1], f->data_size[1]));
}

int font_open(Font **out, const char *dir, char *err, size_t errsz)
{
    if (!err)
        errsz = 0; /* snprintf(NULL, 0, ...) only measures */
    if (errsz)
        err[0] = '\0';
    if (!out)
        return -EINVAL;
    *out = NULL;
    if (!dir)
        dir = getenv("MECHANIM_FONT_DIR");
    if (!dir || !*dir)
        dir = FONT_DEFAULT_DIR;
    Font *f = calloc(1, sizeof *f);
    if (!f) {
        snprintf(err, errsz, "font: out of memory");
        return -ENOMEM;
    }
    int rc = 0;
    if (FT_Init_FreeType(&f->lib)) {
        snprintf(err, errsz, "font: FreeType initialisation failed");
        rc = -EIO;
        goto error;
    }
    for (int i = 0; i < 2 && rc == 0; i++)
        rc = open_face(f, i, dir, err, errsz);
    if (rc < 0)
        goto error;
    make_fingerprint(f);
    *out = f;
    return 0;
error:
    font_close(&f);
    return rc;
}

void font_close(Font **pf)
{
    if (!pf || !*pf)
        return;
    Font *f = *pf;
    for (size_t i = 0; i < f->cap; i++)
        free(f->slots[i].pixels);
    free(f->slots);
    for (int i = 0; i < 2; i++) {
        if (f->face[i])
            FT_Done_Face(f->face[i]);
        free(f->data[i]);
    }
    if (f->lib)
        FT_Done_FreeType(f->lib);
    free(f);
    *pf = NULL;
}

const char *font_fingerprint(const Font *f)
{
    return f ? f->fingerprint : "";
}

/* ---- the glyph cache -------------------------------------------------------------------- */

/* Hash of a cache key (FNV-1a over the three fields). */
static size_t key_hash(int face, unsigned glyph, int px)
{
    uint32_t k[3] = {(uint32_t)face, (uint32_t)glyph, (uint32_t)px};
    return (size_t)fnv1a64((const unsigned char *)k, sizeof k);
}

/* The slot holding the key, or the empty slot where it belongs. cap must be > count. */
static CacheEntry *cache_slot(CacheEntry *slots, size_t cap, int face, unsigned glyph, int px)
{
    size_t i = key_hash(face, glyph, px) & (cap - 1);
    while (slots[i].used &&
           !(slots[i].face == face && slots[i].glyph == glyph && slots[i].px == px))
        i = (i + 1) & (cap - 1);
    return &slots[i];
}

/* Keep the table at most half full. Entries move, their pixel buffers do not. */
static int cache_reserve(Font *f)
{
    if ((f->count + 1) * 2 <= f->cap)
        return 0;
    size_t ncap = f->cap ? f->cap * 2 : 256;
    CacheEntry *ns = calloc(ncap, sizeof *ns);
    if (!ns)
        return -ENOMEM;
    for (size_t i = 0; i < f->cap; i++) {
        const CacheEntry *e = &f->slots[i];
        if (e->used)
            *cache_slot(ns, ncap, e->face, e->glyph, e->px) = *e;
    }
    free(f->slots);
    f->slots = ns;
    f->cap = ncap;
    return 0;
}

/* Make `px` the active size of face i. */
static int set_px(Font *f, int i, int px)
{
    if (f->cur_px[i] == px)
        return 0;
    if (FT_Set_Pixel_Sizes(f->face[i], 0, (FT_UInt)px))
        return -EIO;
    f->cur_px[i] = px;
    return 0;
}

/* Copy a rendered FreeType bitmap into e (tight rows, top-down). */
static int copy_bitmap(const FT_GlyphSlot slot, CacheEntry *e)
{
    const FT_Bitmap *b = &slot->bitmap;
    e->bm.width = (int)b->width;
    e->bm.rows = (int)b->rows;
    e->bm.pitch = (int)b->width;
    e->bm.left = slot->bitmap_left;
    e->bm.top = slot->bitmap_top;
    e->bm.buffer = empty_pixel;
    if (b->width == 0 || b->rows == 0)
        return 0;
    if (b->pixel_mode != FT_PIXEL_MODE_GRAY || b->num_grays != 256)
        return -EIO;
    e->pixels = malloc((size_t)b->width * b->rows);
    if (!e->pixels)
        return -ENOMEM;
    /* a negative pitch means FreeType stored the rows bottom-up */
    for (unsigned r = 0; r < b->rows; r++) {
        const unsigned char *src =
            b->pitch >= 0 ? b->buffer + (size_t)r * (unsigned)b->pitch
                          : b->buffer + (size_t)(b->rows - 1 - r) * (unsigned)(-b->pitch);
        memcpy(e->pixels + (size_t)r * b->width, src, b->width);
    }
    e->bm.buffer = e->pixels;
    return 0;
}

/* Rasterise one glyph into a fresh entry. */
static int load_entry(Font *f, int face, unsigned glyph, int px, CacheEntry *e)
{
    memset(e, 0, sizeof *e);
    if (set_px(f, face, px) < 0)
        return -EIO;
    FT_Face fc = f->face[face];
    if (FT_Load_Glyph(fc, glyph, FONT_LOAD_FLAGS) ||
        FT_Render_Glyph(fc->glyph, FT_RENDER_MODE_LIGHT))
        return -EIO;
    /* linearHoriAdvance is the unhinted advance in 16.16 px; keep 26.6 */
    e->adv26 = (long)((fc->glyph->linearHoriAdvance + 512) >> 10);
    e->used = 1;
    e->face = face;
    e->glyph = glyph;
    e->px = px;
    return copy_bitmap(fc->glyph, e);
}

/* Find or create the cache entry of a glyph. The pointer is valid until the next call. */
static int cache_get(Font *f, int face, unsigned glyph, int px, const CacheEntry **out)
{
    if (cache_reserve(f) < 0)
        return -ENOMEM;
    CacheEntry *slot = cache_slot(f->slots, f->cap, face, glyph, px);
    if (!slot->used) {
        CacheEntry e;
        int rc = load_entry(f, face, glyph, px, &e);
        if (rc < 0) {
            free(e.pixels);
            return rc;
        }
        *slot = e;
        f->count++;
    }
    *out = slot;
    return 0;
}

int font_glyph(Font *f, int face, unsigned glyph, int pixel_size, GlyphBitmap *out)
{
    if (!f || !out || face < 0 || face > 1 || pixel_size < 1 || pixel_size > FONT_MAX_PX ||
        glyph >= (unsigned)f->face[face]->num_glyphs)
        return -EINVAL;
    const CacheEntry *e;
    int rc = cache_get(f, face, glyph, pixel_size, &e);
    if (rc < 0)
        return rc;
    *out = e->bm;
    return 0;
}

/* ---- markup ----------------------------------------------------------------------------- */

typedef struct Escape {
    const char *name;
    uint32_t cp;
} Escape;

/* TeX control words and their code points (TeX's shapes: \phi is U+03D5, \varphi U+03C6). */
static const Escape escapes[] = {
    {"alpha", 0x3B1},      {"beta", 0x3B2},       {"gamma", 0x3B3},    {"delta", 0x3B4},
    {"epsilon", 0x3F5},    {"varepsilon", 0x3B5}, {"zeta", 0x3B6},     {"eta", 0x3B7},
    {"theta", 0x3B8},      {"vartheta", 0x3D1},   {"iota", 0x3B9},     {"kappa", 0x3BA},
    {"lambda", 0x3BB},     {"mu", 0x3BC},         {"nu", 0x3BD},       {"xi", 0x3BE},
    {"omicron", 0x3BF},    {"pi", 0x3C0},         {"varpi", 0x3D6},    {"rho", 0x3C1},
    {"varrho", 0x3F1},     {"sigma", 0x3C3},      {"varsigma", 0x3C2}, {"tau", 0x3C4},
    {"upsilon", 0x3C5},    {"phi", 0x3D5},        {"varphi", 0x3C6},   {"chi", 0x3C7},
    {"psi", 0x3C8},        {"omega", 0x3C9},      {"Gamma", 0x393},    {"Delta", 0x394},
    {"Theta", 0x398},      {"Lambda", 0x39B},     {"Xi", 0x39E},       {"Pi", 0x3A0},
    {"Sigma", 0x3A3},      {"Upsilon", 0x3A5},    {"Phi", 0x3A6},      {"Psi", 0x3A8},
    {"Omega", 0x3A9},      {"cdot", 0x22C5},      {"times", 0xD7},     {"deg", 0xB0},
    {"pm", 0xB1},          {"mp", 0x2213},        {"approx", 0x2248},  {"infty", 0x221E},
    {"partial", 0x2202},   {"sqrt", 0x221A},      {"nabla", 0x2207},   {"hbar", 0x210F},
    {"leq", 0x2264},       {"le", 0x2264},        {"geq", 0x2265},     {"ge", 0x2265},
    {"neq", 0x2260},       {"ne", 0x2260},        {"to", 0x2192},      {"rightarrow", 0x2192},
    {"leftarrow", 0x2190}, {"propto", 0x221D},    {"sim", 0x223C},     {"ldots", 0x2026},
    {"prime", 0x2032},     {"minus", 0x2212},
};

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

/* Parse the escape after a backslash (at *s) into a code point. */
static int read_escape(const char **s, uint32_t *cp)
{
    const char *p = *s;
    size_t n = 0;
    while ((p[n] >= 'a' && p[n] <= 'z') || (p[n] >= 'A' && p[n] <= 'Z'))
        n++;
    if (n == 0) {
        /* a control symbol: one literal punctuation character */
        if (!*p || !strchr("\\{}_^ ", *p))
            return -EINVAL;
        *cp = (unsigned char)*p;
        *s = p + 1;
        return 0;
    }
    for (size_t i = 0; i < sizeof escapes / sizeof escapes[0]; i++) {
        if (strlen(escapes[i].name) == n && memcmp(escapes[i].name, p, n) == 0) {
            *cp = escapes[i].cp;
            *s = p + n;
            return 0;
        }
    }
    return -EINVAL;
}

/* `prev` values that are no character: the start of a group, the start of a script group. */
enum { PREV_GROUP_START = 0, PREV_SCRIPT_START = 1 };

/* The true-minus rule for a '-' at s: it starts a number after `prev` (a group start, space,
 * '(', '=', '[' or ','), it stands alone between spaces, or it opens a script group ("e^{-x}"). */
static int is_true_minus(uint32_t prev, const char *s)
{
    char next = s[1];
    if (prev == PREV_SCRIPT_START)
        return 1;
    int starts_number = (next >= '0' && next <= '9') || next == '.';
    if (starts_number && (prev == 0 || (prev < 0x80 && strchr(" (=[,", (int)prev))))
        return 1;
    return prev == ' ' && next == ' ';
}

/* ---- layout ----------------------------------------------------------------------------- */

/* The state of one font_layout call. */
typedef struct Lay {
    Font *f;
    int face; /* requested face */
    GlyphPlacement *g;
    int n, cap;
    long pen;  /* pen x, 26.6 px */
    int khave; /* a previous glyph is there to kern against */
    int kface, kpx;
    unsigned kglyph;
    int ink;             /* some glyph had ink */
    int ascent, descent; /* px, from the bitmaps */
} Lay;

/* Round a 26.6 value to whole pixels (half up, also for negative values). */
static long round26(long v)
{
    long q = v / 64, r = v % 64;
    if (r < 0) {
        q--;
        r += 64;
    }
    return q + (r >= 32);
}

/* The glyph for cp: the requested face, else the other one; -ENOENT when neither has it. */
static int find_glyph(const Font *f, int want, uint32_t cp, int *face, unsigned *glyph)
{
    for (int k = 0; k < 2; k++) {
        int i = k ? 1 - want : want;
        FT_UInt gi = FT_Get_Char_Index(f->face[i], cp);
        if (gi) {
            *face = i;
            *glyph = gi;
            return 0;
        }
    }
    return -ENOENT;
}

/* Kerning between the previous glyph and `glyph` (26.6 px), 0 where there is none. */
static long kern26(Lay *L, int face, unsigned glyph, int px)
{
    FT_Face fc = L->f->face[face];
    if (!L->khave || L->kface != face || L->kpx != px || !FT_HAS_KERNING(fc))
        return 0;
    FT_Vector k = {0, 0};
    if (set_px(L->f, face, px) < 0 || FT_Get_Kerning(fc, L->kglyph, glyph, FT_KERNING_UNFITTED, &k))
        return 0;
    return (long)k.x;
}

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

/* Set code point cp at em size px on baseline y (px, y down) at the pen, and advance. */
static int place(Lay *L, uint32_t cp, int px, int y)
{
    int face;
    unsigned gi;
    int rc = find_glyph(L->f, L->face, cp, &face, &gi);
    const CacheEntry *e;
    if (rc < 0 || (rc = cache_get(L->f, face, gi, px, &e)) < 0)
        return rc;
    long adv = e->adv26;
    GlyphBitmap bm = e->bm;
    L->pen += kern26(L, face, gi, px);
    long x = round26(L->pen);
    GlyphPlacement gp = {
        .cp = cp, .face = face, .glyph = gi, .pixel_size = px, .x = (float)x, .y = (float)y};
    if ((rc = push_glyph(L, gp)) < 0)
        return rc;
    L->pen += adv;
    L->khave = 1;
    L->kface = face;
    L->kpx = px;
    L->kglyph = gi;
    /* the ink box, from the bitmap that the renderer will draw */
    if (bm.width > 0 && bm.rows > 0) {
        int top = bm.top - y, bottom = bm.rows - bm.top + y;
        L->ascent = L->ink && L->ascent > top ? L->ascent : top;
        L->descent = L->ink && L->descent > bottom ? L->descent : bottom;
        L->ink = 1;
    }
    return 0;
}

static int parse_seq(Lay *L, const char **s, int depth, int px, int y, int braced, uint32_t prev);

/* Read one atom (escape, '-' or UTF-8 character) at *s into a code point. */
static int read_atom(const char **s, uint32_t prev, int lone_script, uint32_t *cp)
{
    const char *p = *s;
    if (*p == '\\') {
        *s = p + 1;
        return read_escape(s, cp);
    }
    if (*p == '-') {
        *cp = lone_script || is_true_minus(prev, p) ? 0x2212 : '-';
        *s = p + 1;
        return 0;
    }
    if ((unsigned char)*p < 0x20 || *p == 0x7F)
        return -EINVAL; /* control characters (newline, tab) are not supported */
    return utf8_next(s, cp);
}

/* The argument of _ or ^: a braced group or one atom, at depth `depth`. */
static int parse_script_arg(Lay *L, const char **s, int depth, int px, int y)
{
    if (**s == '{') {
        (*s)++;
        return parse_seq(L, s, depth, px, y, 1, PREV_SCRIPT_START);
    }
    if (!**s || strchr("}_^", **s))
        return -EINVAL;
    uint32_t cp;
    int rc = read_atom(s, 0, 1, &cp);
    return rc < 0 ? rc : place(L, cp, px, y);
}

/* A subscript, a superscript, or a pair of them stacked at the same x, after a base. */
static int parse_scripts(Lay *L, const char **s, int depth, int px, int y)
{
    if (depth >= FONT_MAX_DEPTH)
        return -EINVAL;
    int spx = (px * 7 + 5) / 10 > 0 ? (px * 7 + 5) / 10 : 1;
    long start = L->pen, end = L->pen;
    int seen[2] = {0, 0};
    while (**s == '_' || **s == '^') {
        int sup = **s == '^';
        if (seen[sup]++)
            return -EINVAL; /* a double subscript or superscript */
        (*s)++;
        /* subscript 0.2 em down, superscript 0.4 em up, in the base's em, whole pixels */
        int sy = sup ? y - (px * 4 + 5) / 10 : y + (px * 2 + 5) / 10;
        L->pen = start;
        L->khave = 0;
        int rc = parse_script_arg(L, s, depth + 1, spx, sy);
        if (rc < 0)
            return rc;
        end = L->pen > end ? L->pen : end;
    }
    L->pen = end;
    L->khave = 0;
    return 0;
}

/* Lay out a sequence up to the end of the string, or up to its '}' when braced. `prev` is the
 * previous source character as the minus rule sees it, PREV_* at the start of a group. */
static int parse_seq(Lay *L, const char **s, int depth, int px, int y, int braced, uint32_t prev)
{
    for (;;) {
        char c = **s;
        int rc = 0;
        if (c == '\0' || c == '}') {
            if ((c == '}') != (braced != 0))
                return -EINVAL; /* unbalanced braces */
            *s += c == '}';
            return 0;
        }
        if (c == '{') {
            (*s)++;
            rc = parse_seq(L, s, depth, px, y, 1, PREV_GROUP_START);
            prev = '}';
        } else if (c == '_' || c == '^') {
            rc = parse_scripts(L, s, depth, px, y);
            prev = (uint32_t)c;
        } else {
            uint32_t cp = 0;
            rc = read_atom(s, prev, 0, &cp);
            if (rc == 0)
                rc = place(L, cp, px, y);
            prev = c == '\\' ? cp : (uint32_t)(unsigned char)c;
        }
        if (rc < 0)
            return rc;
    }
}

int font_layout(Font *f, const char *markup, float size_px, int face, TextLayout *out)
{
    if (!out)
        return -EINVAL;
    memset(out, 0, sizeof *out);
    if (!f || !markup || face < 0 || face > 1 || !(size_px >= 0.5f && size_px <= FONT_MAX_PX))
        return -EINVAL;
    Lay L;
    memset(&L, 0, sizeof L);
    L.f = f;
    L.face = face;
    int px = (int)(size_px + 0.5f);
    const char *s = markup;
    int rc = parse_seq(&L, &s, 0, px, 0, 0, PREV_GROUP_START);
    if (rc < 0) {
        free(L.g);
        return rc;
    }
    out->glyphs = L.g;
    out->n = L.n;
    out->width = (float)round26(L.pen);
    out->ascent = L.ascent > 0 ? (float)L.ascent : 0.0f;
    out->descent = L.descent > 0 ? (float)L.descent : 0.0f;
    return 0;
}

void font_layout_free(TextLayout *l)
{
    if (!l)
        return;
    free(l->glyphs);
    memset(l, 0, sizeof *l);
}
