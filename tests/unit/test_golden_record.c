/* test_golden_record.c - the renderer-independent record of golden baselines
 * (output/golden_record.h): made from a draw list built here by hand (texts unmeasured, font
 * NULL), written and parsed back line by line, rows of tick labels as one 'r' line, escapes,
 * the comparison's words for each kind of change and its tolerances, and malformed lines. */
#include "check.h"
#include "output/golden_record.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

#define FW 320
#define FH 200

static const Color WHITE = {1, 1, 1, 1};

/* 8-bit channels to a Color (exact: v / 255 packs back to v). */
static Color rgb(unsigned v)
{
    return (Color){(float)((v >> 16) & 255) / 255.0f, (float)((v >> 8) & 255) / 255.0f,
                   (float)(v & 255) / 255.0f, 1.0f};
}

/* What the test figure varies; zero is the reference. */
typedef struct Knobs {
    const char *title;  /* NULL: "Orbit" */
    double label_dx;    /* the free label moved (px) */
    double curve_dy;    /* the data curve moved (px) */
    float curve_width;  /* 0: 1.5 px */
    unsigned curve_rgb; /* 0: 0072b2 */
    int solid;          /* 1: the data curve not dashed (else 4/2) */
    int npts;           /* 0: 1000 points on the data curve */
    int drop_disc;      /* 1: no marker disc */
    int add_disc;       /* 1: a second, small disc */
} Knobs;

/* The test figure: a frame, three grid lines with a text among them, a row of five tick
 * labels, a dashed data curve (a sine period), an outlined marker disc, a label and a title. */
static void build(DrawList *dl, const Knobs *k)
{
    drawlist_init(dl, FW, FH, WHITE);
    int clip = drawlist_add_clip(dl, (Rect){20, 10, 300, 180});
    drawlist_set_role(dl, ROLE_FRAME);
    Vec2 frame[5] = {{20, 10}, {300, 10}, {300, 180}, {20, 180}, {20, 10}};
    drawlist_polyline(dl, frame, NULL, 5, (Stroke){.color = rgb(0x262626), .width = 1, .clip = -1});
    drawlist_set_role(dl, ROLE_GRID);
    for (int i = 0; i < 3; i++) {
        if (i == 2) {
            drawlist_set_role(dl, ROLE_LABEL);
            drawlist_text(dl, NULL, "between", (Vec2){170, 100}, 8, ANCHOR_LEFT, FONT_REGULAR, 0,
                          rgb(0x1a1a1a), -1);
            drawlist_set_role(dl, ROLE_GRID);
        }
        Vec2 g[2] = {{80.0f + 60 * i, 10}, {80.0f + 60 * i, 180}};
        drawlist_polyline(dl, g, NULL, 2, (Stroke){.color = rgb(0xe0e0e0), .width = 0.5f, .clip = -1});
    }
    drawlist_set_role(dl, ROLE_FRAME);
    for (int i = 0; i < 5; i++) {
        char s[8];
        snprintf(s, sizeof s, "%d", i);
        drawlist_text(dl, NULL, s, (Vec2){40.0f + 60 * i, 190}, 9, ANCHOR_HCENTER | ANCHOR_TOP,
                      FONT_REGULAR, 0, rgb(0x262626), -1);
    }
    drawlist_set_role(dl, ROLE_DATA);
    int n = k->npts > 0 ? k->npts : 1000;
    Vec2 *p = malloc((size_t)n * sizeof *p);
    for (int i = 0; p && i < n; i++) {
        double t = (double)i / (n - 1);
        p[i] = (Vec2){(float)(20 + 280 * t), (float)(95 + 60 * sin(2 * GEOM2D_PI * t) + k->curve_dy)};
    }
    if (p)
        drawlist_polyline(dl, p, NULL, n,
                          (Stroke){.color = rgb(k->curve_rgb ? k->curve_rgb : 0x0072b2),
                                   .width = k->curve_width > 0 ? k->curve_width : 1.5f,
                                   .dash_on = k->solid ? 0 : 4,
                                   .dash_off = k->solid ? 0 : 2,
                                   .clip = clip});
    free(p);
    drawlist_set_role(dl, ROLE_MARK);
    if (!k->drop_disc)
        drawlist_disc(dl, (Vec2){200, 100}, 5, rgb(0xd55e00), rgb(0x262626), 1, clip);
    if (k->add_disc)
        drawlist_disc(dl, (Vec2){100, 60}, 3, rgb(0x009e73), WHITE, 0, clip);
    drawlist_set_role(dl, ROLE_LABEL);
    drawlist_text(dl, NULL, "T = 1.00 yr", (Vec2){(float)(250 + k->label_dx), 30}, 10,
                  ANCHOR_LEFT | ANCHOR_BASELINE, FONT_REGULAR, 0, rgb(0x1a1a1a), -1);
    drawlist_set_role(dl, ROLE_TITLE);
    drawlist_text(dl, NULL, k->title ? k->title : "Orbit", (Vec2){160, 8}, 12,
                  ANCHOR_HCENTER | ANCHOR_TOP, FONT_BOLD, 0, rgb(0x1a1a1a), -1);
}

