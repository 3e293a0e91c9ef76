# Figure 17. Tip deflection, 1:2 IR, m = 1, s_e = 0.9, s_0 = 0.95, v_{t0} = 0.00001: perturbation solution, numerical solution, spectrograms
# (and phases, or the power spectrum), as the caption lists.
width = 16; height = 24
part = "tip"; phases = 0; spectrum = 1; bands = "4:6 2:4 0:2"
heading = "Figure 17. Tip deflection, 1:2 IR, m = 1, s_e = 0.9, s_0 = 0.95, v_{t0} = 0.00001"
# the beam's second frequency, near which the weaker high lines are judged
mode_marks = 1
load "figures/response.gp"
