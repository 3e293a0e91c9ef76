/* The Galerkin models and their CVODE integration (solvers/core/galerkin.c,
 * integrate.c), checked against exact solutions, limits, invariants, an
 * independent integrator and each other. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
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
                enum integrate_method method)
{
    struct integrate_opts o = {t_end, dt, rtol, rtol * 1e-3, 1000000, method,
                               0};
    struct integrate_stats st;
    nhist = 0;
    nstate = galerkin_size(&g);
    const char *why = galerkin_integrate(&g, y0, &o, keep, NULL, &st);
    if (why)
        printf("FAIL integration: %s\n", why);
}

/* The linear part of (4) with the basis of g and the mass at rest at se,
 * diag(k^4) v = w^2 (I + m phi(se) phi(se)^T) v: the squared frequencies
 * in w, ascending, and with jobz 'V' the vectors v in the columns of K
 * (g.n by g.n). */
static void linear_modes(double m, double se, char jobz, double *K, double *w)
{
    int n = g.n;
    double M[MODES_MAX * MODES_MAX];
    double phi[MODES_MAX], dphi[MODES_MAX], ddphi[MODES_MAX];
    galerkin_shapes(&g, se, phi, dphi, ddphi);
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            K[i * n + j] = i == j ? g.k4[i] : 0;
            M[i * n + j] = (i == j) + m * phi[i] * phi[j];
        }
    LAPACKE_dsygv(LAPACK_ROW_MAJOR, 1, jobz, 'U', n, K, n, M, n, w);
}

/* Small amplitudes along a linear mode: alpha(t) = eps v cos(w t), with w
 * and v from the generalised eigenproblem of the Galerkin frequencies. */
static void linear_limit(void)
{
    const int n = 4;
    double m = 1, se = 0.5, K[16], w[4];
    galerkin_init(&g, MODEL_NM, n, m, se, 7.0);
    linear_modes(m, se, 'V', K, w);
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
        run(y0, 10 * period, period / 40, 1e-12, METHOD_RK8PD);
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
    run(y0, 20, 0.01, 1e-12, METHOD_RK8PD);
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
    run(y0, 20, 0.01, 1e-12, METHOD_RK8PD);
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

/* lagrangian and arclength: E conserved; the drift follows the tolerance.
 * nm1: the invariant of (9) (galerkin.h), likewise. */
static double energy_drift(enum galerkin_model model, double rtol,
                           int corrected)
{
    double y0[MAXS];
    galerkin_init(&g, model, 4, 1, 0.9, 3.52);
    if (corrected)
        galerkin_correct(&g);
    galerkin_initial(&g, 0.92, 0.1, y0);
    run(y0, 300, 0.1, rtol, METHOD_RK8PD);
    double e0 = galerkin_energy(&g, hist[0]), worst = 0;
    for (long j = 0; j < nhist; j++)
        worst = fmax(worst, fabs(galerkin_energy(&g, hist[j]) / e0 - 1));
    return worst;
}

static void energy(void)
{
    static const char *const names[] = {"nm1 (invariant of eq. 9)", "",
                                        "lagrangian", "arclength"};
    enum galerkin_model conserving[] = {MODEL_NM1, MODEL_LAGRANGIAN,
                                        MODEL_ARCLENGTH};
    /* rtol 1e-8 and 1e-12: at 1e-8 the output step (0.1) already bounds
     * rk8pd's steps of the nm1 run, so a factor of 100 in rtol need not
     * show in its drift; 10^4 does. */
    double drift = 0; /* the largest at rtol 1e-12 */
    for (int k = 0; k < 3; k++) {
        enum galerkin_model model = conserving[k];
        double loose = energy_drift(model, 1e-8, 0),
               tight = energy_drift(model, 1e-12, 0);
        drift = fmax(drift, tight);
        check_true(tight < 1e3 * 1e-12 && loose < 1e3 * 1e-8,
                   "%s: energy conserved over t = 300 to within 1000 rtol "
                   "(%.2g at 1e-8, %.2g at 1e-12)", names[model], loose,
                   tight);
        /* a drift already at rounding (1e-14) cannot shrink further */
        check_true(tight < loose / 10 || tight < 1e-13,
                   "%s: drift shrinks with rtol (%.2g -> %.2g for rtol / "
                   "10^4)", names[model], loose, tight);
    }
    /* with the static correction the completions are the Euler-Lagrange
     * equations of the same energy in a larger basis */
    for (int k = 1; k < 3; k++) {
        double tight = energy_drift(conserving[k], 1e-12, 1);
        check_true(tight < 1e3 * 1e-12, "%s with the static correction: "
                   "energy conserved to within 1000 rtol (%.2g at 1e-12)",
                   names[conserving[k]], tight);
    }
    /* the paper's truncated (3) does not conserve it (report/reading-notes.md) */
    double y0[MAXS];
    galerkin_init(&g, MODEL_NM, 4, 1, 0.9, 3.52);
    galerkin_initial(&g, 0.92, 0.1, y0);
    run(y0, 300, 0.1, 1e-10, METHOD_RK8PD);
    double e0 = galerkin_energy(&g, hist[0]), worst = 0;
    for (long j = 0; j < nhist; j++)
        worst = fmax(worst, fabs(galerkin_energy(&g, hist[j]) / e0 - 1));
    check_true(worst > 100 * drift, "nm (eqs. 3-4): energy varies by %.2g, "
                                    "far above the integration drift", worst);
}

/* rk8pd's convergence in rtol, and rk8pd against CVODE Adams, the second
 * integrator of the convergence certificates. */
static void independent(const char *name, enum galerkin_model model, int n,
                        double m, double se, double omega, double s0,
                        double vt0)
{
    static double tip[4][2001];
    double y0[MAXS];
    galerkin_init(&g, model, n, m, se, omega);
    galerkin_initial(&g, s0, vt0, y0);
    const double rtols[3] = {1e-8, 1e-10, 1e-12};
    for (int r = 0; r < 4; r++) {
        run(y0, 200, 0.1, r < 3 ? rtols[r] : 1e-12,
            r < 3 ? METHOD_RK8PD : METHOD_ADAMS);
        for (long j = 0; j < nhist; j++)
            tip[r][j] = galerkin_tip(&g, hist[j]);
    }
    double e8 = 0, e10 = 0, ecv = 0;
    for (long j = 0; j < nhist; j++) {
        e8 = fmax(e8, fabs(tip[0][j] - tip[2][j]));
        e10 = fmax(e10, fabs(tip[1][j] - tip[2][j]));
        ecv = fmax(ecv, fabs(tip[3][j] - tip[2][j]));
    }
    double scale = fabs(vt0) + fabs(s0 - se);
    /* Two integrators at 1e-12 per step; over t = 200 (about 190 periods of
     * the mass) the global errors grow to 1e-9 of the amplitude (CVODE's
     * the larger: observed 7e-9 for nm1, 3e-10 for nm): bound 1e-8. */
    check_abs(ecv / scale, 0, 1e-8, "%s: rk8pd = CVODE Adams (rtol 1e-12) "
                                    "over t = 200 (%.2g)", name, ecv / scale);
    /* Global error follows the tolerance: tightening rtol by 100 cuts the
     * error by a factor between 10 and 1000. */
    check_true(e8 / e10 > 10 && e8 / e10 < 1000,
               "%s: rk8pd rtol 1e-8 -> 1e-10 shrinks the tip error %.2g -> "
               "%.2g", name, e8, e10);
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
        run(y0, 20, 0.1, 1e-12, METHOD_RK8PD);
        for (long j = 0; j < nhist; j++)
            tip[k][j] = galerkin_tip(&g, hist[j]);
    }
    double e = 0;
    for (int j = 0; j < 201; j++)
        e = fmax(e, fabs(tip[0][j] - tip[1][j]));
    return e / (0.1 * scale);
}

