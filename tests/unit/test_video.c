/* test_video.c - the sinks end to end: 30 frames of a moving red rectangle (plus fixed blue
 * and green marks) at 320x180 through mp4, webm and gif, checked with ffprobe and by decoding
 * frames back with ffmpeg; the frame sequence sink, abort, odd sizes, sink_for_path, and the
 * async wrapper (byte-identical to the direct sink) with run-to-run determinism. */
#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>
#ifdef __GLIBC__
#include <malloc.h> /* mallopt(M_PERTURB): test_heap_independence */
#endif

#include "check.h"
#include "core/image.h"
#include "output/async.h"
#include "output/pngio.h"
#include "output/sink.h"

#define W 320
#define H 180
#define N 30

/* Frame k: white; red 60x40 rectangle at x = 20 + 6k, y = 70; blue square top-right; green
 * bar bottom-left; a 1 px black line across row 20 (sharpness). */
static void draw_frame(Image *img, int k)
{
    for (int y = 0; y < H; y++) {
        uint8_t *row = image_row(img, y);
        for (int x = 0; x < W; x++) {
            uint8_t *p = row + 4 * x, r = 255, g = 255, b = 255;
            if (x >= 20 + 6 * k && x < 80 + 6 * k && y >= 70 && y < 110)
                r = 255, g = 0, b = 0;
            else if (x >= 260 && x < 300 && y >= 30 && y < 60)
                r = 0, g = 0, b = 255;
            else if (x >= 10 && x < 90 && y >= 150 && y < 170)
                r = 0, g = 160, b = 0;
            else if (y == 20)
                r = g = b = 0;
            p[0] = r, p[1] = g, p[2] = b, p[3] = 255;
        }
    }
}

/* Push N frames through cls (directly or via async) into path. Returns the finish code. */
static int encode(const SinkClass *cls, const char *path, int async, int fps)
{
    SinkOptions opt = {.width = W, .height = H, .fps = fps};
    Image img;
    char err[512] = "";
    void *st = NULL;
    AsyncSink *as = NULL;
    image_alloc(&img, W, H);
    int rc = async ? async_sink_open(&as, cls, path, &opt, NULL, err, sizeof err)
                   : cls->open(&st, path, &opt, err, sizeof err);
    for (int k = 0; rc == 0 && k < N; k++) {
        draw_frame(&img, k);
        rc = async ? async_sink_write(as, &img, err, sizeof err)
                   : cls->write(st, &img, err, sizeof err);
    }
    if (rc == 0)
        rc = async ? async_sink_finish(&as, err, sizeof err) : cls->finish(st, err, sizeof err);
    else if (async)
        async_sink_abort(&as);
    else if (st)
        cls->abort(st);
    if (rc < 0)
        printf("      %s: %s\n", path, err);
    image_free(&img);
    return rc;
}

/* Run ffprobe and copy the value of `key=` from its output into val. */
static int probe(const char *path, const char *key, char *val, size_t valsz)
{
    char cmd[600], line[256];
    snprintf(cmd, sizeof cmd,
             "ffprobe -v error -count_frames -show_entries stream=codec_name,pix_fmt,"
             "nb_read_frames,color_space,width,height -show_entries format=duration "
             "-of default=nw=1 '%s'",
             path);
    FILE *p = popen(cmd, "r");
    int found = 0;
    while (p && fgets(line, sizeof line, p)) {
        size_t n = strlen(key);
        if (!found && !strncmp(line, key, n) && line[n] == '=') {
            snprintf(val, valsz, "%s", line + n + 1);
            val[strcspn(val, "\n")] = '\0';
            found = 1;
        }
    }
    if (p)
        pclose(p);
    return found;
}

/* Check a key's string value. */
static void check_probe(const char *path, const char *key, const char *want)
{
    char val[128] = "", name[200];
    probe(path, key, val, sizeof val);
    snprintf(name, sizeof name, "%s: %s = %s", path, key, want);
    if (!CHECK(name, !strcmp(val, want)))
        printf("      got '%s'\n", val);
}

/* Decode frame k of a video with ffmpeg into an RGBA image. */
static int decode_frame(const char *path, int k, Image *out)
{
    char cmd[600], png[100], err[256];
    snprintf(png, sizeof png, "mechanim_vt_frame%d.png", k);
    snprintf(cmd, sizeof cmd, "ffmpeg -v error -y -i '%s' -vf 'select=eq(n\\,%d)' -frames:v 1 %s",
             path, k, png);
    if (system(cmd) != 0)
        return -1;
    return pngio_read_file(png, out, NULL, NULL, err, sizeof err);
}

