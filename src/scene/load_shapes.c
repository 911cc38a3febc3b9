/* load_shapes.c - [shape.NAME] sections: the pieces of a mechanism drawn in a world panel at
 * positions that are expressions of the run's variables. */
#include "scene/loader.h"

#include "scene/values.h"

#include <stdio.h>
#include <string.h>

static const char *const shape_kinds[] = {"polygon", "line",  "rod",   "spring", "arrow",
                                          "plane",   "dimension", "disc", "box", "pivot",
                                          "wheel",   "arc",   NULL};

/* "x1, y1; x2, y2; ...": `want` points (0 = 2 to 8), each expression checked, into sh->expr. */
static int shape_points(Loader *L, IniEntry *e, SceneShape *sh, int want)
{
    char pts[SCENE_SHAPE_EXPRS / 2 + 1][VALUES_ITEM_MAX], xy[3][VALUES_ITEM_MAX];
    int n = 0;
    for (const char *p = e->value; *p && n <= SCENE_SHAPE_EXPRS / 2; n++) {
        size_t k = strcspn(p, ";");
        if (k >= VALUES_ITEM_MAX)
            return loader_fail(L, e, "a point is too long");
        memcpy(pts[n], p, k), pts[n][k] = 0;
        p += k + (p[k] == ';');
    }
    if ((want && n != want) || (!want && (n < 2 || n > SCENE_SHAPE_EXPRS / 2)))
        return loader_fail(L, e,
                           want == 1 ? "expected one point x, y" : "expected points x, y; x, y...");
    for (int i = 0; i < n; i++) {
        if (values_split(pts[i], xy, 2) != 2)
            return loader_fail(L, e, "point %d: expected x, y", i + 1);
        for (int c = 0; c < 2; c++) {
            int rc = loader_var_text(L, e, xy[c], sh->expr[sh->n_exprs], sizeof sh->expr[0]);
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
    sh->label_side = -1;
    const char *need = k == SHAPE_POLYGON ? "points" : k >= SHAPE_DISC ? "at" : "from";
    IniEntry *e = loader_take(L, sec, need);
    if (!e) {
        return loader_sec_fail(L, sec, "needs '%s'", need);
    }
    rc = shape_points(L, e, sh, k == SHAPE_POLYGON ? 0 : 1);
    if (!rc && k < SHAPE_DISC && k != SHAPE_POLYGON) {
        IniEntry *to = loader_take(L, sec, "to");
        if (!to)
            return loader_fail(L, e, "a %s also needs 'to = x, y'", shape_kinds[k]);
        rc = shape_points(L, to, sh, 1);
    }
    IniEntry *r = loader_take(L, sec, k == SHAPE_BOX ? "size" : "radius");
    if (!rc && r && k == SHAPE_BOX) {
        char wh[3][VALUES_ITEM_MAX];
        if (values_split(r->value, wh, 2) != 2)
            return loader_fail(L, r, "expected width, height");
        rc = loader_var_text(L, r, wh[0], sh->size[0], sizeof sh->size[0]);
        if (!rc)
            rc = loader_var_text(L, r, wh[1], sh->size[1], sizeof sh->size[1]);
    } else if (!rc && r) {
        rc = loader_var_text(L, r, r->value, sh->size[0], sizeof sh->size[0]);
    } else if (!rc && (k == SHAPE_DISC || k == SHAPE_BOX || k == SHAPE_WHEEL || k == SHAPE_ARC)) {
        return loader_fail(L, e, "a %s also needs '%s'", shape_kinds[k],
                           k == SHAPE_BOX ? "size" : "radius");
    }
    if (!rc && k == SHAPE_ARC) { /* angles = a0, a1 */
        IniEntry *a = loader_take(L, sec, "angles");
        char ab[3][VALUES_ITEM_MAX];
        if (!a)
            return loader_fail(L, e, "an arc also needs 'angles = from, to' (rad)");
        if (values_split(a->value, ab, 2) != 2)
            return loader_fail(L, a, "expected from, to (rad)");
        rc = loader_var_text(L, a, ab[0], sh->angle, sizeof sh->angle);
        if (!rc)
            rc = loader_var_text(L, a, ab[1], sh->angle_to, sizeof sh->angle_to);
        if (!rc)
            rc = loader_text(L, sec, "label", sh->label, sizeof sh->label);
        if (!rc)
            rc = loader_bool(L, sec, "arrow", &sh->arrowhead);
        return rc;
    }
    if (!rc)
        rc = loader_opt_var_expr(L, sec, "angle", sh->angle, sizeof sh->angle);
    if (!rc)
        rc = loader_text(L, sec, "label", sh->label, sizeof sh->label);
    /* label_side: auto (-1, the clearest) or a side 0..4, right, left, above, below, inside */
    static const char *const sides[] = {"auto", "right", "left", "above", "below", "inside", NULL};
    IniEntry *side = rc ? NULL : inifile_find(&L->ini, sec, "label_side");
    int chosen = 0;
    if (!rc)
        rc = loader_choice(L, sec, "label_side", sides, &chosen);
    sh->label_side = chosen - 1;
    if (!rc && side && !sh->label[0])
        return loader_fail(L, side, "label_side needs a 'label'");
    IniEntry *away = rc ? NULL : loader_take(L, sec, "label_away");
    if (away) {
        char xy[3][VALUES_ITEM_MAX];
        if (values_split(away->value, xy, 2) != 2)
            return loader_fail(L, away, "expected x, y: the point the label keeps away from");
        if (!sh->label[0])
            return loader_fail(L, away, "label_away needs a 'label'");
        if (side)
            return loader_fail(L, away, "give label_side or label_away, not both");
        rc = loader_var_text(L, away, xy[0], sh->label_away[0], sizeof sh->label_away[0]);
        if (!rc)
            rc = loader_var_text(L, away, xy[1], sh->label_away[1], sizeof sh->label_away[1]);
    }
    IniEntry *show = rc ? NULL : inifile_find(&L->ini, sec, "label_show");
    if (show && !sh->label[0])
        return loader_fail(L, show, "label_show needs a 'label'");
    if (!rc)
        rc = loader_choice(L, sec, "label_show", scene_label_shows, &sh->label_show);
    return rc;
}

int load_shape(Loader *L, int sec, SceneShape *sh)
{
    snprintf(sh->name, sizeof sh->name, "%s", loader_sub_name(L->ini.sections[sec].name));
    IniEntry *e = loader_take(L, sec, "kind");
    sh->kind = -1;
    for (int i = 0; e && shape_kinds[i]; i++)
        if (!strcmp(e->value, shape_kinds[i]))
            sh->kind = i;
    if ((int)sh->kind < 0) {
        if (e)
            return loader_fail(L, e,
                               "expected polygon, line, rod, spring, arrow, plane, dimension, "
                               "disc, box, pivot, wheel or arc, not '%s'",
                               e->value);
        return loader_sec_fail(L, sec, "needs 'kind'");
    }
    double width = 2, coils = 8;
    sh->color = (Color){0.15f, 0.15f, 0.15f, 1};
    sh->fill = sh->kind == SHAPE_POLYGON ? (Color){0.88f, 0.88f, 0.88f, 1}
                                         : (Color){0.55f, 0.72f, 0.86f, 1};
    int rc = loader_panel_ref(L, sec, &sh->panel);
    if (!rc)
        rc = shape_geometry(L, sec, sh);
    if (!rc)
        rc = loader_num(L, sec, "width", &width);
    if (!rc)
        rc = loader_num(L, sec, "coils", &coils);
    if (!rc)
        rc = loader_color(L, sec, "color", &sh->color);
    IniEntry *ef = loader_take(L, sec, "fill");
    sh->fill_run = ef && !strcmp(ef->value, "run");
    if (!rc && !sh->fill_run)
        rc = loader_color(L, sec, "fill", &sh->fill);
    if (rc)
        return rc;
    if (!(width > 0 && width <= 50))
        return loader_fail(L, loader_take(L, sec, "width"), "width must be in (0, 50] px");
    if (!(coils >= 1 && coils <= 100))
        return loader_fail(L, loader_take(L, sec, "coils"), "coils must be in [1, 100]");
    sh->width = (float)width, sh->coils = coils;
    if ((e = loader_take(L, sec, "runs"))) {
        if (strcmp(e->value, "all") && strcmp(e->value, "first"))
            return loader_fail(L, e, "expected all or first");
        sh->first_only = !strcmp(e->value, "first");
    }
    sh->families = 0;
    if ((e = loader_take(L, sec, "family"))) {
        int n, rc2 = loader_families(L, e, &sh->families, &n);
        if (rc2)
            return rc2;
        if (n < 1)
            return loader_fail(L, e, "expected one to %d family names", SCENE_MAX_FAMILIES);
    }
    if (L->s->panels[sh->panel].kind != PANEL_WORLD)
        return loader_fail(L, loader_take(L, sec, "panel"), "shapes go in world panels");
    return 0;
}
