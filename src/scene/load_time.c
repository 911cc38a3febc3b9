/* load_time.c - the [integrator] and [time] sections: the method and its tolerances, the
 * simulated span, the video's length and rate, and the curve resolution. */
#include "scene/loader.h"

#include "scene/values.h"
#include "sim/integrator.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

int load_integrator(Loader *L)
{
    Scene *s = L->s;
    int sec = inifile_find_section(&L->ini, "integrator");
    strcpy(s->method, "dp45");
    IniEntry *e = loader_take(L, sec, "method");
    if (e) {
        /* the names and the separable-system rule come from the integrator table */
        const IntegratorClass *ic = integrator_find(e->value);
        char names[128];
        integrator_names(names, sizeof names);
        if (!ic || !e->value[0])
            return loader_fail(L, e, "unknown method '%s' (%s)", e->value, names);
        if (ic->needs_accel && !s->sys->accel)
            return loader_fail(L, e, "method '%s' needs a separable system; '%s' is not", e->value,
                               s->sys->name);
        snprintf(s->method, sizeof s->method, "%s", ic->name);
    }
    s->sim.method = s->method;
    double rtol = 0, atol = 0, dt = 0, max_step = 0, max_drift = SIM_DEFAULT_MAX_DRIFT;
    int rc = loader_num(L, sec, "max_drift", &max_drift);
    IniEntry *ed = loader_take(L, sec, "max_drift");
    if (!rc && ed && !(max_drift >= 0 && max_drift <= 1))
        return loader_fail(L, ed, "must be in [0, 1] (0: no check), not %g", max_drift);
    /* 0 turns the check off; SimOptions reads 0 as the default, < 0 as off */
    s->sim.max_drift = max_drift > 0 ? max_drift : -1;
    if (!rc)
        rc = loader_num(L, sec, "rtol", &rtol);
    if (!rc)
        rc = loader_num(L, sec, "atol", &atol);
    if (!rc)
        rc = loader_num(L, sec, "dt", &dt);
    if (!rc)
        rc = loader_num(L, sec, "max_step", &max_step);
    if (rc)
        return rc;
    if (rtol < 0 || atol < 0 || dt < 0 || max_step < 0)
        return loader_fail(L,
                           loader_take(L, sec,
                                       rtol < 0   ? "rtol"
                                       : atol < 0 ? "atol"
                                       : dt < 0   ? "dt"
                                                  : "max_step"),
                           "must not be negative");
    if (!integrator_find(s->method)->adaptive && dt == 0) {
        snprintf(L->err, L->errsz, "%s: [integrator] method %s needs a fixed step 'dt'",
                 L->ini.path, s->method);
        return -EINVAL;
    }
    s->sim.rtol = rtol, s->sim.atol = atol, s->sim.dt = dt, s->sim.max_step = max_step;
    return 0;
}

/* [time] hold = S (both ends) or hold = START, END: video seconds the first and the last
 * frame stay. */
static int load_hold(Loader *L, int sec)
{
    Scene *s = L->s;
    s->hold[0] = s->hold[1] = SCENE_DEFAULT_HOLD;
    IniEntry *e = loader_take(L, sec, "hold");
    if (!e)
        return 0;
    char items[8][VALUES_ITEM_MAX], w[320];
    int n = values_split(e->value, items, 8);
    if (n != 1 && n != 2)
        return loader_fail(L, e, "expected the seconds of both holds, or of the start and the end");
    loader_where(L, e, w, sizeof w);
    for (int i = 0; i < n; i++) {
        int rc = scope_eval(L->s->scope, items[i], w, &s->hold[i], L->err, L->errsz);
        if (rc < 0)
            return rc;
        if (!(s->hold[i] >= 0 && s->hold[i] <= 60))
            return loader_fail(L, e, "a hold must be in [0, 60] s, not %g", s->hold[i]);
    }
    if (n == 1)
        s->hold[1] = s->hold[0];
    return 0;
}

