/* cmd_sim.c - `mechanim sim`: the simulated trajectories of a scene as CSV, and its events. */
#include "cli/cli.h"
#include "core/countof.h"
#include "output/outfile.h"
#include "pipeline/runs.h"
#include "scene/scene.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_ROWS 1e7 /* rows of --dt samples over all runs, all kept until the CSV is written */

/* The sim options beyond the scene ones (CLI_OPT_SCENE) and --help. */
enum { OPT_OUTPUT = 1, OPT_EVENTS, OPT_DT };

static const CliOption options[] = {
    {"-o", NULL, "FILE.csv", "where the samples go; - is standard output", "standard output", 0,
     OPT_OUTPUT},
    {"--events", NULL, "FILE.csv",
     "also write one row per located event: run, event, t, state (- needs -o FILE)", NULL, 0,
     OPT_EVENTS},
    {"--dt", NULL, "DT",
     "sample every DT seconds (> 0; at most " CLI_STR(MAX_ROWS) " rows over all runs)",
     "the scene's [time] samples", 0, OPT_DT},
    CLI_SCENE_OPTIONS,
    CLI_OPTION_HELP,
};

/* `mechanim sim`: its usage and options, for the parser and --help. */
const CliCommand cmd_sim_spec = {
    .name = "sim",
    .operands = "SCENE",
    .about = "Writes a header row and one row per sample: the run (when the scene has several), t, "
             "every\n"
             "state variable and every derived quantity (energy, ...). Samples are taken at exact "
             "times:\n"
             "every DT seconds with --dt, else the scene's [time] samples. A symlink is written "
             "through,\n"
             "a FIFO or device in place; any other file through a temporary file renamed over it "
             "at the\n"
             "end.\n",
    .options = options,
    .n_options = COUNT_OF(options),
};

/* Header and rows of one table; `events` selects the event table. */
static void write_header(FILE *fp, const Scene *s, int events)
{
    const SystemClass *sys = s->sys;
    fputs(s->n_members > 1 ? "run," : "", fp);
    fputs(events ? "event,t" : "t", fp);
    for (int i = 0; i < sys->n_state; i++)
        fprintf(fp, ",%s", sys->state[i].name);
    for (int j = 0; j < sys->n_derived; j++)
        fprintf(fp, ",%s", sys->derived_vars[j].name);
    fputc('\n', fp);
}

static void write_row(FILE *fp, const Scene *s, int m, const char *event, double t, const double *y)
{
    const SystemClass *sys = s->sys;
    double d[64];
    if (s->n_members > 1)
        fprintf(fp, "%s:%d,", s->families[s->members[m].family].name, s->members[m].index + 1);
    if (event)
        fprintf(fp, "%s,", event);
    fprintf(fp, "%.17g", t);
    for (int i = 0; i < sys->n_state; i++)
        fprintf(fp, ",%.17g", y[i]);
    if (sys->derived && sys->n_derived <= 64)
        sys->derived(sys, s->members[m].params, t, y, d);
    for (int j = 0; j < sys->n_derived && j < 64; j++)
        fprintf(fp, ",%.17g", d[j]);
    fputc('\n', fp);
}

static void write_samples(FILE *fp, const Scene *s, const SceneRuns *runs)
{
    write_header(fp, s, 0);
    for (int m = 0; m < runs->n; m++) {
        const SimResult *r = &runs->r[m];
        for (int i = 0; i < r->n; i++)
            write_row(fp, s, m, NULL, r->t[i], r->y + (size_t)i * r->n_state);
        if (r->stopped && r->n_events > 0)
            write_row(fp, s, m, NULL, r->events[r->n_events - 1].t, r->events[r->n_events - 1].y);
    }
}

static void write_events(FILE *fp, const Scene *s, const SceneRuns *runs)
{
    write_header(fp, s, 1);
    for (int m = 0; m < runs->n; m++)
        for (int e = 0; e < runs->r[m].n_events; e++) {
            const SimEvent *ev = &runs->r[m].events[e];
            write_row(fp, s, m, s->sys->event_defs[ev->which].name, ev->t, ev->y);
        }
}

/* Write one table to `path` ("-" or NULL: standard output) through output/outfile.h. */
static int emit(const char *path, const Scene *s, const SceneRuns *runs, int events)
{
    char err[1024];
    OutFile af;
    if (!path)
        path = "-";
    if (outfile_open(&af, path, err, sizeof err) < 0)
        return cli_error("%s", err), -1;
    (events ? write_events : write_samples)(af.fp, s, runs);
    if (outfile_commit(&af, err, sizeof err) < 0)
        return cli_error("%s", err), -1;
    return 0;
}

int cmd_sim(int argc, char **argv)
{
    SceneArgs sa = {0};
    const char *scene = NULL, *out = NULL, *events = NULL, *v;
    double dt = 0;
    for (int i = 1; i < argc; i++) {
        const char *o = argv[i];
        const CliOption *opt = cli_option_find(&cmd_sim_spec, o);
        if (opt && opt->id == CLI_OPT_HELP)
            return cli_help(&cmd_sim_spec), EXIT_OK;
        if (opt && opt->id == CLI_OPT_SCENE) {
            if (cli_scene_option(&sa, argc, argv, &i) < 0)
                return EXIT_ERROR;
        } else if (opt) {
            if (!(v = cli_value(argc, argv, &i)))
                return EXIT_ERROR;
            if (opt->id == OPT_OUTPUT)
                out = v;
            else if (opt->id == OPT_EVENTS)
                events = v;
            else if (cli_number(o, v, &dt) < 0)
                return EXIT_ERROR;
            else if (!(dt > 0))
                return cli_error("--dt must be a positive number of seconds"), EXIT_ERROR;
        } else if (o[0] == '-' && o[1]) {
            return cli_error("sim: unknown option '%s' (see --help)", o), EXIT_ERROR;
        } else if (scene) {
            return cli_error("sim: one scene at a time"), EXIT_ERROR;
        } else {
            scene = o;
        }
    }
    if (!scene)
        return cli_error("sim: no scene given (see --help)"), EXIT_ERROR;
    if (events && !strcmp(events, "-") && (!out || !strcmp(out, "-")))
        return cli_error("sim: --events - needs -o FILE: both tables cannot go to standard "
                         "output"),
               EXIT_ERROR;
    char err[1024];
    Scene *s = NULL;
    if (scene_load(&s, scene, sa.sets, sa.n_sets, err, sizeof err) < 0)
        return cli_error("%s", err), EXIT_ERROR;
    /* every row of every run is kept until the CSV is written */
    double span = s->t1 - s->t0, rows = (span / dt + 1) * s->n_members;
    if (dt > 0 && !(rows <= MAX_ROWS)) {
        cli_error("--dt %g gives %.3g rows for %d run(s): at most " CLI_STR(MAX_ROWS), dt, rows,
                  s->n_members);
        scene_free(&s);
        return EXIT_ERROR;
    }
    if (dt > 0)
        s->samples = (int)floor(span / dt + 1e-9) + 1, s->t1 = s->t0 + (s->samples - 1) * dt;
    SceneRuns runs;
    int rc = runs_simulate(s, NULL, 0, &runs, err, sizeof err);
    if (rc < 0)
        cli_error("%s", err);
    else
        rc = emit(out, s, &runs, 0) < 0 || (events && emit(events, s, &runs, 1) < 0) ? -1 : 0;
    runs_free(&runs);
    scene_free(&s);
    return rc < 0 ? EXIT_ERROR : EXIT_OK;
}
