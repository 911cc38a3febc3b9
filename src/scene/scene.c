/* scene.c - compile a scene file (INI) into the immutable Scene model of scene.h.
 * Each section has one loader function; every key read is marked used, and any key or section
 * left unread at the end is reported as unknown with its file:line. */
#include "scene/scene.h"

#include "core/expr.h"
#include "core/exprfmt.h" /* exprfmt_number_spec: the formats of {expr:fmt} fields */
#include "scene/lagspec.h"
#include "scene/values.h"
#include "sim/lagsys.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_LIST 64

/* Loader state: the file being compiled, the scene being built, and the error buffer. */
typedef struct Loader {
    IniFile ini;
    Scene *s;
    char *err;
    size_t errsz;
    int model_only; /* scene_load_model: a missing initial value is no error... */
    int no_start;   /* ...and the runs' starts are checked at a trial state instead */
} Loader;

/* --- small helpers ------------------------------------------------------------------------- */

/* "file:line: [section] key" (or "--set section.key") for messages about entry e. */
static void where(const Loader *L, const IniEntry *e, char *buf, size_t n)
{
    const char *sec = L->ini.sections[e->section].name;
    if (e->line > 0)
        snprintf(buf, n, "%s:%d: [%s] %s", L->ini.path, e->line, sec, e->key);
    else
        snprintf(buf, n, "%s: --set %s.%s", L->ini.path, sec, e->key);
}

static int fail(Loader *L, const IniEntry *e, const char *fmt, ...)
{
    char w[320], msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    where(L, e, w, sizeof w);
    snprintf(L->err, L->errsz, "%s: %s", w, msg);
    return -EINVAL;
}

/* "file:line: [section] msg" for section index sec, or "file: [section] (made by --set) msg"
 * for a section that only --set options made. */
static int sec_fail(Loader *L, int sec, const char *fmt, ...)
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
static IniEntry *take(Loader *L, int sec, const char *key)
{
    IniEntry *e = sec >= 0 ? ini_find(&L->ini, sec, key) : NULL;
    if (e)
        e->used = 1;
    return e;
}

/* Evaluate entry e as an expression in the base scope. */
static int eval_entry(Loader *L, const IniEntry *e, double *v)
{
    char w[320];
    where(L, e, w, sizeof w);
    return scope_eval(L->s->scope, e->value, w, v, L->err, L->errsz);
}

/* Optional number: *v keeps its default when the key is absent. */
static int opt_num(Loader *L, int sec, const char *key, double *v)
{
    IniEntry *e = take(L, sec, key);
    return e ? eval_entry(L, e, v) : 0;
}

static int opt_text(Loader *L, int sec, const char *key, char *buf, size_t n)
{
    IniEntry *e = take(L, sec, key);
    if (!e)
        return 0;
    if (strlen(e->value) >= n)
        return fail(L, e, "value too long (at most %zu characters)", n - 1);
    strcpy(buf, e->value);
    return 0;
}

static int opt_bool(Loader *L, int sec, const char *key, int *v)
{
    IniEntry *e = take(L, sec, key);
    if (!e)
        return 0;
    int b = values_bool(e->value);
    if (b < 0)
        return fail(L, e, "expected yes or no, not '%s'", e->value);
    *v = b;
    return 0;
}

static int opt_color(Loader *L, int sec, const char *key, Color *c)
{
    IniEntry *e = take(L, sec, key);
    if (e && values_color(e->value, c) < 0)
        return fail(L, e, "unknown colour '%s' (a palette name, C0..C7 or #rrggbb)", e->value);
    return 0;
}

/* A list of n numbers "a, b[, ...]" evaluated in the base scope. */
static int opt_numbers(Loader *L, int sec, const char *key, double *v, int n, int *present)
{
    IniEntry *e = take(L, sec, key);
    if (present)
        *present = e != NULL;
    if (!e)
        return 0;
    char items[8][VALUES_ITEM_MAX];
    if (values_split(e->value, items, 8) != n)
        return fail(L, e, "expected %d comma-separated values", n);
    char w[320];
    where(L, e, w, sizeof w);
    for (int i = 0; i < n; i++) {
        int rc = scope_eval(L->s->scope, items[i], w, &v[i], L->err, L->errsz);
        if (rc < 0)
            return rc;
    }
    return 0;
}

/* Section name "kind.name" -> name part (or "" when there is no dot). */
static const char *sub_name(const char *section)
{
    const char *dot = strchr(section, '.');
    return dot ? dot + 1 : "";
}

/* --- [scene] ------------------------------------------------------------------------------- */

static int load_scene_section(Loader *L)
{
    Scene *s = L->s;
    int sec = ini_find_section(&L->ini, "scene");
    IniEntry *e = take(L, sec, "size");
    s->width = 1280, s->height = 720;
    if (e && values_size(e->value, &s->width, &s->height) < 0)
        return fail(L, e, "expected WIDTHxHEIGHT, e.g. 1280x720, not '%s'", e->value);
    strcpy(s->output, "png");
    e = take(L, sec, "output");
    if (e) {
        static const char *kinds[] = {"png", "mp4", "webm", "gif", "frames"};
        int ok = 0;
        for (int i = 0; i < 5; i++)
            ok |= !strcmp(e->value, kinds[i]);
        if (!ok)
            return fail(L, e, "expected png, mp4, webm, gif or frames, not '%s'", e->value);
        strcpy(s->output, e->value);
    }
    s->background = (Color){1, 1, 1, 1};
    double fs = 16;
    int rc = opt_text(L, sec, "title", s->title, sizeof s->title);
    if (!rc)
        rc = opt_color(L, sec, "background", &s->background);
    if (!rc)
        rc = opt_num(L, sec, "font_size", &fs);
    if (!rc && (e = take(L, sec, "font_size")) && (fs < 4 || fs > 200))
        return fail(L, e, "font size %g px is out of range [4, 200]", fs);
    s->font_size = (float)fs;
    return rc;
}

/* --- [system], [params], [initial] ---------------------------------------------------------- */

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

static int valid_identifier(const char *s)
{
    if (!isalpha((unsigned char)*s) && *s != '_')
        return 0;
    for (; *s && *s != '\''; s++)
        if (!isalnum((unsigned char)*s) && *s != '_')
            return 0;
    return strspn(s, "'") == strlen(s); /* a velocity x' of a Lagrangian coordinate */
}

/* Define an entry's value under its key in the base scope. */
static int define_entry(Loader *L, IniEntry *e)
{
    char w[320];
    where(L, e, w, sizeof w);
    e->used = 1;
    return scope_define(L->s->scope, e->key, e->value, w, L->err, L->errsz);
}

