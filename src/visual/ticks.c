/* ticks.c - axis tick choice: candidate steps from small to large (decimal, pi or degree
 * steps), labels formatted from exact integer multiples (no printf rounding of doubles, so no
 * "−0" and no 0.30000000000000004), the first candidate whose labels do not overlap wins; and
 * axis limits, with the ends of angle axes snapped onto round angles. */
#include "visual/ticks.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#define MINUS_UTF8 "\xe2\x88\x92"       /* U+2212 MINUS SIGN */
#define PI_UTF8 "\xcf\x80"              /* U+03C0 GREEK SMALL LETTER PI */
#define TIMES_UTF8 "\xc3\x97"           /* U+00D7 MULTIPLICATION SIGN */
#define DEGREE_UTF8 "\xc2\xb0"          /* U+00B0 DEGREE SIGN */
#define MIN_MINOR_PX 4.0                /* closest minor ticks drawn, px */
#define MAX_REL_NARROW 1e12             /* max(|lo|, |hi|) / span beyond which labels fail */
#define PI_VALUE 3.14159265358979323846 /* M_PI is not in strict C11 */
#define DEG_MIN_SPAN 2.0                /* degree ranges narrower than this get decimal steps */
#define MAX_WHOLE 1e15                  /* largest |value| with pi or degree ticks (exact) */

/* Options with the defaults filled in. */
typedef struct Opts {
    double axis_px, gap;
    TickMeasureFn measure;
    void *ctx;
    int max_ticks;
    const char *suffix; /* appended to every decimal label: "" or a degree sign */
    const char *degree; /* after a whole-degree label: the degree sign, or "" (bare) */
} Opts;

/* x * 10^e; exact (correctly rounded) for |e| <= 22 and integer x below 2^53. */
static double scale10(double x, int e)
{
    int a = e < 0 ? -e : e;
    double p = 1.0;
    if (a > 22)
        p = pow(10.0, a); /* powers past 1e22 are not exact doubles anyway */
    for (int i = 0; a <= 22 && i < a; i++)
        p *= 10.0;
    return e < 0 ? x / p : x * p;
}

/* floor(log10(x)) for x > 0, corrected against exact powers of ten. */
static int floor_log10(double x)
{
    int e = (int)floor(log10(x));
    if (scale10(1.0, e) > x)
        e--;
    else if (scale10(1.0, e + 1) <= x)
        e++;
    return e;
}

/* 10^e as an integer, 0 <= e <= 18. */
static long long pow10ll(int e)
{
    long long p = 1;
    while (e-- > 0)
        p *= 10;
    return p;
}

/* The default measure: 7 px per visible character (markup braces and ^ _ do not count). */
static float default_measure(void *ctx, const char *s)
{
    (void)ctx;
    int n = 0;
    for (; *s; s++)
        if (((unsigned char)*s & 0xC0) != 0x80 && !strchr("{}^_", *s))
            n++;
    return 7.0f * (float)n;
}

/* Format the integer n, read as having `implied` decimals, with `decimals` of them kept
 * (the dropped digits are zero by construction). Negative values get U+2212. */
static void format_fixed(long long n, int implied, int decimals, char *buf)
{
    if (decimals < 0 || decimals > 18)
        decimals = decimals < 0 ? 0 : 18; /* cannot happen below MAX_REL_NARROW */
    for (int i = decimals; i < implied; i++)
        n /= 10;
    const char *sign = n < 0 ? MINUS_UTF8 : "";
    long long a = n < 0 ? -n : n;
    if (decimals == 0) {
        snprintf(buf, TICKS_LABEL_SIZE, "%s%lld", sign, a);
        return;
    }
    long long p = pow10ll(decimals);
    snprintf(buf, TICKS_LABEL_SIZE, "%s%lld.%0*lld", sign, a / p, decimals, a % p);
}

/* Do the labels of t, centred on their ticks, keep the gap on an axis [lo, hi]? */
static int labels_fit(const TickSet *t, double lo, double hi, const Opts *o)
{
    double prev_pos = 0.0, prev_half = 0.0;
    for (int j = 0; j < t->n; j++) {
        double pos = (t->value[j] - lo) / (hi - lo) * o->axis_px;
        double half = 0.5 * (double)o->measure(o->ctx, t->label[j]);
        if (j > 0 && pos - prev_pos < prev_half + half + o->gap)
            return 0;
        prev_pos = pos;
        prev_half = half;
    }
    return 1;
}

