/* shader.c - reading, assembling, compiling and linking the GLSL program variants.
 * Sources go to the driver as separate strings with #line marks, so log line numbers count from
 * 1 in header.glsl and again in the body file (source string 1 and 2; Mesa prints 0 for both). */
#include "render/shader.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Read a whole file into a NUL-terminated malloc'd string (caller frees). */
static int read_text(const char *dir, const char *name, char **out, char *err, size_t errsz)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    *out = NULL;
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err, errsz, "shader: cannot open %s", path);
        return -ENOENT;
    }
    char *buf = NULL;
    size_t len = 0, cap = 0, n = 0;
    do {
        if (len + 4096 + 1 > cap) {
            cap = cap ? 2 * cap : 16384;
            char *nb = realloc(buf, cap);
            if (!nb) {
                free(buf);
                fclose(f);
                snprintf(err, errsz, "shader: out of memory reading %s", path);
                return -ENOMEM;
            }
            buf = nb;
        }
        n = fread(buf + len, 1, 4096, f);
        len += n;
    } while (n > 0);
    fclose(f);
    buf[len] = '\0';
    *out = buf;
    return 0;
}

/* Append " | "-joined lines of a driver log to err after `prefix`. */
static void log_to_err(const char *prefix, const char *log, char *err, size_t errsz)
{
    int k = snprintf(err, errsz, "%s: ", prefix);
    size_t pos = k > 0 ? (size_t)k : 0;
    for (const char *s = log; *s && pos + 4 < errsz; s++) {
        if (*s == '\n') {
            if (s[1] && pos + 4 < errsz) {
                memcpy(err + pos, " | ", 3);
                pos += 3;
            }
        } else {
            err[pos++] = *s;
        }
    }
    if (errsz)
        err[pos < errsz ? pos : errsz - 1] = '\0';
}

/* Compile one stage from the header and the body with the stage's define block. */
static int compile_stage(const GlFuncs *gl, GLenum stage, const ShaderDesc *desc,
                         const char *header, const char *body, GLuint *out, char *err, size_t errsz)
{
    const char *stage_name = stage == GL_VERTEX_SHADER ? "vertex" : "fragment";
    const char *srcs[6] = {
        "#version 330 core\n",
        stage == GL_VERTEX_SHADER ? "#define MECH_VERTEX 1\n" : "#define MECH_FRAGMENT 1\n",
        desc->defines ? desc->defines : "",
        "#line 1 1\n",
        header,
        NULL,
    };
    /* the body starts at line 1 of source string 2 */
    char *with_line = malloc(strlen(body) + 16);
    if (!with_line) {
        snprintf(err, errsz, "shader: out of memory");
        return -ENOMEM;
    }
    sprintf(with_line, "#line 1 2\n%s", body);
    srcs[5] = with_line;
    GLuint sh = gl->CreateShader(stage);
    gl->ShaderSource(sh, 6, srcs, NULL);
    gl->CompileShader(sh);
    free(with_line);
    GLint ok = 0;
    gl->GetShaderiv(sh, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[4096] = "", prefix[256];
        gl->GetShaderInfoLog(sh, sizeof log, NULL, log);
        snprintf(prefix, sizeof prefix, "shader %s (%s) %s stage: compile failed", desc->file,
                 desc->variant, stage_name);
        log_to_err(prefix, log, err, errsz);
        gl->DeleteShader(sh);
        return -EINVAL;
    }
    *out = sh;
    return 0;
}

/* Link the two compiled stages into a program; the shaders are deleted either way. */
static int link_program(const GlFuncs *gl, const ShaderDesc *desc, GLuint vs, GLuint fs,
                        GLuint *prog, char *err, size_t errsz)
{
    GLuint p = gl->CreateProgram();
    gl->AttachShader(p, vs);
    gl->AttachShader(p, fs);
    gl->LinkProgram(p);
    gl->DeleteShader(vs);
    gl->DeleteShader(fs);
    GLint ok = 0;
    gl->GetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[4096] = "", prefix[256];
        gl->GetProgramInfoLog(p, sizeof log, NULL, log);
        snprintf(prefix, sizeof prefix, "shader %s (%s): link failed", desc->file, desc->variant);
        log_to_err(prefix, log, err, errsz);
        gl->DeleteProgram(p);
        return -EINVAL;
    }
    *prog = p;
    return 0;
}

int shader_build(const GlFuncs *gl, const char *dir, const ShaderDesc *desc, GLuint *prog,
                 char *err, size_t errsz)
{
    char *header = NULL, *body = NULL;
    GLuint vs = 0, fs = 0;
    *prog = 0;
    int rc = read_text(dir, "header.glsl", &header, err, errsz);
    if (rc == 0)
        rc = read_text(dir, desc->file, &body, err, errsz);
    if (rc == 0)
        rc = compile_stage(gl, GL_VERTEX_SHADER, desc, header, body, &vs, err, errsz);
    if (rc == 0) {
        rc = compile_stage(gl, GL_FRAGMENT_SHADER, desc, header, body, &fs, err, errsz);
        if (rc < 0)
            gl->DeleteShader(vs);
    }
    if (rc == 0)
        rc = link_program(gl, desc, vs, fs, prog, err, errsz);
    free(header);
    free(body);
    return rc;
}
