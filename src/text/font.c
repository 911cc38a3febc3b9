/* font.c - FreeType faces (DejaVu Sans and Latin Modern Roman, upright/italic, regular/bold),
 * glyph metrics, kerning, and a cache of 8-bit coverage bitmaps keyed by (face, glyph, pixel
 * size, quarter-pixel phase). The markup typesetter lives in font_layout.c. */
#include "text/font.h"

#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h> /* access */

#include <math.h> /* tan: italic slant */

#include <ft2build.h> /* FreeType's include-path bootstrap */
#include FT_FREETYPE_H
#include FT_OUTLINE_H   /* FT_Outline_Translate: sub-pixel phases */
#include FT_TRUETYPE_TABLES_H /* the post table: italic angle */

/* Hinting: FreeType's auto-hinter in light mode. It snaps stems and the x-height/baseline to the
 * pixel grid vertically only, so 10-20 px labels get crisp baselines and evenly dark horizontal
 * strokes without the horizontal distortion (and changed spacing) of full hinting; unhinted
 * outlines look noticeably blurrier at these sizes. Forcing the auto-hinter makes the choice
 * independent of the font's own bytecode. Advances come from the unhinted outline
 * (linearHoriAdvance), and since light hinting leaves x alone, glyphs can sit at fractional pen
 * positions: each bitmap is rendered at one of FONT_SUBPX phases (quarter pixels). */
#define FONT_LOAD_FLAGS (FT_LOAD_TARGET_LIGHT | FT_LOAD_FORCE_AUTOHINT | FT_LOAD_NO_BITMAP)
#define FONT_LOAD_FLAGS_NAME "light-autohint subpx4"
#define FONT_DEFAULT_DIR "/usr/share/fonts/truetype/dejavu"
#define FONT_SERIF_DIR "/usr/share/texmf/fonts/opentype/public/lm" /* Debian's fonts-lmodern */
#define FONT_MAX_PX 2048 /* largest em size accepted, px */

/* The files of the faces, by face index (FONT_FACE_* bits); the first four are required. */
static const char *const font_file_names[FONT_NFACES] = {
    "DejaVuSans.ttf",        "DejaVuSans-Bold.ttf",      "DejaVuSans-Oblique.ttf",
    "DejaVuSans-BoldOblique.ttf", "lmroman10-regular.otf", "lmroman10-bold.otf",
    "lmroman10-italic.otf",  "lmroman10-bolditalic.otf"};

/* One cached glyph: key, unhinted advance and the coverage bitmap (pixels owned). */
typedef struct CacheEntry {
    int used;
    int face;
    unsigned glyph;
    int px;
    int sub;    /* phase: the outline was moved right by sub / FONT_SUBPX px */
    long adv26; /* advance in 26.6 px */
    GlyphBitmap bm;
    unsigned char *pixels;
} CacheEntry;

/* Only the upright faces are opened with the font; the italic and serif faces are opened the
 * first time text asks for them (most figures use two or three of the eight), and the
 * fingerprint, which digests every file, is made the first time it is asked for. Both are
 * caches, not part of the font's value: the const functions below may fill them. */
