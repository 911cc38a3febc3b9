/* bench_figure.c - the figure stage of a still, without GL: open the fonts, load the scene,
 * simulate, prepare the figure (limits, ticks, legend and label placement) and build the still's
 * draw list (text laid out), for a few scenes at 1600x1200 and 1280x720. Each case is timed
 * as the median of `reps` runs (default 15), so stills can be compared across commits on a
 * machine whose load varies. Usage: bench_figure [reps]. */
#include "pipeline/runs.h"
#include "scene/scene.h"
#include "text/font.h"
#include "visual/drawlist.h"
#include "visual/figure.h"

#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* One still's figure stage, timed in parts: fonts, scene + runs, prepare, draw list. */
static int one(const char *path, int w, int h, double part[4])
{
    char err[512];
    Font *font = NULL;
    Scene *s = NULL;
    SceneRuns runs = {0};
    Figure *fig = NULL;
    DrawList dl;
    drawlist_init(&dl, w, h, (Color){1, 1, 1, 1});
    double t0 = now_s();
    int rc = font_open(&font, NULL, err, sizeof err);
    double t1 = now_s();
    if (!rc)
        rc = scene_load(&s, path, NULL, 0, err, sizeof err);
    if (!rc)
        rc = runs_simulate(s, NULL, 0, &runs, err, sizeof err);
    double t2 = now_s();
    if (!rc)
        rc = figure_prepare(&fig, s, runs.r, (const double *const *)runs.sweep, font, w, h, err, sizeof err);
    double t3 = now_s();
    if (!rc)
        rc = figure_frame(fig, s->t1, 1, &dl);
    double t4 = now_s();
    part[0] = t1 - t0, part[1] = t2 - t1, part[2] = t3 - t2, part[3] = t4 - t3;
    if (rc)
        fprintf(stderr, "bench_figure: %s: %s\n", path, err);
    drawlist_free(&dl);
    figure_free(&fig);
    runs_free(&runs);
    scene_free(&s);
    font_close(&font);
    return rc;
}

int main(int argc, char **argv)
{
    int reps = argc > 1 ? atoi(argv[1]) : 15;
    if (reps < 1 || reps > 1000)
        reps = 15;
    static const char *const scenes[] = {"pendulum_phase", "kepler_orbit", "gravity_height",
                                         "lagrange_atwood", "foucault_pendulum"};
    static const int sizes[2][2] = {{1600, 1200}, {1280, 720}};
    printf("figure stage of a still (median of %d runs, ms): fonts, scene + runs, prepare "
           "(layout, placement), draw list, total\n",
           reps);
    for (int k = 0; k < 2; k++)
        for (size_t i = 0; i < sizeof scenes / sizeof scenes[0]; i++) {
            char path[256];
            snprintf(path, sizeof path, "scenes/%s.scene", scenes[i]);
            double *t[5];
            for (int p = 0; p < 5; p++)
                t[p] = malloc((size_t)reps * sizeof *t[p]);
            int rc = 0;
            for (int r = 0; r < reps && rc == 0; r++) {
                double part[4];
                rc = one(path, sizes[k][0], sizes[k][1], part);
                for (int p = 0; p < 4; p++)
                    t[p][r] = part[p];
                t[4][r] = part[0] + part[1] + part[2] + part[3];
            }
            if (rc == 0) {
                printf("  %-18s %4dx%-4d", scenes[i], sizes[k][0], sizes[k][1]);
                for (int p = 0; p < 5; p++) {
                    qsort(t[p], (size_t)reps, sizeof *t[p], cmp_double);
                    printf(" %7.2f", 1e3 * t[p][reps / 2]);
                }
                printf("\n");
            }
            for (int p = 0; p < 5; p++)
                free(t[p]);
            if (rc)
                return 1;
        }
    return 0;
}
