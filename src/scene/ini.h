/* ini.h - a small INI reader that keeps line numbers, for scene files.
 * Syntax: `[section]` or `[kind.name]` headers; `key = value`; full-line comments start with '#'
 * or ';'; an inline comment is whitespace, '#', then whitespace or the line's end (so colours like
 * #0072B2 survive); a line that follows a line ending in '\', or starts with whitespace and holds
 * no '=', continues the previous value. No line-length limit. (Debian's libinih reports no line
 * numbers to its handler and cuts lines at 200 characters, hence this reader.) A UTF-8
 * byte-order mark at the start of the text is skipped. Its functions carry the prefix inifile_
 * (ini_parse, ini_load... are libinih's and other INI libraries' exported names). */
#ifndef MECHANIM_INI_H
#define MECHANIM_INI_H

#include <stddef.h>

typedef struct IniEntry {
    int section; /* index into IniFile.sections */
    char *key;
    char *value; /* continuation lines joined with single spaces, trimmed */
    int line;    /* 1-based line of the key; 0 for a value set from the command line */
    int used;    /* set by the consumer when it reads the entry (to find unknown keys) */
} IniEntry;

typedef struct IniSection {
    char *name; /* e.g. "system", "panel.orbit" */
    int line;
} IniSection;

/* A parsed file: owns all strings; free with inifile_free. */
typedef struct IniFile {
    char *path; /* as given to inifile_load / inifile_parse */
    IniSection *sections;
    int n_sections;
    IniEntry *entries;
    int n_entries;
} IniFile;

/* Read and parse `path`. Errors ("scenes/x.scene:12: expected 'key = value'") go to err. */
int inifile_load(const char *path, IniFile *out, char *err, size_t errsz);

/* Parse text held in memory; `name` is used as the path in messages. */
int inifile_parse(const char *text, const char *name, IniFile *out, char *err, size_t errsz);

/* Free everything and zero the struct. */
void inifile_free(IniFile *f);

/* The index of section `name`, or -1. */
int inifile_find_section(const IniFile *f, const char *name);

/* The entry `key` of section index `sec`, or NULL. Does not mark it used. */
IniEntry *inifile_find(IniFile *f, int sec, const char *key);

/* Set section.key to value (adding the section/entry when missing), line 0 = command line. */
int inifile_set(IniFile *f, const char *section, const char *key, const char *value);

#endif
