/* test_ticks.c - axis tick choice of src/visual/ticks.c: the named ranges, pi units, degree
 * units (lecture steps, never 25°), short axes, overlap with wide labels, invariants (no "−0",
 * common decimals, ticks inside the range) over a deterministic sweep of ranges, and the axis
 * limits of angle axes. */
#include "check.h"
#include "visual/ticks.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

#define MINUS "\xe2\x88\x92"
#define PI "\xcf\x80"
#define DEG "\xc2\xb0"

static const double pi = 3.14159265358979323846;

/* Do the labels read exactly `want` (n strings)? Prints the set on failure. */
static int labels_are(const TickSet *t, const char *const *want, int n)
{
    int ok = t->n == n;
    for (int i = 0; ok && i < n; i++)
        ok = strcmp(t->label[i], want[i]) == 0;
    if (!ok) {
        printf("      got %d:", t->n);
        for (int i = 0; i < t->n; i++)
            printf(" \"%s\"", t->label[i]);
        printf(" offset \"%s\"\n", t->offset_label);
    }
    return ok;
}

static TickSet choose(double lo, double hi, float axis_px, TickUnits units)
{
    TickOptions o = {.axis_px = axis_px, .units = units};
    TickSet t;
    if (ticks_choose(lo, hi, &o, &t) != 0)
        printf("      ticks_choose(%g, %g) failed\n", lo, hi);
    return t;
}

static void test_named_ranges(void)
{
    TickSet t = choose(0, 1, 400, TICKS_DECIMAL);
    const char *a[] = {"0.0", "0.2", "0.4", "0.6", "0.8", "1.0"};
    CHECK("[0,1]: 0.0 0.2 ... 1.0", labels_are(&t, a, 6) && t.value[5] == 1.0 && t.step == 0.2);
    CHECK("[0,1]: no offset label", t.offset_label[0] == '\0');

    t = choose(-1, 1, 400, TICKS_DECIMAL);
    const char *b[] = {MINUS "1.0", MINUS "0.5", "0.0", "0.5", "1.0"};
    CHECK("[-1,1]: true minus, zero unsigned", labels_are(&t, b, 5));

    t = choose(0, 7.3, 400, TICKS_DECIMAL);
    const char *c[] = {"0", "1", "2", "3", "4", "5", "6", "7"};
    CHECK("[0,7.3]: integers up to 7", labels_are(&t, c, 8) && t.value[7] == 7.0);

    t = choose(0.0001, 0.0005, 400, TICKS_DECIMAL);
    CHECK("[1e-4,5e-4]: scaled by 10^-4", strcmp(t.offset_label, "\xc3\x97"
                                                                 "10^{" MINUS "4}") == 0);
    CHECK("[1e-4,5e-4]: plain labels 1 .. 5",
          t.n >= 5 && strcmp(t.label[0], "1.0") == 0 && strcmp(t.label[t.n - 1], "5.0") == 0);

    t = choose(-3e-12, 2e-12, 400, TICKS_DECIMAL);
    const char *d[] = {MINUS "3", MINUS "2", MINUS "1", "0", "1", "2"};
    CHECK("[-3e-12,2e-12]: labels", labels_are(&t, d, 6));
    CHECK("[-3e-12,2e-12]: offset x10^{-12}", strcmp(t.offset_label, "\xc3\x97"
                                                                     "10^{" MINUS "12}") == 0);

    t = choose(1e5, 3e5, 400, TICKS_DECIMAL);
    const char *e[] = {"1.0", "1.5", "2.0", "2.5", "3.0"};
    CHECK("[1e5,3e5]: labels", labels_are(&t, e, 5));
    CHECK("[1e5,3e5]: offset x10^{5}", strcmp(t.offset_label, "\xc3\x97"
                                                              "10^{5}") == 0);
    CHECK("[1e5,3e5]: values in data units", t.value[0] == 1e5 && t.value[4] == 3e5);
}

