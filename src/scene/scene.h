/* scene.h - a scene file compiled into an immutable model: the system and its parameters, the
 * family of runs (one per member), the time span, and the panel specifications for the visual
 * stage. Loading validates every section and key and reports file:line: [section] key. */
#ifndef MECHANIM_SCENE_H
#define MECHANIM_SCENE_H

#include <stddef.h>
#include <stdint.h>

#include "scene/ini.h"
#include "scene/scope.h"
#include "sim/sim.h"
#include "sim/system.h"
#include "core/geom2d.h" /* Color, ANCHOR_* */
#include "scene/theme.h" /* ThemeKind */

#define SCENE_MAX_PANELS 16 /* small multiples included: each cell is a panel */
#define SCENE_MAX_FAMILIES 8
#define SCENE_MAX_MEMBERS 64
#define SCENE_MAX_OVERLAYS 16
#define SCENE_MAX_LABELS 16
#define SCENE_MAX_SHAPES 24
#define SCENE_MAX_SNAPSHOTS 8 /* a world still's faded mechanisms at chosen times */
#define SCENE_SHAPE_EXPRS 16
#define SCENE_MAX_PALETTE 16 /* colours of [scene] palette */
/* Curve resolution limits ([time] samples). Every sample of every run is kept through the
 * visual stage and drawn as a polyline vertex, and the renderer's stroke quads cost several
 * hundred bytes per vertex that survives simplification: 1e6 samples took 874 MB for one
 * 320x180 still. 1e5 samples are six per pixel column of the widest canvas (16384 px). */
#define SCENE_MAX_SAMPLES 100000
#define SCENE_MAX_CURVE_POINTS 400000 /* samples x runs: about 400 MB at most */

/* How a family's curves look. Sizes are in design pixels (scaled with the canvas). */
typedef struct SceneStyle {
    Color color;
    int cycle;     /* 1: each member takes the next palette colour instead of `color` */
    float width;   /* stroke width, default 2 */
    float dash_on; /* 0 = solid */
    float dash_off;
    float alpha;     /* curve opacity multiplier (key "opacity"), default 1 */
    int marker;      /* 1: draw the current point (animation) and end point as a dot */
    unsigned mark_events; /* bit k: mark where event k of the system happens (yes: the
                             terminal ones, such as a landing) */
    int mark_start;  /* 1: mark where each run starts with an open circle (plots) */
    int mark_end;    /* 1: mark where each run ends with a dot, in stills too (plots) */
} SceneStyle;

/* A group of runs that differ in some values (e.g. the elevation of a projectile). */
typedef struct SceneFamily {
    char name[32];
    char label[160]; /* legend markup, may hold {expr:fmt} fields evaluated per member */
    int legend_once; /* 1: one legend entry for the family rather than one per member */
    SceneStyle style;
    int n_colors; /* > 0: member j takes colors[j] ("color = blue, orange, ...") */
    Color colors[SCENE_MAX_MEMBERS];
    int n_members;
} SceneFamily;

/* One run: a family member with its evaluated parameters and initial state. */
typedef struct SceneMember {
    int family;
    int index;       /* index within the family */
    Scope *scope;    /* the scene scope with this member's overrides; owned */
    double *params;  /* system parameters in the system's order; owned */
    double *y0;      /* initial state; owned */
    char label[160]; /* legend text after {expr} substitution */
    Color color;     /* resolved colour */
} SceneMember;

/* Where a panel's legend goes: its names in a scene file are scene_legend_names[pos]. */
typedef enum LegendPos {
    LEGEND_NONE,
    LEGEND_UPPER_RIGHT,
    LEGEND_UPPER_LEFT,
    LEGEND_LOWER_RIGHT,
    LEGEND_LOWER_LEFT,
    LEGEND_BEST, /* the place with the least data under it ("best", or "yes") */
    LEGEND_CURVES, /* each curve's entry written beside the curve, in its colour, where no ink
                      is; what finds no such place goes in a box placed as "best" ("curves") */
    LEGEND_COUNT
} LegendPos;

/* "none", "upper right", ... indexed by LegendPos. */
extern const char *const scene_legend_names[LEGEND_COUNT];

typedef enum PanelKind { PANEL_WORLD, PANEL_PLOT } PanelKind;

/* The most contour levels a panel lists ([panel] levels = a, b, ...). */
#define SCENE_MAX_LEVELS 16

/* What a plot axis's ticks count in ("xticks = auto | decimal | pi | deg"); "auto" is resolved
 * when the scene loads: degrees for an axis in degrees (see README), decimal otherwise. */
