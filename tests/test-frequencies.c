/* Natural frequencies (solvers/core/frequencies.c): four independent routes
 * checked against closed forms, against each other and for their known
 * convergence behaviour. */
#include "check.h"
#include "core/frequencies.h"
#include "core/modes.h"

/* Tip-mass frequency equation (classical closed form for s_e = 1):
 * 1 + cos b cosh b + m b (cos b sinh b - sin b cosh b) = 0, scaled by
 * cosh b so that it stays of order one. */
static double tip_mass_equation(double b, double m)
{
    return 1 / cosh(b) + cos(b) + m * b * (cos(b) * tanh(b) - sin(b));
}

int main(void)
{
    enum { F = 4 };
    double fem[12], exact[12], gal[12];

    /* Bare cantilever: k_i^2, and the classical four-decimal values. */
    const double classical[F] = {3.5160, 22.0345, 61.6972, 120.9019};
    exact_frequencies(0, 0.5, F, exact);
    fem_frequencies(0, 0.5, 20, F, fem);
    for (int i = 0; i < F; i++) {
        double k = mode_root(i + 1);
        check_rel(exact[i], k * k, 2 * DBL_EPSILON, "m = 0: exact = k_%d^2",
                  i + 1);
        check_abs(exact[i], classical[i], 0.5e-4,
                  "m = 0: exact %d rounds to the classical %.4f", i + 1,
                  classical[i]);
        /* 20 quintic elements: observed errors 2e-9 (mode 1) to 2e-10
         * relative; 1e-8 is a bound, the convergence test below the rate. */
        check_rel(fem[i], k * k, 1e-8, "m = 0: 20-element FEM %d = k^2",
                  i + 1);
    }

    /* Convergence of C2 quintic elements: eigenvalue error O(h^8).  The
     * observed order over 2 -> 4 -> 8 elements must be near 8 (finer
     * meshes reach rounding). */
    {
        double k2 = pow(mode_root(2), 2), e[3];
        for (int r = 0; r < 3; r++) {
            fem_frequencies(1.0, 0.0, 2 << r, 2, fem);
            e[r] = fem[1] - k2;
        }
        double order1 = log2(e[0] / e[1]), order2 = log2(e[1] / e[2]);
        check_true(e[0] > e[1] && e[1] > e[2] && e[2] > 0,
                   "FEM converges from above: %.3g > %.3g > %.3g", e[0], e[1],
                   e[2]);
        check_abs(order2, 8, 0.5, "FEM order of convergence %.2f, %.2f ~ 8",
                  order1, order2);
    }

    /* FEM against exact with the mass on a node of the 20-element mesh
     * (as in Table 3): the polynomials then resolve the mass as well as
     * the bare beam, so the bare beam's 20-element error of the same mode
     * (2e-12 for mode 1 up to 1.7e-10 for mode 4, growing as (k h)^8) sets
     * the scale; twice it plus 1e-11 of rounding (eps kappa(K) ~ eps n^4). */
    double bare_err[F];
    exact_frequencies(0, 0.5, F, exact);
    fem_frequencies(0, 0.5, 20, F, fem);
    for (int i = 0; i < F; i++)
        bare_err[i] = fabs(fem[i] / exact[i] - 1);
    const double nodal[][2] = {{1, 0.5}, {1, 0.9}, {1, 1.0}, {0.1, 0.05},
                               {3, 0.35}};
    for (size_t c = 0; c < sizeof nodal / sizeof nodal[0]; c++) {
        double m = nodal[c][0], se = nodal[c][1];
        exact_frequencies(m, se, F, exact);
        fem_frequencies(m, se, 20, F, fem);
        for (int i = 0; i < F; i++) {
            double lo = i ? pow(mode_root(i), 2) : 0,
                   hi = pow(mode_root(i + 1), 2);
            check_true(lo <= exact[i] && exact[i] <= hi,
                       "m = %g, se = %g: exact %d interlaces with the bare "
                       "beam", m, se, i + 1);
            check_rel(fem[i], exact[i], 1e-11 + 2 * bare_err[i],
                      "m = %g, se = %g (a node): 20-element FEM %d = exact",
                      m, se, i + 1);
        }
    }
    /* Between nodes the shear jump at the mass falls inside an element,
     * which polynomials cannot follow: the FEM stays an upper bound and
     * converges, but slowly (about h^2 to h^4). */
    const double inner[][2] = {{0.3, 0.33}, {2, 0.77}, {5, 0.123}};
    for (size_t c = 0; c < sizeof inner / sizeof inner[0]; c++) {
        double m = inner[c][0], se = inner[c][1], err[3];
        exact_frequencies(m, se, F, exact);
        for (int r = 0; r < 3; r++) {
            fem_frequencies(m, se, 10 << r, 1, fem);
            err[r] = fem[0] / exact[0] - 1;
        }
        check_true(err[0] > 0 && err[1] > 0 && err[2] > 0 &&
                       err[2] < err[0] / 10,
                   "m = %g, se = %g (between nodes): FEM above exact, errors "
                   "%.2g, %.2g, %.2g at 10, 20, 40 elements", m, se, err[0],
                   err[1], err[2]);
    }

    /* Exact roots at s_e = 1 against the classical tip-mass equation,
     * solved here by its own bisection: two routes to the same roots. */
    exact_frequencies(0.7, 1.0, F, exact);
    for (int i = 0; i < F; i++) {
        double lo = i ? mode_root(i) : 1e-3, hi = mode_root(i + 1);
        double flo = tip_mass_equation(lo, 0.7);
        for (int it = 0; it < 200; it++) {
            double mid = 0.5 * (lo + hi), fm = tip_mass_equation(mid, 0.7);
            if ((fm > 0) == (flo > 0)) {
                lo = mid;
                flo = fm;
            } else {
                hi = mid;
            }
        }
        /* Both are bisections of order-one functions whose slopes are of
         * order m b; 1e-13 allows the conditioning of the 4 x 4 determinant. */
        check_rel(sqrt(exact[i]), lo, 1e-13,
                  "tip mass 0.7: exact root %d solves the tip-mass equation",
                  i + 1);
    }

    /* Galerkin: an upper bound that decreases monotonically with N (a
     * Rayleigh-Ritz property), approaching the exact value.  dsygv's
     * backward error allows eps k_N^4 in lambda, hence the slack. */
    {
        double m = 1, se = 0.5, prev[F], err[13];
        exact_frequencies(m, se, F, exact);
        for (int n = F; n <= 12; n++) {
            galerkin_frequencies(m, se, n, F, gal);
            double slack = 8 * DBL_EPSILON * pow(mode_root(n), 4);
            for (int i = 0; i < F; i++) {
                double lam = gal[i] * gal[i];
                check_true(lam >= exact[i] * exact[i] - slack &&
                               (n == F || lam <= prev[i] * prev[i] + slack),
                           "Galerkin N = %d, frequency %d: above exact and "
                           "not above N - 1", n, i + 1);
                prev[i] = gal[i];
            }
            err[n] = gal[0] / exact[0] - 1;
        }
        /* The modal coefficients of a point force fall as k_n^-4 ~ n^-4, so
         * the energy left out, and the eigenvalue error, fall as N^-3. */
        double order = log(err[6] / err[12]) / log(2.0);
        check_abs(order, 3, 0.5, "Galerkin fundamental converges as N^-%.2f "
                                 "(theory N^-3)", order);
        galerkin_frequencies(m, se, 1, 1, gal);
        check_rel(gal[0], onemode_omega1(m, se), 4 * DBL_EPSILON,
                  "Galerkin N = 1 is eq. (10)");
    }
    return check_exit();
}
