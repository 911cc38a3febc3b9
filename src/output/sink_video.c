/* sink_video.c - the video sinks through FFmpeg's libraries: H.264 in MP4 (libx264), VP9 in
 * WebM (libvpx-vp9), both yuv420p BT.709 limited range via libswscale, and GIF (pal8, one
 * palette chosen from frame 0). Output goes through output/outfile.h: a temp file renamed on
 * finish, or written directly to a pipe or device (MP4 fragmented there, as it cannot seek). */
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/cpu.h>
#include <libavutil/dict.h>
#include <libavutil/error.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>

#include "output/outfile.h"
#include "output/sink.h"

/* What differs between the three video formats. */
typedef struct VideoKind {
    const char *name;    /* sink name for messages */
    const char *format;  /* libavformat muxer */
    const char *encoder; /* libavcodec encoder */
    enum AVPixelFormat pix_fmt;
    int default_crf; /* 0: no CRF */
    int needs_even;  /* yuv420p needs even width and height */
} VideoKind;

static const VideoKind kind_mp4 = {
    "mp4", "mp4", "libx264", AV_PIX_FMT_YUV420P, SINK_DEFAULT_CRF_MP4, 1};
static const VideoKind kind_webm = {
    "webm", "webm", "libvpx-vp9", AV_PIX_FMT_YUV420P, SINK_DEFAULT_CRF_WEBM, 1};
static const VideoKind kind_gif = {"gif", "gif", "gif", AV_PIX_FMT_PAL8, 0, 0};

/* Direct-mapped cache size of the GIF colour lookup (entries, a power of two). */
#define GIF_CACHE 16384
/* The most frequent colours of frame 0 kept exactly in the GIF palette. */
#define GIF_EXACT 32

/* The GIF palette and its nearest-colour cache. */
typedef struct GifPalette {
    uint32_t rgb[256];             /* 0xRRGGBB */
    int n;                         /* entries used */
    uint32_t cache_key[GIF_CACHE]; /* rgb + 1 (0 = empty) */
    uint8_t cache_val[GIF_CACHE];
} GifPalette;

typedef struct VideoSink {
    const VideoKind *kind;
    OutFile file; /* the reserved temp file the muxer writes */
    int width, height, fps;
    AVFormatContext *fmt;
    AVCodecContext *enc;
    AVStream *st;
    AVFrame *frame;
    AVPacket *pkt;
    struct SwsContext *sws; /* RGBA -> yuv420p; NULL for GIF */
    GifPalette *pal;        /* GIF only; n == 0 until frame 0 */
    int64_t next_pts;       /* pts of the next frame, in 1/fps */
    int header_written, failed;
} VideoSink;

/* Write "<what> '<path>': <FFmpeg's text for code>" into err and return code. */
static int av_fail(char *err, size_t errsz, const char *what, const char *path, int code)
{
    char buf[AV_ERROR_MAX_STRING_SIZE] = "";
    av_strerror(code, buf, sizeof buf);
    snprintf(err, errsz, "%s '%s': %s", what, path, buf);
    return code < 0 ? code : -EIO;
}

/* Free everything; remove the temp file unless it was committed. Safe on partial state. */
static void video_free(VideoSink *s)
{
    if (!s)
        return;
    if (s->fmt && s->fmt->pb)
        avio_closep(&s->fmt->pb);
    avformat_free_context(s->fmt);
    avcodec_free_context(&s->enc);
    av_frame_free(&s->frame);
    av_packet_free(&s->pkt);
    sws_freeContext(s->sws);
    free(s->pal);
    outfile_discard(&s->file);
    free(s);
}

/* ---- GIF palette: chosen from frame 0, exact for its most frequent colours ---- */

/* One colour of frame 0 and how many pixels have it. */
typedef struct ColorCount {
    uint32_t rgb;
    uint32_t count;
    uint32_t key; /* sort key of the median cut: channel value << 24 | rgb */
} ColorCount;

