# The paper's oscillating water drop with the engine's default numerics, CSF, N = 1261: the
#   scene `droplet` runs with no arguments.
# Shows: a 2 mm water drop released from rest from the Eq. 33 stretch (theta = 0.55 pi)
#   oscillates in mode 2 under surface tension and is damped by its viscosity.
# Reference: the exact linear viscous mode 2 (docs/theory.md section 8) at the area-equivalent
#   R_eq = R + Δs/2 = 2.05 mm: T = 0.027907 s, gamma = 0.92979 1/s (Eq. 34 gives 0.02790 s).
# Expected: the a_2 period within 0.3% of T(R_eq) once lengthened for the release's amplitude,
#   the damping within 10% of gamma (5 periods: +2.0% measured), density within 0.2%.
# Run time: about 30 s (release, 2 threads). The paper's own numerics: scenarios/paper/.
geometry:
  radius: 0.002             # m
  spacing: 0.0001           # m: R/20, 21 rings, N = 1261
  stretch_theta: 1.7278759594743864   # rad, 0.55 pi
fluid:
  density: 1000             # kg/m^3
  viscosity: 0.001          # Pa s
  surface_tension: 0.0728   # N/m
surface_tension:
  model: csf
run:
  end_time: 0.142           # s: five periods and the fall after the fifth maximum
output:
  sample_interval: 1.0e-4   # s
