# Two equal drops ten times as viscous as water, at rest, touching, coalesce.
# Shows: the neck between two 1 mm drops (N = 2 x 1253) widens, and the merged drop swings in
#   mode 2 about the circle of their joint area and decays (Oh = 0.031 at the merged r_eq).
# Reference: the merged circle, r_eq = sqrt(2) mm less the lattice's fill; the exact linear
#   viscous mode 2 at the particles' r_eq (docs/theory.md section 8): T_2 16.03 ms,
#   gamma_2 18.3 1/s at r_eq = 1.4120 mm.
# Target: once |a_2| < 0.05, the period within 2% and the damping within 25% of the exact.
# Today: one drop throughout, its area within 0.04%; once |a_2| < 0.05 (8 maxima, 101-158 ms)
#   the period is +0.67% and the damping +22% (22.4 1/s) of the exact at N = 2506; +1.9% and
#   +29% at N = 630 (tests/it/bodies.rs). Run time: about 75 s on 2 threads.
geometry:
  spacing: 5.0e-5           # m: r/20
  bodies:
    - circle: {center: [-1.0e-3, 0.0], radius: 1.0e-3}
    - circle: {center: [1.0e-3, 0.0], radius: 1.0e-3}
fluid:
  density: 1000             # kg/m^3
  viscosity: 0.01           # Pa s
  surface_tension: 0.0728   # N/m
surface_tension:
  model: csf
run:
  end_time: 0.16            # s: |a_2| from 0.36 to below 0.03
