/* test_scene.c - the scene front end: the INI reader (src/scene/ini.c), lazily evaluated named
 * values (scope.c), the value forms (values.c), and scene_load / scene_format (scene.c) on the
 * shipped scenes, with --set overrides and on broken scene texts written to a temp directory. */
#include "check.h"
#include "scene/ini.h"
#include "scene/scene.h"
#include "scene/scope.h"
#include "scene/values.h"
#include "sim/system.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#ifndef MECHANIM_ROOT
#define MECHANIM_ROOT "."
#endif

static const double pi = 3.14159265358979323846;

/* Does `msg` contain `want`? Prints both when not. */
static int has(const char *msg, const char *want)
{
    if (strstr(msg, want))
        return 1;
    printf("      message \"%s\" lacks \"%s\"\n", msg, want);
    return 0;
}

/* ---- ini ---------------------------------------------------------------------------------- */

/* The value of section.key in f, or "" when missing. */
static const char *ini_value(IniFile *f, const char *section, const char *key)
{
    IniEntry *e = inifile_find(f, inifile_find_section(f, section), key);
    return e ? e->value : "";
}

static int ini_line(IniFile *f, const char *section, const char *key)
{
    IniEntry *e = inifile_find(f, inifile_find_section(f, section), key);
    return e ? e->line : -1;
}

static void test_ini(void)
{
    IniFile f;
    char err[256] = "";
    const char *text = "# a comment\n"
                       "; another\n"
                       "[a]\n"
                       "list = one,\n"
                       "   two,\n"
                       "\tthree\n"
                       "joined = x + \\\n"
                       "y = z\n"
                       "colour = #0072B2   # the blue\n"
                       "hash = #abc#def\n"
                       "end = 5 #\n"
                       "tight = a#b # c\n"
                       "[b.c]\n"
                       "  indented = 1\n"
                       "empty =\n";
    int rc = inifile_parse(text, "mem.ini", &f, err, sizeof err);
    CHECK("ini: parses", rc == 0);
    if (rc != 0) {
        printf("      %s\n", err);
        return;
    }
    CHECK("ini: two sections, named", f.n_sections == 2 && !strcmp(f.sections[0].name, "a") &&
                                          !strcmp(f.sections[1].name, "b.c"));
    CHECK("ini: section line numbers", f.sections[0].line == 3 && f.sections[1].line == 13);
    CHECK("ini: continuation by indentation (spaces and tab)",
          has(ini_value(&f, "a", "list"), "one, two, three") &&
              !strcmp(ini_value(&f, "a", "list"), "one, two, three"));
    CHECK("ini: continuation by trailing backslash takes the next line whole",
          !strcmp(ini_value(&f, "a", "joined"), "x + y = z"));
    CHECK("ini: a continued key keeps its first line number", ini_line(&f, "a", "joined") == 7);
    CHECK("ini: '#0072B2' is a colour, ' # the blue' a comment",
          !strcmp(ini_value(&f, "a", "colour"), "#0072B2"));
    CHECK("ini: '#' inside a word is kept", !strcmp(ini_value(&f, "a", "hash"), "#abc#def"));
    CHECK("ini: a lone '#' at the end is a comment", !strcmp(ini_value(&f, "a", "end"), "5"));
    CHECK("ini: 'a#b # c' keeps a#b", !strcmp(ini_value(&f, "a", "tight"), "a#b"));
    CHECK("ini: an indented first key of a section is a key",
          !strcmp(ini_value(&f, "b.c", "indented"), "1") && ini_line(&f, "b.c", "indented") == 14);
    CHECK("ini: an empty value",
          inifile_find(&f, 1, "empty") && !strcmp(ini_value(&f, "b.c", "empty"), ""));
    CHECK("ini: entry count (comments are no entries)", f.n_entries == 8);
    CHECK("ini: entries start unused", f.entries[0].used == 0);
    CHECK("ini: find misses unknown keys and sections",
          inifile_find(&f, 0, "nope") == NULL && inifile_find_section(&f, "zz") == -1);

    /* inifile_set: replace (line 0) and add */
    CHECK("inifile_set: replace", inifile_set(&f, "a", "end", "6") == 0 &&
                                      !strcmp(ini_value(&f, "a", "end"), "6") &&
                                      ini_line(&f, "a", "end") == 0);
    CHECK("inifile_set: new section and key", inifile_set(&f, "new", "k", "v w") == 0 &&
                                                  !strcmp(ini_value(&f, "new", "k"), "v w") &&
                                                  f.n_sections == 3 && f.sections[2].line == 0);
    inifile_free(&f);
    CHECK("inifile_free: zeroes", f.n_entries == 0 && f.entries == NULL && f.path == NULL);

    /* CRLF line endings */
    rc = inifile_parse("[s]\r\nk = v\r\nm = a \\\r\n  b\r\nn = 1\r\n", "crlf.ini", &f, err,
                       sizeof err);
    CHECK("ini: CRLF parses", rc == 0);
    CHECK("ini: CRLF values carry no '\\r'", rc == 0 && !strcmp(ini_value(&f, "s", "k"), "v") &&
                                                 !strcmp(ini_value(&f, "s", "m"), "a b") &&
                                                 !strcmp(ini_value(&f, "s", "n"), "1") &&
                                                 ini_line(&f, "s", "n") == 5);
    if (rc == 0)
        inifile_free(&f);

    /* a 5000-character line (libinih would cut it at 200) */
    size_t n = 5000;
    char *big = malloc(n + 32);
    strcpy(big, "[s]\nlong = ");
    size_t off = strlen(big);
    for (size_t i = 0; i < n; i++)
        big[off + i] = (char)('a' + i % 26);
    strcpy(big + off + n, "\nafter = 1\n");
    rc = inifile_parse(big, "big.ini", &f, err, sizeof err);
    CHECK("ini: a 5000-character value is kept whole",
          rc == 0 && strlen(ini_value(&f, "s", "long")) == n &&
              ini_value(&f, "s", "long")[n - 1] == (char)('a' + (n - 1) % 26) &&
              !strcmp(ini_value(&f, "s", "after"), "1"));
    if (rc == 0)
        inifile_free(&f);
    free(big);

    /* errors with file:line */
    rc = inifile_parse("[s]\nk = 1\n\nk = 2\n", "dup.ini", &f, err, sizeof err);
    CHECK("ini: duplicate key rejected with file:line",
          rc < 0 && has(err, "dup.ini:4:") && has(err, "'k' appears twice in [s]"));
    rc = inifile_parse("[s]\n[t]\nk = 1\n[s]\n", "dups.ini", &f, err, sizeof err);
    CHECK("ini: duplicate section rejected with file:line",
          rc < 0 && has(err, "dups.ini:4:") && has(err, "[s] appears twice"));
    rc = inifile_parse("k = 1\n", "nosec.ini", &f, err, sizeof err);
    CHECK("ini: a key outside any section", rc < 0 && has(err, "nosec.ini:1:"));
    rc = inifile_parse("[s]\nk = 1\njunk\n", "junk.ini", &f, err, sizeof err);
    CHECK("ini: a line without '='", rc < 0 && has(err, "junk.ini:3: expected 'key = value'"));
    rc = inifile_parse("[s\n", "hdr.ini", &f, err, sizeof err);
    CHECK("ini: an unclosed header", rc < 0 && has(err, "hdr.ini:1: expected '[section]'"));
    rc = inifile_parse("[s]\n = 3\n", "nokey.ini", &f, err, sizeof err);
    CHECK("ini: '=' without a key", rc < 0 && has(err, "nokey.ini:2: missing key"));
    rc = inifile_parse("[s]\na = 1 \\\n\\\n\nb = 2\n", "bs.ini", &f, err, sizeof err);
    CHECK("ini: line numbers count continued lines", rc == 0 && ini_line(&f, "s", "b") == 5);
    if (rc == 0)
        inifile_free(&f);
    rc = inifile_load("/nonexistent/x.scene", &f, err, sizeof err);
    CHECK("inifile_load: a missing file names the path",
          rc < 0 && has(err, "/nonexistent/x.scene"));
}

