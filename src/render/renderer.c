/* renderer.c - GL context, programs, buffers and the per-frame draw of a DrawList.
 * geom.c turns the list into quads and commands; this file uploads them, runs the commands in
 * item order (polylines in two passes so each pixel blends once per polyline with its largest
 * coverage), and reads the framebuffer back into a top-down Image. */
#include "render/renderer.h"

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render/atlas.h"
#include "render/geom.h"
#include "render/glctx.h"
#include "render/glfuncs.h"
#include "render/shader.h"

#ifndef MECHANIM_SHADER_DIR
#define MECHANIM_SHADER_DIR "shaders"
#endif

/* Depth bands for the polyline passes: each polyline gets BAND_UNITS depth units below the
 * previous one (256 coverage levels, 4 units apart), so 16000 polylines per depth clear. */
enum { BAND_UNITS = 1024, MAX_BANDS = 16000, DEPTH_MAX = 16777215 };

/* Initial and largest glyph atlas size, texels. */
enum { ATLAS_W = 1024, ATLAS_H = 256, ATLAS_MAX_H = 4096 };

/* The renderer's programs: geom's, plus the colour pass of the polyline alpha path. */
enum { PROG_RESOLVE = GEOM_NPROGS, N_PROGS };

/* Uniform locations of one program (-1 where a program lacks one: glUniform ignores it). */
typedef struct ProgLocs {
    GLint viewport, depth_base, alpha_path, edges, atlas, atlas_size;
} ProgLocs;

struct Renderer {
    const GlCtxBackend *backend;
    GlCtx *ctx;
    GlFuncs gl;
    Font *font;
    char *gl_id;       /* "backend; vendor; renderer; version; GLSL x", made at set-up */
    char *fingerprint; /* gl_id and the font's fingerprint, made when first asked for */
    char summary[160]; /* "renderer, Mesa x.y.z": the fingerprint in words */
    char err[512];
    GLuint progs[N_PROGS];
    ProgLocs locs[N_PROGS];
    GLuint vao[GEOM_NSTREAMS], vbo[GEOM_NSTREAMS];
    size_t vbo_cap[GEOM_NSTREAMS]; /* bytes allocated in each VBO */
    GLuint ibo;
    int ibo_quads; /* quads the index buffer covers */
    uint32_t *indices;
    GLuint edge_buf, edge_tex;
    size_t edge_cap;
    GLuint atlas_tex;
    GLuint fbo, rb_color, rb_depth;
    int fb_w, fb_h;
    uint8_t *readback; /* bottom-up rows from glReadPixels */
    uint8_t *unpremul; /* [alpha][premultiplied value] -> straight value, 64 KiB */
    size_t readback_cap;
    GeomFrame frame;
    Atlas atlas;
    int band, stencil_ref; /* polyline pass counters since the last depth clear */
    int clip;              /* current scissor: clip index, -1 none, -2 unknown */
    int alpha_path;        /* this frame's polylines use the alpha path (opaque bg) */
};

/* The program variants: body file, name, #define block. */
static const ShaderDesc k_programs[N_PROGS] = {
    [GEOM_STROKE] = {"stroke.glsl", "solid", "#define DASHED 0\n#define RESOLVE 0\n"},
    [GEOM_STROKE_DASHED] = {"stroke.glsl", "dashed", "#define DASHED 1\n#define RESOLVE 0\n"},
    [PROG_RESOLVE] = {"stroke.glsl", "resolve", "#define DASHED 0\n#define RESOLVE 1\n"},
    [GEOM_DISC] = {"shape.glsl", "disc", "#define SHAPE 1\n"},
    [GEOM_POLYGON] = {"shape.glsl", "polygon", "#define SHAPE 2\n"},
    [GEOM_ARROW] = {"shape.glsl", "arrow", "#define SHAPE 3\n"},
    [GEOM_TEXT] = {"text.glsl", "text", NULL},
};

