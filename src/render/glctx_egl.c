/* glctx_egl.c - the EGL context backend: Mesa's surfaceless platform, desktop GL 3.3 core,
 * no surface at all (eglMakeCurrent with EGL_NO_SURFACE); the renderer draws into its FBO.
 * Links only libEGL (glvnd); GL entry points come from eglGetProcAddress. */
#include "render/glctx.h"

#include <EGL/egl.h>
#include <EGL/eglext.h> /* eglGetPlatformDisplayEXT, EGL_PLATFORM_SURFACELESS_MESA */
#include <errno.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct GlCtx {
    EGLDisplay dpy;
    EGLContext ctx;
};

/* The surfaceless display is one per process, shared by all contexts; eglTerminate would kill
 * every context on it, so it is terminated when the last context using it goes away. */
static pthread_mutex_t display_lock = PTHREAD_MUTEX_INITIALIZER;
static int display_users;

static int has_word(const char *list, const char *word)
{
    size_t n = strlen(word);
    for (const char *p = list; p && (p = strstr(p, word)) != NULL; p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0'))
            return 1;
    return 0;
}

/* Get and initialise the surfaceless display, counting one more user. */
static int egl_open_display(EGLDisplay *out, char *err, size_t errsz)
{
    const char *cext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!has_word(cext, "EGL_MESA_platform_surfaceless")) {
        snprintf(err, errsz,
                 "egl: EGL_MESA_platform_surfaceless not supported (is Mesa's libEGL "
                 "installed? libegl-mesa0)");
        return -ENOTSUP;
    }
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_display =
        (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
    if (!get_display) {
        snprintf(err, errsz, "egl: eglGetPlatformDisplayEXT missing");
        return -ENOTSUP;
    }
    EGLDisplay dpy = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
    EGLint major = 0, minor = 0;
    pthread_mutex_lock(&display_lock);
    int ok = dpy != EGL_NO_DISPLAY && eglInitialize(dpy, &major, &minor);
    if (ok)
        display_users++;
    pthread_mutex_unlock(&display_lock);
    if (!ok) {
        snprintf(err, errsz, "egl: cannot initialise the surfaceless display (error 0x%x)",
                 (unsigned)eglGetError());
        return -EIO;
    }
    *out = dpy;
    return 0;
}

static void egl_close_display(EGLDisplay dpy)
{
    pthread_mutex_lock(&display_lock);
    if (--display_users == 0)
        eglTerminate(dpy);
    pthread_mutex_unlock(&display_lock);
}

static int egl_make_current(GlCtx *c)
{
    if (eglGetCurrentContext() == c->ctx)
        return 0;
    return eglMakeCurrent(c->dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, c->ctx) ? 0 : -EIO;
}

static void egl_destroy(GlCtx **pc)
{
    GlCtx *c = pc ? *pc : NULL;
    if (!c)
        return;
    if (c->dpy != EGL_NO_DISPLAY) {
        if (c->ctx != EGL_NO_CONTEXT) {
            if (eglGetCurrentContext() == c->ctx)
                eglMakeCurrent(c->dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            eglDestroyContext(c->dpy, c->ctx);
        }
        egl_close_display(c->dpy);
    }
    free(c);
    *pc = NULL;
}

/* Any config that can render desktop GL; with EGL_KHR_no_config_context none is needed. */
static EGLConfig egl_pick_config(EGLDisplay dpy)
{
    if (has_word(eglQueryString(dpy, EGL_EXTENSIONS), "EGL_KHR_no_config_context"))
        return (EGLConfig)0; /* EGL_NO_CONFIG_KHR */
    static const EGLint want[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig cfg = 0;
    EGLint n = 0;
    if (!eglChooseConfig(dpy, want, &cfg, 1, &n) || n < 1)
        return (EGLConfig)0;
    return cfg;
}

static int egl_create_context(GlCtx *c, char *err, size_t errsz)
{
    static const EGLint attribs[] = {
        EGL_CONTEXT_MAJOR_VERSION,
        3,
        EGL_CONTEXT_MINOR_VERSION,
        3,
        EGL_CONTEXT_OPENGL_PROFILE_MASK,
        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
        EGL_NONE,
    };
    if (!eglBindAPI(EGL_OPENGL_API)) {
        snprintf(err, errsz, "egl: eglBindAPI(EGL_OPENGL_API) failed");
        return -ENOTSUP;
    }
    c->ctx = eglCreateContext(c->dpy, egl_pick_config(c->dpy), EGL_NO_CONTEXT, attribs);
    if (c->ctx == EGL_NO_CONTEXT) {
        snprintf(err, errsz, "egl: eglCreateContext (GL 3.3 core) failed (error 0x%x)",
                 (unsigned)eglGetError());
        return -ENOTSUP;
    }
    if (egl_make_current(c) < 0) {
        snprintf(err, errsz, "egl: eglMakeCurrent without a surface failed (error 0x%x)",
                 (unsigned)eglGetError());
        return -EIO;
    }
    return 0;
}

static int egl_create(GlCtx **out, char *err, size_t errsz)
{
    *out = NULL;
    GlCtx *c = calloc(1, sizeof *c);
    if (!c) {
        snprintf(err, errsz, "egl: out of memory");
        return -ENOMEM;
    }
    c->dpy = EGL_NO_DISPLAY;
    c->ctx = EGL_NO_CONTEXT;
    int rc = egl_open_display(&c->dpy, err, errsz);
    if (rc == 0)
        rc = egl_create_context(c, err, errsz);
    if (rc < 0) {
        egl_destroy(&c);
        return rc;
    }
    *out = c;
    return 0;
}

static GlProc egl_get_proc_address(GlCtx *c, const char *name)
{
    (void)c;
    return (GlProc)eglGetProcAddress(name);
}

const GlCtxBackend glctx_egl = {
    .name = "egl",
    .create = egl_create,
    .make_current = egl_make_current,
    .get_proc_address = egl_get_proc_address,
    .destroy = egl_destroy,
};