/* ---- scope -------------------------------------------------------------------------------- */

static double get(Scope *s, const char *name, char *err, size_t errsz)
{
    double v = NAN;
    if (scope_get(s, name, &v, err, errsz) < 0)
        return NAN;
    return v;
}

static void test_scope(void)
{
    char err[256] = "";
    Scope *s = scope_new();
    CHECK("scope: new", s != NULL);
    if (!s)
        return;
    /* defined before what they depend on: evaluated lazily in dependency order */
    int rc = scope_define(s, "a", "2*b + c", "f:1: a", err, sizeof err);
    rc |= scope_define(s, "b", "sqrt(c)", "f:2: b", err, sizeof err);
    rc |= scope_define(s, "c", "16", "f:3: c", err, sizeof err);
    CHECK("scope: define",
          rc == 0 && scope_count(s) == 3 && scope_has(s, "b") && !scope_has(s, "d"));
    CHECK_NEAR("scope: a = 2 sqrt(c) + c = 24", get(s, "a", err, sizeof err), 24, 0);
    CHECK_NEAR("scope: b = 4", get(s, "b", err, sizeof err), 4, 0);
    CHECK("scope: names and where", !strcmp(scope_name(s, 1), "b") &&
                                        !strcmp(scope_where(s, "c"), "f:3: c") &&
                                        scope_where(s, "zz") == NULL);

    /* redefinition invalidates cached dependants */
    scope_define(s, "c", "64", "f:4: c", err, sizeof err);
    CHECK_NEAR("scope: redefining c re-evaluates a (2*8 + 64)", get(s, "a", err, sizeof err), 80,
               0);
    CHECK("scope: redefinition keeps the count", scope_count(s) == 3);
    scope_define_value(s, "c", 9, "fixed c");
    CHECK_NEAR("scope: a fixed value invalidates too (2*3 + 9)", get(s, "a", err, sizeof err), 15,
               0);

    /* scope_eval: a temporary that leaves no trace */
    double v = 0;
    rc = scope_eval(s, "a + b", "here", &v, err, sizeof err);
    CHECK("scope_eval: a + b = 18", rc == 0 && v == 18);
    CHECK("scope_eval: leaves no definition behind", scope_count(s) == 3);
    rc = scope_eval(s, "a +", "label x", &v, err, sizeof err);
    CHECK("scope_eval: parse errors name where and the text",
          rc < 0 && has(err, "label x: bad expression 'a +'") && has(err, "column"));
    CHECK("scope_eval: leaves no definition after an error either", scope_count(s) == 3);

    /* unknown names */
    scope_define(s, "d", "a + q", "f:9: [params] d", err, sizeof err);
    rc = scope_get(s, "d", &v, err, sizeof err);
    CHECK("scope: unknown name -ENOENT naming where and the name",
          rc == -ENOENT && has(err, "f:9: [params] d: unknown name 'q'"));
    rc = scope_get(s, "nothing", &v, err, sizeof err);
    CHECK("scope_get: an undefined name", rc == -ENOENT && has(err, "unknown name 'nothing'"));

    /* cycles, and recovery once fixed */
    scope_define(s, "x", "y + 1", "f:10: x", err, sizeof err);
    scope_define(s, "y", "2*z", "f:11: y", err, sizeof err);
    scope_define(s, "z", "x - 1", "f:12: z", err, sizeof err);
    rc = scope_get(s, "x", &v, err, sizeof err);
    CHECK("scope: circular definition is -ELOOP", rc == -ELOOP);
    CHECK("scope: the message shows the cycle",
          has(err, "circular definition x -> y -> z -> x") && has(err, "f:10: x"));
    rc = scope_get(s, "y", &v, err, sizeof err);
    CHECK("scope: the cycle from another entry point",
          rc == -ELOOP && has(err, "y -> z -> x -> y"));
    scope_define(s, "z", "5", "f:13: z", err, sizeof err);
    CHECK_NEAR("scope: fixing the cycle recovers (x = 2*5 + 1)", get(s, "x", err, sizeof err), 11,
               0);
    scope_define(s, "self", "self + 1", "f:14: self", err, sizeof err);
    CHECK("scope: self reference",
          scope_get(s, "self", &v, err, sizeof err) == -ELOOP && has(err, "self -> self"));

    /* non-finite values */
    scope_define(s, "bad", "sqrt(-1)", "f:15: bad", err, sizeof err);
    CHECK("scope: NaN is refused", scope_get(s, "bad", &v, err, sizeof err) == -EDOM &&
                                       has(err, "f:15: bad: 'sqrt(-1)' is not a finite number"));
    scope_define(s, "inf", "1/0", "f:16: inf", err, sizeof err);
    CHECK("scope: infinity is refused", scope_get(s, "inf", &v, err, sizeof err) == -EDOM);
    rc = scope_define(s, "p", "2*(", "f:17: p", err, sizeof err);
    CHECK("scope: a parse error at define time", rc < 0 && has(err, "f:17: p: bad expression"));

    /* clones are independent */
    Scope *c = scope_clone(s);
    CHECK("scope_clone: same definitions", c && scope_count(c) == scope_count(s));
    if (c) {
        scope_define(c, "z", "100", "clone", err, sizeof err);
        CHECK_NEAR("scope_clone: a change in the clone", get(c, "x", err, sizeof err), 201, 0);
        CHECK_NEAR("scope_clone: ... leaves the original alone", get(s, "x", err, sizeof err), 11,
                   0);
        CHECK_NEAR("scope_clone: fixed values are copied", get(c, "c", err, sizeof err), 9, 0);
    }
    scope_free(&c);
    scope_free(&s);
    CHECK("scope_free: NULLs the pointer", s == NULL);
    scope_free(&s);
}

