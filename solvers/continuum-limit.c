/* continuum-limit: one table of the continuum study, a case's beat period
 * and matched sigma (Algorithm 4.1, eqs. 39-40) against the number of
 * modes N of eqs. (3)-(4), and their limit as N grows.
 *
 * `rows` lists N=MATCH for mode counts that double (1 2 4 8 ...), each
 * MATCH a certified match (bin/sigma-match).  With tau_N the beat periods
 * and d1, d2 the last two differences over a triple of N, Richardson's
 * extrapolation for an error that falls as a power of N gives
 *
 *   r = d1 / d2,   order = log2 r,   limit = tau_N + d2 / (r - 1),
 *
 * which is exact for tau_N = L + C N^-p.  It is taken over the three
 * largest N, and it holds (asymptotic = 1) only where the last three
 * differences, over the four largest N, have one sign and each is smaller
 * than the one before, so that both triples are in range.  The limit's
 * error is then the larger of its correction |d2 / (r - 1)| and its change
 * from the triple before, plus the certificate's change of the beat period
 * (tau_change).  Elsewhere there is no limit: the table gives the last
 * value, with the larger of the last two changes as its error (one change
 * alone can be a lucky small step).  The matched sigma is extrapolated in
 * the same way, with its own range (sigma_asymptotic); its error holds no
 * certificate's change, which is one of tau.
 *
 * The extrapolation is itself checked: from the triple below the largest
 * N it predicts the largest N's value, tau + d / r (the next difference),
 * and prediction_holds says whether the value lands within that next
 * difference plus the certificate's change.
 *
 * paper_relative is the beat period at the paper's mode count
 * (paper_modes, a row of the table) relative to the limit, with
 * paper_relative_error the limit's error relative to the limit; it is
 * near the limit (paper_near: within) when |relative| plus its error is
 * at most `near`, not near (not within) when |relative| less its error
 * exceeds it, and undecided when the limit's error spans the margin.
 * Where there is no limit there is nothing to be near (no limit).
 *
 * Output: result lines for all of these, the words paper_near, and the
 * rows: N tau sigma change certified.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/alloc.h"
#include "core/cli.h"
#include "core/err.h"
#include "core/lookup.h"
#include "core/out.h"

static const struct par_use use[] = {
    {"rows", PAR_REQUIRED},
    {"paper_modes", "4"},
    {"near", "0.01"},
};

static const char synopsis[] =
    "Tabulates the certified beat period and matched sigma of a case\n"
    "against the number of modes N (rows: N=MATCH, doubling) and\n"
    "extrapolates them to N -> infinity (Richardson, over the three\n"
    "largest N), with the limit's error, the observed order, a check of\n"
    "the extrapolation and the paper's mode count against the limit.";

enum { ROWS_MAX = 32 };

struct series {
    double limit, error, order;
    int in_range;
    double next; /* the next difference the triple predicts */
};

/* Richardson over v[k-2], v[k-1], v[k]: in range where the two
 * differences have one sign and the second is the smaller. */
static struct series extrapolate(const double *v, int k)
{
    double d1 = v[k - 1] - v[k - 2], d2 = v[k] - v[k - 1];
    if (d2 != 0 && d1 * d2 > 0 && fabs(d2) < fabs(d1)) {
        double r = d1 / d2;
        return (struct series){v[k] + d2 / (r - 1), fabs(d2 / (r - 1)), log2(r), 1, d2 / r};
    }
    return (struct series){v[k], fabs(d2), 0, 0, d2};
}

/* The limit over the three largest of n values, in range only where the
 * triple below is too (in_range_below), else the last value with the
 * larger of the last two changes; its error at least its change from the
 * triple below. */
static struct series limit_of(const double *v, int n, int in_range_below)
{
    struct series below = extrapolate(v, n - 2), last = extrapolate(v, n - 1);
    last.in_range = last.in_range && in_range_below;
    if (!last.in_range) {
        last.limit = v[n - 1];
        last.error = fmax(fabs(v[n - 1] - v[n - 2]), fabs(v[n - 2] - v[n - 3]));
        last.order = 0;
    } else
        last.error = fmax(last.error, fabs(last.limit - below.limit));
    return last;
}