/* A [lagrangian] section instead of [system]: derive the equations and make the system. */
static int load_lagrangian(Loader *L)
{
    LagrangeSpec spec;
    LagSpecText text;
    char msg[768];
    int rc = lagspec_from_ini(&L->ini, &spec, &text, msg, sizeof msg);
    if (rc == -ENOENT)
        return 0;
    if (rc == 0 && ini_find_section(&L->ini, "system") >= 0) {
        snprintf(L->err, L->errsz, "%s:%d: a scene has [system] or [lagrangian], not both",
                 L->ini.path, L->ini.sections[ini_find_section(&L->ini, "system")].line);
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
static int check_lagrangian_start(Loader *L)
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

static int load_system(Loader *L)
{
    if (L->s->sys)
        return 0; /* built from [lagrangian]: its parameters are the [params] names */
    int sec = ini_find_section(&L->ini, "system");
    IniEntry *e = take(L, sec, "name");
    if (!e) {
        if (sec >= 0)
            return sec_fail(L, sec, "needs a 'name' key (see 'mechanim list')");
        snprintf(L->err, L->errsz, "%s:1: [system] needs a 'name' key (see 'mechanim list')",
                 L->ini.path);
        return -EINVAL;
    }
    L->s->sys = system_find(e->value);
    if (!L->s->sys)
        return fail(L, e, "unknown system '%s' (see 'mechanim list')", e->value);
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
            return fail(L, p, "unknown key: system '%s' has no parameter '%s'", sys->name, p->key);
        int rc = define_entry(L, p);
        if (rc < 0)
            return rc;
    }
    return 0;
}

static int load_params(Loader *L)
{
    int sec = ini_find_section(&L->ini, "params");
    for (int i = 0; sec >= 0 && i < L->ini.n_entries; i++) {
        IniEntry *p = &L->ini.entries[i];
        if (p->section != sec)
            continue;
        if (!valid_identifier(p->key) || strchr(p->key, '\''))
            return fail(L, p, "'%s' is not a valid name", p->key);
        int lag_param = lagsys_model(L->s->sys) && system_param_index(L->s->sys, p->key) >= 0;
        if (!lag_param && reserved_name(L->s->sys, p->key))
            return fail(L, p,
                        "'%s' is a system parameter, a state or derived variable (or one "
                        "with _0) or a built-in name: choose another name",
                        p->key);
        int rc = define_entry(L, p);
        if (rc < 0)
            return rc;
    }
    return 0;
}

static int load_initial(Loader *L)
{
    int sec = ini_find_section(&L->ini, "initial");
    for (int i = 0; sec >= 0 && i < L->ini.n_entries; i++) {
        IniEntry *p = &L->ini.entries[i];
        if (p->section != sec)
            continue;
        if (system_state_index(L->s->sys, p->key) < 0)
            return fail(L, p, "unknown key: system '%s' has no state variable '%s'",
                        L->s->sys->name, p->key);
        int rc = define_entry(L, p);
        if (rc < 0)
            return rc;
    }
    return 0;
}

/* "file:line: [system] beta: beta = 95 deg is out of range [-85.9, 85.9] deg" */
static int range_error(Loader *L, Scope *sc, const SysParam *sp, double v)
{
    int ang = !strcmp(sp->unit, "rad");
    double k = ang ? 180 / 3.14159265358979323846 : 1;
    snprintf(L->err, L->errsz, "%s: %s = %g%s is out of range [%g, %g]%s",
             scope_where(sc, sp->name), sp->name, v * k, ang ? " deg" : "", sp->min * k,
             sp->max * k, ang ? " deg" : "");
    return -ERANGE;
}

/* Evaluate every system parameter (range-checked) and every [params] name once in the base
 * scope, so a bad value is reported at its own line even when nothing uses it. */
static int check_definitions(Loader *L)
{
    const SystemClass *sys = L->s->sys;
    for (int i = 0; i < sys->n_param; i++) {
        const SysParam *sp = &sys->params[i];
        double v;
        int rc = scope_get(L->s->scope, sp->name, &v, L->err, L->errsz);
        if (rc < 0)
            return rc;
        if (v < sp->min || v > sp->max)
            return range_error(L, L->s->scope, sp, v);
    }
    int sec = ini_find_section(&L->ini, "params");
    for (int i = 0; sec >= 0 && i < L->ini.n_entries; i++) {
        double v;
        IniEntry *e = &L->ini.entries[i];
        int rc = e->section == sec ? scope_get(L->s->scope, e->key, &v, L->err, L->errsz) : 0;
        if (rc < 0)
            return rc;
    }
    return 0;
}

/* --- [integrator], [time] ------------------------------------------------------------------ */

static int load_integrator(Loader *L)
{
    Scene *s = L->s;
    int sec = ini_find_section(&L->ini, "integrator");
    strcpy(s->method, "dp45");
    IniEntry *e = take(L, sec, "method");
    if (e) {
        static const char *known[] = {"dp45", "rk4", "leapfrog", "yoshida4"};
        int ok = 0;
        for (int i = 0; i < 4; i++)
            ok |= !strcmp(e->value, known[i]);
        if (!ok)
            return fail(L, e, "unknown method '%s' (dp45, rk4, leapfrog, yoshida4)", e->value);
        if (strcmp(e->value, "dp45") && strcmp(e->value, "rk4") && !s->sys->accel)
            return fail(L, e, "method '%s' needs a separable system; '%s' is not", e->value,
                        s->sys->name);
        strcpy(s->method, e->value);
    }
    s->sim.method = s->method;
    double rtol = 0, atol = 0, dt = 0, max_step = 0, max_drift = SIM_DEFAULT_MAX_DRIFT;
    int rc = opt_num(L, sec, "max_drift", &max_drift);
    IniEntry *ed = take(L, sec, "max_drift");
    if (!rc && ed && !(max_drift >= 0 && max_drift <= 1))
        return fail(L, ed, "must be in [0, 1] (0: no check), not %g", max_drift);
    /* 0 turns the check off; SimOptions reads 0 as the default, < 0 as off */
    s->sim.max_drift = max_drift > 0 ? max_drift : -1;
    if (!rc)
        rc = opt_num(L, sec, "rtol", &rtol);
    if (!rc)
        rc = opt_num(L, sec, "atol", &atol);
    if (!rc)
        rc = opt_num(L, sec, "dt", &dt);
    if (!rc)
        rc = opt_num(L, sec, "max_step", &max_step);
    if (rc)
        return rc;
    if (rtol < 0 || atol < 0 || dt < 0 || max_step < 0)
        return fail(L,
                    take(L, sec,
                         rtol < 0   ? "rtol"
                         : atol < 0 ? "atol"
                         : dt < 0   ? "dt"
                                    : "max_step"),
                    "must not be negative");
    if (strcmp(s->method, "dp45") && dt == 0) {
        snprintf(L->err, L->errsz, "%s: [integrator] method %s needs a fixed step 'dt'",
                 L->ini.path, s->method);
        return -EINVAL;
    }
    s->sim.rtol = rtol, s->sim.atol = atol, s->sim.dt = dt, s->sim.max_step = max_step;
    return 0;
}

static int load_time(Loader *L)
{
    Scene *s = L->s;
    int sec = ini_find_section(&L->ini, "time");
    IniEntry *e1 = take(L, sec, "t1"), *es = take(L, sec, "speed"), *ed = take(L, sec, "duration"),
             *e;
    if (!e1) {
        snprintf(L->err, L->errsz, "%s: [time] needs 't1', the end of the simulated span",
                 L->ini.path);
        return -EINVAL;
    }
    double fps = 30, samples = 2000;
    s->t0 = 0;
    int rc = opt_num(L, sec, "t0", &s->t0);
    if (!rc)
        rc = eval_entry(L, e1, &s->t1);
    if (!rc)
        rc = opt_num(L, sec, "fps", &fps);
    if (!rc)
        rc = opt_num(L, sec, "samples", &samples);
    if (rc)
        return rc;
    if (!(s->t1 > s->t0))
        return fail(L, e1, "t1 = %g must be after t0 = %g", s->t1, s->t0);
    if ((e = take(L, sec, "fps")) && (fps < 1 || fps > 240 || fps != floor(fps)))
        return fail(L, e, "fps must be a whole number in [1, 240], not %g", fps);
    if ((e = take(L, sec, "samples")) && !(samples >= 16 && samples <= SCENE_MAX_SAMPLES))
        return fail(L, e, "samples must be in [16, %d], not %g", SCENE_MAX_SAMPLES, samples);
    s->fps = (int)fps;
    s->samples = (int)samples;
    /* the command line (line 0) wins when both speed and duration are given */
    if (es && ed && es->line > 0 && ed->line > 0)
        return fail(L, ed, "give either speed or duration, not both");
    double span = s->t1 - s->t0, v;
    if (ed && (!es || ed->line == 0)) {
        if ((rc = eval_entry(L, ed, &v)) < 0)
            return rc;
        if (!(v > 0) || v > 3600)
            return fail(L, ed, "duration must be in (0, 3600] s, not %g", v);
        s->duration = v, s->speed = span / v;
    } else if (es) {
        if ((rc = eval_entry(L, es, &v)) < 0)
            return rc;
        if (!(v > 0) || span / v > 3600)
            return fail(L, es, "speed %g gives a video of %g s (at most 3600)", v, span / v);
        s->speed = v, s->duration = span / v;
    } else {
        s->duration = 10, s->speed = span / 10;
    }
    return 0;
}

/* Every run keeps `samples` points: their total is bounded (SCENE_MAX_CURVE_POINTS). */
static int check_curve_points(Loader *L)
{
    const Scene *s = L->s;
    if ((long)s->samples * s->n_members <= SCENE_MAX_CURVE_POINTS)
        return 0;
    int sec = ini_find_section(&L->ini, "time");
    IniEntry *e = take(L, sec, "samples");
    char msg[200];
    snprintf(msg, sizeof msg,
             "%d samples for each of %d runs are %ld curve points; at most %d in all (%d samples "
             "per run)",
             s->samples, s->n_members, (long)s->samples * s->n_members, SCENE_MAX_CURVE_POINTS,
             SCENE_MAX_CURVE_POINTS / s->n_members);
    return e ? fail(L, e, "%s", msg) : sec_fail(L, sec, "%s", msg);
}

/* --- styles, families and members ------------------------------------------------------------ */

static int load_style(Loader *L, int sec, SceneStyle *st)
{
    double width = st->width, alpha = st->alpha, dash[2] = {0, 0};
    int has_dash = 0, rc = 0;
    IniEntry *e = take(L, sec, "color");
    if (e && strchr(e->value, ','))
        e = NULL; /* a list of colours: load_family_colors */
    if (e && !strcmp(e->value, "cycle"))
        st->cycle = 1;
    else if (e && values_color(e->value, &st->color) < 0)
        return fail(L, e, "unknown colour '%s' (a palette name, C0..C7, #rrggbb or cycle)",
                    e->value);
    else if (e)
        st->cycle = 0;
    if (!rc)
        rc = opt_num(L, sec, "width", &width);
    if (!rc)
        rc = opt_num(L, sec, "opacity", &alpha);
    if (!rc)
        rc = opt_numbers(L, sec, "dash", dash, 2, &has_dash);
    if (!rc)
        rc = opt_bool(L, sec, "marker", &st->marker);
    if (!rc)
        rc = opt_bool(L, sec, "mark_events", &st->mark_events);
    if (rc)
        return rc;
    if ((e = take(L, sec, "width")) && (width <= 0 || width > 50))
        return fail(L, e, "width must be in (0, 50] px, not %g", width);
    if ((e = take(L, sec, "opacity")) && (alpha < 0 || alpha > 1))
        return fail(L, e, "opacity must be in [0, 1], not %g", alpha);
    if (has_dash && (dash[0] < 0 || dash[1] < 0))
        return fail(L, take(L, sec, "dash"), "dash lengths must not be negative");
    st->width = (float)width, st->alpha = (float)alpha;
    st->dash_on = (float)dash[0], st->dash_off = (float)dash[1];
    return 0;
}

static const char *const family_keys[] = {"color",       "width", "opacity", "dash", "marker",
                                          "mark_events", "label", "legend",  NULL};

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
        char items[MAX_LIST][VALUES_ITEM_MAX], w[340];
        int n = values_split(e->value, items, MAX_LIST);
        where(L, e, w, sizeof w);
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
        if (!valid_identifier(e->key) || !strcmp(e->key, "t"))
            return fail(L, e, "unknown key '%s' (a family varies parameters or initial values)",
                        e->key);
        if (!scope_has(L->s->scope, e->key) && system_state_index(L->s->sys, e->key) < 0)
            return fail(L, e,
                        "unknown name '%s': not a parameter of '%s', a [params] name or "
                        "a state variable",
                        e->key, L->s->sys->name);
        char items[MAX_LIST][VALUES_ITEM_MAX];
        int k = values_split(e->value, items, MAX_LIST);
        if (k < 0)
            return fail(L, e, "more than %d values", MAX_LIST);
        if (k > 1 && n > 1 && k != n)
            return fail(L, e, "%d values, but another key of this family has %d", k, n);
        if (k > n)
            n = k;
    }
    return n;
}

