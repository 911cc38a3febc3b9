/* planar.h - what the planar central-force systems (power law, h/r^2 + k/r^4, Rutherford,
 * spirals) compute alike from a state y = (x, y, vx, vy): radius, radial velocity, angular
 * momentum, the derived block (E, L, r, r', theta, V_eff) and the apsis events. */
#ifndef MECHANIM_PLANAR_H
#define MECHANIM_PLANAR_H

/* Kinematics of the state y = (x, y, vx, vy) about the origin. */
typedef struct Planar {
    double r;     /* distance from the centre */
    double rdot;  /* radial velocity r . v / r */
    double L;     /* angular momentum per unit mass x vy - y vx */
    double v2;    /* speed squared */
    double theta; /* polar angle atan2(y, x) */
} Planar;

Planar planar_of(const double *y);

/* out = (E, L, r, r', theta, V_eff) for potential energy V at y (all per unit mass). */
void planar_central_derived(const double *y, double V, double *out);

/* g = (r', r', r - r_stop): periapsis (rising), apoapsis (falling), reaching the centre. */
void planar_apsis_events(const double *y, double r_stop, double *g);

#endif
