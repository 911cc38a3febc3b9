/* figure_int.h - what the figure's panel painters share (internal to src/visual/). */
#ifndef MECHANIM_FIGURE_INT_H
#define MECHANIM_FIGURE_INT_H

#include <math.h> /* roundf: figure_snap */

#include "core/contour.h"    /* ContourLines: a phase portrait's level sets (phase_contours.c) */
#include "sim/fixedpoints.h" /* FixedKind: a phase portrait's equilibria (phase.c) */
#include "visual/figure.h"
#include "visual/ticks.h"
#include "visual/varenv.h"
#include "text/font_layout.h" /* figure_text_width: font_layout */

/* One curve in data coordinates, sampled at times t (NULL for overlays). */
typedef struct Series {
    int n;
    double *t, *x, *y;
    int stopped;  /* the run ended at a terminal event: the last point is that event */
    int n_events; /* events of the run, as points in this panel's coordinates */
    double *ev_x, *ev_y, *ev_t;
    int *ev_which;
} Series;

/* The most warnings a figure keeps (figure_warn). */
#define FIGURE_MAX_WARNINGS 8

/* A title fitted to the width it may take: its size (its own, or smaller down to 0.8 of it and
 * never below FIGURE_MIN_TEXT_PX) and one line, or two split at a space (figure_fit_title). */
typedef struct TitleFit {
    int bold; /* the figure's title is bold; a panel's is regular, under it in rank */
    float size;
    int lines;
    float leading; /* baseline to baseline of two lines, px: 1.2 em, or more for tall ink */
    char line[2][160];
} TitleFit;

/* The most equilibria a phase portrait marks. */
#define FIGURE_MAX_FIXED 16

/* The most legend entries a panel writes beside their curves (legend = curves). */
#define FIGURE_MAX_CURVE_LABELS 16

/* The most level values a panel writes on its contours (phase_contours.c). */
#define FIGURE_MAX_LEVEL_LABELS 24

/* An arrow of a phase portrait's vector field, tail to tip in data coordinates. */
typedef struct FieldArrow {
    double x0, y0, x1, y1;
} FieldArrow;

/* The most branches a diagram of equilibria draws (phase_branches.c). */
#define FIGURE_MAX_BRANCHES 32

/* A panel laid out: its boxes in px, its data window, ticks, and the series it draws. */
typedef struct PanelState {
    const ScenePanel *spec;
    int index;
    Rect box;  /* the panel's share of the figure */
    Rect axes; /* the data area */
    double xlo, xhi, ylo, yhi;
    TickSet xt, yt;
    Series *series;  /* one per scene member (n = 0 when its family is not drawn here) */
    Series *overlay; /* one per scene overlay (n = 0 when it belongs to another panel) */
    int has_legend;  /* 1: the legend is drawn, at `legend` (place_legends) */
    Rect legend;
    int shared_x, shared_y; /* 1: limits fixed to the union of a share = x / y group */
    double share_x[2], share_y[2];
    TitleFit title;  /* the panel's title fitted to its box (its layout) */
    float title_cap; /* largest title size, px, so that every panel title of the figure has one
                        size (match_titles); 0 = none */
    float legend_room; /* px kept free right of a plot's frame for a legend with no room
                          inside it (place_legends), 0 = none */
    double want_w, want_h; /* world: the window its picture needs, data units (world_layout) */
    double headroom; /* automatic y limits: the data range is widened upwards by this fraction
                        to make room for a legend that had none (place_legends) */
    int n_fixed;     /* fixed_points: the equilibria in the window (phase_prepare) */
    struct {
        double x, y; /* in the panel's data coordinates */
        FixedKind kind;
        int member;   /* the run whose parameters it belongs to (drawn in its colour), or -1:
                         every run's, or several runs' (drawn in ink) */
        int shadowed; /* 1: another run's point at the same place is drawn instead */
    } fixed[FIGURE_MAX_FIXED];
    ContourLines contours;   /* contours: the level lines, in data coordinates (phase_contours.c) */
    ContourLines separatrix; /* the lines of the levels through the saddles */
    char contours_label[64]; /* the level lines' legend entry ("E = const"), or "" */
    int n_branches; /* equilibria: the diagram's branches (phase_branches.c), x and y only */
    Series branch[FIGURE_MAX_BRANCHES];
    int branch_stable[FIGURE_MAX_BRANCHES];
    char section_label[64];    /* poincare: its legend entry (phase_prepare), "" for none */
    FieldArrow *field;         /* field: the flow's arrows (phase_field.c), n_field of them */
    int n_field;
    int n_level_labels;        /* level_labels: the levels' values set on their lines, placed
                                  once (place.c) in px, the line cut under each */
    struct LevelLabel {
        char text[24];
        Vec2 at;  /* the text's centre */
        Rect box; /* its ink */
    } level_label[FIGURE_MAX_LEVEL_LABELS];
    ContourLines streams;      /* field = streamlines: the flow's lines along it, in data
                                  coordinates (phase_stream.c) */
    ContourLines nullcline[2]; /* nullclines: where dx/dt = 0 (the flow is vertical) and where
                                  dy/dt = 0 (horizontal), in data coordinates */
    unsigned curve_mask;       /* legend = curves: bit k set when legend entry k is written
                                  beside its curve instead of in the box (place.c) */
    int n_curve_labels;        /* those texts, placed once in px */
    int n_curve_missed;        /* entries that found no place beside their curve (in the box) */
    struct CurveLabel {
        const char *text; /* the entry's label (the scene's, which outlives the figure's use) */
        Vec2 at;          /* anchor point */
        int anchor;       /* ANCHOR_* */
        Color color;      /* the curve's, opaque */
        Rect box;         /* its ink */
        int leader;       /* 1: set off the curve, a leader line from the text to `target` */
        Vec2 target;      /* the curve's point the leader ends at, px */
        int entry;        /* its index among the panel's legend entries */
        int item;         /* while it is placed: its text's index in the still's draw list */
    } curve_label[FIGURE_MAX_CURVE_LABELS];
} PanelState;

