/* load_families.c - [family.NAME] sections: groups of runs whose parameters or initial values
 * are lists, each member with its own scope, colour and label. */
#include "scene/loader.h"

#include "scene/values.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const family_keys[] = {"color",       "width",      "opacity", "dash",
                                          "marker",      "mark_events", "mark_start", "mark_end", "label",
                                          "legend",      NULL};

static int is_family_key(const char *k)
{
    for (int i = 0; family_keys[i]; i++)
        if (!strcmp(k, family_keys[i]))
            return 1;
    return 0;
}

/* Apply item j of every varying key of family section `sec` to scope `sc`. */
static int apply_family_values(Loader *L, int sec, int j, Scope *sc)
{
    for (int i = 0; i < L->ini.n_entries; i++) {
        IniEntry *e = &L->ini.entries[i];
        if (e->section != sec || is_family_key(e->key))
            continue;
        char items[LOADER_MAX_LIST][VALUES_ITEM_MAX], w[340];
        int n = values_split(e->value, items, LOADER_MAX_LIST);
        loader_where(L, e, w, sizeof w);
        char wj[360];
        snprintf(wj, sizeof wj, "%s (item %d)", w, (n == 1 ? 0 : j) + 1);
        int rc = scope_define(sc, e->key, items[n == 1 ? 0 : j], wj, L->err, L->errsz);
        if (rc < 0)
            return rc;
    }
    return 0;
}

/* Number of members of family section `sec`: the length of its lists (1-item lists repeat). */
static int family_size(Loader *L, int sec)
{
    int n = 1;
    for (int i = 0; i < L->ini.n_entries; i++) {
        IniEntry *e = &L->ini.entries[i];
        if (e->section != sec || is_family_key(e->key))
            continue;
        e->used = 1;
        if (!loader_valid_name(e->key) || !strcmp(e->key, "t"))
            return loader_fail(
                L, e, "unknown key '%s' (a family varies parameters or initial values)", e->key);
        if (!scope_has(L->s->scope, e->key) && system_state_index(L->s->sys, e->key) < 0)
            return loader_fail(L, e,
                               "unknown name '%s': not a parameter of '%s', a [params] name or "
                               "a state variable",
                               e->key, L->s->sys->name);
        char items[LOADER_MAX_LIST][VALUES_ITEM_MAX];
        int k = values_split(e->value, items, LOADER_MAX_LIST);
        if (k < 0)
            return loader_fail(L, e, "more than %d values", LOADER_MAX_LIST);
        if (k > 1 && n > 1 && k != n)
            return loader_fail(L, e, "%d values, but another key of this family has %d", k, n);
        if (k > n)
            n = k;
    }
    return n;
}

/* Evaluate the member's system parameters and check their ranges. */
int load_member_params(Loader *L, SceneMember *m)
{
    const SystemClass *sys = L->s->sys;
    char msg[256];
    for (int i = 0; i < sys->n_param; i++) {
        const SysParam *sp = &sys->params[i];
        int rc = scope_get(m->scope, sp->name, &m->params[i], L->err, L->errsz);
        if (rc < 0)
            return rc;
        double v = m->params[i];
        if (v < sp->min || v > sp->max)
            return loader_range_error(L, m->scope, sp, v);
    }
    if (system_check_params(sys, m->params, msg, sizeof msg) < 0) {
        snprintf(L->err, L->errsz, "%s: %s", L->ini.path, msg);
        return -ERANGE;
    }
    return 0;
}

/* Evaluate the member's initial state: scene values, else the system's default state. */
int load_member_state(Loader *L, SceneMember *m)
{
    const SystemClass *sys = L->s->sys;
    int given[64] = {0};
    if (sys->init)
        sys->init(sys, m->params, m->y0);
    for (int i = 0; i < sys->n_state; i++) {
        const char *name = sys->state[i].name;
        if (i < 64)
            given[i] = scope_has(m->scope, name);
        if (scope_has(m->scope, name)) {
            int rc = scope_get(m->scope, name, &m->y0[i], L->err, L->errsz);
            if (rc < 0)
                return rc;
        } else if (!sys->init && L->model_only) {
            /* a generic trial state: nonzero, distinct values, where a mass matrix singular
             * only at special points (r = 0) is regular */
            m->y0[i] = 0.3 + 0.17 * i;
            L->no_start = 1;
        } else if (!sys->init) {
            snprintf(L->err, L->errsz, "%s: [initial] needs a value for '%s'", L->ini.path, name);
            return -EINVAL;
        } else {
            char w[96];
            snprintf(w, sizeof w, "%s: default initial %s", L->ini.path, name);
            scope_define_value(m->scope, name, m->y0[i], w);
        }
    }
    if (sys->settle && sys->n_state <= 64)
        sys->settle(sys, m->params, m->y0, given);
    return 0;
}