/* Sort n 24-bit keys ascending: three 8-bit LSD radix passes through tmp. */
static void radix_sort24(uint32_t *a, uint32_t *tmp, size_t n)
{
    for (int shift = 0; shift < 24; shift += 8) {
        size_t bucket[257] = {0};
        for (size_t i = 0; i < n; i++)
            bucket[((a[i] >> shift) & 255) + 1]++;
        for (int b = 0; b < 256; b++)
            bucket[b + 1] += bucket[b];
        for (size_t i = 0; i < n; i++)
            tmp[bucket[(a[i] >> shift) & 255]++] = a[i];
        memcpy(a, tmp, n * sizeof *a);
    }
}

/* The distinct colours of img with their pixel counts, ascending by colour (alpha ignored).
 * Returns a malloc'd array and its length in *n, or NULL when out of memory. */
static ColorCount *count_colors(const Image *img, size_t *n)
{
    size_t total = (size_t)img->width * (size_t)img->height, k = 0;
    uint32_t *a = malloc(total * sizeof *a), *tmp = malloc(total * sizeof *tmp);
    ColorCount *out = NULL;
    if (a && tmp) {
        for (int y = 0; y < img->height; y++) {
            const uint8_t *p = image_row(img, y);
            for (int x = 0; x < img->width; x++, p += 4)
                a[k++] = (uint32_t)p[0] << 16 | (uint32_t)p[1] << 8 | p[2];
        }
        radix_sort24(a, tmp, total);
        out = malloc(total * sizeof *out);
    }
    if (out) {
        k = 0;
        for (size_t i = 0; i < total; i++) {
            if (k && out[k - 1].rgb == a[i])
                out[k - 1].count++;
            else
                out[k++] = (ColorCount){a[i], 1, 0};
        }
        *n = k;
    }
    free(a);
    free(tmp);
    return out;
}

/* Channel c (0 = R, 1 = G, 2 = B) of a 0xRRGGBB colour. */
static int channel(uint32_t rgb, int c)
{
    return (int)(rgb >> (16 - 8 * c)) & 255;
}

/* Ascending by the precomputed key (channel value, then colour: a total order). */
static int cmp_by_key(const void *pa, const void *pb)
{
    const ColorCount *a = pa, *b = pb;
    return (a->key > b->key) - (a->key < b->key);
}

/* Most frequent first; ties by colour. */
static int cmp_by_count(const void *pa, const void *pb)
{
    const ColorCount *a = pa, *b = pb;
    if (a->count != b->count)
        return a->count < b->count ? 1 : -1;
    return (a->rgb > b->rgb) - (a->rgb < b->rgb);
}

/* A median-cut box: colours [lo, hi) of the working array. */
typedef struct Box {
    size_t lo, hi;
} Box;

/* The widest channel of a box and its extent (max - min). */
static int box_widest(const ColorCount *c, Box b, int *extent)
{
    int lo[3] = {255, 255, 255}, hi[3] = {0, 0, 0}, best = 0;
    for (size_t i = b.lo; i < b.hi; i++)
        for (int ch = 0; ch < 3; ch++) {
            int v = channel(c[i].rgb, ch);
            lo[ch] = v < lo[ch] ? v : lo[ch];
            hi[ch] = v > hi[ch] ? v : hi[ch];
        }
    for (int ch = 1; ch < 3; ch++)
        if (hi[ch] - lo[ch] > hi[best] - lo[best])
            best = ch;
    *extent = hi[best] - lo[best];
    return best;
}

/* The count-weighted mean colour of a box, rounded. */
static uint32_t box_mean(const ColorCount *c, Box b)
{
    double sum[3] = {0, 0, 0}, w = 0;
    for (size_t i = b.lo; i < b.hi; i++) {
        for (int ch = 0; ch < 3; ch++)
            sum[ch] += (double)channel(c[i].rgb, ch) * c[i].count;
        w += c[i].count;
    }
    uint32_t rgb = 0;
    for (int ch = 0; ch < 3; ch++)
        rgb = rgb << 8 | (uint32_t)(sum[ch] / w + 0.5);
    return rgb;
}

/* Split the box with the widest channel extent at its pixel-weighted median. Returns 0 when
 * no box can be split. */
