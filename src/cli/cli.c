/* cli.c - option helpers shared by the subcommands, and --help printed from their option
 * tables. */
#include "cli/cli.h"

#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void cli_warn(void *scene_path, const char *message)
{
    cli_error("warning: %s: %s", (const char *)scene_path, message);
}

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

const CliOption *cli_option_find(const CliCommand *c, const char *arg)
{
    for (int i = 0; i < c->n_options; i++) {
        const CliOption *o = &c->options[i];
        if (!strcmp(arg, o->name) || (o->alias && !strcmp(arg, o->alias)))
            return o;
    }
    return NULL;
}

#define HELP_WIDTH 96  /* columns of --help text */
#define HELP_INDENT 28 /* column where an option's help text starts */

/* Print the words of `text` from column `col`, wrapping at HELP_WIDTH to column `indent`. */
static void print_wrapped(const char *text, int col, int indent)
{
    const char *p = text;
    while (*p) {
        size_t n = strcspn(p, " ");
        if (col > indent && col + 1 + (int)n > HELP_WIDTH) {
            printf("\n%*s", indent, "");
            col = indent;
        } else if (col > indent) {
            putchar(' ');
            col++;
        }
        printf("%.*s", (int)n, p);
        col += (int)n;
        p += n;
        p += strspn(p, " ");
    }
}

/* The usage line: the command, its operands, then "[NAME VALUE]" per option (not --help). */
static void print_usage(const CliCommand *c)
{
    char lead[64], item[128];
    snprintf(lead, sizeof lead, "usage: mechanim %s", c->name);
    int indent = (int)strlen(lead) + 1;
    printf("%s", lead);
    int col = indent - 1;
    for (int i = -1; i < c->n_options; i++) {
        const CliOption *o = i >= 0 ? &c->options[i] : NULL;
        if (o && o->id == CLI_OPT_HELP)
            continue;
        if (!o)
            snprintf(item, sizeof item, "%s", c->operands);
        else
            snprintf(item, sizeof item, "[%s%s%s]%s", o->name, o->value ? " " : "",
                     o->value ? o->value : "", o->repeat ? "..." : "");
        if (!item[0])
            continue;
        if (col > indent && col + 1 + (int)strlen(item) > HELP_WIDTH) {
            printf("\n%*s", indent - 1, "");
            col = indent - 1;
        }
        col += printf(" %s", item);
    }
    putchar('\n');
}

void cli_help(const CliCommand *c)
{
    print_usage(c);
    if (c->about)
        printf("\n%s", c->about);
    printf("\noptions:\n");
    for (int i = 0; i < c->n_options; i++) {
        const CliOption *o = &c->options[i];
        char label[96], text[640];
        snprintf(label, sizeof label, "%s%s%s%s%s", o->alias ? o->alias : "", o->alias ? ", " : "",
                 o->name, o->value ? " " : "", o->value ? o->value : "");
        snprintf(text, sizeof text, "%s%s%s%s%s", o->help, o->def ? " (default: " : "",
                 o->def ? o->def : "", o->def ? ")" : "", o->repeat ? "; may be repeated" : "");
        /* the label, then the text from HELP_INDENT, below a label too long to leave a gap */
        if ((int)strlen(label) > HELP_INDENT - 4)
            printf("  %s\n%*s", label, HELP_INDENT, "");
        else
            printf("  %-*s", HELP_INDENT - 2, label);
        print_wrapped(text, HELP_INDENT, HELP_INDENT);
        putchar('\n');
    }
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
    errno = 0;
    *v = strtod(s, &end);
    /* strtod also reads hex, "inf" and "nan": only finite decimal numbers are options' values */
    if (end == s || *end || isspace((unsigned char)*s) || strpbrk(s, "xXnN") || !isfinite(*v)) {
        cli_error("%s: '%s' is not a number", opt, s);
        return -1;
    }
    return 0;
}