static int make(const Knobs *k, GoldenRecord *r)
{
    DrawList dl;
    build(&dl, k);
    int rc = golden_record_make(&dl, r);
    drawlist_free(&dl);
    return rc;
}

/* The record's lines as one string (caller frees). */
static char *write_text(const GoldenRecord *r)
{
    char *text = NULL;
    size_t n = 0;
    FILE *m = open_memstream(&text, &n);
    if (!m)
        return NULL;
    golden_record_write(m, r);
    fclose(m);
    return text;
}

/* Parse `text` line by line into `r` (size from w, h), then validate. Returns 0 or the first
 * error, with its message in err. As golden_load does, the caller sets the size and the
 * default background, white (a record of a white figure has no "background" line). */
static int parse_text(const char *text, int w, int h, GoldenRecord *r, char *err, size_t errsz)
{
    memset(r, 0, sizeof *r);
    r->width = w, r->height = h;
    r->background = 0xffffffffu;
    char *copy = strdup(text);
    int rc = copy ? 0 : -ENOMEM;
    for (char *line = copy, *next; rc == 0 && line && *line; line = next) {
        next = strchr(line, '\n');
        if (next)
            *next++ = '\0';
        rc = golden_record_parse_line(r, line, err, errsz);
    }
    free(copy);
    if (rc == 0)
        rc = golden_record_validate(r, err, errsz);
    return rc;
}

/* How many lines of `text` start with `prefix`. */
static int count_lines(const char *text, const char *prefix)
{
    int n = 0;
    for (const char *p = text; p && *p; p = strchr(p, '\n') ? strchr(p, '\n') + 1 : NULL)
        n += strncmp(p, prefix, strlen(prefix)) == 0;
    return n;
}

/* The first entry whose text is `s`, or -1. */
static int find_text(const GoldenRecord *r, const char *s)
{
    for (int i = 0; i < r->n_entries; i++)
        if (r->entries[i].text && strcmp(r->entries[i].text, s) == 0)
            return i;
    return -1;
}

/* The first geometry entry of kind k and role ro, or -1. */
static int find_geometry(const GoldenRecord *r, DrawKind k, DrawRole ro)
{
    for (int i = 0; i < r->n_entries; i++) {
        const GoldenStyle *s = &r->styles[r->entries[i].style];
        if (!r->entries[i].text && s->kind == k && s->role == ro)
            return i;
    }
    return -1;
}

/* ---- making ------------------------------------------------------------------------------- */

