/* outfile.c - output paths opened as cp does (see outfile.h). Temp names carry the process id
 * and a counter; O_EXCL makes a clash with any existing file impossible (we simply try the
 * next name). */
#include "output/outfile.h"

#include <errno.h>
#include <fcntl.h>     /* open, O_EXCL */
#include <stdatomic.h> /* the temp-name counter, shared by threads */
#include <stdint.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h> /* getpid, close, unlink, readlink */

#include "output/pending.h"

static atomic_uint outfile_counter;

/* Write "cannot write '<path>': <reason>" into err. */
static int fail(char *err, size_t errsz, const char *path, int code)
{
    const char *why = code == EISDIR ? "it is a directory" : strerror(code);
    if (err && errsz && !strcmp(path, "-"))
        snprintf(err, errsz, "cannot write standard output: %s", why);
    else if (err && errsz)
        snprintf(err, errsz, "cannot write '%s': %s", path, why);
    return -code;
}

/* Copy `path` into out (n bytes) with the symlinks of its last component followed, as far as
 * they exist: the result names the file to write, which may not exist yet. 0 or -errno. */
static int follow_links(const char *path, char *out, size_t n)
{
    if (strlen(path) >= n)
        return -ENAMETOOLONG;
    strcpy(out, path);
    for (int hop = 0;; hop++) {
        struct stat st;
        if (lstat(out, &st) != 0 || !S_ISLNK(st.st_mode))
            return 0;
        if (hop == OUTFILE_MAX_LINKS)
            return -ELOOP;
        char link[OUTFILE_PATH_MAX];
        ssize_t len = readlink(out, link, sizeof link - 1);
        if (len < 0)
            return -errno;
        link[len] = '\0';
        /* a relative link is relative to the directory holding it */
        const char *slash = strrchr(out, '/');
        size_t dir = link[0] == '/' || !slash ? 0 : (size_t)(slash - out) + 1;
        if (dir + (size_t)len >= n)
            return -ENAMETOOLONG;
        memcpy(out + dir, link, (size_t)len + 1);
    }
}

/* The mode for an already resolved target; *keep_mode gets an existing file's bits or -1. */
static int mode_of_target(const char *target, int *keep_mode)
{
    struct stat st;
    *keep_mode = -1;
    if (stat(target, &st) != 0)
        return OUTFILE_REPLACE;
    if (S_ISDIR(st.st_mode))
        return -EISDIR;
    if (!S_ISREG(st.st_mode))
        return OUTFILE_DIRECT;
    *keep_mode = (int)(st.st_mode & 07777);
    return OUTFILE_REPLACE;
}

OutFileMode outfile_mode_of(const char *path)
{
    char target[OUTFILE_PATH_MAX];
    int keep;
    if (!strcmp(path, "-"))
        return OUTFILE_STDOUT;
    if (follow_links(path, target, sizeof target) < 0)
        return OUTFILE_REPLACE;
    return mode_of_target(target, &keep) == OUTFILE_DIRECT ? OUTFILE_DIRECT : OUTFILE_REPLACE;
}

/* Six name characters from a 32-bit number, base 36 (letters and digits only). */
static void suffix6(char out[7], uint32_t v)
{
    static const char digits[] = "0123456789abcdefghijklmnopqrstuvwxyz";
    for (int i = 0; i < 6; i++) {
        out[i] = digits[v % 36];
        v /= 36;
    }
    out[6] = '\0';
}

/* Create the temp file beside f->target with O_EXCL, trying new names on EEXIST, and
 * register it. Returns an fd or -errno. */