/* Vertex attributes of each stream: location, float count, byte offset; then the stride. */
typedef struct AttribDesc {
    int loc, size, offset;
} AttribDesc;
static const AttribDesc k_attribs[GEOM_NSTREAMS][6] = {
    [GEOM_S_STROKE] = {{0, 4, 0}, {1, 4, 16}, {2, 4, 32}, {3, 4, 48}, {-1, 0, 0}},
    [GEOM_S_SHAPE] = {{0, 2, 0}, {1, 4, 8}, {2, 4, 24}, {3, 4, 40}, {4, 4, 56}, {-1, 0, 0}},
    [GEOM_S_TEXT] = {{0, 2, 0}, {1, 2, 8}, {2, 4, 16}, {3, 1, 32}, {-1, 0, 0}},
};
static const int k_strides[GEOM_NSTREAMS] = {sizeof(GeomStrokeVert), sizeof(GeomShapeVert),
                                             sizeof(GeomTextVert)};

const char *renderer_backend_name(const Renderer *r)
{
    return r->backend->name;
}

/* The font's part is made on first use: digesting the font files takes milliseconds that a
 * render which never asks (all but `check`) need not spend. */
const char *renderer_fingerprint(const Renderer *cr)
{
    Renderer *r = (Renderer *)cr; /* the full string is a cache */
    if (!r->fingerprint && r->font) {
        const char *font = font_fingerprint(r->font);
        size_t n = strlen(r->gl_id) + 2 + strlen(font) + 1;
        r->fingerprint = malloc(n);
        if (r->fingerprint)
            snprintf(r->fingerprint, n, "%s; %s", r->gl_id, font);
    }
    return r->fingerprint ? r->fingerprint : r->gl_id;
}

const char *renderer_summary(const Renderer *r)
{
    return r->summary;
}

const char *renderer_last_error(const Renderer *r)
{
    return r->err;
}

/* "vendor; renderer; version; GLSL x" into a malloc'd string: what decides the pixels. The
 * context backend (OSMesa or EGL) does not: both render the same driver into the same kind of
 * framebuffer, and every scene's digests agree across them. */
static int make_gl_id(Renderer *r)
{
    const GlFuncs *gl = &r->gl;
    const char *s[4] = {(const char *)gl->GetString(GL_VENDOR),
                        (const char *)gl->GetString(GL_RENDERER),
                        (const char *)gl->GetString(GL_VERSION),
                        (const char *)gl->GetString(GL_SHADING_LANGUAGE_VERSION)};
    for (int i = 0; i < 4; i++)
        s[i] = s[i] ? s[i] : "?";
    const char *fmt = "%s; %s; %s; GLSL %s";
    int n = snprintf(NULL, 0, fmt, s[0], s[1], s[2], s[3]);
    r->gl_id = malloc((size_t)n + 1);
    if (!r->gl_id)
        return -ENOMEM;
    snprintf(r->gl_id, (size_t)n + 1, fmt, s[0], s[1], s[2], s[3]);
    /* the summary: the renderer's name without its details in brackets (they are in the
     * fingerprint) and the Mesa (or other driver) release */
    const char *mesa = strstr(s[2], "Mesa"), *paren = strstr(s[1], " (");
    int name = paren ? (int)(paren - s[1]) : (int)strlen(s[1]);
    snprintf(r->summary, sizeof r->summary, "%.*s, %s", name, s[1], mesa ? mesa : s[2]);
    return 0;
}

static void get_locs(const GlFuncs *gl, GLuint p, ProgLocs *l)
{
    l->viewport = gl->GetUniformLocation(p, "u_viewport");
    l->depth_base = gl->GetUniformLocation(p, "u_depth_base");
    l->alpha_path = gl->GetUniformLocation(p, "u_alpha_path");
    l->edges = gl->GetUniformLocation(p, "u_edges");
    l->atlas = gl->GetUniformLocation(p, "u_atlas");
    l->atlas_size = gl->GetUniformLocation(p, "u_atlas_size");
}

