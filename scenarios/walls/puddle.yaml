# A puddle: a drop flattened by gravity at a Bond number of 10, on a 60 degree wall.
# Shows: 1.57 mm^2 of liquid (the area of a half disc of 1 mm) released as a block of the
#   exact puddle's base, 7.44 mm by 0.21 mm, under 150 g (N = 9972, 17 rows thick), settling
#   to the 2D Young-Laplace puddle of its area and angle.
# Reference: the exact 2D sessile drop of area A at theta under g (docs/theory.md section 3,
#   S1-S5), at Bo = rho g (A/pi) / sigma = 10: height 0.2225 mm, base 7.444 mm; the
#   large-puddle limit h = 2 l_c sin(theta/2) = 0.2225 mm, l_c = sqrt(sigma / (rho g)).
# Target: height and base within 3% of the exact puddle's.
# Today: at 20 ms height -1.2%, base +2.4%, the walls and the surface force holding the weight
#   to 0.2% over 10-20 ms. At N = 629, five rows thick, it stopped 19% narrow and 25% high. The
#   fitted contact angle under gravity reads low (54.9 degrees): the circle is fitted over a
#   capillary length, over which the meniscus's curvature changes. Run time: about 20-30 min
#   on 1 thread.
geometry:
  spacing: 1.25e-5          # m: the puddle's height over 18
  bodies:
    - rectangle: {center: [0.0, 1.055e-4], size: [7.44e-3, 2.111e-4]}
walls:
  - rectangle: {center: [0.0, -1.0e-4], size: [1.2e-2, 2.0e-4]}      # the floor, its face at y = 0
    contact_angle: 60       # degrees, inside the liquid
body_force: [0.0, -1470.0]  # m/s^2
fluid:
  density: 1000             # kg/m^3
  viscosity: 0.05           # Pa s
  surface_tension: 0.0728   # N/m
surface_tension:
  model: csf
run:
  end_time: 0.02            # s
output:
  sample_interval: 5.0e-4   # s
