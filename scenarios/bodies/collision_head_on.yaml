# Two equal water drops collide head on.
# Shows: two 0.5 mm drops (N = 2 x 314 at r/10... see spacing) at 0.5 m/s each meet, merge and
#   swing; the Weber number We = rho (2U)^2 (2r) / sigma = 27.5 on the relative speed.
# Reference: the total momentum (zero) and angular momentum (zero) are conserved exactly.
# Expected: momentum within 1% of one drop's initial momentum, one drop after contact.
geometry:
  spacing: 2.5e-5           # m: r/20
  bodies:
    - circle: {center: [-0.6e-3, 0.0], radius: 0.5e-3}
      velocity: [0.5, 0.0]
    - circle: {center: [0.6e-3, 0.0], radius: 0.5e-3}
      velocity: [-0.5, 0.0]
fluid:
  density: 1000             # kg/m^3
  viscosity: 0.001          # Pa s
  surface_tension: 0.0728   # N/m
surface_tension:
  model: csf
run:
  end_time: 0.005           # s