/* Index range of multiples of `step` inside [lo - tol, hi + tol]; returns their count. */
static long long multiples(double lo, double hi, double step, double tol, long long *i0)
{
    double a = ceil((lo - tol) / step), b = floor((hi + tol) / step);
    /* the divisions may round across an integer: nudge back inside the tolerance */
    if (a * step < lo - tol)
        a += 1;
    if ((a - 1) * step >= lo - tol)
        a -= 1;
    if (b * step > hi + tol)
        b -= 1;
    if ((b + 1) * step <= hi + tol)
        b += 1;
    *i0 = (long long)a;
    return b >= a ? (long long)(b - a) + 1 : 0;
}

/* ---- decimal steps: mant / 10 x 10^k, mant in {10, 20, 25, 50} ---------------------------- */

/* Build the candidate step mant/10 x 10^k into t. Returns its tick count, or -1 when it is
 * not allowed (too many ticks, or 2.5 x 10^k with fractional labels). */
static int make_decimal(double lo, double hi, int mant, int k, const Opts *o, TickSet *t)
{
    double tol = 1e-9 * (hi - lo), step = scale10(mant, k - 1);
    long long i0, n = multiples(lo, hi, step, tol, &i0);
    if (n > o->max_ticks)
        return -1;
    double maxabs = fmax(fabs(lo), fabs(hi));
    int e = (maxabs >= 1e4 || step < 1e-3) ? floor_log10(maxabs) : 0;
    int kd = k - e; /* exponent of the step as displayed */
    if (mant == 25 && kd < 1)
        return -1;
    memset(t, 0, sizeof *t);
    t->n = (int)n;
    t->step = step;
    /* decimals of the displayed step: 0.5 -> 1, 0.02 -> 2, 2.5 -> 1 (never used), 50 -> 0 */
    int decimals = (mant == 25) - kd > 0 ? (mant == 25) - kd : 0;
    for (int j = 0; j < t->n; j++) {
        long long m = (i0 + j) * mant; /* the tick is m x 10^(k-1) */
        t->value[j] = scale10((double)m, k - 1);
        if (kd - 1 >= 0)
            format_fixed(m * pow10ll(kd - 1), 0, 0, t->label[j]);
        else
            format_fixed(m, 1 - kd, decimals, t->label[j]);
        if (strlen(t->label[j]) + strlen(o->suffix) < TICKS_LABEL_SIZE)
            strcat(t->label[j], o->suffix);
    }
    if (e != 0)
        snprintf(t->offset_label, sizeof t->offset_label, TIMES_UTF8 "10^{%s%d}",
                 e < 0 ? MINUS_UTF8 : "", e < 0 ? -e : e);
    return t->n;
}

/* The minor ticks j0 .. j0+n-1 of a step divided in ndiv (every ndiv-th one is a major tick,
 * left out), each at value(j, ctx); none when more than TICKS_MAX_MINOR would be needed. */
static void fill_minor(long long j0, long long n, int ndiv, double (*value)(long long, const void *),
                       const void *ctx, TickSet *t)
{
    int count = 0;
    for (long long j = j0; j < j0 + n; j++) {
        if (j % ndiv == 0)
            continue; /* a major tick */
        if (count == TICKS_MAX_MINOR) {
            t->n_minor = 0; /* too many to store: leave them all out */
            return;
        }
        t->minor[count++] = value(j, ctx);
    }
    t->n_minor = count;
}

/* A decimal minor tick: j x sub x 10^(k-1), ctx = {sub, k}. */
static double decimal_minor(long long j, const void *ctx)
{
    const int *sk = ctx;
    return scale10((double)(j * sk[0]), sk[1] - 1);
}

/* Minor ticks of a decimal step: 4 per major step of 2, else 5. */
static void add_minor(double lo, double hi, int mant, int k, const Opts *o, TickSet *t)
{
    int ndiv = mant == 20 ? 4 : 5, sub = mant / ndiv; /* minor step = sub x 10^(k-1) */
    double mstep = scale10(sub, k - 1);
    if (mstep / (hi - lo) * o->axis_px < MIN_MINOR_PX)
        return;
    long long j0, n = multiples(lo, hi, mstep, 1e-9 * (hi - lo), &j0);
    int sk[2] = {sub, k};
    fill_minor(j0, n, ndiv, decimal_minor, sk, t);
}

