#ifndef CORE_ROOTS_H
#define CORE_ROOTS_H
/* A root of f in [lo, hi], where f(lo) and f(hi) differ in sign, by
 * bisection down to adjacent doubles: as exact as f's own rounding allows,
 * and deterministic. */
double bisect_root(double (*f)(double x, void *ctx), void *ctx, double lo,
                   double hi);
#endif
