/* sigma-match: the detuning that matches a numerical beat period
 * (Algorithm 4.1).
 *
 * Step 1: the beat period of a column (default the tip deflection) of a
 * time history, from the peaks of its Hilbert envelope
 * (solvers/core/beats.h): mean, spread and number of periods.
 * Step 2: sigma with tau_b(sigma) = the mean period, tau_b of eq. (42) for
 * the one-mode model (9) with p10 = s0 - s_e, p20 = vt0 / 2 (eq. 19).
 * tau_b is scanned on a geometric grid of |sigma| from 1e-7 to omega_1 / 2
 * on the chosen branch, every crossing is bisected, and the match is the
 * crossing nearest sigma = 0 (the others are listed).  Beyond the paper:
 * the slope d tau_b / d sigma there and the interval of sigma that the
 * spread of the periods implies (linearised: spread / |slope|); its
 * condition |tau / (sigma dtau/dsigma)|, and whether it is ill-conditioned
 * (tau_tolerance x condition > 1%); and whether a separatrix of PM1 (m1 =
 * 0 in eq. 39, tau_b infinite) lies between sigma = 0 and the match.
 * Certificate (certify = the same case run at a tighter tolerance and with
 * a second integrator): each history's period and sigma, found the same
 * way; tau_change and sigma_change are the largest differences from this
 * run's, the interval of sigma is widened to sigma_change, and the match
 * is certified when tau_change <= tau_tolerance x tau.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/beats.h"
#include "core/certify.h"
#include "core/cli.h"
#include "core/err.h"
#include "core/out.h"
#include "core/perturb.h"
#include "core/roots.h"
#include "core/table.h"

static const struct par_use use[] = {
    {"in", PAR_REQUIRED},     {"column", "tip"},   {"time", "t"},
    {"m", PAR_REQUIRED},      {"se", PAR_REQUIRED}, {"s0", PAR_REQUIRED},
    {"vt0", PAR_REQUIRED},    {"branch", "negative"},
    {"extremum", "max"},      {"edge", "0.05"},
    {"certify", PAR_OPTIONAL}, {"tau_tolerance", "1e-4"},
};

static const char synopsis[] =
    "Measures the beat period of a time history (peaks of the Hilbert\n"
    "envelope of `column`) and finds the detuning sigma whose perturbation\n"
    "beat period tau_b (eq. 42) equals it (Algorithm 4.1).";

static struct pm1_coef coef;
static double p10, p20;

static double tau_b(double sigma)
{
    struct pm1 s;
    if (pm1_solve(&coef, sigma, p10, p20, &s))
        return NAN;
    return s.tau_b;
}

static double tau_minus(double sigma, void *target)
{
    return tau_b(sigma) - *(double *)target;
}

enum { GRID = 4000, MAX_ROOTS = 64 };
/* The relative error of sigma past which a match is ill-conditioned: the
 * paper prints sigma to one or two digits. */
#define ILL_CONDITIONED 0.01

/* Crossings of tau_b = target on one branch (sign = -1 or +1). */
static int crossings(double sign, double target, double *roots, int found,
                     double *lo_tau, double *hi_tau)
{
    double top = 0.5 * coef.omega1 * (1 - 1e-9);
    double prev_s = 0, prev_f = NAN;
    for (int j = 0; j <= GRID; j++) {
        double s = sign * 1e-7 * pow(top / 1e-7, (double)j / GRID);
        double tau = tau_b(s), f = tau - target;
        if (isfinite(tau)) {
            *lo_tau = fmin(*lo_tau, tau);
            *hi_tau = fmax(*hi_tau, tau);
        }
        if (isfinite(f) && isfinite(prev_f) && (f > 0) != (prev_f > 0) &&
            found < MAX_ROOTS)
            roots[found++] = bisect_root(tau_minus, &target, prev_s, s);
        prev_s = s;
        prev_f = f;
    }
    return found;
}

/* The complementary parameter m1 = (xi2 - xi1) / (xi3 - xi1) of eq. (39),
 * zero on the separatrix (xi1 = xi2, where tau_b is infinite). */
static double complement(double sigma)
{
    struct pm1 s;
    if (pm1_solve(&coef, sigma, p10, p20, &s))
        return NAN;
    return s.m1;
}

/* A minimum of m1 is the separatrix itself when refining it takes m1
 * below this fraction of its value at the grid points either side: m1 is
 * formed without cancellation (core/perturb.h), so at a true zero the
 * golden-section search reaches rounding level, many decades down, while
 * a minimum that is no zero stays near its neighbours.  (m1 itself may be
 * small all along the branch: about 2e-8 for a start in the mass with
 * p20 = 5e-6, with no zero.) */
#define SEPARATRIX_DROP 1e-6
/* With the energy in the mass, the separatrix may lie where the root xi1
 * rises through xi2 ~ 0 within a sliver of sigma far narrower than the
 * grid: there m1 is near 1 at the grid points either side (no minimum),
 * but tau_b's prefactor, 1 / sqrt(xi3 - xi1), diverges.  A maximum of
 * tau_b that refining takes above this many times its neighbours is that
 * pole; a smooth maximum stays near them. */
