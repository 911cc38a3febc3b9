/* system.c - the lookup over all systems (the group lists, in catalog order) and the helpers
 * that read a SystemClass.
 * Adding a system: write src/sim/sys_<name>.c exporting `const SystemClass sys_<name>` and list
 * it in its group's table (src/sim/group_<group>.c). */
#include "sim/system.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* The groups in catalog order; each is a NULL-terminated list in src/sim/group_<name>.c. */
static const SystemClass *const *const groups[] = {
    system_group_orbits,      system_group_inclines,  system_group_pendulums,
    system_group_oscillators, system_group_particles,
};

const SystemClass *system_at(int i)
{
    for (size_t g = 0; g < sizeof groups / sizeof groups[0] && i >= 0; g++)
        for (int k = 0; groups[g][k]; k++)
            if (i-- == 0)
                return groups[g][k];
    return NULL;
}

const SystemClass *system_find(const char *name)
{
    const SystemClass *s;
    for (int i = 0; name && (s = system_at(i)); i++)
        if (strcmp(s->name, name) == 0)
            return s;
    return NULL;
}

int system_count(void)
{
    int n = 0;
    while (system_at(n))
        n++;
    return n;
}

int system_param_index(const SystemClass *sys, const char *name)
{
    for (int i = 0; name && i < sys->n_param; i++) {
        if (strcmp(sys->params[i].name, name) == 0)
            return i;
    }
    return -1;
}

int system_state_index(const SystemClass *sys, const char *name)
{
    for (int i = 0; name && i < sys->n_state; i++) {
        if (strcmp(sys->state[i].name, name) == 0)
            return i;
    }
    return -1;
}

void system_defaults(const SystemClass *sys, double *p)
{
    for (int i = 0; i < sys->n_param; i++)
        p[i] = sys->params[i].def;
}

int system_check_params(const SystemClass *sys, const double *p, char *err, size_t errsz)
{
    /* Each value against its own range (NaN fails both comparisons). */
    for (int i = 0; i < sys->n_param; i++) {
        const SysParam *sp = &sys->params[i];
        if (!(p[i] >= sp->min && p[i] <= sp->max)) {
            snprintf(err, errsz, "%s: parameter %s = %.10g is outside [%.10g, %.10g] %s", sys->name,
                     sp->name, p[i], sp->min, sp->max, sp->unit);
            return -1;
        }
    }
    /* Then the constraints between parameters, prefixed with the system's name. */
    if (sys->validate) {
        char msg[256] = "";
        if (sys->validate(sys, p, msg, sizeof msg) < 0) {
            snprintf(err, errsz, "%s: %s", sys->name, msg);
            return -1;
        }
    }
    return 0;
}

double system_energy_scale(const SystemClass *sys, const double *p, double t, const double *y,
                           int j, int v_first, int n_v, double floor)
{
    double d[64], y0[64];
    if (!sys->derived || sys->n_state > 64 || sys->n_derived > 64 || j >= sys->n_derived)
        return floor;
    sys->derived(sys, p, t, y, d);
    double E = d[j];
    /* the same state at rest: what is left is the potential */
    memcpy(y0, y, (size_t)sys->n_state * sizeof *y0);
    for (int i = v_first; i < v_first + n_v && i < sys->n_state; i++)
        y0[i] = 0.0;
    sys->derived(sys, p, t, y0, d);
    double V = d[j];
    return fmax(fmax(fabs(V), fabs(E - V)), floor);
}
