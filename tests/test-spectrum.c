/* Welch power spectra (solvers/core/spectrum.c): where a sinusoid's power
 * lands, Parseval's relation of the density scaling, amplitude-modulation
 * sidebands, and repeatability of the reused FFTW plan. */
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "core/spectrum.h"

enum { L = 256, N = 16 * L };

int main(void)
{
    static double x[N], psd[L / 2 + 1], again[L / 2 + 1];
    const double dt = 0.05, fs = 1 / dt, df = fs / L;
    struct welch w;
    welch_init(&w, L, dt);

    /* A sinusoid on bin k: the periodic Hann window puts its power in bins
     * k - 1, k, k + 1 in the ratio 1/4 : 1 : 1/4 (exactly, for a whole
     * number of cycles a segment), and their sum is the mean square
     * A^2 / 2. */
    const int k = 37;
    const double A = 0.3;
    for (int n = 0; n < N; n++)
        x[n] = A * cos(2 * M_PI * k * n / L + 0.4);
    welch_average(&w, x, 0, N / L, L, 0, psd);
    int peak = 0;
    double rest = 0;
    for (int b = 0; b <= L / 2; b++) {
        if (psd[b] > psd[peak])
            peak = b;
        if (abs(b - k) > 1)
            rest = fmax(rest, psd[b]);
    }
    check_true(peak == k, "sinusoid on bin %d: peak in bin %d", k, peak);
    check_rel(psd[k - 1] / psd[k], 0.25, 1e-12, "Hann leakage to bin k - 1 "
                                                "is 1/4 of the peak");
    check_rel(psd[k + 1] / psd[k], 0.25, 1e-12, "Hann leakage to bin k + 1 "
                                                "is 1/4 of the peak");
    check_abs(rest / psd[k], 0, 1e-20 + 64 * DBL_EPSILON,
              "no power beyond the main lobe (%.2g of the peak)",
              rest / psd[k]);
    check_rel((psd[k - 1] + psd[k] + psd[k + 1]) * df, A * A / 2, 1e-12,
              "density integrates to the mean square A^2/2");

    /* Parseval for the density scaling: sum P df = sum (w x)^2 / sum w^2,
     * averaged over segments, for any signal (here pseudo-random). */
    srand(7);
    for (int n = 0; n < N; n++)
        x[n] = rand() / (double)RAND_MAX - 0.3;
    welch_average(&w, x, 0, 4, L, 0, psd);
    double lhs = 0, rhs = 0;
    for (int b = 0; b <= L / 2; b++)
        lhs += psd[b] * df;
    for (int j = 0; j < 4; j++) {
        double num = 0;
        for (int n = 0; n < L; n++)
            num += pow(w.window[n] * x[j * L + n], 2);
        rhs += num / w.window_power / 4;
    }
    check_rel(lhs, rhs, 1e-12, "Parseval: sum P df = windowed mean square");

    /* Plan reuse: the same segments through fresh plans give identical
     * bits (FFTW_ESTIMATE chooses the same algorithm every time). */
    welch_average(&w, x, 3 * L, 1, L, 0, psd);
    struct welch fresh;
    welch_init(&fresh, L, dt);
    welch_average(&fresh, x, 3 * L, 1, L, 0, again);
    welch_free(&fresh);
    check_true(memcmp(psd, again, sizeof psd) == 0,
               "a reused plan and a fresh plan give identical results");

    /* Amplitude modulation (1 + a cos(W t)) cos(w t): sidebands at w +- W
     * of amplitude a/2, so power (a/2)^2 of the carrier's. */
    const int kc = 60, km = 8;
    const double a = 0.5;
    for (int n = 0; n < N; n++)
        x[n] = (1 + a * cos(2 * M_PI * km * n / L)) *
               cos(2 * M_PI * kc * n / L);
    welch_average(&w, x, 0, N / L, L, 0, psd);
    check_rel(psd[kc + km] / psd[kc], a * a / 4, 1e-12,
              "AM: upper sideband at (a/2)^2 of the carrier");
    check_rel(psd[kc - km] / psd[kc], a * a / 4, 1e-12,
              "AM: lower sideband at (a/2)^2 of the carrier");

    /* detrend = mean removes a constant exactly: DC and its leakage go. */
    for (int n = 0; n < N; n++)
        x[n] = 5 + cos(2 * M_PI * k * n / L);
    welch_average(&w, x, 0, N / L, L, 1, psd);
    check_abs(psd[0] / psd[k], 0, 1e-25, "detrend = mean: no power at DC");
    welch_free(&w);
    return check_exit();
}
