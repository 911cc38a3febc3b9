/* golden_record.h - the renderer-independent layer of golden baselines: a compact record of a
 * figure's draw list that needs no GL driver and no particular FreeType build, compared with a
 * tolerance, whose differences are said in words ("text 'T = 1.00 yr' became 'T = 1.00 ys'",
 * "data polyline 0072b2ff: width 1.5 -> 2 px").
 *
 * What it holds: the canvas (size, background), the clip rectangles, a table of styles (kind,
 * role, colours, width, dash; for texts size, face, anchor and angle), then the items in draw
 * order: every text with its markup string and anchor point (not its glyphs), and the geometry
 * items of each style summarised by their item and point counts, length-weighted centroid and
 * inked length. Positions are rounded to 0.1 px (widths and dashes to 0.01); the comparison
 * allows GOLDEN_RECORD_POS_TOL, so floating-point noise across compilers and libm, and text
 * widths of another font build moving the layout by a fraction of a pixel, pass, while a
 * label moved by a few pixels or a curve changed by a parameter fail. Part of the golden
 * module (golden.h). */
#ifndef MECHANIM_GOLDEN_RECORD_H
#define MECHANIM_GOLDEN_RECORD_H

#include <stdint.h>
#include <stdio.h>

#include "visual/drawlist.h"

/* Tolerances of golden_record_compare, in px unless said. Their origin: draw lists of every
 * scene built at -O0, -O2 and -O2 -march=native, through llvmpipe's and softpipe's pipelines,
 * differ by less than 0.05 px (the record rounds to 0.1 px, so such noise flips at most one
 * rounding step); 1 px leaves room for another font build's advance widths moving a panel's
 * margin, and is well under the smallest change the tests make (a label moved by 2 % of a
 * 300 px panel: 6 px). */
#define GOLDEN_RECORD_POS_TOL 1.0     /* text anchors, boxes, centroids (px) */
#define GOLDEN_RECORD_SIZE_TOL 0.25   /* text sizes (a title fitted to its width may differ) */
#define GOLDEN_RECORD_WIDTH_TOL 0.02  /* line widths and dashes: style constants (px, 0.01) */
#define GOLDEN_RECORD_LEN_REL 0.005   /* inked length: relative part of the tolerance */
#define GOLDEN_RECORD_COUNT_REL 0.005 /* point counts: relative part (at least 1 point) */

/* A style of the record: what one or more items share. */
typedef struct GoldenStyle {
    DrawKind kind;
    DrawRole role;
    uint32_t rgba, rgba2;  /* colour and disc outline colour, 8 bits each, R in the top byte */
    float width;           /* stroke or outline width (geometry), em size (text), px */
    float dash_on, dash_off; /* px; 0 0 = solid */
    int font, anchor;      /* text: FONT_* bits and ANCHOR_* */
    float angle;           /* text: degrees */
    int clip;              /* index into GoldenRecord.clips, or -1 */
} GoldenStyle;

/* An entry: one text, or every geometry item of one style, in the place of the first (items of
 * one style look alike, so their order among themselves cannot show; the order of the styles
 * can). Values are rounded to 0.1 px. */
typedef struct GoldenEntry {
    int style;        /* index into GoldenRecord.styles */
    int items, points; /* geometry: items in the run and their points (a disc counts one) */
    float cx, cy;     /* geometry: length-weighted centroid; text: the anchor point */
    float length;     /* geometry: inked length, segments weighted by their alpha (a disc:
                         its circumference; an arrow: shaft plus head) */
    char *text;       /* text: the markup (owned); NULL for geometry */
} GoldenEntry;

/* A figure's record. Start from a zeroed struct; free with golden_record_free. */
typedef struct GoldenRecord {
    int width, height;
    uint32_t background;
    Rect *clips;
    int n_clips;
    GoldenStyle *styles;
    int n_styles;
    GoldenEntry *entries;
    int n_entries, cap_entries, cap_styles;
} GoldenRecord;

