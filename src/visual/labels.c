/* labels.c - [label.*] texts whose {expr:fmt} fields use the run's variables ("t = {t:.2f} s",
 * "E = {E:.4f} J"): compiled once, filled in for each frame from the first run's state. */
#include "visual/figure_int.h"

#include "core/exprfmt.h" /* exprfmt_number_spec, exprfmt_number */

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_FIELDS 8

/* A label as literal pieces and fields: lit[0] field[0] lit[1] field[1] ... lit[n]. */
struct LabelRun {
    int n;
    char lit[MAX_FIELDS + 1][256];
    Expr *field[MAX_FIELDS];
    char fmt[MAX_FIELDS][16];
    VarEnv env;
};

/* Split the template into pieces; compile each field. */
static int compile_label(Figure *f, const SceneLabel *lb, struct LabelRun *r, char *err,
                         size_t errsz)
{
    char what[600];
    snprintf(what, sizeof what, "%s: [label.%s]", f->s->path, lb->name);
    int rc = varenv_init(&r->env, f->s->sys, f->s->members[0].scope, NULL);
    size_t k = 0;
    for (const char *p = lb->text; !rc && *p; p++) {
        int field = scene_is_field(lb->text, p);
        const char *close = field ? strchr(p, '}') : NULL;
        if (!close || r->n == MAX_FIELDS) {
            if (k + 1 < sizeof r->lit[0])
                r->lit[r->n][k++] = *p;
            continue;
        }
        char src[300];
        snprintf(src, sizeof src, "%.*s", (int)(close - p - 1), p + 1);
        char *colon = strrchr(src, ':'), why[96];
        if (exprfmt_number_spec(colon ? colon + 1 : EXPRFMT_DEFAULT_FORMAT, r->fmt[r->n], sizeof r->fmt[0], why,
                                sizeof why) < 0) {
            snprintf(err, errsz, "%s: bad format in {%s} (%s)", what, src, why);
            rc = -EINVAL;
            break;
        }
        if (colon)
            *colon = 0;
        rc = varenv_compile(&r->env, src, what, &r->field[r->n], err, errsz);
        r->lit[r->n][k] = 0;
        r->n++, k = 0;
        p = close;
    }
    r->lit[r->n][k] = 0;
    if (!rc)
        varenv_set_state(&r->env, f->s->members[0].params, f->s->t0, f->s->members[0].y0, 1);
    return rc;
}

int labels_prepare(Figure *f, char *err, size_t errsz)
{
    f->label_runs = calloc((size_t)f->s->n_labels + 1, sizeof *f->label_runs);
    if (!f->label_runs)
        return -ENOMEM;
    for (int i = 0; i < f->s->n_labels; i++)
        if (f->s->labels[i].dynamic) {
            int rc = compile_label(f, &f->s->labels[i], &f->label_runs[i], err, errsz);
            if (rc < 0)
                return rc;
        }
    return 0;
}

void labels_text(const Figure *f, int i, double t, char *buf, size_t n)
{
    const SceneLabel *lb = &f->s->labels[i];
    struct LabelRun *r = &f->label_runs[i];
    if (!lb->dynamic) {
        snprintf(buf, n, "%s", lb->text);
        return;
    }
    figure_env_at(f, 0, t, &r->env);
    size_t len = 0;
    buf[0] = 0;
    for (int k = 0; k <= r->n && len < n; k++) {
        len += (size_t)snprintf(buf + len, n - len, "%s", r->lit[k]);
        if (k < r->n && len < n) {
            char num[64];
            exprfmt_number(expr_eval(r->field[k], r->env.slots), r->fmt[k], num, sizeof num);
            len += (size_t)snprintf(buf + len, n - len, "%s", num);
        }
    }
}

void labels_free(Figure *f)
{
    for (int i = 0; f->label_runs && i < f->s->n_labels; i++) {
        struct LabelRun *r = &f->label_runs[i];
        for (int k = 0; k < r->n; k++)
            expr_free(&r->field[k]);
        varenv_free(&r->env);
    }
    free(f->label_runs);
    f->label_runs = NULL;
}
