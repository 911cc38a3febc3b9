/* test_figure.c - the visual stage (src/visual/figure.c and its painters) on shipped scenes:
 * limits and labels fixed over an animation, still figures differing from frames only by the
 * moving markers, geometry inside the image, phase-portrait wrap breaks, unwrapped angle axes,
 * determinism, and labels that the font accepts. No GL: everything is checked on the draw list. */
#include "check.h"
#include "fonttest.h"
#include "pipeline/runs.h"
#include "scene/scene.h"
#include "text/font_layout.h"
#include "visual/figure.h"
#include "visual/boxes.h"
#include "visual/figure_int.h" /* decor_check */

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#ifndef MECHANIM_ROOT
#define MECHANIM_ROOT "."
#endif

#define W 1280
#define H 720

/* A scene with its runs and prepared figure. */
typedef struct Fixture {
    Scene *s;
    SceneRuns runs;
    Figure *fig;
} Fixture;

static Font *font;

/* Load, simulate and prepare scene `path` with the --set overrides ov[0..n_ov). */
static int fixture_open_set(Fixture *fx, const char *path, const char *const *ov, int n_ov,
                            const double *times, int n_times)
{
    char err[512] = "";
    memset(fx, 0, sizeof *fx);
    int rc = scene_load(&fx->s, path, ov, n_ov, err, sizeof err);
    /* labels that show the run's variables (a clock) change by design from frame to frame;
     * freeze them so the checks below see what must not change: limits, ticks, titles */
    for (int i = 0; !rc && i < fx->s->n_labels; i++)
        if (fx->s->labels[i].dynamic)
            fx->s->labels[i].dynamic = 0, strcpy(fx->s->labels[i].text, "clock");
    /* the same for the animation's own clock (test_clock checks it) */
    if (!rc && getenv("MECHANIM_TEST_CLOCK") == NULL)
        fx->s->clock = 0;
    if (!rc)
        rc = runs_simulate(fx->s, times, n_times, &fx->runs, err, sizeof err);
    if (!rc)
        rc = figure_prepare(&fx->fig, fx->s, fx->runs.r, (const double *const *)fx->runs.sweep, font, W, H, err, sizeof err);
    if (rc)
        printf("      %s: %s\n", path, err);
    return rc;
}

static int fixture_open(Fixture *fx, const char *path, const double *times, int n_times)
{
    return fixture_open_set(fx, path, NULL, 0, times, n_times);
}

static void fixture_close(Fixture *fx)
{
    figure_free(&fx->fig);
    runs_free(&fx->runs);
    scene_free(&fx->s);
}

/* The panel [panel.NAME] of fx's figure (the first when there is none: the check fails). */
static const PanelState *panel_named(const Fixture *fx, const char *name)
{
    for (int i = 0; i < fx->fig->n_panels; i++)
        if (!strcmp(fx->s->panels[i].name, name))
            return &fx->fig->panels[i];
    printf("      no panel '%s'\n", name);
    return &fx->fig->panels[0];
}

static int frame(const Fixture *fx, double t, int still, DrawList *dl)
{
    drawlist_init(dl, 1, 1, (Color){0, 0, 0, 1});
    return figure_frame(fx->fig, t, still, dl);
}

/* ---- comparisons of draw lists ------------------------------------------------------------- */

static const char *text_of(const DrawList *dl, const DrawItem *it)
{
    return dl->text + it->text_off;
}

/* Items a and b are the same picture element (points and text compared by content). */
static int item_equal(const DrawList *da, const DrawItem *a, const DrawList *db, const DrawItem *b)
{
    if (a->kind != b->kind || a->clip != b->clip || a->count != b->count ||
        memcmp(&a->color, &b->color, sizeof a->color) || a->width != b->width ||
        a->center.x != b->center.x || a->center.y != b->center.y || a->radius != b->radius ||
        a->size != b->size || a->anchor != b->anchor || a->font != b->font ||
        a->angle != b->angle || (a->alpha_first < 0) != (b->alpha_first < 0))
        return 0;
    if (a->kind == DRAW_TEXT)
        return !strcmp(text_of(da, a), text_of(db, b));
    if (a->count && memcmp(da->pts + a->first, db->pts + b->first, (size_t)a->count * sizeof(Vec2)))
        return 0;
    return 1;
}

typedef int (*ItemFilter)(const DrawItem *it);
static int is_text(const DrawItem *it)
{
    return it->kind == DRAW_TEXT;
}
/* Unclipped items other than discs: axes, ticks, decorations (marks and moving markers are
 * discs drawn unclipped so that they stay whole on the frame) */
static int is_unclipped(const DrawItem *it)
{
    return it->clip < 0 && it->kind != DRAW_DISC;
}
static int is_not_disc(const DrawItem *it)
{
    return it->kind != DRAW_DISC;
}

/* The items of a and b that pass `keep` are equal, in order; the count kept goes to *n. */
static int filtered_equal(const DrawList *a, const DrawList *b, ItemFilter keep, int *n)
{
    int i = 0, j = 0, kept = 0;
    for (;;) {
        while (i < a->n_items && !keep(&a->items[i]))
            i++;
        while (j < b->n_items && !keep(&b->items[j]))
            j++;
        if (i == a->n_items || j == b->n_items)
            break;
        if (!item_equal(a, &a->items[i], b, &b->items[j])) {
            printf("      item %d differs from item %d\n", i, j);
            return 0;
        }
        i++, j++, kept++;
    }
    if (n)
        *n = kept;
    return i == a->n_items && j == b->n_items;
}

static int count_kind(const DrawList *dl, DrawKind k)
{
    int n = 0;
    for (int i = 0; i < dl->n_items; i++)
        n += dl->items[i].kind == k;
    return n;
}

/* Is p inside r (with tol px of slack)? */
static int inside(Vec2 p, Rect r, float tol)
{
    return p.x >= r.x0 - tol && p.x <= r.x1 + tol && p.y >= r.y0 - tol && p.y <= r.y1 + tol;
}

/* Every point of every stroke/polygon, and every disc centre, lies in its clip rectangle (or in
 * the image when unclipped); text anchors lie in the image. */
static int geometry_inside(const DrawList *dl)
{
    const Rect image = {0, 0, (float)dl->width, (float)dl->height};
    int bad = 0;
    for (int i = 0; i < dl->n_items; i++) {
        const DrawItem *it = &dl->items[i];
        if (it->clip >= dl->n_clips) {
            printf("      item %d: clip %d of %d\n", i, it->clip, dl->n_clips);
            return 0;
        }
        Rect r = it->clip >= 0 ? dl->clips[it->clip] : image;
        /* 1 px: strokes are centred on whole-pixel + 0.5 edges of the axes frame */
        const float tol = 1.0f;
        if (it->kind == DRAW_DISC || it->kind == DRAW_TEXT) {
            if (!inside(it->center, it->kind == DRAW_TEXT ? image : r, tol)) {
                if (bad++ < 3)
                    printf("      item %d (%s): anchor (%.1f, %.1f) outside\n", i,
                           it->kind == DRAW_TEXT ? text_of(dl, it) : "disc", it->center.x,
                           it->center.y);
            }
            continue;
        }
        for (int k = 0; k < it->count; k++) {
            Vec2 p = dl->pts[it->first + k];
            if (!inside(p, r, tol) || !isfinite(p.x) || !isfinite(p.y)) {
                if (bad++ < 3)
                    printf("      item %d point %d (%.1f, %.1f) outside clip %d\n", i, k, p.x, p.y,
                           it->clip);
                break;
            }
        }
    }
    return bad == 0;
}

/* Every text item lays out with the font, and the draw list carries that measurement. */
static int texts_lay_out(const DrawList *dl)
{
    int n = 0;
    for (int i = 0; i < dl->n_items; i++) {
        const DrawItem *it = &dl->items[i];
        if (it->kind != DRAW_TEXT)
            continue;
        TextLayout l;
        if (it->text_error || font_layout(font, text_of(dl, it), it->size, it->font, &l) != 0) {
            printf("      label \"%s\" does not lay out\n", text_of(dl, it));
            return 0;
        }
        int same = it->glyph_count == l.n && it->box.width == l.width &&
                   it->box.ascent == l.ascent && it->box.descent == l.descent;
        font_layout_free(&l);
        if (!same) {
            printf("      label \"%s\": the draw list's box is not the layout's\n",
                   text_of(dl, it));
            return 0;
        }
        n++;
    }
    return n > 0;
}

/* ---- the scenes ---------------------------------------------------------------------------- */

/* Checks every scene gets: two frames, a still, bounds, labels, determinism. */
static void common_checks(const char *tag, const char *path, const Fixture *fx, double ta,
                          double tb, int markers)
{
    char name[160];
    DrawList a, b, still, again;
    int rc = frame(fx, ta, 0, &a);
    rc |= frame(fx, tb, 0, &b);
    rc |= frame(fx, tb, 1, &still);
    snprintf(name, sizeof name, "%s: frames build", tag);
    CHECK(name, rc == 0 && a.width == W && a.height == H && a.n_items > 0);

    snprintf(name, sizeof name, "%s: frames at t=%g and t=%g differ", tag, ta, tb);
    CHECK(name, drawlist_digest(&a) != drawlist_digest(&b));
    int n_text = 0, n_static = 0;
    snprintf(name, sizeof name, "%s: the same text items at both times (fixed limits, ticks)", tag);
    CHECK(name, filtered_equal(&a, &b, is_text, &n_text) && n_text > 0);
    snprintf(name, sizeof name, "%s: unclipped items (axes, ticks, decorations) identical", tag);
    CHECK(name, filtered_equal(&a, &b, is_unclipped, &n_static) && n_static > n_text);

    int n_rest = 0;
    snprintf(name, sizeof name, "%s: still and frame differ only in discs", tag);
    CHECK(name, filtered_equal(&b, &still, is_not_disc, &n_rest) && n_rest > 0);
    snprintf(name, sizeof name, "%s: the frame has %d more disc(s) (moving markers)", tag, markers);
    CHECK(name, count_kind(&b, DRAW_DISC) - count_kind(&still, DRAW_DISC) == markers);
    if (count_kind(&b, DRAW_DISC) - count_kind(&still, DRAW_DISC) != markers)
        printf("      discs: frame %d, still %d\n", count_kind(&b, DRAW_DISC),
               count_kind(&still, DRAW_DISC));

    snprintf(name, sizeof name, "%s: geometry inside the image and clip rects (t=%g)", tag, ta);
    CHECK(name, geometry_inside(&a));
    snprintf(name, sizeof name, "%s: geometry inside the image and clip rects (still)", tag);
    CHECK(name, geometry_inside(&still));
    snprintf(name, sizeof name, "%s: every label measured as the font lays it out", tag);
    CHECK(name, texts_lay_out(&a) && texts_lay_out(&still));

    /* the same frame twice from one figure, then from a freshly built pipeline */
    frame(fx, ta, 0, &again);
    snprintf(name, sizeof name, "%s: the same frame twice has one digest", tag);
    CHECK(name, drawlist_digest(&again) == drawlist_digest(&a));
    drawlist_free(&again);
    Fixture fy;
    double times[2] = {ta, tb};
    int ok = fixture_open(&fy, path, times, 2) == 0 && frame(&fy, ta, 0, &again) == 0;
    snprintf(name, sizeof name, "%s: a rebuilt pipeline gives the same digest (determinism)", tag);
    CHECK(name, ok && drawlist_digest(&again) == drawlist_digest(&a));
    drawlist_free(&again);
    fixture_close(&fy);

    drawlist_free(&a);
    drawlist_free(&b);
    drawlist_free(&still);
}

static void test_kepler(void)
{
    const char *path = MECHANIM_ROOT "/scenes/kepler_orbit.scene";
    double times[2] = {0.37, 2.9};
    Fixture fx;
    if (!CHECK("kepler: load, simulate, prepare", fixture_open(&fx, path, times, 2) == 0)) {
        fixture_close(&fx);
        return;
    }
    /* two plot markers (the energy panel's, and the (r, E) point on V_eff); the world panel's
     * body is drawn in stills too */
    common_checks("kepler", path, &fx, times[0], times[1], 2);

    /* t is clamped to the runs: a time past the end shows the end */
    DrawList end, past;
    frame(&fx, fx.s->t1, 0, &end);
    frame(&fx, fx.s->t1 + 0.5, 0, &past);
    CHECK("kepler: a time past t1 draws the frame at t1 (clamped)",
          drawlist_digest(&end) == drawlist_digest(&past));
    drawlist_free(&end);
    drawlist_free(&past);

    /* the figure is scaled: a 2x larger canvas doubles the text sizes */
    Figure *big = NULL;
    char err[256];
    DrawList small, large;
    frame(&fx, 1.0, 1, &small);
    int rc = figure_prepare(&big, fx.s, fx.runs.r, (const double *const *)fx.runs.sweep, font, 2 * W, 2 * H, err, sizeof err);
    drawlist_init(&large, 1, 1, (Color){0, 0, 0, 1});
    if (rc == 0)
        figure_frame(big, 1.0, 1, &large);
    int ok = rc == 0 && large.width == 2 * W && count_kind(&small, DRAW_TEXT) > 0;
    for (int i = 0, j = 0; ok && i < small.n_items; i++) {
        if (small.items[i].kind != DRAW_TEXT)
            continue;
        while (j < large.n_items && large.items[j].kind != DRAW_TEXT)
            j++;
        ok = j < large.n_items && fabsf(large.items[j].size - 2 * small.items[i].size) < 1e-3f;
        j++;
    }
    CHECK("kepler: text scales with the canvas", ok);
    drawlist_free(&small);
    drawlist_free(&large);
    figure_free(&big);
    CHECK("figure_free: NULLs the pointer", big == NULL);
    fixture_close(&fx);
}

static void test_pendulum(void)
{
    const char *path = MECHANIM_ROOT "/scenes/pendulum_phase.scene";
    double times[2] = {0.8, 4.2};
    Fixture fx;
    if (!CHECK("pendulum: load, simulate, prepare", fixture_open(&fx, path, times, 2) == 0)) {
        fixture_close(&fx);
        return;
    }
    /* every one of the 12 members has marker = yes in the plot */
    common_checks("pendulum", path, &fx, times[0], times[1], fx.s->n_members);

    /* the theta axis wraps into [-pi, pi): curves break instead of crossing the plot */
    DrawList dl;
    frame(&fx, fx.s->t1, 1, &dl);
    int n_data = 0, long_segments = 0;
    for (int i = 0; i < dl.n_items; i++) {
        const DrawItem *it = &dl.items[i];
        if (it->kind != DRAW_POLYLINE || it->clip < 0)
            continue;
        n_data++;
        const Rect r = dl.clips[it->clip];
        for (int k = 1; k < it->count; k++)
            long_segments +=
                fabsf(dl.pts[it->first + k].x - dl.pts[it->first + k - 1].x) > 0.5f * (r.x1 - r.x0);
    }
    CHECK("pendulum: no segment longer than half the plot width (wrap breaks)", long_segments == 0);
    /* not vacuous: the rotations pass the wrap, so there are more pieces than curves */
    CHECK("pendulum: rotations are broken into pieces at the wrap",
          n_data > fx.s->n_members + fx.s->n_overlays);
    drawlist_free(&dl);
    fixture_close(&fx);
}

