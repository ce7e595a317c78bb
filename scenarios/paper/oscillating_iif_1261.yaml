# Oscillating water droplet, IIF (paper section 4.2, Figure 3), N = 1261.
# Shows: a 2 mm water droplet released from rest from the Eq. 33 stretch (theta = 0.55 pi)
#   oscillates in mode 2 under surface tension.
# Reference: Rayleigh's 2D mode-2 period, Eq. 34: T = 2 pi sqrt(rho R^3 / (6 sigma)),
#   0.02689 s with R = 2 mm, 0.02790 s with the area-equivalent R_eq = R + Δs/2.
# Expected: an oscillation damped within about a period (paper: 4), its first trough near
#   T(R_eq)/2 at N = 1261; at finer N the calibrated droplet relaxes without oscillating.
# Run time: about 1 min (release, 2 threads).
geometry:
  radius: 2.0e-3            # m
  spacing: 1.0e-4    # m, N = 1261
  stretch_theta: 1.7278759594743862   # rad, 0.55 pi
fluid:
  density: 1000.0           # kg/m^3
  viscosity: 1.0e-3         # Pa s (water)
  surface_tension: 0.0728   # N/m
  sound_speed: 20.0         # m/s: the pair force's bulk virial (~2 kPa) needs a stiff fluid
numerics:
  viscous_operator: morris  # the paper's Eq. 15 (the engine's default is monaghan_cleary)
  integrator: leapfrog      # the paper's Eqs. 16-20 (the engine's default is verlet)
  shifting: 0               # none in the paper (the engine's default is 1 below Oh = 0.1)
  h_over_dx: 1.0
surface_tension:
  model: iif
  strength: 0.0274             # N/m, s_ij calibrated for sigma = 0.0728 N/m (droplet report, two-radius Laplace)
run:
  end_time: 0.095           # s: three periods, and the fall after the fourth maximum
output:
  sample_interval: 1.0e-4   # s
