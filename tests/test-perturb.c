/* The closed-form perturbation solution (solvers/core/perturb.c) and its
 * elliptic functions (solvers/core/elliptic.c), checked independently:
 * against GSL (which also pins down each library's modulus/parameter
 * convention), against direct numerical integration of the modulation
 * equations, against its own invariants, and against the qualitative
 * findings of Section 5 of the paper. */
#include <complex.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_sf_elljac.h>
#include <gsl/gsl_sf_ellint.h>

#include "check.h"
#include "core/elliptic.h"
#include "core/perturb.h"

static void elliptic_functions(void)
{
    /* GSL: gsl_sf_ellint_Kcomp takes the modulus k, gsl_sf_elljac_e the
     * parameter m = k^2.  Our functions take m1 = 1 - m.  sn(K) = 1 ties the
     * three conventions together. */
    for (double m = 0.1; m < 0.95; m += 0.2) {
        double K = gsl_sf_ellint_Kcomp(sqrt(m), GSL_PREC_DOUBLE);
        double sn, cn, dn;
        gsl_sf_elljac_e(K, m, &sn, &cn, &dn);
        check_abs(sn, 1, 1e-14, "GSL: Kcomp takes k, elljac takes m (m = %.1f)",
                  m);
        check_rel(ellip_K(1 - m), K, 4 * DBL_EPSILON,
                  "ellip_K(m1) = GSL Kcomp(sqrt(1 - m1)), m = %.1f", m);
        for (double u = -3; u <= 7; u += 0.7) {
            double s, c, d;
            ellip_sncndn(u, 1 - m, &s, &c, &d);
            gsl_sf_elljac_e(u, m, &sn, &cn, &dn);
            check_abs(s, sn, 1e-14, "sn(%.1f | %.1f) = GSL", u, m);
            check_abs(c, cn, 1e-14, "cn(%.1f | %.1f) = GSL", u, m);
            check_abs(d, dn, 1e-14, "dn(%.1f | %.1f) = GSL", u, m);
        }
    }
    /* Near m = 1, K(m1) = ln(4 / sqrt(m1)) (1 + O(m1)): m1 must be used
     * directly, which a routine given m cannot do at m1 = 1e-20. */
    check_rel(ellip_K(1e-20), log(4 / 1e-10), 1e-15,
              "K at m1 = 1e-20 from the asymptote ln(4/sqrt(m1))");
    /* sn^2 + cn^2 = 1 and dn^2 + m sn^2 = 1 at m1 = 1e-12, where GSL's m
     * would lose the last four digits of m1. */
    {
        double m1 = 1e-12, s, c, d;
        ellip_sncndn(20.3, m1, &s, &c, &d);
        check_abs(s * s + c * c, 1, 4 * DBL_EPSILON, "sn^2 + cn^2 = 1, m1 = 1e-12");
        check_abs(d * d + (1 - m1) * s * s, 1, 4 * DBL_EPSILON,
                  "dn^2 + m sn^2 = 1, m1 = 1e-12");
    }
}

/* Pi_u against adaptive quadrature of its definition. */
struct pi_arg { double n, m1; };
static double pi_integrand(double u, void *arg)
{
    const struct pi_arg *a = arg;
    double s, c, d;
    ellip_sncndn(u, a->m1, &s, &c, &d);
    return 1 / (1 - a->n * s * s);
}

static void third_kind(void)
{
    gsl_integration_workspace *w = gsl_integration_workspace_alloc(1000);
    const double ns[] = {-50, -0.7, 0.3, 0.9};
    const double m1s[] = {0.5, 0.01, 1e-6};
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 3; j++) {
            struct pi_arg a = {ns[i], m1s[j]};
            gsl_function f = {pi_integrand, &a};
            double K = ellip_K(a.m1);
            for (double u = -2.3 * K; u < 5 * K; u += 1.7 * K) {
                double ref, err;
                gsl_integration_qag(&f, 0, u, 0, 1e-13, 1000, 6, w, &ref,
                                    &err);
                /* quadrature to 1e-13 relative, plus a few ulps of the
                 * integral's size for the Carlson forms */
                double complete = ellip_Pi_complete(a.n, 1 - a.n, a.m1);
                check_abs(ellip_Pi_u(u, a.n, 1 - a.n, a.m1, K, complete), ref,
                          1e-12 * (fabs(ref) + 1),
                          "Pi_u(%.2f K; n = %g, m1 = %g) = quadrature",
                          u / K, a.n, a.m1);
            }
        }
    gsl_integration_workspace_free(w);
}

/* The modulation equations (16) in complex form A_k = p_k e^{i phi_k}:
 *   A1' = -i nu1 A2^2 e^{-i sigma T},  A2' = -i nu2 A1 conj(A2) e^{i sigma T}
 * (the polar form (21) is singular where p1 = 0; this form is not). */
