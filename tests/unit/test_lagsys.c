/* test_lagsys.c - Lagrangian systems run through the driver: the same trajectory as the
 * hand-written cores (pendulum, Kepler in polar coordinates, the movable wedge) to 1e-9 over
 * long runs; the energy function conserved to the integrator's tolerance where it should be
 * and not where a force acts; a singular mass matrix rejected when a scene loads. */
#include "check.h"
#include "scene/scene.h"
#include "sim/lagsys.h"
#include "sim/sim.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

extern const SystemClass sys_pendulum, sys_kepler, sys_wedge;

#define NS 400

static const SystemClass *make(const LagrangeSpec *sp)
{
    const SystemClass *s;
    char err[256];
    if (lagsys_create(&s, sp, "test", err, sizeof err) < 0) {
        printf("      %s\n", err);
        return NULL;
    }
    return s;
}

static int run(const SystemClass *s, const double *p, const double *y0, double t1, SimResult *r)
{
    double times[NS];
    for (int i = 0; i < NS; i++)
        times[i] = t1 * i / (NS - 1);
    /* rtol 1e-13: both runs then carry an error near 1e-11, so their difference tests the
     * equations, not the integrator */
    SimOptions o = {.rtol = 1e-13, .atol = 1e-15};
    char err[256];
    int rc = sim_run(s, p, 0, y0, times, NS, &o, r, err, sizeof err);
    if (rc)
        printf("      %s\n", err);
    return rc;
}

static void pendulum(void)
{
    LagrangeSpec sp = {.n_coords = 1,
                       .coords = {"theta"},
                       .T = "m*l^2*theta'^2/2",
                       .V = "-m*g*l*cos(theta)",
                       .n_params = 3,
                       .params = (const char *const[]){"m", "l", "g"}};
    const SystemClass *s = make(&sp);
    double pl[3] = {0.7, 1.3, 9.8}, pc[2] = {9.8, 1.3}, y0[2] = {2.5, 0.3};
    SimResult a, b;
    CHECK("Lagrangian pendulum runs", s && run(s, pl, y0, 40, &a) == 0);
    CHECK("pendulum core runs", run(&sys_pendulum, pc, y0, 40, &b) == 0);
    double worst = 0, hmax = 0, h0 = lagrange_energy(lagsys_model(s), pl, 0, y0);
    for (int i = 0; i < NS; i++) {
        worst = fmax(worst, fabs(a.y[2 * i] - b.y[2 * i]) + fabs(a.y[2 * i + 1] - b.y[2 * i + 1]));
        hmax = fmax(hmax, fabs(lagrange_energy(lagsys_model(s), pl, a.t[i], a.y + 2 * i) - h0));
    }
    CHECK_NEAR("pendulum: both paths agree to 1e-9 over 40 s (about 12 swings)", worst, 0, 1e-9);
    /* h is conserved (L has no t, no force): its drift is the integrator's, ~ rtol per unit */
    CHECK("pendulum: h is reported conserved", lagrange_conservative(lagsys_model(s)));
    CHECK("pendulum: h drifts by less than 1e-10 of |h0| over 40 s", hmax < 1e-10 * fabs(h0));
    CHECK("pendulum: the drift is measured (nonzero)", hmax > 0);
    sim_result_free(&a), sim_result_free(&b);
    lagsys_destroy(&s);
}

