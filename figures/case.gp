# A case's response (make case): the mass (part = "mass", s - s_e) or the
# tip (part = "tip", v(1, t)), laid out as Figures 14-17: perturbation
# solution at the matched sigma over the numerical band, the numerical
# solution, one spectrogram over 0-4 omega_1 and the power spectrum.
# make sets case, parfile, paper and part (figures/figures.mk).
width = 16; height = 20
phases = 0; spectrum = 1; bands = ""
# The name as text, not as enhanced-text markup ('_' would subscript).
plain(s) = (strstrt(s, "_") == 0 ? s : substr(s, 1, strstrt(s, "_") - 1)."\\_".plain(substr(s, strstrt(s, "_") + 1, strlen(s))))
heading = sprintf("Case %s: %s", plain(case), part eq "mass" ? "mass response s - s_e" : "tip deflection v(1, t)")
load "figures/response.gp"
