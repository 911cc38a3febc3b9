/* golden_record.c - the renderer-independent record of a draw list (golden_record.h): making
 * it, its text lines, and the comparison that says in words what changed. */
#include "output/golden_record.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- lifetime ---------------------------------------------------------------------------- */

void golden_record_init(GoldenRecord *r, int width, int height)
{
    memset(r, 0, sizeof *r);
    r->width = width;
    r->height = height;
    r->background = 0xffffffffu; /* white unless a "background" line says otherwise */
}

void golden_record_free(GoldenRecord *r)
{
    for (int i = 0; i < r->n_entries; i++)
        free(r->entries[i].text);
    free(r->entries);
    free(r->styles);
    free(r->clips);
    memset(r, 0, sizeof *r);
}

/* Round to the record's 0.1 px, so a written and re-read record equals the one made. */
static float q(double v)
{
    if (!isfinite(v))
        return 0;
    return (float)(round(v * 10.0) / 10.0);
}

static uint32_t pack(Color c)
{
    uint32_t out = 0;
    const float ch[4] = {c.r, c.g, c.b, c.a};
    for (int k = 0; k < 4; k++) {
        float v = ch[k] < 0 ? 0 : ch[k] > 1 ? 1 : ch[k];
        out = out << 8 | (uint32_t)lrintf(v * 255.0f);
    }
    return out;
}

static GoldenEntry *add_entry(GoldenRecord *r)
{
    if (r->n_entries == r->cap_entries) {
        int cap = r->cap_entries ? 2 * r->cap_entries : 64;
        GoldenEntry *grown = realloc(r->entries, (size_t)cap * sizeof *grown);
        if (!grown)
            return NULL;
        r->entries = grown;
        r->cap_entries = cap;
    }
    GoldenEntry *e = &r->entries[r->n_entries++];
    memset(e, 0, sizeof *e);
    return e;
}

static int same_style(const GoldenStyle *a, const GoldenStyle *b)
{
    return a->kind == b->kind && a->role == b->role && a->rgba == b->rgba &&
           a->rgba2 == b->rgba2 && a->width == b->width && a->dash_on == b->dash_on &&
           a->dash_off == b->dash_off && a->font == b->font && a->anchor == b->anchor &&
           a->angle == b->angle && a->clip == b->clip;
}

/* Append style s to r's table. Returns 0 or -ENOMEM. */
static int style_index_append(GoldenRecord *r, const GoldenStyle *s)
{
    if (r->n_styles == r->cap_styles) {
        int cap = r->cap_styles ? 2 * r->cap_styles : 16;
        GoldenStyle *grown = realloc(r->styles, (size_t)cap * sizeof *grown);
        if (!grown)
            return -ENOMEM;
        r->styles = grown;
        r->cap_styles = cap;
    }
    r->styles[r->n_styles++] = *s;
    return 0;
}

/* The index of style s in r, added when new; -1 when out of memory. */
static int style_index(GoldenRecord *r, const GoldenStyle *s)
{
    for (int i = 0; i < r->n_styles; i++)
        if (same_style(&r->styles[i], s))
            return i;
    return style_index_append(r, s) < 0 ? -1 : r->n_styles - 1;
}

/* ---- making the record ------------------------------------------------------------------- */

/* Sums of one run of geometry while it is being made, in double before rounding. */
typedef struct RunSums {
    double x0, y0, x1, y1; /* bounding box */
    double wx, wy, w;      /* length-weighted centroid sums */
    int items, points;
} RunSums;

static void sums_point(RunSums *s, double x, double y, double pad)
{
    if (s->points == 0 && s->items == 0)
        s->x0 = s->x1 = x, s->y0 = s->y1 = y;
    s->x0 = fmin(s->x0, x - pad), s->x1 = fmax(s->x1, x + pad);
    s->y0 = fmin(s->y0, y - pad), s->y1 = fmax(s->y1, y + pad);
}

/* Add one segment (or a disc, a = b) of weight w (inked length) to the centroid sums. */
static void sums_weight(RunSums *s, Vec2 a, Vec2 b, double w)
{
    s->wx += w * 0.5 * ((double)a.x + b.x);
    s->wy += w * 0.5 * ((double)a.y + b.y);
    s->w += w;
}