static int split_one(ColorCount *c, Box *boxes, int *nbox)
{
    int pick = -1, pick_ch = 0, pick_ext = 0;
    for (int i = 0; i < *nbox; i++) {
        int ext, ch = box_widest(c, boxes[i], &ext);
        if (boxes[i].hi - boxes[i].lo > 1 && ext > pick_ext) {
            pick = i, pick_ch = ch, pick_ext = ext;
        }
    }
    if (pick < 0)
        return 0;
    Box b = boxes[pick];
    for (size_t i = b.lo; i < b.hi; i++)
        c[i].key = (uint32_t)channel(c[i].rgb, pick_ch) << 24 | c[i].rgb;
    qsort(c + b.lo, b.hi - b.lo, sizeof *c, cmp_by_key);
    double total = 0, acc = 0;
    for (size_t i = b.lo; i < b.hi; i++)
        total += c[i].count;
    size_t mid = b.lo + 1;
    for (size_t i = b.lo; i < b.hi - 1; i++, mid = i + 1)
        if ((acc += c[i].count) >= total / 2)
            break;
    boxes[pick].hi = mid;
    boxes[(*nbox)++] = (Box){mid, b.hi};
    return 1;
}

/* Palette of frame 0: all colours when there are at most 256; else the GIF_EXACT most
 * frequent colours exactly (background, line colours) plus a median cut of the rest. */
static int gif_build_palette(GifPalette *pal, const Image *img)
{
    size_t n = 0;
    ColorCount *c = count_colors(img, &n);
    if (!c)
        return -ENOMEM;
    pal->n = 0;
    size_t exact = n <= 256 ? n : GIF_EXACT;
    if (n > 256)
        qsort(c, n, sizeof *c, cmp_by_count);
    for (size_t i = 0; i < exact; i++)
        pal->rgb[pal->n++] = c[i].rgb;
    if (n > 256) {
        Box boxes[256] = {{exact, n}};
        int nbox = 1;
        while (nbox < 256 - GIF_EXACT && split_one(c, boxes, &nbox))
            ;
        for (int i = 0; i < nbox; i++)
            pal->rgb[pal->n++] = box_mean(c, boxes[i]);
    }
    free(c);
    memset(pal->cache_key, 0, sizeof pal->cache_key);
    return 0;
}

/* Index of the palette entry nearest to rgb (squared RGB distance, lowest index on ties),
 * through the direct-mapped cache. */
static uint8_t gif_nearest(GifPalette *pal, uint32_t rgb)
{
    uint32_t slot = (rgb * 2654435761u) >> 18 & (GIF_CACHE - 1);
    if (pal->cache_key[slot] == rgb + 1)
        return pal->cache_val[slot];
    int best = 0, best_d = 1 << 30;
    for (int i = 0; i < pal->n; i++) {
        int dr = channel(rgb, 0) - channel(pal->rgb[i], 0);
        int dg = channel(rgb, 1) - channel(pal->rgb[i], 1);
        int db = channel(rgb, 2) - channel(pal->rgb[i], 2);
        int d = dr * dr + dg * dg + db * db;
        if (d < best_d)
            best = i, best_d = d;
    }
    pal->cache_key[slot] = rgb + 1;
    pal->cache_val[slot] = (uint8_t)best;
    return (uint8_t)best;
}

/* Map an RGBA frame onto the palette into a PAL8 AVFrame (no dithering). */
static void gif_map_frame(GifPalette *pal, const Image *img, AVFrame *f)
{
    uint32_t *dst_pal = (uint32_t *)f->data[1];
    for (int i = 0; i < 256; i++)
        dst_pal[i] = 0xFF000000u | (i < pal->n ? pal->rgb[i] : 0);
    for (int y = 0; y < img->height; y++) {
        const uint8_t *p = image_row(img, y);
        uint8_t *d = f->data[0] + (size_t)y * (size_t)f->linesize[0];
        for (int x = 0; x < img->width; x++, p += 4)
            d[x] = gif_nearest(pal, (uint32_t)p[0] << 16 | (uint32_t)p[1] << 8 | p[2]);
    }
}

/* ---- opening ---- */