/* A plot panel with a y wrap and event marks: the landing mark must be wrapped like the curve. */
static void test_wrapped_events(void)
{
    char dir[] = "/tmp/mechanim_test_figure_XXXXXX", path[128];
    if (!mkdtemp(dir)) {
        CHECK("wrap+events: mkdtemp", 0);
        return;
    }
    snprintf(path, sizeof path, "%s/wrapped.scene", dir);
    FILE *fp = fopen(path, "w");
    if (fp) {
        fputs("[system]\nname = incline_projectile\nbeta = 20*deg\nu = 20\nalpha = 60*deg\n"
              "[time]\nt1 = 5\nsamples = 400\n"
              "[family.shot]\nmark_events = yes\nmarker = no\n"
              "[panel.h]\nkind = plot\nx = t\ny = y\nywrap = -1, 1\n",
              fp);
        fclose(fp);
    }
    Fixture fx;
    int rc = fixture_open(&fx, path, NULL, 0);
    CHECK("wrap+events: load, simulate, prepare", rc == 0);
    if (rc == 0) {
        DrawList dl;
        frame(&fx, fx.s->t1, 1, &dl);
        int discs = count_kind(&dl, DRAW_DISC);
        CHECK("wrap+events: the landing is marked", discs == 1 && fx.runs.r[0].stopped);
        CHECK("wrap+events: the landing mark lies in the plot (wrapped y)", geometry_inside(&dl));
        drawlist_free(&dl);
    }
    fixture_close(&fx);
    remove(path);
    rmdir(dir);
}

/* Foucault's swing-plane azimuth (defined modulo 180°, folded into (-90°, 90°] by the system)
 * with yunwrap = 180: one curve from 0° down to -180° (half a precession period), degree ticks
 * from -180° to 0°. */
static void test_foucault_unwrap(void)
{
    const char *path = MECHANIM_ROOT "/scenes/foucault_pendulum.scene";
    Fixture fx;
    if (!CHECK("foucault: load, simulate, prepare", fixture_open(&fx, path, NULL, 0) == 0)) {
        fixture_close(&fx);
        return;
    }
    const PanelState *p = NULL;
    for (int i = 0; i < fx.fig->n_panels; i++)
        if (!strcmp(fx.s->panels[i].name, "azimuth"))
            p = &fx.fig->panels[i];
    const Series *se = p ? &p->series[0] : NULL;
    if (!CHECK("foucault: the azimuth panel has the run", se && se->n > 100)) {
        fixture_close(&fx);
        return;
    }
    int jumps = 0;
    for (int i = 1; i < se->n; i++)
        jumps += fabs(se->y[i] - se->y[i - 1]) > 45;
    CHECK("foucault: the azimuth never jumps (unwrapped)", jumps == 0);
    /* not vacuous: the system's azimuth stays in (-90°, 90°]; the curve spans twice that */
    CHECK_NEAR("foucault: it starts at 0°", se->y[0], 0, 1e-9);
    /* -Ω sin λ T_prec / 2 = -180°; the bob's swing adds a wobble of a few degrees */
    CHECK_NEAR("foucault: it ends near -180°", se->y[se->n - 1], -180, 5);
    /* the axis label gives the unit ("(°)"), so the ticks are bare numbers */
    CHECK("foucault: degree ticks from -180° to 0°", p->yt.n >= 3 && p->yt.value[0] == -180 &&
                                                         p->yt.value[p->yt.n - 1] == 0 &&
                                                         !strcmp(p->yt.label[0], "\xe2\x88\x92"
                                                                                 "180"));
    CHECK("foucault: the limits hold the line with a small margin",
          p->ylo < -180 && p->ylo > -195 && p->yhi > 0 && p->yhi < 15);
    fixture_close(&fx);
}

/* An event on an unwrapped axis: x folded into [0, 4) by the expression and unwrapped with
 * period 4 is the distance again, and the landing mark sits at the end of that curve. */
static void test_unwrapped_events(void)
{
    char dir[] = "/tmp/mechanim_test_figure_XXXXXX", path[128];
    if (!mkdtemp(dir)) {
        CHECK("unwrap+events: mkdtemp", 0);
        return;
    }
    snprintf(path, sizeof path, "%s/unwrapped.scene", dir);
    FILE *fp = fopen(path, "w");
    if (fp) {
        fputs("[system]\nname = incline_projectile\nbeta = 20*deg\nu = 20\nalpha = 60*deg\n"
              "[time]\nt1 = 5\nsamples = 400\n"
              "[family.shot]\nmark_events = yes\nmarker = no\n"
              "[panel.h]\nkind = plot\nx = t\ny = x - 4*floor(x/4)\nyunwrap = 4\n",
              fp);
        fclose(fp);
    }
    Fixture fx;
    int rc = fixture_open(&fx, path, NULL, 0);
    CHECK("unwrap+events: load, simulate, prepare", rc == 0);
    if (rc == 0) {
        const Series *se = &fx.fig->panels[0].series[0];
        double top = 0;
        for (int i = 0; i < se->n; i++)
            top = fmax(top, se->y[i]);
        CHECK("unwrap+events: the folded distance comes back whole (past 8 m)", top > 8);
        CHECK("unwrap+events: one landing", se->n_events == 1 && fx.runs.r[0].stopped);
        CHECK_NEAR("unwrap+events: the landing mark is on the curve's end", se->ev_y[0],
                   se->y[se->n - 1], 1e-9);
        DrawList dl;
        frame(&fx, fx.s->t1, 1, &dl);
        CHECK("unwrap+events: the mark lies in the plot", geometry_inside(&dl));
        drawlist_free(&dl);
    }
    fixture_close(&fx);
    remove(path);
    rmdir(dir);
}

/* The stock decorations read their system's parameters and state by name and index: a
 * renamed parameter or a reordered state is an error, not a decoration drawn at 0. */
static void test_decor_names(void)
{
    char err[256] = "";
    CHECK("every system's decorations match its descriptors",
          decor_check_all(err, sizeof err) == 0);
    const SystemClass *kepler = system_find("kepler");
    if (!kepler || kepler->n_param > 16 || kepler->n_state > 16)
        return;
    SystemClass renamed = *kepler, reordered = *kepler;
    SysParam params[16];
    memcpy(params, kepler->params, sizeof params[0] * (size_t)kepler->n_param);
    for (int i = 0; i < kepler->n_param; i++)
        if (!strcmp(params[i].name, "GM"))
            params[i].name = "mu";
    renamed.params = params;
    CHECK("a renamed parameter is an error naming it",
          decor_check(&renamed, err, sizeof err) < 0 && strstr(err, "parameter 'GM'"));
    SysVar state[16];
    memcpy(state, kepler->state, sizeof state[0] * (size_t)kepler->n_state);
    SysVar x = state[0];
    state[0] = state[1], state[1] = x;
    reordered.state = state;
    CHECK("a reordered state is an error naming it",
          decor_check(&reordered, err, sizeof err) < 0 && strstr(err, "state variable 0 as 'x'"));
}

/* Index of the last item of `kind` drawn with colour c (any alpha when alpha < 0), or -1. */
static int last_item(const DrawList *dl, DrawKind kind, Color c, int dashed)
{
    int k = -1;
    for (int i = 0; i < dl->n_items; i++) {
        const DrawItem *it = &dl->items[i];
        if (it->kind == kind && it->color.r == c.r && it->color.g == c.g && it->color.b == c.b &&
            (dashed < 0 || (it->dash_on > 0) == dashed))
            k = i;
    }
    return k;
}

/* Semantic draw order: the mechanism under the runs' paths, bodies over them, closed forms over
 * the runs, marks on the frame drawn whole. */
static void test_draw_order(void)
{
    Fixture fx;
    DrawList dl;
    if (fixture_open(&fx, MECHANIM_ROOT "/scenes/lagrange_wedge.scene", NULL, 0) == 0 &&
        frame(&fx, fx.s->t1, 1, &dl) == 0) {
        int path = last_item(&dl, DRAW_POLYLINE, fx.s->members[0].color, 0);
        /* the wedge (#d9d9d9) and the block (#e69f00) as their filled polygons */
        Color wedge = {0xd9 / 255.0f, 0xd9 / 255.0f, 0xd9 / 255.0f, 1};
        Color block = {0xe6 / 255.0f, 0x9f / 255.0f, 0x00 / 255.0f, 1};
        int first_path = -1, wedge_at = last_item(&dl, DRAW_POLYGON, wedge, -1);
        int block_at = last_item(&dl, DRAW_POLYGON, block, -1);
        for (int i = 0; i < dl.n_items && first_path < 0; i++)
            if (i == path || (dl.items[i].kind == DRAW_POLYLINE &&
                              dl.items[i].color.b == fx.s->members[0].color.b &&
                              dl.items[i].color.r == fx.s->members[0].color.r))
                first_path = i;
        CHECK("lagrange_wedge: the block's path is drawn over the wedge",
              path >= 0 && wedge_at >= 0 && first_path > wedge_at);
        CHECK("lagrange_wedge: the block, a body, is drawn over the path that leads to it",
              first_path >= 0 && block_at > first_path);
        drawlist_free(&dl);
    }
    fixture_close(&fx);
    if (fixture_open(&fx, MECHANIM_ROOT "/scenes/coriolis_throw.scene", NULL, 0) == 0 &&
        frame(&fx, fx.s->t1, 1, &dl) == 0) {
        int last_run = -1, first_overlay = -1;
        for (int m = 0; m < fx.s->n_members; m++) {
            int k = last_item(&dl, DRAW_POLYLINE, fx.s->members[m].color, 0);
            last_run = k > last_run ? k : last_run;
        }
        for (int i = 0; i < dl.n_items && first_overlay < 0; i++)
            if (dl.items[i].kind == DRAW_POLYLINE && dl.items[i].dash_on > 0 &&
                dl.items[i].clip >= 0)
                first_overlay = i;
        /* both panels: the first dashed closed form comes after the first panel's runs */
        int runs_panel1 = -1;
        for (int i = 0; i < first_overlay; i++)
            if (dl.items[i].kind == DRAW_POLYLINE &&
                dl.items[i].clip == dl.items[first_overlay].clip)
                runs_panel1 = i;
        CHECK("coriolis_throw: the dashed closed forms are drawn over the runs",
              last_run >= 0 && first_overlay > 0 && runs_panel1 >= 0);
        int over = 1;
        for (int i = first_overlay; i < dl.n_items; i++)
            if (dl.items[i].kind == DRAW_POLYLINE &&
                dl.items[i].clip == dl.items[first_overlay].clip && dl.items[i].dash_on == 0 &&
                dl.items[i].color.a < 1)
                over = 0;
        CHECK("coriolis_throw: no translucent run is drawn over a closed form", over);
        drawlist_free(&dl);
    }
    fixture_close(&fx);
    if (fixture_open(&fx, MECHANIM_ROOT "/scenes/gravity_height.scene", NULL, 0) == 0 &&
        frame(&fx, fx.s->t1, 1, &dl) == 0) {
        int discs = 0, whole = 1;
        for (int i = 0; i < dl.n_items; i++)
            if (dl.items[i].kind == DRAW_DISC) {
                discs++;
                whole &= dl.items[i].clip == -1;
            }
        CHECK("gravity_height: the landing marks on the frame are drawn whole (unclipped)",
              discs >= 3 && whole);
        drawlist_free(&dl);
    }
    fixture_close(&fx);
}

/* Data and overlay segments of dl that cross the legend box of the panel whose legend is
 * the k-th ROLE_LEGEND polygon; -1 when there is no such legend. */
static int ink_under_legend(const DrawList *dl, int k)
{
    const DrawItem *box = NULL;
    for (int i = 0; i < dl->n_items && !box; i++)
        if (dl->items[i].role == ROLE_LEGEND && dl->items[i].kind == DRAW_POLYGON && k-- == 0)
            box = &dl->items[i];
    if (!box)
        return -1;
    Rect r = {INFINITY, INFINITY, -INFINITY, -INFINITY};
    for (int j = 0; j < box->count; j++) {
        Vec2 v = dl->pts[box->first + j];
        r.x0 = fminf(r.x0, v.x), r.y0 = fminf(r.y0, v.y), r.x1 = fmaxf(r.x1, v.x),
        r.y1 = fmaxf(r.y1, v.y);
    }
    int n = 0;
    for (int i = 0; i < dl->n_items; i++) {
        const DrawItem *it = &dl->items[i];
        if (it->kind != DRAW_POLYLINE || (it->role != ROLE_DATA && it->role != ROLE_OVERLAY))
            continue;
        for (int j = 0; j < it->count; j++) {
            Vec2 v = dl->pts[it->first + j];
            n += v.x >= r.x0 && v.x <= r.x1 && v.y >= r.y0 && v.y <= r.y1;
        }
    }
    return n;
}

/* legend = best puts the legend where no curve runs (the review's incline_block and
 * kepler_conics, whose corner legends covered a curve), and keeps it there in every frame. */
static void test_legend_best(void)
{
    static const char *scenes[] = {"incline_block", "kepler_conics", "drag_fall"};
    for (int k = 0; k < 3; k++) {
        char path[256], name[160];
        snprintf(path, sizeof path, MECHANIM_ROOT "/scenes/%s.scene", scenes[k]);
        Fixture fx;
        DrawList still, early;
        if (fixture_open(&fx, path, NULL, 0) != 0)
            continue;
        int rc = frame(&fx, fx.s->t1, 1, &still);
        rc |= frame(&fx, fx.s->t0 + 0.3 * (fx.s->t1 - fx.s->t0), 0, &early);
        snprintf(name, sizeof name, "%s: legend = best leaves no curve under the legend",
                 scenes[k]);
        CHECK(name, rc == 0 && ink_under_legend(&still, 0) == 0);
        int same = 1;
        for (int i = 0, j = 0; i < still.n_items && j < early.n_items; i++, j++) {
            while (i < still.n_items &&
                   !(still.items[i].role == ROLE_LEGEND && still.items[i].kind == DRAW_POLYGON))
                i++;
            while (j < early.n_items &&
                   !(early.items[j].role == ROLE_LEGEND && early.items[j].kind == DRAW_POLYGON))
                j++;
            if (i < still.n_items && j < early.n_items)
                same &= !memcmp(&still.pts[still.items[i].first], &early.pts[early.items[j].first],
                                4 * sizeof(Vec2));
        }
        snprintf(name, sizeof name, "%s: the legend does not move during the animation", scenes[k]);
        CHECK(name, same);
        drawlist_free(&still);
        drawlist_free(&early);
        fixture_close(&fx);
    }
}

/* two_body's world panels share one scale (share = scale): a data unit spans the same px in
 * both, and without the key it would not (the CM frame's orbits are smaller). */
static void test_share_scale(void)
{
    const char *path = MECHANIM_ROOT "/scenes/two_body.scene";
    double times[1] = {1};
    Fixture fx;
    if (!CHECK("two_body: load, simulate, prepare", fixture_open(&fx, path, times, 1) == 0)) {
        fixture_close(&fx);
        return;
    }
    const PanelState *a = &fx.fig->panels[0], *b = &fx.fig->panels[1];
    double ka = (a->axes.x1 - a->axes.x0) / (a->xhi - a->xlo);
    double kb = (b->axes.x1 - b->axes.x0) / (b->xhi - b->xlo);
    double kby = (b->axes.y1 - b->axes.y0) / (b->yhi - b->ylo);
    CHECK_NEAR("two_body: one px per metre in both panels", kb / ka, 1, 1e-12);
    CHECK_NEAR("two_body: the shared scale keeps the aspect equal", kby / kb, 1, 1e-12);
    fixture_close(&fx);
    /* the same scene without share: each panel takes its own scale (0.92 of each other) */
    Scene *s = NULL;
    char err[512];
    const char *ov[2] = {"panel.lab.share=none", "panel.cmframe.share=none"};
    SceneRuns runs = {0};
    Figure *fig = NULL;
    int ok = scene_load(&s, path, ov, 2, err, sizeof err) == 0 &&
             runs_simulate(s, times, 1, &runs, err, sizeof err) == 0 &&
             figure_prepare(&fig, s, runs.r, (const double *const *)runs.sweep, font, W, H, err, sizeof err) == 0;
    if (ok) {
        a = &fig->panels[0], b = &fig->panels[1];
        ka = (a->axes.x1 - a->axes.x0) / (a->xhi - a->xlo);
        kb = (b->axes.x1 - b->axes.x0) / (b->xhi - b->xlo);
    }
    printf("      without share: the CM frame's scale is %.4f of the lab frame's\n", ok ? kb / ka : 0);
    CHECK("two_body without share: the scales differ by over 5 %", ok && fabs(kb / ka - 1) > 0.05);
    figure_free(&fig);
    runs_free(&runs);
    scene_free(&s);
}

