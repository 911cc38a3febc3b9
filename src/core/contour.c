/* contour.c - marching squares with the segments joined into polylines (see contour.h).
 *
 * Each grid edge has an id: the horizontal edge from (i, j) to (i + 1, j) is
 * j * (nx - 1) + i, the vertical edge from (i, j) to (i, j + 1) comes after all of those at
 * n_h + j * nx + i. A cell's segments join two of its edges; the lines are walked from edge
 * to edge through the (at most two) segments on each. */
#include "core/contour.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct Grid {
    const double *z;
    int nx, ny, n_h; /* n_h: how many horizontal edges */
} Grid;

static double at(const Grid *g, int i, int j)
{
    return g->z[(size_t)j * (size_t)g->nx + (size_t)i];
}

static int edge_h(const Grid *g, int i, int j)
{
    return j * (g->nx - 1) + i;
}

static int edge_v(const Grid *g, int i, int j)
{
    return g->n_h + j * g->nx + i;
}

/* Where edge e crosses the level, in grid units. */
static void edge_point(const Grid *g, int e, double level, double *x, double *y)
{
    int i, j, di = 0, dj = 0;
    if (e < g->n_h)
        i = e % (g->nx - 1), j = e / (g->nx - 1), di = 1;
    else
        i = (e - g->n_h) % g->nx, j = (e - g->n_h) / g->nx, dj = 1;
    double za = at(g, i, j), zb = at(g, i + di, j + dj), u = (level - za) / (zb - za);
    u = u < 0 ? 0 : u > 1 ? 1 : u;
    *x = i + di * u, *y = j + dj * u;
}

/* The segments of cell (i, j) as pairs of edge ids into seg[]; returns how many (0 to 2). */
static int cell_segments(const Grid *g, int i, int j, double level, int seg[4])
{
    double a = at(g, i, j), b = at(g, i + 1, j), c = at(g, i + 1, j + 1), d = at(g, i, j + 1);
    if (!isfinite(a) || !isfinite(b) || !isfinite(c) || !isfinite(d))
        return 0;
    int ia = a >= level, ib = b >= level, ic = c >= level, id = d >= level;
    /* the cell's edges: bottom a-b, right b-c, top d-c, left a-d */
    int bottom = edge_h(g, i, j), top = edge_h(g, i, j + 1);
    int left = edge_v(g, i, j), right = edge_v(g, i + 1, j);
    int cut[4], n = 0;
    if (ia != ib)
        cut[n++] = bottom;
    if (ib != ic)
        cut[n++] = right;
    if (id != ic)
        cut[n++] = top;
    if (ia != id)
        cut[n++] = left;
    if (n == 2) {
        seg[0] = cut[0], seg[1] = cut[1];
        return 1;
    }
    if (n != 4)
        return 0;
    /* a saddle cell: a and c on one side, b and d on the other. The corners on the side of the
     * mean are joined through the middle; the other two are cut off, each by its own segment. */
    int centre = 0.25 * (a + b + c + d) >= level;
    if (centre == ia) { /* a and c joined: b and d cut off */
        seg[0] = bottom, seg[1] = right, seg[2] = top, seg[3] = left;
    } else { /* b and d joined: a and c cut off */
        seg[0] = bottom, seg[1] = left, seg[2] = right, seg[3] = top;
    }
    return 2;
}

/* The capacity that holds `need` items: cap, or doubled from it (64 at least). */
static int capacity(int cap, int need)
{
    int n = cap > 0 ? cap : 64;
    while (n < need)
        n *= 2;
    return n;
}

static int resize(void **p, int n, size_t size)
{
    void *q = realloc(*p, (size_t)n * size);
    if (!q)
        return -ENOMEM;
    *p = q;
    return 0;
}

/* Room in o for one more line of up to `pts` points. */
static int reserve(ContourLines *o, int pts)
{
    if (o->n + 1 > o->cap_lines) {
        int n = capacity(o->cap_lines, o->n + 1);
        if (resize((void **)&o->first, n, sizeof *o->first) ||
            resize((void **)&o->count, n, sizeof *o->count) ||
            resize((void **)&o->closed, n, sizeof *o->closed) ||
            resize((void **)&o->level, n, sizeof *o->level))
            return -ENOMEM;
        o->cap_lines = n;
    }
    if (o->n_pts + pts > o->cap_pts) {
        int n = capacity(o->cap_pts, o->n_pts + pts);
        if (resize((void **)&o->x, n, sizeof *o->x) || resize((void **)&o->y, n, sizeof *o->y))
            return -ENOMEM;
        o->cap_pts = n;
    }
    return 0;
}

