#ifndef CORE_EIGEN_H
#define CORE_EIGEN_H
/* The `count` lowest frequencies sqrt(lambda) of K x = lambda M x, K and M
 * symmetric positive definite, n x n row-major (both overwritten), into w
 * in ascending order.  Returns 0, or -1 if LAPACK fails. */
int lowest_frequencies(int n, double *K, double *M, int count, double *w);
#endif
