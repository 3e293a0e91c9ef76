/* Hilbert envelope and beat detection (solvers/core/beats.c) on signals
 * whose envelope and beat period are known exactly. */
#include <stdlib.h>

#include "check.h"
#include "core/beats.h"

enum { N = 40000 };
static double t[N], x[N], env[N];

int main(void)
{
    const double dt = 0.05;
    for (int i = 0; i < N; i++)
        t[i] = i * dt;
    /* AM on whole numbers of cycles over the record: the analytic signal
     * of (1 + a cos W t) cos w t is exactly (1 + a cos W t) e^{i w t}. */
    const double T = N * dt, w = 2 * M_PI * 700 / T, W = 2 * M_PI * 9 / T;
    for (int i = 0; i < N; i++)
        x[i] = (1 + 0.6 * cos(W * t[i])) * cos(w * t[i]);
    hilbert_envelope(x, N, env);
    double worst = 0;
    for (int i = N / 10; i < 9 * N / 10; i++)
        worst = fmax(worst, fabs(env[i] - (1 + 0.6 * cos(W * t[i]))));
    check_abs(worst, 0, 1e-12, "Hilbert envelope of an AM signal = 1 + a cos "
                               "W t (error %.2g)", worst);

    /* Two tones: cos a t + cos b t has envelope |2 cos((a - b) t / 2)|,
     * beat period 2 pi / |a - b| (not on whole cycles: edges matter). */
    struct beats b;
    double a = 2.9, c = 2.9 + 2 * M_PI / 177.3;
    for (int i = 0; i < N; i++)
        x[i] = cos(a * t[i]) + cos(c * t[i]);
    const char *why = beat_periods(t, x, N, 0.05, 0, &b);
    check_true(!why, "two tones: beats found (%s)", why ? why : "ok");
    /* peaks placed by a parabola on a 0.05 grid after smoothing: the
     * period to a small fraction of a sample */
    check_abs(b.mean, 177.3, 0.01, "two tones: beat period %.5f = 2 pi / "
                                   "|a - b| = 177.3 over %d periods",
              b.mean, b.peaks - 1);
    beats_free(&b);

    /* A beat with sub-peaks and a carrier with harmonics, as the tip
     * deflection has: envelope (1 + 0.8 cos W t + 0.3 cos 3 W t). */
    double Wb = 2 * M_PI / 250;
    for (int i = 0; i < N; i++)
        x[i] = (1.2 + 0.8 * cos(Wb * t[i]) + 0.3 * cos(3 * Wb * t[i])) *
               (cos(1.76 * t[i]) + 0.3 * cos(3 * 1.76 * t[i]) +
                0.1 * cos(5 * 1.76 * t[i]));
    why = beat_periods(t, x, N, 0.05, 0, &b);
    check_true(!why && fabs(b.mean - 250) < 0.01 && b.spread < 0.01,
               "sub-peaks and harmonics: period %.5f (250), spread %.2g, %d "
               "periods", b.mean, b.spread, b.peaks - 1);
    beats_free(&b);
    why = beat_periods(t, x, N, 0.05, 1, &b);
    check_true(!why && fabs(b.mean - 250) < 0.01,
               "the same by troughs: period %.5f", b.mean);
    beats_free(&b);

    /* The ends of the part used.  Envelope 1 + 0.8 cos(W (t - t0)), period
     * 250: it falls below 75% of its range a sixth of a period (41.7)
     * after a peak.  With edge 0.05 the part used ends at t = 1892.8 (5%
     * and two carrier periods, 7.1), and a peak 5 before that end falls
     * inside the edge left out: it counts, the last of 8.  With edge 0.01
     * the part ends at 1972.8 and the record's usable end is 1992.9: a peak
     * 5 before the part's end has not been seen to fall and does not
     * count; the one a period earlier is the last of 7. */
    for (int k = 0; k < 2; k++) {
        double t0 = k ? 1972.8 - 5 : 1892.8 - 5, edge = k ? 0.01 : 0.05;
        for (int i = 0; i < N; i++)
            x[i] = (1 + 0.8 * cos(Wb * (t[i] - t0))) * cos(1.76 * t[i]);
        why = beat_periods(t, x, N, edge, 0, &b);
        int want = k ? 7 : 8;
        double last = !why ? b.times[b.peaks - 1] : 0;
        double want_last = k ? t0 - 250 : t0;
        check_true(!why && b.peaks == want && fabs(last - want_last) < 0.01,
                   "edge %.2f: a peak 5 before the part's end, whose fall %s, "
                   "%s: %d peaks (%d), the last at %.3f (%.3f)", edge,
                   k ? "comes after the record" : "is in the edge",
                   k ? "does not count" : "counts", b.peaks, want, last,
                   want_last);
        beats_free(&b);
    }

    /* Too short: one beat only. */
    why = beat_periods(t, x, 6000, 0.05, 0, &b);
    check_true(why != NULL, "one beat in the record is refused: %s",
               why ? why : "(accepted)");
    beats_free(&b);
    return check_exit();
}