typedef enum SceneTicks { SCENE_TICKS_DECIMAL, SCENE_TICKS_PI, SCENE_TICKS_DEG } SceneTicks;

/* A panel: a rectangle of the figure holding a world view or a plot. Expression texts are kept
 * as text; the visual stage compiles them against each member's variables. */
/* What a panel shares with the other panels that name it ([panel] share = x, y, xy, scale):
 * plots the union of their x or y ranges, world panels one scale (px per data unit). */
enum { SHARE_X = 1, SHARE_Y = 2, SHARE_SCALE = 4 };

enum { FIELD_NONE, FIELD_ARROWS, FIELD_STREAMLINES };

typedef struct ScenePanel {
    char name[32];
    PanelKind kind;
    float rect[4]; /* x0, y0, x1, y1 as fractions of the figure, origin top-left: the scene's
                      `rect`, or the automatic layout's place (load_panels.c) */
    int has_rect;  /* 1: the scene gave `rect` */
    float weight;  /* automatic layout: its share of a row or column, default 1 */
    int share;     /* SHARE_* bits: limits or scale shared with the panels of the same bit */
    char title[160];
    char x[256], y[256]; /* plot: axis expressions; world: position expressions */
    char xlabel[160], ylabel[160];
    int has_xlim, has_ylim;
    double xlim[2], ylim[2];   /* plot: fixed limits; world: view window */
    SceneTicks xticks, yticks; /* plot: decimal, pi or degree ticks */
    int has_xwrap;
    double xwrap[2]; /* plot: wrap x into [lo, hi) (angles) */
    int has_ywrap;
    double ywrap[2];  /* plot: wrap y into [lo, hi) */
    double xunwrap;   /* plot: period of x in its own units (360 for degrees, 2 pi, 180 for a
                         line's direction); each run's x is made continuous by removing jumps of
                         more than half of it (overlays are left as written). 0: none (default) */
    double yunwrap;   /* plot: the same for y */
    LegendPos legend; /* where the panel's legend goes, LEGEND_NONE by default */
    int grid;
    int minor_ticks;          /* plot: draw minor ticks ([panel] minor = yes); default no */
    int aspect_equal;         /* plot: one unit as long on both axes ([panel] aspect = equal),
                                 the limits widened at their upper ends to fill the frame */
    int arrows;               /* plot: arrowheads along each run's curve, pointing the way
                                 time runs ([panel] arrows = yes); default no */
    int fixed_points;         /* plot: mark and classify the system's equilibria in the window
                                 ([panel] fixed_points = yes); default no */
    char contours[256];       /* plot: the quantity whose level sets are drawn over the phase
                                 plane ([panel] contours): an expression of the state variables
                                 and parameters, "yes" for the system's conserved quantity, or ""
                                 (none, the default) */
    char plane_where[192]; /* "file:line: [panel.NAME] contours" for the figure's messages */
    int n_levels;             /* contours: how many automatic levels (levels = N, default 8), or
                                 -1 when level[] lists them (levels = a, b, ...) */
    double level[SCENE_MAX_LEVELS]; /* contours: the levels listed, n_level_values of them */
    int level_labels;         /* contours: each level's value written on one of its lines
                                 ([panel] level_labels = yes); default no */
    int n_level_values;
    int separatrix;           /* plot: draw the level through each saddle of the contoured
                                 quantity distinctly ([panel] separatrix): 0 no, 1 yes (a
                                 warning when the window holds no saddle), 2 where there are
                                 saddles (the default with contours) */
    int nullclines;           /* plot: draw where the flow is vertical and where it is
                                 horizontal ([panel] nullclines = yes); default no */
    int field;                /* plot: the flow over the window ([panel] field): FIELD_ARROWS
                                 or FIELD_STREAMLINES; default 0, none */
    char sweep_param[32];     /* plot: the system parameter that a diagram of the equilibria
                                 sweeps ([panel] equilibria = NAME, FROM, TO), "" for none */
    int sweep_index;          /* its index among the system's parameters */
    double sweep[2];          /* its range */
    double poincare[2];       /* plot: a stroboscopic Poincare section ([panel] poincare =
                                 PERIOD[, FROM]): each run's state at FROM + k PERIOD marked;
                                 period 0 = none (scene_strobe_time) */
    char separatrix_label[96]; /* its legend entry: "separatrix", or the text given as the
                                  value of separatrix */
    double trail;            /* world: trail length in simulated seconds, 0 = whole path */
    int show_path;           /* world: draw each member's whole path faintly */
    int trace;               /* world: draw the run's trail or path at all ("trace"),
                                default yes */
    int ghost;               /* world: stills also draw the moving shapes faded where they
                                stood at the start ("ghost"), default no */
    int fit;                 /* world: its box's edge with a neighbour moves so the picture
                                fills it (visual/fit.c), default yes; no keeps the rect */
    double snapshot[SCENE_MAX_SNAPSHOTS]; /* world: and where they stood at these times
                                ([panel] snapshots = t, t, ...), n_snapshots of them */
    int n_snapshots;
    float body_radius;       /* world: body disc radius in design px, default 7 */
    double scalebar;         /* world: length of a scale bar in data units, 0 = none */
    char scalebar_label[64]; /* its label, e.g. "1 m" */
    int families_mask;       /* bit f set: family f is drawn in this panel */
    /* Small multiples ([panel] multiples = family | NAME, columns = N): the panel is split, in
     * its rect, into a grid of cells, one per family or per value of NAME among its runs; each
     * cell is a panel of its own (load_multiples.c) with these set. */
    char multiples[32];      /* "family", a parameter's name, or "" for an ordinary panel */
    int columns;             /* the grid's columns (0: chosen from the count) */
    uint64_t members_mask;   /* bit m set: member m may be drawn here (all for a plain panel) */
    int cell_group;          /* a cell: the index of its grid's first cell; -1 otherwise */
    int cell_row, cell_col;  /* its place in the grid */
    int cell_rows, cell_cols;
    int title_member;        /* the member whose values fill the title's {fields} (0) */
    int inner_x, inner_y;    /* a cell with a cell below it (left of it): no x (y) tick labels
                                or axis label, which the outer cells show for the grid */
} ScenePanel;

