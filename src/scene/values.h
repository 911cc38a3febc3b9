/* values.h - parsing of the non-expression value forms of scene files: lists, sizes, colours,
 * booleans, anchors. Pure functions on strings. */
#ifndef MECHANIM_VALUES_H
#define MECHANIM_VALUES_H

#include "core/geom2d.h" /* Color, ANCHOR_* */

#define VALUES_ITEM_MAX 256

/* Split `s` at top-level commas (not inside parentheses) into at most `max` trimmed items.
 * Returns the item count, or -1 when there are more than max items or an item is too long. */
int values_split(const char *s, char items[][VALUES_ITEM_MAX], int max);

/* "1280x720" -> 1280, 720. Returns 0 or -1. */
int values_size(const char *s, int *w, int *h);

/* A colour: a palette name (blue orange green vermillion purple sky yellow black grey white),
 * "C0".."C7" (palette index), "#rrggbb" or "#rrggbbaa". Returns 0 or -1. */
int values_color(const char *s, Color *c);

/* yes/no/on/off/true/false/1/0. Returns 0 or 1, or -1 when it is none of them. */
int values_bool(const char *s);

/* "left top", "center", "right bottom"... -> ANCHOR_* flags. Returns 0 or -1. */
int values_anchor(const char *s, int *anchor);

/* The Okabe-Ito colour-blind-safe palette: blue, orange, green, vermillion, purple, sky,
 * yellow, black (index modulo 8). */
Color values_palette(int i);

/* The order in which families without a colour, and the runs of `color = cycle`, take the
 * palette: blue, orange, green, purple, black, vermillion, sky, yellow (index modulo 8). Its
 * first five are told apart by the layout lint's thresholds (visual/lint.h) in normal vision and
 * as dichromats see them; vermillion, sky and yellow each come after a colour too close to them. */
Color values_cycle(int i);

#endif