struct pm1_ode { double nu1, nu2, sigma; };
static int modulation(double T, const double y[], double f[], void *arg)
{
    const struct pm1_ode *q = arg;
    double complex A1 = y[0] + I * y[1], A2 = y[2] + I * y[3];
    double complex d1 = -I * q->nu1 * A2 * A2 * cexp(-I * q->sigma * T);
    double complex d2 = -I * q->nu2 * A1 * conj(A2) * cexp(I * q->sigma * T);
    f[0] = creal(d1);
    f[1] = cimag(d1);
    f[2] = creal(d2);
    f[3] = cimag(d2);
    return GSL_SUCCESS;
}

static void against_integration(const char *name, double m, double se,
                                double sigma, double p10, double p20,
                                int starts_at_xi3)
{
    struct pm1_coef c;
    struct pm1 s;
    pm1_coefficients(m, se, &c);
    check_true(pm1_solve(&c, sigma, p10, p20, &s) == NULL &&
                   s.starts_at_xi3 == starts_at_xi3,
               "%s: solvable, starts at %s", name,
               starts_at_xi3 ? "xi3" : "xi2");
    pm1_phases(&s);
    struct pm1_ode q = {s.nu1, s.nu2, sigma};
    gsl_odeiv2_system sys = {modulation, NULL, 4, &q};
    /* Pure relative error control: in the mass-started cases the orbit
     * passes within m1 ~ 1e-8 of the saddle xi1 = xi2, where the period
     * depends on ln(distance); an absolute tolerance on the tiny p2 moves
     * that distance and shifts the second beat by 3e-8 of the period. */
    gsl_odeiv2_driver *drv = gsl_odeiv2_driver_alloc_y_new(
        &sys, gsl_odeiv2_step_rk8pd, 1e-3, 1e-22, 1e-14);
    double y[4], T = 0;
    double scale = fmax(s.p1max, s.p2max), worst = 0, worst_G = 0,
           worst_L = 0;
    /* Each beat is integrated from the closed-form state at its start:
     * near eta = 1 any integrator's error in the invariant L is amplified
     * by about 1 / m1 from one beat to the next, so a single long run
     * cannot referee the later beats to 1e-8. */
    enum { BEATS = 4, SAMPLES = 200 };
    for (int beat = 0; beat < BEATS; beat++) {
        struct pm1_state st;
        T = beat * s.tau_b;
        pm1_state_at(&s, T, 0, &st);
        y[0] = st.p1 * cos(st.phi1);
        y[1] = st.p1 * sin(st.phi1);
        y[2] = st.p2 * cos(st.phi2);
        y[3] = st.p2 * sin(st.phi2);
        gsl_odeiv2_driver_reset(drv);
        for (int k = 1; k <= SAMPLES; k++) {
            double Tk = (beat + (double)k / SAMPLES) * s.tau_b;
            if (gsl_odeiv2_driver_apply(drv, &T, Tk, y) != GSL_SUCCESS)
                break;
            pm1_state_at(&s, Tk, 0, &st);
            double complex A1 = st.p1 * cexp(I * st.phi1),
                           A2 = st.p2 * cexp(I * st.phi2);
            double e = fmax(cabs(A1 - (y[0] + I * y[1])),
                            cabs(A2 - (y[2] + I * y[3])));
            worst = fmax(worst, e / scale);
            /* invariants (23), (25) along the closed form */
            double G = 0.5 * (s.nu1 * st.p2 * st.p2 + s.nu2 * st.p1 * st.p1);
            double L = 0.5 * sigma * st.p1 * st.p1 -
                       s.nu1 * st.p1 * st.p2 * st.p2 * cos(st.gamma);
            worst_G = fmax(worst_G, fabs(G / s.G - 1));
            worst_L = fmax(worst_L,
                           fabs(L - s.L) / (0.5 * fabs(sigma) * st.p1 * st.p1 +
                                            s.nu1 * st.p1 * st.p2 * st.p2));
        }
    }
    gsl_odeiv2_driver_free(drv);
    /* rk8pd at 1e-14 over one beat, and the closed form's elliptic
     * functions: both near 1e-11 here; 1e-9 leaves a margin of 40. */
    check_abs(worst, 0, 1e-9,
              "%s: closed form = integration of (16) in p and phase over %d "
              "beats (max error %.2g of the amplitude scale)", name, BEATS,
              worst);
    check_abs(worst_G, 0, 1e-12, "%s: G (23) constant along the closed form "
                                 "(%.2g)", name, worst_G);
    /* L relative to the size of its two terms.  Where p1 nearly vanishes
     * (beam-started, 1 - xi3 ~ 1e-7) the phase phi1 turns fast and L keeps
     * about 3e-11; 1e-10 is the bound. */
    check_abs(worst_L, 0, 1e-10,
              "%s: L (25) constant along the closed form (%.2g, m1 = %.2g)",
              name, worst_L, s.m1);
    /* tau_b is the period of xi: back at xi0 after tau_b, at the other
     * turning point after tau_b / 2 (differences relative to xi3 - xi2). */
    struct pm1_state a, b;
    pm1_state_at(&s, s.tau_b, 0, &a);
    pm1_state_at(&s, 0.5 * s.tau_b, 0, &b);
    double xi0 = starts_at_xi3 ? s.xi3 : s.xi2,
           other = starts_at_xi3 ? s.xi2 : s.xi3;
    check_abs((a.xi - xi0) / s.d32, 0, 1e-9, "%s: xi(tau_b) = xi0", name);
    check_abs((b.xi - other) / s.d32, 0, 1e-9,
              "%s: xi(tau_b / 2) = the other turning point", name);
}

