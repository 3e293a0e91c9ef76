/* galerkin-integrate: time histories of the Galerkin models of the beam
 * and the moving mass, integrated with GSL's rk8pd (default) or SUNDIALS
 * CVODE (method = adams | bdf), solvers/core/integrate.h.
 *
 *   model = nm1         the one-mode Taylor-expanded equations (9)
 *   model = nm          equations (3)-(4) with `modes` cantilever modes (5),
 *                       every position-dependent term at x = s(t)
 *   model = lagrangian  (3)-(4) with the full transverse acceleration of the
 *                       mass in (3): the energy-conserving Euler-Lagrange
 *                       equations (solvers/core/galerkin.h)
 *   model = arclength   (3) as printed and (4) with the term m s'^2 w' phi_i':
 *                       the Euler-Lagrange equations when the mass moves
 *                       along the deflected beam's tangent (galerkin.h)
 *   correction = static one more basis function beside the modes of nm,
 *                       lagrangian or arclength: the static deflection under
 *                       a point load at se that the modes miss (galerkin.h);
 *                       its coordinate is the last alpha column
 *
 * Initial values (6)-(8): s(0) = s0, alpha_1(0) = vt0 / 2, the rest and all
 * velocities zero.  omega is given, or omega_from derives omega = 2 omega_1
 * from eq. (10), the FEM (`elements`) or the Galerkin model (`modes`).
 * Columns: t s sdot alpha1..N alphadot1..N tip energy, with s the absolute
 * position for every model and tip = v(1, t); `columns` keeps t and the
 * ones it names (the pipeline's histories need only s and tip).  Solver
 * statistics follow the data as `# result` lines; steps' mean is the
 * "average delta t" of Tables 2 and 4.  Before the data, the run's natural
 * detuning omega - 2 omega_1, with the one-mode omega_1 of eq. (10).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/alloc.h"
#include "core/cli.h"
#include "core/err.h"
#include "core/frequencies.h"
#include "core/galerkin.h"
#include "core/integrate.h"
#include "core/out.h"
#include "core/vocabulary.h"

static const struct par_use use[] = {
    {"model", "nm"},          {"modes", "4"},
    {"correction", "none"},
    {"m", PAR_REQUIRED},      {"se", PAR_REQUIRED},
    {"s0", PAR_REQUIRED},     {"vt0", PAR_REQUIRED},
    {"omega", PAR_OPTIONAL},  {"omega_from", PAR_OPTIONAL},
    {"elements", "20"},       {"t_end", PAR_REQUIRED},
    {"dt_out", "0.01"},       {"rtol", "1e-10"},
    {"atol", "1e-12"},        {"method", "rk8pd"},
    {"max_steps", "1000000"}, {"tolerance_scale", "1"},
    {"max_rows", "10000000"}, {"columns", "all"},
};

static const char synopsis[] =
    "Integrates the Galerkin equations of the cantilever with a sliding\n"
    "spring-mass (model nm1: eq. 9; nm: eqs. 3-4 with N modes; lagrangian\n"
    "and arclength: two energy-conserving completions) with GSL's rk8pd or SUNDIALS CVODE\n"
    "(method) and writes the state every dt_out.  Give omega, or\n"
    "omega_from = onemode|fem|galerkin for omega = 2 omega_1.";

struct writer {
    struct out *o;
    struct galerkin *g;
    double *row;     /* every column */
    int *kept, nkept; /* the ones written, in the order `columns` names */
    double *written;
    double e0, e_low, e_high; /* the energy column's first value and range */
};

static void write_row(void *ctx, double t, const double *y)
{
    struct writer *w = ctx;
    struct galerkin *g = w->g;
    int n = g->n, k = 0;
    w->row[k++] = t;
    w->row[k++] = g->model == MODEL_NM1 ? g->se + y[0] : y[0];
    for (int i = 1; i < 2 * n + 2; i++)
        w->row[k++] = y[i];
    w->row[k++] = galerkin_tip(g, y);
    double e = w->row[k++] = galerkin_energy(g, y);
    if (t == 0)
        w->e0 = w->e_low = w->e_high = e;
    w->e_low = fmin(w->e_low, e);
    w->e_high = fmax(w->e_high, e);
    for (int i = 0; i < w->nkept; i++)
        w->written[i] = w->row[w->kept[i]];
    out_row(w->o, w->nkept, w->written);
}

/* Every column's name, blank-separated: t s sdot alpha1..N alphadot1..N
 * tip energy. */