/* Evaluate the member's system parameters and check their ranges. */
static int member_params(Loader *L, SceneMember *m)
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
            return range_error(L, m->scope, sp, v);
    }
    if (system_check_params(sys, m->params, msg, sizeof msg) < 0) {
        snprintf(L->err, L->errsz, "%s: %s", L->ini.path, msg);
        return -ERANGE;
    }
    return 0;
}

/* Evaluate the member's initial state: scene values, else the system's default state. */
static int member_state(Loader *L, SceneMember *m)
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
        rc = member_params(L, m);
    if (!rc)
        rc = member_state(L, m);
    if (!rc)
        rc = scene_format(m->scope, label_tmpl, L->ini.path, m->label, sizeof m->label, L->err,
                          L->errsz);
    const SceneFamily *f = &s->families[fam];
    m->color = f->n_colors      ? f->colors[index]
               : f->style.cycle ? values_palette(s->n_members - 1)
                                : f->style.color;
    return rc;
}

/* "color = blue, orange, ...": one colour per member. */
static int load_family_colors(Loader *L, int sec, SceneFamily *f)
{
    IniEntry *e = take(L, sec, "color");
    if (!e || !strchr(e->value, ','))
        return 0;
    char items[SCENE_MAX_MEMBERS][VALUES_ITEM_MAX];
    int n = values_split(e->value, items, SCENE_MAX_MEMBERS);
    if (n < 0)
        return fail(L, e, "too many colours");
    for (int i = 0; i < n; i++)
        if (values_color(items[i], &f->colors[i]) < 0)
            return fail(L, e, "unknown colour '%s' (a palette name, C0..C7 or #rrggbb)", items[i]);
    f->n_colors = n;
    return 0;
}

