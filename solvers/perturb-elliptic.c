/* perturb-elliptic: the closed-form perturbation solution PM1 of the
 * one-mode model (9) (Section 3, Algorithm 3.1) and its parametric study
 * (Section 5, Figures 6-13).  The mathematics is in solvers/core/perturb.h.
 *
 *   run = summary  every quantity of Algorithm 3.1 for one parameter set:
 *                  c1, c2, omega1 (10), omega (15), nu1, nu2 (22), G (23),
 *                  L (25), D (29), xi1 < xi2 < xi3 (28), eta (34), kappa
 *                  (37), tau_b (42), T_e, and p1max ... p2min (43);
 *   run = history  xi, p1, p2, gamma, phi1, phi2 on t = 0, dt_out, ...,
 *                  t_end (T1 = t), with s1 = p1 cos(omega t + phi1),
 *                  u1 = p2 cos(omega1 t + phi2) (17), s = s_e + s1 and the
 *                  tip deflection u1 phi1(1);
 *   run = sweep    the summary columns over sweep_points values of sigma or
 *                  s_e, one data block per mass ratio in m_list, in equal
 *                  steps or (sweep_spacing = geometric) equal ratios.
 *
 * Initial values (19): p10 = s0 - s_e and p20 = vt0 / 2, or p10, p20 given
 * directly (one pair or the other).  For an s_e sweep p10, p20 stay fixed.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/cli.h"
#include "core/err.h"
#include "core/grid.h"
#include "core/out.h"
#include "core/perturb.h"

static const struct par_use use[] = {
    {"run", "summary"},        {"m", PAR_OPTIONAL},
    {"se", PAR_OPTIONAL},      {"sigma", PAR_OPTIONAL},
    {"s0", PAR_OPTIONAL},      {"vt0", PAR_OPTIONAL},
    {"p10", PAR_OPTIONAL},     {"p20", PAR_OPTIONAL},
    {"t_end", "1000"},         {"dt_out", "0.1"},
    {"phases", "exact"},       {"sweep", PAR_OPTIONAL},
    {"sweep_min", PAR_OPTIONAL}, {"sweep_max", PAR_OPTIONAL},
    {"sweep_points", "401"},   {"sweep_spacing", "linear"},
    {"m_list", PAR_OPTIONAL},
    {"max_rows", "10000000"},
};

static const char synopsis[] =
    "The closed-form perturbation solution (Algorithm 3.1) of the one-mode\n"
    "model (9) in Jacobi elliptic functions: a summary (run=summary), a time\n"
    "history (run=history) or a sweep over sigma or se for each mass ratio\n"
    "of m_list (run=sweep).  Give p10, p20, or s0, vt0 (p10 = s0 - se,\n"
    "p20 = vt0/2).";

static const char sweep_columns[] =
    "m se sigma omega1 nu1 nu2 xi1 xi2 xi3 eta m1 kappa tau_b p1max p1min "
    "p2max p2min";

static double need(const struct params *p, const char *key, const char *why)
{
    if (!par_has(p, key))
        par_die_missing(p, key, why);
    return par_real(p, key);
}

/* p10, p20 from either pair of keys. */
static void initial_amplitudes(struct params *p, double se, double *p10,
                               double *p20)
{
    int direct = par_has(p, "p10") || par_has(p, "p20");
    int physical = par_has(p, "s0") || par_has(p, "vt0");
    if (direct && physical)
        par_die(p, par_has(p, "p10") ? "p10" : "p20",
                "give either p10, p20 or s0, vt0, not both");
    if (physical) {
        *p10 = need(p, "s0", "with vt0") - se;
        *p20 = need(p, "vt0", "with s0") / 2;
        par_set_derived(p, "p10", *p10, "s0 - se, eq. (19)");
        par_set_derived(p, "p20", *p20, "vt0 / 2, eqs. (8), (19)");
    } else {
        *p10 = need(p, "p10", "or s0 and vt0");
        *p20 = need(p, "p20", "or s0 and vt0");
    }
}