static void kepler_polar(void)
{
    LagrangeSpec sp = {.n_coords = 2,
                       .coords = {"r", "phi"},
                       .L = "(r'^2 + r^2*phi'^2)/2 + GM/r",
                       .n_params = 1,
                       .params = (const char *const[]){"GM"}};
    const SystemClass *s = make(&sp);
    double GM = 1, a = 1, e = 0.5, yk[4], yl[4];
    sys_kepler_periapsis_state(GM, a, e, yk);
    yl[0] = yk[0], yl[1] = 0, yl[2] = 0, yl[3] = yk[3] / yk[0];
    double T = 2 * 3.14159265358979323846;
    SimResult L, K;
    CHECK("Lagrangian Kepler (polar) runs", s && run(s, &GM, yl, 5 * T, &L) == 0);
    CHECK("Kepler core runs", run(&sys_kepler, &GM, yk, 5 * T, &K) == 0);
    double worst = 0;
    for (int i = 0; i < NS; i++) {
        double r = L.y[4 * i], ph = L.y[4 * i + 1];
        worst = fmax(worst, hypot(r * cos(ph) - K.y[4 * i], r * sin(ph) - K.y[4 * i + 1]));
    }
    CHECK_NEAR("Kepler: polar Lagrangian and Cartesian core agree to 1e-9 over 5 orbits", worst, 0,
               1e-9);
    sim_result_free(&L), sim_result_free(&K);
    lagsys_destroy(&s);
}

static void wedge(void)
{
    LagrangeSpec sp = {.n_coords = 2,
                       .coords = {"X", "s"},
                       .T = "m/2*(X'^2 + s'^2 - 2*X'*s'*cos(theta)) + M/2*X'^2",
                       .V = "-m*g*s*sin(theta)",
                       .n_params = 4,
                       .params = (const char *const[]){"g", "theta", "m", "M"}};
    const SystemClass *s = make(&sp);
    double p[5] = {9.8, 0.5, 1.0, 3.0, 100.0}, y0[4] = {0, 0, 0, 0};
    SimResult L, W;
    CHECK("Lagrangian wedge runs", s && run(s, p, y0, 3, &L) == 0);
    CHECK("wedge core runs", run(&sys_wedge, p, y0, 3, &W) == 0);
    double worst = 0;
    for (int i = 0; i < NS && i < W.n; i++)
        for (int k = 0; k < 4; k++)
            worst = fmax(worst, fabs(L.y[4 * i + k] - W.y[4 * i + k]));
    CHECK_NEAR("wedge: Lagrangian and core agree to 1e-9", worst, 0, 1e-9);
    sim_result_free(&L), sim_result_free(&W);
    lagsys_destroy(&s);
}

static void damped(void)
{
    LagrangeSpec sp = {.n_coords = 1,
                       .coords = {"x"},
                       .L = "m*x'^2/2 - k*x^2/2",
                       .Q = {"-c*x'"},
                       .n_params = 3,
                       .params = (const char *const[]){"m", "k", "c"}};
    const SystemClass *s = make(&sp);
    double p[3] = {1, 4, 0.3}, y0[2] = {1, 0};
    SimResult r;
    CHECK("damped spring runs", s && run(s, p, y0, 10, &r) == 0);
    const LagrangeModel *m = lagsys_model(s);
    double h0 = lagrange_energy(m, p, 0, y0), h1 = lagrange_energy(m, p, 10, r.y + 2 * (NS - 1));
    CHECK("a damping force: h is not reported conserved", !lagrange_conservative(m));
    /* h decays as exp(-c t) on average: after 10 s about e^-3 = 0.05 of h0 */
    CHECK("a damping force: h falls below a tenth in 10 s", h1 < 0.1 * h0 && h1 > 0);
    sim_result_free(&r);
    lagsys_destroy(&s);
}

/* Mid-run, the driver asks the system why a derivative is not finite: a Lagrangian system
 * names the coordinates of its singular mass matrix. */
static void singular_explained(void)
{
    LagrangeSpec sp = {.n_coords = 2, .coords = {"x", "y"}, .L = "x'^2/2 - y", .n_params = 0};
    const SystemClass *s = make(&sp);
    double y[4] = {0, 0, 1, 1}, dy[4];
    char why[256] = "";
    s->rhs(s, NULL, 0, y, dy);
    CHECK("a singular mass matrix gives a non-finite derivative", isnan(dy[3]));
    CHECK("the system explains it", s->explain && s->explain(s, NULL, 0, y, why, sizeof why));
    if (!CHECK("the explanation names coordinate y", strstr(why, "coordinate(s) y") != NULL))
        printf("      %s\n", why);
    lagsys_destroy(&s);
}