static int load_families(Loader *L)
{
    Scene *s = L->s;
    for (int sec = 0; sec < L->ini.n_sections; sec++) {
        const char *name = L->ini.sections[sec].name;
        if (strncmp(name, "family.", 7))
            continue;
        if (s->n_families == SCENE_MAX_FAMILIES) {
            return sec_fail(L, sec, "is one family too many (at most %d)", SCENE_MAX_FAMILIES);
        }
        SceneFamily *f = &s->families[s->n_families++];
        snprintf(f->name, sizeof f->name, "%s", sub_name(name));
        f->style = (SceneStyle){.color = values_palette(s->n_families - 1), .width = 2, .alpha = 1};
        int rc = load_style(L, sec, &f->style);
        if (!rc)
            rc = load_family_colors(L, sec, f);
        if (!rc)
            rc = opt_text(L, sec, "label", f->label, sizeof f->label);
        IniEntry *e = take(L, sec, "legend");
        if (!rc && e) {
            if (!strcmp(e->value, "once"))
                f->legend_once = 1;
            else if (!strcmp(e->value, "each"))
                f->legend_once = 0;
            else
                return fail(L, e, "expected once or each, not '%s'", e->value);
        }
        int n = rc ? rc : family_size(L, sec);
        if (n < 0)
            return n;
        if (f->n_colors && f->n_colors != n)
            return fail(L, take(L, sec, "color"), "%d colours for %d runs", f->n_colors, n);
        f->n_members = n;
        for (int j = 0; j < n; j++)
            if ((rc = add_member(L, s->n_families - 1, j, sec, f->label)) < 0)
                return rc;
    }
    if (s->n_families == 0) {
        SceneFamily *f = &s->families[s->n_families++];
        strcpy(f->name, "run");
        f->style = (SceneStyle){.color = values_palette(0), .width = 2, .alpha = 1, .marker = 1};
        f->n_members = 1;
        return add_member(L, 0, 0, -1, "");
    }
    return 0;
}

/* --- panels, overlays, labels --------------------------------------------------------------- */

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
static int var_text(Loader *L, IniEntry *e, const char *text, char *buf, size_t n)
{
    Expr *x;
    char msg[256];
    if (strlen(text) >= n)
        return fail(L, e, "expression too long");
    if (expr_parse(text, &x, msg, sizeof msg) < 0)
        return fail(L, e, "bad expression '%s': %s", text, msg);
    VarCheck vc = {L->s};
    int rc = expr_bind(x, var_known, &vc, msg, sizeof msg);
    expr_free(&x);
    if (rc < 0)
        return fail(L, e, "%s (names: t, parameters, state and derived variables, NAME_0)", msg);
    strcpy(buf, text);
    return 0;
}

/* Check that entry e holds an expression over the run's variables; copy it to buf. */
static int var_expr(Loader *L, IniEntry *e, char *buf, size_t n)
{
    return var_text(L, e, e->value, buf, n);
}

static int opt_var_expr(Loader *L, int sec, const char *key, char *buf, size_t n)
{
    IniEntry *e = take(L, sec, key);
    return e ? var_expr(L, e, buf, n) : 0;
}

static int find_panel(const Scene *s, const char *name)
{
    for (int i = 0; i < s->n_panels; i++)
        if (!strcmp(s->panels[i].name, name))
            return i;
    return -1;
}

/* "families = a, b": which families a panel draws (default all). */
static int panel_families(Loader *L, int sec, ScenePanel *p)
{
    IniEntry *e = take(L, sec, "families");
    p->families_mask = ~0;
    if (!e)
        return 0;
    char items[SCENE_MAX_FAMILIES + 1][VALUES_ITEM_MAX];
    int n = values_split(e->value, items, SCENE_MAX_FAMILIES);
    if (n < 0)
        return fail(L, e, "more than %d families", SCENE_MAX_FAMILIES);
    p->families_mask = 0;
    for (int i = 0; i < n; i++) {
        int f = -1;
        for (int k = 0; k < L->s->n_families; k++)
            if (!strcmp(L->s->families[k].name, items[i]))
                f = k;
        if (f < 0)
            return fail(L, e, "no [family.%s] section", items[i]);
        p->families_mask |= 1 << f;
    }
    return 0;
}

static int var_name_of(const SystemClass *sys, int idx, char *buf, size_t n)
{
    if (idx < 0)
        return -1;
    const char *name =
        idx < sys->n_state ? sys->state[idx].name : sys->derived_vars[idx - sys->n_state].name;
    snprintf(buf, n, "%s", name);
    return 0;
}

static int load_panel_axes(Loader *L, int sec, ScenePanel *p)
{
    const SystemClass *sys = L->s->sys;
    int hx = p->kind == PANEL_WORLD ? sys->view_x : sys->phase_q;
    int hy = p->kind == PANEL_WORLD ? sys->view_y : sys->phase_p;
    var_name_of(sys, hx, p->x, sizeof p->x);
    var_name_of(sys, hy, p->y, sizeof p->y);
    int rc = opt_var_expr(L, sec, "x", p->x, sizeof p->x);
    if (!rc)
        rc = opt_var_expr(L, sec, "y", p->y, sizeof p->y);
    if (rc)
        return rc;
    if (!p->x[0] || !p->y[0]) {
        return sec_fail(L, sec, "needs 'x' and 'y' expressions");
    }
    rc = opt_numbers(L, sec, "xlim", p->xlim, 2, &p->has_xlim);
    if (!rc)
        rc = opt_numbers(L, sec, "ylim", p->ylim, 2, &p->has_ylim);
    if (!rc)
        rc = opt_numbers(L, sec, "xwrap", p->xwrap, 2, &p->has_xwrap);
    if (!rc)
        rc = opt_numbers(L, sec, "ywrap", p->ywrap, 2, &p->has_ywrap);
    if (rc)
        return rc;
    if (p->has_ywrap && !(p->ywrap[1] > p->ywrap[0]))
        return fail(L, take(L, sec, "ywrap"), "the upper bound must exceed the lower");
    if (p->has_xlim && !(p->xlim[1] > p->xlim[0]))
        return fail(L, take(L, sec, "xlim"), "the upper limit must exceed the lower");
    if (p->has_ylim && !(p->ylim[1] > p->ylim[0]))
        return fail(L, take(L, sec, "ylim"), "the upper limit must exceed the lower");
    if (p->has_xwrap && !(p->xwrap[1] > p->xwrap[0]))
        return fail(L, take(L, sec, "xwrap"), "the upper bound must exceed the lower");
    IniEntry *e;
    if ((e = take(L, sec, "xticks")) && strcmp(e->value, "pi") && strcmp(e->value, "auto"))
        return fail(L, e, "expected auto or pi, not '%s'", e->value);
    p->xpi = e && !strcmp(e->value, "pi");
    if ((e = take(L, sec, "yticks")) && strcmp(e->value, "pi") && strcmp(e->value, "auto"))
        return fail(L, e, "expected auto or pi, not '%s'", e->value);
    p->ypi = e && !strcmp(e->value, "pi");
    return 0;
}