/* [time] clock = yes | no and unit = TEXT (the clock's unit, "s" by default). */
static int load_clock(Loader *L, int sec)
{
    Scene *s = L->s;
    s->clock = 1;
    snprintf(s->time_unit, sizeof s->time_unit, "s");
    int rc = loader_bool(L, sec, "clock", &s->clock);
    if (!rc)
        rc = loader_text(L, sec, "unit", s->time_unit, sizeof s->time_unit);
    return rc;
}

int load_time(Loader *L)
{
    Scene *s = L->s;
    int sec = inifile_find_section(&L->ini, "time");
    IniEntry *e1 = loader_take(L, sec, "t1"), *es = loader_take(L, sec, "speed"),
             *ed = loader_take(L, sec, "duration"), *e;
    if (!e1) {
        snprintf(L->err, L->errsz, "%s: [time] needs 't1', the end of the simulated span",
                 L->ini.path);
        return -EINVAL;
    }
    double fps = 30, samples = 2000;
    s->t0 = 0;
    int rc = loader_num(L, sec, "t0", &s->t0);
    if (!rc)
        rc = loader_eval(L, e1, &s->t1);
    if (!rc)
        rc = loader_num(L, sec, "fps", &fps);
    if (!rc)
        rc = loader_num(L, sec, "samples", &samples);
    if (rc)
        return rc;
    if (!(s->t1 > s->t0))
        return loader_fail(L, e1, "t1 = %g must be after t0 = %g", s->t1, s->t0);
    if ((e = loader_take(L, sec, "fps")) && (fps < 1 || fps > 240 || fps != floor(fps)))
        return loader_fail(L, e, "fps must be a whole number in [1, 240], not %g", fps);
    if ((e = loader_take(L, sec, "samples")) && !(samples >= 16 && samples <= SCENE_MAX_SAMPLES))
        return loader_fail(L, e, "samples must be in [16, %d], not %g", SCENE_MAX_SAMPLES, samples);
    s->fps = (int)fps;
    s->samples = (int)samples;
    /* the command line (line 0) wins when both speed and duration are given */
    if (es && ed && es->line > 0 && ed->line > 0)
        return loader_fail(L, ed, "give either speed or duration, not both");
    double span = s->t1 - s->t0, v;
    if (ed && (!es || ed->line == 0)) {
        if ((rc = loader_eval(L, ed, &v)) < 0)
            return rc;
        if (!(v > 0) || v > 3600)
            return loader_fail(L, ed, "duration must be in (0, 3600] s, not %g", v);
        s->duration = v, s->speed = span / v;
    } else if (es) {
        if ((rc = loader_eval(L, es, &v)) < 0)
            return rc;
        if (!(v > 0) || span / v > 3600)
            return loader_fail(L, es, "speed %g gives a video of %g s (at most 3600)", v, span / v);
        s->speed = v, s->duration = span / v;
    } else {
        s->duration = 10, s->speed = span / 10;
    }
    rc = load_hold(L, sec);
    return rc ? rc : load_clock(L, sec);
}

/* Every run keeps `samples` points: their total is bounded (SCENE_MAX_CURVE_POINTS). */
int load_check_curve_points(Loader *L)
{
    const Scene *s = L->s;
    if ((long)s->samples * s->n_members <= SCENE_MAX_CURVE_POINTS)
        return 0;
    int sec = inifile_find_section(&L->ini, "time");
    IniEntry *e = loader_take(L, sec, "samples");
    char msg[200];
    snprintf(msg, sizeof msg,
             "%d samples for each of %d runs are %ld curve points; at most %d in all (%d samples "
             "per run)",
             s->samples, s->n_members, (long)s->samples * s->n_members, SCENE_MAX_CURVE_POINTS,
             SCENE_MAX_CURVE_POINTS / s->n_members);
    return e ? loader_fail(L, e, "%s", msg) : loader_sec_fail(L, sec, "%s", msg);
}
