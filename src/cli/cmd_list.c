/* cmd_list.c - `mechanim list`: the systems with their parameters, and the shipped scenes. */
#include "cli/cli.h"
#include "core/countof.h"
#include "sim/system.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const CliOption options[] = {CLI_OPTION_HELP};

/* `mechanim list`: its usage and options, for the parser and --help. */
const CliCommand cmd_list_spec = {
    .name = "list",
    .operands = "[SYSTEM]",
    .about =
        "Without SYSTEM: every system (name, catalog entry, description) and the scenes in "
        "scenes/.\n"
        "With SYSTEM: its parameters (unit, default, range, meaning), state, derived quantities "
        "and\n"
        "events. Angles (unit rad) are written in scene files with 'deg', e.g. beta = 30*deg.\n",
    .options = options,
    .n_options = COUNT_OF(options),
};

static void print_vars(const char *title, const SysVar *v, int n)
{
    printf("  %s:\n", title);
    for (int i = 0; i < n; i++)
        printf("    %-10s %-10s %s\n", v[i].name, v[i].unit, v[i].doc);
}

static void print_system(const SystemClass *s)
{
    printf("%s (%s): %s\n  parameters:\n", s->name, s->catalog_id, s->doc);
    for (int i = 0; i < s->n_param; i++) {
        const SysParam *p = &s->params[i];
        printf("    %-10s %-10s default %-12.6g range [%g, %g]  %s\n", p->name, p->unit, p->def,
               p->min, p->max, p->doc);
    }
    print_vars("state", s->state, s->n_state);
    if (s->n_derived)
        print_vars("derived", s->derived_vars, s->n_derived);
    if (s->n_event) {
        printf("  events:\n");
        for (int i = 0; i < s->n_event; i++)
            printf("    %-10s %s%s\n", s->event_defs[i].name,
                   s->event_defs[i].direction > 0   ? "rising"
                   : s->event_defs[i].direction < 0 ? "falling"
                                                    : "either way",
                   s->event_defs[i].terminal ? ", stops the run" : "");
    }
    printf("  integrators: dp45, rk4%s\n", s->accel ? ", leapfrog, yoshida4" : "");
}

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

static void print_scenes(void)
{
    DIR *d = opendir("scenes");
    char *names[256];
    int n = 0;
    struct dirent *e;
    while (d && (e = readdir(d)) && n < 256) {
        size_t len = strlen(e->d_name);
        if (len > 6 && !strcmp(e->d_name + len - 6, ".scene"))
            names[n++] = strdup(e->d_name);
    }
    if (d)
        closedir(d);
    qsort(names, (size_t)n, sizeof names[0], cmp_str);
    printf("\nscenes (in scenes/):\n");
    for (int i = 0; i < n; i++) {
        printf("  %s\n", names[i]);
        free(names[i]);
    }
}

int cmd_list(int argc, char **argv)
{
    const CliOption *o = argc > 1 ? cli_option_find(&cmd_list_spec, argv[1]) : NULL;
    if (o && o->id == CLI_OPT_HELP)
        return cli_help(&cmd_list_spec), EXIT_OK;
    if (argc > 2)
        return cli_error("list: at most one system name"), EXIT_ERROR;
    if (argc == 2) {
        const SystemClass *s = system_find(argv[1]);
        if (!s)
            return cli_error("list: unknown system '%s'", argv[1]), EXIT_ERROR;
        print_system(s);
        return EXIT_OK;
    }
    printf("systems:\n");
    const SystemClass *s;
    for (int i = 0; (s = system_at(i)); i++)
        printf("  %-22s %-6s %s\n", s->name, s->catalog_id, s->doc);
    print_scenes();
    return EXIT_OK;
}
