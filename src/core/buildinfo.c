/* buildinfo.c - see buildinfo.h. */
#include "core/buildinfo.h"

#include <stdio.h>
#include <string.h>

#ifdef __FAST_MATH__
#error "mechanim must not be built with -ffast-math: golden digests and determinism need IEEE arithmetic"
#endif

#if defined(__clang__)
#define BUILDINFO_CC "clang " __clang_version__
#elif defined(__GNUC__)
#define BUILDINFO_CC "gcc " __VERSION__
#else
#define BUILDINFO_CC "cc"
#endif

#ifdef __OPTIMIZE__
#define BUILDINFO_OPT " -O"
#else
#define BUILDINFO_OPT " -O0"
#endif

/* Append " name" to buf when `have`. */
static void add(char *buf, size_t n, int have, const char *name)
{
    if (have && strlen(buf) + strlen(name) + 2 < n)
        strcat(buf, " "), strcat(buf, name);
}

const char *buildinfo_string(void)
{
    static char s[200];
    if (s[0])
        return s;
    char isa[64] = "", cpu[64] = "";
#if defined(__FMA__)
    add(isa, sizeof isa, 1, "fma");
#endif
#if defined(__AVX2__)
    add(isa, sizeof isa, 1, "avx2");
#endif
#if defined(__AVX512F__)
    add(isa, sizeof isa, 1, "avx512f");
#endif
#if (defined(__x86_64__) || defined(__i386__)) && defined(__GNUC__)
    __builtin_cpu_init();
    add(cpu, sizeof cpu, __builtin_cpu_supports("fma"), "fma");
    add(cpu, sizeof cpu, __builtin_cpu_supports("avx2"), "avx2");
    add(cpu, sizeof cpu, __builtin_cpu_supports("avx512f"), "avx512f");
#endif
    snprintf(s, sizeof s, "%s%s; isa%s; cpu%s", BUILDINFO_CC, BUILDINFO_OPT, isa[0] ? isa : " base",
             cpu[0] ? cpu : " base");
    return s;
}
