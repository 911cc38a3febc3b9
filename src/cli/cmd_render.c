/* cmd_render.c - `mechanim render`: a scene to a still, a frame sequence or a video. */
#include "cli/cli.h"
#include "core/countof.h"
#include "output/sink.h"
#include "pipeline/pipeline.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#define CRF_MIN 1 /* --crf range */
#define CRF_MAX 63
#define SCALE_MAX 16 /* --scale in (0, SCALE_MAX] */

/* The render options beyond the scene ones (CLI_OPT_SCENE) and --help. */
enum {
    OPT_OUTPUT = 1,
    OPT_FORMAT,
    OPT_SIZE,
    OPT_SCALE,
    OPT_FRAMES,
    OPT_AT,
    OPT_CRF,
    OPT_PRESET,
    OPT_BACKEND,
    OPT_QUIET,
    OPT_STATS
};

static const CliOption options[] = {
    {"-o", NULL, "FILE",
     "NAME.png (one still: the final state, or the state at --at T), DIR/ or NAME_%05d.png (a PNG "
     "frame sequence), NAME.mp4 (H.264), NAME.webm (VP9), NAME.gif; - writes standard output",
     "out/<scene>.<the scene's kind>", 0, OPT_OUTPUT},
    {"--format", NULL, "KIND",
     "one of " SINK_NAMES ", where -o does not tell (-o -, a FIFO or a device)",
     "the kind -o names; for -o -, the scene's kind", 0, OPT_FORMAT},
    CLI_SCENE_OPTIONS,
    CLI_STYLE_OPTION,
    {"--size", NULL, "WxH",
     "picture size in px, " CLI_STR(CLI_SIZE_MIN) "x" CLI_STR(CLI_SIZE_MIN) " to " CLI_STR(
         CLI_SIZE_MAX) "x" CLI_STR(CLI_SIZE_MAX) "; the layout scales with it",
     "the scene's [scene] size", 0, OPT_SIZE},
    {"--scale", NULL, "S",
     "multiply the size, and so every line width and font size, by S, over 0 and at "
     "most " CLI_STR(SCALE_MAX),
     "1", 0, OPT_SCALE},
    {"--frames", NULL, "A:B",
     "render only frames A (included) to B (excluded) of the motion (frame k shows t0 + k "
     "speed/fps; the start hold comes with frame 0, the end hold with the last); A: and :B "
     "leave one "
     "end open",
     "all frames", 0, OPT_FRAMES},
    {"--at", NULL, "T", "for a still: the state at simulated time T (s)", "the final state", 0,
     OPT_AT},
    {"--crf", NULL, "N",
     "H.264/VP9 constant-quality factor, a whole number from " CLI_STR(CRF_MIN) " to " CLI_STR(
         CRF_MAX) " (lower is better)",
     CLI_STR(SINK_DEFAULT_CRF_MP4) " for H.264, " CLI_STR(SINK_DEFAULT_CRF_WEBM) " for VP9", 0,
     OPT_CRF},
    {"--preset", NULL, "NAME", "x264 preset (ultrafast ... veryslow)", SINK_DEFAULT_PRESET, 0,
     OPT_PRESET},
    {"--backend", NULL, "auto|osmesa|egl", "the OpenGL context",
     "auto: osmesa when built with it, else egl", 0, OPT_BACKEND},
    {"--quiet", NULL, NULL,
     "no progress bar (it shows on stderr when that is a terminal, for renders over a second)",
     NULL, 0, OPT_QUIET},
    {"--stats", NULL, NULL, "print timings (simulate, draw, render, encode) on stderr", NULL, 0,
     OPT_STATS},
    CLI_OPTION_HELP,
};

/* `mechanim render`: its usage and options, for the parser and --help. */
const CliCommand cmd_render_spec = {
    .name = "render",
    .operands = "SCENE",
    .about =
        "Renders a scene to a still, a PNG frame sequence or a video; the output kind follows\n"
        "-o. A symlink is written through; a FIFO or device is written in place (MP4 then\n"
        "fragmented, frames as one PNG after another).\n",
    .options = options,
    .n_options = COUNT_OF(options),
};

typedef struct RenderArgs {
    const char *scene;
    SceneArgs sa;
    RenderJob job;
    const char *backend;
    int quiet, stats;
} RenderArgs;

/* "A:B", ":B" or "A:": frame numbers in [0, INT_MAX], B excluded (0 or missing = the end). */
static int parse_frames(const char *s, RenderJob *job)
{
    const char *colon = strchr(s, ':');
    if (!colon || (colon == s && !colon[1])) {
        cli_error("--frames: expected A:B (frame numbers, B excluded), not '%s'", s);
        return -1;
    }
    char *a = strdup(s);
    if (!a)
        return cli_error("out of memory"), -1;
    char *b = a + (colon - s) + 1;
    b[-1] = 0;
    job->frame_first = 0, job->frame_last = 0;
    int rc = 0;
    if (a[0])
        rc = cli_int_part("--frames", s, a, 0, INT_MAX, &job->frame_first);
    if (!rc && b[0])
        rc = cli_int_part("--frames", s, b, 0, INT_MAX, &job->frame_last);
    free(a);
    return rc;
}

