/* errcode.c - descriptions of the library's error codes (see errcode.h). */
#include "core/errcode.h"

#include <string.h>

/* The ERRCODE_* descriptions, indexed by -(code + ERRCODE_BASE) - 1. */
static const char *const PROJECT_ERRORS[] = {
    "unknown or unsuitable integration method",
    "parameter out of range",
    "state became NaN or infinite",
    "too many steps",
    "step size underflow",
    "a conserved quantity drifted",
};

const char *errcode_strerror(int code)
{
    int n = (int)(sizeof PROJECT_ERRORS / sizeof PROJECT_ERRORS[0]);
    if (code == 0)
        return "success";
    if (code < 0 && code > -ERRCODE_BASE)
        return strerror(-code);
    int i = -(code + ERRCODE_BASE) - 1;
    return code < 0 && i >= 0 && i < n ? PROJECT_ERRORS[i] : "unknown error";
}