/* How many decoration and scale-bar texts of a figure place.c may move. */
#define FIGURE_MAX_TEXT_SHIFTS 16

typedef struct ShapeRun ShapeRun; /* a [shape.*] compiled for one run (shapes.c) */

/* How a run's or an overlay's curve looks under the figure's theme (figure_prepare): its
 * colour (before the style's opacity) and dash pattern in design px (0 = solid). The legend,
 * the curve and its marks all take it, so they agree. */
typedef struct CurveLook {
    Color color;
    float dash_on, dash_off;
} CurveLook;

struct Figure {
    const Scene *s;
    const Theme *theme; /* the scene's theme: every painter's own colours come from it */
    CurveLook member_look[SCENE_MAX_MEMBERS];
    CurveLook overlay_look[SCENE_MAX_OVERLAYS];
    CurveLook sweep_look[SCENE_MAX_SWEEPS][SWEEP_MAX_CURVES];
    const SimResult *runs;
    const double *const *sweeps; /* each [sweep.*]'s measured values, or NULL (sweep.c) */
    Font *font;
    int width, height;
    float u;  /* design px -> output px */
    float tu; /* design px -> output px for text: u, a little more in a picture somewhat
                 smaller than the design size (text_boost, figure.c) */
    float fs; /* base font size in output px */
    int n_panels;
    PanelState panels[SCENE_MAX_PANELS];
    ShapeRun *shape_runs;
    int n_shape_runs;
    struct LabelRun *label_runs; /* one per scene label (labels.c) */
    Vec2 label_shift[SCENE_MAX_LABELS]; /* px each label is moved from its `at` (place.c) */
    int label_dropped[SCENE_MAX_LABELS]; /* 1: no room for the label at this size (place.c) */
    TitleFit title;                      /* the figure's title fitted to the canvas */
    int has_clock;                       /* animations show the time (clock.c) ... */
    Vec2 clock_at;                       /* ... anchored here, in the corner with the least */
    int clock_anchor;                    /*     under it */
    float clock_size;
    int n_warnings;
    char warnings[FIGURE_MAX_WARNINGS][240];
    int n_text_shifts;                  /* decorations' and scale bars' texts moved (place.c) */
    struct {
        int panel;
        char text[64];
        Vec2 shift;
    } text_shift[FIGURE_MAX_TEXT_SHIFTS];
};

