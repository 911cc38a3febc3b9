/* exprfmt.h - expression trees back to text: plain ("m*x'' + k*x") with the fewest
 * parentheses, or LaTeX ("m \ddot{x} + k x") with dots over time derivatives, Greek names as
 * letters, trailing digits as subscripts and negative powers as fractions. */
#ifndef MECHANIM_EXPRFMT_H
#define MECHANIM_EXPRFMT_H

#include <stddef.h>

#include "core/expr.h"

/* Write e into buf (NUL-terminated, truncated to n bytes). Returns the length it needed. */
size_t exprfmt_text(const Expr *e, char *buf, size_t n);
size_t exprfmt_latex(const Expr *e, char *buf, size_t n);

#endif
