# Two equal water drops at rest, touching, coalesce.
# Shows: the neck between two 1 mm drops (N = 2 x 1253) widens under surface tension, the
#   merged drop swings in mode 2 about the circle of their joint area and settles.
# Reference: the merged circle, r_eq = sqrt(2) mm = 1.414 mm; its Laplace pressure
#   sigma / r_eq = 51.5 Pa; the exact linear viscous mode 2 at r_eq (docs/theory.md
#   section 8): Rayleigh's T_2 = 2 pi sqrt(rho r_eq^3 / (6 sigma)) = 16.0 ms.
# Target: one drop from the first samples on, its area constant to 0.5%.
# Today: the neck closes and the merged drop swings (a_2 0.40 at 10.5 ms, r_eq to 0.01%), then
#   a pair clumps at 12.4 ms; with numerics.clump_fraction: 0 it runs its 60 ms, mode-2 half
#   periods 8.1-9.3 ms (T about 17.6 ms at a_2 0.3-0.4, +10%), decaying 4-5 times too fast.
geometry:
  spacing: 5.0e-5           # m: r/20
  bodies:
    - circle: {center: [-1.0e-3, 0.0], radius: 1.0e-3}
    - circle: {center: [1.0e-3, 0.0], radius: 1.0e-3}
fluid:
  density: 1000             # kg/m^3
  viscosity: 0.001          # Pa s
  surface_tension: 0.0728   # N/m
surface_tension:
  model: csf
run:
  end_time: 0.06            # s: about 4 periods of the merged drop's mode 2
