#include "beats.h"

#include <fftw3.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "alloc.h"
#include "err.h"
#include "table.h"

void hilbert_envelope(const double *x, long n, double *envelope)
{
    fftw_complex *z = fftw_malloc(n * sizeof *z);
    if (!z)
        die_runtime("out of memory");
    fftw_plan fwd = fftw_plan_dft_1d((int)n, z, z, FFTW_FORWARD, FFTW_ESTIMATE);
    fftw_plan inv = fftw_plan_dft_1d((int)n, z, z, FFTW_BACKWARD, FFTW_ESTIMATE);
    if (!fwd || !inv)
        die_runtime("FFTW could not plan a transform of %ld points", n);
    for (long i = 0; i < n; i++) {
        z[i][0] = x[i];
        z[i][1] = 0;
    }
    fftw_execute(fwd);
    /* keep DC (and Nyquist for even n), double positive, drop negative */
    for (long k = 1; k < n; k++) {
        double scale = 2 * k < n ? 2 : 2 * k == n ? 1 : 0;
        z[k][0] *= scale;
        z[k][1] *= scale;
    }
    fftw_execute(inv);
    for (long i = 0; i < n; i++)
        envelope[i] = hypot(z[i][0], z[i][1]) / n;
    fftw_destroy_plan(fwd);
    fftw_destroy_plan(inv);
    fftw_free(z);
}

/* Zero-phase Gaussian low-pass, gain exp(-(w / w0)^2 / 2): it cannot move
 * a symmetric peak, and at the carrier's ripple (2 w_c and above, with
 * w0 = w_c / 4) its gain is below e^-32. */
static void gaussian_lowpass(double *v, long n, double dt, double w0)
{
    long bins = n / 2 + 1;
    fftw_complex *z = fftw_malloc(bins * sizeof *z);
    if (!z)
        die_runtime("out of memory");
    fftw_plan fwd = fftw_plan_dft_r2c_1d((int)n, v, z, FFTW_ESTIMATE);
    fftw_plan inv = fftw_plan_dft_c2r_1d((int)n, z, v, FFTW_ESTIMATE);
    if (!fwd || !inv)
        die_runtime("FFTW could not plan a transform of %ld points", n);
    fftw_execute(fwd);
    for (long k = 0; k < bins; k++) {
        double w = 2 * M_PI * k / (n * dt), gain = exp(-0.5 * pow(w / w0, 2)) / n;
        z[k][0] *= gain;
        z[k][1] *= gain;
    }
    fftw_execute(inv);
    fftw_destroy_plan(fwd);
    fftw_destroy_plan(inv);
    fftw_free(z);
}

/* A beat at the highest sample `best` of an excursion, placed by the
 * parabola through it and its neighbours (which exist: a peak seen to
 * rise and fall is never an end sample). */
static void add_peak(struct beats *b, const double *t, const double *env,
                     double sign, long best, double dt)
{
    double y0 = sign * env[best - 1], y1 = sign * env[best],
           y2 = sign * env[best + 1];
    double den = y0 - 2 * y1 + y2;
    double shift = den != 0 ? 0.5 * (y0 - y2) / den : 0;
    if (b->peaks >= 16 && (b->peaks & (b->peaks - 1)) == 0)
        b->times = xrealloc(b->times, 2 * b->peaks * sizeof *b->times);
    b->times[b->peaks++] = t[best] + shift * dt;
}

