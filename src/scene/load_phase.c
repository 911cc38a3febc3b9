/* load_phase.c - the phase-portrait keys of a plot panel: arrows along the runs, the
 * system's equilibria (fixed_points), level sets of a quantity over the phase plane
 * (contours, levels) and the level through the saddles (separatrix). The figure draws them
 * (visual/phase.c, visual/phase_contours.c). */
#include "scene/loader.h"
#include "scene/values.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* The most automatic contour levels: more than about 40 lines fill a panel with grey. */
#define MAX_AUTO_LEVELS 40

/* Fail entry e of a panel whose system has not two state variables. */
static int needs_plane(Loader *L, IniEntry *e)
{
    const SystemClass *sys = L->s->sys;
    return loader_fail(L, e,
                       "needs a system of two state variables (a coordinate and its velocity); "
                       "%s has %d",
                       sys->name, sys->n_state);
}

/* Check that entry e (a tool that covers the phase plane) is on a plot of a system of two
 * state variables, and keep where it is for the figure's messages. */
static int plane_tool(Loader *L, IniEntry *e, ScenePanel *p)
{
    if (!p->plane_where[0])
        loader_where(L, e, p->plane_where, sizeof p->plane_where);
    if (p->kind != PANEL_PLOT)
        return loader_fail(L, e, "only a plot panel takes %s", e->key);
    if (L->s->sys->n_state != 2)
        return needs_plane(L, e);
    return 0;
}

/* "nullclines = yes" and "field = arrows | streamlines | no". */
static int load_flow_tools(Loader *L, int sec, ScenePanel *p)
{
    int rc = loader_bool(L, sec, "nullclines", &p->nullclines);
    IniEntry *e = loader_take(L, sec, "nullclines");
    if (!rc && p->nullclines)
        rc = plane_tool(L, e, p);
    if (rc || !(e = loader_take(L, sec, "field")))
        return rc;
    int b = values_bool(e->value);
    if (b < 0 && strcmp(e->value, "arrows") && strcmp(e->value, "streamlines"))
        return loader_fail(L, e, "expected arrows (or yes), streamlines or no, not '%s'", e->value);
    p->field = !strcmp(e->value, "streamlines") ? FIELD_STREAMLINES : b != 0 ? FIELD_ARROWS
                                                                           : FIELD_NONE;
    return p->field ? plane_tool(L, e, p) : 0;
}

/* "levels = N" (a count of automatic levels) or "levels = a, b, ..." (the levels). */
static int load_levels(Loader *L, int sec, ScenePanel *p)
{
    IniEntry *e = loader_take(L, sec, "levels");
    p->n_levels = 8;
    if (!e)
        return 0;
    if (!p->contours[0])
        return loader_fail(L, e, "levels needs contours (the quantity whose levels they are)");
    char items[SCENE_MAX_LEVELS][VALUES_ITEM_MAX];
    int n = values_split(e->value, items, SCENE_MAX_LEVELS);
    if (n < 1)
        return loader_fail(L, e, "expected a count or a list of at most %d levels",
                           SCENE_MAX_LEVELS);
    char w[320];
    loader_where(L, e, w, sizeof w);
    for (int i = 0; i < n; i++) {
        double v;
        int rc = scope_eval(L->s->scope, items[i], w, &v, L->err, L->errsz);
        if (rc < 0)
            return rc;
        if (!isfinite(v))
            return loader_fail(L, e, "level %d is not finite", i + 1);
        p->level[i] = v;
    }
    if (n == 1) { /* a count */
        double c = p->level[0];
        if (!(c >= 0 && c <= MAX_AUTO_LEVELS && c == floor(c)))
            return loader_fail(L, e,
                               "one value is a count of levels, a whole number from 0 to %d, "
                               "not %g (list two or more levels to give them)",
                               MAX_AUTO_LEVELS, c);
        p->n_levels = (int)c;
        return 0;
    }
    p->n_levels = -1, p->n_level_values = n;
    return 0;
}

/* "contours = yes | no | EXPR": the system's conserved quantity needs an invariants slot. */
static int load_contours(Loader *L, int sec, ScenePanel *p)
{
    IniEntry *e = loader_take(L, sec, "contours");
    if (!e)
        return 0;
    const SystemClass *sys = L->s->sys;
    int b = values_bool(e->value), rc;
    if (b == 0)
        return 0;
    if ((rc = plane_tool(L, e, p)))
        return rc;
    if (b == 1) {
        if (!sys->invariants)
            return loader_fail(L, e,
                               "%s has no conserved quantity to take; give the quantity "
                               "as an expression of its variables",
                               sys->name);
        snprintf(p->contours, sizeof p->contours, "yes");
        return 0;
    }
    return loader_var_expr(L, e, p->contours, sizeof p->contours);
}

/* "equilibria = NAME, FROM, TO": a diagram of the equilibria against system parameter NAME
 * swept from FROM to TO (a bifurcation diagram). The panel's y must hold the coordinate the
 * search looks over: its ylim. */
