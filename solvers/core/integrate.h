/* Time integration of the Galerkin equations with SUNDIALS CVODE.
 *
 * Adams (nonstiff, orders 1-12) or BDF (orders 1-5), Newton iteration with
 * a dense difference-quotient Jacobian, scalar relative and absolute
 * tolerances.  Output every dt_out in CV_NORMAL mode (CVODE steps past each
 * output time and interpolates; no stop time truncates its steps).  Root
 * functions s and 1 - s stop the run when the mass reaches either end of
 * the beam; both are of order one, as Debian's 6.4.1 misses roots of tiny
 * functions. */
#ifndef CORE_INTEGRATE_H
#define CORE_INTEGRATE_H

#include "galerkin.h"

struct integrate_opts {
    double t_end, dt_out, rtol, atol;
    long max_steps; /* per output interval; 0: CVODE's default 500 */
    int bdf;
    int progress; /* percent on stderr every few seconds */
};

struct integrate_stats {
    long steps, rhs, jac, setups, error_fails, nonlin_iters, nonlin_fails;
    double mean_step, last_step;
    int order;
};

/* Called at t = 0, dt_out, 2 dt_out, ... with the state. */
typedef void integrate_row_fn(void *ctx, double t, const double *y);

/* Returns NULL, or a message saying what failed and what to change. */
const char *galerkin_integrate(struct galerkin *g, const double *y0,
                               const struct integrate_opts *o,
                               integrate_row_fn *row, void *ctx,
                               struct integrate_stats *st);

#endif
