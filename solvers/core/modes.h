/* Cantilever beam eigenfunctions, eq. (5) of the paper.
 *
 *   phi_i(x) = cosh k x - cos k x - r (sinh k x - sin k x),
 *   r = (cos k + cosh k) / (sin k + sinh k),   1 + cos k cosh k = 0.
 *
 * Written as  phi = A e^{-kx} + B e^{k(x-1)} - cos kx + r sin kx  with
 * A = (1 + r)/2 and B = e^k (1 - r)/2 = (sin k - cos k - e^{-k}) /
 * (1 + 2 e^{-k} sin k - e^{-2k}), every term stays of order one, so the
 * modes keep full precision for any k (the printed form loses about
 * k / ln 10 digits to cancellation between cosh and r sinh).
 * With this scaling the modes are orthonormal on [0, 1] and
 * phi_i(1) = 2 (-1)^(i+1).
 */
#ifndef CORE_MODES_H
#define CORE_MODES_H

enum { MODES_MAX = 40 };

struct mode {
    double k;  /* i-th positive root of 1 + cos k cosh k = 0 */
    double r;
    double a;  /* (1 + r) / 2 */
    double b;  /* e^k (1 - r) / 2 */
    double e_minus_k;
};

/* i-th root (i >= 1) of 1 + cos k cosh k = 0, to the last bit. */
double mode_root(int i);

void mode_init(struct mode *md, int i);

/* d[0..3] = phi, phi', phi'', phi''' at x. */
void mode_eval(const struct mode *md, double x, double d[4]);

/* The first n modes' phi, phi', phi'' at points near one another, as the
 * right-hand side asks for them (every stage of a step puts the mass
 * within a short distance of the last): sin, cos and the two exponentials
 * at x come from their values at a base point x0 by the addition
 * theorems, with short Taylor series for the factors of the increment
 * u = k (x - x0), |u| <= 1/MODES_NEAR_DEN; the base moves to x when x is
 * farther.  Agrees with mode_eval to a few units in the last place
 * (test-modes). */
enum { MODES_NEAR_DEN = 50 };
struct modes_near {
    int n;
    double reach; /* the largest |x - x0| the series take */
    double x0, sin0[MODES_MAX], cos0[MODES_MAX], decay0[MODES_MAX],
        grow0[MODES_MAX];
};
void modes_near_init(struct modes_near *b, const struct mode *mode, int n);
void modes_near_eval(struct modes_near *b, const struct mode *mode, double x,
                     double *phi, double *dphi, double *ddphi);

#endif
