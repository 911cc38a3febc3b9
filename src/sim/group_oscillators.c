/* group_oscillators.c - the table of the oscillators group: oscillators and resisting media: SHM, damped, forced, driven, drag.
 * Each system lives in its own file src/sim/sys_<name>.c; list it here to make it known. */
#include <stddef.h>

#include "sim/system.h"


const SystemClass *const system_group_oscillators[] = {
    NULL,
};
