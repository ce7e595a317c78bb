# A liquid at 100 times water's viscosity, CSF, N = 1261: a physics-only scene of the liquids matrix.
# Shows: a 2 mm drop released from rest from the Eq. 33 stretch (theta = 0.55 pi).
# Reference: the exact linear viscous mode 2 (docs/theory.md section 8) at R_eq = R + Δs/2 = 2.05 mm:
#   T = 0.03044 s, gamma = 69.614 1/s; Oh = mu / sqrt(rho sigma R_eq) = 0.259.
# Runs until a_2 falls to 5% of its start (ln 20 / gamma, +10%): 0.04734 s.
# Sound speed: the default, sqrt(sigma / (rho R)) / 0.02 = 9.54 m/s.
# Laplace pressure and shifting: the defaults for Oh >= 0.1, none of the pressure in the particles
#   (all on the boundary polygon) and no shifting.
geometry:
  radius: 0.002             # m
  spacing: 0.0001           # m: R/20, 21 rings, N = 1261
  stretch_theta: 1.7278759594743864
fluid:
  density: 1000           # kg/m^3
  viscosity: 0.1         # Pa s
  surface_tension: 0.0728  # N/m
surface_tension:
  model: csf
run:
  end_time: 0.04734         # s