static double tau_at(double m, double se, double sigma, double p10,
                     double p20, struct pm1 *s)
{
    struct pm1_coef c;
    pm1_coefficients(m, se, &c);
    pm1_solve(&c, sigma, p10, p20, s);
    return s->tau_b;
}

static void section5(void)
{
    struct pm1 s;
    /* Beam-started case of Figs 6, 8, 10, 12: p10 = 1e-5, p20 = 0.05. */
    /* "this region of strong coupling occurs when sigma is close to zero
     * and when sigma moves away from zero the difference between the roots
     * xi2 and xi3 decreases" */
    double prev = 2;
    int falls = 1;
    for (double sg = 0; sg <= 0.2001; sg += 0.02) {
        tau_at(1, 0.5, sg, 1e-5, 0.05, &s);
        falls &= s.d32 < prev;
        prev = s.d32;
    }
    tau_at(1, 0.5, 0, 1e-5, 0.05, &s);
    double at0 = s.d32;
    check_true(falls && at0 > 0.99 && prev < 0.2,
               "Sec. 5: xi3 - xi2 largest at sigma = 0 (%.3f) and falling as "
               "|sigma| grows (%.3f at 0.2)", at0, prev);
    /* "As the ratio of the moving mass and the mass of the beam (m)
     * increases, the range of sigma for which the roots xi2 and xi3 are
     * distinct increases": the half-width where xi3 - xi2 > 1/2. */
    double width[2];
    const double masses[2] = {0.1, 1.0};
    for (int k = 0; k < 2; k++) {
        double sg = 0;
        while (tau_at(masses[k], 0.5, sg, 1e-5, 0.05, &s), s.d32 > 0.5)
            sg += 1e-4;
        width[k] = sg;
    }
    check_true(width[1] > 1.5 * width[0],
               "Sec. 5: the sigma range of strong exchange widens with m "
               "(half-width %.4f at m = 0.1, %.4f at m = 1)", width[0],
               width[1]);
    /* "As the equilibrium position is moved towards the free end of the
     * beam ... p2min decreasing sharply and approaching zero" */
    double p2_clamp, p2_mid, p2_free;
    tau_at(1, 0.1, -0.0002, 1e-5, 0.05, &s);
    p2_clamp = s.p2min;
    tau_at(1, 0.5, -0.0002, 1e-5, 0.05, &s);
    p2_mid = s.p2min;
    tau_at(1, 0.9, -0.0002, 1e-5, 0.05, &s);
    p2_free = s.p2min;
    check_true(p2_clamp > 5 * p2_mid && p2_mid > p2_free * 0.9 &&
                   p2_free < 0.05 * 0.05,
               "Sec. 5: p2min falls from %.4f (se = 0.1) to %.4f (0.5) and "
               "%.4f (0.9), toward zero", p2_clamp, p2_mid, p2_free);
    /* "a lighter moving mass (smaller value of m) oscillates with a larger
     * amplitude than a larger moving mass" */
    double p1_light, p1_heavy;
    tau_at(0.2, 0.5, -0.0002, 1e-5, 0.05, &s);
    p1_light = s.p1max;
    tau_at(1.0, 0.5, -0.0002, 1e-5, 0.05, &s);
    p1_heavy = s.p1max;
    check_true(p1_light > p1_heavy, "Sec. 5: p1max larger for m = 0.2 "
                                    "(%.4f) than m = 1 (%.4f)", p1_light,
               p1_heavy);
    /* "For sigma close to zero the beating periods are large and decrease
     * as sigma increases" (beam-started) */
    double t0 = tau_at(1, 0.5, 0, 1e-5, 0.05, &s);
    int largest = 1;
    for (double sg = -0.1; sg <= 0.1; sg += 0.005)
        largest &= fabs(sg) < 1e-9 || tau_at(1, 0.5, sg, 1e-5, 0.05, &s) < t0;
    check_true(largest, "Sec. 5: beam-started tau_b largest at sigma = 0 "
                        "(%.1f)", t0);
    /* "The beating period in Figure 11 behaves in an opposite manner ...
     * with the minimum value of tau_b being [near] sigma = 0"
     * (mass-started, m = 1, within the band where beats exchange energy) */
    double best = INFINITY, at = 0;
    for (double sg = -0.08; sg <= 0.08; sg += 0.001) {
        double t = tau_at(1, 0.5, sg, 0.03, 5e-6, &s);
        if (t < best) {
            best = t;
            at = sg;
        }
    }
    check_true(fabs(at) <= 0.02 && tau_at(1, 0.5, -0.08, 0.03, 5e-6, &s) > best &&
                   tau_at(1, 0.5, 0.08, 0.03, 5e-6, &s) > best,
               "Sec. 5: mass-started tau_b smallest near sigma = 0 (at %.3f, "
               "%.1f)", at, best);
}