/* Data -> pixel mapping of a panel (y up in data, down in px). */
static inline Vec2 panel_map(const PanelState *p, double x, double y)
{
    Vec2 v;
    v.x = (float)(p->axes.x0 + (x - p->xlo) / (p->xhi - p->xlo) * (p->axes.x1 - p->axes.x0));
    v.y = (float)(p->axes.y1 - (y - p->ylo) / (p->yhi - p->ylo) * (p->axes.y1 - p->axes.y0));
    return v;
}

/* The smallest text a figure sets, px, at any canvas size: the base font size is kept at or
 * above FIGURE_MIN_TEXT_PX / 0.85 so that tick labels and legends (0.85 em) reach it, and a
 * label's own size is raised to it. Below about 9 px DejaVu Sans stops being readable; a small
 * canvas gets relatively larger text instead, titles that then do not fit shrink a little and
 * wrap, and labels with no room left are left out with a warning (figure_warn). */
#define FIGURE_MIN_TEXT_PX 9.0f

/* size_px raised to FIGURE_MIN_TEXT_PX. */
static inline float figure_text_px(float size_px)
{
    return size_px > FIGURE_MIN_TEXT_PX ? size_px : FIGURE_MIN_TEXT_PX;
}

/* figure.c: x folded into [range[0], range[1]) (a panel's xwrap or ywrap), as curves and
 * equilibria are. */
double figure_wrap(double x, const double *range);

/* figure.c: set up v for member m's variables and compile panel sp's x and y expressions into
 * *ex and *ey (NULL on failure). Returns 0 or a negative code with a message; the caller frees
 * the expressions and v (varenv_free) in any case. */
int figure_axis_exprs(const Figure *f, const ScenePanel *sp, int m, VarEnv *v, Expr **ex,
                      Expr **ey, char *err, size_t errsz);

/* phase.c: the equilibria of each fixed_points panel in its final window (after the limits are
 * shared, before the legends are placed, as they list the kinds found). Returns 0 or a
 * negative code with a message. */
int phase_prepare(Figure *f, char *err, size_t errsz);
/* The plane of a phase portrait, for the tools that cover its window (phase_plane.c): the
 * panel's affine map (x, y) = o + A (s - b) from the states s of the first run it draws, whose
 * parameters they take, and that run's variables for expressions over the plane. */
typedef struct PhasePlane {
    const Figure *f;
    const PanelState *p;
    const SceneMember *mem;
    VarEnv v;
    Expr *ex, *ey; /* the panel's x and y */
    double b[2], o[2], a[2][2], inv[2][2];
} PhasePlane;

/* Grids over a phase plane: at least and at most this many points a side. */
#define PHASE_GRID_MIN 24
#define PHASE_GRID_MAX 400

/* Open panel p's plane (a warning when its runs' parameters differ). 0, or a negative code
 * with a message naming the panel's plane_where: its map not affine. Close it in any case. */
int phase_plane_open(Figure *f, const PanelState *p, PhasePlane *pl, char *err, size_t errsz);
void phase_plane_close(PhasePlane *pl);
/* The state s of the plane's point (x, y). */
void phase_plane_state(const PhasePlane *pl, double x, double y, double s[2]);
/* Expression e (bound to pl->v) at state s. */
double phase_plane_eval(PhasePlane *pl, const Expr *e, const double s[2]);
/* The flow at state s (the system's right-hand side at the scene's start time) as the plane
 * shows it: (dx/dt, dy/dt) in the panel's units. */
void phase_plane_flow(const PhasePlane *pl, const double s[2], double out[2]);
/* A grid over the window of cells about cell_px output pixels: nx x ny points. */
void phase_plane_grid(const PhasePlane *pl, float cell_px, int *nx, int *ny);
/* The plane's point of grid coordinates (i, j) on an nx x ny grid over the window. */
void phase_plane_point(const PhasePlane *pl, int nx, int ny, double i, double j, double *x,
                       double *y);

/* phase_field.c: the arrows of panel p's vector field in its final window (called by
 * phase_prepare); draw them (under the runs, with the grid). */
int phase_field_prepare(Figure *f, PanelState *p, char *err, size_t errsz);
void phase_field_draw(const Figure *f, const PanelState *p, int clip, DrawList *dl);
/* Streamlines (field = streamlines): trace the flow of plane pl over panel p's window into out;
 * draw p's in colour c, leaving the boxes keep[0..n_keep) clear (phase_stream.c). */
