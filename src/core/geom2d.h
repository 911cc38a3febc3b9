/* geom2d.h - plain 2-D values shared by the scene model (src/scene) and the visual stage
 * (src/visual): a point, a colour and where a point sits on a text's box. Values only, no
 * functions, so both stages can include it without depending on each other. */
#ifndef MECHANIM_GEOM2D_H
#define MECHANIM_GEOM2D_H

/* A point or a vector in device pixels (origin top-left, y down) unless a field says else. */
typedef struct Vec2 {
    float x, y;
} Vec2;

/* Straight-alpha colour, each channel 0..1 (sRGB-encoded values, blended as stored). */
typedef struct Color {
    float r, g, b, a;
} Color;

/* Where an anchor point sits on a text's box: one horizontal part | one vertical part. */
enum {
    ANCHOR_LEFT = 0,
    ANCHOR_HCENTER = 1,
    ANCHOR_RIGHT = 2,
    ANCHOR_BASELINE = 0,
    ANCHOR_TOP = 4,
    ANCHOR_VCENTER = 8,
    ANCHOR_BOTTOM = 12,
};

/* pi, as strict C11 has no M_PI. */
#define GEOM2D_PI 3.14159265358979323846

#endif
