# Two water drops at rest, of radii 1 mm and 0.5 mm, touching, coalesce.
# Shows: the neck between a drop and one of half its radius (N = 1568) widens, the small drop
#   empties into the large and the merged drop swings in mode 2 about the circle of their joint
#   area.
# Reference: the merged circle, r_eq = sqrt(1.25) mm = 1.118 mm; its Laplace pressure
#   sigma / r_eq = 65.1 Pa; the exact linear viscous mode 2 at r_eq (docs/theory.md
#   section 8): Rayleigh's T_2 = 2 pi sqrt(rho r_eq^3 / (6 sigma)) = 11.2 ms.
# Target: one drop from the first samples on, its area constant to 0.5%.
# Today: one drop from 0.4 ms on; it runs its 30 ms: the area within 0.03%, the final r_eq
#   1.1169 mm (the lattice's fill, -0.1%), max |rho/rho0 - 1| 1.5%. The maxima of a_2 come
#   6 ms apart at a_2 about 0.2 (T about 12 ms, +7%, of which the amplitude's lengthening is
#   about 3%); a_2 falls from 0.20 to 0.165 between 12.5 and 24.4 ms, 15 1/s against water's
#   3.2 1/s.
geometry:
  spacing: 5.0e-5           # m: the small drop's r/10
  bodies:
    - circle: {center: [-1.0e-3, 0.0], radius: 1.0e-3}
    - circle: {center: [0.5e-3, 0.0], radius: 0.5e-3}
fluid:
  density: 1000             # kg/m^3
  viscosity: 0.001          # Pa s
  surface_tension: 0.0728   # N/m
surface_tension:
  model: csf
run:
  end_time: 0.03            # s: about 2.5 periods of the merged drop's mode 2
