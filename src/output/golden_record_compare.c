/* golden_record_compare.c - golden_record_compare: align two records of a figure and say in
 * words what changed (see golden_record.h). */
#include "output/golden_record.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Append one finding to d (counted always, said while there is room). */
static void say(GoldenRecordDiff *d, const char *fmt, ...)
{
    if (d->n < GOLDEN_RECORD_MAX_SAID) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(d->said[d->n], sizeof d->said[0], fmt, ap);
        va_end(ap);
    }
    d->n++;
}

/* A short name of an entry for messages: "text 'T = 1.00 yr'" or "data polyline 0072b2ff". */
static void entry_name(const GoldenRecord *r, const GoldenEntry *e, char *buf, size_t n)
{
    const GoldenStyle *s = &r->styles[e->style];
    if (e->text) {
        int len = (int)strlen(e->text);
        snprintf(buf, n, "%s text '%.*s%s'", drawlist_role_name(s->role), len > 48 ? 45 : len,
                 e->text, len > 48 ? "..." : "");
    } else {
        snprintf(buf, n, "%s %s %08x", drawlist_role_name(s->role), golden_record_kind_name(s->kind),
                 (unsigned)s->rgba);
    }
}

/* Whether two entries are the same element (the alignment's key): text or geometry, kind and
 * role, and for texts the markup. */
static int same_element(const GoldenRecord *a, const GoldenEntry *ea, const GoldenRecord *b,
                        const GoldenEntry *eb)
{
    const GoldenStyle *sa = &a->styles[ea->style], *sb = &b->styles[eb->style];
    if (sa->kind != sb->kind || sa->role != sb->role || (!ea->text) != (!eb->text))
        return 0;
    return !ea->text || !strcmp(ea->text, eb->text);
}

/* A growing " field a -> b" list for one entry's message. */
typedef struct Changes {
    char buf[160];
    size_t len;
} Changes;

static void change(Changes *c, const char *fmt, ...)
{
    if (c->len >= sizeof c->buf - 1)
        return;
    if (c->len)
        c->buf[c->len++] = ';', c->buf[c->len] = '\0';
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(c->buf + c->len, sizeof c->buf - c->len, fmt, ap);
    va_end(ap);
    c->len = n < 0 ? c->len : c->len + (size_t)n >= sizeof c->buf ? sizeof c->buf - 1
                                                                  : c->len + (size_t)n;
}

static int differs(double a, double b, double tol)
{
    return fabs(a - b) > tol + 1e-6;
}

static void dash_text(const GoldenStyle *s, char *buf, size_t n)
{
    if (s->dash_on > 0 || s->dash_off > 0)
        snprintf(buf, n, "%g/%g", s->dash_on, s->dash_off);
    else
        snprintf(buf, n, "solid");
}

/* Compare the styles of two matched entries. */
static void compare_styles(const GoldenRecord *a, const GoldenStyle *sa, const GoldenRecord *b,
                           const GoldenStyle *sb, Changes *c)
{
    if (sa->rgba != sb->rgba)
        change(c, " colour %08x -> %08x", (unsigned)sa->rgba, (unsigned)sb->rgba);
    if (sa->rgba2 != sb->rgba2)
        change(c, " outline %08x -> %08x", (unsigned)sa->rgba2, (unsigned)sb->rgba2);
    if (differs(sa->width, sb->width,
                sa->kind == DRAW_TEXT ? GOLDEN_RECORD_SIZE_TOL : GOLDEN_RECORD_WIDTH_TOL))
        change(c, " %s %g -> %g px", sa->kind == DRAW_TEXT ? "size" : "width", sa->width,
               sb->width);
    if (differs(sa->dash_on, sb->dash_on, GOLDEN_RECORD_WIDTH_TOL) ||
        differs(sa->dash_off, sb->dash_off, GOLDEN_RECORD_WIDTH_TOL)) {
        char da[32], db[32];
        dash_text(sa, da, sizeof da), dash_text(sb, db, sizeof db);
        change(c, " dash %s -> %s", da, db);
    }
    if (sa->font != sb->font)
        change(c, " font %d -> %d", sa->font, sb->font);
    if (sa->anchor != sb->anchor)
        change(c, " anchor %d -> %d", sa->anchor, sb->anchor);
    if (differs(sa->angle, sb->angle, 0.05))
        change(c, " angle %g -> %g deg", sa->angle, sb->angle);
    if ((sa->clip < 0) != (sb->clip < 0)) {
        change(c, sa->clip < 0 ? " now clipped" : " no longer clipped");
    } else if (sa->clip >= 0) {
        const Rect *ra = &a->clips[sa->clip], *rb = &b->clips[sb->clip];
        if (differs(ra->x0, rb->x0, GOLDEN_RECORD_POS_TOL) ||
            differs(ra->y0, rb->y0, GOLDEN_RECORD_POS_TOL) ||
            differs(ra->x1, rb->x1, GOLDEN_RECORD_POS_TOL) ||
            differs(ra->y1, rb->y1, GOLDEN_RECORD_POS_TOL))
            change(c, " clip (%g %g %g %g) -> (%g %g %g %g)", ra->x0, ra->y0, ra->x1, ra->y1,
                   rb->x0, rb->y0, rb->x1, rb->y1);
    }
}

