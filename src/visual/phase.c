/* phase.c - the aids of a phase portrait (a plot panel of a coordinate against its velocity):
 * arrowheads along each run's curve pointing the way time runs, and the system's equilibria,
 * found and classified (sim/fixedpoints.h), marked with the conventional glyphs: filled for a
 * stable point, open for an unstable one, a cross in a saddle's circle, a dot in a centre's. */
#include "visual/figure_int.h"
#include "visual/varenv.h"

#include <math.h>
#include <stdlib.h>

/* Arrowheads every ARROW_EVERY em of arc length, the first half a spacing in; a curve shorter
 * than ARROW_MIN em gets none. A run that goes round the same loop again (a libration over
 * several periods, a rotation folded into [-pi, pi)) would put a second arrow beside each
 * first one: an arrow closer than ARROW_APART spacings to one already on the run's curve is
 * left out, so each stretch of the picture carries one. */
#define ARROW_EVERY 9.0f
#define ARROW_MIN 3.0f
#define ARROW_APART 0.7f
#define ARROW_MAX 256 /* arrows on one panel's curves */
#define ARROW_LOOP 12.0f

/* The arrows placed on a panel's curves so far, and which curve (draw item) each is on. */
typedef struct Placed {
    int n;
    Vec2 at[ARROW_MAX];
    int item[ARROW_MAX];
} Placed;

/* Whether an arrow at `at` on curve `item` comes within d of one on the same curve, or within
 * `other` of one on another (runs that start together do not stack their heads there). */
static int crowded(const Placed *pl, Vec2 at, int item, float d, float other)
{
    for (int i = 0; i < pl->n; i++)
        if (hypotf(pl->at[i].x - at.x, pl->at[i].y - at.y) < (pl->item[i] == item ? d : other))
            return 1;
    return 0;
}

/* The box of every state the runs pass through where the panel shows them (their samples inside
 * its window), widened by a quarter on each side (and to at least 1 where the runs stand
 * still): where to look for the equilibria the panel can show. */
static void state_box(const Figure *f, const PanelState *p, double lo[2], double hi[2])
{
    lo[0] = lo[1] = INFINITY, hi[0] = hi[1] = -INFINITY;
    for (int m = 0; m < f->s->n_members; m++) {
        const SimResult *r = &f->runs[m];
        const Series *se = &p->series[m];
        if (se->n == 0 || r->n_state != 2)
            continue;
        for (int i = 0; i < r->n && i < se->n; i++) {
            if (!(se->x[i] >= p->xlo && se->x[i] <= p->xhi && se->y[i] >= p->ylo &&
                  se->y[i] <= p->yhi))
                continue;
            for (int k = 0; k < 2; k++) {
                double v = r->y[(size_t)i * 2 + k];
                if (isfinite(v))
                    lo[k] = fmin(lo[k], v), hi[k] = fmax(hi[k], v);
            }
        }
    }
    for (int k = 0; k < 2; k++) {
        if (!(hi[k] >= lo[k]))
            lo[k] = -1, hi[k] = 1;
        double pad = fmax(0.25 * (hi[k] - lo[k]), hi[k] == lo[k] ? fmax(1, fabs(hi[k])) : 0);
        lo[k] -= pad, hi[k] += pad;
    }
}

/* Mark an equilibrium of `kind` at (x, y) of panel p, when it is inside the window and not
 * marked there already. */
static void add_point(PanelState *p, double x, double y, FixedKind kind, int member)
{
    double wx = p->xhi - p->xlo, wy = p->yhi - p->ylo;
    int inside = x >= p->xlo - 1e-9 * wx && x <= p->xhi + 1e-9 * wx && y >= p->ylo - 1e-9 * wy &&
                 y <= p->yhi + 1e-9 * wy;
    int dup = 0;
    for (int j = 0; j < p->n_fixed && !dup; j++)
        dup = fabs(p->fixed[j].x - x) < 1e-6 * wx && fabs(p->fixed[j].y - y) < 1e-6 * wy &&
              p->fixed[j].kind == kind;
    if (!inside || dup || !isfinite(x) || !isfinite(y) || p->n_fixed >= FIGURE_MAX_FIXED)
        return;
    p->fixed[p->n_fixed].x = x, p->fixed[p->n_fixed].y = y;
    p->fixed[p->n_fixed].kind = kind;
    p->fixed[p->n_fixed].member = member;
    p->fixed[p->n_fixed].shadowed = 0;
    p->n_fixed++;
}

/* Add the equilibria of member m's parameters to panel p: found in the runs' state box, mapped
 * through the panel's own x and y expressions (an angle in degrees, a scaled velocity), folded
 * as its curves are, kept inside its window, and merged where they land on one point of the
 * same kind. `member` is what the points record: m, or -1 when every run shares them. */