static void test_make(void)
{
    GoldenRecord r;
    int rc = make(&(Knobs){0}, &r);
    CHECK("record make", rc == 0);
    CHECK("record make: canvas and background",
          r.width == FW && r.height == FH && r.background == 0xffffffffu);
    CHECK("record make: the clip", r.n_clips == 1 && r.clips[0].x0 == 20 && r.clips[0].y0 == 10 &&
                                       r.clips[0].x1 == 300 && r.clips[0].y1 == 180);
    /* entries in draw order: frame, grid run, "between", 5 ticks, curve, disc, label, title */
    CHECK("record make: 12 entries", r.n_entries == 12);
    CHECK("record make: 8 styles (the five ticks share one)", r.n_styles == 8);
    int f = find_geometry(&r, DRAW_POLYLINE, ROLE_FRAME);
    /* the frame: 5 points, perimeter 2 (280 + 170) = 900, centroid the box's centre */
    CHECK("record make: frame polyline",
          f == 0 && r.entries[f].items == 1 && r.entries[f].points == 5 &&
              r.entries[f].length == 900 && r.entries[f].cx == 160 && r.entries[f].cy == 95);
    /* the three grid lines are one run although a text lies between the second and third:
     * 6 points, 3 x 170 px, centroid at the middle line */
    int g = find_geometry(&r, DRAW_POLYLINE, ROLE_GRID);
    CHECK("record make: grid lines are one run across a text",
          g == 1 && r.entries[g].items == 3 && r.entries[g].points == 6 &&
              r.entries[g].length == 510 && r.entries[g].cx == 140 && r.entries[g].cy == 95);
    CHECK("record make: the text between keeps its place", find_text(&r, "between") == 2);
    const GoldenStyle *gs = g >= 0 ? &r.styles[r.entries[g].style] : NULL;
    CHECK("record make: grid style", gs && gs->rgba == 0xe0e0e0ffu && gs->width == 0.5f &&
                                         gs->dash_on == 0 && gs->clip == -1);
    int c = find_geometry(&r, DRAW_POLYLINE, ROLE_DATA);
    const GoldenStyle *cs = c >= 0 ? &r.styles[r.entries[c].style] : NULL;
    CHECK("record make: data curve style", cs && cs->rgba == 0x0072b2ffu && cs->width == 1.5f &&
                                               cs->dash_on == 4 && cs->dash_off == 2 &&
                                               cs->clip == 0);
    /* a sine period over 280 px, amplitude 60, as 999 chords: 380.82 px (summed in Python
     * in double), so 381 once rounded (lengths of 100 px and more are kept to whole pixels);
     * centroid at the middle by symmetry */
    CHECK("record make: data curve run",
          c >= 0 && r.entries[c].points == 1000 && r.entries[c].items == 1 &&
              fabs(r.entries[c].cx - 160) < 0.05 && fabs(r.entries[c].cy - 95) < 0.05 &&
              fabs(r.entries[c].length - 381) < 0.01);
    printf("      data curve: length %.1f px\n", c >= 0 ? r.entries[c].length : -1.0);
    /* a disc counts one point; its length is its circumference 2 pi 5 = 31.4 */
    int d = find_geometry(&r, DRAW_DISC, ROLE_MARK);
    const GoldenStyle *ds = d >= 0 ? &r.styles[r.entries[d].style] : NULL;
    CHECK("record make: disc", d >= 0 && r.entries[d].points == 1 && r.entries[d].length == 31.4f &&
                                   r.entries[d].cx == 200 && r.entries[d].cy == 100);
    CHECK("record make: disc style with its outline",
          ds && ds->rgba == 0xd55e00ffu && ds->rgba2 == 0x262626ffu && ds->width == 1);
    int t = find_text(&r, "Orbit");
    const GoldenStyle *ts = t >= 0 ? &r.styles[r.entries[t].style] : NULL;
    CHECK("record make: title text", t == 11 && r.entries[t].cx == 160 && r.entries[t].cy == 8 &&
                                         ts->kind == DRAW_TEXT && ts->role == ROLE_TITLE &&
                                         ts->width == 12 && ts->font == FONT_BOLD &&
                                         ts->anchor == (ANCHOR_HCENTER | ANCHOR_TOP));
    int t3 = find_text(&r, "3");
    CHECK("record make: tick label anchor point", t3 >= 0 && r.entries[t3].cx == 220 &&
                                                      r.entries[t3].cy == 190);
    /* positions are rounded to 0.1 px, widths to 0.01 */
    DrawList dl;
    drawlist_init(&dl, 10, 10, WHITE);
    drawlist_text(&dl, NULL, "x", (Vec2){1.26f, 2.04f}, 9, 0, 0, 0, rgb(0), -1);
    Vec2 seg[2] = {{0, 0}, {3, 4}};
    drawlist_polyline(&dl, seg, NULL, 2, (Stroke){.color = rgb(0), .width = 1.234f, .clip = -1});
    GoldenRecord q;
    rc = golden_record_make(&dl, &q);
    CHECK("record make: positions rounded to 0.1 px, widths to 0.01",
          rc == 0 && q.n_entries == 2 && fabsf(q.entries[0].cx - 1.3f) < 1e-6f &&
              fabsf(q.entries[0].cy - 2.0f) < 1e-6f && fabsf(q.styles[1].width - 1.23f) < 1e-6f &&
              q.entries[1].length == 5);
    golden_record_free(&q);
    drawlist_free(&dl);

    /* the other kinds: a polygon's length closes it, an arrow's adds its head at the tip, a
     * fading polyline's segments are weighted by their mean alpha, a turned text keeps its
     * angle */
    drawlist_init(&dl, 100, 100, WHITE);
    Vec2 tri[3] = {{0, 0}, {3, 0}, {3, 4}};
    drawlist_polygon(&dl, tri, 3, rgb(0x00ff00), -1);
    drawlist_arrow(&dl, (Vec2){0, 0}, (Vec2){30, 40}, 9, (Stroke){.color = rgb(0), .width = 1, .clip = -1});
    Vec2 fade[2] = {{0, 0}, {10, 0}};
    const float al[2] = {0, 1};
    drawlist_polyline(&dl, fade, al, 2, (Stroke){.color = rgb(0), .width = 2, .clip = -1});
    drawlist_text(&dl, NULL, "y", (Vec2){5, 50}, 9, ANCHOR_HCENTER | ANCHOR_BOTTOM, 0, 90,
                  rgb(0), -1);
    rc = golden_record_make(&dl, &q);
    /* triangle: edges 3, 4, 5 with midpoints (1.5, 0), (3, 2), (1.5, 2): centroid
     * (24 / 12, 18 / 12) = (2, 1.5); arrow: shaft 50 at (15, 20) and head 9 at (30, 40):
     * (1020 / 59, 1360 / 59) = (17.29, 23.05) -> (17.3, 23.1), length 59; fade: 0.5 x 10 */
    const GoldenEntry *e = q.entries;
    CHECK("record make: polygon closed",
          rc == 0 && q.n_entries == 4 && e[0].points == 3 && e[0].length == 12 && e[0].cx == 2 &&
              e[0].cy == 1.5f && q.styles[0].kind == DRAW_POLYGON);
    CHECK("record make: arrow with its head",
          rc == 0 && e[1].points == 2 && e[1].length == 59 && fabsf(e[1].cx - 17.3f) < 1e-5f &&
              fabsf(e[1].cy - 23.1f) < 1e-5f && q.styles[1].kind == DRAW_ARROW);
    CHECK("record make: alpha-weighted length", rc == 0 && e[2].length == 5 && e[2].cx == 5);
    CHECK("record make: turned text", rc == 0 && q.styles[3].angle == 90 &&
                                          q.styles[3].anchor == (ANCHOR_HCENTER | ANCHOR_BOTTOM));
    char *qt = rc == 0 ? write_text(&q) : NULL;
    CHECK("record lines of a polygon, an arrow and a turned text",
          qt && strstr(qt, "s fill other 00ff00 0\n") && strstr(qt, "s arrow other 000000 1\n") &&
              strstr(qt, "s text other 000000 9 0 13 90\n") && strstr(qt, "g 1 2 17.3 23.1 59\n"));
    free(qt);
    golden_record_free(&q);
    drawlist_free(&dl);
    golden_record_free(&r);
    CHECK("record free zeroes", r.entries == NULL && r.n_entries == 0 && r.styles == NULL);
    golden_record_free(&r);
    CHECK("record kind names", !strcmp(golden_record_kind_name(DRAW_POLYLINE), "line") &&
                                   !strcmp(golden_record_kind_name(DRAW_POLYGON), "fill") &&
                                   !strcmp(golden_record_kind_name(DRAW_DISC), "disc") &&
                                   !strcmp(golden_record_kind_name(DRAW_ARROW), "arrow") &&
                                   !strcmp(golden_record_kind_name(DRAW_TEXT), "text"));
}

