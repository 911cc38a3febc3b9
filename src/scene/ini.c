/* ini.c - line-oriented INI parsing with continuation lines and line numbers. */
#include "scene/ini.h"

#include <ctype.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Trim whitespace at both ends of s in place; returns s moved past leading space. */
static char *trim(char *s)
{
    while (isspace((unsigned char)*s))
        s++;
    size_t n = strlen(s);
    while (n > 0 && isspace((unsigned char)s[n - 1]))
        s[--n] = 0;
    return s;
}

/* Cut an inline comment: whitespace + '#' + (whitespace or end). */
static void cut_comment(char *s)
{
    for (char *p = s; *p; p++) {
        if (*p == '#' && p > s && isspace((unsigned char)p[-1]) &&
            (p[1] == 0 || isspace((unsigned char)p[1]))) {
            *p = 0;
            return;
        }
    }
}

static int add_section(IniFile *f, const char *name, int line)
{
    IniSection *s = realloc(f->sections, (size_t)(f->n_sections + 1) * sizeof *s);
    if (!s)
        return -ENOMEM;
    f->sections = s;
    s[f->n_sections].name = strdup(name);
    s[f->n_sections].line = line;
    if (!s[f->n_sections].name)
        return -ENOMEM;
    return f->n_sections++;
}

static int add_entry(IniFile *f, int sec, const char *key, const char *value, int line)
{
    IniEntry *e = realloc(f->entries, (size_t)(f->n_entries + 1) * sizeof *e);
    if (!e)
        return -ENOMEM;
    f->entries = e;
    e += f->n_entries;
    memset(e, 0, sizeof *e);
    e->section = sec;
    e->line = line;
    e->key = strdup(key);
    e->value = strdup(value);
    if (!e->key || !e->value)
        return -ENOMEM;
    f->n_entries++;
    return 0;
}

/* Append " more" to the last entry's value. */
static int continue_value(IniFile *f, const char *more)
{
    IniEntry *e = &f->entries[f->n_entries - 1];
    size_t a = strlen(e->value), b = strlen(more);
    char *v = realloc(e->value, a + b + 2);
    if (!v)
        return -ENOMEM;
    if (a && b)
        v[a++] = ' ';
    memcpy(v + a, more, b + 1);
    e->value = v;
    return 0;
}

/* Handle one physical line. *cont says whether it continues the previous value. */
static int parse_line(IniFile *f, char *raw, int lineno, int *cont, int *sec, char *err,
                      size_t errsz)
{
    int starts_blank = isspace((unsigned char)raw[0]);
    char *s = trim(raw);
    if (*s == '#' || *s == ';' || (*s == 0 && !*cont)) {
        *cont = 0;
        return 0;
    }
    cut_comment(s);
    s = trim(s);
    size_t n = strlen(s);
    int next_cont = n > 0 && s[n - 1] == '\\';
    if (next_cont)
        s[--n] = 0, s = trim(s);
    if ((*cont || starts_blank) && f->n_entries > 0 && *sec >= 0 &&
        f->entries[f->n_entries - 1].section == *sec && (*cont || !strchr(s, '='))) {
        *cont = next_cont;
        return continue_value(f, s);
    }
    *cont = next_cont;
    if (*s == '[') {
        char *close = strchr(s, ']');
        if (!close || close[1]) {
            snprintf(err, errsz, "%s:%d: expected '[section]'", f->path, lineno);
            return -EINVAL;
        }
        *close = 0;
        char *name = trim(s + 1);
        if (inifile_find_section(f, name) >= 0) {
            snprintf(err, errsz, "%s:%d: section [%s] appears twice", f->path, lineno, name);
            return -EINVAL;
        }
        int rc = add_section(f, name, lineno);
        if (rc >= 0)
            *sec = rc;
        return rc < 0 ? rc : 0;
    }
    char *eq = strchr(s, '=');
    if (!eq || *sec < 0) {
        snprintf(err, errsz, "%s:%d: %s", f->path, lineno,
                 *sec < 0 ? "a key outside any [section]" : "expected 'key = value'");
        return -EINVAL;
    }
    *eq = 0;
    char *key = trim(s), *value = trim(eq + 1);
    if (!*key) {
        snprintf(err, errsz, "%s:%d: missing key before '='", f->path, lineno);
        return -EINVAL;
    }
    if (inifile_find(f, *sec, key)) {
        snprintf(err, errsz, "%s:%d: key '%s' appears twice in [%s]", f->path, lineno, key,
                 f->sections[*sec].name);
        return -EINVAL;
    }
    return add_entry(f, *sec, key, value, lineno);
}

