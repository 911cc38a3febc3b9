/* load_multiples.c - small multiples: a panel with `multiples = family` or `multiples = NAME`
 * becomes a grid of cells within its rect, one cell per family it draws, or per value of the
 * parameter NAME among its runs (in the order the runs come). Each cell is a panel of its own,
 * a copy of the one written, that draws only its runs; the cells share their axes (plots: x and
 * y, world panels: the scale), only the outer ones carry tick labels and axis labels, and only
 * the top-right one the legend, so the grid reads as one figure. A cell's title is the panel's
 * title with its {fields} filled from the cell's first run, or by default the family's label
 * (multiples = family) or "NAME = value". */
#include "scene/loader.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

typedef struct Cells {
    int n;
    uint64_t mask[SCENE_MAX_PANELS];
    int first[SCENE_MAX_PANELS]; /* the first member of each cell */
    double value[SCENE_MAX_PANELS];
} Cells;

/* The cells of panel p: its runs grouped by family, or by the value of parameter `name`.
 * Returns 0, or a loader error at the panel's `multiples` entry. */
static int group_runs(Loader *L, int sec, const ScenePanel *p, Cells *c)
{
    const Scene *s = L->s;
    int by_family = !strcmp(p->multiples, "family");
    if (!by_family && !scope_has(s->members[0].scope, p->multiples))
        return loader_fail(L, loader_take(L, sec, "multiples"),
                           "expected family or the name of a parameter, not '%s'",
                           p->multiples);
    c->n = 0;
    for (int m = 0; m < s->n_members; m++) {
        const SceneMember *mem = &s->members[m];
        if (!(p->families_mask & (1 << mem->family)))
            continue;
        double v = mem->family;
        if (!by_family) {
            int rc = scope_get(mem->scope, p->multiples, &v, L->err, L->errsz);
            if (rc < 0)
                return rc;
        }
        int k = 0;
        while (k < c->n && c->value[k] != v)
            k++;
        if (k == c->n) {
            if (c->n == SCENE_MAX_PANELS)
                return loader_fail(L, loader_take(L, sec, "multiples"),
                                   "more than %d cells", SCENE_MAX_PANELS);
            c->value[k] = v, c->first[k] = m, c->mask[k] = 0, c->n++;
        }
        c->mask[k] |= (uint64_t)1 << m;
    }
    if (c->n == 0)
        return loader_fail(L, loader_take(L, sec, "multiples"), "the panel draws no runs");
    return 0;
}

/* Make the cells of panel i (it becomes the first). */
static int split_panel(Loader *L, int i)
{
    Scene *s = L->s;
    int sec = L->panel_sec[i];
    ScenePanel p = s->panels[i];
    Cells c = {0};
    int rc = group_runs(L, sec, &p, &c);
    if (rc)
        return rc;
    if (s->n_panels + c.n - 1 > SCENE_MAX_PANELS)
        return loader_fail(L, loader_take(L, sec, "multiples"),
                           "%d cells make %d panels in all, more than %d", c.n,
                           s->n_panels + c.n - 1, SCENE_MAX_PANELS);
    int cols = p.columns > 0 ? p.columns : c.n <= 3 ? c.n : (int)ceil(sqrt((double)c.n));
    if (cols > c.n)
        cols = c.n;
    int rows = (c.n + cols - 1) / cols;
    /* the panels after it move up to make room */
    int tail = s->n_panels - i - 1;
    memmove(&s->panels[i + c.n], &s->panels[i + 1], (size_t)tail * sizeof s->panels[0]);
    memmove(&L->panel_sec[i + c.n], &L->panel_sec[i + 1], (size_t)tail * sizeof L->panel_sec[0]);
    s->n_panels += c.n - 1;
    float x0 = p.rect[0], y0 = p.rect[1], w = p.rect[2] - p.rect[0], h = p.rect[3] - p.rect[1];
    for (int k = 0; k < c.n; k++) {
        ScenePanel *q = &s->panels[i + k];
        *q = p;
        L->panel_sec[i + k] = sec;
        int row = k / cols, col = k % cols;
        q->rect[0] = x0 + w * (float)col / (float)cols;
        q->rect[2] = x0 + w * (float)(col + 1) / (float)cols;
        q->rect[1] = y0 + h * (float)row / (float)rows;
        q->rect[3] = y0 + h * (float)(row + 1) / (float)rows;
        q->members_mask = c.mask[k];
        q->cell_group = i, q->cell_row = row, q->cell_col = col;
        q->cell_rows = rows, q->cell_cols = cols;
        q->title_member = c.first[k];
        q->share = p.kind == PANEL_PLOT ? SHARE_X | SHARE_Y : SHARE_SCALE;
        q->inner_x = k + cols < c.n; /* a cell below it shows the x ticks */
        q->inner_y = col > 0;
        if (q->inner_x)
            q->xlabel[0] = 0;
        if (q->inner_y)
            q->ylabel[0] = 0;
        /* one legend, at the top right of the grid */
        if (!(row == 0 && col == (c.n < cols ? c.n : cols) - 1))
            q->legend = LEGEND_NONE;
        if (!p.title[0] && !strcmp(p.multiples, "family")) { /* the label, cut to fit */
            const char *label = s->members[c.first[k]].label;
            size_t n = strnlen(label, sizeof q->title - 1);
            memcpy(q->title, label, n);
            q->title[n] = '\0';
        }
        else if (!p.title[0])
            snprintf(q->title, sizeof q->title, "%s = {%s:.4g}", p.multiples, p.multiples);
    }
    return c.n;
}

int load_multiples(Loader *L)
{
    for (int i = 0; i < L->s->n_panels; i++) {
        if (!L->s->panels[i].multiples[0] || L->s->panels[i].cell_group >= 0)
            continue;
        int n = split_panel(L, i);
        if (n < 0)
            return n;
        i += n - 1;
    }
    return 0;
}
