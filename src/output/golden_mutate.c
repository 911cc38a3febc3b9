/* golden_mutate.c - standard deliberate changes to a draw list (golden_mutate.h). */
#include "output/golden_mutate.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const char *const NAMES[GOLDEN_MUT_COUNT] = {
    "a curve removed",
    "two curves' colours swapped",
    "the curves mirrored left-right",
    "a label moved by 2 % of the width",
    "the lines a third wider",
};

const char *golden_mutation_name(GoldenMutation m)
{
    return (unsigned)m < GOLDEN_MUT_COUNT ? NAMES[m] : "?";
}

static int is_curve(const DrawItem *it)
{
    return it->role == ROLE_DATA && it->kind == DRAW_POLYLINE && it->count >= 2;
}

/* How much ink a curve lays down: its length times its width times its opacity. */
static double ink(const DrawList *dl, const DrawItem *it)
{
    double len = 0;
    for (int k = 1; k < it->count; k++) {
        Vec2 a = dl->pts[it->first + k - 1], b = dl->pts[it->first + k];
        len += sqrt(((double)b.x - a.x) * ((double)b.x - a.x) + ((double)b.y - a.y) * ((double)b.y - a.y));
    }
    return len * it->width * it->color.a;
}

/* The data curve with the most ink (the one a reader sees most), optionally of a colour other
 * than `not` (NULL: any); -1 when none. */
static int longest_curve(const DrawList *dl, const Color *not)
{
    int best = -1;
    double most = 0;
    for (int i = 0; i < dl->n_items; i++) {
        const DrawItem *it = &dl->items[i];
        if (!is_curve(it) || (not && !memcmp(&it->color, not, sizeof *not)))
            continue;
        double k = ink(dl, it);
        if (best < 0 || k > most)
            best = i, most = k;
    }
    return best;
}

static void remove_item(DrawList *dl, int i)
{
    memmove(&dl->items[i], &dl->items[i + 1], (size_t)(dl->n_items - i - 1) * sizeof *dl->items);
    dl->n_items--;
}

/* Mirror x about the middle of the item's clip rectangle (the canvas when unclipped). */
static void flip_item(DrawList *dl, DrawItem *it)
{
    float x0 = 0, x1 = (float)dl->width;
    if (it->clip >= 0 && it->clip < dl->n_clips)
        x0 = dl->clips[it->clip].x0, x1 = dl->clips[it->clip].x1;
    if (it->kind == DRAW_DISC || it->kind == DRAW_TEXT) {
        it->center.x = x0 + x1 - it->center.x;
        return;
    }
    for (int k = 0; k < it->count; k++)
        dl->pts[it->first + k].x = x0 + x1 - dl->pts[it->first + k].x;
}

/* Move a text item by dx px: its anchor and the box measured around it. */
static void move_text(DrawItem *it, float dx)
{
    it->center.x += dx;
    it->box.baseline.x += dx;
    it->box.top_left.x += dx;
    it->box.bounds.x0 += dx;
    it->box.bounds.x1 += dx;
}

static int first_text(const DrawList *dl)
{
    static const DrawRole order[] = {ROLE_LABEL, ROLE_TITLE, ROLE_OTHER};
    for (size_t r = 0; r < sizeof order / sizeof order[0]; r++)
        for (int i = 0; i < dl->n_items; i++)
            if (dl->items[i].kind == DRAW_TEXT && dl->items[i].text_error == 0 &&
                (order[r] == ROLE_OTHER || dl->items[i].role == order[r]))
                return i;
    return -1;
}

int golden_mutate(DrawList *dl, GoldenMutation m, char *why, size_t whysz)
{
    int a = longest_curve(dl, NULL), n = 0;
    snprintf(why, whysz, "the figure has no data curve");
    switch (m) {
    case GOLDEN_MUT_REMOVE:
        if (a < 0)
            return 0;
        remove_item(dl, a);
        return 1;
    case GOLDEN_MUT_SWAP: {
        int b = a >= 0 ? longest_curve(dl, &dl->items[a].color) : -1;
        if (b < 0) {
            snprintf(why, whysz, "the figure has no two curves of different colours");
            return 0;
        }
        Color c = dl->items[a].color, d = dl->items[b].color;
        for (int i = 0; i < dl->n_items; i++) {
            DrawItem *it = &dl->items[i];
            if (it->role != ROLE_DATA)
                continue;
            if (!memcmp(&it->color, &c, sizeof c))
                it->color = d;
            else if (!memcmp(&it->color, &d, sizeof d))
                it->color = c;
        }
        return 1;
    }
    case GOLDEN_MUT_FLIP:
        for (int i = 0; i < dl->n_items; i++)
            if (dl->items[i].role == ROLE_DATA || dl->items[i].role == ROLE_MARK)
                flip_item(dl, &dl->items[i]), n++;
        return n > 0;
    case GOLDEN_MUT_MOVE: {
        int t = first_text(dl);
        if (t < 0) {
            snprintf(why, whysz, "the figure has no text");
            return 0;
        }
        move_text(&dl->items[t], 0.02f * (float)dl->width);
        return 1;
    }
    case GOLDEN_MUT_WIDTH:
        for (int i = 0; i < dl->n_items; i++)
            if (is_curve(&dl->items[i]))
                dl->items[i].width *= 4.0f / 3.0f, n++;
        return n > 0;
    default:
        snprintf(why, whysz, "no such mutation");
        return 0;
    }
}
