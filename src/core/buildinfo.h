/* buildinfo.h - what in this build and this CPU can change computed numbers, for golden
 * fingerprints: the compiler and whether it optimised, the instruction-set extensions it was
 * allowed (-march), and those the CPU has, which choose glibc's libm variants at run time. */
#ifndef MECHANIM_BUILDINFO_H
#define MECHANIM_BUILDINFO_H

/* "gcc 12.2.0 -O; isa sse2; cpu fma avx2" and the like. Static, never NULL. */
const char *buildinfo_string(void);

#endif
