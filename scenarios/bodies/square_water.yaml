# A square of water relaxing to a circle: the field's standard test of a surface force.
# Shows: a 2 mm square (N = 1554) rounds its corners and oscillates in mode 4 about the circle
#   of its area, damped by its viscosity.
# Reference: the circle of the square's area, r_eq = L / sqrt(pi) = 1.1284 mm, and the exact
#   linear viscous mode 4 at r_eq (docs/theory.md section 8): Rayleigh's 2D period
#   T_4 = 2 pi sqrt(rho r_eq^3 / (60 sigma)) = 3.59 ms, Oh = 3.5e-3.
# Target: r_eq within 0.5% (drops.csv), a_4 from 0.137 (the square's own) decaying; the mode-4
#   period within 2% of T_4 once a_4 < 0.05.
# Today: the particles' r_eq 1.11204 mm (the lattice's half row at the edge), -0.02% at 20 ms;
#   |a_4| has its maxima every 1.80-1.90 ms (a period of about 3.64 ms at a_4 0.06-0.13, the
#   samples 0.1 ms apart) and decays at 49 1/s, 2.5 times the linear viscous 19.4 1/s at
#   that r_eq: period and damping not yet validated. Run time: about 9 s.
geometry:
  spacing: 5.0e-5           # m: L/40
  bodies:
    - rectangle: {center: [0.0, 0.0], size: [2.0e-3, 2.0e-3]}
fluid:
  density: 1000             # kg/m^3
  viscosity: 0.001          # Pa s
  surface_tension: 0.0728   # N/m
surface_tension:
  model: csf
run:
  end_time: 0.02            # s: about 5.5 periods of mode 4
