/* report-facts: every decision the report states, computed from the data.
 *
 * The report's templates only look values up and format them (bin/datum);
 * what they say is reproduced or differs, and every number that backs it,
 * is decided here, by rules that the tests feed with made-up data.
 *
 * `claims` (report/claims.tsv) lists the paper's claims for its figures,
 * one a row: the figures it is made for (a block: two figures that draw
 * one case share it), a name, the subject as the headline writes it, the
 * rule that checks it and the rule's input (a data file, or CASE: the
 * files of the case that the block's first figure draws, from `cases`,
 * FIGURE=CASE ...; or "FILE ALSO": decided on FILE and again on ALSO, the
 * same sweep at another sigma, where FILE's is a choice of ours, and the
 * headline says whether the outcome is the same there), and optionally its window: "COLUMN LO HI", the rows
 * of a data file's sweep that the figure draws where the caption gives
 * its range (the claim is about what the figure shows), or "-".  Each rule measures one deciding number and compares
 * it with a threshold; its outcome is "reproduced" or "differs" (or "not
 * checked" for a claim no number here decides):
 *
 *   sigma             |ours - published| <= the printed tolerance, the
 *                     matched sigma of Algorithm 4.1 (eqs. 39-40) against
 *                     tests/published.tsv (not checked where none is);
 *                     also PM1's tau_b at the published sigma against the
 *                     run's beat period, in percent, and the percentage
 *                     the printed precision of sigma allows (how far
 *                     PM1's tau_b moves across the printed band towards
 *                     the run's period, plus the certificate's);
 *                     also the run's natural detuning omega - 2 omega_1
 *                     and, where it is not near zero, ours' distance
 *                     from it in percent.
 *   exchange          PM1 at the matched sigma reaches the run's largest
 *                     mass and tip amplitudes within half of each, and
 *                     the depth of each one's exchange (one less its least
 *                     amplitude over a period over its greatest): the
 *                     largest |PM1 / run - 1| of the four at most 0.5.
 *   tip_grows         the tip's largest deflection over its start, at
 *                     least 100: a beam started almost at rest grows.
 *   even_lines, odd_lines  the weakest ratio by which the power at the
 *                     even (mass) or odd (tip) multiples k omega_1, k <=
 *                     13, stands above its neighbours' (the largest value
 *                     within 0.3 omega_1 of each multiple), above a
 *                     decade, LINE_PROMINENCE; a band whose power is not a
 *                     decade above the power beside it holds no line, and
 *                     dominates nothing.
 *   fading_mass, fading_tip  the mass's line at omega or the tip's at
 *                     omega_1 in our finer spectrogram window: the ratio
 *                     of its greatest to its least power in a typical
 *                     beat (typical_spread), at least 10, a decade (it
 *                     fades and returns with the beats).  The paper gives its windows in samples
 *                     and not its output step, so their span in time is
 *                     unknown where they are printed (Figures 2-5), and
 *                     lost with Table 4 (Figures 14-17): holding in our
 *                     finer window and not in the case's, the claim is
 *                     not checked (undecided), its numbers given.  The
 *                     case's window's ratio beside it, with its span in
 *                     time and in beat periods at
 *                     the run's output step, and the finer window's line
 *                     averaged over as many columns as the case's window
 *                     has segments: the case's deepest dip again, since
 *                     each of its columns is that mean.
 *   fading_tip3       as fading_tip, the tip's line at three times omega_1.
 *   steady_tip11      the tip's line at eleven times omega_1 in our finer
 *                     window: its greatest over its least power, at most
 *                     2 (it does not beat).
 *   even_lines_rise, odd_lines_rise  the mass's even (up to the beam's
 *                     second frequency) or the tip's odd lines (second and
 *                     third): near each, the strongest line of the parity
 *                     within two multiples stands above the lines of its
 *                     parity either side; the weakest ratio, above 1.
 *   coupling_widens   the sigma range where xi3 - xi2 > 1/2 (eq. 33's
 *                     roots: strong coupling) widens at every step of m.
 *   roots_meet        WIDE DRAWN: xi3 - xi2 at WIDE's ends, at most 0.01 (one
 *                     hundredth of the roots' range): they come together;
 *                     beside it, the steps at which they move apart going
 *                     out from exact tuning and where they first come
 *                     within 0.01.  The paper prints no sigma range, so
 *                     Figures 6-7 are judged on sweeps out to nearly
 *                     omega_1 / 2, the edge of the analysis
 *                     (data/pm1-sigma-*-wide.dat, data/cases.mk); where
 *                     they meet only beyond the range of sigma DRAWN
 *                     (ours, at small detuning), not checked (undecided);
 *                     only beyond a tenth of omega_1, differs.
 *   p2min_falls       p2min's least value over p20, at most 0.1.
 *   p1max_falls_with_mass  the (s_e, next heavier m) pairs where p1max
 *                     does not fall: none.
 *   p1max_rises       p1max at the sweep's last s_e over its first, the
 *                     least over masses, above 10: it rises towards the
 *                     free end.
 *   keeps             |p1max / p10 - 1| and |p2min / p20 - 1|, at most
 *                     0.01; their departures on the figure's scale beside.
 *   exchange_follows_gap  the steps at which 1 - p2min/p2max and xi3 - xi2
 *                     move apart: none.
 *   peak_at_closest   |sigma of tau_b's peak - sigma of the least xi2 -
 *                     xi1|, at most one step of the sweep.
 *   least_between     between tau_b's two peaks, its value at exact tuning
 *                     over its least, less one, at most 0.01.
 *   p1min_drops       the masses whose p1min never falls below p10 / 2.
 *   single_peak       the steps of tau_b (eq. 40) that rise away from its
 *                     greatest value: none.
 *   peaks_separate    the steps of m at which tau_b's two peaks (its
 *                     largest for sigma < 0 and for sigma > 0) do not move
 *                     apart: none.
 *   falls_outwards    the masses whose tau_b, after its greatest value,
 *                     has a least value before the sweep's end: none.
 *   peak_moves        |s_e of tau_b's peak, heaviest - lightest|, in steps
 *                     of the sweep: above one.
 *   weaker_high_mass, weaker_high_tip  CASE FIGURE: the power of the
 *                     strongest even (mass) or odd (tip) line within two
 *                     multiples of the beam's second frequency, over the
 *                     line at twice omega_1 (mass) or omega_1 (tip), over
 *                     the same in FIGURE's case: at most 0.1, a decade.
 *
 * A figure's outcome is "differs" if one of its claims differs, else
 * "reproduced" if every one was checked, "partly checked" if some but not
 * all were, else "not checked": a figure whose checked claims hold is not
 * called reproduced while a claim of it is unchecked.  Its headline names
 * each claim's outcome.  The published values (count_published=yes): how
 * many rows of `published` agree within their tolerance, how many differ,
 * by the kind their row gives, and each row's ours and difference (ours
 * minus published), whether it agrees and whether its difference is the
 * one the row documents (claims=none: these alone, for
 * tests/check-published.sh).  Besides the claims, the numbers the report's text
 * states: for each case, whether each of its readings (reading_matches)
 * and its natural detuning fit the published sigma, the spread of its
 * beat periods and how far PM1's mass amplitude falls; for Table 3
 * (table3_files), the largest |FEM - exact|; the settings' fractions in
 * percent (settings_file); where a sigma sweep's xi2 steps, and whether at
 * the zero of eq. (28)'s factor (root_steps_file); and always the bounds
 * roots_meet and small_detuning of the roots' rules, which Figure 6 draws
 * (claims=none count_published=no: these alone, data/report-bounds.dat).
 * Output: "# result NAME = NUMBER" and "# NAME:
 * TEXT" lines, for bin/datum (#NAME and @NAME).
 */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/alloc.h"
#include "core/cli.h"
#include "core/err.h"
#include "core/lookup.h"
#include "core/out.h"
#include "core/perturb.h"
#include "core/published.h"
#include "core/roots.h"

static const struct par_use use[] = {
    {"claims", "report/claims.tsv"},
    {"published", "tests/published.tsv"},
    {"cases", PAR_OPTIONAL},
    {"count_published", "yes"},
    {"reading_matches", PAR_OPTIONAL},
    {"table3_files", PAR_OPTIONAL},
    {"settings_file", PAR_OPTIONAL},
    {"root_steps_file", PAR_OPTIONAL},
};

static const char synopsis[] =
    "Decides each claim of report/claims.tsv from the data (reproduced,\n"
    "differs or not checked, with its deciding number and threshold), each\n"
    "figure's outcome and headline, and the summary's counts, as result\n"
    "lines for bin/datum.";

enum { NAME_LEN = 64, TEXT_LEN = 1024 };
static struct out *o;
static const char *published_table;

/* A fact's name, PREFIX_NAME, or an input error where it would be cut. */
static const char *fact_name(const char *prefix, const char *name)
{
    static char key[3 * NAME_LEN];
    if (snprintf(key, sizeof key, "%s_%s", prefix, name) >= (int)sizeof key)
        die_input("%sa fact name longer than %d characters", lookup_where, (int)sizeof key - 1);
    return key;
}

static void number(const char *prefix, const char *name, double x)
{
    out_result(o, fact_name(prefix, name), x);
}

/* A text fact, "# PREFIX_NAME: TEXT". */
static void words(const char *prefix, const char *name, const char *text)
{
    out_text(o, fact_name(prefix, name), text);
}

/* ---- the measures ---- */

static double greatest(const double *x, long n)
{
    double m = -INFINITY;
    for (long i = 0; i < n; i++)
        m = fmax(m, x[i]);
    return m;
}

/* An envelope's largest |value - centre| in each bin of column name
 * (its NAME_min and NAME_max), *n of them; the caller frees. */
static double *bin_amplitudes(const char *path, const char *name, double centre, long *n)
{
    char lo_name[NAME_LEN], hi_name[NAME_LEN];
    snprintf(lo_name, sizeof lo_name, "%s_min", name);
    snprintf(hi_name, sizeof hi_name, "%s_max", name);
    long k;
    double *lo = lookup_numbers(path, lo_name, n), *hi = lookup_numbers(path, hi_name, &k);
    for (long i = 0; i < *n; i++)
        lo[i] = fmax(fabs(lo[i] - centre), fabs(hi[i] - centre));
    free(hi);
    return lo;
}

/* The largest |x - centre| of an envelope's band NAME_min .. NAME_max
 * (solvers/envelope.c): a history's largest amplitude about centre. */
static double largest_amplitude(const char *path, const char *name, double centre)
{
    long n;
    double *a = bin_amplitudes(path, name, centre, &n), m = 0;
    for (long i = 0; i < n; i++)
        m = fmax(m, a[i]);
    free(a);
    return m;
}

/* How deep a beat's exchange is in an envelope file: one less the least
 * amplitude of column name about centre over its greatest, where the
 * amplitude at a time is the largest |value - centre| over the bins of one
 * oscillation period from it (the envelope's bins are shorter than one).
 * A dip shorter than a period is not an amplitude's, so it is not seen;
 * the same reading of PM1's and the run's envelopes compares like with
 * like.  A band's end is a sample, and a crest between two samples of the
 * envelope's step h is read low by up to 1 - cos(omega h / 2) of it at the
 * column's frequency omega: a constant amplitude reads as a depth up to
 * that, its floor, which a reading must pass to be one. */
struct depth {
    double reading, floor;
};

static struct depth exchange_depth(const char *path, const char *name, double centre, double period, double omega)
{
    long n, k;
    double *t = lookup_numbers(path, "t", &k), *amp = bin_amplitudes(path, name, centre, &n);
    long span = n > 1 ? (long)ceil(period / (t[1] - t[0])) + 1 : 1;
    if (n < 2 * span)
        die_input("%s: %ld rows of %s, fewer than two oscillation periods of %ld bins", path, n, name, span);
    double least = INFINITY, greatest = 0;
    for (long i = 0; i + span <= n; i++) {
        double a = 0;
        for (long j = i; j < i + span; j++)
            a = fmax(a, amp[j]);
        least = fmin(least, a), greatest = fmax(greatest, a);
    }
    free(t), free(amp);
    return (struct depth){greatest > 0 ? 1 - least / greatest : 0,
                          1 - cos(omega * lookup_number(path, "#step", NULL) / 2)};
}

/* A depth as the exchange rule compares it: none where the reading does
 * not pass its floor. */
static double seen_depth(struct depth d)
{
    return d.reading > d.floor ? d.reading : 0;
}

/* |ours / theirs - 1| of two depths as seen, 0 where neither is seen */
static double depth_difference(struct depth ours, struct depth theirs)
{
    double a = seen_depth(ours), b = seen_depth(theirs);
    return a == b ? 0 : b > 0 ? fabs(a / b - 1) : INFINITY;
}

/* How far the mass's amplitude falls over a beat in a PM1 summary, in
 * percent of its largest: 100 (1 - p1min / p1max), eq. (19)'s amplitudes. */
static double fall_percent(const char *summary)
{
    return 100 * (1 - lookup_number(summary, "#p1min", NULL) / lookup_number(summary, "#p1max", NULL));
}

/* The row of the greatest t[i] of rows from .. to, the first of equals. */
static long top_row(const double *t, long from, long to)
{
    long top = from;
    for (long i = from; i <= to; i++)
        if (t[i] > t[top])
            top = i;
    return top;
}

