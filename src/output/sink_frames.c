/* sink_frames.c - a numbered PNG sequence: "dir/" -> dir/frame_00000.png, ..., or a pattern
 * "dir/name_%05d.png". The frames are written into a hidden directory "dir/.mechanim-XXXXXX"
 * (so on the same file system) and renamed into dir on finish, under the pending lock, so a
 * signal or a failure leaves all frames or none. To a stream ("-", a FIFO, a device) the
 * frames go one PNG file after another. Numbering starts at SinkOptions.first_frame. */
#include <ctype.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "output/outfile.h"
#include "output/pending.h"
#include "output/sink.h"

typedef struct FramesSink {
    char *pattern;         /* validated printf pattern with exactly one %d-style conversion */
    char *dir;             /* the directory the frames go to */
    char *hidden;          /* the hidden directory inside dir the frames are written to first */
    char *hidden_pattern;  /* hidden + "/" + the pattern's file name */
    int dir_id, hidden_id; /* their entries in output/pending.h (dir_id when open made dir) */
    int created_dir;       /* 1 when open created dir (abort then removes it if empty) */
    OutFile *stream;       /* a stream target: every frame is appended to it; else NULL */
    int width, height;
    PngText *text; /* owned copy */
    int n_text;
    int count; /* frames written so far */
    int first; /* number of the first frame written (SinkOptions.first_frame) */
} FramesSink;

static void frames_free(FramesSink *s)
{
    if (!s)
        return;
    if (s->stream)
        outfile_discard(s->stream);
    pending_forget(s->hidden_id);
    pending_forget(s->dir_id);
    free(s->stream);
    free(s->pattern);
    free(s->dir);
    free(s->hidden);
    free(s->hidden_pattern);
    free(s->text);
    free(s);
}

/* 1 when pattern has exactly one "%[0][width]d" after its last '/', "%%" elsewhere allowed
 * and no other conversion (the pattern is later handed to snprintf). */
static int pattern_is_valid(const char *pattern)
{
    const char *slash = strrchr(pattern, '/');
    int conversions = 0;
    for (const char *p = pattern; *p; p++) {
        if (*p != '%')
            continue;
        if (p[1] == '%') {
            p++;
            continue;
        }
        const char *q = p + 1;
        while (isdigit((unsigned char)*q) && q - p < 4)
            q++;
        if (*q != 'd' || (slash && p < slash))
            return 0;
        conversions++;
        p = q;
    }
    return conversions == 1;
}

/* mkdir -p: create every missing directory of `dir`. Sets *created when the last one was
 * made here. Returns 0 or -errno. */
static int make_dirs(char *dir, int *created)
{
    struct stat st;
    *created = 0;
    if (stat(dir, &st) == 0)
        return S_ISDIR(st.st_mode) ? 0 : -ENOTDIR;
    for (char *p = dir + 1; *p; p++) {
        if (*p != '/')
            continue;
        *p = '\0';
        int rc = mkdir(dir, 0777);
        *p = '/';
        if (rc != 0 && errno != EEXIST)
            return -errno;
    }
    if (mkdir(dir, 0777) != 0)
        return -errno;
    *created = 1;
    return 0;
}

/* Derive s->dir and s->pattern from the output path. Returns 0, -EINVAL or -ENOMEM. */
static int frames_parse_path(FramesSink *s, const char *path)
{
    if (strchr(path, '%')) {
        if (!pattern_is_valid(path))
            return -EINVAL;
        const char *slash = strrchr(path, '/');
        s->pattern = strdup(path);
        s->dir = slash ? strndup(path, (size_t)(slash - path) + (slash == path)) : strdup(".");
    } else {
        size_t n = strlen(path);
        while (n > 1 && path[n - 1] == '/')
            n--;
        s->dir = strndup(path, n);
        s->pattern = s->dir ? malloc(n + 20) : NULL;
        if (s->pattern)
            snprintf(s->pattern, n + 20, "%s/frame_%%05d.png", s->dir);
    }
    return s->pattern && s->dir ? 0 : -ENOMEM;
}