static double seg_len(Vec2 a, Vec2 b)
{
    return hypot((double)b.x - a.x, (double)b.y - a.y);
}

/* Add the geometry of item `it` to the run sums. */
static void sums_item(RunSums *s, const DrawList *dl, const DrawItem *it)
{
    if (it->kind == DRAW_DISC) {
        sums_point(s, it->center.x, it->center.y, it->radius);
        sums_weight(s, it->center, it->center, 2 * GEOM2D_PI * it->radius);
        s->points++;
    } else {
        const Vec2 *p = dl->pts + it->first;
        const float *al = it->alpha_first >= 0 ? dl->alphas + it->alpha_first : NULL;
        for (int k = 0; k < it->count; k++) {
            sums_point(s, p[k].x, p[k].y, 0);
            s->points++;
            if (k > 0) {
                double a = al ? 0.5 * ((double)al[k - 1] + al[k]) : 1.0;
                sums_weight(s, p[k - 1], p[k], a * seg_len(p[k - 1], p[k]));
            }
        }
        if (it->kind == DRAW_POLYGON && it->count > 2)
            sums_weight(s, p[it->count - 1], p[0], seg_len(p[it->count - 1], p[0]));
        if (it->kind == DRAW_ARROW && it->count >= 2)
            sums_weight(s, p[1], p[1], it->radius);
    }
    s->items++;
}

static void sums_finish(const RunSums *s, GoldenEntry *e)
{
    e->items = s->items;
    e->points = s->points;
    e->cx = q(s->w > 0 ? s->wx / s->w : 0.5 * (s->x0 + s->x1));
    e->cy = q(s->w > 0 ? s->wy / s->w : 0.5 * (s->y0 + s->y1));
    e->length = q(s->w);
}

/* Round to 0.01 px: line widths and dashes are style constants times the canvas scale, kept
 * finely so a width changed by a quarter pixel shows. */
static float q2(double v)
{
    if (!isfinite(v))
        return 0;
    return (float)(round(v * 100.0) / 100.0);
}

static GoldenStyle item_style(const DrawItem *it)
{
    GoldenStyle s = {.kind = it->kind, .role = it->role, .rgba = pack(it->color), .clip = it->clip};
    if (it->kind == DRAW_TEXT) {
        s.width = q(it->size);
        s.font = it->font;
        s.anchor = it->anchor;
        s.angle = q(it->angle);
    } else {
        s.width = q2(it->width);
        s.dash_on = q2(it->dash_on);
        s.dash_off = q2(it->dash_off);
        if (it->kind == DRAW_DISC && it->width > 0)
            s.rgba2 = pack(it->color2);
    }
    return s;
}

/* The record of dl as summed, before the round trip through text that golden_record_make
 * adds. */
static int make_raw(const DrawList *dl, GoldenRecord *r)
{
    memset(r, 0, sizeof *r);
    r->width = dl->width;
    r->height = dl->height;
    r->background = pack(dl->background);
    if (dl->n_clips > 0) {
        r->clips = malloc((size_t)dl->n_clips * sizeof *r->clips);
        if (!r->clips)
            return -ENOMEM;
        for (int i = 0; i < dl->n_clips; i++) {
            Rect c = dl->clips[i];
            r->clips[i] = (Rect){q(c.x0), q(c.y0), q(c.x1), q(c.y1)};
        }
        r->n_clips = dl->n_clips;
    }
    /* every geometry item of one style goes into one entry, in the place of the first: its
     * sums grow in sums[] (per style), the entries get them at the end */
    RunSums *sums = NULL;
    int *entry_of = NULL, cap = 0; /* per style: the entry holding its geometry, or -1 */
    for (int i = 0; i < dl->n_items; i++) {
        const DrawItem *it = &dl->items[i];
        GoldenStyle st = item_style(it);
        int si = style_index(r, &st);
        if (si < 0)
            goto oom;
        if (si >= cap) {
            int ncap = cap ? 2 * cap : 32;
            while (ncap <= si)
                ncap *= 2;
            RunSums *gs = realloc(sums, (size_t)ncap * sizeof *gs);
            if (gs)
                sums = gs;
            int *ge = gs ? realloc(entry_of, (size_t)ncap * sizeof *ge) : NULL;
            if (!ge)
                goto oom;
            entry_of = ge;
            for (int k = cap; k < ncap; k++)
                entry_of[k] = -1, memset(&sums[k], 0, sizeof sums[k]);
            cap = ncap;
        }
        if (it->kind == DRAW_TEXT) {
            GoldenEntry *e = add_entry(r);
            if (!e || !(e->text = strdup(dl->text + it->text_off)))
                goto oom;
            e->style = si;
            e->cx = q(it->center.x), e->cy = q(it->center.y);
            continue;
        }
        if (entry_of[si] < 0) {
            GoldenEntry *e = add_entry(r);
            if (!e)
                goto oom;
            e->style = si;
            entry_of[si] = r->n_entries - 1;
        }
        sums_item(&sums[si], dl, it);
    }
    for (int k = 0; k < cap; k++)
        if (entry_of[k] >= 0)
            sums_finish(&sums[k], &r->entries[entry_of[k]]);
    free(sums), free(entry_of);
    return 0;
oom:
    free(sums), free(entry_of);
    golden_record_free(r);
    return -ENOMEM;
}

