#include "spectrum.h"

#include <math.h>
#include <string.h>

#include "err.h"

void welch_init(struct welch *w, int L, double dt)
{
    w->L = L;
    w->bins = L / 2 + 1;
    w->fs = 1 / dt;
    w->window = fftw_malloc(L * sizeof *w->window);
    w->in = fftw_malloc(L * sizeof *w->in);
    w->out = fftw_malloc(w->bins * sizeof *w->out);
    if (!w->window || !w->in || !w->out)
        die_runtime("out of memory");
    w->window_power = 0;
    for (int n = 0; n < L; n++) {
        w->window[n] = 0.5 * (1 - cos(2 * M_PI * n / L));
        w->window_power += w->window[n] * w->window[n];
    }
    w->plan = fftw_plan_dft_r2c_1d(L, w->in, w->out, FFTW_ESTIMATE);
    if (!w->plan)
        die_runtime("FFTW could not plan a transform of %d points", L);
}

void welch_average(struct welch *w, const double *x, long start, int count,
                   int hop, int detrend_mean, double *psd)
{
    int L = w->L;
    memset(psd, 0, w->bins * sizeof *psd);
    for (int j = 0; j < count; j++) {
        const double *seg = x + start + (long)j * hop;
        double mean = 0;
        if (detrend_mean) {
            for (int n = 0; n < L; n++)
                mean += seg[n];
            mean /= L;
        }
        for (int n = 0; n < L; n++)
            w->in[n] = w->window[n] * (seg[n] - mean);
        fftw_execute_dft_r2c(w->plan, w->in, w->out);
        for (int k = 0; k < w->bins; k++)
            psd[k] += w->out[k][0] * w->out[k][0] + w->out[k][1] * w->out[k][1];
    }
    double scale = 1 / (w->fs * w->window_power * count);
    for (int k = 0; k < w->bins; k++) {
        int edge = k == 0 || (L % 2 == 0 && k == L / 2);
        psd[k] *= (edge ? 1 : 2) * scale;
    }
}

void welch_free(struct welch *w)
{
    fftw_destroy_plan(w->plan);
    fftw_free(w->window);
    fftw_free(w->in);
    fftw_free(w->out);
}