/* ---- writing and parsing ------------------------------------------------------------------ */

static int records_identical(const GoldenRecord *a, const GoldenRecord *b)
{
    if (a->width != b->width || a->height != b->height || a->background != b->background ||
        a->n_clips != b->n_clips || a->n_styles != b->n_styles || a->n_entries != b->n_entries)
        return 0;
    for (int i = 0; i < a->n_clips; i++)
        if (memcmp(&a->clips[i], &b->clips[i], sizeof a->clips[i]))
            return 0;
    for (int i = 0; i < a->n_styles; i++) {
        const GoldenStyle *s = &a->styles[i], *t = &b->styles[i];
        if (s->kind != t->kind || s->role != t->role || s->rgba != t->rgba ||
            s->rgba2 != t->rgba2 || s->width != t->width || s->dash_on != t->dash_on ||
            s->dash_off != t->dash_off || s->font != t->font || s->anchor != t->anchor ||
            s->angle != t->angle || s->clip != t->clip)
            return 0;
    }
    for (int i = 0; i < a->n_entries; i++) {
        const GoldenEntry *e = &a->entries[i], *f = &b->entries[i];
        if (e->style != f->style || e->items != f->items || e->points != f->points ||
            e->cx != f->cx || e->cy != f->cy || e->length != f->length || !e->text != !f->text ||
            (e->text && strcmp(e->text, f->text)))
            return 0;
    }
    return 1;
}

