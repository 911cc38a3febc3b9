/* system.h - the table type every dynamical system implements, and the lookup over all systems
 * (the NULL-terminated group lists of src/sim/group_<name>.c, walked in order). A system is a
 * const SystemClass: documented parameters, state and derived quantities, and slot functions
 * (right-hand side, optional separable acceleration, events, checks, a default state). */
#ifndef MECHANIM_SYSTEM_H
#define MECHANIM_SYSTEM_H

#include <stddef.h>

/* One parameter: values reach the slots as `const double *p` in declaration order. */
typedef struct SysParam {
    const char *name; /* identifier used by scene files, e.g. "GM" */
    const char *unit; /* SI unit text; "rad" marks an angle the UI shows in degrees */
    double def;       /* default value */
    double min, max;  /* accepted closed range */
    const char *doc;  /* one-line meaning */
} SysParam;

/* One state variable or derived quantity. */
typedef struct SysVar {
    const char *name; /* identifier, e.g. "vx" */
    const char *unit; /* SI unit text */
    const char *doc;  /* one-line meaning */
} SysVar;

/* One event: a crossing of zero by g_i(t, y). */
typedef struct SysEvent {
    const char *name; /* identifier, e.g. "periapsis" */
    int direction;    /* +1 rising (g goes - to +), -1 falling (+ to -), 0 both */
    int terminal;     /* 1: the run stops at this event */
} SysEvent;

/* A dynamical system: one const instance per system, in its own file src/sim/sys_<name>.c.
 * All slots are pure functions of their arguments (no hidden state), so runs are reproducible.
 * Array arguments are borrowed; outputs are caller-owned arrays of the documented length. */
typedef struct SystemClass {
    const char *name;       /* identifier used by scene files, e.g. "kepler" */
    const char *doc;        /* one-line description */
    const char *catalog_id; /* entry in physics-catalog.md, e.g. "S-78" */

    int n_param;                /* number of parameters */
    const SysParam *params;     /* n_param entries */
    int n_state;                /* number of state variables */
    const SysVar *state;        /* n_state entries */
    int n_derived;              /* number of derived quantities (0 when derived is NULL) */
    const SysVar *derived_vars; /* n_derived entries */
    int n_event;                /* number of event functions (0 when events is NULL) */
    const SysEvent *event_defs; /* n_event entries */

    /* Required. dydt = f(t, y): n_state values in, n_state values out. */
    void (*rhs)(const struct SystemClass *sys, const double *p, double t, const double *y,
                double *dydt);
    /* Optional (NULL): for separable systems whose state is n_state/2 positions q then the same
     * number of velocities, a = d2q/dt2 as a function of t and q only; must agree with rhs.
     * Symplectic integrators (leapfrog, yoshida4) need it. */
    void (*accel)(const struct SystemClass *sys, const double *p, double t, const double *q,
                  double *a);
    /* Optional (NULL): the n_derived quantities at (t, y) into out. */
    void (*derived)(const struct SystemClass *sys, const double *p, double t, const double *y,
                    double *out);
    /* Optional (NULL): the n_event event functions at (t, y) into g; must be continuous in y. */
    void (*events)(const struct SystemClass *sys, const double *p, double t, const double *y,
                   double *g);
    /* Optional (NULL): constraints between parameters beyond each one's [min, max]; returns 0 or
     * -1 with a one-line message in err (caller-owned, errsz bytes). */
    int (*validate)(const struct SystemClass *sys, const double *p, char *err, size_t errsz);
    /* Optional (NULL): a sensible default initial state (n_state values) for parameters p. */
    void (*init)(const struct SystemClass *sys, const double *p, double *y0);
    /* Optional (NULL): the action of a located, non-terminal event `which` at time t on the
     * state y (n_state values, changed in place): a velocity reversal at a bounce, a switch of
     * friction regime. Returns 1 when it changed y (the integration restarts from the new
     * state at t, and crossings later in that step are dropped), 0 when it did not. */
    int (*apply)(const struct SystemClass *sys, const double *p, double t, double *y, int which);
    /* Optional (NULL): complete an initial state that a scene set in part: given[i] is 1 for
     * the variables it set; derive the others that depend on them (a regime flag from the
     * velocity) in place. Called after init and the scene's values. */
    void (*settle)(const struct SystemClass *sys, const double *p, double *y0, const int *given);
    /* Optional (NULL): when the derivative at (t, y) is not finite, say why in a few words
     * ("the mass matrix is singular in coordinate(s) y") into err; return 1 if it did. */
    int (*explain)(const struct SystemClass *sys, const double *p, double t, const double *y,
                   char *err, size_t errsz);
    /* Optional (NULL; needs derived): the constants of the motion among the derived quantities,
     * for parameters p. scale[0..n_derived) arrives filled with -1 (not conserved); for each
     * derived quantity j that stays constant along every exact trajectory with these parameters
     * (an energy without damping, driving or a moving constraint), write the size of the terms
     * it is a sum of at (t, y), >= 0: for an energy the larger of the kinetic and the potential
     * energy (system_energy_scale), with a floor from the parameters (g l) where both can vanish.
     * The run driver stops a run whose invariant drifts from its initial value by more than
     * SimOptions.max_drift times the largest of |initial value| and that size at the start and at
     * the step's end (a fixed step through a singularity); events whose apply slot changes the
     * state start a new reference. */
    void (*invariants)(const struct SystemClass *sys, const double *p, double t, const double *y,
                       double *scale);

    /* Hints for the visual stage. Each is an index into the combined vector
     * [state[0..n_state), derived[0..n_derived)] (so n_state + j names derived j), or -1. */
    int view_x, view_y;   /* the (x, y) position in a world view */
    int phase_q, phase_p; /* the horizontal and vertical axes of a phase portrait */
} SystemClass;

