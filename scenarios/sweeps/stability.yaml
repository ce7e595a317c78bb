# Stability map: where CSF and IIF break as the time step and the sound speed are pushed.
# Shows: the oscillating water droplet (N = 1261, R = 2 mm, theta = 0.55 pi) for 50 ms at every
#   time step safety factor (Eq. 24) against every sound speed c_s, for CSF and IIF, with and
#   without viscosity; each run completes or fails (diverged, clumped, escaped: docs/theory.md §5).
# Reference: Eq. 24's factor 1/4 on h/c_s; the capillary limit 0.25 sqrt(rho h^3/(2 pi sigma))
#   = 1.17e-5 s caps the step whatever the factor; docs/cluster.md (inviscid CSF
#   clumps at 33 ms at c_s = 5 m/s and at 48 ms at 20 m/s; IIF needs c_s = 20 m/s).
# Expected (measured, docs/cluster.md, "Where it breaks"): viscous CSF completes at the factor 1/4 at every
#   c_s; larger factors fail at 10 and 20 m/s after a step count set by the factor (about 11,600
#   steps at 0.35, 5,000 at 0.5, 1,000 at 1.0); at 5 m/s the capillary cap holds the step and all
#   complete the 50 ms; inviscid CSF clumps at 29-35 ms; IIF fails the density limit within
#   0.08 ms at 5 m/s, and completes only at 10 m/s (factors 0.25, 0.35) and 20 m/s (0.25).
# Run time: 5 min on 2 cores (`droplet sweep scenarios/sweeps/stability.yaml --jobs 2`).
base: ../paper/oscillating_csf_1261.yaml
set:
  run.end_time: 0.05        # s: past both known clumping times
  output.sample_interval: 2.0e-4   # s: enough for the kinetic energy of the failure onset
axes:
  - key: [surface_tension, geometry.laplace_start]
    name: model
    values:
      - [{model: csf, delta: surface_spacing}, true]
      - [{model: iif, strength: 0.0274}, false]   # calibrated at Δs = 0.1 mm; IIF's p is not sigma/R_eq
    labels: [CSF, IIF]
  - key: fluid.viscosity
    name: viscosity (Pa s)
    values: [0.0, 1.0e-3]
    labels: ["0", "1e-3 (water)"]
  - key: fluid.sound_speed
    name: sound speed c_s (m/s)
    values: [5.0, 10.0, 20.0]
  - key: numerics.dt_safety
    name: time step factor (Eq. 24)
    values: [0.25, 0.35, 0.5, 0.7, 1.0]
charts:
  accuracy: []
  map: {x: time step factor (Eq. 24), y: sound speed c_s (m/s)}
output: out/sweeps/stability
