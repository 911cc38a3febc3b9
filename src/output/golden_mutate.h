/* golden_mutate.h - standard deliberate changes to a figure's draw list, for `check
 * --self-test`: each is the kind of regression a golden test exists to catch, made the same way
 * on any scene, so users can see that their own baselines are sensitive. Part of the golden
 * module (golden.h). */
#ifndef MECHANIM_GOLDEN_MUTATE_H
#define MECHANIM_GOLDEN_MUTATE_H

#include <stddef.h>

#include "visual/drawlist.h"

typedef enum GoldenMutation {
    GOLDEN_MUT_REMOVE,    /* the data curve with the most ink (length x width x opacity) is
                             removed */
    GOLDEN_MUT_SWAP,      /* the colours of the two most inked data curves of different
                             colours are swapped */
    GOLDEN_MUT_FLIP,      /* the data curves and marks are mirrored left-right in their panel */
    GOLDEN_MUT_MOVE,      /* a label (else a title, else any text) moves right by 2 % of the
                             canvas width */
    GOLDEN_MUT_WIDTH,     /* every data line is a third wider (1.5 -> 2) */
    GOLDEN_MUT_COUNT
} GoldenMutation;

/* A few words naming a mutation ("a curve removed"). Static. */
const char *golden_mutation_name(GoldenMutation m);

/* Apply mutation m to dl in place. Returns 1 when applied, 0 when the figure has nothing it
 * applies to (no data curve, no two colours, no text), with a reason in why. */
int golden_mutate(DrawList *dl, GoldenMutation m, char *why, size_t whysz);

#endif
