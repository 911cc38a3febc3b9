/* loader.c - what every section loader shares: messages with file:line, reading keys
 * (numbers, texts, flags, colours, lists), expressions over the run's variables, styles and
 * panel references. See scene/loader.h. */
#include "scene/loader.h"

#include "core/expr.h"
#include "scene/values.h"

#include <ctype.h>
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

/* "file:line: [section] key" (or "--set section.key") for messages about entry e. */
void loader_where(const Loader *L, const IniEntry *e, char *buf, size_t n)
{
    const char *sec = L->ini.sections[e->section].name;
    if (e->line > 0)
        snprintf(buf, n, "%s:%d: [%s] %s", L->ini.path, e->line, sec, e->key);
    else
        snprintf(buf, n, "%s: --set %s.%s", L->ini.path, sec, e->key);
}

int loader_fail(Loader *L, const IniEntry *e, const char *fmt, ...)
{
    char w[320], msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    loader_where(L, e, w, sizeof w);
    snprintf(L->err, L->errsz, "%s: %s", w, msg);
    return -EINVAL;
}

/* "file:line: [section] msg" for section index sec, or "file: [section] (made by --set) msg"
 * for a section that only --set options made. */
int loader_sec_fail(Loader *L, int sec, const char *fmt, ...)
{
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    const IniSection *S = &L->ini.sections[sec];
    if (S->line > 0)
        snprintf(L->err, L->errsz, "%s:%d: [%s] %s", L->ini.path, S->line, S->name, msg);
    else
        snprintf(L->err, L->errsz, "%s: [%s] (made by --set) %s", L->ini.path, S->name, msg);
    return -EINVAL;
}

/* The entry `key` of section `sec` (index), marked used; NULL when absent. */
IniEntry *loader_take(Loader *L, int sec, const char *key)
{
    IniEntry *e = sec >= 0 ? inifile_find(&L->ini, sec, key) : NULL;
    if (e)
        e->used = 1;
    return e;
}

/* Evaluate entry e as an expression in the base scope. */
int loader_eval(Loader *L, const IniEntry *e, double *v)
{
    char w[320];
    loader_where(L, e, w, sizeof w);
    return scope_eval(L->s->scope, e->value, w, v, L->err, L->errsz);
}

/* Optional number: *v keeps its default when the key is absent. */
int loader_num(Loader *L, int sec, const char *key, double *v)
{
    IniEntry *e = loader_take(L, sec, key);
    return e ? loader_eval(L, e, v) : 0;
}

int loader_text(Loader *L, int sec, const char *key, char *buf, size_t n)
{
    IniEntry *e = loader_take(L, sec, key);
    if (!e)
        return 0;
    if (strlen(e->value) >= n)
        return loader_fail(L, e, "value too long (at most %zu characters)", n - 1);
    strcpy(buf, e->value);
    return 0;
}

int loader_bool(Loader *L, int sec, const char *key, int *v)
{
    IniEntry *e = loader_take(L, sec, key);
    if (!e)
        return 0;
    int b = values_bool(e->value);
    if (b < 0)
        return loader_fail(L, e, "expected yes or no, not '%s'", e->value);
    *v = b;
    return 0;
}

int loader_choice(Loader *L, int sec, const char *key, const char *const *names, int *v)
{
    IniEntry *e = loader_take(L, sec, key);
    if (!e)
        return 0;
    int n = 0;
    for (; names[n]; n++)
        if (!strcmp(e->value, names[n])) {
            *v = n;
            return 0;
        }
    char list[256] = "";
    size_t len = 0;
    for (int i = 0; i < n && len < sizeof list; i++)
        len += (size_t)snprintf(list + len, sizeof list - len, "%s%s",
                                i == 0 ? "" : i == n - 1 ? " or " : ", ", names[i]);
    return loader_fail(L, e, "expected %s, not '%s'", list, e->value);
}

int loader_color(Loader *L, int sec, const char *key, Color *c)
{
    IniEntry *e = loader_take(L, sec, key);
    if (e && values_color(e->value, c) < 0)
        return loader_fail(L, e, "unknown colour '%s' (a palette name, C0..C7 or #rrggbb)",
                           e->value);
    return 0;
}

/* Entry e's n comma-separated items, evaluated in the base scope into v. */
static int eval_items(Loader *L, IniEntry *e, char items[][VALUES_ITEM_MAX], double *v, int n)
{
    char w[320];
    loader_where(L, e, w, sizeof w);
    for (int i = 0; i < n; i++) {
        int rc = scope_eval(L->s->scope, items[i], w, &v[i], L->err, L->errsz);
        if (rc < 0)
            return rc;
    }
    return 0;
}