static char *all_columns(int n)
{
    size_t cap = 64 + 24 * (size_t)n;
    char *names = xmalloc(cap);
    int len = snprintf(names, cap, "t s sdot");
    for (int i = 1; i <= n; i++)
        len += snprintf(names + len, cap - len, " alpha%d", i);
    for (int i = 1; i <= n; i++)
        len += snprintf(names + len, cap - len, " alphadot%d", i);
    snprintf(names + len, cap - len, " tip energy");
    return names;
}

/* The columns `columns` keeps (t first, always) into w, and their names
 * into the column line `line` (of at least the length of `all`). */
static void choose_columns(const struct params *p, const char *all,
                           struct writer *w, int ncol, char *line)
{
    const char *chosen = par_word(p, "columns");
    if (strcmp(chosen, "all") == 0)
        chosen = all + 1; /* "t" is always there */
    w->kept = malloc(ncol * sizeof *w->kept);
    char **name = malloc(ncol * sizeof *name), *save;
    char *names = strdup(all), *wanted = strdup(chosen);
    if (!w->kept || !name || !names || !wanted)
        die_runtime("out of memory");
    int k = 0;
    for (char *t = strtok_r(names, " ", &save); t;
         t = strtok_r(NULL, " ", &save))
        name[k++] = t;
    w->kept[0] = 0;
    w->nkept = 1;
    strcpy(line, "t");
    for (char *t = strtok_r(wanted, " \t", &save); t;
         t = strtok_r(NULL, " \t", &save)) {
        int c = 0;
        while (c < ncol && strcmp(name[c], t) != 0)
            c++;
        if (c == ncol)
            par_die(p, "columns",
                    "no column '%s' among this model's columns: %s", t, all);
        for (int i = 0; i < w->nkept; i++)
            if (w->kept[i] == c)
                par_die(p, "columns", "column '%s' named twice%s", t,
                        c == 0 ? " (t is always written)" : "");
        w->kept[w->nkept++] = c;
        strcat(strcat(line, " "), t);
    }
    free(name);
    free(names);
    free(wanted);
}

static double derived_omega(struct params *p, double m, double se)
{
    int given = par_has(p, "omega"), derived = par_has(p, "omega_from");
    if (given && derived)
        par_die(p, "omega_from", "give omega or omega_from, not both");
    if (given)
        return par_real(p, "omega");
    if (!derived)
        par_die_missing(p, "omega", "or omega_from, to derive it");
    const char *from = par_word(p, "omega_from");
    double w1;
    char how[96];
    if (strcmp(from, "onemode") == 0) {
        w1 = onemode_omega1(m, se);
        snprintf(how, sizeof how, "2 x one-mode omega_1 of eq. (10)");
    } else if (strcmp(from, "fem") == 0) {
        int ne = (int)par_int(p, "elements");
        const char *why = fem_frequencies(m, se, ne, 1, &w1);
        if (why)
            die_runtime("finite elements: %s", why);
        snprintf(how, sizeof how, "2 x FEM omega_1, %d elements", ne);
    } else {
        int nm = (int)par_int(p, "modes");
        const char *why = galerkin_frequencies(m, se, nm, 1, &w1);
        if (why)
            die_runtime("Galerkin matrices: %s", why);
        snprintf(how, sizeof how, "2 x Galerkin omega_1, %d modes", nm);
    }
    par_set_derived(p, "omega", 2 * w1, how);
    return 2 * w1;
}

