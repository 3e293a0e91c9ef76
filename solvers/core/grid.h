/* Grids: the output times t = 0, dt, ..., t_end of a run, and the values
 * of a sweep, lo to hi in n points, the one formula for both ends. */
#ifndef CORE_GRID_H
#define CORE_GRID_H

/* The intervals of the output grid, with slack for rounding; a double,
 * so that a caller can refuse a count past any long. */
double grid_intervals(double t_end, double dt);
/* Point i of n from lo to hi (n = 1: lo). */
double grid_value(double lo, double hi, long n, long i);
/* The same in equal ratios, lo and hi nonzero and of one sign: for a
 * quantity that spans decades (the detuning of a match, from near exact
 * tuning to far from it), with both ends exact. */
double grid_geometric(double lo, double hi, long n, long i);

#endif
