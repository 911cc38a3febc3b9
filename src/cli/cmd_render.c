/* cmd_render.c - `mechanim render`: a scene to a still, a frame sequence or a video. */
#include "cli/cli.h"
#include "output/sink.h"
#include "pipeline/pipeline.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static const char help[] =
    "usage: mechanim render SCENE [-o FILE] [--format KIND] [--set SECTION.KEY=VALUE]...\n"
    "                       [--size WxH] [--scale S] [--fps N] [--duration SECONDS] [--frames "
    "A:B]\n"
    "                       [--at T] [--crf N] [--preset NAME] [--backend auto|osmesa|egl]\n"
    "                       [--quiet] [--stats]\n"
    "\n"
    "The output kind follows -o: NAME.png (one still: the final state, or the state at --at T),\n"
    "DIR/ or NAME_%05d.png (a PNG frame sequence), NAME.mp4 (H.264), NAME.webm (VP9), NAME.gif.\n"
    "Without -o the output is out/<scene>.<the scene's default kind>. -o - writes standard\n"
    "output; a symlink is written through; a FIFO or device is written in place (MP4 then\n"
    "fragmented, frames as one PNG after another).\n"
    "  --format KIND  png, frames, mp4, webm or gif, when -o does not tell (default for -o -:\n"
    "                 the scene's kind)\n"
    "  --set S.K=V    override key K of section [S] (e.g. system.GM=2, family.fan.alpha=30*deg)\n"
    "  --size WxH     picture size in px (default: the scene's [scene] size); the layout scales\n"
    "  --scale S      multiply the size, and so every line width and font size, by S\n"
    "  --fps N, --duration S   video frame rate and length (override [time])\n"
    "  --frames A:B   render only frames A (included) to B (excluded) of the animation\n"
    "  --crf N, --preset P     H.264/VP9 quality (default 18 / 32) and x264 preset (medium)\n"
    "  --stats        print timings (simulate, draw, render, encode) on stderr\n"
    "  --quiet        no progress bar\n";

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
    const char *o = argv[*i], *v;
    double x;
    int rc = cli_scene_option(&r->sa, argc, argv, i);
    if (rc)
        return rc;
    if (!strcmp(o, "--quiet"))
        return r->quiet = 1;
    if (!strcmp(o, "--stats"))
        return r->stats = 1;
    static const char *valued[] = {"-o",        "--size", "--scale",  "--frames", "--at",
                                   "--backend", "--crf",  "--preset", "--format"};
    int k = -1;
    for (int j = 0; j < (int)(sizeof valued / sizeof valued[0]); j++)
        if (!strcmp(o, valued[j]))
            k = j;
    if (k < 0)
        return 0;
    if (!(v = cli_value(argc, argv, i)))
        return -1;
    switch (k) {
    case 0: r->job.output = v; return 1;
    case 1: return cli_size(o, v, &r->job.width, &r->job.height) < 0 ? -1 : 1;
    case 2:
        if (cli_number(o, v, &x) < 0)
            return -1;
        if (!(x > 0 && x <= 16))
            return cli_error("--scale must be in (0, 16], not %s", v), -1;
        r->job.scale = x;
        return 1;
    case 3: return parse_frames(v, &r->job) < 0 ? -1 : 1;
    case 4:
        if (cli_number(o, v, &r->job.at) < 0)
            return -1;
        r->job.has_at = 1;
        return 1;
    case 5:
        if (strcmp(v, "auto") && strcmp(v, "osmesa") && strcmp(v, "egl"))
            return cli_error("--backend: expected auto, osmesa or egl, not '%s'", v), -1;
        r->backend = v;
        return 1;
    case 6: return cli_int(o, v, 1, 63, &r->job.crf) < 0 ? -1 : 1;
    case 7: r->job.preset = v; return 1;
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

static void join_sets(const SceneArgs *sa, char *buf, size_t n)
{
    size_t k = 0;
    buf[0] = 0;
    for (int i = 0; i < sa->n_sets && k + 2 < n; i++)
        k += (size_t)snprintf(buf + k, n - k, "%s--set %s", i ? " " : "", sa->sets[i]);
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
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            fputs(help, stdout);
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
    if (scene_load(&s, r.scene, r.sa.sets, r.sa.n_sets, err, sizeof err) < 0)
        return cli_error("%s", err), EXIT_ERROR;
    join_sets(&r.sa, meta, sizeof meta);
    r.job.extra_meta = meta[0] ? meta : NULL;
    ProgressBar bar = {0};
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
