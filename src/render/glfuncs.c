/* glfuncs.c - loading the GL entry point table through a context backend.
 * Each pointer is fetched by its "gl" name and cast from the generic GlProc type. */
#include "render/glfuncs.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

int glfuncs_load(GlFuncs *gl, const GlCtxBackend *backend, GlCtx *ctx, char *err, size_t errsz)
{
    memset(gl, 0, sizeof *gl);
    /* one lookup per entry point; stop at the first the driver does not have */
#define GLFUNCS_LOAD(T, fn)                                                                        \
    gl->fn = (PFNGL##T##PROC)backend->get_proc_address(ctx, "gl" #fn);                             \
    if (!gl->fn) {                                                                                 \
        snprintf(err, errsz, "%s: GL entry point gl%s not found", backend->name, #fn);             \
        return -ENOSYS;                                                                            \
    }
    GLFUNCS_LIST(GLFUNCS_LOAD)
#undef GLFUNCS_LOAD
    return 0;
}
