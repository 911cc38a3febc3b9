/* pipeline.c - scene -> runs -> figure -> draw list -> renderer -> sink. */
#include "pipeline/pipeline.h"

#include "core/buildinfo.h"
#include "core/version.h"
#include "output/async.h"
#include "output/sink.h"
#include "pipeline/runs.h"
#include "render/renderer.h"
#include "text/font.h"
#include "visual/figure.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

struct Pipeline {
    Font *font;
    Renderer *renderer;
    DrawList dl;       /* reused frame to frame */
    char *fingerprint; /* made when first asked for (pipeline_fingerprint) */
    char summary[200];
};

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int pipeline_open(Pipeline **out, const char *backend, char *err, size_t errsz)
{
    Pipeline *p = calloc(1, sizeof *p);
    *out = NULL;
    if (!p) {
        snprintf(err, errsz, "out of memory");
        return -ENOMEM;
    }
    int rc = font_open(&p->font, NULL, err, errsz);
    if (rc == 0) {
        RendererConfig cfg = {.backend = backend, .font = p->font};
        rc = renderer_create(&p->renderer, &cfg, err, errsz);
    }
    if (rc < 0) {
        pipeline_close(&p);
        return rc;
    }
    drawlist_init(&p->dl, 1, 1, (Color){1, 1, 1, 1});
    *out = p;
    return 0;
}

void pipeline_close(Pipeline **pp)
{
    if (!pp || !*pp)
        return;
    Pipeline *p = *pp;
    renderer_destroy(&p->renderer);
    font_close(&p->font);
    drawlist_free(&p->dl);
    free(p->fingerprint);
    free(p);
    *pp = NULL;
}

/* Environment variables that change what Mesa's software rasterisers compute. LP_NUM_THREADS
 * is not one: llvmpipe bins by tiles, and its pictures are the same with one thread. */
static const char *const PIXEL_ENV[] = {"GALLIUM_NOSSE", "LP_NATIVE_VECTOR_WIDTH"};

const char *pipeline_fingerprint(const Pipeline *cp)
{
    Pipeline *p = (Pipeline *)cp; /* the string is a cache */
    if (p->fingerprint)
        return p->fingerprint;
    char env[256] = "";
    for (size_t i = 0; i < sizeof PIXEL_ENV / sizeof PIXEL_ENV[0]; i++) {
        const char *v = getenv(PIXEL_ENV[i]);
        size_t n = strlen(env);
        if (v && *v)
            snprintf(env + n, sizeof env - n, "; %s=%.40s", PIXEL_ENV[i], v);
    }
    const char *gl = renderer_fingerprint(p->renderer), *build = buildinfo_string();
    size_t n = strlen(gl) + strlen(build) + strlen(env) + 4;
    p->fingerprint = malloc(n);
    if (!p->fingerprint)
        return gl;
    snprintf(p->fingerprint, n, "%s; %s%s", gl, build, env);
    return p->fingerprint;
}

const char *pipeline_fingerprint_summary(const Pipeline *cp)
{
    Pipeline *p = (Pipeline *)cp; /* the string is a cache */
    if (!p->summary[0])
        snprintf(p->summary, sizeof p->summary, "%s", renderer_summary(p->renderer));
    return p->summary;
}

Font *pipeline_font(Pipeline *p)
{
    return p->font;
}

int pipeline_render_drawlist(Pipeline *p, const DrawList *dl, Image *out, char *err, size_t errsz)
{
    memset(out, 0, sizeof *out);
    if (image_alloc(out, dl->width, dl->height) < 0) {
        snprintf(err, errsz, "out of memory");
        return -ENOMEM;
    }
    int rc = renderer_draw(p->renderer, dl, out);
    if (rc < 0) {
        snprintf(err, errsz, "rendering failed: %s", renderer_last_error(p->renderer));
        image_free(out);
    }
    return rc;
}

/* Build and render the frame at time t into img (already allocated). */
static int draw_frame(Pipeline *p, const Figure *fig, double t, int still, Image *img, char *err,
                      size_t errsz)
{
    if (figure_frame(fig, t, still, &p->dl) < 0) {
        snprintf(err, errsz, "out of memory building the draw list");
        return -ENOMEM;
    }
    int rc = renderer_draw(p->renderer, &p->dl, img);
    if (rc < 0)
        snprintf(err, errsz, "rendering failed: %s", renderer_last_error(p->renderer));
    return rc;
}

/* The runs and the prepared figure of the still of s at *t (NAN: the end of the runs, which
 * *t becomes). On failure both are freed. */
