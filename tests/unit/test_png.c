/* test_png.c - pngio: pixel-exact round trips (with and without alpha, both filters), text
 * chunks, reading palette/gray files made by another encoder, and the file-writing contract
 * (errors name the path, no partial or temp file is left behind). */
#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "check.h"
#include "core/image.h"
#include "output/pngio.h"

/* An asymmetric, colour-distinct test image: a red "F" on blue, a green bottom-right
 * corner, a horizontal alpha ramp in the last rows; stride padded past 4*width. */
static Image make_image(int w, int h, int with_alpha)
{
    Image img = {w, h, 4 * w + 12, calloc((size_t)h, (size_t)(4 * w + 12))};
    for (int y = 0; y < h; y++) {
        for (int x = 0; x < w; x++) {
            uint8_t *p = image_row(&img, y) + 4 * x;
            int f = (x >= w / 4 && x < w / 4 + 3) || (y == h / 5 && x >= w / 4 && x < w / 2) ||
                    (y == h / 2 && x >= w / 4 && x < w / 3);
            p[0] = f ? 255 : (uint8_t)(x * 7);
            p[1] = (x > 3 * w / 4 && y > 3 * h / 4) ? 200 : (uint8_t)(y * 3);
            p[2] = f ? 0 : 255;
            p[3] = (with_alpha && y >= h - 4) ? (uint8_t)(x * 255 / (w - 1)) : 255;
        }
    }
    return img;
}

/* 1 when a and b hold the same pixels (strides may differ). */
static int same_pixels(const Image *a, const Image *b)
{
    if (a->width != b->width || a->height != b->height)
        return 0;
    for (int y = 0; y < a->height; y++)
        if (memcmp(image_row(a, y), image_row(b, y), (size_t)a->width * 4) != 0)
            return 0;
    return 1;
}

/* Encode to memory, decode, compare. */
static void round_trip(const char *name, int with_alpha, int filter, int level)
{
    Image img = make_image(37, 23, with_alpha), back;
    PngWriteOptions opt = {.filter = filter, .level = level};
    unsigned char *buf = NULL;
    size_t len = 0;
    char err[256] = "";
    int rc = pngio_write_mem(&img, &opt, &buf, &len);
    CHECK(name, rc == 0 && len > 8 &&
                    pngio_read_mem(buf, len, &back, NULL, NULL, err, sizeof err) == 0 &&
                    same_pixels(&img, &back) && back.stride == 4 * back.width);
    free(buf);
    image_free(&back);
    free(img.rgba);
}

static void test_text(void)
{
    Image img = make_image(8, 6, 1), back;
    const PngText text[] = {{"Software", "mechanim"},
                            {"Title", "Pendulum \xce\xb8(t)"}, /* UTF-8: goes to iTXt */
                            {"mechanim:params", "L=1.0 g=9.81"}};
    PngWriteOptions opt = {.text = text, .n_text = 3};
    unsigned char *buf;
    size_t len;
    PngText *got = NULL;
    int n = 0, ok = 0;
    char err[256];
    if (pngio_write_mem(&img, &opt, &buf, &len) == 0 &&
        pngio_read_mem(buf, len, &back, &got, &n, err, sizeof err) == 0 && n == 3) {
        ok = 1;
        for (int i = 0; i < 3; i++)
            ok &= !strcmp(got[i].key, text[i].key) && !strcmp(got[i].value, text[i].value);
        free(buf);
        image_free(&back);
    }
    CHECK("text chunks read back (tEXt and UTF-8 iTXt)", ok);
    pngio_text_free(&got);
    CHECK("pngio_text_free NULLs the pointer", got == NULL);
    const PngText bad[] = {{"", "x"}};
    PngWriteOptions badopt = {.text = bad, .n_text = 1};
    CHECK("empty text key rejected",
          pngio_write_mem(&img, &badopt, &buf, &len) == -EINVAL && buf == NULL);
    free(img.rgba);
}

/* 1 when the 4-byte chunk type occurs in buf. */
static int has_chunk(const unsigned char *buf, size_t len, const char *type)
{
    for (size_t i = 0; i + 4 <= len; i++)
        if (!memcmp(buf + i, type, 4))
            return 1;
    return 0;
}

