# A drop resting on a 60 degree wall under gravity at a Bond number of 1.
# Shows: a 2 x 0.785 mm block of liquid (N = 629) spreading on a floor into the drop that its
#   weight and surface tension balance, flatter than the cap of its area.
# Reference: the exact 2D Young-Laplace drop of its area and angle (docs/theory.md section 3,
#   S1-S5): Bo = rho g R0^2 / sigma = 1.01 with R0 = sqrt(A / pi) = 0.707 mm; height 0.608 mm,
#   base 3.417 mm; the walls and the surface force hold the weight, rho g A = 0.231 N/m.
# Target: height and base within 3% of the exact drop; the weight held within 1%.
# Today: height +0.9%, base -1.0% at 40 ms; the weight to 0.1%; the walls alone push
#   0.341 N/m against the exact 2 w p0 = 0.357 (-4.6%). The measured angle reads 55 degrees:
#   a circle over the drop's height near the contact line fits a surface whose curvature
#   doubles from apex to wall poorly. Run time: about 10 s on 2 threads.
# g is fifteen times the Earth's, so that a millimetre drop has Bo = 1; the liquid has water's
#   density and surface tension and fifty times its viscosity (Oh = 0.22).
geometry:
  spacing: 5.0e-5           # m: the block's height over 16
  bodies:
    - rectangle: {center: [0.0, 3.927e-4], size: [2.0e-3, 7.854e-4]}
walls:
  - rectangle: {center: [0.0, -2.0e-4], size: [8.0e-3, 4.0e-4]}      # the floor, its face at y = 0
    contact_angle: 60       # degrees, inside the liquid
body_force: [0.0, -147.0]   # m/s^2
fluid:
  density: 1000             # kg/m^3
  viscosity: 0.05           # Pa s
  surface_tension: 0.0728   # N/m
surface_tension:
  model: csf
run:
  end_time: 0.04            # s
output:
  sample_interval: 5.0e-4   # s