/* ---- themes -------------------------------------------------------------------------------- */

static const char *const THEMED[] = {"pendulum_phase", "kepler_orbit",   "incline_projectile",
                                     "accretion",      "lagrange_wedge", "foucault_pendulum"};

/* The still of shipped scene `name` under --set scene.theme=theme ("" for none) into dl. */
static int themed_still(const char *name, const char *theme, DrawList *dl, Fixture *fx)
{
    char path[256], set[64];
    snprintf(path, sizeof path, MECHANIM_ROOT "/scenes/%s.scene", name);
    snprintf(set, sizeof set, "scene.theme=%s", theme);
    const char *ov[] = {set};
    int rc = fixture_open_set(fx, path, ov, theme[0] ? 1 : 0, NULL, 0);
    drawlist_init(dl, 1, 1, (Color){0, 0, 0, 1});
    return rc ? rc : figure_frame(fx->fig, fx->s->t1, 1, dl);
}

static int color_eq(Color a, Color b)
{
    return a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a;
}

/* sRGB lightness as a rough 0..1 scale: the mean of the channels. */
static float lightness(Color c)
{
    return (c.r + c.g + c.b) / 3;
}

/* WCAG 2 contrast ratio of colours a and b (opaque sRGB), 1 to 21. */
static double contrast(Color a, Color b)
{
    double l[2];
    for (int i = 0; i < 2; i++) {
        const Color c = i ? b : a;
        double ch[3] = {c.r, c.g, c.b}, lin[3];
        for (int k = 0; k < 3; k++)
            lin[k] = ch[k] <= 0.04045 ? ch[k] / 12.92 : pow((ch[k] + 0.055) / 1.055, 2.4);
        l[i] = 0.2126 * lin[0] + 0.7152 * lin[1] + 0.0722 * lin[2];
    }
    return (fmax(l[0], l[1]) + 0.05) / (fmin(l[0], l[1]) + 0.05);
}

/* light is the look of before: `theme = light` draws the same list as no theme, with the
 * painters' old constants (the golden tests hold the pixels). */
static void test_theme_light(void)
{
    for (size_t k = 0; k < sizeof THEMED / sizeof THEMED[0]; k++) {
        Fixture fa, fb;
        DrawList a, b;
        char name[160];
        int rc = themed_still(THEMED[k], "", &a, &fa) | themed_still(THEMED[k], "light", &b, &fb);
        snprintf(name, sizeof name, "%s: theme = light draws the same list as no theme", THEMED[k]);
        CHECK(name, rc == 0 && drawlist_digest(&a) == drawlist_digest(&b));
        int ink = 0, other = 0;
        for (int i = 0; i < a.n_items; i++) {
            const DrawItem *it = &a.items[i];
            if (it->kind == DRAW_TEXT && it->role == ROLE_FRAME)
                ink += color_eq(it->color, (Color){0.15f, 0.15f, 0.15f, 1}), other++;
        }
        snprintf(name, sizeof name, "%s: light frame texts in the ink of before (0.15 grey)",
                 THEMED[k]);
        CHECK(name, other > 0 && ink == other);
        drawlist_free(&a), drawlist_free(&b);
        fixture_close(&fa), fixture_close(&fb);
    }
}

/* dark: a dark background, no text in the light theme's inks, every text readable on the
 * background (WCAG contrast at least 3, what large text needs; the Okabe-Ito vermillion of a
 * label has 4.4), a dark legend box and a dim grid. */
static void test_theme_dark(void)
{
    const Theme *t = theme_get(THEME_DARK), *light = theme_get(THEME_LIGHT);
    for (size_t k = 0; k < sizeof THEMED / sizeof THEMED[0]; k++) {
        Fixture fx;
        DrawList dl;
        char name[160];
        int rc = themed_still(THEMED[k], "dark", &dl, &fx);
        int texts = 0, dark_text = 0, boxes = 0, light_box = 0, grid = 0, bright_grid = 0;
        for (int i = 0; rc == 0 && i < dl.n_items; i++) {
            const DrawItem *it = &dl.items[i];
            if (it->kind == DRAW_TEXT) {
                texts++;
                dark_text += color_eq(it->color, light->ink) || color_eq(it->color, light->title) ||
                             contrast(it->color, dl.background) < 3;
            }
            if (it->role == ROLE_LEGEND && it->kind == DRAW_POLYGON)
                boxes++, light_box += !color_eq(it->color, t->legend_fill);
            /* grid lines (two points; a phase portrait's level lines, drawn with them, are
                 * meant to be seen and are brighter) */
            if (it->role == ROLE_GRID && it->count == 2)
                grid++, bright_grid += lightness(it->color) > 0.3f;
        }
        snprintf(name, sizeof name, "%s: dark background", THEMED[k]);
        CHECK(name, rc == 0 && color_eq(dl.background, t->background) &&
                        lightness(dl.background) < 0.15f);
        snprintf(name, sizeof name, "%s: dark: no text in a dark ink (%d of %d)", THEMED[k],
                 dark_text, texts);
        CHECK(name, texts > 0 && dark_text == 0);
        snprintf(name, sizeof name, "%s: dark: legend boxes dark, grid dim", THEMED[k]);
        CHECK(name, light_box == 0 && bright_grid == 0 && lightness(t->legend_fill) < 0.3f);
        if (k == 0)
            CHECK("pendulum_phase: dark: the legend and grid are there to be checked",
                  boxes == 1 && grid > 0);
        drawlist_free(&dl);
        fixture_close(&fx);
    }
}

/* grey: every curve, overlay, mark and legend sample is grey, and two curves of one panel
 * whose colours differ differ in grey level or dash pattern (unless both were greys as
 * written: the scene's own choice). */
static void test_theme_grey(void)
{
    static const char *const scenes[] = {"pendulum_phase", "incline_projectile", "accretion",
                                         "kepler_conics",  "drag_fall",          "rutherford",
                                         "bead_hoop",      "oscillator_forced",  "lagrange_atwood",
                                         "collision_1d"};
    for (size_t k = 0; k < sizeof scenes / sizeof scenes[0]; k++) {
        Fixture fx;
        DrawList dl;
        char name[160];
        int rc = themed_still(scenes[k], "grey", &dl, &fx), hued = 0, n = 0;
        for (int i = 0; rc == 0 && i < dl.n_items; i++) {
            const DrawItem *it = &dl.items[i];
            if (it->role != ROLE_DATA && it->role != ROLE_OVERLAY && it->role != ROLE_MARK &&
                it->role != ROLE_LEGEND)
                continue;
            n++;
            hued += it->color.r != it->color.g || it->color.g != it->color.b;
            hued += it->kind == DRAW_DISC &&
                    (it->color2.r != it->color2.g || it->color2.g != it->color2.b);
        }
        snprintf(name, sizeof name, "%s: grey: every data, overlay, mark and legend item grey",
                 scenes[k]);
        CHECK(name, rc == 0 && n > 0 && hued == 0);
        /* the curves of each panel, pairwise */
        const Scene *s = fx.s;
        int same = 0, pairs = 0;
        for (int p = 0; rc == 0 && p < fx.fig->n_panels; p++) {
            const PanelState *ps = &fx.fig->panels[p];
            int nc = s->n_members + s->n_overlays;
            for (int a = 0; a < nc; a++)
                for (int b = a + 1; b < nc; b++) {
                    int ma = a < s->n_members, mb = b < s->n_members;
                    int ka = a - (ma ? 0 : s->n_members), kb = b - (mb ? 0 : s->n_members);
                    const Series *sa = ma ? &ps->series[ka] : &ps->overlay[ka];
                    const Series *sb = mb ? &ps->series[kb] : &ps->overlay[kb];
                    Color ca = ma ? s->members[ka].color : s->overlays[ka].style.color;
                    Color cb = mb ? s->members[kb].color : s->overlays[kb].style.color;
                    if (!sa->n || !sb->n || color_eq(ca, cb) ||
                        (theme_is_neutral(ca) && theme_is_neutral(cb)))
                        continue;
                    const CurveLook *la = ma ? &fx.fig->member_look[ka] : &fx.fig->overlay_look[ka];
                    const CurveLook *lb = mb ? &fx.fig->member_look[kb] : &fx.fig->overlay_look[kb];
                    pairs++;
                    if (la->dash_on == lb->dash_on && fabsf(la->color.r - lb->color.r) < 0.3f) {
                        if (same++ < 3)
                            printf("      panel %d: curves %d and %d look alike\n", p + 1, a, b);
                    }
                }
        }
        snprintf(name, sizeof name,
                 "%s: grey: curves of a panel that differed in colour differ in grey or dashes",
                 scenes[k]);
        CHECK(name, pairs > 0 && same == 0);
        drawlist_free(&dl);
        fixture_close(&fx);
    }
    /* the look the test above relies on: pendulum_phase's two families in one plot */
    Fixture fx;
    DrawList dl;
    if (themed_still("pendulum_phase", "grey", &dl, &fx) == 0) {
        Stroke lib = figure_member_stroke(fx.fig, 0, -1);
        Stroke rot = figure_member_stroke(fx.fig, fx.s->families[0].n_members, -1);
        CHECK("pendulum_phase: grey: librations and rotations differ in their dashes",
              lib.dash_on != rot.dash_on && lib.color.r == lib.color.g);
    }
    drawlist_free(&dl);
    fixture_close(&fx);
}

/* Titles fitted to their width: kept, shrunk (not below 0.8 of their size nor 9 px), or split
 * in two lines at a space, spaced by their ink. */
static void test_title_fit(void)
{
    const char *path = MECHANIM_ROOT "/scenes/kepler_orbit.scene";
    double times[1] = {0.5};
    Fixture fx;
    if (!CHECK("title fit: a figure to measure with", fixture_open(&fx, path, times, 1) == 0)) {
        fixture_close(&fx);
        return;
    }
    TitleFit t;
    figure_fit_title(fx.fig, "Orbit", 20, 400, &t);
    CHECK("a short title stays one line at its size",
          t.lines == 1 && t.size == 20 && !strcmp(t.line[0], "Orbit"));
    figure_fit_title(fx.fig, "Energy error of the integrator", 20, 320, &t);
    CHECK("a title a little too wide shrinks on one line", t.lines == 1 && t.size < 20 && t.size >= 16);
    figure_fit_title(fx.fig, "Energy error of the symplectic integrator over three orbits", 20, 300,
                     &t);
    CHECK_NEAR("a title far too wide splits in two lines", t.lines, 2, 0);
    CHECK("  the lines keep every word",
          !strcmp(t.line[0], "Energy error of the symplectic") &&
              !strcmp(t.line[1], "integrator over three orbits"));
    CHECK("  and are at least 0.8 of the size, spaced 1.2 em or more",
          t.size >= 16 && t.leading >= 1.2f * t.size);
    figure_fit_title(fx.fig, "T = 2π \\sqrt{a cos α / (g(1 + 3cos²α))} over a long line", 10, 120,
                     &t);
    CHECK("a small title never goes below 9 px", t.size >= FIGURE_MIN_TEXT_PX);
    fixture_close(&fx);
}

/* Every panel title of a figure has one size, the smallest any one needed (atwood_double's two
 * rows had 13 and 16 px), and a plot's title fits the width of the frame it heads (rutherford's
 * and collision_2d's right-hand titles overhung theirs). */
static void test_panel_titles(void)
{
    static const char *const scenes[] = {"atwood_double", "rutherford", "collision_2d",
                                         "coriolis_throw", "bead_hoop"};
    static const int sizes[][2] = {{W, H}, {960, 540}, {640, 360}, {480, 270}};
    double times[1] = {0.5};
    for (size_t k = 0; k < sizeof scenes / sizeof *scenes; k++)
        for (size_t z = 0; z < sizeof sizes / sizeof *sizes; z++) {
            char path[512], name[160];
            snprintf(path, sizeof path, MECHANIM_ROOT "/scenes/%s.scene", scenes[k]);
            Fixture fx;
            char err[512] = "";
            memset(&fx, 0, sizeof fx);
            int rc = scene_load(&fx.s, path, NULL, 0, err, sizeof err);
            if (!rc)
                rc = runs_simulate(fx.s, times, 1, &fx.runs, err, sizeof err);
            if (!rc)
                rc = figure_prepare(&fx.fig, fx.s, fx.runs.r, (const double *const *)fx.runs.sweep, font, sizes[z][0], sizes[z][1], err,
                                    sizeof err);
            snprintf(name, sizeof name, "%s at %dx%d: prepares", scenes[k], sizes[z][0],
                     sizes[z][1]);
            if (!CHECK(name, rc == 0)) {
                printf("      %s\n", err);
                fixture_close(&fx);
                continue;
            }
            float least = INFINITY, most = 0, over = -INFINITY;
            for (int i = 0; i < fx.fig->n_panels; i++) {
                const PanelState *p = &fx.fig->panels[i];
                if (!p->title.lines)
                    continue;
                least = fminf(least, p->title.size), most = fmaxf(most, p->title.size);
                if (p->spec->kind == PANEL_PLOT) {
                    float o = figure_title_width(fx.fig, &p->title) - (p->axes.x1 - p->axes.x0);
                    if (o > 0.5f)
                        printf("      %s at %dx%d: [panel.%s]'s title is %.1f px wider than its "
                               "frame\n",
                               scenes[k], sizes[z][0], sizes[z][1], p->spec->name, o);
                    over = fmaxf(over, o);
                }
            }
            snprintf(name, sizeof name, "%s at %dx%d: every panel title has one size", scenes[k],
                     sizes[z][0], sizes[z][1]);
            CHECK_NEAR(name, most - least, 0, 1e-3);
            /* half a pixel: the frame's edges are snapped to pixel boundaries after the fit. At
             * 480x270, where text is held at 9 px, two lines need not fit a narrow frame: the
             * title then stays centred over it, inside its panel */
            snprintf(name, sizeof name, "%s at %dx%d: each plot's title fits its frame%s",
                     scenes[k], sizes[z][0], sizes[z][1],
                     sizes[z][0] < 640 ? " (but rutherford's, collision_2d's)" : "");
            CHECK(name, over <= 0.5f || (sizes[z][0] < 640 && (k == 1 || k == 2)));
            fixture_close(&fx);
        }
}

/* The frame, ticks and grid lines of a plot are crisp: every axis-aligned two-point stroke of
 * the frame and grid roles lies, across its length, on a pixel centre (1 px at this size), so
 * every tick of an axis lights the same pixels (figure_snap). */
