/* cmd_check.c - `mechanim check` (golden-image tests of scenes) and `mechanim hash`. */
#include "cli/cli.h"
#include "core/countof.h"
#include "output/golden.h"
#include "output/pngio.h"
#include "pipeline/pipeline.h"

#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define CHECK_GOLDEN_DIR "tests/golden" /* where the baselines are, --golden's default */
#define CHECK_WIDTH 640                 /* the test size of every baseline (px) */
#define CHECK_HEIGHT 360

/* The check options beyond the scene ones (CLI_OPT_SCENE) and --help. */
enum { OPT_GOLDEN = 1, OPT_UPDATE, OPT_SIZE, OPT_BACKEND };

static const CliOption options[] = {
    {"--golden", NULL, "DIR", "where the baselines DIR/<scene>.txt are", CHECK_GOLDEN_DIR, 0,
     OPT_GOLDEN},
    {"--update", NULL, NULL, "record the current pictures as the baselines", NULL, 0, OPT_UPDATE},
    {"--size", NULL, "WxH", "the size the scenes are rendered at",
     CLI_STR(CHECK_WIDTH) "x" CLI_STR(CHECK_HEIGHT), 0, OPT_SIZE},
    CLI_SCENE_OPTIONS,
    CLI_STYLE_OPTION,
    {"--backend", NULL, "auto|osmesa|egl", "the OpenGL context",
     "auto: osmesa when built with it, else egl", 0, OPT_BACKEND},
    CLI_OPTION_HELP,
};

/* `mechanim check`: its usage and options, for the parser and --help. */
const CliCommand cmd_check_spec = {
    .name = "check",
    .operands = "[SCENE...]",
    .about =
        "Renders each scene's still at the test size and compares its decoded pixels with\n"
        "DIR/<scene>.txt: an exact digest for this renderer passes at once; otherwise a "
        "downscaled\n"
        "signature tolerates rasteriser differences and fails real changes. A failure writes\n"
        "DIR/<scene>.actual.png and DIR/<scene>.diff.png. Without SCENE every scenes/*.scene is\n"
        "checked. Exit status: 0 all pass, 1 a difference, 2 an error.\n",
    .options = options,
    .n_options = COUNT_OF(options),
};

static const CliOption hash_options[] = {CLI_OPTION_HELP};

/* `mechanim hash`: its usage and options, for the parser and --help. */
const CliCommand cmd_hash_spec = {
    .name = "hash",
    .operands = "FILE.png...",
    .about = "Prints the digest of each file's decoded RGBA pixels (the digest golden baselines "
             "store).\n",
    .options = hash_options,
    .n_options = COUNT_OF(hash_options),
};

typedef struct CheckArgs {
    const char *scenes[256];
    int n_scenes;
    char *owned[256]; /* the names all_scenes allocated; freed by check_args_free */
    int n_owned;
    const char *golden, *backend;
    int update, width, height;
    SceneArgs sa;
} CheckArgs;

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* Every .scene file of scenes/, sorted (the names are owned by c: check_args_free). */
static int all_scenes(CheckArgs *c)
{
    DIR *d = opendir("scenes");
    if (!d)
        return cli_error("check: cannot open scenes/: %s", strerror(errno)), -1;
    struct dirent *e;
    while ((e = readdir(d)) && c->n_scenes < 256) {
        size_t n = strlen(e->d_name);
        if (n > 6 && !strcmp(e->d_name + n - 6, ".scene")) {
            char *p = malloc(n + 8);
            if (!p)
                break;
            snprintf(p, n + 8, "scenes/%s", e->d_name);
            c->scenes[c->n_scenes++] = c->owned[c->n_owned++] = p;
        }
    }
    closedir(d);
    qsort(c->scenes, (size_t)c->n_scenes, sizeof c->scenes[0], cmp_str);
    return 0;
}

/* Write the actual picture and the diff image next to the baseline; print where. */
static void write_evidence(const char *base, const GoldenBaseline *b, const Image *img)
{
    char path[1200], err[1024];
    snprintf(path, sizeof path, "%s.actual.png", base);
    if (pngio_write_file(path, img, NULL, err, sizeof err) == 0)
        printf("     actual: %s\n", path);
    Image diff;
    if (b->sig.data && golden_diff_image(b, img, NULL, &diff) == 0) {
        snprintf(path, sizeof path, "%s.diff.png", base);
        if (pngio_write_file(path, &diff, NULL, err, sizeof err) == 0)
            printf("     diff:   %s\n", path);
        image_free(&diff);
    }
}

