/* continuum-facts: every decision the report states on the continuum
 * study, computed from its tables (bin/continuum-limit:
 * data/continuum/CASE-MODEL.dat, and CASE-MODEL-static.dat for the runs
 * with the static correction).
 *
 * For each case of `study_cases` and model of `study_models`:
 *
 *   fits     the published sigma (tests/published.tsv) lies within its
 *            printed tolerance plus the estimate's error of the estimate
 *            of the matched sigma (eqs. 39-40), its limit or, where its
 *            extrapolation is not in its asymptotic range, its last value
 *            with the larger of its last two changes: yes or no (": not
 *            a limit" after the last value); "none published"; and
 *            "another detuning" for a case whose paper run is eq. (9):
 *            the N-mode runs keep its omega, twice the one-mode omega_1,
 *            so their sigma is not the paper's.  Beside it, how many
 *            printed tolerances the estimate lies from the published
 *            sigma.
 *   near     the beat period at the paper's mode count against the
 *            limit, as bin/continuum-limit decides it (within, not
 *            within, undecided, no limit), or "one-mode run" there.
 *   agrees   (a case of `static_cases`) the static correction's estimate
 *            meets the modes' limit of the beat period within the sum of
 *            the two errors: yes or no, or "no limit" where the modes
 *            have none; the two estimates' distance and the sum of their
 *            errors in percent of the limit beside it, how tight the
 *            check was.
 *
 * and the texts the report gives for them: each table cell that depends
 * on a decision, each case's verdict against the limits, and the summary
 * of the second discretisation's checks (second: "passes" where it agrees
 * on two cases at least and disagrees nowhere, else "unchecked").
 * Output: "# result NAME = NUMBER" and "# NAME: TEXT" lines, for bin/datum.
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
#include "core/published.h"

static const struct par_use use[] = {
    {"study_cases", PAR_REQUIRED},
    {"study_models", "nm lagrangian arclength"},
    {"static_cases", PAR_OPTIONAL},
    {"published", "tests/published.tsv"},
};

static const char synopsis[] =
    "Decides what the report states on the continuum study: whether each\n"
    "published sigma fits a model's limit, how near the paper's mode count\n"
    "is to it, whether the static correction meets the modes' limits, and\n"
    "the texts of those verdicts, as result lines for bin/datum.";

enum { NAME_LEN = 128, TEXT_LEN = 1024, ITEMS_MAX = 16 };
static struct out *o;

/* The models' names in the prose, the one place they are listed. */
static const char *model_name(const char *m)
{
    static const char *const names[][2] = {
        {"nm", "eqs. 3-4 as printed"},
        {"lagrangian", "the Lagrangian completion"},
        {"arclength", "the arclength completion"},
    };
    for (size_t i = 0; i < sizeof names / sizeof *names; i++)
        if (strcmp(names[i][0], m) == 0)
            return names[i][1];
    return m;
}

static const char *path_of(const char *kind, const char *c, const char *m, const char *suffix)
{
    static char path[4][TEXT_LEN];
    static int next;
    char *p = path[next++ % 4];
    if (snprintf(p, TEXT_LEN, "data/%s%s%s%s%s.dat", kind, c, m ? "-" : "", m ? m : "", suffix) >= TEXT_LEN)
        die_input("case name '%s' too long", c);
    return p;
}

/* "# CASE_MODEL_NAME: TEXT" (CASE_NAME without a model). */
static void words(const char *c, const char *m, const char *name, const char *text)
{
    char key[3 * NAME_LEN];
    snprintf(key, sizeof key, "%s%s%s_%s", c, m ? "_" : "", m ? m : "", name);
    out_text(o, key, text);
}

static void number(const char *c, const char *m, const char *name, double x)
{
    char key[3 * NAME_LEN];
    snprintf(key, sizeof key, "%s%s%s_%s", c, m ? "_" : "", m ? m : "", name);
    out_result(o, key, x);
}

/* A list in prose, "a, b and c", of n items. */
static void join(char *out, size_t size, const char items[][TEXT_LEN], int n)
{
    *out = 0;
    for (int i = 0; i < n; i++) {
        size_t len = strlen(out);
        const char *sep = i == 0 ? "" : i == n - 1 ? " and " : ", ";
        if (snprintf(out + len, size - len, "%s%s", sep, items[i]) >= (int)(size - len))
            die_input("a list longer than %zu characters", size - 1);
    }
}

