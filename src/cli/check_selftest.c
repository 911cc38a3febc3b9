/* check_selftest.c - `mechanim check --self-test`: change a scene in standard ways and say
 * which layers of its baseline catch each change (the figure's record, the exact pixels of
 * this renderer, the fuzzy comparison any other renderer gets). A baseline that misses one of
 * these would miss a real regression of that kind. */
#include "cli/check_int.h"
#include "output/golden_mutate.h"
#include "scene/scope.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Which layers caught a change. */
typedef struct Caught {
    int record, exact, fuzzy;
} Caught;

static Caught judge(const GoldenBaseline *b, Pipeline *p, const CheckFigure *f)
{
    Caught k = {0};
    GoldenRecordDiff d;
    k.record = golden_record_compare(&b->rec, &f->rec, &d) == 0 && d.n > 0;
    if (p && f->img.rgba) {
        GoldenVerdict v;
        k.exact = golden_compare(b, pipeline_fingerprint(p), &f->img, NULL, &v) == 0 && !v.pass;
        k.fuzzy = golden_compare_fuzzy(b, &f->img, NULL, &v) == 0 && !v.pass;
    }
    return k;
}

/* Print one line of the table; returns 1 when some layer caught the change. */
static int report(const char *what, Caught k, int pixels)
{
    if (pixels)
        printf("     %-44s record %-6s exact %-6s fuzzy %s\n", what, k.record ? "caught" : "MISSED",
               k.exact ? "caught" : "MISSED", k.fuzzy ? "caught" : "MISSED");
    else
        printf("     %-44s record %s\n", what, k.record ? "caught" : "MISSED");
    return k.record || k.exact || k.fuzzy;
}

static int apply_mutation(DrawList *dl, void *user)
{
    char why[128];
    return golden_mutate(dl, *(const GoldenMutation *)user, why, sizeof why);
}

/* The 2 % change of a parameter: the first of the system's parameters, then of the scene's
 * [params], whose change alters the figure (its record or its picture beyond the fuzzy
 * tolerance; a change the figure cannot show, like GM in units where the period is the time
 * unit, is no test). Returns 1 when one was tried (line
 * printed), 0 when none changes the figure, -1 on an error. */
static int parameter_change(Pipeline *p, Font *font, const CheckArgs *c, const char *path,
                            const Scene *s, const GoldenBaseline *b, int *escaped)
{
    char names[64][48], err[1024];
    int n = 0;
    /* the scope's definitions of [system] first, then of [params], as "section.name" */
    static const char *const sections[] = {"system", "params"};
    for (int k = 0; k < 2; k++)
        for (int i = 0; i < scope_count(s->scope) && n < 64; i++) {
            const char *name = scope_name(s->scope, i), *where = scope_where(s->scope, name);
            char tag[24];
            snprintf(tag, sizeof tag, "[%s] ", sections[k]);
            if (where && strstr(where, tag) && strlen(name) < 40)
                snprintf(names[n++], sizeof names[0], "%s.%s", sections[k], name);
        }
    for (int i = 0; i < n; i++) {
        double v;
        const char *name = strchr(names[i], '.') + 1;
        if (scope_get(s->scope, name, &v, err, sizeof err) < 0 || v == 0)
            continue;
        SceneArgs sa = c->sa;
        char set[128];
        snprintf(set, sizeof set, "%.47s=%.17g", names[i], v * 1.02);
        if (sa.n_sets >= CLI_MAX_SETS)
            break;
        sa.sets[sa.n_sets++] = set;
        Scene *m = NULL;
        if (cli_scene_load(&m, path, &sa, err, sizeof err) < 0)
            continue; /* outside the parameter's range, say */
        CheckFigure f;
        int rc = check_figure_build(p, font, m, c->width, c->height, NULL, NULL, &f, err,
                                    sizeof err);
        scene_free(&m);
        if (rc < 0)
            continue; /* the run blows up, say: not this parameter */
        Caught k = judge(b, p, &f);
        check_figure_free(&f);
        if (!k.record && !k.fuzzy)
            continue; /* not a change a reader could see (the exact digest may still move) */
        char what[96];
        snprintf(what, sizeof what, "%.47s +2 %%", names[i]);
        *escaped |= !report(what, k, p != NULL);
        return 1;
    }
    printf("     %-44s (no parameter's 2 %% change alters the figure)\n", "a parameter +2 %");
    return 0;
}

int check_self_test(Pipeline *p, Font *font, const CheckArgs *c, const char *path)
{
    char err[1024], txt[1100];
    Scene *s = NULL;
    if (cli_scene_load(&s, path, &c->sa, err, sizeof err) < 0)
        return cli_error("%s", err), -1;
    snprintf(txt, sizeof txt, "%s/%s.txt", c->golden, s->name);
    GoldenBaseline b = {0};
    if (golden_load(txt, &b, err, sizeof err) < 0) {
        scene_free(&s);
        return cli_error("check --self-test: %s", err), -1;
    }
    CheckFigure f;
    int rc = check_figure_build(p, font, s, c->width, c->height, NULL, NULL, &f, err, sizeof err);
    if (rc < 0) {
        golden_baseline_free(&b), scene_free(&s);
        return cli_error("%s: %s", path, err), -1;
    }
    Caught now = judge(&b, p, &f);
    check_figure_free(&f);
    if (now.record || now.exact) { /* said before the scene, which holds the name, is freed */
        cli_error("check --self-test: %s does not match %s now; the self-test needs a passing "
                  "baseline",
                  s->name, txt);
        golden_baseline_free(&b), scene_free(&s);
        return -1;
    }
    printf("self-test %s (%s):\n", s->name, txt);
    int escaped = 0;
    rc = parameter_change(p, font, c, path, s, &b, &escaped);
    for (int m = 0; rc >= 0 && m < GOLDEN_MUT_COUNT; m++) {
        GoldenMutation mut = (GoldenMutation)m;
        int applied = check_figure_build(p, font, s, c->width, c->height, apply_mutation, &mut,
                                         &f, err, sizeof err);
        if (applied < 0) {
            rc = -1;
            cli_error("%s: %s", path, err);
            break;
        }
        if (applied == 0) {
            printf("     %-44s (does not apply)\n", golden_mutation_name(mut));
            continue;
        }
        escaped |= !report(golden_mutation_name(mut), judge(&b, p, &f), p != NULL);
        check_figure_free(&f);
    }
    golden_baseline_free(&b);
    scene_free(&s);
    return rc < 0 ? -1 : escaped;
}