/* The claim's window (claims.tsv): the rows of a sweep that its figure
 * draws, COLUMN from LO to HI, where the paper's caption gives a range;
 * off, every row.  A bound holds to a billionth of the range, so that a
 * grid point printed as 0.9 is in. */
static struct {
    char column[NAME_LEN];
    double lo, hi;
    int on;
} window;

/* A sweep's column, its rows in the window. */
static double *sweep_numbers(const char *path, const char *column, long *n)
{
    double *x = lookup_numbers(path, column, n);
    if (!window.on)
        return x;
    long k, j = 0;
    double *w = lookup_numbers(path, window.column, &k), slack = 1e-9 * (window.hi - window.lo);
    for (long i = 0; i < *n; i++)
        if (w[i] >= window.lo - slack && w[i] <= window.hi + slack)
            x[j++] = x[i];
    free(w);
    if (j == 0)
        die_input("%s%s: no row with %s from %g to %g", lookup_where, path, window.column, window.lo, window.hi);
    *n = j;
    return x;
}

/* A sweep: its rows in blocks of one mass each, in increasing m. */
struct sweep {
    long n, nblock;
    long *start; /* block b is rows start[b] .. start[b + 1] - 1 */
};

static struct sweep sweep_blocks(const char *path)
{
    long n;
    double *m = sweep_numbers(path, "m", &n);
    struct sweep s = {.n = n, .start = xmalloc((n + 1) * sizeof(long))};
    for (long i = 0; i < n; i++)
        if (i == 0 || m[i] != m[i - 1]) {
            if (i > 0 && m[i] < m[i - 1])
                die_input("%s: the masses are not increasing at row %ld", path, i + 1);
            s.start[s.nblock++] = i;
        }
    s.start[s.nblock] = n;
    free(m);
    return s;
}

struct outcome {
    double value, threshold;
    int above;     /* reproduced when value > threshold, else when <= */
    int checked;   /* 0: not checked */
    int undecided; /* checked, and it holds only in a frame of ours (a
                      finer window, a wider range) and not in the case's or
                      the drawn one: "not checked", its numbers given */
};

/* A checked claim whose deciding number lies this close to its threshold,
 * relative to it, is marked as marginal. */
#define MARGINAL 0.05

/* What a claim's headline adds to its outcome, where a rule sets it: how
 * much its threshold allows, or where its deciding number was read, when
 * the outcome alone would say more than was tested.  decide() clears it. */
static char qualifier[TEXT_LEN];

static void append(char *to, const char *sep, const char *text)
{
    size_t n = strlen(to);
    if (snprintf(to + n, TEXT_LEN - n, "%s%s", n ? sep : "", text) >= (int)(TEXT_LEN - n))
        die_input("%sa headline or list longer than %d characters", lookup_where, TEXT_LEN - 1);
}

/* x to two significant digits without an exponent, as prose gives a
 * factor: 1074 as 1100, 3.54 as 3.5. */
static const char *two_digits(double x, char *buf, size_t size)
{
    if (fabs(x) >= 10) {
        double scale = pow(10, floor(log10(fabs(x))) - 1);
        snprintf(buf, size, "%.0f", round(x / scale) * scale);
    } else
        snprintf(buf, size, "%.2g", x);
    return buf;
}

static const char *outcome_word(struct outcome r)
{
    if (!r.checked || r.undecided)
        return "not checked";
    return (r.above ? r.value > r.threshold : r.value <= r.threshold) ? "reproduced" : "differs";
}

/* ---- the rules: each writes its facts under prefix and returns its outcome ---- */

/* data/CASE-KIND.dat, each path made once and kept for the run, so that
 * every pointer returned stays valid however many follow. */
static const char *case_file(const char *c, const char *kind)
{
    enum { PATHS_MAX = 512 };
    static char *paths[PATHS_MAX];
    static int npaths;
    char path[TEXT_LEN];
    if (snprintf(path, sizeof path, "data/%s-%s.dat", c, kind) >= (int)sizeof path)
        die_input("case name '%s' too long", c);
    for (int i = 0; i < npaths; i++)
        if (strcmp(paths[i], path) == 0)
            return paths[i];
    if (npaths == PATHS_MAX)
        die_input("more than %d case files", PATHS_MAX);
    return paths[npaths++] = xstrdup(path);
}

/* The published row of a case's matched sigma: 1 with its value and
 * tolerance, or 0 where the paper has none. */
static int published_sigma(const char *c, double *value, double *tol)
{
    return published_find(published_table, case_file(c, "match"), "#sigma", value, tol);
}

/* The run's own detuning, omega - 2 omega_1 with the one-mode omega_1 of
 * eq. (10), as galerkin-integrate writes it: where the one-mode model's
 * error is its frequency, the matched sigma lies near it. */
static double natural_detuning(const char *c)
{
    return lookup_number(case_file(c, "numerical"), "#natural_detuning", NULL);
}

/* PM1 exchanges energy as the run does when its largest mass and tip
 * amplitudes, and the depths of their exchange (exchange_depth), are each
 * within this fraction of the run's.  The scan of detunings below asks the
 * amplitudes only, a weaker condition: a detuning it rules out is ruled
 * out by the whole one. */
#define SAME_EXCHANGE 0.5

/* The detunings at which PM1 exchanges as the run does, scanned on a
 * uniform grid of |sigma| < omega_1 / 2 (pm1_solve's range): whether one
 * of them has the run's beat period, that is whether period matching could
 * have found an orbit like the run's (the root nearest the matched sigma). */
enum { EXCHANGE_GRID = 20000 };
struct like_run {
    struct pm1_coef coef;
    double p10, p20, mass, tip, tau;
};

/* PM1 of a case: its coefficients and initial amplitudes (eq. 19) from
 * the run's parameters. */
static void case_pm1(const char *c, struct like_run *r)
{
    const char *numerical = case_file(c, "numerical");
    double se = lookup_number(numerical, "@se", NULL);
    pm1_coefficients(lookup_number(numerical, "@m", NULL), se, &r->coef);
    r->p10 = lookup_number(numerical, "@s0", NULL) - se;
    r->p20 = lookup_number(numerical, "@vt0", NULL) / 2;
}

static double like_run_tau(const struct like_run *r, double sigma)
{
    struct pm1 s;
    if (pm1_solve(&r->coef, sigma, r->p10, r->p20, &s) || !isfinite(s.tau_b))
        return NAN;
    double mass = s.p1max, tip = s.p2max * fabs(r->coef.phi1_tip);
    if (fmax(fabs(mass / r->mass - 1), fabs(tip / r->tip - 1)) > SAME_EXCHANGE)
        return NAN;
    return s.tau_b;
}

/* tau_b less the run's, for the bisection between two grid points where
 * PM1 applies; where it does not, inside them, there is no root to find. */
static double like_run_minus(double sigma, void *r)
{
    const struct like_run *run = r;
    struct pm1 s;
    const char *why = pm1_solve(&run->coef, sigma, run->p10, run->p20, &s);
    if (why)
        die_runtime("PM1 at sigma = %.17g, between two detunings where it applies: %s", sigma, why);
    return s.tau_b - run->tau;
}

/* The room that the published sigma's printed digits leave the beat
 * period: how far PM1's tau_b moves from its value at the published
 * sigma to the end of the band (published +- tolerance) on the side of
 * the run's period TAU; the slope at our match would be another
 * sigma's.  None where neither end moves towards the run's. */
static double band_room(const struct like_run *r, double pub, double tol, double tau)
{
    struct pm1 at, end;
    const char *why = pm1_solve(&r->coef, pub, r->p10, r->p20, &at);
    double room = 0;
    for (int side = -1; side <= 1 && !why; side += 2) {
        why = pm1_solve(&r->coef, pub + side * tol, r->p10, r->p20, &end);
        if (!why && !(isfinite(end.tau_b) && isfinite(at.tau_b)))
            why = "tau_b is infinite in the printed band (a separatrix lies in it)";
        if (!why && (end.tau_b - at.tau_b) * (tau - at.tau_b) > 0)
            room = fmax(room, fabs(end.tau_b - at.tau_b));
    }
    if (why)
        die_input("%sPM1 in the published sigma's band, %g +- %g: %s", lookup_where, pub, tol, why);
    return room;
}

static struct outcome rule_sigma(const char *p, const char *c, int unused)
{
    (void)unused; /* the table of rules gives every rule an argument */
    const char *m = case_file(c, "match");
    double ours = lookup_number(m, "#sigma", NULL), pub, tol;
    number(p, "ours", ours);
    double natural = natural_detuning(c);
    number(p, "natural", natural);
    long n;
    double *period = lookup_numbers(m, "period", &n), lo = INFINITY, hi = -INFINITY;
    for (long i = 0; i < n; i++)
        lo = fmin(lo, period[i]), hi = fmax(hi, period[i]);
    free(period);
    number(p, "beats_spread", hi - lo);
    if (fabs(natural) > 1e-3 * fabs(ours))
        number(p, "natural_percent", 100 * fabs(ours / natural - 1));
    /* PM1 at the run's own detuning: what the match has to move */
    struct like_run r;
    case_pm1(c, &r);
    struct pm1 at_natural;
    const char *why = pm1_solve(&r.coef, natural, r.p10, r.p20, &at_natural);
    if (why)
        die_input("%sPM1 at the natural detuning %g: %s", lookup_where, natural, why);
    double tau_run = lookup_number(m, "#tau_measured", NULL), natural_percent = 100 * (tau_run / at_natural.tau_b - 1);
    number(p, "natural_tau", at_natural.tau_b);
    number(p, "natural_period_percent", natural_percent);
    number(p, "natural_period_size_percent", fabs(natural_percent));
    char natural_text[TEXT_LEN];
    /* zero where the run is tuned to PM1's own omega_1, by construction */
    snprintf(natural_text, sizeof natural_text,
             "At the run's own detuning, $\\omega - 2\\omega_1$ = %.6f%s, PM1 beats with $\\tau_b$ = %.5g, the run relative to it %+.2g%%",
             natural, fabs(natural) < 1e-12 ? ", zero since the run's $\\omega$ is twice PM1's $\\omega_1$" : "", at_natural.tau_b, natural_percent);
    /* sigma-match's separatrix between exact tuning and the match: beyond
     * it PM1's orbit is of the other kind than near exact tuning */
    char separatrix_text[TEXT_LEN];
    if (lookup_number(m, "#beyond_separatrix", NULL))
        snprintf(separatrix_text, sizeof separatrix_text,
                 "Our match lies beyond a separatrix of PM1, a pole of its $\\tau_b$ at $\\sigma$ = %.3g, %.2g%% of the way from exact tuning to the match, where PM1's orbit changes kind",
                 lookup_number(m, "#separatrix_sigma", NULL), lookup_number(m, "#separatrix_percent", NULL));
    else
        snprintf(separatrix_text, sizeof separatrix_text, "PM1 has no separatrix between exact tuning and our match");
    words(p, "separatrix_sentence", separatrix_text);
    if (!published_sigma(c, &pub, &tol)) {
        words(p, "natural_sentence", natural_text);
        return (struct outcome){0};
    }
    /* where the published sigma is the natural detuning, the sentence
     * above would repeat the published one's */
    if (published_within(natural, pub, tol))
        snprintf(natural_text, sizeof natural_text,
                 "The published $\\sigma$ is the run's own detuning, $\\omega - 2\\omega_1$ = %.6f, at its printed precision", natural);
    words(p, "natural_sentence", natural_text);
    number(p, "published", pub);
    number(p, "ratio", ours / pub);
    /* what the published sigma means for the beat period: PM1's tau_b
     * there against the run's, the same test as sigma's, seen as periods */
    double tau = lookup_number(m, "#tau_measured", NULL);
    double tau_pub = lookup_number(case_file(c, "published-summary"), "#tau_b", NULL);
    double allowed = band_room(&r, pub, tol, tau) + lookup_number(m, "#tau_allowed", NULL);
    number(p, "tau_published", tau_pub);
    number(p, "tau_measured", tau);
    /* the run's period relative to PM1's, (run - PM1) / PM1, as the atlas
     * gives it, and in words */
    number(p, "period_percent", 100 * (tau / tau_pub - 1));
    number(p, "period_size_percent", 100 * fabs(tau / tau_pub - 1));
    words(p, "period_direction", tau < tau_pub ? "shorter" : "longer");
    number(p, "period_allowed_percent", 100 * allowed / tau_pub);
    snprintf(qualifier, sizeof qualifier, "the run's beat period %.2g%% from PM1's at the published $\\sigma$, whose printed digits, with our match's tolerance, leave %.2g%% of room",
             100 * fabs(tau / tau_pub - 1), 100 * allowed / tau_pub);
    words(p, "published_vs_natural", published_within(natural, pub, tol) ? "equals" : "differs from");
    return (struct outcome){fabs(ours - pub), tol, 0, 1, 0}; /* published_within(), as outcome_word decides it */
}