static int add_member(Figure *f, PanelState *p, int m, int member, char *err, size_t errsz)
{
    const Scene *s = f->s;
    const SceneMember *mem = &s->members[m];
    const ScenePanel *sp = p->spec;
    double lo[2], hi[2];
    state_box(f, p, lo, hi);
    FixedPoint fp[4 * FIGURE_MAX_FIXED];
    int n = fixedpoints_find(s->sys, mem->params, s->t0, lo, hi, fp, 4 * FIGURE_MAX_FIXED);
    VarEnv v;
    Expr *ex, *ey;
    int rc = figure_axis_exprs(f, sp, m, &v, &ex, &ey, err, errsz);
    if (!rc)
        varenv_set_state(&v, mem->params, s->t0, mem->y0, 1);
    double wx = p->xhi - p->xlo, wy = p->yhi - p->ylo;
    for (int k = 0; !rc && k < n && p->n_fixed < FIGURE_MAX_FIXED; k++) {
        varenv_set_state(&v, mem->params, s->t0, fp[k].x, 0);
        double x = expr_eval(ex, v.slots), y = expr_eval(ey, v.slots);
        if (sp->has_xwrap)
            x = figure_wrap(x, sp->xwrap);
        if (sp->has_ywrap)
            y = figure_wrap(y, sp->ywrap);
        add_point(p, x, y, fp[k].kind, member);
        /* a point on the fold (the pendulum's top at theta = -pi) is also at the window's
         * other edge (theta = +pi): it is marked at both */
        if (sp->has_xwrap && fabs(x - sp->xwrap[0]) < 1e-9 * wx)
            add_point(p, sp->xwrap[1], y, fp[k].kind, member);
        if (sp->has_ywrap && fabs(y - sp->ywrap[0]) < 1e-9 * wy)
            add_point(p, x, sp->ywrap[1], fp[k].kind, member);
    }
    expr_free(&ex), expr_free(&ey), varenv_free(&v);
    return rc;
}

int phase_same_params(const Scene *s, int a, int b)
{
    for (int i = 0; i < s->sys->n_param; i++)
        if (s->members[a].params[i] != s->members[b].params[i])
            return 0;
    return 1;
}

/* The equilibria of panel p: of each parameter set among the runs it draws. When the runs
 * differ only in where they start (a phase portrait proper) the points are the system's; when
 * their parameters differ (a sweep of the torque), each run's points take its colour. */
static int prepare_panel(Figure *f, PanelState *p, char *err, size_t errsz)
{
    const Scene *s = f->s;
    int first = -1, mixed = 0;
    for (int m = 0; m < s->n_members; m++)
        if (p->series[m].n) {
            if (first < 0)
                first = m;
            else
                mixed |= !phase_same_params(s, first, m);
        }
    for (int m = 0; m < s->n_members; m++) {
        if (!p->series[m].n || (m != first && !mixed))
            continue;
        int seen = 0;
        for (int k = 0; k < m && !seen; k++)
            seen = p->series[k].n && phase_same_params(s, k, m);
        int rc = seen ? 0 : add_member(f, p, m, mixed ? m : -1, err, errsz);
        if (rc < 0)
            return rc;
    }
    /* a point several runs share (the damped oscillator's origin, a focus for one run and a
     * node for another) belongs to none of them: drawn once, in ink */
    double wx = p->xhi - p->xlo, wy = p->yhi - p->ylo;
    for (int a = 0; a < p->n_fixed; a++)
        for (int b = a + 1; b < p->n_fixed; b++)
            if (fabs(p->fixed[a].x - p->fixed[b].x) < 1e-6 * wx &&
                fabs(p->fixed[a].y - p->fixed[b].y) < 1e-6 * wy) {
                p->fixed[a].member = -1;
                p->fixed[b].shadowed = 1; /* the legend still lists its kind */
            }
    return 0;
}

int phase_prepare(Figure *f, char *err, size_t errsz)
{
    for (int i = 0; i < f->n_panels; i++) {
        PanelState *p = &f->panels[i];
        p->n_fixed = 0;
        phase_section_prepare(p);
        int rc = 0;
        if (p->spec->fixed_points && f->s->n_members > 0)
            rc = prepare_panel(f, p, err, errsz);
        if (rc == 0)
            rc = phase_contours_prepare(f, p, err, errsz);
        if (rc == 0)
            rc = phase_field_prepare(f, p, err, errsz);
        if (rc < 0)
            return rc;
    }
    return 0;
}

float phase_glyph_radius(const Figure *f)
{
    /* 8 px across at 960x540 (fs 12 there), in proportion elsewhere */
    return fmaxf(3.0f, 0.36f * f->fs);
}

void phase_glyph(const Figure *f, DrawList *dl, FixedKind kind, Vec2 at, Color ring, int clip)
{
    const Color ink = f->theme->ink, paper = f->s->background;
    float r = phase_glyph_radius(f), w = fmaxf(1.0f, 1.2f * f->u);
    int filled = fixedpoints_stable(kind) > 0;
    drawlist_disc(dl, at, r, filled ? ring : paper, ring, w, clip);
    /* the inner mark is always in ink: the ring says whose point it is, the mark what it is */
    Stroke st = {.color = ink, .width = w, .clip = clip};
    if (kind == FIXED_SADDLE) { /* a cross inside the circle: the four separatrices meet here */
        float d = 0.5f * r;
        drawlist_polyline(dl, (Vec2[]){{at.x - d, at.y - d}, {at.x + d, at.y + d}}, NULL, 2, st);
        drawlist_polyline(dl, (Vec2[]){{at.x - d, at.y + d}, {at.x + d, at.y - d}}, NULL, 2, st);
    } else if (kind == FIXED_CENTRE) {
        drawlist_disc(dl, at, 0.38f * r, ink, ink, 0, clip);
    }
}

