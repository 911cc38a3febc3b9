/* decor.c - what a world panel draws for a particular system besides the trajectories: the Sun
 * and the foci of a Kepler orbit, an inclined plane with hatching and its angle, the pivot and
 * compass of a Foucault pendulum, the pivot and rod of a pendulum. One entry per system in a
 * const table; the positions assume the panel shows the system's default (x, y). */
#include "visual/figure_int.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#define PI 3.14159265358979323846

/* The decorations of one system. The names of what they read are declared here and checked
 * against the system's own descriptors (decor_check) before a figure is drawn, so a renamed
 * parameter or a reordered state is an error, not a decoration silently drawn at 0. */
typedef struct Decor {
    const char *system;
    const char *params[4]; /* the parameters draw and extent read with param(), NULL-ended */
    const char *state[5];  /* the state variables they read by index 0, 1, ..., NULL-ended */
    void (*draw)(const Figure *f, const PanelState *p, double t, int layer, DrawList *dl);
    /* optional: widen the world bounding box b = {xmin, xmax, ymin, ymax} */
    void (*extent)(const Figure *f, double *b);
} Decor;

/* Parameter `name` of member m: one of its Decor's params, which decor_check found; NAN
 * (nothing drawn) for a name the Decor does not declare. */
static double param(const Figure *f, int m, const char *name)
{
    int i = system_param_index(f->s->sys, name);
    return i >= 0 ? f->s->members[m].params[i] : NAN;
}

static Stroke stroke(Color c, float w, int clip)
{
    return (Stroke){.color = c, .width = w, .clip = clip};
}

static void segment(DrawList *dl, Vec2 a, Vec2 b, Stroke s)
{
    Vec2 pts[2] = {a, b};
    drawlist_polyline(dl, pts, NULL, 2, s);
}

/* A circular arc of radius r px about c from angle a0 to a1 (radians, counter-clockwise on
 * screen as in the data frame). */
static void arc(DrawList *dl, Vec2 c, float r, double a0, double a1, Stroke s)
{
    Vec2 pts[65];
    for (int i = 0; i <= 64; i++) {
        double a = a0 + (a1 - a0) * i / 64.0;
        pts[i] = (Vec2){c.x + r * (float)cos(a), c.y - r * (float)sin(a)};
    }
    drawlist_polyline(dl, pts, NULL, 65, s);
}

/* --- Kepler: Sun at the focus, the empty focus, the apsides and the major axis -------------- */

static void kepler_draw(const Figure *f, const PanelState *p, double t, int layer, DrawList *dl)
{
    (void)t;
    if (layer != 0)
        return;
    const double *y = f->s->members[0].y0;
    double GM = param(f, 0, "GM"), r = hypot(y[0], y[1]), v2 = y[2] * y[2] + y[3] * y[3];
    double rv = y[0] * y[2] + y[1] * y[3];
    double ex = ((v2 - GM / r) * y[0] - rv * y[2]) / GM,
           ey = ((v2 - GM / r) * y[1] - rv * y[3]) / GM;
    double e = hypot(ex, ey), a = 1.0 / (2.0 / r - v2 / GM);
    float u = f->u, fs = 0.85f * f->fs;
    Vec2 sun = panel_map(p, 0, 0);
    if (e > 1e-6 && e < 1 && a > 0) {
        double ux = ex / e, uy = ey / e;
        Vec2 peri = panel_map(p, a * (1 - e) * ux, a * (1 - e) * uy);
        Vec2 apo = panel_map(p, -a * (1 + e) * ux, -a * (1 + e) * uy);
        Vec2 f2 = panel_map(p, -2 * a * e * ux, -2 * a * e * uy);
        Stroke axis = stroke(f->theme->muted, fmaxf(1, u), -1);
        axis.dash_on = 6 * u, axis.dash_off = 4 * u;
        segment(dl, peri, apo, axis);
        float c = 5 * u;
        segment(dl, (Vec2){f2.x - c, f2.y - c}, (Vec2){f2.x + c, f2.y + c},
                stroke(f->theme->ink, 1.5f * u, -1));
        segment(dl, (Vec2){f2.x - c, f2.y + c}, (Vec2){f2.x + c, f2.y - c},
                stroke(f->theme->ink, 1.5f * u, -1));
        drawlist_text(dl, f->font, "empty focus", (Vec2){f2.x, f2.y + 1.2f * c}, fs,
                      ANCHOR_HCENTER | ANCHOR_TOP, FONT_REGULAR, 0, f->theme->muted, -1);
        drawlist_disc(dl, peri, 2.5f * u, f->theme->muted, f->theme->muted, 0, -1);
        drawlist_disc(dl, apo, 2.5f * u, f->theme->muted, f->theme->muted, 0, -1);
        /* apsis names inside the orbit, above the major axis */
        int right = peri.x >= apo.x;
        drawlist_text(dl, f->font, "periapsis",
                      (Vec2){peri.x + (right ? -1 : 1) * 6 * u, peri.y - 5 * u}, fs,
                      (right ? ANCHOR_RIGHT : ANCHOR_LEFT) | ANCHOR_BOTTOM, FONT_REGULAR, 0,
                      f->theme->muted, -1);
        drawlist_text(dl, f->font, "apoapsis",
                      (Vec2){apo.x + (right ? 1 : -1) * 6 * u, apo.y - 5 * u}, fs,
                      (right ? ANCHOR_LEFT : ANCHOR_RIGHT) | ANCHOR_BOTTOM, FONT_REGULAR, 0,
                      f->theme->muted, -1);
    }
    drawlist_disc(dl, sun, 10 * u, figure_color(f, (Color){0.95f, 0.68f, 0.05f, 1}),
                  figure_color(f, (Color){0.75f, 0.45f, 0, 1}), 1.5f * u, -1);
    Vec2 name = place_text_shift(f, p, "Sun (focus)");
    int text = drawlist_text(dl, f->font, "Sun (focus)",
                             (Vec2){sun.x + name.x, sun.y + 13 * u + name.y}, fs,
                             ANCHOR_HCENTER | ANCHOR_TOP, FONT_REGULAR, 0, f->theme->ink, -1);
    if (name.x != 0 || name.y != 0)
        figure_leader(f, dl, text, sun, 12 * u);
}

