/* phase_stream.c - the flow of a phase portrait as evenly spaced streamlines ([panel] field =
 * streamlines), after Jobard and Lefer (1997): seeds on a grid over the window, each traced
 * forward and backward along the system's right-hand side as the panel shows it (phase_plane.c)
 * until it leaves the window, meets an equilibrium, turns back, or comes closer than half the
 * spacing to a line already drawn (or to itself, a closed orbit); a seed closer than the
 * spacing to a line is skipped, and a line shorter than the spacing is dropped; a line that
 * comes round to its seed is closed there. The lines are
 * traced in pixels, so their spacing is even on the screen whatever the axes' units; each
 * carries one arrowhead at its middle, the way the flow goes. */
#include "visual/figure_int.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Spacing of the lines (em), the closest a line may come to another (of the spacing) and the
 * tracing step (of the spacing). */
#define STREAM_SEP_EM 2.2
#define STREAM_TEST 0.5
#define STREAM_STEP 0.15

/* The lines' points so far, in pixels from the axes' lower-left corner (y up), hashed into
 * square cells of the spacing. */
typedef struct Tracer {
    PhasePlane *pl;
    const PanelState *p;
    double kx, ky, w, h; /* px per data unit; the axes' size in px */
    double sep, step, ref;
    int gx, gy;
    int *head;            /* each cell's last point, -1 */
    int *next, *line, *seq; /* per point: the cell's point before it; its line; its step */
    double *x, *y;
    char *alive;          /* per line: kept (1) or dropped (0) */
    int n, cap, n_lines, cap_lines;
} Tracer;

/* The flow's direction at pixel point (X, Y) as a unit vector; 0 where it has none (an
 * equilibrium, a singularity). */
static int direction(const Tracer *t, double X, double Y, double d[2])
{
    double s[2], v[2];
    phase_plane_state(t->pl, t->p->xlo + X / t->kx, t->p->ylo + Y / t->ky, s);
    phase_plane_flow(t->pl, s, v);
    double vx = v[0] * t->kx, vy = v[1] * t->ky, sp = hypot(vx, vy);
    if (!isfinite(sp) || !(sp > 1e-6 * t->ref))
        return 0;
    d[0] = vx / sp, d[1] = vy / sp;
    return 1;
}

static int cell_of(const Tracer *t, double X, double Y)
{
    int i = (int)(X / t->sep), j = (int)(Y / t->sep);
    i = i < 0 ? 0 : i >= t->gx ? t->gx - 1 : i;
    j = j < 0 ? 0 : j >= t->gy ? t->gy - 1 : j;
    return j * t->gx + i;
}

/* Whether a kept point lies within r of (X, Y): of another line, or of line `line` more than
 * `gap` steps from step `seq` (its own far part: the line has come round). */
static int near(const Tracer *t, double X, double Y, double r, int line, int seq, int gap)
{
    int ci = (int)(X / t->sep), cj = (int)(Y / t->sep);
    for (int j = cj - 1; j <= cj + 1; j++)
        for (int i = ci - 1; i <= ci + 1; i++) {
            if (i < 0 || j < 0 || i >= t->gx || j >= t->gy)
                continue;
            for (int k = t->head[j * t->gx + i]; k >= 0; k = t->next[k]) {
                if (!t->alive[t->line[k]] ||
                    (t->line[k] == line && abs(t->seq[k] - seq) <= gap))
                    continue;
                if (hypot(t->x[k] - X, t->y[k] - Y) < r)
                    return 1;
            }
        }
    return 0;
}

/* *p resized to cap elements of size bytes; 0, or -ENOMEM leaving *p as it was. */
static int resize(void **p, int cap, size_t size)
{
    void *q = realloc(*p, (size_t)cap * size);
    if (!q)
        return -ENOMEM;
    *p = q;
    return 0;
}

static int add_point(Tracer *t, double X, double Y, int line, int seq)
{
    if (t->n == t->cap) {
        int cap = t->cap ? 2 * t->cap : 4096;
        if (resize((void **)&t->next, cap, sizeof *t->next) ||
            resize((void **)&t->line, cap, sizeof *t->line) ||
            resize((void **)&t->seq, cap, sizeof *t->seq) ||
            resize((void **)&t->x, cap, sizeof *t->x) || resize((void **)&t->y, cap, sizeof *t->y))
            return -ENOMEM;
        t->cap = cap;
    }
    int c = cell_of(t, X, Y), k = t->n++;
    t->x[k] = X, t->y[k] = Y, t->line[k] = line, t->seq[k] = seq;
    t->next[k] = t->head[c], t->head[c] = k;
    return 0;
}