/* The densest decimal step that fits. Always succeeds (possibly with one or no tick). */
static void choose_decimal(double lo, double hi, const Opts *o, TickSet *out)
{
    static const int mants[4] = {10, 20, 25, 50};
    TickSet cand;
    int have_single = 0, single_mant = 0, single_k = 0;
    int k0 = floor_log10((hi - lo) / o->max_ticks) - 1;
    memset(out, 0, sizeof *out);
    for (int k = k0; k <= k0 + 6 && scale10(1.0, k - 1) <= hi - lo; k++) {
        for (int m = 0; m < 4; m++) {
            int n = make_decimal(lo, hi, mants[m], k, o, &cand);
            if (n < 1 || !labels_fit(&cand, lo, hi, o))
                continue;
            if (n >= 2) {
                *out = cand;
                add_minor(lo, hi, mants[m], k, o, out);
                return;
            }
            if (!have_single) {
                have_single = 1;
                single_mant = mants[m];
                single_k = k;
            }
        }
    }
    if (have_single)
        make_decimal(lo, hi, single_mant, single_k, o, out);
}

/* ---- pi units: steps p/q x pi ------------------------------------------------------------- */

static long long gcd_ll(long long a, long long b)
{
    a = a < 0 ? -a : a;
    while (b) {
        long long r = a % b;
        a = b;
        b = r;
    }
    return a;
}

/* The label of num/den x pi: "0", "π", "−π/2", "3π/2", "2π". */
static void pi_label(long long num, long long den, char *buf)
{
    long long g = gcd_ll(num, den);
    if (num == 0) {
        snprintf(buf, TICKS_LABEL_SIZE, "0");
        return;
    }
    num /= g;
    den /= g;
    char coef[21] = ""; /* sized so that the label always fits TICKS_LABEL_SIZE */
    if (num != 1 && num != -1)
        snprintf(coef, sizeof coef, "%lld", num < 0 ? -num : num);
    char frac[22] = "";
    if (den != 1)
        snprintf(frac, sizeof frac, "/%lld", den);
    snprintf(buf, TICKS_LABEL_SIZE, "%s%s" PI_UTF8 "%s", num < 0 ? MINUS_UTF8 : "", coef, frac);
}

/* Build the pi candidate p/q x pi into t; returns its tick count or -1 (too many). */
static int make_pi(double lo, double hi, long long p, long long q, const Opts *o, TickSet *t)
{
    double step = (double)p * PI_VALUE / (double)q;
    long long i0, n = multiples(lo, hi, step, 1e-9 * (hi - lo), &i0);
    if (n > o->max_ticks)
        return -1;
    memset(t, 0, sizeof *t);
    t->n = (int)n;
    t->step = step;
    for (int j = 0; j < t->n; j++) {
        t->value[j] = (double)((i0 + j) * p) * PI_VALUE / (double)q;
        pi_label((i0 + j) * p, q, t->label[j]);
    }
    return t->n;
}

/* The densest pi step with at least two ticks that fits; 0 when there is none. */
static int choose_pi(double lo, double hi, const Opts *o, TickSet *out)
{
    static const int fracs[3] = {6, 4, 2};
    TickSet cand;
    if (fmax(fabs(lo), fabs(hi)) > MAX_WHOLE)
        return 0; /* tick indices would overflow */
    for (int s = 0; s < 3 + 48; s++) {
        long long p = s < 3 ? 1 : 1LL << (s - 3), q = s < 3 ? fracs[s] : 1;
        if ((double)p * PI_VALUE / (double)q > hi - lo)
            return 0; /* fewer than two ticks from here on */
        int n = make_pi(lo, hi, p, q, o, &cand);
        if (n >= 2 && labels_fit(&cand, lo, hi, o)) {
            *out = cand;
            return 1;
        }
    }
    return 0;
}

/* ---- degrees: steps of 1, 2, 5, 10, 15, 30, 45, 90, 180, 360° and 360° x 2, 5, 10, ... ---- */

/* Degree step number s (0, 1, ...) and the number of minor intervals in one of its steps;
 * 0 past the last step that an int64 label can hold. */
static long long deg_step(int s, int *ndiv)
{
    static const int steps[10] = {1, 2, 5, 10, 15, 30, 45, 90, 180, 360};
    /* minor ticks at 0.2, 0.5, 1, 5, 5, 10, 15, 30, 45, 90 degrees */
    static const int divs[10] = {5, 4, 5, 2, 3, 3, 3, 3, 4, 4};
    if (s < 10) {
        *ndiv = divs[s];
        return steps[s];
    }
    /* whole turns: 360 x {2, 5, 10} x 10^j, minor at a quarter or a fifth */
    static const int mants[3] = {2, 5, 10};
    int j = (s - 10) / 3, m = mants[(s - 10) % 3];
    if (j > 12)
        return 0;
    *ndiv = m == 2 ? 4 : 5;
    return 360LL * m * pow10ll(j);
}

