/* contour.h - level sets of a function sampled on a regular grid (marching squares), joined
 * into polylines: the energy contours and separatrices of a phase portrait.
 *
 * The grid holds z[j * nx + i] at grid point (i, j), 0 <= i < nx, 0 <= j < ny. Points of a
 * level line lie on grid edges, found by linear interpolation along the edge, and are given in
 * grid units (x = i + fraction, y = j + fraction); the caller maps them to its own coordinates.
 * A cell with a non-finite corner is left out, so a line ends at a hole in the data. A cell
 * whose corners alternate above and below the level (a saddle cell) is resolved by the mean of
 * its corners. Two cells that share an edge share its point, so the segments join into lines
 * exactly; a line that comes back to its first edge is closed (its last point repeats its
 * first). */
#ifndef MECHANIM_CONTOUR_H
#define MECHANIM_CONTOUR_H

/* The lines of one or more levels. Line k has count[k] points from x[first[k]], y[first[k]]
 * on; level[k] is the level it belongs to; closed[k] is 1 when it closes on itself. */
typedef struct ContourLines {
    int n;
    int *first, *count, *closed;
    double *level;
    int n_pts;
    double *x, *y;
    int cap_lines, cap_pts; /* allocated room (internal) */
} ContourLines;

/* Append the lines of z = level to out (zero-initialised before the first call). nx, ny >= 2.
 * Returns 0, or -ENOMEM (out keeps the lines it had). */
int contour_trace(const double *z, int nx, int ny, double level, ContourLines *out);

/* Release out's arrays and zero it. */
/* Append one line of n points (x[i], y[i]) to out, of level `level` (any tag), closed or not:
 * for polylines made elsewhere (streamlines) kept in the same form. Returns 0 or -ENOMEM. */
int contour_add_line(ContourLines *out, const double *x, const double *y, int n, double level,
                     int closed);
void contour_free(ContourLines *out);

#endif
