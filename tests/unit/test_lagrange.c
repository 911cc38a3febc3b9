/* test_lagrange.c - equations of motion derived from Lagrangians, against the catalog's
 * corrected closed forms (S-86 wedge, S-89 double Atwood, S-91 paraboloid with its constraint
 * force, S-93 mass-spring, S-95 rod with a pivot torque, S-87 bead on a driven ring), the
 * energy function, and the singular-mass-matrix error. */
#include "check.h"
#include "core/exprfmt.h"
#include "sim/lagrange.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

static LagrangeModel *build(const LagrangeSpec *sp)
{
    LagrangeModel *m;
    char err[256];
    if (lagrange_build(&m, sp, err, sizeof err) < 0) {
        printf("      build failed: %s\n", err);
        return NULL;
    }
    return m;
}

/* The solver is a direct elimination of a small system: its error is a few ulp of the
 * entries, so 1e-12 relative leaves room for the conditioning of these examples. */
#define TOL 1e-12

static void wedge(void)
{
    LagrangeSpec sp = {.n_coords = 2,
                       .coords = {"X", "s"},
                       .T = "m/2*(X'^2 + s'^2 - 2*X'*s'*cos(th)) + M/2*X'^2",
                       .V = "-m*g*s*sin(th)",
                       .n_params = 4,
                       .params = (const char *const[]){"m", "M", "g", "th"}};
    LagrangeModel *L = build(&sp);
    if (!CHECK("wedge (S-86) builds", L != NULL))
        return;
    double m = 1.3, M = 4.1, g = 9.8, th = 0.52, p[4] = {m, M, g, th};
    double y[4] = {0.3, 1.1, -0.4, 0.9}, qdd[2];
    char err[256];
    CHECK("wedge accelerations solve", lagrange_accel(L, p, 0, y, qdd, NULL, err, sizeof err) == 0);
    double D = M + m * sin(th) * sin(th);
    CHECK_REL("wedge X'' = m g sin cos / (M + m sin^2)", qdd[0], m * g * sin(th) * cos(th) / D,
              TOL);
    CHECK_REL("block s'' = (M + m) g sin / (M + m sin^2)", qdd[1], (M + m) * g * sin(th) / D, TOL);
    CHECK("the wedge conserves h", lagrange_conservative(L));
    lagrange_free(&L);
}

static void atwood(void)
{
    LagrangeSpec sp = {.n_coords = 2,
                       .coords = {"X1", "x1"},
                       .T = "M1/2*X1'^2 + M2/2*X1'^2 + m1/2*(X1' + x1')^2 + m2/2*(X1' - x1')^2",
                       .V = "-M1*g*X1 - M2*g*(k1 - X1) - m1*g*(X1 + x1) - m2*g*(X1 + k2 - x1)",
                       .n_params = 7,
                       .params = (const char *const[]){"M1", "M2", "m1", "m2", "g", "k1", "k2"}};
    LagrangeModel *L = build(&sp);
    if (!CHECK("double Atwood (S-89) builds", L != NULL))
        return;
    double M1 = 3, M2 = 5, m1 = 1.5, m2 = 0.7, g = 9.8, p[7] = {M1, M2, m1, m2, g, 2, 1};
    double y[4] = {0.1, 0.2, 0.3, -0.1}, qdd[2];
    char err[256];
    lagrange_accel(L, p, 0, y, qdd, NULL, err, sizeof err);
    double D = (M1 + M2) * (m1 + m2) + 4 * m1 * m2;
    CHECK_REL("X1'' = g ((M1 - M2)(m1 + m2) + 4 m1 m2) / D", qdd[0],
              g * ((M1 - M2) * (m1 + m2) + 4 * m1 * m2) / D, TOL);
    /* the document prints 2 M1 here; the corrected form has 2 M2 (catalog section 4, item 3) */
    CHECK_REL("x1'' = 2 M2 (m1 - m2) g / D (corrected)", qdd[1], 2 * M2 * (m1 - m2) * g / D, TOL);
    CHECK("x1'' differs from the document's 2 M1 form",
          fabs(qdd[1] - 2 * M1 * (m1 - m2) * g / D) > 0.1);
    lagrange_free(&L);
}