struct list {
    char item[ITEMS_MAX][TEXT_LEN];
    int n;
};

static void add(struct list *l, const char *text)
{
    if (l->n == ITEMS_MAX)
        die_input("more than %d items in a list", ITEMS_MAX);
    snprintf(l->item[l->n++], TEXT_LEN, "%s", text);
}

/* "-0.00081 for NAME": a model's sigma; with error > 0, "-0.00081 +- 1e-05
 * for NAME". */
static void add_sigma(struct list *l, double sigma, double error, const char *name)
{
    char item[TEXT_LEN];
    if (error > 0)
        snprintf(item, sizeof item, "%.5f +- %.1g for %s", sigma, error, name);
    else
        snprintf(item, sizeof item, "%.5f for %s", sigma, name);
    add(l, item);
}

static const char *joined(const struct list *l)
{
    static char out[4][TEXT_LEN];
    static int next;
    char *p = out[next++ % 4];
    join(p, TEXT_LEN, l->item, l->n);
    return p;
}

/* A column of a table as the report lists it, "1, 2, 4", each in fmt. */
static void column_list(const char *c, const char *m, const char *name, const char *path, const char *column,
                        const char *fmt)
{
    long n;
    double *x = lookup_numbers(path, column, &n);
    char text[TEXT_LEN] = "";
    for (long i = 0; i < n; i++) {
        char item[NAME_LEN];
        snprintf(item, sizeof item, fmt, x[i]);
        size_t len = strlen(text);
        if (snprintf(text + len, sizeof text - len, "%s%s", i ? ", " : "", item) >= (int)(sizeof text - len))
            die_input("%s: column %s is too long to list", path, column);
    }
    free(x);
    words(c, m, name, text);
}

static int yes(const char *path, const char *key)
{
    return lookup_number(path, key, NULL) == 1;
}

static int listed(const char *list, const char *c)
{
    char *copy = xstrdup(list ? list : ""), *save;
    int found = 0;
    for (char *w = strtok_r(copy, " ", &save); w && !found; w = strtok_r(NULL, " ", &save))
        found = strcmp(w, c) == 0;
    free(copy);
    return found;
}

/* The case's verdict against the limits, in sentences. */
static void verdict(const char *c, const struct list *limits, const struct list *unsettled,
                    const struct list *unsettled_sigma, const struct list *fits,
                    const struct list *near, const struct list *far, const struct list *open, int has_pub,
                    int one_mode, double pub, double near_margin, long paper, const char *nearest,
                    double nearest_tolerances)
{
    char text[4 * TEXT_LEN] = "", part[2 * TEXT_LEN];
#define SAY(...)                                                                 \
    do {                                                                         \
        snprintf(part, sizeof part, __VA_ARGS__);                                \
        if (strlen(text) + strlen(part) + 2 >= sizeof text)                      \
            die_input("the verdict of %s is longer than %zu characters", c, sizeof text); \
        strcat(text, *text ? " " : ""), strcat(text, part);                      \
    } while (0)
    if (limits->n)
        SAY("As N grows, the matched $\\sigma$ tends to %s.", joined(limits));
    if (unsettled->n)
        SAY("For %s the matched $\\sigma$'s differences in N do not shrink steadily, so no limit is extrapolated; "
            "at the largest N it is %s, with the larger of its last two changes.", joined(unsettled),
            joined(unsettled_sigma));
    if (one_mode)
        SAY("The published $\\sigma$ is not compared: the N-mode runs keep the $\\omega$ of the paper's one-mode run, "
            "so the $\\sigma$ they match is another detuning.");
    else if (!has_pub)
        SAY("The paper publishes no $\\sigma$ for this case.");
    else if (fits->n)
        SAY("The published $\\sigma$, %g, fits the estimate of %s: it lies within its printed tolerance plus the "
            "estimate's error.", pub, joined(fits));
    else
        SAY("The published $\\sigma$, %g, fits none of these estimates: the nearest, %s, lies %.*f printed "
            "tolerances from it.", pub, nearest, nearest_tolerances < 10 ? 1 : 0, nearest_tolerances);
    const struct list *groups[3] = {near, far, open};
    static const char *const how[] = {"within %g%% of its limit", "more than %g%% from its limit",
                                      "undecided against %g%%, the limit's error spanning the margin,"};
    char clauses[3][TEXT_LEN];
    int nclause = 0;
    for (int g = 0; g < 3; g++)
        if (groups[g]->n) {
            char h[NAME_LEN];
            snprintf(h, sizeof h, how[g], 100 * near_margin);
            snprintf(clauses[nclause++], TEXT_LEN, "%s for %s", h, joined(groups[g]));
        }
    if (nclause) {
        char all[TEXT_LEN];
        join(all, sizeof all, (const char (*)[TEXT_LEN])clauses, nclause);
        SAY("The beat period at the paper's N = %ld is %s.", paper, all);
    }
#undef SAY
    words(c, NULL, "verdict", text);
}

