/* test_fixedpoints.c - equilibria of planar systems against their closed forms: the pendulum
 * (a centre at 0, saddles at +-pi: S-40), the damped oscillator (a stable focus when
 * underdamped, a stable node when overdamped: S-58) and the bead on a spinning hoop on both
 * sides of omega^2 = g/a (S-49: the bottom is a centre below, a saddle above, with centres at
 * theta = +-arccos(g/(a omega^2)) and the top a saddle throughout). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "sim/fixedpoints.h"

extern const SystemClass sys_pendulum;
extern const SystemClass sys_oscillator;
extern const SystemClass sys_bead_hoop;

static const double PI = 3.14159265358979323846;

/* Positions are found by Newton's method to a residual of 1e-9 of the right-hand side's size
 * over the window, so within about 1e-9 of the window's size: 1e-7 is a safe bound. */
#define POS_TOL 1e-7

static int near(const FixedPoint *fp, double x0, double x1, FixedKind k)
{
    return fabs(fp->x[0] - x0) < POS_TOL && fabs(fp->x[1] - x1) < POS_TOL && fp->kind == k;
}

static void test_pendulum(void)
{
    double p[2] = {9.8, 1}, lo[2] = {-1.2 * PI, -8}, hi[2] = {1.2 * PI, 8};
    FixedPoint fp[16];
    int n = fixedpoints_find(&sys_pendulum, p, 0, lo, hi, fp, 16);
    CHECK("pendulum: three equilibria in [-1.2 pi, 1.2 pi]", n == 3);
    CHECK("pendulum: saddle at -pi", n == 3 && near(&fp[0], -PI, 0, FIXED_SADDLE));
    CHECK("pendulum: centre at 0", n == 3 && near(&fp[1], 0, 0, FIXED_CENTRE));
    CHECK("pendulum: saddle at +pi", n == 3 && near(&fp[2], PI, 0, FIXED_SADDLE));
    /* the linearisation: at the bottom det = g/l, at the top -g/l (catalog S-40) */
    CHECK("pendulum: det g/l at the centre", n == 3 && fabs(fp[1].det - 9.8) < 1e-6);
    CHECK("pendulum: det -g/l at the saddles", n == 3 && fabs(fp[0].det + 9.8) < 1e-6);
    double lo2[2] = {-0.5, -1}, hi2[2] = {0.5, 1};
    CHECK("pendulum: only the centre in a small window",
          fixedpoints_find(&sys_pendulum, p, 0, lo2, hi2, fp, 16) == 1 &&
              near(&fp[0], 0, 0, FIXED_CENTRE));
}

static void test_oscillator(void)
{
    /* w0 = 2: critical damping at c = 2 w0 = 4 */
    double under[4] = {2, 0.5, 0, 0}, over[4] = {2, 6, 0, 0}, undamped[4] = {2, 0, 0, 0};
    double lo[2] = {-1, -2}, hi[2] = {1.3, 2.5};
    FixedPoint fp[4];
    int n = fixedpoints_find(&sys_oscillator, under, 0, lo, hi, fp, 4);
    CHECK("oscillator: underdamped, a stable focus at the origin",
          n == 1 && near(&fp[0], 0, 0, FIXED_STABLE_FOCUS));
    /* tr = -c, det = w0^2 */
    CHECK("oscillator: trace -c, det w0^2",
          n == 1 && fabs(fp[0].trace + 0.5) < 1e-6 && fabs(fp[0].det - 4) < 1e-6);
    n = fixedpoints_find(&sys_oscillator, over, 0, lo, hi, fp, 4);
    CHECK("oscillator: overdamped, a stable node", n == 1 && near(&fp[0], 0, 0, FIXED_STABLE_NODE));
    n = fixedpoints_find(&sys_oscillator, undamped, 0, lo, hi, fp, 4);
    CHECK("oscillator: undamped, a centre", n == 1 && near(&fp[0], 0, 0, FIXED_CENTRE));
    double forced[4] = {2, 0.5, 1, 1.5};
    n = fixedpoints_find(&sys_oscillator, forced, 0, lo, hi, fp, 4);
    /* at t = 0 the force is f0 cos 0 = 1: the equilibrium of that instant is x = f0/w0^2 */
    CHECK("oscillator: a forced one at t = 0 has its instant's equilibrium at f0/w0^2",
          n == 1 && fabs(fp[0].x[0] - 0.25) < POS_TOL);
}

static void test_bead_hoop(void)
{
    double lo[2] = {-PI, -10}, hi[2] = {PI, 10};
    FixedPoint fp[8];
    /* g/a = 9.8: below the pitchfork at omega = 2, above it at omega = 5 */
    double slow[3] = {9.8, 1, 2}, fast[3] = {9.8, 1, 5};
    int n = fixedpoints_find(&sys_bead_hoop, slow, 0, lo, hi, fp, 8);
    CHECK("bead_hoop below omega^2 = g/a: the bottom and the top (at both ends)",
          n == 3 && near(&fp[0], -PI, 0, FIXED_SADDLE) && near(&fp[1], 0, 0, FIXED_CENTRE) &&
              near(&fp[2], PI, 0, FIXED_SADDLE));
    n = fixedpoints_find(&sys_bead_hoop, fast, 0, lo, hi, fp, 8);
    double th = acos(9.8 / 25.0);
    CHECK("bead_hoop above omega^2 = g/a: five equilibria", n == 5);
    CHECK("bead_hoop above: the bottom is a saddle", n == 5 && near(&fp[2], 0, 0, FIXED_SADDLE));
    CHECK("bead_hoop above: centres at +-arccos(g/(a omega^2))",
          n == 5 && near(&fp[1], -th, 0, FIXED_CENTRE) && near(&fp[3], th, 0, FIXED_CENTRE));
}

static void test_classify(void)
{
    CHECK("classify: det < 0 is a saddle", fixedpoints_classify(0.3, -2) == FIXED_SADDLE);
    CHECK("classify: tr 0, det > 0 is a centre", fixedpoints_classify(0, 2) == FIXED_CENTRE);
    CHECK("classify: tr^2 < 4 det, tr > 0: unstable focus",
          fixedpoints_classify(1, 2) == FIXED_UNSTABLE_FOCUS);
    CHECK("classify: tr^2 > 4 det, tr > 0: unstable node",
          fixedpoints_classify(5, 2) == FIXED_UNSTABLE_NODE);
    CHECK("classify: det 0 is degenerate", fixedpoints_classify(1, 0) == FIXED_DEGENERATE);
    CHECK("classify: names", !strcmp(fixedpoints_kind_name(FIXED_STABLE_FOCUS), "stable focus"));
    CHECK("an empty window is refused",
          fixedpoints_find(&sys_oscillator, NULL, 0, (double[]){1, 1}, (double[]){0, 0}, NULL, 0) ==
              -1);
}

int main(void)
{
    test_pendulum();
    test_oscillator();
    test_bead_hoop();
    test_classify();
    return check_exit();
}
