/* Work-precision benchmark of the Galerkin integration (issue 11).
 *
 * Two cases, each against a reference run of rk8pd at rtol 1e-13 (whose own
 * error is estimated by a run at 1e-14):
 *   - Figure 14 (eqs. 3-4, N = 4, m = 1, s_e = 0.9, s0 = 0.90001,
 *     vt0 = 0.1, omega = 2 x FEM omega_1) over t in [0, 1000];
 *   - Figure 4 (NM1, eq. 9, m = 1, s_e = 0.5, s0 = 0.53, vt0 = 1e-5,
 *     omega = 2 x one-mode omega_1) over t in [0, 3000].
 * For each method (rk8pd, adams, bdf) and rtol: wall time, steps, RHS
 * evaluations, ns per evaluation (the integrator's work included) and the
 * final-state error (the larger of |s| and |tip| differences).  The RHS
 * alone is timed over 10^6 calls, with the mass near the modes' base point
 * and moved beyond it (solvers/core/modes.h).
 *
 * The goal: the Figure 14 case as its parameter file integrates it (the
 * file of the registry's case that Figure 14 draws, BENCH_CASE, from make)
 * (method, rtol, atol, output step) reaches final s and tip within 1e-9 of
 * the reference, at least 6x faster than the baseline timed in the same
 * process: a plain GSL rk8pd program (gsl_odeiv2_driver, rtol 1e-11) whose
 * RHS assembles the (N+1) x (N+1) mass matrix of (3)-(4) and solves it by
 * LU.  Exit 1 when the goal is missed, after printing everything.
 *
 * `bench-galerkin quick` runs the goal and two rtols per method only.
 * `bench-galerkin -o FILE` also writes the work-precision table. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "core/err.h"
#include "core/frequencies.h"
#include "core/galerkin.h"
#include "core/grid.h"
#include "core/integrate.h"
#include "core/out.h"
#include "core/params.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

struct bcase {
    const char *name;
    enum galerkin_model model;
    int modes;
    double m, se, s0, vt0, omega, t_end, dt_out;
    struct galerkin g;
    double final[2]; /* s and tip at t_end, of the last run */
};

static void keep_final(void *ctx, double t, const double *y)
{
    struct bcase *c = ctx;
    if (t >= c->t_end * (1 - 1e-12)) {
        c->final[0] = c->model == MODEL_NM1 ? c->se + y[0] : y[0];
        c->final[1] = galerkin_tip(&c->g, y);
    }
}

struct run {
    double seconds, error;
    struct integrate_stats st;
};

static struct run integrate(struct bcase *c, enum integrate_method method,
                            double rtol, double atol, const double *ref)
{
    double y0[2 * MODES_MAX + 2];
    galerkin_init(&c->g, c->model, c->modes, c->m, c->se, c->omega);
    galerkin_initial(&c->g, c->s0, c->vt0, y0);
    struct integrate_opts o = {c->t_end, c->dt_out, rtol, atol, 10000000,
                               method, 0};
    struct run r;
    double t0 = now();
    const char *why = galerkin_integrate(&c->g, y0, &o, keep_final, c, &r.st);
    r.seconds = now() - t0;
    if (why)
        die_runtime("%s %s rtol %g: %s", c->name,
                    integrate_method_name[method], rtol, why);
    r.error = ref ? fmax(fabs(c->final[0] - ref[0]),
                         fabs(c->final[1] - ref[1]))
                  : 0;
    return r;
}

/* ------------------------------------------------- the dense baseline --- */
/* (3)-(4) as a general linear system for (s'', a''):
 *   [1        w' phi^T      ] (s'')   (-omega^2 (s - s_e)                  )
 *   [m phi w' I + m phi phi^T] (a'') = (-k^4 a - m phi (2 s' phi'.a' +
 *                                        s'^2 w''))                          */
struct dense {
    struct galerkin *g;
    gsl_matrix *M;
    gsl_vector *b, *x;
    gsl_permutation *perm;
};

