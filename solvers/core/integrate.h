/* Time integration of the Galerkin equations, by one of three methods:
 *
 *   rk8pd  GSL's explicit Prince-Dormand 8(9) with its standard error
 *          control (per component, atol + rtol |y_i|); the fastest at equal
 *          accuracy on these small nonstiff systems (make bench).
 *   adams  SUNDIALS CVODE, Adams-Moulton (orders 1-12), fixed-point
 *          iteration.
 *   bdf    CVODE, BDF (orders 1-5), Newton iteration with a dense
 *          difference-quotient Jacobian.
 *
 * CVODE is the independent second integrator of the convergence
 * certificates.  Output every dt_out, which never shapes the trajectory:
 * both step freely, where their error control puts the steps, and an
 * output between two accepted steps is reached without changing them:
 * rk8pd by one rk8pd step, not kept, from the earlier accepted point;
 * CVODE by its interpolating polynomial, of the step's order.  So a row at
 * time t is the same, bit for bit, whatever dt_out put it on the grid
 * (tests/test-integrate.sh).  The mass must stay on the beam: rk8pd
 * checks 0 < s < 1 after every accepted step, CVODE finds the roots of s
 * and 1 - s (both of order one, as Debian's 6.4.1 misses roots of tiny
 * functions). */
#ifndef CORE_INTEGRATE_H
#define CORE_INTEGRATE_H

#include "galerkin.h"

enum integrate_method { METHOD_RK8PD, METHOD_ADAMS, METHOD_BDF };

/* The names, in the order of the enum, as params.c lists the words. */
extern const char *const integrate_method_name[3];
enum integrate_method integrate_method_named(const char *name);

struct integrate_opts {
    double t_end, dt_out, rtol, atol;
    long max_steps; /* per output interval; 0: no limit */
    enum integrate_method method;
    int progress; /* percent on stderr every few seconds */
};

/* jac, setups, nonlin_iters, nonlin_fails and order are CVODE's alone. */
struct integrate_stats {
    long steps, rhs, jac, setups, error_fails, nonlin_iters, nonlin_fails;
    double mean_step;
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