/* Build the degree candidate `step` into t; returns its tick count or -1 (too many). */
static int make_deg(double lo, double hi, long long step, const Opts *o, TickSet *t)
{
    long long i0, n = multiples(lo, hi, (double)step, 1e-9 * (hi - lo), &i0);
    if (n > o->max_ticks)
        return -1;
    memset(t, 0, sizeof *t);
    t->n = (int)n;
    t->step = (double)step;
    for (int j = 0; j < t->n; j++) {
        long long v = (i0 + j) * step;
        t->value[j] = (double)v;
        snprintf(t->label[j], TICKS_LABEL_SIZE, "%s%lld%s", v < 0 ? MINUS_UTF8 : "",
                 v < 0 ? -v : v, o->degree);
    }
    return t->n;
}

/* A degree minor tick: (j x step) / ndiv, exact for the whole-degree minor steps, correctly
 * rounded else; ctx = {step, ndiv}. */
static double degree_minor(long long j, const void *ctx)
{
    const long long *sn = ctx;
    return (double)(j * sn[0]) / (double)sn[1];
}

/* Minor ticks of a degree step: ndiv intervals per step, when they are 4 px apart or more. */
static void add_minor_deg(double lo, double hi, long long step, int ndiv, const Opts *o, TickSet *t)
{
    double mstep = (double)step / ndiv;
    if (mstep / (hi - lo) * o->axis_px < MIN_MINOR_PX)
        return;
    long long j0, n = multiples(lo, hi, mstep, 1e-9 * (hi - lo), &j0);
    long long sn[2] = {step, ndiv};
    fill_minor(j0, n, ndiv, degree_minor, sn, t);
}

/* The densest degree step with at least two ticks that fits, else one tick of the smallest
 * step that has a single one in range; 0 when the range is under DEG_MIN_SPAN (whole-degree
 * steps give at most two ticks there: decimal steps serve better) or too far out. */
static int choose_deg(double lo, double hi, const Opts *o, TickSet *out)
{
    TickSet cand;
    int ndiv;
    long long step, single = 0;
    if (hi - lo < DEG_MIN_SPAN || fmax(fabs(lo), fabs(hi)) > MAX_WHOLE)
        return 0; /* tick indices would not be exact integers beyond MAX_WHOLE */
    for (int s = 0; (step = deg_step(s, &ndiv)) > 0; s++) {
        int n = make_deg(lo, hi, step, o, &cand);
        if (n >= 2 && labels_fit(&cand, lo, hi, o)) {
            *out = cand;
            add_minor_deg(lo, hi, step, ndiv, o, out);
            return 1;
        }
        if (n == 1 && !single)
            single = step;
        if (single && (double)step > hi - lo)
            break; /* at most one tick from here on */
    }
    if (!single)
        return 0;
    make_deg(lo, hi, single, o, out);
    return 1;
}

/* ---- public ------------------------------------------------------------------------------- */

/* Fill in defaults and check the options. */
static int resolve_opts(const TickOptions *opt, Opts *o)
{
    TickOptions z;
    memset(&z, 0, sizeof z);
    if (!opt)
        opt = &z;
    if (!(opt->axis_px >= 0.0f) || !(opt->min_gap_px >= 0.0f) || opt->max_ticks < 0 ||
        !isfinite(opt->axis_px) || !isfinite(opt->min_gap_px) || opt->units < TICKS_DECIMAL ||
        opt->units > TICKS_DEG)
        return -EINVAL;
    o->axis_px = opt->axis_px > 0.0f ? opt->axis_px : 400.0;
    o->gap = opt->min_gap_px > 0.0f ? opt->min_gap_px : 8.0;
    o->degree = opt->bare_degrees ? "" : DEGREE_UTF8;
    o->measure = opt->measure ? opt->measure : default_measure;
    o->ctx = opt->measure ? opt->measure_ctx : NULL;
    o->suffix = "";
    o->max_ticks = opt->max_ticks == 0          ? 10
                   : opt->max_ticks < 2         ? 2
                   : opt->max_ticks > TICKS_MAX ? TICKS_MAX
                                                : opt->max_ticks;
    return 0;
}

