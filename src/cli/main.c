/* main.c - the mechanim program: git-style subcommands (render, sim, check, hash, list). */
#include "cli/cli.h"
#include "core/version.h"

#include <stdio.h>
#include <string.h>

static const char usage[] =
    "usage: mechanim <command> [options]\n"
    "\n"
    "Headless renderer for classical-mechanics lecture figures and animations.\n"
    "\n"
    "commands:\n"
    "  render SCENE   render a scene to PNG, a frame sequence, MP4, WebM or GIF\n"
    "  sim SCENE      write the simulated trajectory as CSV\n"
    "  check [SCENE]  compare renders with the golden baselines (tests/golden)\n"
    "  hash FILE.png  print the pixel digest of PNG files\n"
    "  list [SYSTEM]  list the systems, their parameters, and the shipped scenes\n"
    "  eom SCENE      print the equations of motion derived from a [lagrangian] section\n"
    "  lint SCENE...  check each scene's layout: collisions, clipping, text size, colours\n"
    "\n"
    "Run 'mechanim <command> --help' for a command's options; 'mechanim --version'.\n"
    "Exit status: 0 success, 1 check found a difference or lint a fault, 2 bad input or another\n"
    "error.\n";

int main(int argc, char **argv)
{
    static const struct {
        const char *name;
        int (*run)(int, char **);
    } cmds[] = {{"render", cmd_render}, {"sim", cmd_sim}, {"check", cmd_check}, {"hash", cmd_hash},
                {"list", cmd_list},     {"eom", cmd_eom}, {"lint", cmd_lint}};
    if (argc < 2 || !strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) {
        fputs(usage, argc < 2 ? stderr : stdout);
        return argc < 2 || cli_stdout_close() < 0 ? EXIT_ERROR : EXIT_OK;
    }
    if (!strcmp(argv[1], "--version")) {
#ifdef HAVE_OSMESA
        printf("mechanim %s (GL backends: osmesa egl)\n", MECHANIM_VERSION);
#else
        printf("mechanim %s (GL backends: egl)\n", MECHANIM_VERSION);
#endif
        return cli_stdout_close() < 0 ? EXIT_ERROR : EXIT_OK;
    }
    if (cli_signals_start() < 0)
        cli_error("warning: cannot watch for signals: temporary files may stay after Ctrl-C");
    for (size_t i = 0; i < sizeof cmds / sizeof cmds[0]; i++) {
        if (strcmp(argv[1], cmds[i].name))
            continue;
        int rc = cmds[i].run(argc - 1, argv + 1);
        /* a command that failed has said why; one that succeeded may still not have been
         * able to write its output */
        return rc == EXIT_OK && cli_stdout_close() < 0 ? EXIT_ERROR : rc;
    }
    cli_error("unknown command '%s' (see 'mechanim --help')", argv[1]);
    return EXIT_ERROR;
}