int loader_numbers(Loader *L, int sec, const char *key, double *v, int n, int *present)
{
    IniEntry *e = loader_take(L, sec, key);
    if (present)
        *present = e != NULL;
    if (!e)
        return 0;
    char items[8][VALUES_ITEM_MAX];
    if (values_split(e->value, items, 8) != n)
        return loader_fail(L, e, "expected %d comma-separated values", n);
    return eval_items(L, e, items, v, n);
}

int loader_number_list(Loader *L, int sec, const char *key, double *v, int max, int *n)
{
    IniEntry *e = loader_take(L, sec, key);
    *n = 0;
    if (!e)
        return 0;
    char items[16][VALUES_ITEM_MAX];
    int k = values_split(e->value, items, 16);
    if (k < 1 || k > max)
        return loader_fail(L, e, "expected 1 to %d comma-separated values", max);
    *n = k;
    return eval_items(L, e, items, v, k);
}

/* Section name "kind.name" -> name part (or "" when there is no dot). */
const char *loader_sub_name(const char *section)
{
    const char *dot = strchr(section, '.');
    return dot ? dot + 1 : "";
}

int loader_valid_name(const char *s)
{
    if (!isalpha((unsigned char)*s) && *s != '_')
        return 0;
    for (; *s && *s != '\''; s++)
        if (!isalnum((unsigned char)*s) && *s != '_')
            return 0;
    return strspn(s, "'") == strlen(s); /* a velocity x' of a Lagrangian coordinate */
}

/* Define an entry's value under its key in the base scope. */
int loader_define(Loader *L, IniEntry *e)
{
    char w[320];
    loader_where(L, e, w, sizeof w);
    e->used = 1;
    return scope_define(L->s->scope, e->key, e->value, w, L->err, L->errsz);
}

/* "mark_events = yes" (the system's terminal events: a landing), "no", or a list of the
 * system's event names (theta_max, theta_min): a mask of event indices into *mask. */
static int load_mark_events(Loader *L, int sec, unsigned *mask)
{
    IniEntry *e = loader_take(L, sec, "mark_events");
    if (!e)
        return 0;
    const SystemClass *sys = L->s->sys;
    int n_event = sys ? sys->n_event : 0, b = values_bool(e->value);
    if (b >= 0) {
        *mask = 0;
        for (int k = 0; b && k < n_event && k < 32; k++)
            if (sys->event_defs[k].terminal)
                *mask |= 1u << k;
        return 0;
    }
    char items[16][VALUES_ITEM_MAX], names[320] = "";
    int n = values_split(e->value, items, 16);
    for (int k = 0; k < n_event; k++)
        snprintf(names + strlen(names), sizeof names - strlen(names), "%s%s", k ? ", " : "",
                 sys->event_defs[k].name);
    *mask = 0;
    for (int i = 0; i < n; i++) {
        int k = 0;
        while (k < n_event && strcmp(items[i], sys->event_defs[k].name))
            k++;
        if (k == n_event || k >= 32)
            return loader_fail(L, e, "expected yes, no or event names (%s), not '%s'",
                               n_event ? names : "this system has none", items[i]);
        *mask |= 1u << k;
    }
    return n < 1 ? loader_fail(L, e, "expected yes, no or event names") : 0;
}

int loader_style(Loader *L, int sec, SceneStyle *st)
{
    double width = st->width, alpha = st->alpha, dash[2] = {0, 0};
    int has_dash = 0, rc = 0;
    IniEntry *e = loader_take(L, sec, "color");
    if (e && strchr(e->value, ','))
        e = NULL; /* a list of colours: load_family_colors */
    if (e && !strcmp(e->value, "cycle"))
        st->cycle = 1;
    else if (e && values_color(e->value, &st->color) < 0)
        return loader_fail(L, e, "unknown colour '%s' (a palette name, C0..C7, #rrggbb or cycle)",
                           e->value);
    else if (e)
        st->cycle = 0;
    if (!rc)
        rc = loader_num(L, sec, "width", &width);
    if (!rc)
        rc = loader_num(L, sec, "opacity", &alpha);
    if (!rc)
        rc = loader_numbers(L, sec, "dash", dash, 2, &has_dash);
    if (!rc)
        rc = loader_bool(L, sec, "marker", &st->marker);
    if (!rc)
        rc = load_mark_events(L, sec, &st->mark_events);
    if (!rc)
        rc = loader_bool(L, sec, "mark_start", &st->mark_start);
    if (!rc)
        rc = loader_bool(L, sec, "mark_end", &st->mark_end);
    if (rc)
        return rc;
    if ((e = loader_take(L, sec, "width")) && (width <= 0 || width > 50))
        return loader_fail(L, e, "width must be in (0, 50] px, not %g", width);
    if ((e = loader_take(L, sec, "opacity")) && (alpha < 0 || alpha > 1))
        return loader_fail(L, e, "opacity must be in [0, 1], not %g", alpha);
    if (has_dash && (dash[0] < 0 || dash[1] < 0))
        return loader_fail(L, loader_take(L, sec, "dash"), "dash lengths must not be negative");
    st->width = (float)width, st->alpha = (float)alpha;
    st->dash_on = (float)dash[0], st->dash_off = (float)dash[1];
    return 0;
}

