/* group_inclines.c - the table of the inclines group: inclined planes: projectiles, blocks,
 * rolling, wedges, leaking boxes. Each system lives in its own file src/sim/sys_<name>.c; list it
 * here to make it known. */
#include <stddef.h>

#include "sim/system.h"

extern const SystemClass sys_incline_projectile;
extern const SystemClass sys_incline_block;
extern const SystemClass sys_rolling_incline;
extern const SystemClass sys_wedge;
extern const SystemClass sys_leaking_box;

const SystemClass *const system_group_inclines[] = {
    &sys_incline_projectile, &sys_incline_block,
    &sys_rolling_incline,    &sys_wedge,
    &sys_leaking_box,        NULL,
};