/* Trace line `line` from (X, Y) one way (sign +1 along the flow, -1 against it), adding its
 * points; their count. */
static int trace_one_way(Tracer *t, double X, double Y, int sign, int line)
{
    int steps = 0, max = (int)(8 * (t->w + t->h) / t->step), gap = (int)(3 * t->sep / t->step);
    double h = t->step, test = STREAM_TEST * t->sep;
    while (steps < max) {
        double d1[2], d2[2];
        if (!direction(t, X, Y, d1) ||
            !direction(t, X + 0.5 * sign * h * d1[0], Y + 0.5 * sign * h * d1[1], d2) ||
            d1[0] * d2[0] + d1[1] * d2[1] < 0)
            break; /* an equilibrium, or the flow turning back on itself */
        double nx = X + sign * h * d2[0], ny = Y + sign * h * d2[1];
        if (nx < 0 || ny < 0 || nx > t->w || ny > t->h)
            break;
        int seq = sign * (steps + 1);
        if (near(t, nx, ny, test, line, seq, gap))
            break;
        if (add_point(t, nx, ny, line, seq) < 0)
            return -ENOMEM;
        X = nx, Y = ny, steps++;
    }
    return steps;
}

/* Trace a line from seed (X, Y); kept in `out` (data coordinates, along the flow) when it is
 * at least a spacing long. */
static int trace_line(Tracer *t, double X, double Y, ContourLines *out)
{
    if (t->n_lines == t->cap_lines) {
        int cap = t->cap_lines ? 2 * t->cap_lines : 256;
        char *a = realloc(t->alive, (size_t)cap);
        if (!a)
            return -ENOMEM;
        t->alive = a, t->cap_lines = cap;
    }
    int line = t->n_lines++, first = t->n;
    t->alive[line] = 1;
    int rc = add_point(t, X, Y, line, 0);
    int fwd = rc < 0 ? rc : trace_one_way(t, X, Y, 1, line);
    if (fwd < 0)
        return -ENOMEM;
    /* a closed orbit: the line came round to its seed, so it closes there and needs no
     * backward half */
    int last = first + fwd, closed = fwd * t->step > 3 * t->sep &&
                                     hypot(t->x[last] - X, t->y[last] - Y) < 1.5 * STREAM_TEST * t->sep;
    int back = closed ? 0 : trace_one_way(t, X, Y, -1, line);
    if (back < 0)
        return -ENOMEM;
    int n = 1 + fwd + back + closed;
    if ((n - 1) * t->step < t->sep) {
        t->alive[line] = 0;
        return 0;
    }
    /* the points went in as seed, forward, backward: out in the flow's order */
    double *xs = malloc((size_t)n * sizeof *xs), *ys = malloc((size_t)n * sizeof *ys);
    if (!xs || !ys) {
        free(xs), free(ys);
        return -ENOMEM;
    }
    int k = 0;
    for (int i = first + 1 + fwd + back - 1; i >= first + 1 + fwd; i--, k++)
        xs[k] = t->x[i], ys[k] = t->y[i];
    for (int i = first; i <= first + fwd; i++, k++)
        xs[k] = t->x[i], ys[k] = t->y[i];
    if (closed)
        xs[k] = X, ys[k] = Y;
    for (int i = 0; i < n; i++)
        xs[i] = t->p->xlo + xs[i] / t->kx, ys[i] = t->p->ylo + ys[i] / t->ky;
    rc = contour_add_line(out, xs, ys, n, 0, closed);
    free(xs), free(ys);
    return rc;
}

/* The reference speed in px/s: the largest over a coarse grid, so that "no direction" means
 * slow against the whole window. */
static double reference(const Tracer *t)
{
    double ref = 0;
    for (int j = 0; j < 9; j++)
        for (int i = 0; i < 9; i++) {
            double s[2], v[2];
            phase_plane_state(t->pl, t->p->xlo + (i + 0.5) / 9 * (t->p->xhi - t->p->xlo),
                              t->p->ylo + (j + 0.5) / 9 * (t->p->yhi - t->p->ylo), s);
            phase_plane_flow(t->pl, s, v);
            double sp = hypot(v[0] * t->kx, v[1] * t->ky);
            if (isfinite(sp))
                ref = fmax(ref, sp);
        }
    return ref;
}

