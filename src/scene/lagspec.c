/* lagspec.c - reading the [lagrangian] section of a scene into a LagrangeSpec. */
#include "scene/lagspec.h"

#include "scene/values.h"

#include <errno.h>

_Static_assert(VALUES_ITEM_MAX == sizeof((LagSpecText *)0)->constraints[0],
               "a constraint holds one list item");
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int fail(const IniFile *f, const IniEntry *e, const char *msg, char *err, size_t errsz)
{
    if (e->line > 0)
        snprintf(err, errsz, "%s:%d: [lagrangian] %s: %s", f->path, e->line, e->key, msg);
    else
        snprintf(err, errsz, "%s: --set lagrangian.%s: %s", f->path, e->key, msg);
    return -EINVAL;
}

/* coords = a, b, ...: names, at most LAGRANGE_MAX_COORDS. */
static int read_coords(IniFile *f, IniEntry *e, LagrangeSpec *sp, LagSpecText *tx, char *err,
                       size_t errsz)
{
    char items[LAGRANGE_MAX_COORDS + 1][VALUES_ITEM_MAX];
    int n = values_split(e->value, items, LAGRANGE_MAX_COORDS);
    if (n < 1)
        return fail(f, e, "expected 1 to 8 comma-separated coordinate names", err, errsz);
    for (int i = 0; i < n; i++) {
        size_t len = strlen(items[i]);
        if (len == 0 || len > 30 ||
            strspn(items[i], "abcdefghijklmnopqrstuvwxyz"
                             "ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_") != len)
            return fail(f, e, "a coordinate name is letters, digits and _", err, errsz);
        snprintf(tx->coords[i], sizeof tx->coords[i], "%s", items[i]);
        sp->coords[i] = tx->coords[i];
    }
    sp->n_coords = n;
    return 0;
}

static int read_constraints(IniFile *f, IniEntry *e, LagrangeSpec *sp, LagSpecText *tx, char *err,
                            size_t errsz)
{
    char items[LAGRANGE_MAX_CONSTRAINTS + 1][VALUES_ITEM_MAX];
    int n = values_split(e->value, items, LAGRANGE_MAX_CONSTRAINTS);
    if (n < 1)
        return fail(f, e, "at most 4 comma-separated constraints f(q, t)", err, errsz);
    for (int i = 0; i < n; i++) {
        memcpy(tx->constraints[i], items[i], sizeof tx->constraints[i]); /* same size */
        sp->constraints[i] = tx->constraints[i];
    }
    sp->n_constraints = n;
    return 0;
}

/* Q_<coord> = expr */
static int read_force(IniFile *f, IniEntry *e, LagrangeSpec *sp, char *err, size_t errsz)
{
    for (int i = 0; i < sp->n_coords; i++)
        if (!strcmp(e->key + 2, sp->coords[i])) {
            sp->Q[i] = e->value;
            return 0;
        }
    return fail(f, e, "no coordinate of that name (see 'coords')", err, errsz);
}

/* The [params] names, in file order, as the spec's parameter list. */
static int read_params(IniFile *f, LagrangeSpec *sp, LagSpecText *tx, char *err, size_t errsz)
{
    int ps = inifile_find_section(f, "params"), n = 0;
    for (int i = 0; ps >= 0 && i < f->n_entries; i++)
        n += f->entries[i].section == ps;
    tx->params = calloc((size_t)n + 1, sizeof *tx->params);
    if (!tx->params) {
        snprintf(err, errsz, "out of memory");
        return -ENOMEM;
    }
    for (int i = 0; ps >= 0 && i < f->n_entries; i++)
        if (f->entries[i].section == ps)
            tx->params[sp->n_params++] = f->entries[i].key;
    sp->params = tx->params;
    return 0;
}

void lagspec_text_free(LagSpecText *tx)
{
    free(tx->params);
    tx->params = NULL;
}

int lagspec_from_ini(IniFile *f, LagrangeSpec *sp, LagSpecText *tx, char *err, size_t errsz)
{
    memset(sp, 0, sizeof *sp);
    tx->params = NULL;
    int sec = inifile_find_section(f, "lagrangian");
    if (sec < 0)
        return -ENOENT;
    IniEntry *c = inifile_find(f, sec, "coords");
    if (!c) {
        snprintf(err, errsz, "%s:%d: [lagrangian] needs 'coords'", f->path, f->sections[sec].line);
        return -EINVAL;
    }
    c->used = 1;
    int rc = read_coords(f, c, sp, tx, err, errsz);
    const IniEntry *eL = NULL, *eTV = NULL;
    for (int i = 0; !rc && i < f->n_entries; i++) {
        IniEntry *e = &f->entries[i];
        if (e->section != sec || e == c)
            continue;
        e->used = 1;
        if (!strcmp(e->key, "L"))
            sp->L = e->value, eL = e;
        else if (!strcmp(e->key, "T"))
            sp->T = e->value, eTV = eTV ? eTV : e;
        else if (!strcmp(e->key, "V"))
            sp->V = e->value, eTV = eTV ? eTV : e;
        else if (!strcmp(e->key, "constraints"))
            rc = read_constraints(f, e, sp, tx, err, errsz);
        else if (!strncmp(e->key, "Q_", 2))
            rc = read_force(f, e, sp, err, errsz);
        else {
            e->used = 0;
            rc = fail(f, e, "unknown key (coords, L, T, V, Q_<coord>, constraints)", err, errsz);
        }
    }
    /* L = T - V: given both ways, one of them would be ignored */
    if (!rc && eL && eTV) {
        char msg[160], at[32] = "given by --set";
        if (eTV->line > 0)
            snprintf(at, sizeof at, "on line %d", eTV->line);
        snprintf(msg, sizeof msg, "give L, or T and V, not both (%s is %s)", eTV->key, at);
        return fail(f, eL, msg, err, errsz);
    }
    if (!rc && !sp->L && !sp->T) {
        snprintf(err, errsz, "%s:%d: [lagrangian] needs L, or T and V", f->path,
                 f->sections[sec].line);
        rc = -EINVAL;
    }
    return rc ? rc : read_params(f, sp, tx, err, errsz);
}