/* Compare the geometry or position of two matched entries. */
static void compare_places(const GoldenEntry *ea, const GoldenEntry *eb, Changes *c)
{
    if (ea->text) {
        if (differs(ea->cx, eb->cx, GOLDEN_RECORD_POS_TOL) ||
            differs(ea->cy, eb->cy, GOLDEN_RECORD_POS_TOL))
            change(c, " moved by (%+.1f, %+.1f) px", eb->cx - ea->cx, eb->cy - ea->cy);
        return;
    }
    if (ea->items != eb->items)
        change(c, " items %d -> %d", ea->items, eb->items);
    double ptol = fmax(1.0, GOLDEN_RECORD_COUNT_REL * ea->points);
    if (differs(ea->points, eb->points, ptol))
        change(c, " points %d -> %d", ea->points, eb->points);
    if (differs(ea->cx, eb->cx, GOLDEN_RECORD_POS_TOL) ||
        differs(ea->cy, eb->cy, GOLDEN_RECORD_POS_TOL))
        change(c, " centroid moved by (%+.1f, %+.1f) px", eb->cx - ea->cx, eb->cy - ea->cy);
    double ltol = fmax(GOLDEN_RECORD_POS_TOL, GOLDEN_RECORD_LEN_REL * ea->length);
    if (differs(ea->length, eb->length, ltol))
        change(c, " length %g -> %g px", ea->length, eb->length);
}

static void compare_matched(const GoldenRecord *a, const GoldenEntry *ea, const GoldenRecord *b,
                            const GoldenEntry *eb, GoldenRecordDiff *d)
{
    Changes c = {{0}, 0};
    compare_styles(a, &a->styles[ea->style], b, &b->styles[eb->style], &c);
    compare_places(ea, eb, &c);
    if (c.len) {
        char name[96];
        entry_name(a, ea, name, sizeof name);
        say(d, "%s:%s", name, c.buf);
    }
}

/* Say what happened to the unmatched entries want[i0, i1) and got[j0, j1), which lie between
 * the same two matched ones: texts of one role pair up in order as "became"; the rest are
 * gone or new. */
static void report_gap(const GoldenRecord *a, int i0, int i1, const GoldenRecord *b, int j0,
                       int j1, GoldenRecordDiff *d)
{
    char na[96], nb[96];
    int j = j0;
    for (int i = i0; i < i1; i++) {
        const GoldenEntry *ea = &a->entries[i];
        int paired = 0;
        if (ea->text && j < j1 && b->entries[j].text &&
            a->styles[ea->style].role == b->styles[b->entries[j].style].role) {
            Changes c = {{0}, 0};
            compare_styles(a, &a->styles[ea->style], b, &b->styles[b->entries[j].style], &c);
            compare_places(ea, &b->entries[j], &c);
            say(d, "%s text '%s' became '%s'%s%s", drawlist_role_name(a->styles[ea->style].role),
                ea->text, b->entries[j].text, c.len ? ":" : "", c.buf);
            j++, paired = 1;
        }
        if (!paired) {
            entry_name(a, ea, na, sizeof na);
            if (ea->text)
                say(d, "%s is gone", na);
            else
                say(d, "%s is gone (%d item%s, %d points)", na, ea->items, ea->items == 1 ? "" : "s",
                    ea->points);
        }
    }
    for (; j < j1; j++) {
        entry_name(b, &b->entries[j], nb, sizeof nb);
        say(d, "new %s", nb);
    }
}

int golden_record_compare(const GoldenRecord *want, const GoldenRecord *got, GoldenRecordDiff *d)
{
    memset(d, 0, sizeof *d);
    if (want->width != got->width || want->height != got->height) {
        say(d, "canvas %dx%d -> %dx%d", want->width, want->height, got->width, got->height);
        return 0;
    }
    if (want->background != got->background)
        say(d, "background %08x -> %08x", (unsigned)want->background, (unsigned)got->background);
    int n = want->n_entries, m = got->n_entries;
    /* lcs[i][j]: the longest common subsequence of want[i..] and got[j..] */
    size_t w = (size_t)m + 1;
    int *lcs = calloc(((size_t)n + 1) * w, sizeof *lcs);
    if (!lcs)
        return -ENOMEM;
    for (int i = n - 1; i >= 0; i--)
        for (int j = m - 1; j >= 0; j--)
            lcs[i * w + j] = same_element(want, &want->entries[i], got, &got->entries[j])
                                 ? lcs[(i + 1) * w + j + 1] + 1
                                 : lcs[(i + 1) * w + j] > lcs[i * w + j + 1] ? lcs[(i + 1) * w + j]
                                                                            : lcs[i * w + j + 1];
    int i = 0, j = 0, gi = 0, gj = 0; /* gi, gj: where the current gap began */
    while (i < n || j < m) {
        if (i < n && j < m && same_element(want, &want->entries[i], got, &got->entries[j]) &&
            lcs[i * w + j] == lcs[(i + 1) * w + j + 1] + 1) {
            report_gap(want, gi, i, got, gj, j, d);
            compare_matched(want, &want->entries[i], got, &got->entries[j], d);
            gi = ++i, gj = ++j;
        } else if (j >= m || (i < n && lcs[(i + 1) * w + j] >= lcs[i * w + j + 1])) {
            i++;
        } else {
            j++;
        }
    }
    report_gap(want, gi, n, got, gj, m, d);
    free(lcs);
    return 0;
}