static void sweep_row(struct out *o, const struct pm1 *s)
{
    double row[] = {s->coef.m, s->coef.se, s->sigma, s->coef.omega1, s->nu1,
                    s->nu2, s->xi1, s->xi2, s->xi3, s->eta, s->m1,
                    s->kappa, s->tau_b, s->p1max, s->p1min, s->p2max,
                    s->p2min};
    out_row(o, sizeof row / sizeof row[0], row);
}

static void summary(struct out *o, const struct pm1 *s)
{
    static const char *const kinds[] = {
        [PM1_BEATS] = "beats: xi moves between xi2 and xi3",
        [PM1_CONSTANT] = "constant amplitudes (xi2 = xi3, or p20 = 0)",
        [PM1_UNBOUNDED] = "xi1 = xi2: eta = 1, the beat period is infinite",
    };
    const struct {
        const char *name;
        double value;
    } r[] = {
        {"c1", s->coef.c1},   {"c2", s->coef.c2},
        {"omega1", s->coef.omega1}, {"omega", s->omega},
        {"nu1", s->nu1},      {"nu2", s->nu2},
        {"G", s->G},          {"L", s->L},
        {"D", s->D},          {"xi1", s->xi1},
        {"xi2", s->xi2},      {"xi3", s->xi3},
        {"xi3_minus_xi2", s->d32}, {"xi2_minus_xi1", s->d21},
        {"eta", s->eta},      {"m1", s->m1},
        {"kappa", s->kappa},  {"tau_b", s->tau_b},
        {"Te", s->Te},        {"p1max", s->p1max},
        {"p1min", s->p1min},  {"p2max", s->p2max},
        {"p2min", s->p2min},
    };
    out_text(o, "solution", kinds[s->kind]);
    out_comment(o, "initial value: xi0 = %s", s->starts_at_xi3
                                                   ? "xi3 (energy starts in the beam)"
                                                   : "xi2 (energy starts in the mass)");
    for (size_t i = 0; i < sizeof r / sizeof r[0]; i++) {
        if (isinf(r[i].value))
            out_comment(o, "result %s is infinite (%s)", r[i].name,
                        kinds[s->kind]);
        else
            out_result(o, r[i].name, r[i].value);
    }
}

static void history(struct out *o, const struct pm1 *s, long n, double dt,
                    int eq41)
{
    out_columns(o, "t xi p1 p2 gamma phi1 phi2 s1 u1 s tip");
    for (long i = 0; i <= n; i++) {
        double t = i * dt;
        struct pm1_state st;
        pm1_state_at(s, t, eq41, &st);
        double s1 = st.p1 * cos(s->omega * t + st.phi1);
        double u1 = st.p2 * cos(s->coef.omega1 * t + st.phi2);
        double row[] = {t,  st.xi,   st.p1,   st.p2, st.gamma, st.phi1,
                        st.phi2, s1, u1, s->coef.se + s1,
                        u1 * s->coef.phi1_tip};
        out_row(o, 11, row);
    }
}

/* A sweep's grid and fixed parameter, checked before any output. */
struct sweep {
    const char *what;
    const double *masses;
    int nm, over_se, geometric;
    double lo, hi, fixed;
    long n;
};

static void plan_sweep(struct params *p, struct sweep *w)
{
    w->what = par_word(p, "sweep");
    w->nm = par_list(p, "m_list", &w->masses);
    w->lo = need(p, "sweep_min", "the sweep's first value");
    w->hi = need(p, "sweep_max", "the sweep's last value");
    w->n = par_int(p, "sweep_points");
    w->over_se = strcmp(w->what, "se") == 0;
    w->fixed = w->over_se ? need(p, "sigma", "fixed during an se sweep")
                          : need(p, "se", "fixed during a sigma sweep");
    w->geometric = strcmp(par_word(p, "sweep_spacing"), "geometric") == 0;
    if (w->over_se && (w->lo < 0 || w->hi > 1))
        par_die(p, w->lo < 0 ? "sweep_min" : "sweep_max",
                "s_e must stay on the beam, in [0, 1]");
    if (w->n > 1 && !(w->hi > w->lo))
        par_die(p, "sweep_max", "must exceed sweep_min (%g)", w->lo);
    if (w->geometric && !(w->lo * w->hi > 0))
        par_die(p, "sweep_spacing", "geometric needs sweep_min and sweep_max "
                                    "nonzero and of one sign (%g, %g)", w->lo, w->hi);
    if ((double)w->n * w->nm > par_real(p, "max_rows"))
        par_die(p, "sweep_points", "%ld points for each of %d masses, more "
                                   "than max_rows = %ld rows", w->n, w->nm,
                par_int(p, "max_rows"));
}