/* --- inclined plane: the wedge, the ground with hatching, the angle beta --------------------- */

/* Length along the plane to draw: a little past the farthest landing point. */
static double plane_length(const Figure *f)
{
    double L = 0, b = param(f, 0, "beta");
    for (int m = 0; m < f->s->n_members; m++) {
        const SimResult *r = &f->runs[m];
        for (int e = 0; e < r->n_events; e++)
            L = fmax(L, hypot(r->events[e].y[0], r->events[e].y[1]));
        for (int i = 0; i < r->n; i++) /* runs that have not landed yet */
            L = fmax(L, r->y[(size_t)i * r->n_state] / cos(b));
    }
    return 1.1 * (L > 0 ? L : 1);
}

static void incline_extent(const Figure *f, double *b)
{
    double L = plane_length(f), beta = param(f, 0, "beta");
    b[0] = fmin(b[0], 0), b[1] = fmax(b[1], L * cos(beta));
    b[2] = fmin(b[2], fmin(0, L * sin(beta))), b[3] = fmax(b[3], fmax(0, L * sin(beta)));
}

static void incline_draw(const Figure *f, const PanelState *p, double t, int layer, DrawList *dl)
{
    (void)t;
    if (layer != 0)
        return;
    double L = plane_length(f), beta = param(f, 0, "beta");
    float u = f->u;
    Vec2 o = panel_map(p, 0, 0), top = panel_map(p, L * cos(beta), L * sin(beta));
    Vec2 corner = beta >= 0 ? panel_map(p, L * cos(beta), 0) : panel_map(p, 0, L * sin(beta));
    Vec2 tri[3] = {o, top, corner};
    drawlist_polygon(dl, tri, 3, f->theme->surface, -1);
    float gy = fmaxf(o.y, top.y);
    float gx0 = fminf(o.x, top.x) - 12 * u, gx1 = fmaxf(o.x, top.x) + 12 * u;
    for (float x = gx0 + 4 * u; x < gx1; x += 9 * u)
        segment(dl, (Vec2){x, gy}, (Vec2){x - 6 * u, gy + 6 * u},
                stroke(f->theme->muted, fmaxf(1, u), -1));
    segment(dl, (Vec2){gx0, gy}, (Vec2){gx1, gy}, stroke(f->theme->ink, 1.5f * u, -1));
    segment(dl, o, top, stroke(f->theme->ink, 2 * u, -1));
    if (fabs(beta) > 1e-3) {
        float r = 46 * u;
        arc(dl, o, r, 0, beta, stroke(f->theme->ink, 1.2f * u, -1));
        Vec2 at = {o.x + (r + 10 * u) * (float)cos(beta / 2),
                   o.y - (r + 10 * u) * (float)sin(beta / 2)};
        drawlist_text(dl, f->font, "\\beta", at, f->fs, ANCHOR_LEFT | ANCHOR_VCENTER, FONT_REGULAR,
                      0, f->theme->ink, -1);
    }
    drawlist_disc(dl, o, 4 * u, f->theme->ink, f->theme->ink, 0, -1);
}

