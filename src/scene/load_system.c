/* load_system.c - the [system], [params] and [initial] sections: the system, its parameters
 * (range-checked), the scene's own names and the initial state. */
#include "scene/loader.h"

#include "sim/lagsys.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

/* 1 when `name` is a name the scene may not redefine as a user parameter: a built-in, a
 * system parameter, a state or derived variable, or one of those with the _0 suffix (plot
 * expressions read them as the run's variables). */
static int reserved_name(const SystemClass *sys, const char *name)
{
    static const char *builtin[] = {"t", "pi", "deg"};
    char base[64];
    snprintf(base, sizeof base, "%s", name);
    size_t n = strlen(base);
    if (n > 2 && !strcmp(base + n - 2, "_0"))
        base[n - 2] = 0;
    for (int i = 0; i < 3; i++)
        if (!strcmp(name, builtin[i]))
            return 1;
    for (int j = 0; j < sys->n_derived; j++)
        if (!strcmp(base, sys->derived_vars[j].name))
            return 1;
    return system_param_index(sys, name) >= 0 || system_state_index(sys, base) >= 0;
}

int load_system(Loader *L)
{
    if (L->s->sys)
        return 0; /* built from [lagrangian]: its parameters are the [params] names */
    int sec = inifile_find_section(&L->ini, "system");
    IniEntry *e = loader_take(L, sec, "name");
    if (!e) {
        if (sec >= 0)
            return loader_sec_fail(L, sec, "needs a 'name' key (see 'mechanim list')");
        snprintf(L->err, L->errsz, "%s:1: [system] needs a 'name' key (see 'mechanim list')",
                 L->ini.path);
        return -EINVAL;
    }
    L->s->sys = system_find(e->value);
    if (!L->s->sys)
        return loader_fail(L, e, "unknown system '%s' (see 'mechanim list')", e->value);
    const SystemClass *sys = L->s->sys;
    for (int i = 0; i < sys->n_param; i++) {
        char w[128];
        snprintf(w, sizeof w, "%s: default of %s", L->ini.path, sys->params[i].name);
        if (scope_define_value(L->s->scope, sys->params[i].name, sys->params[i].def, w) < 0)
            return -ENOMEM;
    }
    for (int i = 0; i < L->ini.n_entries; i++) {
        IniEntry *p = &L->ini.entries[i];
        if (p->section != sec || p->used)
            continue;
        if (system_param_index(sys, p->key) < 0)
            return loader_fail(L, p, "unknown key: system '%s' has no parameter '%s'", sys->name,
                               p->key);
        int rc = loader_define(L, p);
        if (rc < 0)
            return rc;
    }
    return 0;
}

int load_params(Loader *L)
{
    int sec = inifile_find_section(&L->ini, "params");
    for (int i = 0; sec >= 0 && i < L->ini.n_entries; i++) {
        IniEntry *p = &L->ini.entries[i];
        if (p->section != sec)
            continue;
        if (!loader_valid_name(p->key) || strchr(p->key, '\''))
            return loader_fail(L, p, "'%s' is not a valid name", p->key);
        int lag_param = lagsys_model(L->s->sys) && system_param_index(L->s->sys, p->key) >= 0;
        if (!lag_param && reserved_name(L->s->sys, p->key))
            return loader_fail(L, p,
                               "'%s' is a system parameter, a state or derived variable (or one "
                               "with _0) or a built-in name: choose another name",
                               p->key);
        int rc = loader_define(L, p);
        if (rc < 0)
            return rc;
    }
    return 0;
}

int load_initial(Loader *L)
{
    int sec = inifile_find_section(&L->ini, "initial");
    for (int i = 0; sec >= 0 && i < L->ini.n_entries; i++) {
        IniEntry *p = &L->ini.entries[i];
        if (p->section != sec)
            continue;
        if (system_state_index(L->s->sys, p->key) < 0)
            return loader_fail(L, p, "unknown key: system '%s' has no state variable '%s'",
                               L->s->sys->name, p->key);
        int rc = loader_define(L, p);
        if (rc < 0)
            return rc;
    }
    return 0;
}

/* Evaluate every system parameter (range-checked) and every [params] name once in the base
 * scope, so a bad value is reported at its own line even when nothing uses it. */
int load_check_definitions(Loader *L)
{
    const SystemClass *sys = L->s->sys;
    for (int i = 0; i < sys->n_param; i++) {
        const SysParam *sp = &sys->params[i];
        double v;
        int rc = scope_get(L->s->scope, sp->name, &v, L->err, L->errsz);
        if (rc < 0)
            return rc;
        if (v < sp->min || v > sp->max)
            return loader_range_error(L, L->s->scope, sp, v);
    }
    int sec = inifile_find_section(&L->ini, "params");
    for (int i = 0; sec >= 0 && i < L->ini.n_entries; i++) {
        double v;
        IniEntry *e = &L->ini.entries[i];
        int rc = e->section == sec ? scope_get(L->s->scope, e->key, &v, L->err, L->errsz) : 0;
        if (rc < 0)
            return rc;
    }
    return 0;
}
