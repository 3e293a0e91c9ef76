/* Beat periods of a modulated oscillation (Algorithm 4.1, step 1).
 *
 * The envelope is |x + i H[x]|, H the Hilbert transform, from the analytic
 * signal by FFT (negative frequencies removed, positive ones doubled).  A
 * signal carrying several harmonics gives an envelope that ripples at
 * their difference frequencies (2 w_c and up), so it is low-passed with a
 * zero-phase Gaussian of width w_c / 4 (the carrier period from the zero
 * crossings), which leaves below e^-32 of the ripple and cannot move a
 * symmetric peak.  Beats are the
 * peaks (or troughs) of the smoothed envelope, one per excursion above 75%
 * (below 25%) of its range, found with hysteresis so that sub-peaks and
 * ripple do not count twice, and placed by a parabola through the three
 * samples around the extremum.  A beat counts when its peak lies in the
 * part used and is seen whole: the rise through 75% before it and the fall
 * back below it after it, which may lie in the edges left out (but for the
 * filter's margin), and even where the record ends before the fall to 25%.  A fraction `edge` of the record at each
 * end, where the transform and the smoothing see the ends, is left out. */
#ifndef CORE_BEATS_H
#define CORE_BEATS_H

void hilbert_envelope(const double *x, long n, double *envelope);

struct beats {
    int peaks;
    double *times;        /* of the peaks, ascending */
    double mean, spread;  /* of the periods between them (spread: sample
                             standard deviation) */
    double from, to;      /* the part of the record used */
    double carrier;       /* period of the carrier, from zero crossings */
};

/* Returns NULL, or why no beat period could be measured. */
const char *beat_periods(const double *t, const double *x, long n,
                         double edge, int troughs, struct beats *b);
void beats_free(struct beats *b);

/* The beats of the history column `column` of a data file over its time
 * column `time` (which must step uniformly): the one way sigma-match and
 * atlas-point measure a run.  Returns NULL, or why there are none. */
struct table;
const char *history_beats(const struct table *t, const char *time,
                          const char *column, double edge, int troughs,
                          struct beats *b);

/* The amplitude of each cycle of an oscillation: half the rise or fall
 * between consecutive local extrema (each placed by a parabola through its
 * three samples), which no offset or slow drift of the centre changes.
 * *lo and *hi get the least and greatest over the record; returns the
 * number of half-cycles, fewer than 2 meaning no cycle was seen. */
long cycle_amplitudes(const double *x, long n, double *lo, double *hi);

#endif