static void test_crisp_ticks(void)
{
    const char *path = MECHANIM_ROOT "/scenes/drag_fall.scene";
    double times[1] = {0.5};
    Fixture fx;
    DrawList dl;
    if (!CHECK("crisp ticks: a figure", fixture_open(&fx, path, times, 1) == 0 &&
                                            frame(&fx, NAN, 1, &dl) == 0)) {
        fixture_close(&fx);
        return;
    }
    int n = 0, off = 0;
    for (int i = 0; i < dl.n_items; i++) {
        const DrawItem *it = &dl.items[i];
        if (it->kind != DRAW_POLYLINE || it->count != 2 ||
            (it->role != ROLE_FRAME && it->role != ROLE_GRID))
            continue;
        Vec2 a = dl.pts[it->first], b = dl.pts[it->first + 1];
        float across = a.x == b.x ? a.x : a.y == b.y ? a.y : NAN;
        if (isnan(across))
            continue;
        n++;
        off += it->width != 1.0f || fabsf(across - floorf(across) - 0.5f) > 1e-4f;
    }
    CHECK("crisp ticks: the plots have ticks and grid lines", n >= 20);
    CHECK_NEAR("crisp ticks: each is 1 px wide on a pixel centre", off, 0, 0);
    drawlist_free(&dl);
    fixture_close(&fx);
}

/* Phase-portrait aids: arrowheads along the runs (filled triangles in the run's colour, as data)
 * only when asked, and the equilibria of the pendulum (saddles at +-pi, a centre at 0) marked
 * where the data map them, with their kinds in the legend. */
static void test_phase_aids(void)
{
    const char *path = MECHANIM_ROOT "/scenes/pendulum_phase.scene";
    double times[1] = {0.5};
    const char *const off[2] = {"panel.phase.arrows=no", "panel.phase.fixed_points=no"};
    int counts[2][2] = {{0}}; /* [with aids][triangles, marks] */
    for (int with = 0; with < 2; with++) {
        Fixture fx;
        DrawList dl;
        if (!CHECK("phase aids: a figure", fixture_open_set(&fx, path, off, with ? 0 : 2, times, 1) ==
                                                    0 &&
                                                frame(&fx, NAN, 1, &dl) == 0)) {
            fixture_close(&fx);
            return;
        }
        int saddles = 0, centre = 0, legend_saddle = 0, legend_centre = 0;
        const PanelState *p = &fx.fig->panels[0];
        for (int i = 0; i < dl.n_items; i++) {
            const DrawItem *it = &dl.items[i];
            counts[with][0] += it->kind == DRAW_POLYGON && it->count == 3 && it->role == ROLE_DATA;
            if (it->kind == DRAW_DISC && it->role == ROLE_MARK) {
                counts[with][1]++;
                Vec2 lp = panel_map(p, -3.14159265358979, 0), rp = panel_map(p, 3.14159265358979, 0);
                Vec2 cp = panel_map(p, 0, 0);
                saddles += (fabsf(it->center.x - lp.x) < 0.5f || fabsf(it->center.x - rp.x) < 0.5f) &&
                           fabsf(it->center.y - lp.y) < 0.5f;
                centre += fabsf(it->center.x - cp.x) < 0.5f && fabsf(it->center.y - cp.y) < 0.5f;
            }
            if (it->kind == DRAW_TEXT && it->role == ROLE_LEGEND) {
                legend_saddle += !strcmp(text_of(&dl, it), "saddle");
                legend_centre += !strcmp(text_of(&dl, it), "centre");
            }
        }
        if (with) {
            CHECK("phase aids: marks at both saddles (+-pi, 0)", saddles == 2);
            CHECK("phase aids: the centre at (0, 0), glyph and dot", centre == 2);
            CHECK("phase aids: the legend names the kinds", legend_saddle == 1 && legend_centre == 1);
        }
        drawlist_free(&dl);
        fixture_close(&fx);
    }
    CHECK("phase aids: no arrowheads unless asked", counts[0][0] == 0);
    CHECK("phase aids: arrowheads along the runs when asked", counts[1][0] >= 40);
    CHECK("phase aids: no equilibria marked unless asked", counts[0][1] == 0);
}

/* The level lines and separatrix of pendulum_phase against the closed forms of S-40. With
 * E = l^2 omega^2 / 2 - g l cos theta per unit mass, the saddles at theta = +-pi are at
 * E_sep = g l, and the separatrix is omega = +-2 sqrt(g/l) cos(theta/2), highest at theta = 0.
 * The grid's cells are about 3 px: over the window (2 pi x 26 rad/s in 1180 x 600 px) 0.016 rad
 * by 0.13 rad/s. Linear interpolation along an edge misses a quadratic by at most h^2 f''/8:
 * 0.13^2 / 8 = 0.0021 J/kg along omega, 0.016^2 * 9.8 / 8 = 3e-4 along theta; hence 0.005. */
#define CONTOUR_TOL 0.005
static double pendulum_energy(double theta, double omega)
{
    return 0.5 * omega * omega - 9.8 * cos(theta);
}

static void test_phase_contours(void)
{
    const char *path = MECHANIM_ROOT "/scenes/pendulum_phase.scene";
    double times[1] = {0.5};
    Fixture fx;
    DrawList dl;
    if (!CHECK("contours: a figure", fixture_open(&fx, path, times, 1) == 0 &&
                                         frame(&fx, NAN, 1, &dl) == 0)) {
        fixture_close(&fx);
        return;
    }
    const PanelState *p = &fx.fig->panels[0];
    const ContourLines *sep = &p->separatrix, *lv = &p->contours;
    int level_ok = sep->n >= 1;
    for (int k = 0; k < sep->n; k++)
        level_ok &= fabs(sep->level[k] - 9.8) < 1e-9;
    CHECK("contours: the separatrix is the level through the saddles, E = g l", level_ok);
    double worst = 0, peak = 0;
    for (int q = 0; q < sep->n_pts; q++) {
        worst = fmax(worst, fabs(pendulum_energy(sep->x[q], sep->y[q]) - 9.8));
        peak = fmax(peak, fabs(sep->y[q]));
    }
    CHECK("contours: every separatrix point within 0.005 J/kg of g l", worst < CONTOUR_TOL);
    /* the top of the curve falls within 0.008 rad of a grid column: cos(0.004) = 1 - 8e-6 */
    CHECK("contours: the separatrix peaks at 2 sqrt(g/l)",
          fabs(peak - 2 * sqrt(9.8)) < CONTOUR_TOL);
    worst = 0;
    int spaced = lv->n > 0;
    for (int k = 0; k < lv->n; k++) {
        /* E spans -9.8 to 94.3 J/kg over the window: eight levels come out 10 apart, less the
         * one at 10, too near the separatrix's 9.8 (NEAR_SEPARATRIX) */
        double r = fmod(lv->level[k], 10);
        spaced &= fabs(r) < 1e-9 && fabs(lv->level[k] - 9.8) > 3;
        for (int q = lv->first[k]; q < lv->first[k] + lv->count[k]; q++)
            worst = fmax(worst, fabs(pendulum_energy(lv->x[q], lv->y[q]) - lv->level[k]));
    }
    CHECK("contours: levels at multiples of 10 J/kg, none beside the separatrix", spaced);
    CHECK("contours: every level point within 0.005 J/kg of its level", worst < CONTOUR_TOL);
    int sep_items = 0, grey_items = 0, entry = 0;
    for (int i = 0; i < dl.n_items; i++) {
        const DrawItem *it = &dl.items[i];
        sep_items += it->kind == DRAW_POLYLINE && it->role == ROLE_OVERLAY && it->count > 2 &&
                     !memcmp(&it->color, &fx.fig->theme->ink, sizeof it->color);
        grey_items += it->kind == DRAW_POLYLINE && it->role == ROLE_GRID && it->count > 2;
        entry += it->kind == DRAW_TEXT && it->role == ROLE_LEGEND &&
                 !strcmp(text_of(&dl, it), "separatrix, E = g l");
    }
    CHECK("contours: the separatrix drawn over the runs", sep_items >= sep->n);
    CHECK("contours: the level lines drawn with the grid", grey_items >= lv->n);
    CHECK("contours: the separatrix has its legend entry", entry == 1);
    /* level_labels: each label is its level's value, set on a point of that level (E within
     * the contours' 0.005 J/kg), over no run's ink, and the level line is cut under it */
    int labels = p->n_level_labels, on_level = labels >= 4, clear = 1, cut = 1;
    double kx = (p->axes.x1 - p->axes.x0) / (p->xhi - p->xlo);
    double ky = (p->axes.y1 - p->axes.y0) / (p->yhi - p->ylo);
    for (int i = 0; i < labels; i++) {
        const struct LevelLabel *l = &p->level_label[i];
        double th = p->xlo + (l->at.x - p->axes.x0) / kx, om = p->yhi - (l->at.y - p->axes.y0) / ky;
        double e = pendulum_energy(th, om);
        char want[24];
        double level = 10 * round(e / 10);
        phase_contours_level_text(level, want, sizeof want);
        /* the centre is a contour vertex mapped to px and back: within a pixel of the level */
        on_level &= !strcmp(l->text, want) && fabs(e - level) < 0.5 * fabs(om) * 2 / ky + CONTOUR_TOL;
        for (int j = 0; j < dl.n_items; j++) {
            const DrawItem *it = &dl.items[j];
            for (int k = 0; it->kind == DRAW_POLYLINE && k + 1 < it->count; k++) {
                int hit = boxes_segment_hits(dl.pts[it->first + k], dl.pts[it->first + k + 1], l->box);
                clear &= !(hit && it->role == ROLE_DATA);
                cut &= !(hit && it->role == ROLE_GRID && it->count > 2);
            }
        }
    }
    printf("      %d level labels\n", labels);
    CHECK("contours: level labels name their levels, on them", on_level);
    CHECK("contours: level labels over no run", clear);
    CHECK("contours: the level line is cut under its label", cut);
    drawlist_free(&dl);
    fixture_close(&fx);
    /* separatrix asked for without contours: it alone, of the system's conserved quantity */
    const char *const alone[2] = {"panel.phase.contours=no", "panel.phase.level_labels=no"};
    if (CHECK("contours: a figure with the separatrix alone",
              fixture_open_set(&fx, path, alone, 2, times, 1) == 0))
        CHECK("contours: the separatrix alone, no other level",
              fx.fig->panels[0].contours.n == 0 && fx.fig->panels[0].separatrix.n >= 1);
    fixture_close(&fx);
    const char *const off[3] = {"panel.phase.contours=no", "panel.phase.separatrix=no",
                                "panel.phase.level_labels=no"};
    if (CHECK("contours: a figure without", fixture_open_set(&fx, path, off, 3, times, 1) == 0))
        CHECK("contours: none unless asked", fx.fig->panels[0].contours.n == 0 &&
                                                 fx.fig->panels[0].separatrix.n == 0);
    fixture_close(&fx);
}

/* The flow's arrows over shm_phase (x' = v, v' = -w0^2 x with w0 = 2: catalog S-37) and the
 * nullclines of oscillator_damped's first run (x' = v, v' = -w0^2 x - c v with c = 0.5: S-58).
 * The flow components are linear in the state, so linear interpolation along a grid edge puts
 * the nullclines' points on them to rounding. */
static void test_phase_flow(void)
{
    double times[1] = {0.5};
    Fixture fx;
    const char *const field[1] = {"panel.phase.field=arrows"};
    if (!CHECK("flow: shm_phase with its field",
               fixture_open_set(&fx, MECHANIM_ROOT "/scenes/shm_phase.scene", field, 1, times, 1) ==
                   0)) {
        fixture_close(&fx);
        return;
    }
    const PanelState *p = &fx.fig->panels[0];
    int along = p->n_field > 50, longer = 1;
    double kx = (p->axes.x1 - p->axes.x0) / (p->xhi - p->xlo);
    double ky = (p->axes.y1 - p->axes.y0) / (p->yhi - p->ylo);
    for (int k = 0; k < p->n_field; k++) {
        const FieldArrow *a = &p->field[k];
        double x = 0.5 * (a->x0 + a->x1), v = 0.5 * (a->y0 + a->y1);
        double fx0 = v * kx, fy0 = -4 * x * ky; /* the flow in px/s */
        double ax = (a->x1 - a->x0) * kx, ay = (a->y1 - a->y0) * ky;
        /* parallel and the same way: the cross product vanishes, the dot product is positive */
        double cross = ax * fy0 - ay * fx0, dot = ax * fx0 + ay * fy0;
        along &= fabs(cross) <= 1e-6 * hypot(ax, ay) * hypot(fx0, fy0) && dot > 0;
        /* length grows with speed: an arrow farther out in the flow is no shorter */
        for (int j = 0; j < p->n_field && longer; j++) {
            const FieldArrow *b = &p->field[j];
            double xb = 0.5 * (b->x0 + b->x1), vb = 0.5 * (b->y0 + b->y1);
            double sa = hypot(fx0, fy0), sb = hypot(vb * kx, 4 * xb * ky);
            double la = hypot(ax, ay), lb = hypot((b->x1 - b->x0) * kx, (b->y1 - b->y0) * ky);
            if (sb > sa * 1.001)
                longer &= lb >= la - 1e-6;
        }
    }
    CHECK("flow: every arrow along x' = v, v' = -w0^2 x, the way it runs", along);
    CHECK("flow: a faster cell's arrow is no shorter", longer);
    DrawList dl;
    if (CHECK("flow: a still", frame(&fx, NAN, 1, &dl) == 0)) {
        Rect lb;
        int has = place_label_box(fx.fig, p, 0, &lb), clear = has;
        for (int i = 0; i < dl.n_items && clear; i++) {
            const DrawItem *it = &dl.items[i];
            if (it->role == ROLE_GRID && it->kind == DRAW_POLYGON && it->count == 3)
                for (int q = 0; q < 3; q++) {
                    Vec2 v = dl.pts[it->first + q];
                    clear &= !(v.x > lb.x0 && v.x < lb.x1 && v.y > lb.y0 && v.y < lb.y1);
                }
        }
        CHECK("flow: no arrowhead over the panel's label", clear);
        drawlist_free(&dl);
    }
    fixture_close(&fx);
    const char *const null[1] = {"panel.phase.nullclines=yes"};
    if (!CHECK("flow: oscillator_damped with nullclines",
               fixture_open_set(&fx, MECHANIM_ROOT "/scenes/oscillator_damped.scene", null, 1,
                                times, 1) == 0)) {
        fixture_close(&fx);
        return;
    }
    p = panel_named(&fx, "phase");
    const ContourLines *n0 = &p->nullcline[0], *n1 = &p->nullcline[1];
    double w0 = 0, w1 = 0;
    for (int q = 0; q < n0->n_pts; q++)
        w0 = fmax(w0, fabs(n0->y[q]));
    for (int q = 0; q < n1->n_pts; q++)
        w1 = fmax(w1, fabs(-4 * n1->x[q] - 0.5 * n1->y[q]));
    CHECK("flow: the flow is vertical on v = 0", n0->n >= 1 && w0 < 1e-9);
    CHECK("flow: horizontal on -w0^2 x - c v = 0", n1->n >= 1 && w1 < 1e-9);
    CHECK("flow: the first run's parameters, with a warning",
          figure_warning_count(fx.fig) >= 1 && strstr(figure_warning(fx.fig, 0), "differ"));
    fixture_close(&fx);
}

/* The pitchfork of bead_hoop's diagram of equilibria against the spin (catalog S-49): below
 * omega_c = sqrt(g/a) the bottom is the one equilibrium in |theta| <= 1.75 rad and stable;
 * above, the bottom is unstable and the stable ones are at cos(theta) = g/(a omega^2), that is
 * theta = +-acos(1/x^2) with x = omega/omega_c (the panel plots theta in rad). Newton's method
 * stops at a residual of 1e-9 of the right-hand side's size, about 1e-9 rad; 2e-6 rad (1e-4
 * deg) is a safe bound. */
