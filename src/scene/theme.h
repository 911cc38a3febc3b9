/* theme.h - the looks a figure can take ([scene] theme = light | dark | grey): one record per
 * theme with the colours the painters of the visual stage draw their own ink in (text, frame,
 * grid, legend box, ...), and the rule that maps the scene's colours (runs, overlays, labels,
 * shapes) onto the theme. The records are constant; the scene names one by its ThemeKind. */
#ifndef MECHANIM_THEME_H
#define MECHANIM_THEME_H

#include "core/geom2d.h" /* Color */

/* The themes, in the order of theme_names. THEME_LIGHT is 0, so a zeroed Scene is light. */
typedef enum ThemeKind {
    THEME_LIGHT, /* dark ink on white: the default look */
    THEME_DARK,  /* light ink on a dark slide */
    THEME_GREY,  /* greyscale for print: greys and dash patterns instead of hues */
    THEME_COUNT
} ThemeKind;

/* How a theme maps the scene's colours (theme_map). */
typedef enum ThemeMap {
    THEME_MAP_NONE, /* as written */
    THEME_MAP_DARK, /* neutral greys mirrored (black reads as near-white), hues kept */
    THEME_MAP_GREY, /* every colour to its luma grey; curves get grey levels and dashes by the
                       figure (theme_curve_grey, theme_curve_dash) */
} ThemeMap;

/* One theme's colours. All are opaque unless said otherwise. */
typedef struct Theme {
    const char *name; /* "light", "dark", "grey" */
    ThemeMap map;
    Color background;  /* [scene] background when the scene gives none */
    Color ink;         /* texts, the axes frame, ticks, tick labels, scale bars, panel titles */
    Color title;       /* the figure's title */
    Color grid;        /* grid lines */
    Color muted;       /* secondary decoration ink: hatching, apsides, the precession arrow */
    Color legend_fill; /* the legend box (translucent) */
    Color legend_edge; /* its frame */
    Color halo;        /* rims of marks and markers, the hole of a pivot: the background's side */
    Color surface;     /* the stock inclined plane's fill */
    Color support;     /* a pivot's support triangle */
} Theme;

/* "light", "dark", "grey" indexed by ThemeKind. */
extern const char *const theme_names[THEME_COUNT];

/* The record of theme k (THEME_LIGHT for a value out of range); never NULL. */
const Theme *theme_get(ThemeKind k);

/* The theme named `name` ("gray" is taken for "grey"). Returns 0, or -1 for an unknown name. */
int theme_find(const char *name, ThemeKind *k);

/* Colour c of the scene as theme t shows it (alpha kept): as written for light; for dark, a
 * neutral grey's lightness is mirrored (black 0.9, grey 0.5, the light fills 0.85..1 dim
 * surfaces 0.29..0.2) while hues stay; for grey, its luma (Rec. 709 weights). */
Color theme_map(const Theme *t, Color c);

/* 1 when c is a neutral grey (its channels within 0.02 of each other). */
int theme_is_neutral(Color c);

/* The grey theme's k-th look for a figure's curves (k >= 0): a grey level (near-black or mid
 * grey), and a dash pattern for a stroke of width w (design px) that has none of its own
 * (dash[0] = 0: solid; then dashed, dotted, long dashes). Looks 0..7 are all different:
 * near-black solid, grey dashed, near-black dotted, grey long dashes, grey solid, ... */
Color theme_curve_grey(int k);
void theme_curve_dash(int k, float w, float dash[2]);

#endif
