/* cli.h - what the subcommands of the mechanim program share: option parsing helpers and the
 * scene options common to render, sim and check. Only the CLI prints and exits. */
#ifndef MECHANIM_CLI_H
#define MECHANIM_CLI_H

#define CLI_MAX_SETS 64

/* Exit statuses. */
enum { EXIT_OK = 0, EXIT_DIFFERENT = 1, EXIT_ERROR = 2 };

/* Options that load a scene: --set KEY=VALUE (repeatable), --fps, --duration. */
typedef struct SceneArgs {
    const char *sets[CLI_MAX_SETS];
    int n_sets;
    char owned[2][64]; /* texts made for --fps and --duration (from the parsed number) */
} SceneArgs;

/* Print "mechanim: <message>" on stderr. */
void cli_error(const char *fmt, ...);

/* If argv[*i] is a scene option (consuming its value), handle it and return 1; return 0 when
 * it is not one; -1 on a bad value (message printed). */
int cli_scene_option(SceneArgs *a, int argc, char **argv, int *i);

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

/* The subcommands: each gets argv after the subcommand name (argv[0] is the subcommand). */
int cmd_render(int argc, char **argv);
int cmd_sim(int argc, char **argv);
int cmd_check(int argc, char **argv);
int cmd_hash(int argc, char **argv);
int cmd_list(int argc, char **argv);
int cmd_eom(int argc, char **argv);

#endif