/* Check (or update) one scene. Returns 0 pass, 1 difference, -1 error. */
static int check_one(Pipeline *p, const CheckArgs *c, const char *path)
{
    char err[1024], base[1024], txt[1100];
    Scene *s = NULL;
    if (cli_scene_load(&s, path, &c->sa, err, sizeof err) < 0)
        return cli_error("%s", err), -1;
    snprintf(base, sizeof base, "%s/%s", c->golden, s->name);
    snprintf(txt, sizeof txt, "%s.txt", base);
    Image img;
    int rc = pipeline_still(p, s, c->width, c->height, NAN, &img, err, sizeof err);
    if (rc < 0) {
        scene_free(&s);
        return cli_error("%s", err), -1;
    }
    GoldenBaseline b = {0};
    int have = golden_load(txt, &b, err, sizeof err) == 0;
    int result = 0;
    if (c->update) {
        if (golden_update(&b, s->name, pipeline_fingerprint(p), &img) < 0 ||
            golden_save(txt, &b, err, sizeof err) < 0)
            result = -1, cli_error("%s", err);
        else
            printf("updated %s (%s)\n", txt, have ? "baseline revised" : "new baseline");
    } else if (!have) {
        printf("FAIL %s: no baseline: %s (record one with --update)\n", s->name, err);
        write_evidence(base, &b, &img);
        result = 1;
    } else {
        GoldenVerdict v;
        golden_compare(&b, pipeline_fingerprint(p), &img, NULL, &v);
        printf("%s %s: %s\n", v.pass ? "ok  " : "FAIL", s->name, v.why);
        if (!v.pass)
            write_evidence(base, &b, &img), result = 1;
    }
    golden_baseline_free(&b);
    image_free(&img);
    scene_free(&s);
    return result;
}

static int parse(CheckArgs *c, int argc, char **argv)
{
    for (int i = 1; i < argc; i++) {
        const char *o = argv[i], *v;
        const CliOption *opt = cli_option_find(&cmd_check_spec, o);
        if (opt && opt->id == CLI_OPT_SCENE) {
            if (cli_scene_option(&c->sa, argc, argv, &i) < 0)
                return -1;
        } else if (opt && opt->id == OPT_UPDATE) {
            c->update = 1;
        } else if (opt && opt->id != CLI_OPT_HELP) {
            if (!(v = cli_value(argc, argv, &i)))
                return -1;
            if (opt->id == OPT_GOLDEN)
                c->golden = v;
            else if (opt->id == OPT_BACKEND)
                c->backend = v;
            else if (cli_size(o, v, &c->width, &c->height) < 0)
                return -1;
        } else if (o[0] == '-') {
            return cli_error("check: unknown option '%s' (see --help)", o), -1;
        } else if (c->n_scenes < 256) {
            c->scenes[c->n_scenes++] = o;
        }
    }
    return 0;
}

static void check_args_free(CheckArgs *c)
{
    for (int i = 0; i < c->n_owned; i++)
        free(c->owned[i]);
    c->n_owned = 0;
}

int cmd_check(int argc, char **argv)
{
    CheckArgs c = {.golden = CHECK_GOLDEN_DIR, .width = CHECK_WIDTH, .height = CHECK_HEIGHT};
    for (int i = 1; i < argc; i++) {
        const CliOption *o = cli_option_find(&cmd_check_spec, argv[i]);
        if (o && o->id == CLI_OPT_HELP)
            return cli_help(&cmd_check_spec), EXIT_OK;
    }
    if (parse(&c, argc, argv) < 0 || (c.n_scenes == 0 && all_scenes(&c) < 0))
        return check_args_free(&c), EXIT_ERROR;
    char err[1024];
    Pipeline *p = NULL;
    if (pipeline_open(&p, c.backend, err, sizeof err) < 0)
        return cli_error("%s", err), check_args_free(&c), EXIT_ERROR;
    if (c.update)
        mkdir(c.golden, 0777);
    int failed = 0, errors = 0;
    for (int i = 0; i < c.n_scenes; i++) {
        int rc = check_one(p, &c, c.scenes[i]);
        failed += rc == 1, errors += rc < 0;
    }
    pipeline_close(&p);
    check_args_free(&c);
    if (!c.update)
        printf("%d of %d scenes match their baselines\n", c.n_scenes - failed - errors, c.n_scenes);
    return errors ? EXIT_ERROR : failed ? EXIT_DIFFERENT : EXIT_OK;
}

int cmd_hash(int argc, char **argv)
{
    if (argc < 2)
        return cli_error("hash: no files given (see --help)"), EXIT_ERROR;
    int rc = EXIT_OK;
    for (int i = 1; i < argc; i++) {
        const CliOption *o = cli_option_find(&cmd_hash_spec, argv[i]);
        if (o && o->id == CLI_OPT_HELP)
            return cli_help(&cmd_hash_spec), EXIT_OK;
        char err[1024], digest[33];
        Image img;
        if (pngio_read_file(argv[i], &img, NULL, NULL, err, sizeof err) < 0) {
            cli_error("%s", err);
            rc = EXIT_ERROR;
            continue;
        }
        printf("%s  %dx%d  %s\n", golden_digest(&img, digest), img.width, img.height, argv[i]);
        image_free(&img);
    }
    return rc;
}
