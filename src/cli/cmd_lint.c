/* cmd_lint.c - `mechanim lint`: the layout lint (visual/lint.h) of each scene's still and of
 * frames of its animation, one line per finding, exit 1 when there is any. */
#include "cli/cli.h"
#include "core/countof.h"
#include "pipeline/pipeline.h"
#include "visual/lint.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { OPT_SIZE = 1, OPT_FRAMES };

/* Frames of the animation checked besides the still, by default: its first and last and four
 * between (what only frames show: the clock, moving bodies and their labels, partial trails). */
#define LINT_FRAMES 6
#define LINT_MAX_FRAMES 100

/* The minimum text size holds from this canvas up; smaller canvases (the golden tests'
 * 640x360) are checked for collisions and clipping only. */
#define LINT_MIN_SIZE_FROM_W 960
#define LINT_MIN_SIZE_FROM_H 540

static const CliOption options[] = {
    {"--size", NULL, "WxH", "lint the figure at this size (the layout scales with it)",
     "the scene's [scene] size", 0, OPT_SIZE},
    {"--frames", NULL, "N", "also lint N frames of the animation, evenly spaced from its start to its "
     "end (0: the still only; at most 100)", "6", 0, OPT_FRAMES},
    CLI_SCENE_OPTIONS,
    CLI_STYLE_OPTION,
    CLI_OPTION_HELP,
};

/* `mechanim lint`: its usage and options, for the parser and --help. */
const CliCommand cmd_lint_spec = {
    .name = "lint",
    .operands = "SCENE...",
    .about =
        "Checks the layout of each scene's still from its draw list, without rendering: texts\n"
        "overlapping texts, labels and legends over the data, elements off the canvas or cut\n"
        "by a panel's frame, text below 9 px (from 960x540 up), legend entries whose\n"
        "colours cannot be told apart (CIEDE2000, also under deuteranopia and protanopia)\n"
        "or have no curve, overlays hidden under later ink, numbers printed to more than 4\n"
        "significant figures, panel titles mixing capitalised and lower-case starts. Frames\n"
        "of the animation are checked too (--frames), each finding once: where the still\n"
        "has none, at the first frame that has it. One line per finding: SCENE: [t = T s:]\n"
        "panel N: ROLE: what (at x, y). Exit status 1 when there is any finding.\n",
    .options = options,
    .n_options = COUNT_OF(options),
};

/* Lint one scene's still and n_frames of its frames; returns the number of findings or -1
 * (message printed). */
static int lint_one(Font *font, const char *path, const SceneArgs *sa, int w, int h,
                    int n_frames)
{
    char err[1024];
    Scene *s = NULL;
    if (cli_scene_load(&s, path, sa, err, sizeof err) < 0)
        return cli_error("%s", err), -1;
    int width = w ? w : s->width, height = h ? h : s->height;
    DrawList dls[LINT_MAX_FRAMES + 1];
    double times[LINT_MAX_FRAMES + 1];
    /* what the layout left out at this size is a warning, not a finding: it is the layout's
     * answer to a canvas too small for the scene's texts at the minimum size */
    int rc = pipeline_drawlists_warn(s, font, width, height, n_frames, dls, times, cli_warn,
                                     (void *)path, err, sizeof err);
    scene_free(&s);
    if (rc < 0)
        return cli_error("%s", err), -1;
    LintOptions opt = {.check_min_size =
                           width >= LINT_MIN_SIZE_FROM_W && height >= LINT_MIN_SIZE_FROM_H};
    LintFinding *f = NULL;
    int n = 0;
    rc = lint_frames(dls, n_frames + 1, &opt, &f, &n);
    for (int i = 0; rc >= 0 && i < n; i++) {
        char when[48] = "";
        if (f[i].frame > 0)
            snprintf(when, sizeof when, "t = %.3g s: ", times[f[i].frame]);
        if (f[i].panel >= 0)
            printf("%s: %spanel %d: %s: %s (at %.0f, %.0f)\n", path, when, f[i].panel + 1,
                   drawlist_role_name(f[i].role), f[i].what, f[i].x, f[i].y);
        else
            printf("%s: %s%s: %s (at %.0f, %.0f)\n", path, when, drawlist_role_name(f[i].role),
                   f[i].what, f[i].x, f[i].y);
    }
    for (int k = 0; k <= n_frames; k++)
        drawlist_free(&dls[k]);
    free(f);
    if (rc < 0)
        return cli_error("out of memory"), -1;
    return n;
}

int cmd_lint(int argc, char **argv)
{
    SceneArgs sa = {0};
    const char *scenes[256];
    int n_scenes = 0, w = 0, h = 0, n_frames = LINT_FRAMES;
    for (int i = 1; i < argc; i++) {
        const CliOption *o = cli_option_find(&cmd_lint_spec, argv[i]);
        if (o && o->id == CLI_OPT_HELP)
            return cli_help(&cmd_lint_spec), EXIT_OK;
        if (o && o->id == CLI_OPT_SCENE) {
            if (cli_scene_option(&sa, argc, argv, &i) < 0)
                return EXIT_ERROR;
        } else if (o && o->id == OPT_SIZE) {
            const char *v = cli_value(argc, argv, &i);
            if (!v || cli_size(argv[i - 1], v, &w, &h) < 0)
                return EXIT_ERROR;
        } else if (o && o->id == OPT_FRAMES) {
            const char *v = cli_value(argc, argv, &i);
            if (!v || cli_int(argv[i - 1], v, 0, LINT_MAX_FRAMES, &n_frames) < 0)
                return EXIT_ERROR;
        } else if (argv[i][0] == '-' && argv[i][1]) {
            return cli_error("lint: unknown option '%s' (see --help)", argv[i]), EXIT_ERROR;
        } else if (n_scenes == (int)COUNT_OF(scenes)) {
            return cli_error("lint: at most %d scenes at a time", (int)COUNT_OF(scenes)),
                   EXIT_ERROR;
        } else {
            scenes[n_scenes++] = argv[i];
        }
    }
    if (n_scenes == 0)
        return cli_error("lint: no scene given (see --help)"), EXIT_ERROR;
    char err[512];
    Font *font = NULL;
    if (font_open(&font, NULL, err, sizeof err) < 0)
        return cli_error("%s", err), EXIT_ERROR;
    int found = 0, failed = 0;
    for (int i = 0; i < n_scenes; i++) {
        int n = lint_one(font, scenes[i], &sa, w, h, n_frames);
        failed |= n < 0;
        found += n > 0 ? n : 0;
    }
    font_close(&font);
    return failed ? EXIT_ERROR : found ? EXIT_DIFFERENT : EXIT_OK;
}
