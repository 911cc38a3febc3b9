/* simtest.h - the run helper the system tests share: sim_run from t = 0 with options, printing
 * the driver's message when it fails. */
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

#endif
