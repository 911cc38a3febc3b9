/* test_sweeps.c - parameter sweeps (pipeline/sweeps.c): the measures on samples of known
 * signals, and the resonance curves of scenes/resonance.scene against the closed forms of
 * catalog S-59: the peak of A(p) = f0 / sqrt((w0^2 - p^2)^2 + c^2 p^2) at
 * p_r = sqrt(w0^2 - c^2/2), of height A_max = f0 / (c sqrt(w0^2 - c^2/4)). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "check.h"
#include "pipeline/runs.h"
#include "pipeline/sweeps.h"
#include "scene/scene.h"

#ifndef MECHANIM_ROOT
#define MECHANIM_ROOT "."
#endif

static const double PI = 3.14159265358979323846;

static void test_measures(void)
{
    /* 2.5 + 1.5 sin(2 pi t / T + 0.3), 40 samples a period over 5.13 periods */
    enum { N = 206 };
    double v[N], t[N];
    for (int i = 0; i < N; i++)
        v[i] = 2.5 + 1.5 * sin(2 * PI * i / 40.0 + 0.3), t[i] = i / 40.0;
    /* the largest sample misses the crest by up to 1 - cos(pi/40) = 3e-3 of the amplitude;
     * the parabola through it and its neighbours by about (pi/20)^4/24 ~ 3e-5 of it */
    CHECK_NEAR("measure: amplitude of a sampled sinusoid", sweeps_measure(MEASURE_AMPLITUDE, t, v, N), 1.5, 1e-4);
    CHECK_NEAR("measure: its maximum", sweeps_measure(MEASURE_MAX, t, v, N), 4.0, 1e-4);
    CHECK_NEAR("measure: its minimum", sweeps_measure(MEASURE_MIN, t, v, N), 1.0, 1e-4);
    /* the mean over 5.13 periods is 2.5 plus the partial period's part, at most 1.5/(5 pi) */
    CHECK("measure: its mean", fabs(sweeps_measure(MEASURE_MEAN, t, v, N) - 2.5) < 0.1);
    CHECK_NEAR("measure: the final value", sweeps_measure(MEASURE_FINAL, t, v, N), v[N - 1], 0);
    /* the period of 1: the mean over 5.13 periods is off 2.5 by up to 0.1, which moves each
     * upward crossing by the same time in a steady sinusoid: the spacing stays 1 */
    CHECK_NEAR("measure: its period", sweeps_measure(MEASURE_PERIOD, t, v, N), 1.0, 1e-6);
    double up[3] = {1, 2, 3}, tu[3] = {0, 1, 2};
    CHECK_NEAR("measure: a maximum at the end is the last sample", sweeps_measure(MEASURE_MAX, tu, up, 3), 3, 0);
    CHECK("measure: nothing to measure is NaN", isnan(sweeps_measure(MEASURE_MAX, tu, up, 0)));
    CHECK("measure: no period of a ramp", isnan(sweeps_measure(MEASURE_PERIOD, tu, up, 3)));
}

/* Load shipped scene `name` and run it (its sweeps with it); 0 when it failed, said as check
 * `what`. */
static int open_scene(const char *name, const char *what, Scene **s, SceneRuns *runs)
{
    char path[512], err[512] = "";
    snprintf(path, sizeof path, MECHANIM_ROOT "/scenes/%s.scene", name);
    *s = NULL;
    int rc = scene_load(s, path, NULL, 0, err, sizeof err);
    if (!rc)
        rc = runs_simulate(*s, NULL, 0, runs, err, sizeof err);
    if (!CHECK(what, rc == 0)) {
        printf("      %s\n", err);
        scene_free(s);
        return 0;
    }
    return 1;
}