/* Check the size, rate and encoder availability before touching the file system. */
static int video_check(const VideoKind *k, const char *path, const SinkOptions *opt,
                       const AVCodec **codec, char *err, size_t errsz)
{
    if (opt->width <= 0 || opt->height <= 0 || opt->fps < 0 ||
        (k->needs_even && (opt->width % 2 || opt->height % 2))) {
        snprintf(err, errsz, "frame size %dx%d%s is not valid for %s output '%s'%s", opt->width,
                 opt->height, opt->fps < 0 ? " or fps" : "", k->name, path,
                 k->needs_even ? " (width and height must be even)" : "");
        return -EINVAL;
    }
    *codec = avcodec_find_encoder_by_name(k->encoder);
    if (!*codec) {
        snprintf(err, errsz, "FFmpeg has no '%s' encoder: cannot write %s output '%s'", k->encoder,
                 k->name, path);
        return -ENOSYS;
    }
    return 0;
}

/* x264's AVX-512 kernels (r3095, Debian 12) read memory they never wrote: with them the
 * bitstream, and so the decoded pixels, depended on what the heap held (MALLOC_PERTURB_
 * changed it at 320x180 and 960x540; the AVX2, SSE and C kernels give one stream whatever the
 * heap holds). On a CPU with AVX-512, hand x264 its flags less AVX-512 ("asm=..."); elsewhere
 * leave x264's own detection. Writes "" when nothing is to be set. */
static void x264_asm_flags(char *buf, size_t n)
{
    buf[0] = '\0';
#if defined(__x86_64__) || defined(__i386__)
    static const struct {
        int av;
        const char *x264;
    } map[] = {{AV_CPU_FLAG_MMXEXT, "MMX2"},  {AV_CPU_FLAG_SSE, "SSE"},
               {AV_CPU_FLAG_SSE2, "SSE2"},    {AV_CPU_FLAG_SSE3, "SSE3"},
               {AV_CPU_FLAG_SSSE3, "SSSE3"},  {AV_CPU_FLAG_SSE4, "SSE4.1"},
               {AV_CPU_FLAG_SSE42, "SSE4.2"}, {AV_CPU_FLAG_AVX, "AVX"},
               {AV_CPU_FLAG_XOP, "XOP"},      {AV_CPU_FLAG_FMA4, "FMA4"},
               {AV_CPU_FLAG_FMA3, "FMA3"},    {AV_CPU_FLAG_BMI1, "BMI1,LZCNT"},
               {AV_CPU_FLAG_BMI2, "BMI2"},    {AV_CPU_FLAG_AVX2, "AVX2"}};
    int have = av_get_cpu_flags();
    if (!(have & AV_CPU_FLAG_AVX512))
        return;
    size_t k = 0;
    for (size_t i = 0; i < sizeof map / sizeof map[0] && k < n; i++)
        if (have & map[i].av)
            k += (size_t)snprintf(buf + k, n - k, "%s%s", k ? "," : "asm=", map[i].x264);
#else
    (void)n;
#endif
}

/* The encoder options of each kind, as libavcodec private options. */
static void video_codec_opts(const VideoKind *k, const SinkOptions *opt, AVDictionary **d)
{
    int crf = opt->crf ? opt->crf : k->default_crf;
    if (k == &kind_mp4) {
        av_dict_set(d, "preset", opt->preset ? opt->preset : SINK_DEFAULT_PRESET, 0);
        av_dict_set_int(d, "crf", crf, 0);
        char flags[200];
        x264_asm_flags(flags, sizeof flags);
        if (flags[0])
            av_dict_set(d, "x264-params", flags, 0);
    } else if (k == &kind_webm) {
        av_dict_set_int(d, "crf", crf, 0);
        /* "good" quality at speed 4 and row multithreading: a few times faster than the
         * default speed 1 at similar quality for line art */
        av_dict_set(d, "deadline", "good", 0);
        av_dict_set_int(d, "cpu-used", 4, 0);
        av_dict_set_int(d, "row-mt", 1, 0);
    }
}

