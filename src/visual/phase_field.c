/* phase_field.c - the flow of a phase portrait as a field of arrows ([panel] field = arrows),
 * or as streamlines (field = streamlines, traced by phase_stream.c, drawn in the same grey):
 * on a regular grid over the window, one arrow per cell along the system's right-hand side as
 * the panel shows it (phase_plane.c), its length growing with the square root of the speed
 * (so that slow regions still show their direction), drawn faintly under the runs. */
#include "visual/figure_int.h"

#include <math.h>
#include <stdlib.h>

/* One arrow per cell of about FIELD_CELL_EM em a side; the longest arrow fills FIELD_FILL of
 * its cell, the shortest FIELD_SHORT of the longest. */
#define FIELD_CELL_EM 2.6f
#define FIELD_FILL 0.8f
#define FIELD_SHORT 0.3f

/* The reference speed: the 90th percentile of the cells' speeds, so that a few fast cells
 * (far from the equilibria, or near a singularity) do not shrink every other arrow. */
static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double reference_speed(const double *speed, int n)
{
    double *s = malloc((size_t)n * sizeof *s);
    int k = 0;
    if (!s)
        return NAN;
    for (int i = 0; i < n; i++)
        if (isfinite(speed[i]))
            s[k++] = speed[i];
    qsort(s, (size_t)k, sizeof *s, cmp_double);
    double r = k ? s[(int)(0.9 * (k - 1))] : NAN;
    free(s);
    return r;
}

/* The arrows of panel p, from its plane pl: each from the cell's centre back and forth along
 * the flow, in data coordinates. */
static int field_arrows(PhasePlane *pl, PanelState *p)
{
    const Figure *f = pl->f;
    float cell = FIELD_CELL_EM * f->fs, aw = p->axes.x1 - p->axes.x0, ah = p->axes.y1 - p->axes.y0;
    int nx = (int)fmaxf(2, floorf(aw / cell)), ny = (int)fmaxf(2, floorf(ah / cell)), n = nx * ny;
    double kx = aw / (p->xhi - p->xlo), ky = ah / (p->yhi - p->ylo); /* px per data unit */
    double *v = malloc((size_t)n * 3 * sizeof *v);                   /* vx, vy px/s; speed */
    p->field = malloc((size_t)n * sizeof *p->field);
    if (!v || !p->field) {
        free(v);
        return -ENOMEM;
    }
    for (int j = 0; j < ny; j++)
        for (int i = 0; i < nx; i++) {
            double x = p->xlo + (i + 0.5) * (p->xhi - p->xlo) / nx;
            double y = p->ylo + (j + 0.5) * (p->yhi - p->ylo) / ny, s[2], d[2];
            phase_plane_state(pl, x, y, s);
            phase_plane_flow(pl, s, d);
            double *c = &v[3 * (j * nx + i)];
            c[0] = d[0] * kx, c[1] = d[1] * ky, c[2] = hypot(c[0], c[1]);
            p->field[j * nx + i] = (FieldArrow){x, y, x, y};
        }
    double *speed = malloc((size_t)n * sizeof *speed);
    if (!speed) {
        free(v);
        return -ENOMEM;
    }
    for (int k = 0; k < n; k++)
        speed[k] = v[3 * k + 2];
    double ref = reference_speed(speed, n), longest = FIELD_FILL * fmin(aw / nx, ah / ny);
    free(speed);
    p->n_field = 0;
    for (int k = 0; k < n && ref > 0; k++) {
        double sp = v[3 * k + 2];
        if (!isfinite(sp) || sp <= 1e-9 * ref)
            continue; /* an equilibrium: no direction to show */
        double len = longest * fmax(FIELD_SHORT, fmin(1, sqrt(sp / ref)));
        double ux = v[3 * k] / sp * len / kx, uy = v[3 * k + 1] / sp * len / ky;
        FieldArrow a = p->field[k];
        p->field[p->n_field++] = (FieldArrow){a.x0 - 0.5 * ux, a.y0 - 0.5 * uy, a.x0 + 0.5 * ux,
                                              a.y0 + 0.5 * uy};
    }
    free(v);
    return 0;
}