static void test_resonance(void)
{
    Scene *s;
    SceneRuns runs;
    if (!open_scene("resonance", "resonance: loads and runs", &s, &runs))
        return;
    const SceneSweep *sw = &s->sweeps[0];
    CHECK("resonance: three curves of 200 points", s->n_sweeps == 1 && sw->n_curves == 3 &&
                                                       sw->count == 200);
    const double w0 = 1, f0 = 0.2, cs[3] = {0.15, 0.3, 0.6};
    for (int j = 0; j < 3; j++) {
        const double *a = runs.sweep[0] + j * sw->count, *x = sw->x + j * sw->count;
        int k = 0;
        for (int i = 1; i < sw->count; i++)
            if (a[i] > a[k])
                k = i;
        /* the peak between points: the parabola through the largest and its neighbours */
        double d = a[k - 1] - 2 * a[k] + a[k + 1], u = 0.5 * (a[k - 1] - a[k + 1]) / d;
        double h = x[1] - x[0], pr = x[k] + u * h, amax = a[k] - 0.25 * (a[k - 1] - a[k + 1]) * u;
        double c = cs[j], want_pr = sqrt(w0 * w0 - c * c / 2);
        double want_a = f0 / (c * sqrt(w0 * w0 - c * c / 4));
        char name[128];
        /* the transient left at t = 130 s is e^{-c 130/2} of it: 5.8e-5 at c = 0.15, and the
         * parabola's error at the sharpest peak (width ~c = 0.15, spacing 0.01) ~ 1e-4 */
        snprintf(name, sizeof name, "resonance: c = %g: A_max = f0/(c sqrt(w0^2 - c^2/4))", c);
        CHECK(name, fabs(amax / want_a - 1) < 1e-3);
        /* A is flat at its peak, so the parabola's vertex finds p_r to a fraction of h */
        snprintf(name, sizeof name, "resonance: c = %g: the peak at p_r = sqrt(w0^2 - c^2/2)", c);
        CHECK(name, fabs(pr - want_pr) < 0.2 * h);
        /* every point on the closed form */
        double worst = 0;
        for (int i = 0; i < sw->count; i++) {
            double p = x[i], want = f0 / sqrt((w0 * w0 - p * p) * (w0 * w0 - p * p) + c * c * p * p);
            worst = fmax(worst, fabs(a[i] / want - 1));
        }
        snprintf(name, sizeof name, "resonance: c = %g: every point within 1e-3 of A(p)", c);
        CHECK(name, worst < 1e-3);
    }
    runs_free(&runs);
    scene_free(&s);
}

/* The pendulum's period against its amplitude (scenes/pendulum_period.scene, catalog S-40):
 * each run's measured period against the exact T = 4 sqrt(l/g) K(sin(theta0/2)), computed
 * here by the arithmetic-geometric mean independently of the expression language's ellipk.
 * The crossings are placed by linear interpolation between samples 0.02 s apart, where theta
 * is straightest: the worst relative error over 2-175 degrees measured 1e-7; held to 1e-5. */
static double agm_period(double theta0, double g, double l)
{
    double a = 1, b = cos(theta0 / 2); /* sqrt(1 - k^2) with k = sin(theta0/2) */
    for (int i = 0; i < 30; i++) {
        double an = 0.5 * (a + b);
        b = sqrt(a * b), a = an;
    }
    return 4 * sqrt(l / g) * PI / (2 * a);
}

static void test_period(void)
{
    Scene *s;
    SceneRuns runs;
    if (!open_scene("pendulum_period", "period: loads and runs", &s, &runs))
        return;
    const SceneSweep *sw = &s->sweeps[0];
    double worst = 0, deg = PI / 180;
    for (int k = 0; k < sw->count; k++) {
        double th0 = sw->x[k] * deg, T = runs.sweep[0][k];
        worst = fmax(worst, fabs(T - agm_period(th0, 9.8, 1)) / agm_period(th0, 9.8, 1));
    }
    printf("      %d amplitudes, worst relative error %.2e\n", sw->count, worst);
    CHECK("period: every measured period on 4 sqrt(l/g) K(sin(theta0/2))", worst < 1e-5);
    CHECK("period: it grows from T0 to 2.9 T0 at 175 degrees",
          fabs(runs.sweep[0][0] / (2 * PI / sqrt(9.8)) - 1) < 1e-3 &&
              runs.sweep[0][sw->count - 1] / (2 * PI / sqrt(9.8)) > 2.8);
    runs_free(&runs);
    scene_free(&s);
}

