/* sink.h - output sinks: where rendered frames go. One table type (SinkClass) with one
 * instance per format: a PNG still, a numbered PNG frame sequence, and H.264 MP4, VP9 WebM
 * and GIF video through FFmpeg's libraries. Every sink writes through output/outfile.h: to
 * temp names renamed on finish, so a final path never holds a half-written file, or directly
 * to a pipe, a device or standard output ("-"). */
#ifndef MECHANIM_SINK_H
#define MECHANIM_SINK_H

#include <stddef.h>

#include "core/image.h"
#include "output/pngio.h"

/* Sink settings; zero means default for every field. Pointers are borrowed for the open
 * call only (a sink copies what it keeps). */
typedef struct SinkOptions {
    int width, height;   /* frame size in px (required); every frame written must match.
                            mp4 and webm need even sizes (yuv420p) and fail naming the size
                            otherwise; png, frames and gif take any size */
    int fps;             /* frames per second, 0 = 30. Frame k has presentation time k/fps */
    int crf;             /* constant-quality factor, 0 = default: SINK_DEFAULT_CRF_MP4 (18)
                            for H.264 (line art stays crisp), SINK_DEFAULT_CRF_WEBM (32) for
                            VP9; ignored by png, frames, gif */
    const char *preset;  /* x264 preset, NULL = SINK_DEFAULT_PRESET ("faster"); mp4 only */
    int threads;         /* encoder threads, 0 = all cores (x264's automatic count, 1.5 per
                            core). Output is byte-identical run to run for the same count,
                            but differs between counts: set it for cross-machine bytes */
    const PngText *text; /* n_text metadata entries: PNG tEXt/iTXt chunks for png/frames;
                            "Title" -> title and "Comment" -> comment for mp4/webm */
    int n_text;
    int first_frame; /* frames: the number of the first frame written (its file name),
                        default 0 */
} SinkOptions;

/* Default x264 preset. Measured on 60-90 frames of 1280x720 line art, CRF 18, 2 cores
 * (tests/bench/bench_output.c): medium 13.7-25.6 ms/frame, faster 8.3-13.4 ms/frame (1.65-1.9x
 * quicker), file +1.8-2.4 %, RGB PSNR 44.74 -> 44.47 dB. "faster" nearly halves the encode
 * time for a loss not visible on line art. */
#define SINK_DEFAULT_PRESET "faster"

/* Default constant-quality factors (SinkOptions.crf = 0) of the H.264 and VP9 encoders. */
#define SINK_DEFAULT_CRF_MP4 18
#define SINK_DEFAULT_CRF_WEBM 32

/* A sink format. All slots are required. Calling sequence: open, write* (frames in
 * presentation order), then exactly one of finish or abort. Errors: 0 or a negative code
 * with a one-line message in the caller's err buffer (which may be NULL if errsz is 0). */
typedef struct SinkClass {
    const char *name; /* "png", "frames", "mp4", "webm", "gif" */
    const char *ext;  /* default extension with the dot (".png", ...); "/" for frames */
    /* Create the sink state in *state for output `path`. Nothing is visible at `path` yet. */
    int (*open)(void **state, const char *path, const SinkOptions *opt, char *err, size_t errsz);
    /* Consume one frame (borrowed: the sink copies or encodes it before returning). */
    int (*write)(void *state, const Image *frame, char *err, size_t errsz);
    /* Flush encoders, close, rename the temp file(s) into place. Frees state, even on error
     * (then, as with abort, no temp or partial file is left). */
    int (*finish)(void *state, char *err, size_t errsz);
    /* Remove every temp/partial file this sink made (for frames: its hidden directory) and
     * free state. */
    void (*abort)(void *state);
} SinkClass;

/* png: a single still; exactly one frame must be written (a second write fails). */
extern const SinkClass sink_png;
/* frames: a directory (created if missing; files frame_00000.png, ...) or a pattern such as
 * "dir/name_%05d.png" (one %d conversion, with optional 0 flag and width, and "%%"). The
 * frames are written into a hidden directory inside the target directory and moved into place
 * on finish, so the target shows all frames or none. To "-", a FIFO or a device the frames go
 * as one stream of PNG files, one after another (what ffmpeg's image2pipe reads). */
extern const SinkClass sink_frames;
/* The video sinks (mp4, webm, gif) lower FFmpeg's log level to AV_LOG_QUIET when it is still
 * at its default (AV_LOG_INFO), so the libraries print nothing; a program that set another
 * level with av_log_set_level keeps it. */
/* mp4: H.264 (libx264) yuv420p, BT.709 limited range, +faststart. */
extern const SinkClass sink_mp4;
/* webm: VP9 (libvpx-vp9) yuv420p, BT.709 limited range. */
extern const SinkClass sink_webm;
/* gif: 256-colour palette chosen from the first frame, loops forever. */
extern const SinkClass sink_gif;

/* Pick the sink for an output path: a printf frame pattern ("%05d", "%d") or a path ending
 * in '/' -> frames; else by extension (case-insensitive) ".png", ".mp4", ".webm", ".gif"; else
 * an existing directory -> frames. NULL for anything else and for "-" (standard output has no
 * name to tell the kind by: see sink_by_name). */
const SinkClass *sink_for_path(const char *path);

/* The sink named `name` ("png", "frames", "mp4", "webm", "gif"), or NULL. */
const SinkClass *sink_by_name(const char *name);

/* The sink names joined by ", " (for messages and help texts). */
#define SINK_NAMES "png, frames, mp4, webm, gif"

/* For sink implementations: deep-copy n text entries into one malloc'd block (array and
 * strings; *out = NULL when n is 0). Caller frees with free(). Returns 0 or -ENOMEM. */
int sink_text_copy(PngText **out, const PngText *src, int n);

#endif
