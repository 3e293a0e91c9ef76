#include "galerkin.h"

#include <math.h>
#include <string.h>

#include "perturb.h"

int galerkin_model_named(const char *name)
{
    const char *w = GALERKIN_MODELS;
    size_t n = strlen(name);
    for (int k = 0; *w; k++) {
        const char *bar = strchr(w, '|');
        size_t len = bar ? (size_t)(bar - w) : strlen(w);
        if (len == n && strncmp(w, name, n) == 0)
            return k;
        w += len + (bar != NULL);
    }
    return -1;
}

void galerkin_init(struct galerkin *g, enum galerkin_model model, int modes,
                   double m, double se, double omega)
{
    g->model = model;
    g->n = g->modes = model == MODEL_NM1 ? 1 : modes;
    g->corrected = 0;
    g->m = m;
    g->se = se;
    g->omega = omega;
    for (int i = 0; i < g->n; i++) {
        double d[4];
        mode_init(&g->mode[i], i + 1);
        g->k4[i] = pow(g->mode[i].k, 4);
        mode_eval(&g->mode[i], 1, d);
        g->phi_tip[i] = d[0];
    }
    modes_near_init(&g->near, g->mode, g->n);
    struct pm1_coef c;
    pm1_coefficients(m, se, &c);
    g->c1 = c.c1;
    g->c2 = c.c2;
    g->omega1 = c.omega1;
}

/* G(x, xi) and its first two derivatives in x. */
static void green(double x, double xi, double d[3])
{
    if (x <= xi) {
        d[0] = x * x * (3 * xi - x) / 6;
        d[1] = x * (xi - 0.5 * x);
        d[2] = xi - x;
    } else {
        d[0] = xi * xi * (3 * x - xi) / 6;
        d[1] = 0.5 * xi * xi;
        d[2] = 0;
    }
}

/* The correction's phi, phi', phi'' at x, in the last slot of the arrays,
 * from the modes' there; nothing without the correction. */
static void add_correction(const struct galerkin *g, double x, double *phi,
                           double *dphi, double *ddphi)
{
    if (!g->corrected)
        return;
    double d[3];
    green(x, g->se, d);
    for (int i = 0; i < g->modes; i++) {
        d[0] -= g->c[i] * phi[i];
        d[1] -= g->c[i] * dphi[i];
        d[2] -= g->c[i] * ddphi[i];
    }
    int last = g->n - 1;
    phi[last] = g->norm * d[0];
    dphi[last] = g->norm * d[1];
    ddphi[last] = g->norm * d[2];
}

/* k_i and phi_i(x) of any mode i: mode_init and mode_eval where their
 * exponentials stay in range, beyond that the limit of large k
 * (k = (i - 1/2) pi to the last bit, r = 1, b = sin k - cos k up to
 * e^{-2k}). */
static double mode_value(int i, double x, double *k)
{
    enum { EXACT_MODES = 150 };
    if (i <= EXACT_MODES) {
        struct mode md;
        double d[4];
        mode_init(&md, i);
        mode_eval(&md, x, d);
        *k = md.k;
        return d[0];
    }
    *k = (i - 0.5) * M_PI;
    return exp(-*k * x) + (sin(*k) - cos(*k)) * exp(*k * (x - 1)) -
           cos(*k * x) + sin(*k * x);
}

void galerkin_shapes(const struct galerkin *g, double x, double *phi,
                     double *dphi, double *ddphi)
{
    for (int i = 0; i < g->modes; i++) {
        double d[4];
        mode_eval(&g->mode[i], x, d);
        phi[i] = d[0];
        dphi[i] = d[1];
        ddphi[i] = d[2];
    }
    add_correction(g, x, phi, dphi, ddphi);
}

void galerkin_correct(struct galerkin *g)
{
    /* M = sum_{i>N} c_i^2 with c_i = phi_i(xi) / k_i^4 ~ i^-4: the terms
     * beyond TAIL add less than 1e-25 of the sum */
    enum { TAIL = 20000 };
    int n = g->modes;
    double xi = g->se, d[4], mass = 0, psi_xi = xi * xi * xi / 3;
    for (int i = TAIL; i > n; i--) { /* smallest first */
        double k, ci = mode_value(i, xi, &k) / pow(k, 4);
        mass += ci * ci;
    }
    for (int i = 0; i < n; i++) {
        mode_eval(&g->mode[i], xi, d);
        g->c[i] = d[0] / g->k4[i];
        psi_xi -= d[0] * g->c[i];
    }
    g->corrected = 1;
    g->norm = 1 / sqrt(mass);
    g->k4[n] = psi_xi / mass;
    g->n = n + 1;
    double phi[MODES_MAX], dphi[MODES_MAX], ddphi[MODES_MAX];
    galerkin_shapes(g, 1, phi, dphi, ddphi);
    g->phi_tip[n] = phi[n];
}

int galerkin_size(const struct galerkin *g) { return 2 * g->n + 2; }

void galerkin_initial(const struct galerkin *g, double s0, double vt0,
                      double *y)
{
    for (int i = 0; i < galerkin_size(g); i++)
        y[i] = 0;
    y[0] = g->model == MODEL_NM1 ? s0 - g->se : s0;
    y[2] = 0.5 * vt0;
}

