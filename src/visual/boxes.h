/* boxes.h - rectangle geometry over draw-list items, shared by legend placement (place.c)
 * and the layout lint (lint.c): whether a segment crosses a box or a box a disc's ink, how much
 * two boxes overlap, the box of an item's points. */
#ifndef MECHANIM_BOXES_H
#define MECHANIM_BOXES_H

#include "visual/drawlist.h"

/* Clip segment ab to rectangle r (Liang-Barsky): the parameters u0 <= u1 in [0, 1] of its part
 * inside (a + u (b - a)); 0 when no part is inside. */
int boxes_clip_segment(Vec2 a, Vec2 b, Rect r, float *u0, float *u1);

/* Whether segment ab crosses or touches rectangle r (Liang-Barsky clipping). */
int boxes_segment_hits(Vec2 a, Vec2 b, Rect r);

/* The area of the intersection of a and b (0 when they do not meet). */
float boxes_overlap(Rect a, Rect b);

/* The bounding box of item it's points in dl (polylines, polygons, arrows). */
Rect boxes_of_points(const DrawList *dl, const DrawItem *it);

/* Whether rectangle r meets the ink of disc item d: its outline ring, and its inside when the
 * fill is at least a quarter opaque (a paler tint is a background that text reads on). */
int boxes_disc_hits(const DrawItem *d, Rect r);

#endif