int main(int argc, char **argv)
{
    struct cli cli = {0};
    cli_parse(argc, argv, synopsis, use, sizeof use / sizeof use[0], &cli);
    struct params *p = cli.par;
    const char *published = par_word(p, "published");
    const char *statics = par_has(p, "static_cases") ? par_word(p, "static_cases") : NULL;
    char *cases = xstrdup(par_word(p, "study_cases")), *models = xstrdup(par_word(p, "study_models"));
    char *model[ITEMS_MAX], *save;
    int nmodel = 0;
    for (char *m = strtok_r(models, " ", &save); m; m = strtok_r(NULL, " ", &save)) {
        if (nmodel == ITEMS_MAX)
            par_die(p, "study_models", "more than %d models", ITEMS_MAX);
        model[nmodel++] = m;
    }
    if (!nmodel)
        par_die(p, "study_models", "no model");

    o = out_open(cli.output);
    out_begin(o, "continuum-facts", p);
    long checked = 0, agree = 0, disagree = 0, agree_cases = 0;
    double margin_all = 0; /* the margin and paper's count, which the tables share */
    long paper_all = 0;
    struct list agreeing = {0}, against = {0};
    char first_one_mode[NAME_LEN] = "";
    for (char *c = strtok_r(cases, " ", &save); c; c = strtok_r(NULL, " ", &save)) {
        int one_mode = strcmp(lookup(path_of("", c, NULL, "-numerical"), "@model", NULL), "nm1") == 0;
        double pub = 0, tol = 0;
        int has_pub = published_find(published, path_of("", c, NULL, "-match"), "#sigma", &pub, &tol);
        words(c, NULL, "one_mode", one_mode ? "yes" : "no");
        /* which text restates the case's verdict: report/text/continuum-verdict-KIND.md, the
         * reason a one-mode case's is not restated given once, at the first */
        words(c, NULL, "verdict_kind", !one_mode ? "limits" : *first_one_mode ? "one-mode-again" : "one-mode");
        if (one_mode && !*first_one_mode)
            snprintf(first_one_mode, sizeof first_one_mode, "%s", c);
        if (one_mode)
            words(c, NULL, "one_mode_first", first_one_mode);
        char published_text[NAME_LEN] = "none";
        if (has_pub)
            snprintf(published_text, sizeof published_text, "%g%s", pub, one_mode ? ": another detuning" : "");
        words(c, NULL, "published", published_text);
        struct list limits = {0}, unsettled = {0}, unsettled_sigma = {0}, fits = {0}, near = {0}, far = {0}, open = {0};
        long paper = 0;
        double margin = 0, nearest_tolerances = 0;
        char nearest[TEXT_LEN] = "";
        int agrees_here = 0, disagrees_here = 0;
        for (int k = 0; k < nmodel; k++) {
            const char *m = model[k], *t = path_of("continuum/", c, m, "");
            int in_range = yes(t, "#asymptotic"), sigma_in_range = yes(t, "#sigma_asymptotic");
            double sl = lookup_number(t, "#sigma_limit", NULL), se = lookup_number(t, "#sigma_limit_error", NULL);
            paper = lround(lookup_number(t, "#paper_modes", NULL));
            margin = lookup_number(t, "#near", NULL);
            if (paper_all && (paper != paper_all || margin != margin_all))
                die_input("%s: paper_modes %ld and near %g, where the tables before have %ld and %g", t, paper,
                          margin, paper_all, margin_all);
            paper_all = paper, margin_all = margin;
            words(c, m, "in_range", in_range ? "yes" : "no");
            words(c, m, "sigma_in_range", sigma_in_range ? "yes" : "no");
            words(c, m, "check", yes(t, "#prediction_holds") ? "holds" : "fails");
            char order[NAME_LEN] = "-";
            if (in_range)
                snprintf(order, sizeof order, "%.2g", lookup_number(t, "#order", NULL));
            words(c, m, "order", order);
            char near_word[NAME_LEN]; /* a copy: lookup's text lasts to its next call */
            snprintf(near_word, sizeof near_word, "%s", one_mode ? "one-mode run" : lookup(t, "@paper_near", NULL));
            words(c, m, "near", near_word);
            char cell[TEXT_LEN];
            snprintf(cell, sizeof cell, "%s", near_word);
            if (!one_mode && in_range)
                snprintf(cell, sizeof cell, "%+.3g%% +- %.2g%%: %s %g%%", 100 * lookup_number(t, "#paper_relative", NULL),
                         100 * lookup_number(t, "#paper_relative_error", NULL), near_word, 100 * margin);
            words(c, m, "near_cell", cell);
            column_list(c, m, "modes", t, "N", "%.0f");
            column_list(c, m, "taus", t, "tau", "%.6g");
            /* against the estimate, a limit or the last value, with its error */
            int within = has_pub && published_within(sl, pub, tol + se);
            const char *fit = one_mode   ? "another detuning"
                              : !has_pub ? "none published"
                              : within   ? (sigma_in_range ? "yes" : "yes: not a limit")
                                         : (sigma_in_range ? "no" : "no: not a limit");
            words(c, m, "fits", fit);
            const char *name = model_name(m);
            if (sigma_in_range)
                add_sigma(&limits, sl, 0, name);
            else
                add(&unsettled, name), add_sigma(&unsettled_sigma, sl, se, name);
            if (within && !one_mode)
                add(&fits, name);
            if (has_pub && !one_mode) {
                double away = fabs(sl - pub) / tol;
                number(c, m, "tolerances", away);
                if (k == 0 || away < nearest_tolerances) {
                    nearest_tolerances = away;
                    snprintf(nearest, sizeof nearest, "%.5f for %s", sl, name);
                }
            }
            struct list *group = strcmp(near_word, "within") == 0       ? &near
                                 : strcmp(near_word, "not within") == 0 ? &far
                                 : strcmp(near_word, "undecided") == 0  ? &open
                                                                        : NULL;
            if (group)
                add(group, name);

            if (!listed(statics, c))
                continue;
            const char *s = path_of("continuum/", c, m, "-static");
            words(c, m, "static_in_range", yes(s, "#asymptotic") ? "yes" : "no");
            column_list(c, m, "static_modes", s, "N", "%.0f");
            column_list(c, m, "static_taus", s, "tau", "%.6g");
            if (!in_range) {
                words(c, m, "agrees", "no limit");
                continue;
            }
            double ts = lookup_number(s, "#tau_limit", NULL), es = lookup_number(s, "#tau_limit_error", NULL);
            double tm = lookup_number(t, "#tau_limit", NULL), em = lookup_number(t, "#tau_limit_error", NULL);
            int ok = published_within(ts, tm, es + em);
            double width = 100 * (es + em) / fabs(tm);
            words(c, m, "agrees", ok ? "yes" : "no");
            number(c, m, "agree_width_percent", width);
            checked++;
            if (ok) {
                agree++, agrees_here = 1;
                char item[TEXT_LEN];
                snprintf(item, sizeof item, "%s %s: %.2g%% apart, within the errors' %.2g%%", c, m,
                         100 * fabs(ts - tm) / fabs(tm), width);
                add(&agreeing, item);
            } else
                disagree++, disagrees_here = 1;
        }
        if (disagrees_here)
            add(&against, c);
        agree_cases += agrees_here;
        verdict(c, &limits, &unsettled, &unsettled_sigma, &fits, &near, &far, &open, has_pub, one_mode, pub, margin,
                paper, nearest, nearest_tolerances);
    }
    out_result(o, "continuum_near_percent", 100 * margin_all);
    out_result(o, "continuum_paper_modes", paper_all);
    out_result(o, "continuum_checked", checked);
    out_result(o, "continuum_agree", agree);
    out_result(o, "continuum_disagree", disagree);
    out_result(o, "continuum_agree_cases", agree_cases);
    out_text(o, "continuum_agreeing", agreeing.n ? joined(&agreeing) : "none");
    out_text(o, "continuum_disagreeing", against.n ? joined(&against) : "none");
    out_text(o, "continuum_second", !disagree && agree_cases >= 2 ? "passes" : "unchecked");
    out_close(o);
    free(cases), free(models);
    params_free(p);
    return 0;
}