int phase_stream_trace(PhasePlane *pl, const PanelState *p, ContourLines *out);
void phase_stream_draw(const Figure *f, const PanelState *p, Color c, const Rect *keep, int n_keep,
                       int clip, DrawList *dl);

/* phase_branches.c: the branches of panel p's diagram of equilibria (before its layout: they
 * are its data); free them; draw them; the stroke of a stable (1) or unstable (0) branch,
 * unclipped (its legend sample's). */
int phase_branches_prepare(Figure *f, PanelState *p, char *err, size_t errsz);
void phase_branches_free(PanelState *p);
void phase_branches_draw(const Figure *f, const PanelState *p, int clip, DrawList *dl);
void phase_branches_look(const Figure *f, int stable, Stroke *st);

/* phase_section.c: panel p's Poincare section up to time t (NAN: all), as dots in the runs'
 * colours; their radius, px; set its legend entry's text (phase_prepare). */
void phase_section_draw(const Figure *f, const PanelState *p, double t, int clip, DrawList *dl);
float phase_section_radius(const Figure *f);
void phase_section_prepare(PanelState *p);

/* sweep.c: widen [lo, hi] by the x (ycoord 0) or y (1) of the sweeps panel p draws; draw
 * them; the stroke of sweep i's curve j. */
void sweep_range(const Figure *f, const PanelState *p, int ycoord, double *lo, double *hi);
void sweep_draw(const Figure *f, const PanelState *p, int clip, DrawList *dl);
/* The peak of curve j of sweep i: its largest value refined by the parabola through the
 * point and its neighbours, into *x, *y; 0 when the largest is at an end of the sweep. */
int sweep_peak(const Figure *f, int i, int j, double *x, double *y);
Stroke sweep_stroke(const Figure *f, int i, int j, int clip);
/* Curve j of sweep i as a series (x and y only; n = 0 before the sweep is measured). */
Series sweep_curve(const Figure *f, int i, int j);

/* phase.c: whether members a and b run with the same parameters. */
int phase_same_params(const Scene *s, int a, int b);
/* phase_contours.c: the level lines and separatrices of each contours panel in its final
 * window (called by phase_prepare). Returns 0 or a negative code with a message. */
int phase_contours_prepare(Figure *f, PanelState *p, char *err, size_t errsz);
/* phase_contours.c: draw panel p's level lines (layer 0: thin, under the runs) or its
 * nullclines and separatrices (layer 1: over them). */
/* Level labels ([panel] level_labels): the text of level v ("−9.8"); the places along panel
 * p's lines of level index k (of its distinct levels, in order; how many levels there are goes
 * to *n_levels) where its label may go, as px points at least 3 em apart and 1.5 em inside
 * the axes, from each line's middle outwards; how many (at most max). */
void phase_contours_level_text(double v, char *buf, size_t n);
float phase_contours_label_size(const Figure *f); /* their text's size, px */
int phase_contours_label_places(const Figure *f, const PanelState *p, int k, int *n_levels,
                                double *level, Vec2 *out, int max);
void phase_contours_draw(const Figure *f, const PanelState *p, int layer, int clip, DrawList *dl);
/* phase_contours.c: the colour of the level lines (also their legend sample's). */
Color phase_contours_color(const Figure *f);
/* phase_contours.c: the stroke of nullcline 0 (dx/dt = 0) or 1 (dy/dt = 0), unclipped (also
 * its legend sample's). */
void phase_contours_nullcline_look(const Figure *f, int which, Stroke *st);
/* phase_contours.c: the width of a separatrix, px (its legend sample's). */
float phase_contours_separatrix_width(const Figure *f);
/* phase.c: the glyph of an equilibrium of `kind` centred at `at`, its ring (and a stable
 * point's fill) in colour `ring`, its inner mark in ink (also the legend's sample). */
void phase_glyph(const Figure *f, DrawList *dl, FixedKind kind, Vec2 at, Color ring, int clip);
/* phase.c: the glyph's radius, px. */
float phase_glyph_radius(const Figure *f);
/* phase.c: the panel's equilibria. */
void phase_fixed_draw(const Figure *f, const PanelState *p, int clip, DrawList *dl);
/* phase.c: arrowheads along the polylines dl->items[first_item..] (the curves just drawn),
 * none near another placed. */
