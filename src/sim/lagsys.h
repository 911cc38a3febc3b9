/* lagsys.h - a SystemClass built at run time from a Lagrangian (sim/lagrange.h), so a scene's
 * [lagrangian] section runs through the same driver, integrators, plots and CSV as the
 * hand-written systems. State: the coordinates, then their velocities (named x'); parameters:
 * the spec's; derived: the energy function h, the momenta p_<coord>, the accelerations
 * <coord>'' and the constraint forces lambda_<k>. */
#ifndef MECHANIM_LAGSYS_H
#define MECHANIM_LAGSYS_H

#include <stddef.h>

#include "sim/lagrange.h"
#include "sim/system.h"

/* Derive the equations of `spec` and wrap them as a system called `name`. Returns 0 or a
 * negative code with the derivation's message in err. Free with lagsys_destroy. */
int lagsys_create(const SystemClass **out, const LagrangeSpec *spec, const char *name, char *err,
                  size_t errsz);
void lagsys_destroy(const SystemClass **sys);

/* The model behind a system made by lagsys_create, or NULL for any other system. */
const LagrangeModel *lagsys_model(const SystemClass *sys);

#endif
