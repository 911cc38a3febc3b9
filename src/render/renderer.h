/* renderer.h - draws a DrawList into an RGBA8 Image with off-screen OpenGL 3.3 core (OSMesa or
 * EGL surfaceless, Mesa llvmpipe or softpipe). The only module of the project that calls GL.
 * Antialiasing is analytic (no MSAA); the same draw list gives byte-identical pixels. */
#ifndef MECHANIM_RENDERER_H
#define MECHANIM_RENDERER_H

#include <stddef.h>

#include "core/image.h"
#include "text/font.h"
#include "visual/drawlist.h"

typedef struct Renderer Renderer; /* opaque: GL context, programs, buffers, glyph atlas */

/* Zero means default for every field. */
typedef struct RendererConfig {
    const char *backend;    /* "auto" (NULL = auto), "osmesa" or "egl"; auto = osmesa when built
                               with HAVE_OSMESA, else egl */
    const char *shader_dir; /* NULL = $MECHANIM_SHADER_DIR, else the MECHANIM_SHADER_DIR macro */
    Font *font;             /* borrowed, must outlive the renderer: rasterises the glyphs of text
                               items, which must have been laid out with this font (or one
                               opened from the same files); NULL = no text drawn */
} RendererConfig;

/* Create a context on the chosen backend, load GL, build the shader programs. cfg may be NULL
 * (all defaults). Returns 0, or a negative code with a one-line message in err; on failure *out
 * is NULL. Free with renderer_destroy. The context is current on the calling thread afterwards;
 * renderer_draw makes it current again when several renderers alternate. */
int renderer_create(Renderer **out, const RendererConfig *cfg, char *err, size_t errsz);

/* Draw dl into out, which the caller allocated at dl->width x dl->height (any stride >= 4 *
 * width; rows top-down, straight alpha). The off-screen framebuffer is (re)created when the size
 * changes. Returns 0 or a negative code (-EINVAL bad size or an incomplete draw list, -ENOMEM,
 * -ENOSPC glyph atlas full, -EIO GL error); renderer_last_error then says what failed. */
int renderer_draw(Renderer *r, const DrawList *dl, Image *out);

/* The message of the last failed renderer_draw ("" when none). Borrowed, valid until the next
 * call on r. */
const char *renderer_last_error(const Renderer *r);

/* What decides the pixels on the GL side: "GL_VENDOR; GL_RENDERER; GL_VERSION; GLSL version"
 * (Mesa's and LLVM's versions are in those strings; the backend is not: see make_gl_id) and, with a font, "; font_fingerprint". Borrowed,
 * valid until renderer_destroy. */
const char *renderer_fingerprint(const Renderer *r);

/* "osmesa" or "egl". Static string. */
const char *renderer_backend_name(const Renderer *r);
/* The fingerprint in a few words: "llvmpipe, Mesa 22.3.6". Borrowed. */
const char *renderer_summary(const Renderer *r);

/* Free everything (GL objects, context) and set *r to NULL. Safe on NULL and *r == NULL. */
void renderer_destroy(Renderer **r);

#endif
