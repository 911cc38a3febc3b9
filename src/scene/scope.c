/* scope.c - lazy evaluation of named expressions for scope.h. */
#include "scene/scope.h"

#include "core/expr.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { UNEVALUATED, EVALUATING, DONE };

typedef struct Def {
    char *name;
    char *src; /* NULL for a fixed value */
    char *where;
    Expr *expr; /* parsed src */
    int state;
    double value;
} Def;

struct Scope {
    Def *defs;
    int n, cap;
    double *values; /* slot i = defs[i].value, the evaluation slots of every expression */
};

Scope *scope_new(void)
{
    return calloc(1, sizeof(Scope));
}

static void def_clear(Def *d)
{
    free(d->name);
    free(d->src);
    free(d->where);
    expr_free(&d->expr);
}

void scope_free(Scope **s)
{
    if (!s || !*s)
        return;
    for (int i = 0; i < (*s)->n; i++)
        def_clear(&(*s)->defs[i]);
    free((*s)->defs);
    free((*s)->values);
    free(*s);
    *s = NULL;
}

static int find(const Scope *s, const char *name)
{
    for (int i = 0; i < s->n; i++)
        if (!strcmp(s->defs[i].name, name))
            return i;
    return -1;
}

int scope_has(const Scope *s, const char *name)
{
    return find(s, name) >= 0;
}

/* Find or append the definition slot for `name`, reset to unevaluated. */
static Def *slot_for(Scope *s, const char *name)
{
    int i = find(s, name);
    if (i < 0) {
        if (s->n == s->cap) {
            int cap = s->cap ? 2 * s->cap : 32;
            Def *d = realloc(s->defs, (size_t)cap * sizeof *d);
            double *v = d ? realloc(s->values, (size_t)cap * sizeof *v) : NULL;
            if (d)
                s->defs = d;
            if (!v)
                return NULL;
            s->values = v;
            s->cap = cap;
        }
        i = s->n++;
        memset(&s->defs[i], 0, sizeof(Def));
        s->defs[i].name = strdup(name);
        if (!s->defs[i].name) {
            s->n--;
            return NULL;
        }
    } else {
        char *keep = s->defs[i].name;
        s->defs[i].name = NULL;
        def_clear(&s->defs[i]);
        memset(&s->defs[i], 0, sizeof(Def));
        s->defs[i].name = keep;
    }
    /* a redefinition invalidates every cached value */
    for (int k = 0; k < s->n; k++)
        if (s->defs[k].src)
            s->defs[k].state = UNEVALUATED;
    return &s->defs[i];
}

int scope_define(Scope *s, const char *name, const char *src, const char *where, char *err,
                 size_t errsz)
{
    Expr *e;
    char msg[256];
    int rc = expr_parse(src, &e, msg, sizeof msg);
    if (rc < 0) {
        snprintf(err, errsz, "%s: bad expression '%s': %s", where, src, msg);
        return rc;
    }
    Def *d = slot_for(s, name);
    if (!d || !(d->src = strdup(src)) || !(d->where = strdup(where))) {
        expr_free(&e);
        snprintf(err, errsz, "out of memory");
        return -ENOMEM;
    }
    d->expr = e;
    return 0;
}

int scope_define_value(Scope *s, const char *name, double value, const char *where)
{
    Def *d = slot_for(s, name);
    if (!d || !(d->where = strdup(where)))
        return -ENOMEM;
    d->value = value;
    d->state = DONE;
    s->values[d - s->defs] = value;
    return 0;
}

Scope *scope_clone(const Scope *s)
{
    Scope *c = scope_new();
    char err[256];
    for (int i = 0; c && i < s->n; i++) {
        const Def *d = &s->defs[i];
        int rc = d->src ? scope_define(c, d->name, d->src, d->where, err, sizeof err)
                        : scope_define_value(c, d->name, d->value, d->where);
        if (rc < 0)
            scope_free(&c);
    }
    return c;
}

