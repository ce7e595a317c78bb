# A flat sheet of water retracts from its ends: the Taylor-Culick test.
# Shows: a sheet 0.5 mm thick and 10 mm long (20 thicknesses, N = 1860) gathers its ends into
#   rims that run inwards at a constant speed.
# Reference: the Taylor-Culick speed V = sqrt(2 sigma / (rho h)) = 0.540 m/s, exact in 2D by
#   the momentum balance of the rim, for any viscosity once the rim has formed; the balance
#   itself, each half's momentum 2 sigma t while the middle is at rest, exact at every instant.
# Target: the ends' speed (drops.csv's xmax) within 5% of V once they have moved 5 h; the
#   half's momentum (the snapshots) within 1% of 2 sigma t.
# Today: completes; the half's momentum within 0.03% of 2 sigma t at 1-4 ms (at 5 ms the
#   capillary waves ahead of the rims move the middle). The ends run at 0.45-0.50 m/s from
#   1 ms on (-8% to -17% of V); the drop count reads 3 for one sample at 5.0 ms. At half the
#   spacing (N = 8184) the momentum is within 0.13%, the ends run at 0.43-0.44 m/s and a pair
#   clumps at 4.4 ms where the neck behind a rim is concave. A circular rim gathering the sheet
#   puts the end at 0.83 V once it has moved 5 h and at 0.95 V only after about 70 h
#   (docs/theory.md section 3). With a Laplace share of 0.2 in the particles the speed from 5h
#   on is -6.3%; with the leapfrog -11.8%. Twice as long (40 h, N = 3720) a pair clumps at
#   8.7 ms; 120 h long (N = 11170) at 7.7 ms. That long sheet with the Laplace share unbounded
#   above (docs/theory.md, T27) runs to 32 ms (then clumps), its ends at 0.93-0.96 V from 14 h
#   to 30 h of travel, faster than the circular rim's 0.92 V at 27 h. Run time: about 9 s.
geometry:
  spacing: 5.0e-5           # m: h/10
  bodies:
    - rectangle: {center: [0.0, 0.0], size: [1.0e-2, 5.0e-4]}
fluid:
  density: 1000             # kg/m^3
  viscosity: 0.001          # Pa s
  surface_tension: 0.0728   # N/m
surface_tension:
  model: csf
run:
  end_time: 0.008           # s: about 4.3 mm of retraction at V
output:
  snapshot_times: [0.001, 0.002, 0.003, 0.004, 0.005, 0.006, 0.007]   # s: the half sheet's momentum