/* arclength keeps (3) and adds m s'^2 w' phi_i' to (4): with the mass
 * momentarily at rest (s' = 0) its accelerations are those of nm, to
 * rounding, and with s' != 0 they differ. */
static void arclength_terms(void)
{
    double y[MAXS] = {0.83, 0, 0.05, -0.01, 0.004, 0.001, 0.3, -0.2, 0.1,
                      0.05};
    double f_nm[MAXS], f_arc[MAXS], worst = 0, apart = 0;
    for (int moving = 0; moving < 2; moving++) {
        y[1] = moving ? 0.7 : 0;
        galerkin_init(&g, MODEL_NM, 4, 1, 0.9, 3.52);
        galerkin_rhs(&g, y, f_nm);
        galerkin_init(&g, MODEL_ARCLENGTH, 4, 1, 0.9, 3.52);
        galerkin_rhs(&g, y, f_arc);
        for (int i = 0; i < 10; i++)
            *(moving ? &apart : &worst) =
                fmax(moving ? apart : worst, fabs(f_arc[i] - f_nm[i]));
    }
    check_abs(worst, 0, 1e-13, "arclength = nm when s' = 0 (largest "
                               "difference %.2g)", worst);
    check_true(apart > 1e-3, "arclength differs from nm when s' != 0 (%.2g)",
               apart);
}

/* The output grid does not shape the trajectory: a row at time t is the
 * same, bit for bit, whether dt_out is 1/8 or 1/32 (every fourth row), for
 * both integrators, because the steps are free and an output is reached
 * without changing them (solvers/core/integrate.h).  Exact equality is
 * the claim, so the tolerance is zero; the spacings are powers of two so
 * that the output times themselves are equal. */