static void test_write_parse(void)
{
    GoldenRecord r, p;
    char err[200] = "";
    make(&(Knobs){0}, &r);
    char *text = write_text(&r);
    printf("      record of the test figure:\n%s", text ? text : "(none)\n");
    int rc = text ? parse_text(text, FW, FH, &p, err, sizeof err) : -ENOMEM;
    if (!CHECK("record write then parse", rc == 0))
        printf("      %s\n", err);
    GoldenRecordDiff d;
    rc = golden_record_compare(&r, &p, &d);
    CHECK("record parsed back compares equal", rc == 0 && d.n == 0);
    CHECK("record parsed back is identical field by field", records_identical(&r, &p));
    char *again = write_text(&p);
    CHECK("record write is stable (parse + write gives the same text)",
          text && again && strcmp(text, again) == 0);
    CHECK("record lines: white needs no background line; a clip, 8 styles, geometry, texts",
          text && count_lines(text, "background") == 0 && count_lines(text, "c ") == 1 &&
              count_lines(text, "s ") == 8 && count_lines(text, "g ") == 4);
    CHECK("record lines: the disc style carries its outline colour",
          text && strstr(text, "s disc mark d55e00 1 - 0 262626\n"));
    CHECK("record lines: the dashed data style", text && strstr(text, "s line data 0072b2 1.5 4/2 0\n"));
    CHECK("record lines: the grid run says its item count", text && strstr(text, "g 1 6/3 140 95 510\n"));
    /* another background is written, a translucent one with its alpha */
    GoldenRecord tr = {0};
    tr.width = 4, tr.height = 4, tr.background = 0x11223344u;
    char *tt = write_text(&tr);
    GoldenRecord tp;
    rc = tt ? parse_text(tt, 4, 4, &tp, err, sizeof err) : -ENOMEM;
    CHECK("record background with alpha round-trips",
          tt && !strcmp(tt, "background 11223344\n") && rc == 0 && tp.background == 0x11223344u);
    golden_record_free(&tp);
    free(tt);
    tr.background = 0x202020ffu;
    tt = write_text(&tr);
    rc = tt ? parse_text(tt, 4, 4, &tp, err, sizeof err) : -ENOMEM;
    CHECK("record opaque background written RRGGBB",
          tt && !strcmp(tt, "background 202020\n") && rc == 0 && tp.background == 0x202020ffu);
    golden_record_free(&tp);
    free(tt);
    free(again);
    free(text);
    golden_record_free(&p);
    golden_record_free(&r);
}

/* Evenly spaced texts of one style are one 'r' line; an uneven one ends the row. */
static void test_rows(void)
{
    GoldenRecord r, p;
    char err[200] = "";
    make(&(Knobs){0}, &r);
    char *text = write_text(&r);
    /* the tick labels' style is the fourth made (frame, grid, "between", ticks): index 3 */
    CHECK("record row: five tick labels are one 'r' line",
          text && strstr(text, "\nr 3 5 40 190 60 0 0|1|2|3|4\n") &&
              count_lines(text, "r ") == 1 && count_lines(text, "t ") == 3);
    int rc = text ? parse_text(text, FW, FH, &p, err, sizeof err) : -ENOMEM;
    int same = rc == 0;
    for (int i = 0; same && i < 5; i++) {
        char s[4];
        snprintf(s, sizeof s, "%d", i);
        int k = find_text(&p, s);
        same = k == 3 + i && p.entries[k].cx == 40 + 60 * i && p.entries[k].cy == 190 &&
               p.entries[k].style == 3;
    }
    CHECK("record row parses back to the same five texts and places", same);
    golden_record_free(&p);
    free(text);
    golden_record_free(&r);

    /* 4 texts of one style: the first three evenly spaced (step 10.25, rows keep 0.01), the
     * fourth 1 px off; then two texts (too few for a row) */
    DrawList dl;
    drawlist_init(&dl, 100, 50, WHITE);
    const float xs[4] = {5, 15.25f, 25.5f, 36.75f};
    const char *ts[4] = {"a", "b", "c", "d"};
    for (int i = 0; i < 4; i++)
        drawlist_text(&dl, NULL, ts[i], (Vec2){xs[i], 40}, 9, 0, 0, 0, rgb(0), -1);
    drawlist_text(&dl, NULL, "e", (Vec2){60, 20}, 7, 0, 0, 0, rgb(0), -1);
    drawlist_text(&dl, NULL, "f", (Vec2){70, 20}, 7, 0, 0, 0, rgb(0), -1);
    rc = golden_record_make(&dl, &r);
    text = rc == 0 ? write_text(&r) : NULL;
    /* 15.25 and 25.5 are rounded to 15.3 and 25.5 by the record: the step written is
     * (25.5 - 5) / 2 = 10.25, and 5 + 10.25 = 15.25 is within 0.15 of 15.3 */
    CHECK("record row: an uneven fourth text ends the row",
          text && strstr(text, "r 0 3 5 40 10.25 0 a|b|c\nt 0 36.8 40 d\n") &&
              strstr(text, "t 1 60 20 e\nt 1 70 20 f\n"));
    rc = text ? parse_text(text, 100, 50, &p, err, sizeof err) : -ENOMEM;
    GoldenRecordDiff d;
    CHECK("record uneven row round-trips within tolerance",
          rc == 0 && golden_record_compare(&r, &p, &d) == 0 && d.n == 0 && p.n_entries == 6 &&
              !strcmp(p.entries[2].text, "c") && fabsf(p.entries[1].cx - 15.3f) < 0.06f);
    golden_record_free(&p);
    free(text);
    golden_record_free(&r);
    drawlist_free(&dl);
}

