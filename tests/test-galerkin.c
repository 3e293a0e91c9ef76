/* The Galerkin models and their CVODE integration (solvers/core/galerkin.c,
 * integrate.c), checked against exact solutions, limits, invariants, an
 * independent integrator and each other. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <lapacke.h>
#include <string.h>

#include "check.h"
#include "core/frequencies.h"
#include "core/galerkin.h"
#include "core/integrate.h"

enum { MAXS = 2 * MODES_MAX + 2, MAXOUT = 20001 };
static struct galerkin g;
static double hist[MAXOUT][MAXS];
static long nhist;
static int nstate;

static void keep(void *ctx, double t, const double *y)
{
    (void)ctx;
    (void)t;
    memcpy(hist[nhist++], y, nstate * sizeof *y);
}

static void run(const double *y0, double t_end, double dt, double rtol,
                int bdf)
{
    struct integrate_opts o = {t_end, dt, rtol, rtol * 1e-3, 1000000, bdf, 0};
    struct integrate_stats st;
    nhist = 0;
    nstate = galerkin_size(&g);
    const char *why = galerkin_integrate(&g, y0, &o, keep, NULL, &st);
    if (why)
        printf("FAIL integration: %s\n", why);
}

/* Small amplitudes along a linear mode: alpha(t) = eps v cos(w t), with w
 * and v from the generalised eigenproblem of the Galerkin frequencies. */
static void linear_limit(void)
{
    const int n = 4;
    double m = 1, se = 0.5, K[16] = {0}, M[16], w[4];
    galerkin_init(&g, MODEL_NM, n, m, se, 7.0);
    double phi[4];
    for (int i = 0; i < n; i++) {
        double d[4];
        mode_eval(&g.mode[i], se, d);
        phi[i] = d[0];
        K[i * n + i] = g.k4[i];
    }
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            M[i * n + j] = (i == j) + m * phi[i] * phi[j];
    LAPACKE_dsygv(LAPACK_ROW_MAJOR, 1, 'V', 'U', n, K, n, M, n, w);
    double ref[4];
    galerkin_frequencies(m, se, n, n, ref);
    for (int k = 0; k < 2; k++) {
        double omega = sqrt(w[k]), eps = 1e-7, y0[MAXS] = {se, 0};
        double vmax = 0;
        for (int i = 0; i < n; i++) {
            y0[2 + i] = eps * K[i * n + k];
            vmax = fmax(vmax, fabs(K[i * n + k]));
        }
        double period = 2 * M_PI / omega;
        run(y0, 10 * period, period / 40, 1e-12, 0);
        double worst = 0;
        for (long j = 0; j < nhist; j++) {
            double c = cos(omega * j * period / 40);
            for (int i = 0; i < n; i++)
                worst = fmax(worst, fabs(hist[j][2 + i] - y0[2 + i] * c));
        }
        /* nonlinear terms are O(eps^2) relative: 1e-7, plus the
         * integration error: 1e-6 of the amplitude covers both */
        check_abs(worst / (eps * vmax), 0, 1e-6,
                  "linear limit: mode %d oscillates at the Galerkin frequency "
                  "%.6f for 10 periods (error %.2g)", k + 1, ref[k],
                  worst / (eps * vmax));
    }
}

/* With the beam at rest the mass is a harmonic oscillator for any m, and
 * with m = 0 the beam is a set of harmonic modes whatever the mass does. */
static void decoupled(void)
{
    double omega = 5.8, y0[MAXS] = {0};
    galerkin_init(&g, MODEL_NM, 4, 1, 0.5, omega);
    y0[0] = 0.52;
    run(y0, 20, 0.01, 1e-12, 0);
    double worst = 0, beam = 0;
    for (long j = 0; j < nhist; j++) {
        worst = fmax(worst, fabs(hist[j][0] - 0.5 - 0.02 * cos(omega * j * 0.01)));
        for (int i = 2; i < 10; i++)
            beam = fmax(beam, fabs(hist[j][i]));
    }
    check_abs(worst / 0.02, 0, 1e-8, "beam at rest: s - se = 0.02 cos(omega t) "
                                     "(error %.2g)", worst / 0.02);
    check_true(beam == 0, "beam at rest stays at rest (max |alpha| %g)", beam);

    galerkin_init(&g, MODEL_NM, 4, 0, 0.5, omega);
    galerkin_initial(&g, 0.5, 0.1, y0);
    run(y0, 20, 0.01, 1e-12, 0);
    double w1 = pow(g.mode[0].k, 2);
    worst = beam = 0;
    for (long j = 0; j < nhist; j++) {
        worst = fmax(worst, fabs(hist[j][2] - 0.05 * cos(w1 * j * 0.01)));
        for (int i = 3; i < 6; i++)
            beam = fmax(beam, fabs(hist[j][i]));
    }
    check_abs(worst / 0.05, 0, 1e-8, "m = 0: alpha_1 = 0.05 cos(k1^2 t), the "
                                     "bare cantilever (error %.2g)", worst / 0.05);
    check_true(beam == 0, "m = 0: the other modes stay at rest");
}

/* lagrangian: E conserved; the drift follows the tolerance. */
static double energy_drift(double rtol)
{
    double y0[MAXS];
    galerkin_init(&g, MODEL_LAGRANGIAN, 4, 1, 0.9, 3.52);
    galerkin_initial(&g, 0.92, 0.1, y0);
    run(y0, 300, 0.1, rtol, 0);
    double e0 = galerkin_energy(&g, hist[0]), worst = 0;
    for (long j = 0; j < nhist; j++)
        worst = fmax(worst, fabs(galerkin_energy(&g, hist[j]) / e0 - 1));
    return worst;
}

