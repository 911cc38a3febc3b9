/* pipeline.h - the whole path from a loaded scene to pixels and files: simulate the runs,
 * prepare the figure, build each frame's draw list, render it, hand it to a sink (through a
 * worker thread for video, so rendering and encoding overlap). One Pipeline holds the font and
 * the GL renderer so several scenes can be rendered with one context. */
#ifndef MECHANIM_PIPELINE_H
#define MECHANIM_PIPELINE_H

#include <stddef.h>

#include "core/image.h"
#include "scene/scene.h"
#include "text/font.h"
#include "visual/drawlist.h"

typedef struct Pipeline Pipeline; /* opaque */

/* Open the font and a renderer on `backend` ("auto", "osmesa", "egl"; NULL = auto). */
int pipeline_open(Pipeline **out, const char *backend, char *err, size_t errsz);
void pipeline_close(Pipeline **p);

/* What decides the pixels, for golden baselines: the renderer (GL strings), the font (FreeType
 * and every font file's digest), the build and CPU (core/buildinfo.h) and the environment
 * variables that change Mesa's rasterisers. Borrowed, valid until pipeline_close. */
const char *pipeline_fingerprint(const Pipeline *p);

/* The fingerprint in a few words, for people: "llvmpipe, Mesa 22.3.6". Borrowed. */
const char *pipeline_fingerprint_summary(const Pipeline *p);

/* The font the pipeline lays text out with (for pipeline_drawlist). Borrowed. */
Font *pipeline_font(Pipeline *p);

/* Render a draw list (made by pipeline_drawlist) into `out` (allocated here; free with
 * image_free). Returns 0 or a negative code with a message. */
int pipeline_render_drawlist(Pipeline *p, const DrawList *dl, Image *out, char *err, size_t errsz);

/* Render the still of scene s at time t (NAN = the end of the runs) at width x height px into
 * `out` (allocated here; caller frees with image_free). */
int pipeline_still(Pipeline *p, const Scene *s, int width, int height, double t, Image *out,
                   char *err, size_t errsz);

/* The draw list of the still of scene s at time t (NAN = the end of the runs) at width x height
 * px, laid out with `font` (borrowed), into *out (initialised here; free with drawlist_free).
 * No GL: for the layout lint and tests. Returns 0 or a negative code with a message. */
int pipeline_drawlist(const Scene *s, Font *font, int width, int height, double t, DrawList *out,
                      char *err, size_t errsz);

/* Called with each thing the layout had to leave out at the size asked (a label with no room
 * once its text was raised to the minimum size); the library prints nothing. */
typedef void (*PipelineWarnFn)(void *user, const char *message);

/* pipeline_drawlist, with the layout's warnings passed to warn (NULL: dropped). */
int pipeline_drawlist_warn(const Scene *s, Font *font, int width, int height, double t,
                           DrawList *out, PipelineWarnFn warn, void *warn_user, char *err,
                           size_t errsz);

/* The draw lists of the still (dls[0], at the end of the runs) and of n_frames frames of the
 * animation (dls[1..n_frames], their times evenly spaced from the start to the end of the
 * runs, into times[1..n_frames]; times[0] is the still's) from one figure, laid out as a
 * render lays them out: for the lint of animations. dls[] are initialised here (free each with
 * drawlist_free). Returns 0 or a negative code with a message. */
int pipeline_drawlists_warn(const Scene *s, Font *font, int width, int height, int n_frames,
                            DrawList *dls, double *times, PipelineWarnFn warn, void *warn_user,
                            char *err, size_t errsz);

/* What to render and where. Zero means default for every field. */
typedef struct RenderJob {
    const char *output; /* file, directory/ or pattern, "-" for standard output;
                           NULL = out/<scene>.<scene's kind> */
    const char *format; /* sink name (sink_by_name); NULL = told by the output's name, and for
                           "-" the scene's kind */
    int width, height;  /* px; 0 = the scene's size */
    double scale;       /* multiplies the size (and so every length); 0 = 1 */
    int has_at;         /* still at time `at` instead of the end */
    double at;
    int frame_first; /* animation frames [frame_first, frame_last); 0, 0 = all */
    int frame_last;
    int crf;            /* video quality, 0 = the sink's default */
    const char *preset; /* x264 preset, NULL = the sink's default */
    /* Optional (NULL = none): called with done = 0 before the first frame, then after each
     * frame with the frames done so far, out of `total` to render (the library prints
     * nothing; the CLI draws its progress bar from this). Runs on the rendering thread. */
    void (*progress)(void *user, int done, int total);
    void *progress_user;    /* passed to progress; borrowed */
    PipelineWarnFn warn;    /* optional: what the layout left out at this size */
    void *warn_user;        /* passed to warn; borrowed */
    const char *extra_meta; /* appended to the parameter text of the metadata (--set values) */
} RenderJob;

/* Timings of a render in seconds (from the monotonic clock; they never affect the output). */
typedef struct RenderStats {
    int frames;
    double simulate, prepare, draw, render, encode_wait, finish, total;
    int width, height;
    char path[1024]; /* where the output went */
} RenderStats;

/* Render scene s as the job says. Returns 0, or a negative code with a one-line message;
 * nothing is left at the output path on failure. stats may be NULL. */
int pipeline_render(Pipeline *p, const Scene *s, const RenderJob *job, RenderStats *stats,
                    char *err, size_t errsz);

/* The default output path of s ("out/<name>.mp4", "out/<name>/" for frames). */
void pipeline_default_output(const Scene *s, char *buf, size_t n);

#endif