static void singular_scene(void)
{
    char dir[] = "/tmp/mechanim-lagsys.XXXXXX", path[64], err[512];
    if (!mkdtemp(dir))
        return;
    snprintf(path, sizeof path, "%s/bad.scene", dir);
    FILE *f = fopen(path, "w");
    fputs("[params]\nm = 1\n[lagrangian]\ncoords = x, y\nL = m*x'^2/2 - y\n"
          "[initial]\nx = 0\ny = 0\nx' = 0\ny' = 0\n[time]\nt1 = 1\n"
          "[panel.p]\nkind = plot\nx = t\ny = x\n",
          f);
    fclose(f);
    Scene *s = NULL;
    int rc = scene_load(&s, path, NULL, 0, err, sizeof err);
    CHECK("a singular mass matrix is rejected at load", rc < 0 && !s);
    if (!CHECK("the message names the coordinate y", strstr(err, "coordinate(s) y") != NULL))
        printf("      %s\n", err);
    unlink(path), rmdir(dir);
}

/* Samples of one run of a Lagrangian spec at n times over [0, t1] (rtol 1e-12). */
static int run_spec(const LagrangeSpec *sp, const double *p, const double *y0, double t1, int n,
                    const SystemClass **sys, SimResult *r)
{
    double times[4000];
    char err[256];
    *sys = make(sp);
    for (int i = 0; i < n; i++)
        times[i] = t1 * i / (n - 1);
    SimOptions o = {.rtol = 1e-12, .atol = 1e-14};
    int rc = *sys ? sim_run(*sys, p, 0, y0, times, n, &o, r, err, sizeof err) : -1;
    if (rc && *sys)
        printf("      %s\n", err);
    return rc;
}

/* S-88: the corrected first integral l theta'^2 [4M + m(1 + 3 cos^2)] =
 * 6 (M + m) g sin(alpha) (sin(theta) - sin(alpha)) holds along the motion from rest. */
static void bead_rod(void)
{
    LagrangeSpec sp = {.n_coords = 2,
                       .coords = {"x", "th"},
                       .T = "((M + m)*x'^2 - 2*m*l*x'*th'*sin(th) + 4/3*m*l^2*th'^2)/2",
                       .V = "-(M + m)*g*x*cos(al) - m*g*l*cos(th - al)",
                       .n_params = 5,
                       .params = (const char *const[]){"M", "m", "l", "g", "al"}};
    double M = 2, m = 1, l = 0.5, g = 9.8, al = 40 * 3.14159265358979323846 / 180;
    double p[5] = {M, m, l, g, al}, y0[4] = {0, al, 0, 0}, worst = 0, scale = 0;
    const SystemClass *s;
    SimResult r;
    CHECK("bead with hinged rod (S-88) runs", run_spec(&sp, p, y0, 1.5, 300, &s, &r) == 0);
    for (int i = 0; i < r.n; i++) {
        double th = r.y[4 * i + 1], w = r.y[4 * i + 3];
        double lhs = l * w * w * (4 * M + m * (1 + 3 * cos(th) * cos(th)));
        double rhs = 6 * (M + m) * g * sin(al) * (sin(th) - sin(al));
        worst = fmax(worst, fabs(lhs - rhs)), scale = fmax(scale, fabs(rhs));
    }
    CHECK("S-88: the rod swings (the integral is not trivially zero)", scale > 10);
    /* the integral is exact; the run's error is ~ rtol times the energy scale */
    CHECK_NEAR("S-88: the corrected first integral holds along the run", worst / scale, 0, 1e-9);
    sim_result_free(&r);
    lagsys_destroy(&s);
}