/* r: the case's PM1 (case_pm1) and the run's amplitudes and period */
static void exchange_period(const char *p, const char *c, struct like_run r)
{
    const char *m = case_file(c, "match");
    double matched = lookup_number(m, "#sigma", NULL);
    double top = 0.5 * r.coef.omega1 * (1 - 1e-9), step = 2 * top / EXCHANGE_GRID;
    double shortest = INFINITY, at = NAN, longest = 0, root = NAN, prev = NAN;
    for (int j = 0; j <= EXCHANGE_GRID; j++) {
        double sigma = -top + j * step, tau = like_run_tau(&r, sigma);
        if (tau < shortest)
            shortest = tau, at = sigma;
        longest = fmax(longest, tau);
        if (isfinite(tau) && isfinite(prev) && (tau > r.tau) != (prev > r.tau)) {
            double x = bisect_root(like_run_minus, &r, sigma - step, sigma);
            if (isnan(root) || fabs(x - matched) < fabs(root - matched))
                root = x;
        }
        prev = tau;
    }
    char rule[256], text[TEXT_LEN], brief[TEXT_LEN];
    snprintf(rule, sizeof rule, "its largest mass and tip amplitudes within a fraction %g of the run's", SAME_EXCHANGE);
    if (isnan(at)) {
        snprintf(text, sizeof text, "At no detuning has PM1 %s. This scan asks the amplitudes only, a weaker test than the exchange claim's, which asks their depths as well", rule);
        snprintf(brief, sizeof brief, "at no detuning does PM1 move energy as far as the run does");
    } else if (isnan(root)) {
        /* every such period on one side of the run's: its nearest bound */
        int slower = shortest > r.tau;
        double bound = slower ? shortest : longest, off = 100 * fabs(bound / r.tau - 1);
        if (slower) {
            number(p, "like_run_shortest", shortest);
            number(p, "like_run_shortest_sigma", at);
        } else
            number(p, "like_run_longest", longest);
        char where[64] = "";
        if (slower)
            snprintf(where, sizeof where, ", at $\\sigma$ = %+.3g", at);
        snprintf(text, sizeof text, "On either side of exact tuning, wherever PM1 has %s, its beat period is never %s than %.4g%s, %.2g%% %s the run's %.5g: no detuning gives both the run's period and its exchange. This scan asks the amplitudes only, a weaker test than the exchange claim's, which asks their depths as well",
                 rule, slower ? "shorter" : "longer", bound, where, off, slower ? "above" : "below", r.tau);
        snprintf(brief, sizeof brief, "no detuning gives PM1 both the run's beat period and its amplitudes: wherever its amplitudes are within a fraction %g of the run's, its beat period is at least %.2g%% %s than the run's",
                 SAME_EXCHANGE, off, slower ? "longer" : "shorter");
    } else {
        number(p, "like_run_sigma", root);
        int same = root >= lookup_number(m, "#sigma_low", NULL) && root <= lookup_number(m, "#sigma_high", NULL);
        snprintf(text, sizeof text, "PM1 has %s and the run's beat period at $\\sigma$ = %.6f, %s", rule, root, same ? "the matched $\\sigma$ itself" : "not the matched $\\sigma$");
        snprintf(brief, sizeof brief, "PM1 has both the run's beat period and its amplitudes at $\\sigma$ = %.6f", root);
    }
    words(p, "like_run", text);
    words(p, "like_run_brief", brief);
}

static struct outcome rule_exchange(const char *p, const char *c, int unused)
{
    (void)unused; /* the table of rules gives every rule an argument */
    const char *run = case_file(c, "numerical-envelope"), *pm1 = case_file(c, "perturbation-envelope");
    double se = lookup_number(case_file(c, "numerical"), "@se", NULL);
    double mass_run = largest_amplitude(run, "s", se), tip_run = largest_amplitude(run, "tip", 0);
    double mass_pm1 = largest_amplitude(pm1, "s1", 0), tip_pm1 = largest_amplitude(pm1, "tip", 0);
    number(p, "matched_fall_percent", fall_percent(case_file(c, "matched-summary")));
    double pub, tol;
    if (published_sigma(c, &pub, &tol))
        number(p, "published_fall_percent", fall_percent(case_file(c, "published-summary")));
    number(p, "mass_run", mass_run);
    number(p, "mass_pm1", mass_pm1);
    number(p, "tip_run", tip_run);
    number(p, "tip_pm1", tip_pm1);
    struct like_run r = {.mass = mass_run, .tip = tip_run, .tau = lookup_number(case_file(c, "match"), "#tau_measured", NULL)};
    case_pm1(c, &r);
    exchange_period(p, c, r);
    /* the tip's period and frequency; the mass's frequency is about twice */
    double w1 = r.coef.omega1, period = 2 * M_PI / w1;
    struct depth depth[2][2] = {{exchange_depth(run, "s", se, period, 2 * w1), exchange_depth(run, "tip", 0, period, w1)},
                                {exchange_depth(pm1, "s1", 0, period, 2 * w1), exchange_depth(pm1, "tip", 0, period, w1)}};
    static const char *const part[2] = {"mass", "tip"}, *const model[2] = {"run", "pm1"};
    char name[NAME_LEN], floors[TEXT_LEN] = "";
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++) {
            snprintf(name, sizeof name, "%s_depth_%s", part[j], model[i]);
            number(p, name, depth[i][j].reading);
            snprintf(name, sizeof name, "%s_floor_%s", part[j], model[i]);
            number(p, name, depth[i][j].floor);
            if (depth[i][j].reading <= depth[i][j].floor) {
                size_t used = strlen(floors);
                snprintf(floors + used, sizeof floors - used, "%s%s %s reading, %.2g, lies below its floor, %.2g",
                         used ? "; " : "", i ? "PM1's" : "the run's", part[j], depth[i][j].reading, depth[i][j].floor);
            }
        }
    char text[TEXT_LEN];
    int n = snprintf(text, sizeof text, "for the mass %.3g in PM1 and %.3g in the run, for the tip %.3g and %.3g",
                     depth[1][0].reading, depth[0][0].reading, depth[1][1].reading, depth[0][1].reading);
    floors[0] = (char)toupper((unsigned char)floors[0]);
    if (*floors)
        snprintf(text + n, sizeof text - n,
                 ". %s: the floor is the most by which sampling at the output step $h$ reads a constant amplitude low, $1 - \\cos(\\omega h / 2)$ at its frequency $\\omega$, "
                 "so a reading below it counts as no exchange",
                 floors);
    words(p, "depths_text", text);
    double amplitudes = fmax(fabs(mass_pm1 / mass_run - 1), fabs(tip_pm1 / tip_run - 1));
    double depths = fmax(depth_difference(depth[1][0], depth[0][0]), depth_difference(depth[1][1], depth[0][1]));
    number(p, "amplitudes", amplitudes);
    number(p, "depths", depths);
    double worst = fmax(amplitudes, depths);
    return (struct outcome){isnan(worst) ? INFINITY : worst, SAME_EXCHANGE, 0, 1, 0};
}

static struct outcome rule_tip_grows(const char *p, const char *c, int unused)
{
    (void)unused; /* the table of rules gives every rule an argument */
    long n;
    double *hi = lookup_numbers(case_file(c, "numerical-envelope"), "tip_max", &n);
    double top = greatest(hi, n), start = fabs(lookup_number(case_file(c, "numerical"), "@vt0", NULL));
    free(hi);
    number(p, "tip_max", top);
    number(p, "tip_start", start);
    return (struct outcome){top / start, 100, 1, 1, 0};
}

/* A power spectrum's lines: line[j], j = 1 .. last, the largest power
 * within 0.3 omega_1 of j omega_1 (line[0] = 0), and where flank is not
 * NULL flank[j], the largest beside that band, from 0.3 to 0.5 omega_1 of
 * it; returns the spectrum's last omega. */
static double psd_lines(const char *psd, double w1, double *line, double *flank, int last)
{
    long n, k;
    double *w = lookup_numbers(psd, "omega", &n), *s = lookup_numbers(psd, "psd", &k), top = 0;
    for (int j = 0; j <= last; j++) {
        line[j] = 0;
        if (flank)
            flank[j] = 0;
    }
    for (long i = 0; i < n; i++) {
        double r = w[i] / w1;
        long j = lround(r);
        top = fmax(top, w[i]);
        if (j < 1 || j > last)
            continue;
        if (fabs(r - j) < 0.3)
            line[j] = fmax(line[j], s[i]);
        else if (flank)
            flank[j] = fmax(flank[j], s[i]);
    }
    free(w), free(s);
    return top;
}

/* A band holds a line where its largest power stands a decade (the
 * fading claims' threshold) above the power beside it: else it is the
 * background, or the skirt of a line next to it, and a ratio of such
 * values compares nothing. */
#define LINE_PROMINENCE 10

static int line_seen(const double *line, const double *flank, int j)
{
    return line[j] >= LINE_PROMINENCE * flank[j];
}

/* Whether a spectrum whose last omega is top holds the whole band of the
 * line at multiple j of w1 that psd_lines reads: a line past the
 * spectrum's top (the output step's Nyquist frequency) would read as no
 * power, and a ratio against it as won. */
static int line_in_spectrum(int j, double w1, double top)
{
    return (j + 0.3) * w1 <= top;
}

/* Why a line is not judged, as a headline's qualifier says it. */
static void past_top(char *why, size_t size, int j, double w1, double top)
{
    snprintf(why, size, "since the line at %d $\\omega_1$ it is judged against lies past the spectrum's top, %.3g $\\omega_1$, at the run's output step",
             j, top / w1);
}

/* The strongest line of a parity within two multiples of kn, a multiple
 * of omega_1 (a beam's frequency), among line[3 .. last]: its multiple, or
 * 0 where there is none. */
static int strongest_near(const double *line, int last, double kn, int parity)
{
    int best = 0;
    for (int j = (int)ceil(kn - 2); j <= (int)floor(kn + 2) && j <= last; j++)
        if (j >= 3 && j % 2 == parity && (!best || line[j] > line[best]))
            best = j;
    return best;
}

static struct outcome rule_lines(const char *p, const char *c, int parity)
{
    enum { K = 13 };
    const char *psd = case_file(c, parity ? "psd-tip" : "psd-mass");
    double w1 = lookup_number(case_file(c, "numerical"), "@omega", NULL) / 2;
    double line[K + 2], flank[K + 2], top = psd_lines(psd, w1, line, flank, K + 1);
    if (!line_in_spectrum(K + 1, w1, top))
        die_input("%s%s: the odd and even lines up to %d omega_1 are judged, and the line at %d omega_1 lies past the spectrum's top, %.3g omega_1",
                  lookup_where, psd, K, K + 1, top / w1);
    double margin = INFINITY;
    int unseen = 0;
    for (int j = 1; j <= K; j++)
        if (j % 2 == parity) {
            double next = j > 1 ? fmax(line[j - 1], line[j + 1]) : line[j + 1];
            margin = fmin(margin, line[j] / next);
            if (!line_seen(line, flank, j) && !unseen)
                unseen = j;
        }
    number(p, "multiples", K);
    const char *kind = parity ? "odd" : "even";
    char text[TEXT_LEN], factor[32];
    if (unseen) { /* a band without a line dominates nothing */
        number(p, "unseen", unseen);
        snprintf(text, sizeof text, "the band at %d $\\omega_1$ holds no line: its largest power is %s times the power beside it, where a line's is at least %d times",
                 unseen, two_digits(line[unseen] / flank[unseen], factor, sizeof factor), LINE_PROMINENCE);
        margin = 0;
    } else
        snprintf(text, sizeof text, "the %s multiples of $\\omega_1$ up to %d $\\omega_1$ are each a line, their band's largest power at least %d times the power beside it, and stand above their neighbours by a factor of %.3g or more, against more than %d, as a line above its sides",
                 kind, K, LINE_PROMINENCE, margin, LINE_PROMINENCE);
    words(p, "text", text);
    number(p, "line11", line[11] / line[1]);
    /* between the lines, how the power falls away from the strongest (at
     * omega_1 for the tip, twice it for the mass): the exponent of the
     * distance from a half to three quarters of omega_1 beyond it, clear
     * of the next multiple's line; six where the Hann window's leakage
     * from it is all there is */
    long n, k;
    double *w = lookup_numbers(psd, "omega", &n), *s = lookup_numbers(psd, "psd", &k);
    double strongest = (parity ? 1 : 2) * w1, near[2] = {0}, gap[2] = {INFINITY, INFINITY};
    for (long i = 0; i < n; i++)
        for (int h = 0; h < 2; h++)
            if (fabs(w[i] - strongest - (h + 2) * w1 / 4) < gap[h])
                gap[h] = fabs(w[i] - strongest - (h + 2) * w1 / 4), near[h] = s[i];
    free(w), free(s);
    number(p, "leak_exponent", log(near[0] / near[1]) / log(1.5));
    return (struct outcome){margin, LINE_PROMINENCE, 1, 1, 0};
}

/* The lines of one parity peaking at the beam's higher frequencies: for
 * each frequency omega_n of the case's beam (data/CASE-frequencies.dat,
 * the FEM's), n = 2 up to `modes`, the strongest line of the parity within
 * two multiples of omega_n / omega_1 stands above the lines of that
 * parity either side of it; the weakest such ratio, above 1.  (The lines
 * rise towards omega_n and fall past it.) */
