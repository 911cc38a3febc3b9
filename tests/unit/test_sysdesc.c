/* test_sysdesc.c - the system descriptors' counts agree with their arrays. A count written by
 * hand beside an array drifts (an added parameter stays invisible, a removed one reads past the
 * array), so every src/sim/sys_*.c must take each count from the array with COUNT_OF; this
 * reads the sources to check that, then checks at run time what a count implies: every counted
 * entry is filled in, a zero count goes with a NULL array and slot, and names are unique. */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "sim/system.h"

/* A count field of SystemClass and the array field it counts. */
typedef struct CountPair {
    const char *count, *array;
} CountPair;

static const CountPair PAIRS[] = {
    {"n_param", "params"},
    {"n_state", "state"},
    {"n_derived", "derived_vars"},
    {"n_event", "event_defs"},
};

/* The whole file at `path` (malloc'd, NUL-terminated), or NULL. */
static char *read_text(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    char *buf = NULL;
    size_t n = 0, cap = 0, got;
    do {
        if (n + 4096 + 1 > cap) {
            char *grown = realloc(buf, cap = 2 * cap + 4096 + 1);
            if (!grown)
                break;
            buf = grown;
        }
        got = fread(buf + n, 1, cap - n - 1, f);
        n += got;
    } while (got > 0);
    fclose(f);
    if (buf)
        buf[n] = 0;
    return buf;
}

/* The value text of initialiser `.field = VALUE,` inside [from, to) into out (trimmed), or ""
 * when the field is not set there. */
static void field_value(const char *from, const char *to, const char *field, char *out, size_t n)
{
    char key[64];
    snprintf(key, sizeof key, ".%s = ", field);
    const char *p = strstr(from, key), *v = p ? p + strlen(key) : NULL;
    const char *end = v ? strchr(v, ',') : NULL;
    out[0] = 0;
    if (p && end && end < to)
        snprintf(out, n, "%.*s", (int)(end - v), v);
}

/* Check one descriptor source: each count is COUNT_OF(its array), or absent/0 with NULL. */
static int check_source(const char *file, const char *text)
{
    const char *from = strstr(text, "const SystemClass sys_"), *to = from ? strstr(from, "};") : 0;
    char name[192];
    snprintf(name, sizeof name, "%s: one SystemClass descriptor", file);
    if (!CHECK(name, from && to))
        return 0;
    for (int i = 0; i < (int)(sizeof PAIRS / sizeof PAIRS[0]); i++) {
        char count[128], array[128], want[160];
        field_value(from, to, PAIRS[i].count, count, sizeof count);
        field_value(from, to, PAIRS[i].array, array, sizeof array);
        int none = !array[0] || !strcmp(array, "NULL");
        snprintf(want, sizeof want, "COUNT_OF(%s)", array);
        snprintf(name, sizeof name, "%s: .%s = %s", file, PAIRS[i].count,
                 none ? "0 (no array)" : want);
        if (!CHECK(name, none ? !count[0] || !strcmp(count, "0") : !strcmp(count, want)))
            printf("      found .%s = %s beside .%s = %s\n", PAIRS[i].count,
                   count[0] ? count : "(unset)", PAIRS[i].array, array[0] ? array : "(unset)");
    }
    return 1;
}

/* Every src/sim/sys_*.c; returns how many descriptors were found. */
static int test_sources(void)
{
    const char *dir = MECHANIM_ROOT "/src/sim";
    DIR *d = opendir(dir);
    int found = 0;
    if (!CHECK("src/sim can be listed", d))
        return 0;
    struct dirent *e;
    while ((e = readdir(d))) {
        size_t n = strlen(e->d_name);
        if (strncmp(e->d_name, "sys_", 4) || n < 6 || strcmp(e->d_name + n - 2, ".c"))
            continue;
        char path[1024];
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        char *text = read_text(path);
        found += text && check_source(e->d_name, text);
        free(text);
    }
    closedir(d);
    return found;
}

/* Whether names[0..n) (stride bytes apart, each a const char * at the start of an entry) are
 * all non-empty and distinct. */
static int names_ok(const void *base, size_t stride, int n)
{
    for (int i = 0; i < n; i++) {
        const char *a = *(const char *const *)((const char *)base + i * stride);
        if (!a || !a[0])
            return 0;
        for (int j = 0; j < i; j++)
            if (!strcmp(a, *(const char *const *)((const char *)base + j * stride)))
                return 0;
    }
    return 1;
}

/* What a descriptor's counts imply, at run time. */
static void check_counts(const SystemClass *s)
{
    char name[160];
    int ok = s->n_param >= 0 && s->n_state > 0 && s->n_derived >= 0 && s->n_event >= 0 &&
             (s->n_param > 0) == (s->params != NULL) && s->state != NULL &&
             (s->n_derived > 0) == (s->derived_vars != NULL) &&
             (s->n_derived > 0) == (s->derived != NULL) &&
             (s->n_event > 0) == (s->event_defs != NULL) && (s->n_event > 0) == (s->events != NULL);
    snprintf(name, sizeof name, "%s: a zero count goes with a NULL array and slot", s->name);
    CHECK(name, ok);
    if (!ok)
        return;
    int filled = names_ok(s->params, sizeof *s->params, s->n_param) &&
                 names_ok(s->state, sizeof *s->state, s->n_state) &&
                 names_ok(s->derived_vars, sizeof *s->derived_vars, s->n_derived) &&
                 names_ok(s->event_defs, sizeof *s->event_defs, s->n_event);
    for (int i = 0; i < s->n_param; i++)
        filled = filled && s->params[i].unit && s->params[i].doc;
    for (int i = 0; i < s->n_state; i++)
        filled = filled && s->state[i].unit && s->state[i].doc;
    for (int i = 0; i < s->n_derived; i++)
        filled = filled && s->derived_vars[i].unit && s->derived_vars[i].doc;
    snprintf(name, sizeof name, "%s: every counted entry is filled in, names unique", s->name);
    CHECK(name, filled);
}

int main(void)
{
    int found = test_sources();
    CHECK("every sys_*.c descriptor is listed in a group (as many as system_count)",
          found > 0 && found == system_count());
    for (int i = 0; system_at(i); i++)
        check_counts(system_at(i));
    return check_exit();
}