static void sweep(struct out *o, struct params *p, const struct sweep *w,
                  double p10, double p20)
{
    out_columns(o, sweep_columns);
    for (int k = 0; k < w->nm; k++) {
        struct pm1_coef c;
        if (!w->over_se)
            pm1_coefficients(w->masses[k], w->fixed, &c);
        for (long i = 0; i < w->n; i++) {
            double x = w->geometric ? grid_geometric(w->lo, w->hi, w->n, i)
                                    : grid_value(w->lo, w->hi, w->n, i);
            if (w->over_se)
                pm1_coefficients(w->masses[k], x, &c);
            struct pm1 s;
            const char *why =
                pm1_solve(&c, w->over_se ? w->fixed : x, p10, p20, &s);
            if (why)
                par_die(p, w->over_se ? "sweep_min" : "m_list",
                        "at m = %g, %s = %g: %s", w->masses[k], w->what, x, why);
            if (isinf(s.tau_b)) { /* no number to plot: break the curve */
                out_comment(o, "m = %g, %s = %.17g: %s", w->masses[k], w->what, x,
                            s.kind == PM1_UNBOUNDED
                                ? "tau_b infinite (xi1 = xi2, eta = 1)"
                                : "no beats (p20 = 0)");
                out_break(o);
                continue;
            }
            sweep_row(o, &s);
        }
        out_break(o);
        out_break(o);
    }
}

int main(int argc, char **argv)
{
    struct cli cli = {0};
    cli_parse(argc, argv, synopsis, use, sizeof use / sizeof use[0], &cli);
    struct params *p = cli.par;
    const char *run = par_word(p, "run");
    int is_sweep = strcmp(run, "sweep") == 0;
    int over_se = is_sweep && par_has(p, "sweep") &&
                  strcmp(par_word(p, "sweep"), "se") == 0;
    if (is_sweep && !par_has(p, "sweep"))
        die_input("run = sweep needs 'sweep' (sigma or se)");
    if (is_sweep && !par_has(p, "m_list"))
        die_input("run = sweep needs 'm_list'");
    double se = over_se ? 0 : need(p, "se", "the equilibrium position");
    double p10, p20;
    if (over_se && (par_has(p, "s0") || par_has(p, "vt0")))
        par_die(p, par_has(p, "s0") ? "s0" : "vt0",
                "an se sweep keeps p10 and p20 fixed: give those instead");
    initial_amplitudes(p, se, &p10, &p20);

    struct pm1 s;
    struct sweep w;
    if (is_sweep)
        plan_sweep(p, &w);
    else {
        double m = need(p, "m", "the mass ratio");
        double sigma = need(p, "sigma", "the detuning");
        struct pm1_coef c;
        pm1_coefficients(m, se, &c);
        const char *why = pm1_solve(&c, sigma, p10, p20, &s);
        if (why)
            par_die(p, "sigma", "%s", why);
        pm1_phases(&s);
        par_set_derived(p, "omega", s.omega, "2 omega1 + sigma, eq. (15)");
    }
    int is_history = strcmp(run, "history") == 0;
    long rows = is_history ? par_output_rows(p) : 0;
    struct out *o = out_open(cli.output);
    out_begin(o, "perturb-elliptic", p);
    if (is_history) {
        summary(o, &s);
        history(o, &s, rows, par_real(p, "dt_out"),
                strcmp(par_word(p, "phases"), "eq41") == 0);
    } else if (strcmp(run, "summary") == 0) {
        summary(o, &s);
        out_columns(o, sweep_columns);
        sweep_row(o, &s);
    } else {
        sweep(o, p, &w, p10, p20);
    }
    out_close(o);
    params_free(p);
    return 0;
}
