/* Jacobi elliptic functions and integrals in terms of the complementary
 * parameter m1 = 1 - m (m = eta^2, eta the modulus of eq. 34).
 *
 * Near eta = 1 the perturbation solution needs m1 to full relative
 * precision (it can be 1e-10 or smaller), which m itself cannot carry; so
 * every function here takes m1, never m or eta.  Conventions:
 *   K(m)        = int_0^{pi/2} dt / sqrt(1 - m sin^2 t)      = RF(0, m1, 1)
 *   Pi(n; phi|m) = int_0^phi dt / ((1 - n sin^2 t) sqrt(1 - m sin^2 t))
 * (GSL's gsl_sf_ellint_P uses 1 + n sin^2 t: its n is our -n). */
#ifndef CORE_ELLIPTIC_H
#define CORE_ELLIPTIC_H

double ellip_K(double m1);

/* sn, cn, dn of u for parameter m = 1 - m1, 0 <= m1 <= 1 (Bulirsch's
 * descending Landen / AGM algorithm, which is naturally written in m1). */
void ellip_sncndn(double u, double m1, double *sn, double *cn, double *dn);

/* The complete integral of the third kind Pi(n|m), n1 = 1 - n. */
double ellip_Pi_complete(double n, double n1, double m1);

/* int_0^u dv / (1 - n sn^2(v|m)) for any real u (n < 1): the incomplete
 * integral of the third kind at amplitude am(u), continued past +-K by
 * quasi-periodicity.  n1 = 1 - n is passed as well, because near n = 1 the
 * integrand's denominator n1 + n cn^2 needs it to full relative precision.
 * K = ellip_K(m1) and complete = ellip_Pi_complete(n, n1, m1) are passed
 * so that a caller evaluating many u computes them once (complete is not
 * used when K is infinite). */
double ellip_Pi_u(double u, double n, double n1, double m1, double K,
                  double complete);

#endif