static int load_equilibria(Loader *L, int sec, ScenePanel *p)
{
    IniEntry *e = loader_take(L, sec, "equilibria");
    if (!e)
        return 0;
    int rc = plane_tool(L, e, p);
    if (rc)
        return rc;
    loader_where(L, e, p->plane_where, sizeof p->plane_where); /* the diagram's messages */
    char items[3][VALUES_ITEM_MAX];
    if (values_split(e->value, items, 3) != 3)
        return loader_fail(L, e, "expected PARAMETER, FROM, TO");
    const SystemClass *sys = L->s->sys;
    int k = system_param_index(sys, items[0]);
    if (k < 0)
        return loader_fail(L, e, "%s has no parameter '%s'", sys->name, items[0]);
    char w[320];
    loader_where(L, e, w, sizeof w);
    for (int i = 0; i < 2; i++)
        if ((rc = scope_eval(L->s->scope, items[1 + i], w, &p->sweep[i], L->err, L->errsz)) < 0)
            return rc;
    if (!(isfinite(p->sweep[0]) && isfinite(p->sweep[1]) && p->sweep[1] > p->sweep[0]))
        return loader_fail(L, e, "the range must be finite and rising, not %g to %g", p->sweep[0],
                           p->sweep[1]);
    if (!p->has_ylim)
        return loader_fail(L, e, "needs ylim: the range of the coordinate the search looks over");
    snprintf(p->sweep_param, sizeof p->sweep_param, "%.31s", items[0]); /* a parameter name */
    p->sweep_index = k;
    return 0;
}

/* "poincare = PERIOD[, FROM]": FROM defaults to the start; at most MAX_STROBES points. */
#define MAX_STROBES 20000
static int load_poincare(Loader *L, int sec, ScenePanel *p)
{
    IniEntry *e = loader_take(L, sec, "poincare");
    if (!e)
        return 0;
    if (p->kind != PANEL_PLOT)
        return loader_fail(L, e, "only a plot panel takes poincare");
    char items[2][VALUES_ITEM_MAX], w[320];
    int n = values_split(e->value, items, 2), rc;
    if (n < 1)
        return loader_fail(L, e, "expected PERIOD or PERIOD, FROM");
    loader_where(L, e, w, sizeof w);
    double v[2] = {0, L->s->t0};
    for (int i = 0; i < n; i++)
        if ((rc = scope_eval(L->s->scope, items[i], w, &v[i], L->err, L->errsz)) < 0)
            return rc;
    if (!(isfinite(v[0]) && v[0] > 0))
        return loader_fail(L, e, "the period must be a positive number of seconds, not %g", v[0]);
    if (!isfinite(v[1]) || v[1] < L->s->t0 || v[1] > L->s->t1)
        return loader_fail(L, e, "FROM must be inside the run's time, %g to %g s, not %g",
                           L->s->t0, L->s->t1, v[1]);
    if ((L->s->t1 - v[1]) / v[0] > MAX_STROBES)
        return loader_fail(L, e, "more than %d points: the period %g s is too short for %g s",
                           MAX_STROBES, v[0], L->s->t1 - v[1]);
    p->poincare[0] = v[0], p->poincare[1] = v[1];
    return 0;
}

int load_phase_tools(Loader *L, int sec, ScenePanel *p)
{
    int rc = loader_bool(L, sec, "arrows", &p->arrows);
    if (!rc)
        rc = loader_bool(L, sec, "fixed_points", &p->fixed_points);
    if (!rc)
        rc = load_contours(L, sec, p);
    if (!rc)
        rc = load_levels(L, sec, p);
    if (!rc)
        rc = loader_bool(L, sec, "level_labels", &p->level_labels);
    IniEntry *ll = rc ? NULL : loader_take(L, sec, "level_labels");
    if (ll && p->level_labels && !p->contours[0])
        return loader_fail(L, ll, "level_labels needs contours (the levels they label)");
    if (!rc)
        rc = load_flow_tools(L, sec, p);
    if (!rc)
        rc = load_equilibria(L, sec, p);
    if (!rc)
        rc = load_poincare(L, sec, p);
    if (rc)
        return rc;
    const char *which = p->arrows ? "arrows" : "fixed_points";
    if ((p->arrows || p->fixed_points) && p->kind != PANEL_PLOT)
        return loader_fail(L, loader_take(L, sec, which), "only a plot panel takes %s", which);
    if (p->fixed_points && L->s->sys->n_state != 2)
        return needs_plane(L, loader_take(L, sec, "fixed_points"));
    /* the separatrix: by default with contours; asked for alone, it is the one level drawn of
     * the system's conserved quantity. Any text but yes or no asks for it and is its legend
     * entry. */
    IniEntry *e = loader_take(L, sec, "separatrix");
    int sep = e ? values_bool(e->value) : -1;
    snprintf(p->separatrix_label, sizeof p->separatrix_label, "separatrix");
    if (e && sep < 0) {
        if (strlen(e->value) >= sizeof p->separatrix_label)
            return loader_fail(L, e, "a legend entry of at most %d bytes",
                               (int)sizeof p->separatrix_label - 1);
        snprintf(p->separatrix_label, sizeof p->separatrix_label, "%s", e->value);
        sep = 1;
    }
    p->separatrix = e ? sep : p->contours[0] ? 2 : 0;
    if (sep == 1 && !p->contours[0]) {
        if ((rc = plane_tool(L, e, p)))
            return rc;
        if (!L->s->sys->invariants)
            return loader_fail(L, e,
                               "%s has no conserved quantity whose saddle level to draw; give "
                               "contours = EXPR",
                               L->s->sys->name);
        snprintf(p->contours, sizeof p->contours, "yes");
        p->n_levels = 0;
    }
    return 0;
}