void phase_fixed_draw(const Figure *f, const PanelState *p, int clip, DrawList *dl)
{
    for (int k = 0; k < p->n_fixed; k++) {
        if (p->fixed[k].shadowed)
            continue;
        Vec2 at = panel_map(p, p->fixed[k].x, p->fixed[k].y);
        int m = p->fixed[k].member;
        Color ring = m >= 0 ? figure_member_stroke(f, m, clip).color : f->theme->ink;
        ring.a = 1;
        phase_glyph(f, dl, p->fixed[k].kind, at, ring, figure_mark_clip(p, at, clip));
    }
}

/* The point at arc length s along pts[0..n) (whose cumulative lengths are len[]). */
static Vec2 along(const Vec2 *pts, const float *len, int n, float s)
{
    int i = 1;
    while (i < n - 1 && len[i] < s)
        i++;
    float seg = len[i] - len[i - 1], u = seg > 0 ? (s - len[i - 1]) / seg : 0;
    u = fminf(1, fmaxf(0, u));
    return (Vec2){pts[i - 1].x + u * (pts[i].x - pts[i - 1].x),
                  pts[i - 1].y + u * (pts[i].y - pts[i - 1].y)};
}

/* Arrowheads along one polyline item (not a faded part of a trail, nor beside one placed). */
static void arrows_on(const Figure *f, DrawList *dl, int item, Placed *pl)
{
    const DrawItem it = dl->items[item]; /* a copy: adding items may move the array */
    if (it.kind != DRAW_POLYLINE || it.count < 2)
        return;
    float *len = malloc((size_t)it.count * sizeof *len);
    Vec2 *pts = malloc((size_t)it.count * sizeof *pts);
    if (!len || !pts) {
        free(len), free(pts);
        dl->oom = 1;
        return;
    }
    for (int k = 0; k < it.count; k++)
        pts[k] = dl->pts[it.first + k];
    len[0] = 0;
    for (int k = 1; k < it.count; k++)
        len[k] = len[k - 1] + hypotf(pts[k].x - pts[k - 1].x, pts[k].y - pts[k - 1].y);
    float total = len[it.count - 1], every = ARROW_EVERY * f->fs;
    /* sized to the text, so that a thin line's arrows stay visible and a wide band's stay
     * arrows: 2.5 line widths, between 0.65 and 0.9 em */
    float head = fminf(fmaxf(2.5f * it.width, 0.65f * f->fs), 0.9f * f->fs);
    /* on a small loop (an orbit round a centre, tens of px long) the curve turns within an
     * arrowhead's length, and the head would stand across it: a curve shorter than
     * ARROW_LOOP heads gets a smaller one, and none when that is under half an em */
    head = fminf(head, total / ARROW_LOOP);
    float half = 0.42f * head;
    Color c = it.color;
    c.a = 1;
    if (total >= ARROW_MIN * f->fs && head >= 0.5f * f->fs) {
        int n = (int)fmaxf(1, floorf(total / every + 0.5f));
        for (int k = 0; k < n; k++) {
            float s = total * (k + 0.5f) / n;
            if (it.alpha_first >= 0) { /* no arrow on the faded part of a trail */
                int i = 0;
                while (i < it.count - 1 && len[i] < s)
                    i++;
                if (dl->alphas[it.alpha_first + i] < 0.6f)
                    continue;
            }
            Vec2 mid = along(pts, len, it.count, s);
            if (crowded(pl, mid, item, ARROW_APART * every, 2.5f * head) || pl->n >= ARROW_MAX)
                continue;
            Vec2 a = along(pts, len, it.count, s - 0.5f * head);
            Vec2 b = along(pts, len, it.count, s + 0.5f * head);
            float dx = b.x - a.x, dy = b.y - a.y, d = hypotf(dx, dy);
            if (d < 0.3f * head)
                continue; /* the curve turns too sharply here for a clear arrow */
            dx /= d, dy /= d;
            Vec2 tip = {a.x + dx * head, a.y + dy * head};
            Vec2 tri[3] = {tip, {a.x - dy * half, a.y + dx * half}, {a.x + dy * half, a.y - dx * half}};
            drawlist_polygon(dl, tri, 3, c, it.clip);
            pl->at[pl->n] = mid, pl->item[pl->n++] = item;
        }
    }
    free(len), free(pts);
}

void phase_arrows(const Figure *f, DrawList *dl, int first_item)
{
    Placed pl = {0};
    int end = dl->n_items;
    for (int i = first_item; i < end; i++)
        arrows_on(f, dl, i, &pl);
}