/* --- Foucault pendulum: pivot, rod in top view, compass, sense of precession ---------------- */

static void compass(const Figure *f, const PanelState *p, DrawList *dl)
{
    float u = f->u, fs = 0.85f * f->fs, len = 26 * u;
    Vec2 c = {p->axes.x1 - 30 * u, p->axes.y1 - 36 * u};
    Stroke s = stroke(f->theme->ink, 1.5f * u, -1);
    drawlist_arrow(dl, c, (Vec2){c.x, c.y - len}, 7 * u, s);
    drawlist_arrow(dl, c, (Vec2){c.x + len * 0.8f, c.y}, 7 * u, s);
    /* the points of the compass are names, not variables: upright (single letters are italic
     * by the markup's rule) */
    drawlist_text(dl, f->font, "\\mathrm{N}", (Vec2){c.x, c.y - len - 3 * u}, fs,
                  ANCHOR_HCENTER | ANCHOR_BOTTOM, FONT_BOLD, 0, f->theme->ink, -1);
    drawlist_text(dl, f->font, "\\mathrm{E}", (Vec2){c.x + len * 0.8f + 4 * u, c.y}, fs,
                  ANCHOR_LEFT | ANCHOR_VCENTER, FONT_BOLD, 0, f->theme->ink, -1);
}

static void foucault_draw(const Figure *f, const PanelState *p, double t, int layer, DrawList *dl)
{
    float u = f->u;
    Vec2 o = panel_map(p, 0, 0);
    const Series *se = &p->series[0];
    int i = figure_series_index_at(se, t);
    if (layer == 0) {
        compass(f, p, dl);
        /* the sense of precession: clockwise seen from above in the northern hemisphere */
        double lat = param(f, 0, "lat");
        /* a curved arrow big enough that its head reads at 960x540 */
        float r = 20 * u;
        Vec2 c = {p->axes.x0 + 28 * u, p->axes.y0 + 34 * u}; /* the arc is its top half */
        double a0 = lat >= 0 ? 2.6 : 0.5, a1 = lat >= 0 ? 0.5 : 2.6;
        arc(dl, c, r, a0, a1, stroke(f->theme->ink, 1.8f * u, -1));
        Vec2 tip = {c.x + r * (float)cos(a1), c.y - r * (float)sin(a1)};
        double d = lat >= 0 ? -0.45 : 0.45;
        Vec2 back = {c.x + r * (float)cos(a1 - d), c.y - r * (float)sin(a1 - d)};
        drawlist_arrow(dl, back, tip, 9 * u, stroke(f->theme->ink, 1.8f * u, -1));
        drawlist_text(dl, f->font,
                      lat >= 0 ? "precession: clockwise" : "precession: counter-clockwise",
                      (Vec2){c.x + r + 8 * u, c.y - 0.7f * r}, 0.9f * f->fs,
                      ANCHOR_LEFT | ANCHOR_VCENTER,
                      FONT_REGULAR, 0, f->theme->ink, -1);
        if (i >= 0)
            segment(dl, o, panel_map(p, se->x[i], se->y[i]), stroke(f->theme->muted, 1.5f * u, -1));
        /* the point under the pivot, as an open ring under the paths: the rosette's centre,
         * where every swing passes, stays in sight */
        drawlist_disc(dl, o, 3.5f * u, color_alpha(f->theme->halo, 0), f->theme->ink, 1.2f * u, -1);
    }
}

/* --- simple pendulum: support, rod ------------------------------------------------------------ */

static void pendulum_extent(const Figure *f, double *b)
{
    double l = param(f, 0, "l");
    b[0] = fmin(b[0], -l), b[1] = fmax(b[1], l), b[2] = fmin(b[2], -l), b[3] = fmax(b[3], 0.2 * l);
}

