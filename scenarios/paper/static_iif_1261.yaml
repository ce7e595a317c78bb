# Static droplet, IIF (paper section 4.1, Figure 2), N = 1261.
# Shows: a 1 mm circular droplet at rest settles under surface tension alone.
# Reference: kappa = 1/R (Eq. 32) and the 2D Laplace jump sigma/R = 72.8 Pa.
# Expected: a curvature spread of tens of percent that grows with N (the paper's finding) and a
#   fluid compressed by several percent by the pair force; s_ij is the model's tuning parameter.
# Run time: about 90 s (release, 2 threads).
geometry:
  radius: 1.0e-3            # m
  spacing: 5.0e-5           # m
fluid:
  density: 1000.0           # kg/m^3
  viscosity: 1.0e-2         # Pa s (ten times water, as the paper writes)
  surface_tension: 0.0728   # N/m
  sound_speed: 20.0         # m/s: the pair force's bulk virial (~2 kPa) needs a stiff fluid
numerics:
  viscous_operator: morris  # the paper's Eq. 15 (the engine's default is monaghan_cleary)
  integrator: leapfrog      # the paper's Eqs. 16-20 (the engine's default is verlet)
  shifting: 0               # none in the paper (the engine's default is 1 below Oh = 0.1)
surface_tension:
  model: iif
  strength: 0.0165             # N/m, s_ij calibrated for sigma = 0.0728 N/m (droplet report, two-radius Laplace)
run:
  end_time: 0.04            # s: averages are over the second half
output:
  sample_interval: 1.0e-4   # s