/* Compile every variant; samplers get their fixed units (atlas 0, polygon edges 1). */
static int build_programs(Renderer *r, const char *dir, char *err, size_t errsz)
{
    const GlFuncs *gl = &r->gl;
    for (int i = 0; i < N_PROGS; i++) {
        int rc = shader_build(gl, dir, &k_programs[i], &r->progs[i], err, errsz);
        if (rc < 0)
            return rc;
        get_locs(gl, r->progs[i], &r->locs[i]);
        gl->UseProgram(r->progs[i]);
        gl->Uniform1i(r->locs[i].atlas, 0);
        gl->Uniform1i(r->locs[i].edges, 1);
    }
    gl->UseProgram(0);
    return 0;
}

/* One VAO and VBO per stream, all sharing the quad index buffer. */
static void create_buffers(Renderer *r)
{
    const GlFuncs *gl = &r->gl;
    gl->GenBuffers(1, &r->ibo);
    gl->GenVertexArrays(GEOM_NSTREAMS, r->vao);
    gl->GenBuffers(GEOM_NSTREAMS, r->vbo);
    for (int s = 0; s < GEOM_NSTREAMS; s++) {
        gl->BindVertexArray(r->vao[s]);
        gl->BindBuffer(GL_ARRAY_BUFFER, r->vbo[s]);
        gl->BindBuffer(GL_ELEMENT_ARRAY_BUFFER, r->ibo);
        for (const AttribDesc *a = k_attribs[s]; a->loc >= 0; a++) {
            gl->EnableVertexAttribArray((GLuint)a->loc);
            gl->VertexAttribPointer((GLuint)a->loc, a->size, GL_FLOAT, GL_FALSE, k_strides[s],
                                    (const void *)(uintptr_t)a->offset);
        }
    }
    gl->BindVertexArray(0);
    /* polygon edges: a buffer texture of RGBA32F texels */
    gl->GenBuffers(1, &r->edge_buf);
    gl->GenTextures(1, &r->edge_tex);
    /* glyph atlas: one-channel coverage, bilinear for rotated labels */
    gl->GenTextures(1, &r->atlas_tex);
    gl->BindTexture(GL_TEXTURE_2D, r->atlas_tex);
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

static const char *shader_dir_of(const RendererConfig *cfg)
{
    if (cfg && cfg->shader_dir)
        return cfg->shader_dir;
    const char *env = getenv("MECHANIM_SHADER_DIR");
    return env && env[0] ? env : MECHANIM_SHADER_DIR;
}

/* Everything after the context: GL entry points, fingerprint, programs, buffers. */
static int setup_gl(Renderer *r, const RendererConfig *cfg, char *err, size_t errsz)
{
    int rc = glfuncs_load(&r->gl, r->backend, r->ctx, err, errsz);
    if (rc < 0)
        return rc;
    if (make_gl_id(r) < 0 || atlas_init(&r->atlas, ATLAS_W, ATLAS_H, ATLAS_MAX_H) < 0) {
        snprintf(err, errsz, "render: out of memory");
        return -ENOMEM;
    }
    rc = build_programs(r, shader_dir_of(cfg), err, errsz);
    if (rc < 0)
        return rc;
    create_buffers(r);
    GLenum e = r->gl.GetError();
    if (e != GL_NO_ERROR) {
        snprintf(err, errsz, "render: GL error 0x%x while setting up (%s)", (unsigned)e,
                 r->gl_id);
        return -EIO;
    }
    return 0;
}

int renderer_create(Renderer **out, const RendererConfig *cfg, char *err, size_t errsz)
{
    *out = NULL;
    const GlCtxBackend *be = glctx_find(cfg ? cfg->backend : NULL);
    if (!be) {
        snprintf(err, errsz, "render: unknown backend \"%s\" (use auto, osmesa or egl)",
                 cfg->backend);
        return -EINVAL;
    }
    Renderer *r = calloc(1, sizeof *r);
    if (!r) {
        snprintf(err, errsz, "render: out of memory");
        return -ENOMEM;
    }
    r->backend = be;
    r->font = cfg ? cfg->font : NULL;
    r->clip = -2;
    int rc = be->create(&r->ctx, err, errsz);
    if (rc == 0)
        rc = setup_gl(r, cfg, err, errsz);
    if (rc < 0) {
        renderer_destroy(&r);
        return rc;
    }
    *out = r;
    return 0;
}

/* Delete the GL objects (names that are 0 are ignored by GL). The context must be current. */
static void delete_gl_objects(Renderer *r)
{
    const GlFuncs *gl = &r->gl;
    for (int i = 0; i < N_PROGS; i++)
        if (r->progs[i])
            gl->DeleteProgram(r->progs[i]);
    gl->DeleteVertexArrays(GEOM_NSTREAMS, r->vao);
    gl->DeleteBuffers(GEOM_NSTREAMS, r->vbo);
    gl->DeleteBuffers(1, &r->ibo);
    gl->DeleteBuffers(1, &r->edge_buf);
    gl->DeleteTextures(1, &r->edge_tex);
    gl->DeleteTextures(1, &r->atlas_tex);
    gl->DeleteFramebuffers(1, &r->fbo);
    gl->DeleteRenderbuffers(1, &r->rb_color);
    gl->DeleteRenderbuffers(1, &r->rb_depth);
}

void renderer_destroy(Renderer **pr)
{
    Renderer *r = pr ? *pr : NULL;
    if (!r)
        return;
    if (r->ctx && r->gl.DrawElements && r->backend->make_current(r->ctx) == 0)
        delete_gl_objects(r);
    r->backend->destroy(&r->ctx);
    geom_free(&r->frame);
    atlas_free(&r->atlas);
    free(r->fingerprint);
    free(r->gl_id);
    free(r->indices);
    free(r->readback);
    free(r->unpremul);
    free(r);
    *pr = NULL;
}

/* (Re)create the colour and depth-stencil renderbuffers when the size changes. */
static int ensure_fbo(Renderer *r, int w, int h)
{
    const GlFuncs *gl = &r->gl;
    if (r->fbo && r->fb_w == w && r->fb_h == h)
        return 0;
    GLint max = 0;
    gl->GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max);
    if (w > max || h > max) {
        snprintf(r->err, sizeof r->err, "render: %dx%d exceeds GL_MAX_RENDERBUFFER_SIZE %d", w, h,
                 (int)max);
        return -EINVAL;
    }
    if (!r->fbo) {
        gl->GenFramebuffers(1, &r->fbo);
        gl->GenRenderbuffers(1, &r->rb_color);
        gl->GenRenderbuffers(1, &r->rb_depth);
    }
    gl->BindFramebuffer(GL_FRAMEBUFFER, r->fbo);
    gl->BindRenderbuffer(GL_RENDERBUFFER, r->rb_color);
    gl->RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    gl->BindRenderbuffer(GL_RENDERBUFFER, r->rb_depth);
    gl->RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, w, h);
    gl->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, r->rb_color);
    gl->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                                r->rb_depth);
    GLenum st = gl->CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (st != GL_FRAMEBUFFER_COMPLETE) {
        snprintf(r->err, sizeof r->err, "render: framebuffer %dx%d incomplete (0x%x)", w, h,
                 (unsigned)st);
        r->fb_w = r->fb_h = 0;
        return -EIO;
    }
    r->fb_w = w;
    r->fb_h = h;
    return 0;
}

