# Figure 3. Tip deflection, 1:2 IR, m = 1, s_e = 0.5, s_{10} = 0.00001, v_{t0} = 0.1: perturbation solution, numerical solution, spectrograms
# (and phases, or the power spectrum), as the caption lists.
width = 16; height = 23
part = "tip"; phases = 1; spectrum = 0; bands = ""; fine = 1
heading = "Figure 3. Tip deflection, 1:2 IR, m = 1, s_e = 0.5, s_{10} = 0.00001, v_{t0} = 0.1"
# the line whose fading the claim measures, drawn against t
line_multiples = "1"
load "figures/response.gp"