static int load_panel(Loader *L, int sec)
{
    Scene *s = L->s;
    ScenePanel *p = &s->panels[s->n_panels++];
    snprintf(p->name, sizeof p->name, "%s", sub_name(L->ini.sections[sec].name));
    IniEntry *e = take(L, sec, "kind");
    if (!e || (strcmp(e->value, "world") && strcmp(e->value, "plot"))) {
        if (e)
            return fail(L, e, "expected world or plot, not '%s'", e->value);
        return sec_fail(L, sec, "needs 'kind = world' or 'kind = plot'");
    }
    p->kind = strcmp(e->value, "world") ? PANEL_PLOT : PANEL_WORLD;
    double rect[4] = {0, 0, 1, 1}, trail = 0, body = 7;
    int has_rect, rc = opt_numbers(L, sec, "rect", rect, 4, &has_rect);
    if (!rc && has_rect &&
        !(rect[0] >= 0 && rect[1] >= 0 && rect[2] <= 1 && rect[3] <= 1 && rect[2] > rect[0] &&
          rect[3] > rect[1]))
        return fail(L, take(L, sec, "rect"),
                    "expected x0, y0, x1, y1 with 0 <= x0 < x1 <= 1 "
                    "and 0 <= y0 < y1 <= 1");
    for (int i = 0; i < 4; i++)
        p->rect[i] = (float)rect[i];
    p->legend = 0;
    p->show_path = 1;
    p->trace = 1;
    if (!rc)
        rc = opt_text(L, sec, "title", p->title, sizeof p->title);
    if (!rc)
        rc = opt_text(L, sec, "xlabel", p->xlabel, sizeof p->xlabel);
    if (!rc)
        rc = opt_text(L, sec, "ylabel", p->ylabel, sizeof p->ylabel);
    if (!rc)
        rc = opt_bool(L, sec, "grid", &p->grid);
    if (!rc)
        rc = opt_bool(L, sec, "path", &p->show_path);
    if (!rc)
        rc = opt_bool(L, sec, "trace", &p->trace);
    if (!rc)
        rc = opt_num(L, sec, "trail", &trail);
    if (!rc)
        rc = opt_num(L, sec, "body_radius", &body);
    if (!rc)
        rc = opt_num(L, sec, "scalebar", &p->scalebar);
    if (!rc)
        rc = opt_text(L, sec, "scalebar_label", p->scalebar_label, sizeof p->scalebar_label);
    if (!rc && p->scalebar < 0)
        return fail(L, take(L, sec, "scalebar"), "scalebar must not be negative");
    if (!rc)
        rc = load_panel_axes(L, sec, p);
    if (!rc)
        rc = panel_families(L, sec, p);
    if (rc)
        return rc;
    if ((e = take(L, sec, "trail")) && trail < 0)
        return fail(L, e, "trail must not be negative");
    if ((e = take(L, sec, "body_radius")) && (body < 0 || body > 100))
        return fail(L, e, "body_radius must be in [0, 100] px");
    p->trail = trail, p->body_radius = (float)body;
    if ((e = take(L, sec, "legend"))) {
        static const char *pos[] = {"none", "upper right", "upper left", "lower right",
                                    "lower left"};
        p->legend = -1;
        for (int i = 0; i < 5; i++)
            if (!strcmp(e->value, pos[i]))
                p->legend = i;
        if (p->legend < 0)
            return fail(L, e, "expected none, upper right, upper left, lower right or lower left");
    }
    return 0;
}

static int load_panels(Loader *L)
{
    for (int sec = 0; sec < L->ini.n_sections; sec++) {
        if (strncmp(L->ini.sections[sec].name, "panel.", 6))
            continue;
        if (L->s->n_panels == SCENE_MAX_PANELS) {
            return sec_fail(L, sec, "is one panel too many (at most %d)", SCENE_MAX_PANELS);
        }
        int rc = load_panel(L, sec);
        if (rc < 0)
            return rc;
    }
    if (L->s->n_panels == 0) {
        snprintf(L->err, L->errsz, "%s: a scene needs at least one [panel.NAME] section",
                 L->ini.path);
        return -EINVAL;
    }
    return 0;
}

/* The panel named by entry "panel = NAME" of section sec. */
static int panel_ref(Loader *L, int sec, int *panel)
{
    IniEntry *e = take(L, sec, "panel");
    *panel = e ? find_panel(L->s, e->value) : (L->s->n_panels == 1 ? 0 : -1);
    if (*panel >= 0)
        return 0;
    if (e)
        return fail(L, e, "no [panel.%s] section", e->value);
    return sec_fail(L, sec, "needs 'panel = NAME'");
}

static int load_overlay(Loader *L, int sec, SceneOverlay *o)
{
    snprintf(o->name, sizeof o->name, "%s", sub_name(L->ini.sections[sec].name));
    o->style = (SceneStyle){.color = {0.25f, 0.25f, 0.25f, 1}, .width = 1.5f, .alpha = 1};
    o->samples = 400;
    strcpy(o->param, "s");
    double samples = o->samples;
    int has_range, rc = panel_ref(L, sec, &o->panel);
    if (!rc)
        rc = opt_text(L, sec, "param", o->param, sizeof o->param);
    if (!rc)
        rc = opt_numbers(L, sec, "range", o->range, 2, &has_range);
    if (!rc)
        rc = opt_num(L, sec, "samples", &samples);
    if (!rc)
        rc = opt_text(L, sec, "label", o->label, sizeof o->label);
    if (!rc)
        rc = opt_bool(L, sec, "above", &o->above);
    if (!rc)
        rc = load_style(L, sec, &o->style);
    if (rc)
        return rc;
    if (!has_range || !(o->range[1] > o->range[0])) {
        return sec_fail(L, sec, "needs 'range = lo, hi' with hi > lo");
    }
    if (samples < 2 || samples > 1e5)
        return fail(L, take(L, sec, "samples"), "samples must be in [2, 1e5]");
    o->samples = (int)samples;
    /* x and y are checked with the parameter defined as a name of the scope */
    double zero = 0;
    scope_define_value(L->s->scope, o->param, zero, "overlay parameter");
    IniEntry *ex = take(L, sec, "x"), *ey = take(L, sec, "y");
    if (!ex || !ey) {
        return sec_fail(L, sec, "needs 'x' and 'y' expressions of '%s'", o->param);
    }
    rc = var_expr(L, ex, o->x, sizeof o->x);
    if (!rc)
        rc = var_expr(L, ey, o->y, sizeof o->y);
    return rc;
}

/* 1 when `name` is one of the run's time-varying variables: t, a state or derived variable,
 * or one of those with _0. */
static int is_run_var(const SystemClass *sys, const char *name)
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

typedef struct FieldScan {
    const SystemClass *sys;
    int dynamic;
} FieldScan;

static void scan_name(void *ctx, const char *name)
{
    FieldScan *fs = ctx;
    fs->dynamic |= is_run_var(fs->sys, name);
}

/* Check the {expr[:fmt]} fields of a label's text; *dynamic = 1 when one uses a run
 * variable. The fields follow scene_format's rule (braces after _ or ^ are markup). */
static int label_fields(Loader *L, IniEntry *e, int *dynamic)
{
    FieldScan fs = {L->s->sys, 0};
    for (const char *p = e->value; *p; p++) {
        if (*p != '{' || (p > e->value && (p[-1] == '_' || p[-1] == '^')))
            continue;
        const char *close = strchr(p, '}');
        if (!close)
            return fail(L, e, "unclosed '{'");
        char field[300], buf[300];
        snprintf(field, sizeof field, "%.*s", (int)(close - p - 1), p + 1);
        char *colon = strrchr(field, ':'), spec[24], why[96];
        if (colon && exprfmt_number_spec(colon + 1, spec, sizeof spec, why, sizeof why) < 0)
            return fail(L, e, "bad format ':%s' in {%s} (%s)", colon + 1, field, why);
        if (colon)
            *colon = 0;
        int rc = var_text(L, e, field, buf, sizeof buf);
        if (rc < 0)
            return rc;
        Expr *x;
        char msg[128];
        if (expr_parse(field, &x, msg, sizeof msg) == 0) {
            expr_names(x, scan_name, &fs);
            expr_free(&x);
        }
        p = close;
    }
    *dynamic = fs.dynamic;
    return 0;
}

