/* replay.c - runs one fuzz harness, built with the normal compiler and no libFuzzer, over a
 * fixed set of inputs, so that `make test` (and `make sanitize`, under ASan and UBSan) keeps
 * every harness compiling and every crash the fuzzers once found fixed. Linked with one
 * fuzz_NAME.c; FUZZ_NAME names it. The inputs, relative to the checkout:
 *   - every file of tests/fuzz/regress/NAME/ (the crashes found, one file each),
 *   - every scene of scenes/ and every golden baseline of tests/golden/,
 *   - every line of tests/fuzz/expr.seeds and tests/fuzz/set.seeds, each as its own input.
 * Any byte string is a valid input of any harness, so each sees them all. A crash is the
 * failure; the one PASS line counts the inputs run. */
#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
/* Defined by the harnesses that set something up first (libFuzzer calls it once). */
int LLVMFuzzerInitialize(int *argc, char ***argv) __attribute__((weak));

#ifndef FUZZ_NAME
#error "build with -DFUZZ_NAME=\"name\""
#endif

static int n_run;

/* The whole of a file (malloc'd), its size in *size; NULL if it cannot be read. */
static char *slurp(const char *path, size_t *size)
{
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return NULL;
    size_t cap = 4096, n = 0;
    char *buf = malloc(cap);
    while (buf) {
        n += fread(buf + n, 1, cap - n, fp);
        if (n < cap)
            break;
        char *grown = realloc(buf, cap * 2);
        if (!grown)
            free(buf);
        buf = grown, cap *= 2;
    }
    fclose(fp);
    *size = n;
    return buf;
}

static void run_one(const void *data, size_t size)
{
    LLVMFuzzerTestOneInput(data, size);
    n_run++;
}

static int by_name(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* Each regular file of dir whose name ends in suffix ("" for any), in name order. */
static void run_dir(const char *dir, const char *suffix)
{
    DIR *d = opendir(dir);
    if (!d)
        return;
    char **names = NULL;
    size_t n = 0;
    for (struct dirent *de; (de = readdir(d));) {
        size_t len = strlen(de->d_name), sl = strlen(suffix);
        if (de->d_name[0] == '.' || len < sl || strcmp(de->d_name + len - sl, suffix))
            continue;
        char **grown = realloc(names, (n + 1) * sizeof *names);
        if (!grown)
            break;
        names = grown;
        names[n++] = strdup(de->d_name);
    }
    closedir(d);
    qsort(names, n, sizeof *names, by_name);
    for (size_t i = 0; i < n; i++) {
        char path[1024];
        snprintf(path, sizeof path, "%s/%s", dir, names[i]);
        size_t size;
        char *data = slurp(path, &size);
        if (data)
            run_one(data, size);
        free(data);
        free(names[i]);
    }
    free(names);
}

/* Each line of path (without its newline) as one input. */
static void run_lines(const char *path)
{
    size_t size;
    char *text = slurp(path, &size);
    if (!text)
        return;
    for (size_t at = 0; at < size;) {
        const char *nl = memchr(text + at, '\n', size - at);
        size_t len = nl ? (size_t)(nl - (text + at)) : size - at;
        run_one(text + at, len);
        at += len + 1;
    }
    free(text);
}

int main(int argc, char **argv)
{
    if (LLVMFuzzerInitialize)
        LLVMFuzzerInitialize(&argc, &argv);
    run_dir("tests/fuzz/regress/" FUZZ_NAME, "");
    run_dir("scenes", ".scene");
    run_dir("tests/golden", ".txt");
    run_lines("tests/fuzz/expr.seeds");
    run_lines("tests/fuzz/set.seeds");
    if (n_run < 40) { /* the scenes alone are more: run from elsewhere than the checkout */
        printf("FAIL: fuzz_%s replay: only %d inputs found (run from the checkout)\n", FUZZ_NAME,
               n_run);
        return 1;
    }
    printf("PASS: fuzz_%s replay: %d inputs without a crash\n", FUZZ_NAME, n_run);
    return 0;
}
