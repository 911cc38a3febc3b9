/* glctx_osmesa.c - the OSMesa context backend (Mesa's software off-screen GL).
 * Compiled fully only with HAVE_OSMESA; otherwise the table exists and create reports -ENOTSUP,
 * so the build needs no OSMesa headers. The renderer draws into its own FBO, so the OSMesa
 * colour buffer bound here is a 1x1 dummy. */
#include "render/glctx.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef HAVE_OSMESA
#include <GL/osmesa.h> /* OSMesaCreateContextAttribs, OSMesaMakeCurrent, OSMesaGetProcAddress */

struct GlCtx {
    OSMesaContext ctx;
    unsigned char dummy[4]; /* the 1x1 RGBA buffer OSMesaMakeCurrent insists on */
};

static int osm_make_current(GlCtx *c)
{
    if (OSMesaGetCurrentContext() == c->ctx)
        return 0;
    return OSMesaMakeCurrent(c->ctx, c->dummy, GL_UNSIGNED_BYTE, 1, 1) ? 0 : -EIO;
}

static void osm_destroy(GlCtx **pc)
{
    GlCtx *c = pc ? *pc : NULL;
    if (!c)
        return;
    if (c->ctx) {
        if (OSMesaGetCurrentContext() == c->ctx)
            OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
        OSMesaDestroyContext(c->ctx);
    }
    free(c);
    *pc = NULL;
}

/* OSMesa loads only Mesa's software rasterisers; with any other GALLIUM_DRIVER (a typo, a GPU
 * driver's name) Mesa 22 crashes inside OSMesaCreateContextAttribs instead of failing. */
static const char *const OSMESA_DRIVERS[] = {"llvmpipe", "softpipe", "swr"};

static int osm_driver_ok(char *err, size_t errsz)
{
    const char *d = getenv("GALLIUM_DRIVER");
    if (!d || !*d)
        return 1;
    for (size_t i = 0; i < sizeof OSMESA_DRIVERS / sizeof OSMESA_DRIVERS[0]; i++)
        if (!strcmp(d, OSMESA_DRIVERS[i]))
            return 1;
    snprintf(err, errsz,
             "osmesa: GALLIUM_DRIVER=%.40s is not a software driver OSMesa can load (llvmpipe, "
             "softpipe); unset it or use --backend egl",
             d);
    return 0;
}

static int osm_create(GlCtx **out, char *err, size_t errsz)
{
    /* a core 3.3 context; depth and stencil live in the renderer's FBO, not here */
    static const int attribs[] = {
        OSMESA_FORMAT,
        OSMESA_RGBA,
        OSMESA_DEPTH_BITS,
        0,
        OSMESA_STENCIL_BITS,
        0,
        OSMESA_ACCUM_BITS,
        0,
        OSMESA_PROFILE,
        OSMESA_CORE_PROFILE,
        OSMESA_CONTEXT_MAJOR_VERSION,
        3,
        OSMESA_CONTEXT_MINOR_VERSION,
        3,
        0,
    };
    *out = NULL;
    if (!osm_driver_ok(err, errsz))
        return -ENOTSUP;
    GlCtx *c = calloc(1, sizeof *c);
    if (!c) {
        snprintf(err, errsz, "osmesa: out of memory");
        return -ENOMEM;
    }
    c->ctx = OSMesaCreateContextAttribs(attribs, NULL);
    if (!c->ctx) {
        snprintf(err, errsz, "osmesa: OSMesaCreateContextAttribs failed (no GL 3.3 core?)");
        osm_destroy(&c);
        return -ENOTSUP;
    }
    if (osm_make_current(c) < 0) {
        snprintf(err, errsz, "osmesa: OSMesaMakeCurrent failed");
        osm_destroy(&c);
        return -EIO;
    }
    *out = c;
    return 0;
}

static GlProc osm_get_proc_address(GlCtx *c, const char *name)
{
    (void)c;
    return (GlProc)OSMesaGetProcAddress(name);
}

#else /* !HAVE_OSMESA */

struct GlCtx {
    int unused;
};

static int osm_make_current(GlCtx *c)
{
    (void)c;
    return -ENOTSUP;
}

static void osm_destroy(GlCtx **pc)
{
    if (pc && *pc) {
        free(*pc);
        *pc = NULL;
    }
}

static int osm_create(GlCtx **out, char *err, size_t errsz)
{
    *out = NULL;
    snprintf(err, errsz, "osmesa: backend not built (no OSMesa development files); use egl");
    return -ENOTSUP;
}

static GlProc osm_get_proc_address(GlCtx *c, const char *name)
{
    (void)c;
    (void)name;
    return NULL;
}

#endif

const GlCtxBackend glctx_osmesa = {
    .name = "osmesa",
    .create = osm_create,
    .make_current = osm_make_current,
    .get_proc_address = osm_get_proc_address,
    .destroy = osm_destroy,
};
