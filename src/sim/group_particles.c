/* group_particles.c - the table of the particles group: systems of particles: collisions, variable mass, Atwood machines, gravity with height.
 * Each system lives in its own file src/sim/sys_<name>.c; list it here to make it known. */
#include <stddef.h>

#include "sim/system.h"


const SystemClass *const system_group_particles[] = {
    NULL,
};