static int add_member(Loader *L, int fam, int index, int sec, const char *label_tmpl)
{
    Scene *s = L->s;
    if (s->n_members == SCENE_MAX_MEMBERS) {
        snprintf(L->err, L->errsz, "%s: more than %d runs in all families", L->ini.path,
                 SCENE_MAX_MEMBERS);
        return -EINVAL;
    }
    SceneMember *m = &s->members[s->n_members++];
    m->family = fam, m->index = index;
    m->scope = scope_clone(s->scope);
    m->params = calloc((size_t)s->sys->n_param + 1, sizeof(double));
    m->y0 = calloc((size_t)s->sys->n_state + 1, sizeof(double));
    if (!m->scope || !m->params || !m->y0)
        return -ENOMEM;
    int rc = sec >= 0 ? apply_family_values(L, sec, index, m->scope) : 0;
    if (!rc)
        rc = load_member_params(L, m);
    if (!rc)
        rc = load_member_state(L, m);
    if (!rc)
        rc = scene_format(m->scope, label_tmpl, L->ini.path, m->label, sizeof m->label, L->err,
                          L->errsz);
    const SceneFamily *f = &s->families[fam];
    m->color = f->n_colors      ? f->colors[index]
               : f->style.cycle ? scene_cycle_color(s, s->n_members - 1)
                                : f->style.color;
    return rc;
}

/* "color = blue, orange, ...": one colour per member. */
static int load_family_colors(Loader *L, int sec, SceneFamily *f)
{
    IniEntry *e = loader_take(L, sec, "color");
    if (!e || !strchr(e->value, ','))
        return 0;
    char items[SCENE_MAX_MEMBERS][VALUES_ITEM_MAX];
    int n = values_split(e->value, items, SCENE_MAX_MEMBERS);
    if (n < 0)
        return loader_fail(L, e, "too many colours");
    for (int i = 0; i < n; i++)
        if (values_color(items[i], &f->colors[i]) < 0)
            return loader_fail(L, e, "unknown colour '%s' (a palette name, C0..C7 or #rrggbb)",
                               items[i]);
    f->n_colors = n;
    return 0;
}

int load_families(Loader *L)
{
    Scene *s = L->s;
    for (int sec = 0; sec < L->ini.n_sections; sec++) {
        const char *name = L->ini.sections[sec].name;
        if (strncmp(name, "family.", 7))
            continue;
        if (s->n_families == SCENE_MAX_FAMILIES) {
            return loader_sec_fail(L, sec, "is one family too many (at most %d)",
                                   SCENE_MAX_FAMILIES);
        }
        SceneFamily *f = &s->families[s->n_families++];
        snprintf(f->name, sizeof f->name, "%s", loader_sub_name(name));
        f->style = (SceneStyle){.color = scene_cycle_color(s, s->n_families - 1),
                                .width = (float)L->look.family_width,
                                .alpha = 1};
        int rc = loader_style(L, sec, &f->style);
        if (!rc)
            rc = load_family_colors(L, sec, f);
        if (!rc)
            rc = loader_text(L, sec, "label", f->label, sizeof f->label);
        IniEntry *e = loader_take(L, sec, "legend");
        if (!rc && e) {
            if (!strcmp(e->value, "once"))
                f->legend_once = 1;
            else if (!strcmp(e->value, "each"))
                f->legend_once = 0;
            else
                return loader_fail(L, e, "expected once or each, not '%s'", e->value);
        }
        int n = rc ? rc : family_size(L, sec);
        if (n < 0)
            return n;
        if (f->n_colors && f->n_colors != n)
            return loader_fail(L, loader_take(L, sec, "color"), "%d colours for %d runs",
                               f->n_colors, n);
        f->n_members = n;
        for (int j = 0; j < n; j++)
            if ((rc = add_member(L, s->n_families - 1, j, sec, f->label)) < 0)
                return rc;
    }
    if (s->n_families == 0) {
        SceneFamily *f = &s->families[s->n_families++];
        strcpy(f->name, "run");
        f->style = (SceneStyle){.color = scene_cycle_color(s, 0),
                                .width = (float)L->look.family_width,
                                .alpha = 1,
                                .marker = 1};
        f->n_members = 1;
        return add_member(L, 0, 0, -1, "");
    }
    return 0;
}
