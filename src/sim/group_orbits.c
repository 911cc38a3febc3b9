/* group_orbits.c - the table of the orbits group: central forces, Kepler orbits, scattering, two-body motion (catalog chapter 9, S-61).
 * Each system lives in its own file src/sim/sys_<name>.c; list it here to make it known. */
#include <stddef.h>

#include "sim/system.h"

extern const SystemClass sys_kepler;

const SystemClass *const system_group_orbits[] = {
    &sys_kepler,
    NULL,
};