/* Make the target directory (registered when made here) and the hidden one inside it. */
static int frames_make_dirs(FramesSink *s, char *err, size_t errsz)
{
    pending_lock(); /* each directory made and registered at once (see pending.h) */
    int rc = make_dirs(s->dir, &s->created_dir);
    if (rc >= 0 && s->created_dir)
        s->dir_id = pending_add(s->dir, PENDING_DIR);
    pending_unlock();
    if (rc < 0) {
        snprintf(err, errsz, "cannot create directory '%s': %s", s->dir, strerror(-rc));
        return rc;
    }
    const char *name = strrchr(s->pattern, '/');
    name = name ? name + 1 : s->pattern;
    size_t n = strlen(s->dir) + 24, m = n + strlen(name) + 2;
    s->hidden = malloc(n);
    s->hidden_pattern = malloc(m);
    if (!s->hidden || !s->hidden_pattern) {
        snprintf(err, errsz, "out of memory opening '%s'", s->pattern);
        return -ENOMEM;
    }
    snprintf(s->hidden, n, "%s/.mechanim-XXXXXX", s->dir);
    pending_lock();
    char *made = mkdtemp(s->hidden);
    rc = made ? 0 : -errno;
    if (made)
        s->hidden_id = pending_add(s->hidden, PENDING_DIR);
    pending_unlock();
    if (!made) {
        snprintf(err, errsz, "cannot write frames into '%s': %s", s->dir, strerror(-rc));
        s->hidden[0] = '\0';
        return rc;
    }
    snprintf(s->hidden_pattern, m, "%s/%s", s->hidden, name);
    return 0;
}

/* The stream target of a frames path, or 0 when it is a directory or pattern. */
static int frames_open_stream(FramesSink *s, const char *path, char *err, size_t errsz)
{
    if (!(s->stream = malloc(sizeof *s->stream)) || !(s->pattern = strdup(path))) {
        snprintf(err, errsz, "out of memory opening '%s'", path);
        return -ENOMEM;
    }
    int rc = outfile_open(s->stream, path, err, errsz);
    if (rc < 0) {
        free(s->stream);
        s->stream = NULL;
    }
    return rc;
}

/* Open the sink's files: a stream, or the directories of a sequence. */
static int frames_open_files(FramesSink *s, const char *path, char *err, size_t errsz)
{
    if (outfile_mode_of(path) != OUTFILE_REPLACE)
        return frames_open_stream(s, path, err, errsz);
    int rc = frames_parse_path(s, path);
    if (rc == -EINVAL)
        snprintf(err, errsz,
                 "bad frame pattern '%s': use one %%d conversion such as %%05d in the file name",
                 path);
    else if (rc < 0)
        snprintf(err, errsz, "out of memory opening '%s'", path);
    return rc < 0 ? rc : frames_make_dirs(s, err, errsz);
}

static void frames_abort(void *state);

static int frames_open(void **state, const char *path, const SinkOptions *opt, char *err,
                       size_t errsz)
{
    *state = NULL;
    if (opt->width <= 0 || opt->height <= 0) {
        snprintf(err, errsz, "invalid frame size %dx%d for '%s'", opt->width, opt->height, path);
        return -EINVAL;
    }
    FramesSink *s = calloc(1, sizeof *s);
    if (!s || sink_text_copy(&s->text, opt->text, opt->n_text) < 0) {
        free(s);
        snprintf(err, errsz, "out of memory opening '%s'", path);
        return -ENOMEM;
    }
    int rc = frames_open_files(s, path, err, errsz);
    if (rc < 0) {
        frames_abort(s);
        return rc;
    }
    s->n_text = opt->text ? opt->n_text : 0;
    s->width = opt->width;
    s->first = opt->first_frame;
    s->height = opt->height;
    *state = s;
    return 0;
}

