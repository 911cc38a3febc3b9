/* golden_page.h - the reports of a golden check for people and for CI systems: an HTML page
 * that opens in a browser from the file system (expected, actual and difference pictures side
 * by side per failing scene, the figure's differences in words), a plain-text summary, and
 * JUnit XML (what CI systems display). Part of the golden module (golden.h). */
#ifndef MECHANIM_GOLDEN_PAGE_H
#define MECHANIM_GOLDEN_PAGE_H

#include <stddef.h>

#include "core/image.h"
#include "output/golden.h"

#define GOLDEN_PAGE_LINES 10 /* findings kept per scene */

/* What the check found for one scene. */
typedef struct GoldenResult {
    char scene[64];
    int status;                           /* 0 passed, 1 failed, 2 could not be checked */
    int n_lines;                          /* findings in lines[] */
    char lines[GOLDEN_PAGE_LINES][320];   /* in words: the verdict, then what changed */
    int has_images;                       /* <scene>.expected/actual/diff.png were written */
} GoldenResult;

/* Add a finding (printf-style) to r, while there is room. */
void golden_result_say(GoldenResult *r, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* The picture a signature describes, for the report: each cell filled with its mean ink, three
 * times darker so thin lines show (the baseline holds no pixels). `out` is allocated here; free with image_free. Returns 0,
 * -EINVAL or -ENOMEM. */
int golden_signature_image(const GoldenSignature *sig, Image *out);

/* Write DIR/index.html and DIR/summary.txt for n results (the pictures named
 * <scene>.expected.png, <scene>.actual.png and <scene>.diff.png are expected in DIR for results
 * with has_images). Returns 0 or a negative code with a message. */
int golden_page_write(const char *dir, const GoldenResult *r, int n, char *err, size_t errsz);

/* Write JUnit XML for n results to path. Returns 0 or a negative code with a message. */
int golden_page_junit(const char *path, const GoldenResult *r, int n, char *err, size_t errsz);

#endif
