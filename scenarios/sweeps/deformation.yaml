# Stability map: where CSF and IIF break as the initial deformation grows.
# Shows: the oscillating water droplet (N = 1261, R = 2 mm) released from the Eq. 33 stretch at
#   eccentricities theta = 0.55 pi (the paper's, semi-axes 1.08 R and 0.92 R) to 0.95 pi
#   (semi-axes 3.6 R and 0.28 R), at c_s = 5 and 20 m/s, for 50 ms at the paper's time step
#   factor 1/4; each run completes or fails (diverged, clumped, escaped: docs/theory.md §5).
# Reference: Eq. 33; the fastest speed of the release grows with the deformation, and c_s must
#   stay at least ten times it (docs/theory.md §4).
# Expected (measured, docs/cluster.md, "Where it breaks"): CSF completes only at 0.55 pi and clumps from
#   0.65 pi (at 13-21 ms; within 3 ms from 0.85 pi, where the tips are under-resolved); IIF at
#   20 m/s completes up to 0.85 pi and clumps at 0.95 pi; IIF fails at once at 5 m/s.
# Run time: 2 min on 2 cores (`droplet sweep scenarios/sweeps/deformation.yaml --jobs 2`).
base: ../paper/oscillating_csf_1261.yaml
set:
  run.end_time: 0.05        # s: nearly two periods of the paper's case
  output.sample_interval: 2.0e-4   # s
axes:
  - key: [surface_tension, geometry.laplace_start]
    name: model
    values:
      - [{model: csf, delta: surface_spacing}, true]
      - [{model: iif, strength: 0.0274}, false]   # calibrated at Δs = 0.1 mm
    labels: [CSF, IIF]
  - key: fluid.sound_speed
    name: sound speed c_s (m/s)
    values: [5.0, 20.0]
  - key: geometry.stretch_theta
    name: eccentricity theta (Eq. 33)
    values: [1.7278759594743862, 2.0420352248333655, 2.356194490192345, 2.670353755551324, 2.9845130209103035]
    labels: [0.55 pi, 0.65 pi, 0.75 pi, 0.85 pi, 0.95 pi]
charts:
  accuracy: []
  map: {x: eccentricity theta (Eq. 33), y: sound speed c_s (m/s)}
output: out/sweeps/deformation
