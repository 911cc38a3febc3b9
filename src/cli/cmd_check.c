/* cmd_check.c - `mechanim check` (golden tests of scenes: the comparison, --update, the
 * report and JUnit files; the self-test is in check_selftest.c) and `mechanim hash`. */
#include "cli/check_int.h"
#include "cli/cli.h"
#include "core/countof.h"
#include "output/golden.h"
#include "output/golden_page.h"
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
enum { OPT_GOLDEN = 1, OPT_UPDATE, OPT_SIZE, OPT_BACKEND, OPT_LAYER, OPT_REPORT, OPT_JUNIT,
       OPT_SELF_TEST };

static const CliOption options[] = {
    {"--golden", NULL, "DIR", "where the baselines DIR/<scene>.txt are", CHECK_GOLDEN_DIR, 0,
     OPT_GOLDEN},
    {"--update", NULL, NULL,
     "record the current figures as the baselines (this renderer's digest is added; the "
     "others are kept while the figure is unchanged)",
     NULL, 0, OPT_UPDATE},
    {"--layer", NULL, "all|drawlist|pixels",
     "what to compare: the figure's record (drawlist: no GL driver needed), the pixels, or both",
     "all", 0, OPT_LAYER},
    {"--report", NULL, "DIR",
     "write DIR/index.html (expected, actual and difference pictures of each failing scene, "
     "what changed in words) and DIR/summary.txt",
     NULL, 0, OPT_REPORT},
    {"--junit", NULL, "FILE", "write the results as JUnit XML (what CI systems display)", NULL, 0,
     OPT_JUNIT},
    {"--self-test", NULL, NULL,
     "change each scene in standard ways (a parameter +2 %, a curve removed, colours swapped, "
     "a flip, a label moved, wider lines) and say which layers of its baseline catch each",
     NULL, 0, OPT_SELF_TEST},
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
        "Builds each scene's still at the test size and compares it with DIR/<scene>.txt in\n"
        "layers: the figure's record (its texts, styles and geometry, from the draw list, so\n"
        "no GL driver is needed; differences are said in words); then the pixels: a renderer\n"
        "the baseline holds must reproduce its digest exactly, any other is compared with a\n"
        "downscaled signature under tolerances measured across renderers. A failure writes\n"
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
    while ((e = readdir(d)) && c->n_scenes < CHECK_MAX_SCENES) {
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

/* Write the actual picture and the diff image as PREFIX.actual.png and PREFIX.diff.png (and,
 * with `expected`, the signature's picture as PREFIX.expected.png); print where when `say`.
 * Returns 1 when all were written. */
static int write_pictures(const char *prefix, const GoldenBaseline *b, const Image *img,
                          int expected, int say)
{
    char path[1200], err[1024];
    int all = 1;
    snprintf(path, sizeof path, "%s.actual.png", prefix);
    if (pngio_write_file(path, img, NULL, err, sizeof err) == 0) {
        if (say)
            printf("     actual: %s\n", path);
    } else {
        all = 0;
    }
    Image pic;
    if (b->sig.data && golden_diff_image(b, img, NULL, &pic) == 0) {
        snprintf(path, sizeof path, "%s.diff.png", prefix);
        if (pngio_write_file(path, &pic, NULL, err, sizeof err) == 0 && say)
            printf("     diff:   %s\n", path);
        image_free(&pic);
    } else {
        all = 0;
    }
    if (expected && golden_signature_image(&b->sig, &pic) == 0) {
        snprintf(path, sizeof path, "%s.expected.png", prefix);
        all &= pngio_write_file(path, &pic, NULL, err, sizeof err) == 0;
        image_free(&pic);
    } else if (expected) {
        all = 0;
    }
    return all;
}

/* The evidence of a failure: pictures next to the baseline, and in the report's directory. */
static void write_evidence(const CheckArgs *c, const char *base, const GoldenBaseline *b,
                           const Image *img, GoldenResult *res)
{
    if (!img->rgba)
        return;
    write_pictures(base, b, img, 0, 1);
    if (c->report) {
        char prefix[1200];
        snprintf(prefix, sizeof prefix, "%s/%s", c->report, res->scene);
        res->has_images = write_pictures(prefix, b, img, 1, 0);
    }
}

int check_figure_build(Pipeline *p, Font *font, const Scene *s, int width, int height,
                       int (*mutate)(DrawList *dl, void *user), void *user, CheckFigure *f,
                       char *err, size_t errsz)
{
    memset(f, 0, sizeof *f);
    int rc = pipeline_drawlist(s, font, width, height, NAN, &f->dl, err, errsz);
    if (rc < 0)
        return rc;
    if (mutate && !mutate(&f->dl, user))
        return check_figure_free(f), 0;
    if (golden_record_make(&f->dl, &f->rec) < 0) {
        snprintf(err, errsz, "out of memory");
        rc = -ENOMEM;
    }
    if (rc == 0 && p)
        rc = pipeline_render_drawlist(p, &f->dl, &f->img, err, errsz);
    if (rc < 0)
        check_figure_free(f);
    return rc < 0 ? rc : 1;
}

void check_figure_free(CheckFigure *f)
{
    drawlist_free(&f->dl);
    golden_record_free(&f->rec);
    image_free(&f->img);
}

/* Compare the figure's record with the baseline's; print and note what changed. Returns 1
 * when it matches, 0 when not, -1 when out of memory. */
static int check_record(const GoldenBaseline *b, const GoldenRecord *rec, GoldenResult *res)
{
    GoldenRecordDiff d;
    if (golden_record_compare(&b->rec, rec, &d) < 0)
        return cli_error("check: out of memory"), -1;
    if (d.n == 0)
        return 1;
    printf("FAIL %s: the figure changed (%d difference%s):\n", b->scene, d.n, d.n == 1 ? "" : "s");
    golden_result_say(res, "the figure changed (%d difference%s)", d.n, d.n == 1 ? "" : "s");
    for (int i = 0; i < d.n && i < GOLDEN_RECORD_MAX_SAID; i++) {
        printf("     %s\n", d.said[i]);
        golden_result_say(res, "%s", d.said[i]);
    }
    if (d.n > GOLDEN_RECORD_MAX_SAID) {
        printf("     and %d more\n", d.n - GOLDEN_RECORD_MAX_SAID);
        golden_result_say(res, "and %d more", d.n - GOLDEN_RECORD_MAX_SAID);
    }
    return 0;
}

/* Check (or update) one scene into res. Returns 0 pass, 1 difference, -1 error. */
static int check_one(Pipeline *p, Font *font, const CheckArgs *c, const char *path,
                     GoldenResult *res)
{
    char err[1024], base[1024], txt[1100];
    Scene *s = NULL;
    snprintf(res->scene, sizeof res->scene, "%s", path);
    if (cli_scene_load(&s, path, &c->sa, err, sizeof err) < 0) {
        golden_result_say(res, "%s", err);
        return cli_error("%s", err), -1;
    }
    snprintf(res->scene, sizeof res->scene, "%s", s->name);
    snprintf(base, sizeof base, "%s/%s", c->golden, s->name);
    snprintf(txt, sizeof txt, "%s.txt", base);
    CheckFigure fig;
    int rc = check_figure_build(p, font, s, c->width, c->height, NULL, NULL, &fig, err, sizeof err);
    if (rc < 0) {
        scene_free(&s);
        golden_result_say(res, "%s", err);
        return cli_error("%s: %s", path, err), -1;
    }
    GoldenBaseline b = {0};
    int have = golden_load(txt, &b, err, sizeof err) == 0;
    int result = 0;
    if (c->update) {
        if (golden_update(&b, s->name, pipeline_fingerprint(p), pipeline_fingerprint_summary(p),
                          &fig.rec, &fig.img) < 0 ||
            golden_save(txt, &b, err, sizeof err) < 0)
            result = -1, cli_error("%s", err), golden_result_say(res, "%s", err);
        else
            printf("updated %s (%s)\n", txt, have ? "baseline revised" : "new baseline");
    } else if (!have) {
        printf("FAIL %s: no baseline: %s (record one with --update)\n", s->name, err);
        golden_result_say(res, "no baseline: %s (record one with --update)", err);
        write_evidence(c, base, &b, &fig.img, res);
        result = 1;
    } else {
        int same = c->record ? check_record(&b, &fig.rec, res) : 1;
        GoldenVerdict v = {.pass = 1};
        if (same >= 0 && c->pixels)
            golden_compare(&b, pipeline_fingerprint(p), &fig.img, NULL, &v);
        if (same < 0) {
            result = -1;
        } else if (same == 0 || !v.pass) {
            if (!v.pass) {
                printf("FAIL %s: %s\n", s->name, v.why);
                golden_result_say(res, "%s", v.why);
            }
            write_evidence(c, base, &b, &fig.img, res);
            result = 1;
        } else {
            printf("ok   %s: %s%s%s\n", s->name, c->record ? "figure record matches" : "",
                   c->record && c->pixels ? "; " : "", c->pixels ? v.why : "");
        }
    }
    golden_baseline_free(&b);
    check_figure_free(&fig);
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
        } else if (opt && opt->id == OPT_SELF_TEST) {
            c->self_test = 1;
        } else if (opt && opt->id != CLI_OPT_HELP) {
            if (!(v = cli_value(argc, argv, &i)))
                return -1;
            if (opt->id == OPT_GOLDEN)
                c->golden = v;
            else if (opt->id == OPT_REPORT)
                c->report = v;
            else if (opt->id == OPT_JUNIT)
                c->junit = v;
            else if (opt->id == OPT_BACKEND)
                c->backend = v;
            else if (opt->id == OPT_LAYER) {
                if (strcmp(v, "all") && strcmp(v, "drawlist") && strcmp(v, "pixels"))
                    return cli_error("check: --layer takes all, drawlist or pixels, not '%s'", v), -1;
                c->record = strcmp(v, "pixels") != 0;
                c->pixels = strcmp(v, "drawlist") != 0;
            }
            else if (cli_size(o, v, &c->width, &c->height) < 0)
                return -1;
        } else if (o[0] == '-') {
            return cli_error("check: unknown option '%s' (see --help)", o), -1;
        } else if (c->n_scenes < CHECK_MAX_SCENES) {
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
    CheckArgs c = {.golden = CHECK_GOLDEN_DIR,
                   .width = CHECK_WIDTH,
                   .height = CHECK_HEIGHT,
                   .record = 1,
                   .pixels = 1};
    for (int i = 1; i < argc; i++) {
        const CliOption *o = cli_option_find(&cmd_check_spec, argv[i]);
        if (o && o->id == CLI_OPT_HELP)
            return cli_help(&cmd_check_spec), EXIT_OK;
    }
    if (parse(&c, argc, argv) < 0 || (c.n_scenes == 0 && all_scenes(&c) < 0))
        return check_args_free(&c), EXIT_ERROR;
    if (c.update && !(c.record && c.pixels))
        return cli_error("check: --update records every layer; leave out --layer"),
               check_args_free(&c), EXIT_ERROR;
    if (c.update + c.self_test + (c.report || c.junit) > 1)
        return cli_error("check: --update, --self-test and --report/--junit go one at a time"),
               check_args_free(&c), EXIT_ERROR;
    if (c.report && mkdir(c.report, 0777) < 0 && errno != EEXIST)
        return cli_error("check: cannot make the report directory %s: %s", c.report,
                         strerror(errno)),
               check_args_free(&c), EXIT_ERROR;
    char err[1024];
    Pipeline *p = NULL;
    Font *own_font = NULL; /* --layer drawlist: a font without a GL context */
    if (c.pixels ? pipeline_open(&p, c.backend, err, sizeof err) < 0
                 : font_open(&own_font, NULL, err, sizeof err) < 0)
        return cli_error("%s", err), check_args_free(&c), EXIT_ERROR;
    Font *font = p ? pipeline_font(p) : own_font;
    if (c.update)
        mkdir(c.golden, 0777);
    int failed = 0, errors = 0;
    GoldenResult *res = calloc((size_t)(c.n_scenes ? c.n_scenes : 1), sizeof *res);
    if (!res) {
        pipeline_close(&p), font_close(&own_font), check_args_free(&c);
        return cli_error("check: out of memory"), EXIT_ERROR;
    }
    for (int i = 0; i < c.n_scenes; i++) {
        int rc = c.self_test ? check_self_test(p, font, &c, c.scenes[i])
                             : check_one(p, font, &c, c.scenes[i], &res[i]);
        res[i].status = rc < 0 ? 2 : rc;
        failed += rc == 1, errors += rc < 0;
    }
    pipeline_close(&p);
    font_close(&own_font);
    if (c.report && golden_page_write(c.report, res, c.n_scenes, err, sizeof err) < 0)
        errors++, cli_error("%s", err);
    else if (c.report)
        printf("report: %s/index.html\n", c.report);
    if (c.junit && golden_page_junit(c.junit, res, c.n_scenes, err, sizeof err) < 0)
        errors++, cli_error("%s", err);
    free(res);
    if (c.self_test)
        printf("%d of %d scenes: every change caught\n", c.n_scenes - failed - errors, c.n_scenes);
    else if (!c.update)
        printf("%d of %d scenes match their baselines\n", c.n_scenes - failed - errors, c.n_scenes);
    check_args_free(&c);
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