/* ---- values ------------------------------------------------------------------------------- */

static int color_is(Color c, unsigned rgb, float a)
{
    const float k = 1.0f / 255;
    return fabsf(c.r - ((rgb >> 16) & 255) * k) < 1e-6f &&
           fabsf(c.g - ((rgb >> 8) & 255) * k) < 1e-6f && fabsf(c.b - (rgb & 255) * k) < 1e-6f &&
           fabsf(c.a - a) < 1e-6f;
}

static void test_values(void)
{
    char items[8][VALUES_ITEM_MAX];
    int n = values_split(" 1, atan2(1, 2) ,max(min(1,2), 3), x ", items, 8);
    CHECK("split: commas inside parentheses do not split", n == 4);
    CHECK("split: items trimmed",
          n == 4 && !strcmp(items[0], "1") && !strcmp(items[1], "atan2(1, 2)") &&
              !strcmp(items[2], "max(min(1,2), 3)") && !strcmp(items[3], "x"));
    n = values_split("a,,b", items, 8);
    CHECK("split: an empty item in the middle",
          n == 3 && items[1][0] == 0 && !strcmp(items[2], "b"));
    CHECK("split: one item", values_split("30*deg", items, 8) == 1 && !strcmp(items[0], "30*deg"));
    CHECK("split: more than max is -1", values_split("1,2,3", items, 2) == -1);
    char longv[VALUES_ITEM_MAX + 10];
    memset(longv, 'x', sizeof longv - 1);
    longv[sizeof longv - 1] = 0;
    CHECK("split: an over-long item is -1", values_split(longv, items, 8) == -1);

    int w = 0, h = 0;
    CHECK("size: 640x360", values_size("640x360", &w, &h) == 0 && w == 640 && h == 360);
    CHECK("size: junk, zero, huge, trailing text refused",
          values_size("640x", &w, &h) < 0 && values_size("0x10", &w, &h) < 0 &&
              values_size("20000x10", &w, &h) < 0 && values_size("640x360p", &w, &h) < 0 &&
              values_size("-5x5", &w, &h) < 0);

    Color c;
    CHECK("colour: blue is Okabe-Ito #0072B2",
          values_color("blue", &c) == 0 && color_is(c, 0x0072B2, 1));
    CHECK("colour: names are case-blind",
          values_color("Vermillion", &c) == 0 && color_is(c, 0xD55E00, 1));
    CHECK("colour: #rrggbb", values_color("#0072B2", &c) == 0 && color_is(c, 0x0072B2, 1));
    CHECK("colour: #rrggbbaa",
          values_color("#ff000080", &c) == 0 && color_is(c, 0xFF0000, 128.0f / 255));
    CHECK("colour: C1 is palette orange", values_color("C1", &c) == 0 && color_is(c, 0xE69F00, 1));
    CHECK("colour: C7 is palette black", values_color("C7", &c) == 0 && color_is(c, 0, 1));
    CHECK("colour: bad forms refused",
          values_color("#12345", &c) < 0 && values_color("#gg0000", &c) < 0 &&
              values_color("nope", &c) < 0 && values_color("", &c) < 0 &&
              values_color("C10", &c) < 0 && values_color("0072B2", &c) < 0);
    CHECK("palette: wraps modulo 8 both ways",
          color_is(values_palette(8), 0x0072B2, 1) && color_is(values_palette(-1), 0, 1));

    CHECK("bool: yes on true 1", values_bool("yes") == 1 && values_bool("ON") == 1 &&
                                     values_bool("True") == 1 && values_bool("1") == 1);
    CHECK("bool: no off false 0", values_bool("no") == 0 && values_bool("Off") == 0 &&
                                      values_bool("FALSE") == 0 && values_bool("0") == 0);
    CHECK("bool: others -1",
          values_bool("maybe") == -1 && values_bool("") == -1 && values_bool("2") == -1);

    int a = -1;
    CHECK("anchor: left top",
          values_anchor("left top", &a) == 0 && a == (ANCHOR_LEFT | ANCHOR_TOP));
    CHECK("anchor: center alone centres both ways",
          values_anchor("center", &a) == 0 && a == (ANCHOR_HCENTER | ANCHOR_VCENTER));
    CHECK("anchor: right bottom",
          values_anchor("right bottom", &a) == 0 && a == (ANCHOR_RIGHT | ANCHOR_BOTTOM));
    CHECK("anchor: center bottom",
          values_anchor("center bottom", &a) == 0 && a == (ANCHOR_HCENTER | ANCHOR_BOTTOM));
    CHECK("anchor: left center",
          values_anchor("left center", &a) == 0 && a == (ANCHOR_LEFT | ANCHOR_VCENTER));
    CHECK("anchor: either order (top right)",
          values_anchor("top right", &a) == 0 && a == (ANCHOR_RIGHT | ANCHOR_TOP));
    /* a vertical word first, then center: the centre is horizontal */
    CHECK("anchor: top center (vertical word first)",
          values_anchor("top center", &a) == 0 && a == (ANCHOR_HCENTER | ANCHOR_TOP));
    CHECK("anchor: bottom center (vertical word first)",
          values_anchor("bottom center", &a) == 0 && a == (ANCHOR_HCENTER | ANCHOR_BOTTOM));
    CHECK("anchor: center left (horizontal word second)",
          values_anchor("center left", &a) == 0 && a == (ANCHOR_LEFT | ANCHOR_VCENTER));
    CHECK("anchor: right baseline",
          values_anchor("right baseline", &a) == 0 && a == (ANCHOR_RIGHT | ANCHOR_BASELINE));
    a = 77;
    CHECK("anchor: bad words refused, anchor untouched",
          values_anchor("middle", &a) < 0 && values_anchor("", &a) < 0 &&
              values_anchor("left sideways", &a) < 0 && a == 77);
}

/* ---- scene_load on the shipped scenes ------------------------------------------------------ */

static Scene *load_shipped(const char *name, const char *const *ov, int n_ov, char *err,
                           size_t errsz)
{
    char path[512];
    snprintf(path, sizeof path, "%s/scenes/%s.scene", MECHANIM_ROOT, name);
    Scene *s = NULL;
    if (scene_load(&s, path, ov, n_ov, err, errsz) < 0)
        return NULL;
    return s;
}

static int param_of(const Scene *s, int m, const char *name, double *v)
{
    int i = system_param_index(s->sys, name);
    if (i < 0)
        return -1;
    *v = s->members[m].params[i];
    return 0;
}

static int find_panel(const Scene *s, const char *name)
{
    for (int i = 0; i < s->n_panels; i++)
        if (!strcmp(s->panels[i].name, name))
            return i;
    return -1;
}