int inifile_parse(const char *text, const char *name, IniFile *out, char *err, size_t errsz)
{
    memset(out, 0, sizeof *out);
    out->path = strdup(name);
    /* a UTF-8 byte-order mark (some Windows editors write one) is not part of the first line */
    if (!strncmp(text, "\xEF\xBB\xBF", 3))
        text += 3;
    char *copy = strdup(text);
    if (!out->path || !copy) {
        free(copy);
        inifile_free(out);
        snprintf(err, errsz, "out of memory");
        return -ENOMEM;
    }
    int sec = -1, cont = 0, rc = 0, lineno = 0;
    for (char *line = copy; line && rc == 0;) {
        char *nl = strchr(line, '\n');
        if (nl)
            *nl = 0;
        size_t n = strlen(line);
        if (n && line[n - 1] == '\r')
            line[n - 1] = 0;
        rc = parse_line(out, line, ++lineno, &cont, &sec, err, errsz);
        line = nl ? nl + 1 : NULL;
    }
    free(copy);
    if (rc < 0) {
        if (rc == -ENOMEM)
            snprintf(err, errsz, "%s: out of memory", name);
        inifile_free(out);
    }
    return rc;
}

int inifile_load(const char *path, IniFile *out, char *err, size_t errsz)
{
    memset(out, 0, sizeof *out);
    FILE *fp = fopen(path, "rb");
    if (!fp) {
        snprintf(err, errsz, "%s: %s", path, strerror(errno));
        return -errno;
    }
    size_t cap = 4096, len = 0, got;
    char *buf = malloc(cap);
    while (buf && (got = fread(buf + len, 1, cap - len - 1, fp)) > 0) {
        len += got;
        if (len + 1 == cap) {
            char *nb = realloc(buf, cap *= 2);
            if (!nb)
                free(buf);
            buf = nb;
        }
    }
    int bad = ferror(fp);
    fclose(fp);
    if (!buf || bad) {
        free(buf);
        snprintf(err, errsz, "%s: %s", path, bad ? "read error" : "out of memory");
        return -EIO;
    }
    buf[len] = 0;
    if (memchr(buf, 0, len)) {
        free(buf);
        snprintf(err, errsz, "%s: not a text file (NUL byte)", path);
        return -EINVAL;
    }
    int rc = inifile_parse(buf, path, out, err, errsz);
    free(buf);
    return rc;
}

void inifile_free(IniFile *f)
{
    for (int i = 0; i < f->n_sections; i++)
        free(f->sections[i].name);
    for (int i = 0; i < f->n_entries; i++) {
        free(f->entries[i].key);
        free(f->entries[i].value);
    }
    free(f->sections);
    free(f->entries);
    free(f->path);
    memset(f, 0, sizeof *f);
}

int inifile_find_section(const IniFile *f, const char *name)
{
    for (int i = 0; i < f->n_sections; i++)
        if (!strcmp(f->sections[i].name, name))
            return i;
    return -1;
}

IniEntry *inifile_find(IniFile *f, int sec, const char *key)
{
    for (int i = 0; i < f->n_entries; i++)
        if (f->entries[i].section == sec && !strcmp(f->entries[i].key, key))
            return &f->entries[i];
    return NULL;
}

int inifile_set(IniFile *f, const char *section, const char *key, const char *value)
{
    int sec = inifile_find_section(f, section);
    if (sec < 0 && (sec = add_section(f, section, 0)) < 0)
        return sec;
    IniEntry *e = inifile_find(f, sec, key);
    if (!e)
        return add_entry(f, sec, key, value, 0);
    char *v = strdup(value);
    if (!v)
        return -ENOMEM;
    free(e->value);
    e->value = v;
    e->line = 0;
    return 0;
}
