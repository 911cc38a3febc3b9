/* check.h - the tiny assertion kit of the unit tests.
 * Every check prints one line, "PASS: name" or "FAIL: name: detail"; tests/run.sh counts them.
 * A test program returns check_exit() from main, so a crash also shows up as a failure. */
#ifndef MECHANIM_CHECK_H
#define MECHANIM_CHECK_H

#include <math.h>
#include <stdio.h>

static int check_failed_count;

/* Report a boolean result under `name`. */
static inline int check_report(int ok, const char *name, const char *file, int line)
{
    if (ok) {
        printf("PASS: %s\n", name);
    } else {
        printf("FAIL: %s (%s:%d)\n", name, file, line);
        check_failed_count++;
    }
    fflush(stdout);
    return ok;
}

/* CHECK(name, condition) */
#define CHECK(name, cond) check_report(!!(cond), (name), __FILE__, __LINE__)

/* CHECK_NEAR(name, got, want, tol): |got - want| <= tol, printing both on failure. */
#define CHECK_NEAR(name, got, want, tol)                                                           \
    do {                                                                                           \
        double g_ = (got), w_ = (want), t_ = (tol);                                                \
        if (!check_report(fabs(g_ - w_) <= t_, (name), __FILE__, __LINE__))                        \
            printf("      got %.17g want %.17g tol %.3g (diff %.3g)\n", g_, w_, t_,                \
                   fabs(g_ - w_));                                                                 \
    } while (0)

/* CHECK_REL(name, got, want, rtol): relative error |got - want| / |want| <= rtol. */
#define CHECK_REL(name, got, want, rtol)                                                           \
    do {                                                                                           \
        double g_ = (got), w_ = (want), t_ = (rtol);                                               \
        double e_ = fabs(g_ - w_) / (fabs(w_) > 0 ? fabs(w_) : 1.0);                               \
        if (!check_report(e_ <= t_, (name), __FILE__, __LINE__))                                   \
            printf("      got %.17g want %.17g rel err %.3g > %.3g\n", g_, w_, e_, t_);            \
    } while (0)

static inline int check_exit(void)
{
    return check_failed_count ? 1 : 0;
}

#endif
