/* glfuncs.h - the table of OpenGL entry points the renderer uses, loaded through a context
 * backend's get_proc_address. No gl* symbol is linked directly: libOSMesa and libGL/libOpenGL
 * both export them, and which one the linker picked would decide the driver. */
#ifndef MECHANIM_GLFUNCS_H
#define MECHANIM_GLFUNCS_H

#include <GL/glcorearb.h> /* GL 3.3 core types, enums and PFNGL...PROC typedefs */
#include <stddef.h>

#include "render/glctx.h"

/* X(type suffix, name): one line per entry point; the member is the name without "gl". */
#define GLFUNCS_LIST(X)                                                                            \
    X(GETSTRING, GetString)                                                                        \
    X(GETERROR, GetError) X(GETINTEGERV, GetIntegerv) X(ENABLE, Enable) X(DISABLE, Disable) X(     \
        VIEWPORT, Viewport) X(SCISSOR, Scissor) X(CLEARCOLOR,                                      \
                                                  ClearColor) X(CLEARDEPTH,                        \
                                                                ClearDepth) X(CLEARSTENCIL,        \
                                                                              ClearStencil)        \
        X(CLEAR, Clear) X(COLORMASK, ColorMask) X(DEPTHMASK, DepthMask) X(DEPTHFUNC, DepthFunc) X( \
            STENCILFUNC, StencilFunc) X(STENCILOP, StencilOp) X(STENCILMASK,                       \
                                                                StencilMask) X(BLENDFUNCSEPARATE,  \
                                                                               BlendFuncSeparate)  \
            X(BLENDEQUATION, BlendEquation) X(BLENDEQUATIONSEPARATE, BlendEquationSeparate) X(     \
                PIXELSTOREI, PixelStorei) X(READPIXELS, ReadPixels) X(READBUFFER, ReadBuffer)      \
                X(GENFRAMEBUFFERS, GenFramebuffers) X(DELETEFRAMEBUFFERS, DeleteFramebuffers) X(   \
                    BINDFRAMEBUFFER, BindFramebuffer) X(FRAMEBUFFERRENDERBUFFER,                   \
                                                        FramebufferRenderbuffer)                   \
                    X(CHECKFRAMEBUFFERSTATUS, CheckFramebufferStatus) X(                           \
                        GENRENDERBUFFERS,                                                          \
                        GenRenderbuffers) X(DELETERENDERBUFFERS,                                   \
                                            DeleteRenderbuffers) X(BINDRENDERBUFFER,               \
                                                                   BindRenderbuffer)               \
                        X(RENDERBUFFERSTORAGE, RenderbufferStorage) X(GENBUFFERS, GenBuffers) X(   \
                            DELETEBUFFERS, DeleteBuffers) X(BINDBUFFER, BindBuffer) X(BUFFERDATA,  \
                                                                                      BufferData)  \
                            X(BUFFERSUBDATA, BufferSubData) X(GENVERTEXARRAYS, GenVertexArrays) X( \
                                DELETEVERTEXARRAYS,                                                \
                                DeleteVertexArrays) X(BINDVERTEXARRAY,                             \
                                                      BindVertexArray) X(ENABLEVERTEXATTRIBARRAY,  \
                                                                         EnableVertexAttribArray)  \
                                X(VERTEXATTRIBPOINTER, VertexAttribPointer) X(                     \
                                    CREATESHADER, CreateShader) X(SHADERSOURCE, ShaderSource)      \
                                    X(COMPILESHADER, CompileShader) X(GETSHADERIV, GetShaderiv) X( \
                                        GETSHADERINFOLOG,                                          \
                                        GetShaderInfoLog) X(DELETESHADER, DeleteShader)            \
                                        X(CREATEPROGRAM,                                           \
                                          CreateProgram) X(ATTACHSHADER,                           \
                                                           AttachShader) X(BINDATTRIBLOCATION,     \
                                                                           BindAttribLocation)     \
                                            X(BINDFRAGDATALOCATION, BindFragDataLocation) X(       \
                                                LINKPROGRAM,                                       \
                                                LinkProgram) X(GETPROGRAMIV, GetProgramiv)         \
                                                X(GETPROGRAMINFOLOG, GetProgramInfoLog) X(         \
                                                    DELETEPROGRAM,                                 \
                                                    DeleteProgram) X(USEPROGRAM, UseProgram)       \
                                                    X(GETUNIFORMLOCATION, GetUniformLocation) X(   \
                                                        UNIFORM1I,                                 \
                                                        Uniform1i) X(UNIFORM1F, Uniform1f)         \
                                                        X(UNIFORM2F,                               \
                                                          Uniform2f) X(UNIFORM4F, Uniform4f)       \
                                                            X(GENTEXTURES,                         \
                                                              GenTextures) X(DELETETEXTURES,       \
                                                                             DeleteTextures)       \
                                                                X(BINDTEXTURE, BindTexture) X(     \
                                                                    ACTIVETEXTURE, ActiveTexture)  \
                                                                    X(TEXIMAGE2D,                  \
                                                                      TexImage2D) X(TEXSUBIMAGE2D, \
                                                                                    TexSubImage2D) \
                                                                        X(TEXPARAMETERI,           \
                                                                          TexParameteri)           \
                                                                            X(TEXBUFFER,           \
                                                                              TexBuffer)           \
                                                                                X(DRAWELEMENTS,    \
                                                                                  DrawElements)    \
                                                                                    X(FINISH,      \
                                                                                      Finish)

/* The loaded entry points; call as gl->Clear(GL_COLOR_BUFFER_BIT). A plain value, valid while
 * the context it was loaded from lives (and is current when called). */
typedef struct GlFuncs {
#define GLFUNCS_MEMBER(T, fn) PFNGL##T##PROC fn;
    GLFUNCS_LIST(GLFUNCS_MEMBER)
#undef GLFUNCS_MEMBER
} GlFuncs;

/* Fill *gl from backend->get_proc_address(ctx, "gl..."); ctx must be current. Returns 0, or
 * -ENOSYS naming the first missing entry point in err. */
int glfuncs_load(GlFuncs *gl, const GlCtxBackend *backend, GlCtx *ctx, char *err, size_t errsz);

#endif