static int load_label(Loader *L, int sec, SceneLabel *lb)
{
    snprintf(lb->name, sizeof lb->name, "%s", sub_name(L->ini.sections[sec].name));
    double at[2] = {0.03, 0.04}, size = L->s->font_size;
    lb->anchor = ANCHOR_LEFT | ANCHOR_TOP;
    lb->color = (Color){0.1f, 0.1f, 0.1f, 1};
    int has_at, rc = panel_ref(L, sec, &lb->panel);
    if (!rc)
        rc = opt_numbers(L, sec, "at", at, 2, &has_at);
    if (!rc)
        rc = opt_num(L, sec, "size", &size);
    if (!rc)
        rc = opt_color(L, sec, "color", &lb->color);
    if (rc)
        return rc;
    IniEntry *e = take(L, sec, "anchor");
    if (e && values_anchor(e->value, &lb->anchor) < 0)
        return fail(L, e, "expected e.g. 'left top', 'center', 'right bottom'");
    lb->at[0] = (float)at[0], lb->at[1] = (float)at[1], lb->size = (float)size;
    e = take(L, sec, "text");
    if (!e) {
        return sec_fail(L, sec, "needs 'text'");
    }
    int rc2 = label_fields(L, e, &lb->dynamic);
    if (rc2 < 0)
        return rc2;
    if (lb->dynamic) { /* filled in per frame by the visual stage */
        if (strlen(e->value) >= sizeof lb->text)
            return fail(L, e, "text too long");
        strcpy(lb->text, e->value);
        return 0;
    }
    char w[320];
    where(L, e, w, sizeof w);
    return scene_format(L->s->members[0].scope, e->value, w, lb->text, sizeof lb->text, L->err,
                        L->errsz);
}

static const char *const shape_kinds[] = {"polygon", "line", "rod", "spring", "arrow",
                                          "plane",   "disc", "box", "pivot",  NULL};

/* "x1, y1; x2, y2; ...": `want` points (0 = 2 to 8), each expression checked, into sh->expr. */
static int shape_points(Loader *L, IniEntry *e, SceneShape *sh, int want)
{
    char pts[SCENE_SHAPE_EXPRS / 2 + 1][VALUES_ITEM_MAX], xy[3][VALUES_ITEM_MAX];
    int n = 0;
    for (const char *p = e->value; *p && n <= SCENE_SHAPE_EXPRS / 2; n++) {
        size_t k = strcspn(p, ";");
        if (k >= VALUES_ITEM_MAX)
            return fail(L, e, "a point is too long");
        memcpy(pts[n], p, k), pts[n][k] = 0;
        p += k + (p[k] == ';');
    }
    if ((want && n != want) || (!want && (n < 2 || n > SCENE_SHAPE_EXPRS / 2)))
        return fail(L, e, want == 1 ? "expected one point x, y" : "expected points x, y; x, y...");
    for (int i = 0; i < n; i++) {
        if (values_split(pts[i], xy, 2) != 2)
            return fail(L, e, "point %d: expected x, y", i + 1);
        for (int c = 0; c < 2; c++) {
            int rc = var_text(L, e, xy[c], sh->expr[sh->n_exprs], sizeof sh->expr[0]);
            if (rc < 0)
                return rc;
            sh->n_exprs++;
        }
    }
    return 0;
}

static int shape_geometry(Loader *L, int sec, SceneShape *sh)
{
    int k = sh->kind, rc = 0;
    const char *need = k == SHAPE_POLYGON ? "points" : k >= SHAPE_DISC ? "at" : "from";
    IniEntry *e = take(L, sec, need);
    if (!e) {
        return sec_fail(L, sec, "needs '%s'", need);
    }
    rc = shape_points(L, e, sh, k == SHAPE_POLYGON ? 0 : 1);
    if (!rc && k < SHAPE_DISC && k != SHAPE_POLYGON) {
        IniEntry *to = take(L, sec, "to");
        if (!to)
            return fail(L, e, "a %s also needs 'to = x, y'", shape_kinds[k]);
        rc = shape_points(L, to, sh, 1);
    }
    IniEntry *r = take(L, sec, k == SHAPE_BOX ? "size" : "radius");
    if (!rc && r && k == SHAPE_BOX) {
        char wh[3][VALUES_ITEM_MAX];
        if (values_split(r->value, wh, 2) != 2)
            return fail(L, r, "expected width, height");
        rc = var_text(L, r, wh[0], sh->size[0], sizeof sh->size[0]);
        if (!rc)
            rc = var_text(L, r, wh[1], sh->size[1], sizeof sh->size[1]);
    } else if (!rc && r) {
        rc = var_text(L, r, r->value, sh->size[0], sizeof sh->size[0]);
    } else if (!rc && (k == SHAPE_DISC || k == SHAPE_BOX)) {
        return fail(L, e, "a %s also needs '%s'", shape_kinds[k],
                    k == SHAPE_BOX ? "size" : "radius");
    }
    if (!rc)
        rc = opt_var_expr(L, sec, "angle", sh->angle, sizeof sh->angle);
    return rc;
}

static int load_shape(Loader *L, int sec, SceneShape *sh)
{
    snprintf(sh->name, sizeof sh->name, "%s", sub_name(L->ini.sections[sec].name));
    IniEntry *e = take(L, sec, "kind");
    sh->kind = -1;
    for (int i = 0; e && shape_kinds[i]; i++)
        if (!strcmp(e->value, shape_kinds[i]))
            sh->kind = i;
    if ((int)sh->kind < 0) {
        if (e)
            return fail(L, e,
                        "expected polygon, line, rod, spring, arrow, plane, disc, box or "
                        "pivot, not '%s'",
                        e->value);
        return sec_fail(L, sec, "needs 'kind'");
    }
    double width = 2, coils = 8;
    sh->color = (Color){0.15f, 0.15f, 0.15f, 1};
    sh->fill = sh->kind == SHAPE_POLYGON ? (Color){0.88f, 0.88f, 0.88f, 1}
                                         : (Color){0.55f, 0.72f, 0.86f, 1};
    int rc = panel_ref(L, sec, &sh->panel);
    if (!rc)
        rc = shape_geometry(L, sec, sh);
    if (!rc)
        rc = opt_num(L, sec, "width", &width);
    if (!rc)
        rc = opt_num(L, sec, "coils", &coils);
    if (!rc)
        rc = opt_color(L, sec, "color", &sh->color);
    if (!rc)
        rc = opt_color(L, sec, "fill", &sh->fill);
    if (rc)
        return rc;
    if (!(width > 0 && width <= 50))
        return fail(L, take(L, sec, "width"), "width must be in (0, 50] px");
    if (!(coils >= 1 && coils <= 100))
        return fail(L, take(L, sec, "coils"), "coils must be in [1, 100]");
    sh->width = (float)width, sh->coils = coils;
    if ((e = take(L, sec, "runs"))) {
        if (strcmp(e->value, "all") && strcmp(e->value, "first"))
            return fail(L, e, "expected all or first");
        sh->first_only = !strcmp(e->value, "first");
    }
    if (L->s->panels[sh->panel].kind != PANEL_WORLD)
        return fail(L, take(L, sec, "panel"), "shapes go in world panels");
    return 0;
}