/* Parse s[0..n) as a decimal integer into *v; 0, -1 (not one) or -2 (outside long). */
static int parse_long(const char *s, size_t n, long *v)
{
    char buf[32], *end;
    size_t k = 0;
    if (n == 0 || n >= sizeof buf)
        return n >= sizeof buf && strspn(s, "+-0123456789") >= n ? -2 : -1;
    memcpy(buf, s, n);
    buf[n] = 0;
    k = buf[0] == '-' || buf[0] == '+';
    if (!buf[k] || strspn(buf + k, "0123456789") != n - k)
        return -1;
    errno = 0;
    *v = strtol(buf, &end, 10);
    return errno == ERANGE ? -2 : 0;
}

int cli_int_part(const char *opt, const char *text, const char *s, long min, long max, int *v)
{
    long x = 0;
    int rc = parse_long(s, strlen(s), &x);
    const char *sep = text != s ? " " : "", *whole = text != s ? text : "";
    if (rc == -1) {
        cli_error("%s%s%s: '%s' is not a whole number", opt, sep, whole, s);
        return -1;
    }
    if (rc == -2 || x < min || x > max) {
        cli_error("%s%s%s: %s is out of range [%ld, %ld]", opt, sep, whole, s, min, max);
        return -1;
    }
    *v = (int)x;
    return 0;
}

int cli_int(const char *opt, const char *s, long min, long max, int *v)
{
    return cli_int_part(opt, s, s, min < INT_MIN ? INT_MIN : min, max > INT_MAX ? INT_MAX : max, v);
}

int cli_size(const char *opt, const char *s, int *w, int *h)
{
    const char *x = strchr(s, 'x');
    long a = 0, b = 0;
    if (!x || parse_long(s, (size_t)(x - s), &a) < 0 || parse_long(x + 1, strlen(x + 1), &b) < 0 ||
        a < CLI_SIZE_MIN || b < CLI_SIZE_MIN || a > CLI_SIZE_MAX || b > CLI_SIZE_MAX) {
        cli_error("%s: expected WIDTHxHEIGHT between %dx%d and %dx%d, not '%s'", opt, CLI_SIZE_MIN,
                  CLI_SIZE_MIN, CLI_SIZE_MAX, CLI_SIZE_MAX, s);
        return -1;
    }
    *w = (int)a, *h = (int)b;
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

int cli_scene_load(Scene **s, const char *path, const SceneArgs *a, char *err, size_t errsz)
{
    SceneLoadOptions o = {.overrides = a->sets, .n_overrides = a->n_sets, .style = a->style};
    return scene_load_with(s, path, &o, err, errsz);
}

int cli_scene_option(SceneArgs *a, int argc, char **argv, int *i)
{
    const char *opt = argv[*i], *v;
    if (!strcmp(opt, "--style")) {
        if (!(v = cli_value(argc, argv, i)))
            return -1;
        if (a->style)
            return cli_error("--style given twice ('%s' and '%s')", a->style, v), -1;
        if (!v[0])
            return cli_error("--style: expected a file"), -1;
        a->style = v;
        return 1;
    }
    if (!strcmp(opt, "--set")) {
        if (!(v = cli_value(argc, argv, i)))
            return -1;
        const char *eq = strchr(v, '='), *dot = eq ? memchr(v, '.', (size_t)(eq - v)) : NULL;
        if (!eq || !dot || dot == v || dot + 1 == eq) {
            cli_error("--set %s: expected SECTION.KEY=VALUE", v);
            return -1;
        }
        return add_set(a, v);
    }
    int k = !strcmp(opt, "--fps") ? 0 : !strcmp(opt, "--duration") ? 1 : -1;
    if (k < 0)
        return 0;
    if (!(v = cli_value(argc, argv, i)))
        return -1;
    /* the text given to the scene is made from the parsed number, so it is never cut */
    if (k == 0) {
        int fps;
        if (cli_int(opt, v, 1, CLI_FPS_MAX, &fps) < 0)
            return -1;
        snprintf(a->owned[k], sizeof a->owned[k], "time.fps=%d", fps);
    } else {
        double x;
        if (cli_number(opt, v, &x) < 0)
            return -1;
        if (!(x > 0 && x <= CLI_DURATION_MAX))
            return cli_error("--duration must be in (0, %d] s, not %s", CLI_DURATION_MAX, v), -1;
        snprintf(a->owned[k], sizeof a->owned[k], "time.duration=%.17g", x);
    }
    return add_set(a, a->owned[k]);
}