int phase_field_prepare(Figure *f, PanelState *p, char *err, size_t errsz)
{
    free(p->field);
    p->field = NULL, p->n_field = 0;
    contour_free(&p->streams);
    if (!p->spec->field || f->s->n_members == 0)
        return 0;
    PhasePlane pl;
    int rc = phase_plane_open(f, p, &pl, err, errsz);
    if (!rc)
        rc = p->spec->field == FIELD_STREAMLINES ? phase_stream_trace(&pl, p, &p->streams)
                                                : field_arrows(&pl, p);
    phase_plane_close(&pl);
    return rc;
}

/* The boxes the field leaves clear, so that text over it reads: the panel's labels and its
 * legend, grown by a third of an em. How many (at most max). */
static int clear_boxes(const Figure *f, const PanelState *p, Rect *out, int max)
{
    int n = 0;
    float g = 0.33f * f->fs;
    for (int i = 0; i < f->s->n_labels && n < max; i++)
        if (f->s->labels[i].panel == p->index && !f->label_dropped[i] &&
            place_label_box(f, p, i, &out[n]))
            n++;
    if (p->has_legend && n < max)
        out[n++] = p->legend;
    for (int k = 0; k < n; k++)
        out[k] = (Rect){out[k].x0 - g, out[k].y0 - g, out[k].x1 + g, out[k].y1 + g};
    return n;
}

void phase_field_draw(const Figure *f, const PanelState *p, int clip, DrawList *dl)
{
    if (p->n_field == 0 && p->streams.n == 0)
        return;
    const Theme *th = f->theme;
    Rect keep[SCENE_MAX_LABELS + 1];
    int n_keep = clear_boxes(f, p, keep, SCENE_MAX_LABELS + 1);
    Color c = {0.5f * (th->grid.r + th->muted.r), 0.5f * (th->grid.g + th->muted.g),
               0.5f * (th->grid.b + th->muted.b), 1};
    if (p->streams.n) { /* long lines carry more ink than arrows: nearer the grid's colour */
        Color sc = {0.65f * th->grid.r + 0.35f * th->muted.r, 0.65f * th->grid.g + 0.35f * th->muted.g,
                    0.65f * th->grid.b + 0.35f * th->muted.b, 1};
        phase_stream_draw(f, p, sc, keep, n_keep, clip, dl);
        return;
    }
    float w = fmaxf(1.0f, f->u);
    for (int k = 0; k < p->n_field; k++) {
        Vec2 a = panel_map(p, p->field[k].x0, p->field[k].y0);
        Vec2 b = panel_map(p, p->field[k].x1, p->field[k].y1);
        float dx = b.x - a.x, dy = b.y - a.y, len = hypotf(dx, dy);
        if (!(len > 0))
            continue;
        Rect r = {fminf(a.x, b.x), fminf(a.y, b.y), fmaxf(a.x, b.x), fmaxf(a.y, b.y)};
        int hidden = 0;
        for (int q = 0; q < n_keep && !hidden; q++)
            hidden = r.x0 < keep[q].x1 && r.x1 > keep[q].x0 && r.y0 < keep[q].y1 && r.y1 > keep[q].y0;
        if (hidden)
            continue;
        dx /= len, dy /= len;
        float head = fminf(0.4f * len, 0.45f * f->fs), half = 0.4f * head;
        Vec2 base = {b.x - dx * head, b.y - dy * head};
        drawlist_polyline(dl, (Vec2[]){a, base}, NULL, 2, (Stroke){.color = c, .width = w, .clip = clip});
        Vec2 tri[3] = {b, {base.x - dy * half, base.y + dx * half}, {base.x + dy * half, base.y - dx * half}};
        drawlist_polygon(dl, tri, 3, c, clip);
    }
}
