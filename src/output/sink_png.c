/* sink_png.c - the single-still sink: exactly one frame, encoded when written, put in place
 * (temp file + rename) on finish. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "output/outfile.h"
#include "output/sink.h"

typedef struct PngSink {
    char *path;
    int width, height;
    PngText *text; /* owned copy */
    int n_text;
    unsigned char *png; /* the encoded frame, NULL until written */
    size_t len;
} PngSink;

static void png_sink_free(PngSink *s)
{
    if (!s)
        return;
    free(s->path);
    free(s->text);
    free(s->png);
    free(s);
}

static int png_sink_open(void **state, const char *path, const SinkOptions *opt, char *err,
                         size_t errsz)
{
    *state = NULL;
    if (opt->width <= 0 || opt->height <= 0) {
        snprintf(err, errsz, "invalid frame size %dx%d for '%s'", opt->width, opt->height, path);
        return -EINVAL;
    }
    PngSink *s = calloc(1, sizeof *s);
    if (!s || !(s->path = strdup(path)) || sink_text_copy(&s->text, opt->text, opt->n_text)) {
        png_sink_free(s);
        snprintf(err, errsz, "out of memory opening '%s'", path);
        return -ENOMEM;
    }
    s->n_text = opt->text ? opt->n_text : 0;
    s->width = opt->width;
    s->height = opt->height;
    *state = s;
    return 0;
}

static int png_sink_write(void *state, const Image *frame, char *err, size_t errsz)
{
    PngSink *s = state;
    if (s->png) {
        snprintf(err, errsz, "'%s' is a single PNG still: only one frame can be written", s->path);
        return -EINVAL;
    }
    if (frame->width != s->width || frame->height != s->height) {
        snprintf(err, errsz, "frame is %dx%d, '%s' was opened for %dx%d", frame->width,
                 frame->height, s->path, s->width, s->height);
        return -EINVAL;
    }
    PngWriteOptions po = {.text = s->text, .n_text = s->n_text};
    int rc = pngio_write_mem(frame, &po, &s->png, &s->len);
    if (rc < 0)
        snprintf(err, errsz, "cannot encode PNG '%s': %s", s->path, strerror(-rc));
    return rc;
}

static int png_sink_finish(void *state, char *err, size_t errsz)
{
    PngSink *s = state;
    int rc = -EINVAL;
    if (!s->png)
        snprintf(err, errsz, "no frame was written for '%s'", s->path);
    else
        rc = outfile_write_mem(s->path, s->png, s->len, err, errsz);
    png_sink_free(s);
    return rc;
}

static void png_sink_abort(void *state)
{
    png_sink_free(state);
}

const SinkClass sink_png = {
    .name = "png",
    .ext = ".png",
    .open = png_sink_open,
    .write = png_sink_write,
    .finish = png_sink_finish,
    .abort = png_sink_abort,
};
