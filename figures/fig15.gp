# Figure 15. Tip deflection, 1:2 IR, m = 1, s_e = 0.9, s_0 = 0.90001, v_{t0} = 0.1: perturbation solution, numerical solution, spectrograms
# (and phases, or the power spectrum), as the caption lists.
width = 16; height = 33.5
part = "tip"; phases = 0; spectrum = 1; bands = "10:12 2:4 0:2"; fine = 1
# the finer window's lines at 11, 3 and 1 omega_1 that the claims measure,
# and the spectrum past the beam's third frequency (34.4 omega_1) to the
# odd line beyond it, at 37 omega_1, that the rise there is judged against
fine_bands = "10:12 2:4 0:2"; spectrum_top = 38
# the lines whose beating (1 and 3) and steadiness (11) the claims measure
line_multiples = "1 3 11"
heading = "Figure 15. Tip deflection, 1:2 IR, m = 1, s_e = 0.9, s_0 = 0.90001, v_{t0} = 0.1"
# the beam's higher frequencies that the lines' rise is judged near
mode_marks = 1
load "figures/response.gp"