static void test_shipped(void)
{
    char err[512] = "";
    static const char *names[] = {"kepler_orbit", "incline_projectile", "pendulum_phase",
                                  "foucault_pendulum"};
    for (int i = 0; i < 4; i++) {
        Scene *s = load_shipped(names[i], NULL, 0, err, sizeof err);
        char what[96];
        snprintf(what, sizeof what, "shipped: %s loads", names[i]);
        if (!CHECK(what, s != NULL))
            printf("      %s\n", err);
        if (!s)
            continue;
        int ok = s->n_members >= 1 && s->n_panels >= 1 && s->t1 > s->t0 && s->fps > 0 &&
                 s->speed > 0 && s->duration > 0 && !strcmp(s->name, names[i]);
        for (int m = 0; m < s->n_members; m++)
            ok &= s->members[m].params != NULL && s->members[m].y0 != NULL;
        /* titles are formatted at load time: no field braces left outside markup */
        for (const char *p = s->title; *p; p++)
            ok &= !(*p == '{' && (p == s->title || (p[-1] != '_' && p[-1] != '^')));
        snprintf(what, sizeof what, "shipped: %s is complete", names[i]);
        CHECK(what, ok);
        scene_free(&s);
        CHECK("scene_free: NULLs the pointer", s == NULL);
    }

    Scene *s = load_shipped("incline_projectile", NULL, 0, err, sizeof err);
    if (s) {
        CHECK("incline: 5 members in 2 families", s->n_members == 5 && s->n_families == 2 &&
                                                      s->families[0].n_members == 4 &&
                                                      s->families[1].n_members == 1);
        double a0 = 0, a3 = 0, a4 = 0, beta = 0;
        param_of(s, 0, "alpha", &a0), param_of(s, 3, "alpha", &a3);
        param_of(s, 4, "alpha", &a4), param_of(s, 4, "beta", &beta);
        CHECK_NEAR("incline: fan member 0 alpha = 30 deg", a0, 30 * pi / 180, 1e-15);
        CHECK_NEAR("incline: fan member 3 alpha = 80 deg", a3, 80 * pi / 180, 1e-15);
        CHECK_NEAR("incline: optimum alpha = 45 deg + beta/2", a4, pi / 4 + beta / 2, 1e-15);
        CHECK("incline: member labels formatted per member",
              !strcmp(s->members[0].label, "α = 30°") && !strcmp(s->members[2].label, "α = 70°"));
        CHECK("incline: r_{max} left as markup, {r_max:.1f} formatted",
              has(s->members[4].label, "α* = 55°, range r_{max} = 30.4 m"));
        CHECK("incline: colours listed per member",
              color_is(s->members[0].color, 0x0072B2, 1) &&
                  color_is(s->members[1].color, 0xE69F00, 1) &&
                  color_is(s->members[4].color, 0x000000, 1));
        CHECK("incline: overlay and style", s->n_overlays == 1 &&
                                                s->families[1].style.width == 3.5f &&
                                                s->families[0].style.mark_events == 1);
        scene_free(&s);
    }

    s = load_shipped("pendulum_phase", NULL, 0, err, sizeof err);
    if (s) {
        CHECK("pendulum: 12 members, 6 + 6", s->n_members == 12 && s->n_families == 2 &&
                                                 s->families[0].n_members == 6 &&
                                                 s->families[1].n_members == 6);
        CHECK("pendulum: legend once", s->families[0].legend_once && s->families[1].legend_once);
        CHECK_NEAR("pendulum: libration 5 starts at 145 deg", s->members[5].y0[0], 145 * pi / 180,
                   1e-15);
        CHECK_NEAR("pendulum: rotation 3 starts at -2.25 w0", s->members[9].y0[1],
                   -2.25 * sqrt(9.8), 1e-14);
        const ScenePanel *p = &s->panels[0];
        CHECK("pendulum: phase panel wraps x into [-pi, pi)", p->has_xwrap && p->xwrap[0] == -pi &&
                                                                  p->xwrap[1] == pi &&
                                                                  p->xticks == SCENE_TICKS_PI);
        CHECK("pendulum: ylim -13, 13", p->has_ylim && p->ylim[0] == -13 && p->ylim[1] == 13);
        scene_free(&s);
    }

    s = load_shipped("kepler_orbit", NULL, 0, err, sizeof err);
    if (s) {
        double GM = 0, y0[4] = {0};
        param_of(s, 0, "GM", &GM);
        CHECK_NEAR("kepler: GM = 4 pi^2", GM, 4 * pi * pi, 1e-13);
        int rc = sys_kepler_periapsis_state(GM, 1.0, 0.6, y0);
        int ok = rc == 0 && s->n_members == 1;
        for (int i = 0; ok && i < 4; i++)
            ok = fabs(s->members[0].y0[i] - y0[i]) <= 1e-13 * (1 + fabs(y0[i]));
        CHECK("kepler: y0 is the periapsis state of a = 1, e = 0.6", ok);
        if (!ok)
            printf("      y0 = %g %g %g %g, want %g %g %g %g\n", s->members[0].y0[0],
                   s->members[0].y0[1], s->members[0].y0[2], s->members[0].y0[3], y0[0], y0[1],
                   y0[2], y0[3]);
        CHECK_NEAR("kepler: t1 = 3 T = 3 yr", s->t1, 3, 1e-12);
        CHECK_NEAR("kepler: speed T/4 -> 12 s of video", s->duration, 12, 1e-12);
        scene_free(&s);
    }
}

