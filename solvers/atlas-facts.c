/* atlas-facts: what one family of the numerical atlas shows, decided from
 * its table (bin/atlas-collect), for the atlas report.
 *
 * Each point of the family's first model (NM1 in the paper's atlas) was
 * run, certified and compared with PM1 (Algorithm 3.1, eq. 40's tau_b):
 * r = (tau - tau_PM1) / tau_PM1.  A point is in the near band where
 * |r| < atlas_close, in the middle one where |r| < atlas_far, and far
 * beyond (data/settings.dat: make's ATLAS_CLOSE, ATLAS_FAR); or it had no
 * beat within its run (measured != 1), or was not computed (computed !=
 * 1).  Written, as result lines and texts for bin/datum:
 *
 *   points, near, middle, far, nobeat, missing, certified, measured: the
 *       counts of the report's summary table;
 *   masses, models: the family's, blank-separated, for its figure;
 *   start: where the family's energy starts, "beam" where p20 > p10 (its
 *       parameter file's, eq. 19's amplitudes), else "mass";
 *   finding_1 .. finding_K (findings = K): the bullets of what the family
 *       shows: the counts in words; per mass, the runs of neighbouring
 *       grid points within each band and the largest difference; the
 *       points that missed the certificate at the atlas's own rtol (the
 *       largest of the table) and were made again tighter
 *       (data/certified.sh); and the uncertified points, with how far
 *       their period moved under the certificate and whether that move
 *       could carry them across a band's edge.
 * With family_facts= (the files written so, blank-separated) instead of in=,
 * the sums of the counts over the families, and their model, which must
 * be one; and the atlas's name, where atlas_name= gives it.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/alloc.h"
#include "core/cli.h"
#include "core/err.h"
#include "core/lookup.h"
#include "core/out.h"

static const struct par_use use[] = {
    {"in", PAR_OPTIONAL},
    {"family_facts", PAR_OPTIONAL},
    {"atlas_name", PAR_OPTIONAL},
    {"settings_file", "data/settings.dat"},
};
/* what it reads of the family's own parameter file */
static const struct par_use family_use[] = {{"p10", PAR_REQUIRED}, {"p20", PAR_REQUIRED}};

static const char synopsis[] =
    "Decides what one family table of the numerical atlas shows (in=): its\n"
    "points by band of |tau - tau_PM1| / tau_PM1, those without a beat or\n"
    "not computed, the certified ones, and the findings in words; or\n"
    "(family_facts=, the facts it wrote for each family) the atlas's counts.";

enum { TEXT_LEN = 1024, FINDINGS_MAX = 64 };
static struct out *o;
static int nfinding;

static void finding(const char *text)
{
    char key[32];
    if (++nfinding > FINDINGS_MAX)
        die_input("more than %d findings", FINDINGS_MAX);
    snprintf(key, sizeof key, "finding_%d", nfinding);
    out_text(o, key, text);
}

