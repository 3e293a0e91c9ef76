/* atlas-point: one point of the numerical atlas (solvers/core/atlas.h):
 * a Galerkin history beside the perturbation solution PM1 at the same
 * (m, s_e, sigma, p10, p20).
 *
 * Numerical: the beat period tau of the `column` (default the tip) by
 * the detector of Algorithm 4.1 (solvers/core/beats.h), and the amplitude
 * extremes of the mass, s, and of the first beam mode, alpha1, as the
 * least and greatest half rise or fall between consecutive extrema: the
 * counterparts of p1max, p1min, p2max, p2min of eq. (43), Figures 8-9.
 * Fewer than three beat peaks within the run is the result "no beat
 * within t_end" (measured = 0), not an error.
 * PM1: tau_b (42) and p1max ... p2min (43).  Relative differences
 * (numerical - PM1) / PM1.
 * Certificate (certify = the same point run tighter and with a second
 * integrator): each history measured the same way; the point is
 * certified when every run agrees on whether it beats, tau moves by at
 * most tau_tolerance x tau and each amplitude extreme by at most
 * tau_tolerance x the largest.  The run's rtol (its result) is recorded:
 * data/certified.sh refines the runs of a point that is not certified.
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
#include "core/table.h"

static const struct par_use use[] = {
    {"in", PAR_REQUIRED},      {"certify", PAR_OPTIONAL},
    {"column", "tip"},         {"time", "t"},
    {"edge", "0.05"},          {"tau_tolerance", "1e-4"},
    {"m", PAR_REQUIRED},       {"se", PAR_REQUIRED},
    {"sigma", PAR_REQUIRED},   {"p10", PAR_REQUIRED},
    {"p20", PAR_REQUIRED},
};

static const char synopsis[] =
    "Compares a Galerkin history (in) with the perturbation solution PM1 at\n"
    "the same point: beat period and the amplitude extremes of the mass\n"
    "(s) and the first beam mode (alpha1), with the convergence\n"
    "certificate of the histories in certify.";

enum { P1MAX, P1MIN, P2MAX, P2MIN, EXTREMES };
static const char *const extreme_name[EXTREMES] = {"p1max", "p1min",
                                                   "p2max", "p2min"};

struct measurement {
    const char *path;
    int measured;       /* three or more beat peaks */
    char why[512];      /* else why not */
    int periods;
    double tau, spread, t_end, rtol;
    double extreme[EXTREMES];
};

static void measure(const struct params *p, const char *path,
                    struct measurement *r)
{
    struct table *t = table_read(path);
    double *s = table_copy_column(t, table_column(t, "s"));
    double *a = table_copy_column(t, table_column(t, "alpha1"));
    int tc = table_column(t, par_word(p, "time"));
    table_uniform_step(t, tc); /* before the amplitudes, which assume it */
    *r = (struct measurement){.path = path,
                              .t_end = table_at(t, t->nrow - 1, tc)};
    if (!table_result(t, "rtol", &r->rtol))
        r->rtol = NAN; /* a history not from galerkin-integrate */
    if (cycle_amplitudes(s, t->nrow, &r->extreme[P1MIN], &r->extreme[P1MAX]) < 2 ||
        cycle_amplitudes(a, t->nrow, &r->extreme[P2MIN], &r->extreme[P2MAX]) < 2)
        die_input("%s: no complete cycle of s or alpha1: the run is too "
                  "short or dt_out too coarse", path);
    struct beats b;
    const char *no = history_beats(t, par_word(p, "time"), par_word(p, "column"),
                                   par_real(p, "edge"), 0, &b);
    if (no) {
        snprintf(r->why, sizeof r->why, "%s", no);
    } else {
        r->measured = 1;
        r->tau = b.mean;
        r->spread = b.spread;
        r->periods = b.peaks - 1;
    }
    beats_free(&b);
    free(s);
    free(a);
    table_free(t);
}

static double relative(double numerical, double pm1)
{
    return (numerical - pm1) / pm1;
}

