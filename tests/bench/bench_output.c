/* bench_output.c - output-stage timings on a line-art picture (white background,
 * antialiased strokes in a few colours, like the lecture figures):
 *   PNG encode at 1600x1200, filter NONE vs adaptive, zlib levels 1..6 and 9 (time, size);
 *   per 1280x720 frame: RGBA -> yuv420p conversion vs the whole mp4 write (medium vs faster
 *   x264 preset), and webm / gif for comparison. Usage: bench_output [frames] (default 60). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <libavutil/frame.h>
#include <libswscale/swscale.h>

#include "core/image.h"
#include "output/async.h"
#include "output/pngio.h"
#include "output/sink.h"

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Blend colour c with coverage a (0..1) into pixel (x, y). */
static void blend(Image *img, int x, int y, const uint8_t c[3], double a)
{
    uint8_t *p = image_row(img, y) + 4 * x;
    for (int i = 0; i < 3; i++)
        p[i] = (uint8_t)lround(p[i] + (c[i] - p[i]) * a);
}

/* An antialiased stroke of width w from (x0,y0) to (x1,y1): coverage from the distance to
 * the segment, 1 px ramp. */
static void stroke(Image *img, double x0, double y0, double x1, double y1, double w,
                   const uint8_t c[3])
{
    int xa = (int)fmax(0, fmin(x0, x1) - w - 1),
        xb = (int)fmin(img->width - 1, fmax(x0, x1) + w + 1);
    int ya = (int)fmax(0, fmin(y0, y1) - w - 1),
        yb = (int)fmin(img->height - 1, fmax(y0, y1) + w + 1);
    double dx = x1 - x0, dy = y1 - y0, len2 = dx * dx + dy * dy;
    for (int y = ya; y <= yb; y++)
        for (int x = xa; x <= xb; x++) {
            double px = x + 0.5 - x0, py = y + 0.5 - y0;
            double t = len2 > 0 ? fmax(0, fmin(1, (px * dx + py * dy) / len2)) : 0;
            double d = hypot(px - t * dx, py - t * dy);
            double a = fmin(1, fmax(0, w / 2 + 0.5 - d));
            if (a > 0)
                blend(img, x, y, c, a);
        }
}

