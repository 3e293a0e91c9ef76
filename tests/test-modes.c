/* Cantilever modes (eq. 5, solvers/core/modes.c): the properties the
 * Galerkin equations rely on, checked by Gauss-Legendre quadrature and
 * against closed forms. */
#include <gsl/gsl_integration.h>
#include <quadmath.h>

#include "check.h"
#include "core/modes.h"

enum { N = 12 };
static struct mode md[N + 1];

/* Product of derivatives da of mode i and db of mode j at x. */
struct pair { int i, j, da, db; };
static double product(double x, void *arg)
{
    const struct pair *p = arg;
    double a[4], b[4];
    mode_eval(&md[p->i], x, a);
    mode_eval(&md[p->j], x, b);
    return a[p->da] * b[p->db];
}

/* Modes up to k = 37 oscillate about 6 times; 10 panels of 20 points
 * integrate them to rounding. */
static double integrate(int i, int j, int da, int db)
{
    static gsl_integration_glfixed_table *t;
    if (!t)
        t = gsl_integration_glfixed_table_alloc(20);
    struct pair p = {i, j, da, db};
    gsl_function f = {product, &p};
    double sum = 0;
    for (int panel = 0; panel < 10; panel++)
        sum += gsl_integration_glfixed(&f, panel / 10.0, (panel + 1) / 10.0,
                                       t);
    return sum;
}

int main(void)
{
    for (int i = 1; i <= N; i++)
        mode_init(&md[i], i);

    /* The roots agree with the printed four decimals of eq. (5) elsewhere
     * (tests/published.tsv); here: they are roots to working precision, and
     * approach (2i - 1) pi / 2 as e^{-k} (the classical asymptote). */
    for (int i = 1; i <= N; i++) {
        double k = md[i].k;
        /* |d/dk (cos k + sech k)| <= 1 near the roots: rounding k to a
         * double leaves a residual of at most half an ulp of k, plus the
         * rounding of cos itself. */
        check_abs(cos(k) + 1 / cosh(k), 0, k * DBL_EPSILON + DBL_EPSILON,
                  "k_%d = %.17g is a root of cos k + sech k", i, k);
        if (i >= 3)
            check_abs(k, (2 * i - 1) * M_PI / 2, 3 * exp(-k),
                      "k_%d within 3 e^{-k} of (2i-1) pi/2", i);
    }
    /* Orthonormality and the k_i^4 stiffness: quadrature error and the
     * rounding of phi'' ~ k^2 terms; 1e-12 relative leaves a margin of 100
     * over what was observed. */
    for (int i = 1; i <= N; i++)
        for (int j = i; j <= N; j++) {
            double mass = integrate(i, j, 0, 0);
            double stiff = integrate(i, j, 2, 2) / pow(md[i].k, 4);
            check_abs(mass, i == j, 1e-12, "int phi_%d phi_%d = delta", i, j);
            check_abs(stiff, i == j, 1e-12,
                      "int phi_%d'' phi_%d'' = k^4 delta", i, j);
        }
    /* Boundary conditions, tip value and the beam equation phi'''' = k^4 phi
     * (checked as a central difference of phi''' against k^4 phi). */
    for (int i = 1; i <= N; i++) {
        double d0[4], d1[4], k4 = pow(md[i].k, 4);
        mode_eval(&md[i], 0, d0);
        mode_eval(&md[i], 1, d1);
        double scale = pow(md[i].k, 3);
        check_abs(d0[0], 0, 16 * DBL_EPSILON, "phi_%d(0) = 0", i);
        check_abs(d0[1] / md[i].k, 0, 16 * DBL_EPSILON, "phi_%d'(0) = 0", i);
        check_abs(d1[2] / (md[i].k * md[i].k), 0, 64 * DBL_EPSILON,
                  "phi_%d''(1) = 0", i);
        check_abs(d1[3] / scale, 0, 64 * DBL_EPSILON, "phi_%d'''(1) = 0", i);
        check_abs(d1[0], i % 2 ? 2 : -2, 64 * DBL_EPSILON,
                  "phi_%d(1) = 2 (-1)^(i+1)", i);
        double x = 0.37, h = 1e-4, lo[4], hi[4], mid[4];
        mode_eval(&md[i], x - h, lo);
        mode_eval(&md[i], x + h, hi);
        mode_eval(&md[i], x, mid);
        /* central difference: truncation ~ h^2 k^6 / 6 relative to k^4 */
        check_rel((hi[3] - lo[3]) / (2 * h), k4 * mid[0],
                  h * h * pow(md[i].k, 2) + 1e-7,
                  "phi_%d'''' = k^4 phi_%d at x = 0.37", i, i);
    }
    /* No cancellation: the printed form of eq. (5) loses about k x / ln 10
     * digits; in quadruple precision (34 digits) it keeps 20 or more for
     * these k and is a reference to within rounding of our double result. */
    for (int i = 1; i <= N; i++) {
        for (double x = 0.1; x < 1.05; x += 0.3) {
            __float128 k = md[i].k, xq = x;
            __float128 r = (cosq(k) + coshq(k)) / (sinq(k) + sinhq(k));
            __float128 ref = coshq(k * xq) - cosq(k * xq) -
                             r * (sinhq(k * xq) - sinq(k * xq));
            double d[4];
            mode_eval(&md[i], x, d);
            check_abs(d[0], (double)ref, 64 * DBL_EPSILON,
                      "phi_%d(%.1f) matches eq. (5) in quadruple precision",
                      i, x);
        }
    }
    /* modes_near_eval, the right-hand side's evaluation, against mode_eval
     * along a walk of steps within and beyond its reach.  Both round the
     * argument k x (about k eps/2 each in sin and cos) and a few products
     * and sums of terms of size 1 + |r|; so they may differ by (k + 8) eps
     * times that scale and k^d for the d-th derivative. */
    struct modes_near near;
    modes_near_init(&near, &md[1], N);
    double worst[N + 1][3] = {{0}}, x = 0.5;
    unsigned long lcg = 1;
    int served = 0, walked = 200000;
    for (int t = 0; t < walked; t++) {
        lcg = lcg * 6364136223846793005UL + 1442695040888963407UL;
        double u = (double)(lcg >> 11) / 9007199254740992.0 - 0.5;
        x = fmin(0.999, fmax(0.001, x + u * near.reach * (t % 7 ? 1.5 : 8)));
        double before = near.x0, phi[N], dphi[N], ddphi[N];
        modes_near_eval(&near, &md[1], x, phi, dphi, ddphi);
        served += near.x0 == before;
        for (int i = 1; i <= N; i++) {
            double d[4], k = md[i].k, scale = 1 + fabs(md[i].r);
            mode_eval(&md[i], x, d);
            double got[3] = {phi[i - 1], dphi[i - 1], ddphi[i - 1]};
            for (int j = 0; j < 3; j++)
                worst[i][j] = fmax(worst[i][j], fabs(got[j] - d[j]) /
                                                    (scale * pow(k, j)));
        }
    }
    check_true(served > walked / 2 && served < walked,
               "modes_near_eval: the walk uses the series (%d of %d) and "
               "moves the base", served, walked);
    for (int i = 1; i <= N; i++)
        for (int j = 0; j < 3; j++)
            check_abs(worst[i][j], 0, (md[i].k + 8) * DBL_EPSILON,
                      "modes_near_eval: phi_%d%.*s within (k + 8) eps of "
                      "mode_eval (worst %.2g eps)", i, j, "''", 
                      worst[i][j] / DBL_EPSILON);
    return check_exit();
}
