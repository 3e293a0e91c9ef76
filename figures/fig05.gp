# Figure 5. Tip deflection, 1:2 IR, m = 1, s_e = 0.5, s_{10} = 0.03, v_{t0} = 0.00001: perturbation solution, numerical solution, spectrograms
# (and phases, or the power spectrum), as the caption lists.
width = 16; height = 20
part = "tip"; phases = 1; spectrum = 0; bands = ""; fine = 1
heading = "Figure 5. Tip deflection, 1:2 IR, m = 1, s_e = 0.5, s_{10} = 0.03, v_{t0} = 0.00001"
load "figures/response.gp"
