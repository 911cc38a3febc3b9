/* boxes.c - rectangle geometry over draw-list items (see boxes.h). */
#include "visual/boxes.h"

#include <math.h>

int boxes_clip_segment(Vec2 a, Vec2 b, Rect r, float *u0, float *u1)
{
    float t0 = 0, t1 = 1, dx = b.x - a.x, dy = b.y - a.y;
    float p[4] = {-dx, dx, -dy, dy}, q[4] = {a.x - r.x0, r.x1 - a.x, a.y - r.y0, r.y1 - a.y};
    for (int i = 0; i < 4; i++) {
        if (p[i] == 0) {
            if (q[i] < 0)
                return 0;
            continue;
        }
        float u = q[i] / p[i];
        if (p[i] < 0)
            t0 = fmaxf(t0, u);
        else
            t1 = fminf(t1, u);
        if (t0 > t1)
            return 0;
    }
    *u0 = t0, *u1 = t1;
    return 1;
}

int boxes_segment_hits(Vec2 a, Vec2 b, Rect r)
{
    /* most segments of a figure lie wholly to one side of a box: the cheap answer first */
    if ((a.x < r.x0 && b.x < r.x0) || (a.x > r.x1 && b.x > r.x1) || (a.y < r.y0 && b.y < r.y0) ||
        (a.y > r.y1 && b.y > r.y1))
        return 0;
    float u0, u1;
    return boxes_clip_segment(a, b, r, &u0, &u1);
}

float boxes_overlap(Rect a, Rect b)
{
    float w = fminf(a.x1, b.x1) - fmaxf(a.x0, b.x0), h = fminf(a.y1, b.y1) - fmaxf(a.y0, b.y0);
    return w > 0 && h > 0 ? w * h : 0;
}

Rect boxes_of_points(const DrawList *dl, const DrawItem *it)
{
    Rect b = {INFINITY, INFINITY, -INFINITY, -INFINITY};
    for (int k = 0; k < it->count; k++) {
        Vec2 v = dl->pts[it->first + k];
        b.x0 = fminf(b.x0, v.x), b.y0 = fminf(b.y0, v.y);
        b.x1 = fmaxf(b.x1, v.x), b.y1 = fmaxf(b.y1, v.y);
    }
    return b;
}

int boxes_disc_hits(const DrawItem *d, Rect r)
{
    Vec2 c = d->center;
    float nx = fmaxf(r.x0, fminf(c.x, r.x1)) - c.x, ny = fmaxf(r.y0, fminf(c.y, r.y1)) - c.y;
    float fx = fmaxf(fabsf(r.x0 - c.x), fabsf(r.x1 - c.x));
    float fy = fmaxf(fabsf(r.y0 - c.y), fabsf(r.y1 - c.y));
    float near = sqrtf(nx * nx + ny * ny), far = sqrtf(fx * fx + fy * fy);
    float half = 0.5f * d->width;
    if (d->color.a >= 0.25f && near <= d->radius + half)
        return 1;
    return d->width > 0 && d->color2.a > 0 && near <= d->radius + half && far >= d->radius - half;
}