static void energy(void)
{
    double d8 = energy_drift(1e-8), d10 = energy_drift(1e-10);
    check_true(d10 < 1e3 * 1e-10 && d8 < 1e3 * 1e-8,
               "lagrangian: energy conserved over t = 300 to within 1000 rtol "
               "(%.2g at 1e-8, %.2g at 1e-10)", d8, d10);
    check_true(d10 < d8 / 10, "lagrangian: drift shrinks with rtol (%.2g -> "
                              "%.2g for rtol / 100)", d8, d10);
    /* the paper's truncated (3) does not conserve it (NOTES.md) */
    double y0[MAXS];
    galerkin_init(&g, MODEL_NM, 4, 1, 0.9, 3.52);
    galerkin_initial(&g, 0.92, 0.1, y0);
    run(y0, 300, 0.1, 1e-10, 0);
    double e0 = galerkin_energy(&g, hist[0]), worst = 0;
    for (long j = 0; j < nhist; j++)
        worst = fmax(worst, fabs(galerkin_energy(&g, hist[j]) / e0 - 1));
    check_true(worst > 100 * d10, "nm (eqs. 3-4): energy varies by %.2g, "
                                  "far above the integration drift", worst);
}

static int gsl_rhs(double t, const double y[], double f[], void *p)
{
    (void)t;
    return galerkin_rhs(p, y, f) == 0 ? GSL_SUCCESS : GSL_EBADFUNC;
}

/* CVODE against GSL's rk8pd, and CVODE's own convergence in rtol. */
static void independent(const char *name, enum galerkin_model model, int n,
                        double m, double se, double omega, double s0,
                        double vt0)
{
    static double tip[3][2001];
    double y0[MAXS];
    galerkin_init(&g, model, n, m, se, omega);
    galerkin_initial(&g, s0, vt0, y0);
    const double rtols[3] = {1e-8, 1e-10, 1e-12};
    for (int r = 0; r < 3; r++) {
        run(y0, 200, 0.1, rtols[r], 0);
        for (long j = 0; j < nhist; j++)
            tip[r][j] = galerkin_tip(&g, hist[j]);
    }
    double e8 = 0, e10 = 0, egsl = 0, y[MAXS], t = 0;
    memcpy(y, y0, sizeof y);
    gsl_odeiv2_system sys = {gsl_rhs, NULL, galerkin_size(&g), &g};
    gsl_odeiv2_driver *d = gsl_odeiv2_driver_alloc_y_new(
        &sys, gsl_odeiv2_step_rk8pd, 1e-3, 1e-16, 1e-13);
    for (long j = 0; j < nhist; j++) {
        if (j)
            gsl_odeiv2_driver_apply(d, &t, j * 0.1, y);
        e8 = fmax(e8, fabs(tip[0][j] - tip[2][j]));
        e10 = fmax(e10, fabs(tip[1][j] - tip[2][j]));
        egsl = fmax(egsl, fabs(galerkin_tip(&g, y) - tip[2][j]));
    }
    gsl_odeiv2_driver_free(d);
    double scale = fabs(vt0) + fabs(s0 - se);
    /* Two integrators at 1e-12 and 1e-13 per step; over t = 200 (about
     * 190 periods of the mass) the global errors grow to 1e-9 of the
     * amplitude (observed 7e-9 for nm1, 3e-10 for nm): bound 1e-8. */
    check_abs(egsl / scale, 0, 1e-8, "%s: CVODE (rtol 1e-12) = GSL rk8pd "
                                     "(rtol 1e-13) over t = 200 (%.2g)", name,
              egsl / scale);
    /* Global error follows the tolerance: tightening rtol by 100 cuts the
     * error by a factor between 10 and 1000. */
    check_true(e8 / e10 > 10 && e8 / e10 < 1000,
               "%s: rtol 1e-8 -> 1e-10 shrinks the tip error %.2g -> %.2g",
               name, e8, e10);
}

/* nm with N = 1 keeps every nonlinear term that (9) expands to second
 * order: their difference, relative to the amplitude, falls as A^2. */
static double nm_vs_nm1(double scale)
{
    static double tip[2][201];
    for (int k = 0; k < 2; k++) {
        double y0[MAXS];
        galerkin_init(&g, k ? MODEL_NM1 : MODEL_NM, 1, 1, 0.5, 5.8);
        galerkin_initial(&g, 0.5 + 0.02 * scale, 0.1 * scale, y0);
        run(y0, 20, 0.1, 1e-12, 0);
        for (long j = 0; j < nhist; j++)
            tip[k][j] = galerkin_tip(&g, hist[j]);
    }
    double e = 0;
    for (int j = 0; j < 201; j++)
        e = fmax(e, fabs(tip[0][j] - tip[1][j]));
    return e / (0.1 * scale);
}

int main(void)
{
    linear_limit();
    decoupled();
    energy();
    double w1;
    fem_frequencies(1, 0.9, 20, 1, &w1);
    independent("Fig. 2 case (nm1)", MODEL_NM1, 1, 1, 0.5,
                2 * onemode_omega1(1, 0.5), 0.50001, 0.1);
    independent("Fig. 14 case (nm, N = 4)", MODEL_NM, 4, 1, 0.9, 2 * w1,
                0.90001, 0.1);
    double r1 = nm_vs_nm1(1), r2 = nm_vs_nm1(0.5);
    check_abs(r1 / r2, 4, 0.5, "nm (N = 1) - nm1 relative to the amplitude: "
                               "%.2g -> %.2g when halved, ratio %.2f ~ 4 = 2^2",
              r1, r2, r1 / r2);
    return check_exit();
}
