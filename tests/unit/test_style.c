/* test_style.c - themes and style files: the theme records and their colour mapping
 * (src/scene/theme.c), [scene] theme and palette, and style files (src/scene/load_style.c):
 * what they set, the precedence of --set, the scene's keys, --style and the scene's own style
 * file, and errors that name the style file's line, section and key. Files are written to a
 * temp directory. The figures' colours under each theme are tested in test_figure.c. */
#include "check.h"
#include "scene/scene.h"
#include "scene/theme.h"
#include "scene/values.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static char tmpdir[256];
static char written[64][400]; /* the files written, removed at the end */
static int n_written;

/* Does `msg` contain `want`? Prints both when not. */
static int has(const char *msg, const char *want)
{
    if (strstr(msg, want))
        return 1;
    printf("      message \"%s\" lacks \"%s\"\n", msg, want);
    return 0;
}

/* Write `text` to tmpdir/name; the path goes to path (may be NULL). */
static int write_file(const char *name, const char *text, char *path, size_t n)
{
    char p[400];
    snprintf(p, sizeof p, "%s/%s", tmpdir, name);
    FILE *fp = n_written < 64 ? fopen(p, "w") : NULL;
    if (!fp)
        return -1;
    fputs(text, fp);
    fclose(fp);
    snprintf(written[n_written++], sizeof written[0], "%s", p);
    if (path)
        snprintf(path, n, "%s", p);
    return 0;
}

static int same_color(Color a, Color b)
{
    return fabsf(a.r - b.r) < 1e-6f && fabsf(a.g - b.g) < 1e-6f && fabsf(a.b - b.b) < 1e-6f &&
           fabsf(a.a - b.a) < 1e-6f;
}

static Color named(const char *name)
{
    Color c = {0, 0, 0, 0};
    values_color(name, &c);
    return c;
}

/* ---- theme records ------------------------------------------------------------------------ */

static void test_theme_records(void)
{
    ThemeKind k = THEME_COUNT;
    CHECK("theme_find: light, dark, grey and gray",
          theme_find("light", &k) == 0 && k == THEME_LIGHT && theme_find("dark", &k) == 0 &&
              k == THEME_DARK && theme_find("grey", &k) == 0 && k == THEME_GREY &&
              theme_find("gray", &k) == 0 && k == THEME_GREY);
    CHECK("theme_find: an unknown name is -1", theme_find("Dark", &k) < 0);
    CHECK("theme_get: out of range gives light", theme_get(THEME_COUNT) == theme_get(THEME_LIGHT));
    CHECK("theme names match the records",
          !strcmp(theme_get(THEME_DARK)->name, "dark") && !strcmp(theme_names[THEME_GREY], "grey"));

    /* light: the painters' old constants, and nothing mapped */
    const Theme *light = theme_get(THEME_LIGHT), *dark = theme_get(THEME_DARK);
    const Theme *grey = theme_get(THEME_GREY);
    CHECK("light: the ink, grid and legend box of before",
          same_color(light->ink, (Color){0.15f, 0.15f, 0.15f, 1}) &&
              same_color(light->grid, (Color){0.88f, 0.88f, 0.88f, 1}) &&
              same_color(light->legend_fill, (Color){1, 1, 1, 0.88f}) &&
              same_color(light->background, (Color){1, 1, 1, 1}));
    Color blue = named("blue"), black = named("black"), c;
    CHECK("light: theme_map is the identity",
          same_color(theme_map(light, blue), blue) && same_color(theme_map(light, black), black));

    /* dark: a dark slide with light ink; black turns light, hues stay, fills stay dim */
    CHECK("dark: background dark, ink light, grid just above the background",
          dark->background.r < 0.2f && dark->ink.r > 0.8f && dark->grid.r > dark->background.r &&
              dark->grid.r < 0.3f && dark->legend_fill.r < 0.3f);
    c = theme_map(dark, black);
    CHECK("dark: black becomes near-white", c.r > 0.85f && c.r == c.g && c.g == c.b);
    Color g = theme_map(dark, named("grey")), lg = theme_map(dark, named("lightgrey"));
    CHECK("dark: grey stays a mid grey, darker than mapped black", g.r > 0.4f && g.r < c.r - 0.3f);
    CHECK("dark: a light fill becomes a surface above the background, below grey",
          lg.r > dark->background.r + 0.05f && lg.r < g.r);
    CHECK("dark: hues are kept, alpha too", same_color(theme_map(dark, blue), blue) &&
                                                theme_map(dark, (Color){0, 0, 0, 0.4f}).a == 0.4f);

    /* grey: every colour to a grey */
    c = theme_map(grey, named("orange"));
    CHECK("grey: a hue becomes its luma grey", c.r == c.g && c.g == c.b && c.r > 0.5f);
}

