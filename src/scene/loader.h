/* loader.h - inside the scene compiler (not a public header): the state a scene file is
 * compiled with, the helpers every section loader uses (src/scene/loader.c), and the section
 * loaders themselves, one file each (src/scene/load_*.c), which scene.c runs in dependency
 * order. Every helper that reads a key marks it used; a key nobody read is reported at the end.
 * Every function returns 0 or a negative code with the message in L->err ("file:line:
 * [section] key: ..."). */
#ifndef MECHANIM_LOADER_H
#define MECHANIM_LOADER_H

#include <stddef.h>

#include "scene/ini.h"
#include "scene/scene.h"

/* Longest list a key may hold (family values, colours). */
#define LOADER_MAX_LIST 64

/* The look a scene's figure takes: what a style file and [scene] set (load_look), each source
 * read over the last. The defaults are the built-in look (load_look_defaults). */
typedef struct SceneLook {
    ThemeKind theme;
    int has_background; /* 0: the theme's background */
    Color background;
    int serif;
    double font_size;  /* design px, 16 */
    int width, height; /* design size, 1280x720 */
    int n_palette;     /* 0: the automatic cycle (values_cycle) */
    Color palette[SCENE_MAX_PALETTE];
    double family_width;  /* a family's default stroke width, design px, 2 */
    double overlay_width; /* an overlay's default stroke width, design px, 1.5 */
} SceneLook;

/* Loader state: the file being compiled, the scene being built, and the error buffer. */
typedef struct Loader {
    IniFile ini;
    Scene *s;
    int panel_sec[SCENE_MAX_PANELS]; /* the section of each panel (load_panels.c) */
    char *err;
    size_t errsz;
    int model_only;    /* scene_load_model: a missing initial value is no error... */
    int no_start;      /* ...and the runs' starts are checked at a trial state instead */
    const char *style; /* --style FILE (SceneLoadOptions.style), or NULL */
    SceneLook look;    /* the look after the style files and [scene] (load_scene_look) */
} Loader;

/* ---- messages (loader.c) ---- */

/* "file:line: [section] key" (or "file: --set section.key") for messages about entry e. */
void loader_where(const Loader *L, const IniEntry *e, char *buf, size_t n);
/* Write "<where e>: <message>" into L->err; returns -EINVAL. */
int loader_fail(Loader *L, const IniEntry *e, const char *fmt, ...);
/* "file:line: [section] msg" for section index sec, or "file: [section] (made by --set) msg"
 * for a section that only --set options made; returns -EINVAL. */
int loader_sec_fail(Loader *L, int sec, const char *fmt, ...);

/* ---- reading keys (loader.c); an absent key leaves the output as it was ---- */

/* The entry `key` of section `sec` (index, may be -1), marked used; NULL when absent. */
IniEntry *loader_take(Loader *L, int sec, const char *key);
/* Evaluate entry e as an expression in the base scope. */
int loader_eval(Loader *L, const IniEntry *e, double *v);
/* An optional number (an expression in the base scope). */
int loader_num(Loader *L, int sec, const char *key, double *v);
/* An optional text of at most n - 1 characters. */
int loader_text(Loader *L, int sec, const char *key, char *buf, size_t n);
/* An optional yes/no. */
int loader_bool(Loader *L, int sec, const char *key, int *v);
/* An optional choice among names (NULL-terminated): *v becomes the index of the one given;
 * anything else fails with "expected a, b or c, not 'x'". */
int loader_choice(Loader *L, int sec, const char *key, const char *const *names, int *v);
/* An optional colour: a palette name, C0..C7 or #rrggbb. */
int loader_color(Loader *L, int sec, const char *key, Color *c);
/* An optional list of exactly n numbers "a, b[, ...]" evaluated in the base scope;
 * *present (may be NULL) says whether the key was there. */
int loader_numbers(Loader *L, int sec, const char *key, double *v, int n, int *present);
/* An optional list of 1 to max numbers "a[, b, ...]" evaluated in the base scope; *n is their
 * count, 0 when the key is absent. */
int loader_number_list(Loader *L, int sec, const char *key, double *v, int max, int *n);
/* The line and drawing style keys of a family or overlay section (color, width, opacity,
 * dash, marker, mark_events) over the defaults already in *st. */
int loader_style(Loader *L, int sec, SceneStyle *st);

/* "file:line: [system] beta: beta = 95 deg is out of range [-85.9, 85.9] deg" for system
 * parameter sp of value v, at its definition in scope sc; returns -ERANGE. */
int loader_range_error(Loader *L, Scope *sc, const SysParam *sp, double v);

/* ---- names and expressions (loader.c) ---- */

/* Section name "kind.name" -> its name part ("" when there is no dot). */
const char *loader_sub_name(const char *section);
/* 1 when s is a valid name: a letter or '_', then letters, digits and '_', then optionally
 * primes (a velocity x' of a Lagrangian coordinate). */