static void test_pi(void)
{
    TickSet t = choose(-pi, pi, 400, TICKS_PI);
    const char *a[] = {MINUS PI, MINUS "3" PI "/4", MINUS PI "/2", MINUS PI "/4",
                       "0",      PI "/4",           PI "/2",       "3" PI "/4",
                       PI};
    CHECK("[-pi,pi]: quarter-pi ticks", labels_are(&t, a, 9));
    CHECK("[-pi,pi]: values are multiples of pi/4",
          t.n == 9 && t.value[0] == -pi && t.value[8] == pi && t.value[4] == 0.0);
    t = choose(0, 4 * pi, 400, TICKS_PI);
    CHECK("[0,4pi]: 3π/2 and 2π", t.n >= 5 && strcmp(t.label[2], PI) == 0 &&
                                      strcmp(t.label[3], "3" PI "/2") == 0 &&
                                      strcmp(t.label[4], "2" PI) == 0);
    t = choose(-pi, pi, 60, TICKS_PI);
    const char *b[] = {MINUS PI, "0", PI};
    CHECK("[-pi,pi] on 60 px: -π 0 π", labels_are(&t, b, 3));
    t = choose(0, 0.1, 400, TICKS_PI);
    CHECK("pi units on a tiny range fall back to decimals",
          t.n >= 2 && strcmp(t.label[0], "0.00") == 0);
}

static void test_short_axis(void)
{
    TickSet wide = choose(0, 1000, 400, TICKS_DECIMAL), shrt = choose(0, 1000, 60, TICKS_DECIMAL);
    CHECK("short axis: fewer ticks", shrt.n >= 2 && shrt.n < wide.n && shrt.n <= 3);
    TickSet tiny = choose(0, 1, 5, TICKS_DECIMAL);
    CHECK("5 px axis: one tick", tiny.n == 1);
    TickOptions o = {.max_ticks = 5};
    TickSet t;
    const char *q[] = {"0", "25", "50", "75", "100"};
    CHECK("max_ticks 5 on [0,100]: step 25",
          ticks_choose(0, 100, &o, &t) == 0 && labels_are(&t, q, 5));
}

/* A measure with very wide labels: 30 px per byte. */
static float wide_measure(void *ctx, const char *s)
{
    *(int *)ctx += 1;
    return 30.0f * (float)strlen(s);
}

/* Labels centred on ticks keep the gap, measured independently of the library. */
static int no_overlap(const TickSet *t, double lo, double hi, float axis_px, float gap)
{
    for (int i = 1; i < t->n; i++) {
        double x0 = (t->value[i - 1] - lo) / (hi - lo) * axis_px;
        double x1 = (t->value[i] - lo) / (hi - lo) * axis_px;
        double need = 15.0 * (double)(strlen(t->label[i - 1]) + strlen(t->label[i])) + gap;
        if (x1 - x0 < need)
            return 0;
    }
    return 1;
}

static void test_overlap(void)
{
    int calls = 0, ok = 1, dense = 0;
    for (int i = 0; i < 40; i++) {
        double lo = -3.0 * i, hi = 1.0 + 7.7 * i * i;
        TickOptions o = {.axis_px = 200.0f + 20.0f * (float)i,
                         .min_gap_px = 5.0f,
                         .measure = wide_measure,
                         .measure_ctx = &calls};
        TickSet t;
        ok &= ticks_choose(lo, hi, &o, &t) == 0 && no_overlap(&t, lo, hi, o.axis_px, 5.0f);
        dense += t.n >= 2;
    }
    CHECK("wide labels: never overlap", ok);
    CHECK("wide labels: still two or more ticks mostly", dense >= 30);
    CHECK("wide labels: measure callback used", calls > 40);
}

/* Decimals after the '.', or 0. */
static int decimals_of(const char *s)
{
    const char *dot = strchr(s, '.');
    return dot ? (int)strlen(dot + 1) : 0;
}

