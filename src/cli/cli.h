/* cli.h - what the subcommands of the mechanim program share: option parsing helpers and the
 * scene options common to render, sim and check. Only the CLI prints and exits. */
#ifndef MECHANIM_CLI_H
#define MECHANIM_CLI_H

#include <stddef.h>

#include "scene/scene.h" /* Scene, scene_load_with (cli_scene_load) */

#define CLI_MAX_SETS 64

/* Exit statuses. */
enum { EXIT_OK = 0, EXIT_DIFFERENT = 1, EXIT_ERROR = 2 };

/* The text of a macro's value: CLI_STR(SINK_DEFAULT_CRF_MP4) is "18". For defaults and limits in
 * option tables, so the help shows the constant the code uses. */
#define CLI_STR(x) CLI_STR_(x)
#define CLI_STR_(x) #x

/* Limits of the option values the CLI parses itself (cli_size, --fps, --duration). */
#define CLI_SIZE_MIN 16       /* px, each side of --size */
#define CLI_SIZE_MAX 16384    /* px */
#define CLI_FPS_MAX 240       /* frames per second, --fps 1..CLI_FPS_MAX */
#define CLI_DURATION_MAX 3600 /* s, --duration in (0, CLI_DURATION_MAX] */

/* One option of a subcommand, as data: the command's parser finds options through it
 * (cli_option_find) and --help prints it (cli_help), so neither can drift from the other, and
 * a man page can be generated from the same tables. */
typedef struct CliOption {
    const char *name;  /* "--size", "-o" */
    const char *alias; /* another spelling ("-h" for --help), or NULL */
    const char *value; /* the value's name ("WxH"), or NULL for a flag */
    const char *help;  /* what it does (cli_help wraps it) */
    const char *def;   /* the default, as text made from the constant the code uses, or NULL */
    int repeat;        /* 1: may be given more than once */
    int id;            /* the command's number for it, or CLI_OPT_HELP / CLI_OPT_SCENE */
} CliOption;

/* Option ids every command shares. Commands number their own from 1. */
enum {
    CLI_OPT_HELP = -1, /* --help, -h: print the command's help, exit 0 */
    CLI_OPT_SCENE = -2 /* --set, --fps, --duration: handled by cli_scene_option */
};

/* A subcommand's usage: `mechanim NAME OPERANDS [options]`, a text, then its options. */
typedef struct CliCommand {
    const char *name;     /* "render" */
    const char *operands; /* "SCENE", "[SCENE...]", "FILE.png..." */
    const char *about;    /* paragraphs between the usage and the options, each line ending in
                             a newline; may be NULL */
    const CliOption *options;
    int n_options;
} CliCommand;

/* The entry of --help and -h, for every command's table. */
#define CLI_OPTION_HELP                                                                            \
    {                                                                                              \
        "--help", "-h", NULL, "print this help and exit", NULL, 0, CLI_OPT_HELP                    \
    }

/* The scene options (cli_scene_option), for the tables of render, sim and check. */
// clang-format off
#define CLI_SCENE_OPTIONS                                                                          \
    {"--set", NULL, "SECTION.KEY=VALUE",                                                           \
     "override key KEY of section [SECTION] (e.g. system.GM=2, family.fan.alpha=30*deg)",          \
     NULL, 1, CLI_OPT_SCENE},                                                                      \
    {"--fps", NULL, "N",                                                                           \
     "video frame rate, a whole number from 1 to " CLI_STR(CLI_FPS_MAX) " (sets [time] fps)",      \
     "the scene's", 0, CLI_OPT_SCENE},                                                             \
    {"--duration", NULL, "SECONDS",                                                                \
     "length of the motion, over 0 and at most " CLI_STR(CLI_DURATION_MAX) " s (sets [time] "     \
     "duration; the holds come on top)",                                                          \
     "the scene's", 0, CLI_OPT_SCENE}

/* --style FILE (cli_scene_option), for the tables of the commands that draw a figure: render,
 * check and lint (sim's numbers do not depend on it). */
