/* The Galerkin equations of motion of the beam and the moving mass.
 *
 * nm (eqs. 3-4, N cantilever modes, s the absolute position):
 *   s'' + omega^2 (s - s_e) + w' (phi . a'') = 0,
 *   a_i'' + k_i^4 a_i + m phi_i V' = 0,
 *   V' = phi . a'' + s'' w' + 2 s' (phi' . a') + s'^2 w'',
 * with phi, phi', phi'' at x = s(t), w' = phi' . a, w'' = phi'' . a.
 * V = d/dt v(s(t), t) is the transverse velocity of the mass, and (4) is
 * m phi_i V'.  lagrangian (beyond the paper) replaces phi . a'' in the
 * s-equation by the whole V': the Euler-Lagrange equations of
 *   E = |a'|^2/2 + sum k_i^4 a_i^2/2 + m (s'^2 + V^2)/2
 *       + m omega^2 (s - s_e)^2/2,
 * which conserve E exactly.  The paper's (3) keeps only the quadratic
 * coupling, so E is not conserved by nm (report/reading-notes.md).
 * arclength (beyond the paper) takes the mass's velocity along the
 * deflected beam's tangent, T = |a'|^2/2 + m (s'^2 + V^2 - s'^2 w'^2)/2:
 * its Euler-Lagrange equations are (3) exactly and (4) with the added term
 *   a_i'' + k_i^4 a_i + m phi_i V' + m s'^2 w' phi_i' = 0,
 * and they conserve E = T + sum k_i^4 a_i^2/2 + m omega^2 (s - s_e)^2/2
 * (derivation: report/reading-notes.md).
 *
 * nm1 (eq. 9, one mode, y = s - s_e):
 *   y'' + omega^2 y + c1 a'' a = 0,
 *   a'' + omega1^2 a + m c2 (y'' a + 2 y' a' + 2 y a'') = 0;
 * (9) is the Euler-Lagrange system of
 *   L = y'^2/2 - omega^2 y^2/2 + beta ((1 + 2 m c2 y) a'^2 - omega1^2 a^2)/2
 *       + c1 y' a a',   beta = c1 / (m c2) = M / m,  M = 1 + m phi1(s_e)^2
 * (the a-equation times beta), so its "energy" column is the exact
 * invariant, divided by beta so that m = 0 leaves the beam's energy:
 *   E = ((1 + 2 m c2 y) a'^2 + omega1^2 a^2)/2
 *       + (m / M) (y'^2/2 + omega^2 y^2/2 + c1 y' a a').
 *
 * The accelerations solve an identity-plus-rank-two system in O(N), with
 * no allocation; the state is (s, s', a_1..a_N, a_1'..a_N').
 *
 * The static correction (beyond the paper; issue 22, item 3) adds to the
 * N cantilever modes one basis function, the part of the static
 * deflection under a unit point load at xi = s_e that the N modes miss:
 *   psi(x) = G(x, xi) - sum_{i<=N} phi_i(xi) phi_i(x) / k_i^4,
 *   G(x, xi) = x^2 (3 xi - x) / 6 (x <= xi),  xi^2 (3 x - xi) / 6 (x >= xi),
 * the cantilever's Green's function (EI = 1).  Since the integral of
 * G phi_i is phi_i(xi) / k_i^4, psi is orthogonal to the N modes in mass
 * and in stiffness, so with psi / sqrt(M) as mode N + 1, of stiffness
 * K / M, the equations above hold unchanged: M = int psi^2 =
 * sum_{i>N} (phi_i(xi) / k_i^4)^2 and K = int psi''^2 = psi(xi).  It is
 * the residual flexibility of the missing modes at the mass's rest
 * position; as N grows, psi vanishes, so the corrected model has the
 * modes' own limit. */
#ifndef CORE_GALERKIN_H
#define CORE_GALERKIN_H

#include "modes.h"

/* The models, one spelling each: nm1 is eq. (9); nm is eqs. (3)-(4) as
 * printed; lagrangian and arclength their two energy-conserving completions
 * (report/reading-notes.md).  GALERKIN_MODELS lists them for the
 * parameter vocabulary, in the order of the enum. */
enum galerkin_model { MODEL_NM1, MODEL_NM, MODEL_LAGRANGIAN, MODEL_ARCLENGTH };
#define GALERKIN_MODELS "nm1|nm|lagrangian|arclength"
/* The model of that name, or -1. */
int galerkin_model_named(const char *name);

struct galerkin {
    enum galerkin_model model;
    int n;             /* basis functions (1 for nm1) */
    int modes;         /* of them cantilever modes: n, or n - 1 corrected */
    /* the static correction, basis function n - 1: psi(x) / sqrt(M) =
     * norm (G(x, se) - c . phi(x)) */
    int corrected;
    double norm, c[MODES_MAX];
    double m, se, omega;
    double c1, c2, omega1; /* nm1: eq. (10) */
    struct mode mode[MODES_MAX];
    double k4[MODES_MAX];
    double phi_tip[MODES_MAX];
    /* scratch for the right-hand side */
    double phi[MODES_MAX], dphi[MODES_MAX], ddphi[MODES_MAX], r[MODES_MAX];
    struct modes_near near;
};

void galerkin_init(struct galerkin *g, enum galerkin_model model, int modes,
                   double m, double se, double omega);

/* Adds the static correction (above) to the model's N modes: N + 1 < MODES_MAX
 * basis functions; not for nm1. */
void galerkin_correct(struct galerkin *g);

/* phi, phi', phi'' of the n basis functions at x. */
void galerkin_shapes(const struct galerkin *g, double x, double *phi,
                     double *dphi, double *ddphi);

/* Number of state variables, 2 n + 2. */
int galerkin_size(const struct galerkin *g);

/* Initial values (6)-(8): s(0) = s0, a_1(0) = vt0 / 2, all else zero. */
void galerkin_initial(const struct galerkin *g, double s0, double vt0,
                      double *y);

/* dy/dt; returns 0, or -1 where the acceleration system is singular. */
int galerkin_rhs(struct galerkin *g, const double *y, double *dydt);

/* Tip deflection v(1, t) and the energy column. */
double galerkin_tip(const struct galerkin *g, const double *y);
double galerkin_energy(const struct galerkin *g, const double *y);

#endif
