# Water released from a large deformation, theta = 0.75 pi (axes 1.55 R, 0.64 R), CSF, N = 1261: a physics-only scene of the liquids matrix.
# Shows: a 2 mm drop released from rest from the Eq. 33 stretch (theta = 0.75 pi).
# Reference: nonlinear; the exact linear mode 2 at R_eq = R + Δs/2 has T = 0.027907 s, gamma = 0.92979 1/s:
#   the run reports the period shift and must stay stable for 5 periods.
# Runs 5 periods: 0.1395 s.
# Sound speed: the default, sqrt(sigma / (rho R)) / 0.02 = 9.54 m/s.
geometry:
  radius: 0.002             # m
  spacing: 0.0001           # m: R/20, 21 rings, N = 1261
  stretch_theta: 2.356194490192345
fluid:
  density: 1000           # kg/m^3
  viscosity: 0.001         # Pa s
  surface_tension: 0.0728  # N/m
surface_tension:
  model: csf
run:
  end_time: 0.1395         # s
