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
