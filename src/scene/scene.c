/* scene.c - compile a scene file (INI) into the immutable Scene model of scene.h: apply the
 * --set overrides, check the section names, run the section loaders (scene/load_*.c, one per
 * kind of section, sharing scene/loader.h) in dependency order, then report any key no loader
 * read. Also the [scene] section itself and the {expr} fields of texts. */
#include "scene/scene.h"
#include "scene/loader.h"

#include "core/exprfmt.h"
#include "scene/values.h"
#include "sim/lagsys.h"

#include <ctype.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *const scene_measure_names[MEASURE_COUNT] = {"amplitude", "max",    "min",  "mean",
                                                         "final",     "period", "event"};

const char *const scene_label_shows[] = {"always", "still", "animation", NULL};
const char *const scene_legend_names[LEGEND_COUNT] = {"none",        "upper right", "upper left",
                                                      "lower right", "lower left",  "best",
                                                      "curves"};

/* [scene]: the look (load_style.c: style files, then the scene's own keys), the title and
 * the output kind. */
static int load_scene_section(Loader *L)
{
    Scene *s = L->s;
    int sec = inifile_find_section(&L->ini, "scene");
    int rc = load_scene_look(L);
    if (rc)
        return rc;
    const SceneLook *look = &L->look;
    s->width = look->width, s->height = look->height;
    s->theme = look->theme;
    s->background = look->has_background ? look->background : theme_get(s->theme)->background;
    s->font_size = (float)look->font_size;
    s->serif = look->serif;
    s->n_palette = look->n_palette;
    memcpy(s->palette, look->palette, sizeof s->palette);
    strcpy(s->output, "png");
    IniEntry *e = loader_take(L, sec, "output");
    if (e) {
        static const char *kinds[] = {"png", "mp4", "webm", "gif", "frames"};
        int ok = 0;
        for (int i = 0; i < 5; i++)
            ok |= !strcmp(e->value, kinds[i]);
        if (!ok)
            return loader_fail(L, e, "expected png, mp4, webm, gif or frames, not '%s'", e->value);
        strcpy(s->output, e->value);
    }
    return loader_text(L, sec, "title", s->title, sizeof s->title);
}

static int load_decorations(Loader *L)
{
    Scene *s = L->s;
    for (int sec = 0; sec < L->ini.n_sections; sec++) {
        const char *name = L->ini.sections[sec].name;
        int rc = 0;
        if (!strncmp(name, "overlay.", 8)) {
            if (s->n_overlays == SCENE_MAX_OVERLAYS)
                return loader_sec_fail(L, sec, "is one overlay too many (at most %d)",
                                       SCENE_MAX_OVERLAYS);
            rc = load_overlay(L, sec, &s->overlays[s->n_overlays++]);
        } else if (!strncmp(name, "shape.", 6)) {
            if (s->n_shapes == SCENE_MAX_SHAPES)
                return loader_sec_fail(L, sec, "is one shape too many (at most %d)",
                                       SCENE_MAX_SHAPES);
            rc = load_shape(L, sec, &s->shapes[s->n_shapes++]);
        } else if (!strncmp(name, "sweep.", 6)) {
            if (s->n_sweeps == SCENE_MAX_SWEEPS)
                return loader_sec_fail(L, sec, "is one sweep too many (at most %d)",
                                       SCENE_MAX_SWEEPS);
            rc = load_sweep(L, sec, &s->sweeps[s->n_sweeps++]);
        } else if (!strncmp(name, "label.", 6)) {
            if (s->n_labels == SCENE_MAX_LABELS)
                return loader_sec_fail(L, sec, "is one label too many (at most %d)",
                                       SCENE_MAX_LABELS);
            rc = load_label(L, sec, &s->labels[s->n_labels++]);
        }
        if (rc < 0)
            return rc;
    }
    return 0;
}

/* Titles, axis labels, overlay labels and shapes' labels may hold {expr} fields: evaluate them with the first run's
 * values (a small-multiples cell's title: with its own first run's). */
