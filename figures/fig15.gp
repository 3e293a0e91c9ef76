# Figure 15. Tip deflection, 1:2 IR, m = 1, s_e = 0.9, s_0 = 0.90001, v_{t0} = 0.1: perturbation solution, numerical solution, spectrograms
# (and phases, or the power spectrum), as the caption lists.
width = 16; height = 27
part = "tip"; phases = 0; spectrum = 1; bands = "10:12 2:4 0:2"; fine = 1
heading = "Figure 15. Tip deflection, 1:2 IR, m = 1, s_e = 0.9, s_0 = 0.90001, v_{t0} = 0.1"
load "figures/response.gp"