static void test_phase_branches(void)
{
    double times[1] = {0.5};
    Fixture fx;
    if (!CHECK("pitchfork: bead_hoop",
               fixture_open(&fx, MECHANIM_ROOT "/scenes/bead_hoop.scene", times, 1) == 0)) {
        fixture_close(&fx);
        return;
    }
    const PanelState *p = panel_named(&fx, "pitchfork");
    int below_ok = 1, arms_ok = 1, bottom_unstable = 1, n_stable = 0, n_unstable = 0;
    double first_unstable = INFINITY;
    for (int b = 0; b < p->n_branches; b++) {
        const Series *s = &p->branch[b];
        int st = p->branch_stable[b];
        n_stable += st, n_unstable += !st;
        for (int i = 0; i < s->n; i++) {
            double x = s->x[i], y = s->y[i];
            if (x < 0.999)
                below_ok &= st && fabs(y) < 1e-6;
            else if (x > 1.001 && st)
                arms_ok &= fabs(fabs(y) - acos(1 / (x * x))) < 2e-6; /* rad (the panel's y) */
            else if (x > 1.001)
                bottom_unstable &= fabs(y) < 1e-6;
            if (!st)
                first_unstable = fmin(first_unstable, x);
        }
    }
    CHECK("pitchfork: below omega_c only the stable bottom", below_ok);
    CHECK("pitchfork: above it stable arms at cos theta = g/(a omega^2)", arms_ok);
    CHECK("pitchfork: above it the bottom unstable", bottom_unstable);
    /* the stable bottom runs on into one arm, the other arm leaves it, the unstable bottom
     * starts at the split */
    if (!CHECK("pitchfork: two stable branches and one unstable", n_stable == 2 && n_unstable == 1))
        for (int b = 0; b < p->n_branches; b++)
            printf("      branch %d: stable %d, %d points, x %g..%g, y %g..%g\n", b,
                   p->branch_stable[b], p->branch[b].n, p->branch[b].x[0],
                   p->branch[b].x[p->branch[b].n - 1], p->branch[b].y[0],
                   p->branch[b].y[p->branch[b].n - 1]);
    /* the sweep's step is 2/240 of omega_c */
    CHECK("pitchfork: the bottom turns unstable at omega_c", fabs(first_unstable - 1) < 2.0 / 240 + 1e-9);
    DrawList dl;
    if (CHECK("pitchfork: a still", frame(&fx, NAN, 1, &dl) == 0)) {
        int stable = 0, unstable = 0;
        for (int i = 0; i < dl.n_items; i++)
            if (dl.items[i].kind == DRAW_TEXT &&
                (dl.items[i].role == ROLE_LEGEND || dl.items[i].role == ROLE_LABEL)) {
                stable += !strcmp(text_of(&dl, &dl.items[i]), "stable");
                unstable += !strcmp(text_of(&dl, &dl.items[i]), "unstable");
            }
        /* in the box, or beside the branches (legend = curves) */
        CHECK("pitchfork: the legend names stable and unstable", stable == 1 && unstable == 1);
        drawlist_free(&dl);
    }
    fixture_close(&fx);
}

/* rod_torque's equilibria against the torque (catalog S-95): cos theta_e = tau/tau_c, stable
 * below the horizontal, unstable above, meeting at tau_c in a fold that the diagram closes. */
static void test_phase_fold(void)
{
    double times[1] = {0.5};
    Fixture fx;
    if (!CHECK("fold: rod_torque",
               fixture_open(&fx, MECHANIM_ROOT "/scenes/rod_torque.scene", times, 1) == 0)) {
        fixture_close(&fx);
        return;
    }
    const PanelState *p = panel_named(&fx, "range");
    int ok = p->n_branches == 2, st = -1, un = -1;
    for (int b = 0; b < p->n_branches; b++) {
        const Series *se = &p->branch[b];
        *(p->branch_stable[b] ? &st : &un) = b;
        /* the last point of each is the fold's, placed between two values */
        for (int i = 0; i + 1 < se->n; i++) {
            double want = (p->branch_stable[b] ? -1 : 1) * acos(fmin(1, se->x[i])) * 180 / 3.14159265358979;
            ok &= fabs(se->y[i] - want) < 1e-4;
        }
    }
    CHECK("fold: a stable and an unstable branch on cos theta_e = tau/tau_c", ok && st >= 0 && un >= 0);
    if (st >= 0 && un >= 0) {
        const Series *a = &p->branch[st], *b = &p->branch[un];
        CHECK("fold: the two meet at tau_c, theta_e = 0",
              a->x[a->n - 1] == b->x[b->n - 1] && a->y[a->n - 1] == b->y[b->n - 1] &&
                  fabs(a->x[a->n - 1] - 1) < 1.25 / 240 + 1e-9 && fabs(a->y[a->n - 1]) < 10);
    }
    fixture_close(&fx);
}

/* oscillator_forced's Poincare section (catalog S-59): x'' + c x' + w0^2 x = f0 cos(p t) from
 * x = 1, v = 0. At t = k 2 pi/p the steady state x = A cos(p t - phi) is at (A cos phi,
 * A p sin phi); the transient has decayed by e^{-c t/2}, to 1.4e-4 of its start by the last
 * point (t = 58.9 s, c = 0.3), so 1e-3 m bounds the last point's distance from it. */
static void test_phase_section(void)
{
    double times[1] = {0.5};
    Fixture fx;
    if (!CHECK("section: oscillator_forced",
               fixture_open(&fx, MECHANIM_ROOT "/scenes/oscillator_forced.scene", times, 1) == 0)) {
        fixture_close(&fx);
        return;
    }
    const PanelState *p = panel_named(&fx, "phase");
    const Series *se = &p->series[0];
    double T = 2 * 3.14159265358979 / 1.6, w0 = 1, c = 0.3, f0 = 0.6, pf = 1.6;
    int n = 0, last = -1;
    for (int i = 0; i < se->n; i++) {
        double k = floor(se->t[i] / T + 0.5);
        if (fabs(se->t[i] - k * T) < 1e-12 * T)
            n++, last = i;
    }
    /* 60 s holds 16 periods' starts: k = 0 .. 15 */
    CHECK("section: the runs hold a sample at each of the 16 times", n == 16);
    double A = f0 / sqrt((w0 * w0 - pf * pf) * (w0 * w0 - pf * pf) + pf * pf * c * c);
    double phi = atan2(pf * c, w0 * w0 - pf * pf);
    CHECK("section: the last point on the steady state (A cos phi, A p sin phi)",
          last >= 0 && hypot(se->x[last] - A * cos(phi), se->y[last] - A * pf * sin(phi)) < 1e-3);
    DrawList dl;
    if (CHECK("section: a still", frame(&fx, NAN, 1, &dl) == 0)) {
        int dots = 0, entry = 0;
        for (int i = 0; i < dl.n_items; i++) {
            const DrawItem *it = &dl.items[i];
            dots += it->kind == DRAW_DISC && it->role == ROLE_MARK &&
                    it->radius == phase_section_radius(fx.fig);
            entry += it->kind == DRAW_TEXT && it->role == ROLE_LEGEND &&
                     !strcmp(text_of(&dl, it), "Poincaré section, every 3.93 s");
        }
        CHECK("section: a dot at each time, and its legend entry", dots == 16 && entry == 1);
        drawlist_free(&dl);
    }
    fixture_close(&fx);
}

/* kepler_orbit's effective-potential panel (catalog S-77): the run's (r, E) stays on the level
 * E = -GM/(2a) between the turning points a(1 - e) and a(1 + e), where V_eff = h^2/(2 r^2) -
 * GM/r meets it. The samples are 1e-3 of a period apart: near an apsis r is quadratic in t,
 * r - r_apsis ~ (v dt)^2/(2 r_apsis), under 1e-4 AU; the symplectic integrator holds E to
 * 1e-8 (the energy panel), so 1e-6 of |E| bounds the level. */
static void test_effective_potential(void)
{
    double times[1] = {0.5};
    Fixture fx;
    if (!CHECK("V_eff: kepler_orbit",
               fixture_open(&fx, MECHANIM_ROOT "/scenes/kepler_orbit.scene", times, 1) == 0)) {
        fixture_close(&fx);
        return;
    }
    const PanelState *p = NULL;
    for (int i = 0; i < fx.fig->n_panels; i++)
        if (!strcmp(fx.fig->panels[i].spec->name, "veff"))
            p = &fx.fig->panels[i];
    const Series *se = p ? &p->series[0] : NULL;
    double rmin = INFINITY, rmax = -INFINITY, worst = 0, GM = 4 * 3.14159265358979 * 3.14159265358979;
    double E1 = -GM / 2, h2 = GM * (1 - 0.36);
    for (int i = 0; se && i < se->n; i++) {
        rmin = fmin(rmin, se->x[i]), rmax = fmax(rmax, se->x[i]);
        worst = fmax(worst, fabs(se->y[i] - E1));
    }
    CHECK("V_eff: the run's energy on the level -GM/(2a)", se && worst < 1e-6 * fabs(E1));
    CHECK("V_eff: r between the turning points a(1 - e) and a(1 + e)",
          fabs(rmin - 0.4) < 1e-4 && fabs(rmax - 1.6) < 1e-4);
    /* the turning points are where the level meets V_eff */
    CHECK("V_eff: V_eff(r_min) = V_eff(r_max) = E", fabs(h2 / (2 * 0.16) - GM / 0.4 - E1) < 1e-9 &&
                                                        fabs(h2 / (2 * 2.56) - GM / 1.6 - E1) < 1e-9);
    fixture_close(&fx);
}

/* The animation's clock: on frames, not on stills; in a corner clear of the figure's text;
 * none where a label shows t already, or where [time] clock = no. */
static void test_clock(void)
{
    double times[1] = {0.5};
    setenv("MECHANIM_TEST_CLOCK", "1", 1);
    Fixture fx;
    const char *path = MECHANIM_ROOT "/scenes/oscillator_forced.scene";
    if (CHECK("clock: oscillator_forced", fixture_open(&fx, path, times, 1) == 0)) {
        DrawList fr, st;
        int ok = frame(&fx, 5.0, 0, &fr) == 0 && frame(&fx, NAN, 1, &st) == 0;
        const DrawItem *clock = NULL;
        for (int i = 0; ok && i < fr.n_items; i++)
            if (fr.items[i].kind == DRAW_TEXT && !strcmp(text_of(&fr, &fr.items[i]), "t = 5.0 s"))
                clock = &fr.items[i];
        int in_still = 0;
        for (int i = 0; ok && i < st.n_items; i++)
            in_still += st.items[i].kind == DRAW_TEXT && !strncmp(text_of(&st, &st.items[i]), "t = ", 4);
        CHECK("clock: a frame shows t = 5.0 s (tenths over a 60 s span)", clock != NULL);
        CHECK("clock: a still shows none", ok && in_still == 0);
        int clear = clock != NULL;
        for (int i = 0; clock && i < fr.n_items; i++) {
            const DrawItem *it = &fr.items[i];
            if (it != clock && it->kind == DRAW_TEXT &&
                boxes_overlap(it->box.bounds, clock->box.bounds) > 0)
                clear = 0;
        }
        CHECK("clock: inside the canvas, over no other text",
              clear && clock->box.bounds.x0 >= 0 && clock->box.bounds.y0 >= 0 &&
                  clock->box.bounds.x1 <= W && clock->box.bounds.y1 <= H);
        drawlist_free(&fr), drawlist_free(&st);
    }
    fixture_close(&fx);
    /* kepler_orbit's label shows t/T: its own clock */
    if (CHECK("clock: kepler_orbit", fixture_open(&fx, MECHANIM_ROOT "/scenes/kepler_orbit.scene",
                                                  times, 1) == 0))
        CHECK("clock: none where a label shows t", !fx.fig->has_clock);
    fixture_close(&fx);
    const char *const off[1] = {"time.clock=no"};
    if (CHECK("clock: clock = no", fixture_open_set(&fx, path, off, 1, times, 1) == 0))
        CHECK("clock: none when the scene says no", !fx.fig->has_clock);
    fixture_close(&fx);
    const char *const unit[1] = {"time.unit=yr"};
    if (CHECK("clock: unit = yr", fixture_open_set(&fx, path, unit, 1, times, 1) == 0)) {
        char text[64];
        clock_text(fx.fig, -0.004, text, sizeof text);
        CHECK("clock: its unit, and no minus on a time that rounds to zero",
              !strcmp(text, "t = 0.0 yr"));
    }
    fixture_close(&fx);
    unsetenv("MECHANIM_TEST_CLOCK");
}

/* Bodies named in place ([shape] label): every body's label is drawn once on every frame, over
 * no other text and no ink of the mechanism, in the still and (atwood_double, whose masses
 * pass each other's strings) at the start of the motion too; a label pushed off a crowded
 * body (rolling_incline's race) has a leader that ends at its text. */
static int body_label_clear(const DrawList *dl, const DrawItem *lb)
{
    for (int i = 0; i < dl->n_items; i++) {
        const DrawItem *it = &dl->items[i];
        if (it == lb)
            continue;
        if (it->kind == DRAW_TEXT && it->glyph_count &&
            boxes_overlap(it->box.bounds, lb->box.bounds) > 0)
            return 0;
        if (it->role == ROLE_SHAPE && it->kind == DRAW_POLYLINE)
            for (int k = 0; k + 1 < it->count; k++)
                if (boxes_segment_hits(dl->pts[it->first + k], dl->pts[it->first + k + 1],
                                       lb->box.bounds))
                    return 0;
    }
    return 1;
}

static void check_body_labels(const char *scene, const char *const *names, int n, double t,
                              int still, int want_leader, const char *const *ov, int n_ov)
{
    double times[1] = {0.5};
    char path[512], what[160];
    snprintf(path, sizeof path, MECHANIM_ROOT "/scenes/%s.scene", scene);
    Fixture fx;
    snprintf(what, sizeof what, "body labels: %s", scene);
    if (CHECK(what, fixture_open_set(&fx, path, ov, n_ov, times, 1) == 0)) {
        DrawList dl;
        int ok = frame(&fx, still ? NAN : t, still, &dl) == 0, leaders = 0, ended = 1;
        for (int k = 0; ok && k < n; k++) {
            int found = 0, clear = 1;
            for (int i = 0; i < dl.n_items; i++) {
                const DrawItem *it = &dl.items[i];
                if (it->kind != DRAW_TEXT || it->role != ROLE_LABEL || strcmp(text_of(&dl, it), names[k]))
                    continue;
                found++;
                clear = clear && body_label_clear(&dl, it);
                const DrawItem *next = i + 1 < dl.n_items ? &dl.items[i + 1] : NULL;
                if (next && next->role == ROLE_LABEL && next->kind == DRAW_POLYLINE) {
                    Vec2 e = dl.pts[next->first + next->count - 1];
                    Rect b = it->box.bounds;
                    float g = 0.5f * fx.fig->fs;
                    leaders++;
                    ended = ended && e.x > b.x0 - g && e.x < b.x1 + g && e.y > b.y0 - g &&
                            e.y < b.y1 + g;
                }
            }
            snprintf(what, sizeof what, "body labels: %s %s at %s: drawn once, clear", scene,
                     names[k], still ? "the end" : "the start");
            CHECK(what, found == 1 && clear);
        }
        if (want_leader) {
            snprintf(what, sizeof what, "body labels: %s: a crowded body's label has a leader to its text", scene);
            CHECK(what, leaders > 0 && ended);
        }
        drawlist_free(&dl);
    }
    fixture_close(&fx);
}