static int format_titles(Loader *L)
{
    Scene *s = L->s;
    enum { MAX_TEXTS = 1 + 3 * SCENE_MAX_PANELS + SCENE_MAX_OVERLAYS + SCENE_MAX_SHAPES };
    char *texts[MAX_TEXTS];
    size_t sizes[MAX_TEXTS];
    int n = 0;
    texts[n] = s->title, sizes[n++] = sizeof s->title;
    int who[MAX_TEXTS] = {0}; /* whose values fill it */
    for (int i = 0; i < s->n_panels; i++) {
        ScenePanel *p = &s->panels[i];
        who[n] = p->title_member, texts[n] = p->title, sizes[n++] = sizeof p->title;
        texts[n] = p->xlabel, sizes[n++] = sizeof p->xlabel;
        texts[n] = p->ylabel, sizes[n++] = sizeof p->ylabel;
    }
    for (int i = 0; i < s->n_overlays; i++)
        texts[n] = s->overlays[i].label, sizes[n++] = sizeof s->overlays[i].label;
    for (int i = 0; i < s->n_shapes; i++) /* with the first run's values, as [label]s */
        texts[n] = s->shapes[i].label, sizes[n++] = sizeof s->shapes[i].label;
    for (int i = 0; i < n; i++) {
        char out[256], tmpl[256];
        snprintf(tmpl, sizeof tmpl, "%s", texts[i]);
        int rc = scene_format(s->members[who[i]].scope, tmpl, L->ini.path, out, sizes[i], L->err,
                              L->errsz);
        if (rc < 0)
            return rc;
        snprintf(texts[i], sizes[i], "%s", out);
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
    int rc = load_check_sections(L);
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
        rc = load_check_definitions(L);
    if (!rc && !model_only)
        rc = load_integrator(L);
    if (!rc)
        rc = model_only ? loader_num(L, inifile_find_section(&L->ini, "time"), "t0", &L->s->t0)
                        : load_time(L);
    if (!rc)
        rc = load_families(L);
    if (!rc)
        rc = load_check_lagrangian_start(L);
    if (model_only || rc)
        return rc;
    rc = load_check_curve_points(L);
    if (!rc)
        rc = load_panels(L);
    if (!rc)
        rc = load_decorations(L);
    if (!rc)
        rc = format_titles(L);
    if (!rc)
        rc = load_check_unknown(L);
    return rc;
}

static int load_file(Scene **out, const char *path, const SceneLoadOptions *opt, int model_only,
                     char *err, size_t errsz)
{
    *out = NULL;
    Loader L = {.err = err, .errsz = errsz, .model_only = model_only, .style = opt->style};
    int rc = inifile_load(path, &L.ini, err, errsz);
    if (rc < 0)
        return rc;
    L.s = calloc(1, sizeof(Scene));
    if (!L.s || !(L.s->scope = scope_new())) {
        free(L.s);
        inifile_free(&L.ini);
        snprintf(err, errsz, "out of memory");
        return -ENOMEM;
    }
    snprintf(L.s->path, sizeof L.s->path, "%s", path);
    scene_name_from_path(L.s, path);
    rc = load_overrides(&L, opt->overrides, opt->n_overrides);
    if (!rc)
        rc = load_sections(&L, model_only);
    inifile_free(&L.ini);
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
    SceneLoadOptions o = {.overrides = overrides, .n_overrides = n_overrides};
    return load_file(out, path, &o, 0, err, errsz);
}

int scene_load_with(Scene **out, const char *path, const SceneLoadOptions *opt, char *err,
                    size_t errsz)
{
    SceneLoadOptions none = {0};
    return load_file(out, path, opt ? opt : &none, 0, err, errsz);
}

int scene_load_model(Scene **out, const char *path, const char *const *overrides, int n_overrides,
                     char *err, size_t errsz)
{
    SceneLoadOptions o = {.overrides = overrides, .n_overrides = n_overrides};
    return load_file(out, path, &o, 1, err, errsz);
}

Color scene_cycle_color(const Scene *s, int i)
{
    if (s->n_palette <= 0)
        return values_cycle(i);
    i %= s->n_palette;
    return s->palette[i < 0 ? i + s->n_palette : i];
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
    for (int i = 0; i < s->n_sweeps; i++)
        free(s->sweeps[i].x), free(s->sweeps[i].params), free(s->sweeps[i].y0);
    scope_free(&s->scope);
    lagsys_destroy(&s->sys_owned);
    free(s);
    *sp = NULL;
}

/* Format one {expr[:fmt]} field into out. */
static int format_field(Scope *scope, const char *field, const char *where, char *out, size_t outsz,
                        char *err, size_t errsz)
{
    char expr[256], fmt[16] = EXPRFMT_DEFAULT_FORMAT;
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
    char num[96];
    /* as label fields do: 7.3\times10^{-5}, never 7.3e-05; a leading '-' becomes the
     * markup's minus sign through the font's minus rule */
    exprfmt_number(v, spec, num, sizeof num);
    if (strlen(num) >= outsz) {
        snprintf(err, errsz, "%s: text too long", where);
        return -EINVAL;
    }
    strcpy(out, num);
    return 0;
}

int scene_is_field(const char *text, const char *p)
{
    if (*p != '{')
        return 0;
    if (p > text && (p[-1] == '_' || p[-1] == '^'))
        return 0;
    const char *q = p;
    /* step back over the argument groups before it: \frac{a}{b} has two */
    while (q > text && q[-1] == '}') {
        int depth = 0;
        do {
            q--;
            depth += *q == '}' ? 1 : *q == '{' ? -1 : 0;
        } while (q > text && depth > 0);
        if (depth > 0)
            return 1;
    }
    const char *w = q;
    while (w > text && isalpha((unsigned char)w[-1]))
        w--;
    return !(w < q && w > text && w[-1] == '\\');
}

int scene_format(Scope *scope, const char *tmpl, const char *where, char *out, size_t outsz,
                 char *err, size_t errsz)
{
    size_t n = 0;
    for (const char *p = tmpl; *p; p++) {
        if (scene_is_field(tmpl, p)) {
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
