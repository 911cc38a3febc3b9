/* geom.c - draw items to quads: polyline segments, disc/polygon/arrow bounding quads, glyph
 * quads. All geometry stays in draw-list pixels (origin top-left, y down); the shaders compute
 * coverage analytically, so the quads only need to reach 1 px past each shape. */
#include "render/geom.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Make room for `bytes` more at the end of b and return where they go (size already counts
 * them), or NULL when out of memory. */
static void *buf_push(GeomBuf *b, size_t bytes)
{
    if (b->size + bytes > b->cap) {
        size_t cap = b->cap ? b->cap : 4096;
        while (cap < b->size + bytes)
            cap *= 2;
        unsigned char *d = realloc(b->data, cap);
        if (!d)
            return NULL;
        b->data = d;
        b->cap = cap;
    }
    void *at = b->data + b->size;
    b->size += bytes;
    return at;
}

void geom_free(GeomFrame *f)
{
    for (int s = 0; s < GEOM_NSTREAMS; s++)
        free(f->streams[s].data);
    free(f->edges.data);
    free(f->cmds);
    free(f->scratch);
    free(f->arc);
    memset(f, 0, sizeof *f);
}

GeomStream geom_stream_of(GeomProg p)
{
    switch (p) {
    case GEOM_STROKE:
    case GEOM_STROKE_DASHED: return GEOM_S_STROKE;
    case GEOM_TEXT: return GEOM_S_TEXT;
    default: return GEOM_S_SHAPE;
    }
}

