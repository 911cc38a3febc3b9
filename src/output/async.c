/* async.c - a single-producer, single-consumer ring of frames between the caller and a
 * pthread worker that calls the wrapped sink's write. The lock guards the counters only;
 * pixels are copied outside it, into a slot no one else touches until it is counted. */
#include "output/async.h"

#include <errno.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct AsyncSink {
    const SinkClass *cls;
    void *state;          /* the wrapped sink */
    Image *ring;          /* cap preallocated frames */
    int cap, head, count; /* slots [head, head+count) mod cap are queued */
    int closing, cancel;  /* set by finish / abort */
    int failed, rc;       /* first worker error and its message */
    char msg[512];
    pthread_mutex_t mu;
    pthread_cond_t not_empty, not_full;
    pthread_t thread;
    int started;
};

/* Worker: write queued frames in order; after an error, keep consuming (discarding) so the
 * producer never blocks forever. */
static void *async_worker(void *arg)
{
    AsyncSink *s = arg;
    char msg[512];
    pthread_mutex_lock(&s->mu);
    for (;;) {
        while (s->count == 0 && !s->closing && !s->cancel)
            pthread_cond_wait(&s->not_empty, &s->mu);
        if (s->cancel || s->count == 0)
            break;
        int slot = s->head, skip = s->failed;
        pthread_mutex_unlock(&s->mu);
        int rc = skip ? 0 : s->cls->write(s->state, &s->ring[slot], msg, sizeof msg);
        pthread_mutex_lock(&s->mu);
        if (rc < 0 && !s->failed) {
            s->failed = 1;
            s->rc = rc;
            snprintf(s->msg, sizeof s->msg, "%s", msg);
        }
        s->head = (s->head + 1) % s->cap;
        s->count--;
        pthread_cond_signal(&s->not_full);
    }
    pthread_mutex_unlock(&s->mu);
    return NULL;
}

/* Free the ring and the sync objects (the sink state is finished or aborted separately). */
static void async_free(AsyncSink *s)
{
    for (int i = 0; s->ring && i < s->cap; i++)
        image_free(&s->ring[i]);
    free(s->ring);
    pthread_cond_destroy(&s->not_full);
    pthread_cond_destroy(&s->not_empty);
    pthread_mutex_destroy(&s->mu);
    free(s);
}

/* Allocate the struct, the sync objects and the ring. NULL when out of memory. */
static AsyncSink *async_alloc(int cap, int width, int height)
{
    AsyncSink *s = calloc(1, sizeof *s);
    if (!s)
        return NULL;
    pthread_mutex_init(&s->mu, NULL);
    pthread_cond_init(&s->not_empty, NULL);
    pthread_cond_init(&s->not_full, NULL);
    s->cap = cap;
    s->ring = calloc((size_t)cap, sizeof *s->ring);
    for (int i = 0; s->ring && i < cap; i++) {
        if (image_alloc(&s->ring[i], width, height) < 0) {
            async_free(s);
            return NULL;
        }
    }
    if (!s->ring) {
        async_free(s);
        return NULL;
    }
    return s;
}

int async_sink_open(AsyncSink **out, const SinkClass *cls, const char *path, const SinkOptions *opt,
                    const AsyncOptions *aopt, char *err, size_t errsz)
{
    int cap = aopt && aopt->queue > 0 ? aopt->queue : 4;
    *out = NULL;
    if (opt->width <= 0 || opt->height <= 0) {
        snprintf(err, errsz, "invalid frame size %dx%d for '%s'", opt->width, opt->height, path);
        return -EINVAL;
    }
    AsyncSink *s = async_alloc(cap, opt->width, opt->height);
    if (!s) {
        snprintf(err, errsz, "out of memory for a %d-frame queue for '%s'", cap, path);
        return -ENOMEM;
    }
    s->cls = cls;
    int rc = cls->open(&s->state, path, opt, err, errsz);
    if (rc < 0) {
        async_free(s);
        return rc;
    }
    rc = pthread_create(&s->thread, NULL, async_worker, s);
    if (rc != 0) {
        snprintf(err, errsz, "cannot start the output thread for '%s': %s", path, strerror(rc));
        cls->abort(s->state);
        async_free(s);
        return -rc;
    }
    s->started = 1;
    *out = s;
    return 0;
}

/* Copy an image of the same size into a ring slot, row by row (strides may differ). */
static void copy_image(Image *dst, const Image *src)
{
    for (int y = 0; y < src->height; y++)
        memcpy(image_row(dst, y), image_row(src, y), (size_t)src->width * 4);
}

int async_sink_write(AsyncSink *s, const Image *frame, char *err, size_t errsz)
{
    if (frame->width != s->ring[0].width || frame->height != s->ring[0].height) {
        snprintf(err, errsz, "frame is %dx%d, the output was opened for %dx%d", frame->width,
                 frame->height, s->ring[0].width, s->ring[0].height);
        return -EINVAL;
    }
    pthread_mutex_lock(&s->mu);
    while (s->count == s->cap && !s->failed)
        pthread_cond_wait(&s->not_full, &s->mu);
    if (s->failed) {
        snprintf(err, errsz, "%s", s->msg);
        pthread_mutex_unlock(&s->mu);
        return s->rc;
    }
    int slot = (s->head + s->count) % s->cap;
    pthread_mutex_unlock(&s->mu);
    copy_image(&s->ring[slot], frame);
    pthread_mutex_lock(&s->mu);
    s->count++;
    pthread_cond_signal(&s->not_empty);
    pthread_mutex_unlock(&s->mu);
    return 0;
}

/* Set a stop flag (closing or cancel), wake the worker and wait for it. */
static void async_stop(AsyncSink *s, int cancel)
{
    pthread_mutex_lock(&s->mu);
    if (cancel)
        s->cancel = 1;
    else
        s->closing = 1;
    pthread_cond_signal(&s->not_empty);
    pthread_mutex_unlock(&s->mu);
    if (s->started)
        pthread_join(s->thread, NULL);
    s->started = 0;
}

int async_sink_finish(AsyncSink **ps, char *err, size_t errsz)
{
    AsyncSink *s = *ps;
    int rc;
    *ps = NULL;
    async_stop(s, 0);
    if (s->failed) {
        snprintf(err, errsz, "%s", s->msg);
        rc = s->rc;
        s->cls->abort(s->state);
    } else {
        rc = s->cls->finish(s->state, err, errsz);
    }
    async_free(s);
    return rc;
}

void async_sink_abort(AsyncSink **ps)
{
    if (!ps || !*ps)
        return;
    AsyncSink *s = *ps;
    *ps = NULL;
    async_stop(s, 1);
    s->cls->abort(s->state);
    async_free(s);
}
