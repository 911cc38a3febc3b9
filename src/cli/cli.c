/* cli.c - option helpers shared by the subcommands. */
#include "cli/cli.h"

#include <errno.h>

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void cli_error(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fputs("mechanim: ", stderr);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
}

int cli_stdout_close(void)
{
    /* a failed buffered write is retried by fflush, which then names the cause */
    int failed = ferror(stdout);
    errno = 0;
    if (fflush(stdout) != 0 || (failed && (errno = EIO)) || fclose(stdout) != 0) {
        cli_error("cannot write standard output: %s", strerror(errno ? errno : EIO));
        return -1;
    }
    return 0;
}

const char *cli_value(int argc, char **argv, int *i)
{
    if (*i + 1 >= argc) {
        cli_error("option %s needs a value", argv[*i]);
        return NULL;
    }
    return argv[++*i];
}

int cli_number(const char *opt, const char *s, double *v)
{
    char *end;
    *v = strtod(s, &end);
    if (end == s || *end) {
        cli_error("%s: '%s' is not a number", opt, s);
        return -1;
    }
    return 0;
}

int cli_size(const char *opt, const char *s, int *w, int *h)
{
    char extra;
    if (sscanf(s, "%dx%d%c", w, h, &extra) != 2 || *w < 16 || *h < 16 || *w > 16384 || *h > 16384) {
        cli_error("%s: expected WIDTHxHEIGHT between 16x16 and 16384x16384, not '%s'", opt, s);
        return -1;
    }
    return 0;
}

static int add_set(SceneArgs *a, const char *text)
{
    if (a->n_sets == CLI_MAX_SETS) {
        cli_error("too many --set options (at most %d)", CLI_MAX_SETS);
        return -1;
    }
    a->sets[a->n_sets++] = text;
    return 1;
}

int cli_scene_option(SceneArgs *a, int argc, char **argv, int *i)
{
    const char *opt = argv[*i], *v;
    double x;
    if (!strcmp(opt, "--set")) {
        if (!(v = cli_value(argc, argv, i)))
            return -1;
        if (!strchr(v, '=')) {
            cli_error("--set '%s': expected SECTION.KEY=VALUE", v);
            return -1;
        }
        return add_set(a, v);
    }
    int k = !strcmp(opt, "--fps") ? 0 : !strcmp(opt, "--duration") ? 1 : -1;
    if (k < 0)
        return 0;
    if (!(v = cli_value(argc, argv, i)) || cli_number(opt, v, &x) < 0)
        return -1;
    snprintf(a->owned[k], sizeof a->owned[k], "time.%s=%s", k ? "duration" : "fps", v);
    return add_set(a, a->owned[k]);
}
