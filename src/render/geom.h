/* geom.h - turns a DrawList into the renderer's per-frame vertex streams and draw commands.
 * No GL here: every item becomes quads (4 vertices, drawn with a shared index pattern) in one of
 * three streams, and a command list says which program draws which quads under which clip.
 * Consecutive items of one program and clip share a command (polylines only while their boxes
 * stay disjoint). */
#ifndef MECHANIM_GEOM_H
#define MECHANIM_GEOM_H

#include <stddef.h>

#include "render/atlas.h"
#include "text/font.h"
#include "visual/drawlist.h"

/* The program variants; the renderer builds one GL program for each. */
typedef enum GeomProg {
    GEOM_STROKE,        /* polyline, solid (stroke stream) */
    GEOM_STROKE_DASHED, /* polyline, dashed (stroke stream) */
    GEOM_DISC,          /* shape stream */
    GEOM_POLYGON,       /* shape stream, edges in GeomFrame.edges */
    GEOM_ARROW,         /* shape stream */
    GEOM_TEXT,          /* text stream */
    GEOM_NPROGS
} GeomProg;

typedef enum GeomStream { GEOM_S_STROKE, GEOM_S_SHAPE, GEOM_S_TEXT, GEOM_NSTREAMS } GeomStream;

/* Stroke stream vertex: one segment, repeated for its 4 corners (the vertex shader tells them
 * apart by gl_VertexID & 3). */
typedef struct GeomStrokeVert {
    float p0[2], p1[2];      /* segment end points, px */
    float alpha0, alpha1;    /* per-point alpha multipliers at p0 and p1 */
    float s0, s1;            /* arc length of the original polyline at p0 and p1, px */
    float color[4];          /* straight alpha */
    float half_width;        /* drawn half width, px, >= 0.5 */
    float alpha_scale;       /* the width for lines under 1 px, else 1 */
    float dash_on, dash_off; /* px; 0 for solid lines */
} GeomStrokeVert;

/* Polylines are simplified before drawing: runs of points that stay within this distance of
 * the chord between their ends (px), with the arc length and the alpha multipliers linear along
 * it, become one segment. Dense curves then cost several times fewer triangles. */
#define GEOM_SIMPLIFY_TOL 0.05f

/* Shape stream vertex (discs, polygons, arrows); see shaders/shape.glsl for p and q. */
typedef struct GeomShapeVert {
    float pos[2];
    float color[4], color2[4];
    float p[4], q[4];
} GeomShapeVert;

/* Text stream vertex. */
typedef struct GeomTextVert {
    float pos[2]; /* px */
    float uv[2];  /* atlas texels */
    float color[4];
    float snap; /* 1 when the quad is pixel-aligned */
    float pad;
} GeomTextVert;

/* One draw command: n_quads quads from first_quad of its program's stream. A polyline command
 * holds consecutive polylines whose boxes (stroke included) are disjoint, so drawing them in one
 * go cannot change which polyline covers a pixel. */
typedef struct GeomCmd {
    GeomProg prog;
    int clip; /* index into DrawList.clips, or -1 */
    int first_quad, n_quads;
    Rect box; /* polyline commands: union of their polylines' boxes, px */
} GeomCmd;

/* A growable byte array. */
typedef struct GeomBuf {
    unsigned char *data;
    size_t size, cap; /* bytes */
} GeomBuf;

/* The per-frame output; owned by the renderer, reused frame after frame (geom_free at the end). */
typedef struct GeomFrame {
    GeomBuf streams[GEOM_NSTREAMS]; /* vertex data, 4 vertices per quad */
    GeomBuf edges;                  /* polygon edges: 4 floats (nx, ny, c, 0) each */
    GeomCmd *cmds;
    int n_cmds, cap_cmds;
    Vec2 *scratch; /* polygon points without repeats */
    int cap_scratch;
    double *arc; /* polyline cumulative arc lengths */
    int cap_arc;
} GeomFrame;

/* Quads in a stream. */
static inline int geom_quads(const GeomFrame *f, GeomStream s)
{
    static const size_t vsize[GEOM_NSTREAMS] = {sizeof(GeomStrokeVert), sizeof(GeomShapeVert),
                                                sizeof(GeomTextVert)};
    return (int)(f->streams[s].size / (4 * vsize[s]));
}

/* The stream a program draws from. */
GeomStream geom_stream_of(GeomProg p);

/* Rebuild `f` for `dl`. Text items come laid out (their glyphs placed by the visual stage); their
 * glyphs are rasterised with `font` (NULL: text items are skipped) and packed into `atlas`.
 * Returns 0, or a negative code with a one-line message in err (a text item's text_error when
 * its markup did not lay out, -ENOMEM, -ENOSPC atlas full). Buffers only grow, so steady frames
 * do not allocate. */
int geom_build(GeomFrame *f, const DrawList *dl, Font *font, Atlas *atlas, char *err, size_t errsz);

/* Free all buffers and zero the struct. */
void geom_free(GeomFrame *f);

#endif
