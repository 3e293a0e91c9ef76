/* sincos: one call for both, where sin and cos apart cost twice (the RHS
 * spends most of its time here). */
#define _GNU_SOURCE
#include "modes.h"

#include <math.h>
#include <stddef.h>

#include "roots.h"

/* cos k + 1/cosh k has the roots of 1 + cos k cosh k and stays bounded. */
static double frequency_function(double k, void *ctx)
{
    (void)ctx;
    return cos(k) + 1.0 / cosh(k);
}

double mode_root(int i)
{
    /* On ((i-1) pi, i pi) cos k runs monotonically between -1 and 1 and
     * meets -sech k (|sech k| < 1) exactly once: a sure bracket. */
    return bisect_root(frequency_function, NULL, (i - 1) * M_PI, i * M_PI);
}

void mode_init(struct mode *md, int i)
{
    double k = mode_root(i);
    double e = exp(-k), s = sin(k), c = cos(k);
    md->k = k;
    md->e_minus_k = e;
    md->b = (s - c - e) / (1.0 + 2.0 * e * s - e * e);
    /* 1 - r = (sin k - cos k - e^{-k}) / (sin k + sinh k), without cancellation. */
    md->r = 1.0 - (s - c - e) / (s + sinh(k));
    md->a = 0.5 * (1.0 + md->r);
}

void mode_eval(const struct mode *md, double x, double d[4])
{
    double k = md->k;
    double decay = exp(-k * x);
    double grow = md->e_minus_k / decay; /* e^{k(x-1)} */
    double s, c;
    sincos(k * x, &s, &c);
    double ad = md->a * decay, bg = md->b * grow, r = md->r;
    d[0] = ad + bg - c + r * s;
    d[1] = k * (-ad + bg + s + r * c);
    d[2] = k * k * (ad + bg + c - r * s);
    d[3] = k * k * k * (-ad + bg - s - r * c);
}

void modes_near_init(struct modes_near *b, const struct mode *mode, int n)
{
    b->n = n;
    b->reach = 1.0 / (MODES_NEAR_DEN * mode[n - 1].k); /* k grows with i */
    b->x0 = NAN;
}

/* sin u, cos u, e^u and e^-u for |u| <= 1/50: the first terms left out,
 * u^9/9! and u^10/10!, are below 1e-19 times the leading ones. */
static void increments(double u, double *sn, double *cs, double *ep,
                       double *em)
{
    double u2 = u * u;
    *sn = u * (1 - u2 / 6 * (1 - u2 / 20 * (1 - u2 / 42)));
    *cs = 1 - u2 / 2 * (1 - u2 / 12 * (1 - u2 / 30 * (1 - u2 / 56)));
    double even = 1 + u2 / 2 * (1 + u2 / 12 * (1 + u2 / 30 * (1 + u2 / 56)));
    double odd = u * (1 + u2 / 6 * (1 + u2 / 20 * (1 + u2 / 42)));
    *ep = even + odd;
    *em = even - odd;
}

void modes_near_eval(struct modes_near *b, const struct mode *mode, double x,
                     double *phi, double *dphi, double *ddphi)
{
    if (!(fabs(x - b->x0) <= b->reach)) {
        b->x0 = x;
        for (int i = 0; i < b->n; i++) {
            const struct mode *md = &mode[i];
            b->decay0[i] = exp(-md->k * x);
            b->grow0[i] = md->e_minus_k / b->decay0[i];
            sincos(md->k * x, &b->sin0[i], &b->cos0[i]);
        }
    }
    double dx = x - b->x0;
    for (int i = 0; i < b->n; i++) {
        const struct mode *md = &mode[i];
        double k = md->k, sn, cs, ep, em;
        increments(k * dx, &sn, &cs, &ep, &em);
        double s = b->sin0[i] * cs + b->cos0[i] * sn;
        double c = b->cos0[i] * cs - b->sin0[i] * sn;
        double ad = md->a * b->decay0[i] * em, bg = md->b * b->grow0[i] * ep;
        double r = md->r;
        phi[i] = ad + bg - c + r * s;
        dphi[i] = k * (-ad + bg + s + r * c);
        ddphi[i] = k * k * (ad + bg + c - r * s);
    }
}