/* Invariants of one set for [lo, hi]. Returns a bit per broken rule, 0 when all hold. */
static int broken_rules(const TickSet *t, double lo, double hi)
{
    double tol = 1e-9 * (hi - lo);
    int bad = 0;
    for (int i = 0; i < t->n; i++) {
        if (strncmp(t->label[i], MINUS "0", 4) == 0 && t->label[i][4] == '\0')
            bad |= 1; /* "−0" */
        if (strncmp(t->label[i], MINUS "0.", 5) == 0 &&
            strspn(t->label[i] + 5, "0") == strlen(t->label[i] + 5))
            bad |= 1; /* "−0.00" */
        if (decimals_of(t->label[i]) != decimals_of(t->label[0]))
            bad |= 2;
        if (t->value[i] < lo - tol || t->value[i] > hi + tol)
            bad |= 4;
        if (i > 0 && (t->value[i] <= t->value[i - 1] || strcmp(t->label[i], t->label[i - 1]) == 0))
            bad |= 8;
        if (strchr(t->label[i], '-') || strchr(t->label[i], 'e'))
            bad |= 16; /* hyphen-minus or exponent notation */
    }
    for (int i = 0; i < t->n_minor; i++)
        if (t->minor[i] < lo - tol || t->minor[i] > hi + tol ||
            (i > 0 && t->minor[i] <= t->minor[i - 1]))
            bad |= 32;
    if (t->n > 10 || t->n < 1)
        bad |= 64;
    return bad;
}

static void test_sweep(void)
{
    /* a fixed linear congruential sequence: deterministic, many magnitudes and signs */
    unsigned long long s = 12345;
    int bad = 0, sets = 0;
    for (int i = 0; i < 3000; i++) {
        s = s * 6364136223846793005ull + 1442695040888963407ull;
        double u = (double)(s >> 11) / 9007199254740992.0;
        s = s * 6364136223846793005ull + 1442695040888963407ull;
        double v = (double)(s >> 11) / 9007199254740992.0;
        double mag = pow(10.0, (int)(u * 30) - 15);
        double lo = (v - 0.6) * mag * 3, hi = lo + mag * (0.1 + u * 5);
        TickSet t;
        TickOptions o = {.axis_px = 100.0f + (float)(i % 7) * 90.0f};
        if (ticks_choose(lo, hi, &o, &t) != 0) {
            bad |= 128;
            continue;
        }
        int b = broken_rules(&t, lo, hi);
        if (b && !(bad & b))
            printf("      rule %d broken for [%.17g, %.17g]\n", b, lo, hi);
        bad |= b;
        sets++;
    }
    CHECK("sweep: all 3000 ranges give ticks", !(bad & 128) && sets == 3000);
    CHECK("sweep: never a minus zero", !(bad & 1));
    CHECK("sweep: same decimals in every label of a set", !(bad & 2));
    CHECK("sweep: ticks inside [lo, hi] within 1e-9 of the span", !(bad & 4));
    CHECK("sweep: ascending distinct ticks", !(bad & 8));
    CHECK("sweep: true minus and no exponent notation", !(bad & 16));
    CHECK("sweep: minor ticks inside and ascending", !(bad & 32));
    CHECK("sweep: 1 to 10 ticks", !(bad & 64));
}

static void test_minor(void)
{
    TickSet t = choose(0, 1, 400, TICKS_DECIMAL); /* step 0.2: 4 minor ticks per step */
    int ok = t.n_minor == 15;
    for (int i = 0; ok && i < t.n_minor; i++)
        for (int j = 0; ok && j < t.n; j++)
            ok = t.minor[i] != t.value[j];
    CHECK("minor: 15 for [0,1], none on a major", ok);
    CHECK("minor: first at 0.05", t.n_minor > 0 && t.minor[0] == 0.05);
    t = choose(-pi, pi, 400, TICKS_PI);
    CHECK("minor: none in pi units", t.n_minor == 0);
}

