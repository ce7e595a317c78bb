# Static droplet, CSF (paper section 4.1, Figure 2), N = 4921.
# Shows: a 1 mm circular droplet at rest settles under surface tension alone.
# Reference: kappa = 1/R (Eq. 32) and the 2D Laplace jump sigma/R = 72.8 Pa.
# Expected: kappa R_c within 0.1% of 1 with a spread near 1%; interior pressure at sigma/R_eq
#   (R_eq = R + Δs/2) within 1%; spurious capillary number below 1e-4.
# Run time: 4 min (release, 2 threads).
geometry:
  radius: 1.0e-3            # m
  spacing: 2.5e-5           # m
  laplace_start: true       # interior starts at sigma/R_eq: no acoustic ringing from the start
fluid:
  density: 1000.0           # kg/m^3
  viscosity: 1.0e-2         # Pa s (ten times water, as the paper writes)
  surface_tension: 0.0728   # N/m
  sound_speed: 5.0          # m/s
numerics:
  viscous_operator: morris  # the paper's Eq. 15 (the engine's default is monaghan_cleary)
  integrator: leapfrog      # the paper's Eqs. 16-20 (the engine's default is verlet)
  shifting: 0               # none in the paper (the engine's default is 1 below Oh = 0.1)
surface_tension:
  model: csf
  delta: surface_spacing
run:
  end_time: 0.04            # s: averages are over the second half
output:
  sample_interval: 1.0e-4   # s