void phase_arrows(const Figure *f, DrawList *dl, int first_item);

/* Crisp axis-aligned strokes. The renderer's coverage falls off over one pixel from a stroke's
 * edge, so a 1 px line centred on a pixel boundary lights two columns at half grey, and ticks
 * at arbitrary positions differ in weight along one axis. Frame, tick, grid, scale-bar and
 * legend-box lines therefore take a whole-pixel width (figure_crisp_width) and points snapped
 * per axis so that the stroke's edges, and its caps' ends, fall on pixel boundaries
 * (figure_snap: x' = round(x - w/2) + w/2), as matplotlib/Agg snaps them. */
static inline float figure_crisp_width(float w)
{
    return w > 1.0f ? roundf(w) : 1.0f;
}

/* Coordinate x of a crisp stroke of whole-pixel width w, snapped (see figure_crisp_width). */
static inline float figure_snap(float x, float w)
{
    return roundf(x - 0.5f * w) + 0.5f * w;
}

/* Point p of a crisp stroke of width w, snapped in both axes. */
static inline Vec2 figure_snap2(Vec2 p, float w)
{
    return (Vec2){figure_snap(p.x, w), figure_snap(p.y, w)};
}

/* Fit the figure's title `text`, bold, at `size` px into `width` px (see TitleFit). */
void figure_fit_title(const Figure *f, const char *text, float size, float width, TitleFit *out);
/* Fit panel p's title into `width` px (the width of the frame it heads) into p->title: at the
 * panel titles' size (1.05 em), or at p->title_cap when the figure's titles were matched to a
 * smaller one (match_titles), shrinking to 0.8 of 1.05 em at most, then onto two lines. */
void figure_fit_panel_title(const Figure *f, PanelState *p, float width);
/* The advance width of a fitted title's longest line, px. */
float figure_title_width(const Figure *f, const TitleFit *t);
/* The vertical room a fitted title takes above what it heads, px: the gap, then its lines. */
float figure_title_room(const Figure *f, const TitleFit *t, float gap_em);
/* Draw a fitted title in colour c: anchored at `at` by its last line's bottom (panels) or its
 * first line's top (the figure's title). */
void figure_title_draw(const Figure *f, const TitleFit *t, Vec2 at, int top, Color c, DrawList *dl);
/* Where panel p's own content may start: its box's top, or below the figure's title where
 * that reaches into the box. */
float figure_content_top(const Figure *f, const PanelState *p);
/* A thin leader line from text item `text_item` of dl to `target` (stopping `gap` px short of
 * it), when placement moved the text more than an em from what it names. */
void figure_leader(const Figure *f, DrawList *dl, int text_item, Vec2 target, float gap);
/* Record a warning once (at most FIGURE_MAX_WARNINGS). */
void figure_warn(Figure *f, const char *fmt, ...);

/* Text extent helpers (font_layout based); return 0 for an empty or bad label. */
float figure_text_width(const Figure *f, const char *markup, float size);
float figure_text_height(const Figure *f, const char *markup, float size);
/* The ink box of text set at `at` with size px and anchor (ANCHOR_*), as drawlist_text sets
 * it; 0 when it has no ink (no font, an empty text). */
int figure_text_box(const Figure *f, const char *text, Vec2 at, float size, int anchor, Rect *out);

/* Index of the last sample of s at or before time t (-1 when none). */
int figure_series_index_at(const Series *s, double t);

/* Draw the visible part (samples up to time t, or all when t is NAN) of series s as a polyline
 * in panel p, breaking it where x wraps (when the panel wraps x). fade > 0: a trail whose alpha
 * ramps from 0 at t - fade to 1 at t. */
void figure_series_draw(DrawList *dl, const PanelState *p, const Series *s, double t, double fade,
                        Stroke st);

/* Draw order inside a panel, the same for every scene ("semantic order"): system decorations
 * (layer 0), overlays with above = no, the mechanism ([shape.*]), the runs' paths, the
 * closed-form overlays (above = yes, the default), event marks and moving markers or bodies,
 * system decorations (layer 1), then the legend and labels. So the lesson's curve is never
 * under the mechanism, a translucent run never recolours a closed form, and a landing mark is
 * drawn whole. */