static struct outcome rule_lines_rise(const char *p, const char *c, int parity)
{
    enum { K = 64 };
    int modes = parity ? 3 : 2;
    const char *psd = case_file(c, parity ? "psd-tip" : "psd-mass");
    double w1 = lookup_number(case_file(c, "numerical"), "@omega", NULL) / 2;
    double line[K + 3], flank[K + 3], top = psd_lines(psd, w1, line, flank, K + 2);
    double weakest = INFINITY;
    char detail[TEXT_LEN] = "", why[TEXT_LEN] = "";
    const char *kind = parity ? "odd" : "even";
    for (int m = 2; m <= modes; m++) {
        char row[16];
        snprintf(row, sizeof row, "%d", m);
        double kn = lookup_number(case_file(c, "frequencies"), "fem", row) / w1;
        if (kn + 2 > K || kn * w1 > top)
            die_input("%s%s: the beam's frequency %d lies past the spectrum's lines", lookup_where, psd, m);
        int best = strongest_near(line, K + 2, kn, parity);
        char name[NAME_LEN], text[TEXT_LEN], factor[32];
        snprintf(name, sizeof name, "mode%d_multiple", m);
        number(p, name, best);
        snprintf(name, sizeof name, "mode%d_at", m);
        number(p, name, kn);
        snprintf(text, sizeof text, "Near the beam's frequency %d, at %.3g $\\omega_1$, the strongest %s line is at %d $\\omega_1$", m, kn, kind, best);
        if (!line_in_spectrum(best + 2, w1, top)) {
            past_top(why, sizeof why, best + 2, w1, top);
            snprintf(text + strlen(text), sizeof text - strlen(text), ": not judged, %s", why);
        } else if (!line_seen(line, flank, best)) {
            snprintf(name, sizeof name, "mode%d_prominence", m);
            number(p, name, line[best] / flank[best]);
            weakest = 0;
            snprintf(text + strlen(text), sizeof text - strlen(text),
                     ", but it is no line: its band's largest power is %s times the power beside it, the background or the skirt of a line next to it, where a line's is at least %d times, so no %s line rises there",
                     two_digits(line[best] / flank[best], factor, sizeof factor), LINE_PROMINENCE, kind);
            int other = strongest_near(line, K + 2, kn, !parity);
            if (other && line[other] > line[best])
                snprintf(text + strlen(text), sizeof text - strlen(text), "; the power there is strongest in the band of the %s multiple %d $\\omega_1$",
                         parity ? "even" : "odd", other);
        } else {
            double ratio = line[best] / fmax(line[best - 2], line[best + 2]);
            snprintf(name, sizeof name, "mode%d_ratio", m);
            number(p, name, ratio);
            weakest = fmin(weakest, ratio);
            snprintf(text + strlen(text), sizeof text - strlen(text), " and stands above the %s lines either side by a factor of %s, against more than 1",
                     kind, two_digits(ratio, factor, sizeof factor));
        }
        append(detail, ". ", text);
    }
    number(p, "modes", modes);
    words(p, "detail", detail);
    snprintf(qualifier, sizeof qualifier, "%s", why);
    if (*why)
        return (struct outcome){0}; /* a line it rests on is not in the spectrum */
    return (struct outcome){weakest, 1, 1, 1, 0};
}

/* The power near the beam's second frequency over that of the main line
 * (twice omega_1 for the mass, omega_1 for the tip) in a case's spectrum:
 * the strongest line of the parity within two multiples of omega_2. */
static double high_over_main(const char *c, int parity, int *at)
{
    enum { K = 64 };
    const char *psd = case_file(c, parity ? "psd-tip" : "psd-mass");
    double w1 = lookup_number(case_file(c, "numerical"), "@omega", NULL) / 2;
    double line[K + 3], top = psd_lines(psd, w1, line, NULL, K + 2);
    double kn = lookup_number(case_file(c, "frequencies"), "fem", "2") / w1;
    int best = strongest_near(line, K, kn, parity);
    if (!best || !line_in_spectrum(best, w1, top))
        die_input("%s%s: no line of the parity near the beam's second frequency within the spectrum", lookup_where, psd);
    *at = best;
    return line[best] / line[parity ? 1 : 2];
}

static const char *case_of(const char *figure);

/* "CASE FIGURE": much less energy at the beam's higher frequencies than
 * in FIGURE's case: the power near omega_2 over the main line's, over
 * the same in FIGURE's case, at most 0.1 (a decade, as for fading). */
static struct outcome rule_weaker_high(const char *p, const char *c, int parity)
{
    char own[NAME_LEN];
    const char *other = strchr(c, ' ');
    snprintf(own, sizeof own, "%.*s", (int)(other - c), c);
    const char *ref = case_of(other + 1);
    if (!ref)
        die_input("%sno case draws %s, the figure compared with", lookup_where, other + 1);
    int at, ref_at;
    double ratio = high_over_main(own, parity, &at), ref_ratio = high_over_main(ref, parity, &ref_at);
    number(p, "ratio", ratio);
    number(p, "multiple", at);
    number(p, "reference_ratio", ref_ratio);
    number(p, "reference_multiple", ref_at);
    return (struct outcome){ratio / ref_ratio, 0.1, 0, 1, 0};
}

/* A spectrogram's power at its frequency nearest line, one value a
 * window in time order (*count of them, the caller frees), and the
 * spacing of the windows in time (0 for one window). */
static double *line_series(const char *path, double line, long *count, double *spacing)
{
    long n, m = 0;
    double *t = lookup_numbers(path, "t", &n), *w = lookup_numbers(path, "omega", &n),
           *s = lookup_numbers(path, "psd", &n), *v = xmalloc((size_t)n * sizeof *v);
    *spacing = 0;
    for (long i = 0; i < n;) { /* one window: the rows of one t */
        long best = i, j = i;
        for (; j < n && t[j] == t[i]; j++)
            if (fabs(w[j] - line) < fabs(w[best] - line))
                best = j;
        /* the nearest bin of a line past the spectrum's top is its last */
        if (j - i < 2 || fabs(w[best] - line) > fabs(w[i + 1] - w[i]))
            die_input("%s%s: no bin within one bin's width of omega = %g, the spectrum ending at %g",
                      lookup_where, path, line, w[j - 1]);
        if (!(s[best] > 0))
            die_input("%s%s: no power at omega = %g in some window", lookup_where, path, line);
        if (m == 1)
            *spacing = t[i] - t[0];
        v[m++] = s[best];
        i = j;
    }
    free(t), free(w), free(s);
    *count = m;
    return v;
}

/* The greatest of n values over the least. */
static double spread(const double *v, long n)
{
    double hi = 0, lo = INFINITY;
    for (long i = 0; i < n; i++)
        hi = fmax(hi, v[i]), lo = fmin(lo, v[i]);
    return hi / lo;
}

/* The spread of the means of `average` consecutive values of path's line
 * series v (m of them). */
static double mean_spread(const char *path, const double *v, long m, long average)
{
    if (m < average)
        die_input("%s%s: %ld windows, fewer than the %ld to average", lookup_where, path, m, average);
    double hi = 0, lo = INFINITY;
    for (long i = 0; i + average <= m; i++) {
        double sum = 0;
        for (long j = i; j < i + average; j++)
            sum += v[j];
        hi = fmax(hi, sum / average), lo = fmin(lo, sum / average);
    }
    return hi / lo;
}

/* Every stride-th of count values, in place; their number. */
static long every(double *v, long count, long stride)
{
    long m = 0;
    for (long i = 0; i < count; i += stride)
        v[m++] = v[i];
    return m;
}

/* A spread read from a spectrogram's columns is a lower bound of the
 * line's own: more columns can only widen a span's extremes.  A reading
 * that decides a claim in the direction the columns could overturn must
 * be converged in their spacing: within a tenth of the reading from every
 * other column (twice the spacing), or the claim is not checked. */
#define CONVERGED 0.1