/* S-90: with the transverse force lambda/r, m r^2 theta' = J0 + lambda t. */
static void transverse(void)
{
    LagrangeSpec sp = {.n_coords = 2,
                       .coords = {"r", "th"},
                       .L = "m/2*(r'^2 + r^2*th'^2) - k*r^2/2",
                       .Q = {NULL, "lam"},
                       .n_params = 3,
                       .params = (const char *const[]){"m", "k", "lam"}};
    double p[3] = {2, 3, 0.4}, y0[4] = {1, 0, 0, 1.1};
    const SystemClass *s;
    SimResult r;
    CHECK("attraction plus transverse force (S-90) runs",
          run_spec(&sp, p, y0, 10, 200, &s, &r) == 0);
    double worst = 0, J0 = p[0] * y0[0] * y0[0] * y0[3];
    for (int i = 0; i < r.n; i++) {
        double rr = r.y[4 * i], w = r.y[4 * i + 3];
        worst = fmax(worst, fabs(p[0] * rr * rr * w - (J0 + p[2] * r.t[i])));
    }
    CHECK_NEAR("S-90: the angular momentum grows as J0 + lambda t", worst, 0, 1e-9);
    sim_result_free(&r);
    lagsys_destroy(&s);
}

/* S-94: a step input u0 from rest: x = (u0/k)(1 - cos(wn t)). */
static void spring_step(void)
{
    LagrangeSpec sp = {.n_coords = 1,
                       .coords = {"x"},
                       .L = "m*x'^2/2 - k*x^2/2",
                       .Q = {"u0"},
                       .n_params = 3,
                       .params = (const char *const[]){"m", "k", "u0"}};
    double p[3] = {1.5, 6, 2}, y0[2] = {0, 0}, wn = sqrt(6 / 1.5), worst = 0;
    const SystemClass *s;
    SimResult r;
    CHECK("mass-spring with an input (S-94) runs", run_spec(&sp, p, y0, 8, 400, &s, &r) == 0);
    for (int i = 0; i < r.n; i++)
        worst = fmax(worst, fabs(r.y[2 * i] - p[2] / p[1] * (1 - cos(wn * r.t[i]))));
    CHECK_NEAR("S-94: the step response (u0/k)(1 - cos wn t)", worst, 0, 1e-9);
    sim_result_free(&r);
    lagsys_destroy(&s);
}

/* S-95: from rest at the horizontal with torque tau, the angular speed when hanging is
 * w^2 = 3 g / l - 3 pi tau / (m l^2) (the corrected energy relation). */
static void rod_hanging(void)
{
    LagrangeSpec sp = {.n_coords = 1,
                       .coords = {"th"},
                       .T = "m*l^2*th'^2/6",
                       .V = "m*g*l/2*sin(th)",
                       .Q = {"tau"},
                       .n_params = 4,
                       .params = (const char *const[]){"m", "l", "g", "tau"}};
    double m = 1.2, l = 0.9, g = 9.8, tau = 0.8, p[4] = {m, l, g, tau}, y0[2] = {0, 0};
    const SystemClass *s;
    SimResult r;
    CHECK("rod with a pivot torque (S-95) runs", run_spec(&sp, p, y0, 1.2, 4000, &s, &r) == 0);
    /* the first crossing of theta = -pi/2, with the speed interpolated linearly between
     * samples 0.3 ms apart */
    double w = NAN;
    for (int i = 1; i < r.n; i++) {
        double a = r.y[2 * (i - 1)] + 1.5707963267948966, b = r.y[2 * i] + 1.5707963267948966;
        if (a > 0 && b <= 0) {
            double f = a / (a - b);
            w = r.y[2 * (i - 1) + 1] + f * (r.y[2 * i + 1] - r.y[2 * (i - 1) + 1]);
            break;
        }
    }
    double want = sqrt(3 * g / l - 3 * 3.14159265358979323846 * tau / (m * l * l));
    /* linear interpolation over a 0.3 ms gap: error ~ theta''' dt^2 / 8, about 1e-6 */
    CHECK_REL("S-95: the speed when hanging, sqrt(3g/l - 3 pi tau/(m l^2))", fabs(w), want, 1e-5);
    sim_result_free(&r);
    lagsys_destroy(&s);
}

