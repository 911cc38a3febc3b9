/* check_int.h - what `mechanim check` (cmd_check.c) and its self-test (check_selftest.c)
 * share: the parsed options and the figure of one scene built at the test size. */
#ifndef MECHANIM_CHECK_INT_H
#define MECHANIM_CHECK_INT_H

#include "cli/cli.h"
#include "output/golden.h"
#include "pipeline/pipeline.h"

#define CHECK_MAX_SCENES 256

typedef struct CheckArgs {
    const char *scenes[CHECK_MAX_SCENES];
    int n_scenes;
    char *owned[CHECK_MAX_SCENES]; /* the names all_scenes allocated; freed by check_args_free */
    int n_owned;
    const char *golden, *backend;
    const char *report; /* --report DIR, or NULL */
    const char *junit;  /* --junit FILE, or NULL */
    int update, self_test, width, height;
    int record, pixels; /* the layers to compare (--layer) */
    SceneArgs sa;
} CheckArgs;

/* One scene's figure at the test size: the draw list, its record and (with a pipeline) its
 * pixels. Zero it before check_figure_build; free with check_figure_free. */
typedef struct CheckFigure {
    DrawList dl;
    GoldenRecord rec;
    Image img; /* empty without a pipeline (--layer drawlist) */
} CheckFigure;

/* Build the figure of scene s: the draw list laid out with `font`, and the picture when p is
 * not NULL. When `mutate` is not NULL it changes the draw list before the record and the
 * picture are made (self-test); it returns 0 when it does not apply. Returns 1, 0 (mutate did
 * not apply) or a negative code with a message in err. */
int check_figure_build(Pipeline *p, Font *font, const Scene *s, int width, int height,
                       int (*mutate)(DrawList *dl, void *user), void *user, CheckFigure *f,
                       char *err, size_t errsz);
void check_figure_free(CheckFigure *f);

/* check --self-test of one scene against its baseline: prints a line per standard mutation
 * with the layers that caught it. Returns 0 when every mutation that applies is caught by some
 * layer, 1 when one escapes every layer, -1 on an error (message printed). */
int check_self_test(Pipeline *p, Font *font, const CheckArgs *c, const char *path);

#endif