#define CLI_STYLE_OPTION                                                                           \
    {"--style", NULL, "FILE",                                                                      \
     "a style file (theme, font, sizes, palette, line widths) over the one the scene's [scene] "  \
     "style names, under the scene's own keys and --set",                                         \
     "the scene's [scene] style, if any", 0, CLI_OPT_SCENE}
// clang-format on

/* The option of `c` spelt `arg` (its name or alias, the whole argument), or NULL. */
const CliOption *cli_option_find(const CliCommand *c, const char *arg);

/* Print the help of `c` on standard output: the usage line (options in table order, wrapped),
 * the about text, then one entry per option with its help and default, wrapped at 96 columns. */
void cli_help(const CliCommand *c);

/* Options that load a scene: --set KEY=VALUE (repeatable), --fps, --duration, --style. */
typedef struct SceneArgs {
    const char *sets[CLI_MAX_SETS];
    int n_sets;
    char owned[2][64]; /* texts made for --fps and --duration (from the parsed number) */
    const char *style; /* --style FILE, or NULL */
} SceneArgs;

/* Print "mechanim: <message>" on stderr. */
void cli_error(const char *fmt, ...);

/* A PipelineWarnFn: prints "mechanim: warning: <scene path>: <message>" on stderr; user is the
 * scene's path (const char *). */
void cli_warn(void *scene_path, const char *message);

/* If argv[*i] is a scene option (consuming its value), handle it and return 1; return 0 when
 * it is not one; -1 on a bad value (message printed). */
int cli_scene_option(SceneArgs *a, int argc, char **argv, int *i);

/* Load scene `path` with the scene options a (scene_load_with). 0 or a negative code with
 * the message in err. */
int cli_scene_load(Scene **s, const char *path, const SceneArgs *a, char *err, size_t errsz);

/* The value of option argv[*i] (next argument), or NULL with a message when missing. */
const char *cli_value(int argc, char **argv, int *i);

/* Parse "WxH". Returns 0 or -1 (message printed). */
int cli_size(const char *opt, const char *s, int *w, int *h);
/* Parse a number option: a finite decimal number, the whole text. Returns 0 or -1 (message
 * printed). */
int cli_number(const char *opt, const char *s, double *v);
/* Parse a whole decimal integer option in [min, max], with overflow checks: "--crf: '99x' is not
 * a whole number", "--crf: 99 is out of range [1, 63]". Returns 0 or -1 (message printed). */
int cli_int(const char *opt, const char *s, long min, long max, int *v);
/* The same for a text that is part of an option's value (the A of --frames A:B); `text` is the
 * whole value for messages. Returns 0 or -1 (message printed). */
int cli_int_part(const char *opt, const char *text, const char *s, long min, long max, int *v);

/* Start the thread that removes every temporary output on SIGINT, SIGTERM or SIGHUP and
 * exits 128 + the signal. Call first in main, before any other thread starts. 0 or -1. */
int cli_signals_start(void);

/* Flush standard output and report a write error on it ("cannot write standard output: No
 * space left on device"). Returns 0, or -1 with the message printed. */
int cli_stdout_close(void);

/* The subcommands' usage and option tables (in cmd_*.c), which their parsers and --help use. */
extern const CliCommand cmd_render_spec;
extern const CliCommand cmd_sim_spec;
extern const CliCommand cmd_check_spec;
extern const CliCommand cmd_hash_spec;
extern const CliCommand cmd_list_spec;
extern const CliCommand cmd_eom_spec;
extern const CliCommand cmd_lint_spec;

/* The subcommands: each gets argv after the subcommand name (argv[0] is the subcommand). */
int cmd_render(int argc, char **argv);
int cmd_sim(int argc, char **argv);
int cmd_check(int argc, char **argv);
int cmd_hash(int argc, char **argv);
int cmd_list(int argc, char **argv);
int cmd_eom(int argc, char **argv);
int cmd_lint(int argc, char **argv);

#endif
