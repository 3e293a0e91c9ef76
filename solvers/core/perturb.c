#include "perturb.h"

#include <math.h>
#include <stddef.h>

#include "elliptic.h"
#include "modes.h"

void pm1_coefficients(double m, double se, struct pm1_coef *c)
{
    /* Sweeps over s_e call this once a point: find k1 once. */
    static struct mode md;
    double d[4], tip[4];
    if (md.k == 0)
        mode_init(&md, 1);
    mode_eval(&md, se, d);
    mode_eval(&md, 1, tip);
    double modal_mass = 1 + m * d[0] * d[0];
    c->m = m;
    c->se = se;
    c->c1 = d[0] * d[1];
    c->c2 = c->c1 / modal_mass;
    c->omega1 = md.k * md.k / sqrt(modal_mass);
    c->phi1_tip = tip[0];
}

/* The two roots of the quadratic factor of (27), from (28):
 * (A +- D) B / (8 (a + b) nu2), each sum formed without cancellation. */
static void quadratic_roots(double A, double B, double D, double a, double nu2,
                            double scale, double *r_pos, double *r_neg)
{
    double plus, minus; /* A + D >= 0 and A - D <= 0 */
    if (A >= 0) {
        plus = A + D;
        minus = -16 * nu2 * a / plus;
    } else {
        minus = A - D;
        plus = -16 * nu2 * a / minus;
    }
    double r1 = plus * B / scale, r2 = minus * B / scale;
    *r_pos = B >= 0 ? r1 : r2;
    *r_neg = B >= 0 ? r2 : r1;
}

/* phi += coef / (kappa base) (Pi(u) - Pi(u0)), u0 = 0 from xi3, K from
 * xi2.  A zero coefficient (L = 0 when p10 = 0) leaves the phase alone,
 * and its integral, singular there, is never formed. */
static void phase_init(struct pm1_phase *ph, double coef, double base,
                       double n, double n1, const struct pm1 *s)
{
    ph->rate = coef == 0 ? 0 : coef / (s->kappa * base);
    ph->n = n;
    ph->n1 = n1;
    if (ph->rate == 0)
        return;
    ph->complete = isinf(s->K) ? INFINITY : ellip_Pi_complete(n, n1, s->m1);
    ph->start = s->starts_at_xi3
                    ? 0
                    : ellip_Pi_u(s->K, n, n1, s->m1, s->K, ph->complete);
}

const char *pm1_solve(const struct pm1_coef *c, double sigma, double p10,
                      double p20, struct pm1 *s)
{
    double w1 = c->omega1;
    s->coef = *c;
    s->sigma = sigma;
    s->p10 = p10;
    s->p20 = p20;
    if (c->m <= 0)
        return "m = 0: the beam does not feel the mass (nu2 = 0) and (21) "
               "has no elliptic solution";
    if (c->c1 <= 0)
        return "s_e = 0: the mass sits at the clamp and does not couple "
               "(c1 = 0)";
    /* Multiple scales assume sigma small beside omega1; past |sigma| =
     * omega1 / 2, omega is nearer omega1 or 3 omega1 than 2 omega1 (and at
     * sigma <= -2 omega1, nu1 <= 0: the paper's remark after (29)). */
    if (fabs(sigma) >= 0.5 * w1)
        return "|sigma| >= omega1 / 2: too far from 1:2 internal resonance "
               "for the perturbation analysis";
    s->omega = 2 * w1 + sigma;
    s->nu1 = c->c1 * w1 * w1 / (4 * s->omega);
    s->nu2 = c->m * c->c2 *
             (s->omega * s->omega - 2 * s->omega * w1 + 2 * w1 * w1) /
             (4 * w1);
    double nu1 = s->nu1, nu2 = s->nu2;
    double a = nu1 * p20 * p20, b = nu2 * p10 * p10;
    s->G = 0.5 * (a + b);
    s->L = 0.5 * sigma * p10 * p10 - nu1 * p10 * p20 * p20;
    s->nu2L_sigmaG = -nu1 * p20 * p20 * (nu2 * p10 + 0.5 * sigma);
    double A = 2 * nu2 * p10 - sigma, B = 2 * nu2 * p10 + sigma;
    s->D = sqrt(A * A + 16 * nu1 * nu2 * p20 * p20);
    if (s->G <= 0)
        return "p10 = p20 = 0: no motion";

    if (p20 == 0) { /* xi stays at 0: the beam is never excited */
        s->kind = PM1_CONSTANT;
        s->xi1 = s->xi2 = s->xi3 = 0;
        s->d32 = s->d31 = s->d21 = 0;
        s->one_minus_xi3 = 1;
        s->starts_at_xi3 = 1;
        s->eta = 0;
        s->m1 = 1;
        s->kappa = 0;
        s->K = M_PI_2;
        s->tau_b = s->Te = INFINITY;
        s->p1max = s->p1min = fabs(p10);
        s->p2max = s->p2min = 0;
        s->xi_moves = 0;
        return NULL;
    }

    double xi0 = a / (a + b), one_minus_xi0 = b / (a + b);
    double r_pos, r_neg;
    quadratic_roots(A, B, s->D, a, nu2, 8 * (a + b) * nu2, &r_pos, &r_neg);
    double q = xi0 - r_neg;       /* >= 0: a sum of non-negative terms */
    double w = r_pos - r_neg;     /* >= 0 likewise */
    double d = a * (a - 2 * b - p10 * sigma) / ((a + b) * (a + b)) / q;
    /* 1 - r_pos: large unless r_pos is near 1, then from the product. */
    double one_minus_rpos = 1 - r_pos;
    if (one_minus_rpos < 0.5) { /* 1 - r_neg >= 1 */
        double t = (0.5 * sigma * p10 - nu1 * p20 * p20) / (2 * s->G);
        one_minus_rpos = t * t / (1 - r_neg);
    }
    s->starts_at_xi3 = d >= 0;
    s->xi1 = r_neg;
    if (s->starts_at_xi3) {
        s->xi3 = xi0;
        s->xi2 = r_pos;
        s->d32 = d;
        s->d31 = q;
        s->d21 = w;
        s->one_minus_xi3 = one_minus_xi0;
    } else {
        s->xi3 = r_pos;
        s->xi2 = xi0;
        s->d32 = -d;
        s->d31 = w;
        s->d21 = q;
        s->one_minus_xi3 = one_minus_rpos;
    }
    s->m1 = s->d21 / s->d31;
    s->eta = sqrt(s->d32 / s->d31);
    s->kappa = sqrt(2 * nu2 * s->G * s->d31);
    s->K = ellip_K(s->m1);
    s->kind = s->d32 == 0 ? PM1_CONSTANT
              : s->d21 == 0 ? PM1_UNBOUNDED
                            : PM1_BEATS;
    s->tau_b = 2 * s->K / s->kappa;
    s->Te = s->starts_at_xi3 ? 0 : -s->K / s->kappa;
    /* (43), with the division by nu1, nu2 that the print lost */
    double one_minus_xi2 = s->starts_at_xi3 ? one_minus_rpos : one_minus_xi0;
    s->p1max = sqrt(2 * s->G * one_minus_xi2 / nu2);
    s->p1min = sqrt(2 * s->G * s->one_minus_xi3 / nu2);
    s->p2max = sqrt(2 * s->G * s->xi3 / nu1);
    s->p2min = sqrt(2 * s->G * fmax(s->xi2, 0) / nu1);

    /* started at xi2 = xi1 (eta = 1), xi never leaves xi2 */
    s->xi_moves = s->d32 > 0 &&
                  (s->kind != PM1_UNBOUNDED || s->starts_at_xi3);
    return NULL;
}