/* ---- text lines ---------------------------------------------------------------------------- */

static const char *const KIND_WORDS[] = {"line", "fill", "disc", "arrow", "text"};
#define N_KINDS ((int)(sizeof KIND_WORDS / sizeof KIND_WORDS[0]))

const char *golden_record_kind_name(DrawKind k)
{
    return (unsigned)k < (unsigned)N_KINDS ? KIND_WORDS[k] : "?";
}

/* A number rounded to 0.01 as the shortest text after `lead` (a space, or nothing): "12",
 * "12.5", "-0.25". */
static void put_fine(FILE *f, double v, const char *lead)
{
    long h = lround(v * 100.0);
    fputs(lead, f);
    if (h < 0)
        fputc('-', f), h = -h;
    if (h % 100 == 0)
        fprintf(f, "%ld", h / 100);
    else if (h % 10 == 0)
        fprintf(f, "%ld.%ld", h / 100, h % 100 / 10);
    else
        fprintf(f, "%ld.%02ld", h / 100, h % 100);
}

/* A number rounded to 0.1 (positions), after a space. */
static void put_num(FILE *f, double v)
{
    put_fine(f, round(v * 10.0) / 10.0, " ");
}

/* A colour as RRGGBB when opaque, else RRGGBBAA. */
static void put_colour(FILE *f, uint32_t rgba)
{
    if ((rgba & 0xff) == 0xff)
        fprintf(f, " %06x", (unsigned)(rgba >> 8));
    else
        fprintf(f, " %08x", (unsigned)rgba);
}

/* An inked length: to 0.1 px below 100 px, whole pixels from there (its tolerance is 0.5 %,
 * half a pixel or more). */
static void put_length(FILE *f, double v)
{
    put_fine(f, v < 100 ? round(v * 10.0) / 10.0 : round(v), " ");
}

static void put_clip(FILE *f, int clip)
{
    if (clip < 0)
        fputs(" -", f);
    else
        fprintf(f, " %d", clip);
}

/* A style line; trailing fields at their defaults (angle 0, solid, no clip) are left out,
 * except that a disc with an outline writes them all before the outline's colour. */
static void write_style(FILE *f, const GoldenStyle *s)
{
    fprintf(f, "s %s %s", KIND_WORDS[s->kind], drawlist_role_name(s->role));
    put_colour(f, s->rgba);
    if (s->kind == DRAW_TEXT) {
        put_num(f, s->width);
        fprintf(f, " %d %d", s->font, s->anchor);
        if (s->angle != 0 || s->clip >= 0)
            put_num(f, s->angle);
        if (s->clip >= 0)
            put_clip(f, s->clip);
    } else {
        put_fine(f, s->width, " ");
        int outline = s->kind == DRAW_DISC && s->width > 0;
        int dashed = s->dash_on > 0 || s->dash_off > 0;
        if (dashed) {
            put_fine(f, s->dash_on, " ");
            put_fine(f, s->dash_off, "/");
        } else if (s->clip >= 0 || outline) {
            fputs(" -", f);
        }
        if (s->clip >= 0 || outline)
            put_clip(f, s->clip);
        if (outline)
            put_colour(f, s->rgba2);
    }
    fputc('\n', f);
}