int phase_stream_trace(PhasePlane *pl, const PanelState *p, ContourLines *out)
{
    const Figure *f = pl->f;
    Tracer t = {.pl = pl, .p = p};
    t.w = p->axes.x1 - p->axes.x0, t.h = p->axes.y1 - p->axes.y0;
    t.kx = t.w / (p->xhi - p->xlo), t.ky = t.h / (p->yhi - p->ylo);
    t.sep = STREAM_SEP_EM * f->fs, t.step = STREAM_STEP * t.sep;
    t.gx = (int)ceil(t.w / t.sep) + 1, t.gy = (int)ceil(t.h / t.sep) + 1;
    t.ref = reference(&t);
    if (!(t.ref > 0) || !(t.w > 0) || !(t.h > 0))
        return 0;
    t.head = malloc((size_t)t.gx * (size_t)t.gy * sizeof *t.head);
    if (!t.head)
        return -ENOMEM;
    for (int i = 0; i < t.gx * t.gy; i++)
        t.head[i] = -1;
    int rc = 0;
    /* seeds on the spacing's grid, then on the grid between */
    for (int pass = 0; pass < 2 && rc == 0; pass++) {
        double off = pass ? 0.5 : 0.25;
        for (double Y = off * t.sep; rc == 0 && Y < t.h; Y += t.sep)
            for (double X = off * t.sep; rc == 0 && X < t.w; X += t.sep)
                if (!near(&t, X, Y, t.sep, -1, 0, 0))
                    rc = trace_line(&t, X, Y, out);
    }
    free(t.head), free(t.next), free(t.line), free(t.seq), free(t.x), free(t.y), free(t.alive);
    return rc;
}

void phase_stream_draw(const Figure *f, const PanelState *p, Color c, const Rect *keep, int n_keep,
                       int clip, DrawList *dl)
{
    const ContourLines *s = &p->streams;
    float w = fmaxf(1.0f, f->u);
    for (int k = 0; k < s->n; k++) {
        int n = s->count[k], first = s->first[k];
        Vec2 *pts = malloc((size_t)n * sizeof *pts);
        float *len = malloc((size_t)n * sizeof *len);
        if (!pts || !len) {
            free(pts), free(len);
            return;
        }
        for (int i = 0; i < n; i++) {
            pts[i] = panel_map(p, s->x[first + i], s->y[first + i]);
            len[i] = i ? len[i - 1] + hypotf(pts[i].x - pts[i - 1].x, pts[i].y - pts[i - 1].y) : 0;
        }
        /* the line in pieces between the boxes it must leave clear (labels, the legend) */
        int from = 0;
        for (int i = 0; i <= n; i++) {
            int hidden = 0;
            for (int q = 0; i < n && q < n_keep && !hidden; q++)
                hidden = pts[i].x > keep[q].x0 && pts[i].x < keep[q].x1 && pts[i].y > keep[q].y0 &&
                         pts[i].y < keep[q].y1;
            if (i == n || hidden) {
                if (i - from >= 2)
                    drawlist_polyline(dl, pts + from, NULL, i - from,
                                      (Stroke){.color = c, .width = w, .clip = clip});
                from = i + 1;
            }
        }
        /* one arrowhead at the middle, where the line is straightest to read */
        int m = 0;
        while (m + 1 < n && len[m] < 0.5f * len[n - 1])
            m++;
        if (m > 0 && m < n) {
            Vec2 a = pts[m - 1], b = pts[m];
            float dx = b.x - a.x, dy = b.y - a.y, d = hypotf(dx, dy);
            int hidden = 0;
            for (int q = 0; q < n_keep && !hidden; q++)
                hidden = b.x > keep[q].x0 - f->fs && b.x < keep[q].x1 + f->fs &&
                         b.y > keep[q].y0 - f->fs && b.y < keep[q].y1 + f->fs;
            if (d > 0 && !hidden) {
                dx /= d, dy /= d;
                float head = 0.5f * f->fs, half = 0.42f * head;
                Vec2 tip = {b.x + dx * 0.5f * head, b.y + dy * 0.5f * head};
                Vec2 base = {tip.x - dx * head, tip.y - dy * head};
                Vec2 tri[3] = {tip, {base.x - dy * half, base.y + dx * half},
                               {base.x + dy * half, base.y - dx * half}};
                drawlist_polygon(dl, tri, 3, c, clip);
            }
        }
        free(pts), free(len);
    }
}
