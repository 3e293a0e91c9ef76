# Figure 14. Mass response, 1:2 IR, m = 1, s_e = 0.9, s_0 = 0.90001, v_{t0} = 0.1: perturbation solution, numerical solution, spectrograms
# (and phases, or the power spectrum), as the caption lists.
width = 16; height = 30.5
part = "mass"; phases = 0; spectrum = 1; bands = "9:11 3:5 1:3"; fine = 1
heading = "Figure 14. Mass response, 1:2 IR, m = 1, s_e = 0.9, s_0 = 0.90001, v_{t0} = 0.1"
# the line whose fading the claim measures, drawn against t
line_multiples = "2"
# the beam's higher frequencies that the lines' rise is judged near
mode_marks = 1
load "figures/response.gp"
