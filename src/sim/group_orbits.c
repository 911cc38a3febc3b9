/* group_orbits.c - the table of the orbits group: central forces, Kepler orbits, scattering,
 * two-body motion (catalog chapter 9, S-61). Each system lives in its own file
 * src/sim/sys_<name>.c; list it here to make it known. */
#include <stddef.h>

#include "sim/system.h"

extern const SystemClass sys_kepler;
extern const SystemClass sys_central_power;
extern const SystemClass sys_central_h_k;
extern const SystemClass sys_rutherford;
extern const SystemClass sys_two_body;
extern const SystemClass sys_log_spiral;
extern const SystemClass sys_circle_through_centre;

const SystemClass *const system_group_orbits[] = {
    &sys_kepler,   &sys_central_power, &sys_central_h_k,           &sys_rutherford,
    &sys_two_body, &sys_log_spiral,    &sys_circle_through_centre, NULL,
};
