/* test_contour.c - marching squares against level sets known in closed form: circles of
 * x^2 + y^2 (one closed line, every point at the radius), the two lines of the saddle x y = 0,
 * two separate circles, a line ending at a hole of non-finite values, and the ellipse of the
 * harmonic oscillator's energy (semi-axes sqrt(2E)/w and sqrt(2E): catalog S-37). */
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "core/contour.h"

/* A grid of nx x ny points over [x0, x1] x [y0, y1] filled with fn. */
typedef struct Sampled {
    int nx, ny;
    double x0, x1, y0, y1;
    double *z;
} Sampled;

static double gx(const Sampled *s, double i)
{
    return s->x0 + i * (s->x1 - s->x0) / (s->nx - 1);
}

static double gy(const Sampled *s, double j)
{
    return s->y0 + j * (s->y1 - s->y0) / (s->ny - 1);
}

static Sampled sample(int nx, int ny, double x0, double x1, double y0, double y1,
                      double (*fn)(double, double))
{
    Sampled s = {nx, ny, x0, x1, y0, y1, malloc((size_t)nx * ny * sizeof(double))};
    for (int j = 0; s.z && j < ny; j++)
        for (int i = 0; i < nx; i++)
            s.z[j * nx + i] = fn(gx(&s, i), gy(&s, j));
    return s;
}

static double bowl(double x, double y) { return x * x + y * y; }
static double saddle(double x, double y) { return x * y; }
static double two_bowls(double x, double y)
{
    return fmin((x - 2) * (x - 2) + y * y, (x + 2) * (x + 2) + y * y);
}
static double holed(double x, double y) { return x > 0.5 ? NAN : bowl(x, y); }
/* the oscillator's energy per unit mass with w = 2: E = v^2/2 + w^2 x^2/2 */
static double shm(double x, double v) { return 0.5 * v * v + 2.0 * x * x; }

/* The largest distance of line k's points from the origin's circle of radius r. */
static double circle_error(const Sampled *s, const ContourLines *c, int k, double r)
{
    double worst = 0;
    for (int q = c->first[k]; q < c->first[k] + c->count[k]; q++)
        worst = fmax(worst, fabs(hypot(gx(s, c->x[q]), gy(s, c->y[q])) - r));
    return worst;
}

static void test_circle(void)
{
    Sampled s = sample(81, 81, -2, 2, -2, 2, bowl);
    ContourLines c = {0};
    int rc = contour_trace(s.z, s.nx, s.ny, 1.0, &c);
    CHECK("circle: traced", rc == 0);
    CHECK("circle: one line", c.n == 1);
    CHECK("circle: closed, last point on the first", c.n == 1 && c.closed[0] &&
                                                          c.x[c.count[0] - 1] == c.x[0] &&
                                                          c.y[c.count[0] - 1] == c.y[0]);
    /* linear interpolation along an edge of length h = 0.05 across a circle of radius 1 is off
     * by at most about h^2 / (8 r) ~ 3e-4 in the radius; 1e-3 allows for the slope */
    CHECK("circle: every point within 1e-3 of radius 1", c.n == 1 && circle_error(&s, &c, 0, 1) < 1e-3);
    /* a circle of radius 1 crosses 4 * 2 / 0.05 = 160 grid lines; its polyline has about one
     * point per crossing */
    CHECK("circle: about one point per grid line crossed", c.n == 1 && c.count[0] > 150 && c.count[0] < 170);
    CHECK("circle: its level recorded", c.n == 1 && c.level[0] == 1.0);
    /* a second level appends */
    rc = contour_trace(s.z, s.nx, s.ny, 2.25, &c);
    CHECK("circle: a second level appends a line", rc == 0 && c.n == 2 && c.level[1] == 2.25 &&
                                                       circle_error(&s, &c, 1, 1.5) < 1e-3);
    /* a level above every value or below them gives nothing */
    rc = contour_trace(s.z, s.nx, s.ny, 100, &c);
    CHECK("circle: no line above the data", rc == 0 && c.n == 2);
    rc = contour_trace(s.z, s.nx, s.ny, NAN, &c);
    CHECK("circle: no line for a NaN level", rc == 0 && c.n == 2);
    contour_free(&c);
    CHECK("circle: freed and zeroed", c.n == 0 && c.x == NULL);
    free(s.z);
}