/* Upload `size` bytes into buffer `buf` bound at `target`, growing its store by doubling. */
static void upload(const GlFuncs *gl, GLenum target, GLuint buf, size_t *cap, const void *data,
                   size_t size)
{
    gl->BindBuffer(target, buf);
    if (size > *cap) {
        size_t c = *cap ? *cap : 65536;
        while (c < size)
            c *= 2;
        gl->BufferData(target, (GLsizeiptr)c, NULL, GL_STREAM_DRAW);
        *cap = c;
    }
    if (size > 0)
        gl->BufferSubData(target, 0, (GLsizeiptr)size, data);
}

/* Make the index buffer cover `quads` quads: 4k + {0, 1, 2, 2, 1, 3}. */
static int ensure_indices(Renderer *r, int quads)
{
    if (quads <= r->ibo_quads)
        return 0;
    int n = r->ibo_quads ? r->ibo_quads : 1024;
    while (n < quads)
        n *= 2;
    uint32_t *idx = realloc(r->indices, (size_t)n * 6 * sizeof *idx);
    if (!idx)
        return -ENOMEM;
    r->indices = idx;
    static const uint32_t pattern[6] = {0, 1, 2, 2, 1, 3};
    for (int q = 0; q < n; q++)
        for (int k = 0; k < 6; k++)
            idx[6 * q + k] = 4 * (uint32_t)q + pattern[k];
    size_t cap = 0;
    r->gl.BindVertexArray(0);
    upload(&r->gl, GL_ELEMENT_ARRAY_BUFFER, r->ibo, &cap, idx, (size_t)n * 6 * sizeof *idx);
    r->ibo_quads = n;
    return 0;
}

