/* lint.h - the layout lint: what is wrong with a figure, read from its draw list alone (no
 * pixels): texts that overlap texts, texts and legends over data ink, elements outside the
 * canvas or cut by a panel's frame, text below the minimum size, legend entries whose colours
 * cannot be told apart (also under deuteranopia and protanopia) or whose curve is not in the
 * plot, closed-form overlays hidden by later ink, and numbers printed to more significant
 * figures than a slide can use. It works from the measured text boxes and
 * the item roles the draw list carries. */
#ifndef MECHANIM_LINT_H
#define MECHANIM_LINT_H

#include <stddef.h>

#include "visual/drawlist.h"

/* Settings; zero means default for every field. */
typedef struct LintOptions {
    float min_text_px;      /* smallest glyph size allowed, px; 0 = 9. Applied only when
                               check_min_size is set (the rule holds from 960x540 up) */
    int check_min_size;     /* 1: report glyphs below min_text_px */
    double min_delta_e;     /* smallest CIEDE2000 difference between the colours of two legend
                               entries in normal vision; 0 = LINT_MIN_DELTA_E */
    double min_delta_e_cvd; /* ... as a deuteranope or a protanope sees them (simulated);
                               0 = LINT_MIN_DELTA_E_CVD */
    int frame;              /* 1: dl is a frame of an animation, not the still: a legend entry
                               whose curve has not begun yet is no fault */
} LintOptions;

/* The default colour thresholds, set on the Okabe-Ito palette (CIEDE2000 in normal vision /
 * deuteranopia / protanopia). In normal vision orange-vermillion 22.2 and sky-blue 22.3, the
 * pairs the figure review could not tell apart, fall below 25, and so do orange-yellow 21.7 and
 * the palette's grey against blue 22.8 or sky 24.9. Okabe and Ito chose the palette so that
 * dichromats tell its colours apart; the weakest such pair under simulation, blue-purple
 * (41.1 / 25.2 / 12.2), sets the dichromat threshold just below it, at 12: grey against green
 * (8.1) or purple (10.5) falls below it. Colours are compared as they show, blended by their
 * alpha over the background. */
#define LINT_MIN_DELTA_E 25.0
#define LINT_MIN_DELTA_E_CVD 12.0

/* The most significant figures a label, legend, title or decoration may print in a number;
 * the default field format prints 4 (core/exprfmt.h), tick labels are left out. */
#define LINT_MAX_FIGURES 4

/* One finding. */
typedef struct LintFinding {
    int panel;      /* the panel (clip index) it is in, or -1 for the figure */
    DrawRole role;  /* the role of the element at fault */
    float x, y;     /* where, device px */
    char what[240]; /* e.g. "label 'g/2' overlaps the data (7 segments)" */
    int frame;      /* lint_frames: the draw list it was found in (0: the still) */
} LintFinding;

/* Check dl. Appends findings to *out (malloc'd, *n of them; caller frees *out with free()).
 * Returns the number of findings, or -ENOMEM. */
int lint_drawlist(const DrawList *dl, const LintOptions *opt, LintFinding **out, int *n);

/* The CIEDE2000 colour difference of two sRGB colours (alpha ignored). */
double lint_delta_e(Color a, Color b);

/* Check the still dls[0] and the frames of its animation dls[1..n_frames) (checked with
 * opt->frame set). Each fault is reported once: where the still has it, from the still, else
 * from the first frame that has it; the same fault is the same text but for its numbers (a
 * label over 3 segments of a trail in one frame, 5 in the next; the clock's time). Appends to
 * *out as lint_drawlist does, each finding with its frame. Returns the number appended, or
 * -ENOMEM. */
int lint_frames(const DrawList *dls, int n, const LintOptions *opt, LintFinding **out, int *n_out);

/* c as a dichromat sees it (Machado, Oliveira and Fernandes 2009, severity 1): kind 'd'
 * deuteranopia, 'p' protanopia. */
Color lint_simulate_cvd(Color c, char kind);

#endif