/* Write markup with bytes below 0x20, DEL, '%' and (in rows) '|' as %XX. */
static void put_markup(FILE *f, const char *s, int in_row)
{
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c < 0x20 || c == 0x7f || c == '%' || (in_row && c == '|'))
            fprintf(f, "%%%02X", c);
        else
            fputc(c, f);
    }
}

/* How far a text of a row may lie from its place in the even progression, px: tick labels sit
 * on pixel-snapped ticks, up to half a pixel off their exact positions. A record is always
 * made through its text form (golden_record_make), so both sides of a comparison carry the
 * same rounding, and half a pixel stays well inside GOLDEN_RECORD_POS_TOL for the rest. */
#define ROW_SLACK 0.55

/* How many texts from entry i on form a row: the same style, anchors evenly spaced to within
 * 0.15 px (a row of tick labels). Returns the count (1 when no row of 3 or more starts here)
 * and the step in *dx, *dy. */
static int row_length(const GoldenRecord *r, int i, double *dx, double *dy)
{
    const GoldenEntry *e = r->entries;
    int n = 1;
    while (i + n < r->n_entries && e[i + n].text && e[i + n].style == e[i].style)
        n++;
    for (; n >= 3; n--) {
        double sx = ((double)e[i + n - 1].cx - e[i].cx) / (n - 1);
        double sy = ((double)e[i + n - 1].cy - e[i].cy) / (n - 1);
        sx = round(sx * 100) / 100, sy = round(sy * 100) / 100; /* as written */
        int even = 1;
        for (int k = 1; k < n - 1 && even; k++)
            even = fabs(e[i].cx + k * sx - e[i + k].cx) <= ROW_SLACK &&
                   fabs(e[i].cy + k * sy - e[i + k].cy) <= ROW_SLACK;
        if (even) {
            *dx = sx, *dy = sy;
            return n;
        }
    }
    return 1;
}

void golden_record_write(FILE *f, const GoldenRecord *r)
{
    if (r->background != 0xffffffffu) { /* white goes without saying */
        fputs("background", f);
        put_colour(f, r->background);
        fputc('\n', f);
    }
    for (int i = 0; i < r->n_clips; i++) {
        const Rect *c = &r->clips[i];
        fputc('c', f);
        put_num(f, c->x0), put_num(f, c->y0), put_num(f, c->x1), put_num(f, c->y1);
        fputc('\n', f);
    }
    for (int i = 0; i < r->n_styles; i++)
        write_style(f, &r->styles[i]);
    for (int i = 0; i < r->n_entries; i++) {
        const GoldenEntry *e = &r->entries[i];
        double dx, dy;
        int n = e->text ? row_length(r, i, &dx, &dy) : 1;
        if (n > 1) {
            fprintf(f, "r %d %d", e->style, n);
            put_num(f, e->cx), put_num(f, e->cy);
            put_fine(f, dx, " "), put_fine(f, dy, " ");
            fputc(' ', f);
            for (int k = 0; k < n; k++) {
                if (k)
                    fputc('|', f);
                put_markup(f, e[k].text, 1);
            }
            i += n - 1;
        } else if (e->text) {
            fprintf(f, "t %d", e->style);
            put_num(f, e->cx), put_num(f, e->cy);
            fputc(' ', f);
            put_markup(f, e->text, 0);
        } else {
            fprintf(f, e->items == 1 ? "g %d %d" : "g %d %d/%d", e->style, e->points, e->items);
            put_num(f, e->cx), put_num(f, e->cy);
            put_length(f, e->length);
        }
        fputc('\n', f);
    }
}

int golden_record_is_line(const char *line)
{
    return !strncmp(line, "background ", 11) ||
           ((line[0] == 'c' || line[0] == 's' || line[0] == 'g' || line[0] == 't' ||
             line[0] == 'r') &&
            line[1] == ' ');
}

/* ---- parsing ------------------------------------------------------------------------------- */

static int fail(char *err, size_t errsz, const char *what)
{
    snprintf(err, errsz, "%s", what);
    return -EINVAL;
}