/* Start an empty record of a width x height canvas on white, to parse lines into. */
void golden_record_init(GoldenRecord *r, int width, int height);

/* Make the record of a draw list into `r` (overwritten), in its canonical form: as it reads
 * back from its text lines (rows of texts at their evenly spaced places), so that a record
 * made now and one read from a baseline compare exactly when nothing changed. Returns 0 or
 * -ENOMEM (r zeroed). */
int golden_record_make(const DrawList *dl, GoldenRecord *r);

/* A copy of a record through its text form (so the canonical form of any record). Returns 0 or
 * -ENOMEM (to zeroed). */
int golden_record_copy(const GoldenRecord *from, GoldenRecord *to);

/* Free everything `r` owns and zero it. Safe on a zeroed struct. */
void golden_record_free(GoldenRecord *r);

/* Write the record's lines (see golden_record_parse_line for their grammar). */
void golden_record_write(FILE *f, const GoldenRecord *r);

/* Whether a baseline line belongs to the record (see golden_record_parse_line). */
int golden_record_is_line(const char *line);

/* The word of a kind in record lines and messages: "line", "fill", "disc", "arrow", "text". */
const char *golden_record_kind_name(DrawKind k);

/* Parse one record line into r (started with golden_record_init). Lines are
 *   background COLOUR              (COLOUR: RRGGBB when opaque, else RRGGBBAA; without this
 *                                   line the background is white)
 *   c X0 Y0 X1 Y1                  a clip rectangle; clips are numbered from 0 in file order
 *   s KIND ROLE COLOUR WIDTH [DASH [CLIP]] [OUTLINE]
 *                                  a geometry style (KIND line, fill, disc or arrow; DASH "-"
 *                                  (solid, the default) or ON/OFF; CLIP "-" (none, the
 *                                  default) or a clip's number; a disc with an outline writes
 *                                  DASH and CLIP, then the outline's colour); styles are
 *                                  numbered from 0 in file order
 *   s text ROLE COLOUR SIZE FONT ANCHOR [ANGLE [CLIP]]   (angle 0 and no clip by default)
 *   g STYLE POINTS[/ITEMS] CX CY LENGTH   the geometry of a style (ITEMS when more than one)
 *   t STYLE X Y TEXT                      a text: its markup is the rest of the line
 *   r STYLE N X Y DX DY TEXT|TEXT|...     N texts at (X + k DX, Y + k DY): a row of tick labels
 * In TEXT, bytes below 0x20, DEL, '%' (and '|' in rows) are written %XX. Clips come before
 * the styles that name them and styles before the items; an index that does not exist yet is
 * refused on its line. Returns 0, or
 * -EINVAL with a message (no file name or line: the caller adds them) in err, or -ENOMEM. */
int golden_record_parse_line(GoldenRecord *r, const char *line, char *err, size_t errsz);

/* Check that a parsed record is complete (every index it uses exists). Returns 0 or -EINVAL
 * with a message. */
int golden_record_validate(const GoldenRecord *r, char *err, size_t errsz);

/* The differences found by golden_record_compare: the first few said in words. */
#define GOLDEN_RECORD_MAX_SAID 6
typedef struct GoldenRecordDiff {
    int n;                                    /* differences found (0: the figures match) */
    char said[GOLDEN_RECORD_MAX_SAID][200];   /* the first min(n, GOLDEN_RECORD_MAX_SAID) */
} GoldenRecordDiff;

/* Compare the record of the figure now (`got`) with the baseline's (`want`): entries are
 * aligned by kind, role and text (a longest common subsequence), then matched entries are
 * compared field by field within the tolerances above; unmatched ones are items gone or new
 * (a text gone and one new at the same place read as "became"). Returns 0, or -ENOMEM. */
int golden_record_compare(const GoldenRecord *want, const GoldenRecord *got, GoldenRecordDiff *d);

#endif
