#!/bin/sh
# stft as a program: agreement with scipy.signal.welch (density scaling,
# periodic Hann, no detrending), the spectrogram's column times, and its
# bad input.  scipy comes from Debian's python3-scipy (make deps).
. tests/lib.sh
py=/usr/bin/python3
awk 'BEGIN { print "# test signal"; print "t x";
    for (i = 0; i < 5000; i++) { t = 0.05 * i;
        printf "%.17g %.17g\n", t, 0.3 * cos(2.9 * t) + 0.05 * sin(8.7 * t + 1) + 0.01 * cos(0.31 * t) }
}' > "$dir/sig.dat"
for ov in 0 128; do
    "$BIN/stft" -o "$dir/psd.dat" in="$dir/sig.dat" column=x segment=256 overlap=$ov
    if $py - "$dir/sig.dat" "$dir/psd.dat" $ov <<'PY'
import sys, numpy as np
from scipy.signal import welch
t, x = np.loadtxt(sys.argv[1], skiprows=2, unpack=True)
ours = np.genfromtxt(sys.argv[2], comments=None, names=True,
                     skip_header=sum(1 for l in open(sys.argv[2]) if l.startswith("#")))
f, p = welch(x, fs=1 / 0.05, window="hann", nperseg=256, noverlap=int(sys.argv[3]),
             detrend=False, scaling="density")
ok = np.allclose(f, ours["f"], rtol=1e-14, atol=0) and \
     np.max(np.abs(p - ours["psd"])) <= 1e-12 * np.max(p)
print("max relative difference", np.max(np.abs(p - ours["psd"])) / np.max(p))
sys.exit(0 if ok else 1)
PY
    then echo "PASS stft = scipy.signal.welch(hann, density, detrend=False), overlap $ov"
    else echo "FAIL stft differs from scipy.signal.welch, overlap $ov"; fi
done
# Spectrogram: window of 4 segments of 256 points = 1024 points; the first
# column sits at the window centre 1024 * 0.05 / 2 = 25.6, then every
# segment (256 * 0.05 = 12.8) later.
"$BIN/stft" -o "$dir/sg.dat" in="$dir/sig.dat" column=x mode=spectrogram segment=256 segments=4
times=$(awk '!/^#/ && NF == 4 && $1 != "t" { print $1 }' "$dir/sg.dat" | uniq | head -3 | tr '\n' ' ')
if awk -v s="$times" 'function near(a, b) { return (a - b < 1e-12) && (b - a < 1e-12) }
        BEGIN { split(s, a, " "); exit !(near(a[1], 25.6) && near(a[2], 38.4) && near(a[3], 51.2)) }'; then
    echo "PASS spectrogram columns at the window centres 25.6, 38.4, 51.2"
else
    echo "FAIL spectrogram column times: $times"
fi
# A window of 4 segments is, column for column, the mean of 4 consecutive
# columns of one segment each (the report reads the case's spectrogram
# window as the finer one's average, bin/report-facts): equal to rounding,
# 1e-13 of the largest power, for the mean-detrended column too.
for d in none mean; do
    "$BIN/stft" -q -o "$dir/sg4.dat" in="$dir/sig.dat" column=x mode=spectrogram segment=256 segments=4 detrend=$d
    "$BIN/stft" -q -o "$dir/sg1.dat" in="$dir/sig.dat" column=x mode=spectrogram segment=256 segments=1 detrend=$d
    worst=$(awk '!/^#/ && NF == 4 && $1 != "t" { if (FILENAME == ARGV[1]) { if ($1 != last) { c++; last = $1; k = 0 } one[c, k++] = $4; bins = k }
                 else { if ($1 != last4) { c4++; last4 = $1; k4 = 0 } four[c4, k4++] = $4; top = $4 > top ? $4 : top } }
        END { for (j = 1; j <= c4; j++) for (k = 0; k < bins; k++) { m = (one[j, k] + one[j + 1, k] + one[j + 2, k] + one[j + 3, k]) / 4
                  d = m - four[j, k]; d = d < 0 ? -d : d; worst = d > worst ? d : worst }
              printf "%.3g", ((c4 > 0 && c == c4 + 3) ? worst / top : -1) }' "$dir/sg1.dat" "$dir/sg4.dat")
    awk -v w="$worst" 'BEGIN { exit !(w >= 0 && w <= 1e-13) }' &&
        echo "PASS spectrogram of 4 segments = the mean of 4 consecutive 1-segment columns (detrend=$d; largest difference $worst of the largest power)" ||
        echo "FAIL spectrogram of 4 segments against 1-segment columns averaged (detrend=$d): $worst"
done
n=$(awk '!/^#/ && NF == 4 && $1 != "t" { print $1 }' "$dir/sg.dat" | uniq | wc -l)
[ "$n" -eq $(( (5000 - 1024) / 256 + 1 )) ] && echo "PASS spectrogram has (N - W)/hop + 1 = $n windows" || echo "FAIL spectrogram windows: $n"