/* The segment on edge e other than `from` that is not used yet, or -1. */
static int next_segment(const int *on_edge, const char *used, int e, int from)
{
    for (int k = 0; k < 2; k++) {
        int s = on_edge[2 * e + k];
        if (s >= 0 && s != from && !used[s])
            return s;
    }
    return -1;
}

/* Walk from segment s out through edge e, appending the edges reached to chain[*n...];
 * returns 1 when the walk came back to edge `stop` (a closed line). */
static int walk(const int *segs, const int *on_edge, char *used, int s, int e, int stop,
                int *chain, int *n)
{
    for (;;) {
        int t = next_segment(on_edge, used, e, s);
        if (t < 0)
            return 0;
        used[t] = 1;
        e = segs[2 * t] == e ? segs[2 * t + 1] : segs[2 * t];
        chain[(*n)++] = e;
        if (e == stop)
            return 1;
        s = t;
    }
}

int contour_trace(const double *z, int nx, int ny, double level, ContourLines *out)
{
    if (nx < 2 || ny < 2 || !isfinite(level))
        return 0;
    Grid g = {z, nx, ny, (nx - 1) * ny};
    int n_edges = g.n_h + nx * (ny - 1), n_segs = 0, cap = 0, rc = 0;
    int *segs = NULL, *on_edge = malloc((size_t)n_edges * 2 * sizeof *on_edge);
    if (!on_edge)
        return -ENOMEM;
    for (int e = 0; e < 2 * n_edges; e++)
        on_edge[e] = -1;
    for (int j = 0; j + 1 < ny; j++)
        for (int i = 0; i + 1 < nx; i++) {
            int seg[4], k = cell_segments(&g, i, j, level, seg);
            if (k && 2 * (n_segs + k) > cap) {
                cap = capacity(cap, 2 * (n_segs + k));
                if (resize((void **)&segs, cap, sizeof *segs)) {
                    free(on_edge), free(segs);
                    return -ENOMEM;
                }
            }
            for (int q = 0; q < k; q++, n_segs++) {
                for (int end = 0; end < 2; end++) {
                    int e = seg[2 * q + end];
                    segs[2 * n_segs + end] = e;
                    on_edge[2 * e + (on_edge[2 * e] >= 0)] = n_segs;
                }
            }
        }
    char *used = calloc((size_t)n_segs + 1, 1);
    int *fwd = malloc(((size_t)n_segs + 2) * sizeof *fwd);
    int *back = malloc(((size_t)n_segs + 2) * sizeof *back);
    if (!used || !fwd || !back)
        rc = -ENOMEM;
    for (int s = 0; !rc && s < n_segs; s++) {
        if (used[s])
            continue;
        used[s] = 1;
        int a = segs[2 * s], b = segs[2 * s + 1], nf = 0, nb = 0;
        fwd[nf++] = a, fwd[nf++] = b;
        int closed = walk(segs, on_edge, used, s, b, a, fwd, &nf);
        if (!closed)
            walk(segs, on_edge, used, s, a, -1, back, &nb);
        if ((rc = reserve(out, nf + nb)) < 0)
            break;
        int first = out->n_pts;
        for (int k = nb - 1; k >= 0; k--, out->n_pts++)
            edge_point(&g, back[k], level, &out->x[out->n_pts], &out->y[out->n_pts]);
        for (int k = 0; k < nf; k++, out->n_pts++)
            edge_point(&g, fwd[k], level, &out->x[out->n_pts], &out->y[out->n_pts]);
        out->first[out->n] = first, out->count[out->n] = out->n_pts - first;
        out->closed[out->n] = closed, out->level[out->n] = level;
        out->n++;
    }
    free(used), free(fwd), free(back), free(segs), free(on_edge);
    return rc;
}

int contour_add_line(ContourLines *out, const double *x, const double *y, int n, double level,
                     int closed)
{
    int rc = n > 0 ? reserve(out, n) : 0;
    if (rc < 0 || n <= 0)
        return rc;
    memcpy(out->x + out->n_pts, x, (size_t)n * sizeof *x);
    memcpy(out->y + out->n_pts, y, (size_t)n * sizeof *y);
    out->first[out->n] = out->n_pts, out->count[out->n] = n;
    out->closed[out->n] = closed, out->level[out->n] = level;
    out->n_pts += n, out->n++;
    return 0;
}

void contour_free(ContourLines *out)
{
    free(out->first), free(out->count), free(out->closed), free(out->level);
    free(out->x), free(out->y);
    *out = (ContourLines){0};
}