static int resolve(void *ctx, const char *name)
{
    return find(ctx, name);
}

typedef struct Walk {
    Scope *s;
    char *err;
    size_t errsz;
    int rc;
    int depth;       /* definitions being evaluated, one inside the other */
    char chain[256]; /* the names being evaluated, for cycle messages */
} Walk;

static int eval_def(Walk *w, int i);
static int eval_body(Walk *w, int i, size_t mark);

static void eval_dep(void *ctx, const char *name)
{
    Walk *w = ctx;
    int i = find(w->s, name);
    if (w->rc == 0 && i >= 0)
        w->rc = eval_def(w, i);
}

/* Evaluate definition i after its dependencies. */
static int eval_def(Walk *w, int i)
{
    Def *d = &w->s->defs[i];
    if (d->state == DONE)
        return 0;
    size_t mark = strlen(w->chain);
    snprintf(w->chain + mark, sizeof w->chain - mark, "%s%s", mark ? " -> " : "", d->name);
    if (d->state == EVALUATING) {
        snprintf(w->err, w->errsz, "%s: circular definition %s", d->where, w->chain);
        return -ELOOP;
    }
    if (w->depth >= EXPR_MAX_DEPTH) { /* each level is a few stack frames: bound them */
        snprintf(w->err, w->errsz, "%s: definitions nested deeper than %d (%s)", d->where,
                 EXPR_MAX_DEPTH, w->chain);
        return -ELOOP;
    }
    d->state = EVALUATING;
    w->depth++;
    int rc = eval_body(w, i, mark);
    w->depth--;
    return rc;
}

/* Bind and evaluate definition i (marked EVALUATING) after its dependencies; chain[mark] is
 * where its name starts in the chain. */
static int eval_body(Walk *w, int i, size_t mark)
{
    Def *d = &w->s->defs[i];
    char msg[192];
    if (expr_bind(d->expr, resolve, w->s, msg, sizeof msg) < 0) {
        snprintf(w->err, w->errsz, "%s: %s", d->where, msg);
        d->state = UNEVALUATED;
        return -ENOENT;
    }
    expr_names(d->expr, eval_dep, w);
    if (w->rc < 0) {
        d->state = UNEVALUATED;
        return w->rc;
    }
    d = &w->s->defs[i];
    d->value = expr_eval(d->expr, w->s->values);
    w->s->values[i] = d->value;
    d->state = DONE;
    w->chain[mark] = 0;
    if (!isfinite(d->value)) {
        snprintf(w->err, w->errsz, "%s: '%s' is not a finite number", d->where, d->src);
        d->state = UNEVALUATED;
        return -EDOM;
    }
    return 0;
}

int scope_get(Scope *s, const char *name, double *value, char *err, size_t errsz)
{
    int i = find(s, name);
    if (i < 0) {
        snprintf(err, errsz, "unknown name '%s'", name);
        return -ENOENT;
    }
    Walk w = {.s = s, .err = err, .errsz = errsz};
    int rc = eval_def(&w, i);
    if (rc == 0)
        *value = s->defs[i].value;
    return rc;
}

int scope_eval(Scope *s, const char *src, const char *where, double *value, char *err, size_t errsz)
{
    const char *tmp = " expr";
    int rc = scope_define(s, tmp, src, where, err, errsz);
    if (rc == 0)
        rc = scope_get(s, tmp, value, err, errsz);
    /* drop the temporary: it is always the last definition or a reused slot */
    int i = find(s, tmp);
    if (i >= 0) {
        def_clear(&s->defs[i]);
        s->defs[i] = s->defs[--s->n];
        s->values[i] = s->values[s->n];
    }
    return rc;
}

int scope_count(const Scope *s)
{
    return s->n;
}

const char *scope_name(const Scope *s, int i)
{
    return s->defs[i].name;
}

const char *scope_where(const Scope *s, const char *name)
{
    int i = find(s, name);
    return i < 0 ? NULL : s->defs[i].where;
}