static void degenerate(void)
{
    struct pm1_coef c;
    struct pm1 s;
    pm1_coefficients(1, 0.5, &c);
    check_true(pm1_solve(&c, -0.01, 0.01, 0, &s) == NULL &&
                   s.kind == PM1_CONSTANT && isinf(s.tau_b) &&
                   s.p1max == 0.01 && s.p2max == 0,
               "p20 = 0: no exchange, constant amplitudes, no beat period");
    /* p10 = 0, sigma = 0: r+ = r- = 0 = xi1 = xi2: eta = 1 */
    check_true(pm1_solve(&c, 0, 0, 0.05, &s) == NULL &&
                   s.kind == PM1_UNBOUNDED && isinf(s.tau_b),
               "p10 = 0, sigma = 0: xi1 = xi2, infinite period, no number");
    /* p10 = 0 with detuning: the beam still drives the mass (exchange) */
    check_true(pm1_solve(&c, 0.01, 0, 0.05, &s) == NULL &&
                   s.kind == PM1_BEATS && s.starts_at_xi3 && s.p1max > 0,
               "p10 = 0, sigma = 0.01: the beam drives the mass, finite beats");
    check_true(pm1_solve(&c, -1.5, 1e-5, 0.05, &s) != NULL,
               "sigma = -1.5 (|sigma| > omega1/2): refused");
    pm1_coefficients(0, 0.5, &c);
    check_true(pm1_solve(&c, 0, 1e-5, 0.05, &s) != NULL, "m = 0: refused");
    pm1_coefficients(1, 0, &c);
    check_true(pm1_solve(&c, 0, 1e-5, 0.05, &s) != NULL, "se = 0: refused");
    /* The constant-amplitude point: a = 2b + p10 sigma makes xi2 = xi3
     * (nu1, nu2 depend on sigma through omega: a fixed-point solve). */
    pm1_coefficients(1, 0.5, &c);
    double p10 = 0.01, p20 = 0.05, sigma = 0;
    for (int it = 0; it < 100; it++) {
        pm1_solve(&c, sigma, p10, p20, &s);
        sigma = (s.nu1 * p20 * p20 - 2 * s.nu2 * p10 * p10) / p10;
    }
    pm1_solve(&c, sigma, p10, p20, &s);
    /* the cancellation a - 2b - p10 sigma leaves eps times its terms */
    check_abs(s.d32, 0, 1e-12, "sigma = %.6f = (a - 2b)/p10: xi3 - xi2 = %.2g "
                               "(a nonlinear normal mode)", sigma, s.d32);
}

int main(void)
{
    gsl_set_error_handler_off();
    elliptic_functions();
    third_kind();
    /* Figures 2-3 (beam-started) and 4-5 (mass-started), and others. */
    against_integration("Fig. 2 case", 1, 0.5, -0.0002, 1e-5, 0.05, 1);
    against_integration("Fig. 4 case", 1, 0.5, -0.0085, 0.03, 5e-6, 0);
    against_integration("Fig. 14 case", 1, 0.9, -0.0008, 1e-5, 0.05, 1);
    against_integration("Fig. 16 case", 1, 0.9, -0.0097, 0.05, 5e-6, 0);
    against_integration("m = 0.3, se = 0.7, sigma = 0.02", 0.3, 0.7, 0.02,
                        0.01, 0.02, 1);
    against_integration("m = 2, se = 0.3, sigma = -0.05, mass-started", 2,
                        0.3, -0.05, 0.02, 1e-3, 0);
    section5();
    degenerate();
    return check_exit();
}