int main(int argc, char **argv)
{
    struct cli cli = {0};
    cli_parse(argc, argv, synopsis, use, sizeof use / sizeof use[0], &cli);
    struct params *p = cli.par;
    struct pm1_coef c;
    struct pm1 s;
    pm1_coefficients(par_real(p, "m"), par_real(p, "se"), &c);
    const char *pm1_why = pm1_solve(&c, par_real(p, "sigma"),
                                    par_real(p, "p10"), par_real(p, "p20"), &s);
    int pm1_beats = !pm1_why && s.kind == PM1_BEATS;
    double pm1_extreme[EXTREMES] = {s.p1max, s.p1min, s.p2max, s.p2min};

    struct measurement run;
    measure(p, par_word(p, "in"), &run);
    struct certify_list list;
    certify_list_read(p, &list);
    struct measurement cert[CERTIFY_MAX];
    int runs = list.n;
    for (int k = 0; k < runs; k++)
        measure(p, list.path[k], &cert[k]);
    double tol = par_real(p, "tau_tolerance"), largest = 0;
    for (int e = 0; e < EXTREMES; e++)
        largest = fmax(largest, run.extreme[e]);
    double tau_change = 0, amplitude_change = 0;
    int agree = 1;
    for (int k = 0; k < runs; k++) {
        agree &= cert[k].measured == run.measured;
        if (run.measured && cert[k].measured)
            tau_change = fmax(tau_change, fabs(cert[k].tau - run.tau));
        for (int e = 0; e < EXTREMES; e++)
            amplitude_change = fmax(amplitude_change,
                                    fabs(cert[k].extreme[e] - run.extreme[e]));
    }

    struct out *o = out_open(cli.output);
    out_begin(o, "atlas-point", p);
    if (pm1_why)
        out_comment(o, "PM1 does not apply: %s", pm1_why);
    else if (!pm1_beats)
        out_comment(o, "PM1 gives no finite beat period here");
    if (!run.measured)
        out_comment(o, "no beat within t_end = %.9g: %s", run.t_end, run.why);
    for (int k = 0; k < runs; k++)
        out_comment(o, "certificate run %s: %s", cert[k].path,
                    cert[k].measured ? "beats" : cert[k].why);
    out_result(o, "measured", run.measured);
    out_result(o, "pm1_beats", pm1_beats);
    out_result(o, "t_end", run.t_end);
    if (!isnan(run.rtol))
        out_result(o, "rtol", run.rtol);
    if (run.measured) {
        out_result(o, "tau", run.tau);
        out_result(o, "tau_spread", run.spread);
        out_result(o, "periods", run.periods);
    }
    if (pm1_beats)
        out_result(o, "tau_pm1", s.tau_b);
    if (run.measured && pm1_beats)
        out_result(o, "tau_relative", relative(run.tau, s.tau_b));
    for (int e = 0; e < EXTREMES; e++) {
        char name[32];
        out_result(o, extreme_name[e], run.extreme[e]);
        if (pm1_why)
            continue;
        snprintf(name, sizeof name, "%s_pm1", extreme_name[e]);
        out_result(o, name, pm1_extreme[e]);
        snprintf(name, sizeof name, "%s_relative", extreme_name[e]);
        out_result(o, name, relative(run.extreme[e], pm1_extreme[e]));
    }
    if (runs) {
        out_result(o, "tau_change", tau_change);
        out_result(o, "tau_allowed", tol * run.tau);
        out_result(o, "amplitude_change", amplitude_change);
        out_result(o, "amplitude_allowed", tol * largest);
        out_result(o, "certified", agree && tau_change <= tol * run.tau &&
                                       amplitude_change <= tol * largest);
    }
    out_columns(o, "run measured tau periods p1max p1min p2max p2min");
    for (int k = -1; k < runs; k++) {
        const struct measurement *r = k < 0 ? &run : &cert[k];
        out_row(o, 8, (double[]){k + 1, r->measured, r->measured ? r->tau : 0,
                                 r->periods, r->extreme[P1MAX],
                                 r->extreme[P1MIN], r->extreme[P2MAX],
                                 r->extreme[P2MIN]});
    }
    out_close(o);
    certify_list_free(&list);
    params_free(p);
    return 0;
}
