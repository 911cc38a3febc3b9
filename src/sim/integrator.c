/* integrator.c - rk4, Dormand-Prince 5(4) with dense output, leapfrog and yoshida4, the cubic
 * Hermite interpolant of the fixed-step methods, and the PI step-size controller.
 * Coefficients: Dormand & Prince (1980); dense output of Shampine (1986) as given by Hairer,
 * Norsett & Wanner, Solving ODEs I, sec. II.6; Yoshida (1990) for the composition weights. */
#include "sim/integrator.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* y = a + s b, elementwise over n values. */
static void axpy(int n, double *y, const double *a, double s, const double *b)
{
    for (int i = 0; i < n; i++)
        y[i] = a[i] + s * b[i];
}

/* ---------------------------------------------------------------------------------- rk4 ---- */

/* Classical 4th-order Runge-Kutta. work: k2, k3, k4, ytmp. */
static double rk4_step(const IntegratorProblem *pb, double t, double h, const double *y0,
                       const double *f0, double *y1, double *f1, double *work)
{
    const SystemClass *s = pb->sys;
    int n = s->n_state;
    double *k2 = work, *k3 = work + n, *k4 = work + 2 * n, *yt = work + 3 * n;

    /* Stages at t + h/2 (twice) and t + h. */
    axpy(n, yt, y0, 0.5 * h, f0);
    s->rhs(s, pb->p, t + 0.5 * h, yt, k2);
    axpy(n, yt, y0, 0.5 * h, k2);
    s->rhs(s, pb->p, t + 0.5 * h, yt, k3);
    axpy(n, yt, y0, h, k3);
    s->rhs(s, pb->p, t + h, yt, k4);
    /* Weighted sum, then the end derivative for the next step and the interpolant. */
    for (int i = 0; i < n; i++)
        y1[i] = y0[i] + (h / 6.0) * (f0[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    s->rhs(s, pb->p, t + h, y1, f1);
    return 0.0;
}

/* Dense output of every fixed-step method: the Hermite cubic through both ends. */
static void hermite_dense(const IntegratorProblem *pb, double h, double theta, const double *y0,
                          const double *f0, const double *y1, const double *f1, const double *work,
                          double *y)
{
    (void)work;
    integrator_hermite(pb->sys->n_state, h, theta, y0, f0, y1, f1, y);
}

void integrator_hermite(int n, double h, double theta, const double *y0, const double *f0,
                        const double *y1, const double *f1, double *y)
{
    if (theta == 0.0 || theta == 1.0) {
        memcpy(y, theta == 0.0 ? y0 : y1, (size_t)n * sizeof *y);
        return;
    }
    /* The four cubic Hermite basis polynomials at theta. */
    double u = 1.0 - theta;
    double b00 = (1.0 + 2.0 * theta) * u * u, b10 = theta * u * u * h;
    double b01 = theta * theta * (3.0 - 2.0 * theta), b11 = -theta * theta * u * h;
    for (int i = 0; i < n; i++)
        y[i] = b00 * y0[i] + b10 * f0[i] + b01 * y1[i] + b11 * f1[i];
}

/* --------------------------------------------------------------------------------- dp45 ---- */

/* Nodes, stage coefficients (row i gives stage i+1), error weights (5th minus 4th order),
 * and the dense-output weights d_j. The 5th-order weights b_j are the last stage row (FSAL). */
static const double DP_C[7] = {0.0, 1.0 / 5, 3.0 / 10, 4.0 / 5, 8.0 / 9, 1.0, 1.0};
static const double DP_A[7][6] = {
    {0},
    {1.0 / 5},
    {3.0 / 40, 9.0 / 40},
    {44.0 / 45, -56.0 / 15, 32.0 / 9},
    {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729},
    {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656},
    {35.0 / 384, 0.0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84},
};
static const double DP_E[7] = {71.0 / 57600,      0.0,        -71.0 / 16695, 71.0 / 1920,
                               -17253.0 / 339200, 22.0 / 525, -1.0 / 40};
static const double DP_D[7] = {-12715105075.0 / 11282082432.0,  0.0,
                               87487479700.0 / 32700410799.0,   -10690763975.0 / 1880347072.0,
                               701980252875.0 / 199316789632.0, -1453857185.0 / 822651844.0,
                               69997945.0 / 29380423.0};

/* The seven stage derivatives k1..k7 of a dp45 step: k1 = f0, k2..k6 in work, k7 = f1. */
static void dp45_stages(const double *f0, const double *work, const double *f1, int n,
                        const double *k[7])
{
    k[0] = f0;
    for (int j = 1; j < 6; j++)
        k[j] = work + (size_t)(j - 1) * n;
    k[6] = f1;
}

/* RMS over i of e_i / (atol + rtol max(|y0_i|, |y1_i|)). */
static double dp45_error_norm(const IntegratorProblem *pb, int n, double h, const double *y0,
                              const double *y1, const double *const k[7])
{
    double sum = 0.0;
    for (int i = 0; i < n; i++) {
        double e = 0.0;
        for (int j = 0; j < 7; j++)
            e += DP_E[j] * k[j][i];
        double sc = pb->atol + pb->rtol * fmax(fabs(y0[i]), fabs(y1[i]));
        double r = h * e / sc;
        sum += r * r;
    }
    return sqrt(sum / n);
}

/* Dormand-Prince 5(4): six new evaluations per step (k7 = f1 is the next step's k1).
 * work: k2..k6 (5 n) and ytmp (n). */
static double dp45_step(const IntegratorProblem *pb, double t, double h, const double *y0,
                        const double *f0, double *y1, double *f1, double *work)
{
    const SystemClass *s = pb->sys;
    int n = s->n_state;
    const double *k[7];
    double *yt = work + 5 * (size_t)n;
    dp45_stages(f0, work, f1, n, k);

    /* Stages 2..6, then stage 7 at the 5th-order solution itself. */
    for (int st = 1; st < 7; st++) {
        double *ys = st == 6 ? y1 : yt;
        for (int i = 0; i < n; i++) {
            double acc = 0.0;
            for (int j = 0; j < st; j++)
                acc += DP_A[st][j] * k[j][i];
            ys[i] = y0[i] + h * acc;
        }
        double *kst = st == 6 ? f1 : work + (size_t)(st - 1) * n;
        s->rhs(s, pb->p, t + DP_C[st] * h, ys, kst);
    }
    return dp45_error_norm(pb, n, h, y0, y1, k);
}

/* Shampine's 4th-order continuous extension of the last dp45 step. */
static void dp45_dense(const IntegratorProblem *pb, double h, double theta, const double *y0,
                       const double *f0, const double *y1, const double *f1, const double *work,
                       double *y)
{
    int n = pb->sys->n_state;
    const double *k[7];
    if (theta == 0.0 || theta == 1.0) {
        memcpy(y, theta == 0.0 ? y0 : y1, (size_t)n * sizeof *y);
        return;
    }
    dp45_stages(f0, work, f1, n, k);
    double u = 1.0 - theta;
    for (int i = 0; i < n; i++) {
        /* Hairer's form: y0 + th (dy + u (b + th (c + u d))). */
        double dy = y1[i] - y0[i];
        double b = h * f0[i] - dy;
        double c = dy - h * f1[i] - b;
        double d = 0.0;
        for (int j = 0; j < 7; j++)
            d += DP_D[j] * k[j][i];
        d *= h;
        y[i] = y0[i] + theta * (dy + u * (b + theta * (c + u * d)));
    }
}

/* ---------------------------------------------------------------------- leapfrog family ---- */

/* One kick-drift-kick of size h from (y0, f0) into (y1, f1); the velocity half of f is the
 * acceleration, so f0 + n/2 is a(q0) and only one accel call is made. */
static void kdk(const IntegratorProblem *pb, double t, double h, const double *y0, const double *f0,
                double *y1, double *f1)
{
    int m = pb->sys->n_state / 2;
    for (int i = 0; i < m; i++) {
        double vh = y0[m + i] + 0.5 * h * f0[m + i];
        y1[m + i] = vh;
        y1[i] = y0[i] + h * vh;
    }
    pb->sys->accel(pb->sys, pb->p, t + h, y1, f1 + m);
    for (int i = 0; i < m; i++) {
        y1[m + i] += 0.5 * h * f1[m + i];
        f1[i] = y1[m + i];
    }
}

/* Velocity Verlet (2nd order, symplectic, time-reversible). */
static double leapfrog_step(const IntegratorProblem *pb, double t, double h, const double *y0,
                            const double *f0, double *y1, double *f1, double *work)
{
    (void)work;
    kdk(pb, t, h, y0, f0, y1, f1);
    return 0.0;
}

/* Yoshida's symmetric triple jump: leapfrog with w1 h, w0 h, w1 h, where
 * w1 = 1 / (2 - 2^(1/3)) and w0 = 1 - 2 w1. work: two intermediate (y, f) pairs. */
static double yoshida4_step(const IntegratorProblem *pb, double t, double h, const double *y0,
                            const double *f0, double *y1, double *f1, double *work)
{
    static const double w1 = 1.3512071919596578, w0 = -1.7024143839193153;
    int n = pb->sys->n_state;
    double *ya = work, *fa = work + n, *yb = work + 2 * n, *fb = work + 3 * n;
    kdk(pb, t, w1 * h, y0, f0, ya, fa);
    kdk(pb, t + w1 * h, w0 * h, ya, fa, yb, fb);
    kdk(pb, t + (w1 + w0) * h, w1 * h, yb, fb, y1, f1);
    return 0.0;
}

/* ----------------------------------------------------------------------------- tables ---- */

const IntegratorClass integrator_rk4 = {
    .name = "rk4",
    .doc = "classical 4th-order Runge-Kutta, fixed step, Hermite dense output",
    .order = 4,
    .adaptive = 0,
    .needs_accel = 0,
    .work_per_var = 4,
    .evals_per_step = 4,
    .step = rk4_step,
    .dense = hermite_dense,
};

const IntegratorClass integrator_dp45 = {
    .name = "dp45",
    .doc = "Dormand-Prince 5(4), adaptive PI step control, 4th-order dense output",
    .order = 5,
    .adaptive = 1,
    .needs_accel = 0,
    .work_per_var = 6,
    .evals_per_step = 6,
    .step = dp45_step,
    .dense = dp45_dense,
};

const IntegratorClass integrator_leapfrog = {
    .name = "leapfrog",
    .doc = "velocity Verlet (kick-drift-kick), 2nd order, symplectic",
    .order = 2,
    .adaptive = 0,
    .needs_accel = 1,
    .work_per_var = 0,
    .evals_per_step = 1,
    .step = leapfrog_step,
    .dense = hermite_dense,
};

const IntegratorClass integrator_yoshida4 = {
    .name = "yoshida4",
    .doc = "Yoshida 4th-order composition of leapfrog, symplectic",
    .order = 4,
    .adaptive = 0,
    .needs_accel = 1,
    .work_per_var = 4,
    .evals_per_step = 3,
    .step = yoshida4_step,
    .dense = hermite_dense,
};

const IntegratorClass *const integrator_table[] = {
    &integrator_rk4, &integrator_dp45, &integrator_leapfrog, &integrator_yoshida4, NULL,
};

const IntegratorClass *integrator_find(const char *name)
{
    if (!name || !name[0])
        return &integrator_dp45;
    for (int i = 0; integrator_table[i]; i++) {
        if (strcmp(integrator_table[i]->name, name) == 0)
            return integrator_table[i];
    }
    return NULL;
}

void integrator_names(char *buf, size_t n)
{
    size_t k = 0;
    buf[0] = '\0';
    for (int i = 0; integrator_table[i] && k < n; i++)
        k += (size_t)snprintf(buf + k, n - k, "%s%s", i ? ", " : "", integrator_table[i]->name);
}

/* ------------------------------------------------------------------------- controller ---- */

double integrator_control(IntegratorControl *c, int order, double h, double err, int *accept)
{
    /* Gustafsson's PI exponents with Hairer's beta = 0.04; safety factor 0.9. */
    const double beta = 0.04, safety = 0.9;
    double k = 1.0 / (order + 1);
    double alpha = k - 0.75 * beta;
    double fac;

    if (!isfinite(err)) {
        *accept = 0;
        c->rejected = 1;
        return 0.2 * h;
    }
    *accept = err <= 1.0;
    if (*accept) {
        double prev = c->err_prev > 0.0 ? c->err_prev : 1e-4;
        fac = safety * pow(err, -alpha) * pow(prev, beta);
        fac = fmin(10.0, fmax(0.2, fac));
        if (c->rejected)
            fac = fmin(1.0, fac);
        c->err_prev = fmax(err, 1e-4);
        c->rejected = 0;
    } else {
        fac = fmax(0.2, safety * pow(err, -k));
        c->rejected = 1;
    }
    return h * fac;
}

/* RMS of v_i / (atol + rtol |y_i|). */
static double scaled_rms(const IntegratorProblem *pb, int n, const double *y, const double *v)
{
    double sum = 0.0;
    for (int i = 0; i < n; i++) {
        double r = v[i] / (pb->atol + pb->rtol * fabs(y[i]));
        sum += r * r;
    }
    return sqrt(sum / n);
}

double integrator_initial_step(const IntegratorProblem *pb, int order, double t, const double *y0,
                               const double *f0, double hmax, double *work)
{
    int n = pb->sys->n_state;
    double *y1 = work, *f1 = work + n;
    double d0 = scaled_rms(pb, n, y0, y0), d1 = scaled_rms(pb, n, y0, f0);

    /* First guess from |y| / |f|, then a trial Euler step to estimate the second derivative. */
    double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
    if (hmax > 0.0)
        h0 = fmin(h0, hmax);
    axpy(n, y1, y0, h0, f0);
    pb->sys->rhs(pb->sys, pb->p, t + h0, y1, f1);
    for (int i = 0; i < n; i++)
        f1[i] -= f0[i];
    double d2 = scaled_rms(pb, n, y0, f1) / h0;
    double dmax = fmax(d1, d2);
    double h1 = dmax <= 1e-15 ? fmax(1e-6, 1e-3 * h0) : pow(0.01 / dmax, 1.0 / (order + 1));
    if (!(h1 > 0.0) || !isfinite(h1))
        h1 = h0;
    double h = fmin(100.0 * h0, h1);
    return hmax > 0.0 ? fmin(h, hmax) : h;
}
