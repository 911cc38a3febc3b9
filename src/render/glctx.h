/* glctx.h - off-screen OpenGL 3.3 core contexts behind one backend table type.
 * Each backend (OSMesa, EGL surfaceless) is a const GlCtxBackend in its own file; the renderer
 * picks one by name, makes its context current and loads every GL entry point through it. */
#ifndef MECHANIM_GLCTX_H
#define MECHANIM_GLCTX_H

#include <stddef.h>

/* A backend's context; the layout is private to the backend file that created it. */
typedef struct GlCtx GlCtx;

/* A generic function pointer, cast to the right PFNGL...PROC type by the caller. */
typedef void (*GlProc)(void);

/* A GL context backend. All slots are required. */
typedef struct GlCtxBackend {
    /* Short name: "osmesa" or "egl". */
    const char *name;
    /* Create a GL 3.3 core context with no window and no default framebuffer worth using (the
     * caller renders into its own FBO) and make it current on the calling thread. Returns 0 or a
     * negative errno-style code with a one-line message in err. Free with destroy. */
    int (*create)(GlCtx **out, char *err, size_t errsz);
    /* Make ctx current on the calling thread (a no-op when it already is). Returns 0 or < 0. */
    int (*make_current)(GlCtx *ctx);
    /* Address of a GL entry point (core or extension) for ctx, NULL when unknown. ctx must be
     * current. */
    GlProc (*get_proc_address)(GlCtx *ctx, const char *name);
    /* Release the context (unbinding it first) and set *ctx to NULL. Safe on NULL / *ctx NULL. */
    void (*destroy)(GlCtx **ctx);
} GlCtxBackend;

/* OSMesa backend. Present in every build; when built without OSMesa (no HAVE_OSMESA) its create
 * slot fails with -ENOTSUP. */
extern const GlCtxBackend glctx_osmesa;

/* EGL backend: EGL_PLATFORM_SURFACELESS_MESA display, desktop GL API, no surface. */
extern const GlCtxBackend glctx_egl;

/* The backend named `name` ("osmesa", "egl"; NULL or "auto" = osmesa when built with
 * HAVE_OSMESA, else egl), or NULL for an unknown name. Returns a static table. */
const GlCtxBackend *glctx_find(const char *name);

#endif