int main(int argc, char **argv)
{
    struct cli cli = {0};
    cli_parse(argc, argv, synopsis, use, sizeof use / sizeof use[0], &cli);
    struct params *p = cli.par;
    const char *name = par_word(p, "model");
    enum galerkin_model model = galerkin_model_named(name);
    double m = par_real(p, "m"), se = par_real(p, "se");
    double s0 = par_real(p, "s0"), vt0 = par_real(p, "vt0");
    if (se <= 0 || se >= 1)
        par_die(p, "se", "the mass must rest strictly inside the beam, "
                         "0 < se < 1");
    if (s0 <= 0 || s0 >= 1)
        par_die(p, "s0", "the mass must start strictly inside the beam, "
                         "0 < s0 < 1");
    struct integrate_opts o = {
        .t_end = par_real(p, "t_end"),
        .dt_out = par_real(p, "dt_out"),
        .rtol = par_real(p, "rtol") * par_real(p, "tolerance_scale"),
        .atol = par_real(p, "atol") * par_real(p, "tolerance_scale"),
        .max_steps = par_int(p, "max_steps"),
        .method = integrate_method_named(par_word(p, "method")),
        .progress = !cli.quiet,
    };
    /* The effective tolerances, not only their factors, within the ranges
     * of rtol and atol themselves (rtol=0.1 tolerance_scale=1000 would
     * integrate at rtol = 100). */
    static const char *const tolerance[] = {"rtol", "atol"};
    for (int k = 0; k < 2; k++) {
        char why[160];
        double v = k ? o.atol : o.rtol;
        const char *bad = value_in_range(vocabulary_find(tolerance[k]), v, why, sizeof why);
        if (bad)
            par_die(p, "tolerance_scale", "%s x tolerance_scale = %g: %s",
                    tolerance[k], v, bad);
    }
    par_output_rows(p);
    double omega = derived_omega(p, m, se);

    static struct galerkin g;
    galerkin_init(&g, model, (int)par_int(p, "modes"), m, se, omega);
    if (strcmp(par_word(p, "correction"), "static") == 0) {
        if (model == MODEL_NM1)
            par_die(p, "correction", "eq. (9) has one mode and no "
                                     "correction; use nm, lagrangian or "
                                     "arclength");
        if (par_has(p, "omega_from") &&
            strcmp(par_word(p, "omega_from"), "galerkin") == 0)
            par_die(p, "correction", "omega_from = galerkin is the plain "
                                     "modes' omega_1; with the correction "
                                     "give omega or omega_from = fem");
        if (g.n >= MODES_MAX)
            par_die(p, "modes", "the correction is one more basis "
                                "function: at most %d modes with it",
                    MODES_MAX - 1);
        galerkin_correct(&g);
    }
    int n = g.n, size = galerkin_size(&g);
    double *y0 = malloc(size * sizeof *y0);
    int ncol = size + 3; /* t, the state, tip and energy */
    struct writer w = {.g = &g, .row = malloc(ncol * sizeof(double)),
                       .written = malloc(ncol * sizeof(double))};
    char *all = all_columns(n), *line = malloc(strlen(all) + 1);
    if (!y0 || !w.row || !w.written || !line)
        die_runtime("out of memory");
    choose_columns(p, all, &w, ncol, line);
    galerkin_initial(&g, s0, vt0, y0);

    w.o = out_open(cli.output);
    out_begin(w.o, "galerkin-integrate", p);
    out_result(w.o, "rtol", o.rtol); /* rtol x tolerance_scale */
    if (model == MODEL_NM1)
        out_result(w.o, "omega1_onemode", g.omega1);
    /* omega - 2 omega_1 with eq. (10)'s omega_1, whatever the model: the
     * detuning of the perturbation solution (eq. 19) at the run's own
     * omega, beside which the matched sigma is read */
    out_result(w.o, "natural_detuning", omega - 2 * onemode_omega1(m, se));
    out_columns(w.o, line);

    struct integrate_stats st;
    const char *why = galerkin_integrate(&g, y0, &o, write_row, &w, &st);
    if (why)
        die_runtime("%s", why);
    out_result(w.o, "steps", st.steps);
    out_result(w.o, "mean_step", st.mean_step);
    out_result(w.o, "rhs_evals", st.rhs);
    /* nm1, lagrangian and arclength conserve their energy column exactly,
     * so its change measures the integration error; eqs. (3)-(4) conserve
     * none. */
    double variation = fmax(w.e_high - w.e0, w.e0 - w.e_low) / w.e0;
    if (model == MODEL_NM) {
        out_comment(w.o, "eqs. (3)-(4) conserve no energy: its variation "
                         "is the model's, not an integration error");
        out_result(w.o, "energy_variation", variation);
    } else
        out_result(w.o, "energy_drift", variation);
    out_result(w.o, "error_test_fails", st.error_fails);
    if (o.method != METHOD_RK8PD) {
        out_result(w.o, "jac_evals", st.jac);
        out_result(w.o, "nonlinear_iters", st.nonlin_iters);
    }
    out_close(w.o);
    if (!cli.quiet)
        fprintf(stderr,
                "%s: %s, %ld steps (mean %.6g), %ld RHS evaluations, %ld "
                "error test failures\n",
                err_program(), integrate_method_name[o.method], st.steps,
                st.mean_step, st.rhs, st.error_fails);
    free(all);
    free(line);
    free(y0);
    free(w.row);
    free(w.written);
    free(w.kept);
    params_free(p);
    return 0;
}
