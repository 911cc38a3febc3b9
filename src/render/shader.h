/* shader.h - building GL programs from the GLSL files in shaders/.
 * A program is "#version 330 core", the variant's #define block, shaders/header.glsl and one
 * body file, compiled once with MECH_VERTEX and once with MECH_FRAGMENT defined; so one body
 * file yields several variants. */
#ifndef MECHANIM_SHADER_H
#define MECHANIM_SHADER_H

#include <stddef.h>

#include "render/glfuncs.h"

/* One program variant: which body file, a name for messages, and its #define lines. */
typedef struct ShaderDesc {
    const char *file;    /* body file name inside the shader directory, e.g. "stroke.glsl" */
    const char *variant; /* variant name for messages, e.g. "dashed" */
    const char *defines; /* "#define NAME VALUE\n" lines, or NULL */
} ShaderDesc;

/* Read the header and body from `dir`, compile both stages and link them. On success *prog is a
 * program the caller deletes with gl->DeleteProgram. Returns 0, -ENOENT (a file is missing),
 * -ENOMEM or -EINVAL (compile or link failure: err names the program, variant and stage and
 * carries the driver log on one line). gl's context must be current. */
int shader_build(const GlFuncs *gl, const char *dir, const ShaderDesc *desc, GLuint *prog,
                 char *err, size_t errsz);

#endif