#define POLE_RISE 10

static double minus_tau_b(double sigma)
{
    return -tau_b(sigma);
}

/* The minimum of f between a and b by golden section. */
static double golden_min(double (*f)(double), double a, double b)
{
    double g = (sqrt(5) - 1) / 2;
    for (int k = 0; k < 200 && fabs(b - a) > 1e-15 * fabs(a); k++) {
        double x1 = b - g * (b - a), x2 = a + g * (b - a);
        if (f(x1) < f(x2))
            b = x2;
        else
            a = x1;
    }
    return (a + b) / 2;
}

/* The separatrix nearest sigma = 0 between 0 and sigma_m on its branch,
 * or NAN: each local minimum of m1 and maximum of tau_b on the scan's
 * geometric grid, in order from zero, refined by golden section.  Each
 * grid point's PM1 is solved once. */
static double separatrix_before(double sigma_m)
{
    double sign = sigma_m < 0 ? -1 : 1, top = fabs(sigma_m);
    if (top <= 1e-7)
        return NAN;
    static double at[GRID + 1], m1[GRID + 1], tau[GRID + 1];
    for (int j = 0; j <= GRID; j++) {
        struct pm1 s;
        at[j] = sign * 1e-7 * pow(top / 1e-7, (double)j / GRID);
        int failed = pm1_solve(&coef, at[j], p10, p20, &s) != NULL;
        m1[j] = failed ? NAN : s.m1;
        tau[j] = failed ? NAN : s.tau_b;
    }
    for (int j = 1; j < GRID; j++) {
        if (m1[j] <= m1[j - 1] && m1[j] <= m1[j + 1]) {
            double x = golden_min(complement, at[j - 1], at[j + 1]);
            if (complement(x) < SEPARATRIX_DROP * fmax(m1[j - 1], m1[j + 1]))
                return x;
        }
        if (tau[j] >= tau[j - 1] && tau[j] >= tau[j + 1]) {
            double x = golden_min(minus_tau_b, at[j - 1], at[j + 1]);
            if (tau_b(x) > POLE_RISE * fmax(tau[j - 1], tau[j + 1]))
                return x;
        }
    }
    return NAN;
}

/* The history's own results that the match passes on (galerkin-integrate's
 * energy diagnostic and its rtol, which data/certified.sh refines), if any. */
enum { RUN_RESULTS = 3 };
static const char *const run_results[RUN_RESULTS] = {
    "energy_drift", "energy_variation", "rtol"};
static double run_result[RUN_RESULTS] = {NAN, NAN, NAN};

/* The beat periods of `column` in the history `path`; keep_results takes
 * its run results. */
static void measure(const struct params *p, const char *path, int keep_results,
                    struct beats *b)
{
    struct table *t = table_read(path);
    const char *why = history_beats(t, par_word(p, "time"),
                                    par_word(p, "column"), par_real(p, "edge"),
                                    strcmp(par_word(p, "extremum"), "min") == 0,
                                    b);
    if (why)
        die_input("%s: %s", t->path, why);
    for (int i = 0; i < RUN_RESULTS && keep_results; i++)
        table_result(t, run_results[i], &run_result[i]);
    table_free(t);
}

/* Every sigma on the chosen branch with tau_b(sigma) = tau; returns how
 * many, the one nearest zero first. */
static int match(const struct params *p, double tau, double *roots)
{
    const char *branch = par_word(p, "branch");
    double lo_tau = INFINITY, hi_tau = 0;
    int n = 0;
    if (strcmp(branch, "positive") != 0)
        n = crossings(-1, tau, roots, n, &lo_tau, &hi_tau);
    if (strcmp(branch, "negative") != 0)
        n = crossings(+1, tau, roots, n, &lo_tau, &hi_tau);
    if (n == 0)
        die_input("no sigma on the %s branch gives tau_b = %.6g: there tau_b "
                  "ranges over [%.6g, %.6g]", branch, tau, lo_tau, hi_tau);
    for (int i = 1; i < n; i++)
        if (fabs(roots[i]) < fabs(roots[0])) {
            double nearest = roots[i];
            roots[i] = roots[0];
            roots[0] = nearest;
        }
    return n;
}

/* The certificate: each history of `certify` (the same case run at a
 * tighter tolerance, and with a second integrator) measured and matched
 * the same way; the largest changes of tau and sigma. */
struct certificate {
    struct certify_list runs;
    double tau[CERTIFY_MAX], sigma[CERTIFY_MAX];
    int periods[CERTIFY_MAX];
    double tau_change, sigma_change;
};

