/* load_sweeps.c - [sweep.NAME] sections: a parameter varied over a range (and a second one
 * over a list, one curve per value), a run for each value, and what is measured of each run.
 * The runs' parameters and starts are resolved here, each from a copy of the scene's scope
 * with the two values defined, as a family's members are; pipeline/sweeps.c runs them. */
#include "scene/loader.h"
#include "scene/values.h"

#include "core/expr.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* "vary = NAME, FROM, TO": NAME must be a name the scope has (a system parameter or a
 * [params] name). */
static int load_vary(Loader *L, int sec, SceneSweep *sw)
{
    IniEntry *e = loader_take(L, sec, "vary");
    if (!e)
        return loader_sec_fail(L, sec, "needs 'vary = PARAMETER, FROM, TO'");
    char items[3][VALUES_ITEM_MAX], w[320];
    if (values_split(e->value, items, 3) != 3)
        return loader_fail(L, e, "expected PARAMETER, FROM, TO");
    if (!scope_has(L->s->scope, items[0]) || strlen(items[0]) >= sizeof sw->vary)
        return loader_fail(L, e, "unknown name '%s': not a parameter of '%s' or a [params] name",
                           items[0], L->s->sys->name);
    snprintf(sw->vary, sizeof sw->vary, "%s", items[0]);
    loader_where(L, e, w, sizeof w);
    for (int i = 0; i < 2; i++) {
        int rc = scope_eval(L->s->scope, items[1 + i], w, &sw->range[i], L->err, L->errsz);
        if (rc < 0)
            return rc;
    }
    if (!(isfinite(sw->range[0]) && isfinite(sw->range[1]) && sw->range[1] > sw->range[0]))
        return loader_fail(L, e, "the range must be finite and rising, not %g to %g",
                           sw->range[0], sw->range[1]);
    double count = 100;
    int rc = loader_num(L, sec, "count", &count);
    if (rc)
        return rc;
    if (!(count >= 2 && count <= SWEEP_MAX_POINTS && count == floor(count)))
        return loader_fail(L, loader_take(L, sec, "count"),
                           "count must be a whole number from 2 to %d, not %g", SWEEP_MAX_POINTS,
                           count);
    sw->count = (int)count;
    return 0;
}

typedef struct NameCheck {
    const SystemClass *sys;
    char bad[64];
} NameCheck;

/* Note a name the measured expression may not use: anything but t, a state or derived
 * variable (each run's own parameters would need its scope, which the pipeline has not). */
static void check_name(void *ctx, const char *name)
{
    NameCheck *nc = ctx;
    if (!loader_is_run_var(nc->sys, name) && !nc->bad[0])
        snprintf(nc->bad, sizeof nc->bad, "%s", name);
}

/* "measure = KIND of EXPR". */
static int load_measure(Loader *L, int sec, SceneSweep *sw)
{
    IniEntry *e = loader_take(L, sec, "measure");
    if (!e)
        return loader_sec_fail(L, sec, "needs 'measure = KIND of EXPR' (amplitude, max, min, "
                                       "mean, final, period or event)");
    const char *of = strstr(e->value, " of ");
    int kind = -1;
    for (int k = 0; of && k < MEASURE_COUNT; k++)
        if ((size_t)(of - e->value) == strlen(scene_measure_names[k]) &&
            !strncmp(e->value, scene_measure_names[k], (size_t)(of - e->value)))
            kind = k;
    if (kind < 0)
        return loader_fail(L, e,
                           "expected 'KIND of EXPR' with KIND amplitude, max, min, mean, final, "
                           "period or event, not '%s'",
                           e->value);
    sw->measure = (SweepMeasure)kind;
    sw->after = L->s->t0;
    int rc = loader_var_text(L, e, of + 4, sw->expr, sizeof sw->expr);
    Expr *x;
    char msg[128];
    NameCheck nc = {L->s->sys, ""};
    if (!rc && expr_parse(sw->expr, &x, msg, sizeof msg) == 0) {
        expr_names(x, check_name, &nc);
        expr_free(&x);
    }
    if (!rc && nc.bad[0])
        return loader_fail(L, e, "measures an expression of t, the state and derived variables; "
                                 "'%s' is none of them",
                           nc.bad);
    if (!rc)
        rc = loader_num(L, sec, "after", &sw->after);
    if (!rc && !(sw->after >= L->s->t0 && sw->after < L->s->t1))
        return loader_fail(L, loader_take(L, sec, "after"),
                           "after must be in [t0, t1) = [%g, %g) s, not %g", L->s->t0, L->s->t1,
                           sw->after);
    return rc;
}

