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

/* The number format of a text field {expr:fmt}: [width][.precision]conversion, conversion one
 * of f e g G. The width is at most 64 characters (a label line) and the precision at most 17
 * digits (all a double holds), so no field can ask printf for a huge buffer (.999999999f
 * would want about 1 GB). */
#define EXPRFMT_MAX_WIDTH 64
#define EXPRFMT_MAX_PRECISION 17

/* Check fmt (the text after the colon, e.g. ".3g") and write the printf conversion ("%.3g")
 * into spec (specsz >= 16). Returns 0, or -EINVAL with the reason in why ("precision at most
 * 17"), for the caller to put after the field's name. */
int exprfmt_number_spec(const char *fmt, char *spec, size_t specsz, char *why, size_t whysz);

/* The default format of a field: 3 significant figures, no trailing zeros (as the review asked
 * for slides: "0.785 s", not "0.7854 s"; a scene that needs more says so, {x:.4g}). */
#define EXPRFMT_DEFAULT_FORMAT ".3g"

/* Write v in the printf conversion `spec` (from exprfmt_number_spec) as label markup: an
 * exponent never shows as e-05 but as a power of ten, "7.3\times10^{-5}" (and "10^{6}" for a
 * mantissa of 1), and a g conversion writes a value that rounds to a whole number below 10^6
 * whole ("1230" for 1234.5 at .3g, where printf writes 1.23e+03). Returns the length it needed
 * (buf truncated to n bytes, NUL-terminated). */
size_t exprfmt_number(double v, const char *spec, char *buf, size_t n);

#endif