/* The first eight looks of the grey sequence all differ (grey level or dash length), the first
 * is solid, and a grey differs from the other by a lightness step the lint can see. */
static void test_grey_looks(void)
{
    int distinct = 1;
    for (int a = 0; a < 8; a++)
        for (int b = a + 1; b < 8; b++) {
            float da[2], db[2];
            theme_curve_dash(a, 2, da), theme_curve_dash(b, 2, db);
            distinct &= da[0] != db[0] || theme_curve_grey(a).r != theme_curve_grey(b).r;
        }
    CHECK("grey looks 0..7 differ in grey level or dash", distinct);
    float d0[2], d1[2], d2[2];
    theme_curve_dash(0, 2, d0), theme_curve_dash(1, 2, d1), theme_curve_dash(1, 4, d2);
    CHECK("grey look 0 is solid, look 1 dashed, dashes grow with the width",
          d0[0] == 0 && d1[0] > 0 && d2[0] == 2 * d1[0]);
    CHECK("grey looks 0 and 1 differ in grey by at least 0.4",
          fabsf(theme_curve_grey(0).r - theme_curve_grey(1).r) >= 0.4f);
}

/* ---- style files -------------------------------------------------------------------------- */

#define PEND "[system]\nname = pendulum\ng = 9.8\nl = 1\n[time]\nt1 = 1\n[panel.p]\nkind = plot\n"

/* Load scene text `text` (written as `name`) with --style `style` (may be NULL) and --set
 * overrides; NULL on failure with the message in err. */
static Scene *load(const char *name, const char *text, const char *style, const char *const *ov,
                   int n_ov, char *err, size_t errsz)
{
    char path[400];
    Scene *s = NULL;
    SceneLoadOptions o = {.overrides = ov, .n_overrides = n_ov, .style = style};
    if (write_file(name, text, path, sizeof path) < 0 ||
        scene_load_with(&s, path, &o, err, errsz) < 0)
        return NULL;
    return s;
}

