/* atomic.h - write a file so that its final name never shows a half-written file:
 * write to "<path>.tmp-XXXXXX" in the same directory (same file system), then rename over
 * the final name (atomic on POSIX). Used by the PNG writer, the frame and video sinks. */
#ifndef MECHANIM_ATOMIC_H
#define MECHANIM_ATOMIC_H

#include <stddef.h>
#include <stdio.h>

/* Longest path (bytes, with the terminating NUL) an AtomicFile accepts. */
#define ATOMIC_PATH_MAX 4096

/* One pending file. A plain value owned by the caller; zero it or let atomic_open fill it. */
typedef struct AtomicFile {
    FILE *fp; /* open for writing on tmp_path (atomic_open), else NULL */
    char final_path[ATOMIC_PATH_MAX];
    char tmp_path[ATOMIC_PATH_MAX + 16]; /* final_path + ".tmp-XXXXXX"; "" if none pending */
} AtomicFile;

/* Create a fresh temp file next to `final_path` (mode 0666 less the umask) and open it as
 * f->fp for binary writing. Returns 0, or a negative errno code with a message naming
 * final_path and strerror, e.g. "cannot write 'out/x.png': No such file or directory".
 * Afterwards call exactly one of atomic_commit or atomic_discard. */
int atomic_open(AtomicFile *f, const char *final_path, char *err, size_t errsz);

/* Like atomic_open but close the new, empty temp file at once and leave f->fp NULL: for
 * writers that open the path themselves (e.g. avio_open on f->tmp_path, which must not
 * outlive atomic_commit or atomic_discard). Returns 0 or a negative errno code. */
int atomic_reserve(AtomicFile *f, const char *final_path, char *err, size_t errsz);

/* Close f->fp if open (a write or close error fails the commit), then rename the temp file
 * onto the final name. On any failure the temp file is removed. Returns 0 or a negative
 * errno code with a message naming the final path. f is left empty either way. */
int atomic_commit(AtomicFile *f, char *err, size_t errsz);

/* Close f->fp if open and remove the temp file. Safe on an empty or zeroed AtomicFile. */
void atomic_discard(AtomicFile *f);

/* Write `len` bytes of `data` to `path` through a temp file and rename. Returns 0 or a
 * negative errno code with a message naming the path. */
int atomic_write_mem(const char *path, const void *data, size_t len, char *err, size_t errsz);

#endif
