# Two equal water drops collide off centre.
# Shows: two 0.5 mm drops (N = 2508) at 0.5 m/s each meet with their centres half a diameter
#   apart across the flow (impact parameter B = 0.5), merge and spin; We = rho (2U)^2 (2r) /
#   sigma = 13.7 on the relative speed and the diameter.
# Reference: the total momentum (zero) and the angular momentum about the origin, -m U b =
#   -1.963e-7 kg m^2/s per m of depth (m one drop's mass, U = 0.5 m/s, b = 0.5 mm), are
#   conserved exactly by the equations.
# Target: momentum within 1% of one drop's initial momentum, angular momentum within 2%.
# Today: the fill's angular momentum is -1.9587e-7 (-0.2%); one drop from 0.4 ms on; it runs
#   its 5 ms: momentum zero to 2e-18 kg m/s per m, angular momentum within 1.0% of its start
#   (shifting moves it), max |rho/rho0 - 1| 3.9%. At twice the speeds (We = 55, N = 626) the
#   merged drop stretches and separates into two drops and three satellites at 3.7 ms, and a
#   5-particle satellite clumps under its own surface force 13 us later (the leapfrog: at
#   3.4 ms; c_s 80 m/s in place of 40: runs its 5 ms).
geometry:
  spacing: 2.5e-5           # m: r/20
  bodies:
    - circle: {center: [-0.6e-3, 0.25e-3], radius: 0.5e-3}
      velocity: [0.5, 0.0]
    - circle: {center: [0.6e-3, -0.25e-3], radius: 0.5e-3}
      velocity: [-0.5, 0.0]
fluid:
  density: 1000             # kg/m^3
  viscosity: 0.001          # Pa s
  surface_tension: 0.0728   # N/m
surface_tension:
  model: csf
run:
  end_time: 0.005           # s