static void test_style_file(void)
{
    char err[600] = "", dir[320], other[400];
    snprintf(dir, sizeof dir, "%s/styles", tmpdir);
    mkdir(dir, 0777);
    write_file("styles/course.style",
               "# a course's look\n"
               "[scene]\n"
               "theme = dark\n"
               "font = serif\n"
               "font_size = 2*9\n"
               "size = 1024x768\n"
               "palette = green, purple\n"
               "[family]\n"
               "width = 3\n"
               "[overlay]\n"
               "width = 2.5\n",
               NULL, 0);
    write_file("print.style", "[scene]\ntheme = grey\n", other, sizeof other);
    const char *ov_light[] = {"scene.theme=light"};
    const char *scene = "[scene]\nstyle = styles/course.style\n" PEND
                        "[family.a]\ntheta = 1, 2, 3\n[family.b]\ntheta = 1\n"
                        "[overlay.o]\nrange = 0, 1\nx = s\ny = s\n";

    /* everything the style file sets, taken by a scene that sets none of it */
    Scene *s = load("a.scene", scene, NULL, NULL, 0, err, sizeof err);
    CHECK("style file: the scene loads", s != NULL);
    if (s) {
        CHECK("style file: theme, font, font size and size",
              s->theme == THEME_DARK && s->serif == 1 && s->font_size == 18 && s->width == 1024 &&
                  s->height == 768);
        CHECK("style file: the theme's background",
              same_color(s->background, theme_get(THEME_DARK)->background));
        CHECK("style file: family and overlay widths",
              s->families[0].style.width == 3 && s->overlays[0].style.width == 2.5f);
        CHECK("style file: families without a colour take the palette in turn",
              s->n_palette == 2 && same_color(s->members[0].color, named("green")) &&
                  same_color(s->members[3].color, named("purple")));
        scene_free(&s);
    }

    /* the scene's own keys win over its style file */
    s = load("b.scene",
             "[scene]\nstyle = styles/course.style\ntheme = light\nfont_size = 12\n"
             "background = #102030\npalette = auto\n" PEND "[family.a]\ntheta = 1\n"
             "[family.b]\ntheta = 2\nwidth = 1\n",
             NULL, NULL, 0, err, sizeof err);
    CHECK("precedence: the scene's keys over its style file",
          s && s->theme == THEME_LIGHT && s->font_size == 12 && s->serif == 1 &&
              s->background.r < 0.1f && s->n_palette == 0 &&
              same_color(s->members[0].color, values_cycle(0)) &&
              same_color(s->members[1].color, values_cycle(1)) && s->families[0].style.width == 3 &&
              s->families[1].style.width == 1);
    scene_free(&s);

    /* --style over the scene's style file (what it leaves out still comes from that) */
    s = load("c.scene", scene, other, NULL, 0, err, sizeof err);
    CHECK("precedence: --style over the scene's style file, which fills in the rest",
          s && s->theme == THEME_GREY && s->serif == 1 && s->font_size == 18);
    scene_free(&s);
    /* --set over everything */
    s = load("d.scene", scene, other, ov_light, 1, err, sizeof err);
    CHECK("precedence: --set over --style and the style file", s && s->theme == THEME_LIGHT);
    scene_free(&s);
    /* --style alone, on a scene without a style key */
    s = load("e.scene", PEND, other, NULL, 0, err, sizeof err);
    CHECK("--style on a scene without [scene] style", s && s->theme == THEME_GREY);
    scene_free(&s);
    /* a scene without any of it: the built-in look */
    s = load("f.scene", PEND, NULL, NULL, 0, err, sizeof err);
    CHECK("no style: light, sans, 16 px, 1280x720, white, the built-in cycle",
          s && s->theme == THEME_LIGHT && !s->serif && s->font_size == 16 && s->width == 1280 &&
              s->height == 720 && same_color(s->background, (Color){1, 1, 1, 1}) &&
              s->n_palette == 0 && same_color(s->members[0].color, values_cycle(0)) &&
              s->families[0].style.width == 2);
    scene_free(&s);
}

/* A style file `style_text` named by a scene fails with `want` at style file line `line`. */
static int style_fails(const char *style_text, int line, const char *want)
{
    char spath[400], err[600] = "", where[440];
    static int n;
    char sname[32], scene[200];
    snprintf(sname, sizeof sname, "bad%02d.style", n++);
    if (write_file(sname, style_text, spath, sizeof spath) < 0)
        return 0;
    snprintf(scene, sizeof scene, "[scene]\nstyle = %s\n" PEND, sname);
    Scene *s = load("bad.scene", scene, NULL, NULL, 0, err, sizeof err);
    scene_free(&s);
    snprintf(where, sizeof where, "%s:%d: ", spath, line);
    return has(err, where) && has(err, want);
}

