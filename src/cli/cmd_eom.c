/* cmd_eom.c - `mechanim eom`: the equations of motion, momenta and energy function derived
 * from a scene's [lagrangian] section, as text or LaTeX for a slide. */
#include "cli/cli.h"
#include "core/countof.h"
#include "core/exprfmt.h"
#include "core/symbolic.h"
#include "scene/lagspec.h"
#include "scene/scene.h"
#include "sim/lagrange.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

enum { OPT_LATEX = 1 };

static const CliOption options[] = {
    {"--latex", NULL, NULL, "print LaTeX for a slide (an align block, dots over the coordinates)",
     NULL, 0, OPT_LATEX},
    CLI_OPTION_HELP,
};

/* `mechanim eom`: its usage and options, for the parser and --help. */
const CliCommand cmd_eom_spec = {
    .name = "eom",
    .operands = "SCENE",
    .about =
        "Derives the equations of motion d/dt(dL/dq') - dL/dq = Q (+ constraint forces) of the\n"
        "scene's [lagrangian] section and prints one per coordinate, the generalized momenta and "
        "the\n"
        "energy function h = sum q' dL/dq' - L.\n",
    .options = options,
    .n_options = COUNT_OF(options),
};

typedef size_t (*Fmt)(const Expr *, char *, size_t);

static void print_text(const LagrangeModel *m, Fmt fmt)
{
    char a[4096], b[4096];
    int n = lagrange_coords(m);
    fmt(lagrange_lagrangian(m), a, sizeof a);
    printf("L = %s\n\nequations of motion:\n", a);
    for (int i = 0; i < n; i++) {
        fmt(lagrange_eom_lhs(m, i), a, sizeof a);
        fmt(lagrange_eom_rhs(m, i), b, sizeof b);
        printf("  %s:  %s = %s\n", lagrange_coord_name(m, i), a, b);
    }
    printf("\ngeneralized momenta:\n");
    for (int i = 0; i < n; i++) {
        fmt(lagrange_momentum(m, i), a, sizeof a);
        printf("  p_%s = %s\n", lagrange_coord_name(m, i), a);
    }
    fmt(lagrange_energy_expr(m), a, sizeof a);
    printf("\nenergy function:\n  h = %s\n  %s\n", a, lagrange_conservation_note(m));
}

static void print_latex(const LagrangeModel *m)
{
    char a[4096], b[4096];
    int n = lagrange_coords(m);
    printf("\\begin{align}\n");
    for (int i = 0; i < n; i++) {
        exprfmt_latex(lagrange_eom_lhs(m, i), a, sizeof a);
        exprfmt_latex(lagrange_eom_rhs(m, i), b, sizeof b);
        printf("  %s &= %s \\\\\n", a, b);
    }
    for (int i = 0; i < n; i++) {
        Expr *q = sym_name(lagrange_coord_name(m, i));
        exprfmt_latex(lagrange_momentum(m, i), a, sizeof a);
        exprfmt_latex(q, b, sizeof b); /* the coordinate as LaTeX: \theta, x_{1} */
        printf("  p_{%s} &= %s \\\\\n", b, a);
        expr_free(&q);
    }
    exprfmt_latex(lagrange_energy_expr(m), a, sizeof a);
    printf("  h &= %s\n\\end{align}\n", a);
}

int cmd_eom(int argc, char **argv)
{
    const char *scene = NULL;
    int latex = 0;
    for (int i = 1; i < argc; i++) {
        const CliOption *o = cli_option_find(&cmd_eom_spec, argv[i]);
        if (o && o->id == CLI_OPT_HELP)
            return cli_help(&cmd_eom_spec), EXIT_OK;
        if (o && o->id == OPT_LATEX)
            latex = 1;
        else if (argv[i][0] == '-')
            return cli_error("eom: unknown option '%s' (see --help)", argv[i]), EXIT_ERROR;
        else if (scene)
            return cli_error("eom: one scene at a time"), EXIT_ERROR;
        else
            scene = argv[i];
    }
    if (!scene)
        return cli_error("eom: no scene given (see --help)"), EXIT_ERROR;
    char err[1024];
    IniFile f;
    LagrangeSpec spec;
    LagSpecText text;
    LagrangeModel *m = NULL;
    if (inifile_load(scene, &f, err, sizeof err) < 0)
        return cli_error("%s", err), EXIT_ERROR;
    int rc = lagspec_from_ini(&f, &spec, &text, err, sizeof err);
    if (rc == -ENOENT)
        snprintf(err, sizeof err, "%s: no [lagrangian] section", scene);
    char msg[900];
    if (rc == 0 && (rc = lagrange_build(&m, &spec, msg, sizeof msg)) < 0)
        snprintf(err, sizeof err, "%s: [lagrangian] %s", scene, msg);
    /* the numeric checks a render makes: parameter values, a singular mass matrix or
     * contradictory constraints at each run's start */
    Scene *s = NULL;
    if (rc == 0)
        rc = scene_load_model(&s, scene, NULL, 0, err, sizeof err);
    scene_free(&s);
    if (rc < 0) {
        cli_error("%s", err);
    } else if (latex) {
        print_latex(m);
    } else {
        printf("%s: coordinates", scene);
        for (int i = 0; i < lagrange_coords(m); i++)
            printf("%s %s", i ? "," : "", lagrange_coord_name(m, i));
        printf("\n");
        print_text(m, exprfmt_text);
    }
    lagrange_free(&m);
    lagspec_text_free(&text);
    inifile_free(&f);
    return rc < 0 ? EXIT_ERROR : EXIT_OK;
}
