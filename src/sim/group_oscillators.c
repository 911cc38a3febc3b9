/* group_oscillators.c - the table of the oscillators group: oscillators and resisting media: SHM,
 * damped, forced, driven, drag. Each system lives in its own file src/sim/sys_<name>.c; list it
 * here to make it known. */
#include <stddef.h>

#include "sim/system.h"

extern const SystemClass sys_oscillator;
extern const SystemClass sys_spring_input;
extern const SystemClass sys_rod_torque;
extern const SystemClass sys_drag;

const SystemClass *const system_group_oscillators[] = {
    &sys_oscillator, &sys_spring_input, &sys_rod_torque, &sys_drag, NULL,
};
