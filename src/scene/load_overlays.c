/* load_overlays.c - [overlay.NAME] sections: parametric curves drawn in a panel. */
#include "scene/loader.h"

#include <stdio.h>
#include <string.h>

int load_overlay(Loader *L, int sec, SceneOverlay *o)
{
    snprintf(o->name, sizeof o->name, "%s", loader_sub_name(L->ini.sections[sec].name));
    o->style = (SceneStyle){
        .color = {0.25f, 0.25f, 0.25f, 1}, .width = (float)L->look.overlay_width, .alpha = 1};
    o->samples = 400;
    o->above = 1; /* a closed form goes over the runs it is compared with */
    strcpy(o->param, "s");
    double samples = o->samples;
    int has_range, rc = loader_panel_ref(L, sec, &o->panel);
    if (!rc)
        rc = loader_text(L, sec, "param", o->param, sizeof o->param);
    if (!rc)
        rc = loader_numbers(L, sec, "range", o->range, 2, &has_range);
    if (!rc)
        rc = loader_num(L, sec, "samples", &samples);
    if (!rc)
        rc = loader_text(L, sec, "label", o->label, sizeof o->label);
    if (!rc)
        rc = loader_style(L, sec, &o->style);
    /* a translucent overlay is a band the runs are drawn on: drawn over them, it would tint
     * them, and the legend's colours would no longer be the plot's (the review's incline_block,
     * lagrange_spring_input); so it goes under them unless the scene says `above` */
    if (!rc && o->style.alpha < 1)
        o->above = 0;
    if (!rc)
        rc = loader_bool(L, sec, "above", &o->above);
    if (!rc)
        rc = loader_bool(L, sec, "reveal", &o->reveal);
    if (rc)
        return rc;
    if (!has_range || !(o->range[1] > o->range[0])) {
        return loader_sec_fail(L, sec, "needs 'range = lo, hi' with hi > lo");
    }
    if (samples < 2 || samples > 1e5)
        return loader_fail(L, loader_take(L, sec, "samples"), "samples must be in [2, 1e5]");
    o->samples = (int)samples;
    /* x and y are checked with the parameter defined as a name of the scope */
    double zero = 0;
    scope_define_value(L->s->scope, o->param, zero, "overlay parameter");
    IniEntry *ex = loader_take(L, sec, "x"), *ey = loader_take(L, sec, "y");
    if (!ex || !ey) {
        return loader_sec_fail(L, sec, "needs 'x' and 'y' expressions of '%s'", o->param);
    }
    rc = loader_var_expr(L, ex, o->x, sizeof o->x);
    if (!rc)
        rc = loader_var_expr(L, ey, o->y, sizeof o->y);
    return rc;
}