static int create_temp(OutFile *f)
{
    for (int attempt = 0; attempt < 100; attempt++) {
        uint32_t n = (uint32_t)getpid() * 2654435761u + atomic_fetch_add(&outfile_counter, 1);
        char sfx[7];
        suffix6(sfx, n);
        snprintf(f->tmp_path, sizeof f->tmp_path, "%s.tmp-%s", f->target, sfx);
        pending_lock(); /* made and registered at once: a signal's clean-up sees it */
        int fd = open(f->tmp_path, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        int code = errno;
        if (fd >= 0)
            f->pending_id = pending_add(f->tmp_path, PENDING_FILE);
        pending_unlock();
        errno = code;
        if (fd >= 0) {
            /* replacing a file keeps its permission bits, as cp does */
            if (f->keep_mode >= 0)
                fchmod(fd, (mode_t)f->keep_mode);
            return fd;
        }
        if (errno != EEXIST)
            break;
    }
    int code = errno;
    f->tmp_path[0] = '\0';
    return -code;
}

/* Fill in f, resolve the target and, in REPLACE mode, create the temp file. Returns the fd to
 * write (REPLACE and DIRECT; DIRECT only when `open_direct`), 1 for stdout, or a negative
 * code with the message written. */
static int start(OutFile *f, const char *path, int open_direct, char *err, size_t errsz)
{
    memset(f, 0, sizeof *f);
    if (strlen(path) >= sizeof f->path)
        return fail(err, errsz, path, ENAMETOOLONG);
    strcpy(f->path, path);
    if (!strcmp(path, "-")) {
        f->mode = OUTFILE_STDOUT;
        return 1;
    }
    int rc = follow_links(path, f->target, sizeof f->target);
    if (rc >= 0)
        rc = mode_of_target(f->target, &f->keep_mode);
    if (rc < 0)
        return fail(err, errsz, path, -rc);
    f->mode = (OutFileMode)rc;
    if (f->mode == OUTFILE_REPLACE)
        rc = create_temp(f);
    else if (open_direct && (rc = open(f->target, O_WRONLY | O_NOCTTY | O_CLOEXEC)) < 0)
        rc = -errno;
    else if (!open_direct)
        rc = 0;
    return rc < 0 ? fail(err, errsz, path, -rc) : rc;
}

int outfile_open(OutFile *f, const char *path, char *err, size_t errsz)
{
    int fd = start(f, path, 1, err, errsz);
    if (fd < 0)
        return fd;
    f->fp = f->mode == OUTFILE_STDOUT ? stdout : fdopen(fd, "wb");
    if (!f->fp) {
        int code = errno;
        close(fd);
        outfile_discard(f);
        return fail(err, errsz, path, code);
    }
    return 0;
}

int outfile_reserve(OutFile *f, const char *path, char *err, size_t errsz)
{
    int fd = start(f, path, 0, err, errsz);
    if (fd < 0)
        return fd;
    if (f->mode == OUTFILE_REPLACE)
        close(fd);
    return 0;
}

void outfile_url(const OutFile *f, char *url, size_t n)
{
    if (f->mode == OUTFILE_STDOUT)
        snprintf(url, n, "pipe:1");
    else
        snprintf(url, n, "file:%s", f->mode == OUTFILE_REPLACE ? f->tmp_path : f->target);
}

int outfile_commit(OutFile *f, char *err, size_t errsz)
{
    int code = 0;
    /* a failed buffered write is retried by fflush, which then names the cause */
    if (f->fp) {
        errno = 0;
        if (fflush(f->fp) != 0)
            code = errno ? errno : EIO;
        else if (ferror(f->fp))
            code = EIO;
        if (f->mode != OUTFILE_STDOUT && fclose(f->fp) != 0 && !code)
            code = errno;
        f->fp = NULL;
    }
    if (!code && f->tmp_path[0]) {
        pending_lock();
        if (rename(f->tmp_path, f->target) != 0)
            code = errno;
        pending_unlock();
    }
    if (code) {
        outfile_discard(f);
        return fail(err, errsz, f->path, code);
    }
    pending_forget(f->pending_id);
    f->pending_id = 0;
    f->tmp_path[0] = '\0';
    return 0;
}

void outfile_discard(OutFile *f)
{
    if (f->fp && f->mode != OUTFILE_STDOUT)
        fclose(f->fp);
    f->fp = NULL;
    if (f->tmp_path[0])
        unlink(f->tmp_path);
    pending_forget(f->pending_id);
    f->pending_id = 0;
    f->tmp_path[0] = '\0';
}

int outfile_write_mem(const char *path, const void *data, size_t len, char *err, size_t errsz)
{
    OutFile f;
    int rc = outfile_open(&f, path, err, errsz);
    if (rc < 0)
        return rc;
    errno = 0;
    if (len && fwrite(data, 1, len, f.fp) != len) {
        int code = errno ? errno : EIO;
        outfile_discard(&f);
        return fail(err, errsz, path, code);
    }
    return outfile_commit(&f, err, errsz);
}
