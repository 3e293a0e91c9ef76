/* Power spectral density by Welch's method, with the conventions of
 * scipy.signal.welch(x, fs, window='hann', nperseg=L, detrend=False,
 * scaling='density'):
 *   periodic Hann window w_n = (1 - cos(2 pi n / L)) / 2, n = 0..L-1;
 *   P_k = c_k |sum_n w_n x_n e^{-2 pi i k n / L}|^2 / (fs sum_n w_n^2),
 *   c_k = 2 except c_0 = 1 and, for even L, c_{L/2} = 1 (one-sided);
 *   f_k = k fs / L, averaged over segments.
 * P is a density per unit f (cycles per unit non-dimensional time); the
 * angular frequency omega = 2 pi f is reported beside f.  One FFTW plan
 * (FFTW_ESTIMATE, so results repeat bit for bit) serves every segment. */
#ifndef CORE_SPECTRUM_H
#define CORE_SPECTRUM_H

#include <fftw3.h>

struct welch {
    int L, bins;
    double fs, window_power;
    double *window, *in;
    fftw_complex *out;
    fftw_plan plan;
};

void welch_init(struct welch *w, int L, double dt);
/* Average of `count` segments starting at x[start + j hop]; detrend_mean
 * removes each segment's mean first.  psd has w->bins entries. */
void welch_average(struct welch *w, const double *x, long start, int count,
                   int hop, int detrend_mean, double *psd);
void welch_free(struct welch *w);

#endif
