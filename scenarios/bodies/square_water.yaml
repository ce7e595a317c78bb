# A square of water relaxing to a circle: the field's standard test of a surface force.
# Shows: a 2 mm square (N = 1554) rounds its corners and oscillates in mode 4 about the circle
#   of its area, damped by its viscosity.
# Reference: the circle of the square's area, r_eq = L / sqrt(pi) = 1.1284 mm, and the exact
#   linear viscous mode 4 at r_eq (docs/theory.md section 8): Rayleigh's 2D period
#   T_4 = 2 pi sqrt(rho r_eq^3 / (60 sigma)) = 3.59 ms, Oh = 3.5e-3.
# Target: r_eq within 0.5% (drops.csv), a_4 from 0.137 (the square's own) decaying; the mode-4
#   period within 2% of T_4 once a_4 < 0.05.
# Today: the particles' r_eq 1.11204 mm (the lattice's half row at the edge), -0.02% at 40 ms.
#   Period from the maxima of |a_4| (parabola through each): 3.566 ms once a_4 < 0.05, +1.1%
#   against the exact viscous 3.526 ms at that r_eq. Decay 63 1/s against the
#   exact 18.5 1/s: shifting moves the Verlet density with the kernel sum, which draws the
#   swing's energy into the lattice (docs/liquids.md, tried and not kept); ten times as viscous
#   (square_viscous.yaml) the damping is exact to 3%. The Laplace share in the particles
#   moves it, not monotonically: 63 1/s at 1 (the bodies' default), 27 at 0.5, 34 at 0.2,
#   42 at 0 (the period +1.1% to +1.6%); at 0.2 the viscous square's damping goes from -2.7%
#   to +18% and the sheet clumps at 0.5. delta-SPH 0.03 in place of 0.1: 80 1/s; none: the
#   density limit at 4.1 ms. Run time: about 14 s on 2 threads.
geometry:
  spacing: 5.0e-5           # m: L/40
  bodies:
    - rectangle: {center: [0.0, 0.0], size: [2.0e-3, 2.0e-3]}
fluid:
  density: 1000             # kg/m^3
  viscosity: 0.001          # Pa s
  surface_tension: 0.0728   # N/m
surface_tension:
  model: csf
run:
  end_time: 0.04            # s: about 11 periods of mode 4, a_4 from 0.136 to 0.014
output:
  sample_interval: 2.0e-5   # s: 180 samples a period, for the maxima of |a_4|
