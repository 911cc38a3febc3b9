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
    DRAW_TEXT,     /* label markup text+text_off at `center`, measured: see TextBox, DrawGlyph */
} DrawKind;

/* Text styles: FONT_REGULAR or FONT_BOLD, optionally | FONT_SERIF (Latin Modern instead of
 * DejaVu Sans); the same bits as text/font.h's FONT_FACE_*. Italics come from the markup. */
enum { FONT_REGULAR = 0, FONT_BOLD = 1, FONT_SERIF = 4 };

/* Text is laid out when it is added (drawlist_text), so the list carries measured text: a box per
 * item and positioned glyphs the renderer only rasterises. Both are in the text frame or derived
 * from it: origin at the anchor point (DrawItem.center), x along the reading direction, y down,
 * the whole turned counter-clockwise on screen by DrawItem.angle (see drawlist_text_axes). */

/* One positioned glyph of a text item: what the renderer needs to rasterise it through its glyph
 * atlas. Glyph indices are those of the Font the text was laid out with. */
typedef struct DrawGlyph {
    uint32_t cp;    /* the code point it sets (markup resolved: \theta gives U+03B8) */
    unsigned glyph; /* glyph index in `face` */
    int face;       /* the face that had the glyph: FONT_FACE_* bits of text/font.h */
    int pixel_size; /* em size it is rasterised at, px (sub/superscripts are smaller) */
    float x, y;     /* pen position (the glyph's origin on its baseline) in the text frame, px:
                       relative to the anchor point, with the anchor applied; x is sub-pixel
                       (the renderer draws the glyph's bitmap at the matching phase) */
} DrawGlyph;

/* A filled rectangle of a text item (fraction rule, vinculum) in the text frame, px. */
typedef struct DrawRule {
    float x, y; /* top-left corner relative to the anchor point, with the anchor applied */
    float w, h;
} DrawRule;

/* The measured box of a text item: advance width by ink ascent + descent around the main
 * baseline. Vertical anchors use the line box instead (the face's ascender and descender, or the
 * ink where it reaches further), so labels of one row share a baseline whatever their ink. A text that was not laid out has zero extents and every point at its anchor point. */
typedef struct TextBox {
    float width;   /* advance width along the reading direction, px */
    float ascent;  /* ink above the main baseline, px (>= 0) */
    float descent; /* ink below the main baseline, px (>= 0) */
    float line_ascent, line_descent; /* the line box the vertical anchors use, px (>= ink) */
    Vec2 baseline; /* the left end of the main baseline, device px */
    Vec2 top_left; /* the box's top-left corner (ascent above that end), device px */
    Rect bounds;   /* the axis-aligned device-px hull of the (turned) box */
} TextBox;

/* What an item is in the figure, so that placement (legend = best) and the layout lint can
 * tell data ink from the frame, a label from a tick. Painters set the list's current role
 * (drawlist_set_role) before they add items; every item takes it. */
typedef enum DrawRole {
    ROLE_OTHER,   /* not classified */
    ROLE_FRAME,   /* axes frame, ticks, tick labels, axis labels, scale bar */
    ROLE_GRID,    /* grid lines */
    ROLE_DATA,    /* the runs' curves and paths */
    ROLE_OVERLAY, /* closed-form and reference curves ([overlay.*]) */
    ROLE_MARK,    /* event marks, moving markers, bodies */
    ROLE_SHAPE,   /* the mechanism ([shape.*]) */
    ROLE_DECOR,   /* a system's stock decorations (the Sun, an incline, a pivot) */
    ROLE_LEGEND,  /* a legend's box, samples and texts */
    ROLE_LABEL,   /* free labels ([label.*]) */
    ROLE_TITLE,   /* the figure's and the panels' titles */
    ROLE_COUNT
} DrawRole;

/* One item. Fields a kind does not use are zero. */
typedef struct DrawItem {
    DrawKind kind;
    DrawRole role;   /* what it is (the list's role when it was added) */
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
    int font;        /* text: FONT_REGULAR or FONT_BOLD, | FONT_SERIF */
    float angle;     /* text rotation in degrees, counter-clockwise on screen (90 = reads up) */
    int glyph_first; /* text: first glyph in DrawList.glyphs */
    int glyph_count; /* text: number of glyphs (blanks such as spaces included) */
    int rule_first;  /* text: first rule in DrawList.rules */
    int rule_count;  /* text: number of rules */
    int text_error;  /* text: 0, or font_layout's negative code (bad markup -EINVAL, a character
                        no face has -ENOENT); such a text has no glyphs and a zero box */
    TextBox box;     /* text: the measured box */
} DrawItem;

/* The list owns all its arrays (plain data: items refer into them by index, nothing points into
 * a Font); create with drawlist_init, release with drawlist_free. */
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
    DrawGlyph *glyphs; /* the glyphs of all text items, each item's a contiguous run */
    int n_glyphs, cap_glyphs;
    DrawRule *rules; /* the rules of all text items, each item's a contiguous run */
    int n_rules, cap_rules;
    int font_family; /* 0 (sans) or FONT_SERIF: added to the face of every text item */
    int oom;         /* set when an allocation failed; later adds are ignored */
    DrawRole role;   /* the role the next items take (drawlist_set_role); cleared to OTHER */
} DrawList;

/* Start an empty list for a width x height picture. */
void drawlist_init(DrawList *dl, int width, int height, Color background);
/* Free the arrays and zero the struct. */
void drawlist_free(DrawList *dl);
/* Drop all items but keep the allocations (for the next frame). */
void drawlist_clear(DrawList *dl);

/* Set the role of the items added from now on. */
void drawlist_set_role(DrawList *dl, DrawRole role);
/* The name of a role ("data", "legend", ...), for dumps and lint messages. */
const char *drawlist_role_name(DrawRole role);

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
typedef struct Font Font; /* text/font.h: what drawlist_text lays text out with */

/* Append a label: the markup (see text/font_layout.h) is copied, laid out once with `font`
 * (borrowed, only during the call) at em size size_px in face FONT_REGULAR or FONT_BOLD (with
 * dl->font_family added), and its glyphs, rules and box are stored with `anchor` (ANCHOR_*) placing the box at `at`. A NULL font, or a size that is
 * not positive, leaves the text unmeasured (no glyphs, zero box); markup that does not lay out is
 * kept with its code in DrawItem.text_error. Returns the item index or -1 (out of memory). */
int drawlist_text(DrawList *dl, Font *font, const char *markup, Vec2 at, float size_px, int anchor,
                  int face, float angle_deg, Color color, int clip);

/* The text frame's unit axes for a rotation of angle_deg (counter-clockwise on screen): ex along
 * the reading direction, ey down the glyphs. Returns 1 when the angle is a whole number of
 * quarter turns (the axes are then exact), else 0. */
int drawlist_text_axes(float angle_deg, Vec2 *ex, Vec2 *ey);

/* Write a readable dump of the list (one item a line) to a caller-owned FILE*. */
void drawlist_dump(const DrawList *dl, FILE *out);

/* A 64-bit FNV-1a digest of the list's content, for tests without a GL context. */
uint64_t drawlist_digest(const DrawList *dl);

#endif