static void test_body_labels(void)
{
    const char *const atwood[] = {"M_1", "M_2", "m_1", "m_2"};
    check_body_labels("atwood_double", atwood, 4, 0, 1, 0, NULL, 0);
    check_body_labels("atwood_double", atwood, 4, 0, 0, 0, NULL, 0);
    const char *const race[] = {"sphere", "cylinder", "hoop", "slipping", "block"};
    check_body_labels("rolling_incline", race, 5, 0, 1, 0, NULL, 0);
    /* the race in one lane: the bodies crowd, and some labels go out with leaders (each on
     * the side the placement finds: the scene's fixed side for the cylinder undone), in the
     * world panel's own rect (fit = no: grown into the plot's room it has space to spare) */
    const char *const one_lane[] = {"params.lane_gap=0", "shape.cylinder.label_side=auto",
                                    "shape.hoop.label_side=auto", "panel.slope.fit=no"};
    check_body_labels("rolling_incline", race, 5, 0, 1, 1, one_lane, 4);
    const char *const wedge[] = {"M", "m", "X"};
    check_body_labels("lagrange_wedge", wedge, 3, 0, 1, 0, NULL, 0);
}

/* Small multiples ([panel] multiples): damping_multiples splits its phase plane into one cell
 * per family; the cells share their limits, have frames of one size (to the pixel their edges
 * snap to), label only the outer axes, hold one legend, and each finds its own equilibrium:
 * a centre for c = 0, a stable focus for c = 1 < 2 w0, stable nodes for c = 2 w0 and 7 (the
 * eigenvalues -c/2 +- sqrt(c^2/4 - w0^2) of S-58). Split by a parameter instead, the cells are
 * titled by its values. */
static void test_multiples(void)
{
    double times[1] = {0.5};
    const char *path = MECHANIM_ROOT "/scenes/damping_multiples.scene";
    Fixture fx;
    if (CHECK("multiples: damping_multiples", fixture_open(&fx, path, times, 1) == 0)) {
        const Figure *f = fx.fig;
        CHECK("multiples: four cells", f->n_panels == 4 && f->s->panels[3].cell_group == 0 &&
                                           f->s->panels[0].cell_cols == 2);
        int same = 1, legends = 0;
        for (int i = 0; i < f->n_panels; i++) {
            const PanelState *p = &f->panels[i], *q = &f->panels[0];
            same = same && fabsf((p->axes.x1 - p->axes.x0) - (q->axes.x1 - q->axes.x0)) <= 1 &&
                   fabsf((p->axes.y1 - p->axes.y0) - (q->axes.y1 - q->axes.y0)) <= 1 &&
                   p->xlo == q->xlo && p->xhi == q->xhi && p->ylo == q->ylo && p->yhi == q->yhi;
            legends += p->has_legend;
        }
        CHECK("multiples: frames of one size, limits shared", same);
        CHECK("multiples: one legend", legends == 1 && f->panels[1].has_legend);
        FixedKind want[4] = {FIXED_CENTRE, FIXED_STABLE_FOCUS, FIXED_STABLE_NODE,
                             FIXED_STABLE_NODE};
        int classes = 1;
        for (int i = 0; i < 4; i++)
            classes = classes && f->panels[i].n_fixed == 1 && f->panels[i].fixed[0].kind == want[i] &&
                      fabs(f->panels[i].fixed[0].x) < 1e-9 && fabs(f->panels[i].fixed[0].y) < 1e-9;
        CHECK("multiples: each cell's equilibrium at the origin: centre, focus, node, node", classes);
        DrawList dl;
        int ok = frame(&fx, NAN, 1, &dl) == 0;
        /* tick labels: x only under the bottom row, y only left of the left column */
        int misplaced = 0, xlabels = 0;
        for (int i = 0; ok && i < dl.n_items; i++) {
            const DrawItem *it = &dl.items[i];
            if (it->kind != DRAW_TEXT || it->role != ROLE_FRAME)
                continue;
            const char *t = text_of(&dl, it);
            xlabels += !strcmp(t, "x (m)");
            for (int k = 0; k < 4; k++) {
                Rect a = f->panels[k].axes;
                int below = it->center.y > a.y1 && it->center.y < a.y1 + 2 * f->fs &&
                            it->center.x > a.x0 && it->center.x < a.x1;
                int left = it->center.x < a.x0 && it->center.x > a.x0 - 3 * f->fs &&
                           it->center.y > a.y0 && it->center.y < a.y1;
                misplaced += (below && f->s->panels[k].inner_x) || (left && f->s->panels[k].inner_y);
            }
        }
        CHECK("multiples: only the outer cells carry tick labels", ok && misplaced == 0);
        CHECK("multiples: the x axis label under each column, once", xlabels == 2);
        drawlist_free(&dl);
    }
    fixture_close(&fx);
    const char *const by_c[1] = {"panel.phase.multiples=c"};
    if (CHECK("multiples: by a parameter", fixture_open_set(&fx, path, by_c, 1, times, 1) == 0))
        CHECK("multiples: cells titled by the values",
              fx.s->n_panels == 4 && !strcmp(fx.s->panels[0].title, "c = 0") &&
                  !strcmp(fx.s->panels[3].title, "c = 7"));
    fixture_close(&fx);
}

/* Streamlines (field = streamlines) of the harmonic oscillator x' = v, v' = -w0^2 x (w0 = 2,
 * shm_phase): each line keeps its energy E = (v^2 + w0^2 x^2) / 2 to 1 % (midpoint steps of
 * 0.15 of the spacing, 5 px on these axes, over lines of a few hundred steps: the drift
 * measured is 0.33 %), goes the way the flow goes, keeps half the spacing from every
 * other line (less one step: the test is at the points), and the lines cover the window: every
 * seed of the spacing's grid lies within a spacing of one. Damped (damping_multiples, c = 1),
 * the energy never grows along a line by more than a step's error, 1e-3 of the largest E in
 * the window. */
static double stream_energy(double x, double v, double w0)
{
    return 0.5 * (v * v + w0 * w0 * x * x);
}

static void test_streamlines(void)
{
    double times[1] = {0.5};
    Fixture fx;
    const char *const field[1] = {"panel.phase.field=streamlines"};
    if (CHECK("streamlines: shm_phase",
              fixture_open_set(&fx, MECHANIM_ROOT "/scenes/shm_phase.scene", field, 1, times, 1) ==
                  0)) {
        const PanelState *p = &fx.fig->panels[0];
        const ContourLines *s = &p->streams;
        double kx = (p->axes.x1 - p->axes.x0) / (p->xhi - p->xlo);
        double ky = (p->axes.y1 - p->axes.y0) / (p->yhi - p->ylo);
        double sep = 2.2 * fx.fig->fs, worst = 0;
        int along = 1, apart = 1, closed = 0;
        for (int k = 0; k < s->n; k++) {
            int a = s->first[k], n = s->count[k];
            double e0 = stream_energy(s->x[a], s->y[a], 2);
            closed += s->closed[k];
            for (int i = 1; i < n; i++) {
                double x = s->x[a + i], v = s->y[a + i];
                worst = fmax(worst, fabs(stream_energy(x, v, 2) - e0) / e0);
                double dx = (x - s->x[a + i - 1]) * kx, dy = (v - s->y[a + i - 1]) * ky;
                along &= dx * v * kx + dy * (-4 * x) * ky > 0 || (s->closed[k] && i == n - 1);
            }
        }
        for (int k = 0; k < s->n && apart; k++)
            for (int j = k + 1; j < s->n && apart; j++)
                for (int i = 0; i < s->count[k] && apart; i += 2)
                    for (int q = 0; q < s->count[j]; q += 2) {
                        double dx = (s->x[s->first[k] + i] - s->x[s->first[j] + q]) * kx;
                        double dy = (s->y[s->first[k] + i] - s->y[s->first[j] + q]) * ky;
                        if (hypot(dx, dy) < (0.5 - 0.15) * sep)
                            apart = 0;
                    }
        int seeds = 0, covered = 0;
        for (double Y = 0.25 * sep; Y < p->axes.y1 - p->axes.y0; Y += sep)
            for (double X = 0.25 * sep; X < p->axes.x1 - p->axes.x0; X += sep) {
                double x = p->xlo + X / kx, v = p->ylo + Y / ky, best = INFINITY;
                for (int i = 0; i < s->n_pts; i++)
                    best = fmin(best, hypot((s->x[i] - x) * kx, (s->y[i] - v) * ky));
                seeds++, covered += best <= 1.05 * sep;
            }
        printf("      %d streamlines (%d closed), energy drift %.2e, %d of %d seeds covered\n", s->n,
               closed, worst, covered, seeds);
        CHECK("streamlines: ten or more, the closed orbits closed", s->n >= 10 && closed >= 3);
        CHECK("streamlines: each on its ellipse, E within 1 %", worst < 0.01);
        CHECK("streamlines: the way the flow goes", along);
        CHECK("streamlines: half a spacing apart", apart);
        CHECK("streamlines: the window covered", covered >= seeds * 95 / 100);
        DrawList dl;
        if (frame(&fx, NAN, 1, &dl) == 0) {
            int heads = 0;
            for (int i = 0; i < dl.n_items; i++)
                heads += dl.items[i].kind == DRAW_POLYGON && dl.items[i].count == 3 &&
                         dl.items[i].role == ROLE_GRID;
            CHECK("streamlines: drawn with arrowheads", heads > 0);
        }
        drawlist_free(&dl);
    }
    fixture_close(&fx);
    if (CHECK("streamlines: damping_multiples",
              fixture_open(&fx, MECHANIM_ROOT "/scenes/damping_multiples.scene", times, 1) == 0)) {
        const ContourLines *s = &fx.fig->panels[1].streams; /* c = 1 */
        int falls = s->n > 5;
        double rise = 0;
        for (int k = 0; k < s->n; k++)
            for (int i = 1; i < s->count[k]; i++) {
                int a = s->first[k] + i;
                double e1 = stream_energy(s->x[a], s->y[a], 2);
                double e0 = stream_energy(s->x[a - 1], s->y[a - 1], 2);
                rise = fmax(rise, (e1 - e0) / 26.0); /* E at the window's corner */
            }
        printf("      %d streamlines, largest rise of E in one step %.2e of the window's\n", s->n,
               rise);
        falls &= rise <= 1e-3;
        CHECK("streamlines: damped, the energy never grows along a line", falls);
    }
    fixture_close(&fx);
}

/* [label] show: atwood_double's note of when m_1 reaches its pulley is on the still only
 * (show = still); set to show = animation, on the frames only. */
static int has_text(const DrawList *dl, const char *prefix)
{
    for (int i = 0; i < dl->n_items; i++)
        if (dl->items[i].kind == DRAW_TEXT && !strncmp(text_of(dl, &dl->items[i]), prefix, strlen(prefix)))
            return 1;
    return 0;
}

/* atwood_double with the --set overrides ov[0..n_ov): whether its note is on the still and
 * on a frame as want_still and want_frame say, checked as `what`. */
static void check_label_show(const char *what, const char *const *ov, int n_ov, int want_still,
                             int want_frame)
{
    double times[1] = {0.5};
    const char *path = MECHANIM_ROOT "/scenes/atwood_double.scene", *note = "m_1 reaches";
    Fixture fx;
    DrawList st, fr;
    if (CHECK("label show: atwood_double", fixture_open_set(&fx, path, ov, n_ov, times, 1) == 0 &&
                                              frame(&fx, NAN, 1, &st) == 0 &&
                                              frame(&fx, 0.5, 0, &fr) == 0)) {
        CHECK(what, has_text(&st, note) == want_still && has_text(&fr, note) == want_frame);
        drawlist_free(&st), drawlist_free(&fr);
    }
    fixture_close(&fx);
}

static void test_label_show(void)
{
    check_label_show("label show = still: on the still, not on a frame", NULL, 0, 1, 0);
    const char *const anim[1] = {"label.stop.show=animation"};
    check_label_show("label show = animation: on a frame, not on the still", anim, 1, 0, 1);
}

/* Vectors' labels ([shape] kind = arrow, label): an arrow turning three times about the origin
 * keeps its label r on a side that turns with it (where it lies from the tip, in the arrow's
 * own frame, stays within 60 degrees on every frame) and clear of its shaft. A label with
 * label_show = animation is on the frames and not on the still. Arrows alone only annotate:
 * the panel keeps the system's own decorations (the Foucault pendulum's compass). */
static const char vector_scene[] =
    "[scene]\nsize = 1280x720\n[system]\nname = foucault\nL = 67\nOm = 0.02\n"
    "[initial]\nx = 3\n[time]\nt1 = 60\nsamples = 2000\n[panel.top]\nkind = world\ntrace = no\n"
    "[shape.hand]\npanel = top\nkind = arrow\nfrom = 0, 0\nto = 2.5*cos(0.3*t), 2.5*sin(0.3*t)\n"
    "label = r\n"
    "[shape.pull]\npanel = top\nkind = arrow\nfrom = x, y\nto = x + 1, y\nlabel = F\n"
    "label_show = animation\n";

/* The label item `text` of dl (NULL when none). */
static const DrawItem *label_item(const DrawList *dl, const char *text)
{
    for (int i = 0; i < dl->n_items; i++)
        if (dl->items[i].kind == DRAW_TEXT && dl->items[i].role == ROLE_LABEL &&
            !strcmp(text_of(dl, &dl->items[i]), text))
            return &dl->items[i];
    return NULL;
}

/* The first arrow shape of dl whose tail is `from` to a pixel. */
static const DrawItem *shaft_from(const DrawList *dl, Vec2 from)
{
    for (int i = 0; i < dl->n_items; i++) {
        const DrawItem *it = &dl->items[i];
        if (it->role == ROLE_SHAPE && it->kind == DRAW_ARROW &&
            hypotf(dl->pts[it->first].x - from.x, dl->pts[it->first].y - from.y) < 1)
            return it;
    }
    return NULL;
}

static void test_vector_labels(void)
{
    char dir[] = "/tmp/mechanim-vector-XXXXXX", path[64];
    if (!CHECK("vector labels: a temporary directory", mkdtemp(dir) != NULL))
        return;
    snprintf(path, sizeof path, "%s/v.scene", dir);
    FILE *fp = fopen(path, "w");
    int wrote = fp && fputs(vector_scene, fp) >= 0;
    if (fp)
        wrote = fclose(fp) == 0 && wrote;
    double times[1] = {0.5};
    Fixture fx;
    if (CHECK("vector labels: the scene", wrote && fixture_open(&fx, path, times, 1) == 0)) {
        Vec2 origin = panel_map(&fx.fig->panels[0], 0, 0);
        int turns = 1, clear = 1, frames = 0, pull_on_frames = 1;
        double first = 0;
        for (double t = 1; t < 60; t += 1.3) {
            DrawList dl;
            if (frame(&fx, t, 0, &dl) != 0) {
                drawlist_free(&dl);
                break;
            }
            const DrawItem *lb = label_item(&dl, "r"), *shaft = shaft_from(&dl, origin);
            pull_on_frames &= label_item(&dl, "F") != NULL;
            if (lb && shaft) {
                Vec2 a = dl.pts[shaft->first], b = dl.pts[shaft->first + 1];
                Rect box = lb->box.bounds;
                double cx = 0.5 * (box.x0 + box.x1) - b.x, cy = 0.5 * (box.y0 + box.y1) - b.y;
                double ux = b.x - a.x, uy = b.y - a.y;
                double side = atan2(ux * cy - uy * cx, ux * cx + uy * cy); /* in its frame */
                if (frames == 0)
                    first = side;
                turns &= fabs(remainder(side - first, 2 * 3.141592653589793)) < 3.141592653589793 / 3;
                clear &= !boxes_segment_hits(a, b, box);
                frames++;
            }
            drawlist_free(&dl);
        }
        printf("      the turning arrow's label checked on %d frames\n", frames);
        CHECK("vector labels: a turning vector's label turns with it", frames >= 40 && turns);
        CHECK("vector labels: clear of the vector's shaft", frames >= 40 && clear);
        DrawList st;
        if (frame(&fx, NAN, 1, &st) == 0) {
            CHECK("vector labels: label_show = animation: on the frames, not on the still",
                  pull_on_frames && label_item(&st, "F") == NULL && label_item(&st, "r") != NULL);
            CHECK("vector labels: arrows keep the system's decorations (the compass)",
                  has_text(&st, "\\mathrm{N}"));
        }
        drawlist_free(&st);
        fixture_close(&fx);
    }
    remove(path);
    rmdir(dir);
}