/* The k-th time of panel p's Poincare section (k >= 0). The run grid (pipeline/runs.c) and the
 * figure both take their times from here, so that a sample is found at exactly this time. */
static inline double scene_strobe_time(const ScenePanel *p, int k)
{
    return p->poincare[1] + k * p->poincare[0];
}

/* A parametric curve drawn in a panel: (x(s), y(s)) for s in range. */
typedef struct SceneOverlay {
    char name[32];
    int panel;
    char param[32];
    double range[2];
    int samples;
    char x[256], y[256];
    char label[160];
    SceneStyle style;
    int above; /* 1 (default): drawn over the runs; 0 ("above = no"): under them and the
                  mechanism, as a background reference */
    int reveal; /* 1 ("reveal = yes"): its parameter is time, and an animation's frame draws
                   it up to the frame's time, as the runs are; stills draw it whole */
} SceneOverlay;

/* What a parameter sweep measures of each run ([sweep] measure = KIND of EXPR), over the
 * samples from `after` to the end: half the range of EXPR (the amplitude of a steady
 * oscillation), its largest or smallest value, its mean, its last value, its period (the mean
 * time between its upward crossings of its mean), or its value at the run's first terminal
 * event (a landing: the range). */
typedef enum SweepMeasure {
    MEASURE_AMPLITUDE,
    MEASURE_MAX,
    MEASURE_MIN,
    MEASURE_MEAN,
    MEASURE_FINAL,
    MEASURE_PERIOD,
    MEASURE_EVENT,
    MEASURE_COUNT
} SweepMeasure;

/* "amplitude", "max", ... indexed by SweepMeasure. */
extern const char *const scene_measure_names[MEASURE_COUNT];

#define SCENE_MAX_SWEEPS 4
#define SWEEP_MAX_CURVES 8   /* values of `over` */
#define SWEEP_MAX_POINTS 400 /* values of `vary` */

/* A parameter sweep ([sweep.NAME]): one run for each of `count` values of parameter `vary`
 * from range[0] to range[1] (and for each value of a second parameter `over`: one curve
 * each), each run measured; a plot panel draws the measured values against x, one curve per
 * value of `over`. The runs' parameters and starts are resolved when the scene loads, as a
 * family's are; the pipeline runs them (pipeline/sweeps.c). */
typedef struct SceneSweep {
    char name[32];
    int panel;
    char vary[32];
    double range[2];
    int count;
    char over[32];    /* "" for one curve */
    int n_curves;     /* the values of `over`, or 1 */
    SweepMeasure measure;
    char expr[256];   /* what is measured: an expression of t, the state and derived quantities */
    double after;     /* measured over the samples at t >= after */
    char label[SWEEP_MAX_CURVES][160]; /* each curve's legend entry (after substitution) */
    Color color[SWEEP_MAX_CURVES];
    SceneStyle style;
    int peaks;       /* 1: each curve's largest value marked with a dot ([sweep] peaks = yes
                        or a text, the dots' legend entry: "peak" for yes) */
    char peaks_label[64];
    double *x;       /* n_curves x count: the x of each point (`x`, by default the value) */
    double *params;  /* n_curves x count x n_param: each run's parameters */
    double *y0;      /* n_curves x count x n_state: each run's start */
} SceneSweep;

