# A drop placed at 90 degrees spreading on a 30 degree wall, without gravity.
# Shows: a 2 x 0.785 mm block of liquid (the area of a half disc of 1 mm, N = 629), its sides
#   meeting the floor at 90 degrees, spreading to the cap of its area at the wall's angle;
#   drops.csv gives its base width against time.
# Reference: the circular cap of area A at theta (docs/theory.md section 3, Walls):
#   A = R^2 (theta - sin theta cos theta), R = 4.16 mm, base 2 R sin theta = 4.163 mm,
#   height R (1 - cos theta) = 0.558 mm.
# Target: the final angle within 3 degrees of the wall's, height and base within 2% of the
#   cap's.
# Today: at 40 ms 30.2 degrees, height -0.2%, base -1.2%; the base reaches 90% of the cap's at
#   8.0 ms. Until about 3.5 ms the block's corners are no cap, and the fitted circles give no
#   meaningful angle or contact points. Run time: about 20 s on 1 thread.
# The liquid has water's density and surface tension and twenty times its viscosity
#   (Oh = 0.088), so that the drop spreads within its 40 ms without swinging about its cap.
geometry:
  spacing: 5.0e-5           # m: the block's height over 16
  bodies:
    - rectangle: {center: [0.0, 3.927e-4], size: [2.0e-3, 7.854e-4]}
walls:
  - rectangle: {center: [0.0, -2.0e-4], size: [8.0e-3, 4.0e-4]}      # the floor, its face at y = 0
    contact_angle: 30       # degrees, inside the liquid
fluid:
  density: 1000             # kg/m^3
  viscosity: 0.02           # Pa s
  surface_tension: 0.0728   # N/m
surface_tension:
  model: csf
run:
  end_time: 0.04            # s
output:
  sample_interval: 2.5e-4   # s
