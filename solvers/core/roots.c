#include "roots.h"

#include <math.h>

double bisect_root(double (*f)(double x, void *ctx), void *ctx, double lo,
                   double hi)
{
    double flo = f(lo, ctx), fhi = f(hi, ctx);
    if (flo == 0)
        return lo;
    if (fhi == 0)
        return hi;
    for (;;) {
        double mid = 0.5 * (lo + hi);
        if (mid == lo || mid == hi)
            return fabs(flo) < fabs(fhi) ? lo : hi;
        double fmid = f(mid, ctx);
        if (fmid == 0)
            return mid;
        if ((fmid > 0) == (flo > 0)) {
            lo = mid;
            flo = fmid;
        } else {
            hi = mid;
            fhi = fmid;
        }
    }
}