static void test_deg(void)
{
    TickSet t = choose(0, 90, 400, TICKS_DEG);
    const char *a[] = {"0" DEG,  "10" DEG, "20" DEG, "30" DEG, "40" DEG,
                       "50" DEG, "60" DEG, "70" DEG, "80" DEG, "90" DEG};
    CHECK("deg [0,90] on 400 px: 10° steps", labels_are(&t, a, 10) && t.step == 10.0);
    t = choose(0, 90, 200, TICKS_DEG);
    const char *b[] = {"0" DEG, "15" DEG, "30" DEG, "45" DEG, "60" DEG, "75" DEG, "90" DEG};
    CHECK("deg [0,90] on 200 px: 15° steps", labels_are(&t, b, 7) && t.value[6] == 90.0);
    t = choose(0, 90, 120, TICKS_DEG);
    const char *c[] = {"0" DEG, "30" DEG, "60" DEG, "90" DEG};
    CHECK("deg [0,90] on 120 px: 30° steps", labels_are(&t, c, 4));
    t = choose(-90, 90, 200, TICKS_DEG);
    const char *d[] = {MINUS "90" DEG, MINUS "45" DEG, "0" DEG, "45" DEG, "90" DEG};
    CHECK("deg [-90,90] on 200 px: 45° steps, true minus", labels_are(&t, d, 5));
    /* bare: the axis label gives the unit ("θ (°)"), so the ticks are the same steps without
     * the sign, also the decimal ones of a narrow range */
    TickOptions bare = {.axis_px = 200, .units = TICKS_DEG, .bare_degrees = 1};
    TickSet tb;
    int signless = ticks_choose(-90, 90, &bare, &tb) == 0 && tb.n >= 3;
    for (int i = 0; signless && i < tb.n; i++)
        signless = !strstr(tb.label[i], DEG);
    /* shorter labels fit a denser step of the degree sequence */
    CHECK("deg bare [-90,90] on 200 px: degree steps without the sign",
          signless && (tb.step == 30 || tb.step == 45) && !strcmp(tb.label[0], MINUS "90"));
    CHECK("deg bare [0,1]: decimal steps without the sign",
          ticks_choose(0, 1, &bare, &tb) == 0 && tb.n >= 2 && !strstr(tb.label[1], DEG));
    t = choose(-200, 10, 400, TICKS_DEG);
    CHECK("deg [-200,10]: 30° steps from -180° (decimal would take 25)",
          t.step == 30.0 && t.n == 7 && t.value[0] == -180.0 &&
              strcmp(t.label[0], MINUS "180" DEG) == 0);
    t = choose(0, 1440, 300, TICKS_DEG);
    CHECK("deg [0,1440] on 300 px: whole turns",
          t.step == 360.0 && t.n == 5 && strcmp(t.label[4], "1440" DEG) == 0);
    t = choose(0, 0.5, 400, TICKS_DEG);
    CHECK("deg [0,0.5]: decimal fallback with degree signs",
          t.n >= 2 && strcmp(t.label[0], "0.0" DEG) == 0 && strcmp(t.label[1], "0.1" DEG) == 0);
    TickOptions bad = {.units = (TickUnits)7};
    CHECK("deg: unknown units are -EINVAL", ticks_choose(0, 1, &bad, &t) == -EINVAL);
}

/* Is s the label of v degrees: [U+2212] digits, then a degree sign? */
static int is_deg_label(const char *s, double v)
{
    int neg = strncmp(s, MINUS, 3) == 0;
    char *end;
    double a = strtod(s + (neg ? 3 : 0), &end);
    return strcmp(end, DEG) == 0 && (neg ? -a : a) == v && !(neg && a == 0);
}

/* The degree steps: 1, 2, 5, 10, 15, 30, 45, 90, 180, 360, 360 x {2, 5, 10, ...}. */
static int lecture_step(double step)
{
    static const double ok[] = {1, 2, 5, 10, 15, 30, 45, 90, 180, 360};
    for (size_t i = 0; i < sizeof ok / sizeof ok[0]; i++)
        if (step == ok[i])
            return 1;
    for (double m = 720; m < 1e16; m *= 10)
        if (step == m || step == 2.5 * m || step == 5 * m)
            return 1;
    return 0;
}

