# Figure 16. Mass response, 1:2 IR, m = 1, s_e = 0.9, s_0 = 0.95, v_{t0} = 0.00001: perturbation solution, numerical solution, spectrograms
# (and phases, or the power spectrum), as the caption lists.
width = 16; height = 28.5
part = "mass"; phases = 0; spectrum = 1; bands = "3:5 1:3"; fine = 1
heading = "Figure 16. Mass response, 1:2 IR, m = 1, s_e = 0.9, s_0 = 0.95, v_{t0} = 0.00001"
# the line whose fading the claim measures, drawn against t
line_multiples = "2"
# the beam's second frequency, near which the weaker high lines are judged
mode_marks = 1
load "figures/response.gp"