/* A text placed in a panel at fractional panel coordinates, with {expr:fmt} fields. */
typedef struct SceneLabel {
    char name[32];
    int panel;
    float at[2];
    char text[256]; /* after substitution; a template when dynamic */
    int dynamic;    /* 1: its {expr} fields use the run's variables (t, the state...): the
                       visual stage fills them in for each frame from the first run */
    int shows_time; /* 1: a field uses t (the label is a clock) */
    float size;     /* design px */
    int anchor;
    Color color;
    int show;       /* LABEL_SHOW_*: on every picture (default), on stills only, or on the
                       frames of an animation only ([label] show) */
} SceneLabel;

enum { LABEL_SHOW_ALWAYS, LABEL_SHOW_STILL, LABEL_SHOW_ANIMATION };
extern const char *const scene_label_shows[]; /* their names in a scene: always, still, animation */

/* What a [shape.NAME] draws in a world panel, at positions that are expressions of the run's
 * variables (so a mechanism moves with its coordinates). */
typedef enum ShapeKind {
    SHAPE_POLYGON, /* points = x1, y1; x2, y2; ...   filled, outlined */
    SHAPE_LINE,    /* from = x, y   to = x, y        a string, a thin line */
    SHAPE_ROD,     /* from, to                        a thick bar with round ends */
    SHAPE_SPRING,  /* from, to, coils, radius         a zig-zag coil */
    SHAPE_ARROW,   /* from, to                        a force or velocity arrow */
    SHAPE_PLANE,   /* from, to                        a surface with hatching below it */
    SHAPE_DIMENSION, /* from, to                      a length: a thin line with bars across
                                                      its ends, its name beside its middle */
    SHAPE_DISC,    /* at = x, y   radius = r (world)  a body, a pulley */
    SHAPE_BOX,     /* at, size = w, h, angle          a block */
    SHAPE_PIVOT,   /* at                              a fixed support */
    SHAPE_WHEEL,   /* at, radius, angle (turned)      a rolling body: disc, spokes, rim mark */
    SHAPE_ARC,     /* at, radius, angles = a0, a1     an angle marked at a vertex, labelled */
} ShapeKind;

typedef struct SceneShape {
    char name[32];
    int panel;
    ShapeKind kind;
    int n_exprs; /* coordinate expressions, x and y alternating */
    char expr[SCENE_SHAPE_EXPRS][160];
    char size[2][160]; /* radius, or box width and height (world) */
    char angle[160];   /* box angle, a wheel's turn, an arc's first angle (rad), "" = 0 */
    char angle_to[160]; /* an arc's second angle (rad) */
    char label[96];     /* an arc's label, set outside it at its middle; any other shape's,
                           set in place beside the body ("" for none) */
    int label_side;     /* where a body's label goes: -1 the clearest side (auto), else 0..4
                           right, left, above, below, inside (on its centre) */
    int label_show;     /* LABEL_SHOW_*: the label on every picture, stills or animations only */
    char label_away[2][160]; /* x, y: the label on the side of the body away from this point
                                (a bead's from its ring's centre), "" for none */
    int arrowhead;      /* an arc's: 1 = an arrowhead at its second angle (a turning rate) */
    double coils;      /* spring coils, default 8 */
    float width;       /* stroke width in design px, default 2 */
    Color color, fill;
    int first_only; /* 1: only for the first run ("runs = first") */
    int families;   /* bit f: for the runs of family f ("family = NAME, ..."); 0: every run's */
    int fill_run;   /* 1: filled in each run's own colour ("fill = run") */
} SceneShape;

/* Seconds an animation holds its first and its last frame by default: a class sees the set-up
 * before anything moves, and the outcome before the clip ends. */
#define SCENE_DEFAULT_HOLD 1.0

