# Figure 1. System model: a cantilever beam (length l, EI, rho A) carrying a
# mass m that slides along it, held by a virtual spring k about s_e; s is
# the arclength position of the mass and v(x, t) the deflection.
width = 14; height = 7.5; narrow_height = 4.0
load "figures/style.gp"
unset border; unset tics
set xrange [-0.25:1.2]; set yrange [-0.28:0.32]
set size ratio -1
set lmargin 0; set rmargin 0; set tmargin 0; set bmargin 0

# Deflected beam: the first cantilever mode shape (k_1 = 1.8751), scaled.
k = 1.87510407
r = (cos(k) + cosh(k)) / (sin(k) + sinh(k))
phi(x) = cosh(k*x) - cos(k*x) - r*(sinh(k*x) - sin(k*x))
v(x) = 0.06 * phi(x)
s = 0.62                                  # position of the mass

# Wall with hatching
set object 1 rect from -0.06, -0.2 to 0, 0.2 fc rgb "#d8d8d8" fs solid noborder behind
do for [i = 0:7] {
    set arrow from -0.06, -0.2 + i*0.05 to 0, -0.15 + i*0.05 nohead lw 0.6
}
set arrow from 0, -0.2 to 0, 0.2 nohead lw 1.2
# Undeformed axis and coordinates
set arrow from 0, 0 to 1.12, 0 lw 0.7 dt 2 size 0.02, 20
set label "x" at 1.13, -0.015
set arrow from 0.92, 0 to 0.92, v(0.92) lw 0.7 size 0.015, 20 filled
set label "v(x,t)" at 0.93, 0.06
set arrow from 0, -0.12 to s, -0.12 lw 0.7 size 0.015, 20 filled
set label "s(t)" at s/2 - 0.03, -0.15
set arrow from 0, -0.21 to 1, -0.21 heads lw 0.7 size 0.015, 90
set label "l" at 0.5, -0.24
set label "EI, {/Symbol r}A" at 0.25, 0.07
# The mass: a block sitting on the beam at x = s, turned to the beam's
# slope there (the axes share one scale), its base on the beam's top side.
dv(x) = 0.06 * k * (sinh(k*x) + sin(k*x) - r*(cosh(k*x) - cos(k*x)))
th = atan(dv(s))
w = 0.08; h = 0.05; lift = 0.003              # block size, half the beam's line
bx = s - lift * sin(th); by = v(s) + lift * cos(th)
corner(a, b) = sprintf("%.6f, %.6f", bx + a * cos(th) - b * sin(th), by + a * sin(th) + b * cos(th))
eval "set object 2 polygon from ".corner(-w/2, 0)." to ".corner(w/2, 0)." to ".corner(w/2, h)." to ".corner(-w/2, h)." to ".corner(-w/2, 0). \
     " fc rgb \"#ffffff\" fs solid border lc rgb \"#000000\" lw 1.0 front"
eval "set label \"m\" at ".corner(0, h/2)." center front"
# The virtual spring from the clamp to the mass, drawn as a zigzag above the
# beam and down to the middle of the block's top
tx = bx - h * sin(th); ty = by + h * cos(th)
set label "k" at 0.3, 0.2
set samples 400
zig(x) = x < 0.04 || x > tx - 0.05 ? 0 : 0.025 * (2 * abs(2 * ((x - 0.04) / 0.05 - floor((x - 0.04) / 0.05 + 0.5))) - 1) * 1
plot [0:1] v(x) w l lw 3 lc rgb "#000000", \
     [0:tx] v(x) + 0.14 + zig(x) w l lw 0.9 lc rgb "#000000", \
     "+" using (tx):(v(tx) + 0.14):(0):(ty - v(tx) - 0.14) every ::0::0 with vectors nohead lw 0.9 lc rgb "#000000"
