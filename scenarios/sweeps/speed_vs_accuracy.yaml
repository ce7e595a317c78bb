# Accuracy against cost: which model and resolution give an accuracy for the least compute.
# Shows: the static droplet (R = 1 mm, mu = 0.01 Pa s, 30 ms; the settled kappa R_c error) and
#   the oscillating droplet (R = 2 mm water, theta = 0.55 pi, 70 ms, two periods; the mode-2
#   period error) for CSF at Δs = 0.2, 0.1, 0.067, 0.05 mm (h/Δs = 1, and 1.3 at the middle two)
#   and IIF at Δs = 0.1 and 0.067 mm with its calibrated strengths and c_s = 20 m/s.
# Reference: kappa = 1/R_c; Eq. 34 with R and with R_eq = R + Δs/2 (docs/theory.md §7); the first
#   trough of a_2 for an oscillation too damped for a second maximum (IIF).
# Expected (measured, docs/cluster.md, "Accuracy against cost"): CSF on the Pareto front of every error
#   (kappa R_c within 0.08%, mode-2 period within 0.3% of T(R_eq) from N = 1261 on); IIF at four
#   times the particle-steps with a kappa R_c spread of 37-65% and no mode-2 period.
# Run time: 6-8 min on 2 cores (`droplet sweep scenarios/sweeps/speed_vs_accuracy.yaml`,
#   one point at a time so that every wall time is on the same 2 threads).
base: ../paper/oscillating_csf_1261.yaml
axes:
  - key: [geometry.radius, geometry.stretch_theta, fluid.viscosity, run.end_time]
    name: droplet
    values:
      - [1.0e-3, null, 1.0e-2, 0.03]                    # paper section 4.1
      - [2.0e-3, 1.7278759594743862, 1.0e-3, 0.07]     # paper section 4.2
    labels: [static, oscillating]
  - key: [surface_tension, fluid.sound_speed, geometry.laplace_start, numerics.h_over_dx, geometry.spacing]
    name: method
    values:
      - [{model: csf, delta: surface_spacing}, 5.0, true, 1.0, 2.0e-4]
      - [{model: csf, delta: surface_spacing}, 5.0, true, 1.0, 1.0e-4]
      - [{model: csf, delta: surface_spacing}, 5.0, true, 1.0, 6.666666666666667e-5]
      - [{model: csf, delta: surface_spacing}, 5.0, true, 1.0, 5.0e-5]
      - [{model: csf, delta: surface_spacing}, 5.0, true, 1.3, 1.0e-4]
      - [{model: csf, delta: surface_spacing}, 5.0, true, 1.3, 6.666666666666667e-5]
      # s_ij calibrated at Δs = 0.1 and 0.05 mm (droplet report); 0.067 mm takes the nearer.
      - [{model: iif, strength: 0.0274}, 20.0, false, 1.0, 1.0e-4]
      - [{model: iif, strength: 0.0165}, 20.0, false, 1.0, 6.666666666666667e-5]
    labels: [CSF ds=0.2mm, CSF ds=0.1mm, CSF ds=0.067mm, CSF ds=0.05mm, CSF h=1.3ds ds=0.1mm, CSF h=1.3ds ds=0.067mm, IIF ds=0.1mm, IIF ds=0.067mm]
charts:
  accuracy: [kappa_rc_error, kappa_rc_spread, mode2_period_error_vs_req, mode2_period_error_vs_r, trough_period_error_vs_req, mode2_damping_error]
output: out/sweeps/speed_vs_accuracy
