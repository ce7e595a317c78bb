# The period's two parts: its error at vanishing amplitude (the engine's) and its nonlinear
#   lengthening with the release amplitude (the physics'), over the resolution.
# Shows: glycerol-water 60% (the liquids matrix's scene, Oh = 0.027, physics-only, the
#   defaults) released from the Eq. 33 stretch at theta = 0.52 pi to 0.65 pi (the mode-2
#   amplitude a_2/R from 0.031 to 0.25), at N = 331 to 4921, for 0.14 s (4.5 periods).
# Reference: the exact linear mode-2 period at R_eq (docs/theory.md §8; 0.031189 s at N = 1261): the
#   column mode2_period_error_vs_exact_req; the linear theory holds as a_2 -> 0.
# Expected (measured, docs/sweeps/period_bias.csv, docs/liquids.md): at N = 1261 the error
#   is -0.69%, -0.44%, +0.28% and +1.45% from 0.52 pi to 0.65 pi, close to linear in (a_2/R)^2 (about +40% of the period per unit); at 0.52 pi it is
#   +0.03%, -0.69%, -0.87% and -0.94% at N = 331, 1261, 2791 and 4921: the small-amplitude
#   period is short, by about 1% as Δs -> 0, and the paper's amplitude (0.55 pi) hides a
#   third of that.
# Run time: about 13 min on 2 cores (`droplet sweep scenarios/sweeps/period_bias.yaml --jobs 2`).
base: ../liquids/glycerol_water_60.yaml
set:
  run.end_time: 0.14        # s
axes:
  - key: geometry.spacing
    name: spacing (m)
    values: [2.0e-4, 1.0e-4, 6.666666666666667e-5, 5.0e-5]
    labels: [N = 331, N = 1261, N = 2791, N = 4921]
  - key: geometry.stretch_theta
    name: eccentricity theta (Eq. 33)
    values: [1.6336281798666925, 1.7278759594743864, 1.8849555921538759, 2.0420352248333655]
    labels: [0.52 pi, 0.55 pi, 0.60 pi, 0.65 pi]
charts:
  accuracy: [mode2_period_error_vs_exact_req, mode2_damping_error_vs_exact_req]