/* Allocate, configure and open the encoder. */
static int video_open_encoder(VideoSink *s, const AVCodec *codec, const SinkOptions *opt,
                              const char *path, char *err, size_t errsz)
{
    AVCodecContext *e = s->enc = avcodec_alloc_context3(codec);
    if (!e)
        return av_fail(err, errsz, "cannot allocate encoder for", path, AVERROR(ENOMEM));
    e->width = s->width;
    e->height = s->height;
    e->pix_fmt = s->kind->pix_fmt;
    e->time_base = (AVRational){1, s->fps};
    e->framerate = (AVRational){s->fps, 1};
    e->sample_aspect_ratio = (AVRational){1, 1};
    e->thread_count = opt->threads;
    e->flags |= AV_CODEC_FLAG_BITEXACT;
    if (s->kind->pix_fmt == AV_PIX_FMT_YUV420P) {
        e->color_primaries = AVCOL_PRI_BT709;
        e->color_trc = AVCOL_TRC_BT709;
        e->colorspace = AVCOL_SPC_BT709;
        e->color_range = AVCOL_RANGE_MPEG;
        e->bit_rate = 0; /* constant quality (CRF) */
    }
    if (s->fmt->oformat->flags & AVFMT_GLOBALHEADER)
        e->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    AVDictionary *d = NULL;
    video_codec_opts(s->kind, opt, &d);
    int rc = avcodec_open2(e, codec, &d);
    av_dict_free(&d);
    if (rc < 0) {
        char what[96];
        snprintf(what, sizeof what, "cannot open the %s encoder (preset '%s'?) for",
                 s->kind->encoder, opt->preset ? opt->preset : SINK_DEFAULT_PRESET);
        return av_fail(err, errsz, s->kind == &kind_mp4 ? what : "cannot open encoder for", path,
                       rc);
    }
    return 0;
}

/* Container metadata from the text entries: "Title" -> title, "Comment" -> comment. */
static void video_set_metadata(AVFormatContext *fmt, const SinkOptions *opt)
{
    for (int i = 0; opt->text && i < opt->n_text; i++) {
        const char *key = opt->text[i].key, *value = opt->text[i].value;
        if (key && value && !strcmp(key, "Title"))
            av_dict_set(&fmt->metadata, "title", value, 0);
        else if (key && value && !strcmp(key, "Comment"))
            av_dict_set(&fmt->metadata, "comment", value, 0);
    }
}

/* The muxer: output context on the temp name, one stream, the header. */
static int video_open_muxer(VideoSink *s, const AVCodec *codec, const SinkOptions *opt,
                            const char *path, char *err, size_t errsz)
{
    char url[OUTFILE_PATH_MAX + 16];
    outfile_url(&s->file, url, sizeof url);
    int rc = avformat_alloc_output_context2(&s->fmt, NULL, s->kind->format, url);
    if (rc < 0)
        return av_fail(err, errsz, "cannot create muxer for", path, rc);
    /* no random UIDs, dates or version strings: same frames, same bytes */
    s->fmt->flags |= AVFMT_FLAG_BITEXACT;
    video_set_metadata(s->fmt, opt);
    if (!(s->st = avformat_new_stream(s->fmt, NULL)))
        return av_fail(err, errsz, "cannot create stream for", path, AVERROR(ENOMEM));
    if ((rc = video_open_encoder(s, codec, opt, path, err, errsz)) < 0)
        return rc;
    if ((rc = avcodec_parameters_from_context(s->st->codecpar, s->enc)) < 0)
        return av_fail(err, errsz, "cannot set stream parameters for", path, rc);
    s->st->time_base = s->enc->time_base;
    s->st->avg_frame_rate = s->enc->framerate;
    if ((rc = avio_open(&s->fmt->pb, url, AVIO_FLAG_WRITE)) < 0)
        return av_fail(err, errsz, "cannot write", path, rc);
    AVDictionary *d = NULL;
    /* +faststart seeks back to move the index to the front; a pipe or device cannot seek,
     * so there the MP4 is fragmented (an index per fragment) and streams */
    if (s->kind == &kind_mp4 && s->file.mode == OUTFILE_REPLACE)
        av_dict_set(&d, "movflags", "+faststart", 0);
    else if (s->kind == &kind_mp4)
        av_dict_set(&d, "movflags", "+frag_keyframe+empty_moov+default_base_moof", 0);
    if (s->kind == &kind_gif)
        av_dict_set(&d, "loop", "0", 0); /* forever */
    rc = avformat_write_header(s->fmt, &d);
    av_dict_free(&d);
    if (rc < 0)
        return av_fail(err, errsz, "cannot write header of", path, rc);
    s->header_written = 1;
    return 0;
}

