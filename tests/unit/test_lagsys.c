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

static int run(const SystemClass *s, const double *p, const double *y0, double t1,
               SimResult *r)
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
    LagrangeSpec sp = {.n_coords = 1, .coords = {"theta"}, .T = "m*l^2*theta'^2/2",
                       .V = "-m*g*l*cos(theta)", .n_params = 3, .params = {"m", "l", "g"}};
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
    LagrangeSpec sp = {.n_coords = 2, .coords = {"r", "phi"},
                       .L = "(r'^2 + r^2*phi'^2)/2 + GM/r", .n_params = 1, .params = {"GM"}};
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
    CHECK_NEAR("Kepler: polar Lagrangian and Cartesian core agree to 1e-9 over 5 orbits", worst,
               0, 1e-9);
    sim_result_free(&L), sim_result_free(&K);
    lagsys_destroy(&s);
}

static void wedge(void)
{
    LagrangeSpec sp = {.n_coords = 2, .coords = {"X", "s"},
                       .T = "m/2*(X'^2 + s'^2 - 2*X'*s'*cos(theta)) + M/2*X'^2",
                       .V = "-m*g*s*sin(theta)", .n_params = 4,
                       .params = {"g", "theta", "m", "M"}};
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
    LagrangeSpec sp = {.n_coords = 1, .coords = {"x"}, .L = "m*x'^2/2 - k*x^2/2",
                       .Q = {"-c*x'"}, .n_params = 3, .params = {"m", "k", "c"}};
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

static void singular_scene(void)
{
    char dir[] = "/tmp/mechanim-lagsys.XXXXXX", path[64], err[512];
    if (!mkdtemp(dir))
        return;
    snprintf(path, sizeof path, "%s/bad.scene", dir);
    FILE *f = fopen(path, "w");
    fputs("[params]\nm = 1\n[lagrangian]\ncoords = x, y\nL = m*x'^2/2 - y\n"
          "[initial]\nx = 0\ny = 0\nx' = 0\ny' = 0\n[time]\nt1 = 1\n"
          "[panel.p]\nkind = plot\nx = t\ny = x\n", f);
    fclose(f);
    Scene *s = NULL;
    int rc = scene_load(&s, path, NULL, 0, err, sizeof err);
    CHECK("a singular mass matrix is rejected at load", rc < 0 && !s);
    if (!CHECK("the message names the coordinate y", strstr(err, "coordinate(s) y") != NULL))
        printf("      %s\n", err);
    unlink(path), rmdir(dir);
}

int main(void)
{
    pendulum();
    kepler_polar();
    wedge();
    damped();
    singular_scene();
    return check_exit();
}