static void test_overrides(void)
{
    char err[512] = "";
    const char *gm[] = {"system.GM=2"};
    Scene *s = load_shipped("kepler_orbit", gm, 1, err, sizeof err);
    double GM = 0;
    if (s)
        param_of(s, 0, "GM", &GM);
    CHECK("--set system.GM=2 changes the parameter", s && GM == 2);
    CHECK_NEAR("--set system.GM=2 flows into vy0 = sqrt(GM (1+e)/(1-e))",
               s ? s->members[0].y0[3] : 0, sqrt(8.0), 1e-13);
    CHECK_NEAR("--set system.GM=2 flows into t1 = 3 T", s ? s->t1 : 0, 3 * 2 * pi * sqrt(0.5),
               1e-12);
    scene_free(&s);

    const char *dur[] = {"time.duration=4"};
    s = load_shipped("kepler_orbit", dur, 1, err, sizeof err);
    CHECK("--set time.duration=4 wins over the file's speed",
          s && s->duration == 4 && fabs(s->speed - s->t1 / 4) < 1e-12);
    if (!s)
        printf("      %s\n", err);
    scene_free(&s);

    /* a shape's label fills {fields} from the first run's values, as a title does */
    const char *mass[] = {"shape.particle.label=m = {m:.0f} kg, θ = {theta/deg:.0f}°"};
    s = load_shipped("wedge", mass, 1, err, sizeof err);
    int found = 0;
    for (int i = 0; s && i < s->n_shapes; i++)
        found |= !strcmp(s->shapes[i].name, "particle") && !strcmp(s->shapes[i].label, "m = 1 kg, θ = 35°");
    CHECK("a shape's label fills its {fields}", found);
    if (!found)
        printf("      %s\n", err);
    scene_free(&s);

    const char *grid[] = {"panel.energy.grid = no", "scene.font_size=20"};
    s = load_shipped("kepler_orbit", grid, 2, err, sizeof err);
    int pe = s ? find_panel(s, "energy") : -1;
    CHECK("--set on a dotted section (panel.energy.grid)",
          pe >= 0 && s->panels[pe].grid == 0 && s->font_size == 20);
    scene_free(&s);

    const char *fan[] = {"family.fan.alpha=40*deg, 50*deg", "family.fan.color=C0, C1"};
    s = load_shipped("incline_projectile", fan, 2, err, sizeof err);
    CHECK("--set a family list: 2 + 1 members",
          s && s->n_members == 3 && s->families[0].n_members == 2);
    if (!s)
        printf("      %s\n", err);
    scene_free(&s);

    const char *unk[] = {"system.foo=1"};
    int rc = scene_load(&s, MECHANIM_ROOT "/scenes/kepler_orbit.scene", unk, 1, err, sizeof err);
    CHECK("--set an unknown system key names --set",
          rc < 0 && s == NULL && has(err, "--set system.foo") && has(err, "no parameter 'foo'"));
    const char *unk2[] = {"scene.bogus=1"};
    rc = scene_load(&s, MECHANIM_ROOT "/scenes/kepler_orbit.scene", unk2, 1, err, sizeof err);
    CHECK("--set an unknown key elsewhere names --set",
          rc < 0 && has(err, "--set scene.bogus") && has(err, "unknown key"));
    const char *bad[] = {"nodot=1"};
    rc = scene_load(&s, MECHANIM_ROOT "/scenes/kepler_orbit.scene", bad, 1, err, sizeof err);
    CHECK("--set without SECTION.KEY", rc < 0 && has(err, "expected SECTION.KEY=VALUE"));
    const char *range[] = {"system.GM=1e40"};
    rc = scene_load(&s, MECHANIM_ROOT "/scenes/kepler_orbit.scene", range, 1, err, sizeof err);
    CHECK("--set out of range names --set",
          rc < 0 && has(err, "--set system.GM") && has(err, "out of range"));
}

/* ---- scene_load errors on texts written to a temp directory -------------------------------- */

static char tmpdir[256];
static int file_no;

/* Write `text` to a new file in tmpdir; its path goes to path. */
static int write_scene(const char *text, char *path, size_t n)
{
    snprintf(path, n, "%s/s%02d.scene", tmpdir, file_no++);
    FILE *fp = fopen(path, "w");
    if (!fp)
        return -1;
    fputs(text, fp);
    fclose(fp);
    return 0;
}

/* Load `text`; 1 when it fails with a message holding "<path>:<line>:" (line > 0) or "<path>"
 * (line 0) and `want`. */
static int load_fails(const char *text, int line, const char *want)
{
    char path[400], err[600] = "", where[420];
    if (write_scene(text, path, sizeof path) < 0)
        return 0;
    Scene *s = NULL;
    int rc = scene_load(&s, path, NULL, 0, err, sizeof err);
    if (rc == 0) {
        printf("      %s loaded, expected an error\n", path);
        scene_free(&s);
        return 0;
    }
    if (line > 0)
        snprintf(where, sizeof where, "%s:%d: ", path, line);
    else
        snprintf(where, sizeof where, "%s", path);
    return s == NULL && has(err, where) && has(err, want);
}

static Scene *load_ok(const char *text, char *err, size_t errsz)
{
    char path[400];
    Scene *s = NULL;
    if (write_scene(text, path, sizeof path) < 0 || scene_load(&s, path, NULL, 0, err, errsz) < 0) {
        printf("      %s\n", err);
        return NULL;
    }
    return s;
}

#define PEND_HEAD "[system]\nname = pendulum\ng = 9.8\nl = 1\n" /* lines 1-4 */

static void test_errors(void)
{
    char err[600];
    Scene *s = load_ok(PEND_HEAD "[time]\nt1 = 1\n[panel.p]\nkind = plot\n", err, sizeof err);
    CHECK("minimal scene loads with defaults",
          s && s->n_members == 1 && s->n_families == 1 && s->width == 1280 && s->height == 720 &&
              s->fps == 30 && s->duration == 10 && !strcmp(s->panels[0].x, "theta") &&
              !strcmp(s->panels[0].y, "omega"));
    scene_free(&s);

    CHECK("error: unknown key, with file:line and section",
          load_fails(PEND_HEAD "[time]\nt1 = 1\n[panel.p]\nkind = plot\ncolour = blue\n", 9,
                     "[panel.p] colour: unknown key"));
    CHECK("error: unknown section with file:line",
          load_fails(PEND_HEAD "[time]\nt1 = 1\n[panel.p]\nkind = plot\n[bogus]\nx = 1\n", 9,
                     "unknown section [bogus]"));
    CHECK("error: unknown system key",
          load_fails(PEND_HEAD "mass = 2\n[time]\nt1 = 1\n[panel.p]\nkind = plot\n", 5,
                     "system 'pendulum' has no parameter 'mass'"));
    CHECK("error: out-of-range parameter names file:line",
          load_fails("[system]\nname = pendulum\ng = 9.8\nl = -1\n[time]\nt1 = 1\n"
                     "[panel.p]\nkind = plot\n",
                     4, "[system] l: l = -1 is out of range"));
    CHECK("error: out-of-range angle shown in degrees",
          load_fails("[system]\nname = incline_projectile\nbeta = 100*deg\n[time]\nt1 = 1\n"
                     "[panel.v]\nkind = world\n",
                     3, "beta = 100 deg is out of range"));
    CHECK("error: family lists of different lengths",
          load_fails(PEND_HEAD "[time]\nt1 = 1\n[panel.p]\nkind = plot\n"
                               "[family.f]\ntheta = 1, 2, 3\nomega = 1, 2\n",
                     11, "2 values, but another key of this family has 3"));
    CHECK("error: a family varying an unknown name",
          load_fails(PEND_HEAD "[time]\nt1 = 1\n[panel.p]\nkind = plot\n"
                               "[family.f]\nzeta = 1, 2\n",
                     10, "unknown name 'zeta'"));
    CHECK("error: colours for the wrong number of runs",
          load_fails(PEND_HEAD "[time]\nt1 = 1\n[panel.p]\nkind = plot\n"
                               "[family.f]\ntheta = 1, 2, 3\ncolor = blue, orange\n",
                     11, "2 colours for 3 runs"));
    CHECK("error: speed and duration both in the file",
          load_fails(PEND_HEAD
                     "[time]\nt1 = 1\nspeed = 0.5\nduration = 3\n[panel.p]\nkind = plot\n",
                     8, "give either speed or duration, not both"));
    CHECK("error: missing t1", load_fails(PEND_HEAD "[time]\nspeed = 1\n[panel.p]\nkind = plot\n",
                                          0, "[time] needs 't1'"));
    CHECK("error: t1 before t0",
          load_fails(PEND_HEAD "[time]\nt0 = 2\nt1 = 1\n[panel.p]\nkind = plot\n", 7,
                     "must be after t0"));
    CHECK("error: a panel without kind",
          load_fails(PEND_HEAD "[time]\nt1 = 1\n[panel.p]\ntitle = hello\n", 7,
                     "[panel.p] needs 'kind = world' or 'kind = plot'"));
    CHECK("error: a scene without panels",
          load_fails(PEND_HEAD "[time]\nt1 = 1\n", 0, "at least one [panel.NAME]"));
    CHECK("error: a [params] expression with an unknown name",
          load_fails(PEND_HEAD "[params]\nw = sqrt(g/q)\n[time]\nt1 = w\n[panel.p]\nkind = plot\n",
                     6, "[params] w: unknown name 'q'"));
    CHECK("error: circular [params]",
          load_fails(PEND_HEAD "[params]\na = b\nb = a\n[time]\nt1 = a\n[panel.p]\nkind = plot\n",
                     0, "circular definition"));
    CHECK("error: an axis expression with an unknown name",
          load_fails(PEND_HEAD "[time]\nt1 = 1\n[panel.p]\nkind = plot\ny = omegaa\n", 9,
                     "unknown name 'omegaa'"));
    CHECK("error: a bad colour",
          load_fails(PEND_HEAD "[time]\nt1 = 1\n[panel.p]\nkind = plot\n[family.f]\ncolor = bleu\n",
                     10, "unknown colour 'bleu'"));
    CHECK("error: a [params] name that shadows a parameter",
          load_fails(PEND_HEAD "[params]\ng = 3\n[time]\nt1 = 1\n[panel.p]\nkind = plot\n", 6,
                     "'g' is a system parameter"));
    CHECK("error: unknown system",
          load_fails("[system]\nname = warp\n[time]\nt1 = 1\n[panel.p]\nkind = plot\n", 2,
                     "unknown system 'warp'"));
    CHECK("error: a syntax error from the INI layer",
          load_fails(PEND_HEAD "[time]\nt1 = 1\n[panel.p]\nkind plot\n", 8,
                     "expected 'key = value'"));
}