static void paraboloid(void)
{
    LagrangeSpec sp = {.n_coords = 3,
                       .coords = {"rho", "phi", "z"},
                       .L = "m/2*(rho'^2 + rho^2*phi'^2 + z'^2) - m*g*z",
                       .n_constraints = 1,
                       .constraints = {"rho^2 - a*z"},
                       .n_params = 3,
                       .params = (const char *const[]){"m", "g", "a"}};
    LagrangeModel *L = build(&sp);
    if (!CHECK("paraboloid (S-91) builds with its constraint", L != NULL))
        return;
    double m = 2, g = 9.8, a = 0.5, p[3] = {m, g, a}, rho = 0.4;
    /* a circular orbit needs phi'^2 = 2 g / a at any radius */
    double y[6] = {rho, 0, rho * rho / a, 0, sqrt(2 * g / a), 0}, qdd[3], lam[1];
    char err[256];
    CHECK("paraboloid accelerations solve",
          lagrange_accel(L, p, 0, y, qdd, lam, err, sizeof err) == 0);
    CHECK_NEAR("circular orbit: rho'' = 0", qdd[0], 0, 1e-12);
    CHECK_NEAR("circular orbit: z'' = 0", qdd[2], 0, 1e-12);
    /* m z'' = -m g - lambda a with z'' = 0 gives the multiplier -m g / a */
    CHECK_REL("the constraint force multiplier is -m g / a", lam[0], -m * g / a, TOL);
    /* off the circular speed, the constraint still holds at the acceleration level:
     * d2/dt2 (rho^2 - a z) = 2 rho'^2 + 2 rho rho'' - a z'' = 0 */
    double y2[6] = {rho, 0.3, rho * rho / a, 0.5, 3.0, 2 * rho * 0.5 / a};
    lagrange_accel(L, p, 0, y2, qdd, lam, err, sizeof err);
    CHECK_NEAR("the constraint's second derivative vanishes",
               2 * 0.5 * 0.5 + 2 * rho * qdd[0] - a * qdd[2], 0, 1e-12);
    lagrange_free(&L);
}

static void spring_and_rod(void)
{
    LagrangeSpec sp = {.n_coords = 1,
                       .coords = {"x"},
                       .L = "m*x'^2/2 - k*x^2/2",
                       .n_params = 2,
                       .params = (const char *const[]){"m", "k"}};
    LagrangeModel *L = build(&sp);
    char text[256], err[256];
    exprfmt_text(lagrange_eom_lhs(L, 0), text, sizeof text);
    /* the slides print m x'' - k x = 0; the corrected equation is m x'' + k x = 0 (S-93) */
    if (!CHECK("mass-spring (S-93): the equation is m*x'' + k*x = 0", !strcmp(text, "m*x'' + k*x")))
        printf("      got %s\n", text);
    double p[2] = {2, 8}, y[2] = {0.3, -1.2};
    CHECK_REL("mass-spring: h = m x'^2/2 + k x^2/2", lagrange_energy(L, p, 0, y),
              2 * 1.44 / 2 + 8 * 0.09 / 2, TOL);
    CHECK("mass-spring conserves h", lagrange_conservative(L));
    lagrange_free(&L);

    LagrangeSpec rod = {.n_coords = 1,
                        .coords = {"theta"},
                        .T = "m*l^2*theta'^2/6",
                        .V = "m*g*l/2*sin(theta)",
                        .Q = {"tau"},
                        .n_params = 4,
                        .params = (const char *const[]){"m", "l", "g", "tau"}};
    L = build(&rod);
    double pr[4] = {1.5, 0.8, 9.8, 2.0}, yr[2] = {0.4, 0.1}, qdd[1];
    lagrange_accel(L, pr, 0, yr, qdd, NULL, err, sizeof err);
    /* corrected S-95: (1/3) m l^2 theta'' + m g (l/2) cos theta = tau */
    CHECK_REL("rod (S-95): theta'' = (tau - m g l/2 cos) / (m l^2/3)", qdd[0],
              (2.0 - 1.5 * 9.8 * 0.4 * cos(0.4)) / (1.5 * 0.64 / 3), TOL);
    CHECK("a torque makes h not conserved", !lagrange_conservative(L));
    lagrange_free(&L);
}