/* Read the next space-separated word of *s into w (at most n - 1 bytes). */
static int word(const char **s, char *w, size_t n)
{
    const char *p = *s;
    while (*p == ' ')
        p++;
    size_t k = 0;
    while (p[k] && p[k] != ' ')
        k++;
    if (k == 0 || k >= n)
        return -1;
    memcpy(w, p, k);
    w[k] = '\0';
    *s = p + k;
    return 0;
}

/* A number; `exact` keeps it as written (row steps), else it is rounded to 0.1. */
static int num_word(const char **s, float *v, int exact)
{
    char w[32], *end;
    if (word(s, w, sizeof w) < 0)
        return -1;
    double d = strtod(w, &end);
    if (*end || !isfinite(d) || fabs(d) > 1e7)
        return -1;
    *v = exact ? (float)d : q(d);
    return 0;
}

static int int_word(const char **s, int *v, int lo, int hi)
{
    char w[32], *end;
    if (word(s, w, sizeof w) < 0)
        return -1;
    long l = strtol(w, &end, 10);
    if (*end || l < lo || l > hi)
        return -1;
    *v = (int)l;
    return 0;
}

/* A colour: RRGGBB (opaque) or RRGGBBAA. */
static int hex_word(const char **s, uint32_t *v)
{
    char w[16], *end;
    if (word(s, w, sizeof w) < 0 || (strlen(w) != 8 && strlen(w) != 6) ||
        strspn(w, "0123456789abcdefABCDEF") != strlen(w))
        return -1;
    unsigned long l = strtoul(w, &end, 16);
    if (*end)
        return -1;
    *v = strlen(w) == 6 ? (uint32_t)(l << 8 | 0xff) : (uint32_t)l;
    return 0;
}

static int clip_word(const char **s, int *clip)
{
    char w[16];
    if (word(s, w, sizeof w) < 0)
        return -1;
    if (!strcmp(w, "-"))
        return *clip = -1, 0;
    const char *p = w;
    return int_word(&p, clip, 0, 1 << 20);
}

static int at_end(const char *s)
{
    while (*s == ' ')
        s++;
    return *s == '\0';
}

/* The dash word of a geometry style: "-" (solid) or "ON/OFF". */
static int dash_word(const char **s, GoldenStyle *st)
{
    char dash[40];
    if (word(s, dash, sizeof dash) < 0)
        return -1;
    if (!strcmp(dash, "-"))
        return 0;
    char *slash = strchr(dash, '/');
    if (!slash)
        return -1;
    *slash = '\0';
    const char *on = dash, *off = slash + 1;
    if (num_word(&on, &st->dash_on, 1) < 0 || num_word(&off, &st->dash_off, 1) < 0)
        return -1;
    st->dash_on = q2(st->dash_on), st->dash_off = q2(st->dash_off);
    return 0;
}

static int parse_style(GoldenRecord *r, const char *s, char *err, size_t errsz)
{
    GoldenStyle st = {0};
    char kind[16], role[16];
    if (word(&s, kind, sizeof kind) < 0 || word(&s, role, sizeof role) < 0 ||
        hex_word(&s, &st.rgba) < 0 || num_word(&s, &st.width, 1) < 0)
        return fail(err, errsz, "expected 's KIND ROLE COLOUR WIDTH ...'");
    int k = -1, ro = -1;
    for (int i = 0; i < N_KINDS; i++)
        k = strcmp(kind, KIND_WORDS[i]) ? k : i;
    for (int i = 0; i < ROLE_COUNT; i++)
        ro = strcmp(role, drawlist_role_name((DrawRole)i)) ? ro : i;
    if (k < 0 || ro < 0)
        return fail(err, errsz, "unknown kind or role in an 's' line");
    st.kind = (DrawKind)k;
    st.role = (DrawRole)ro;
    st.width = st.kind == DRAW_TEXT ? q(st.width) : q2(st.width);
    if (st.width < 0)
        return fail(err, errsz, "a negative width or size in an 's' line");
    st.clip = -1;
    if (st.kind == DRAW_TEXT) {
        if (int_word(&s, &st.font, 0, 255) < 0 || int_word(&s, &st.anchor, 0, 255) < 0 ||
            (!at_end(s) && num_word(&s, &st.angle, 0) < 0) ||
            (!at_end(s) && clip_word(&s, &st.clip) < 0))
            return fail(err, errsz, "expected 's text ROLE COLOUR SIZE FONT ANCHOR [ANGLE [CLIP]]'");
    } else if ((!at_end(s) && dash_word(&s, &st) < 0) ||
               (!at_end(s) && clip_word(&s, &st.clip) < 0) ||
               (st.kind == DRAW_DISC && st.width > 0 && hex_word(&s, &st.rgba2) < 0)) {
        return fail(err, errsz, "expected 's KIND ROLE COLOUR WIDTH DASH CLIP' (a disc with an "
                                "outline adds the outline's colour)");
    }
    if (!at_end(s))
        return fail(err, errsz, "text after the end of an 's' line");
    if (st.dash_on < 0 || st.dash_off < 0)
        return fail(err, errsz, "a negative dash length in an 's' line");
    if (st.clip >= r->n_clips)
        return fail(err, errsz, "a style names a clip that does not exist (clips come first)");
    return style_index_append(r, &st);
}

