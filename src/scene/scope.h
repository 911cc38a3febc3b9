/* scope.h - named scene values defined by expressions that may refer to each other, evaluated
 * lazily in dependency order with cycle detection ("a = 2*b", "b = sqrt(GM)"). */
#ifndef MECHANIM_SCOPE_H
#define MECHANIM_SCOPE_H

#include <stddef.h>

typedef struct Scope Scope; /* opaque */

/* A new empty scope; NULL when out of memory. Free with scope_free. */
Scope *scope_new(void);
/* A deep copy (same definitions, cached values dropped). */
Scope *scope_clone(const Scope *s);
void scope_free(Scope **s);

/* Define or redefine `name` as the expression `src`; `where` ("scenes/k.scene:12: [params] a")
 * prefixes error messages. Returns 0, or a negative code with a parse error in err. */
int scope_define(Scope *s, const char *name, const char *src, const char *where, char *err,
                 size_t errsz);
/* Define `name` as a fixed number. */
int scope_define_value(Scope *s, const char *name, double value, const char *where);
/* 1 when `name` is defined. */
int scope_has(const Scope *s, const char *name);

/* Evaluate `name` (and what it depends on). Errors name the definition's `where`, e.g.
 * "scenes/k.scene:12: [params] a: unknown name 'q'" or "...: circular definition a -> b -> a". */
int scope_get(Scope *s, const char *name, double *value, char *err, size_t errsz);

/* Evaluate an expression text against the scope; `where` prefixes errors. */
int scope_eval(Scope *s, const char *src, const char *where, double *value, char *err,
               size_t errsz);

/* The `where` text of `name`'s definition, or NULL. Borrowed. */
const char *scope_where(const Scope *s, const char *name);

/* Number of definitions and the i-th name (for listing). */
int scope_count(const Scope *s);
const char *scope_name(const Scope *s, int i);

#endif
