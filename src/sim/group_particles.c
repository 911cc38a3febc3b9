/* group_particles.c - the table of the particles group: systems of particles: collisions, variable
 * mass, Atwood machines, gravity with height. Each system lives in its own file
 * src/sim/sys_<name>.c; list it here to make it known. */
#include <stddef.h>

#include "sim/system.h"

extern const SystemClass sys_rocket;
extern const SystemClass sys_accretion;
extern const SystemClass sys_collision_1d;
extern const SystemClass sys_collision_2d;
extern const SystemClass sys_atwood_double;
extern const SystemClass sys_gravity_height;

const SystemClass *const system_group_particles[] = {
    &sys_rocket,         &sys_accretion, &sys_collision_1d, &sys_collision_2d, &sys_atwood_double,
    &sys_gravity_height, NULL,
};
