/* outfile.h - open an output path for writing the way cp and ffmpeg do, so that its name
 * never shows a half-written file and nothing but the output is ever replaced:
 * - a regular file (or a new name) is written to "<path>.tmp-XXXXXX" beside it and renamed
 *   over it on commit (atomic on POSIX; an existing file keeps its permission bits);
 * - a symlink is written through: the chain is followed to its target (which may not exist
 *   yet), and the temp file goes beside the target;
 * - a device node, FIFO or socket is written directly: no temp file, no rename;
 * - "-" is standard output.
 * Temp files are registered with output/pending.h, so a signal can remove them. */
#ifndef MECHANIM_OUTFILE_H
#define MECHANIM_OUTFILE_H

#include <stddef.h>
#include <stdio.h>

/* Longest path (bytes, with the terminating NUL) an OutFile accepts. */
#define OUTFILE_PATH_MAX 4096
/* Longest chain of symlinks followed (as Linux's own limit). */
#define OUTFILE_MAX_LINKS 40

/* How an OutFile reaches its target. */
typedef enum OutFileMode {
    OUTFILE_REPLACE, /* temp file beside the target, renamed over it on commit */
    OUTFILE_DIRECT,  /* a device node or FIFO, opened and written in place */
    OUTFILE_STDOUT   /* the path "-": the process's standard output */
} OutFileMode;

/* One pending output. A plain value owned by the caller; outfile_open fills it. */
typedef struct OutFile {
    FILE *fp; /* open for writing (outfile_open), else NULL */
    OutFileMode mode;
    char path[OUTFILE_PATH_MAX];          /* the path as given, for messages */
    char target[OUTFILE_PATH_MAX];        /* the file written: path with its symlinks followed */
    char tmp_path[OUTFILE_PATH_MAX + 16]; /* REPLACE: target + ".tmp-XXXXXX"; else "" */
    int pending_id;                       /* the temp file's entry in output/pending.h, 0 if none */
    int keep_mode; /* REPLACE over an existing file: its permission bits, else -1 */
} OutFile;

/* The mode `path` would be written in, without opening anything: OUTFILE_STDOUT for "-",
 * OUTFILE_DIRECT when the path (its symlinks followed) names an existing file that is not a
 * regular file or a directory, OUTFILE_REPLACE otherwise. */
OutFileMode outfile_mode_of(const char *path);

/* Open `path` for binary writing as f->fp (see the modes above). Returns 0, or a negative
 * errno code with a message naming the path, e.g. "cannot write 'out/x.png': No such file or
 * directory" or "cannot write 'd.png': it is a directory". Afterwards call exactly one of
 * outfile_commit or outfile_discard. */
int outfile_open(OutFile *f, const char *path, char *err, size_t errsz);

/* Like outfile_open but leave f->fp NULL, for writers that open the file themselves
 * (avio_open on outfile_url(f)); in REPLACE mode the new, empty temp file is made here.
 * Returns 0 or a negative errno code. */
int outfile_reserve(OutFile *f, const char *path, char *err, size_t errsz);

/* Write into url (n bytes) the URL an FFmpeg writer opens for a reserved f: "file:<temp>",
 * "file:<target>" or "pipe:1". */
void outfile_url(const OutFile *f, char *url, size_t n);

/* Flush and close f->fp (a write error fails the commit, named by its errno: "No space left
 * on device"), then in REPLACE mode rename the temp file over the target. On failure a temp
 * file is removed. Standard output is flushed, not closed. Returns 0 or a negative errno
 * code with a message naming the path. f is left empty either way. */
int outfile_commit(OutFile *f, char *err, size_t errsz);

/* Close f->fp if open and remove the temp file (a device or stdout is only left as it is).
 * Safe on an empty or zeroed OutFile. */
void outfile_discard(OutFile *f);

/* Write `len` bytes of `data` to `path` as outfile_open and outfile_commit do. Returns 0 or a
 * negative errno code with a message naming the path. */
int outfile_write_mem(const char *path, const void *data, size_t len, char *err, size_t errsz);

#endif
