/* fem-frequencies: natural frequencies of a cantilever beam carrying a
 * point mass (Table 3 of the paper).
 *
 * Non-dimensional Euler-Bernoulli beam (eq. 1: EI = rho A = l = 1) with a
 * mass m at s_e, linearised about rest:  w'''' = omega^2 (1 + m delta(x -
 * s_e)) w,  w(0) = w'(0) = 0,  w''(1) = w'''(1) = 0.  Four columns, each an
 * independent computation (solvers/core/frequencies.h):
 *
 *   fem       C2 quintic-Hermite elements (w, w', w'' per node, Section 6),
 *             consistent matrices, the mass anywhere along an element;
 *   exact     the frequency equation of the two segments, bracketed by the
 *             bare-beam roots and bisected to the last bit;
 *   galerkin  eq. (4) linearised with `modes` cantilever modes (5), an upper
 *             bound that converges from above;
 *   and, as header results, omega_1 of eq. (10) (omega1_onemode) and the
 *   roots k_i of the Galerkin basis.
 */
#include <stdio.h>
#include <stdlib.h>

#include "core/alloc.h"
#include "core/cli.h"
#include "core/err.h"
#include "core/frequencies.h"
#include "core/modes.h"
#include "core/out.h"

static const struct par_use use[] = {
    {"m", PAR_REQUIRED},      {"se", PAR_REQUIRED},
    {"elements", "20"},       {"frequencies", "4"},
    {"modes", "4"},
};

static const char synopsis[] =
    "Natural frequencies of a cantilever with a point mass m at s_e:\n"
    "finite elements, the exact frequency equation, the N-mode Galerkin\n"
    "model and the one-mode omega_1 of eq. (10).  Columns: n fem exact\n"
    "galerkin (non-dimensional angular frequencies).";

int main(int argc, char **argv)
{
    struct cli cli = {0};
    cli_parse(argc, argv, synopsis, use, sizeof use / sizeof use[0], &cli);
    struct params *p = cli.par;
    double m = par_real(p, "m"), se = par_real(p, "se");
    int elements = (int)par_int(p, "elements");
    int count = (int)par_int(p, "frequencies");
    int modes = (int)par_int(p, "modes");
    if (modes < count)
        par_die(p, "modes", "the Galerkin column needs at least as many modes "
                            "as frequencies (%d)", count);
    if (3 * elements - 1 < count)
        par_die(p, "elements", "%d elements have fewer unknowns than the %d "
                               "frequencies asked", elements, count);

    double *fem = xmalloc(3 * (size_t)count * sizeof *fem);
    double *exact = fem + count, *galerkin = exact + count;
    const char *why;
    if ((why = fem_frequencies(m, se, elements, count, fem)))
        die_runtime("finite elements: %s", why);
    if ((why = exact_frequencies(m, se, count, exact)))
        die_runtime("%s (m = %g, se = %g)", why, m, se);
    if ((why = galerkin_frequencies(m, se, modes, count, galerkin)))
        die_runtime("Galerkin matrices: %s", why);

    struct out *o = out_open(cli.output);
    out_begin(o, "fem-frequencies", p);
    out_result(o, "omega1_onemode", onemode_omega1(m, se));
    for (int i = 1; i <= modes; i++) {
        char name[16];
        snprintf(name, sizeof name, "k%d", i);
        out_result(o, name, mode_root(i));
    }
    out_columns(o, "n fem exact galerkin");
    for (int i = 0; i < count; i++)
        out_row(o, 4, (double[]){i + 1, fem[i], exact[i], galerkin[i]});
    out_close(o);
    free(fem);
    params_free(p);
    return 0;
}