static void test_deg_sweep(void)
{
    unsigned long long s = 987654321;
    int bad_step = 0, bad_label = 0, bad_rule = 0, quarter = 0, singles = 0;
    for (int i = 0; i < 2000; i++) {
        s = s * 6364136223846793005ull + 1442695040888963407ull;
        double u = (double)(s >> 11) / 9007199254740992.0;
        s = s * 6364136223846793005ull + 1442695040888963407ull;
        double v = (double)(s >> 11) / 9007199254740992.0;
        double span = 3.0 * pow(10.0, u * 3.5); /* 3 .. ~9500 degrees */
        double lo = (v - 0.5) * 2 * span, hi = lo + span;
        TickSet t = choose(lo, hi, 80.0f + (float)(i % 9) * 60.0f, TICKS_DEG);
        singles += t.n == 1; /* too short an axis for two: one tick, of a lecture step too */
        bad_step += t.n < 1 || !lecture_step(t.step);
        quarter += t.step == 25.0 || t.step == 20.0 || t.step == 50.0;
        for (int j = 0; j < t.n; j++)
            bad_label += !is_deg_label(t.label[j], t.value[j]);
        bad_rule |= broken_rules(&t, lo, hi) & ~2; /* decimals: not used in degrees */
    }
    CHECK("deg sweep: every step is a lecture step", bad_step == 0);
    CHECK("deg sweep: never 20°, 25° or 50°", quarter == 0);
    CHECK("deg sweep: labels are the values with a degree sign", bad_label == 0);
    CHECK("deg sweep: ticks inside, ascending, minors inside", bad_rule == 0);
    CHECK("deg sweep: not vacuous (some single ticks, most sets two or more)",
          singles > 0 && singles < 200);
}

/* The minor ticks of t: all off the majors, first at `first`, `step` apart. */
static int minors_are(const TickSet *t, double first, double step)
{
    int ok = t->n_minor > 0 && t->minor[0] == first;
    for (int i = 0; ok && i < t->n_minor; i++)
        for (int j = 0; ok && j < t->n; j++)
            ok = t->minor[i] != t->value[j];
    for (int i = 1; ok && i < t->n_minor; i++) {
        double gap = t->minor[i] - t->minor[i - 1];
        ok = fabs(gap - step) < 1e-9 || fabs(gap - 2 * step) < 1e-9; /* skipping a major */
    }
    if (!ok)
        printf("      %d minors, first %g\n", t->n_minor, t->n_minor ? t->minor[0] : 0.0);
    return ok;
}

static void test_deg_minor(void)
{
    TickSet t = choose(0, 90, 200, TICKS_DEG);
    CHECK("deg minor: 15° step, minors every 5°",
          t.step == 15 && minors_are(&t, 5, 5) && t.n_minor == 12);
    t = choose(0, 90, 120, TICKS_DEG);
    CHECK("deg minor: 30° step, minors every 10°", t.step == 30 && minors_are(&t, 10, 10));
    t = choose(-90, 90, 200, TICKS_DEG);
    CHECK("deg minor: 45° step, minors every 15°", t.step == 45 && minors_are(&t, -75, 15));
    t = choose(0, 360, 200, TICKS_DEG);
    CHECK("deg minor: 90° step, minors every 30°", t.step == 90 && minors_are(&t, 30, 30));
    t = choose(0, 90, 400, TICKS_DEG);
    CHECK("deg minor: 10° step, minors every 5°", t.step == 10 && minors_are(&t, 5, 5));
}