/* [shape] label_away: lagrange_ring names its bead m on the side away from the ring's centre
 * C, which turns: on every frame the label's centre lies outward of the bead (its offset from
 * the bead has a positive component along C -> bead). Its drive is a curved arrow (an arc with
 * arrow = yes): one arrowhead. */
static void test_label_away(void)
{
    double times[1] = {0.5};
    Fixture fx;
    if (!CHECK("label away: lagrange_ring",
               fixture_open(&fx, MECHANIM_ROOT "/scenes/lagrange_ring.scene", times, 1) == 0))
        return;
    const Figure *f = fx.fig;
    const PanelState *p = &f->panels[0];
    double d = 0.6; /* the scene's |OC| */
    int outward = 1, frames = 0, heads = -1;
    for (double t = 0; t < f->s->t1; t += 0.37) {
        DrawList dl;
        if (frame(&fx, t, 0, &dl) != 0) {
            drawlist_free(&dl);
            break;
        }
        const Series *se = &p->series[0];
        int i = figure_series_index_at(se, t);
        const DrawItem *lb = label_item(&dl, "m");
        /* the bead is the run's point; C is d (cos phi, sin phi), phi = w t (w = 2) */
        double phi = 2 * t, cx = d * cos(phi), cy = d * sin(phi);
        Vec2 bead = panel_map(p, se->x[i], se->y[i]), c = panel_map(p, cx, cy);
        if (lb) {
            Rect box = lb->box.bounds;
            float ox = 0.5f * (box.x0 + box.x1) - bead.x, oy = 0.5f * (box.y0 + box.y1) - bead.y;
            outward &= ox * (bead.x - c.x) + oy * (bead.y - c.y) > 0;
            frames++;
        }
        if (heads < 0) {
            heads = 0;
            for (int k = 0; k < dl.n_items; k++)
                heads += dl.items[k].role == ROLE_SHAPE && dl.items[k].kind == DRAW_ARROW;
        }
        drawlist_free(&dl);
    }
    printf("      the bead's label checked on %d frames\n", frames);
    CHECK("label away: the bead's label outside the ring, away from C, on every frame",
          frames >= 20 && outward);
    CHECK("label away: the drive's curved arrow has one arrowhead", heads == 1);
    fixture_close(&fx);
}

/* [panel] ghost: incline_block's slope panel draws, in the still only, the block where it
 * started, at a quarter of its opacity, at x = 0 (the block's centre hb/2 off the slope at
 * the origin); the plane, which does not move, gets no ghost. */
static int faded_boxes(const DrawList *dl, Color fill, Vec2 *at)
{
    int n = 0;
    for (int i = 0; i < dl->n_items; i++) {
        const DrawItem *it = &dl->items[i];
        if (it->role == ROLE_SHAPE && it->kind == DRAW_POLYGON && it->count == 4 &&
            fabsf(it->color.a - 0.25f * fill.a) < 1e-4f && fabsf(it->color.g - fill.g) < 1e-4f) {
            Vec2 c = {0, 0};
            for (int k = 0; k < 4; k++)
                c.x += 0.25f * dl->pts[it->first + k].x, c.y += 0.25f * dl->pts[it->first + k].y;
            *at = c;
            n++;
        }
    }
    return n;
}

static void test_ghost(void)
{
    double times[1] = {0.5};
    Fixture fx;
    if (!CHECK("ghost: incline_block",
               fixture_open(&fx, MECHANIM_ROOT "/scenes/incline_block.scene", times, 1) == 0))
        return;
    const PanelState *p = panel_named(&fx, "slope");
    const Scene *s = fx.s;
    int m = -1; /* the drawn family's run, whose colour fills the block */
    for (int i = 0; i < s->n_members && m < 0; i++)
        if (!strcmp(s->families[s->members[i].family].name, "drawn"))
            m = i;
    DrawList st, fr;
    if (m >= 0 && frame(&fx, NAN, 1, &st) == 0 && frame(&fx, 0.5, 0, &fr) == 0) {
        Color fill = figure_member_stroke(fx.fig, m, 0).color;
        fill.a = 1;
        Vec2 at = {0, 0}, none;
        double th = 30 * 3.14159265358979 / 180, hb = 0.3;
        Vec2 want = panel_map(p, -hb / 2 * sin(th), hb / 2 * cos(th));
        CHECK("ghost: the still draws one faded block", faded_boxes(&st, fill, &at) == 1);
        CHECK("ghost: where the block started (x = 0), to a pixel",
              hypotf(at.x - want.x, at.y - want.y) < 1);
        CHECK("ghost: a frame of the animation draws none", faded_boxes(&fr, fill, &none) == 0);
        drawlist_free(&st), drawlist_free(&fr);
    }
    fixture_close(&fx);
}

/* [panel] snapshots: two_body's lab panel draws, in the still only, the chord joining the
 * bodies faded at T/4, T/2, ... 7T/4, with the centre of mass faded on each a quarter of the
 * way from body 1 (m2/M = 1/4; to a pixel). The relative orbit has period T, so the chord at
 * t = T is the one at the end, t = 2T, shifted by the CM's drift: the same vector, to a pixel. */
static int faded_chords(const DrawList *dl, Vec2 (*ab)[2], int max)
{
    int n = 0;
    for (int i = 0; i < dl->n_items && n < max; i++) {
        const DrawItem *it = &dl->items[i];
        if (it->role == ROLE_SHAPE && it->kind == DRAW_POLYLINE && it->count == 2 &&
            it->color.a < 0.3f) {
            ab[n][0] = dl->pts[it->first], ab[n][1] = dl->pts[it->first + 1];
            n++;
        }
    }
    return n;
}

static void test_snapshots(void)
{
    double times[1] = {0.5};
    Fixture fx;
    if (!CHECK("snapshots: two_body",
               fixture_open(&fx, MECHANIM_ROOT "/scenes/two_body.scene", times, 1) == 0))
        return;
    DrawList st, fr;
    if (frame(&fx, NAN, 1, &st) == 0 && frame(&fx, 0.5, 0, &fr) == 0) {
        Vec2 ch[16][2], none[16][2], solid[2] = {{0, 0}, {0, 0}};
        int n = faded_chords(&st, ch, 16), on = 0, parallel = 0;
        for (int i = 0; i < st.n_items; i++) { /* the solid chord of the end, t = 2T */
            const DrawItem *it = &st.items[i];
            if (it->role == ROLE_SHAPE && it->kind == DRAW_POLYLINE && it->count == 2 &&
                it->color.a > 0.9f)
                solid[0] = st.pts[it->first], solid[1] = st.pts[it->first + 1];
        }
        for (int k = 0; k < n; k++) {
            Vec2 cm = {ch[k][0].x + 0.25f * (ch[k][1].x - ch[k][0].x),
                       ch[k][0].y + 0.25f * (ch[k][1].y - ch[k][0].y)};
            for (int i = 0; i < st.n_items; i++) {
                const DrawItem *it = &st.items[i];
                if (it->kind == DRAW_DISC && it->role == ROLE_SHAPE && it->color.a < 0.3f &&
                    hypotf(it->center.x - cm.x, it->center.y - cm.y) < 1) {
                    on++;
                    break;
                }
            }
        }
        if (n == 7) {
            float dx = (ch[3][1].x - ch[3][0].x) - (solid[1].x - solid[0].x);
            float dy = (ch[3][1].y - ch[3][0].y) - (solid[1].y - solid[0].y);
            parallel = hypotf(dx, dy) < 1 && hypotf(solid[1].x - solid[0].x, 1) > 20;
        }
        CHECK("snapshots: seven faded chords in the still", n == 7);
        CHECK("snapshots: the faded CM a quarter of the way along each", on == n && n > 0);
        CHECK("snapshots: the chord at T repeats the one at 2T", parallel);
        CHECK("snapshots: a frame of the animation draws none", faded_chords(&fr, none, 16) == 0);
        drawlist_free(&st), drawlist_free(&fr);
    }
    fixture_close(&fx);
}

/* The marks (discs of ROLE_MARK) inside panel p's axes, in data coordinates: marks are drawn
 * whole, unclipped, so they are found by where they are. Returns their count (at most max). */
static int panel_marks(const DrawList *dl, const PanelState *p, double *x, double *y, int max)
{
    Rect a = p->axes;
    int n = 0;
    for (int i = 0; i < dl->n_items && n < max; i++) {
        const DrawItem *it = &dl->items[i];
        if (it->kind != DRAW_DISC || it->role != ROLE_MARK || it->center.x < a.x0 ||
            it->center.x > a.x1 || it->center.y < a.y0 || it->center.y > a.y1)
            continue;
        x[n] = p->xlo + (it->center.x - a.x0) / (a.x1 - a.x0) * (p->xhi - p->xlo);
        y[n++] = p->yhi - (it->center.y - a.y0) / (a.y1 - a.y0) * (p->yhi - p->ylo);
    }
    return n;
}

/* [family] mark_events = NAMES: spherical_pendulum marks theta's turning points, events that
 * do not stop the run. Over four small-oscillation periods the theta(t) panel has a dot at each
 * of its 4 maxima and 4 minima: each dot at the sampled curve's highest or lowest value, to
 * 0.3 deg (a pixel is 0.2 deg at 1280x720). */
static void test_mark_named_events(void)
{
    double times[1] = {0.5}, x[32], y[32];
    Fixture fx;
    DrawList dl;
    if (!CHECK("mark_events names: spherical_pendulum",
               fixture_open(&fx, MECHANIM_ROOT "/scenes/spherical_pendulum.scene", times, 1) == 0))
        return;
    if (frame(&fx, NAN, 1, &dl) == 0) {
        const PanelState *p = panel_named(&fx, "theta");
        const Series *se = &p->series[0];
        double hi = -INFINITY, lo = INFINITY;
        for (int i = 0; i < se->n; i++)
            hi = fmax(hi, se->y[i]), lo = fmin(lo, se->y[i]);
        int n = panel_marks(&dl, p, x, y, 32), at_max = 0, at_min = 0;
        for (int k = 0; k < n; k++)
            at_max += fabs(y[k] - hi) < 0.3, at_min += fabs(y[k] - lo) < 0.3;
        CHECK("mark_events names: 8 turning points marked", n == 8);
        CHECK("mark_events names: 4 at theta's maxima, 4 at its minima", at_max == 4 && at_min == 4);
        drawlist_free(&dl);
    }
    fixture_close(&fx);
    /* incline_block marks top, stop and back on its plots; its free-body panel, a world panel
     * with trace = no, draws no path and so no point of one */
    if (CHECK("mark_events names: incline_block",
              fixture_open(&fx, MECHANIM_ROOT "/scenes/incline_block.scene", times, 1) == 0) &&
        frame(&fx, NAN, 1, &dl) == 0) {
        CHECK("mark_events names: the top and the return marked in the position plot",
              panel_marks(&dl, panel_named(&fx, "position"), x, y, 32) >= 7);
        CHECK("mark_events names: none in a world panel that draws no path",
              panel_marks(&dl, panel_named(&fx, "forces"), x, y, 32) == 0);
        drawlist_free(&dl);
    }
    fixture_close(&fx);
}

/* [panel] legend = curves: lagrange_ring's theta(t) panel names its three curves beside them,
 * in their colours, and keeps no box; each name lies within 1.2 em and a half-height of its own
 * curve (so it reads as that curve's) and over no data or closed-form ink of the still; the
 * room above the data is a name's (1.6 em), not the 2-row box's it would take (the limits top
 * out under 215 deg, where the box made them 240). collision_1d's bodies drawn alike (one
 * entry for two curves) are named too: its paths panel keeps no box either. */
static int near_curve(const PanelState *p, const Series *se, Rect box, float reach)
{
    for (int j = 0; j < se->n; j++) {
        Vec2 q = panel_map(p, se->x[j], se->y[j]);
        float dx = fmaxf(0, fmaxf(box.x0 - q.x, q.x - box.x1));
        float dy = fmaxf(0, fmaxf(box.y0 - q.y, q.y - box.y1));
        if (hypotf(dx, dy) <= reach)
            return 1;
    }
    return 0;
}

/* Whether segments ab and cd cross. */
static int crosses(Vec2 a, Vec2 b, Vec2 c, Vec2 d)
{
    float d1 = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    float d2 = (b.x - a.x) * (d.y - a.y) - (b.y - a.y) * (d.x - a.x);
    float d3 = (d.x - c.x) * (a.y - c.y) - (d.y - c.y) * (a.x - c.x);
    float d4 = (d.x - c.x) * (b.y - c.y) - (d.y - c.y) * (b.x - c.x);
    return (d1 > 0) != (d2 > 0) && (d3 > 0) != (d4 > 0);
}

/* legend = curves names a panel's curves one way: a name that finds no place beside its curve
 * is set farther off with a leader (kepler_orbit's energy line E = -GM/(2a), whose
 * neighbourhood the planet's own line and V_eff's name fill), and where one finds no place
 * even so, all go in the box (oscillator_damped's x(t): critical and overdamped run too close
 * together). */
static void test_names_one_way(void)
{
    double times[1] = {0.5};
    Fixture fx;
    DrawList dl;
    if (CHECK("names one way: kepler_orbit",
              fixture_open(&fx, MECHANIM_ROOT "/scenes/kepler_orbit.scene", times, 1) == 0) &&
        frame(&fx, NAN, 1, &dl) == 0) {
        const PanelState *p = panel_named(&fx, "veff");
        int leaders = 0;
        for (int k = 0; k < p->n_curve_labels; k++)
            leaders += p->curve_label[k].leader;
        CHECK("names one way: every curve of kepler_orbit's V_eff plot named beside it",
              p->n_curve_missed == 0 && p->n_curve_labels >= 3);
        CHECK("names one way: one name set off with a leader line", leaders == 1);
        /* the leader is drawn right after its name, and crosses no curve of the still */
        int drawn = 0, clear = 1;
        for (int i = 0; i + 1 < dl.n_items; i++) {
            const DrawItem *t = &dl.items[i], *l = &dl.items[i + 1];
            if (t->kind != DRAW_TEXT || t->role != ROLE_LABEL || l->kind != DRAW_POLYLINE ||
                l->role != ROLE_LABEL)
                continue;
            drawn++;
            Vec2 a = dl.pts[l->first], b = dl.pts[l->first + l->count - 1];
            for (int j = 0; j < dl.n_items; j++) {
                const DrawItem *c = &dl.items[j];
                if (c->kind != DRAW_POLYLINE || (c->role != ROLE_DATA && c->role != ROLE_OVERLAY))
                    continue;
                for (int q = 0; q + 1 < c->count; q++)
                    clear = clear && !crosses(a, b, dl.pts[c->first + q], dl.pts[c->first + q + 1]);
            }
        }
        CHECK("names one way: the leader is drawn after its name and crosses no curve",
              drawn == 1 && clear);
        drawlist_free(&dl);
    }
    fixture_close(&fx);
    if (CHECK("names one way: oscillator_damped",
              fixture_open(&fx, MECHANIM_ROOT "/scenes/oscillator_damped.scene", times, 1) == 0)) {
        const PanelState *p = &fx.fig->panels[0];
        CHECK("names one way: oscillator_damped's x(t) keys all its curves in its box",
              p->has_legend && p->n_curve_labels == 0 && p->n_curve_missed > 0);
    }
    fixture_close(&fx);
}