struct Font {
    FT_Library lib;
    char dir[1024];            /* where the DejaVu faces are */
    int tried[FONT_NFACES];    /* 1: face i was opened, or its file could not be */
    FT_Face face[FONT_NFACES]; /* NULL for a face not opened or whose file is not installed */
    unsigned char *data[FONT_NFACES]; /* font file bytes, must outlive the faces */
    size_t data_size[FONT_NFACES];
    int cur_px[FONT_NFACES]; /* pixel size currently set on each face, 0 = none */
    CacheEntry *slots; /* open-addressing hash table, cap a power of two */
    size_t cap, count;
    char fingerprint[640];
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

/* Fill f->fingerprint from the FreeType version, the load flags and every file's digest. */
static void make_fingerprint(Font *f)
{
    FT_Int major = 0, minor = 0, patch = 0;
    FT_Library_Version(f->lib, &major, &minor, &patch);
    size_t n = (size_t)snprintf(f->fingerprint, sizeof f->fingerprint, "freetype %d.%d.%d %s",
                                (int)major, (int)minor, (int)patch, FONT_LOAD_FLAGS_NAME);
    for (int i = 0; i < FONT_NFACES && n < sizeof f->fingerprint; i++) {
        if (f->face[i])
            n += (size_t)snprintf(f->fingerprint + n, sizeof f->fingerprint - n, "; %s %016llx",
                                  font_file_names[i],
                                  (unsigned long long)fnv1a64(f->data[i], f->data_size[i]));
        else
            n += (size_t)snprintf(f->fingerprint + n, sizeof f->fingerprint - n, "; %s absent",
                                  font_file_names[i]);
    }
}

/* Open face i (once): the DejaVu faces from f->dir, the serif ones from
 * $MECHANIM_SERIF_FONT_DIR or FONT_SERIF_DIR. A face whose file cannot be read stays NULL
 * (text in it then fails with -ENOENT). */
static void load_face(Font *f, int i)
{
    if (f->tried[i])
        return;
    f->tried[i] = 1;
    const char *dir = f->dir;
    if (i >= FONT_FACE_SERIF) {
        dir = getenv("MECHANIM_SERIF_FONT_DIR");
        if (!dir || !*dir)
            dir = FONT_SERIF_DIR;
    }
    char ignored[256];
    if (open_face(f, i, dir, ignored, sizeof ignored) < 0) {
        if (f->face[i])
            FT_Done_Face(f->face[i]);
        f->face[i] = NULL;
        free(f->data[i]);
        f->data[i] = NULL;
    }
}

/* Face i, opened on first use (see struct Font); NULL when it is not installed. */
static FT_Face face_of(const Font *cf, int i)
{
    Font *f = (Font *)cf; /* the face table is a cache (struct Font) */
    load_face(f, i);
    return f->face[i];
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
    if (snprintf(f->dir, sizeof f->dir, "%s", dir) >= (int)sizeof f->dir) {
        snprintf(err, errsz, "font: directory name too long: %s", dir);
        rc = -ENAMETOOLONG;
        goto error;
    }
    /* the upright faces now; the italic ones are required too, but opened on first use */
    for (int i = 0; i < FONT_FACE_ITALIC && rc == 0; i++) {
        rc = open_face(f, i, dir, err, errsz);
        f->tried[i] = 1;
    }
    for (int i = FONT_FACE_ITALIC; i < FONT_FACE_SERIF && rc == 0; i++) {
        char path[1100];
        snprintf(path, sizeof path, "%s/%s", dir, font_file_names[i]);
        if (access(path, R_OK) < 0) {
            rc = -errno;
            snprintf(err, errsz, "font: cannot read %s: %s", path, strerror(errno));
        }
    }
    if (rc < 0)
        goto error;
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
    for (int i = 0; i < FONT_NFACES; i++) {
        if (f->face[i])
            FT_Done_Face(f->face[i]);
        free(f->data[i]);
    }
    if (f->lib)
        FT_Done_FreeType(f->lib);
    free(f);
    *pf = NULL;
}

const char *font_fingerprint(const Font *cf)
{
    if (!cf)
        return "";
    Font *f = (Font *)cf; /* the fingerprint is a cache (struct Font) */
    if (!f->fingerprint[0]) {
        for (int i = 0; i < FONT_NFACES; i++)
            load_face(f, i);
        make_fingerprint(f);
    }
    return f->fingerprint;
}

/* ---- the glyph cache -------------------------------------------------------------------- */

/* Hash of a cache key (FNV-1a over the fields; px carries the phase as px * FONT_SUBPX + sub). */
static size_t key_hash(int face, unsigned glyph, int px)
{
    uint32_t k[3] = {(uint32_t)face, (uint32_t)glyph, (uint32_t)px};
    return (size_t)fnv1a64((const unsigned char *)k, sizeof k);
}

/* The slot holding the key (px: pixel size * FONT_SUBPX + phase), or the empty slot where it
 * belongs. cap must be > count. */
static CacheEntry *cache_slot(CacheEntry *slots, size_t cap, int face, unsigned glyph, int px)
{
    size_t i = key_hash(face, glyph, px) & (cap - 1);
    while (slots[i].used && !(slots[i].face == face && slots[i].glyph == glyph &&
                              slots[i].px * FONT_SUBPX + slots[i].sub == px))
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
            *cache_slot(ns, ncap, e->face, e->glyph, e->px * FONT_SUBPX + e->sub) = *e;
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
    if (FT_Set_Pixel_Sizes(face_of(f, i), 0, (FT_UInt)px))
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

/* Rasterise one glyph, its outline moved right by sub / FONT_SUBPX px, into a fresh entry. */
static int load_entry(Font *f, int face, unsigned glyph, int px, int sub, CacheEntry *e)
{
    memset(e, 0, sizeof *e);
    if (set_px(f, face, px) < 0)
        return -EIO;
    FT_Face fc = face_of(f, face);
    if (FT_Load_Glyph(fc, glyph, FONT_LOAD_FLAGS))
        return -EIO;
    if (sub && fc->glyph->format == FT_GLYPH_FORMAT_OUTLINE)
        FT_Outline_Translate(&fc->glyph->outline, 64 * sub / FONT_SUBPX, 0);
    if (FT_Render_Glyph(fc->glyph, FT_RENDER_MODE_LIGHT))
        return -EIO;
    /* linearHoriAdvance is the unhinted advance in 16.16 px; keep 26.6 */
    e->adv26 = (long)((fc->glyph->linearHoriAdvance + 512) >> 10);
    e->used = 1;
    e->face = face;
    e->glyph = glyph;
    e->px = px;
    e->sub = sub;
    return copy_bitmap(fc->glyph, e);
}

/* Find or create the cache entry of a glyph. The pointer is valid until the next call. */
static int cache_get(Font *f, int face, unsigned glyph, int px, int sub, const CacheEntry **out)
{
    if (cache_reserve(f) < 0)
        return -ENOMEM;
    CacheEntry *slot = cache_slot(f->slots, f->cap, face, glyph, px * FONT_SUBPX + sub);
    if (!slot->used) {
        CacheEntry e;
        int rc = load_entry(f, face, glyph, px, sub, &e);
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

/* Is (face, glyph, px) a valid key? */
static int valid_key(const Font *f, int face, unsigned glyph, int px)
{
    return f && face >= 0 && face < FONT_NFACES && face_of(f, face) && px >= 1 &&
           px <= FONT_MAX_PX && glyph < (unsigned)f->face[face]->num_glyphs;
}

int font_glyph_at(Font *f, int face, unsigned glyph, int pixel_size, int sub, GlyphBitmap *out)
{
    if (!out || !valid_key(f, face, glyph, pixel_size) || sub < 0 || sub >= FONT_SUBPX)
        return -EINVAL;
    const CacheEntry *e;
    int rc = cache_get(f, face, glyph, pixel_size, sub, &e);
    if (rc < 0)
        return rc;
    *out = e->bm;
    return 0;
}

int font_glyph(Font *f, int face, unsigned glyph, int pixel_size, GlyphBitmap *out)
{
    return font_glyph_at(f, face, glyph, pixel_size, 0, out);
}

/* ---- metrics for the typesetter ---------------------------------------------------------- */

int font_has_face(const Font *f, int face)
{
    return f && face >= 0 && face < FONT_NFACES && face_of(f, face) != NULL;
}

int font_char_index(const Font *f, int face, uint32_t cp, unsigned *glyph)
{
    if (!font_has_face(f, face))
        return -ENOENT;
    FT_UInt gi = FT_Get_Char_Index(f->face[face], cp);
    if (!gi)
        return -ENOENT;
    *glyph = gi;
    return 0;
}

int font_glyph_metrics(Font *f, int face, unsigned glyph, int pixel_size, FontGlyphMetrics *out)
{
    if (!out || !valid_key(f, face, glyph, pixel_size))
        return -EINVAL;
    const CacheEntry *e;
    int rc = cache_get(f, face, glyph, pixel_size, 0, &e);
    if (rc < 0)
        return rc;
    out->advance = (float)e->adv26 / 64.0f;
    out->ink = e->bm.width > 0 && e->bm.rows > 0;
    out->x0 = (float)e->bm.left;
    out->x1 = (float)(e->bm.left + e->bm.width);
    out->top = (float)e->bm.top;
    out->bottom = (float)(e->bm.top - e->bm.rows);
    return 0;
}

float font_kerning(Font *f, int face, unsigned left, unsigned right, int pixel_size)
{
    if (!valid_key(f, face, left, pixel_size) || !FT_HAS_KERNING(f->face[face]))
        return 0.0f;
    FT_Vector k = {0, 0};
    if (set_px(f, face, pixel_size) < 0 ||
        FT_Get_Kerning(f->face[face], left, right, FT_KERNING_UNFITTED, &k))
        return 0.0f;
    return (float)k.x / 64.0f;
}

int font_face_metrics(const Font *f, int face, float size_px, FontFaceMetrics *out)
{
    if (!out || !font_has_face(f, face))
        return -EINVAL;
    FT_Face fc = face_of(f, face);
    float em = (float)fc->units_per_EM;
    out->ascender = size_px * (float)fc->ascender / em;
    out->descender = -size_px * (float)fc->descender / em;
    float t = size_px * (float)fc->underline_thickness / em;
    out->rule = t > 0.0f ? t : 0.05f * size_px;
    /* the post table's italic angle is in degrees (16.16), negative for a rightward lean */
    const TT_Postscript *post = FT_Get_Sfnt_Table(fc, FT_SFNT_POST);
    double deg = post ? -(double)post->italicAngle / 65536.0 : 0.0;
    out->slant = (float)tan(deg * 3.14159265358979323846 / 180.0);
    return 0;
}

