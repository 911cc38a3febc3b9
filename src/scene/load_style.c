/* load_style.c - the look of a scene's figure: the built-in defaults, then a course's style file
 * ([scene] style = FILE, relative to the scene), then --style FILE, then the scene's own [scene]
 * keys, each over the last. A style file is INI like a scene, with only the look's keys:
 *
 *     [scene]                 theme, background, font, font_size, size, palette
 *     [family]                width (a family's default stroke width)
 *     [overlay]               width (an overlay's default stroke width)
 *
 * and every error in it names its own file:line: [section] key. */
#include "scene/loader.h"

#include "scene/values.h"

#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h> /* stat: a style file must be a regular file */

/* What a style file may hold, for the message about anything else. */
#define STYLE_KEYS                                                                                 \
    "a style file sets [scene] theme, background, font, font_size, size, palette, [family] "       \
    "width and [overlay] width"

void load_look_defaults(SceneLook *look)
{
    *look = (SceneLook){.theme = THEME_LIGHT,
                        .font_size = 16,
                        .width = 1280,
                        .height = 720,
                        .family_width = 2,
                        .overlay_width = 1.5};
}

/* [scene] palette = blue, orange, ...: the colours the automatic cycle takes in turn ("auto":
 * the built-in cycle again, for a scene under a style file that sets one). */
static int load_palette(Loader *L, int sec, SceneLook *look)
{
    IniEntry *e = loader_take(L, sec, "palette");
    if (!e)
        return 0;
    if (!strcmp(e->value, "auto")) {
        look->n_palette = 0;
        return 0;
    }
    char items[SCENE_MAX_PALETTE][VALUES_ITEM_MAX];
    int n = values_split(e->value, items, SCENE_MAX_PALETTE);
    if (n < 0)
        return loader_fail(L, e, "more than %d colours", SCENE_MAX_PALETTE);
    for (int i = 0; i < n; i++)
        if (values_color(items[i], &look->palette[i]) < 0)
            return loader_fail(L, e,
                               "unknown colour '%s' (a palette name, C0..C7 or #rrggbb; or "
                               "auto for the built-in cycle)",
                               items[i]);
    look->n_palette = n;
    return 0;
}

/* The `width` of section `section` (a style file's [family] or [overlay]) into *w. */
static int load_default_width(Loader *L, const char *section, double *w)
{
    IniEntry *e = loader_take(L, inifile_find_section(&L->ini, section), "width");
    double v = 0;
    int rc = e ? loader_eval(L, e, &v) : 0;
    if (!e || rc)
        return rc;
    if (!(v > 0 && v <= 50))
        return loader_fail(L, e, "width must be in (0, 50] px, not %g", v);
    *w = v;
    return 0;
}

/* theme, font and font_size of [scene] (index sec) over *look. */
static int load_look_text(Loader *L, int sec, SceneLook *look)
{
    IniEntry *e = loader_take(L, sec, "theme");
    if (e && theme_find(e->value, &look->theme) < 0)
        return loader_fail(L, e, "expected light, dark or grey, not '%s'", e->value);
    if ((e = loader_take(L, sec, "font"))) {
        if (strcmp(e->value, "serif") && strcmp(e->value, "sans"))
            return loader_fail(L, e, "expected sans or serif, not '%s'", e->value);
        look->serif = !strcmp(e->value, "serif");
    }
    if ((e = loader_take(L, sec, "font_size"))) {
        double fs = 0;
        int rc = loader_eval(L, e, &fs);
        if (rc)
            return rc;
        if (!(fs >= 4 && fs <= 200))
            return loader_fail(L, e, "font size %g px is out of range [4, 200]", fs);
        look->font_size = fs;
    }
    return 0;
}

int load_look(Loader *L, SceneLook *look)
{
    int sec = inifile_find_section(&L->ini, "scene");
    IniEntry *e = loader_take(L, sec, "size");
    if (e && values_size(e->value, &look->width, &look->height) < 0)
        return loader_fail(L, e, "expected WIDTHxHEIGHT, e.g. 1280x720, not '%s'", e->value);
    int has_bg = loader_take(L, sec, "background") != NULL;
    int rc = loader_color(L, sec, "background", &look->background);
    look->has_background |= has_bg;
    if (!rc)
        rc = load_look_text(L, sec, look);
    if (!rc)
        rc = load_palette(L, sec, look);
    /* a scene's sections all have names ([family.NAME]): these are a style file's */
    if (!rc)
        rc = load_default_width(L, "family", &look->family_width);
    if (!rc)
        rc = load_default_width(L, "overlay", &look->overlay_width);
    return rc;
}

/* The sections and keys of style file S are all the look's. */
static int check_style_file(Loader *S)
{
    for (int sec = 0; sec < S->ini.n_sections; sec++) {
        const char *name = S->ini.sections[sec].name;
        if (strcmp(name, "scene") && strcmp(name, "family") && strcmp(name, "overlay"))
            return loader_sec_fail(S, sec, "is not a section of a style file (" STYLE_KEYS ")");
    }
    for (int i = 0; i < S->ini.n_entries; i++)
        if (!S->ini.entries[i].used)
            return loader_fail(S, &S->ini.entries[i], "unknown key (" STYLE_KEYS ")");
    return 0;
}

/* Read style file `path` over L->look. `from` is the scene's [scene] style entry that named
 * it, or NULL for --style. */
static int apply_style_file(Loader *L, const char *path, const IniEntry *from)
{
    /* a file that is not there is the naming entry's fault; errors inside it are its own. Only
     * a regular file: a device or FIFO named by a scene would never end (/dev/zero) */
    struct stat st;
    int e = stat(path, &st) < 0 ? errno : !S_ISREG(st.st_mode) ? EINVAL : 0;
    const char *why = e == EINVAL ? "not a regular file" : strerror(e);
    if (e && from)
        return loader_fail(L, from, "cannot read style file '%s': %s", path, why);
    if (e) {
        snprintf(L->err, L->errsz, "--style %s: %s", path, why);
        return -e;
    }
    Loader S = {.s = L->s, .err = L->err, .errsz = L->errsz};
    int rc = inifile_load(path, &S.ini, L->err, L->errsz);
    if (rc < 0)
        return rc;
    rc = load_look(&S, &L->look);
    if (!rc)
        rc = check_style_file(&S);
    inifile_free(&S.ini);
    return rc;
}

int load_scene_look(Loader *L)
{
    load_look_defaults(&L->look);
    IniEntry *e = loader_take(L, inifile_find_section(&L->ini, "scene"), "style");
    int rc = 0;
    if (e) {
        /* relative to the scene file's directory, as a course keeps its style beside them */
        const char *slash = strrchr(L->ini.path, '/');
        int dir = e->value[0] != '/' && slash ? (int)(slash - L->ini.path) + 1 : 0;
        char path[PATH_MAX];
        if (!e->value[0])
            return loader_fail(L, e, "expected the path of a style file");
        if (snprintf(path, sizeof path, "%.*s%s", dir, L->ini.path, e->value) >= (int)sizeof path)
            return loader_fail(L, e, "path too long");
        rc = apply_style_file(L, path, e);
    }
    if (!rc && L->style)
        rc = apply_style_file(L, L->style, NULL);
    if (!rc)
        rc = load_look(L, &L->look);
    return rc;
}