/* Pixel (x, y) of img within tol of (r, g, b) on every channel. */
static int near_rgb(const Image *img, int x, int y, int r, int g, int b, int tol)
{
    const uint8_t *p = image_row(img, y) + 4 * x;
    int ok = abs(p[0] - r) <= tol && abs(p[1] - g) <= tol && abs(p[2] - b) <= tol;
    if (!ok)
        printf("      pixel (%d,%d) = %d %d %d, want %d %d %d +- %d\n", x, y, p[0], p[1], p[2], r,
               g, b, tol);
    return ok;
}

/* Colours of decoded frames 0 and 29: the rectangle moved and stayed red (no swap).
 * tol: lossy coding of a flat area inside a sharp-edged block; 24 covers GIF and VP9. */
static void check_colours(const char *path, int tol)
{
    char name[200];
    Image f0 = {0}, f29 = {0};
    int ok = decode_frame(path, 0, &f0) == 0 && decode_frame(path, N - 1, &f29) == 0;
    snprintf(name, sizeof name, "%s: frames 0 and 29 decode at %dx%d", path, W, H);
    CHECK(name, ok && f0.width == W && f0.height == H);
    if (ok) {
        snprintf(name, sizeof name, "%s: colours survive (red, blue, green, white)", path);
        CHECK(name, near_rgb(&f0, 50, 90, 255, 0, 0, tol) &&
                        near_rgb(&f0, 280, 45, 0, 0, 255, tol) &&
                        near_rgb(&f0, 50, 160, 0, 160, 0, tol) &&
                        near_rgb(&f0, 200, 130, 255, 255, 255, tol));
        snprintf(name, sizeof name, "%s: frame 29 shows the rectangle moved by 174 px", path);
        CHECK(name, near_rgb(&f29, 50, 90, 255, 255, 255, tol) &&
                        near_rgb(&f29, 20 + 6 * 29 + 30, 90, 255, 0, 0, tol));
    }
    image_free(&f0);
    image_free(&f29);
}

/* 1 when both files exist with identical bytes. */
static int same_bytes(const char *a, const char *b)
{
    FILE *fa = fopen(a, "rb"), *fb = fopen(b, "rb");
    int same = fa && fb;
    while (same) {
        int ca = getc(fa), cb = getc(fb);
        same = ca == cb;
        if (ca == EOF)
            break;
    }
    if (fa)
        fclose(fa);
    if (fb)
        fclose(fb);
    return same;
}

/* Count directory entries whose name starts with prefix (-1 if the directory is missing). */
static int count_prefix(const char *dir, const char *prefix)
{
    DIR *d = opendir(dir);
    if (!d)
        return -1;
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d)))
        n += !strncmp(e->d_name, prefix, strlen(prefix));
    closedir(d);
    return n;
}

static void test_video_format(const char *path, const char *codec, double dur_tol, int tol)
{
    char name[200], val[64] = "";
    snprintf(name, sizeof name, "%s: encodes %d frames", path, N);
    CHECK(name, encode(sink_for_path(path), path, 0, 30) == 0);
    check_probe(path, "codec_name", codec);
    check_probe(path, "width", "320");
    check_probe(path, "height", "180");
    check_probe(path, "nb_read_frames", "30");
    if (strcmp(codec, "gif")) {
        check_probe(path, "pix_fmt", "yuv420p");
        check_probe(path, "color_space", "bt709");
    }
    probe(path, "duration", val, sizeof val);
    snprintf(name, sizeof name, "%s: duration %d frames / 30 fps = 1 s", path, N);
    CHECK_NEAR(name, atof(val), 1.0, dur_tol);
    check_colours(path, tol);
}

/* The same frames twice directly and once through async: identical bytes. */
static void test_determinism(const char *path, const char *path2, const char *path3)
{
    char name[200];
    const SinkClass *cls = sink_for_path(path);
    int ok = encode(cls, path2, 0, 30) == 0 && encode(cls, path3, 1, 30) == 0;
    snprintf(name, sizeof name, "%s: second direct encode byte-identical", path);
    CHECK(name, ok && same_bytes(path, path2));
    snprintf(name, sizeof name, "%s: async encode byte-identical to direct", path);
    CHECK(name, ok && same_bytes(path, path3));
    unlink(path2);
    unlink(path3);
}

