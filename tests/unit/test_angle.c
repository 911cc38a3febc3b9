/* test_angle.c - unwrapping angle-like series (src/core/angle.c): a swing-plane azimuth folded
 * into (-90°, 90°] comes back as one straight line, a polar angle folded at ±180° (and one in
 * radians) as a monotone one; gaps, bad periods, jumps of exactly half a period, and no drift
 * over a long run. */
#include "check.h"
#include "core/angle.h"

#include <stdlib.h>

static const double pi = 3.14159265358979323846;

/* x folded into (-period/2, period/2], as atan(y/x)-like quantities come. */
static double fold(double x, double period)
{
    double w = fmod(x, period);
    if (w > 0.5 * period)
        w -= period;
    if (w <= -0.5 * period)
        w += period;
    return w;
}

static void test_swing_plane(void)
{
    /* a swing plane turning clockwise 0 -> -180° over 400 samples, folded at ±90° */
    enum { N = 401 };
    double v[N], truth[N];
    int jumps = 0;
    for (int i = 0; i < N; i++) {
        truth[i] = -180.0 * i / (N - 1);
        v[i] = fold(truth[i], 180);
        jumps += i > 0 && fabs(v[i] - v[i - 1]) > 90;
    }
    CHECK("swing plane: the folded series jumps at ±90° (not vacuous)", jumps == 1);
    angle_unwrap(v, N, 180);
    int monotone = 1;
    double err = 0;
    for (int i = 0; i < N; i++) {
        monotone &= i == 0 || v[i] < v[i - 1];
        err = fmax(err, fabs(v[i] - truth[i]));
    }
    CHECK("swing plane: unwrapped with period 180 it is monotone", monotone);
    /* the shift is a whole number of periods: exact but for the fold's own rounding */
    CHECK("swing plane: and equals the unfolded line 0 -> -180°", err < 1e-12);
    CHECK("swing plane: the first value keeps its branch", v[0] == 0.0);
}

static void test_polar_angle(void)
{
    /* three turns counter-clockwise, folded into (-180°, 180°], with a little wobble */
    enum { N = 1000 };
    double *v = malloc(N * sizeof *v), *r = malloc(N * sizeof *r);
    if (!v || !r) {
        CHECK("polar angle: allocation", 0);
        free(v), free(r);
        return;
    }
    for (int i = 0; i < N; i++) {
        double a = 1080.0 * i / (N - 1) + 3.0 * sin(0.05 * i);
        v[i] = fold(a, 360);
        r[i] = fold(a * pi / 180, 2 * pi);
    }
    angle_unwrap(v, N, 360);
    angle_unwrap(r, N, 2 * pi);
    int up = 1, small = 1;
    for (int i = 1; i < N; i++) {
        up &= v[i] > v[i - 1]; /* 1.08° a sample, the wobble at most 0.15° back */
        small &= fabs(v[i] - v[i - 1]) < 5 && fabs(r[i] - r[i - 1]) < 0.1;
    }
    CHECK("polar angle: degrees unwrap with 360: increasing, no step over 5°", up && small);
    CHECK_NEAR("polar angle: three turns end at 1080° + wobble", v[N - 1],
               1080.0 + 3.0 * sin(0.05 * (N - 1)), 1e-9);
    CHECK_NEAR("polar angle: radians unwrap with 2π", r[N - 1], v[N - 1] * pi / 180, 1e-9);
    free(v), free(r);
}

static void test_edges(void)
{
    double v[6] = {80, NAN, -85, INFINITY, -80, 89};
    angle_unwrap(v, 6, 180);
    CHECK("gaps: non-finite values are kept and skipped",
          isnan(v[1]) && isinf(v[3]) && v[0] == 80 && v[2] == 95 && v[4] == 100 && v[5] == 89);
    double w[3] = {10, 200, 10};
    angle_unwrap(w, 3, 0);
    angle_unwrap(w, 3, -360);
    angle_unwrap(w, 3, INFINITY);
    angle_unwrap(w, 3, NAN);
    CHECK("bad period: 0, negative, infinite or NaN leaves the series",
          w[0] == 10 && w[1] == 200 && w[2] == 10);
    double h[2] = {0, 180};
    angle_unwrap(h, 2, 360);
    CHECK("a jump of exactly half a period is kept (only larger ones are removed)", h[1] == 180);
    double q[3] = {0, 60, 120};
    angle_unwrap(q, 3, 180);
    CHECK("steps under half a period are kept", q[1] == 60 && q[2] == 120);
    angle_unwrap(NULL, 0, 360);
    CHECK("an empty series is fine", 1);
}

static void test_long_run(void)
{
    /* a million samples, 0.5° apart, folded at ±90°: whole periods, so no drift */
    enum { N = 1000000 };
    double *v = malloc(N * sizeof *v);
    if (!v) {
        CHECK("long run: allocation", 0);
        return;
    }
    for (int i = 0; i < N; i++)
        v[i] = fold(0.5 * i, 180);
    angle_unwrap(v, N, 180);
    CHECK_NEAR("long run: 1e6 samples end at 499999.5° exactly", v[N - 1], 0.5 * (N - 1), 0);
    free(v);
}

static void test_nearest(void)
{
    CHECK("nearest: 170° near -170° is -190°", angle_nearest(170, -170, 360) == -190);
    CHECK("nearest: 5° near 100° (period 180) is 185°", angle_nearest(5, 100, 180) == 185);
    CHECK("nearest: already near stays", angle_nearest(-30, -20, 360) == -30);
    CHECK("nearest: radians", fabs(angle_nearest(3.0, -3.0, 2 * pi) - (3.0 - 2 * pi)) < 1e-15);
    CHECK("nearest: non-finite ref or bad period returns v",
          angle_nearest(5, NAN, 180) == 5 && angle_nearest(5, 100, 0) == 5 &&
              isnan(angle_nearest(NAN, 100, 180)));
}

int main(void)
{
    test_swing_plane();
    test_polar_angle();
    test_edges();
    test_long_run();
    test_nearest();
    return check_exit();
}
