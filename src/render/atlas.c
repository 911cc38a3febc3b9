/* atlas.c - glyph cache and shelf packer for the text atlas.
 * Glyphs are packed left to right on shelves as tall as their tallest glyph; a full atlas
 * doubles its height (the cached positions stay valid, texture coordinates are in texels). */
#include "render/atlas.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

struct AtlasSlot {
    int used;
    int face, pixel_size; /* pixel_size: px * FONT_SUBPX + phase */
    unsigned glyph;
    AtlasGlyph g;
};

int atlas_init(Atlas *a, int width, int height, int max_height)
{
    memset(a, 0, sizeof *a);
    if (width <= 0 || height <= 0 || max_height < height)
        return -EINVAL;
    a->pixels = calloc((size_t)width * (size_t)height, 1);
    a->n_slots = 256;
    a->slots = calloc((size_t)a->n_slots, sizeof *a->slots);
    if (!a->pixels || !a->slots) {
        atlas_free(a);
        return -ENOMEM;
    }
    a->width = width;
    a->height = height;
    a->max_height = max_height;
    a->resized = 1;
    /* one fully covered texel for rules, inside a 1-texel zero border */
    a->pixels[(size_t)width + 1] = 255;
    a->shelf_x = 3;
    a->shelf_h = 3;
    return 0;
}

void atlas_solid_texel(const Atlas *a, int *x, int *y)
{
    (void)a;
    *x = 1;
    *y = 1;
}

void atlas_free(Atlas *a)
{
    free(a->pixels);
    free(a->slots);
    memset(a, 0, sizeof *a);
}

void atlas_mark_clean(Atlas *a)
{
    a->dirty_y0 = a->dirty_y1 = 0;
    a->resized = 0;
}

static unsigned slot_hash(int face, unsigned glyph, int pixel_size)
{
    unsigned h = 2166136261u;
    h = (h ^ (unsigned)face) * 16777619u;
    h = (h ^ glyph) * 16777619u;
    h = (h ^ (unsigned)pixel_size) * 16777619u;
    return h ^ (h >> 15);
}

/* The slot holding the key, or the empty slot where it would go. n_slots is a power of two. */
static AtlasSlot *slot_find(AtlasSlot *slots, int n_slots, int face, unsigned glyph, int px)
{
    unsigned mask = (unsigned)n_slots - 1;
    for (unsigned i = slot_hash(face, glyph, px) & mask;; i = (i + 1) & mask) {
        AtlasSlot *s = &slots[i];
        if (!s->used || (s->face == face && s->glyph == glyph && s->pixel_size == px))
            return s;
    }
}

/* Double the table when it is half full. */
static int table_grow(Atlas *a)
{
    if (2 * (a->n_used + 1) <= a->n_slots)
        return 0;
    int n = 2 * a->n_slots;
    AtlasSlot *slots = calloc((size_t)n, sizeof *slots);
    if (!slots)
        return -ENOMEM;
    for (int i = 0; i < a->n_slots; i++) {
        const AtlasSlot *s = &a->slots[i];
        if (s->used)
            *slot_find(slots, n, s->face, s->glyph, s->pixel_size) = *s;
    }
    free(a->slots);
    a->slots = slots;
    a->n_slots = n;
    return 0;
}

/* Double the image height, keeping the packed rows. */
static int image_grow(Atlas *a)
{
    if (2 * a->height > a->max_height)
        return -ENOSPC;
    size_t old = (size_t)a->width * (size_t)a->height;
    uint8_t *p = realloc(a->pixels, 2 * old);
    if (!p)
        return -ENOMEM;
    memset(p + old, 0, old);
    a->pixels = p;
    a->height *= 2;
    a->resized = 1;
    return 0;
}

/* Reserve a w x h box (border included) on a shelf; grows the image if needed. */
static int pack_box(Atlas *a, int w, int h, int *x, int *y)
{
    if (w > a->width)
        return -ENOSPC;
    if (a->shelf_x + w > a->width) {
        a->shelf_y += a->shelf_h;
        a->shelf_x = a->shelf_h = 0;
    }
    while (a->shelf_y + h > a->height) {
        int rc = image_grow(a);
        if (rc < 0)
            return rc;
    }
    *x = a->shelf_x;
    *y = a->shelf_y;
    a->shelf_x += w;
    if (h > a->shelf_h)
        a->shelf_h = h;
    return 0;
}

/* Copy a bitmap into the atlas at (x, y) and extend the dirty rows. */
static void blit(Atlas *a, const GlyphBitmap *bm, int x, int y)
{
    for (int r = 0; r < bm->rows; r++)
        memcpy(a->pixels + (size_t)(y + r) * (size_t)a->width + (size_t)x,
               bm->buffer + (size_t)r * (size_t)bm->pitch, (size_t)bm->width);
    if (a->dirty_y0 >= a->dirty_y1) {
        a->dirty_y0 = y;
        a->dirty_y1 = y + bm->rows;
    } else {
        a->dirty_y0 = y < a->dirty_y0 ? y : a->dirty_y0;
        a->dirty_y1 = y + bm->rows > a->dirty_y1 ? y + bm->rows : a->dirty_y1;
    }
}

/* Rasterise a glyph at phase sub and pack it into g. */
static int add_glyph(Atlas *a, Font *font, int face, unsigned glyph, int px, int sub,
                     AtlasGlyph *g)
{
    GlyphBitmap bm;
    int rc = font_glyph_at(font, face, glyph, px, sub, &bm);
    if (rc < 0)
        return rc;
    memset(g, 0, sizeof *g);
    g->left = bm.left;
    g->top = bm.top;
    if (bm.width <= 0 || bm.rows <= 0 || !bm.buffer)
        return 0;
    int bx, by;
    rc = pack_box(a, bm.width + 2, bm.rows + 2, &bx, &by);
    if (rc < 0)
        return rc;
    g->x = bx + 1;
    g->y = by + 1;
    g->w = bm.width;
    g->h = bm.rows;
    blit(a, &bm, g->x, g->y);
    return 0;
}

int atlas_get(Atlas *a, Font *font, int face, unsigned glyph, int pixel_size, int sub,
              AtlasGlyph *out)
{
    if (sub < 0 || sub >= FONT_SUBPX)
        return -EINVAL;
    /* the key's size carries the phase */
    int key = pixel_size * FONT_SUBPX + sub;
    AtlasSlot *s = slot_find(a->slots, a->n_slots, face, glyph, key);
    if (s->used) {
        *out = s->g;
        return 0;
    }
    int rc = table_grow(a);
    if (rc < 0)
        return rc;
    s = slot_find(a->slots, a->n_slots, face, glyph, key);
    rc = add_glyph(a, font, face, glyph, pixel_size, sub, &s->g);
    if (rc < 0)
        return rc;
    s->used = 1;
    s->face = face;
    s->glyph = glyph;
    s->pixel_size = key;
    a->n_used++;
    *out = s->g;
    return 0;
}
