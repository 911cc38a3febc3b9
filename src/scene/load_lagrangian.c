/* load_lagrangian.c - the [lagrangian] section: the equations of motion derived from T and V
 * (or L), built into the scene's own system, and solvable at every run's start. */
#include "scene/loader.h"

#include "scene/lagspec.h"
#include "sim/lagsys.h"

#include <errno.h>
#include <stdio.h>

/* A [lagrangian] section instead of [system]: derive the equations and make the system. */
int load_lagrangian(Loader *L)
{
    LagrangeSpec spec;
    LagSpecText text;
    char msg[768];
    int rc = lagspec_from_ini(&L->ini, &spec, &text, msg, sizeof msg);
    if (rc == -ENOENT)
        return 0;
    if (rc == 0 && inifile_find_section(&L->ini, "system") >= 0) {
        snprintf(L->err, L->errsz, "%s:%d: a scene has [system] or [lagrangian], not both",
                 L->ini.path, L->ini.sections[inifile_find_section(&L->ini, "system")].line);
        lagspec_text_free(&text);
        return -EINVAL;
    }
    if (rc < 0) {
        snprintf(L->err, L->errsz, "%s", msg);
        lagspec_text_free(&text);
        return rc;
    }
    rc = lagsys_create(&L->s->sys_owned, &spec, L->s->name, msg, sizeof msg);
    lagspec_text_free(&text); /* the system keeps copies of the names */
    if (rc < 0) {
        snprintf(L->err, L->errsz, "%s: [lagrangian] %s", L->ini.path, msg);
        return rc;
    }
    L->s->sys = L->s->sys_owned;
    return 0;
}

/* A Lagrangian system must be able to solve for the accelerations at every run's start. */
int load_check_lagrangian_start(Loader *L)
{
    const LagrangeModel *m = lagsys_model(L->s->sys);
    for (int i = 0; m && i < L->s->n_members; i++) {
        double qdd[LAGRANGE_MAX_COORDS], lam[LAGRANGE_MAX_CONSTRAINTS];
        char msg[512];
        const SceneMember *mem = &L->s->members[i];
        if (lagrange_accel(m, mem->params, L->s->t0, mem->y0, qdd, lam, msg, sizeof msg) < 0) {
            if (L->no_start)
                snprintf(L->err, L->errsz,
                         "%s: [lagrangian] %s (at a trial state: [initial] gives no start)",
                         L->ini.path, msg);
            else
                snprintf(L->err, L->errsz, "%s: [lagrangian] %s at the start of run %d",
                         L->ini.path, msg, i + 1);
            return -EDOM;
        }
    }
    return 0;
}
