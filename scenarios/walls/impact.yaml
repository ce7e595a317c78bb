# A water drop hitting a wall at 1 m/s (We = rho U^2 D / sigma = 13.8, Re = rho U D / mu = 1000).
# Shows: a 1 mm drop, released with its lowest particles 1.5 spacings above a 90 degree floor,
#   spreading into a lamella with rims, then retracting; drops.csv gives the wetted width
#   against time, whose ratio to D is the spreading factor.
# Reference: none exact (docs/theory.md section 3, Drop impact). The drop's momentum goes into
#   the wall within D/U = 1 ms, the lamella spreads over a few D/U, and the capillary time
#   sqrt(rho R^3 / sigma) = 1.3 ms sets its retraction. The outcome (deposition or rebound)
#   is reported.
# Target: runs its 10 ms with no clumping, escape or density-limit failure; the spreading
#   factor and the outcome reported.
# Today (N = 1261): NOT MET. The largest spreading factor is 4.32 at 3.0 ms; at 5.8 ms the
#   film between the retracting rims thins to three rows and the density passes the 10% limit
#   at the default c_s = 20 m/s (twenty times U). At c_s = 28 and 34 m/s
#   (--set fluid.sound_speed=...) it runs its 10 ms (max density deviation 4.4% and 1.6%); at
#   25 m/s it clumps at 3.9 ms, as it does at half the spacing (N = 5000) at 3.9 ms. At half the speed (We 3.4): 2.66 at 3.1 ms, and it runs; at
#   twice (We 55) 6.96 at 2.5 ms, its rims fold over a pocket of gas and it clumps at 7.2 ms.
#   Run time: about 25 s on 1 thread to the failure.
geometry:
  spacing: 2.5e-5           # m: D/40
  bodies:
    - circle: {center: [0.0, 5.25e-4], radius: 5.0e-4}
      velocity: [0.0, -1.0] # m/s
walls:
  - rectangle: {center: [0.0, -2.0e-4], size: [1.0e-2, 4.0e-4]}      # the floor, its face at y = 0
    contact_angle: 90       # degrees, inside the liquid
fluid:
  density: 1000             # kg/m^3
  viscosity: 0.001          # Pa s
  surface_tension: 0.0728   # N/m
surface_tension:
  model: csf
run:
  end_time: 0.01            # s
output:
  sample_interval: 1.0e-4   # s
  snapshot_times: [0.001, 0.003, 0.006, 0.01]