/* A lecture figure: grid, axes, a damped oscillation curve, a pendulum at angle th. */
static void draw_figure(Image *img, double th)
{
    static const uint8_t grid[3] = {220, 220, 220}, black[3] = {0, 0, 0}, blue[3] = {31, 119, 180},
                         red[3] = {214, 39, 40}, green[3] = {44, 160, 44};
    double s = img->width / 1600.0;
    memset(img->rgba, 255, (size_t)img->stride * (size_t)img->height);
    for (int i = 0; i <= 16; i++)
        stroke(img, i * 100 * s, 0, i * 100 * s, img->height - 1, 1, grid);
    for (int i = 0; i <= 12; i++)
        stroke(img, 0, i * 100 * s, img->width - 1, i * 100 * s, 1, grid);
    stroke(img, 100 * s, 1100 * s, 1500 * s, 1100 * s, 2.5 * s, black);
    stroke(img, 100 * s, 1100 * s, 100 * s, 700 * s, 2.5 * s, black);
    for (int i = 0; i < 280; i++) {
        double t0 = i / 20.0, t1 = (i + 1) / 20.0;
        stroke(img, (100 + 100 * t0) * s, (900 - 180 * exp(-0.2 * t0) * cos(3 * t0)) * s,
               (100 + 100 * t1) * s, (900 - 180 * exp(-0.2 * t1) * cos(3 * t1)) * s, 3 * s, blue);
    }
    double px = 800 + 450 * sin(th), py = 100 + 450 * cos(th);
    stroke(img, 500 * s, 100 * s, 1100 * s, 100 * s, 4 * s, black);
    stroke(img, 800 * s, 100 * s, px * s, py * s, 3 * s, black);
    stroke(img, px * s, py * s, px * s, py * s, 60 * s, red);
    stroke(img, px * s, py * s, (px + 150 * cos(th)) * s, (py - 150 * sin(th)) * s, 3 * s, green);
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Median of 5 encodes of img with the given filter and level; size in *len. */
static double time_png(const Image *img, int filter, int level, size_t *len)
{
    double t[5];
    for (int r = 0; r < 5; r++) {
        PngWriteOptions o = {.filter = filter, .level = level};
        unsigned char *buf;
        double t0 = now_s();
        pngio_write_mem(img, &o, &buf, len);
        t[r] = now_s() - t0;
        free(buf);
    }
    qsort(t, 5, sizeof t[0], cmp_double);
    return t[2];
}

static void bench_png(void)
{
    Image img;
    image_alloc(&img, 1600, 1200);
    draw_figure(&img, 0.5);
    printf("PNG encode, 1600x1200 line art (median of 5):\n");
    static const int levels[] = {1, 2, 3, 4, 5, 6, 9};
    for (int f = 0; f < 2; f++)
        for (int i = 0; i < 7; i++) {
            size_t len = 0;
            double t = time_png(&img, f, levels[i], &len);
            printf("  filter %-8s level %d: %7.1f ms %8zu bytes\n", f ? "adaptive" : "NONE",
                   levels[i], 1e3 * t, len);
        }
    pngio_write_file("/tmp/mechanim_bench_figure.png", &img, NULL, NULL, 0);
    image_free(&img);
}

/* Per-frame time of the RGBA -> yuv420p BT.709 conversion with the given sws flags. */
static double time_convert(Image *frames, int n, int flags)
{
    AVFrame *f = av_frame_alloc();
    f->format = AV_PIX_FMT_YUV420P;
    f->width = frames[0].width;
    f->height = frames[0].height;
    av_frame_get_buffer(f, 0);
    struct SwsContext *c = sws_getContext(f->width, f->height, AV_PIX_FMT_RGBA, f->width, f->height,
                                          AV_PIX_FMT_YUV420P, flags, NULL, NULL, NULL);
    const int *bt709 = sws_getCoefficients(SWS_CS_ITU709);
    sws_setColorspaceDetails(c, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
    double t0 = now_s();
    for (int k = 0; k < n; k++) {
        const uint8_t *src[4] = {frames[k].rgba};
        const int stride[4] = {frames[k].stride};
        sws_scale(c, src, stride, 0, f->height, f->data, f->linesize);
    }
    double t = (now_s() - t0) / n;
    sws_freeContext(c);
    av_frame_free(&f);
    return t;
}

/* Per-frame time of a whole encode through a sink; file size in *size. */
static double time_sink(const SinkClass *cls, const char *path, const char *preset, Image *frames,
                        int n, long *size)
{
    SinkOptions o = {.width = frames[0].width, .height = frames[0].height, .preset = preset};
    char err[300];
    void *st;
    double t0 = now_s();
    if (cls->open(&st, path, &o, err, sizeof err) < 0) {
        printf("  %s: %s\n", cls->name, err);
        return 0;
    }
    for (int k = 0; k < n; k++)
        cls->write(st, &frames[k], err, sizeof err);
    cls->finish(st, err, sizeof err);
    double t = (now_s() - t0) / n;
    struct stat sb;
    *size = stat(path, &sb) == 0 ? (long)sb.st_size : -1;
    unlink(path);
    return t;
}

/* Wall time per frame of drawing + writing n frames to mp4, directly or via async. */
static double time_render_encode(int n, int async)
{
    SinkOptions o = {.width = 1280, .height = 720};
    Image img;
    char err[300];
    void *st = NULL;
    AsyncSink *as = NULL;
    image_alloc(&img, 1280, 720);
    double t0 = now_s();
    int rc = async ? async_sink_open(&as, &sink_mp4, "/tmp/mechanim_bench_a.mp4", &o, NULL, err,
                                     sizeof err)
                   : sink_mp4.open(&st, "/tmp/mechanim_bench_a.mp4", &o, err, sizeof err);
    for (int k = 0; rc == 0 && k < n; k++) {
        draw_figure(&img, 0.6 * cos(2 * M_PI * k / 30.0));
        rc = async ? async_sink_write(as, &img, err, sizeof err)
                   : sink_mp4.write(st, &img, err, sizeof err);
    }
    if (rc == 0)
        rc = async ? async_sink_finish(&as, err, sizeof err) : sink_mp4.finish(st, err, sizeof err);
    double t = (now_s() - t0) / n;
    if (rc < 0)
        printf("  %s\n", err);
    unlink("/tmp/mechanim_bench_a.mp4");
    image_free(&img);
    return t;
}

static void bench_video(int n)
{
    Image *frames = calloc((size_t)n, sizeof *frames);
    for (int k = 0; k < n; k++) {
        image_alloc(&frames[k], 1280, 720);
        draw_figure(&frames[k], 0.6 * cos(2 * M_PI * k / 30.0));
    }
    printf("1280x720 line art, %d frames, per frame:\n", n);
    printf("  RGBA->yuv420p (sws bilinear+accurate_rnd+bitexact): %6.2f ms\n",
           1e3 * time_convert(frames, n, SWS_BILINEAR | SWS_ACCURATE_RND | SWS_BITEXACT));
    printf("  RGBA->yuv420p (sws bilinear, SIMD allowed):          %6.2f ms\n",
           1e3 * time_convert(frames, n, SWS_BILINEAR));
    static const char *presets[] = {"medium", "faster", "veryfast"};
    long size;
    for (int i = 0; i < 3; i++) {
        double t = time_sink(&sink_mp4, "/tmp/mechanim_bench.mp4", presets[i], frames, n, &size);
        printf("  mp4 write (convert + x264 %-8s crf 18):     %6.2f ms  %ld bytes\n", presets[i],
               1e3 * t, size);
    }
    double t = time_sink(&sink_webm, "/tmp/mechanim_bench.webm", NULL, frames, n, &size);
    printf("  webm write (VP9 crf 32, good, cpu-used 4):          %6.2f ms  %ld bytes\n", 1e3 * t,
           size);
    t = time_sink(&sink_gif, "/tmp/mechanim_bench.gif", NULL, frames, n, &size);
    printf("  gif write (palette from frame 0):                   %6.2f ms  %ld bytes\n", 1e3 * t,
           size);
    double t0 = now_s();
    for (int k = 0; k < n; k++)
        draw_figure(&frames[k], 0.6 * cos(2 * M_PI * k / 30.0));
    printf("  draw (CPU stand-in for rendering):                  %6.2f ms\n",
           1e3 * (now_s() - t0) / n);
    printf("  draw + mp4 write, direct:                           %6.2f ms\n",
           1e3 * time_render_encode(n, 0));
    printf("  draw + mp4 write, async (queue 4):                  %6.2f ms\n",
           1e3 * time_render_encode(n, 1));
    for (int k = 0; k < n; k++)
        image_free(&frames[k]);
    free(frames);
}

int main(int argc, char **argv)
{
    int n = argc > 1 ? atoi(argv[1]) : 60;
    bench_png();
    bench_video(n > 0 ? n : 60);
    return 0;
}