/* Append one encoded frame to the stream. */
static int frames_write_stream(FramesSink *s, const Image *frame, const PngWriteOptions *po,
                               char *err, size_t errsz)
{
    unsigned char *png;
    size_t len;
    int rc = pngio_write_mem(frame, po, &png, &len);
    if (rc < 0) {
        snprintf(err, errsz, "cannot encode PNG for '%s': %s", s->stream->path, strerror(-rc));
        return rc;
    }
    if (fwrite(png, 1, len, s->stream->fp) != len) {
        rc = -(errno ? errno : EIO);
        snprintf(err, errsz, "cannot write '%s': %s", s->stream->path, strerror(-rc));
    }
    free(png);
    return rc;
}

static int frames_write(void *state, const Image *frame, char *err, size_t errsz)
{
    FramesSink *s = state;
    char name[4200];
    if (frame->width != s->width || frame->height != s->height) {
        snprintf(err, errsz, "frame is %dx%d, '%s' was opened for %dx%d", frame->width,
                 frame->height, s->pattern, s->width, s->height);
        return -EINVAL;
    }
    PngWriteOptions po = {.text = s->text, .n_text = s->n_text};
    int rc;
    if (s->stream) {
        rc = frames_write_stream(s, frame, &po, err, errsz);
    } else {
        snprintf(name, sizeof name, s->hidden_pattern, s->first + s->count);
        rc = pngio_write_file(name, frame, &po, err, errsz);
    }
    if (rc == 0)
        s->count++;
    return rc;
}

/* Rename every frame from the hidden directory into place and remove it; if one cannot be
 * moved, move the ones already moved back, so that the directory shows all frames or none.
 * With the pending lock held, so a signal's clean-up sees the hidden directory whole. */
static int frames_move_into_place(FramesSink *s, char *err, size_t errsz)
{
    char from[4200], to[4200];
    int rc = 0, k;
    pending_lock();
    for (k = s->first; k < s->first + s->count; k++) {
        snprintf(from, sizeof from, s->hidden_pattern, k);
        snprintf(to, sizeof to, s->pattern, k);
        if (rename(from, to) != 0) {
            rc = -errno;
            snprintf(err, errsz, "cannot write '%s': %s", to, strerror(-rc));
            break;
        }
    }
    while (rc < 0 && --k >= s->first) {
        snprintf(from, sizeof from, s->hidden_pattern, k);
        snprintf(to, sizeof to, s->pattern, k);
        rename(to, from);
    }
    if (rc == 0)
        rmdir(s->hidden);
    pending_unlock();
    return rc;
}

static int frames_finish(void *state, char *err, size_t errsz)
{
    FramesSink *s = state;
    int rc = 0;
    if (s->count == 0) {
        snprintf(err, errsz, "no frame was written to '%s'", s->pattern);
        rc = -EINVAL;
    } else if (s->stream) {
        rc = outfile_commit(s->stream, err, errsz);
        free(s->stream);
        s->stream = NULL;
    } else {
        rc = frames_move_into_place(s, err, errsz);
    }
    if (rc < 0) {
        frames_abort(s);
        return rc;
    }
    frames_free(s);
    return 0;
}

static void frames_abort(void *state)
{
    FramesSink *s = state;
    char name[4200];
    /* the hidden directory holds only this sink's frames (and their temp files, which
     * pngio removes itself) */
    for (int k = 0; s->hidden && s->hidden[0] && k < s->count; k++) {
        snprintf(name, sizeof name, s->hidden_pattern, s->first + k);
        unlink(name);
    }
    if (s->hidden && s->hidden[0])
        rmdir(s->hidden);
    /* fails, harmlessly, when other files are in it */
    if (s->created_dir)
        rmdir(s->dir);
    frames_free(s);
}

const SinkClass sink_frames = {
    .name = "frames",
    .ext = "/",
    .open = frames_open,
    .write = frames_write,
    .finish = frames_finish,
    .abort = frames_abort,
};
