/* test_drift.c - the run driver's check of conserved quantities (SystemClass.invariants,
 * SimOptions.max_drift): a fixed step through the centre of a Kepler orbit (zero angular
 * momentum) is stopped with leapfrog and rk4, a damped oscillator's energy is not checked, and
 * every scene of scenes/ stays far below the default threshold (the table it prints is the
 * measurement behind SIM_DEFAULT_MAX_DRIFT). */
#include "check.h"
#include "pipeline/runs.h"
#include "scene/scene.h"
#include "simtest.h"

#include <dirent.h>
#include <stdlib.h>
#include <string.h>

#ifndef MECHANIM_ROOT
#define MECHANIM_ROOT "."
#endif

#define KEPLER system_find("kepler")
#define OSCILLATOR system_find("oscillator")

/* n times evenly over (0, t1]. */
static void grid(double *t, int n, double t1)
{
    for (int i = 0; i < n; i++)
        t[i] = t1 * (i + 1) / n;
}

/* A radial Kepler fall from rest at r = 2 (GM = 4 pi^2, so E0 = -19.74): it reaches the centre
 * at t = 0.4998; a fixed step there throws the body out with an energy of order 1e8. */
static int radial_fall(const char *method, double max_drift, SimResult *r, char *err, size_t errsz)
{
    double p[] = {4 * 9.86960440108935861883}, y0[] = {2, 0, 0, 0}, t[300];
    grid(t, 300, 3.0);
    SimOptions o = {.method = method, .dt = 1e-3, .max_drift = max_drift};
    return sim_run(KEPLER, p, 0, y0, t, 300, &o, r, err, errsz);
}

static void test_singular_orbit(void)
{
    static const char *fixed[] = {"leapfrog", "rk4"};
    char err[512];
    SimResult r;
    for (int i = 0; i < 2; i++) {
        char name[96];
        int rc = radial_fall(fixed[i], 0, &r, err, sizeof err);
        snprintf(name, sizeof name, "%s through the centre stops with ERRCODE_DRIFT", fixed[i]);
        CHECK(name, rc == ERRCODE_DRIFT);
        /* the fall reaches the centre at t = 0.4998: the stop is near it, not at t1 */
        snprintf(name, sizeof name, "%s: the message names E, t, the drift and dp45", fixed[i]);
        CHECK(name, strstr(err, "conserved E drifted from -19.7392") && strstr(err, "by t = 0.4") &&
                        strstr(err, "max_drift = 0.001") && strstr(err, "dp45") &&
                        strstr(err, "smaller dt"));
        if (!strstr(err, "conserved E"))
            printf("      %s\n", err);
        snprintf(name, sizeof name, "%s: stopped before the samples after the centre", fixed[i]);
        CHECK(name, r.n < 300 && r.n > 0 && r.t[r.n - 1] < 0.5);
        sim_result_free(&r);
        /* without the check the same run ends with exit 0 and the energy is garbage */
        rc = radial_fall(fixed[i], -1, &r, err, sizeof err);
        double d[5] = {0};
        if (rc == 0 && r.n == 300)
            KEPLER->derived(KEPLER, (double[]){4 * 9.86960440108935861883}, r.t[299], r.y + 299 * 4,
                            d);
        snprintf(name, sizeof name, "%s unchecked: runs on, E leaves -19.7 by far", fixed[i]);
        CHECK(name, rc == 0 && r.n == 300 && fabs(d[0] + 19.7392) > 1.0);
        sim_result_free(&r);
    }
}

