/* group_pendulums.c - the table of the pendulums group: pendulums and rotating frames: simple,
 * physical, spherical, Foucault, Coriolis. Each system lives in its own file src/sim/sys_<name>.c;
 * list it here to make it known. */
#include <stddef.h>

#include "sim/system.h"

extern const SystemClass sys_pendulum;
extern const SystemClass sys_foucault;
extern const SystemClass sys_coriolis;
extern const SystemClass sys_physical_pendulum;
extern const SystemClass sys_spherical_pendulum;
extern const SystemClass sys_bead_hoop;

const SystemClass *const system_group_pendulums[] = {
    &sys_pendulum,           &sys_foucault,  &sys_coriolis, &sys_physical_pendulum,
    &sys_spherical_pendulum, &sys_bead_hoop, NULL,
};
