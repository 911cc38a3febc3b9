/* figure.h - the visual stage: a scene plus its simulated runs become, for any time t, a
 * plain-data draw list (visual/drawlist.h). Everything that does not change over an animation
 * (series in data coordinates, axis limits, ticks, the layout) is prepared once, so frames differ
 * only in how much of each curve they show: limits never jitter. */
#ifndef MECHANIM_FIGURE_H
#define MECHANIM_FIGURE_H

#include <stddef.h>

#include "scene/scene.h"
#include "sim/sim.h"
#include "text/font.h"
#include "visual/drawlist.h"

typedef struct Figure Figure; /* opaque */

/* Prepare the figure of scene `s` whose member m ran into runs[m] and whose sweep i measured
 * sweeps[i] (n_curves x count values; sweeps may be NULL when the scene has none), drawn at
 * width x height px (the scene's layout is scaled by min(width / s->width, height /
 * s->height)). All arguments are borrowed and must outlive the figure. Returns 0 or a negative
 * code with a message in err. */
int figure_prepare(Figure **out, const Scene *s, const SimResult *runs,
                   const double *const *sweeps, Font *font, int width, int height, char *err,
                   size_t errsz);

/* Build the draw list of the picture at simulated time t (clamped to the runs). `still` = 1 for
 * a single figure (no moving-point markers in plots), 0 for an animation frame. The list is
 * cleared first. Returns 0 or a negative code (out of memory). */
int figure_frame(const Figure *f, double t, int still, DrawList *dl);

/* What the layout had to give up at this size, one line each ("label 'v_esc = ...' left out:
 * no room for it at 640x360"): how many, and message i. Borrowed, valid until figure_free. */
int figure_warning_count(const Figure *f);
const char *figure_warning(const Figure *f, int i);

/* Free the figure and set *f to NULL. */
void figure_free(Figure **f);

#endif