static void test_which_invariants(void)
{
    char err[512];
    double t[200];
    SimResult r;
    grid(t, 200, 20.0);
    /* an undamped oscillator with rk4 at 2 steps per period: its energy decays, and is checked */
    double p_shm[] = {1, 0, 0, 1}, y0[] = {1, 0};
    SimOptions o = {.method = "rk4", .dt = 3.0};
    int rc = sim_run(OSCILLATOR, p_shm, 0, y0, t, 200, &o, &r, err, sizeof err);
    CHECK("undamped oscillator, rk4 with dt = 3: energy drift stops it", rc == ERRCODE_DRIFT);
    sim_result_free(&r);
    /* the same step with damping c = 0.5: energy is not an invariant, nothing is checked */
    double p_damped[] = {1, 0.5, 0, 1};
    rc = sim_run(OSCILLATOR, p_damped, 0, y0, t, 200, &o, &r, err, sizeof err);
    CHECK("damped oscillator: energy not checked, the run completes",
          rc == 0 && r.n == 200 && r.drift_which == -1);
    sim_result_free(&r);
    /* a fine rk4 run: the drift is measured, nonzero and tiny (rk4's error ~ dt^4) */
    o.dt = 0.01;
    rc = sim_run(OSCILLATOR, p_shm, 0, y0, t, 200, &o, &r, err, sizeof err);
    CHECK("undamped oscillator, rk4 dt = 0.01: drift measured, 0 < drift < 1e-8",
          rc == 0 && r.drift_which == 0 && r.drift > 0 && r.drift < 1e-8);
    sim_result_free(&r);
    /* a pendulum at rest level with its pivot (E0 = 0, every term 0): the scale comes from the
     * floor g l, so rounding does not read as an infinite relative drift */
    double p_pend[] = {9.8, 1}, y_pend[] = {1.5707963267948966, 0};
    SimOptions o2 = {.method = "rk4", .dt = 1e-3};
    rc = sim_run(system_find("pendulum"), p_pend, 0, y_pend, t, 200, &o2, &r, err, sizeof err);
    CHECK("pendulum released at 90 degrees: no false drift", rc == 0 && r.drift < 1e-9);
    if (rc)
        printf("      %s\n", err);
    sim_result_free(&r);
}

/* Every shipped scene: the largest relative drift of its runs, against the default. */
static void test_scenes(void)
{
    DIR *d = opendir(MECHANIM_ROOT "/scenes");
    struct dirent *e;
    int n = 0, checked = 0;
    double worst = 0;
    while (d && (e = readdir(d))) {
        size_t len = strlen(e->d_name);
        if (len < 7 || strcmp(e->d_name + len - 6, ".scene"))
            continue;
        char path[512], err[1024];
        snprintf(path, sizeof path, "%s/scenes/%s", MECHANIM_ROOT, e->d_name);
        Scene *s = NULL;
        SceneRuns runs = {0};
        int rc = scene_load(&s, path, NULL, 0, err, sizeof err);
        if (!rc)
            rc = runs_simulate(s, NULL, 0, &runs, err, sizeof err);
        double drift = 0;
        int which = -1;
        for (int m = 0; !rc && m < runs.n; m++)
            if (runs.r[m].drift_which >= 0 && runs.r[m].drift >= drift)
                drift = runs.r[m].drift, which = runs.r[m].drift_which;
        printf("      %-28s %-10s %s %.3g\n", e->d_name, s ? s->method : "",
               which >= 0 ? s->sys->derived_vars[which].name : "-", drift);
        char name[600];
        snprintf(name, sizeof name, "%s runs with the drift check, at most 1e-4 (default / 10)",
                 e->d_name);
        CHECK(name, rc == 0 && drift <= 0.1 * SIM_DEFAULT_MAX_DRIFT);
        if (rc)
            printf("      %s\n", err);
        n++, checked += which >= 0;
        worst = drift > worst ? drift : worst;
        runs_free(&runs);
        scene_free(&s);
    }
    if (d)
        closedir(d);
    printf("      largest drift of all scenes: %.3g\n", worst);
    CHECK("every scene of scenes/ was run", n >= 40);
    /* most systems declare their energy: the check is not vacuous (27 of 43 today) */
    CHECK("at least 25 scenes check an invariant", checked >= 25);
}

int main(void)
{
    test_singular_orbit();
    test_which_invariants();
    test_scenes();
    return check_exit();
}
