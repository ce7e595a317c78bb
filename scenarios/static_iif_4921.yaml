# Static droplet, IIF (paper section 4.1, Figure 2), N = 4921.
# Shows: a 1 mm circular droplet at rest settles under surface tension alone.
# Reference: kappa = 1/R (Eq. 32) and the 2D Laplace jump sigma/R = 72.8 Pa.
# Expected: curvature spread of tens of percent and clumping at the surface (the paper's finding); the
#   effective sigma depends on the strength s_ij, which is the model's tuning parameter.
# Run time: 4 min (release, 2 threads).
geometry:
  radius: 1.0e-3            # m
  spacing: 2.5e-5           # m
fluid:
  density: 1000.0           # kg/m^3
  viscosity: 1.0e-2         # Pa s (ten times water, as the paper writes)
  surface_tension: 0.0728   # N/m
  sound_speed: 5.0          # m/s
surface_tension:
  model: iif
  strength: 0.001           # N/m, s_ij: interior pressure near sigma/R at N = 331 (not a calibration)
run:
  end_time: 0.04            # s: averages are over the second half
output:
  sample_interval: 1.0e-4   # s