static void grid_free(const char *name, enum integrate_method method)
{
    static double coarse[161][MAXS];
    double y0[MAXS];
    galerkin_init(&g, MODEL_NM, 4, 1, 0.9, 3.52);
    galerkin_initial(&g, 0.90001, 0.1, y0);
    run(y0, 20, 0.125, 1e-10, method);
    long rows = nhist;
    memcpy(coarse, hist, sizeof coarse);
    run(y0, 20, 0.03125, 1e-10, method);
    long differ = 0;
    for (long j = 0; j < rows; j++)
        differ += memcmp(coarse[j], hist[4 * j], nstate * sizeof **hist) != 0;
    check_true(rows == 161 && nhist == 641 && differ == 0,
               "%s: the rows at t = 0, 1/8, ..., 20 are identical with dt_out "
               "1/8 and 1/32 (%ld of %ld differ)", name, differ, rows);
}

/* The static correction (galerkin.h), by Gauss-Legendre quadrature on
 * each side of se, where every shape is smooth: unit mass, orthogonal to
 * the modes in mass, its stiffness int psi''^2 the k^4 it is given.
 * Tolerance: psi = G - c . phi cancels about log10(G(xi) / psi(xi)) digits
 * (4 to 5 here), so 1e-9 leaves a margin of about a thousand.
 * product: the integral of b_i b_j, or of b_i'' b_j'', over g's basis. */
static double product(int i, int j, int curvature)
{
    gsl_integration_glfixed_table *t = gsl_integration_glfixed_table_alloc(200);
    double sum = 0;
    for (int side = 0; side < 2; side++) {
        double lo = side ? g.se : 0, hi = side ? 1 : g.se;
        for (size_t k = 0; k < t->n; k++) {
            double x, wq, phi[MODES_MAX], dphi[MODES_MAX], ddphi[MODES_MAX];
            gsl_integration_glfixed_point(lo, hi, k, &x, &wq, t);
            galerkin_shapes(&g, x, phi, dphi, ddphi);
            sum += wq * (curvature ? ddphi[i] * ddphi[j] : phi[i] * phi[j]);
        }
    }
    gsl_integration_glfixed_table_free(t);
    return sum;
}

static void correction_shape(int n)
{
    galerkin_init(&g, MODEL_NM, n, 1, 0.9, 7.0);
    galerkin_correct(&g);
    double mass = product(n, n, 0), stiffness = product(n, n, 1), cross = 0;
    for (int i = 0; i < n; i++)
        cross = fmax(cross, fabs(product(n, i, 0)));
    check_abs(mass, 1, 1e-9, "static correction, N = %d: int psi^2 = 1 "
                             "(%.3g off)", n, mass - 1);
    check_abs(stiffness / g.k4[n], 1, 1e-9, "static correction, N = %d: "
              "int psi''^2 = its k^4 = %.6g (%.3g off)", n, g.k4[n],
              stiffness / g.k4[n] - 1);
    check_abs(cross, 0, 1e-9, "static correction, N = %d: orthogonal to "
                              "the modes (largest |int psi phi_i| %.2g)",
              n, cross);
}

/* omega_1 of the beam with the mass at rest at se, in the basis of g. */
static double linear_omega1(double m, double se)
{
    double K[MODES_MAX * MODES_MAX], w[MODES_MAX];
    linear_modes(m, se, 'N', K, w);
    return sqrt(w[0]);
}

/* The correction is the missing modes' static flexibility at se, so with
 * the mass at se the tail sum_{i>N} phi_i(se)^2 / (k_i^4 - omega^2) of the
 * frequency equation is matched through first order in omega^2 /
 * k_{N+1}^4, its error of second order, instead of dropped: omega_1's error falls from about N^-3 to about
 * N^-11.  Checked against the exact frequency equation. */
static void correction_frequency(void)
{
    double m = 1, se = 0.9, exact;
    exact_frequencies(m, se, 1, &exact);
    double plain[3], corrected[3];
    int counts[3] = {1, 2, 4};
    for (int k = 0; k < 3; k++) {
        galerkin_init(&g, MODEL_NM, counts[k], m, se, 7.0);
        plain[k] = fabs(linear_omega1(m, se) / exact - 1);
        galerkin_correct(&g);
        corrected[k] = fabs(linear_omega1(m, se) / exact - 1);
    }
    for (int k = 0; k < 3; k++)
        check_true(corrected[k] < 1e-3 * plain[k],
                   "static correction, N = %d: omega_1 of the mass at rest "
                   "at 0.9 off the exact by %.2g, plain modes %.2g",
                   counts[k], corrected[k], plain[k]);
    check_true(corrected[2] < corrected[1] / 100,
               "static correction: omega_1's error falls by more than 100 from N = 2 "
               "to 4, faster than N^-6 (%.2g, %.2g)", corrected[1], corrected[2]);
}

int main(void)
{
    correction_shape(2);
    correction_shape(8);
    correction_frequency();
    grid_free("rk8pd", METHOD_RK8PD);
    grid_free("CVODE Adams", METHOD_ADAMS);
    arclength_terms();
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
