/* theme.c - the theme records (light, dark, grey) and how each maps the scene's colours. The
 * light record holds the colours the painters always used, so the default look is unchanged. */
#include "scene/theme.h"

#include <math.h>
#include <string.h>

const char *const theme_names[THEME_COUNT] = {"light", "dark", "grey"};

/* Dark ink on white: the light theme's own colours, which grey keeps too. */
#define LIGHT_SURFACES                                                                             \
    .background = {1.0f, 1.0f, 1.0f, 1}, .ink = {0.15f, 0.15f, 0.15f, 1},                         \
    .title = {0.1f, 0.1f, 0.1f, 1}, .grid = {0.88f, 0.88f, 0.88f, 1},                               \
    .muted = {0.45f, 0.45f, 0.45f, 1}, .legend_fill = {1, 1, 1, 0.88f},                             \
    .legend_edge = {0.8f, 0.8f, 0.8f, 1}, .halo = {1.0f, 1.0f, 1.0f, 1},                            \
    .surface = {0.90f, 0.90f, 0.90f, 1}, .support = {0.85f, 0.85f, 0.85f, 1}

static const Theme themes[THEME_COUNT] = {
    [THEME_LIGHT] = {.name = "light",
                     .map = THEME_MAP_NONE,
                     LIGHT_SURFACES},
    /* a slide background of #1e1e24; the ink is bright but not white, the grid only just
     * above the background, the legend box a shade lighter than the slide */
    [THEME_DARK] = {.name = "dark",
                    .map = THEME_MAP_DARK,
                    .background = {0.118f, 0.118f, 0.141f, 1},
                    .ink = {0.88f, 0.88f, 0.90f, 1},
                    .title = {0.94f, 0.94f, 0.96f, 1},
                    .grid = {0.22f, 0.22f, 0.25f, 1},
                    .muted = {0.62f, 0.62f, 0.66f, 1},
                    .legend_fill = {0.16f, 0.16f, 0.19f, 0.88f},
                    .legend_edge = {0.34f, 0.34f, 0.38f, 1},
                    .halo = {0.118f, 0.118f, 0.141f, 1},
                    .surface = {0.23f, 0.23f, 0.26f, 1},
                    .support = {0.30f, 0.30f, 0.33f, 1}},
    /* the light theme's own ink is grey already: only the scene's colours change */
    [THEME_GREY] = {.name = "grey",
                    .map = THEME_MAP_GREY,
                    LIGHT_SURFACES},
};

const Theme *theme_get(ThemeKind k)
{
    return k >= 0 && k < THEME_COUNT ? &themes[k] : &themes[THEME_LIGHT];
}

int theme_find(const char *name, ThemeKind *k)
{
    for (int i = 0; i < THEME_COUNT; i++)
        if (!strcmp(name, theme_names[i])) {
            *k = (ThemeKind)i;
            return 0;
        }
    if (!strcmp(name, "gray")) {
        *k = THEME_GREY;
        return 0;
    }
    return -1;
}

int theme_is_neutral(Color c)
{
    float hi = fmaxf(c.r, fmaxf(c.g, c.b)), lo = fminf(c.r, fminf(c.g, c.b));
    return hi - lo <= 0.02f;
}

Color theme_map(const Theme *t, Color c)
{
    if (t->map == THEME_MAP_GREY) {
        float v = 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b;
        return (Color){v, v, v, c.a};
    }
    if (t->map == THEME_MAP_DARK && theme_is_neutral(c)) {
        /* mirror the lightness, keeping any slight tint: ink (0..0.5) spreads over 0.9..0.5,
         * so black and grey stay as far apart as on white (CIEDE2000 29), and the light fills
         * of a white page (0.85..1) become surfaces a little above the slide (0.29..0.2) */
        float v = (c.r + c.g + c.b) / 3;
        float m = v <= 0.5f ? 0.9f - 0.8f * v : 0.5f - 0.6f * (v - 0.5f);
        return (Color){c.r + m - v, c.g + m - v, c.b + m - v, c.a};
    }
    return c;
}

Color theme_curve_grey(int k)
{
    /* near-black and mid grey (lightness L* about 3 and 53 on white, CIEDE2000 over 40 apart:
     * a lighter third grey would be too close to the mid one to tell in a legend); the grey
     * alternates with the dash and shifts every fourth look, so the first eight all differ */
    k = k < 0 ? 0 : k;
    float v = (k + k / 4) % 2 ? 0.5f : 0.08f;
    return (Color){v, v, v, 1};
}

void theme_curve_dash(int k, float w, float dash[2])
{
    /* solid, dashed, dotted, long dashes: in line widths, so a thick line keeps the pattern
     * (the lint tells dash patterns apart by their dash length, which differs in each) */
    static const float pattern[4][2] = {{0, 0}, {4, 2}, {1, 1.5f}, {7.5f, 2.5f}};
    const float *p = pattern[(k < 0 ? 0 : k) % 4];
    float u = fmaxf(2.0f, w);
    dash[0] = p[0] * u, dash[1] = p[1] * u;
}
