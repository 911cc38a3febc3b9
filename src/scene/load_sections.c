/* load_sections.c - which sections a scene may have (misspelt ones named with a suggestion),
 * keys no loader read, and the --set overrides applied before loading. */
#include "scene/loader.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const fixed_sections[] = {"scene",      "system", "params",     "initial",
                                             "integrator", "time",   "lagrangian", NULL};

static const char *const prefixed_sections[] = {"family", "panel", "overlay", "label",
                                                "shape",  "sweep", NULL};

/* Edit distance of a and b counting a swap of neighbours as one edit (optimal string alignment);
 * texts longer than 31 characters count as far from everything. */
static int edit_distance(const char *a, const char *b)
{
    size_t m = strlen(a), n = strlen(b);
    int d[32][32];
    if (m > 31 || n > 31)
        return 99;
    for (size_t i = 0; i <= m; i++)
        d[i][0] = (int)i;
    for (size_t j = 0; j <= n; j++)
        d[0][j] = (int)j;
    for (size_t i = 1; i <= m; i++) {
        for (size_t j = 1; j <= n; j++) {
            int c = d[i - 1][j - 1] + (a[i - 1] != b[j - 1]);
            c = d[i - 1][j] + 1 < c ? d[i - 1][j] + 1 : c;
            c = d[i][j - 1] + 1 < c ? d[i][j - 1] + 1 : c;
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] &&
                d[i - 2][j - 2] + 1 < c)
                c = d[i - 2][j - 2] + 1;
            d[i][j] = c;
        }
    }
    return d[m][n];
}

/* The entry of `list` within two edits of `word` (the nearest), or NULL. */
static const char *nearest(const char *const *list, const char *word)
{
    const char *best = NULL;
    int bd = 3;
    for (int i = 0; list[i]; i++) {
        int d = edit_distance(list[i], word);
        if (d < bd)
            bd = d, best = list[i];
    }
    return best;
}

/* What is wrong with section name `name`, into msg; 0 when it is a known section. */
static int section_problem(const char *name, char *msg, size_t n)
{
    const char *dot = strchr(name, '.');
    char kind[64];
    snprintf(kind, sizeof kind, "%.*s", dot ? (int)(dot - name) : (int)strlen(name), name);
    int prefixed = 0;
    for (int i = 0; prefixed_sections[i]; i++)
        prefixed |= !strcmp(kind, prefixed_sections[i]);
    for (int i = 0; !dot && fixed_sections[i]; i++)
        if (!strcmp(name, fixed_sections[i]))
            return 0;
    if (prefixed && dot && dot[1])
        return 0;
    if (prefixed) {
        snprintf(msg, n, "section [%s] needs a name: [%s.NAME]", name, kind);
        return -1;
    }
    const char *near = nearest(dot ? prefixed_sections : fixed_sections, kind);
    int near_prefixed = dot != NULL;
    if (!near && !dot)
        near = nearest(prefixed_sections, kind), near_prefixed = 1;
    if (near) {
        snprintf(msg, n, "unknown section [%s]; did you mean [%s%s%s]?", name, near,
                 near_prefixed ? "." : "", near_prefixed ? (dot ? dot + 1 : "NAME") : "");
        return -1;
    }
    snprintf(msg, n,
             "unknown section [%s] (known: scene, system, lagrangian, params, initial, "
             "integrator, time, family.NAME, panel.NAME, overlay.NAME, label.NAME, shape.NAME, "
             "sweep.NAME)",
             name);
    return -1;
}

/* Every section name must be a known one: checked before any section is loaded, so that a
 * misspelt [panle.orbit] is named as such rather than reported as a missing panel. */
int load_check_sections(Loader *L)
{
    for (int sec = 0; sec < L->ini.n_sections; sec++) {
        char msg[400];
        if (!section_problem(L->ini.sections[sec].name, msg, sizeof msg))
            continue;
        int line = L->ini.sections[sec].line;
        const IniEntry *e = NULL;
        for (int i = 0; !line && !e && i < L->ini.n_entries; i++)
            if (L->ini.entries[i].section == sec)
                e = &L->ini.entries[i];
        if (line)
            snprintf(L->err, L->errsz, "%s:%d: %s", L->ini.path, line, msg);
        else
            snprintf(L->err, L->errsz, "%s: --set %s.%s: %s", L->ini.path,
                     L->ini.sections[sec].name, e ? e->key : "", msg);
        return -EINVAL;
    }
    return 0;
}

/* Every key must have been read by a loader. */
int load_check_unknown(Loader *L)
{
    for (int i = 0; i < L->ini.n_entries; i++)
        if (!L->ini.entries[i].used)
            return loader_fail(L, &L->ini.entries[i], "unknown key");
    return 0;
}

/* Apply "section.key=value" overrides to the parsed file. Values are read whole, whatever their
 * length; the key is the text between the last '.' before the '=' and the '='. */
int load_overrides(Loader *L, const char *const *ov, int n)
{
    for (int i = 0; i < n; i++) {
        char *buf = strdup(ov[i]);
        if (!buf) {
            snprintf(L->err, L->errsz, "out of memory");
            return -ENOMEM;
        }
        char *eq = strchr(buf, '='), *dot = NULL;
        for (char *p = buf; eq && p < eq; p++)
            if (*p == '.')
                dot = p;
        if (!eq || !dot || dot == buf || dot + 1 == eq) {
            snprintf(L->err, L->errsz, "--set %s: expected SECTION.KEY=VALUE", ov[i]);
            free(buf);
            return -EINVAL;
        }
        *eq = *dot = 0;
        char *key = dot + 1, *value = eq + 1;
        while (*value == ' ')
            value++;
        for (char *p = eq - 1; p > key && *p == ' '; p--)
            *p = 0;
        int rc = inifile_set(&L->ini, buf, key, value);
        free(buf);
        if (rc < 0) {
            snprintf(L->err, L->errsz, "out of memory");
            return -ENOMEM;
        }
    }
    return 0;
}
