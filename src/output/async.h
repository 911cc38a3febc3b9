/* async.h - run any sink on a worker thread so that rendering the next frame overlaps
 * encoding the last one. Frames are copied into a ring of preallocated images (no per-frame
 * allocation); the sink sees exactly the same frames in the same order as when called
 * directly, so its output is byte-identical. */
#ifndef MECHANIM_ASYNC_H
#define MECHANIM_ASYNC_H

#include <stddef.h>

#include "core/image.h"
#include "output/sink.h"

typedef struct AsyncSink AsyncSink; /* opaque */

/* Options; zero (or a NULL pointer) means defaults. */
typedef struct AsyncOptions {
    int queue; /* frames buffered between caller and worker, 0 = 4 (memory: queue frames of
                  4 * width * height bytes) */
} AsyncOptions;

/* Open `cls` on `path` (in the calling thread, so open errors come back here), allocate the
 * ring and start the worker. opt->width and opt->height fix the frame size. Returns 0 or a
 * negative code with a one-line message; on success close *out with async_sink_finish or
 * async_sink_abort. */
int async_sink_open(AsyncSink **out, const SinkClass *cls, const char *path, const SinkOptions *opt,
                    const AsyncOptions *aopt, char *err, size_t errsz);

/* Copy `frame` (borrowed) into the queue; blocks while the queue is full. Returns 0, or the
 * error of an earlier frame the worker failed on (its code and message), or -EINVAL for a
 * frame of the wrong size. One producer thread only. */
int async_sink_write(AsyncSink *s, const Image *frame, char *err, size_t errsz);

/* Let the worker drain the queue, then finish the sink (flush, close, rename). If any frame
 * failed, the sink is aborted instead and that error returned. Frees *s, sets it to NULL. */
int async_sink_finish(AsyncSink **s, char *err, size_t errsz);

/* Drop queued frames, stop the worker, abort the sink (no temp or partial files remain).
 * Frees *s and sets it to NULL. Safe on NULL. */
void async_sink_abort(AsyncSink **s);

#endif