static void test_style_errors(void)
{
    CHECK("style error: an unknown key names the style file's line, section and key",
          style_fails("[scene]\ntheme = dark\ntitle = x\n", 3,
                      "[scene] title: unknown key (a style file sets"));
    CHECK("style error: a style file cannot name another",
          style_fails("[scene]\nstyle = other.style\n", 2, "[scene] style: unknown key"));
    CHECK("style error: a section of a scene",
          style_fails("[scene]\ntheme = dark\n[panel.p]\nkind = plot\n", 3,
                      "[panel.p] is not a section of a style file"));
    CHECK("style error: an unknown theme",
          style_fails("[scene]\ntheme = blue\n", 2,
                      "[scene] theme: expected light, dark or grey, not 'blue'"));
    CHECK("style error: a bad font",
          style_fails("[scene]\n\nfont = comic\n", 3, "[scene] font: expected sans or serif"));
    CHECK("style error: a font size out of range",
          style_fails("[scene]\nfont_size = 300\n", 2, "font size 300 px is out of range"));
    CHECK("style error: a bad size",
          style_fails("[scene]\nsize = big\n", 2, "[scene] size: expected WIDTHxHEIGHT"));
    CHECK("style error: a bad palette colour",
          style_fails("[scene]\npalette = blue, bleu\n", 2, "unknown colour 'bleu'"));
    CHECK("style error: a family width out of range",
          style_fails("[family]\nwidth = 0\n", 2, "[family] width: width must be in (0, 50]"));
    CHECK("style error: the INI layer's message names the style file",
          style_fails("[scene]\ntheme dark\n", 2, "expected 'key = value'"));

    char err[600] = "", path[700];
    Scene *s =
        load("g.scene", "[scene]\nstyle = none.style\n" PEND, NULL, NULL, 0, err, sizeof err);
    snprintf(path, sizeof path,
             "%s/g.scene:2: [scene] style: cannot read style file '%s/none.style'", tmpdir, tmpdir);
    CHECK("error: a missing style file names the scene's line and the path tried",
          !s && has(err, path) && has(err, "No such file"));
    s = load("m.scene", "[scene]\nstyle = /dev/zero\n" PEND, NULL, NULL, 0, err, sizeof err);
    CHECK("error: a style file that is a device, not read (it would never end)",
          !s && has(err, "m.scene:2: [scene] style: cannot read style file '/dev/zero': not a "
                         "regular file"));
    s = load("h.scene", PEND, "/nonexistent/x.style", NULL, 0, err, sizeof err);
    CHECK("error: a missing --style file", !s && has(err, "--style /nonexistent/x.style: No such"));
    s = load("i.scene", "[scene]\ntheme = night\n" PEND, NULL, NULL, 0, err, sizeof err);
    CHECK("error: a scene's unknown theme names its line",
          !s && has(err, "i.scene:2: [scene] theme: expected light, dark or grey, not 'night'"));
    s = load("j.scene",
             "[scene]\npalette = 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17\n" PEND,
             NULL, NULL, 0, err, sizeof err);
    CHECK("error: a palette of more than 16 colours", !s && has(err, "more than 16 colours"));
}

/* [scene] palette in the scene itself: families without a colour and `color = cycle` runs
 * take it in turn, families with a colour keep theirs. */
static void test_palette(void)
{
    char err[600] = "";
    Scene *s = load("k.scene",
                    "[scene]\npalette = vermillion, #123456\n" PEND
                    "[family.a]\ntheta = 1\n[family.b]\ntheta = 2\n[family.c]\ntheta = 3\n"
                    "[family.d]\ntheta = 1, 2, 3\ncolor = cycle\n[family.e]\ntheta = 1\n"
                    "color = blue\n",
                    NULL, NULL, 0, err, sizeof err);
    Color hex = {0x12 / 255.0f, 0x34 / 255.0f, 0x56 / 255.0f, 1};
    CHECK("palette: families without a colour take it in turn, round again",
          s && same_color(s->members[0].color, named("vermillion")) &&
              same_color(s->members[1].color, hex) &&
              same_color(s->members[2].color, named("vermillion")));
    CHECK("palette: color = cycle takes it by run",
          s && same_color(s->members[3].color, hex) &&
              same_color(s->members[4].color, named("vermillion")));
    CHECK("palette: a family's own colour stays",
          s && same_color(s->members[6].color, named("blue")));
    scene_free(&s);
    s = load("l.scene", "[scene]\npalette = orange\n" PEND, NULL, NULL, 0, err, sizeof err);
    CHECK("palette: the single run of a scene without families takes its first colour",
          s && same_color(s->members[0].color, named("orange")));
    scene_free(&s);
}

int main(void)
{
    snprintf(tmpdir, sizeof tmpdir, "/tmp/mechanim_test_style_XXXXXX");
    if (!mkdtemp(tmpdir)) {
        CHECK("mkdtemp", 0);
        return check_exit();
    }
    test_theme_records();
    test_grey_looks();
    test_style_file();
    test_style_errors();
    test_palette();
    for (int i = n_written - 1; i >= 0; i--)
        remove(written[i]);
    char dir[320];
    snprintf(dir, sizeof dir, "%s/styles", tmpdir);
    rmdir(dir);
    rmdir(tmpdir);
    return check_exit();
}