/* '%', '|' and control characters are escaped %XX and come back. */
static void test_escapes(void)
{
    const char *row[4] = {"50%", "a|b", "tab\there", "nl\nend\x7f"};
    /* the single texts are unevenly spaced (y 10, 23, 62), so they are 't' lines */
    const char *single[3] = {"100%|x", "\x01\x1f%41", " lead and trail "};
    DrawList dl;
    drawlist_init(&dl, 100, 100, WHITE);
    for (int i = 0; i < 4; i++)
        drawlist_text(&dl, NULL, row[i], (Vec2){10.0f + 20 * i, 90}, 9, 0, 0, 0, rgb(0), -1);
    for (int i = 0; i < 3; i++)
        drawlist_text(&dl, NULL, single[i], (Vec2){10, 10.0f + 13 * i * i}, 8, 0, 0, 0, rgb(0), -1);
    GoldenRecord r, p;
    char err[200] = "";
    int rc = golden_record_make(&dl, &r);
    char *text = rc == 0 ? write_text(&r) : NULL;
    CHECK("record escapes in a row: '%' '|' TAB LF DEL",
          text && strstr(text, "r 0 4 10 90 20 0 50%25|a%7Cb|tab%09here|nl%0Aend%7F\n"));
    /* in a 't' line '|' needs no escape; the texts' spaces stay as they are */
    CHECK("record escapes in a text line",
          text && strstr(text, "t 1 10 10 100%25|x\n") && strstr(text, "t 1 10 23 %01%1F%2541\n") &&
              strstr(text, "t 1 10 62  lead and trail \n"));
    int clean = text != NULL;
    for (const char *s = text; clean && *s; s++)
        clean = *s == '\n' || ((unsigned char)*s >= 0x20 && *s != 0x7f);
    CHECK("record lines hold no control characters", clean);
    rc = text ? parse_text(text, 100, 100, &p, err, sizeof err) : -ENOMEM;
    int same = rc == 0 && p.n_entries == 7;
    for (int i = 0; same && i < 4; i++)
        same = !strcmp(p.entries[i].text, row[i]);
    for (int i = 0; same && i < 3; i++)
        same = !strcmp(p.entries[4 + i].text, single[i]);
    if (!CHECK("record escaped texts round-trip", same))
        printf("      rc %d %s\n", rc, err);
    golden_record_free(&p);
    free(text);
    golden_record_free(&r);
    drawlist_free(&dl);
}

/* ---- comparing ---------------------------------------------------------------------------- */

/* Compare the reference figure with variant k; check that there are `want_n` differences and
 * that the first says `want` (NULL: no words needed). */
static void check_diff(const char *name, const Knobs *k, int want_n, const char *want)
{
    GoldenRecord a, b;
    GoldenRecordDiff d = {0};
    int rc = make(&(Knobs){0}, &a);
    if (rc == 0)
        rc = make(k, &b);
    if (rc == 0)
        rc = golden_record_compare(&a, &b, &d);
    int ok = rc == 0 && d.n == want_n && (!want || (d.n > 0 && strstr(d.said[0], want)));
    if (!CHECK(name, ok) || d.n > 0)
        for (int i = 0; i < d.n && i < GOLDEN_RECORD_MAX_SAID; i++)
            printf("      said: %s\n", d.said[i]);
    golden_record_free(&a);
    golden_record_free(&b);
}

