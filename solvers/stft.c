/* stft: power spectra and spectrograms of a column of a data file
 * (Sections 1, 4 and 6 of the paper; conventions in solvers/core/spectrum.h).
 *
 *   mode = psd          Welch average over the whole series of segments of
 *                       `segment` points, consecutive ones sharing `overlap`
 *                       points: columns omega f psd;
 *   mode = spectrogram  as the paper: each column averages `segments`
 *                       segments (a data window), the window advances one
 *                       segment (segment - overlap points) at a time, and
 *                       its time is the window centre, t_0 + W dt / 2 for a
 *                       window of W points starting at t_0 (so the plot
 *                       starts half a window late): columns t omega f psd,
 *                       one block a window position for gnuplot.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/alloc.h"
#include "core/cli.h"
#include "core/err.h"
#include "core/out.h"
#include "core/spectrum.h"
#include "core/table.h"

static const struct par_use use[] = {
    {"in", PAR_REQUIRED},   {"column", "tip"},       {"time", "t"},
    {"mode", "psd"},        {"segment", "256"},      {"segments", "16"},
    {"overlap", "0"},       {"detrend", "none"},
};

static const char synopsis[] =
    "Power spectral density (mode=psd, Welch average of Hann-windowed\n"
    "segments) or spectrogram (mode=spectrogram: windows of `segments`\n"
    "segments advancing one segment at a time) of one column of a data\n"
    "file.  Frequencies as the non-dimensional angular frequency omega and\n"
    "as f = omega / 2 pi; the density is per unit f.";

int main(int argc, char **argv)
{
    struct cli cli = {0};
    cli_parse(argc, argv, synopsis, use, sizeof use / sizeof use[0], &cli);
    struct params *p = cli.par;
    struct table *t = table_read(par_word(p, "in"));
    int tc = table_column(t, par_word(p, "time"));
    int xc = table_column(t, par_word(p, "column"));
    double dt = table_uniform_step(t, tc);
    int L = (int)par_int(p, "segment"), ov = (int)par_int(p, "overlap");
    int per_window = (int)par_int(p, "segments");
    int spectrogram = strcmp(par_word(p, "mode"), "spectrogram") == 0;
    int detrend = strcmp(par_word(p, "detrend"), "mean") == 0;
    if (ov >= L)
        par_die(p, "overlap", "must be less than the segment (%d points)", L);
    int hop = L - ov;
    long n = t->nrow;
    if (L > n)
        par_die(p, "segment", "longer than the series (%ld points in %s)", n,
                t->path);
    long window = spectrogram ? L + (long)(per_window - 1) * hop : L;
    if (window > n)
        par_die(p, "segments", "a window of %d segments is %ld points, "
                "longer than the series (%ld)", per_window, window, n);

    double *x = table_copy_column(t, xc);
    /* The power of a segment sums L squares: values so large that it
     * overflows are the input's fault, and said so, not the output's. */
    double largest = 0;
    for (long i = 0; i < n; i++)
        largest = fmax(largest, fabs(x[i]));
    if (!isfinite(largest * largest * (double)L))
        par_die(p, "in", "column '%s' of %s holds %g: its power over a "
                "segment of %d points overflows", par_word(p, "column"),
                t->path, largest, L);
    struct welch w;
    welch_init(&w, L, dt);
    double *psd = xmalloc(w.bins * sizeof *psd);

    struct out *o = out_open(cli.output);
    out_begin(o, "stft", p);
    out_result(o, "dt", dt);
    out_result(o, "resolution_omega", 2 * M_PI / (L * dt));
    if (!spectrogram) {
        int count = (int)((n - L) / hop + 1);
        out_result(o, "segments_averaged", count);
        welch_average(&w, x, 0, count, hop, detrend, psd);
        out_columns(o, "omega f psd");
        for (int k = 0; k < w.bins; k++) {
            double f = k * w.fs / L;
            out_row(o, 3, (double[]){2 * M_PI * f, f, psd[k]});
        }
    } else {
        long positions = (n - window) / hop + 1;
        out_result(o, "window_points", (double)window);
        out_result(o, "windows", (double)positions);
        out_columns(o, "t omega f psd");
        double t0 = table_at(t, 0, tc);
        for (long j = 0; j < positions; j++) {
            welch_average(&w, x, j * hop, per_window, hop, detrend, psd);
            double centre = t0 + (j * hop + 0.5 * window) * dt;
            for (int k = 0; k < w.bins; k++) {
                double f = k * w.fs / L;
                out_row(o, 4, (double[]){centre, 2 * M_PI * f, f, psd[k]});
            }
            out_break(o);
        }
    }
    out_close(o);
    welch_free(&w);
    free(psd);
    free(x);
    table_free(t);
    params_free(p);
    return 0;
}