/* "over = NAME, v1, v2, ...": the values are texts defined in each curve's scope. */
static int load_over(Loader *L, int sec, SceneSweep *sw, char items[][VALUES_ITEM_MAX])
{
    IniEntry *e = loader_take(L, sec, "over");
    sw->n_curves = 1;
    if (!e)
        return 0;
    char all[SWEEP_MAX_CURVES + 2][VALUES_ITEM_MAX];
    int n = values_split(e->value, all, SWEEP_MAX_CURVES + 1);
    if (n < 2)
        return loader_fail(L, e, "expected PARAMETER, v1[, v2, ...] (at most %d values)",
                           SWEEP_MAX_CURVES);
    if (!scope_has(L->s->scope, all[0]) || strlen(all[0]) >= sizeof sw->over)
        return loader_fail(L, e, "unknown name '%s': not a parameter of '%s' or a [params] name",
                           all[0], L->s->sys->name);
    if (!strcmp(all[0], sw->vary))
        return loader_fail(L, e, "'%s' is the parameter that vary varies", all[0]);
    snprintf(sw->over, sizeof sw->over, "%s", all[0]);
    for (int i = 1; i < n; i++)
        memcpy(items[i - 1], all[i], VALUES_ITEM_MAX);
    sw->n_curves = n - 1;
    return 0;
}

/* Resolve run k of curve j: its scope, parameters, start, x, and (k = 0) the curve's label. */
static int resolve_point(Loader *L, int sec, SceneSweep *sw, int j, int k, const char *over_value,
                         const char *label_tmpl)
{
    const SystemClass *sys = L->s->sys;
    char w[320], v[64];
    snprintf(w, sizeof w, "%s: [%s]", L->ini.path, L->ini.sections[sec].name);
    SceneMember m = {0};
    m.scope = scope_clone(L->s->scope);
    size_t at = (size_t)j * sw->count + k;
    m.params = &sw->params[at * sys->n_param];
    m.y0 = &sw->y0[at * sys->n_state];
    if (!m.scope)
        return -ENOMEM;
    double value = sw->range[0] + (sw->range[1] - sw->range[0]) * k / (sw->count - 1);
    snprintf(v, sizeof v, "%.17g", value);
    int rc = scope_define(m.scope, sw->vary, v, w, L->err, L->errsz);
    if (!rc && sw->over[0])
        rc = scope_define(m.scope, sw->over, over_value, w, L->err, L->errsz);
    if (!rc)
        rc = load_member_params(L, &m);
    if (!rc)
        rc = load_member_state(L, &m);
    IniEntry *ex = loader_take(L, sec, "x");
    if (!rc)
        rc = scope_eval(m.scope, ex ? ex->value : sw->vary, w, &sw->x[at], L->err, L->errsz);
    if (!rc && k == 0)
        rc = scene_format(m.scope, label_tmpl, L->ini.path, sw->label[j], sizeof sw->label[j],
                          L->err, L->errsz);
    scope_free(&m.scope);
    return rc;
}

int load_sweep(Loader *L, int sec, SceneSweep *sw)
{
    const SystemClass *sys = L->s->sys;
    memset(sw, 0, sizeof *sw);
    snprintf(sw->name, sizeof sw->name, "%s", loader_sub_name(L->ini.sections[sec].name));
    sw->style = (SceneStyle){.color = {0, 0, 0, 1}, .width = (float)L->look.family_width, .alpha = 1};
    char over[SWEEP_MAX_CURVES][VALUES_ITEM_MAX], label[160] = "";
    int rc = loader_panel_ref(L, sec, &sw->panel);
    if (!rc)
        rc = load_vary(L, sec, sw);
    if (!rc)
        rc = load_over(L, sec, sw, over);
    if (!rc)
        rc = load_measure(L, sec, sw);
    if (!rc)
        rc = loader_text(L, sec, "label", label, sizeof label);
    if (!rc)
        rc = loader_style(L, sec, &sw->style);
    IniEntry *ep = rc ? NULL : loader_take(L, sec, "peaks");
    if (ep) { /* yes, no, or the legend entry of the dots */
        int b = values_bool(ep->value);
        sw->peaks = b != 0;
        snprintf(sw->peaks_label, sizeof sw->peaks_label, "%s", b < 0 ? ep->value : "peak");
    }
    if (rc)
        return rc;
    if (L->s->panels[sw->panel].kind != PANEL_PLOT)
        return loader_fail(L, loader_take(L, sec, "panel"), "a sweep is drawn in a plot panel");
    IniEntry *ec = loader_take(L, sec, "color");
    for (int j = 0; j < sw->n_curves; j++)
        sw->color[j] = ec && strcmp(ec->value, "cycle") ? sw->style.color
                                                         : scene_cycle_color(L->s, j);
    size_t n = (size_t)sw->n_curves * sw->count;
    sw->x = calloc(n, sizeof *sw->x);
    sw->params = calloc(n * (size_t)sys->n_param + 1, sizeof *sw->params);
    sw->y0 = calloc(n * (size_t)sys->n_state + 1, sizeof *sw->y0);
    if (!sw->x || !sw->params || !sw->y0)
        return -ENOMEM;
    for (int j = 0; j < sw->n_curves; j++)
        for (int k = 0; k < sw->count; k++)
            if ((rc = resolve_point(L, sec, sw, j, k, over[j], label)) < 0)
                return rc;
    return 0;
}
