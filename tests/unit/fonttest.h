/* fonttest.h - the font the unit tests that lay out text share: opened once in main, with one
 * check ("font opens") that names FreeType's message when it fails. */
#ifndef MECHANIM_FONTTEST_H
#define MECHANIM_FONTTEST_H

#include "check.h"
#include "text/font.h"

/* Open the default font into *f; returns 1, or 0 after a failed check (the caller then returns
 * check_exit()). */
static inline int fonttest_open(Font **f)
{
    char err[256];
    if (!CHECK("font opens", font_open(f, NULL, err, sizeof err) == 0)) {
        printf("      %s\n", err);
        return 0;
    }
    return 1;
}

#endif