static int prepare_still(const Scene *s, Font *font, int width, int height, double *t,
                         SceneRuns *runs, Figure **fig, char *err, size_t errsz)
{
    if (isnan(*t))
        *t = s->t1;
    *fig = NULL;
    int rc = runs_simulate(s, t, 1, runs, err, errsz);
    if (!rc)
        rc = figure_prepare(fig, s, runs->r, (const double *const *)runs->sweep, font, width, height, err, errsz);
    if (rc < 0)
        runs_free(runs);
    return rc;
}

int pipeline_still(Pipeline *p, const Scene *s, int width, int height, double t, Image *out,
                   char *err, size_t errsz)
{
    SceneRuns runs;
    Figure *fig = NULL;
    memset(out, 0, sizeof *out);
    int rc = prepare_still(s, p->font, width, height, &t, &runs, &fig, err, errsz);
    if (rc < 0)
        return rc;
    if (image_alloc(out, width, height) < 0) {
        snprintf(err, errsz, "out of memory");
        rc = -ENOMEM;
    }
    if (!rc)
        rc = draw_frame(p, fig, t, 1, out, err, errsz);
    if (rc < 0)
        image_free(out);
    figure_free(&fig);
    runs_free(&runs);
    return rc;
}

/* Pass the figure's warnings to warn. */
static void pass_warnings(const Figure *fig, PipelineWarnFn warn, void *user)
{
    for (int i = 0; warn && i < figure_warning_count(fig); i++)
        warn(user, figure_warning(fig, i));
}

int pipeline_drawlist(const Scene *s, Font *font, int width, int height, double t, DrawList *out,
                      char *err, size_t errsz)
{
    return pipeline_drawlist_warn(s, font, width, height, t, out, NULL, NULL, err, errsz);
}

int pipeline_drawlist_warn(const Scene *s, Font *font, int width, int height, double t,
                           DrawList *out, PipelineWarnFn warn, void *warn_user, char *err,
                           size_t errsz)
{
    SceneRuns runs;
    Figure *fig = NULL;
    drawlist_init(out, width, height, s->background);
    int rc = prepare_still(s, font, width, height, &t, &runs, &fig, err, errsz);
    if (rc < 0) {
        drawlist_free(out);
        return rc;
    }
    pass_warnings(fig, warn, warn_user);
    if (figure_frame(fig, t, 1, out) < 0) {
        snprintf(err, errsz, "out of memory building the draw list");
        drawlist_free(out);
        rc = -ENOMEM;
    }
    figure_free(&fig);
    runs_free(&runs);
    return rc;
}

int pipeline_drawlists_warn(const Scene *s, Font *font, int width, int height, int n_frames,
                            DrawList *dls, double *times, PipelineWarnFn warn, void *warn_user,
                            char *err, size_t errsz)
{
    for (int k = 0; k <= n_frames; k++)
        drawlist_init(&dls[k], width, height, s->background);
    times[0] = s->t1;
    for (int k = 1; k <= n_frames; k++)
        times[k] = n_frames > 1 ? s->t0 + (s->t1 - s->t0) * (k - 1) / (n_frames - 1) : s->t0;
    SceneRuns runs;
    Figure *fig = NULL;
    int rc = runs_simulate(s, times, n_frames + 1, &runs, err, errsz);
    if (!rc)
        rc = figure_prepare(&fig, s, runs.r, (const double *const *)runs.sweep, font, width,
                            height, err, errsz);
    if (rc < 0) {
        if (!fig)
            runs_free(&runs);
        for (int k = 0; k <= n_frames; k++)
            drawlist_free(&dls[k]);
        return rc;
    }
    pass_warnings(fig, warn, warn_user);
    for (int k = 0; rc == 0 && k <= n_frames; k++)
        if (figure_frame(fig, times[k], k == 0, &dls[k]) < 0) {
            snprintf(err, errsz, "out of memory building the draw list");
            rc = -ENOMEM;
        }
    figure_free(&fig);
    runs_free(&runs);
    if (rc < 0)
        for (int k = 0; k <= n_frames; k++)
            drawlist_free(&dls[k]);
    return rc;
}

void pipeline_default_output(const Scene *s, char *buf, size_t n)
{
    if (!strcmp(s->output, "frames"))
        snprintf(buf, n, "out/%s/", s->name);
    else
        snprintf(buf, n, "out/%s.%s", s->name, s->output);
}