/* Send the atlas rows that changed (all of it after it grew). */
static void upload_atlas(Renderer *r)
{
    const GlFuncs *gl = &r->gl;
    Atlas *a = &r->atlas;
    if (!a->resized && a->dirty_y0 >= a->dirty_y1)
        return;
    gl->ActiveTexture(GL_TEXTURE0);
    gl->BindTexture(GL_TEXTURE_2D, r->atlas_tex);
    gl->PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (a->resized)
        gl->TexImage2D(GL_TEXTURE_2D, 0, GL_R8, a->width, a->height, 0, GL_RED, GL_UNSIGNED_BYTE,
                       a->pixels);
    else
        gl->TexSubImage2D(GL_TEXTURE_2D, 0, 0, a->dirty_y0, a->width, a->dirty_y1 - a->dirty_y0,
                          GL_RED, GL_UNSIGNED_BYTE,
                          a->pixels + (size_t)a->dirty_y0 * (size_t)a->width);
    atlas_mark_clean(a);
}

/* Upload the frame's vertex streams, polygon edges, indices and new glyphs. */
static int upload_frame(Renderer *r)
{
    const GlFuncs *gl = &r->gl;
    GeomFrame *f = &r->frame;
    int quads = 0;
    for (int s = 0; s < GEOM_NSTREAMS; s++) {
        upload(gl, GL_ARRAY_BUFFER, r->vbo[s], &r->vbo_cap[s], f->streams[s].data,
               f->streams[s].size);
        quads = geom_quads(f, (GeomStream)s) > quads ? geom_quads(f, (GeomStream)s) : quads;
    }
    if (f->edges.size > 0) {
        size_t old = r->edge_cap;
        upload(gl, GL_TEXTURE_BUFFER, r->edge_buf, &r->edge_cap, f->edges.data, f->edges.size);
        gl->ActiveTexture(GL_TEXTURE1);
        gl->BindTexture(GL_TEXTURE_BUFFER, r->edge_tex);
        if (old != r->edge_cap)
            gl->TexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, r->edge_buf);
    }
    upload_atlas(r);
    if (ensure_indices(r, quads) < 0) {
        snprintf(r->err, sizeof r->err, "render: out of memory for indices");
        return -ENOMEM;
    }
    return 0;
}

/* First pixel whose centre is at or past coordinate v, clamped to 0..n (NaN -> 0). */
static int pixel_edge(float v, int n)
{
    float e = ceilf(v - 0.5f);
    return e > 0.0f ? (e < (float)n ? (int)e : n) : 0;
}