/* Same pixels and options -> same bytes (no tIME chunk, nothing time dependent). */
static void test_deterministic(void)
{
    Image img = make_image(64, 40, 1);
    unsigned char *a, *b;
    size_t la, lb;
    pngio_write_mem(&img, NULL, &a, &la);
    pngio_write_mem(&img, NULL, &b, &lb);
    CHECK("encoding twice gives identical bytes", la == lb && !memcmp(a, b, la));
    CHECK("no tIME chunk", !has_chunk(a, la, "tIME") && has_chunk(a, la, "IDAT"));
    free(a);
    free(b);
    free(img.rgba);
}

/* Count directory entries whose name starts with prefix. */
static int count_prefix(const char *dir, const char *prefix)
{
    DIR *d = opendir(dir);
    int n = 0;
    struct dirent *e;
    while (d && (e = readdir(d)))
        n += !strncmp(e->d_name, prefix, strlen(prefix));
    if (d)
        closedir(d);
    return n;
}

static void test_files(void)
{
    char dir[] = "/tmp/mechanim_png_XXXXXX", path[300], err[512] = "";
    Image img = make_image(30, 20, 1), back;
    if (!mkdtemp(dir)) {
        CHECK("mkdtemp", 0);
        return;
    }
    snprintf(path, sizeof path, "%s/out.png", dir);
    int rc = pngio_write_file(path, &img, NULL, err, sizeof err);
    CHECK("write_file succeeds", rc == 0);
    CHECK("no temp file left after success", count_prefix(dir, "out.png") == 1);
    CHECK("read_file gives the same pixels",
          pngio_read_file(path, &back, NULL, NULL, err, sizeof err) == 0 &&
              same_pixels(&img, &back));
    image_free(&back);
    unlink(path);

    /* a directory we may not write into (or one that does not exist, when run as root) */
    snprintf(path, sizeof path, "%s/ro", dir);
    mkdir(path, 0555);
    snprintf(path, sizeof path, "%s/%s/x.png", dir, geteuid() == 0 ? "missing" : "ro");
    err[0] = '\0';
    rc = pngio_write_file(path, &img, NULL, err, sizeof err);
    CHECK("write to unwritable dir fails", rc < 0);
    CHECK("error message names the path", strstr(err, path) != NULL);
    printf("      message: %s\n", err);
    CHECK("no file left in unwritable dir", access(path, F_OK) != 0);
    snprintf(path, sizeof path, "%s/ro", dir);
    CHECK("unwritable dir stays empty", count_prefix(path, "x") == 0);
    rmdir(path);
    rc = pngio_read_file("/nonexistent/y.png", &back, NULL, NULL, err, sizeof err);
    CHECK("read of a missing file names it", rc < 0 && strstr(err, "/nonexistent/y.png"));
    rmdir(dir);
    free(img.rgba);
}

/* Decode palette, gray and 16-bit files written by ffmpeg (another encoder) when present. */
static void test_foreign_formats(void)
{
    static const char *fmts[] = {"pal8", "gray", "rgb48be", "ya8"};
    char cmd[400], path[64], err[256];
    for (int i = 0; i < 4; i++) {
        snprintf(path, sizeof path, "/tmp/mechanim_png_%ld_%s.png", (long)getpid(), fmts[i]);
        snprintf(cmd, sizeof cmd,
                 "ffmpeg -v error -y -f lavfi -i testsrc=size=40x30 -frames:v 1 -pix_fmt %s "
                 "%s",
                 fmts[i], path);
        if (system(cmd) != 0) {
            printf("      (ffmpeg unavailable: %s not tested)\n", fmts[i]);
            continue;
        }
        Image img;
        char name[80];
        snprintf(name, sizeof name, "reads %s PNG as RGBA8", fmts[i]);
        int rc = pngio_read_file(path, &img, NULL, NULL, err, sizeof err);
        CHECK(name, rc == 0 && img.width == 40 && img.height == 30 && img.rgba[3] == 255);
        image_free(&img);
        unlink(path);
    }
}

int main(void)
{
    round_trip("round trip RGBA, filter NONE", 1, 0, 0);
    round_trip("round trip RGBA, adaptive filter, level 9", 1, 1, 9);
    round_trip("round trip opaque (stored as RGB)", 0, 0, 1);
    test_text();
    test_deterministic();
    test_files();
    test_foreign_formats();
    Image none = {0};
    unsigned char *buf = (unsigned char *)&none;
    size_t len = 1;
    CHECK("empty image rejected",
          pngio_write_mem(&none, NULL, &buf, &len) == -EINVAL && buf == NULL && len == 0);
    return check_exit();
}