/* The stroke of member m's curve: its colour at the family's opacity, width and dashes. */
Stroke figure_member_stroke(const Figure *f, int m, int clip);
/* The radius of event marks and moving markers for a family of style st. */
float figure_mark_radius(const Figure *f, const SceneStyle *st);
/* The clip for a mark centred at `at`: none when the centre is inside the axes (half a pixel
 * of slack for a point on the frame), else `clip`. */
int figure_mark_clip(const PanelState *p, Vec2 at, int clip);
/* Member m's terminal-event marks up to time t. */
void figure_event_marks(const Figure *f, const PanelState *p, int m, double t, int clip,
                        DrawList *dl);

/* Draw the overlays of panel p that go under (above = 0) or over (above = 1) the runs, on a
 * still or the frame at time t (an overlay with reveal = yes is drawn there up to t). */
void figure_overlays_draw(const Figure *f, const PanelState *p, int above, double t, int still,
                          int clip, DrawList *dl);

/* Painters. figure_panel_layout is plot_layout or world_layout by the panel's kind. */
void figure_panel_layout(Figure *f, PanelState *p);
/* Apply [panel] share across the laid-out panels: the union of a share = x / y group's limits,
 * the smallest scale of the share = scale group; then give every panel title the smallest size
 * any one needed (figure.c). Again after any re-layout. */
void figure_share_panels(Figure *f);
void plot_layout(Figure *f, PanelState *p);
void plot_draw(const Figure *f, const PanelState *p, double t, int still, DrawList *dl);
void world_layout(Figure *f, PanelState *p);
/* fit.c: the edges between a world panel and its neighbours moved so that its picture fills
 * its box (before the panels share limits). */
void fit_panels(Figure *f);
void world_draw(const Figure *f, const PanelState *p, double t, int still, DrawList *dl);
/* The legend of panel p and its labels at time t, on a still (still = 1) or a frame: a label
 * shown on the other kind of picture only ([label] show) is left out. */
void legend_draw(const Figure *f, const PanelState *p, double t, int still, DrawList *dl);
/* The near-opaque background box under a label's text set at `at`, drawn before the text. */
void legend_backing(const Figure *f, DrawList *dl, const char *text, Vec2 at, float size,
                    int anchor);
/* A legend entry that names curves (a run's, an overlay's, or two bodies' of one look): its
 * index among the panel's entries, its text, colour (as text) and curves in data coordinates. */
#define LEGEND_MAX_CURVES 8
typedef struct LegendCurve {
    int entry;
    const char *label;
    Color color;
    Series curve[LEGEND_MAX_CURVES]; /* one, or the curves of bodies drawn alike */
    int n_curves;
    float mark; /* px: the radius of the dot that runs along them in frames, or 0 */
    int closed; /* 1: a closed form (an overlay), not a run's or a sweep's measured curve */
} LegendCurve;
/* Panel p's entries that name a curve, at most max of them; returns how many. */
int legend_curves(const Figure *f, const PanelState *p, LegendCurve *out, int max);
/* The size of panel p's legend (0 x 0 when it has no entries): the entries its box lists, those
 * written beside their curves left out. */
void legend_size_of(const Figure *f, const PanelState *p, float *w, float *h);
/* The box of p's legend at the fixed position its panel names (a corner). */
Rect legend_fixed_box(const Figure *f, const PanelState *p);
/* The candidate boxes of p's legend for 'best', in the order ties go; returns how many (at
 * most 8; 0 when the legend has no entries). */
int legend_candidates(const Figure *f, const PanelState *p, Rect *out);
/* Fix every panel's legend box (the named corner, or for 'best' the candidate with the least of
 * the still's ink under it), then move each label that covers ink or other text to the nearest
 * clear place (place.c). Called once the figure is prepared; 0 or -ENOMEM. */
int place_legends(Figure *f);
/* Where label i is drawn: its `at` in panel p plus its shift. */
Vec2 place_label_anchor(const Figure *f, const PanelState *p, int i);
/* The ink box of label i of panel p as the still shows it, moved by its shift so far (none
 * until placement has run); 0 when it has no glyphs. */