/* The frames of the animation: frame k of the motion shows t0 + k speed / fps; [first, last)
 * are rendered. The video holds frame 0 for hold[0] more frames before the motion and the last
 * frame for hold[1] more after it; a render of frames [first, last) writes the start hold when
 * first is 0 and the end hold when last is n, so the pieces of a split render join into the
 * whole. */
typedef struct FramePlan {
    int still;
    int first, last;
    double *times; /* n times: every frame's (one for a still) */
    int n;
    int hold[2]; /* extra copies of the first and the last frame (0 for a still) */
} FramePlan;

static int plan_frames(const Scene *s, const RenderJob *job, int still, FramePlan *fp, char *err,
                       size_t errsz)
{
    memset(fp, 0, sizeof *fp);
    fp->still = still;
    if (still) {
        double t = job->has_at ? job->at : s->t1;
        if (!(t >= s->t0 && t <= s->t1)) {
            snprintf(err, errsz, "--at %g is outside the scene's time span [%g, %g]", t, s->t0,
                     s->t1);
            return -EINVAL;
        }
        fp->times = malloc(sizeof(double));
        if (!fp->times)
            return -ENOMEM;
        fp->times[0] = t, fp->n = 1, fp->last = 1;
        return 0;
    }
    if (job->has_at) {
        snprintf(err, errsz, "--at selects a still: give a .png output");
        return -EINVAL;
    }
    int total = (int)fmax(1.0, floor(s->duration * s->fps + 0.5));
    int a = job->frame_first, b = job->frame_last ? job->frame_last : total;
    if (a < 0 || b > total || a >= b) {
        snprintf(err, errsz, "--frames %d:%d is outside the animation's frames 0:%d", a, b, total);
        return -EINVAL;
    }
    /* every frame time goes into the sample grid, so a frame's pixels do not depend on which
     * frames one run renders */
    fp->first = a, fp->last = b, fp->n = total;
    for (int i = 0; i < 2; i++)
        fp->hold[i] = (int)lround(s->hold[i] * s->fps);
    fp->times = malloc((size_t)total * sizeof(double));
    if (!fp->times)
        return -ENOMEM;
    for (int k = 0; k < total; k++)
        fp->times[k] = s->t0 + (double)k * s->speed / s->fps;
    return 0;
}

/* Output frames through a sink: PNG directly, everything else through the worker thread. */
typedef struct Output {
    const SinkClass *cls;
    void *direct;
    AsyncSink *async;
} Output;

/* The sink of a job: its format, else told by the path ("-": the scene's kind). */
static const SinkClass *output_kind(const Scene *s, const RenderJob *job, const char *path)
{
    if (job->format)
        return sink_by_name(job->format);
    return strcmp(path, "-") ? sink_for_path(path) : sink_by_name(s->output);
}

static int output_open(Output *o, const SinkClass *cls, const char *path, const SinkOptions *so,
                       char *err, size_t errsz)
{
    memset(o, 0, sizeof *o);
    o->cls = cls;
    if (!o->cls) {
        snprintf(err, errsz,
                 "cannot tell the output kind of '%s' (use .png, .mp4, .webm, .gif, "
                 "a directory/ or a name_%%05d.png pattern, or --format NAME)",
                 path);
        return -EINVAL;
    }
    if (o->cls == &sink_png)
        return o->cls->open(&o->direct, path, so, err, errsz);
    return async_sink_open(&o->async, o->cls, path, so, NULL, err, errsz);
}

static int output_write(Output *o, const Image *img, char *err, size_t errsz)
{
    return o->async ? async_sink_write(o->async, img, err, errsz)
                    : o->cls->write(o->direct, img, err, errsz);
}

static int output_finish(Output *o, char *err, size_t errsz)
{
    if (o->async)
        return async_sink_finish(&o->async, err, errsz);
    void *st = o->direct;
    o->direct = NULL;
    return st ? o->cls->finish(st, err, errsz) : 0;
}

static void output_abort(Output *o)
{
    if (o->async)
        async_sink_abort(&o->async);
    if (o->direct)
        o->cls->abort(o->direct);
    o->direct = NULL;
}

/* The frame size: the job's or the scene's, scaled, even for the yuv420p video sinks. */
static void frame_size(const Scene *s, const RenderJob *job, const SinkClass *cls, int *w, int *h)
{
    double k = job->scale > 0 ? job->scale : 1;
    *w = (int)lround((job->width ? job->width : s->width) * k);
    *h = (int)lround((job->height ? job->height : s->height) * k);
    if (cls == &sink_mp4 || cls == &sink_webm)
        *w += *w & 1, *h += *h & 1;
}