static int by_value(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* How far a line rises and falls in a typical beat: over every span of
 * a line series' columns (count of them, `spacing` apart in time) that
 * holds one beat period tau (one column more than tau spans, so that
 * wherever it starts it holds a column of each of the beat's rise and
 * fall), the greatest power over the least; the median of those.  The
 * run's greatest over its least (spread) is set by its one deepest dip,
 * which a column that happens to fall on a beat's minimum makes; a run
 * shorter than one such span has that one. */
static double typical_spread(const double *power, long count, double spacing, double tau)
{
    long span = spacing > 0 ? (long)ceil(tau / spacing) + 1 : count;
    if (span >= count)
        return spread(power, count);
    long windows = count - span + 1;
    double *ratio = xmalloc((size_t)windows * sizeof *ratio);
    for (long i = 0; i < windows; i++)
        ratio[i] = spread(power + i, span);
    qsort(ratio, (size_t)windows, sizeof *ratio, by_value);
    double median = windows % 2 ? ratio[windows / 2] : 0.5 * (ratio[windows / 2 - 1] + ratio[windows / 2]);
    free(ratio);
    return median;
}

/* The beats in a spectrogram: the mass's line at omega (arg 0) or the
 * tip's at omega_1 (arg 1) rises and falls in a typical beat
 * (typical_spread) by a factor of at least 10 in our finer window
 * (data/CASE-spectrogram-PART-fine.dat); the case's window's factor
 * beside it, the one its figure draws first, and each window's deepest
 * dip over the run. */
#define FADES 10 /* a decade: a line that fades and returns with the beats */
static struct outcome rule_fading(const char *p, const char *c, int multiple)
{
    int tip = multiple % 2; /* the mass's lines are the even multiples, the tip's the odd */
    double line = multiple * lookup_number(case_file(c, "numerical"), "@omega", NULL) / 2;
    const char *fine = case_file(c, tip ? "spectrogram-tip-fine" : "spectrogram-mass-fine");
    const char *window = case_file(c, tip ? "spectrogram-tip" : "spectrogram-mass");
    double dt = lookup_number(case_file(c, "numerical"), "@dt_out", NULL);
    double tau = lookup_number(case_file(c, "match"), "#tau_measured", NULL);
    long nfine, ncase;
    double fine_spacing, case_spacing;
    double *fine_line = line_series(fine, line, &nfine, &fine_spacing), *case_line = line_series(window, line, &ncase, &case_spacing);
    double fine_deepest = spread(fine_line, nfine), case_deepest = spread(case_line, ncase);
    double fine_ratio = typical_spread(fine_line, nfine, fine_spacing, tau), case_ratio = typical_spread(case_line, ncase, case_spacing, tau);
    free(case_line);
    double segments = lookup_number(window, "@segments", NULL), segment = lookup_number(window, "@segment", NULL);
    double fine_segments = lookup_number(fine, "@segments", NULL), fine_segment = lookup_number(fine, "@segment", NULL);
    number(p, "fine_segments", fine_segments);
    number(p, "segments", segments);
    number(p, "segment", segment);
    number(p, "case_ratio", case_ratio);
    number(p, "deepest", fine_deepest);
    number(p, "case_deepest", case_deepest);
    /* The case's window of N segments is, column for column, the mean of
     * N consecutive columns of the finer one of one segment (stft's Welch
     * average; tests/test-stft.sh): the finer line so averaged should give
     * the case's deepest dip, so that its weaker fading is the window's
     * alone. */
    if (fine_segments == 1 && segment == fine_segment) {
        double averaged = mean_spread(fine, fine_line, nfine, (long)segments);
        number(p, "averaged_ratio", averaged);
        number(p, "averaged_difference", fabs(averaged / case_deepest - 1));
    }
    /* each window in time and in beat periods, at the run's output step:
     * a window spanning much of a beat averages its rise and fall */
    double span = segments * segment * dt, fine_span = fine_segments * fine_segment * dt;
    number(p, "window_time", span);
    number(p, "window_beats", span / tau);
    number(p, "fine_window_beats", fine_span / tau);
    /* the output step at which the case's window of samples would span
     * no more time than our finer one */
    number(p, "step_for_fine", fine_span / (segments * segment));
    /* the paper's window's span in time is not known: a fading seen in
     * our finer window and not in the case's is not counted as either */
    int only_fine = fine_ratio >= FADES && case_ratio < FADES;
    char a[32], b[32], c2[32];
    two_digits(fine_ratio, a, sizeof a), two_digits(case_ratio, b, sizeof b);
    /* a factor short of the decade may be the columns' spacing's */
    double coarse = fine_ratio < FADES ? typical_spread(fine_line, every(fine_line, nfine, 2), 2 * fine_spacing, tau) : fine_ratio;
    free(fine_line);
    int unconverged = fabs(fine_ratio / coarse - 1) > CONVERGED;
    two_digits(coarse, c2, sizeof c2);
    char columns[TEXT_LEN];
    if (fine_ratio >= FADES)
        snprintf(columns, sizeof columns, "a lower bound, which more columns could only raise");
    else
        snprintf(columns, sizeof columns, "%s from every other column: %s in the columns' spacing", c2,
                 unconverged ? "not converged" : "converged, within a tenth,");
    words(p, "columns", columns);
    if (fine_ratio < FADES)
        number(p, "every_other", coarse);
    if (only_fine)
        snprintf(qualifier, sizeof qualifier, "holding in our finer window only: a factor of %s in a typical beat there, against %s in the case's window", a, b);
    else if (unconverged)
        snprintf(qualifier, sizeof qualifier, "by a factor of %.3g in a typical beat in our finer window, against at least %d, but every other column of it gives %s: a reading not converged in the columns' spacing, which more columns can only raise",
                 fine_ratio, FADES, c2);
    else if (fine_ratio < FADES)
        snprintf(qualifier, sizeof qualifier, "by a factor of %.3g in a typical beat in our finer window, against at least %d, and %s from every other column", fine_ratio, FADES, c2);
    else
        snprintf(qualifier, sizeof qualifier, "by a factor of %s in a typical beat in our finer window and %s in the case's", a, b);
    return (struct outcome){fine_ratio, FADES, 1, 1, only_fine || unconverged};
}

/* A tip line that does not beat: its spread over time in our finer
 * window, the tip's at `multiple` omega_1, at most 2 (well short of the
 * decade by which a beating line rises and falls), converged in the
 * columns' spacing, which could only raise it. */
static struct outcome rule_steady(const char *p, const char *c, int multiple)
{
    double line = multiple * lookup_number(case_file(c, "numerical"), "@omega", NULL) / 2;
    long n;
    double spacing, *series = line_series(case_file(c, "spectrogram-tip-fine"), line, &n, &spacing);
    double whole = spread(series, n), coarse = spread(series, every(series, n, 2));
    free(series);
    int unconverged = whole <= 2 && fabs(whole / coarse - 1) > CONVERGED;
    number(p, "multiple", multiple);
    number(p, "every_other", coarse);
    if (unconverged)
        snprintf(qualifier, sizeof qualifier, "by a factor of %.3g over the run, but %.3g from every other column: a reading not converged in the columns' spacing", whole, coarse);
    return (struct outcome){whole, 2, 0, 1, unconverged};
}

/* The width of the sigma range where xi3 - xi2 > 1/2, per mass; the gaps at
 * the sweep's two ends over all masses (the roots meet when the largest is
 * at most ROOTS_MEET); and, walking out from the sigma nearest zero on
 * each side of each mass, the steps at which the gap grows, and the
 * largest |sigma| at which it first comes within ROOTS_MEET (NaN where on
 * some side it never does). */
#define ROOTS_MEET 0.01
static struct outcome coupling(const char *p, const char *path, int widens, double *meet_at, double *meet_of_w1)
{
    struct sweep s = sweep_blocks(path);
    long n;
    double *x = sweep_numbers(path, "sigma", &n), *x2 = sweep_numbers(path, "xi2", &n),
           *x3 = sweep_numbers(path, "xi3", &n), *w1 = sweep_numbers(path, "omega1", &n);
    double xmin = INFINITY, xmax = -INFINITY;
    for (long i = 0; i < n; i++)
        xmin = fmin(xmin, x[i]), xmax = fmax(xmax, x[i]);
    double gap_lo = INFINITY, gap_hi = 0, first = 0, last = 0, meet = 0, meet_w1 = NAN;
    long narrowing = 0, apart = 0;
    for (long b = 0; b < s.nblock; b++) {
        double lo = NAN, hi = NAN;
        long centre = s.start[b];
        for (long i = s.start[b]; i < s.start[b + 1]; i++) {
            double g = x3[i] - x2[i];
            if (g > 0.5) {
                if (isnan(lo))
                    lo = x[i];
                hi = x[i];
            }
            if (x[i] == xmin || x[i] == xmax)
                gap_lo = fmin(gap_lo, g), gap_hi = fmax(gap_hi, g);
            if (fabs(x[i]) < fabs(x[centre]))
                centre = i;
        }
        for (int dir = -1; dir <= 1; dir += 2) {
            double met = NAN;
            for (long i = centre; i >= s.start[b] && i < s.start[b + 1]; i += dir) {
                double g = x3[i] - x2[i];
                if (i != centre && g > x3[i - dir] - x2[i - dir])
                    apart++;
                if (isnan(met) && g <= ROOTS_MEET)
                    met = fabs(x[i]);
            }
            if (isnan(met) || isnan(meet))
                meet = NAN;
            else if (met > meet)
                meet = met, meet_w1 = w1[centre];
        }
        double width = isnan(lo) ? 0 : hi - lo;
        if (b == 0)
            first = width;
        else if (width <= last)
            narrowing++;
        last = width;
    }
    free(x), free(x2), free(x3), free(w1), free(s.start);
    number(p, "gap_least", gap_lo);
    number(p, "gap_most", gap_hi);
    number(p, "sweep_end", xmax);
    if (widens) {
        number(p, "width_first", first);
        number(p, "width_last", last);
        number(p, "steps", s.nblock - 1);
        return (struct outcome){narrowing, 0, 0, 1, 0};
    }
    if (!isnan(meet)) {
        number(p, "meet_sigma", meet);
        number(p, "meet_omega1_percent", 100 * meet / meet_w1);
        snprintf(qualifier, sizeof qualifier, "at $|\\sigma|$ = %.3g, %.2g%% of $\\omega_1$", meet, 100 * meet / meet_w1);
    }
    number(p, "apart_steps", apart);
    number(p, "meets_within", ROOTS_MEET);
    *meet_at = meet, *meet_of_w1 = meet / meet_w1;
    return (struct outcome){gap_hi, ROOTS_MEET, 0, 1, 0};
}

static struct outcome rule_coupling(const char *p, const char *path, int widens)
{
    double meet, of_w1;
    return coupling(p, path, widens, &meet, &of_w1);
}

/* "WIDE DRAWN": the roots meet over the wide sweep, and where they do
 * lies within the drawn sweep's range of sigma.  The range drawn is ours:
 * meeting beyond it but at small detuning, they are not counted as
 * either; meeting only beyond small detuning, where the perturbation
 * analysis (sigma = epsilon sigma-hat) no longer holds, they differ. */
#define SMALL_DETUNING 0.1 /* of omega_1: a tenth, a round bound of ours */
static struct outcome rule_roots_meet(const char *p, const char *input, int unused)
{
    (void)unused; /* the table of rules gives every rule an argument */
    char wide[TEXT_LEN];
    const char *drawn = strchr(input, ' ');
    if (!drawn || strchr(drawn + 1, ' '))
        die_input("%sroots_meet takes two files, WIDE DRAWN, not '%s'", lookup_where, input);
    snprintf(wide, sizeof wide, "%.*s", (int)(drawn++ - input), input);
    double meet, of_w1, end = 0;
    struct outcome r = coupling(p, wide, 0, &meet, &of_w1);
    long n;
    double *x = sweep_numbers(drawn, "sigma", &n);
    for (long i = 0; i < n; i++)
        end = fmax(end, fabs(x[i]));
    free(x);
    number(p, "drawn_end", end);
    number(p, "small_detuning_percent", 100 * SMALL_DETUNING);
    if (strcmp(outcome_word(r), "reproduced") == 0 && meet > end) {
        char where[TEXT_LEN];
        snprintf(where, sizeof where, "%s", qualifier);
        if (of_w1 > SMALL_DETUNING) {
            snprintf(qualifier, sizeof qualifier, "the last of the masses meeting only %.900s, beyond small detuning, a tenth of $\\omega_1$", where);
            return (struct outcome){of_w1, SMALL_DETUNING, 0, 1, 0};
        }
        snprintf(qualifier, sizeof qualifier, "the last of the masses meeting only %.900s, beyond the range drawn, $|\\sigma|$ up to %.3g", where, end);
        r.undecided = 1;
    }
    return r;
}

static struct outcome rule_p2min_falls(const char *p, const char *path, int unused)
{
    (void)unused; /* the table of rules gives every rule an argument */
    long n;
    double *se = sweep_numbers(path, "se", &n), *v = sweep_numbers(path, "p2min", &n);
    double p20 = lookup_number(path, "@p20", NULL), floor = INFINITY, semin = INFINITY, clamp = INFINITY;
    for (long i = 0; i < n; i++)
        floor = fmin(floor, v[i]), semin = fmin(semin, se[i]);
    for (long i = 0; i < n; i++)
        if (se[i] == semin)
            clamp = fmin(clamp, v[i]);
    free(se), free(v);
    number(p, "clamp", clamp / p20);
    return (struct outcome){floor / p20, 0.1, 0, 1, 0};
}

static struct outcome rule_p1max_falls_with_mass(const char *p, const char *path, int unused)
{
    (void)unused; /* the table of rules gives every rule an argument */
    struct sweep s = sweep_blocks(path);
    long n, pairs = 0, rising = 0;
    double *se = sweep_numbers(path, "se", &n), *a = sweep_numbers(path, "p1max", &n);
    for (long b = 1; b < s.nblock; b++)
        for (long i = s.start[b]; i < s.start[b + 1]; i++)
            for (long j = s.start[b - 1]; j < s.start[b]; j++)
                if (se[j] == se[i]) { /* the same s_e at the next lighter mass */
                    pairs++;
                    rising += a[i] >= a[j];
                    break;
                }
    free(se), free(a), free(s.start);
    number(p, "pairs", pairs);
    number(p, "falling", pairs - rising);
    return (struct outcome){rising, 0, 0, 1, 0};
}

/* The least over masses of p1max at the sweep's last s_e over its first:
 * how much p1max rises from the clamp towards the free end. */
static struct outcome rule_p1max_rises(const char *p, const char *path, int unused)
{
    (void)unused; /* the table of rules gives every rule an argument */
    struct sweep s = sweep_blocks(path);
    long n;
    double *a = sweep_numbers(path, "p1max", &n), least = INFINITY;
    for (long b = 0; b < s.nblock; b++)
        least = fmin(least, a[s.start[b + 1] - 1] / a[s.start[b]]);
    number(p, "masses", s.nblock);
    free(a), free(s.start);
    return (struct outcome){least, 10, 1, 1, 0};
}

static struct outcome rule_p1min_drops(const char *p, const char *path, int unused)
{
    (void)unused; /* the table of rules gives every rule an argument */
    struct sweep s = sweep_blocks(path);
    long n, missing = 0;
    double *se = sweep_numbers(path, "se", &n), *v = sweep_numbers(path, "p1min", &n);
    double p10 = lookup_number(path, "@p10", NULL);
    for (long b = 0; b < s.nblock; b++) {
        double at = NAN;
        for (long i = s.start[b]; i < s.start[b + 1] && isnan(at); i++)
            if (v[i] < p10 / 2)
                at = se[i];
        if (isnan(at))
            missing++;
        else if (b == 0 || b == s.nblock - 1)
            number(p, b == 0 ? "first" : "last", at);
    }
    number(p, "masses", s.nblock);
    free(se), free(v), free(s.start);
    return (struct outcome){missing, 0, 0, 1, 0};
}

static struct outcome rule_single_peak(const char *p, const char *path, int unused)
{
    (void)unused; /* the table of rules gives every rule an argument */
    struct sweep s = sweep_blocks(path);
    long n, away = 0, steps = 0;
    double *x = sweep_numbers(path, "sigma", &n), *t = sweep_numbers(path, "tau_b", &n), far = 0;
    /* the sweep's step, which bounds how near its grid finds a peak */
    number(p, "sweep_step", n > 1 ? fabs(x[1] - x[0]) : 0);
    for (long b = 0; b < s.nblock; b++) {
        long top = top_row(t, s.start[b], s.start[b + 1] - 1);
        far = fmax(far, fabs(x[top]));
        for (long i = s.start[b] + 1; i < s.start[b + 1]; i++, steps++)
            away += i <= top ? t[i] < t[i - 1] : t[i] > t[i - 1];
    }
    free(x), free(t), free(s.start);
    number(p, "peak_sigma", far);
    char where[TEXT_LEN];
    if (far == 0)
        snprintf(where, sizeof where, "Every mass's $\\tau_b$ peaks at exact tuning, $\\sigma$ = 0, itself a point of the sweep");
    else
        snprintf(where, sizeof where, "Every mass's $\\tau_b$ peaks within $|\\sigma|$ = %.3g of exact tuning", far);
    words(p, "where", where);
    number(p, "steps", steps);
    return (struct outcome){away, 0, 0, 1, 0};
}

/* A mass's two peaks of tau_b, rows from .. to - 1 of a sigma sweep: its
 * largest for sigma < 0 (*l) and for sigma > 0 (*r). */
static void tau_peaks(const char *path, const double *x, const double *t, long from, long to, long *l, long *r)
{
    *l = *r = -1;
    for (long i = from; i < to; i++) {
        if (x[i] < 0 && (*l < 0 || t[i] > t[*l]))
            *l = i;
        if (x[i] > 0 && (*r < 0 || t[i] > t[*r]))
            *r = i;
    }
    if (*l < 0 || *r < 0)
        die_input("%s: the sweep of a mass does not cross sigma = 0", path);
}

static struct outcome rule_peaks_separate(const char *p, const char *path, int unused)
{
    (void)unused; /* the table of rules gives every rule an argument */
    struct sweep s = sweep_blocks(path);
    long n, closing = 0;
    double *x = sweep_numbers(path, "sigma", &n), *t = sweep_numbers(path, "tau_b", &n);
    double first = 0, last = 0;
    for (long b = 0; b < s.nblock; b++) {
        long l, r;
        tau_peaks(path, x, t, s.start[b], s.start[b + 1], &l, &r);
        double sep = x[r] - x[l];
        if (b == 0)
            first = sep;
        else if (sep <= last)
            closing++;
        last = sep;
    }
    free(x), free(t), free(s.start);
    number(p, "first", first);
    number(p, "last", last);
    number(p, "steps", s.nblock - 1);
    return (struct outcome){closing, 0, 0, 1, 0};
}

/* Between tau_b's two peaks (as peaks_separate finds them), its value at
 * exact tuning (the sweep's sigma nearest zero) over its least: the
 * largest over the masses less one, at most 0.01 (it is least near exact
 * tuning, as the figure shows it); beside it, where the least lies, the
 * largest |sigma| over half the peaks' distance. */
static struct outcome rule_least_between(const char *p, const char *path, int unused)
{
    (void)unused; /* the table of rules gives every rule an argument */
    struct sweep s = sweep_blocks(path);
    long n;
    double *x = sweep_numbers(path, "sigma", &n), *t = sweep_numbers(path, "tau_b", &n), worst = 0, where = 0;
    for (long b = 0; b < s.nblock; b++) {
        long l, r, least = -1, zero = s.start[b];
        tau_peaks(path, x, t, s.start[b], s.start[b + 1], &l, &r);
        for (long i = l; i <= r; i++) {
            if (least < 0 || t[i] < t[least])
                least = i;
            if (fabs(x[i]) < fabs(x[zero]))
                zero = i;
        }
        worst = fmax(worst, t[zero] / t[least] - 1);
        where = fmax(where, fabs(x[least]) / ((x[r] - x[l]) / 2));
    }
    free(x), free(t), free(s.start);
    number(p, "masses", s.nblock);
    number(p, "where_percent", 100 * where);
    return (struct outcome){worst, 0.01, 0, 1, 0};
}

/* The sigma of tau_b's greatest value against that of the least xi2 -
 * xi1 (the roots closest), per mass: the largest distance, at most one
 * step of the sweep. */
static struct outcome rule_peak_at_closest(const char *p, const char *path, int unused)
{
    (void)unused; /* the table of rules gives every rule an argument */
    struct sweep s = sweep_blocks(path);
    long n;
    double *x = sweep_numbers(path, "sigma", &n), *t = sweep_numbers(path, "tau_b", &n),
           *x1 = sweep_numbers(path, "xi1", &n), *x2 = sweep_numbers(path, "xi2", &n), worst = 0, step = INFINITY;
    for (long b = 0; b < s.nblock; b++) {
        long top = s.start[b], close = s.start[b];
        for (long i = s.start[b]; i < s.start[b + 1]; i++) {
            if (t[i] > t[top])
                top = i;
            if (x2[i] - x1[i] < x2[close] - x1[close])
                close = i;
            if (i > s.start[b])
                step = fmin(step, x[i] - x[i - 1]);
        }
        worst = fmax(worst, fabs(x[top] - x[close]));
    }
    number(p, "masses", s.nblock);
    free(x), free(t), free(x1), free(x2), free(s.start);
    return (struct outcome){worst, step, 0, 1, 0};
}

/* The energy exchanged, 1 - p2min / p2max, against xi3 - xi2: the steps
 * of the sweep, within a mass, at which one rises as the other falls;
 * none (the further apart the roots, the more is exchanged). */
static struct outcome rule_exchange_follows_gap(const char *p, const char *path, int unused)
{
    (void)unused; /* the table of rules gives every rule an argument */
    struct sweep s = sweep_blocks(path);
    long n, opposite = 0;
    double *x2 = sweep_numbers(path, "xi2", &n), *x3 = sweep_numbers(path, "xi3", &n),
           *lo = sweep_numbers(path, "p2min", &n), *hi = sweep_numbers(path, "p2max", &n);
    for (long b = 0; b < s.nblock; b++)
        for (long i = s.start[b] + 1; i < s.start[b + 1]; i++) {
            double dg = (x3[i] - x2[i]) - (x3[i - 1] - x2[i - 1]);
            double de = (1 - lo[i] / hi[i]) - (1 - lo[i - 1] / hi[i - 1]);
            opposite += dg * de < 0;
        }
    number(p, "steps", n - s.nblock);
    free(x2), free(x3), free(lo), free(hi), free(s.start);
    return (struct outcome){opposite, 0, 0, 1, 0};
}

/* "keeps its initial value": within this fraction of it */
#define KEEPS 0.01

/* p1max and p2min against their initial values p10 and p20: the largest
 * |p1max / p10 - 1| and |p2min / p20 - 1|, at most KEEPS, relative to the
 * initial value as p2min_falls measures it; beside it, the same departures
 * on the figure's scale, over the largest p1max and p2max. */
static struct outcome rule_keeps(const char *p, const char *path, int unused)
{
    (void)unused; /* the table of rules gives every rule an argument */
    long n;
    double *a = sweep_numbers(path, "p1max", &n), *b = sweep_numbers(path, "p2min", &n),
           *c = sweep_numbers(path, "p2max", &n);
    double p10 = lookup_number(path, "@p10", NULL), p20 = lookup_number(path, "@p20", NULL);
    double top1 = greatest(a, n), top2 = greatest(c, n), scaled = 0, p1 = 0, p2 = 0;
    for (long i = 0; i < n; i++) {
        p1 = fmax(p1, fabs(a[i] / p10 - 1));
        p2 = fmax(p2, fabs(b[i] / p20 - 1));
        scaled = fmax(scaled, fmax(fabs(a[i] - p10) / top1, fabs(b[i] - p20) / top2));
    }
    number(p, "p1max_percent", 100 * p1);
    number(p, "p2min_percent", 100 * p2);
    number(p, "scaled", scaled);
    number(p, "threshold_percent", 100 * KEEPS);
    free(a), free(b), free(c);
    return (struct outcome){fmax(p1, p2), KEEPS, 0, 1, 0};
}

/* Per mass: tau_b's greatest value, and after it its least; a least value
 * before the end is a rise. */
static struct outcome rule_falls_outwards(const char *p, const char *path, int moves)
{
    struct sweep s = sweep_blocks(path);
    long n, rising = 0;
    double *se = sweep_numbers(path, "se", &n), *t = sweep_numbers(path, "tau_b", &n);
    double rise = 0, from = INFINITY, to = -INFINITY, peak_first = 0, peak_last = 0;
    for (long b = 0; b < s.nblock; b++) {
        long end = s.start[b + 1] - 1, top = top_row(t, s.start[b], end);
        long lo = top;
        for (long i = top; i <= end; i++)
            if (t[i] < t[lo])
                lo = i;
        if (lo < end) {
            rising++;
            rise = fmax(rise, t[end] / t[lo] - 1);
            from = fmin(from, se[lo]), to = fmax(to, se[lo]);
        }
        if (b == 0)
            peak_first = se[top];
        peak_last = se[top];
    }
    /* each grid peak lies within half a step of its mass's own peak, so a
     * move is seen only when it exceeds one step: counted in steps */
    double end = se[n - 1], step = n > 1 ? fabs(se[1] - se[0]) : 0;
    free(se), free(t), free(s.start);
    if (moves) {
        double move = fabs(peak_last - peak_first);
        number(p, "first", peak_first);
        number(p, "last", peak_last);
        number(p, "move", move);
        number(p, "step", step);
        return (struct outcome){step > 0 ? round(move / step) : 0, 1, 1, 1, 0};
    }
    number(p, "masses", s.nblock);
    number(p, "rise_percent", 100 * rise);
    number(p, "end", end);
    if (rising) {
        number(p, "least_from", from);
        number(p, "least_to", to);
    }
    return (struct outcome){rising, 0, 0, 1, 0};
}

/* The rules by name: each takes a case (CASE) or a data file, and one
 * argument of its own. */
static const struct rule {
    const char *name;
    struct outcome (*decide)(const char *prefix, const char *input, int arg);
    int arg, of_case;
    int files; /* 2: its input is two words of its own (WIDE DRAWN, or CASE
                  FIGURE for a case's rule); else one, or FILE ALSO */
} rules[] = {
    {"sigma", rule_sigma, 0, 1, 1},
    {"exchange", rule_exchange, 0, 1, 1},
    {"tip_grows", rule_tip_grows, 0, 1, 1},
    {"even_lines", rule_lines, 0, 1, 1},
    {"fading_mass", rule_fading, 2, 1, 1},
    {"fading_tip", rule_fading, 1, 1, 1},
    {"fading_tip3", rule_fading, 3, 1, 1},
    {"steady_tip11", rule_steady, 11, 1, 1},
    {"even_lines_rise", rule_lines_rise, 0, 1, 1},
    {"odd_lines_rise", rule_lines_rise, 1, 1, 1},
    {"odd_lines", rule_lines, 1, 1, 1},
    {"coupling_widens", rule_coupling, 1, 0, 1},
    {"roots_meet", rule_roots_meet, 0, 0, 2},
    {"weaker_high_mass", rule_weaker_high, 0, 1, 2},
    {"weaker_high_tip", rule_weaker_high, 1, 1, 2},
    {"p2min_falls", rule_p2min_falls, 0, 0, 1},
    {"p1max_falls_with_mass", rule_p1max_falls_with_mass, 0, 0, 1},
    {"p1max_rises", rule_p1max_rises, 0, 0, 1},
    {"least_between", rule_least_between, 0, 0, 1},
    {"peak_at_closest", rule_peak_at_closest, 0, 0, 1},
    {"exchange_follows_gap", rule_exchange_follows_gap, 0, 0, 1},
    {"keeps", rule_keeps, 0, 0, 1},
    {"p1min_drops", rule_p1min_drops, 0, 0, 1},
    {"single_peak", rule_single_peak, 0, 0, 1},
    {"peaks_separate", rule_peaks_separate, 0, 0, 1},
    {"falls_outwards", rule_falls_outwards, 0, 0, 1},
    {"peak_moves", rule_falls_outwards, 1, 0, 1},
};

/* How many files a rule's input names of its own: 2, or 1 (none is a rule). */
static int rule_files(const char *rule)
{
    for (size_t i = 0; i < sizeof rules / sizeof *rules; i++)
        if (strcmp(rule, rules[i].name) == 0)
            return rules[i].files == 2 ? 2 : 1;
    return 1;
}

static struct outcome decide(const char *p, const char *rule, const char *in, const char *c)
{
    *qualifier = 0;
    if (strcmp(rule, "unchecked") == 0)
        return (struct outcome){0};
    for (size_t i = 0; i < sizeof rules / sizeof *rules; i++) {
        const struct rule *r = &rules[i];
        if (strcmp(rule, r->name) != 0)
            continue;
        int with_figure = r->of_case && r->files == 2; /* "CASE FIGURE" */
        int is_case = strcmp(in, "CASE") == 0,
            is_case_figure = strncmp(in, "CASE ", 5) == 0 && in[5] && !strchr(in + 5, ' ');
        if (with_figure ? !is_case_figure : r->of_case ? !is_case : is_case || is_case_figure)
            die_input("%srule %s takes %s, not '%s'", lookup_where, rule,
                      with_figure ? "CASE FIGURE" : r->of_case ? "CASE" : "a data file", in);
        if (r->of_case && !c)
            die_input("%sno case draws this block's first figure (cases=)", lookup_where);
        char both[2 * NAME_LEN + 2];
        if (with_figure)
            snprintf(both, sizeof both, "%s %s", c, in + 5);
        return r->decide(p, with_figure ? both : r->of_case ? c : in, r->arg);
    }
    die_input("%sno rule '%s'", lookup_where, rule);
}

/* ---- figures, blocks and the summary ---- */

enum { FIGURES_MAX = 64, CLAIMS_MAX = 256 };
struct figure {
    char name[NAME_LEN];
    char headline[TEXT_LEN];
    int reproduced, differs, unchecked;
    int unlisted; /* unchecked claims the headline counts rather than names */
};
static struct figure figs[FIGURES_MAX];
static int nfigs;

static struct figure *figure_named(const char *name)
{
    for (int i = 0; i < nfigs; i++)
        if (strcmp(figs[i].name, name) == 0)
            return &figs[i];
    if (nfigs == FIGURES_MAX || strlen(name) >= NAME_LEN)
        die_input("%smore than %d figures, or a name too long", lookup_where, FIGURES_MAX);
    snprintf(figs[nfigs].name, NAME_LEN, "%s", name);
    return &figs[nfigs++];
}


/* A list built by append(, "; ", ) as prose, in place: "a, b and c". */
static void prose_list(char *list)
{
    char out[TEXT_LEN] = "";
    for (char *item = list, *next; *item; item = next) {
        char *end = strstr(item, "; ");
        next = end ? end + 2 : item + strlen(item);
        size_t n = strlen(out);
        snprintf(out + n, TEXT_LEN - n, "%s%.*s", n == 0 ? "" : end ? ", " : " and ",
                 (int)(end ? (size_t)(end - item) : strlen(item)), item);
    }
    snprintf(list, TEXT_LEN, "%s", out);
}

/* "Figure 6" or "Figures 2-3" (a block's first and last). */
static void figure_numbers(const char *block, char *out, size_t n)
{
    char copy[TEXT_LEN];
    snprintf(copy, sizeof copy, "%s", block);
    int first = -1, last = -1, count = 0;
    for (char *w = strtok(copy, " "); w; w = strtok(NULL, " "), count++) {
        last = atoi(w + strcspn(w, "0123456789"));
        if (first < 0)
            first = last;
    }
    if (count == 1)
        snprintf(out, n, "Figure %d", first);
    else
        snprintf(out, n, "Figures %d-%d", first, last);
}

/* The cases= mapping, FIGURE=CASE, as two lists. */
enum { CASES_MAX = 64 };
static char case_figure[CASES_MAX][NAME_LEN], case_name[CASES_MAX][NAME_LEN];
static int ncase;

static void cases_read(const char *cases)
{
    for (const char *w = cases; *w; w += strspn(w, " ")) {
        size_t len = strcspn(w, " ");
        const char *eq = memchr(w, '=', len);
        if (!eq || eq == w || eq == w + len - 1 || ncase == CASES_MAX ||
            (size_t)(eq - w) >= NAME_LEN || len - (eq - w) > NAME_LEN)
            die_input("cases: '%.*s' is not FIGURE=CASE (at most %d of them)", (int)len, w, CASES_MAX);
        snprintf(case_figure[ncase], NAME_LEN, "%.*s", (int)(eq - w), w);
        snprintf(case_name[ncase++], NAME_LEN, "%.*s", (int)(len - (eq - w) - 1), eq + 1);
        w += len;
    }
}

static const char *case_of(const char *figure)
{
    for (int i = 0; i < ncase; i++)
        if (strcmp(case_figure[i], figure) == 0)
            return case_name[i];
    return NULL;
}

/* Whether a difference is the one a row documents (ours minus
 * published, as written there): within half a unit of its last digit, in
 * its mantissa's decimals and its exponent; "none" where it documents
 * none. */
static const char *documented(double difference, const char *doc)
{
    if (!*doc)
        return "none";
    char *end;
    double d = strtod(doc, &end);
    if (end == doc || *end)
        die_input("%s%s: documented difference '%s' is not a number", lookup_where, published_table, doc);
    const char *dot = strchr(doc, '.'), *e = strpbrk(doc, "eE");
    int decimals = dot ? (int)((e ? e : doc + strlen(doc)) - dot - 1) : 0;
    double half = 0.5 * pow(10, (e ? atoi(e + 1) : 0) - decimals);
    return fabs(difference - d) <= half ? "documented" : "undocumented";
}

/* The kinds' names, "slip solver ...": the list the report and
 * tests/check-published.sh go through. */
static const char *kind_names(void)
{
    static char names[TEXT_LEN] = "";
    if (!*names)
        for (int k = 0; k < PUBLISHED_KINDS; k++)
            append(names, " ", published_kinds[k].name);
    return names;
}

static void published_counts(void)
{
    const struct lookup_file *f = lookup_file(published_table);
    int fc = lookup_column(f, "file"), cc = lookup_column(f, "column"), rc = lookup_column(f, "row"),
        kc = lookup_column(f, "kind"), ic = lookup_column(f, "id"), cl = lookup_column(f, "class"),
        dc = lookup_column(f, "documented"), pc = lookup_column(f, "printed");
    long linear_corrected = 0;
    static const char *const classes[] = {"linear", "dynamic", "solver"};
    long class_rows[3] = {0}, class_agree[3] = {0};
    long agree = 0, sigmas = 0, sigmas_agree = 0, by_kind[PUBLISHED_KINDS] = {0};
    char differing[TEXT_LEN] = "", agreeing[TEXT_LEN] = "";
    for (long r = 0; r < f->nrow; r++) {
        char row[32];
        snprintf(row, sizeof row, "%ld", r + 1);
        const char *at = strcmp(f->rows[r][rc], "-") == 0 ? NULL : f->rows[r][rc];
        double ours = lookup_number(f->rows[r][fc], f->rows[r][cc], at);
        double pub = lookup_number(published_table, "published", row);
        double tol = lookup_number(published_table, "tolerance", row);
        int same = published_within(ours, pub, tol), sigma = strcmp(f->rows[r][cc], "#sigma") == 0;
        number(f->rows[r][ic], "ours", ours);
        number(f->rows[r][ic], "difference", ours - pub);
        words(f->rows[r][ic], "agrees", same ? "yes" : "no");
        words(f->rows[r][ic], "documented", documented(ours - pub, f->rows[r][dc]));
        char text[64];
        snprintf(text, sizeof text, "%.*f", (int)lookup_number(published_table, "digits", row) + 2, ours);
        words(f->rows[r][ic], "ours_printed", text);
        snprintf(text, sizeof text, "%+.2e", ours - pub);
        words(f->rows[r][ic], "difference_printed", text);
        agree += same;
        for (int k = 0; k < 3; k++)
            if (strcmp(f->rows[r][cl], classes[k]) == 0)
                class_rows[k]++, class_agree[k] += same;
        /* a value whose printing was garbled, read as the reading notes say */
        linear_corrected += same && *f->rows[r][pc] && strcmp(f->rows[r][cl], "linear") == 0;
        sigmas += sigma;
        sigmas_agree += sigma && same;
        if (sigma) { /* "Figures 4-5": the figures of the match's case */
            char block[TEXT_LEN] = "", numbers[2 * NAME_LEN];
            for (int i = 0; i < ncase; i++) {
                char file[TEXT_LEN];
                if (snprintf(file, sizeof file, "data/%s-match.dat", case_name[i]) < (int)sizeof file &&
                    strcmp(file, f->rows[r][fc]) == 0)
                    append(block, " ", case_figure[i]);
            }
            if (*block) {
                figure_numbers(block, numbers, sizeof numbers);
                append(same ? agreeing : differing, ", ", numbers + strcspn(numbers, " ") + 1);
            }
        }
        int kind = -1;
        for (int k = 0; k < PUBLISHED_KINDS; k++)
            if (strcmp(f->rows[r][kc], published_kinds[k].name) == 0)
                kind = k;
        if (kind < 0 && strcmp(f->rows[r][kc], "reproduced") != 0)
            die_input("%s:%ld: kind '%s' is none of reproduced, %s", published_table, r + 2, f->rows[r][kc], kind_names());
        if (kind >= 0)
            by_kind[kind] += !same;
    }
    out_result(o, "published_rows", f->nrow);
    out_result(o, "published_agree", agree);
    out_result(o, "published_differ", f->nrow - agree);
    for (int k = 0; k < PUBLISHED_KINDS; k++) {
        number("published_differ", published_kinds[k].name, by_kind[k]);
        words("kind", published_kinds[k].name, published_kinds[k].words);
    }
    out_text(o, "kinds", kind_names());
    for (int k = 0; k < 3; k++) {
        char prefix[NAME_LEN];
        snprintf(prefix, sizeof prefix, "published_%s", classes[k]);
        number(prefix, "rows", class_rows[k]);
        number(prefix, "agree", class_agree[k]);
    }
    out_result(o, "published_linear_corrected", linear_corrected);
    out_result(o, "sigmas", sigmas);
    out_result(o, "sigmas_agree", sigmas_agree);
    out_result(o, "sigmas_differ", sigmas - sigmas_agree);
    out_text(o, "sigmas_differing", *differing ? differing : "none");
    out_text(o, "sigmas_agreeing", *agreeing ? agreeing : "none");
}

/* The readings of each case with a published sigma: READING_fits, yes or
 * no, for the case's run (CASE_fits), each reading (data/CASE-reading-R-
 * match.dat: CASE-reading-R_fits) and the natural detuning
 * (CASE_natural_fits), and CASE_fitting, the list of those that fit. */
/* Which cases each reading fits, across the cases: a reading (the run's
 * model, MODEL-N, or the natural detuning) and the cases it fits, one bit
 * each. */
enum { KEYS_MAX = 256, FIT_CASES_MAX = 63 /* the bits of fit_cases, less one */ };
static char fit_key[KEYS_MAX][NAME_LEN];
static unsigned long fit_cases[KEYS_MAX];
static int nkeys;

static void fits_across(const char *key, int case_bit, int fits)
{
    int k = 0;
    while (k < nkeys && strcmp(fit_key[k], key) != 0)
        k++;
    if (k == nkeys) {
        if (nkeys == KEYS_MAX || strlen(key) >= NAME_LEN)
            die_input("more than %d readings, or a name too long", KEYS_MAX);
        snprintf(fit_key[nkeys++], NAME_LEN, "%s", key);
    }
    if (fits)
        fit_cases[k] |= 1ul << case_bit;
}

/* The readings that fit the published sigma of every case, or "No one
 * reading fits" them all (the list per case is above it on the page). */
static void readings_across(int ncases)
{
    char all[TEXT_LEN] = "", text[2 * TEXT_LEN];
    unsigned long every = ncases ? (1ul << ncases) - 1 : 0;
    for (int k = 0; k < nkeys; k++)
        if (every && fit_cases[k] == every)
            append(all, ", ", fit_key[k]);
    if (*all)
        snprintf(text, sizeof text, "%s %s the published $\\sigma$ of every case.", all, strchr(all, ',') ? "fit" : "fits");
    else
        snprintf(text, sizeof text, "No one reading fits the published $\\sigma$ of every case.");
    out_text(o, "readings_across", text);
}

static void readings(const char *matches)
{
    int npublished = 0;
    for (int k = 0; k < ncase; k++) {
        const char *c = case_name[k];
        double pub, tol;
        int seen = 0;
        for (int j = 0; j < k; j++)
            seen |= strcmp(case_name[j], c) == 0;
        if (seen || !published_sigma(c, &pub, &tol))
            continue;
        char fitting[TEXT_LEN] = "", fitting_largest[TEXT_LEN] = "", prefix[TEXT_LEN], name[TEXT_LEN];
        long largest = 0; /* the readings' largest mode count, MODEL-N */
        const char *run = case_file(c, "numerical");
        const char *model = lookup(run, "@model", NULL);
        char key[NAME_LEN];
        if (strcmp(model, "nm") == 0)
            snprintf(key, sizeof key, "`nm-%s`", lookup(run, "@modes", NULL));
        else
            snprintf(key, sizeof key, "`%s`", model);
        snprintf(name, sizeof name, "the figures' run %s", key);
        int fits = published_within(lookup_number(case_file(c, "match"), "#sigma", NULL), pub, tol);
        if (fits)
            append(fitting, "; ", name);
        if (npublished == FIT_CASES_MAX)
            die_input("more than %d cases with a published sigma", FIT_CASES_MAX);
        fits_across(key, npublished, fits);
        words(c, "fits", fits ? "yes" : "no");
        if (snprintf(prefix, sizeof prefix, "data/%s-reading-", c) >= (int)sizeof prefix)
            die_input("case name '%s' too long", c);
        /* the case's readings, data/CASE-reading-R-match.dat, and their mode
         * counts (R = MODEL-N; 0 for a reading of no N) */
        enum { READINGS_MAX = 256 };
        char *reading[READINGS_MAX];
        long modes[READINGS_MAX];
        int nr = 0;
        char *list = xstrdup(matches ? matches : ""), *save;
        for (char *m = strtok_r(list, " ", &save); m; m = strtok_r(NULL, " ", &save)) {
            size_t np = strlen(prefix), nm = strlen(m), ns = strlen("-match.dat");
            if (strncmp(m, prefix, np) != 0 || nm <= np + ns || strcmp(m + nm - ns, "-match.dat") != 0)
                continue;
            if (nr == READINGS_MAX)
                die_input("more than %d readings of case %s", READINGS_MAX, c);
            const char *dash = m + nm - ns;
            while (dash > m + np && dash[-1] != '-')
                dash--;
            modes[nr] = dash > m + np ? atol(dash) : 0;
            largest = modes[nr] > largest ? modes[nr] : largest;
            reading[nr++] = m;
        }
        for (int i = 0; i < nr; i++) {
            const char *m = reading[i];
            size_t np = strlen(prefix), nm = strlen(m), ns = strlen("-match.dat");
            fits = published_within(lookup_number(m, "#sigma", NULL), pub, tol);
            snprintf(name, sizeof name, "%.*s", (int)(nm - ns - strlen("data/")), m + strlen("data/"));
            words(name, "fits", fits ? "yes" : "no");
            snprintf(name, sizeof name, "`%.*s`", (int)(nm - ns - np), m + np);
            fits_across(name, npublished, fits);
            if (fits) {
                append(fitting, "; ", name);
                if (modes[i] == largest)
                    append(fitting_largest, "; ", name);
            }
        }
        free(list);
        double natural = natural_detuning(c);
        number(c, "natural", natural);
        fits = published_within(natural, pub, tol);
        fits_across("the natural detuning", npublished++, fits);
        words(c, "natural_fits", fits ? "yes" : "no");
        char models[TEXT_LEN]; /* the run and the readings that fit */
        snprintf(models, sizeof models, "%s", fitting);
        if (fits)
            append(fitting, "; ", "the natural detuning");
        /* the sentence: which fit, of the run and readings, of the natural
         * detuning, and at the most modes */
        char sentence[3 * TEXT_LEN];
        int several = strstr(models, "; ") != NULL, several_largest = strstr(fitting_largest, "; ") != NULL;
        prose_list(fitting), prose_list(fitting_largest), prose_list(models);
        if (!*models)
            snprintf(sentence, sizeof sentence, "%s", fits ? "the run's natural detuning fits the printed value and no model does" : "no model fits the printed value");
        else
            snprintf(sentence, sizeof sentence, "%.1000s %s the printed value%s, and at %ld modes %.1000s%s", models, several ? "fit" : "fits",
                     fits ? ", as does the run's natural detuning" : "", largest, *fitting_largest ? fitting_largest : "none does",
                     !*fitting_largest ? "" : several_largest ? " do" : " does");
        words(c, "fitting_sentence", sentence);
        words(c, "fitting", *fitting ? fitting : "none of them");
        number(c, "largest_modes", largest);
        words(c, "fitting_largest", *fitting_largest ? fitting_largest : "none of them");
    }
    readings_across(npublished);
}

/* Where xi2 of a sigma sweep steps (Figure 7(b)): for each mass, the
 * sigma of its largest change between neighbouring rows, and whether it
 * lies within one step of sigma = -2 nu2 p10, where the factor
 * 2 nu2 p10 + sigma of eq. (28) vanishes and the two roots it scales pass
 * through zero together, so that the sorted roots change names. */
static void root_steps(const char *path)
{
    struct sweep s = sweep_blocks(path);
    long n;
    double *x = sweep_numbers(path, "sigma", &n), *x2 = sweep_numbers(path, "xi2", &n),
           *nu2 = sweep_numbers(path, "nu2", &n), p10 = lookup_number(path, "@p10", NULL);
    long at_factor = 0;
    for (long b = 0; b < s.nblock; b++) {
        long top = -1;
        for (long i = s.start[b]; i + 1 < s.start[b + 1]; i++)
            if (top < 0 || fabs(x2[i + 1] - x2[i]) > fabs(x2[top + 1] - x2[top]))
                top = i;
        if (top < 0)
            die_input("%s: a mass with fewer than two rows", path);
        double at = (x[top] + x[top + 1]) / 2, factor = -2 * nu2[top] * p10;
        at_factor += fabs(at - factor) <= fabs(x[top + 1] - x[top]);
        if (b == 0)
            number("root_steps", "sigma_first", at);
        if (b == s.nblock - 1)
            number("root_steps", "sigma_last", at);
    }
    number("root_steps", "masses", s.nblock);
    number("root_steps", "at_factor", at_factor);
    free(x), free(x2), free(nu2), free(s.start);
}

/* Table 3: |FEM - exact| of each frequency of each file (STEM_gap_N, the
 * file's name without its directory and .dat), the largest over all of
 * them, and over the fundamentals alone. */
static void table3(const char *files)
{
    char *list = xstrdup(files), *save;
    double all = 0, first = 0;
    for (char *f = strtok_r(list, " ", &save); f; f = strtok_r(NULL, " ", &save)) {
        long n, k;
        double *fem = lookup_numbers(f, "fem", &n), *exact = lookup_numbers(f, "exact", &k);
        const char *base = strrchr(f, '/') ? strrchr(f, '/') + 1 : f;
        size_t len = strlen(base) > 4 && strcmp(base + strlen(base) - 4, ".dat") == 0 ? strlen(base) - 4 : strlen(base);
        for (long i = 0; i < n; i++) {
            char name[NAME_LEN], prefix[NAME_LEN];
            snprintf(prefix, sizeof prefix, "%.*s", (int)len, base);
            snprintf(name, sizeof name, "gap_%ld", i + 1);
            number(prefix, name, fabs(fem[i] - exact[i]));
            all = fmax(all, fabs(fem[i] - exact[i]));
        }
        first = fmax(first, fabs(fem[0] - exact[0]));
        free(fem), free(exact);
    }
    free(list);
    out_result(o, "table3_fem_exact_max", all);
    out_result(o, "table3_fem_exact_fundamental", first);
}

/* The settings' fractions as the text states them, in percent. */
static void settings(const char *file)
{
    static const char *const fractions[] = {"atlas_close", "atlas_far"};
    for (size_t i = 0; i < sizeof fractions / sizeof *fractions; i++) {
        char key[NAME_LEN];
        snprintf(key, sizeof key, "#%s", fractions[i]);
        number(fractions[i], "percent", 100 * lookup_number(file, key, NULL));
    }
}

/* Each claim of the table decided, each figure's outcome and headline,
 * and the counts. */
static void claims_decide(const char *claims)
{
    const struct lookup_file *t = lookup_file(claims);
    int figures_col = lookup_column(t, "figures"), claim_col = lookup_column(t, "claim"),
        subject_col = lookup_column(t, "subject"), rule_col = lookup_column(t, "rule"),
        input_col = lookup_column(t, "input"), window_col = -1; /* window: an optional column */
    for (int c = 0; c < t->ncol; c++)
        if (strcmp(t->names[c], "window") == 0)
            window_col = c;
    if (t->nrow > CLAIMS_MAX)
        die_input("%s: more than %d claims", claims, CLAIMS_MAX);
    long counts[3] = {0}; /* reproduced, differs, not checked */
    char differing[TEXT_LEN] = "", others[TEXT_LEN] = "", other_figures[CLAIMS_MAX][NAME_LEN];
    const char *other_subject[CLAIMS_MAX];
    int nothers = 0, others_cut = 0; /* a list too long for a sentence is counted instead */
    for (long r = 0; r < t->nrow; r++) {
        char **row = t->rows[r], block[NAME_LEN], prefix[2 * NAME_LEN];
        snprintf(lookup_where, sizeof lookup_where, "%s:%ld: ", claims, r + 2);
        snprintf(block, sizeof block, "%.*s", (int)strcspn(row[figures_col], " "), row[figures_col]);
        snprintf(prefix, sizeof prefix, "%s_%s", block, row[claim_col]);
        for (long q = 0; q < r; q++)
            if (strncmp(t->rows[q][figures_col], block, strlen(block)) == 0 &&
                strchr(" ", t->rows[q][figures_col][strlen(block)]) &&
                strcmp(t->rows[q][claim_col], row[claim_col]) == 0)
                die_input("%sclaim %s of %s is listed twice", lookup_where, row[claim_col], block);
        window.on = 0;
        if (window_col >= 0 && strcmp(row[window_col], "-") != 0) {
            char extra;
            if (sscanf(row[window_col], "%63s %lf %lf %c", window.column, &window.lo, &window.hi, &extra) != 3 ||
                !(window.lo < window.hi))
                die_input("%swindow '%s' is not COLUMN LO HI with LO < HI, or -", lookup_where, row[window_col]);
            if (strcmp(row[input_col], "CASE") == 0)
                die_input("%sa window is a sweep's rows, and a case's rule has none", lookup_where);
            window.on = 1;
        }
        /* "FILE ALSO": decided on FILE, and again on ALSO, the same sweep
         * at exact tuning, where the sigma of FILE is a choice of ours */
        char input[TEXT_LEN], *also = NULL;
        snprintf(input, sizeof input, "%s", row[input_col]);
        if (rule_files(row[rule_col]) != 2 && (also = strchr(input, ' ')) != NULL)
            *also++ = 0;
        struct outcome res = decide(prefix, row[rule_col], input, case_of(block));
        if (also) {
            char also_prefix[3 * NAME_LEN], own[TEXT_LEN];
            snprintf(own, sizeof own, "%s", qualifier);
            snprintf(also_prefix, sizeof also_prefix, "%s_also", prefix);
            if (strchr(also, ' ') || !res.checked)
                die_input("%sinput '%s' is not FILE or FILE ALSO, for a checked rule", lookup_where, row[input_col]);
            struct outcome there = decide(also_prefix, row[rule_col], also, case_of(block));
            const char *again = outcome_word(there);
            number(also_prefix, "value", there.value);
            double sigma = lookup_number(also, "@sigma", NULL);
            number(prefix, "also_sigma", sigma);
            words(prefix, "also_outcome", again);
            int same = strcmp(again, outcome_word(res)) == 0;
            snprintf(qualifier, sizeof qualifier, "%.900s%s%s%s at $\\sigma$ = %g%s", own, *own ? ", " : "",
                     same ? "and" : "but ", same ? "" : again, sigma, same ? " too" : "");
        }
        window.on = 0;
        const char *word = outcome_word(res);
        words(prefix, "outcome", word);
        if (res.checked) {
            number(prefix, "value", res.value);
            number(prefix, "threshold", res.threshold);
            words(prefix, "test", res.above ? "above" : "at most");
            /* an outcome a twentieth of its threshold away would be the
             * other: the headline says so, and by how much */
            double off = res.threshold > 0 ? fabs(res.value / res.threshold - 1) : INFINITY;
            if (!res.undecided && off < MARGINAL) {
                char near[NAME_LEN];
                snprintf(near, sizeof near, "marginal, %.2g%% from its threshold", 100 * off);
                words(prefix, "marginal", "yes");
                append(qualifier, ", ", near);
            }
        }
        int k = !res.checked || res.undecided ? 2 : word[0] == 'd';
        counts[k]++;
        /* the differing claims besides sigma and the exchange at it, which
         * the abstract explains case by case */
        if (k == 1 && strcmp(row[rule_col], "sigma") != 0 && strcmp(row[rule_col], "exchange") != 0) {
            char where[NAME_LEN];
            figure_numbers(row[figures_col], where, sizeof where);
            int j = 0; /* one entry a subject: "the fall in Figures 12 and 13" */
            while (j < nothers && strcmp(other_subject[j], row[subject_col]) != 0)
                j++;
            if (j == nothers)
                other_subject[nothers++] = row[subject_col], *other_figures[j] = 0;
            size_t used = strlen(other_figures[j]);
            snprintf(other_figures[j] + used, NAME_LEN - used, "%s%s", used ? " and " : "", where + strcspn(where, " ") + 1);
        }
        char text[TEXT_LEN];
        snprintf(text, sizeof text, "%s %s%s%s", row[subject_col], word, *qualifier ? ", " : "", qualifier);
        char copy[TEXT_LEN];
        snprintf(copy, sizeof copy, "%s", row[figures_col]);
        for (char *f = strtok(copy, " "); f; f = strtok(NULL, " ")) {
            struct figure *fig = figure_named(f);
            if (k == 2)
                fig->unchecked++;
            if (k == 2 && !*qualifier) /* a claim not checked for a reason the headline names is listed */
                fig->unlisted++;
            else {
                append(fig->headline, "; ", text);
                if (k < 2)
                    *(k ? &fig->differs : &fig->reproduced) += 1;
            }
        }
    }
    snprintf(lookup_where, sizeof lookup_where, "%s", "");
    long figures[4] = {0}; /* reproduced, differs, partly checked, not checked */
    /* the figures with a claim that differs, their numbers in runs: "2-6, 12" */
    for (int i = 0, run = 0; i < nfigs; i++) {
        int n = atoi(figs[i].name + strcspn(figs[i].name, "0123456789"));
        int next = i + 1 < nfigs ? atoi(figs[i + 1].name + strcspn(figs[i + 1].name, "0123456789")) : -1;
        if (!figs[i].differs)
            continue;
        char number[NAME_LEN];
        int continues = next == n + 1 && figs[i + 1].differs;
        if (!run)
            snprintf(number, sizeof number, "%d", n), append(differing, ", ", number);
        else if (!continues) {
            snprintf(number, sizeof number, "-%d", n);
            size_t len = strlen(differing);
            snprintf(differing + len, TEXT_LEN - len, "%s", number);
        }
        run = continues;
    }
    for (int i = 0; i < nfigs; i++) {
        struct figure *f = &figs[i];
        int k = f->differs ? 1 : !f->reproduced ? 3 : f->unchecked ? 2 : 0;
        static const char *const word_of[] = {"reproduced", "differs", "partly checked", "not checked"};
        const char *word = word_of[k];
        figures[k]++;
        if (f->unlisted && !*f->headline)
            snprintf(f->headline, TEXT_LEN, "no claim checked by a number");
        else if (f->unlisted) {
            char more[NAME_LEN];
            snprintf(more, sizeof more, "%d more claim%s not checked by a number", f->unlisted, f->unlisted > 1 ? "s" : "");
            append(f->headline, "; ", more);
        }
        words(f->name, "outcome", word);
        f->headline[0] = (char)toupper((unsigned char)f->headline[0]); /* it opens a sentence */
        words(f->name, "headline", f->headline);
    }
    static const char *const names[] = {"reproduced", "differ", "partly", "unchecked"};
    out_result(o, "claims", t->nrow);
    out_result(o, "figures", nfigs);
    for (int k = 0; k < 4; k++)
        number("figures", names[k], figures[k]);
    for (int k = 0; k < 3; k++)
        number("claims", names[k == 2 ? 3 : k], counts[k]);
    out_text(o, "differing", *differing ? differing : "none");
    char sentence[TEXT_LEN + 64];
    for (int j = 0; j < nothers; j++) {
        char claim[2 * TEXT_LEN];
        snprintf(claim, sizeof claim, "%.900s in %s %.200s", other_subject[j],
                 strpbrk(other_figures[j], "- ") ? "Figures" : "Figure", other_figures[j]);
        if (strlen(others) + strlen(claim) + 2 < TEXT_LEN)
            append(others, "; ", claim);
        else
            others_cut = 1;
    }
    if (others_cut)
        snprintf(sentence, sizeof sentence, "%d other claims differ, each under its figure.", nothers);
    else
        snprintf(sentence, sizeof sentence, *others ? "The other claims that differ: %s." : "No other claim differs.%s", others);
    out_text(o, "differing_others", sentence);
}

int main(int argc, char **argv)
{
    struct cli cli = {0};
    cli_parse(argc, argv, synopsis, use, sizeof use / sizeof use[0], &cli);
    struct params *p = cli.par;
    published_table = par_word(p, "published");
    if (par_has(p, "cases"))
        cases_read(par_word(p, "cases"));
    o = out_open(cli.output);
    out_begin(o, "report-facts", p);
    /* the bounds its rules hold the roots to, which a figure draws */
    out_result(o, "roots_meet", ROOTS_MEET);
    out_result(o, "small_detuning", SMALL_DETUNING);
    if (strcmp(par_word(p, "claims"), "none") != 0)
        claims_decide(par_word(p, "claims"));
    if (strcmp(par_word(p, "count_published"), "yes") == 0)
        published_counts();
    readings(par_has(p, "reading_matches") ? par_word(p, "reading_matches") : NULL);
    if (par_has(p, "table3_files"))
        table3(par_word(p, "table3_files"));
    if (par_has(p, "settings_file"))
        settings(par_word(p, "settings_file"));
    if (par_has(p, "root_steps_file"))
        root_steps(par_word(p, "root_steps_file"));
    out_close(o);
    params_free(p);
    return 0;
}