int place_label_box(const Figure *f, const PanelState *p, int i, Rect *out);
/* How far place.c moved the decoration or scale-bar text `text` of panel p (px; 0, 0 when it
 * stays): its painter adds it to the text and to what goes with it (the bar of a scale bar). */
Vec2 place_text_shift(const Figure *f, const PanelState *p, const char *text);

/* clock.c: choose where the animation's clock goes (once the legends and labels are placed)
 * or that there is none; 0 or -ENOMEM. Draw it at time t (frames only); its text at t. */
int clock_prepare(Figure *f);
void clock_draw(const Figure *f, double t, DrawList *dl);
void clock_text(const Figure *f, double t, char *buf, size_t n);

/* Check that the stock decorations of system sys (if it has any) read parameters and state
 * variables the system has, under the names and at the indices they assume. 0 or -EINVAL with
 * a message (figure_prepare fails with it). decor_check_all checks every system's (tests). */
int decor_check(const SystemClass *sys, char *err, size_t errsz);
int decor_check_all(char *err, size_t errsz);
/* System-specific decorations of a world panel (the Sun, an inclined plane, a pivot): drawn
 * under (layer 0) or over (layer 1) the trajectories. Unknown systems draw nothing. */
void decor_draw(const Figure *f, const PanelState *p, double t, int layer, DrawList *dl);
/* Extra world-space points a system's decorations need to stay in view (bounding box). */
void decor_extent(const Figure *f, double *xmin, double *xmax, double *ymin, double *ymax);

/* Put run `member`'s state at time t (the last sample at or before t, or the state where a
 * terminal event stopped it) into env's slots. */
void figure_env_at(const Figure *f, int member, double t, VarEnv *env);

/* Dynamic labels (their fields use the run's variables): compile; write label i's text at
 * time t into buf; free. */
int labels_prepare(Figure *f, char *err, size_t errsz);
void labels_text(const Figure *f, int i, double t, char *buf, size_t n);
void labels_free(Figure *f);

/* Shapes: compile every [shape.*] for its runs; draw those of panel p at time t (the layer
 * under the runs' paths, over = 0, or over them, over = 1: shapes_over_paths); widen a
 * bounding box b = {xmin, xmax, ymin, ymax} by where they go over the runs; free. */
int shapes_prepare(Figure *f, char *err, size_t errsz);
void shapes_draw(const Figure *f, const PanelState *p, double t, int clip, int over, DrawList *dl);
int shapes_over_paths(const SceneShape *sh); /* drawn over the paths (over = 1) or under */
/* A still's ghosts ([panel] ghost, snapshots): the shapes of panel p that move, faded, where
 * they stood at time t. */
void shapes_draw_ghosts(const Figure *f, const PanelState *p, double t, int clip, DrawList *dl);
void shapes_extent(const Figure *f, int panel, double *b);
void shapes_free(Figure *f);
/* Bodies' labels in place ([shape] label): shape run i's label has how many candidate places
 * (0: it has none; 1: its label_side is fixed; else the sides tried, right first); the text's
 * ink box at candidate k (-1: the place kept) at time t; keep candidate k; draw those of panel p at time t (those
 * given a place only, and shown on that kind of picture: [shape] label_show). */
int shapes_label_places(const Figure *f, int i);
int shapes_label_ring(const Figure *f, int i, int k); /* candidate k's distance: 0 beside */
int shapes_label_box(const Figure *f, int i, int k, double t, Rect *out);
void shapes_label_keep(Figure *f, int i, int k);
const char *shapes_name(const Figure *f, int i); /* shape run i's [shape.NAME] */
int shapes_label_shown(const Figure *f, int i, int still); /* on a still (1) or a frame (0) */
void shapes_labels_draw(const Figure *f, const PanelState *p, double t, int still, DrawList *dl);

/* Colour c of the scene (a label's, a shape's, a decoration's) as the figure's theme shows it. */
static inline Color figure_color(const Figure *f, Color c)
{
    return theme_map(f->theme, c);
}

/* A colour with its alpha scaled. */
static inline Color color_alpha(Color c, float a)
{
    c.a *= a;
    return c;
}

#endif