/* ---- scene_format -------------------------------------------------------------------------- */

/* [panel] xticks/yticks (auto | decimal | pi | deg, auto detecting axes in degrees) and
 * xunwrap/yunwrap (a period, an expression). */
static void test_angle_keys(void)
{
    char err[600];
    Scene *s = load_ok(PEND_HEAD "[time]\nt1 = 1\n"
                                 "[panel.a]\nkind = plot\nx = t\ny = theta/deg\nylabel = θ (°)\n"
                                 "yunwrap = 360\nxunwrap = 2*pi\n"
                                 "[panel.b]\nkind = plot\nx = theta\ny = -2*(theta - 1)/ deg\n"
                                 "xticks = pi\nyticks = decimal\nylabel = θ (°)\n"
                                 "[panel.c]\nkind = plot\nx = theta/deg\nxlabel = θ\n"
                                 "y = theta - 1/deg\nylabel = θ (\\deg)\n"
                                 "[panel.d]\nkind = plot\nx = t\nxticks = deg\ny = omega\n"
                                 "yticks = auto\n",
                       err, sizeof err);
    if (!CHECK("angle keys: the scene loads", s && s->n_panels == 4)) {
        scene_free(&s);
        return;
    }
    const ScenePanel *p = s->panels;
    CHECK("angle keys: theta/deg with a ° label gets degree ticks by default",
          p[0].yticks == SCENE_TICKS_DEG && p[0].xticks == SCENE_TICKS_DECIMAL);
    CHECK("angle keys: yunwrap = 360, xunwrap = 2*pi",
          p[0].yunwrap == 360 && p[0].xunwrap == 2 * pi);
    CHECK("angle keys: explicit pi and decimal win over the detection",
          p[1].xticks == SCENE_TICKS_PI && p[1].yticks == SCENE_TICKS_DECIMAL);
    CHECK("angle keys: no ° in the label, or a difference at the top level: decimal",
          p[2].xticks == SCENE_TICKS_DECIMAL && p[2].yticks == SCENE_TICKS_DECIMAL);
    CHECK("angle keys: xticks = deg; no unwrap by default",
          p[3].xticks == SCENE_TICKS_DEG && p[3].yticks == SCENE_TICKS_DECIMAL &&
              p[3].xunwrap == 0 && p[3].yunwrap == 0 && p[1].yunwrap == 0);
    scene_free(&s);
    s = load_ok(PEND_HEAD "[time]\nt1 = 1\n[panel.p]\nkind = plot\nx = t\n"
                          "y = -2*(theta - 1)/ deg\nylabel = angle (\\deg)\n",
                err, sizeof err);
    CHECK("angle keys: a product ending in / deg and a \\deg label: degrees",
          s && s->panels[0].yticks == SCENE_TICKS_DEG);
    scene_free(&s);

    CHECK("angle keys: a bad ticks value, with file:line",
          load_fails(PEND_HEAD "[time]\nt1 = 1\n[panel.p]\nkind = plot\nyticks = degrees\n", 9,
                     "[panel.p] yticks: expected auto, decimal, pi or deg, not 'degrees'"));
    CHECK("angle keys: a period that is not positive",
          load_fails(PEND_HEAD "[time]\nt1 = 1\n[panel.p]\nkind = plot\nyunwrap = -180\n", 9,
                     "[panel.p] yunwrap: the period must be positive, not -180"));
    CHECK("angle keys: a period with an unknown name",
          load_fails(PEND_HEAD "[time]\nt1 = 1\n[panel.p]\nkind = plot\nxunwrap = 2*pie\n", 9,
                     "unknown name 'pie'"));
    CHECK("angle keys: a wrap and an unwrap of one axis",
          load_fails(PEND_HEAD "[time]\nt1 = 1\n[panel.p]\nkind = plot\nywrap = -90, 90\n"
                               "yunwrap = 180\n",
                     10,
                     "[panel.p] yunwrap: ywrap folds the axis into a range and yunwrap "
                     "unfolds it: give one"));
}