static int parse_clip(GoldenRecord *r, const char *s, char *err, size_t errsz)
{
    float v[4];
    for (int k = 0; k < 4; k++)
        if (num_word(&s, &v[k], 0) < 0)
            return fail(err, errsz, "expected 'c X0 Y0 X1 Y1'");
    if (!at_end(s))
        return fail(err, errsz, "expected 'c X0 Y0 X1 Y1'");
    Rect *grown = realloc(r->clips, (size_t)(r->n_clips + 1) * sizeof *grown);
    if (!grown)
        return -ENOMEM;
    r->clips = grown;
    r->clips[r->n_clips++] = (Rect){v[0], v[1], v[2], v[3]};
    return 0;
}

/* Undo put_markup's %XX escapes of s[0, n) into a new string. */
static char *unescape(const char *s, size_t n)
{
    char *out = malloc(n + 1), *o = out;
    if (!out)
        return NULL;
    for (size_t i = 0; i < n; i++) {
        unsigned v;
        if (s[i] == '%' && i + 2 < n && isxdigit((unsigned char)s[i + 1]) &&
            isxdigit((unsigned char)s[i + 2]) && sscanf(s + i + 1, "%2X", &v) == 1) {
            *o++ = (char)v;
            i += 2;
        } else {
            *o++ = s[i];
        }
    }
    *o = '\0';
    return out;
}

/* Whether `style` exists and is a text style (text 1) or a geometry one (text 0). */
static int style_fits(const GoldenRecord *r, int style, int text)
{
    return style < r->n_styles && (r->styles[style].kind == DRAW_TEXT) == text;
}

static int add_text(GoldenRecord *r, int style, float x, float y, const char *s, size_t n)
{
    GoldenEntry *e = add_entry(r);
    if (!e)
        return -ENOMEM;
    e->style = style;
    e->cx = q(x), e->cy = q(y);
    if (!(e->text = unescape(s, n))) {
        r->n_entries--;
        return -ENOMEM;
    }
    return 0;
}

static int parse_text(GoldenRecord *r, const char *s, int row, char *err, size_t errsz)
{
    int style, n = 1;
    float x, y, dx = 0, dy = 0;
    if (int_word(&s, &style, 0, 1 << 20) < 0 || (row && int_word(&s, &n, 2, 1 << 20) < 0) ||
        num_word(&s, &x, 0) < 0 || num_word(&s, &y, 0) < 0 ||
        (row && (num_word(&s, &dx, 1) < 0 || num_word(&s, &dy, 1) < 0)) || *s != ' ')
        return fail(err, errsz, row ? "expected 'r STYLE N X Y DX DY TEXT|TEXT|...'"
                                    : "expected 't STYLE X Y TEXT'");
    s++;
    if (!style_fits(r, style, 1))
        return fail(err, errsz, "a text names a style that does not exist or is not a text's");
    for (int k = 0; k < n; k++) {
        size_t len = row ? strcspn(s, "|") : strlen(s);
        if (row && (k < n - 1) != (s[len] == '|'))
            return fail(err, errsz, "an 'r' line's texts do not number N");
        int rc = add_text(r, style, (float)(x + k * (double)dx), (float)(y + k * (double)dy), s, len);
        if (rc < 0)
            return rc;
        s += len + (s[len] == '|');
    }
    return 0;
}

