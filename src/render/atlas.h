/* atlas.h - the CPU side of the renderer's glyph atlas: a one-channel coverage image with
 * shelf packing and a cache keyed by (face, glyph, pixel size). No GL here: the renderer uploads
 * the rows that changed (dirty_y0..dirty_y1) or the whole image after it grew. */
#ifndef MECHANIM_ATLAS_H
#define MECHANIM_ATLAS_H

#include <stdint.h>

#include "text/font.h"

/* Where one glyph's bitmap sits in the atlas, plus its bearing (see GlyphBitmap). */
typedef struct AtlasGlyph {
    int x, y;      /* top-left texel of the bitmap in the atlas */
    int w, h;      /* bitmap size in texels; 0 for blank glyphs (space) */
    int left, top; /* bitmap offset from the pen position, as in GlyphBitmap */
} AtlasGlyph;

typedef struct AtlasSlot AtlasSlot; /* private hash table entry */

/* A plain struct owned by its user: atlas_init, then atlas_free. */
typedef struct Atlas {
    int width, height; /* texels; height doubles when full, up to max_height */
    int max_height;    /* texels */
    uint8_t *pixels;   /* width * height coverage bytes, top row first, zero outside glyphs */
    int shelf_x, shelf_y, shelf_h; /* the packer's current shelf */
    int dirty_y0, dirty_y1; /* rows [y0, y1) changed since atlas_mark_clean; y0 >= y1: none */
    int resized;            /* 1 when the size changed since atlas_mark_clean */
    AtlasSlot *slots;       /* open-addressing table */
    int n_slots, n_used;
} Atlas;

/* Start an empty width x height atlas that may grow to width x max_height. Returns 0 or
 * -ENOMEM / -EINVAL. */
int atlas_init(Atlas *a, int width, int height, int max_height);

/* Free the pixels and the table and zero the struct. Safe on a zeroed struct. */
void atlas_free(Atlas *a);

/* Find glyph (face, glyph, pixel_size, sub-pixel phase sub) or rasterise it with font_glyph_at
 * and pack it (with a 1-texel zero border). Returns 0, a font_glyph_at error, -ENOMEM, or
 * -ENOSPC when the atlas cannot grow any further. */
int atlas_get(Atlas *a, Font *font, int face, unsigned glyph, int pixel_size, int sub,
              AtlasGlyph *out);

/* The atlas texel that is always fully covered (rules are drawn with it), reserved by
 * atlas_init: its top-left corner. */
void atlas_solid_texel(const Atlas *a, int *x, int *y);

/* Forget the dirty rows and the resized flag (after an upload). */
void atlas_mark_clean(Atlas *a);

#endif
