/* simtest.h - the run helper the system tests share: sim_run from t = 0 with options, printing
 * the driver's message when it fails; and the event look-ups. */
#ifndef MECHANIM_SIMTEST_H
#define MECHANIM_SIMTEST_H

#include <stdio.h>

#include "sim/sim.h"

static inline int simtest_run(const SystemClass *s, const double *p, const double *y0,
                              const double *times, int nt, const SimOptions *opt, SimResult *r)
{
    char err[256] = "";
    int rc = sim_run(s, p, 0.0, y0, times, nt, opt, r, err, sizeof err);
    if (rc)
        printf("      sim_run failed: %s\n", err);
    return rc;
}

/* The first event `which` of r, or NULL. */
static inline const SimEvent *simtest_first_event(const SimResult *r, int which)
{
    for (int i = 0; i < r->n_events; i++)
        if (r->events[i].which == which)
            return &r->events[i];
    return NULL;
}

/* Number of events `which` in r. */
static inline int simtest_count_events(const SimResult *r, int which)
{
    int n = 0;
    for (int i = 0; i < r->n_events; i++)
        n += r->events[i].which == which;
    return n;
}

#endif