/* aspect = equal on a plot: a metre as long across as up (drag_projectile's paths), the x
 * range widened past the scene's 0 to 95 m to fill the frame. */
static void test_plot_aspect(void)
{
    double times[1] = {0.5};
    Fixture fx;
    if (CHECK("plot aspect: drag_projectile",
              fixture_open(&fx, MECHANIM_ROOT "/scenes/drag_projectile.scene", times, 1) == 0)) {
        const PanelState *p = panel_named(&fx, "view");
        double kx = (p->axes.x1 - p->axes.x0) / (p->xhi - p->xlo);
        double ky = (p->axes.y1 - p->axes.y0) / (p->yhi - p->ylo);
        CHECK_NEAR("plot aspect: px per metre across = px per metre up", kx / ky, 1, 1e-3);
        CHECK("plot aspect: the limits keep their lower ends, the x range widened",
              p->xlo == 0 && p->ylo == 0 && p->xhi >= 95 - 1e-9 && p->yhi >= 35 - 1e-9);
        const PanelState *r = panel_named(&fx, "reach");
        double rx = (r->axes.x1 - r->axes.x0) / (r->xhi - r->xlo);
        double ry = (r->axes.y1 - r->axes.y0) / (r->yhi - r->ylo);
        CHECK("plot aspect: a plot without it keeps its own scales", fabs(rx / ry - 1) > 0.1);
    }
    fixture_close(&fx);
}

/* A world panel whose picture is wider than its box takes width from the plot beside it, down
 * to the plot's floor (fit.c); fit = no keeps the rects. */
static void test_fit_panels(void)
{
    double times[1] = {0.5};
    Fixture fx;
    const char *const keep[] = {"panel.lab.fit=no"};
    float fitted = 0, plot_w = 0, kept = 0;
    if (CHECK("fit: wedge", fixture_open(&fx, MECHANIM_ROOT "/scenes/wedge.scene", times, 1) == 0)) {
        const PanelState *lab = panel_named(&fx, "lab"), *rec = panel_named(&fx, "recoil");
        fitted = lab->box.x1 - lab->box.x0, plot_w = rec->box.x1 - rec->box.x0;
        CHECK("fit: the panels still tile the figure", fabsf(lab->box.x1 - rec->box.x0) < 0.01f &&
                                                           rec->box.x1 == (float)W);
    }
    fixture_close(&fx);
    if (CHECK("fit: wedge with fit = no", fixture_open_set(&fx, MECHANIM_ROOT "/scenes/wedge.scene",
                                                           keep, 1, times, 1) == 0)) {
        const PanelState *lab = panel_named(&fx, "lab");
        kept = lab->box.x1 - lab->box.x0;
        CHECK("fit: fit = no keeps the rect (0.55 of the width)", fabsf(kept - 0.55f * W) < 0.01f);
    }
    fixture_close(&fx);
    /* the lab picture (2.5 m by 1.1 m) lacks width; the plot gives it down to 3/4 of its rect */
    CHECK("fit: the wedge's lab panel grows into the plot's room", fitted > kept + 100);
    CHECK("fit: the plot keeps 3/4 of its rect", plot_w >= 0.75f * 0.45f * W - 0.5f);
}

static void test_legend_curves(void)
{
    double times[1] = {0.5};
    Fixture fx;
    DrawList dl;
    if (!CHECK("legend curves: lagrange_ring",
               fixture_open(&fx, MECHANIM_ROOT "/scenes/lagrange_ring.scene", times, 1) == 0))
        return;
    if (frame(&fx, NAN, 1, &dl) == 0) {
        const PanelState *p = panel_named(&fx, "theta");
        float em = fx.fig->fs;
        int near = p->n_curve_labels == 3, clear = 1;
        /* the run, the small-swing closed form, the line at theta = pi (scene order) */
        const Series *own[3] = {&p->series[0], &p->overlay[0], &p->overlay[1]};
        for (int k = 0; k < p->n_curve_labels && k < 3; k++) {
            Rect b = p->curve_label[k].box;
            const char *t = p->curve_label[k].text;
            int s_own = !strcmp(t, "bead") ? 0 : !strncmp(t, "small", 5) ? 1 : 2;
            near = near && near_curve(p, own[s_own], b, 1.25f * em + (b.y1 - b.y0) / 2);
            for (int i = 0; i < dl.n_items; i++) {
                const DrawItem *it = &dl.items[i];
                if ((it->role != ROLE_DATA && it->role != ROLE_OVERLAY) ||
                    it->kind != DRAW_POLYLINE)
                    continue;
                for (int q = 0; q + 1 < it->count; q++)
                    if (boxes_segment_hits(dl.pts[it->first + q], dl.pts[it->first + q + 1], b))
                        clear = 0;
            }
        }
        CHECK("legend curves: all three entries written beside their curves",
              p->n_curve_labels == 3);
        CHECK("legend curves: no box left", !p->has_legend);
        CHECK("legend curves: each name next to its own curve", near);
        CHECK("legend curves: no name over a curve", clear);
        CHECK("legend curves: a name's headroom, not a box's", p->yhi < 215 && p->yhi > 209);
        drawlist_free(&dl);
    }
    fixture_close(&fx);
    if (CHECK("legend curves: collision_1d",
              fixture_open(&fx, MECHANIM_ROOT "/scenes/collision_1d.scene", times, 1) == 0) &&
        frame(&fx, NAN, 1, &dl) == 0) {
        const PanelState *p = panel_named(&fx, "paths");
        CHECK("legend curves: bodies drawn alike named, no box", !p->has_legend &&
                                                                     p->n_curve_labels == 7);
        drawlist_free(&dl);
    }
    fixture_close(&fx);
}

/* [family] mark_end and a plot's trace = no: rutherford's deflection plot shows its five drawn
 * runs as dots at (b, Theta) on the sweep, each at 2 arctan(k/(b v0^2)) less what the run has
 * still to turn at d0 (under 3 degrees), and draws none of their curves. collision_2d's runs
 * end at t1, on no event: mark_end alone puts their dots on the theta1 curve, at
 * tan theta1 = sin thc / (cos thc + 1/2), thc = pi - 2 asin(b), to half a degree (a pixel). */
static void test_mark_end(void)
{
    const double pi = 3.14159265358979, bs[5] = {0.25, 0.5, 1, 2, 4};
    double times[1] = {0.5}, x[16], y[16];
    Fixture fx;
    DrawList dl;
    int dots = 0, curves = 0, near = 1;
    if (CHECK("mark_end: rutherford",
              fixture_open(&fx, MECHANIM_ROOT "/scenes/rutherford.scene", times, 1) == 0) &&
        frame(&fx, NAN, 1, &dl) == 0) {
        const PanelState *p = panel_named(&fx, "theta");
        dots = panel_marks(&dl, p, x, y, 16);
        for (int k = 0; k < dots; k++) {
            int j = 0;
            for (int q = 1; q < 5; q++)
                if (fabs(x[k] - bs[q]) < fabs(x[k] - bs[j]))
                    j = q;
            double want = 2 * atan(1 / bs[j]) * 180 / pi;
            near &= fabs(x[k] - bs[j]) < 0.02 && y[k] <= want + 0.5 && y[k] > want - 3;
        }
        for (int i = 0; i < dl.n_items; i++) /* the b = 0.25 m run's purple, as a curve */
            curves += dl.items[i].clip == p->index && dl.items[i].kind == DRAW_POLYLINE &&
                      dl.items[i].role == ROLE_DATA && dl.items[i].count > 2 &&
                      dl.items[i].color.r > 0.7f && dl.items[i].color.b > 0.5f;
        drawlist_free(&dl);
    }
    CHECK("mark_end: five dots, each at its run's b and deflection", dots == 5 && near);
    CHECK("mark_end: trace = no draws none of the runs' curves", curves == 0);
    fixture_close(&fx);
    dots = 0, near = 1;
    if (CHECK("mark_end: collision_2d",
              fixture_open(&fx, MECHANIM_ROOT "/scenes/collision_2d.scene", times, 1) == 0) &&
        frame(&fx, NAN, 1, &dl) == 0) {
        dots = panel_marks(&dl, panel_named(&fx, "angles"), x, y, 16);
        for (int k = 0; k < dots; k++) {
            double thc = pi - 2 * asin(x[k]);
            near &= fabs(y[k] - atan2(sin(thc), cos(thc) + 0.5) * 180 / pi) < 0.5;
        }
        drawlist_free(&dl);
    }
    CHECK("mark_end: collision_2d's three cases on their theta1", dots == 3 && near);
    fixture_close(&fx);
}

/* [sweep] peaks: resonance's three curves get a dot each at their peak, placed by a parabola
 * through the largest point and its neighbours: within a tenth of the sweep's step of
 * p_r = sqrt(w0^2 - c^2/2) (w0 = 1; the step is 2.05/199), and at A_max = f0 / (c sqrt(w0^2 -
 * c^2/4)) to 1e-3 of it (catalog S-59). */
static void test_sweep_peaks(void)
{
    double times[1] = {0.5};
    Fixture fx;
    if (CHECK("peaks: resonance", fixture_open(&fx, MECHANIM_ROOT "/scenes/resonance.scene", times, 1) == 0)) {
        const double cs[3] = {0.15, 0.3, 0.6}, step = 2.05 / 199;
        int ok = 1;
        for (int j = 0; j < 3; j++) {
            double x, y, pr = sqrt(1 - cs[j] * cs[j] / 2);
            double amax = 0.2 / (cs[j] * sqrt(1 - cs[j] * cs[j] / 4));
            ok &= sweep_peak(fx.fig, 0, j, &x, &y) && fabs(x - pr) < 0.1 * step &&
                  fabs(y - amax) < 1e-3 * amax;
        }
        CHECK("peaks: each at p_r, of height A_max", ok);
        DrawList dl;
        int dots = 0;
        if (frame(&fx, NAN, 1, &dl) == 0)
            for (int i = 0; i < dl.n_items; i++)
                dots += dl.items[i].kind == DRAW_DISC && dl.items[i].role == ROLE_MARK;
        CHECK("peaks: three dots drawn", dots == 3);
        drawlist_free(&dl);
    }
    fixture_close(&fx);
}

/* [overlay] reveal: incline_block's closed forms are functions of time, drawn in a frame up
 * to its time (at t = 0.5 s no overlay point lies past x = 0.5 s) and whole on the still. */
/* The rightmost point of dl's overlay curves within panel p's height (0 when none). */
static float overlay_right_end(const DrawList *dl, const PanelState *p)
{
    float last = 0;
    for (int i = 0; i < dl->n_items; i++) {
        const DrawItem *it = &dl->items[i];
        if (it->role != ROLE_OVERLAY || it->kind != DRAW_POLYLINE || it->clip < 0 || it->count <= 2)
            continue;
        for (int k = 0; k < it->count; k++) {
            Vec2 q = dl->pts[it->first + k];
            if (q.y > p->axes.y0 && q.y < p->axes.y1)
                last = fmaxf(last, q.x);
        }
    }
    return last;
}

static void test_overlay_reveal(void)
{
    double times[1] = {0.5};
    Fixture fx;
    if (CHECK("reveal: incline_block", fixture_open(&fx, MECHANIM_ROOT "/scenes/incline_block.scene", times, 1) == 0)) {
        const PanelState *p = panel_named(&fx, "position");
        DrawList fr, st;
        int ok = frame(&fx, 0.5, 0, &fr) == 0 && frame(&fx, NAN, 1, &st) == 0;
        float cut = panel_map(p, 0.5, 0).x + 1.0f;
        float last_fr = ok ? overlay_right_end(&fr, p) : 0, last_st = ok ? overlay_right_end(&st, p) : 0;
        CHECK("reveal: a frame draws the closed form up to its time", ok && last_fr > 0 && last_fr <= cut);
        CHECK("reveal: the still draws it whole", last_st > cut + 100);
        drawlist_free(&fr), drawlist_free(&st);
    }
    fixture_close(&fx);
}

/* [family] mark_start: damping_multiples marks each of its 12 runs' start, (1.5, 0), (-2, 0)
 * or (0, 3.5) in every cell, with an open circle there. */
static void test_mark_start(void)
{
    double times[1] = {0.5};
    Fixture fx;
    if (CHECK("start marks: damping_multiples", fixture_open(&fx, MECHANIM_ROOT "/scenes/damping_multiples.scene", times, 1) == 0)) {
        DrawList dl;
        int n = 0, placed = 1;
        if (frame(&fx, NAN, 1, &dl) == 0)
            for (int i = 0; i < dl.n_items; i++) {
                const DrawItem *it = &dl.items[i];
                if (it->kind != DRAW_DISC || it->role != ROLE_MARK ||
                    memcmp(&it->color, &fx.s->background, sizeof it->color))
                    continue;
                int origin = 0; /* the c = 0 cell's centre glyph is open too */
                for (int c = 0; c < fx.fig->n_panels; c++) {
                    Vec2 o = panel_map(&fx.fig->panels[c], 0, 0);
                    origin |= hypotf(o.x - it->center.x, o.y - it->center.y) < 0.5f;
                }
                if (origin)
                    continue;
                n++;
                int near = 0;
                const double starts[3][2] = {{1.5, 0}, {-2, 0}, {0, 3.5}};
                for (int c = 0; c < fx.fig->n_panels; c++)
                    for (int k = 0; k < 3; k++) {
                        Vec2 at = panel_map(&fx.fig->panels[c], starts[k][0], starts[k][1]);
                        near |= hypotf(at.x - it->center.x, at.y - it->center.y) < 0.5f;
                    }
                placed &= near;
            }
        CHECK("start marks: one open circle at each run's start", n == 12 && placed);
        drawlist_free(&dl);
    }
    fixture_close(&fx);
}

int main(void)
{
    test_decor_names();
    test_legend_best();
    test_draw_order();
    if (!fonttest_open(&font))
        return check_exit();
    test_kepler();
    test_pendulum();
    test_wrapped_events();
    test_share_scale();
    test_title_fit();
    test_panel_titles();
    test_crisp_ticks();
    test_phase_aids();
    test_phase_contours();
    test_phase_flow();
    test_phase_branches();
    test_phase_fold();
    test_phase_section();
    test_effective_potential();
    test_clock();
    test_body_labels();
    test_multiples();
    test_streamlines();
    test_label_show();
    test_vector_labels();
    test_label_away();
    test_ghost();
    test_snapshots();
    test_mark_end();
    test_mark_named_events();
    test_legend_curves();
    test_sweep_peaks();
    test_overlay_reveal();
    test_mark_start();
    test_foucault_unwrap();
    test_unwrapped_events();
    test_names_one_way();
    test_fit_panels();
    test_plot_aspect();
    test_theme_light();
    test_theme_dark();
    test_theme_grey();
    font_close(&font);
    return check_exit();
}
