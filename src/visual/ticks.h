/* ticks.h - tick positions and labels for plot axes: "nice" steps (1, 2, 2.5, 5 x 10^k,
 * multiples of pi, or lecture-style degree steps), the densest set whose labels do not overlap,
 * matplotlib-style labels with a common number of decimals, true minus signs and a x10^k scale
 * label; and axis limits from the data. Plain data, no GL. */
#ifndef MECHANIM_TICKS_H
#define MECHANIM_TICKS_H

#define TICKS_MAX 32        /* capacity of TickSet.value / label */
#define TICKS_MAX_MINOR 128 /* capacity of TickSet.minor */
#define TICKS_LABEL_SIZE 48 /* bytes per label, NUL included */

/* Extent in px of a label (markup, see text/font.h) along the axis direction: its width for a
 * horizontal axis, its height for a vertical one. */
typedef float (*TickMeasureFn)(void *ctx, const char *label_markup);

/* What the ticks count in. */
typedef enum TickUnits {
    TICKS_DECIMAL, /* 1, 2, 2.5, 5 x 10^k */
    TICKS_PI,      /* multiples of pi/6, pi/4, pi/2, pi, 2 pi, 4 pi, ... (data in radians) */
    TICKS_DEG      /* multiples of 1, 2, 5, 10, 15, 30, 45, 90, 180, 360 degrees and of
                      360 x 2, 5, 10, 20, ... (data in degrees; never 20 or 25) */
} TickUnits;

/* Options; zero means default for every field. */
typedef struct TickOptions {
    float axis_px;         /* axis length in px, default 400 */
    float min_gap_px;      /* free space kept between neighbouring labels in px, default 8 */
    TickMeasureFn measure; /* label extent; NULL: 7 px per character */
    void *measure_ctx;     /* passed to measure, borrowed */
    TickUnits units;       /* default TICKS_DECIMAL. TICKS_PI: labelled "−π/2", "π", "3π/2";
                              falls back to decimal ticks when no pi step gives two ticks whose
                              labels fit. TICKS_DEG: labelled "30°", "−45°"; one such tick
                              when no step gives two that fit; decimal ticks with a degree
                              sign ("0.5°") for ranges under 2°. Both: decimal beyond 1e15 */
    int max_ticks;         /* at most this many major ticks, default 10, clamped to 2..32 */
    int bare_degrees;      /* TICKS_DEG: 1 = the labels without the degree sign ("30"), for
                              an axis whose own label gives the unit ("θ (°)"); default 0 */
} TickOptions;

/* A chosen set of ticks. Labels are UTF-8 markup for font_layout. */
typedef struct TickSet {
    int n;                                   /* major ticks, ascending, inside [lo, hi] */
    double value[TICKS_MAX];                 /* data values */
    char label[TICKS_MAX][TICKS_LABEL_SIZE]; /* labels of value / 10^k (see offset_label) */
    int n_minor;                             /* minor ticks, 0 when they would not fit */
    double minor[TICKS_MAX_MINOR];           /* data values, ascending, none on a major */
    double step;                             /* spacing of the major ticks, data units */
    char offset_label[TICKS_LABEL_SIZE];     /* "" or "×10^{k}" (U+2212 for a negative k):
                                                the labels show value / 10^k; draw this at
                                                the end of the axis like matplotlib's
                                                offset text */
} TickSet;

/* Choose ticks for the axis range [lo, hi]. opt may be NULL (all defaults).
 * Steps: 1, 2, 5 x 10^k, and 2.5 x 10^k where the labels stay whole numbers (25, 250, ...).
 * The smallest step wins whose tick count is <= max_ticks and whose labels, centred on their
 * ticks, keep min_gap_px between neighbours; if none with two ticks fits, one tick is returned.
 * All labels share the fewest decimals that the step needs ("0.0", "0.5", "1.0"); negative
 * values get U+2212; zero is always "0" (with the same decimals). When max(|lo|, |hi|) >= 1e4
 * or the step is below 1e-3, labels are divided by 10^k, k = floor(log10(max(|lo|, |hi|))),
 * and offset_label says so. Ticks lie in [lo - tol, hi + tol], tol = 1e-9 (hi - lo).
 * Minor ticks divide each major step in 5 (steps 1, 2.5, 5) or 4 (step 2); in degrees they
 * fall at 0.2, 0.5, 1, 5, 5, 10, 15, 30, 45, 90° for the steps 1, 2, 5, 10, 15, 30, 45, 90,
 * 180, 360° (a quarter or a fifth of a larger step); none in pi units or where they would be
 * closer than 4 px.
 * Returns 0; -EINVAL for a non-finite or empty range (lo >= hi) or bad options; -ERANGE when
 * the range is too narrow for its magnitude to label (span below ~1e-15 of |values|). */
int ticks_choose(double lo, double hi, const TickOptions *opt, TickSet *out);

/* Axis limits for data in [dmin, dmax]: the range widened by margin_frac of its span on each
 * side (0: default 0.05; negative: no margin). dmin > dmax is swapped. A zero span becomes
 * v +- 10 % of |v| (+-1 for v = 0); non-finite input gives [0, 1]. lo and hi must be non-NULL. */
void ticks_auto_limits(double dmin, double dmax, double margin_frac, double *lo, double *hi);

/* Axis limits for angle data in [dmin, dmax] whose ticks count in `units` (TICKS_DEG: the data
 * are degrees; TICKS_PI: radians): those of ticks_auto_limits (same arguments), except that an
 * end reaches out to a round angle (a multiple of the coarsest tick step of those units, of at
 * least a twelfth of the span) that lies between one and two margins beyond the data, so that
 * the axis ends on a tick just past the data rather than short of it: data 0..84 with a 5 %
 * margin give [-4.2, 90] (ticks up to 90), not [-4.2, 88.2] (ticks up to 75 or 80). A round
 * angle within the margin keeps the margin: its tick shows inside the axis (0..90 gives
 * [-4.5, 94.5], ticks 0 to 90, and no curve runs along the frame). */
void ticks_angle_limits(double dmin, double dmax, double margin_frac, TickUnits units, double *lo,
                        double *hi);

#endif
