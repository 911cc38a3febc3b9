/* pending.h - the temporary outputs a process has under way (temp files, hidden frame
 * directories, directories made for them), so that a signal can remove them all before the
 * process exits. Every function is thread-safe; a commit that must not be seen half done by
 * the clean-up (a rename, moving a frame directory into place) holds pending_lock around it,
 * and so does the making of an output: made and registered under the lock, it is either
 * there before the clean-up runs (and removed by it) or never made. */
#ifndef MECHANIM_PENDING_H
#define MECHANIM_PENDING_H

/* What the clean-up does with an entry. */
typedef enum PendingKind {
    PENDING_FILE, /* unlink the path */
    PENDING_DIR   /* unlink every file directly inside, then remove the directory */
} PendingKind;

/* Remember `path` (copied) for the clean-up; the caller holds pending_lock and has just made
 * the output. Returns an id > 0 for pending_forget, or -ENOMEM (the output then goes on,
 * unprotected against signals). */
int pending_add(const char *path, PendingKind kind);

/* Forget entry `id` (the output was committed or removed). Ignores ids <= 0. */
void pending_forget(int id);

/* Hold off the clean-up while an output is made or a commit moves outputs into place. Not
 * recursive; never call pending_forget while holding it. */
void pending_lock(void);
void pending_unlock(void);

/* Remove every remembered output, newest first (a hidden directory goes before the
 * directory made for it), for a process about to _exit on a signal. Takes the lock and keeps
 * it, so no other thread commits or starts an output afterwards. Not for signal handlers:
 * call it from an ordinary thread (the CLI's signal-watching thread). */
void pending_remove_all_and_hold(void);

#endif
