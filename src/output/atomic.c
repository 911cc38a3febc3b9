/* atomic.c - temp-file-then-rename writing. Temp names carry the process id and a counter;
 * O_EXCL makes a clash with any existing file impossible (we simply try the next name). */
#include "output/atomic.h"

#include <errno.h>
#include <fcntl.h>     /* open, O_EXCL */
#include <stdatomic.h> /* the temp-name counter, shared by threads */
#include <stdint.h>
#include <string.h>
#include <unistd.h> /* getpid, close, unlink */

static atomic_uint atomic_counter;

/* Write "cannot write '<path>': <strerror(code)>" into err. */
static int fail(char *err, size_t errsz, const char *path, int code)
{
    if (err && errsz)
        snprintf(err, errsz, "cannot write '%s': %s", path, strerror(code));
    return -code;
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

/* Create the temp file with O_EXCL, trying new names on EEXIST. Returns an fd or -errno. */
static int create_temp(AtomicFile *f)
{
    for (int attempt = 0; attempt < 100; attempt++) {
        uint32_t n = (uint32_t)getpid() * 2654435761u + atomic_fetch_add(&atomic_counter, 1);
        char sfx[7];
        suffix6(sfx, n);
        snprintf(f->tmp_path, sizeof f->tmp_path, "%s.tmp-%s", f->final_path, sfx);
        int fd = open(f->tmp_path, O_WRONLY | O_CREAT | O_EXCL, 0666);
        if (fd >= 0)
            return fd;
        if (errno != EEXIST)
            break;
    }
    int code = errno;
    f->tmp_path[0] = '\0';
    return -code;
}

/* Fill in final_path and create the temp file; returns an fd or a negative code. */
static int start(AtomicFile *f, const char *final_path, char *err, size_t errsz)
{
    memset(f, 0, sizeof *f);
    if (strlen(final_path) >= sizeof f->final_path)
        return fail(err, errsz, final_path, ENAMETOOLONG);
    strcpy(f->final_path, final_path);
    int fd = create_temp(f);
    if (fd < 0)
        return fail(err, errsz, final_path, -fd);
    return fd;
}

int atomic_open(AtomicFile *f, const char *final_path, char *err, size_t errsz)
{
    int fd = start(f, final_path, err, errsz);
    if (fd < 0)
        return fd;
    f->fp = fdopen(fd, "wb");
    if (!f->fp) {
        int code = errno;
        close(fd);
        atomic_discard(f);
        return fail(err, errsz, final_path, code);
    }
    return 0;
}

int atomic_reserve(AtomicFile *f, const char *final_path, char *err, size_t errsz)
{
    int fd = start(f, final_path, err, errsz);
    if (fd < 0)
        return fd;
    close(fd);
    return 0;
}

int atomic_commit(AtomicFile *f, char *err, size_t errsz)
{
    int code = 0;
    /* a failed buffered write shows up as a stream error or a failed fclose */
    if (f->fp) {
        if (ferror(f->fp))
            code = EIO;
        if (fclose(f->fp) != 0 && !code)
            code = errno;
        f->fp = NULL;
    }
    if (!code && f->tmp_path[0] && rename(f->tmp_path, f->final_path) != 0)
        code = errno;
    if (code) {
        atomic_discard(f);
        return fail(err, errsz, f->final_path, code);
    }
    f->tmp_path[0] = '\0';
    return 0;
}

void atomic_discard(AtomicFile *f)
{
    if (f->fp) {
        fclose(f->fp);
        f->fp = NULL;
    }
    if (f->tmp_path[0])
        unlink(f->tmp_path);
    f->tmp_path[0] = '\0';
}

int atomic_write_mem(const char *path, const void *data, size_t len, char *err, size_t errsz)
{
    AtomicFile f;
    int rc = atomic_open(&f, path, err, errsz);
    if (rc < 0)
        return rc;
    errno = 0;
    if (len && fwrite(data, 1, len, f.fp) != len) {
        int code = errno ? errno : EIO;
        atomic_discard(&f);
        return fail(err, errsz, path, code);
    }
    return atomic_commit(&f, err, errsz);
}
