# Two equal water drops collide head on.
# Shows: two 0.5 mm drops (N = 2508) at 0.5 m/s each meet, merge and swing; the Weber number
#   We = rho (2U)^2 (2r) / sigma = 13.7 on the relative speed and the diameter.
# Reference: the total momentum (zero) is conserved exactly; the angular momentum is the
#   lattice fill's (not zero: the fill is not mirror-symmetric) and shifting changes it.
# Target: momentum within 1% of one drop's initial momentum, one drop after contact.
# Today: completes, one drop from 0.2 ms on; momentum zero to 1e-17 kg m/s per m; angular
#   momentum 9.3e-10 at the start, moving by 8e-10 (0.3% of one drop's p r); max
#   |rho/rho0 - 1| 3.8%. Run time: about 12 s. Faster (the velocities edited): at 1 m/s each
#   (We = 55, c_s 40 m/s) one drop from 0.1 ms, then a pair clumps at 3.7 ms (at N = 630:
#   1.2 ms, on the surface where a rim pinches; there c_s 50, 60 and 80 m/s run 5 ms and 70
#   fails at 3.1 ms, and the leapfrog runs 5 ms); at 2 m/s (We =
#   220) one drop from 0.1 ms spreads into a sheet that breaks into 4 drops by 0.7 ms, and a pair
#   clumps at 2.3 ms.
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
