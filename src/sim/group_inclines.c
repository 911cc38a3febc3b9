/* group_inclines.c - the table of the inclines group: inclined planes: projectiles, blocks, rolling, wedges, leaking boxes.
 * Each system lives in its own file src/sim/sys_<name>.c; list it here to make it known. */
#include <stddef.h>

#include "sim/system.h"

extern const SystemClass sys_incline_projectile;

const SystemClass *const system_group_inclines[] = {
    &sys_incline_projectile,
    NULL,
};
