#include "vocabulary.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "galerkin.h"
#include "modes.h"

/* The one vocabulary of the project.  Ranges are the physical or numerical
 * limits of the models; a program narrows them with par_die where needed. */
const struct par_def vocabulary[] = {
    /* Ranges are what the programs honour: past m = 1e4 the FEM loses
     * digits against the exact solution and the one-mode omega_1 falls
     * below any detuning; 400 elements take about a second (and rounding
     * grows past 80); CVODE's error weights overflow below atol = 1e-100. */
    {"m", PAR_REAL, 0, 1e4, 0, NULL,
     "mass ratio m / (rho A l) of the moving mass"},
    {"se", PAR_REAL, 0, 1, 0, NULL, "equilibrium position s_e / l"},
    {"s0", PAR_REAL, 0, 1, 0, NULL, "initial absolute position of the mass"},
    {"vt0", PAR_REAL, -1, 1, 0, NULL, "initial tip deflection, eq. (7)"},
    {"omega", PAR_REAL, 0, INFINITY, MIN_OPEN, NULL,
     "spring frequency of the mass, eq. (1)"},
    {"sigma", PAR_REAL, -INFINITY, INFINITY, 0, NULL,
     "detuning, omega = 2 omega_1 + sigma, eq. (15)"},
    {"p10", PAR_REAL, -1, 1, 0, NULL, "initial mass amplitude, eq. (19)"},
    {"p20", PAR_REAL, -1, 1, 0, NULL, "initial beam amplitude, eq. (19)"},
    {"model", PAR_WORD, 0, 0, 0, GALERKIN_MODELS,
     "Galerkin model"},
    {"omega_from", PAR_WORD, 0, 0, 0, "onemode|fem|galerkin",
     "omega = 2 omega_1 with omega_1 from eq. (10), the FEM or the Galerkin "
     "model (instead of omega)"},
    {"method", PAR_WORD, 0, 0, 0, "rk8pd|adams|bdf", "integrator: GSL's "
     "Prince-Dormand 8(9), or CVODE's Adams or BDF"},
    {"modes", PAR_INT, 1, MODES_MAX, 0, NULL, "number of cantilever modes"},
    {"correction", PAR_WORD, 0, 0, 0, "none|static",
     "a basis function beside the modes: none, or the static deflection "
     "under a point load at se that they miss (solvers/core/galerkin.h)"},
    {"elements", PAR_INT, 1, 400, 0, NULL, "number of finite elements"},
    {"frequencies", PAR_INT, 1, MODES_MAX, 0, NULL,
     "number of natural frequencies"},
    {"t_end", PAR_REAL, 0, INFINITY, MIN_OPEN, NULL, "final time"},
    {"dt_out", PAR_REAL, 0, INFINITY, MIN_OPEN, NULL, "output time step"},
    {"run", PAR_WORD, 0, 0, 0, "summary|history|sweep",
     "what to compute: one summary, a time history or a sweep"},
    {"phases", PAR_WORD, 0, 0, 0, "exact|eq41",
     "perturbation phases: exact, or the paper's eq. (41)"},
    {"sweep", PAR_WORD, 0, 0, 0, "sigma|se", "the swept parameter"},
    {"sweep_min", PAR_REAL, -INFINITY, INFINITY, 0, NULL,
     "first value of the swept parameter"},
    {"sweep_max", PAR_REAL, -INFINITY, INFINITY, 0, NULL,
     "last value of the swept parameter"},
    {"sweep_points", PAR_INT, 1, 1e8, 0, NULL,
     "number of values of the swept parameter"},
    {"sweep_spacing", PAR_WORD, 0, 0, 0, "linear|geometric",
     "the sweep's values in equal steps, or in equal ratios (sweep_min and "
     "sweep_max nonzero and of one sign)"},
    {"m_list", PAR_LIST, 0, 1e4, 0, NULL,
     "mass ratios, one sweep (data block) each"},
    {"families", PAR_WORD, 0, 0, 0, NULL,
     "an atlas's sweep families: their parameter files, comma-separated"},
    {"family", PAR_WORD, 0, 0, 0, NULL, "one family of an atlas, by name"},
    {"family_facts", PAR_WORD, 0, 0, 0, NULL,
     "the facts files of an atlas's families (atlas-facts' own), blank-separated"},
    {"atlas_name", PAR_WORD, 0, 0, 0, NULL, "the atlas's name, as its summary gives it"},
    {"models", PAR_WORD, 0, 0, 0, NULL,
     "an atlas's models, comma-separated: nm1, or nm, lagrangian or "
     "arclength with its modes (nm-4)"},
    {"sigma_min", PAR_REAL, -INFINITY, INFINITY, 0, NULL,
     "an atlas's first sigma"},
    {"sigma_max", PAR_REAL, -INFINITY, INFINITY, 0, NULL,
     "an atlas's last sigma"},
    {"sigma_points", PAR_INT, 1, 1e6, 0, NULL,
     "an atlas's equally spaced values of sigma"},
    {"se_min", PAR_REAL, 0, 1, 0, NULL, "an atlas's first s_e"},
    {"se_max", PAR_REAL, 0, 1, 0, NULL, "an atlas's last s_e"},
    {"se_points", PAR_INT, 1, 1e6, 0, NULL,
     "an atlas's equally spaced values of s_e"},
    {"beat_periods", PAR_REAL, 1, 1000, 0, NULL,
     "an atlas run's span in PM1 beat periods"},
    {"t_max", PAR_REAL, 0, INFINITY, MIN_OPEN, NULL,
     "the longest run of an atlas"},
    {"curve_points", PAR_INT, 2, 1e6, 0, NULL,
     "points of each PM1 curve beside an atlas"},
    {"max_steps", PAR_INT, 1, 1e12, 0, NULL,
     "most solver steps in one output interval"},
    {"in", PAR_WORD, 0, 0, 0, NULL, "input data file"},
    {"column", PAR_WORD, 0, 0, 0, NULL, "the signal's column in the input"},
    {"time", PAR_WORD, 0, 0, 0, NULL, "the time column in the input"},
    {"segment", PAR_INT, 8, 1 << 24, 0, NULL, "points in one FFT segment"},
    {"segments", PAR_INT, 1, 1 << 20, 0, NULL,
     "segments averaged in one spectrogram window"},
    {"overlap", PAR_INT, 0, 1 << 24, 0, NULL,
     "points shared by consecutive segments"},
    {"mode", PAR_WORD, 0, 0, 0, "psd|spectrogram",
     "averaged spectrum, or one spectrum a window position"},
    {"detrend", PAR_WORD, 0, 0, 0, "none|mean",
     "remove each segment's mean before the transform"},
    {"branch", PAR_WORD, 0, 0, 0, "negative|positive|both",
     "sign of the detuning to match"},
    {"extremum", PAR_WORD, 0, 0, 0, "max|min",
     "envelope peaks or troughs that mark the beats"},
    {"edge", PAR_REAL, 0, 0.4, 0, NULL,
     "fraction of the record left out at each end (Hilbert transform "
     "edge effects)"},
    {"claims", PAR_WORD, 0, 0, 0, NULL, "the table of the figures' claims (report/claims.tsv)"},
    {"published", PAR_WORD, 0, 0, 0, NULL, "the table of published values (tests/published.tsv)"},
    {"cases", PAR_WORD, 0, 0, 0, NULL, "the case each figure draws: FIGURE=CASE, blank-separated"},
    {"reading_matches", PAR_WORD, 0, 0, 0, NULL, "the readings' match files, blank-separated"},
    {"table3_files", PAR_WORD, 0, 0, 0, NULL, "Table 3's data files, blank-separated"},
    {"settings_file", PAR_WORD, 0, 0, 0, NULL, "the settings the report states (data/settings.dat)"},
    {"root_steps_file", PAR_WORD, 0, 0, 0, NULL, "a sigma sweep whose steps of xi2 the report explains (Figure 7)"},
    {"count_published", PAR_WORD, 0, 0, 0, "yes|no", "whether to count the published values' agreement"},
    {"columns", PAR_WORD, 0, 0, 0, NULL, "names of columns, blank-separated"},
    {"rows", PAR_WORD, 0, 0, 0, NULL,
     "a continuum table's rows: N=MATCH for each mode count N, doubling, blank-separated"},
    {"paper_modes", PAR_INT, 1, MODES_MAX, 0, NULL, "the paper's mode count, a row of the table"},
    {"near", PAR_REAL, 0, 1, MIN_OPEN, NULL,
     "the relative distance from the limit within which a mode count is near it"},
    {"study_cases", PAR_WORD, 0, 0, 0, NULL, "the continuum study's cases, blank-separated"},
    {"study_models", PAR_WORD, 0, 0, 0, NULL, "the continuum study's models, blank-separated"},
    {"static_cases", PAR_WORD, 0, 0, 0, NULL,
     "the cases the continuum study runs with the static correction too, blank-separated"},
    {"bins", PAR_INT, 1, 1e8, 0, NULL, "number of equal time bins"},
    {"max_rows", PAR_INT, 1, 1e12, 0, NULL,
     "most rows an output may have (a guard against a mistyped dt_out)"},
    {"certify", PAR_WORD, 0, 0, 0, NULL,
     "comma-separated histories of the same case, run tighter and with "
     "another integrator, whose beat periods certify the match"},
    {"tau_tolerance", PAR_REAL, 0, 0.1, MIN_OPEN, NULL,
     "relative change of the beat period a certificate accepts"},
    {"tolerance_scale", PAR_REAL, 1e-6, 1e6, 0, NULL,
     "factor on rtol and atol (a certificate's tighter run)"},
    {"rtol", PAR_REAL, 1e-15, 0.1, 0, NULL, "relative tolerance"},
    {"atol", PAR_REAL, 1e-100, 1, 0, NULL, "absolute tolerance"},
    /* A case's place in the analysis (params/cases/, bin/case-check): read
     * by make, ignored by the programs. */
    {"figures", PAR_WORD, 0, 0, 0, NULL,
     "the paper's figures that draw the case (figures/NAME.gp), "
     "blank-separated"},
    {"table", PAR_INT, 1, 99, 0, NULL,
     "the paper's table that compares the case with the perturbation "
     "solution"},
    {"eq41_phases", PAR_WORD, 0, 0, 0, "yes|no",
     "whether the case's figures draw the phases of eq. (41)"},
    {"reading_periods", PAR_REAL, 1, 1000, 0, NULL,
     "span of a candidate reading, in the case's beat periods (default: "
     "make's READING_PERIODS)"},
    {"continuum_modes", PAR_LIST, 1, MODES_MAX, 0, NULL,
     "the continuum study's mode counts (default: make's CONTINUUM_MODES)"},
    {"continuum_static", PAR_LIST, 1, MODES_MAX, 0, NULL,
     "the mode counts of the continuum study's runs with the static "
     "correction (default: none)"},
};
const int vocabulary_size = sizeof vocabulary / sizeof vocabulary[0];

