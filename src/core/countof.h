/* countof.h - the element count of an array, taken from the array itself so that a count
 * written beside an array cannot drift from it. */
#ifndef MECHANIM_COUNTOF_H
#define MECHANIM_COUNTOF_H

/* The number of elements of the array `a` (an array object, not a pointer: GCC and Clang warn
 * under -Wall, -Wsizeof-pointer-div, when `a` is a pointer), as an int. A constant expression,
 * so it serves in static initialisers. */
#define COUNT_OF(a) ((int)(sizeof(a) / sizeof((a)[0])))

#endif
