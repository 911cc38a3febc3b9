/* sink.c - choosing a sink from an output path. The sink tables themselves live in
 * sink_png.c, sink_frames.c and sink_video.c. */
#include "output/sink.h"

#include <ctype.h>
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* 1 when path holds a "%d"-style conversion: '%', optional '0', digits, 'd'. */
static int has_frame_pattern(const char *path)
{
    for (const char *p = strchr(path, '%'); p; p = strchr(p + 1, '%')) {
        const char *q = p + 1;
        while (isdigit((unsigned char)*q))
            q++;
        if (*q == 'd')
            return 1;
    }
    return 0;
}

/* 1 when path ends in ext, ignoring case. */
static int ends_with(const char *path, const char *ext)
{
    size_t n = strlen(path), m = strlen(ext);
    if (n <= m)
        return 0;
    for (size_t i = 0; i < m; i++)
        if (tolower((unsigned char)path[n - m + i]) != ext[i])
            return 0;
    return 1;
}

static const SinkClass *const every_sink[] = {&sink_png, &sink_frames, &sink_mp4, &sink_webm,
                                              &sink_gif};

const SinkClass *sink_for_path(const char *path)
{
    struct stat st;
    if (!path || !path[0] || !strcmp(path, "-"))
        return NULL;
    if (has_frame_pattern(path) || path[strlen(path) - 1] == '/')
        return &sink_frames;
    /* a file extension decides before an existing directory does: "-o d.png" where d.png is a
     * directory is an error of the png sink, not a frame sequence inside it */
    for (size_t i = 0; i < sizeof every_sink / sizeof every_sink[0]; i++)
        if (every_sink[i] != &sink_frames && ends_with(path, every_sink[i]->ext))
            return every_sink[i];
    if (stat(path, &st) == 0 && S_ISDIR(st.st_mode))
        return &sink_frames;
    return NULL;
}

const SinkClass *sink_by_name(const char *name)
{
    for (size_t i = 0; name && i < sizeof every_sink / sizeof every_sink[0]; i++)
        if (!strcmp(name, every_sink[i]->name))
            return every_sink[i];
    return NULL;
}

int sink_text_copy(PngText **out, const PngText *src, int n)
{
    *out = NULL;
    if (n <= 0 || !src)
        return 0;
    size_t size = (size_t)n * sizeof(PngText);
    for (int i = 0; i < n; i++)
        size += strlen(src[i].key ? src[i].key : "") + strlen(src[i].value ? src[i].value : "") + 2;
    PngText *t = malloc(size);
    if (!t)
        return -ENOMEM;
    char *p = (char *)(t + n);
    for (int i = 0; i < n; i++) {
        const char *k = src[i].key ? src[i].key : "", *v = src[i].value ? src[i].value : "";
        t[i].key = strcpy(p, k);
        p += strlen(k) + 1;
        t[i].value = strcpy(p, v);
        p += strlen(v) + 1;
    }
    *out = t;
    return 0;
}