const struct par_def *vocabulary_find(const char *key)
{
    for (int i = 0; i < vocabulary_size; i++)
        if (strcmp(vocabulary[i].key, key) == 0)
            return &vocabulary[i];
    return NULL;
}

/* strtod with everything a scientific input needs refused: empty text,
 * trailing garbage, nan, inf, overflow and underflow. */
const char *value_real(const char *text, double *out)
{
    char *end;
    if (!*text)
        return "empty value";
    /* strtod reads hexadecimal; the vocabulary is decimal, for every key */
    const char *digits = text + (*text == '+' || *text == '-');
    if (digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X'))
        return "not a decimal number";
    errno = 0;
    double v = strtod(text, &end);
    if (end == text)
        return "not a number";
    if (*end)
        return "trailing characters after the number";
    if (errno == ERANGE)
        return fabs(v) > 1.0 ? "overflows a double" : "underflows a double";
    if (!isfinite(v))
        return "not a finite number";
    *out = v;
    return NULL;
}

const char *value_in_range(const struct par_def *d, double v, char *buf,
                           size_t n)
{
    int low = (d->open & MIN_OPEN) ? v <= d->min : v < d->min;
    int high = (d->open & MAX_OPEN) ? v >= d->max : v > d->max;
    if (!low && !high)
        return NULL;
    snprintf(buf, n, "out of range %c%.17g, %.17g%c",
             (d->open & MIN_OPEN) ? '(' : '[', d->min, d->max,
             (d->open & MAX_OPEN) ? ')' : ']');
    return buf;
}

const char *value_word(const struct par_def *d, const char *text, char *buf,
                       size_t n)
{
    if (!*text)
        return "empty value";
    if (!d->words) /* a name or a path: blanks inside are the user's */
        return NULL;
    size_t len = strlen(text);
    for (const char *w = d->words; *w;) {
        const char *bar = strchr(w, '|');
        size_t wl = bar ? (size_t)(bar - w) : strlen(w);
        if (wl == len && strncmp(w, text, len) == 0)
            return NULL;
        w += wl + (bar != NULL);
    }
    snprintf(buf, n, "must be one of %s", d->words);
    return buf;
}