static void test_compare(void)
{
    check_diff("record compare: same figure, no difference", &(Knobs){0}, 0, NULL);
    check_diff("record compare: changed text 'became'", &(Knobs){.title = "Orbits"}, 1,
               "title text 'Orbit' became 'Orbits'");
    check_diff("record compare: text moved 3 px", &(Knobs){.label_dx = 3}, 1,
               "label text 'T = 1.00 yr': moved by (+3.0, +0.0) px");
    check_diff("record compare: width change", &(Knobs){.curve_width = 2}, 1,
               "data line 0072b2ff: width 1.5 -> 2 px");
    check_diff("record compare: colour change", &(Knobs){.curve_rgb = 0xd55e00}, 1,
               "data line 0072b2ff: colour 0072b2ff -> d55e00ff");
    check_diff("record compare: removed item is gone", &(Knobs){.drop_disc = 1}, 1,
               "mark disc d55e00ff is gone (1 item, 1 points)");
    check_diff("record compare: added item is new", &(Knobs){.add_disc = 1}, 1,
               "new mark disc 009e73ff");
    check_diff("record compare: dash removed", &(Knobs){.solid = 1}, 1,
               "data line 0072b2ff: dash 4/2 -> solid");
    check_diff("record compare: geometry moved 3 px", &(Knobs){.curve_dy = 3}, 1,
               "data line 0072b2ff: centroid moved by (+0.0, +3.0) px");
    /* within tolerance: 0.3 px moves (GOLDEN_RECORD_POS_TOL 1 px); 1 point in 1000
     * (GOLDEN_RECORD_COUNT_REL 0.005: 5 points allowed); a 0.01 px width (WIDTH_TOL 0.02) */
    check_diff("record compare: text moved 0.3 px passes", &(Knobs){.label_dx = 0.3}, 0, NULL);
    check_diff("record compare: geometry moved 0.3 px passes", &(Knobs){.curve_dy = 0.3}, 0, NULL);
    check_diff("record compare: 1001 points for 1000 passes", &(Knobs){.npts = 1001}, 0, NULL);
    check_diff("record compare: 999 points for 1000 passes", &(Knobs){.npts = 999}, 0, NULL);
    check_diff("record compare: width 1.51 for 1.5 passes", &(Knobs){.curve_width = 1.51f}, 0, NULL);
    /* beyond: 1 % more points, and a width 0.25 px wider */
    check_diff("record compare: 1010 points for 1000 fails", &(Knobs){.npts = 1010}, 1,
               "points 1000 -> 1010");
    check_diff("record compare: width 1.75 for 1.5 fails", &(Knobs){.curve_width = 1.75f}, 1,
               "width 1.5 -> 1.75 px");
    /* several changes are all counted */
    check_diff("record compare: three changes counted",
               &(Knobs){.title = "Other", .drop_disc = 1, .curve_width = 3}, 3, NULL);

    /* canvas and background */
    GoldenRecord a, b;
    GoldenRecordDiff d;
    make(&(Knobs){0}, &a);
    make(&(Knobs){0}, &b);
    b.background = 0xfefefeffu;
    golden_record_compare(&a, &b, &d);
    CHECK("record compare: background change",
          d.n == 1 && strstr(d.said[0], "background ffffffff -> fefefeff"));
    b.background = a.background;
    b.width = 321;
    golden_record_compare(&a, &b, &d);
    CHECK("record compare: canvas change", d.n == 1 && strstr(d.said[0], "canvas 320x200 -> 321x200"));
    golden_record_free(&a);
    golden_record_free(&b);

    /* at most GOLDEN_RECORD_MAX_SAID are said, all are counted */
    DrawList x, y;
    drawlist_init(&x, 50, 50, WHITE);
    drawlist_init(&y, 50, 50, WHITE);
    for (int i = 0; i < 10; i++) {
        char s[8];
        snprintf(s, sizeof s, "n%d", i);
        drawlist_text(&y, NULL, s, (Vec2){5, 4.0f * i}, 9, 0, 0, 0, rgb(0), -1);
    }
    golden_record_make(&x, &a);
    golden_record_make(&y, &b);
    golden_record_compare(&a, &b, &d);
    CHECK("record compare: ten new texts counted, six said",
          d.n == 10 && strstr(d.said[0], "new other text 'n0'") &&
              strstr(d.said[GOLDEN_RECORD_MAX_SAID - 1], "'n5'"));
    golden_record_free(&a);
    golden_record_free(&b);
    drawlist_free(&x);
    drawlist_free(&y);
}

/* ---- malformed lines ---------------------------------------------------------------------- */

/* Parse `line` into a record that already holds `setup` (lines separated by '\n'); the line
 * must be refused with -EINVAL and a message. */
static void check_bad_line(const char *name, const char *setup, const char *line)
{
    GoldenRecord r;
    char err[200] = "";
    int rc = parse_text(setup, 10, 10, &r, err, sizeof err);
    char e2[200] = "";
    int bad = rc == 0 ? golden_record_parse_line(&r, line, e2, sizeof e2) : rc;
    if (!CHECK(name, rc == 0 && bad == -EINVAL && e2[0]))
        printf("      setup rc %d (%s), line rc %d\n", rc, err, bad);
    golden_record_free(&r);
}

/* The record is refused: on the line that names an index that does not exist yet, or by
 * golden_record_validate. */