static int load_decorations(Loader *L)
{
    Scene *s = L->s;
    for (int sec = 0; sec < L->ini.n_sections; sec++) {
        const char *name = L->ini.sections[sec].name;
        int rc = 0;
        if (!strncmp(name, "overlay.", 8)) {
            if (s->n_overlays == SCENE_MAX_OVERLAYS)
                return sec_fail(L, sec, "is one overlay too many (at most %d)", SCENE_MAX_OVERLAYS);
            rc = load_overlay(L, sec, &s->overlays[s->n_overlays++]);
        } else if (!strncmp(name, "shape.", 6)) {
            if (s->n_shapes == SCENE_MAX_SHAPES)
                return sec_fail(L, sec, "is one shape too many (at most %d)", SCENE_MAX_SHAPES);
            rc = load_shape(L, sec, &s->shapes[s->n_shapes++]);
        } else if (!strncmp(name, "label.", 6)) {
            if (s->n_labels == SCENE_MAX_LABELS)
                return sec_fail(L, sec, "is one label too many (at most %d)", SCENE_MAX_LABELS);
            rc = load_label(L, sec, &s->labels[s->n_labels++]);
        }
        if (rc < 0)
            return rc;
    }
    return 0;
}

/* Titles, axis labels and overlay labels may hold {expr} fields: evaluate them with the first run's
 * values. */
static int format_titles(Loader *L)
{
    Scene *s = L->s;
    char *texts[1 + 3 * SCENE_MAX_PANELS + SCENE_MAX_OVERLAYS];
    size_t sizes[1 + 3 * SCENE_MAX_PANELS + SCENE_MAX_OVERLAYS];
    int n = 0;
    texts[n] = s->title, sizes[n++] = sizeof s->title;
    for (int i = 0; i < s->n_panels; i++) {
        ScenePanel *p = &s->panels[i];
        texts[n] = p->title, sizes[n++] = sizeof p->title;
        texts[n] = p->xlabel, sizes[n++] = sizeof p->xlabel;
        texts[n] = p->ylabel, sizes[n++] = sizeof p->ylabel;
    }
    for (int i = 0; i < s->n_overlays; i++)
        texts[n] = s->overlays[i].label, sizes[n++] = sizeof s->overlays[i].label;
    for (int i = 0; i < n; i++) {
        char out[256], tmpl[256];
        snprintf(tmpl, sizeof tmpl, "%s", texts[i]);
        int rc =
            scene_format(s->members[0].scope, tmpl, L->ini.path, out, sizes[i], L->err, L->errsz);
        if (rc < 0)
            return rc;
        snprintf(texts[i], sizes[i], "%s", out);
    }
    return 0;
}

/* --- unknown keys, overrides, the public entry points --------------------------------------- */

static const char *const fixed_sections[] = {"scene",      "system", "params",     "initial",
                                             "integrator", "time",   "lagrangian", NULL};
static const char *const prefixed_sections[] = {"family", "panel", "overlay",
                                                "label",  "shape", NULL};

/* Edit distance of a and b counting a swap of neighbours as one edit (optimal string alignment);
 * texts longer than 31 characters count as far from everything. */
static int edit_distance(const char *a, const char *b)
{
    size_t m = strlen(a), n = strlen(b);
    int d[32][32];
    if (m > 31 || n > 31)
        return 99;
    for (size_t i = 0; i <= m; i++)
        d[i][0] = (int)i;
    for (size_t j = 0; j <= n; j++)
        d[0][j] = (int)j;
    for (size_t i = 1; i <= m; i++) {
        for (size_t j = 1; j <= n; j++) {
            int c = d[i - 1][j - 1] + (a[i - 1] != b[j - 1]);
            c = d[i - 1][j] + 1 < c ? d[i - 1][j] + 1 : c;
            c = d[i][j - 1] + 1 < c ? d[i][j - 1] + 1 : c;
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] &&
                d[i - 2][j - 2] + 1 < c)
                c = d[i - 2][j - 2] + 1;
            d[i][j] = c;
        }
    }
    return d[m][n];
}

/* The entry of `list` within two edits of `word` (the nearest), or NULL. */
static const char *nearest(const char *const *list, const char *word)
{
    const char *best = NULL;
    int bd = 3;
    for (int i = 0; list[i]; i++) {
        int d = edit_distance(list[i], word);
        if (d < bd)
            bd = d, best = list[i];
    }
    return best;
}

/* What is wrong with section name `name`, into msg; 0 when it is a known section. */
static int section_problem(const char *name, char *msg, size_t n)
{
    const char *dot = strchr(name, '.');
    char kind[64];
    snprintf(kind, sizeof kind, "%.*s", dot ? (int)(dot - name) : (int)strlen(name), name);
    int prefixed = 0;
    for (int i = 0; prefixed_sections[i]; i++)
        prefixed |= !strcmp(kind, prefixed_sections[i]);
    for (int i = 0; !dot && fixed_sections[i]; i++)
        if (!strcmp(name, fixed_sections[i]))
            return 0;
    if (prefixed && dot && dot[1])
        return 0;
    if (prefixed) {
        snprintf(msg, n, "section [%s] needs a name: [%s.NAME]", name, kind);
        return -1;
    }
    const char *near = nearest(dot ? prefixed_sections : fixed_sections, kind);
    int near_prefixed = dot != NULL;
    if (!near && !dot)
        near = nearest(prefixed_sections, kind), near_prefixed = 1;
    if (near) {
        snprintf(msg, n, "unknown section [%s]; did you mean [%s%s%s]?", name, near,
                 near_prefixed ? "." : "", near_prefixed ? (dot ? dot + 1 : "NAME") : "");
        return -1;
    }
    snprintf(msg, n,
             "unknown section [%s] (known: scene, system, lagrangian, params, initial, "
             "integrator, time, family.NAME, panel.NAME, overlay.NAME, label.NAME, shape.NAME)",
             name);
    return -1;
}

/* Every section name must be a known one: checked before any section is loaded, so that a
 * misspelt [panle.orbit] is named as such rather than reported as a missing panel. */
static int check_sections(Loader *L)
{
    for (int sec = 0; sec < L->ini.n_sections; sec++) {
        char msg[400];
        if (!section_problem(L->ini.sections[sec].name, msg, sizeof msg))
            continue;
        int line = L->ini.sections[sec].line;
        const IniEntry *e = NULL;
        for (int i = 0; !line && !e && i < L->ini.n_entries; i++)
            if (L->ini.entries[i].section == sec)
                e = &L->ini.entries[i];
        if (line)
            snprintf(L->err, L->errsz, "%s:%d: %s", L->ini.path, line, msg);
        else
            snprintf(L->err, L->errsz, "%s: --set %s.%s: %s", L->ini.path,
                     L->ini.sections[sec].name, e ? e->key : "", msg);
        return -EINVAL;
    }
    return 0;
}

/* Every key must have been read by a loader. */
static int check_unknown(Loader *L)
{
    for (int i = 0; i < L->ini.n_entries; i++)
        if (!L->ini.entries[i].used)
            return fail(L, &L->ini.entries[i], "unknown key");
    return 0;
}

/* Apply "section.key=value" overrides to the parsed file. Values are read whole, whatever their
 * length; the key is the text between the last '.' before the '=' and the '='. */