static int rhs_nm1(const struct galerkin *g, const double *y, double *f)
{
    double x = y[0], xd = y[1], a = y[2], ad = y[3];
    double mc2 = g->m * g->c2;
    /* [1, c1 a; m c2 a, 1 + 2 m c2 x] (x'', a'') = (r1, r2) */
    double r1 = -g->omega * g->omega * x;
    double r2 = -g->omega1 * g->omega1 * a - 2 * mc2 * xd * ad;
    double a11 = 1, a12 = g->c1 * a, a21 = mc2 * a, a22 = 1 + 2 * mc2 * x;
    double det = a11 * a22 - a12 * a21;
    if (!(fabs(det) > 1e-12))
        return -1;
    f[0] = xd;
    f[1] = (r1 * a22 - a12 * r2) / det;
    f[2] = ad;
    f[3] = (a11 * r2 - a21 * r1) / det;
    return 0;
}

/* phi, phi', phi'' of every mode at s, and w' = phi'.a, w'' = phi''.a,
 * phi'.a' for the state y. */
static void at_mass(struct galerkin *g, const double *y, double *w1,
                    double *w2, double *w1dot)
{
    int n = g->n;
    const double *a = y + 2, *ad = y + 2 + n;
    *w1 = *w2 = *w1dot = 0;
    modes_near_eval(&g->near, g->mode, y[0], g->phi, g->dphi, g->ddphi);
    add_correction(g, y[0], g->phi, g->dphi, g->ddphi);
    for (int i = 0; i < n; i++) {
        *w1 += g->dphi[i] * a[i];
        *w2 += g->ddphi[i] * a[i];
        *w1dot += g->dphi[i] * ad[i];
    }
}

int galerkin_rhs(struct galerkin *g, const double *y, double *f)
{
    if (g->model == MODEL_NM1)
        return rhs_nm1(g, y, f);
    int n = g->n;
    const double *a = y + 2, *ad = y + 2 + n;
    double s = y[0], sd = y[1], m = g->m;
    double w1, w2, w1dot;
    at_mass(g, y, &w1, &w2, &w1dot);
    double lambda = g->model == MODEL_LAGRANGIAN;
    /* Everything of V' but the accelerations. */
    double vrest = 2 * sd * w1dot + sd * sd * w2;
    double rs = -g->omega * g->omega * (s - g->se) - lambda * w1 * vrest;
    /* arclength: the term m s'^2 w' phi_i' of its (4) */
    double tangent = g->model == MODEL_ARCLENGTH ? m * sd * sd * w1 : 0;
    double P = 0, phir = 0;
    for (int i = 0; i < n; i++) {
        g->r[i] = -g->k4[i] * a[i] - m * g->phi[i] * vrest -
                  tangent * g->dphi[i];
        P += g->phi[i] * g->phi[i];
        phir += g->phi[i] * g->r[i];
    }
    /* q = phi . a'', from the rank-two structure (solvers/core/galerkin.h) */
    double D = 1 + lambda * w1 * w1;
    double den = (1 + m * P) * D - m * P * w1 * w1;
    if (!(den > 1e-12))
        return -1;
    double q = (D * phir - m * P * w1 * rs) / den;
    double sdd = (rs - w1 * q) / D;
    f[0] = sd;
    f[1] = sdd;
    for (int i = 0; i < n; i++) {
        f[2 + i] = ad[i];
        f[2 + n + i] = g->r[i] - m * g->phi[i] * (q + w1 * sdd);
    }
    return 0;
}

double galerkin_tip(const struct galerkin *g, const double *y)
{
    double v = 0;
    for (int i = 0; i < g->n; i++)
        v += g->phi_tip[i] * y[2 + i];
    return v;
}

double galerkin_energy(const struct galerkin *g, const double *y)
{
    int n = g->n;
    const double *a = y + 2, *ad = y + 2 + n;
    if (g->model == MODEL_NM1) { /* the invariant of (9): galerkin.h */
        double x = y[0], xd = y[1];
        double weight = g->m * g->omega1 * g->omega1 / g->k4[0]; /* m / M */
        return 0.5 * ((1 + 2 * g->m * g->c2 * x) * ad[0] * ad[0] +
                      g->omega1 * g->omega1 * a[0] * a[0]) +
               weight * (0.5 * (xd * xd + g->omega * g->omega * x * x) +
                         g->c1 * xd * a[0] * ad[0]);
    }
    /* galerkin_shapes, not the right-hand side's modes_near_eval: the
     * output rows must not move the base point the integration's stages
     * use. */
    double w1 = 0, e = 0, V = 0;
    double phi[MODES_MAX], dphi[MODES_MAX], ddphi[MODES_MAX];
    galerkin_shapes(g, y[0], phi, dphi, ddphi);
    for (int i = 0; i < n; i++) {
        w1 += dphi[i] * a[i];
        e += 0.5 * (ad[i] * ad[i] + g->k4[i] * a[i] * a[i]);
        V += phi[i] * ad[i];
    }
    V += y[1] * w1;
    double ds = y[0] - g->se;
    /* arclength: the mass moves along the tangent, not the vertical */
    double along = g->model == MODEL_ARCLENGTH ? y[1] * y[1] * w1 * w1 : 0;
    return e + 0.5 * g->m * (y[1] * y[1] + V * V - along +
                             g->omega * g->omega * ds * ds);
}
