/* case-check: one case of the analysis, checked before anything is made
 * of it, and what the other steps of the case need to know of it.
 *
 * A case is one parameter file (params/cases/NAME.par, or any file for
 * `make case CASE=FILE`): the physics (m, s_e), the start (s0, vt0), the
 * model and its modes, the span and output step, the tolerances, the
 * spectra's windows, and where the paper shows it (figures, table).  Every
 * key the file gives is checked here for type and range, as the program
 * that uses it would, and more: a key that no step of a case reads is
 * refused (a case file holds nothing else), m > 0 (without the mass there
 * is no internal resonance), 0 < s_e (at the clamp phi1'(0) = 0 and the
 * mass is not coupled, eq. 10), a start with motion (s0 != s_e or vt0 !=
 * 0), omega or omega_from (one of the two), and mode-count lists that
 * double.  Results: the start's amplitudes of
 * eq. (19), p10 = s0 - s_e and p20 = vt0 / 2, and omega_1 of eq. (10).
 */
#include <stdio.h>
#include <string.h>

#include "core/cli.h"
#include "core/err.h"
#include "core/out.h"
#include "core/params.h"
#include "core/perturb.h"

static const struct par_use use[] = {
    {"m", PAR_REQUIRED},            {"se", PAR_REQUIRED},
    {"s0", PAR_REQUIRED},           {"vt0", PAR_REQUIRED},
    {"model", PAR_REQUIRED},        {"modes", PAR_OPTIONAL},
    {"correction", PAR_OPTIONAL},   {"omega", PAR_OPTIONAL},
    {"omega_from", PAR_OPTIONAL},   {"elements", PAR_OPTIONAL},
    {"method", PAR_OPTIONAL},       {"sigma", PAR_OPTIONAL},
    {"run", PAR_OPTIONAL},          {"t_end", PAR_REQUIRED},
    {"dt_out", PAR_OPTIONAL},       {"rtol", PAR_OPTIONAL},
    {"atol", PAR_OPTIONAL},         {"max_steps", PAR_OPTIONAL},
    {"segment", PAR_OPTIONAL},      {"segments", PAR_OPTIONAL},
    {"overlap", PAR_OPTIONAL},      {"figures", PAR_OPTIONAL},
    {"table", PAR_OPTIONAL},        {"eq41_phases", PAR_OPTIONAL},
    {"reading_periods", PAR_OPTIONAL},
    {"continuum_modes", PAR_OPTIONAL},
    {"continuum_static", PAR_OPTIONAL},
};

static const char synopsis[] =
    "Checks one case of the analysis (a parameter file of params/cases/,\n"
    "or a user's for `make case`): every key it gives, that it gives no key\n"
    "which no step of a case reads, m > 0, 0 < s_e, a start with motion and\n"
    "doubling mode-count lists.  Writes the case's parameters and the start's\n"
    "amplitudes p10, p20 (eq. 19) and omega_1 (eq. 10).";

/* A list of mode counts: whole numbers, each twice the one before, at
 * least four (the continuum study extrapolates over the last three and
 * checks the triple before: solvers/continuum-limit.c). */
static void check_modes(const struct params *p, const char *key)
{
    if (!par_has(p, key))
        return;
    const double *n;
    int k = par_list(p, key, &n);
    for (int i = 0; i < k; i++) {
        if (n[i] != (double)(long)n[i])
            par_die(p, key, "%g is not a whole number of modes", n[i]);
        if (i > 0 && n[i] != 2 * n[i - 1])
            par_die(p, key, "%g after %g: each count must be twice the one "
                            "before", n[i], n[i - 1]);
    }
    if (k < 4)
        par_die(p, key, "fewer than four mode counts");
}

int main(int argc, char **argv)
{
    struct cli cli = {0};
    cli_parse(argc, argv, synopsis, use, sizeof use / sizeof use[0], &cli);
    struct params *p = cli.par;
    par_refuse_unused(p, "no step of a case reads it");
    if (!(par_real(p, "m") > 0))
        par_die(p, "m", "a case needs the mass: m must be positive");
    if (!(par_real(p, "se") > 0))
        par_die(p, "se", "at the clamp the mass is not coupled to the beam "
                         "(phi1'(0) = 0): s_e must be positive");
    double p10 = par_real(p, "s0") - par_real(p, "se");
    double p20 = par_real(p, "vt0") / 2;
    if (p10 == 0 && p20 == 0)
        par_die(p, "vt0", "with s0 = s_e the start has no motion");
    if (strcmp(par_word(p, "model"), "nm1") != 0 && !par_has(p, "modes"))
        par_die_missing(p, "modes", "the number of modes of the model");
    /* galerkin-integrate's rule, checked before any run: the excitation
     * frequency given, or how to derive it, not both */
    if (!par_has(p, "omega") && !par_has(p, "omega_from"))
        par_die_missing(p, "omega", "or omega_from, to derive it");
    if (par_has(p, "omega") && par_has(p, "omega_from"))
        par_die(p, "omega", "given with omega_from: give one of the two");
    check_modes(p, "continuum_modes");
    check_modes(p, "continuum_static");

    struct pm1_coef c;
    pm1_coefficients(par_real(p, "m"), par_real(p, "se"), &c);
    struct out *o = out_open(cli.output);
    out_begin(o, "case-check", p);
    out_result(o, "p10", p10);
    out_result(o, "p20", p20);
    out_result(o, "omega1_onemode", c.omega1);
    out_close(o);
    params_free(p);
    return 0;
}