static void ring_and_errors(void)
{
    /* S-87 with the wire driven at a constant rate w: a theta'' = d w^2 sin theta */
    LagrangeSpec sp = {.n_coords = 1,
                       .coords = {"theta"},
                       .T = "m/2*(a^2*theta'^2 + (a^2 + d^2 - 2*a*d*cos(theta))*w^2"
                            " + 2*a*theta'*w*(a - d*cos(theta)))",
                       .n_params = 4,
                       .params = (const char *const[]){"m", "a", "d", "w"}};
    LagrangeModel *L = build(&sp);
    double p[4] = {1, 0.5, 0.3, 2.0}, y[2] = {1.1, 0.7}, qdd[1];
    char err[256];
    lagrange_accel(L, p, 0, y, qdd, NULL, err, sizeof err);
    CHECK_REL("bead on a driven ring (S-87): theta'' = d w^2 sin(theta) / a", qdd[0],
              0.3 * 4 * sin(1.1) / 0.5, TOL);
    lagrange_free(&L);

    LagrangeSpec bad = {.n_coords = 2, .coords = {"x", "y"}, .L = "x'^2/2 - y", .n_params = 0};
    L = build(&bad);
    double yb[4] = {0, 0, 1, 1}, qb[2];
    int rc = lagrange_accel(L, NULL, 0, yb, qb, NULL, err, sizeof err);
    CHECK("a Lagrangian without y' gives a singular mass matrix", rc == -EDOM);
    CHECK("the message names the coordinate y", strstr(err, "coordinate(s) y") != NULL);
    lagrange_free(&L);

    LagrangeSpec unknown = {.n_coords = 1, .coords = {"x"}, .L = "x'^2/2 - q*x"};
    CHECK("an unknown name is an error",
          lagrange_build(&L, &unknown, err, sizeof err) < 0 && strstr(err, "'q'") != NULL);
}

/* A reproducible pseudo-random number in [lo, hi) (a 64-bit LCG). */
static double rnd(unsigned long long *s, double lo, double hi)
{
    *s = *s * 6364136223846793005ull + 1442695040888963407ull;
    return lo + (hi - lo) * (double)(*s >> 11) / 9007199254740992.0;
}

/* The catalog's equations of S-88, S-90 and S-91, evaluated with the derived accelerations
 * at 20 random states each: their residuals must vanish (not a string comparison). */