/* Scissor to clip rectangle `clip` (pixel centres inside it are drawn), -1 = none. */
static void set_clip(Renderer *r, const DrawList *dl, int clip)
{
    const GlFuncs *gl = &r->gl;
    if (clip == r->clip)
        return;
    r->clip = clip;
    if (clip < 0) {
        gl->Disable(GL_SCISSOR_TEST);
        return;
    }
    const Rect *c = &dl->clips[clip];
    /* pixel x is inside when x0 <= x + 0.5 < x1 */
    int x0 = pixel_edge(c->x0, dl->width), x1 = pixel_edge(c->x1, dl->width);
    int y0 = pixel_edge(c->y0, dl->height), y1 = pixel_edge(c->y1, dl->height);
    gl->Enable(GL_SCISSOR_TEST);
    /* GL's y runs up from the bottom row */
    gl->Scissor(x0, dl->height - (y1 > y0 ? y1 : y0), x1 > x0 ? x1 - x0 : 0, y1 > y0 ? y1 - y0 : 0);
}

/* Clear depth and/or stencil over the whole framebuffer, whatever the scissor. */
static void clear_unscissored(Renderer *r, GLbitfield bits)
{
    const GlFuncs *gl = &r->gl;
    if (r->clip >= 0)
        gl->Disable(GL_SCISSOR_TEST);
    gl->Clear(bits);
    if (r->clip >= 0)
        gl->Enable(GL_SCISSOR_TEST);
}

static void draw_quads(const GlFuncs *gl, int first, int n)
{
    gl->DrawElements(GL_TRIANGLES, 6 * n, GL_UNSIGNED_INT,
                     (const void *)((uintptr_t)first * 6 * sizeof(uint32_t)));
}

static void use_program(Renderer *r, const DrawList *dl, int p);

/* Alpha path (the framebuffer is opaque, so its alpha is free to use): pass 1 leaves 1 - the
 * polyline's largest alpha at each pixel in the destination alpha (MIN blend, colour masked);
 * pass 2 blends the colour by it and writes alpha 1, so a pixel's later fragments blend with
 * weight 0. The command's polylines are disjoint, so they share the passes. */
static void draw_stroke_alpha(Renderer *r, const DrawList *dl, const GeomCmd *c)
{
    const GlFuncs *gl = &r->gl;
    gl->Uniform1f(r->locs[c->prog].alpha_path, 1.0f);
    gl->ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    gl->BlendEquationSeparate(GL_FUNC_ADD, GL_MIN);
    draw_quads(gl, c->first_quad, c->n_quads);
    use_program(r, dl, PROG_RESOLVE);
    gl->ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl->BlendEquation(GL_FUNC_ADD);
    gl->BlendFuncSeparate(GL_ONE_MINUS_DST_ALPHA, GL_DST_ALPHA, GL_ONE, GL_ZERO);
    draw_quads(gl, c->first_quad, c->n_quads);
    gl->BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
}

/* Depth path (any framebuffer): pass 1 keeps each pixel's largest coverage as the nearest depth
 * in this polyline's depth band; pass 2 blends the fragment whose depth equals it, once
 * (stencil marks the pixel done for this polyline). */
