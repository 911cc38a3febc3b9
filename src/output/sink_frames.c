/* sink_frames.c - a numbered PNG sequence: "dir/" -> dir/frame_00000.png, ..., or a pattern
 * "dir/name_%05d.png". Each frame is written to a temp name and renamed, so no file is ever
 * half-written; abort deletes the frames this run wrote. Numbering starts at 0. */
#include <ctype.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "output/sink.h"

typedef struct FramesSink {
    char *pattern;   /* validated printf pattern with exactly one %d-style conversion */
    char *dir;       /* the directory the frames go to */
    int created_dir; /* 1 when open created dir (abort then removes it if empty) */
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
    free(s->pattern);
    free(s->dir);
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

static int frames_open(void **state, const char *path, const SinkOptions *opt, char *err,
                       size_t errsz)
{
    *state = NULL;
    if (opt->width <= 0 || opt->height <= 0) {
        snprintf(err, errsz, "invalid frame size %dx%d for '%s'", opt->width, opt->height, path);
        return -EINVAL;
    }
    FramesSink *s = calloc(1, sizeof *s);
    int rc = s ? frames_parse_path(s, path) : -ENOMEM;
    if (rc == 0)
        rc = sink_text_copy(&s->text, opt->text, opt->n_text);
    if (rc == 0 && (rc = make_dirs(s->dir, &s->created_dir)) < 0) {
        snprintf(err, errsz, "cannot create directory '%s': %s", s->dir, strerror(-rc));
    } else if (rc == -EINVAL) {
        snprintf(err, errsz,
                 "bad frame pattern '%s': use one %%d conversion such as %%05d "
                 "in the file name",
                 path);
    } else if (rc < 0) {
        snprintf(err, errsz, "out of memory opening '%s'", path);
    }
    if (rc < 0) {
        frames_free(s);
        return rc;
    }
    s->n_text = opt->text ? opt->n_text : 0;
    s->width = opt->width;
    s->first = opt->first_frame;
    s->height = opt->height;
    *state = s;
    return 0;
}

/* The file name of frame k (pattern validated in open). */
static void frame_name(const FramesSink *s, int k, char *out, size_t outsz)
{
    snprintf(out, outsz, s->pattern, k);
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
    frame_name(s, s->first + s->count, name, sizeof name);
    PngWriteOptions po = {.text = s->text, .n_text = s->n_text};
    int rc = pngio_write_file(name, frame, &po, err, errsz);
    if (rc == 0)
        s->count++;
    return rc;
}

static int frames_finish(void *state, char *err, size_t errsz)
{
    FramesSink *s = state;
    int rc = 0;
    if (s->count == 0) {
        snprintf(err, errsz, "no frame was written to '%s'", s->pattern);
        rc = -EINVAL;
    }
    frames_free(s);
    return rc;
}

static void frames_abort(void *state)
{
    FramesSink *s = state;
    char name[4200];
    for (int k = 0; k < s->count; k++) {
        frame_name(s, s->first + k, name, sizeof name);
        unlink(name);
    }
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