/* The encoders read no memory they never wrote: the same frames encoded under two heap
 * fillings (glibc's M_PERTURB fills every new block) give the same bytes. x264's AVX-512
 * kernels failed this until sink_video.c handed x264 the CPU flags without AVX-512. */
static void test_heap_independence(const SinkClass *cls, const char *a, const char *b)
{
#ifdef __GLIBC__
    char name[200];
    mallopt(M_PERTURB, 0x55);
    int ok = encode(cls, a, 0, 30) == 0;
    mallopt(M_PERTURB, 0xaa);
    ok = ok && encode(cls, b, 0, 30) == 0;
    mallopt(M_PERTURB, 0);
    snprintf(name, sizeof name, "%s: the same bytes whatever the heap held", a);
    CHECK(name, ok && same_bytes(a, b));
    unlink(a);
    unlink(b);
#else
    (void)cls, (void)a, (void)b;
#endif
}

static void test_frames(void)
{
    char dir[] = "/tmp/mechanim_frames_XXXXXX", sub[100], err[300], file[160];
    if (!mkdtemp(dir))
        return;
    snprintf(sub, sizeof sub, "%s/seq/", dir);
    CHECK("frames sink chosen for a path ending in '/'", sink_for_path(sub) == &sink_frames);
    CHECK("frames: 30 frames written", encode(&sink_frames, sub, 0, 30) == 0);
    CHECK("frames: directory holds 30 frame_*.png, no temp files",
          count_prefix(sub, "frame_") == N && count_prefix(sub, "") == N + 2);
    /* frame 29 read back is exactly what was drawn: PNG is lossless */
    Image want, got = {0};
    image_alloc(&want, W, H);
    draw_frame(&want, N - 1);
    snprintf(file, sizeof file, "%sframe_00029.png", sub);
    CHECK("frames: frame_00029.png is exactly frame 29",
          pngio_read_file(file, &got, NULL, NULL, err, sizeof err) == 0 &&
              !memcmp(got.rgba, want.rgba, (size_t)W * H * 4));
    image_free(&got);

    /* a pattern in a new directory; abort after 5 frames removes them and the directory */
    snprintf(sub, sizeof sub, "%s/pat/shot_%%03d.png", dir);
    void *st = NULL;
    SinkOptions opt = {.width = W, .height = H};
    int rc = sink_for_path(sub)->open(&st, sub, &opt, err, sizeof err);
    for (int k = 0; rc == 0 && k < 5; k++)
        rc = sink_frames.write(st, &want, err, sizeof err);
    snprintf(file, sizeof file, "%s/pat", dir);
    /* they wait in the hidden directory until finish: all frames or none */
    CHECK("frames pattern: 5 frames written, none visible before finish",
          rc == 0 && count_prefix(file, "shot_") == 0 && count_prefix(file, ".mechanim-") == 1);
    sink_frames.abort(st);
    CHECK("frames pattern: abort leaves nothing", count_prefix(file, "") < 0);
    snprintf(sub, sizeof sub, "%s/bad_%%s.png", dir);
    CHECK("frames: a %s pattern is rejected",
          sink_frames.open(&st, sub, &opt, err, sizeof err) < 0 && st == NULL);
    image_free(&want);
    char cmd[200];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    CHECK("cleanup", system(cmd) == 0);
}

/* Abort mid-stream leaves neither the file nor a temp file; odd sizes are refused. */
static void test_abort_and_errors(void)
{
    char dir[] = "/tmp/mechanim_abort_XXXXXX", path[100], err[300] = "";
    if (!mkdtemp(dir))
        return;
    Image img;
    image_alloc(&img, W, H);
    draw_frame(&img, 0);
    const SinkClass *cls[] = {&sink_mp4, &sink_webm, &sink_gif, &sink_png};
    for (int i = 0; i < 4; i++) {
        snprintf(path, sizeof path, "%s/out%s", dir, cls[i]->ext);
        SinkOptions opt = {.width = W, .height = H};
        void *st = NULL;
        int rc = cls[i]->open(&st, path, &opt, err, sizeof err);
        for (int k = 0; rc == 0 && k < (i == 3 ? 1 : 5); k++)
            rc = cls[i]->write(st, &img, err, sizeof err);
        char name[100];
        snprintf(name, sizeof name, "%s: temp file exists while writing", cls[i]->name);
        CHECK(name, rc == 0 && (i == 3 || count_prefix(dir, "out") == 1));
        cls[i]->abort(st);
        snprintf(name, sizeof name, "%s: abort leaves no file", cls[i]->name);
        CHECK(name, count_prefix(dir, "") == 2);
    }
    void *st = (void *)1;
    SinkOptions odd = {.width = 321, .height = 180};
    snprintf(path, sizeof path, "%s/odd.mp4", dir);
    int rc = sink_mp4.open(&st, path, &odd, err, sizeof err);
    CHECK("mp4: odd width rejected, message names 321x180",
          rc < 0 && st == NULL && strstr(err, "321x180"));
    printf("      message: %s\n", err);
    CHECK("odd size leaves no file", count_prefix(dir, "") == 2);
    snprintf(path, sizeof path, "%s/nodir/x.mp4", dir);
    SinkOptions ok = {.width = W, .height = H};
    rc = sink_mp4.open(&st, path, &ok, err, sizeof err);
    CHECK("mp4: missing directory reported with the path", rc < 0 && strstr(err, path));
    printf("      message: %s\n", err);
    image_free(&img);
    rmdir(dir);
}