static int boxes_overlap(Rect a, Rect b)
{
    return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

/* Record n_quads new quads (just pushed at the end of the program's stream) as a command,
 * extending the previous command when it has the same program and clip and, for polylines,
 * when `box` does not overlap the command's box. Returns the command or NULL (out of memory). */
static GeomCmd *cmd_push(GeomFrame *f, GeomProg prog, int clip, int n_quads, Rect box)
{
    int first = geom_quads(f, geom_stream_of(prog)) - n_quads;
    int stroke = geom_stream_of(prog) == GEOM_S_STROKE;
    if (f->n_cmds > 0) {
        GeomCmd *last = &f->cmds[f->n_cmds - 1];
        if (last->prog == prog && last->clip == clip && last->first_quad + last->n_quads == first &&
            (!stroke || !boxes_overlap(last->box, box))) {
            last->n_quads += n_quads;
            last->box = (Rect){fminf(last->box.x0, box.x0), fminf(last->box.y0, box.y0),
                               fmaxf(last->box.x1, box.x1), fmaxf(last->box.y1, box.y1)};
            return last;
        }
    }
    if (f->n_cmds == f->cap_cmds) {
        int cap = f->cap_cmds ? 2 * f->cap_cmds : 64;
        GeomCmd *c = realloc(f->cmds, (size_t)cap * sizeof *c);
        if (!c)
            return NULL;
        f->cmds = c;
        f->cap_cmds = cap;
    }
    GeomCmd *c = &f->cmds[f->n_cmds++];
    *c = (GeomCmd){prog, clip, first, n_quads, box};
    return c;
}

static int finite2(Vec2 p)
{
    return isfinite(p.x) && isfinite(p.y);
}

static float unit_alpha(float a)
{
    return a > 0.0f ? (a < 1.0f ? a : 1.0f) : 0.0f; /* NaN -> 0 */
}

static void color4(float out[4], Color c)
{
    out[0] = c.r;
    out[1] = c.g;
    out[2] = c.b;
    out[3] = c.a;
}

/* Cumulative arc length of each point of p (segments touching a non-finite point count 0),
 * into f->arc. */
static int polyline_arc(GeomFrame *f, const Vec2 *p, int n)
{
    if (n > f->cap_arc) {
        double *a = realloc(f->arc, (size_t)n * sizeof *a);
        if (!a)
            return -ENOMEM;
        f->arc = a;
        f->cap_arc = n;
    }
    f->arc[0] = 0.0;
    for (int i = 1; i < n; i++) {
        double d = finite2(p[i - 1]) && finite2(p[i])
                       ? hypot((double)p[i].x - p[i - 1].x, (double)p[i].y - p[i - 1].y)
                       : 0.0;
        f->arc[i] = f->arc[i - 1] + d;
    }
    return 0;
}

/* Whether the chord p[i]..p[k] can replace the points between: each within GEOM_SIMPLIFY_TOL
 * of it, projecting inside it at the parameter its arc length says (so dashes keep their
 * phase), and with its alpha on the chord's alpha ramp within 1/512. */
static int chord_ok(const Vec2 *p, const float *al, const double *arc, int i, int k)
{
    double dx = (double)p[k].x - p[i].x, dy = (double)p[k].y - p[i].y;
    double l2 = dx * dx + dy * dy, len = sqrt(l2), run = arc[k] - arc[i];
    if (!(len > 1e-3) || !(run > 0.0))
        return 0;
    for (int m = i + 1; m < k; m++) {
        double ex = (double)p[m].x - p[i].x, ey = (double)p[m].y - p[i].y;
        double t = (ex * dx + ey * dy) / l2, tm = (arc[m] - arc[i]) / run;
        if (fabs(ex * dy - ey * dx) > GEOM_SIMPLIFY_TOL * len || fabs(t - tm) * len > 0.1)
            return 0;
        if (al && fabs(al[m] - (al[i] + (al[k] - al[i]) * tm)) > 1.0 / 512.0)
            return 0;
    }
    return 1;
}

/* The last point of the longest run from i (at most 64 points) that chord_ok accepts. */
static int merge_run(const Vec2 *p, const float *al, const double *arc, int i, int n)
{
    int j = i + 1;
    /* repeated points (a body at rest) join the run first */
    while (j + 1 < n && p[j].x == p[i].x && p[j].y == p[i].y && finite2(p[j + 1]))
        j++;
    while (j + 1 < n && j + 1 - i <= 64 && finite2(p[j + 1]) && chord_ok(p, al, arc, i, j + 1))
        j++;
    return j;
}

/* Append a polyline's (simplified) segments as quads sharing `style` (colour, width, dash);
 * grows *box by each segment. Returns how many quads, or -ENOMEM. */
static int polyline_quads(GeomFrame *f, const Vec2 *p, const float *al, int n,
                          const GeomStrokeVert *style, Rect *box)
{
    GeomBuf *b = &f->streams[GEOM_S_STROKE];
    int q = 0;
    for (int i = 0; i < n - 1;) {
        if (!finite2(p[i]) || !finite2(p[i + 1])) {
            i++;
            continue;
        }
        int j = merge_run(p, al, f->arc, i, n);
        GeomStrokeVert *v = buf_push(b, 4 * sizeof *v);
        if (!v)
            return -ENOMEM;
        GeomStrokeVert sv = *style;
        sv.p0[0] = p[i].x, sv.p0[1] = p[i].y, sv.p1[0] = p[j].x, sv.p1[1] = p[j].y;
        sv.alpha0 = al ? unit_alpha(al[i]) : 1.0f;
        sv.alpha1 = al ? unit_alpha(al[j]) : 1.0f;
        sv.s0 = (float)f->arc[i];
        sv.s1 = (float)f->arc[j];
        for (int c = 0; c < 4; c++)
            v[c] = sv;
        box->x0 = fminf(box->x0, fminf(p[i].x, p[j].x));
        box->y0 = fminf(box->y0, fminf(p[i].y, p[j].y));
        box->x1 = fmaxf(box->x1, fmaxf(p[i].x, p[j].x));
        box->y1 = fmaxf(box->y1, fmaxf(p[i].y, p[j].y));
        q++;
        i = j;
    }
    return q;
}

/* Append one polyline; non-finite points drop the segments that touch them. */
static int build_polyline(GeomFrame *f, const DrawList *dl, const DrawItem *it, int clip)
{
    if (!(it->width > 0.0f) || !(it->color.a > 0.0f) || !isfinite(it->width))
        return 0;
    const Vec2 *p = dl->pts + it->first;
    const float *al = it->alpha_first >= 0 && it->alpha_first <= dl->n_alphas - it->count
                          ? dl->alphas + it->alpha_first
                          : NULL;
    if (polyline_arc(f, p, it->count) < 0)
        return -ENOMEM;
    int dashed = it->dash_on > 0.0f && it->dash_off > 0.0f;
    GeomStrokeVert style = {{0, 0},
                            {0, 0},
                            0,
                            0,
                            0,
                            0,
                            {0},
                            it->width >= 1.0f ? 0.5f * it->width : 0.5f,
                            it->width >= 1.0f ? 1.0f : it->width,
                            dashed ? it->dash_on : 0.0f,
                            dashed ? it->dash_off : 0.0f};
    color4(style.color, it->color);
    Rect box = {INFINITY, INFINITY, -INFINITY, -INFINITY};
    int q = polyline_quads(f, p, al, it->count, &style, &box);
    if (q <= 0)
        return q;
    /* the stroke reaches half width + 0.5 px past the points; keep 1 px more between boxes */
    float e = style.half_width + 1.5f;
    box = (Rect){box.x0 - e, box.y0 - e, box.x1 + e, box.y1 + e};
    return cmd_push(f, dashed ? GEOM_STROKE_DASHED : GEOM_STROKE, clip, q, box) ? 0 : -ENOMEM;
}

/* Append one shape quad with corners c[0..3] (c[0]-c[1]-c[3]-c[2] around) sharing tmpl. */
static int push_shape_quad(GeomFrame *f, const Vec2 c[4], const GeomShapeVert *tmpl)
{
    GeomShapeVert *v = buf_push(&f->streams[GEOM_S_SHAPE], 4 * sizeof *v);
    if (!v)
        return -ENOMEM;
    for (int k = 0; k < 4; k++) {
        v[k] = *tmpl;
        v[k].pos[0] = c[k].x;
        v[k].pos[1] = c[k].y;
    }
    return 0;
}

static int build_disc(GeomFrame *f, const DrawItem *it, int clip)
{
    float r = it->radius, ow = it->width > 0.0f ? it->width : 0.0f;
    if (!(r > 0.0f) || !finite2(it->center) || !isfinite(r + ow))
        return 0;
    GeomShapeVert t = {{0, 0}, {0}, {0}, {it->center.x, it->center.y, r, ow}, {0}};
    color4(t.color, it->color);
    color4(t.color2, it->color2);
    float e = r + (ow > 0.0f ? 0.5f * fmaxf(ow, 1.0f) : 0.0f) + 1.0f;
    float x = it->center.x, y = it->center.y;
    Vec2 c[4] = {{x - e, y - e}, {x + e, y - e}, {x - e, y + e}, {x + e, y + e}};
    if (push_shape_quad(f, c, &t) < 0 || !cmd_push(f, GEOM_DISC, clip, 1, (Rect){0, 0, 0, 0}))
        return -ENOMEM;
    return 0;
}

/* Copy a polygon's finite points without consecutive repeats into f->scratch; returns n. */
static int polygon_points(GeomFrame *f, const Vec2 *p, int count)
{
    if (count > f->cap_scratch) {
        Vec2 *s = realloc(f->scratch, (size_t)count * sizeof *s);
        if (!s)
            return -ENOMEM;
        f->scratch = s;
        f->cap_scratch = count;
    }
    int n = 0;
    for (int i = 0; i < count; i++) {
        if (!finite2(p[i]) ||
            (n > 0 && p[i].x == f->scratch[n - 1].x && p[i].y == f->scratch[n - 1].y))
            continue;
        f->scratch[n++] = p[i];
    }
    while (n > 1 && f->scratch[n - 1].x == f->scratch[0].x &&
           f->scratch[n - 1].y == f->scratch[0].y)
        n--;
    return n;
}

/* Outward unit normals and offsets of a convex polygon's edges, appended to f->edges. */
static int polygon_edges(GeomFrame *f, const Vec2 *q, int n, Vec2 *normals)
{
    float cx = 0.0f, cy = 0.0f;
    for (int i = 0; i < n; i++) {
        cx += q[i].x / (float)n;
        cy += q[i].y / (float)n;
    }
    float *e = buf_push(&f->edges, (size_t)n * 4 * sizeof *e);
    if (!e)
        return -ENOMEM;
    for (int i = 0; i < n; i++) {
        Vec2 a = q[i], b = q[(i + 1) % n];
        float len = hypotf(b.x - a.x, b.y - a.y);
        Vec2 nr = {(b.y - a.y) / len, -(b.x - a.x) / len};
        if (nr.x * (cx - a.x) + nr.y * (cy - a.y) > 0.0f)
            nr = (Vec2){-nr.x, -nr.y};
        normals[i] = nr;
        e[4 * i + 0] = nr.x;
        e[4 * i + 1] = nr.y;
        e[4 * i + 2] = nr.x * a.x + nr.y * a.y;
        e[4 * i + 3] = 0.0f;
    }
    return 0;
}

/* Vertex i pushed 1 px outwards along the miter of its two edges (miter capped at 3 px). */
static Vec2 polygon_offset(const Vec2 *q, const Vec2 *normals, int n, int i)
{
    Vec2 na = normals[(i + n - 1) % n], nb = normals[i];
    float k = 1.0f + na.x * nb.x + na.y * nb.y;
    Vec2 m = k > 1e-3f ? (Vec2){(na.x + nb.x) / k, (na.y + nb.y) / k} : nb;
    float len = hypotf(m.x, m.y);
    if (len > 3.0f)
        m = (Vec2){m.x * 3.0f / len, m.y * 3.0f / len};
    return (Vec2){q[i].x + m.x, q[i].y + m.y};
}

/* A convex polygon: its edges go to f->edges, its 1-px-expanded fan becomes n - 2 quads whose
 * second triangle is degenerate. */
static int build_polygon(GeomFrame *f, const DrawList *dl, const DrawItem *it, int clip)
{
    int n = polygon_points(f, dl->pts + it->first, it->count);
    if (n < 0)
        return n;
    if (n < 3 || !(it->color.a > 0.0f))
        return 0;
    /* normals go to the upper half of the scratch array */
    if (2 * n > f->cap_scratch) {
        Vec2 *s = realloc(f->scratch, (size_t)(2 * n) * sizeof *s);
        if (!s)
            return -ENOMEM;
        f->scratch = s;
        f->cap_scratch = 2 * n;
    }
    Vec2 *q = f->scratch, *normals = f->scratch + n;
    float first_edge = (float)(f->edges.size / (4 * sizeof(float)));
    if (polygon_edges(f, q, n, normals) < 0)
        return -ENOMEM;
    GeomShapeVert t = {{0, 0}, {0}, {0}, {first_edge, (float)n, 0, 0}, {0}};
    color4(t.color, it->color);
    Vec2 v0 = polygon_offset(q, normals, n, 0);
    for (int i = 1; i + 1 < n; i++) {
        Vec2 vi = polygon_offset(q, normals, n, i), vj = polygon_offset(q, normals, n, i + 1);
        Vec2 c[4] = {v0, vi, vj, vj};
        if (push_shape_quad(f, c, &t) < 0)
            return -ENOMEM;
    }
    return cmd_push(f, GEOM_POLYGON, clip, n - 2, (Rect){0, 0, 0, 0}) ? 0 : -ENOMEM;
}

/* An arrow: one quad around shaft and head; shaft and head coverage combine in the shader. */
static int build_arrow(GeomFrame *f, const DrawList *dl, const DrawItem *it, int clip)
{
    Vec2 a = dl->pts[it->first], b = dl->pts[it->first + 1];
    float len = hypotf(b.x - a.x, b.y - a.y);
    if (!finite2(a) || !finite2(b) || !(len > 0.0f) || !(it->color.a > 0.0f))
        return 0;
    float w = it->width > 0.0f ? it->width : 0.0f;
    float hw = 0.5f * fmaxf(w, 1.0f);
    float hl = it->radius > 0.0f ? fminf(it->radius, len) : 0.0f;
    float hh = hl > 0.0f ? fmaxf(0.4f * hl, 1.5f * hw) : 0.0f;
    int dashed = it->dash_on > 0.0f && it->dash_off > 0.0f;
    GeomShapeVert t = {{0, 0},
                       {0},
                       {dashed ? it->dash_on : 0, dashed ? it->dash_off : 0, 0, 0},
                       {a.x, a.y, b.x, b.y},
                       {hw, hl, hh, fminf(w, 1.0f)}};
    color4(t.color, it->color);
    Vec2 u = {(b.x - a.x) / len, (b.y - a.y) / len}, n = {-u.y, u.x};
    float back = hw + 1.0f, side = fmaxf(hw, hh) + 1.0f;
    Vec2 s0 = {a.x - u.x * back, a.y - u.y * back}, s1 = {b.x + u.x, b.y + u.y};
    Vec2 c[4] = {{s0.x - n.x * side, s0.y - n.y * side},
                 {s1.x - n.x * side, s1.y - n.y * side},
                 {s0.x + n.x * side, s0.y + n.y * side},
                 {s1.x + n.x * side, s1.y + n.y * side}};
    if (push_shape_quad(f, c, &t) < 0 || !cmd_push(f, GEOM_ARROW, clip, 1, (Rect){0, 0, 0, 0}))
        return -ENOMEM;
    return 0;
}

/* The label frame: anchor point, unit vectors of the text's x (reading) and y (down) axes. */
typedef struct TextFrame {
    Vec2 at, ex, ey;
    int snap; /* angle is a multiple of 90 degrees: axes are exact, quads snap to pixels */
} TextFrame;

static TextFrame text_frame(const DrawItem *it)
{
    TextFrame fr = {it->center, {1, 0}, {0, 1}, 1};
    fr.snap = drawlist_text_axes(it->angle, &fr.ex, &fr.ey);
    return fr;
}

static Vec2 frame_point(const TextFrame *fr, float lx, float ly)
{
    return (Vec2){fr->at.x + lx * fr->ex.x + ly * fr->ey.x,
                  fr->at.y + lx * fr->ex.y + ly * fr->ey.y};
}

/* One glyph quad with its bitmap's top-left at label-frame point (lx, ly). */
static int push_glyph(GeomFrame *f, const TextFrame *fr, const AtlasGlyph *g, float lx, float ly,
                      const float color[4])
{
    GeomTextVert *v = buf_push(&f->streams[GEOM_S_TEXT], 4 * sizeof *v);
    if (!v)
        return -ENOMEM;
    /* snapped: whole-pixel corner, exact axes; else: 1-texel border for bilinear fade-out */
    float pad = fr->snap ? 0.0f : 1.0f;
    Vec2 o = frame_point(fr, lx - pad, ly - pad);
    if (fr->snap)
        o = (Vec2){floorf(o.x + 0.5f), floorf(o.y + 0.5f)};
    float w = (float)g->w + 2.0f * pad, h = (float)g->h + 2.0f * pad;
    for (int k = 0; k < 4; k++) {
        float du = (k & 1) ? w : 0.0f, dv = (k & 2) ? h : 0.0f;
        GeomTextVert *t = &v[k];
        t->pos[0] = o.x + du * fr->ex.x + dv * fr->ey.x;
        t->pos[1] = o.y + du * fr->ex.y + dv * fr->ey.y;
        t->uv[0] = (float)g->x - pad + du;
        t->uv[1] = (float)g->y - pad + dv;
        memcpy(t->color, color, sizeof t->color);
        t->snap = (float)fr->snap;
        t->pad = 0.0f;
    }
    return 0;
}

/* A rule quad, every pixel sampling the atlas's covered texel; snapped text gets whole-pixel
 * edges (crisp, like hinted stems). Returns 1 (a quad), 0 (empty) or -ENOMEM. */
static int push_rule(GeomFrame *f, const TextFrame *fr, const Atlas *atlas, const DrawRule *r,
                     const float color[4])
{
    int tx, ty;
    atlas_solid_texel(atlas, &tx, &ty);
    float x0 = r->x, y0 = r->y, x1 = r->x + r->w, y1 = r->y + r->h;
    if (fr->snap) {
        /* round the device edges, then come back to the frame */
        Vec2 a = frame_point(fr, x0, y0), b = frame_point(fr, x1, y1);
        Vec2 d0 = {floorf(a.x + 0.5f) - a.x, floorf(a.y + 0.5f) - a.y};
        Vec2 d1 = {floorf(b.x + 0.5f) - b.x, floorf(b.y + 0.5f) - b.y};
        x0 += d0.x * fr->ex.x + d0.y * fr->ex.y, y0 += d0.x * fr->ey.x + d0.y * fr->ey.y;
        x1 += d1.x * fr->ex.x + d1.y * fr->ex.y, y1 += d1.x * fr->ey.x + d1.y * fr->ey.y;
    }
    if (!(x1 > x0 && y1 > y0))
        return 0;
    GeomTextVert *v = buf_push(&f->streams[GEOM_S_TEXT], 4 * sizeof *v);
    if (!v)
        return -ENOMEM;
    Vec2 o = frame_point(fr, x0, y0);
    float w = x1 - x0, h = y1 - y0;
    for (int k = 0; k < 4; k++) {
        float du = (k & 1) ? w : 0.0f, dv = (k & 2) ? h : 0.0f;
        GeomTextVert *t = &v[k];
        t->pos[0] = o.x + du * fr->ex.x + dv * fr->ey.x;
        t->pos[1] = o.y + du * fr->ex.y + dv * fr->ey.y;
        t->uv[0] = (float)tx + 0.5f;
        t->uv[1] = (float)ty + 0.5f;
        memcpy(t->color, color, sizeof t->color);
        t->snap = (float)fr->snap;
        t->pad = 0.0f;
    }
    return 1;
}

/* Quads for the glyphs the visual stage placed (pens relative to the anchor point, in the
 * label frame); blank glyphs draw nothing. */
static int text_glyphs(GeomFrame *f, const DrawList *dl, const DrawItem *it, Font *font,
                       Atlas *atlas, int *n_quads)
{
    TextFrame fr = text_frame(it);
    float color[4];
    color4(color, it->color);
    for (int i = 0; i < it->glyph_count; i++) {
        const DrawGlyph *gp = &dl->glyphs[it->glyph_first + i];
        /* the whole pixel left of the pen and the sub-pixel phase the bitmap is rendered at */
        float q = floorf(gp->x * FONT_SUBPX + 0.5f);
        float whole = floorf(q / FONT_SUBPX);
        int sub = (int)(q - whole * FONT_SUBPX);
        AtlasGlyph g;
        int rc = atlas_get(atlas, font, gp->face, gp->glyph, gp->pixel_size, sub, &g);
        if (rc < 0)
            return rc;
        if (g.w <= 0 || g.h <= 0)
            continue;
        rc = push_glyph(f, &fr, &g, whole + (float)g.left, gp->y - (float)g.top, color);
        if (rc < 0)
            return rc;
        (*n_quads)++;
    }
    int rules_ok = it->rule_first >= 0 && it->rule_count >= 0 &&
                   it->rule_first <= dl->n_rules - it->rule_count;
    for (int i = 0; rules_ok && i < it->rule_count; i++) {
        int rc = push_rule(f, &fr, atlas, &dl->rules[it->rule_first + i], color);
        if (rc < 0)
            return rc;
        *n_quads += rc;
    }
    return 0;
}

/* The markup of a text item, for messages. */
static const char *markup_of(const DrawList *dl, const DrawItem *it)
{
    return it->text_off >= 0 && it->text_off < dl->n_text ? dl->text + it->text_off : "?";
}

static int build_text(GeomFrame *f, const DrawList *dl, const DrawItem *it, int clip, Font *font,
                      Atlas *atlas, char *err, size_t errsz)
{
    int glyphs_ok = it->glyph_first >= 0 && it->glyph_count >= 0 &&
                    it->glyph_first <= dl->n_glyphs - it->glyph_count;
    if (!font || !glyphs_ok || !(it->color.a > 0.0f) || !finite2(it->center))
        return 0;
    /* the visual stage keeps a label that did not lay out; drawing it would hide the error */
    if (it->text_error < 0) {
        snprintf(err, errsz, "render: cannot lay out label \"%.60s\" (code %d)", markup_of(dl, it),
                 it->text_error);
        return it->text_error;
    }
    int n_quads = 0;
    int rc = text_glyphs(f, dl, it, font, atlas, &n_quads);
    if (rc < 0) {
        snprintf(err, errsz, "render: glyphs of label \"%.60s\": %s", markup_of(dl, it),
                 rc == -ENOSPC ? "glyph atlas full" : "cannot rasterise");
        return rc;
    }
    if (n_quads > 0 && !cmd_push(f, GEOM_TEXT, clip, n_quads, (Rect){0, 0, 0, 0}))
        return -ENOMEM;
    return 0;
}

/* Dispatch one item; its points must lie inside dl->pts. */
static int build_item(GeomFrame *f, const DrawList *dl, const DrawItem *it, Font *font,
                      Atlas *atlas, char *err, size_t errsz)
{
    int clip = it->clip >= 0 && it->clip < dl->n_clips ? it->clip : -1;
    int pts_ok = it->first >= 0 && it->count >= 0 && it->first <= dl->n_pts - it->count;
    switch (it->kind) {
    case DRAW_POLYLINE: return pts_ok && it->count >= 2 ? build_polyline(f, dl, it, clip) : 0;
    case DRAW_POLYGON: return pts_ok && it->count >= 3 ? build_polygon(f, dl, it, clip) : 0;
    case DRAW_ARROW: return pts_ok && it->count >= 2 ? build_arrow(f, dl, it, clip) : 0;
    case DRAW_DISC: return build_disc(f, it, clip);
    case DRAW_TEXT: return build_text(f, dl, it, clip, font, atlas, err, errsz);
    }
    return 0;
}

int geom_build(GeomFrame *f, const DrawList *dl, Font *font, Atlas *atlas, char *err, size_t errsz)
{
    for (int s = 0; s < GEOM_NSTREAMS; s++)
        f->streams[s].size = 0;
    f->edges.size = 0;
    f->n_cmds = 0;
    for (int i = 0; i < dl->n_items; i++) {
        int rc = build_item(f, dl, &dl->items[i], font, atlas, err, errsz);
        if (rc == -ENOMEM)
            snprintf(err, errsz, "render: out of memory building item %d", i);
        if (rc < 0)
            return rc;
    }
    return 0;
}