/* How many times frame k goes into the video: once, and the holds' copies at the ends. */
static int frame_copies(const FramePlan *fp, int k)
{
    return 1 + (k == 0 ? fp->hold[0] : 0) + (k == fp->n - 1 ? fp->hold[1] : 0);
}

/* Render every planned frame into the output (a held frame is rendered once, written again). */
static int render_frames(Pipeline *p, const Figure *fig, const FramePlan *fp, Output *o, Image *img,
                         const RenderJob *job, RenderStats *st, char *err, size_t errsz)
{
    int total = 0, done = 0;
    for (int k = fp->first; k < fp->last; k++)
        total += frame_copies(fp, k);
    if (job->progress)
        job->progress(job->progress_user, 0, total);
    for (int k = fp->first; k < fp->last; k++) {
        double t0 = now();
        if (figure_frame(fig, fp->times[k], fp->still, &p->dl) < 0) {
            snprintf(err, errsz, "out of memory building the draw list");
            return -ENOMEM;
        }
        double t1 = now();
        int rc = renderer_draw(p->renderer, &p->dl, img);
        if (rc < 0) {
            snprintf(err, errsz, "rendering failed: %s", renderer_last_error(p->renderer));
            return rc;
        }
        double t2 = now();
        for (int c = frame_copies(fp, k); c > 0; c--) {
            if ((rc = output_write(o, img, err, errsz)) < 0)
                return rc;
            st->frames++;
            if (job->progress)
                job->progress(job->progress_user, ++done, total);
        }
        st->draw += t1 - t0, st->render += t2 - t1, st->encode_wait += now() - t2;
    }
    return 0;
}

int pipeline_render(Pipeline *p, const Scene *s, const RenderJob *job, RenderStats *stats,
                    char *err, size_t errsz)
{
    RenderStats local, *st = stats ? stats : &local;
    memset(st, 0, sizeof *st);
    double t_begin = now();
    if (job->output)
        snprintf(st->path, sizeof st->path, "%s", job->output);
    else
        pipeline_default_output(s, st->path, sizeof st->path);
    const SinkClass *cls = output_kind(s, job, st->path);
    FramePlan fp = {0};
    SceneRuns runs = {0};
    Figure *fig = NULL;
    Image img = {0};
    Output o = {0};
    char params[1400];
    snprintf(params, sizeof params, "%s%s%s", s->params_text, job->extra_meta ? " " : "",
             job->extra_meta ? job->extra_meta : "");
    PngText text[4] = {{"Software", "mechanim " MECHANIM_VERSION},
                       {"Title", s->title[0] ? s->title : s->name},
                       {"mechanim:scene", s->name},
                       {"mechanim:params", params}};
    frame_size(s, job, cls, &st->width, &st->height);
    SinkOptions so = {.width = st->width,
                      .height = st->height,
                      .fps = s->fps,
                      .crf = job->crf,
                      .preset = job->preset,
                      .text = text,
                      .n_text = 4};
    int rc = plan_frames(s, job, cls == &sink_png, &fp, err, errsz);
    /* a frame sequence numbers the video's frames, holds included */
    so.first_frame = fp.first + (fp.first > 0 ? fp.hold[0] : 0);
    if (!rc)
        rc = output_open(&o, cls, st->path, &so, err, errsz);
    double t_sim = now();
    if (!rc)
        rc = runs_simulate(s, fp.times, fp.n, &runs, err, errsz);
    double t_prep = now();
    if (!rc)
        rc = figure_prepare(&fig, s, runs.r, (const double *const *)runs.sweep, p->font, st->width, st->height, err, errsz);
    if (!rc && image_alloc(&img, st->width, st->height) < 0)
        rc = -ENOMEM, snprintf(err, errsz, "out of memory");
    double t_frames = now();
    if (!rc)
        rc = render_frames(p, fig, &fp, &o, &img, job, st, err, errsz);
    double t_fin = now();
    if (!rc)
        rc = output_finish(&o, err, errsz);
    if (rc < 0)
        output_abort(&o);
    else
        pass_warnings(fig, job->warn, job->warn_user); /* after the output, so a failure stays
                                                          one line */
    st->simulate = t_prep - t_sim, st->prepare = t_frames - t_prep;
    st->finish = now() - t_fin, st->total = now() - t_begin;
    image_free(&img);
    figure_free(&fig);
    runs_free(&runs);
    free(fp.times);
    return rc;
}