/* A fake sink for the async contract: records the first byte of each frame, fails at
 * frame `fail_at` (if >= 0), and notes which of finish/abort ran. */
typedef struct FakeSink {
    int n, fail_at, finished, aborted;
    unsigned char seen[64];
} FakeSink;
static FakeSink fake;

static int fake_open(void **st, const char *path, const SinkOptions *o, char *e, size_t n)
{
    (void)path, (void)o, (void)e, (void)n;
    *st = &fake;
    return 0;
}
static int fake_write(void *st, const Image *f, char *e, size_t n)
{
    FakeSink *s = st;
    struct timespec ms = {0, 1000000};
    nanosleep(&ms, NULL); /* slower than the producer: the queue fills and write blocks */
    if (s->n == s->fail_at) {
        snprintf(e, n, "fake failure at frame %d", s->n);
        return -42;
    }
    s->seen[s->n++ % 64] = f->rgba[0];
    return 0;
}
static int fake_finish(void *st, char *e, size_t n)
{
    (void)e, (void)n;
    ((FakeSink *)st)->finished = 1;
    return 0;
}
static void fake_abort(void *st)
{
    ((FakeSink *)st)->aborted = 1;
}
static const SinkClass sink_fake = {"fake",     ".fake",     fake_open,
                                    fake_write, fake_finish, fake_abort};

/* Push 40 frames numbered in their first byte; returns the first error code (0 if none). */
static int push_fake(int fail_at, int *failed_write, char *err, size_t errsz)
{
    SinkOptions o = {.width = 4, .height = 2};
    AsyncOptions ao = {.queue = 3};
    AsyncSink *as = NULL;
    Image img;
    image_alloc(&img, 4, 2);
    memset(&fake, 0, sizeof fake);
    fake.fail_at = fail_at;
    int rc = async_sink_open(&as, &sink_fake, "fake", &o, &ao, err, errsz);
    *failed_write = -1;
    for (int k = 0; rc == 0 && k < 40; k++) {
        img.rgba[0] = (uint8_t)k;
        if ((rc = async_sink_write(as, &img, err, errsz)) < 0)
            *failed_write = k;
    }
    if (rc == 0)
        rc = async_sink_finish(&as, err, errsz);
    else
        async_sink_abort(&as);
    image_free(&img);
    return rc;
}

static void test_async_contract(void)
{
    char err[200] = "";
    int failed_write, ok = 1;
    int rc = push_fake(-1, &failed_write, err, sizeof err);
    for (int k = 0; k < 40; k++)
        ok &= fake.seen[k] == k;
    CHECK("async: 40 frames arrive in order through a 3-frame queue",
          rc == 0 && fake.n == 40 && ok && fake.finished && !fake.aborted);
    rc = push_fake(5, &failed_write, err, sizeof err);
    CHECK("async: a worker error comes back from a later write with its code and message",
          rc == -42 && failed_write > 5 && strstr(err, "frame 5") && fake.aborted &&
              !fake.finished);
    rc = push_fake(39, &failed_write, err, sizeof err);
    CHECK("async: an error on the last frame comes back from finish",
          rc == -42 && failed_write < 0 && strstr(err, "frame 39") && fake.aborted &&
              !fake.finished);
    Image wrong;
    image_alloc(&wrong, 5, 2);
    SinkOptions o = {.width = 4, .height = 2};
    AsyncSink *as = NULL;
    async_sink_open(&as, &sink_fake, "fake", &o, NULL, err, sizeof err);
    CHECK("async: wrong frame size rejected",
          async_sink_write(as, &wrong, err, sizeof err) == -EINVAL);
    async_sink_abort(&as);
    CHECK("async: abort NULLs the handle", as == NULL && fake.aborted);
    image_free(&wrong);
}