void pm1_phases(struct pm1 *s)
{
    /* The exact phases integrate 1 / (1 - xi) and 1 / xi over T; with xi
     * constant they are linear in T and need no constants. */
    if (s->xi_moves) {
        double nu2 = s->nu2;
        /* 1 - xi = (1 - xi3)(1 - n sn^2 u), n = -(xi3 - xi2) / (1 - xi3) */
        double n = -s->d32 / s->one_minus_xi3;
        phase_init(&s->phase[0], nu2 * s->L / (2 * s->G), s->one_minus_xi3,
                   n, 1 - n, s);
        /* xi = xi3 (1 - n sn^2 u), 1 - n = xi2 / xi3 */
        phase_init(&s->phase[1], s->nu2L_sigmaG / (2 * s->G), s->xi3,
                   s->d32 / s->xi3, s->xi2 / s->xi3, s);
    }
}

void pm1_state_at(const struct pm1 *s, double T, int eq41,
                  struct pm1_state *st)
{
    double G = s->G, nu1 = s->nu1, nu2 = s->nu2, sigma = s->sigma;
    if (s->kind == PM1_CONSTANT && s->p20 == 0) {
        st->xi = 0;
        st->p1 = fabs(s->p10);
        st->p2 = 0;
        st->gamma = st->phi1 = st->phi2 = 0;
        return;
    }
    /* xi and 1 - xi each measured from the root nearer to it, so that
     * amplitudes near zero keep their relative precision. */
    double v = s->kappa * T, sn, cn, dn, xi, one_minus_xi;
    ellip_sncndn(v, s->m1, &sn, &cn, &dn);
    if (s->starts_at_xi3) {
        double drop = s->d32 * sn * sn;
        xi = s->xi3 - drop;
        one_minus_xi = s->one_minus_xi3 + drop;
    } else { /* sn^2(v + K) = cn^2(v) / dn^2(v) ... measured from xi2 */
        double rise = s->d32 * s->m1 * sn * sn / (dn * dn);
        xi = s->xi2 + rise;
        one_minus_xi = s->p10 * s->p10 * nu2 / (2 * G) - rise;
    }
    st->xi = xi;
    st->p1 = sqrt(2 * G * fmax(one_minus_xi, 0) / nu2);
    st->p2 = sqrt(2 * G * fmax(xi, 0) / nu1);

    /* Exact phases: int dT / xi and int dT / (1 - xi) as integrals of the
     * third kind in u = kappa (T - T_e). */
    double phi[2] = {-0.5 * sigma * T, 0.5 * sigma * T};
    if (s->xi_moves) {
        double u = v + (s->starts_at_xi3 ? 0 : s->K);
        for (int k = 0; k < 2; k++) {
            const struct pm1_phase *ph = &s->phase[k];
            if (ph->rate != 0)
                phi[k] += ph->rate * (ellip_Pi_u(u, ph->n, ph->n1, s->m1,
                                                 s->K, ph->complete) -
                                      ph->start);
        }
    } else { /* constant xi: the integrands are constant */
        phi[0] += nu2 * s->L / (2 * G * one_minus_xi) * T;
        phi[1] += s->nu2L_sigmaG / (2 * G * xi) * T;
    }
    double phi1 = phi[0], phi2 = phi[1];
    st->gamma = 2 * phi2 - phi1 - sigma * T;
    if (eq41) { /* (41) phi2 = R phi1, R = nu2 p1^2 / (nu1 p2^2), with (20) */
        double R = one_minus_xi / xi;
        st->phi1 = (st->gamma + sigma * T) / (2 * R - 1);
        st->phi2 = R * st->phi1;
    } else {
        st->phi1 = phi1;
        st->phi2 = phi2;
    }
}