static void pendulum_draw(const Figure *f, const PanelState *p, double t, int layer, DrawList *dl)
{
    float u = f->u;
    Vec2 o = panel_map(p, 0, 0);
    if (layer == 1) {
        drawlist_disc(dl, o, 3.5f * u, f->theme->halo, f->theme->ink, 1.2f * u, -1);
        return;
    }
    segment(dl, (Vec2){o.x - 30 * u, o.y}, (Vec2){o.x + 30 * u, o.y},
            stroke(f->theme->ink, 2 * u, -1));
    for (float x = o.x - 26 * u; x < o.x + 30 * u; x += 8 * u)
        segment(dl, (Vec2){x, o.y}, (Vec2){x + 6 * u, o.y - 6 * u},
                stroke(f->theme->muted, fmaxf(1, u), -1));
    for (int m = 0; m < f->s->n_members; m++) {
        const Series *se = &p->series[m];
        int i = figure_series_index_at(se, t);
        if (i >= 0)
            segment(dl, o, panel_map(p, se->x[i], se->y[i]), stroke(f->theme->ink, 1.5f * u, -1));
    }
}

static const Decor decors[] = {
    {"kepler", {"GM", NULL}, {"x", "y", "vx", "vy", NULL}, kepler_draw, NULL},
    {"incline_projectile", {"beta", NULL}, {"x", "y", NULL}, incline_draw, incline_extent},
    {"foucault", {"lat", NULL}, {NULL}, foucault_draw, NULL},
    {"pendulum", {"l", NULL}, {NULL}, pendulum_draw, pendulum_extent},
};

static const Decor *find_decor(const SystemClass *sys)
{
    for (size_t i = 0; i < sizeof decors / sizeof decors[0]; i++)
        if (!strcmp(decors[i].system, sys->name))
            return &decors[i];
    return NULL;
}

static const Decor *find(const Figure *f)
{
    return find_decor(f->s->sys);
}

/* Check one Decor against the system's descriptors. */
static int check_decor(const Decor *d, const SystemClass *sys, char *err, size_t errsz)
{
    for (int k = 0; d->params[k]; k++)
        if (system_param_index(sys, d->params[k]) < 0) {
            snprintf(err, errsz,
                     "the decorations of system '%s' read parameter '%s', which it "
                     "does not have",
                     sys->name, d->params[k]);
            return -EINVAL;
        }
    for (int k = 0; d->state[k]; k++)
        if (k >= sys->n_state || strcmp(sys->state[k].name, d->state[k])) {
            snprintf(err, errsz,
                     "the decorations of system '%s' read state variable %d as '%s', "
                     "but it is '%s'",
                     sys->name, k, d->state[k], k < sys->n_state ? sys->state[k].name : "(none)");
            return -EINVAL;
        }
    return 0;
}

int decor_check(const SystemClass *sys, char *err, size_t errsz)
{
    const Decor *d = find_decor(sys);
    return d ? check_decor(d, sys, err, errsz) : 0;
}

int decor_check_all(char *err, size_t errsz)
{
    for (size_t i = 0; i < sizeof decors / sizeof decors[0]; i++) {
        const SystemClass *sys = system_find(decors[i].system);
        if (!sys) {
            snprintf(err, errsz, "decorations for an unknown system '%s'", decors[i].system);
            return -EINVAL;
        }
        int rc = check_decor(&decors[i], sys, err, errsz);
        if (rc < 0)
            return rc;
    }
    return 0;
}

void decor_draw(const Figure *f, const PanelState *p, double t, int layer, DrawList *dl)
{
    /* a panel that draws its own mechanism ([shape.*] bodies, supports, strings) gets no stock
     * decorations; vectors, angle arcs and dimensions only annotate, and keep them */
    for (int i = 0; i < f->s->n_shapes; i++) {
        const SceneShape *sh = &f->s->shapes[i];
        if (sh->panel == p->index && sh->kind != SHAPE_ARROW && sh->kind != SHAPE_ARC &&
            sh->kind != SHAPE_DIMENSION)
            return;
    }
    const Decor *d = find(f);
    DrawRole was = dl->role;
    drawlist_set_role(dl, ROLE_DECOR);
    if (d)
        d->draw(f, p, t, layer, dl);
    drawlist_set_role(dl, was);
}

void decor_extent(const Figure *f, double *xmin, double *xmax, double *ymin, double *ymax)
{
    const Decor *d = find(f);
    double b[4] = {*xmin, *xmax, *ymin, *ymax};
    if (d && d->extent)
        d->extent(f, b);
    *xmin = b[0], *xmax = b[1], *ymin = b[2], *ymax = b[3];
}