static void test_angle_limits(void)
{
    double lo, hi;
    ticks_angle_limits(0, 84, 0.05, TICKS_DEG, &lo, &hi);
    CHECK("angle limits: 0..84° reaches out to 90°", lo == -4.2 && hi == 90.0);
    TickSet t;
    TickOptions o = {.axis_px = 200, .units = TICKS_DEG};
    CHECK("angle limits: 0..84° then has ticks 0° to 90°", ticks_choose(lo, hi, &o, &t) == 0 &&
                                                               t.n >= 2 && t.value[0] == 0 &&
                                                               t.value[t.n - 1] == 90);
    ticks_angle_limits(0, 90, 0.05, TICKS_DEG, &lo, &hi);
    CHECK("angle limits: 0..90° keeps the 5 % margin", lo == -4.5 && hi == 94.5);
    CHECK("angle limits: 0..90° has ticks 0° to 90°, none past the data",
          ticks_choose(lo, hi, &o, &t) == 0 && t.value[0] == 0 && t.value[t.n - 1] == 90);
    ticks_angle_limits(0, 88, 0.05, TICKS_DEG, &lo, &hi);
    CHECK("angle limits: 0..88° keeps the margin (90° is inside it)",
          fabs(hi - 92.4) < 1e-12 && ticks_choose(lo, hi, &o, &t) == 0 && t.value[t.n - 1] == 90);
    ticks_angle_limits(-170, 0, 0.05, TICKS_DEG, &lo, &hi);
    CHECK("angle limits: -170..0° reaches down to -180°", lo == -180.0 && hi == 8.5);
    ticks_angle_limits(0, 70, 0.05, TICKS_DEG, &lo, &hi);
    CHECK("angle limits: 0..70° reaches 75° (a 15° multiple), not 90°", hi == 75.0);
    ticks_angle_limits(0, 60, 0.05, TICKS_DEG, &lo, &hi);
    CHECK("angle limits: 0..60° never reaches 90° or 120°", hi == 63.0);
    ticks_angle_limits(-2.9, 0, 0.05, TICKS_PI, &lo, &hi);
    CHECK("angle limits: -2.9..0 rad reaches -π", lo == -pi && fabs(hi - 0.145) < 1e-15);
    double alo, ahi;
    ticks_angle_limits(0, 84, 0.05, TICKS_DECIMAL, &lo, &hi);
    ticks_auto_limits(0, 84, 0.05, &alo, &ahi);
    CHECK("angle limits: decimal units are ticks_auto_limits", lo == alo && hi == ahi);
    ticks_angle_limits(5, 5, 0, TICKS_DEG, &lo, &hi);
    CHECK("angle limits: zero span as ticks_auto_limits", lo == 4.5 && hi == 5.5);
    ticks_angle_limits(NAN, 5, 0, TICKS_DEG, &lo, &hi);
    CHECK("angle limits: NaN gives [0, 1]", lo == 0 && hi == 1);
    ticks_angle_limits(84, 0, 0.05, TICKS_DEG, &lo, &hi);
    CHECK("angle limits: swapped input", lo == -4.2 && hi == 90.0);
}

static void test_degenerate(void)
{
    TickSet t;
    const double nan = NAN;
    CHECK("degenerate: lo == hi", ticks_choose(1, 1, NULL, &t) == -EINVAL && t.n == 0);
    CHECK("degenerate: lo > hi", ticks_choose(2, 1, NULL, &t) == -EINVAL);
    CHECK("degenerate: NaN",
          ticks_choose(nan, 1, NULL, &t) == -EINVAL && ticks_choose(0, nan, NULL, &t) == -EINVAL);
    CHECK("degenerate: infinity", ticks_choose(0, INFINITY, NULL, &t) == -EINVAL);
    TickOptions o = {.axis_px = -5};
    CHECK("degenerate: negative axis length", ticks_choose(0, 1, &o, &t) == -EINVAL);
    CHECK("degenerate: too narrow for its magnitude",
          ticks_choose(1e10, 1e10 + 1e-5, NULL, &t) == -ERANGE);
    CHECK("NULL options: defaults", ticks_choose(0, 1, NULL, &t) == 0 && t.n == 6);
}

static void test_auto_limits(void)
{
    double lo, hi;
    ticks_auto_limits(0, 10, 0, &lo, &hi);
    CHECK("auto limits: 5 % margin", lo == -0.5 && hi == 10.5);
    ticks_auto_limits(10, 0, 0.1, &lo, &hi);
    CHECK("auto limits: swapped input, 10 % margin", lo == -1.0 && hi == 11.0);
    ticks_auto_limits(0, 10, -1, &lo, &hi);
    CHECK("auto limits: negative margin is none", lo == 0.0 && hi == 10.0);
    ticks_auto_limits(5, 5, 0, &lo, &hi);
    CHECK("auto limits: zero span around 5", lo == 4.5 && hi == 5.5);
    ticks_auto_limits(0, 0, 0, &lo, &hi);
    CHECK("auto limits: zero span around 0", lo == -1.0 && hi == 1.0);
    ticks_auto_limits(NAN, 1, 0, &lo, &hi);
    CHECK("auto limits: NaN gives [0,1]", lo == 0.0 && hi == 1.0);
    ticks_auto_limits(-1.7e308, 1.7e308, 0, &lo, &hi);
    CHECK("auto limits: huge span stays finite", lo == -1.7e308 && hi == 1.7e308);
}

int main(void)
{
    test_named_ranges();
    test_pi();
    test_deg();
    test_deg_sweep();
    test_deg_minor();
    test_short_axis();
    test_overlap();
    test_sweep();
    test_minor();
    test_degenerate();
    test_auto_limits();
    test_angle_limits();
    return check_exit();
}
