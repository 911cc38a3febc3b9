/* phase_section.c - a stroboscopic Poincare section over a plot ([panel] poincare = PERIOD,
 * FROM): each run's point at the times FROM + k PERIOD, marked with a dot in ink. For a
 * system driven at that period the dots stand still once the motion has settled into the
 * steady state, and step towards it during the transient. The run grid holds those times
 * exactly (pipeline/runs.c takes them from scene_strobe_time), so the dots are states from the
 * integrator's dense output, not interpolated. */
#include "visual/figure_int.h"

#include <math.h>
#include <stdio.h>

float phase_section_radius(const Figure *f)
{
    /* about 8 px across at 960x540 (fs 12 there), like an equilibrium's glyph */
    return fmaxf(3.0f, 0.34f * f->fs);
}

/* Whether sample time t is one of panel sp's section times. */
static int on_section(const ScenePanel *sp, double t)
{
    double k = floor((t - sp->poincare[1]) / sp->poincare[0] + 0.5);
    return k >= 0 && scene_strobe_time(sp, (int)k) == t;
}

void phase_section_draw(const Figure *f, const PanelState *p, double t, int clip, DrawList *dl)
{
    const ScenePanel *sp = p->spec;
    if (!(sp->poincare[0] > 0))
        return;
    float r = phase_section_radius(f), w = fmaxf(1.0f, 0.8f * f->u);
    for (int m = 0; m < f->s->n_members; m++) {
        const Series *se = &p->series[m];
        /* in ink, not the run's colour: the dots must stand out from the curve they sit on
         * (the review could not tell the converged dots from the trajectory) */
        Color c = f->theme->ink;
        for (int i = 0; i < se->n && !(se->t[i] > t); i++)
            if (on_section(sp, se->t[i]) && isfinite(se->x[i]) && isfinite(se->y[i])) {
                Vec2 at = panel_map(p, se->x[i], se->y[i]);
                drawlist_disc(dl, at, r, c, f->theme->halo, w, figure_mark_clip(p, at, clip));
            }
    }
}

void phase_section_prepare(PanelState *p)
{
    p->section_label[0] = 0;
    if (p->spec->poincare[0] > 0)
        snprintf(p->section_label, sizeof p->section_label, "Poincaré section, every %.3g s",
                 p->spec->poincare[0]);
}