static int dense_rhs(double t, const double y[], double f[], void *data)
{
    (void)t;
    struct dense *d = data;
    struct galerkin *g = d->g;
    int n = g->n;
    const double *a = y + 2, *ad = y + 2 + n;
    double s = y[0], sd = y[1], m = g->m, phi[MODES_MAX];
    double w1 = 0, w2 = 0, w1dot = 0;
    for (int i = 0; i < n; i++) {
        double v[4];
        mode_eval(&g->mode[i], s, v);
        phi[i] = v[0];
        w1 += v[1] * a[i];
        w2 += v[2] * a[i];
        w1dot += v[1] * ad[i];
    }
    gsl_matrix_set(d->M, 0, 0, 1);
    gsl_vector_set(d->b, 0, -g->omega * g->omega * (s - g->se));
    for (int i = 0; i < n; i++) {
        gsl_matrix_set(d->M, 0, 1 + i, w1 * phi[i]);
        gsl_matrix_set(d->M, 1 + i, 0, m * phi[i] * w1);
        for (int j = 0; j < n; j++)
            gsl_matrix_set(d->M, 1 + i, 1 + j, (i == j) + m * phi[i] * phi[j]);
        gsl_vector_set(d->b, 1 + i,
                       -g->k4[i] * a[i] -
                           m * phi[i] * (2 * sd * w1dot + sd * sd * w2));
    }
    int sign;
    if (gsl_linalg_LU_decomp(d->M, d->perm, &sign) ||
        gsl_linalg_LU_solve(d->M, d->perm, d->b, d->x))
        return GSL_EBADFUNC;
    f[0] = sd;
    f[1] = gsl_vector_get(d->x, 0);
    for (int i = 0; i < n; i++) {
        f[2 + i] = ad[i];
        f[2 + n + i] = gsl_vector_get(d->x, 1 + i);
    }
    return GSL_SUCCESS;
}

static struct run dense_baseline(struct bcase *c, const double *ref)
{
    int n = c->modes, size = 2 * n + 2;
    galerkin_init(&c->g, MODEL_NM, n, c->m, c->se, c->omega);
    struct dense d = {&c->g, gsl_matrix_alloc(n + 1, n + 1),
                      gsl_vector_alloc(n + 1), gsl_vector_alloc(n + 1),
                      gsl_permutation_alloc(n + 1)};
    gsl_odeiv2_system sys = {dense_rhs, NULL, (size_t)size, &d};
    gsl_odeiv2_driver *drv = gsl_odeiv2_driver_alloc_y_new(
        &sys, gsl_odeiv2_step_rk8pd, 1e-3, 1e-13, 1e-11);
    double y[2 * MODES_MAX + 2], t = 0;
    galerkin_initial(&c->g, c->s0, c->vt0, y);
    long outputs = (long)grid_intervals(c->t_end, c->dt_out);
    struct run r = {0};
    double t0 = now();
    for (long i = 1; i <= outputs; i++)
        if (gsl_odeiv2_driver_apply(drv, &t, i * c->dt_out, y) != GSL_SUCCESS)
            die_runtime("baseline failed at t = %g", t);
    r.seconds = now() - t0;
    r.error = fmax(fabs(y[0] - ref[0]), fabs(galerkin_tip(&c->g, y) - ref[1]));
    gsl_odeiv2_driver_free(drv);
    gsl_matrix_free(d.M);
    gsl_vector_free(d.b);
    gsl_vector_free(d.x);
    gsl_permutation_free(d.perm);
    return r;
}

/* ns per call of the RHS alone, at the case's initial state: with the
 * mass within the reach of the modes' base point (as most stages of a step
 * are: modes.h), and with it moved beyond it every call. */
static double rhs_ns(struct bcase *c, double move)
{
    double y[2 * MODES_MAX + 2], f[2 * MODES_MAX + 2], sink = 0;
    galerkin_init(&c->g, c->model, c->modes, c->m, c->se, c->omega);
    galerkin_initial(&c->g, c->s0, c->vt0, y);
    enum { CALLS = 1000000 };
    double t0 = now();
    for (int i = 0; i < CALLS; i++) {
        y[0] += i % 2 ? move : -move; /* a new state each call */
        galerkin_rhs(&c->g, y, f);
        sink += f[1];
    }
    double ns = (now() - t0) / CALLS * 1e9;
    return isfinite(sink) ? ns : NAN;
}

static void row(FILE *out, const struct bcase *c, const char *method,
                double rtol, const struct run *r)
{
    printf("  %-6s %-7.0e %8.3f %9ld %10ld %8.1f %11.2e\n", method, rtol,
           r->seconds, r->st.steps, r->st.rhs,
           r->st.rhs ? 1e9 * r->seconds / r->st.rhs : 0, r->error);
    if (out)
        fprintf(out, "%s %s %.0e %.6g %ld %ld %.6g\n", c->name, method, rtol,
                r->seconds, r->st.steps, r->st.rhs, r->error);
}

