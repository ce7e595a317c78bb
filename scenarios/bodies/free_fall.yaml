# A water drop falling freely under gravity.
# Shows: a 1 mm circle (N = 1248) at rest accelerates at g and keeps its shape: in its own
#   frame nothing happens.
# Reference: the centroid's acceleration is g = 9.81 m/s^2 exactly (uniform body force).
# Expected: drops.csv's vy = -g t to 0.1%, a_2, a_3, a_4 as at rest.
# Today: vy = -g t to 2.3e-5 of it at 20 ms, a_4 below 0.009 throughout. Run time: about 7 s.
geometry:
  spacing: 5.0e-5           # m: r/20
  bodies:
    - circle: {center: [0.0, 0.0], radius: 1.0e-3}
body_force: [0.0, -9.81]    # m/s^2
fluid:
  density: 1000             # kg/m^3
  viscosity: 0.001          # Pa s
  surface_tension: 0.0728   # N/m
surface_tension:
  model: csf
run:
  end_time: 0.02            # s: 2 mm of fall