static int apply_overrides(Loader *L, const char *const *ov, int n)
{
    for (int i = 0; i < n; i++) {
        char *buf = strdup(ov[i]);
        if (!buf) {
            snprintf(L->err, L->errsz, "out of memory");
            return -ENOMEM;
        }
        char *eq = strchr(buf, '='), *dot = NULL;
        for (char *p = buf; eq && p < eq; p++)
            if (*p == '.')
                dot = p;
        if (!eq || !dot || dot == buf || dot + 1 == eq) {
            snprintf(L->err, L->errsz, "--set %s: expected SECTION.KEY=VALUE", ov[i]);
            free(buf);
            return -EINVAL;
        }
        *eq = *dot = 0;
        char *key = dot + 1, *value = eq + 1;
        while (*value == ' ')
            value++;
        for (char *p = eq - 1; p > key && *p == ' '; p--)
            *p = 0;
        int rc = ini_set(&L->ini, buf, key, value);
        free(buf);
        if (rc < 0) {
            snprintf(L->err, L->errsz, "out of memory");
            return -ENOMEM;
        }
    }
    return 0;
}

/* "GM=1 a=1 e=0.6 ..." of the first member, for metadata. */
static void params_text(Scene *s)
{
    size_t n = 0;
    const SceneMember *m = &s->members[0];
    for (int i = 0; i < s->sys->n_param && n < sizeof s->params_text - 40; i++)
        n += (size_t)snprintf(s->params_text + n, sizeof s->params_text - n, "%s%s=%.10g",
                              i ? " " : "", s->sys->params[i].name, m->params[i]);
    for (int i = 0; i < s->sys->n_state && n < sizeof s->params_text - 40; i++)
        n += (size_t)snprintf(s->params_text + n, sizeof s->params_text - n, " %s0=%.10g",
                              s->sys->state[i].name, m->y0[i]);
}

static void scene_name_from_path(Scene *s, const char *path)
{
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    snprintf(s->name, sizeof s->name, "%s", base);
    char *dot = strrchr(s->name, '.');
    if (dot && dot != s->name)
        *dot = 0;
}

/* model_only: [time] gives only t0 (default 0), and the integrator, panels, decorations and the
 * unknown-key check are left out. */
static int load_sections(Loader *L, int model_only)
{
    int rc = check_sections(L);
    if (!rc)
        rc = load_scene_section(L);
    if (!rc)
        rc = load_lagrangian(L);
    if (!rc)
        rc = load_system(L);
    if (!rc)
        rc = load_params(L);
    if (!rc)
        rc = load_initial(L);
    if (!rc)
        rc = check_definitions(L);
    if (!rc && !model_only)
        rc = load_integrator(L);
    if (!rc)
        rc = model_only ? opt_num(L, ini_find_section(&L->ini, "time"), "t0", &L->s->t0)
                        : load_time(L);
    if (!rc)
        rc = load_families(L);
    if (!rc)
        rc = check_lagrangian_start(L);
    if (model_only || rc)
        return rc;
    rc = check_curve_points(L);
    if (!rc)
        rc = load_panels(L);
    if (!rc)
        rc = load_decorations(L);
    if (!rc)
        rc = format_titles(L);
    if (!rc)
        rc = check_unknown(L);
    return rc;
}

static int load_file(Scene **out, const char *path, const char *const *overrides, int n_overrides,
                     int model_only, char *err, size_t errsz)
{
    *out = NULL;
    Loader L = {.err = err, .errsz = errsz, .model_only = model_only};
    int rc = ini_load(path, &L.ini, err, errsz);
    if (rc < 0)
        return rc;
    L.s = calloc(1, sizeof(Scene));
    if (!L.s || !(L.s->scope = scope_new())) {
        free(L.s);
        ini_free(&L.ini);
        snprintf(err, errsz, "out of memory");
        return -ENOMEM;
    }
    snprintf(L.s->path, sizeof L.s->path, "%s", path);
    scene_name_from_path(L.s, path);
    rc = apply_overrides(&L, overrides, n_overrides);
    if (!rc)
        rc = load_sections(&L, model_only);
    ini_free(&L.ini);
    if (rc < 0) {
        scene_free(&L.s);
        return rc;
    }
    params_text(L.s);
    *out = L.s;
    return 0;
}

int scene_load(Scene **out, const char *path, const char *const *overrides, int n_overrides,
               char *err, size_t errsz)
{
    return load_file(out, path, overrides, n_overrides, 0, err, errsz);
}

int scene_load_model(Scene **out, const char *path, const char *const *overrides, int n_overrides,
                     char *err, size_t errsz)
{
    return load_file(out, path, overrides, n_overrides, 1, err, errsz);
}

void scene_free(Scene **sp)
{
    if (!sp || !*sp)
        return;
    Scene *s = *sp;
    for (int i = 0; i < s->n_members; i++) {
        scope_free(&s->members[i].scope);
        free(s->members[i].params);
        free(s->members[i].y0);
    }
    scope_free(&s->scope);
    lagsys_destroy(&s->sys_owned);
    free(s);
    *sp = NULL;
}

/* Format one {expr[:fmt]} field into out. */
static int format_field(Scope *scope, const char *field, const char *where, char *out, size_t outsz,
                        char *err, size_t errsz)
{
    char expr[256], fmt[16] = ".4g";
    const char *colon = strrchr(field, ':');
    size_t n = colon ? (size_t)(colon - field) : strlen(field);
    if (n >= sizeof expr || (colon && strlen(colon + 1) >= sizeof fmt - 2)) {
        snprintf(err, errsz, "%s: field {%s} too long", where, field);
        return -EINVAL;
    }
    memcpy(expr, field, n);
    expr[n] = 0;
    if (colon)
        snprintf(fmt, sizeof fmt, "%s", colon + 1);
    char spec[24], why[96];
    if (exprfmt_number_spec(fmt, spec, sizeof spec, why, sizeof why) < 0) {
        snprintf(err, errsz, "%s: bad format ':%s' in {%s} (%s)", where, fmt, field, why);
        return -EINVAL;
    }
    double v;
    int rc = scope_eval(scope, expr, where, &v, err, errsz);
    if (rc < 0)
        return rc;
    char num[64];
    snprintf(num, sizeof num, spec, v);
    /* a leading '-' becomes the markup's minus sign through the font's minus rule */
    if (strlen(num) >= outsz) {
        snprintf(err, errsz, "%s: text too long", where);
        return -EINVAL;
    }
    strcpy(out, num);
    return 0;
}

int scene_format(Scope *scope, const char *tmpl, const char *where, char *out, size_t outsz,
                 char *err, size_t errsz)
{
    size_t n = 0;
    for (const char *p = tmpl; *p; p++) {
        if (*p == '{' && !(p > tmpl && (p[-1] == '_' || p[-1] == '^'))) {
            const char *close = strchr(p, '}');
            if (!close) {
                snprintf(err, errsz, "%s: unclosed '{' in '%s'", where, tmpl);
                return -EINVAL;
            }
            char field[300];
            snprintf(field, sizeof field, "%.*s", (int)(close - p - 1), p + 1);
            int rc = format_field(scope, field, where, out + n, outsz - n, err, errsz);
            if (rc < 0)
                return rc;
            n += strlen(out + n);
            p = close;
            continue;
        }
        if (n + 1 >= outsz) {
            snprintf(err, errsz, "%s: text too long", where);
            return -EINVAL;
        }
        out[n++] = *p;
        out[n] = 0;
    }
    out[n] = 0;
    return 0;
}