/* "Title" text reaches the container's title tag (mp4 and webm). */
static void test_title(const SinkClass *cls, const char *path)
{
    const PngText text[] = {{"Software", "mechanim"}, {"Title", "Damped pendulum"}};
    SinkOptions opt = {.width = W, .height = H, .text = text, .n_text = 2};
    Image img;
    char err[300], cmd[300], line[200] = "", name[100];
    void *st = NULL;
    image_alloc(&img, W, H);
    draw_frame(&img, 0);
    int rc = cls->open(&st, path, &opt, err, sizeof err);
    if (rc == 0 && (rc = cls->write(st, &img, err, sizeof err)) == 0)
        rc = cls->finish(st, err, sizeof err);
    else if (st)
        cls->abort(st);
    snprintf(cmd, sizeof cmd, "ffprobe -v error -show_entries format_tags=title -of csv=p=0 '%s'",
             path);
    FILE *p = popen(cmd, "r");
    if (p && !fgets(line, sizeof line, p))
        line[0] = '\0';
    if (p)
        pclose(p);
    snprintf(name, sizeof name, "%s: Title text becomes the title tag", cls->name);
    CHECK(name, rc == 0 && !strcmp(line, "Damped pendulum\n"));
    unlink(path);
    image_free(&img);
}

static void test_sink_for_path(void)
{
    CHECK("sink_for_path .png", sink_for_path("a/b.PNG") == &sink_png);
    CHECK("sink_for_path pattern", sink_for_path("a/f_%05d.png") == &sink_frames);
    CHECK("sink_for_path existing dir", sink_for_path("/tmp") == &sink_frames);
    CHECK("sink_for_path .mp4 .webm .gif", sink_for_path("x.mp4") == &sink_mp4 &&
                                               sink_for_path("x.webm") == &sink_webm &&
                                               sink_for_path("x.gif") == &sink_gif);
    CHECK("sink_for_path unknown -> NULL", !sink_for_path("x.avi") && !sink_for_path(""));
}

int main(void)
{
    /* every fixed name below lives in a directory of this run's own, so that test runs side
     * by side (two checkouts, CI) never write each other's files */
    char dir[] = "/tmp/mechanim_video_XXXXXX";
    if (!mkdtemp(dir) || chdir(dir) != 0)
        return printf("FAIL: cannot make a temporary directory\n"), 1;
    test_sink_for_path();
    test_async_contract();
    /* tolerances: H.264 at CRF 18 keeps flat colours within a few levels; 24 allows VP9's
     * CRF 32 and the GIF palette (exact here: < 256 colours) with margin */
    test_video_format("mechanim_test.mp4", "h264", 1e-3, 12);
    test_video_format("mechanim_test.webm", "vp9", 1e-3, 24);
    test_video_format("mechanim_test.gif", "gif", 0.02, 0);
    test_determinism("mechanim_test.mp4", "mechanim_test2.mp4", "mechanim_test3.mp4");
    test_determinism("mechanim_test.webm", "mechanim_test2.webm", "mechanim_test3.webm");
    test_determinism("mechanim_test.gif", "mechanim_test2.gif", "mechanim_test3.gif");
    test_heap_independence(&sink_mp4, "mechanim_heap1.mp4", "mechanim_heap2.mp4");
    test_heap_independence(&sink_webm, "mechanim_heap1.webm", "mechanim_heap2.webm");
    test_heap_independence(&sink_gif, "mechanim_heap1.gif", "mechanim_heap2.gif");
    test_title(&sink_mp4, "mechanim_title.mp4");
    test_title(&sink_webm, "mechanim_title.webm");
    test_frames();
    test_abort_and_errors();
    /* keep the outputs only when asked (MECHANIM_KEEP=1), for looking at them */
    if (!getenv("MECHANIM_KEEP")) {
        const char *files[] = {"mechanim_test.mp4", "mechanim_test.webm", "mechanim_test.gif",
                               "mechanim_vt_frame0.png", "mechanim_vt_frame29.png"};
        for (size_t i = 0; i < sizeof files / sizeof files[0]; i++)
            unlink(files[i]);
        rmdir(dir);
    } else {
        printf("outputs kept in %s\n", dir);
    }
    return check_exit();
}