static void test_format(void)
{
    char err[256] = "", out[128] = "";
    Scope *s = scope_new();
    scope_define(s, "a", "3.14159", "a", err, sizeof err);
    scope_define(s, "alpha", "30*deg", "alpha", err, sizeof err);
    scope_define(s, "E_0", "-0.5", "E_0", err, sizeof err);
    int rc = scene_format(s, "a = {a:.2f}", "w", out, sizeof out, err, sizeof err);
    CHECK("format: {a:.2f}", rc == 0 && !strcmp(out, "a = 3.14"));
    rc = scene_format(s, "α = {alpha/deg:.0f}°", "w", out, sizeof out, err, sizeof err);
    CHECK("format: {alpha/deg:.0f} is an expression", rc == 0 && !strcmp(out, "α = 30°"));
    rc = scene_format(s, "{a}", "w", out, sizeof out, err, sizeof err);
    CHECK("format: default .3g", rc == 0 && !strcmp(out, "3.14"));
    rc = scene_format(s, "x_{max} = {2*a:.3g}, v^{2}, E_{0} = {E_0:.1f}", "w", out, sizeof out, err,
                      sizeof err);
    CHECK("format: braces after _ or ^ are markup",
          rc == 0 && !strcmp(out, "x_{max} = 6.28, v^{2}, E_{0} = -0.5"));
    rc = scene_format(s, "{a:.3e} {a:g} {a:5.1f}", "w", out, sizeof out, err, sizeof err);
    /* an exponent is a power of ten in markup, as in label fields: never 3.142e+00 */
    CHECK("format: e, g and width forms",
          rc == 0 && !strcmp(out, "3.142\\times10^{0} 3.14159   3.1"));
    rc = scene_format(s, "plain text", "w", out, sizeof out, err, sizeof err);
    CHECK("format: text without fields is copied", rc == 0 && !strcmp(out, "plain text"));
    rc = scene_format(s, "{a:abc}", "where1", out, sizeof out, err, sizeof err);
    CHECK("format: bad format rejected", rc < 0 && has(err, "where1") && has(err, "bad format"));
    rc = scene_format(s, "{a:.2d}", "w", out, sizeof out, err, sizeof err);
    CHECK("format: integer conversion rejected", rc < 0 && has(err, "bad format"));
    rc = scene_format(s, "{a:}", "w", out, sizeof out, err, sizeof err);
    CHECK("format: empty format rejected", rc < 0 && has(err, "bad format"));
    rc = scene_format(s, "{a:%s}", "w", out, sizeof out, err, sizeof err);
    CHECK("format: %s is no format", rc < 0);
    rc = scene_format(s, "value {a", "w", out, sizeof out, err, sizeof err);
    CHECK("format: unclosed brace", rc < 0 && has(err, "unclosed '{'"));
    rc = scene_format(s, "{b + 1}", "label.x", out, sizeof out, err, sizeof err);
    CHECK("format: unknown name names where",
          rc < 0 && has(err, "label.x") && has(err, "unknown name 'b'"));
    char tiny[8];
    rc = scene_format(s, "abc {a:.6f}", "w", tiny, sizeof tiny, err, sizeof err);
    CHECK("format: output too long", rc < 0 && has(err, "too long"));
    CHECK("format: leaves no definitions behind", scope_count(s) == 3);
    scope_free(&s);
}

/* ---- limits and messages (issue 7) ------------------------------------------------------ */

static void test_limits(void)
{
    char err[600], path[400];
    char text[1200];
    snprintf(text, sizeof text,
             PEND_HEAD "[time]\nt1 = 1\nsamples = 100000\n[panel.p]\nkind = plot\n");
    Scene *s = load_ok(text, err, sizeof err);
    CHECK("samples = SCENE_MAX_SAMPLES loads", s && s->samples == SCENE_MAX_SAMPLES);
    scene_free(&s);
    snprintf(text, sizeof text,
             PEND_HEAD "[time]\nt1 = 1\nsamples = 1e6\n[panel.p]\nkind = plot\n");
    CHECK("samples = 1e6 is refused at its line",
          load_fails(text, 7, "[time] samples: samples must be in [16, 100000], not 1e+06"));
    /* 5 runs of 90000 samples: more curve points than SCENE_MAX_CURVE_POINTS */
    snprintf(text, sizeof text,
             PEND_HEAD "[time]\nt1 = 1\nsamples = 90000\n[panel.p]\nkind = plot\n"
                       "[family.f]\ntheta = 0.1, 0.2, 0.3, 0.4, 0.5\n");
    CHECK("samples x runs is bounded",
          load_fails(text, 7,
                     "90000 samples for each of 5 runs are 450000 curve points; at "
                     "most 400000 in all (80000 samples per run)"));
    snprintf(text, sizeof text,
             PEND_HEAD "[time]\nt1 = 1\nsamples = 80000\n[panel.p]\nkind = plot\n"
                       "[family.f]\ntheta = 0.1, 0.2, 0.3, 0.4, 0.5\n");
    s = load_ok(text, err, sizeof err);
    CHECK("5 runs of 80000 samples load", s && s->n_members == 5);
    scene_free(&s);

    /* a byte-order mark is skipped and the line numbers stay */
    CHECK("a UTF-8 byte-order mark is skipped",
          load_fails("\xEF\xBB\xBF" PEND_HEAD "bogus = 1\n[time]\nt1 = 1\n[panel.p]\nkind = plot\n",
                     5, "[system] bogus: unknown key"));
    CHECK("a misspelt section gets a suggestion",
          load_fails(PEND_HEAD "[time]\nt1 = 1\n[panle.orbit]\nkind = plot\n", 7,
                     "unknown section [panle.orbit]; did you mean [panel.orbit]?"));
    CHECK("a misspelt fixed section gets a suggestion",
          load_fails(PEND_HEAD "[tiem]\nt1 = 1\n[panel.p]\nkind = plot\n", 5,
                     "unknown section [tiem]; did you mean [time]?"));
    CHECK("L with T and V is an error",
          load_fails("[params]\nm = 1\n[lagrangian]\ncoords = x\nL = m*x'^2/2\nV = 0\n"
                     "[initial]\nx = 0\nx' = 1\n[time]\nt1 = 1\n[panel.p]\nkind = plot\n",
                     5, "[lagrangian] L: give L, or T and V, not both (V is on line 6)"));

    /* a --set value longer than any fixed buffer is read whole */
    static char big[4000];
    size_t n = (size_t)snprintf(big, sizeof big, "system.l=2.");
    while (n + 5 < sizeof big - 8)
        big[n++] = '0';
    snprintf(big + n, sizeof big - n, " + 1");
    const char *ov[] = {big};
    if (write_scene(PEND_HEAD "[time]\nt1 = 1\n[panel.p]\nkind = plot\n", path, sizeof path) < 0)
        return;
    int rc = scene_load(&s, path, ov, 1, err, sizeof err);
    double l = 0;
    CHECK("a 4000-character --set value is read whole (l = 3)",
          rc == 0 && param_of(s, 0, "l", &l) == 0 && l == 3);
    scene_free(&s);

    /* scene_load_model: no [time] t1, no panel; the start is checked at a trial state */
    if (write_scene("[params]\nm = 1\n[lagrangian]\ncoords = x\nT = m*x'^2/2\nV = x^2/2\n", path,
                    sizeof path) < 0)
        return;
    rc = scene_load_model(&s, path, NULL, 0, err, sizeof err);
    CHECK("scene_load_model loads a file without [time] and panels", rc == 0 && s);
    scene_free(&s);
    if (write_scene("[params]\nm = 0\n[lagrangian]\ncoords = x\nT = m*x'^2/2\nV = x^2/2\n", path,
                    sizeof path) < 0)
        return;
    rc = scene_load_model(&s, path, NULL, 0, err, sizeof err);
    CHECK("scene_load_model finds m = 0",
          rc < 0 && !s && has(err, "the mass matrix is singular in coordinate(s) x"));
}