/* The reusable frame, the packet, and the RGBA -> yuv420p BT.709 limited-range converter. */
static int video_alloc_buffers(VideoSink *s, const char *path, char *err, size_t errsz)
{
    s->frame = av_frame_alloc();
    s->pkt = av_packet_alloc();
    if (!s->frame || !s->pkt)
        return av_fail(err, errsz, "cannot allocate frame for", path, AVERROR(ENOMEM));
    s->frame->format = s->kind->pix_fmt;
    s->frame->width = s->width;
    s->frame->height = s->height;
    int rc = av_frame_get_buffer(s->frame, 0);
    if (rc < 0)
        return av_fail(err, errsz, "cannot allocate frame for", path, rc);
    if (s->kind == &kind_gif) {
        if (!(s->pal = calloc(1, sizeof *s->pal)))
            return av_fail(err, errsz, "cannot allocate palette for", path, AVERROR(ENOMEM));
        return 0;
    }
    s->frame->color_primaries = AVCOL_PRI_BT709;
    s->frame->color_trc = AVCOL_TRC_BT709;
    s->frame->colorspace = AVCOL_SPC_BT709;
    s->frame->color_range = AVCOL_RANGE_MPEG;
    /* same size: only the chroma is resampled (bilinear); bit-exact C paths */
    s->sws = sws_getContext(s->width, s->height, AV_PIX_FMT_RGBA, s->width, s->height,
                            AV_PIX_FMT_YUV420P, SWS_BILINEAR | SWS_ACCURATE_RND | SWS_BITEXACT,
                            NULL, NULL, NULL);
    const int *bt709 = sws_getCoefficients(SWS_CS_ITU709);
    if (!s->sws || sws_setColorspaceDetails(s->sws, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16) < 0)
        return av_fail(err, errsz, "cannot set up colour conversion for", path, AVERROR(EINVAL));
    return 0;
}

/* Quiet FFmpeg's own logging (library code never prints) unless the program chose a level:
 * only the untouched default (AV_LOG_INFO) is lowered. */
static void video_quiet_logs(void)
{
    if (av_log_get_level() == AV_LOG_INFO)
        av_log_set_level(AV_LOG_QUIET);
}

static int video_open(const VideoKind *k, void **state, const char *path, const SinkOptions *opt,
                      char *err, size_t errsz)
{
    const AVCodec *codec = NULL;
    *state = NULL;
    int rc = video_check(k, path, opt, &codec, err, errsz);
    if (rc < 0)
        return rc;
    video_quiet_logs();
    VideoSink *s = calloc(1, sizeof *s);
    if (!s) {
        snprintf(err, errsz, "out of memory opening '%s'", path);
        return -ENOMEM;
    }
    s->kind = k;
    s->width = opt->width;
    s->height = opt->height;
    s->fps = opt->fps ? opt->fps : 30;
    rc = outfile_reserve(&s->file, path, err, errsz);
    if (rc == 0)
        rc = video_open_muxer(s, codec, opt, path, err, errsz);
    if (rc == 0)
        rc = video_alloc_buffers(s, path, err, errsz);
    if (rc < 0) {
        video_free(s);
        return rc;
    }
    *state = s;
    return 0;
}

/* ---- encoding ---- */

/* Send one frame (NULL = flush) and mux every packet the encoder has ready. */
static int video_encode(VideoSink *s, AVFrame *frame, char *err, size_t errsz)
{
    const char *path = s->file.path;
    int rc = avcodec_send_frame(s->enc, frame);
    if (rc < 0)
        return av_fail(err, errsz, "cannot encode a frame of", path, rc);
    for (;;) {
        rc = avcodec_receive_packet(s->enc, s->pkt);
        if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF)
            return 0;
        if (rc < 0)
            return av_fail(err, errsz, "cannot encode a frame of", path, rc);
        /* one frame per packet: frame k spans [k, k+1) / fps */
        if (s->pkt->duration <= 0)
            s->pkt->duration = 1;
        av_packet_rescale_ts(s->pkt, s->enc->time_base, s->st->time_base);
        s->pkt->stream_index = s->st->index;
        rc = av_interleaved_write_frame(s->fmt, s->pkt);
        if (rc < 0)
            return av_fail(err, errsz, "cannot write", path, rc);
    }
}

