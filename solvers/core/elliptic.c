#include "elliptic.h"

#include <float.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_ellint.h>
#include <math.h>

#include "err.h"

static double carlson_RF(double x, double y, double z)
{
    gsl_sf_result r;
    if (gsl_sf_ellint_RF_e(x, y, z, GSL_PREC_DOUBLE, &r) != GSL_SUCCESS)
        die_runtime("elliptic integral RF(%g, %g, %g) failed", x, y, z);
    return r.val;
}

static double carlson_RJ(double x, double y, double z, double p)
{
    gsl_sf_result r;
    if (gsl_sf_ellint_RJ_e(x, y, z, p, GSL_PREC_DOUBLE, &r) != GSL_SUCCESS)
        die_runtime("elliptic integral RJ(%g, %g, %g, %g) failed", x, y, z,
                    p);
    return r.val;
}

double ellip_K(double m1)
{
    if (m1 <= 0)
        return INFINITY;
    return carlson_RF(0, m1, 1);
}

void ellip_sncndn(double u, double m1, double *sn, double *cn, double *dn)
{
    if (m1 == 0) { /* m = 1: the hyperbolic limit */
        *sn = tanh(u);
        *cn = *dn = 1 / cosh(u);
        return;
    }
    /* AGM of 1 and sqrt(m1); quadratic convergence, so stopping at a
     * relative gap of 1e-8 leaves an error of order 1e-16. */
    enum { LEVELS = 16 };
    double a = 1, b = m1, c = 0, am[LEVELS], bm[LEVELS];
    int levels = 0;
    while (levels < LEVELS) {
        b = sqrt(b);
        am[levels] = a;
        bm[levels] = b;
        levels++;
        c = 0.5 * (a + b);
        if (fabs(a - b) <= 1e-8 * a)
            break;
        b *= a;
        a = c;
    }
    double phi = c * u;
    double s = sin(phi), co = cos(phi), d = 1;
    if (s != 0) {
        double r = co / s;
        c *= r;
        for (int i = levels - 1; i >= 0; i--) {
            double bb = am[i];
            r *= c;
            c *= d;
            d = (bm[i] + r) / (bb + r);
            r = c / bb;
        }
        r = 1 / sqrt(c * c + 1);
        s = s >= 0 ? r : -r;
        co = c * s;
    }
    *sn = s;
    *cn = co;
    *dn = d;
}

/* Pi(n; phi|m) for |phi| <= pi/2 from sin, cos of phi and
 * Delta^2 = 1 - m sin^2 phi (passed, since dn^2 is known exactly);
 * 1 - n sin^2 phi = n1 + n cos^2 phi. */
static double Pi_reduced(double s, double c, double delta2, double n,
                         double n1)
{
    double c2 = c * c;
    return s * carlson_RF(c2, delta2, 1) +
           n / 3 * s * s * s * carlson_RJ(c2, delta2, 1, n1 + n * c2);
}

double ellip_Pi_complete(double n, double n1, double m1)
{
    return carlson_RF(0, m1, 1) + n / 3 * carlson_RJ(0, m1, 1, n1);
}

double ellip_Pi_u(double u, double n, double n1, double m1, double K,
                  double complete)
{
    /* u = 2 K j + r with |r| <= K: am(u) = j pi + am(r), and over each
     * half period am advances by pi and the integral by 2 Pi(n|m). */
    double j = isinf(K) ? 0 : nearbyint(u / (2 * K));
    double r = u - 2 * K * j;
    double sn, cn, dn;
    ellip_sncndn(r, m1, &sn, &cn, &dn);
    double part = Pi_reduced(sn, cn, dn * dn, n, n1);
    return j == 0 ? part : 2 * j * complete + part;
}
