# A square of a liquid ten times as viscous as water relaxes to a circle.
# Shows: a 2 mm square (N = 1554) rounds its corners and swings in mode 4 about the circle of
#   its area, its swing dying within a few periods.
# Reference: the circle of the square's area, r_eq = L / sqrt(pi), and the exact linear
#   viscous mode 4 at the particles' r_eq = 1.1120 mm (docs/theory.md section 8): period
#   3.585 ms, damping 164 1/s, Oh = 0.035.
# Target: once |a_4| < 0.05, the mode-4 period within 2% and its damping within 25%.
# Today: period +1.2% and damping -2.7% (160.1 1/s) at N = 1554; +4.8% and -12.6% at N = 418
#   (tests/it/bodies.rs). Run time: about 9 s on 2 threads.
geometry:
  spacing: 5.0e-5           # m: L/40
  bodies:
    - rectangle: {center: [0.0, 0.0], size: [2.0e-3, 2.0e-3]}
fluid:
  density: 1000             # kg/m^3
  viscosity: 0.01           # Pa s
  surface_tension: 0.0728   # N/m
surface_tension:
  model: csf
run:
  end_time: 0.025           # s: 7 periods of mode 4, |a_4| from 0.136 to 0.002
output:
  sample_interval: 2.0e-5   # s: 180 samples a period, for the maxima of |a_4|