static void append(char *to, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void append(char *to, const char *fmt, ...)
{
    size_t n = strlen(to);
    va_list ap;
    va_start(ap, fmt);
    int k = vsnprintf(to + n, TEXT_LEN - n, fmt, ap);
    va_end(ap);
    if (k >= (int)(TEXT_LEN - n))
        die_input("a finding longer than %d characters", TEXT_LEN - 1);
}

static const char *pct(double v)
{
    static char s[4][32];
    static int next;
    char *p = s[next++ % 4];
    snprintf(p, 32, "%g%%", 100 * v);
    return p;
}

/* "at se from 0.2 to 0.5, se = 0.8" or "nowhere": the runs of rows from
 * .. to (one mass, in grid order) whose |r| lies below band. */
static void runs(char *out, const char *x, const double *xs, const double *r, const int *measured, long from,
                 long to, double band)
{
    char text[TEXT_LEN] = "";
    long first = -1;
    for (long i = from; i <= to; i++) {
        int ok = measured[i] && fabs(r[i]) < band;
        if (ok && first < 0)
            first = i;
        if (first >= 0 && (!ok || i == to)) {
            long last = ok ? i : i - 1;
            if (*text)
                append(text, ", ");
            if (last == first)
                append(text, "%s = %.3g", x, xs[first]);
            else
                append(text, "%s from %.3g to %.3g", x, xs[first], xs[last]);
            first = -1;
        }
    }
    snprintf(out, TEXT_LEN, *text ? "at %s" : "nowhere", text);
}

/* The counts summed over the families' facts files, for the report. */
static void sum(const char *families)
{
    static const char *const counts[] = {"points", "near", "middle", "far", "nobeat", "missing", "measured", "certified"};
    enum { COUNTS = sizeof counts / sizeof counts[0] };
    double total[COUNTS] = {0};
    char model[64] = "", *list = xstrdup(families), *save;
    int nfamilies = 0;
    for (char *f = strtok_r(list, " ", &save); f; f = strtok_r(NULL, " ", &save), nfamilies++) {
        for (int k = 0; k < COUNTS; k++) {
            char key[32];
            snprintf(key, sizeof key, "#%s", counts[k]);
            total[k] += lookup_number(f, key, NULL);
        }
        const char *m = lookup(f, "@model", NULL);
        if (*model && strcmp(model, m) != 0)
            die_input("%s: model '%s', where the other families have '%s'", f, m, model);
        snprintf(model, sizeof model, "%s", m);
        if (nfamilies == 0) {
            out_result(o, "near_percent", lookup_number(f, "#near_percent", NULL));
            out_result(o, "far_percent", lookup_number(f, "#far_percent", NULL));
        }
    }
    free(list);
    if (!nfamilies)
        die_input("family_facts: no facts file given");
    out_result(o, "families", nfamilies);
    for (int k = 0; k < COUNTS; k++)
        out_result(o, counts[k], total[k]);
    out_text(o, "model", model);
}

int main(int argc, char **argv)
{
    struct cli cli = {0};
    cli_parse(argc, argv, synopsis, use, sizeof use / sizeof use[0], &cli);
    struct params *p = cli.par;
    if (par_has(p, "in") == par_has(p, "family_facts"))
        par_die(p, "in", "give either in= (a family's table) or family_facts= (their facts files)");
    if (par_has(p, "family_facts")) {
        o = out_open(cli.output);
        out_begin(o, "atlas-facts", p);
        sum(par_word(p, "family_facts"));
        if (par_has(p, "atlas_name"))
            out_text(o, "atlas", par_word(p, "atlas_name"));
        out_close(o);
        params_free(p);
        return 0;
    }
    const char *in = par_word(p, "in"), *settings = par_word(p, "settings_file");
    double near = lookup_number(settings, "#atlas_close", NULL), far = lookup_number(settings, "#atlas_far", NULL);
    char x[64], name[64], family_file[1024];
    snprintf(x, sizeof x, "%s", lookup(in, "@sweep", NULL));
    /* the swept variable as the findings write it, in maths */
    const char *xname = strcmp(x, "se") == 0 ? "$s_e$" : strcmp(x, "sigma") == 0 ? "$\\sigma$" : x;
    snprintf(family_file, sizeof family_file, "%s", lookup(in, "@family_file", NULL));
    struct params *fp = params_read(family_use, 2, family_file, 0, NULL);
    double p10 = par_real(fp, "p10"), p20 = par_real(fp, "p20");
    params_free(fp);
    /* the first model's name, the first of the atlas's `models` */
    snprintf(name, sizeof name, "%s", lookup(in, "@models", NULL));
    name[strcspn(name, ", ")] = 0;
    long n;
    double *m = lookup_numbers(in, "m", &n), *xs = lookup_numbers(in, x, &n), *model = lookup_numbers(in, "model", &n),
           *computed = lookup_numbers(in, "computed", &n), *beat = lookup_numbers_gaps(in, "measured", &n),
           *cert = lookup_numbers_gaps(in, "certified", &n), *tau = lookup_numbers_gaps(in, "tau", &n),
           *r = lookup_numbers_gaps(in, "tau_relative", &n), *change = lookup_numbers_gaps(in, "tau_change", &n),
           *rtol = lookup_numbers_gaps(in, "rtol", &n);

    /* the first model's rows, in the table's order: masses in blocks */
    long *row = xmalloc(n * sizeof *row), k = 0;
    for (long i = 0; i < n; i++)
        if (model[i] == 1)
            row[k++] = i;
    double *M = xmalloc(k * sizeof *M), *X = xmalloc(k * sizeof *X), *R = xmalloc(k * sizeof *R);
    int *ok = xmalloc(k * sizeof *ok);
    long points = k, missing = 0, nobeat = 0, measured = 0, certified = 0, band[3] = {0};
    long refined = 0, refined_certified = 0, uncertified = 0;
    double base = 0, finest = INFINITY, moved_lo = INFINITY, moved_hi = 0;
    char crossing[TEXT_LEN] = "";
    for (long j = 0; j < k; j++) {
        long i = row[j];
        M[j] = m[i], X[j] = xs[i], R[j] = r[i];
        ok[j] = computed[i] == 1 && beat[i] == 1;
        if (computed[i] == 1 && !isnan(rtol[i]))
            base = fmax(base, rtol[i]);
    }
    for (long j = 0; j < k; j++) {
        long i = row[j];
        if (computed[i] != 1) {
            missing++;
            continue;
        }
        if (!isnan(rtol[i]) && rtol[i] < base) {
            refined++, refined_certified += cert[i] == 1;
            finest = fmin(finest, rtol[i]);
        }
        if (beat[i] != 1) {
            nobeat++;
            continue;
        }
        measured++;
        band[fabs(r[i]) < near ? 0 : fabs(r[i]) < far ? 1 : 2]++;
        if (cert[i] == 1) {
            certified++;
            continue;
        }
        double moved = change[i] / tau[i];
        uncertified++;
        moved_lo = fmin(moved_lo, moved), moved_hi = fmax(moved_hi, moved);
        if (fabs(fabs(r[i]) - near) < moved || fabs(fabs(r[i]) - far) < moved) {
            if (*crossing)
                append(crossing, "; ");
            append(crossing, "m = %.3g, %s = %.3g", m[i], xname, xs[i]);
        }
    }

    o = out_open(cli.output);
    out_begin(o, "atlas-facts", p);
    out_result(o, "points", points);
    out_result(o, "near", band[0]);
    out_result(o, "middle", band[1]);
    out_result(o, "far", band[2]);
    out_result(o, "nobeat", nobeat);
    out_result(o, "missing", missing);
    out_result(o, "measured", measured);
    out_result(o, "certified", certified);
    out_result(o, "near_percent", 100 * near);
    out_result(o, "far_percent", 100 * far);
    out_text(o, "model", name);
    /* the masses and models, blank-separated, for the family's figure */
    char list[TEXT_LEN] = "";
    for (long j = 0; j < k; j++)
        if (j == 0 || M[j] != M[j - 1])
            append(list, "%s%.15g", *list ? " " : "", M[j]);
    out_text(o, "masses", list);
    *list = 0;
    for (const char *w = lookup(in, "@models", NULL); *w; w += strspn(w, ", ")) {
        size_t len = strcspn(w, ", ");
        append(list, "%s%.*s", *list ? " " : "", (int)len, w);
        w += len;
    }
    out_text(o, "models", list);
    out_text(o, "sweep", x);
    out_text(o, "family_file", family_file);
    out_result(o, "p10", p10);
    out_result(o, "p20", p20);
    out_text(o, "start", p20 > p10 ? "beam" : "mass");

    char text[TEXT_LEN] = "";
    append(text, "Of %ld points of %s with a measured beat, PM1's beat period is within %s of %s's at %ld, "
           "within %s-%s at %ld and further at %ld", measured, name, pct(near), name, band[0], pct(near), pct(far), band[1],
           band[2]);
    if (nobeat)
        append(text, "; %ld more had no beat within their run", nobeat);
    if (missing)
        append(text, "; %ld %s not computed", missing, missing > 1 ? "were" : "was");
    append(text, ".");
    finding(text);
    for (long from = 0; from < k;) {
        long to = from;
        while (to + 1 < k && M[to + 1] == M[from])
            to++;
        char a[TEXT_LEN], b[TEXT_LEN];
        runs(a, xname, X, R, ok, from, to, near);
        runs(b, xname, X, R, ok, from, to, far);
        *text = 0;
        append(text, "m = %.3g: within %s %s; within %s %s", M[from], pct(near), a, pct(far), b);
        long worst = -1, without = 0;
        for (long j = from; j <= to; j++) {
            if (ok[j] && (worst < 0 || fabs(R[j]) > fabs(R[worst])))
                worst = j;
            without += computed[row[j]] == 1 && beat[row[j]] != 1;
        }
        if (worst >= 0)
            append(text, ". Largest difference %+.1f%%, %s's period %s, at %s = %.3g", 100 * R[worst], name,
                   R[worst] > 0 ? "longer" : "shorter", xname, X[worst]);
        if (without)
            append(text, "; %ld point%s without a beat", without, without > 1 ? "s" : "");
        append(text, ".");
        finding(text);
        from = to + 1;
    }
    *text = 0;
    if (refined)
        append(text, "%ld point%s missed the certificate at rtol %.3g and %s made again at tighter tolerances, "
               "down to rtol %.3g: %ld of them %s then certified.", refined, refined > 1 ? "s" : "", base,
               refined > 1 ? "were" : "was", finest, refined_certified, refined_certified == 1 ? "was" : "were");
    else if (base > 0)
        append(text, "Every computed point was certified at the atlas's own rtol %.3g, with no refinement.", base);
    if (*text)
        finding(text);
    if (uncertified) {
        *text = 0;
        append(text, "%ld measured point%s not certified: %s period moved by %.2g to %.2g of itself under "
               "the certificate", uncertified, uncertified > 1 ? "s are" : " is", uncertified > 1 ? "their" : "its",
               moved_lo, moved_hi);
        if (*crossing)
            append(text, "; within that change of a band's edge, so that their band is uncertain: %s.", crossing);
        else
            append(text, "; none is within that change of a band's edge, so every band above stands.");
        finding(text);
    }
    out_result(o, "findings", nfinding);
    out_close(o);
    free(m), free(xs), free(model), free(computed), free(beat), free(cert), free(tau), free(r), free(change);
    free(rtol), free(row), free(M), free(X), free(R), free(ok);
    params_free(p);
    return 0;
}