const char *beat_periods(const double *t, const double *x, long n,
                         double edge, int troughs, struct beats *b)
{
    static char why[512];
    memset(b, 0, sizeof *b);
    if (n < 16)
        return "fewer than 16 samples: no beats can be measured";
    double dt = (t[n - 1] - t[0]) / (n - 1);
    long crossings = 0;
    for (long i = 1; i < n; i++)
        crossings += (x[i - 1] < 0) != (x[i] < 0);
    if (crossings < 4)
        return "the signal hardly crosses zero: no carrier to modulate";
    b->carrier = 2 * (t[n - 1] - t[0]) / crossings;

    double *env = fftw_malloc(n * sizeof *env);
    if (!env)
        die_runtime("out of memory");
    hilbert_envelope(x, n, env);
    gaussian_lowpass(env, n, dt, 0.25 * 2 * M_PI / b->carrier);
    /* the filter's reach is about 1 / w0 < a carrier period: two more
     * carrier periods are left out at each end */
    long margin = (long)(2 * b->carrier / dt);
    long first = (long)(edge * n) + margin, last = n - 1 - first;
    if (last - first < 8) {
        fftw_free(env);
        return "the record is too short once its edges are left out";
    }
    b->from = t[first];
    b->to = t[last];
    double lo = INFINITY, hi = -INFINITY;
    for (long i = first; i <= last; i++) {
        lo = fmin(lo, env[i]);
        hi = fmax(hi, env[i]);
    }
    double sign = troughs ? -1 : 1;
    double upper = troughs ? -(lo + 0.25 * (hi - lo)) : lo + 0.75 * (hi - lo);
    double lower = troughs ? -(lo + 0.75 * (hi - lo)) : lo + 0.25 * (hi - lo);
    /* Hysteresis: an excursion opens when the envelope rises through
     * `upper` and closes when it falls below `lower`, so that sub-peaks and
     * ripple are one beat, placed at the excursion's highest sample.  A
     * beat counts when that peak lies in the part used and is seen whole:
     * the rise through `upper` before it and the fall back below `upper`
     * after it.  Both may lie in the edges left out, where the envelope is
     * less exact but a fall by a quarter of its range is plain, and the
     * record may end before the fall to `lower`. */
    long from = margin, to = n - 1 - margin;
    enum { WAITING, ARMED, OPEN } state =
        sign * env[from] > upper ? WAITING : ARMED;
    int fell = 0; /* below `upper` since the peak */
    long best = -1;
    b->times = xmalloc(16 * sizeof *b->times);
    for (long i = from; i <= to; i++) {
        double v = sign * env[i];
        if (state != OPEN) {
            if (state == ARMED && v > upper) {
                state = OPEN;
                best = i;
                fell = 0;
            } else if (v < lower) {
                state = ARMED;
            }
            continue;
        }
        if (v > sign * env[best]) {
            best = i;
            fell = 0;
        }
        fell |= v < upper;
        int closes = v < lower || i == to;
        if (closes && fell && best >= first && best <= last)
            add_peak(b, t, env, sign, best, dt);
        if (closes)
            state = ARMED;
    }
    fftw_free(env);
    if (b->peaks < 3) {
        snprintf(why, sizeof why,
                 "only %d complete beat%s in t = [%.6g, %.6g]: at least 3 "
                 "peaks are needed for a mean period and its spread; "
                 "integrate to about t = %.3g",
                 b->peaks, b->peaks == 1 ? "" : "s", b->from, b->to,
                 t[n - 1] * (b->peaks > 1 ? 4.0 / b->peaks : 4.0));
        return why;
    }
    double sum = 0, sq = 0;
    int np = b->peaks - 1;
    for (int i = 0; i < np; i++)
        sum += b->times[i + 1] - b->times[i];
    b->mean = sum / np;
    for (int i = 0; i < np; i++)
        sq += pow(b->times[i + 1] - b->times[i] - b->mean, 2);
    b->spread = np > 1 ? sqrt(sq / (np - 1)) : 0;
    return NULL;
}

void beats_free(struct beats *b)
{
    free(b->times);
    b->times = NULL;
}

/* The extreme value of the parabola through x[i-1], x[i], x[i+1]. */
static double vertex(const double *x, long i)
{
    double den = x[i - 1] - 2 * x[i] + x[i + 1];
    return den != 0 ? x[i] - 0.125 * pow(x[i - 1] - x[i + 1], 2) / den : x[i];
}

long cycle_amplitudes(const double *x, long n, double *lo, double *hi)
{
    long half_cycles = 0;
    double last = NAN;
    int last_kind = 0;
    *lo = INFINITY;
    *hi = -INFINITY;
    for (long i = 1; i + 1 < n; i++) {
        int kind = x[i] > x[i - 1] && x[i] >= x[i + 1]   ? 1
                   : x[i] < x[i - 1] && x[i] <= x[i + 1] ? -1
                                                         : 0;
        if (!kind || kind == last_kind)
            continue;
        double v = vertex(x, i);
        if (last_kind) {
            double a = 0.5 * fabs(v - last);
            *lo = fmin(*lo, a);
            *hi = fmax(*hi, a);
            half_cycles++;
        }
        last = v;
        last_kind = kind;
    }
    return half_cycles;
}

const char *history_beats(const struct table *t, const char *time,
                          const char *column, double edge, int troughs,
                          struct beats *b)
{
    int tc = table_column(t, time);
    table_uniform_step(t, tc);
    double *tt = table_copy_column(t, tc);
    double *x = table_copy_column(t, table_column(t, column));
    const char *why = beat_periods(tt, x, t->nrow, edge, troughs, b);
    free(tt);
    free(x);
    return why;
}