int main(int argc, char **argv)
{
    struct cli cli = {0};
    cli_parse(argc, argv, synopsis, use, sizeof use / sizeof use[0], &cli);
    struct params *p = cli.par;
    long paper = par_int(p, "paper_modes");
    double near = par_real(p, "near");

    char *list = xstrdup(par_word(p, "rows")), *save;
    char *match[ROWS_MAX];
    long modes[ROWS_MAX];
    int n = 0;
    for (char *w = strtok_r(list, " \t", &save); w; w = strtok_r(NULL, " \t", &save)) {
        char *eq = strchr(w, '='), *end;
        if (n == ROWS_MAX)
            par_die(p, "rows", "more than %d rows", ROWS_MAX);
        long m = eq ? strtol(w, &end, 10) : 0;
        if (!eq || end != eq || m < 1 || !eq[1])
            par_die(p, "rows", "'%s' is not N=MATCH with N a whole number above zero", w);
        if (n > 0 && m != 2 * modes[n - 1])
            par_die(p, "rows", "N = %ld after %ld, not twice it", m, modes[n - 1]);
        modes[n] = m, match[n++] = eq + 1;
    }
    if (n < 4)
        par_die(p, "rows", "%d rows: the extrapolation needs four N at least", n);
    int paper_row = -1;
    for (int i = 0; i < n; i++)
        if (modes[i] == paper)
            paper_row = i;
    if (paper_row < 0)
        par_die(p, "paper_modes", "no row for the paper's N = %ld", paper);

    double tau[ROWS_MAX], sigma[ROWS_MAX], change[ROWS_MAX], certified[ROWS_MAX];
    int all_certified = 1;
    for (int i = 0; i < n; i++) {
        tau[i] = lookup_number(match[i], "#tau_measured", NULL);
        sigma[i] = lookup_number(match[i], "#sigma", NULL);
        change[i] = lookup_number(match[i], "#tau_change", NULL);
        certified[i] = lookup_number(match[i], "#certified", NULL);
        all_certified = all_certified && certified[i] == 1;
    }

    /* the check, from the triple below the largest N */
    struct series below = extrapolate(tau, n - 2);
    double predicted = tau[n - 2] + below.next, predicted_error = fabs(below.next) + change[n - 1];
    struct series t = limit_of(tau, n, below.in_range);
    t.error += change[n - 1];
    struct series s = limit_of(sigma, n, extrapolate(sigma, n - 2).in_range);
    double relative = (tau[paper_row] - t.limit) / t.limit, relative_error = t.error / fabs(t.limit);
    const char *paper_near = !t.in_range                          ? "no limit"
                             : fabs(relative) + relative_error <= near ? "within"
                             : fabs(relative) - relative_error > near  ? "not within"
                                                                       : "undecided";

    struct out *o = out_open(cli.output);
    out_begin(o, "continuum-limit", p);
    out_result(o, "tau_limit", t.limit);
    out_result(o, "tau_limit_error", t.error);
    out_result(o, "sigma_limit", s.limit);
    out_result(o, "sigma_limit_error", s.error);
    out_result(o, "sigma_asymptotic", s.in_range);
    out_result(o, "order", t.order);
    out_result(o, "asymptotic", t.in_range);
    out_result(o, "predicted_tau", predicted);
    out_result(o, "predicted_error", predicted_error);
    out_result(o, "prediction_holds", fabs(tau[n - 1] - predicted) <= predicted_error);
    out_result(o, "paper_modes", paper);
    out_result(o, "paper_relative", relative);
    out_result(o, "paper_relative_error", relative_error);
    out_result(o, "near", near);
    out_text(o, "paper_near", paper_near);
    out_result(o, "certified", all_certified);
    out_columns(o, "N tau sigma change certified");
    for (int i = 0; i < n; i++)
        out_row(o, 5, (double[]){modes[i], tau[i], sigma[i], change[i], certified[i]});
    out_close(o);
    free(list);
    params_free(p);
    return 0;
}