/* Names an axis or position expression may use: t, state, derived, their _0 values, scope. */
typedef struct VarCheck {
    const Scene *s;
} VarCheck;

static int var_known(void *ctx, const char *name)
{
    const Scene *s = ((VarCheck *)ctx)->s;
    const SystemClass *sys = s->sys;
    char base[64];
    snprintf(base, sizeof base, "%s", name);
    size_t n = strlen(base);
    if (n > 2 && !strcmp(base + n - 2, "_0"))
        base[n - 2] = 0;
    if (!strcmp(name, "t") || scope_has(s->scope, name))
        return 0;
    if (system_state_index(sys, base) >= 0)
        return 0;
    for (int i = 0; i < sys->n_derived; i++)
        if (!strcmp(sys->derived_vars[i].name, base))
            return 0;
    return -1;
}

/* Check that `text` (from entry e) is an expression over the run's variables; copy it. */
int loader_var_text(Loader *L, IniEntry *e, const char *text, char *buf, size_t n)
{
    Expr *x;
    char msg[256];
    if (strlen(text) >= n)
        return loader_fail(L, e, "expression too long");
    if (expr_parse(text, &x, msg, sizeof msg) < 0)
        return loader_fail(L, e, "bad expression '%s': %s", text, msg);
    VarCheck vc = {L->s};
    int rc = expr_bind(x, var_known, &vc, msg, sizeof msg);
    expr_free(&x);
    if (rc < 0)
        return loader_fail(L, e, "%s (names: t, parameters, state and derived variables, NAME_0)",
                           msg);
    strcpy(buf, text);
    return 0;
}

/* Check that entry e holds an expression over the run's variables; copy it to buf. */
int loader_var_expr(Loader *L, IniEntry *e, char *buf, size_t n)
{
    return loader_var_text(L, e, e->value, buf, n);
}

int loader_opt_var_expr(Loader *L, int sec, const char *key, char *buf, size_t n)
{
    IniEntry *e = loader_take(L, sec, key);
    return e ? loader_var_expr(L, e, buf, n) : 0;
}

static int find_panel(const Scene *s, const char *name)
{
    for (int i = 0; i < s->n_panels; i++)
        if (!strcmp(s->panels[i].name, name))
            return i;
    return -1;
}

/* The panel named by entry "panel = NAME" of section sec. */
int loader_panel_ref(Loader *L, int sec, int *panel)
{
    IniEntry *e = loader_take(L, sec, "panel");
    *panel = e ? find_panel(L->s, e->value) : (L->s->n_panels == 1 ? 0 : -1);
    if (*panel >= 0)
        return 0;
    if (e)
        return loader_fail(L, e, "no [panel.%s] section", e->value);
    return loader_sec_fail(L, sec, "needs 'panel = NAME'");
}

/* "file:line: [system] beta: beta = 95 deg is out of range [-85.9, 85.9] deg" */
int loader_range_error(Loader *L, Scope *sc, const SysParam *sp, double v)
{
    int ang = !strcmp(sp->unit, "rad");
    double k = ang ? 180 / 3.14159265358979323846 : 1;
    snprintf(L->err, L->errsz, "%s: %s = %g%s is out of range [%g, %g]%s",
             scope_where(sc, sp->name), sp->name, v * k, ang ? " deg" : "", sp->min * k,
             sp->max * k, ang ? " deg" : "");
    return -ERANGE;
}

int loader_families(Loader *L, IniEntry *e, int *mask, int *count)
{
    char items[SCENE_MAX_FAMILIES + 1][VALUES_ITEM_MAX];
    int n = values_split(e->value, items, SCENE_MAX_FAMILIES);
    if (n < 0)
        return loader_fail(L, e, "more than %d families", SCENE_MAX_FAMILIES);
    *mask = 0, *count = n;
    for (int i = 0; i < n; i++) {
        int f = -1;
        for (int k = 0; k < L->s->n_families; k++)
            if (!strcmp(L->s->families[k].name, items[i]))
                f = k;
        if (f < 0)
            return loader_fail(L, e, "no [family.%s] section", items[i]);
        *mask |= 1 << f;
    }
    return 0;
}

int loader_is_run_var(const SystemClass *sys, const char *name)
{
    char base[64];
    snprintf(base, sizeof base, "%s", name);
    size_t n = strlen(base);
    if (n > 2 && !strcmp(base + n - 2, "_0"))
        return 0; /* initial values are constants of the run */
    if (!strcmp(name, "t") || system_state_index(sys, base) >= 0)
        return 1;
    for (int j = 0; j < sys->n_derived; j++)
        if (!strcmp(sys->derived_vars[j].name, base))
            return 1;
    return 0;
}
