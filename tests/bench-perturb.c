/* Benchmark: a sigma sweep of 10^6 points of the perturbation solution
 * against its floor, the 10^6 complete elliptic integrals K(m1) it needs,
 * timed in the same process on the same m1 values (best of 5 runs each, so
 * that a noisy shared machine inflates neither side).  Prints the ratio;
 * the goal is at most 3. */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "core/elliptic.h"
#include "core/perturb.h"

enum { POINTS = 1000000, RUNS = 5 };

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

int main(void)
{
    double *m1 = malloc(POINTS * sizeof *m1);
    if (!m1)
        return 1;
    struct pm1_coef c;
    struct pm1 s;
    pm1_coefficients(1, 0.5, &c);
    double sink = 0, best_floor = 1e30, best_sweep = 1e30;
    for (int i = 0; i < POINTS; i++) {
        pm1_solve(&c, -0.1 + 0.2 * i / (POINTS - 1), 0.03, 5e-6, &s);
        m1[i] = s.m1;
    }
    for (int r = 0; r < RUNS; r++) {
        double t0 = now();
        for (int i = 0; i < POINTS; i++)
            sink += ellip_K(m1[i]);
        double t1 = now();
        for (int i = 0; i < POINTS; i++) {
            pm1_solve(&c, -0.1 + 0.2 * i / (POINTS - 1), 0.03, 5e-6, &s);
            sink += s.tau_b;
        }
        double t2 = now();
        if (t1 - t0 < best_floor)
            best_floor = t1 - t0;
        if (t2 - t1 < best_sweep)
            best_sweep = t2 - t1;
    }
    printf("perturb sweep: %d points in %.3f s (%.3g points/s); %d complete "
           "elliptic integrals in %.3f s\n",
           POINTS, best_sweep, POINTS / best_sweep, POINTS, best_floor);
    /* sink is printed so that neither loop can be optimised away */
    printf("perturb sweep: ratio to the elliptic-integral floor %.2f (goal "
           "<= 3; checksum %.6g)\n", best_sweep / best_floor, sink);
    free(m1);
    return best_sweep / best_floor <= 3 ? 0 : 1;
}
