/* Benchmark of issue 4: the Figure 14 case (m = 1, s_e = 0.9, s0 = 0.90001,
 * vt0 = 0.1, N = 4, omega = 2 x FEM omega_1) over t in [0, 3000].
 *
 * A tight reference (CVODE Adams at rtol 1e-13), then in the same process
 * the baseline, GSL's rk8pd at rtol 1e-11 with the same right-hand side,
 * and CVODE Adams and BDF at several rtol: wall time, steps, RHS
 * evaluations and the largest tip-deflection error against the reference
 * at the output times.  The speed goal: CVODE at an rtol whose error is
 * within 1e-7 at least 20 times faster than the baseline. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "core/frequencies.h"
#include "core/galerkin.h"
#include "core/integrate.h"

enum { OUTPUTS = 30000 };
static const double T_END = 3000, DT = T_END / OUTPUTS;
static struct galerkin g;
static double reference[OUTPUTS + 1], trial[OUTPUTS + 1];

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

static void keep_tip(void *ctx, double t, const double *y)
{
    ((double *)ctx)[(long)lround(t / DT)] = galerkin_tip(&g, y);
}

static double max_error(void)
{
    double e = 0;
    for (int i = 0; i <= OUTPUTS; i++)
        e = fmax(e, fabs(trial[i] - reference[i]));
    return e;
}

static int gsl_rhs(double t, const double y[], double f[], void *p)
{
    (void)t;
    return galerkin_rhs(p, y, f) == 0 ? GSL_SUCCESS : GSL_EBADFUNC;
}

static double cvode_run(int bdf, double rtol, double *out,
                        struct integrate_stats *st)
{
    double y0[10];
    galerkin_initial(&g, 0.90001, 0.1, y0);
    struct integrate_opts o = {T_END, DT, rtol, rtol * 1e-2, 1000000, bdf, 0};
    double t0 = now();
    const char *why = galerkin_integrate(&g, y0, &o, keep_tip, out, st);
    if (why) {
        fprintf(stderr, "bench: %s\n", why);
        exit(1);
    }
    return now() - t0;
}

int main(void)
{
    double w1;
    fem_frequencies(1, 0.9, 20, 1, &w1);
    galerkin_init(&g, MODEL_NM, 4, 1, 0.9, 2 * w1);
    struct integrate_stats st;
    printf("galerkin bench: Figure 14 case, N = 4, t in [0, %g], %d outputs\n",
           T_END, OUTPUTS);
    double tref = cvode_run(0, 1e-13, reference, &st);
    printf("reference: CVODE Adams rtol 1e-13, %.2f s, %ld steps\n", tref,
           st.steps);

    /* baseline: GSL rk8pd, rtol 1e-11, same equations */
    gsl_odeiv2_system sys = {gsl_rhs, NULL, 10, &g};
    gsl_odeiv2_driver *d = gsl_odeiv2_driver_alloc_y_new(
        &sys, gsl_odeiv2_step_rk8pd, 1e-3, 1e-13, 1e-11);
    double y[10], t = 0;
    galerkin_initial(&g, 0.90001, 0.1, y);
    double t0 = now();
    trial[0] = galerkin_tip(&g, y);
    for (int i = 1; i <= OUTPUTS; i++) {
        if (gsl_odeiv2_driver_apply(d, &t, i * DT, y) != GSL_SUCCESS) {
            fprintf(stderr, "bench: rk8pd failed at t = %g\n", t);
            return 1;
        }
        trial[i] = galerkin_tip(&g, y);
    }
    double tbase = now() - t0;
    double ebase = max_error();
    printf("baseline: GSL rk8pd rtol 1e-11: %.2f s, tip error %.2e\n", tbase,
           ebase);
    gsl_odeiv2_driver_free(d);

    printf("\n%-6s %-7s %9s %9s %10s %11s %8s\n", "method", "rtol",
           "time (s)", "steps", "RHS evals", "tip error", "speed-up");
    double best = 0, best_rtol = 0;
    const char *best_method = "none";
    for (int bdf = 0; bdf <= 1; bdf++)
        for (double rtol = 1e-8; rtol >= 0.9e-12; rtol /= 10) {
            double time = cvode_run(bdf, rtol, trial, &st);
            double e = max_error();
            printf("%-6s %-7.0e %9.2f %9ld %10ld %11.2e %8.2f\n",
                   bdf ? "bdf" : "adams", rtol, time, st.steps, st.rhs, e,
                   tbase / time);
            if (e <= 1e-7 && tbase / time > best) {
                best = tbase / time;
                best_rtol = rtol;
                best_method = bdf ? "bdf" : "adams";
            }
        }
    printf("\ngalerkin bench: fastest within 1e-7 of the reference: %s at "
           "rtol %.0e, %.2f times the rk8pd baseline (goal >= 20)\n",
           best_method, best_rtol, best);
    return 0;
}
