# Two equal water drops at rest, touching, coalesce.
# Shows: the neck between two 1 mm drops (N = 2 x 1253) widens under surface tension, the
#   merged drop swings in mode 2 about the circle of their joint area and settles.
# Reference: the merged circle, r_eq = sqrt(2) mm = 1.414 mm; its Laplace pressure
#   sigma / r_eq = 51.5 Pa; the exact linear viscous mode 2 at r_eq (docs/theory.md
#   section 8): Rayleigh's T_2 = 2 pi sqrt(rho r_eq^3 / (6 sigma)) = 16.0 ms.
# Target: one drop from the first samples on, its area constant to 0.5%.
# Today: it runs its 60 ms: the area within 0.05%, the final r_eq 1.4119 mm (the fill,
#   -0.16%), max |rho/rho0 - 1| 1.4%. The maxima of a_2 come 8.7-8.9 ms apart (T about
#   17.6 ms at a_2 0.3-0.4, +10%, most of it the amplitude's lengthening, 7-12%); a_2 falls
#   from 0.395 at 10.6 ms to 0.278 at 54.5 ms, 8 1/s against water's 2.0 1/s. The interior
#   pressure over the last quarter is 11.7% below sigma / r_eq: the drop is still swinging. At
#   N = 630 run to 200 ms it reads -22%, -7.8%, -5.6%, -3.4% and -2.3% in successive 40 ms,
#   while the largest a_2 falls from 0.61 to 0.10 (a swinging drop's mean pressure is below
#   the Laplace jump, by about a_2^2).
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