/* The compiled scene: immutable after scene_load. */
typedef struct Scene {
    char path[512];
    char name[64]; /* file name without directory and extension */
    char title[160];
    int width, height; /* design size in px */
    char output[16];   /* default output kind: png, mp4, webm, gif, frames */
    Color background; /* the theme's background unless [scene] background gives one */
    float font_size;  /* design px, default 16 */
    int serif;        /* [scene] font: 0 sans (DejaVu Sans, default), 1 serif (Latin Modern) */
    ThemeKind theme;  /* [scene] theme: light (0, default), dark or grey */
    /* [scene] palette: n_palette > 0 colours that replace the automatic cycle (families
     * without a colour, `color = cycle`) in turn; 0 = the built-in cycle (values_cycle) */
    int n_palette;
    Color palette[SCENE_MAX_PALETTE];
    const SystemClass *sys;
    const SystemClass *sys_owned; /* a system built from [lagrangian], freed with the scene */
    SimOptions sim;
    char method[16];
    double t0, t1;
    double speed;    /* simulated seconds per video second */
    double duration; /* video seconds of the motion */
    double hold[2];  /* video seconds the first and the last frame stay on screen before and
                        after the motion ([time] hold), default SCENE_DEFAULT_HOLD each */
    int clock;       /* animations show the time in a corner ([time] clock), default yes; a
                        scene whose labels show t has its own and gets none */
    char time_unit[16]; /* the clock's unit ([time] unit), default "s" */
    int fps;
    int samples;  /* curve resolution: samples per run over [t0, t1], at most SCENE_MAX_SAMPLES
                     and SCENE_MAX_CURVE_POINTS in all runs together */
    Scope *scope; /* base scope: params, system parameters, initial values */
    int n_families;
    SceneFamily families[SCENE_MAX_FAMILIES];
    int n_members;
    SceneMember members[SCENE_MAX_MEMBERS];
    int n_panels;
    ScenePanel panels[SCENE_MAX_PANELS];
    int n_overlays;
    SceneOverlay overlays[SCENE_MAX_OVERLAYS];
    int n_sweeps;
    SceneSweep sweeps[SCENE_MAX_SWEEPS];
    int n_labels;
    SceneLabel labels[SCENE_MAX_LABELS];
    int n_shapes;
    SceneShape shapes[SCENE_MAX_SHAPES];
    char params_text[1024]; /* "GM=1 a=1 e=0.6 ..." for the PNG text chunk */
} Scene;

/* Load and compile `path`, applying the overrides ("section.key=value" texts) in order. Returns 0,
 * or a negative code with a one-line message naming file, line, section and key. Free with
 * scene_free. */
int scene_load(Scene **out, const char *path, const char *const *overrides, int n_overrides,
               char *err, size_t errsz);
void scene_free(Scene **s);

/* What scene_load_with takes besides the path; a zeroed struct loads the file as it is. */
typedef struct SceneLoadOptions {
    const char *const *overrides; /* "section.key=value" texts (--set), applied in order */
    int n_overrides;
    const char *style; /* a style file (--style), a path as given (relative to the working
                          directory), or NULL. Precedence, each over the next: --set, the
                          scene's own keys, this file, the file of the scene's [scene] style,
                          the built-in defaults */
} SceneLoadOptions;

/* scene_load with options; opt may be NULL. Errors in a style file name that file's line,
 * section and key. Free with scene_free. */
int scene_load_with(Scene **out, const char *path, const SceneLoadOptions *opt, char *err,
                    size_t errsz);

/* The colour the automatic cycle gives its i-th pick: [scene] palette[i mod n] when the scene
 * has a palette, else values_cycle(i). */
Color scene_cycle_color(const Scene *s, int i);

/* Load only the model of `path`: the system or [lagrangian], [params], [initial], the families
 * and t0 of [time] (default 0), with every check scene_load makes of them (parameter ranges, a
 * Lagrangian system's accelerations at each run's start), so `mechanim eom` fails exactly where
 * a render would, on files that hold no [time] t1 or panels. When [initial] leaves a state
 * variable out, the accelerations are checked at a generic trial state instead (nonzero,
 * distinct values). The other members of the Scene keep zero values. Free with scene_free. */
int scene_load_model(Scene **out, const char *path, const char *const *overrides, int n_overrides,
                     char *err, size_t errsz);

/* Whether the '{' at p in label text `text` opens an {expr} field rather than a markup group:
 * groups follow '_' or '^' (x_{max}) or are the arguments of a command (\sqrt{x},
 * \frac{a}{b}, \dot{x}). */
int scene_is_field(const char *text, const char *p);

/* Replace every {expr} or {expr:fmt} field of `tmpl` (fmt a printf conversion like .3g or .1f)
 * evaluated in `scope`. */
int scene_format(Scope *scope, const char *tmpl, const char *where, char *out, size_t outsz,
                 char *err, size_t errsz);

#endif