/* One option; returns 1 handled, 0 unknown, -1 bad. */
static int option(RenderArgs *r, int argc, char **argv, int *i)
{
    const CliOption *opt = cli_option_find(&cmd_render_spec, argv[*i]);
    const char *o = argv[*i], *v;
    double x;
    if (!opt)
        return 0;
    if (opt->id == CLI_OPT_SCENE)
        return cli_scene_option(&r->sa, argc, argv, i);
    if (opt->id == OPT_QUIET)
        return r->quiet = 1;
    if (opt->id == OPT_STATS)
        return r->stats = 1;
    if (!(v = cli_value(argc, argv, i)))
        return -1;
    switch (opt->id) {
    case OPT_OUTPUT: r->job.output = v; return 1;
    case OPT_SIZE: return cli_size(o, v, &r->job.width, &r->job.height) < 0 ? -1 : 1;
    case OPT_SCALE:
        if (cli_number(o, v, &x) < 0)
            return -1;
        if (!(x > 0 && x <= SCALE_MAX))
            return cli_error("--scale must be in (0, %d], not %s", SCALE_MAX, v), -1;
        r->job.scale = x;
        return 1;
    case OPT_FRAMES: return parse_frames(v, &r->job) < 0 ? -1 : 1;
    case OPT_AT:
        if (cli_number(o, v, &r->job.at) < 0)
            return -1;
        r->job.has_at = 1;
        return 1;
    case OPT_BACKEND:
        if (strcmp(v, "auto") && strcmp(v, "osmesa") && strcmp(v, "egl"))
            return cli_error("--backend: expected auto, osmesa or egl, not '%s'", v), -1;
        r->backend = v;
        return 1;
    case OPT_CRF: return cli_int(o, v, CRF_MIN, CRF_MAX, &r->job.crf) < 0 ? -1 : 1;
    case OPT_PRESET: r->job.preset = v; return 1;
    default:
        if (!sink_by_name(v))
            return cli_error("--format: expected one of " SINK_NAMES ", not '%s'", v), -1;
        r->job.format = v;
        return 1;
    }
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The progress bar on stderr, drawn from RenderJob.progress: it appears once the frames have
 * taken a second, and ends with a newline at the last frame. */
typedef struct ProgressBar {
    double t_start; /* when the first frame began (s, monotonic clock) */
} ProgressBar;

static void progress_bar(void *user, int done, int total)
{
    ProgressBar *bar = user;
    if (done == 0) {
        bar->t_start = now();
        return;
    }
    if (now() - bar->t_start < 1.0 && done < total)
        return;
    int w = 30, fill = (int)((long)w * done / total);
    fprintf(stderr, "\r[%.*s%*s] %3d%%  frame %d/%d", fill,
            "==============================", w - fill, "", 100 * done / total, done, total);
    if (done == total)
        fputc('\n', stderr);
}

/* "--style FILE --set A --set B ..." for the PNG metadata (what the picture was made with). */
static void join_sets(const SceneArgs *sa, char *buf, size_t n)
{
    size_t k = 0;
    buf[0] = 0;
    if (sa->style)
        k = (size_t)snprintf(buf, n, "--style %s", sa->style);
    for (int i = 0; i < sa->n_sets && k + 2 < n; i++)
        k += (size_t)snprintf(buf + k, n - k, "%s--set %s", k ? " " : "", sa->sets[i]);
}

static void print_stats(const RenderStats *st)
{
    fprintf(stderr,
            "%s: %dx%d, %d frame%s; simulate %.1f ms, prepare %.1f ms, draw lists %.2f ms/frame, "
            "render %.2f ms/frame, waiting for the encoder %.2f ms/frame, finish %.1f ms, "
            "total %.3f s\n",
            st->path, st->width, st->height, st->frames, st->frames == 1 ? "" : "s",
            1e3 * st->simulate, 1e3 * st->prepare, 1e3 * st->draw / st->frames,
            1e3 * st->render / st->frames, 1e3 * st->encode_wait / st->frames, 1e3 * st->finish,
            st->total);
}

int cmd_render(int argc, char **argv)
{
    RenderArgs r = {0};
    for (int i = 1; i < argc; i++) {
        const CliOption *o = cli_option_find(&cmd_render_spec, argv[i]);
        if (o && o->id == CLI_OPT_HELP) {
            cli_help(&cmd_render_spec);
            return EXIT_OK;
        }
        int rc = argv[i][0] == '-' && argv[i][1] ? option(&r, argc, argv, &i) : 0;
        if (rc < 0)
            return EXIT_ERROR;
        if (rc == 0 && argv[i][0] == '-' && argv[i][1])
            return cli_error("render: unknown option '%s' (see --help)", argv[i]), EXIT_ERROR;
        if (rc == 0 && r.scene)
            return cli_error("render: one scene at a time ('%s' and '%s')", r.scene, argv[i]),
                   EXIT_ERROR;
        if (rc == 0)
            r.scene = argv[i];
    }
    if (!r.scene)
        return cli_error("render: no scene given (see --help)"), EXIT_ERROR;
    char err[1024], meta[1024];
    Scene *s = NULL;
    Pipeline *p = NULL;
    if (cli_scene_load(&s, r.scene, &r.sa, err, sizeof err) < 0)
        return cli_error("%s", err), EXIT_ERROR;
    join_sets(&r.sa, meta, sizeof meta);
    r.job.extra_meta = meta[0] ? meta : NULL;
    ProgressBar bar = {0};
    r.job.warn = cli_warn, r.job.warn_user = (void *)r.scene;
    if (!r.quiet && isatty(2))
        r.job.progress = progress_bar, r.job.progress_user = &bar;
    RenderStats st;
    int rc = pipeline_open(&p, r.backend, err, sizeof err);
    if (rc == 0)
        rc = pipeline_render(p, s, &r.job, &st, err, sizeof err);
    if (rc < 0)
        cli_error("%s", err);
    else if (r.stats)
        print_stats(&st);
    pipeline_close(&p);
    scene_free(&s);
    return rc < 0 ? EXIT_ERROR : EXIT_OK;
}
