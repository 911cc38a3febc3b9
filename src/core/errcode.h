/* errcode.h - the one set of error codes of the library. A function that can fail returns 0 or
 * a negative code: a negated errno value (-EINVAL, -ENOMEM, -ENOENT, -EIO, ...) where errno has
 * a name for the failure, else one of the ERRCODE_* codes below, which lie past errno's range
 * so that no code means two things (as FFmpeg's AVERROR_* tags sit beside AVERROR(errno)).
 * errcode_strerror names any of them; the one-line message in the caller's buffer says more. */
#ifndef MECHANIM_ERRCODE_H
#define MECHANIM_ERRCODE_H

#include <errno.h> /* the errno values the negated codes come from */

/* Every ERRCODE_* code is below -ERRCODE_BASE; errno values stay under 4096 (the kernel's
 * MAX_ERRNO), so the two ranges never meet. */
#define ERRCODE_BASE 0x10000

/* Codes for failures errno has no name for (all from the run driver, sim/sim.h). */
enum {
    ERRCODE_METHOD = -(ERRCODE_BASE + 1),    /* unknown integration method, or a symplectic
                                                method on a system without an accel slot */
    ERRCODE_PARAM = -(ERRCODE_BASE + 2),     /* a parameter out of range or violating the
                                                system's constraints */
    ERRCODE_NONFINITE = -(ERRCODE_BASE + 3), /* the state or its derivative became NaN or
                                                infinite */
    ERRCODE_MAXSTEPS = -(ERRCODE_BASE + 4),  /* more than max_steps step attempts */
    ERRCODE_STEP = -(ERRCODE_BASE + 5),      /* adaptive step size underflow */
    ERRCODE_DRIFT = -(ERRCODE_BASE + 6),     /* a conserved quantity drifted past max_drift */
};

/* A static English description of `code`: "success" for 0, the C library's strerror text for a
 * code in errno's range (-ERRCODE_BASE, 0), the description of an ERRCODE_* code, "unknown
 * error" for anything else. Never NULL. */
const char *errcode_strerror(int code);

#endif
