/* load_panels.c - [panel.NAME] sections: world and plot panels, their axes, limits and
 * decorations. */
#include "scene/loader.h"

#include "core/countof.h"

#include "scene/values.h"

#include <ctype.h> /* isspace, isalnum: reading an axis expression */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

/* "families = a, b": which families a panel draws (default all). */
/* "snapshots = t, t, ...": a world still's faded mechanisms at those times of the run. */
static int load_snapshots(Loader *L, int sec, ScenePanel *p)
{
    const IniEntry *e = sec >= 0 ? inifile_find(&L->ini, sec, "snapshots") : NULL;
    int rc = loader_number_list(L, sec, "snapshots", p->snapshot, SCENE_MAX_SNAPSHOTS,
                                &p->n_snapshots);
    if (rc || !e)
        return rc;
    if (p->kind != PANEL_WORLD)
        return loader_fail(L, e, "only a world panel takes snapshots");
    for (int i = 0; i < p->n_snapshots; i++)
        if (!(p->snapshot[i] >= L->s->t0 && p->snapshot[i] <= L->s->t1))
            return loader_fail(L, e, "a snapshot must be inside the run's time, %g to %g s, not %g",
                               L->s->t0, L->s->t1, p->snapshot[i]);
    return 0;
}

static int panel_families(Loader *L, int sec, ScenePanel *p)
{
    IniEntry *e = loader_take(L, sec, "families");
    p->families_mask = p->sweep_param[0] ? 0 : ~0; /* a diagram of equilibria draws no runs */
    if (!e)
        return 0;
    if (!strcmp(e->value, "none")) { /* a plot of overlays or sweeps only */
        p->families_mask = 0;
        return 0;
    }
    int n;
    return loader_families(L, e, &p->families_mask, &n);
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

/* Is the axis in degrees: its label shows "°" (or \deg) and its expression is a product or
 * quotient that ends by dividing by deg ("theta/deg", "(phi - phi0)/deg", "-2*a/deg"), with no
 * sum, difference or comparison at the top level ("a - b/deg" mixes units: not detected)? */
static int axis_in_degrees(const char *expr, const char *label)
{
    if (!strstr(label, "\xc2\xb0") && !strstr(label, "\\deg"))
        return 0;
    size_t n = strlen(expr);
    while (n > 0 && isspace((unsigned char)expr[n - 1]))
        n--;
    if (n < 4 || strncmp(expr + n - 3, "deg", 3))
        return 0;
    size_t i = n - 3;
    while (i > 0 && isspace((unsigned char)expr[i - 1]))
        i--;
    if (i == 0 || expr[i - 1] != '/')
        return 0;
    /* no top-level operator of a lower precedence than '/': a '+' or '-' after an operand is
     * binary (a '-' after an operator or '(' is a sign) */
    int depth = 0;
    char prev = 0;
    for (size_t k = 0; k < n; k++) {
        char c = expr[k];
        depth += (c == '(') - (c == ')');
        if (depth == 0 && strchr("<>=!?:,&|", c))
            return 0;
        if (depth == 0 && (c == '+' || c == '-') && prev &&
            (isalnum((unsigned char)prev) || strchr("_.)'", prev)))
            return 0;
        if (!isspace((unsigned char)c))
            prev = c;
    }
    return 1;
}

/* "xticks"/"yticks = auto | decimal | pi | deg" into *t; auto (the default) is deg for an axis
 * in degrees, decimal otherwise. */
static int load_ticks(Loader *L, int sec, const char *key, const char *expr, const char *label,
                      SceneTicks *t)
{
    IniEntry *e = loader_take(L, sec, key);
    const char *v = e ? e->value : "auto";
    if (!strcmp(v, "auto"))
        *t = axis_in_degrees(expr, label) ? SCENE_TICKS_DEG : SCENE_TICKS_DECIMAL;
    else if (!strcmp(v, "decimal"))
        *t = SCENE_TICKS_DECIMAL;
    else if (!strcmp(v, "pi"))
        *t = SCENE_TICKS_PI;
    else if (!strcmp(v, "deg"))
        *t = SCENE_TICKS_DEG;
    else
        return loader_fail(L, e, "expected auto, decimal, pi or deg, not '%s'", v);
    return 0;
}

/* "xunwrap"/"yunwrap = PERIOD" (an expression) into *period: positive, and not beside a wrap
 * of the same axis, which would fold what this unfolds. */
static int load_unwrap(Loader *L, int sec, const char *key, const char *wrap_key, int has_wrap,
                       double *period)
{
    IniEntry *e = loader_take(L, sec, key);
    if (!e)
        return 0;
    int rc = loader_eval(L, e, period);
    if (rc)
        return rc;
    if (!(*period > 0) || !isfinite(*period))
        return loader_fail(L, e, "the period must be positive, not %g", *period);
    if (has_wrap)
        return loader_fail(L, e, "%s folds the axis into a range and %s unfolds it: give one",
                           wrap_key, key);
    return 0;
}

/* The angle keys of a plot's axes: xticks, yticks, xunwrap, yunwrap. */
static int load_panel_angles(Loader *L, int sec, ScenePanel *p)
{
    int rc = load_ticks(L, sec, "xticks", p->x, p->xlabel, &p->xticks);
    if (!rc)
        rc = load_ticks(L, sec, "yticks", p->y, p->ylabel, &p->yticks);
    if (!rc)
        rc = load_unwrap(L, sec, "xunwrap", "xwrap", p->has_xwrap, &p->xunwrap);
    if (!rc)
        rc = load_unwrap(L, sec, "yunwrap", "ywrap", p->has_ywrap, &p->yunwrap);
    return rc;
}

static int load_panel_axes(Loader *L, int sec, ScenePanel *p)
{
    const SystemClass *sys = L->s->sys;
    int hx = p->kind == PANEL_WORLD ? sys->view_x : sys->phase_q;
    int hy = p->kind == PANEL_WORLD ? sys->view_y : sys->phase_p;
    var_name_of(sys, hx, p->x, sizeof p->x);
    var_name_of(sys, hy, p->y, sizeof p->y);
    int rc = loader_opt_var_expr(L, sec, "x", p->x, sizeof p->x);
    if (!rc)
        rc = loader_opt_var_expr(L, sec, "y", p->y, sizeof p->y);
    if (rc)
        return rc;
    if (!p->x[0] || !p->y[0]) {
        return loader_sec_fail(L, sec, "needs 'x' and 'y' expressions");
    }
    rc = loader_numbers(L, sec, "xlim", p->xlim, 2, &p->has_xlim);
    if (!rc)
        rc = loader_numbers(L, sec, "ylim", p->ylim, 2, &p->has_ylim);
    if (!rc)
        rc = loader_numbers(L, sec, "xwrap", p->xwrap, 2, &p->has_xwrap);
    if (!rc)
        rc = loader_numbers(L, sec, "ywrap", p->ywrap, 2, &p->has_ywrap);
    if (rc)
        return rc;
    if (p->has_ywrap && !(p->ywrap[1] > p->ywrap[0]))
        return loader_fail(L, loader_take(L, sec, "ywrap"),
                           "the upper bound must exceed the lower");
    if (p->has_xlim && !(p->xlim[1] > p->xlim[0]))
        return loader_fail(L, loader_take(L, sec, "xlim"), "the upper limit must exceed the lower");
    if (p->has_ylim && !(p->ylim[1] > p->ylim[0]))
        return loader_fail(L, loader_take(L, sec, "ylim"), "the upper limit must exceed the lower");
    if (p->has_xwrap && !(p->xwrap[1] > p->xwrap[0]))
        return loader_fail(L, loader_take(L, sec, "xwrap"),
                           "the upper bound must exceed the lower");
    return load_panel_angles(L, sec, p);
}

static int load_panel(Loader *L, int sec)
{
    Scene *s = L->s;
    ScenePanel *p = &s->panels[s->n_panels++];
    snprintf(p->name, sizeof p->name, "%s", loader_sub_name(L->ini.sections[sec].name));
    IniEntry *e = loader_take(L, sec, "kind");
    if (!e || (strcmp(e->value, "world") && strcmp(e->value, "plot"))) {
        if (e)
            return loader_fail(L, e, "expected world or plot, not '%s'", e->value);
        return loader_sec_fail(L, sec, "needs 'kind = world' or 'kind = plot'");
    }
    p->kind = strcmp(e->value, "world") ? PANEL_PLOT : PANEL_WORLD;
    e = NULL;
    double rect[4] = {0, 0, 1, 1}, trail = 0, body = 7;
    int has_rect, rc = loader_numbers(L, sec, "rect", rect, 4, &has_rect);
    if (!rc && has_rect &&
        !(rect[0] >= 0 && rect[1] >= 0 && rect[2] <= 1 && rect[3] <= 1 && rect[2] > rect[0] &&
          rect[3] > rect[1]))
        return loader_fail(L, loader_take(L, sec, "rect"),
                           "expected x0, y0, x1, y1 with 0 <= x0 < x1 <= 1 "
                           "and 0 <= y0 < y1 <= 1");
    for (int i = 0; i < 4; i++)
        p->rect[i] = (float)rect[i];
    double weight = 1;
    if (!rc)
        rc = loader_num(L, sec, "weight", &weight);
    if (!rc && (e = loader_take(L, sec, "weight")) && !(weight > 0 && weight <= 10))
        return loader_fail(L, e, "weight must be in (0, 10]");
    p->weight = (float)weight;
    p->has_rect = has_rect;
    L->panel_sec[L->s->n_panels - 1] = sec;
    if (!rc && (e = loader_take(L, sec, "share"))) {
        static const struct {
            const char *name;
            int bits;
        } shares[] = {{"none", 0}, {"x", SHARE_X}, {"y", SHARE_Y}, {"xy", SHARE_X | SHARE_Y},
                      {"scale", SHARE_SCALE}};
        int found = -1;
        for (int i = 0; i < COUNT_OF(shares); i++)
            if (!strcmp(e->value, shares[i].name))
                found = i;
        if (found < 0)
            return loader_fail(L, e, "expected none, x, y, xy or scale, not '%s'", e->value);
        if (shares[found].bits == SHARE_SCALE && p->kind != PANEL_WORLD)
            return loader_fail(L, e, "share = scale is for world panels (plots share x or y)");
        if ((shares[found].bits & (SHARE_X | SHARE_Y)) && p->kind != PANEL_PLOT)
            return loader_fail(L, e, "a world panel shares its scale (share = scale), not x or y");
        p->share = shares[found].bits;
    }
    p->legend = LEGEND_NONE;
    p->show_path = 1;
    p->trace = 1;
    p->fit = 1;
    p->members_mask = ~(uint64_t)0, p->cell_group = -1;
    if (!rc)
        rc = loader_text(L, sec, "multiples", p->multiples, sizeof p->multiples);
    double columns = 0;
    if (!rc)
        rc = loader_num(L, sec, "columns", &columns);
    if (!rc && (e = loader_take(L, sec, "columns"))) {
        if (!p->multiples[0])
            return loader_fail(L, e, "columns is for a panel of small multiples (multiples = ...)");
        if (!(columns >= 1 && columns <= SCENE_MAX_PANELS && columns == floor(columns)))
            return loader_fail(L, e, "columns must be a whole number from 1 to %d", SCENE_MAX_PANELS);
    }
    p->columns = (int)columns;
    if (!rc)
        rc = loader_text(L, sec, "title", p->title, sizeof p->title);
    if (!rc)
        rc = loader_text(L, sec, "xlabel", p->xlabel, sizeof p->xlabel);
    if (!rc)
        rc = loader_text(L, sec, "ylabel", p->ylabel, sizeof p->ylabel);
    if (!rc)
        rc = loader_bool(L, sec, "grid", &p->grid);
    if (!rc)
        rc = loader_bool(L, sec, "minor", &p->minor_ticks);
    if (!rc && (e = loader_take(L, sec, "aspect"))) {
        if (strcmp(e->value, "equal") && strcmp(e->value, "auto"))
            return loader_fail(L, e, "expected equal or auto");
        if (p->kind != PANEL_PLOT && !strcmp(e->value, "equal"))
            return loader_fail(L, e, "aspect = equal is for plots (a world panel is always so)");
        p->aspect_equal = !strcmp(e->value, "equal");
    }
    if (!rc)
        rc = loader_bool(L, sec, "path", &p->show_path);
    if (!rc)
        rc = loader_bool(L, sec, "trace", &p->trace);
    if (!rc)
        rc = loader_bool(L, sec, "ghost", &p->ghost);
    if (!rc)
        rc = loader_bool(L, sec, "fit", &p->fit);
    if (!rc)
        rc = load_snapshots(L, sec, p);
    if (!rc)
        rc = loader_num(L, sec, "trail", &trail);
    if (!rc)
        rc = loader_num(L, sec, "body_radius", &body);
    if (!rc)
        rc = loader_num(L, sec, "scalebar", &p->scalebar);
    if (!rc)
        rc = loader_text(L, sec, "scalebar_label", p->scalebar_label, sizeof p->scalebar_label);
    if (!rc && p->scalebar < 0)
        return loader_fail(L, loader_take(L, sec, "scalebar"), "scalebar must not be negative");
    if (!rc)
        rc = load_panel_axes(L, sec, p);
    if (!rc)
        rc = load_phase_tools(L, sec, p);
    if (!rc)
        rc = panel_families(L, sec, p);
    if (rc)
        return rc;
    if ((e = loader_take(L, sec, "trail")) && trail < 0)
        return loader_fail(L, e, "trail must not be negative");
    if ((e = loader_take(L, sec, "body_radius")) && (body < 0 || body > 100))
        return loader_fail(L, e, "body_radius must be in [0, 100] px");
    p->trail = trail, p->body_radius = (float)body;
    if ((e = loader_take(L, sec, "legend"))) {
        int pos = !strcmp(e->value, "yes") ? LEGEND_BEST : -1;
        for (int i = 0; i < LEGEND_COUNT; i++)
            if (!strcmp(e->value, scene_legend_names[i]))
                pos = i;
        if (pos < 0)
            return loader_fail(L, e,
                               "expected best (or yes), curves, none, upper right, upper left, "
                               "lower right or lower left");
        p->legend = (LegendPos)pos;
    }
    return 0;
}

/* Rows or columns: panels from..from+n-1 share the box [x0, x1] x [y0, y1] along one axis in
 * proportion to their weights. */
static void split(Scene *s, int from, int n, int columns, float x0, float y0, float x1, float y1)
{
    float total = 0, at = 0;
    for (int i = from; i < from + n; i++)
        total += s->panels[i].weight;
    for (int i = from; i < from + n; i++) {
        float a = at / total, b = (at + s->panels[i].weight) / total;
        at += s->panels[i].weight;
        float *r = s->panels[i].rect;
        if (columns)
            r[0] = x0 + a * (x1 - x0), r[2] = x0 + b * (x1 - x0), r[1] = y0, r[3] = y1;
        else
            r[0] = x0, r[2] = x1, r[1] = y0 + a * (y1 - y0), r[3] = y0 + b * (y1 - y0);
    }
}

/* The automatic layout, when no panel has a `rect` ([scene] layout = auto, the default):
 * one panel fills the figure; two sit side by side; three put the first (the mechanism, as a
 * rule) in the left column and stack the others on the right; four make a 2 x 2 grid, more a
 * grid of ceil(n/2) columns. `layout = columns` or `rows` puts them all in one row or column.
 * Weights size the columns (rows in a column). */
static int auto_layout(Loader *L)
{
    Scene *s = L->s;
    int sec = inifile_find_section(&L->ini, "scene");
    IniEntry *e = sec >= 0 ? loader_take(L, sec, "layout") : NULL;
    const char *how = e ? e->value : "auto";
    if (strcmp(how, "auto") && strcmp(how, "columns") && strcmp(how, "rows"))
        return loader_fail(L, e, "expected auto, columns or rows, not '%s'", how);
    int n_rects = 0, bare = -1;
    for (int i = 0; i < s->n_panels; i++)
        if (s->panels[i].has_rect)
            n_rects++;
        else if (bare < 0)
            bare = i;
    if (n_rects == s->n_panels && !e)
        return 0;
    if (n_rects > 0 && bare >= 0)
        return loader_sec_fail(L, L->panel_sec[bare],
                               "has no rect while other panels have one: give every panel a "
                               "rect, or none for the automatic layout");
    if (n_rects > 0)
        return loader_fail(L, e, "layout = %s is for panels without rect", how);
    int n = s->n_panels;
    if (!strcmp(how, "columns") || (!strcmp(how, "auto") && n == 2))
        split(s, 0, n, 1, 0, 0, 1, 1);
    else if (!strcmp(how, "rows") || n == 1)
        split(s, 0, n, 0, 0, 0, 1, 1);
    else if (n == 3) {
        float w0 = s->panels[0].weight, w1 = 0.5f * (s->panels[1].weight + s->panels[2].weight);
        float x = w0 / (w0 + w1);
        split(s, 0, 1, 1, 0, 0, x, 1);
        split(s, 1, 2, 0, x, 0, 1, 1);
    } else {
        int cols = (n + 1) / 2;
        split(s, 0, cols, 1, 0, 0, 1, 0.5f);
        split(s, cols, n - cols, 1, 0, 0.5f, 1, 1);
    }
    return 0;
}

int load_panels(Loader *L)
{
    for (int sec = 0; sec < L->ini.n_sections; sec++) {
        if (strncmp(L->ini.sections[sec].name, "panel.", 6))
            continue;
        if (L->s->n_panels == SCENE_MAX_PANELS) {
            return loader_sec_fail(L, sec, "is one panel too many (at most %d)", SCENE_MAX_PANELS);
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
    int rc = auto_layout(L);
    return rc ? rc : load_multiples(L);
}