/* The groups of systems, each a NULL-terminated list in src/sim/group_<name>.c. */
extern const SystemClass *const system_group_orbits[];      /* central forces, Kepler, two-body */
extern const SystemClass *const system_group_inclines[];    /* inclined planes, wedges */
extern const SystemClass *const system_group_pendulums[];   /* pendulums, rotating frames */
extern const SystemClass *const system_group_oscillators[]; /* oscillators, resisting media */
extern const SystemClass *const system_group_particles[];   /* particles, collisions, rockets */

/* System i (0-based, the groups in order), or NULL past the last. */
const SystemClass *system_at(int i);

/* The system called `name`, or NULL when there is none. */
const SystemClass *system_find(const char *name);

/* Number of systems over all the groups (system_at(i) is non-NULL for i below it). */
int system_count(void);

/* Index of parameter `name` in sys->params, or -1. */
int system_param_index(const SystemClass *sys, const char *name);

/* Index of state variable `name` in sys->state, or -1. */
int system_state_index(const SystemClass *sys, const char *name);

/* Fill p[0..n_param) with the declared defaults. */
void system_defaults(const SystemClass *sys, double *p);

/* Check p: every value finite and inside its [min, max], then the system's validate slot.
 * Returns 0, or -1 with a message naming the system and parameter in err. */
int system_check_params(const SystemClass *sys, const double *p, char *err, size_t errsz);

/* For an invariants slot: the larger of |V| and |E - V| for the derived quantity j = E, where
 * V is E at (t, y) with the n_v velocities y[v_first..v_first + n_v) set to zero (so a kinetic
 * energy quadratic in the velocities and a potential of the positions separate), and `floor`.
 * Needs sys->derived, n_state and n_derived <= 64 (else returns floor). */
double system_energy_scale(const SystemClass *sys, const double *p, double t, const double *y,
                           int j, int v_first, int n_v, double floor);

/* Kepler helper: the state (x, y, vx, vy) at periapsis on the +x axis, moving counter-clockwise,
 * for the conic with gravitational parameter GM (m^3/s^2), semi-major axis a (m; negative for a
 * hyperbola) and eccentricity e (e != 1). Writes 4 values to y0. Returns 0, or -1 when the
 * periapsis distance a (1 - e) is not positive, e < 0 or GM <= 0. */
int sys_kepler_periapsis_state(double GM, double a, double e, double *y0);

#endif