/* Convert an RGBA image into the encoder's frame (colour conversion or palette mapping). */
static int video_fill_frame(VideoSink *s, const Image *img)
{
    int rc = av_frame_make_writable(s->frame);
    if (rc < 0)
        return rc;
    if (s->pal) {
        if (s->pal->n == 0 && (rc = gif_build_palette(s->pal, img)) < 0)
            return AVERROR(-rc);
        gif_map_frame(s->pal, img, s->frame);
        return 0;
    }
    const uint8_t *src[4] = {img->rgba, NULL, NULL, NULL};
    const int src_stride[4] = {img->stride, 0, 0, 0};
    rc = sws_scale(s->sws, src, src_stride, 0, s->height, s->frame->data, s->frame->linesize);
    return rc == s->height ? 0 : AVERROR(EINVAL);
}

static int video_write(void *state, const Image *img, char *err, size_t errsz)
{
    VideoSink *s = state;
    const char *path = s->file.path;
    if (s->failed) {
        snprintf(err, errsz, "'%s' failed earlier: no more frames accepted", path);
        return -EIO;
    }
    if (img->width != s->width || img->height != s->height) {
        snprintf(err, errsz, "frame is %dx%d, '%s' was opened for %dx%d", img->width, img->height,
                 path, s->width, s->height);
        return -EINVAL;
    }
    int rc = video_fill_frame(s, img);
    if (rc < 0) {
        s->failed = 1;
        return av_fail(err, errsz, "cannot convert a frame of", path, rc);
    }
    s->frame->pts = s->next_pts++;
    rc = video_encode(s, s->frame, err, errsz);
    s->failed = rc < 0;
    return rc;
}

/* GIF delays are whole 1/100 s: the muxer takes each frame's delay from the rounded pts
 * difference; set the last frame's delay so the total is round(100 * N / fps). */
static void gif_set_final_delay(VideoSink *s)
{
    int64_t n = s->next_pts, f = s->fps;
    int64_t end = (100 * n + f / 2) / f, last = (100 * (n - 1) + f / 2) / f;
    av_opt_set_int(s->fmt->priv_data, "final_delay", end - last, 0);
}

static int video_finish(void *state, char *err, size_t errsz)
{
    VideoSink *s = state;
    const char *path = s->file.path;
    int rc = 0;
    if (s->failed || s->next_pts == 0) {
        if (!s->failed)
            snprintf(err, errsz, "no frame was written to '%s'", path);
        else
            snprintf(err, errsz, "'%s' failed earlier: output removed", path);
        rc = s->failed ? -EIO : -EINVAL;
    }
    if (rc == 0)
        rc = video_encode(s, NULL, err, errsz);
    if (rc == 0 && s->kind == &kind_gif)
        gif_set_final_delay(s);
    if (rc == 0 && (rc = av_write_trailer(s->fmt)) < 0)
        av_fail(err, errsz, "cannot finish", path, rc);
    if (rc == 0 && (rc = avio_closep(&s->fmt->pb)) < 0)
        av_fail(err, errsz, "cannot write", path, rc);
    if (rc == 0)
        rc = outfile_commit(&s->file, err, errsz);
    video_free(s);
    return rc;
}

static void video_abort(void *state)
{
    VideoSink *s = state;
    /* FFmpeg 5.1's gif muxer frees its held-back packet only in write_trailer: run it (into
     * the temp file, which is removed anyway) so an abort does not leak */
    if (s->kind == &kind_gif && s->header_written && s->next_pts > 0)
        av_write_trailer(s->fmt);
    video_free(s);
}

static int mp4_open(void **st, const char *path, const SinkOptions *o, char *e, size_t n)
{
    return video_open(&kind_mp4, st, path, o, e, n);
}

static int webm_open(void **st, const char *path, const SinkOptions *o, char *e, size_t n)
{
    return video_open(&kind_webm, st, path, o, e, n);
}

static int gif_open(void **st, const char *path, const SinkOptions *o, char *e, size_t n)
{
    return video_open(&kind_gif, st, path, o, e, n);
}

const SinkClass sink_mp4 = {"mp4", ".mp4", mp4_open, video_write, video_finish, video_abort};
const SinkClass sink_webm = {"webm", ".webm", webm_open, video_write, video_finish, video_abort};
const SinkClass sink_gif = {"gif", ".gif", gif_open, video_write, video_finish, video_abort};
