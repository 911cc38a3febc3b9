/* load_labels.c - [label.NAME] sections: texts in a panel, with {expr} fields that may follow
 * the run's variables from frame to frame. */
#include "scene/loader.h"

#include "core/expr.h"
#include "core/exprfmt.h"
#include "scene/values.h"

#include <stdio.h>
#include <string.h>

typedef struct FieldScan {
    const SystemClass *sys;
    int dynamic, time;
} FieldScan;

static void scan_name(void *ctx, const char *name)
{
    FieldScan *fs = ctx;
    fs->dynamic |= loader_is_run_var(fs->sys, name);
    fs->time |= !strcmp(name, "t");
}

/* Check the {expr[:fmt]} fields of a label's text; *dynamic = 1 when one uses a run
 * variable, *time = 1 when one uses t. The fields follow scene_format's rule (braces after _
 * or ^ are markup). */
static int label_fields(Loader *L, IniEntry *e, int *dynamic, int *time)
{
    FieldScan fs = {L->s->sys, 0, 0};
    for (const char *p = e->value; *p; p++) {
        if (!scene_is_field(e->value, p))
            continue;
        const char *close = strchr(p, '}');
        if (!close)
            return loader_fail(L, e, "unclosed '{'");
        char field[300], buf[300];
        snprintf(field, sizeof field, "%.*s", (int)(close - p - 1), p + 1);
        char *colon = strrchr(field, ':'), spec[24], why[96];
        if (colon && exprfmt_number_spec(colon + 1, spec, sizeof spec, why, sizeof why) < 0)
            return loader_fail(L, e, "bad format ':%s' in {%s} (%s)", colon + 1, field, why);
        if (colon)
            *colon = 0;
        int rc = loader_var_text(L, e, field, buf, sizeof buf);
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
    *dynamic = fs.dynamic, *time = fs.time;
    return 0;
}

int load_label(Loader *L, int sec, SceneLabel *lb)
{
    snprintf(lb->name, sizeof lb->name, "%s", loader_sub_name(L->ini.sections[sec].name));
    double at[2] = {0.03, 0.04}, size = L->s->font_size;
    lb->anchor = ANCHOR_LEFT | ANCHOR_TOP;
    lb->color = (Color){0.1f, 0.1f, 0.1f, 1};
    int has_at, rc = loader_panel_ref(L, sec, &lb->panel);
    if (!rc)
        rc = loader_numbers(L, sec, "at", at, 2, &has_at);
    if (!rc)
        rc = loader_num(L, sec, "size", &size);
    if (!rc)
        rc = loader_color(L, sec, "color", &lb->color);
    if (rc)
        return rc;
    IniEntry *e = loader_take(L, sec, "anchor");
    if (e && values_anchor(e->value, &lb->anchor) < 0)
        return loader_fail(L, e, "expected e.g. 'left top', 'center', 'right bottom'");
    lb->show = LABEL_SHOW_ALWAYS;
    int rc_show = loader_choice(L, sec, "show", scene_label_shows, &lb->show);
    if (rc_show)
        return rc_show;
    lb->at[0] = (float)at[0], lb->at[1] = (float)at[1], lb->size = (float)size;
    e = loader_take(L, sec, "text");
    if (!e) {
        return loader_sec_fail(L, sec, "needs 'text'");
    }
    int rc2 = label_fields(L, e, &lb->dynamic, &lb->shows_time);
    if (rc2 < 0)
        return rc2;
    if (lb->dynamic) { /* filled in per frame by the visual stage */
        if (strlen(e->value) >= sizeof lb->text)
            return loader_fail(L, e, "text too long");
        strcpy(lb->text, e->value);
        return 0;
    }
    char w[320];
    loader_where(L, e, w, sizeof w);
    return scene_format(L->s->members[0].scope, e->value, w, lb->text, sizeof lb->text, L->err,
                        L->errsz);
}
