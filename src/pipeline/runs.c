/* runs.c - the shared time grid and one sim_run per scene member. */
#include "pipeline/runs.h"
#include "pipeline/sweeps.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* How many times panel p's Poincare section takes in [t0, t1]. */
static int strobes(const Scene *s, const ScenePanel *p)
{
    int n = 0;
    while (p->poincare[0] > 0 && scene_strobe_time(p, n) <= s->t1)
        n++;
    return n;
}

/* Uniform samples over [t0, t1] plus the extra times inside it and the times of the panels'
 * Poincare sections, sorted and distinct. */
static int build_grid(const Scene *s, const double *extra, int n_extra, SceneRuns *out)
{
    int n = s->samples + n_extra;
    for (int i = 0; i < s->n_panels; i++)
        n += strobes(s, &s->panels[i]);
    out->times = malloc((size_t)n * sizeof(double));
    if (!out->times)
        return -ENOMEM;
    int k = 0;
    for (int i = 0; i < s->samples; i++)
        out->times[k++] =
            i == s->samples - 1 ? s->t1 : s->t0 + (s->t1 - s->t0) * i / (s->samples - 1);
    for (int i = 0; i < n_extra; i++)
        if (extra[i] >= s->t0 && extra[i] <= s->t1)
            out->times[k++] = extra[i];
    for (int i = 0; i < s->n_panels; i++)
        for (int j = 0, m = strobes(s, &s->panels[i]); j < m; j++)
            out->times[k++] = scene_strobe_time(&s->panels[i], j);
    qsort(out->times, (size_t)k, sizeof(double), cmp_double);
    int m = 0;
    for (int i = 0; i < k; i++)
        if (m == 0 || out->times[i] != out->times[m - 1])
            out->times[m++] = out->times[i];
    out->n_times = m;
    return 0;
}

int runs_simulate(const Scene *s, const double *extra, int n_extra, SceneRuns *out, char *err,
                  size_t errsz)
{
    memset(out, 0, sizeof *out);
    out->r = calloc((size_t)s->n_members, sizeof(SimResult));
    if (!out->r || build_grid(s, extra, n_extra, out) < 0) {
        snprintf(err, errsz, "out of memory");
        return -ENOMEM;
    }
    out->n = s->n_members;
    for (int m = 0; m < s->n_members; m++) {
        const SceneMember *mem = &s->members[m];
        char msg[384];
        int rc = sim_run(s->sys, mem->params, s->t0, mem->y0, out->times, out->n_times, &s->sim,
                         &out->r[m], msg, sizeof msg);
        if (rc < 0) {
            const char *fam = s->families[mem->family].name;
            if (s->n_members > 1)
                snprintf(err, errsz, "%s: [family.%s] run %d: %s", s->path, fam, mem->index + 1,
                         msg);
            else
                snprintf(err, errsz, "%s: %s", s->path, msg);
            return rc;
        }
    }
    return sweeps_run(s, out->sweep, err, errsz);
}

void runs_free(SceneRuns *r)
{
    for (int i = 0; i < SCENE_MAX_SWEEPS; i++)
        free(r->sweep[i]);
    for (int i = 0; r->r && i < r->n; i++)
        sim_result_free(&r->r[i]);
    free(r->r);
    free(r->times);
    memset(r, 0, sizeof *r);
}
