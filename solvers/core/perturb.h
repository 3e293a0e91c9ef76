/* The closed-form multiple-scales solution PM1 (Section 3, Algorithm 3.1)
 * of the one-mode model (9), with epsilon = 1 so that T1 = t.
 *
 * Coefficients (10), (22):  c1 = phi1 phi1'(s_e),  c2 = c1 / (1 + m phi1^2),
 * omega1^2 = k1^4 / (1 + m phi1^2),  omega = 2 omega1 + sigma,
 * nu1 = c1 omega1^2 / (4 omega),  nu2 = m c2 (omega^2 - 2 omega omega1 +
 * 2 omega1^2) / (4 omega1).  Modulation equations (21), integrals (23),
 * (25):  G = (nu1 p2^2 + nu2 p1^2) / 2,  L = sigma p1^2 / 2 - nu1 p1 p2^2
 * cos gamma.  With nu1 p2^2 / 2 = G xi (24), xi obeys (27):
 *   (xi')^2 / (8 nu2 G) = -(xi - xi1)(xi - xi2)(xi - xi3)
 * whose roots are the initial xi0 = nu1 p20^2 / (2G) and the two of (28).
 * F(0) <= 0 puts one of those two at or below zero (xi1) and the motion
 * between xi2 and xi3, and xi0 is one of the two (xi3 when the energy starts
 * in the beam, xi2 when it starts in the mass).  Then (39), (42):
 *   xi = xi3 - (xi3 - xi2) sn^2(kappa (T - T_e) | eta^2),
 *   kappa = sqrt(2 nu2 G (xi3 - xi1)),  tau_b = 2 K(eta) / kappa.
 *
 * Root differences are formed without cancellation from Vieta-type
 * products: (xi0 - r+)(xi0 - r-) = a (a - 2b - p10 sigma) / (a + b)^2 with
 * a = nu1 p20^2, b = nu2 p10^2, and (1 - r+)(1 - r-) = ((sigma p10 / 2 -
 * nu1 p20^2) / (2G))^2, so eta near 0 or 1 keeps full relative precision.
 *
 * Phases: the exact ones integrate (16)_2 and (16)_4 with (26),
 *   phi1' = -sigma/2 + nu2 L / (2 G (1 - xi)),
 *   phi2' =  sigma/2 + (nu2 L - sigma G) / (2 G xi),
 * in elliptic integrals of the third kind; gamma = 2 phi2 - phi1 - sigma T.
 * The paper's (41) (not an exact integral: report/reading-notes.md) is kept as an option. */
#ifndef CORE_PERTURB_H
#define CORE_PERTURB_H

/* What depends only on (m, s_e): eq. (10). */
struct pm1_coef {
    double m, se, c1, c2, omega1, phi1_tip;
};

enum pm1_kind {
    PM1_BEATS,     /* xi moves between xi2 < xi3 with a finite period */
    PM1_CONSTANT,  /* xi2 = xi3 or p20 = 0: amplitudes stay constant */
    PM1_UNBOUNDED, /* xi1 = xi2: eta = 1, the period is infinite */
};

/* One exact phase, phi += rate (Pi(u) - start) with u = kappa (T - T_e):
 * the constants of its integral of the third kind. */
struct pm1_phase {
    double rate, n, n1, complete, start;
};

struct pm1 {
    struct pm1_coef coef;
    double sigma, p10, p20;
    double omega, nu1, nu2, G, L, D;
    double nu2L_sigmaG;        /* nu2 L - sigma G = -nu1 p20^2 (nu2 p10 +
                                  sigma/2), formed without cancellation */
    double xi1, xi2, xi3;
    double d32, d31, d21;      /* xi3 - xi2, xi3 - xi1, xi2 - xi1 */
    double one_minus_xi3;      /* 1 - xi3, without cancellation */
    int starts_at_xi3;         /* else at xi2 */
    double eta, m1;            /* modulus and complementary parameter */
    double kappa, K, tau_b, Te; /* tau_b = T_e = infinity when unbounded */
    double p1max, p1min, p2max, p2min;
    enum pm1_kind kind;
    int xi_moves;               /* else xi stays at its initial value */
    struct pm1_phase phase[2];  /* of phi1 and phi2 */
};

struct pm1_state {
    double xi, p1, p2, gamma, phi1, phi2;
};

void pm1_coefficients(double m, double se, struct pm1_coef *c);

/* Algorithm 3.1, steps 1-3.  Returns NULL, or why the analysis does not
 * apply (the message names the offending quantity). */
const char *pm1_solve(const struct pm1_coef *c, double sigma, double p10,
                      double p20, struct pm1 *s);

/* The constants of the exact phases (complete and starting integrals of
 * the third kind), which only pm1_state_at needs: a sweep of beat periods
 * and amplitude extremes skips them. */
void pm1_phases(struct pm1 *s);

/* Step 4 at time T (after pm1_phases): amplitudes, gamma and phases.  eq41 selects the
 * paper's phase relation (41) instead of the exact phases. */
void pm1_state_at(const struct pm1 *s, double T, int eq41,
                  struct pm1_state *st);

#endif