/* Label fields against markup groups: a '{' after _ or ^ or a command's argument is markup. */
static int rect_is(const ScenePanel *p, float x0, float y0, float x1, float y1)
{
    return fabsf(p->rect[0] - x0) < 1e-6f && fabsf(p->rect[1] - y0) < 1e-6f &&
           fabsf(p->rect[2] - x1) < 1e-6f && fabsf(p->rect[3] - y1) < 1e-6f;
}

/* The automatic layout (no panel has a rect) and [panel] share. */
static void test_layout(void)
{
    char err[600];
#define PANEL(name, kind) "[panel." name "]\nkind = " kind "\n"
    Scene *s = load_ok(PEND_HEAD "[time]\nt1 = 1\n" PANEL("a", "world") PANEL("b", "plot")
                           PANEL("c", "plot"),
                       err, sizeof err);
    CHECK("three panels without rect: the first on the left, two stacked on the right",
          s && rect_is(&s->panels[0], 0, 0, 0.5f, 1) && rect_is(&s->panels[1], 0.5f, 0, 1, 0.5f) &&
              rect_is(&s->panels[2], 0.5f, 0.5f, 1, 1));
    scene_free(&s);
    s = load_ok(PEND_HEAD "[time]\nt1 = 1\n" PANEL("a", "world") "weight = 3\n" PANEL("b", "plot"),
                err, sizeof err);
    CHECK("two panels: side by side, sized by weight",
          s && rect_is(&s->panels[0], 0, 0, 0.75f, 1) && rect_is(&s->panels[1], 0.75f, 0, 1, 1));
    scene_free(&s);
    s = load_ok(PEND_HEAD "[scene]\nlayout = rows\n[time]\nt1 = 1\n" PANEL("a", "plot")
                    PANEL("b", "plot"),
                err, sizeof err);
    CHECK("layout = rows stacks the panels",
          s && rect_is(&s->panels[0], 0, 0, 1, 0.5f) && rect_is(&s->panels[1], 0, 0.5f, 1, 1));
    scene_free(&s);
    s = load_ok(PEND_HEAD "[time]\nt1 = 1\n" PANEL("a", "plot") PANEL("b", "plot") PANEL("c", "plot")
                    PANEL("d", "plot"),
                err, sizeof err);
    CHECK("four panels: a 2 x 2 grid",
          s && rect_is(&s->panels[0], 0, 0, 0.5f, 0.5f) && rect_is(&s->panels[3], 0.5f, 0.5f, 1, 1));
    scene_free(&s);
    CHECK("error: a panel without rect beside one with",
          load_fails(PEND_HEAD "[time]\nt1 = 1\n" PANEL("a", "plot") "rect = 0, 0, 0.5, 1\n"
                         PANEL("b", "plot"),
                     10, "[panel.b] has no rect while other panels have one"));
    CHECK("error: an unknown layout",
          load_fails(PEND_HEAD "[scene]\nlayout = spiral\n[time]\nt1 = 1\n" PANEL("a", "plot"), 6,
                     "[scene] layout: expected auto, columns or rows, not 'spiral'"));
    CHECK("error: an unknown share",
          load_fails(PEND_HEAD "[time]\nt1 = 1\n" PANEL("a", "plot") "share = z\n", 9,
                     "[panel.a] share: expected none, x, y, xy or scale, not 'z'"));
    CHECK("error: share = scale on a plot",
          load_fails(PEND_HEAD "[time]\nt1 = 1\n" PANEL("a", "plot") "share = scale\n", 9,
                     "share = scale is for world panels"));
    CHECK("error: a weight of 0",
          load_fails(PEND_HEAD "[time]\nt1 = 1\n" PANEL("a", "plot") "weight = 0\n", 9,
                     "weight must be in (0, 10]"));
#undef PANEL
    /* overlays: opaque ones go over the runs, translucent bands under them, unless told */
    s = load_ok(PEND_HEAD "[time]\nt1 = 1\n[panel.p]\nkind = plot\n"
                          "[overlay.a]\npanel = p\nrange = 0, 1\nx = s\ny = s\n"
                          "[overlay.b]\npanel = p\nrange = 0, 1\nx = s\ny = s\nopacity = 0.4\n"
                          "[overlay.c]\npanel = p\nrange = 0, 1\nx = s\ny = s\nopacity = 0.4\n"
                          "above = yes\n",
                err, sizeof err);
    CHECK("overlays: opaque above the runs, a translucent band under them, unless it says above",
          s && s->n_overlays == 3 && s->overlays[0].above == 1 && s->overlays[1].above == 0 &&
              s->overlays[2].above == 1);
    scene_free(&s);
}

static void test_field_rule(void)
{
    static const struct {
        const char *text;
        int at, field;
    } cases[] = {{"{t:.2f} s", 0, 1},           {"x_{max}", 2, 0},      {"v^{-1}", 2, 0},
                 {"\\sqrt{2 g R}", 5, 0},       {"\\frac{a}{b}", 5, 0}, {"\\frac{a}{b}", 8, 0},
                 {"\\dot{x} = {v:.3g}", 10, 1}, {"{a}{b}", 3, 1},       {"\\theta {t}", 7, 1}};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char name[120];
        snprintf(name, sizeof name, "'%s' at %d is %s", cases[i].text, cases[i].at,
                 cases[i].field ? "a field" : "markup");
        CHECK(name, scene_is_field(cases[i].text, cases[i].text + cases[i].at) == cases[i].field);
    }
}

int main(void)
{
    test_field_rule();
    test_layout();
    snprintf(tmpdir, sizeof tmpdir, "/tmp/mechanim_test_scene_XXXXXX");
    if (!mkdtemp(tmpdir)) {
        CHECK("mkdtemp", 0);
        return check_exit();
    }
    test_ini();
    test_scope();
    test_values();
    test_shipped();
    test_overrides();
    test_errors();
    test_angle_keys();
    test_format();
    test_limits();
    /* remove the temp files */
    for (int i = 0; i < file_no; i++) {
        char path[400];
        snprintf(path, sizeof path, "%s/s%02d.scene", tmpdir, i);
        remove(path);
    }
    rmdir(tmpdir);
    return check_exit();
}