/* The range along an inclined plane (scenes/incline_range.scene, catalog S-31), measured at
 * each run's landing event (measure = event of s): against r = 2 u^2 cos(a) sin(a - b) /
 * (g cos^2 b) for b = 0, 15, 30 degrees, and the best elevation at 45 degrees + b/2 to within
 * the sweep's step (each curve spans b to 90 degrees in 120 runs: at most 0.74 degrees). The landing is the event finder's root, so the range is as
 * good as the integration: held to 1e-6 m. */
static void test_event_range(void)
{
    Scene *s;
    SceneRuns runs;
    if (!open_scene("incline_range", "event: incline_range loads and runs", &s, &runs))
        return;
    const SceneSweep *sw = &s->sweeps[0];
    double deg = PI / 180, u = 20, g = 9.8, worst = 0;
    int best_ok = sw->n_curves == 3;
    for (int j = 0; j < sw->n_curves; j++) {
        double b = 15 * deg * j, top = -1, at = 0;
        for (int k = 0; k < sw->count; k++) {
            double a = sw->x[j * sw->count + k] * deg, r = runs.sweep[0][j * sw->count + k];
            double want = 2 * u * u * cos(a) * sin(a - b) / (g * cos(b) * cos(b));
            worst = fmax(worst, fabs(r - want));
            if (r > top)
                top = r, at = a / deg;
        }
        best_ok &= fabs(at - (45 + 7.5 * j)) <= 0.98 * (90 - 15.0 * j) / 119 + 1e-9;
    }
    printf("      worst range error %.2e m\n", worst);
    CHECK("event: each range is r(alpha) at the landing", worst < 1e-6);
    CHECK("event: the best elevation at 45 deg + beta/2", best_ok);
    runs_free(&runs);
    scene_free(&s);
}

/* Oblique elastic collision of smooth discs (scenes/collision_2d.scene, catalog S-63), m1 = 1,
 * m2 = 2, D = 1: each run's final directions (measure = final) against the closed forms
 * tan theta1 = sin thc / (cos thc + m1/m2), theta2 = -(pi - thc)/2, thc = pi - 2 asin(b/D).
 * Between contacts the discs move on straight lines, which any integrator follows to
 * rounding, and the contact's event function is linear in time along them, so the root finder
 * lands on it: the angles come out exact to rounding (6e-14 degrees measured); held to 1e-9. */
static void test_final_collision(void)
{
    Scene *s;
    SceneRuns runs;
    if (!open_scene("collision_2d", "final: collision_2d loads and runs", &s, &runs))
        return;
    double worst = 0;
    int ok = s->n_sweeps == 2;
    for (int w = 0; ok && w < 2; w++) {
        const SceneSweep *sw = &s->sweeps[w];
        for (int k = 0; k < sw->count; k++) {
            double b = sw->x[k], thc = PI - 2 * asin(b), got = runs.sweep[w][k];
            double want = w == 0 ? atan2(sin(thc), cos(thc) + 0.5) : -(PI - thc) / 2;
            worst = fmax(worst, fabs(got - want * 180 / PI));
        }
    }
    printf("      worst angle error %.2e degrees\n", worst);
    CHECK("final: both lab angles on their closed forms over b", ok && worst < 1e-9);
    runs_free(&runs);
    scene_free(&s);
}

int main(void)
{
    test_measures();
    test_resonance();
    test_period();
    test_event_range();
    test_final_collision();
    return check_exit();
}
