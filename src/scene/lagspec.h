/* lagspec.h - the [lagrangian] section of a scene file as a LagrangeSpec (sim/lagrange.h):
 *     [lagrangian]
 *     coords = X, s                 # generalized coordinates; velocities are X', s'
 *     T = m/2*(X'^2 + s'^2) ...     # kinetic and potential energy, or L = ... directly
 *     V = -m*g*s*sin(theta)
 *     Q_s = -c*s'                   # generalized force of a coordinate (optional)
 *     constraints = rho^2 - a*z     # holonomic constraints f(q, t) = 0 (optional)
 * The parameters are the names of the [params] section. */
#ifndef MECHANIM_LAGSPEC_H
#define MECHANIM_LAGSPEC_H

#include <stddef.h>

#include "scene/ini.h"
#include "sim/lagrange.h"

/* Storage the spec's strings point into. */
typedef struct LagSpecText {
    char coords[LAGRANGE_MAX_COORDS][32];
    char constraints[LAGRANGE_MAX_CONSTRAINTS][256];
    const char **params; /* the spec's parameter list (names borrowed from the file); owned:
                            free with lagspec_text_free */
} LagSpecText;

/* Fill *spec from the file's [lagrangian] and [params] sections (strings borrowed from f and
 * *text, which must outlive spec; free *text with lagspec_text_free). Any number of [params].
 * Marks the entries it reads as used. Returns 0, -ENOENT when there is no [lagrangian]
 * section, or -EINVAL with "file:line: [lagrangian] key: ..." (L together with T or V is an
 * error: one of them would be ignored). */
int lagspec_from_ini(IniFile *f, LagrangeSpec *spec, LagSpecText *text, char *err, size_t errsz);

/* Free what lagspec_from_ini allocated in *text (safe after any return of it, and twice). */
void lagspec_text_free(LagSpecText *text);

#endif