/* Work-precision curve of every method; returns the reference. */
static void curve(struct bcase *c, int quick, FILE *out, double *ref)
{
    struct run r14 = integrate(c, METHOD_RK8PD, 1e-14, 1e-20, NULL);
    double ref14[2] = {c->final[0], c->final[1]};
    struct run r13 = integrate(c, METHOD_RK8PD, 1e-13, 1e-19, ref14);
    ref[0] = c->final[0];
    ref[1] = c->final[1];
    printf("%s: reference rk8pd rtol 1e-13 (%.2f s), within %.1e of rtol "
           "1e-14 (%.2f s); RHS %.0f ns a call, %.0f ns moving the modes' "
           "base point\n",
           c->name, r13.seconds, r13.error, r14.seconds, rhs_ns(c, 1e-12),
           rhs_ns(c, 0.01));
    printf("  %-6s %-7s %8s %9s %10s %8s %11s\n", "method", "rtol", "time/s",
           "steps", "RHS evals", "ns/eval", "final err");
    for (int m = 0; m < 3; m++)
        for (int k = quick ? 8 : 6; k <= (quick ? 10 : 12); k += quick ? 2 : 1) {
            double rtol = pow(10, -k);
            struct run r = integrate(c, (enum integrate_method)m, rtol,
                                     rtol * 1e-2, ref);
            row(out, c, integrate_method_name[m], rtol, &r);
        }
}

int main(int argc, char **argv)
{
    err_set_program("bench-galerkin");
    int quick = argc > 1 && strcmp(argv[1], "quick") == 0;
    FILE *out = NULL;
    if (argc > 2 && strcmp(argv[1], "-o") == 0 && !(out = fopen(argv[2], "w")))
        die_input("cannot write %s", argv[2]);
    if (out)
        fprintf(out, "# bench-galerkin: work-precision, final-state error "
                     "against rk8pd at rtol 1e-13\ncase method rtol seconds "
                     "steps rhs_evals error\n");
    double w1;
    if (fem_frequencies(1, 0.9, 20, 1, &w1))
        die_runtime("LAPACK failed");
    struct bcase fig14 = {"fig14", MODEL_NM, 4, 1, 0.9, 0.90001, 0.1, 2 * w1,
                          1000, 0.05, {0}, {0}};
    struct bcase fig04 = {"fig04", MODEL_NM1, 1, 1, 0.5, 0.53, 1e-5,
                          2 * onemode_omega1(1, 0.5), 3000, 0.02, {0}, {0}};
    double ref14[2], ref04[2];
    curve(&fig14, quick, out, ref14);
    curve(&fig04, quick, out, ref04);

    /* The goal, at the settings of the case's file. */
    static const struct par_use use[] = {
        {"rtol", PAR_REQUIRED}, {"atol", PAR_REQUIRED},
        {"method", "rk8pd"},    {"dt_out", PAR_REQUIRED},
        {"modes", PAR_REQUIRED},
    };
    const char *file = getenv("BENCH_CASE");
    if (!file || !*file)
        die_input("BENCH_CASE: the parameter file of the Figure 14 case "
                  "(make bench-quick sets it)");
    struct params *p = params_read(use, 5, file, 0, NULL);
    fig14.dt_out = par_real(p, "dt_out");
    fig14.modes = (int)par_int(p, "modes");
    enum integrate_method method = integrate_method_named(par_word(p, "method"));
    double rtol = par_real(p, "rtol"), atol = par_real(p, "atol");
    /* Three alternating pairs, the fastest of each: the machine's load
     * changes from second to second, and slows a run, never speeds it. */
    struct run base = dense_baseline(&fig14, ref14);
    struct run ours = integrate(&fig14, method, rtol, atol, ref14);
    for (int pair = 1; pair < 3; pair++) {
        struct run b = dense_baseline(&fig14, ref14);
        struct run o = integrate(&fig14, method, rtol, atol, ref14);
        base.seconds = fmin(base.seconds, b.seconds);
        ours.seconds = fmin(ours.seconds, o.seconds);
    }
    double speedup = base.seconds / ours.seconds;
    int met = speedup >= 6 && ours.error <= 1e-9;
    printf("\nbaseline: plain GSL rk8pd, dense LU RHS, rtol 1e-11: %.2f s "
           "(fastest of 3, alternating with ours), "
           "final error %.2e\n", base.seconds, base.error);
    printf("%s (%s, rtol %g, atol %g): %.3f s, final error "
           "%.2e\n", file, integrate_method_name[method], rtol, atol, ours.seconds,
           ours.error);
    printf("galerkin bench: %.2f times the baseline at final error %.2e (goal "
           ">= 6 at <= 1e-9): %s\n", speedup, ours.error,
           met ? "met" : "MISSED");
    params_free(p);
    if (out)
        fclose(out);
    return met ? 0 : 1;
}
