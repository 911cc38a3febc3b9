/* golden_page.c - the HTML page, the plain summary and the JUnit XML of a golden check
 * (golden_page.h). All three are written through a temporary file and a rename. */
#include "output/golden_page.h"
#include "output/outfile.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void golden_result_say(GoldenResult *r, const char *fmt, ...)
{
    if (r->n_lines >= GOLDEN_PAGE_LINES)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(r->lines[r->n_lines++], sizeof r->lines[0], fmt, ap);
    va_end(ap);
}

int golden_signature_image(const GoldenSignature *sig, Image *out)
{
    memset(out, 0, sizeof *out);
    if (!sig || !sig->data || sig->width <= 0 || sig->height <= 0)
        return -EINVAL;
    if (image_alloc(out, sig->width, sig->height) < 0)
        return -ENOMEM;
    for (int y = 0; y < sig->height; y++) {
        unsigned char *p = image_row(out, y);
        for (int x = 0; x < sig->width; x++, p += 4) {
            int v = sig->data[((size_t)(y / sig->cell) * sig->cols + x / sig->cell) *
                              GOLDEN_CHANNELS];
            int ink = 3 * (255 - v); /* thin lines average out pale: show ink three times */
            p[0] = p[1] = p[2] = (unsigned char)(ink > 255 ? 0 : 255 - ink);
            p[3] = 255;
        }
    }
    return 0;
}

/* Write s with the five XML/HTML specials escaped. */
static void put_escaped(FILE *f, const char *s)
{
    for (; *s; s++) {
        switch (*s) {
        case '<': fputs("&lt;", f); break;
        case '>': fputs("&gt;", f); break;
        case '&': fputs("&amp;", f); break;
        case '"': fputs("&quot;", f); break;
        case '\'': fputs("&#39;", f); break;
        default:
            if ((unsigned char)*s >= 0x20 || *s == '\n' || *s == '\t')
                fputc(*s, f);
        }
    }
}

static const char *const STATUS_WORD[3] = {"passed", "FAILED", "ERROR"};

static int count(const GoldenResult *r, int n, int status)
{
    int k = 0;
    for (int i = 0; i < n; i++)
        k += r[i].status == status;
    return k;
}

static void write_html(FILE *f, const GoldenResult *r, int n)
{
    fputs("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
          "<title>mechanim golden check</title>\n<style>\n"
          "body{font-family:sans-serif;margin:2em;color:#222}\n"
          "table.pics td{vertical-align:top;padding:0 1em 1em 0}\n"
          "img{max-width:42vw;border:1px solid #ccc}\n"
          ".FAILED,.ERROR{color:#b00}.passed{color:#070}\n"
          "li{font-family:monospace;white-space:pre-wrap}\n"
          "</style></head><body>\n",
          f);
    fprintf(f, "<h1>mechanim golden check</h1>\n<p>%d scenes: %d passed, %d failed, %d not "
               "checked.</p>\n",
            n, count(r, n, 0), count(r, n, 1), count(r, n, 2));
    for (int i = 0; i < n; i++) {
        if (r[i].status == 0)
            continue;
        fprintf(f, "<h2 class=\"%s\">", STATUS_WORD[r[i].status]);
        put_escaped(f, r[i].scene);
        fprintf(f, ": %s</h2>\n<ul>\n", STATUS_WORD[r[i].status]);
        for (int k = 0; k < r[i].n_lines; k++) {
            fputs("<li>", f);
            put_escaped(f, r[i].lines[k]);
            fputs("</li>\n", f);
        }
        fputs("</ul>\n", f);
        if (r[i].has_images) {
            static const char *const kinds[3][2] = {
                {"expected", "expected: the baseline's signature (mean ink per 32-px cell, darkened "
                             "3x; a baseline holds no pixels)"},
                {"actual", "actual"},
                {"diff", "difference (cells over tolerance in red)"}};
            fputs("<table class=\"pics\"><tr>\n", f);
            for (int k = 0; k < 3; k++) {
                fprintf(f, "<td>%s<br><img src=\"", kinds[k][1]);
                put_escaped(f, r[i].scene);
                fprintf(f, ".%s.png\" alt=\"%s\"></td>\n", kinds[k][0], kinds[k][0]);
            }
            fputs("</tr></table>\n", f);
        }
    }
    fputs("<h2>All scenes</h2>\n<ul>\n", f);
    for (int i = 0; i < n; i++) {
        fprintf(f, "<li class=\"%s\">%-7s ", STATUS_WORD[r[i].status], STATUS_WORD[r[i].status]);
        put_escaped(f, r[i].scene);
        fputs("</li>\n", f);
    }
    fputs("</ul>\n</body></html>\n", f);
}

static void write_summary(FILE *f, const GoldenResult *r, int n)
{
    fprintf(f, "mechanim golden check: %d scenes, %d passed, %d failed, %d not checked\n", n,
            count(r, n, 0), count(r, n, 1), count(r, n, 2));
    for (int i = 0; i < n; i++) {
        fprintf(f, "%-7s %s\n", STATUS_WORD[r[i].status], r[i].scene);
        for (int k = 0; r[i].status && k < r[i].n_lines; k++)
            fprintf(f, "        %s\n", r[i].lines[k]);
    }
}

/* Write one file through OutFile with `fill`. */
static int write_file(const char *path, void (*fill)(FILE *, const GoldenResult *, int),
                      const GoldenResult *r, int n, char *err, size_t errsz)
{
    OutFile f;
    int rc = outfile_open(&f, path, err, errsz);
    if (rc < 0)
        return rc;
    fill(f.fp, r, n);
    return outfile_commit(&f, err, errsz);
}

int golden_page_write(const char *dir, const GoldenResult *r, int n, char *err, size_t errsz)
{
    char path[1200];
    snprintf(path, sizeof path, "%s/index.html", dir);
    int rc = write_file(path, write_html, r, n, err, errsz);
    if (rc == 0) {
        snprintf(path, sizeof path, "%s/summary.txt", dir);
        rc = write_file(path, write_summary, r, n, err, errsz);
    }
    return rc;
}

static void write_junit(FILE *f, const GoldenResult *r, int n)
{
    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
               "<testsuites>\n<testsuite name=\"mechanim check\" tests=\"%d\" failures=\"%d\" "
               "errors=\"%d\">\n",
            n, count(r, n, 1), count(r, n, 2));
    for (int i = 0; i < n; i++) {
        fputs("  <testcase classname=\"golden\" name=\"", f);
        put_escaped(f, r[i].scene);
        if (r[i].status == 0) {
            fputs("\"/>\n", f);
            continue;
        }
        fprintf(f, "\">\n    <%s message=\"", r[i].status == 1 ? "failure" : "error");
        put_escaped(f, r[i].n_lines ? r[i].lines[0] : STATUS_WORD[r[i].status]);
        fputs("\">", f);
        for (int k = 0; k < r[i].n_lines; k++) {
            put_escaped(f, r[i].lines[k]);
            fputc('\n', f);
        }
        fprintf(f, "</%s>\n  </testcase>\n", r[i].status == 1 ? "failure" : "error");
    }
    fputs("</testsuite>\n</testsuites>\n", f);
}

int golden_page_junit(const char *path, const GoldenResult *r, int n, char *err, size_t errsz)
{
    return write_file(path, write_junit, r, n, err, errsz);
}
