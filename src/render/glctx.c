/* glctx.c - choosing a GL context backend by name.
 * The backend tables themselves live in glctx_osmesa.c and glctx_egl.c. */
#include "render/glctx.h"

#include <string.h>

const GlCtxBackend *glctx_find(const char *name)
{
    /* "auto" prefers OSMesa where it was compiled in: it needs no EGL platform support */
    if (!name || !strcmp(name, "auto") || !name[0]) {
#ifdef HAVE_OSMESA
        return &glctx_osmesa;
#else
        return &glctx_egl;
#endif
    }
    if (!strcmp(name, "osmesa"))
        return &glctx_osmesa;
    if (!strcmp(name, "egl"))
        return &glctx_egl;
    return NULL;
}
