# A flat sheet of water retracts from its ends: the Taylor-Culick test.
# Shows: a sheet 0.5 mm thick and 10 mm long (20 thicknesses, N = 1860) gathers its ends into
#   rims that run inwards at a constant speed.
# Reference: the Taylor-Culick speed V = sqrt(2 sigma / (rho h)) = 0.540 m/s, exact in 2D by
#   the momentum balance of the rim, for any viscosity once the rim has formed.
# Target: the ends' speed (drops.csv's xmax) within 5% of V once they have moved 5 h.
# Today: completes; the ends run at 0.45-0.50 m/s from 1 ms on (-8% to -17% of V); the
#   drop count reads 3 for one sample at 5.0 ms. At half the spacing (N = 8184) they run at
#   0.42-0.44 m/s and a pair clumps at 7.2 ms: not converging to V. The speed over each
#   millisecond from 1 ms on: 0.83-0.92 V; with a Laplace share of 0.2 in the particles 0.84-0.93
#   (-6.3% from 5h on); with the leapfrog -11.8%. Twice as long (40 h, N = 3720) a pair clumps
#   at 8.7 ms. Run time: about 9 s.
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