static void certify(const struct params *p, double tau, double sigma,
                    struct certificate *c)
{
    *c = (struct certificate){0};
    certify_list_read(p, &c->runs);
    for (int k = 0; k < c->runs.n; k++) {
        struct beats b;
        double roots[MAX_ROOTS];
        measure(p, c->runs.path[k], 0, &b);
        match(p, b.mean, roots);
        c->tau[k] = b.mean;
        c->sigma[k] = roots[0];
        c->periods[k] = b.peaks - 1;
        c->tau_change = fmax(c->tau_change, fabs(b.mean - tau));
        c->sigma_change = fmax(c->sigma_change, fabs(roots[0] - sigma));
        beats_free(&b);
    }
}

int main(int argc, char **argv)
{
    struct cli cli = {0};
    cli_parse(argc, argv, synopsis, use, sizeof use / sizeof use[0], &cli);
    struct params *p = cli.par;
    double m = par_real(p, "m"), se = par_real(p, "se");
    p10 = par_real(p, "s0") - se;
    p20 = par_real(p, "vt0") / 2;
    pm1_coefficients(m, se, &coef);
    {
        struct pm1 s;
        const char *why = pm1_solve(&coef, 0, p10, p20, &s);
        if (why)
            die_input("the perturbation analysis does not apply: %s", why);
    }

    struct beats b;
    double roots[MAX_ROOTS];
    measure(p, par_word(p, "in"), 1, &b);
    int n = match(p, b.mean, roots);
    double sigma = roots[0];
    double h = 1e-6 * fmax(fabs(sigma), 1e-4);
    double slope = (tau_b(sigma + h) - tau_b(sigma - h)) / (2 * h);
    double spread_half = b.spread / fabs(slope);
    /* Conditioning: the relative change of sigma that a relative change
     * of the period makes, and the separatrix the match may lie beyond
     * (the perturbation orbit is then of the other kind than near
     * sigma = 0). */
    double condition = fabs(b.mean / (sigma * slope));
    double separatrix = separatrix_before(sigma);

    struct certificate c;
    certify(p, b.mean, sigma, &c);
    struct out *o = out_open(cli.output);
    out_begin(o, "sigma-match", p);
    out_comment(o, "beats: peaks of the smoothed Hilbert envelope of '%s' "
                   "in t = [%.9g, %.9g], carrier period %.9g",
                par_word(p, "column"), b.from, b.to, b.carrier);
    for (int k = 0; k < c.runs.n; k++)
        out_comment(o, "certificate run %s: tau = %.17g (%d periods), "
                       "sigma = %.17g", c.runs.path[k], c.tau[k], c.periods[k],
                    c.sigma[k]);
    /* The interval of sigma: the beat spread's, widened to the
     * certificate's change. */
    double half = fmax(spread_half, c.sigma_change);
    out_result(o, "tau_measured", b.mean);
    out_result(o, "tau_spread", b.spread);
    out_result(o, "periods", b.peaks - 1);
    out_result(o, "sigma", sigma);
    out_result(o, "tau_b_at_sigma", tau_b(sigma));
    out_result(o, "dtau_dsigma", slope);
    out_result(o, "sigma_spread_half", spread_half);
    if (c.runs.n) {
        double allowed = par_real(p, "tau_tolerance") * b.mean;
        out_result(o, "tau_change", c.tau_change);
        out_result(o, "tau_allowed", allowed);
        out_result(o, "sigma_change", c.sigma_change);
        out_result(o, "certified", c.tau_change <= allowed);
        /* what the certificate's tolerance on the period allows sigma */
        out_result(o, "sigma_allowed", fabs(allowed / slope));
    }
    /* Ill-conditioned: a change of the period within the certificate's
     * tolerance may move sigma by more than ILL_CONDITIONED of itself. */
    out_result(o, "condition", condition);
    out_result(o, "ill_conditioned",
               condition * par_real(p, "tau_tolerance") > ILL_CONDITIONED);
    out_result(o, "beyond_separatrix", !isnan(separatrix));
    if (!isnan(separatrix)) {
        out_result(o, "separatrix_sigma", separatrix);
        /* how far along from zero detuning to the match it lies */
        out_result(o, "separatrix_percent", 100 * fabs(separatrix / sigma));
    }
    out_result(o, "sigma_low", sigma - half);
    out_result(o, "sigma_high", sigma + half);
    out_result(o, "omega1_onemode", coef.omega1);
    for (int i = 0; i < RUN_RESULTS; i++)
        if (!isnan(run_result[i]))
            out_result(o, run_results[i], run_result[i]);
    for (int i = 1; i < n; i++)
        out_comment(o, "another sigma with the same tau_b: %.17g", roots[i]);
    out_columns(o, "beat t_start t_end period");
    for (int i = 1; i < b.peaks; i++)
        out_row(o, 4, (double[]){i, b.times[i - 1], b.times[i],
                                 b.times[i] - b.times[i - 1]});
    out_close(o);
    beats_free(&b);
    certify_list_free(&c.runs);
    params_free(p);
    return 0;
}