static void test_saddle(void)
{
    /* an even grid puts x = 0 and y = 0 between grid points, so every saddle cell of x y = 0 is
     * a true 4-crossing cell at the origin; the level 0.01 instead gives four arms */
    Sampled s = sample(40, 40, -1, 1, -1, 1, saddle);
    ContourLines c = {0};
    int rc = contour_trace(s.z, s.nx, s.ny, 0.01, &c);
    CHECK("saddle: x y = 0.01 traced", rc == 0);
    CHECK("saddle: two branches of the hyperbola", c.n == 2);
    double worst = 0;
    for (int q = 0; q < c.n_pts; q++)
        worst = fmax(worst, fabs(gx(&s, c.x[q]) * gy(&s, c.y[q]) - 0.01));
    /* the product is bilinear in a cell, and linear along an edge, so edge points are exact */
    CHECK("saddle: points on x y = 0.01 to rounding", worst < 1e-12);
    CHECK("saddle: open branches", c.n == 2 && !c.closed[0] && !c.closed[1]);
    contour_free(&c);
    rc = contour_trace(s.z, s.nx, s.ny, 0, &c);
    /* at the level of the saddle the mean of the centre cell decides which quadrants join;
     * whichever it is, the result is two lines that together hold every crossing */
    CHECK("saddle: the level through the saddle gives two lines", rc == 0 && c.n == 2);
    contour_free(&c);
    free(s.z);
}

static void test_two_and_holes(void)
{
    Sampled s = sample(101, 61, -4, 4, -1.5, 1.5, two_bowls);
    ContourLines c = {0};
    int rc = contour_trace(s.z, s.nx, s.ny, 1.0, &c);
    CHECK("two circles: two closed lines", rc == 0 && c.n == 2 && c.closed[0] && c.closed[1]);
    contour_free(&c);
    free(s.z);
    s = sample(81, 81, -2, 2, -2, 2, holed);
    rc = contour_trace(s.z, s.nx, s.ny, 1.0, &c);
    CHECK("hole: the circle cut open where the values are NaN",
          rc == 0 && c.n == 1 && !c.closed[0] && circle_error(&s, &c, 0, 1) < 1e-3);
    double xmax = -INFINITY;
    for (int q = 0; q < c.n_pts; q++)
        xmax = fmax(xmax, gx(&s, c.x[q]));
    CHECK("hole: no point past the last finite column", xmax <= 0.5 + 1e-12);
    contour_free(&c);
    free(s.z);
}

static void test_oscillator(void)
{
    /* E = 2 with w = 2: x_max = sqrt(2E)/w = 1, v_max = sqrt(2E) = 2 */
    Sampled s = sample(121, 121, -1.5, 1.5, -3, 3, shm);
    ContourLines c = {0};
    int rc = contour_trace(s.z, s.nx, s.ny, 2.0, &c);
    double xmax = 0, vmax = 0, worst = 0;
    for (int q = 0; rc == 0 && q < c.n_pts; q++) {
        double x = gx(&s, c.x[q]), v = gy(&s, c.y[q]);
        xmax = fmax(xmax, fabs(x)), vmax = fmax(vmax, fabs(v));
        worst = fmax(worst, fabs(shm(x, v) - 2.0));
    }
    CHECK("oscillator: one closed ellipse", rc == 0 && c.n == 1 && c.closed[0]);
    /* the extremes fall between grid lines; a cell is 0.025 x 0.05 and the ellipse is flat
     * there, so its chord sags by at most about (0.025)^2 / (2 * 1) ~ 3e-4 */
    CHECK("oscillator: x reaches sqrt(2E)/w = 1", fabs(xmax - 1) < 1e-3);
    CHECK("oscillator: v reaches sqrt(2E) = 2", fabs(vmax - 2) < 2e-3);
    /* along an edge E is quadratic in the coordinate: linear interpolation errs by at most
     * (h/2)^2 times the second derivative, 0.0125^2 * 4 and 0.025^2 * 1 */
    CHECK("oscillator: E within 1e-3 of 2 at every point", worst < 1e-3);
    contour_free(&c);
    free(s.z);
}

int main(void)
{
    test_circle();
    test_saddle();
    test_two_and_holes();
    test_oscillator();
    return check_exit();
}
