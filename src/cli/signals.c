/* signals.c - Ctrl-C and kill leave no temporary output behind: SIGINT, SIGTERM and SIGHUP
 * are blocked in every thread and taken by one watcher thread (sigwait), which removes every
 * pending output (output/pending.h) and exits with 128 + the signal number, as a shell
 * reports a process killed by it. A signal ignored when the program started stays ignored
 * (nohup, a background job of a non-interactive shell). */
#include "cli/cli.h"
#include "output/pending.h"

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

static sigset_t watched;

static void *watch(void *arg)
{
    (void)arg;
    int sig;
    if (sigwait(&watched, &sig) != 0)
        return NULL;
    pending_remove_all_and_hold();
    _exit(128 + sig);
}

int cli_signals_start(void)
{
    static const int sigs[] = {SIGINT, SIGTERM, SIGHUP};
    sigemptyset(&watched);
    for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++) {
        struct sigaction old;
        if (sigaction(sigs[i], NULL, &old) == 0 && old.sa_handler != SIG_IGN)
            sigaddset(&watched, sigs[i]);
    }
    /* before any other thread exists, so that every thread inherits the mask */
    if (pthread_sigmask(SIG_BLOCK, &watched, NULL) != 0)
        return -1;
    pthread_attr_t attr;
    pthread_t thread;
    pthread_attr_init(&attr);
    pthread_attr_setdetachstate(&attr, PTHREAD_CREATE_DETACHED);
    pthread_attr_setstacksize(&attr, 64 * 1024);
    int rc = pthread_create(&thread, &attr, watch, NULL);
    pthread_attr_destroy(&attr);
    if (rc != 0) {
        pthread_sigmask(SIG_UNBLOCK, &watched, NULL);
        return -1;
    }
    return 0;
}
