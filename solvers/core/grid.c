#include "grid.h"

#include <math.h>

double grid_intervals(double t_end, double dt)
{
    return floor(t_end / dt * (1 + 1e-12));
}

double grid_value(double lo, double hi, long n, long i)
{
    return n == 1 ? lo : lo + (hi - lo) * (double)i / (double)(n - 1);
}

double grid_geometric(double lo, double hi, long n, long i)
{
    if (n == 1 || i == 0)
        return lo;
    return i == n - 1 ? hi : lo * pow(hi / lo, (double)i / (double)(n - 1));
}