/* S-86 with the block in Cartesian coordinates held on the wedge's face by a constraint:
 * its multiplier gives the normal force N = M m g cos(th) / (M + m sin^2 th). */
static void wedge_normal_force(void)
{
    LagrangeSpec sp = {.n_coords = 3,
                       .coords = {"x", "y", "W"},
                       .L = "m/2*(x'^2 + y'^2) + M/2*W'^2 - m*g*y",
                       .n_constraints = 1,
                       .constraints = {"y + (x - W)*tan(th)"},
                       .n_params = 4,
                       .params = (const char *const[]){"m", "M", "g", "th"}};
    double m = 1, M = 3, g = 9.8, th = 0.6, p[4] = {m, M, g, th};
    double y0[6] = {0.2, -0.2 * tan(th), 0, 0, 0, 0}, qdd[3], lam[1];
    const SystemClass *s = make(&sp);
    char err[256];
    int rc = s ? lagrange_accel(lagsys_model(s), p, 0, y0, qdd, lam, err, sizeof err) : -1;
    CHECK("the constrained wedge solves", rc == 0);
    /* the constraint force on the block is lambda grad f = lambda (tan th, 1) */
    double N = fabs(lam[0]) * sqrt(1 + tan(th) * tan(th)), D = M + m * sin(th) * sin(th);
    CHECK_REL("S-86: the normal force from the multiplier, M m g cos / (M + m sin^2)", N,
              M * m * g * cos(th) / D, 1e-12);
    CHECK_REL("S-86: the wedge's acceleration m g sin cos / (M + m sin^2)", fabs(qdd[2]),
              m * g * sin(th) * cos(th) / D, 1e-12);
    lagsys_destroy(&s);
}

/* S-49 through its Lagrangian: small oscillations about the off-axis rest point have the
 * period 2 pi / (omega sin alpha), cos alpha = g / (omega^2 a). */
static void hoop_period(void)
{
    LagrangeSpec sp = {.n_coords = 1,
                       .coords = {"th"},
                       .L = "m/2*a^2*(th'^2 + w^2*sin(th)^2) + m*g*a*cos(th)",
                       .n_params = 4,
                       .params = (const char *const[]){"m", "a", "g", "w"}};
    double a = 0.5, g = 9.8, w = 7, al = acos(g / (w * w * a)), p[4] = {1, a, g, w};
    double y0[2] = {al + 1e-4, 0}, T = 2 * 3.14159265358979323846 / (w * sin(al));
    const SystemClass *s;
    SimResult r;
    CHECK("bead on a spinning hoop via its Lagrangian runs",
          run_spec(&sp, p, y0, 3 * T, 3000, &s, &r) == 0);
    /* upward crossings of theta = alpha, interpolated; their spacing is the period */
    double t_up[8];
    int n = 0;
    for (int i = 1; i < r.n && n < 8; i++) {
        double u = r.y[2 * (i - 1)] - al, v = r.y[2 * i] - al;
        if (u < 0 && v >= 0)
            t_up[n++] = r.t[i - 1] + (r.t[i] - r.t[i - 1]) * u / (u - v);
    }
    /* amplitude 1e-4: the nonlinear correction is O(amp^2) ~ 1e-8; interpolating the sine
     * between samples T/1000 apart at its zero crossing is exact to ~1e-7 of T */
    CHECK("S-49: two upward crossings found", n >= 2);
    CHECK_REL("S-49: small-oscillation period 2 pi / (omega sin alpha)", t_up[1] - t_up[0], T,
              1e-6);
    sim_result_free(&r);
    lagsys_destroy(&s);
}

int main(void)
{
    bead_rod();
    transverse();
    spring_step();
    rod_hanging();
    wedge_normal_force();
    hoop_period();
    pendulum();
    kepler_polar();
    wedge();
    damped();
    singular_explained();
    singular_scene();
    return check_exit();
}