int ticks_choose(double lo, double hi, const TickOptions *opt, TickSet *out)
{
    if (!out)
        return -EINVAL;
    memset(out, 0, sizeof *out);
    Opts o;
    if (!isfinite(lo) || !isfinite(hi) || !(lo < hi) || !isfinite(hi - lo) ||
        resolve_opts(opt, &o) < 0)
        return -EINVAL;
    if (fmax(fabs(lo), fabs(hi)) / (hi - lo) > MAX_REL_NARROW)
        return -ERANGE;
    TickUnits units = opt ? opt->units : TICKS_DECIMAL;
    if (units == TICKS_PI && choose_pi(lo, hi, &o, out))
        return 0;
    if (units == TICKS_DEG && choose_deg(lo, hi, &o, out))
        return 0;
    if (units == TICKS_DEG)
        o.suffix = o.degree;
    choose_decimal(lo, hi, &o, out);
    return 0;
}

void ticks_auto_limits(double dmin, double dmax, double margin_frac, double *lo, double *hi)
{
    if (!isfinite(dmin) || !isfinite(dmax) || !isfinite(margin_frac)) {
        *lo = 0.0;
        *hi = 1.0;
        return;
    }
    if (dmin > dmax) {
        double t = dmin;
        dmin = dmax;
        dmax = t;
    }
    if (dmin == dmax) {
        double d = dmin == 0.0 ? 1.0 : 0.1 * fabs(dmin);
        *lo = dmin - d;
        *hi = dmax + d;
        return;
    }
    double m = margin_frac == 0.0 ? 0.05 : margin_frac < 0.0 ? 0.0 : margin_frac;
    /* m*dmax - m*dmin rather than m*(dmax - dmin): the span itself may overflow */
    double pad = m * dmax - m * dmin;
    *lo = dmin - pad;
    *hi = dmax + pad;
    if (!isfinite(*lo) || !isfinite(*hi)) {
        *lo = dmin;
        *hi = dmax;
    }
}

/* ---- limits of angle axes ---------------------------------------------------------------- */

#define SNAP_REACH 2.0 /* an end may reach this many margins out for a round angle */
/* round angles: multiples of steps of at least span / 12, steps that could be major ticks */
#define SNAP_MIN_TICKS 12

/* Snap step number s of the units, ascending, as num / den x unit; 0 past the last one. */
static int snap_step(TickUnits units, int s, long long *num, long long *den)
{
    int ndiv;
    *den = 1;
    if (units == TICKS_DEG) {
        *num = deg_step(s, &ndiv);
        return *num > 0;
    }
    static const int fracs[3] = {6, 4, 2};
    if (s >= 3 + 48)
        return 0;
    *num = s < 3 ? 1 : 1LL << (s - 3);
    *den = s < 3 ? fracs[s] : 1;
    return 1;
}

/* The limit beyond data end v (dir -1: below, +1: above) for data spanning `span`, `pad` the
 * margin: the first multiple, outward of v, of the coarsest round step that lies within
 * SNAP_REACH x pad of v; v + dir x pad when that multiple is nearer than the margin (its tick
 * shows inside the axis anyway) or there is none. */
static double snap_end(double v, int dir, double span, double pad, TickUnits units)
{
    double unit = units == TICKS_DEG ? 1.0 : PI_VALUE, margin = v + dir * pad;
    long long num, den;
    int top = 0;
    while (snap_step(units, top + 1, &num, &den) && (double)num * unit / (double)den <= 4 * span)
        top++; /* the coarsest step worth trying: a few times the span */
    for (int s = top; s >= 0 && snap_step(units, s, &num, &den); s--) {
        double step = (double)num * unit / (double)den;
        if (step < span / SNAP_MIN_TICKS)
            break;
        double k = dir > 0 ? ceil(v / step) : floor(v / step);
        double at = k * (double)num * unit / (double)den; /* as the ticks compute it */
        if (dir * (at - v) <= SNAP_REACH * pad)
            return dir * (at - v) <= pad ? margin : at + 0.0; /* never -0 */
    }
    return margin;
}

void ticks_angle_limits(double dmin, double dmax, double margin_frac, TickUnits units, double *lo,
                        double *hi)
{
    ticks_auto_limits(dmin, dmax, margin_frac, lo, hi);
    if (units == TICKS_DECIMAL || !isfinite(dmin) || !isfinite(dmax) || dmin == dmax ||
        !isfinite(margin_frac))
        return;
    double a = fmin(dmin, dmax), b = fmax(dmin, dmax), span = b - a;
    if (!isfinite(span) || fmax(fabs(a), fabs(b)) > MAX_WHOLE)
        return;
    double m = margin_frac == 0.0 ? 0.05 : margin_frac < 0.0 ? 0.0 : margin_frac;
    *lo = snap_end(a, -1, span, m * span, units);
    *hi = snap_end(b, 1, span, m * span, units);
}