static void catalog_equations(void)
{
    unsigned long long seed = 12345;
    char err[256];
    LagrangeSpec s88 = {.n_coords = 2,
                        .coords = {"x", "th"},
                        .T = "((M + m)*x'^2 - 2*m*l*x'*th'*sin(th) + 4/3*m*l^2*th'^2)/2",
                        .V = "-(M + m)*g*x*cos(al) - m*g*l*cos(th - al)",
                        .n_params = 5,
                        .params = (const char *const[]){"M", "m", "l", "g", "al"}};
    LagrangeSpec s90 = {.n_coords = 2,
                        .coords = {"r", "th"},
                        .L = "m/2*(r'^2 + r^2*th'^2) - k*r^2/2",
                        .Q = {NULL, "lam"},
                        .n_params = 3,
                        .params = (const char *const[]){"m", "k", "lam"}};
    LagrangeSpec s91 = {.n_coords = 3,
                        .coords = {"rho", "phi", "z"},
                        .L = "m/2*(rho'^2 + rho^2*phi'^2 + z'^2) - m*g*z",
                        .n_constraints = 1,
                        .constraints = {"rho^2 - a*z"},
                        .n_params = 3,
                        .params = (const char *const[]){"m", "g", "a"}};
    LagrangeModel *a = build(&s88), *b = build(&s90), *c = build(&s91);
    double w88 = 0, w90 = 0, w91 = 0;
    for (int k = 0; k < 20 && a && b && c; k++) {
        double M = rnd(&seed, 1, 3), m = rnd(&seed, 0.5, 2), l = rnd(&seed, 0.2, 1), g = 9.8;
        double al = rnd(&seed, 0.2, 1.2), p88[5] = {M, m, l, g, al};
        double y[6] = {rnd(&seed, -1, 1), rnd(&seed, -2, 2), rnd(&seed, -1, 1),
                       rnd(&seed, -2, 2), rnd(&seed, -1, 1), rnd(&seed, -1, 1)},
               q[3], lam[1];
        lagrange_accel(a, p88, 0, y, q, NULL, err, sizeof err);
        double th = y[1], w = y[3];
        /* (M + m) x'' - m l (sin th th'' + cos th th'^2) = (M + m) g cos al */
        w88 = fmax(w88, fabs((M + m) * q[0] - m * l * (sin(th) * q[1] + cos(th) * w * w) -
                             (M + m) * g * cos(al)));
        /* -sin th x'' + (4/3) l th'' = -g sin(th - al) */
        w88 = fmax(w88, fabs(-sin(th) * q[0] + 4.0 / 3 * l * q[1] + g * sin(th - al)));
        double k9 = rnd(&seed, 0.5, 3), lm = rnd(&seed, -1, 1), p90[3] = {m, k9, lm};
        double r = 0.5 + fabs(y[0]);
        double y90[4] = {r, y[1], y[2], y[3]};
        lagrange_accel(b, p90, 0, y90, q, NULL, err, sizeof err);
        /* m (r'' - r th'^2) = -k r;  d(m r^2 th')/dt = m (2 r r' th' + r^2 th'') = lambda */
        w90 = fmax(w90, fabs(m * (q[0] - r * y[3] * y[3]) + k9 * r));
        w90 = fmax(w90, fabs(m * (2 * r * y[2] * y[3] + r * r * q[1]) - lm));
        double aa = rnd(&seed, 0.3, 2), p91[3] = {m, g, aa}, rho = 0.3 + fabs(y[0]);
        double rd = y[2], zd = 2 * rho * rd / aa; /* velocities tangent to the surface */
        double y91[6] = {rho, y[1], rho * rho / aa, rd, y[3], zd};
        lagrange_accel(c, p91, 0, y91, q, lam, err, sizeof err);
        /* m (rho'' - rho phi'^2) = 2 lambda rho;  d(rho^2 phi')/dt = 0;  m z'' = -m g - lambda a */
        w91 = fmax(w91, fabs(m * (q[0] - rho * y[3] * y[3]) - 2 * lam[0] * rho));
        w91 = fmax(w91, fabs(2 * rho * rd * y[3] + rho * rho * q[1]));
        w91 = fmax(w91, fabs(m * q[2] + m * g + lam[0] * aa));
    }
    /* residuals of O(10) terms in double precision: a few 1e-15, allow 1e-11 */
    CHECK_NEAR("S-88 (corrected): the catalog's two equations hold at 20 random states", w88, 0,
               1e-11);
    CHECK_NEAR("S-90: m(r'' - r th'^2) = -k r and d(m r^2 th')/dt = lambda at 20 states", w90, 0,
               1e-11);
    CHECK_NEAR("S-91: the three constrained equations hold at 20 states", w91, 0, 1e-11);
    lagrange_free(&a), lagrange_free(&b), lagrange_free(&c);
}

int main(void)
{
    catalog_equations();
    wedge();
    atwood();
    paraboloid();
    spring_and_rod();
    ring_and_errors();
    return check_exit();
}