static void draw_stroke_depth(Renderer *r, const GeomCmd *c)
{
    const GlFuncs *gl = &r->gl;
    const ProgLocs *l = &r->locs[c->prog];
    if (r->band == MAX_BANDS) {
        clear_unscissored(r, GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        r->band = r->stencil_ref = 0;
    }
    if (r->stencil_ref == 255) {
        clear_unscissored(r, GL_STENCIL_BUFFER_BIT);
        r->stencil_ref = 0;
    }
    int ref = ++r->stencil_ref;
    gl->Uniform1f(l->alpha_path, 0.0f);
    gl->Uniform1f(l->depth_base, (float)(DEPTH_MAX - BAND_UNITS * ++r->band));
    /* pass 1: depth only, nearest (= most covered) fragment wins */
    gl->Enable(GL_DEPTH_TEST);
    gl->DepthFunc(GL_LESS);
    gl->DepthMask(GL_TRUE);
    gl->ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    draw_quads(gl, c->first_quad, c->n_quads);
    /* pass 2: colour for the winning fragment only, once per pixel */
    gl->DepthFunc(GL_EQUAL);
    gl->DepthMask(GL_FALSE);
    gl->ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl->Enable(GL_STENCIL_TEST);
    gl->StencilFunc(GL_NOTEQUAL, ref, 0xFF);
    gl->StencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    draw_quads(gl, c->first_quad, c->n_quads);
    gl->Disable(GL_STENCIL_TEST);
    gl->Disable(GL_DEPTH_TEST);
}

/* Per-frame fixed state: framebuffer, viewport, blending, clear to the background. */
static void begin_frame(Renderer *r, const DrawList *dl)
{
    const GlFuncs *gl = &r->gl;
    gl->BindFramebuffer(GL_FRAMEBUFFER, r->fbo);
    gl->Viewport(0, 0, dl->width, dl->height);
    gl->Disable(GL_SCISSOR_TEST);
    gl->Disable(GL_DEPTH_TEST);
    gl->Disable(GL_STENCIL_TEST);
    gl->Disable(GL_DITHER);
    gl->Disable(GL_CULL_FACE);
    gl->ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl->DepthMask(GL_TRUE);
    gl->StencilMask(0xFF);
    gl->Enable(GL_BLEND);
    gl->BlendEquation(GL_FUNC_ADD);
    gl->BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    /* the framebuffer holds premultiplied colour (over-blending straight-alpha sources into it
     * keeps it so); read_back divides it out again when the background is not opaque */
    Color bg = dl->background;
    gl->ClearColor(bg.r * bg.a, bg.g * bg.a, bg.b * bg.a, bg.a);
    gl->ClearDepth(1.0);
    gl->ClearStencil(0);
    /* the polyline alpha path needs alpha 1 everywhere (over-blending keeps it) and no depth */
    r->alpha_path = dl->background.a >= 1.0f;
    gl->Clear(GL_COLOR_BUFFER_BIT |
              (r->alpha_path ? 0u : (GLbitfield)(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)));
    r->clip = -1;
    r->band = r->stencil_ref = 0;
}

/* Bind program p with its stream's VAO and per-frame uniforms. */
static void use_program(Renderer *r, const DrawList *dl, int p)
{
    const GlFuncs *gl = &r->gl;
    gl->UseProgram(r->progs[p]);
    gl->BindVertexArray(r->vao[p == PROG_RESOLVE ? GEOM_S_STROKE : geom_stream_of((GeomProg)p)]);
    gl->Uniform2f(r->locs[p].viewport, (float)dl->width, (float)dl->height);
    gl->Uniform2f(r->locs[p].atlas_size, (float)r->atlas.width, (float)r->atlas.height);
}

static void run_commands(Renderer *r, const DrawList *dl)
{
    int prog = -1;
    for (int i = 0; i < r->frame.n_cmds; i++) {
        const GeomCmd *c = &r->frame.cmds[i];
        if ((int)c->prog != prog) {
            use_program(r, dl, (int)c->prog);
            prog = (int)c->prog;
        }
        set_clip(r, dl, c->clip);
        if (geom_stream_of(c->prog) != GEOM_S_STROKE) {
            draw_quads(&r->gl, c->first_quad, c->n_quads);
        } else if (r->alpha_path) {
            draw_stroke_alpha(r, dl, c);
            prog = PROG_RESOLVE;
        } else {
            draw_stroke_depth(r, c);
        }
    }
    r->gl.BindVertexArray(0);
    r->gl.UseProgram(0);
}

/* The premultiplied-to-straight table: round(v * 255 / a), capped at 255; alpha 0 gives 0. */
static uint8_t *make_unpremul_table(void)
{
    uint8_t *t = malloc(256 * 256);
    if (!t)
        return NULL;
    for (unsigned a = 0; a < 256; a++)
        for (unsigned v = 0; v < 256; v++) {
            unsigned s = a ? (v * 255u + a / 2) / a : 0u;
            t[a * 256 + v] = (uint8_t)(s > 255u ? 255u : s);
        }
    return t;
}

/* Premultiplied to straight alpha, in place. */
static void unpremultiply(const uint8_t *table, Image *im)
{
    for (int y = 0; y < im->height; y++) {
        uint8_t *p = image_row(im, y);
        for (int x = 0; x < im->width; x++, p += 4) {
            const uint8_t *t = table + 256 * (unsigned)p[3];
            p[0] = t[p[0]];
            p[1] = t[p[1]];
            p[2] = t[p[2]];
        }
    }
}

/* glReadPixels into the bottom-up scratch buffer, then the one flip into out (and back to
 * straight alpha where the frame was not opaque). */
static int read_back(Renderer *r, Image *out, int premultiplied)
{
    size_t need = (size_t)out->width * (size_t)out->height * 4;
    if (need > r->readback_cap) {
        uint8_t *b = realloc(r->readback, need);
        if (!b) {
            snprintf(r->err, sizeof r->err, "render: out of memory for readback");
            return -ENOMEM;
        }
        r->readback = b;
        r->readback_cap = need;
    }
    r->gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
    r->gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
    r->gl.ReadPixels(0, 0, out->width, out->height, GL_RGBA, GL_UNSIGNED_BYTE, r->readback);
    image_copy_flipped_from_bottom_up(out, r->readback);
    if (premultiplied) {
        if (!r->unpremul && !(r->unpremul = make_unpremul_table())) {
            snprintf(r->err, sizeof r->err, "render: out of memory for the alpha table");
            return -ENOMEM;
        }
        unpremultiply(r->unpremul, out);
    }
    return 0;
}

static int check_args(Renderer *r, const DrawList *dl, const Image *out)
{
    if (!dl || !out || !out->rgba || dl->width <= 0 || dl->height <= 0 || out->width != dl->width ||
        out->height != dl->height || out->stride < 4 * out->width) {
        snprintf(r->err, sizeof r->err,
                 "render: image must be allocated at the draw list's "
                 "size (%dx%d)",
                 dl ? dl->width : 0, dl ? dl->height : 0);
        return -EINVAL;
    }
    if (dl->oom) {
        snprintf(r->err, sizeof r->err, "render: the draw list ran out of memory (incomplete)");
        return -ENOMEM;
    }
    return 0;
}

int renderer_draw(Renderer *r, const DrawList *dl, Image *out)
{
    r->err[0] = '\0';
    int rc = check_args(r, dl, out);
    if (rc < 0)
        return rc;
    if (r->backend->make_current(r->ctx) < 0) {
        snprintf(r->err, sizeof r->err, "render: %s: cannot make the context current",
                 r->backend->name);
        return -EIO;
    }
    rc = geom_build(&r->frame, dl, r->font, &r->atlas, r->err, sizeof r->err);
    if (rc == 0)
        rc = ensure_fbo(r, dl->width, dl->height);
    if (rc == 0)
        rc = upload_frame(r);
    if (rc < 0)
        return rc;
    begin_frame(r, dl);
    run_commands(r, dl);
    rc = read_back(r, out, dl->background.a < 1.0f);
    GLenum e = r->gl.GetError();
    if (rc == 0 && e != GL_NO_ERROR) {
        snprintf(r->err, sizeof r->err, "render: GL error 0x%x", (unsigned)e);
        return -EIO;
    }
    return rc;
}