static int parse_geometry(GoldenRecord *r, const char *s, char *err, size_t errsz)
{
    GoldenEntry e = {0};
    char counts[40], *end;
    const char *bad = "expected 'g STYLE POINTS[/ITEMS] CX CY LENGTH'";
    if (int_word(&s, &e.style, 0, 1 << 20) < 0 || word(&s, counts, sizeof counts) < 0)
        return fail(err, errsz, bad);
    long pts = strtol(counts, &end, 10), items = 1;
    if (*end == '/')
        items = strtol(end + 1, &end, 10);
    if (*end || counts[0] == '-' || pts < 0 || pts > 1L << 30 || items < 1 || items > 1L << 30)
        return fail(err, errsz, bad);
    e.points = (int)pts, e.items = (int)items;
    if (!style_fits(r, e.style, 0))
        return fail(err, errsz, "a 'g' line names a style that does not exist or is a text's");
    if (num_word(&s, &e.cx, 0) < 0 || num_word(&s, &e.cy, 0) < 0 ||
        num_word(&s, &e.length, 0) < 0 || !at_end(s))
        return fail(err, errsz, bad);
    GoldenEntry *slot = add_entry(r);
    if (!slot)
        return -ENOMEM;
    *slot = e;
    return 0;
}

int golden_record_parse_line(GoldenRecord *r, const char *line, char *err, size_t errsz)
{
    if (!strncmp(line, "background ", 11)) {
        const char *s = line + 11;
        if (hex_word(&s, &r->background) < 0 || !at_end(s))
            return fail(err, errsz, "expected 'background COLOUR'");
        return 0;
    }
    if (!golden_record_is_line(line))
        return fail(err, errsz, "not a line of the figure's record");
    switch (line[0]) {
    case 'c':
        return parse_clip(r, line + 2, err, errsz);
    case 's':
        return parse_style(r, line + 2, err, errsz);
    case 'g':
        return parse_geometry(r, line + 2, err, errsz);
    default:
        return parse_text(r, line + 2, line[0] == 'r', err, errsz);
    }
}

int golden_record_validate(const GoldenRecord *r, char *err, size_t errsz)
{
    for (int i = 0; i < r->n_styles; i++)
        if (r->styles[i].clip >= r->n_clips)
            return fail(err, errsz, "a style names a clip that does not exist");
    for (int i = 0; i < r->n_entries; i++) {
        const GoldenEntry *e = &r->entries[i];
        if (e->style >= r->n_styles)
            return fail(err, errsz, "an item names a style that does not exist");
        if ((r->styles[e->style].kind == DRAW_TEXT) != (e->text != NULL))
            return fail(err, errsz, "a text line names a geometry style, or a 'g' line a text style");
    }
    return 0;
}

/* ---- the canonical record ------------------------------------------------------------------ */

int golden_record_copy(const GoldenRecord *from, GoldenRecord *to)
{
    golden_record_init(to, from->width, from->height);
    char *text = NULL, err[160];
    size_t n = 0;
    FILE *m = open_memstream(&text, &n);
    if (!m)
        return -ENOMEM;
    golden_record_write(m, from);
    if (fclose(m) != 0) {
        free(text);
        return -ENOMEM;
    }
    int rc = 0;
    for (char *line = text, *next; rc == 0 && line && *line; line = next) {
        next = strchr(line, '\n');
        if (next)
            *next++ = '\0';
        rc = golden_record_parse_line(to, line, err, sizeof err);
    }
    free(text);
    if (rc < 0)
        golden_record_free(to);
    return rc < 0 ? -ENOMEM : 0;
}

int golden_record_make(const DrawList *dl, GoldenRecord *r)
{
    GoldenRecord raw;
    int rc = make_raw(dl, &raw);
    if (rc < 0)
        return memset(r, 0, sizeof *r), rc;
    rc = golden_record_copy(&raw, r);
    golden_record_free(&raw);
    if (rc < 0)
        memset(r, 0, sizeof *r);
    return rc;
}