static void check_invalid(const char *name, const char *text)
{
    GoldenRecord r = {0};
    char err[200] = "";
    int rc = 0;
    char *copy = strdup(text);
    for (char *line = copy, *next; rc == 0 && line && *line; line = next) {
        next = strchr(line, '\n');
        if (next)
            *next++ = '\0';
        rc = golden_record_parse_line(&r, line, err, sizeof err);
    }
    free(copy);
    int v = rc == 0 ? golden_record_validate(&r, err, sizeof err) : rc;
    if (!CHECK(name, v == -EINVAL && err[0]))
        printf("      parse rc %d validate %d: %s\n", rc, v, err);
    else
        printf("      (%s)\n", err);
    golden_record_free(&r);
}

static void test_malformed(void)
{
    const char *styles = "background ffffff\nc 0 0 10 10\ns line data 0072b2 1.5 - 0\n"
                         "s text label 1a1a1a 9 0 5 0 -\n";
    GoldenRecord r;
    char err[200];
    CHECK("record setup lines parse", parse_text(styles, 10, 10, &r, err, sizeof err) == 0 &&
                                          r.n_styles == 2 && r.n_clips == 1);
    golden_record_free(&r);
    check_bad_line("record bad colour: non-hex", "", "background 00zz00");
    check_bad_line("record bad colour: 5 digits", "", "background fffff");
    check_bad_line("record bad colour: signed", "", "background -fffff");
    check_bad_line("record bad colour in a style", "", "s line data 0072b 1.5 - -");
    check_bad_line("record bad outline colour of a disc", "", "s disc mark d55e00 1 - - 2626");
    check_bad_line("record unknown kind", "", "s blob data 0072b2 1.5 - -");
    check_bad_line("record unknown role", "", "s line nobody 0072b2 1.5 - -");
    check_bad_line("record unknown line", "", "x 1 2 3");
    check_bad_line("record bad dash", "", "s line data 0072b2 1.5 4-2 -");
    check_bad_line("record style: field missing", "", "s line data 0072b2");
    check_bad_line("record disc with an outline: its colour missing", "", "s disc mark d55e00 1 - -");
    check_bad_line("record style: field too many", "", "s line data 0072b2 1.5 - - 7");
    check_bad_line("record text style: field missing", "", "s text label 1a1a1a 9 0");
    check_bad_line("record text style: field too many", "", "s text label 1a1a1a 9 0 5 0 - 1");
    check_bad_line("record clip: 3 fields", "", "c 1 2 3");
    check_bad_line("record clip: 5 fields", "", "c 1 2 3 4 5");
    check_bad_line("record geometry: field missing", styles, "g 0 5 1 2");
    check_bad_line("record geometry: field too many", styles, "g 0 5 1 2 3 4");
    check_bad_line("record geometry: bad counts", styles, "g 0 5/0 1 2 3");
    check_bad_line("record geometry: negative points", styles, "g 0 -5 1 2 3");
    check_bad_line("record geometry: not a number", styles, "g 0 5 1 y 3");
    check_bad_line("record text: no text", styles, "t 1 2 3");
    check_bad_line("record row: fewer texts than N", styles, "r 1 3 1 2 3 0 a|b");
    check_bad_line("record row: more texts than N", styles, "r 1 2 1 2 3 0 a|b|c");
    check_bad_line("record background: extra field", "", "background ffffff 1");
    check_invalid("record validate: style index out of range", "s line data 0072b2 1 - -\ng 1 2 0 0 1\n");
    check_invalid("record validate: text style index out of range",
                  "s text label 1a1a1a 9 0 5 0 -\nt 3 1 1 x\n");
    check_invalid("record validate: clip index out of range", "c 0 0 1 1\ns line data 0072b2 1 - 1\n");
    check_invalid("record validate: a text on a geometry style", "s line data 0072b2 1 - -\nt 0 1 1 x\n");
    check_invalid("record validate: geometry on a text style",
                  "s text label 1a1a1a 9 0 5 0 -\ng 0 2 0 0 1\n");
    CHECK("record is_line", golden_record_is_line("background ffffff") &&
                                golden_record_is_line("g 0 1 2 3 4") &&
                                golden_record_is_line("r 0 3 1 1 1 0 a|b|c") &&
                                !golden_record_is_line("sig 32 2 2 5") &&
                                !golden_record_is_line("scene x") &&
                                !golden_record_is_line("exact 1 2 x") &&
                                !golden_record_is_line("end"));
}

int main(void)
{
    test_make();
    test_write_parse();
    test_rows();
    test_escapes();
    test_compare();
    test_malformed();
    return check_exit();
}
