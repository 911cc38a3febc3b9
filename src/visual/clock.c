/* clock.c - the clock of an animation: "t = 1.25 s" in the corner of the canvas with the
 * least under it, on every frame (not on stills), unless the scene turns it off ([time]
 * clock = no) or one of its labels shows t already (its own clock). The corner (or, where
 * every corner holds something, a place along an edge) is chosen once, from the still with its
 * legends and labels placed, so the clock never jumps. */
#include "visual/boxes.h"
#include "visual/figure_int.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The clock's size, em, and how far from the canvas's edges it sits. */
#define CLOCK_EM 0.95f
#define CLOCK_INSET_EM 0.6f
/* Places along each edge tried when every corner is taken. */
#define CLOCK_EDGE_PLACES 7

/* Decimals that show the time without a wall of digits: whole seconds over a span of 100 or
 * more, tenths over 10 or more, else hundredths. */
static int clock_decimals(const Scene *s)
{
    double span = s->t1 - s->t0;
    return span >= 100 ? 0 : span >= 10 ? 1 : 2;
}

void clock_text(const Figure *f, double t, char *buf, size_t n)
{
    const Scene *s = f->s;
    /* a true minus before the time of a scene that starts before 0 */
    char num[48];
    snprintf(num, sizeof num, "%.*f", clock_decimals(s), fabs(t));
    int zero = strtod(num, NULL) == 0; /* -0.004 s shows as 0.0 s, without a sign */
    snprintf(buf, n, "t = %s%s %s", t < 0 && !zero ? "\xe2\x88\x92" : "", num, s->time_unit);
}

/* How much of the still's ink and text a clock box r would cover. */
static double cover(const DrawList *dl, Rect r, float em)
{
    double s = 0;
    for (int i = 0; i < dl->n_items; i++) {
        const DrawItem *it = &dl->items[i];
        if (it->role == ROLE_GRID)
            continue;
        switch (it->kind) {
        case DRAW_POLYLINE:
        case DRAW_ARROW:
            for (int k = 0; k + 1 < it->count; k++)
                s += boxes_segment_hits(dl->pts[it->first + k], dl->pts[it->first + k + 1], r);
            break;
        case DRAW_POLYGON: s += boxes_overlap(boxes_of_points(dl, it), r) / (em * em); break;
        case DRAW_DISC: s += boxes_disc_hits(it, r) ? 20 : 0; break;
        case DRAW_TEXT: s += 40 * boxes_overlap(it->box.bounds, r) / (em * em); break;
        }
    }
    return s;
}

static int wants_clock(const Scene *s)
{
    if (!s->clock)
        return 0;
    for (int i = 0; i < s->n_labels; i++)
        if (s->labels[i].shows_time)
            return 0;
    return 1;
}

int clock_prepare(Figure *f)
{
    f->has_clock = 0;
    if (!wants_clock(f->s))
        return 0;
    char widest[64];
    clock_text(f, fabs(f->s->t1) > fabs(f->s->t0) ? f->s->t1 : f->s->t0, widest, sizeof widest);
    float size = figure_text_px(CLOCK_EM * f->fs), w = 1.1f * figure_text_width(f, widest, size);
    float h = figure_text_height(f, widest, size), m = CLOCK_INSET_EM * f->fs;
    DrawList dl;
    drawlist_init(&dl, f->width, f->height, f->s->background);
    int rc = figure_frame(f, f->s->t1, 1, &dl);
    /* the corners, top left, top right, bottom left, bottom right (ties go in that order),
     * then along the top and bottom edges and down the sides: a small canvas may have text
     * in every corner */
    double best = INFINITY;
    for (int c = 0; rc == 0 && c < 4 + 4 * CLOCK_EDGE_PLACES; c++) {
        int right, bottom;
        float x0, y0;
        if (c < 4) {
            right = c & 1, bottom = c >> 1;
            x0 = right ? f->width - m - w : m, y0 = bottom ? f->height - m - h : m;
        } else {
            int e = (c - 4) / CLOCK_EDGE_PLACES, k = (c - 4) % CLOCK_EDGE_PLACES;
            float a = (k + 1.0f) / (CLOCK_EDGE_PLACES + 1.0f);
            right = e == 3, bottom = e == 1;
            x0 = e < 2 ? m + a * (f->width - 2 * m - w) : right ? f->width - m - w : m;
            y0 = e < 2 ? (bottom ? f->height - m - h : m) : m + a * (f->height - 2 * m - h);
        }
        Rect r = {x0, y0, x0 + w, y0 + h};
        double sc = cover(&dl, (Rect){r.x0 - 0.3f * f->fs, r.y0 - 0.3f * f->fs,
                                      r.x1 + 0.3f * f->fs, r.y1 + 0.3f * f->fs},
                          f->fs);
        if (sc < best) {
            best = sc;
            f->clock_at = (Vec2){right ? r.x1 : r.x0, bottom ? r.y1 : r.y0};
            f->clock_anchor = (right ? ANCHOR_RIGHT : ANCHOR_LEFT) | (bottom ? ANCHOR_BOTTOM : ANCHOR_TOP);
        }
    }
    drawlist_free(&dl);
    if (rc < 0)
        return rc;
    f->has_clock = 1, f->clock_size = size;
    return 0;
}

void clock_draw(const Figure *f, double t, DrawList *dl)
{
    if (!f->has_clock)
        return;
    char text[96];
    clock_text(f, t, text, sizeof text);
    drawlist_set_role(dl, ROLE_LABEL);
    drawlist_text(dl, f->font, text, f->clock_at, f->clock_size, f->clock_anchor, FONT_REGULAR, 0,
                  f->theme->ink, -1);
}
