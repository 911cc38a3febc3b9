/* drawlist.h - the plain-data picture handed from the visual stage to the renderer.
 * Everything is in device pixels of the output image: origin at the top-left corner, x to the
 * right, y down. No GL here: a draw list can be built, dumped and hashed without a context.
 * Items are drawn in order (painter's algorithm) over the background colour. */
#ifndef MECHANIM_DRAWLIST_H
#define MECHANIM_DRAWLIST_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "core/geom2d.h" /* Vec2, Color, ANCHOR_* */

/* Axis-aligned rectangle in pixels: x0 <= x < x1, y0 <= y < y1. */
typedef struct Rect {
    float x0, y0, x1, y1;
} Rect;

typedef enum DrawKind {
    DRAW_POLYLINE, /* open stroke through pts[first..first+count), round joins and caps */
    DRAW_POLYGON,  /* filled convex polygon pts[first..first+count), antialiased edges */
    DRAW_DISC,     /* filled circle at center/radius, optional outline of `width` in `color2` */
    DRAW_ARROW,    /* stroke from pts[first] to pts[first+1] with a filled head at the end */
    DRAW_TEXT,     /* label markup text+text_off at `center`, see TextAnchor */
} DrawKind;

enum { FONT_REGULAR = 0, FONT_BOLD = 1 };

/* One item. Fields a kind does not use are zero. */
typedef struct DrawItem {
    DrawKind kind;
    int clip;        /* index into DrawList.clips, or -1 for no clipping */
    Color color;     /* stroke colour (polyline, arrow, text), fill colour (polygon, disc) */
    Color color2;    /* disc outline colour */
    float width;     /* stroke width in px (polyline, arrow, disc outline; 0 = no outline) */
    float dash_on;   /* dash length in px along the stroke; 0 = solid line */
    float dash_off;  /* gap length in px */
    int first;       /* first point in DrawList.pts (polyline, polygon, arrow) */
    int count;       /* number of points */
    int alpha_first; /* -1, or first entry in DrawList.alphas: per-point alpha multipliers
                        (polyline only; count entries), used for fading trails */
    Vec2 center;     /* disc centre; text anchor point */
    float radius;    /* disc radius in px; arrow head length in px */
    int text_off;    /* offset of the NUL-terminated label markup in DrawList.text */
    float size;      /* text size in px (the em size) */
    int anchor;      /* text: ANCHOR_* horizontal | vertical */
    int font;        /* text: FONT_REGULAR or FONT_BOLD */
    float angle;     /* text rotation in degrees, counter-clockwise on screen (90 = reads up) */
} DrawItem;

/* The list owns all its arrays; create with drawlist_init, release with drawlist_free. */
typedef struct DrawList {
    int width, height; /* output size in px */
    Color background;
    DrawItem *items;
    int n_items, cap_items;
    Vec2 *pts;
    int n_pts, cap_pts;
    float *alphas;
    int n_alphas, cap_alphas;
    char *text;
    int n_text, cap_text;
    Rect *clips;
    int n_clips, cap_clips;
    int oom; /* set when an allocation failed; later adds are ignored */
} DrawList;

/* Start an empty list for a width x height picture. */
void drawlist_init(DrawList *dl, int width, int height, Color background);
/* Free the arrays and zero the struct. */
void drawlist_free(DrawList *dl);
/* Drop all items but keep the allocations (for the next frame). */
void drawlist_clear(DrawList *dl);

/* Register a clip rectangle; returns its index for DrawItem.clip. */
int drawlist_add_clip(DrawList *dl, Rect r);

/* Stroke style for polylines and arrows. */
typedef struct Stroke {
    Color color;
    float width;    /* px */
    float dash_on;  /* px, 0 = solid */
    float dash_off; /* px */
    int clip;       /* clip index or -1 */
} Stroke;

/* Append a polyline of n points (copied). alphas may be NULL (all 1) or hold n multipliers.
 * Returns the item index or -1 (n < 2 or out of memory). */
int drawlist_polyline(DrawList *dl, const Vec2 *p, const float *alphas, int n, Stroke s);
/* Append a filled convex polygon (n >= 3 points, copied). */
int drawlist_polygon(DrawList *dl, const Vec2 *p, int n, Color fill, int clip);
/* Append a disc; outline_width 0 draws no outline. */
int drawlist_disc(DrawList *dl, Vec2 c, float radius, Color fill, Color outline,
                  float outline_width, int clip);
/* Append an arrow from a to b with a head of length head_px. */
int drawlist_arrow(DrawList *dl, Vec2 a, Vec2 b, float head_px, Stroke s);
/* Append a label (markup copied, see text/font.h). */
int drawlist_text(DrawList *dl, const char *markup, Vec2 at, float size_px, int anchor, int font,
                  float angle_deg, Color color, int clip);

/* Write a readable dump of the list (one item a line) to a caller-owned FILE*. */
void drawlist_dump(const DrawList *dl, FILE *out);

/* A 64-bit FNV-1a digest of the list's content, for tests without a GL context. */
uint64_t drawlist_digest(const DrawList *dl);

#endif