int loader_valid_name(const char *s);
/* Define entry e's value under its key in the base scope (marked used). */
int loader_define(Loader *L, IniEntry *e);
/* Check that `text` (from entry e) is an expression over the run's variables (t, parameters,
 * state and derived variables, NAME_0 values) and copy it into buf (n bytes). */
int loader_var_text(Loader *L, IniEntry *e, const char *text, char *buf, size_t n);
/* loader_var_text of entry e's own value. */
int loader_var_expr(Loader *L, IniEntry *e, char *buf, size_t n);
/* loader_var_expr of an optional key. */
int loader_opt_var_expr(Loader *L, int sec, const char *key, char *buf, size_t n);
/* The families entry e names ("a, b, ..."): their bits in *mask, how many in *count. */
int loader_families(Loader *L, IniEntry *e, int *mask, int *count);
/* 1 when `name` is one of a run's time-varying variables: t, a state or derived variable (not
 * one with _0, a constant of the run). */
int loader_is_run_var(const SystemClass *sys, const char *name);
/* The panel that section sec's "panel = NAME" names (the only panel when there is one). */
int loader_panel_ref(Loader *L, int sec, int *panel);

/* ---- the look: style files and [scene] (load_style.c) ---- */

/* The built-in look: light, sans, 16 px, 1280x720, the automatic cycle, widths 2 and 1.5. */
void load_look_defaults(SceneLook *look);
/* Read the look keys of [scene] (theme, background, font, font_size, size, palette) and the
 * width of [family] and [overlay] (style files only: a scene's sections have names) of L's
 * file over *look; absent keys leave it as it was. */
int load_look(Loader *L, SceneLook *look);
/* L->look: the built-in look, then the file the scene's [scene] style names (relative to the
 * scene's directory), then --style (L->style), then the scene's own [scene] keys. A style
 * file holds only [scene], [family] and [overlay] with the keys load_look reads; anything
 * else is an error at its file:line. */
int load_scene_look(Loader *L);

/* ---- the sections (scene.c runs them in this order) ---- */

/* load_sections.c: every section name is a known one, checked before anything is loaded, so
 * that a misspelt [panle.orbit] is named as such rather than reported as a missing panel. */
int load_check_sections(Loader *L);
/* load_sections.c: apply "section.key=value" overrides (values read whole, whatever their
 * length; the key is the text between the last '.' before the '=' and the '='). */
int load_overrides(Loader *L, const char *const *ov, int n);
/* load_sections.c: every key must have been read by a loader. */
int load_check_unknown(Loader *L);

/* load_lagrangian.c: a [lagrangian] section instead of [system]: derive the equations and
 * make the scene's own system (nothing when there is no such section). */
int load_lagrangian(Loader *L);
/* load_lagrangian.c: a Lagrangian system must solve for the accelerations at every run's
 * start (at a trial state when [initial] gives none). */
int load_check_lagrangian_start(Loader *L);

/* load_system.c: [system] (name and parameters) unless [lagrangian] made the system. */
int load_system(Loader *L);
/* load_system.c: [params], the scene's own names. */
int load_params(Loader *L);
/* load_system.c: [initial], the state at t0. */
int load_initial(Loader *L);
/* load_system.c: evaluate every system parameter (range-checked) and every [params] name
 * once, so a bad value is reported at its own line even when nothing uses it. */
int load_check_definitions(Loader *L);

/* load_time.c: [integrator], the method named in the integrator table and its settings. */
int load_integrator(Loader *L);
/* load_time.c: [time], the simulated span, the video's duration or speed, fps, samples. */
int load_time(Loader *L);
/* load_time.c: samples x runs stays within SCENE_MAX_CURVE_POINTS. */
int load_check_curve_points(Loader *L);

/* load_families.c: the [family.*] sections and their members (one member when none). */
int load_families(Loader *L);
/* load_panels.c: the [panel.*] sections. */
int load_panels(Loader *L);
/* The phase-portrait keys of plot panel p, section sec: arrows, fixed_points, contours,
 * levels, separatrix (load_phase.c). */
int load_phase_tools(Loader *L, int sec, ScenePanel *p);
/* load_multiples.c: split each panel with `multiples` into its grid of cells, in place (after
 * the automatic layout gave every panel its rect). */
int load_multiples(Loader *L);
/* load_overlays.c, load_labels.c, load_shapes.c: one [overlay.*], [label.*] or [shape.*]
 * section, index sec, into *o, *lb or *sh. */
int load_overlay(Loader *L, int sec, SceneOverlay *o);
int load_label(Loader *L, int sec, SceneLabel *lb);
int load_shape(Loader *L, int sec, SceneShape *sh);
/* load_sweeps.c: one [sweep.*], its runs' parameters and starts resolved. */
int load_sweep(Loader *L, int sec, SceneSweep *sw);
/* load_families.c: a run's system parameters (range-checked) and its start, from its scope:
 * what m->scope defines into m->params and m->y0. */
int load_member_params(Loader *L, SceneMember *m);
int load_member_state(Loader *L, SceneMember *m);

#endif
