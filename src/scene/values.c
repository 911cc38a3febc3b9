/* values.c - list, size, colour, boolean and anchor parsing for scene files. */
#include "scene/values.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

int values_split(const char *s, char items[][VALUES_ITEM_MAX], int max)
{
    int n = 0, depth = 0;
    const char *start = s;
    for (const char *p = s;; p++) {
        if (*p == '(')
            depth++;
        else if (*p == ')')
            depth--;
        if (*p && (*p != ',' || depth > 0))
            continue;
        while (start < p && isspace((unsigned char)*start))
            start++;
        const char *end = p;
        while (end > start && isspace((unsigned char)end[-1]))
            end--;
        if (n == max || end - start >= VALUES_ITEM_MAX)
            return -1;
        memcpy(items[n], start, (size_t)(end - start));
        items[n++][end - start] = 0;
        if (!*p)
            break;
        start = p + 1;
    }
    return n;
}

int values_size(const char *s, int *w, int *h)
{
    char extra;
    if (sscanf(s, "%dx%d%c", w, h, &extra) != 2 || *w <= 0 || *h <= 0 || *w > 16384 || *h > 16384)
        return -1;
    return 0;
}

static const struct {
    const char *name;
    unsigned rgb;
} named[] = {
    {"blue", 0x0072B2},     {"orange", 0xE69F00},    {"green", 0x009E73},  {"vermillion", 0xD55E00},
    {"purple", 0xCC79A7},   {"sky", 0x56B4E9},       {"yellow", 0xF0E442}, {"black", 0x000000},
    {"grey", 0x808080},     {"gray", 0x808080},      {"white", 0xFFFFFF},  {"red", 0xD55E00},
    {"darkgrey", 0x404040}, {"lightgrey", 0xC8C8C8},
};

static Color from_rgb(unsigned rgb, float a)
{
    Color c = {((rgb >> 16) & 255) / 255.0f, ((rgb >> 8) & 255) / 255.0f, (rgb & 255) / 255.0f, a};
    return c;
}

Color values_palette(int i)
{
    i %= 8;
    if (i < 0)
        i += 8;
    return from_rgb(named[i].rgb, 1);
}

Color values_cycle(int i)
{
    static const int order[8] = {0, 1, 2, 4, 7, 3, 5, 6}; /* indices into named[] */
    i %= 8;
    if (i < 0)
        i += 8;
    return from_rgb(named[order[i]].rgb, 1);
}

int values_color(const char *s, Color *c)
{
    for (size_t i = 0; i < sizeof named / sizeof named[0]; i++)
        if (!strcasecmp(s, named[i].name)) {
            *c = from_rgb(named[i].rgb, 1);
            return 0;
        }
    if ((s[0] == 'C' || s[0] == 'c') && s[1] >= '0' && s[1] <= '7' && !s[2]) {
        *c = values_palette(s[1] - '0');
        return 0;
    }
    size_t n = strlen(s);
    if (s[0] != '#' || (n != 7 && n != 9) || strspn(s + 1, "0123456789abcdefABCDEF") != n - 1)
        return -1;
    unsigned long v = strtoul(s + 1, NULL, 16);
    if (n == 7)
        *c = from_rgb((unsigned)v, 1);
    else
        *c = from_rgb((unsigned)(v >> 8), (float)(v & 255) / 255.0f);
    return 0;
}

int values_bool(const char *s)
{
    static const char *yes[] = {"yes", "on", "true", "1"}, *no[] = {"no", "off", "false", "0"};
    for (int i = 0; i < 4; i++) {
        if (!strcasecmp(s, yes[i]))
            return 1;
        if (!strcasecmp(s, no[i]))
            return 0;
    }
    return -1;
}

int values_anchor(const char *s, int *anchor)
{
    char w[2][32] = {"", ""};
    int n = sscanf(s, "%31s %31s", w[0], w[1]);
    if (n < 1)
        return -1;
    int h = -1, v = -1, center = 0;
    for (int k = 0; k < n; k++) {
        if (!strcmp(w[k], "left"))
            h = ANCHOR_LEFT;
        else if (!strcmp(w[k], "right"))
            h = ANCHOR_RIGHT;
        else if (!strcmp(w[k], "top"))
            v = ANCHOR_TOP;
        else if (!strcmp(w[k], "bottom"))
            v = ANCHOR_BOTTOM;
        else if (!strcmp(w[k], "baseline"))
            v = ANCHOR_BASELINE;
        else if (!strcmp(w[k], "center"))
            center = 1;
        else
            return -1;
    }
    /* an axis nobody named is centred when "center" was said, else left / top */
    if (h < 0)
        h = center ? ANCHOR_HCENTER : ANCHOR_LEFT;
    if (v < 0)
        v = center ? ANCHOR_VCENTER : ANCHOR_TOP;
    *anchor = h | v;
    return 0;
}
