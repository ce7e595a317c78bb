# A drop resting on a wall at a contact angle of 60 degrees, without gravity.
# Shows: a 2 x 0.785 mm block of liquid on a floor (the area of a half disc of 1 mm, N = 2516)
#   spreading from its 90 degree corners to the cap of its area at the wall's angle.
# Reference: the circular cap of area A at theta (docs/theory.md section 3, Walls):
#   A = R^2 (theta - sin theta cos theta), base 2 R sin theta = 2.771 mm, height
#   R (1 - cos theta) = 0.800 mm; the walls push 2 sigma sin theta per metre of depth.
# Target: the measured angle within 3 degrees of the wall's, height and base within 2% of
#   the cap's, the walls' and the surface force's sum within 1% of 2 sigma sin theta.
# Today (measured at C = 1, before T38 set 0.3): 60.3 degrees, height +0.3%, base -0.5% at
#   30 ms; the walls' force -2.0% off 2 sigma sin theta; with the surface force it sums to
#   2e-4 of it. On other walls (--set walls=[...]) 46.4 to 148.9 degrees at 45 to 150, the
#   height within 1.9% and the base within 2.3% (+3.0% at 150); 31.0 degrees at 80 ms at 30,
#   still spreading (docs/theory.md section 2, Contact line). `droplet report` runs it at
#   30 to 150 degrees at N = 629. Run time: about 90 s on 2 threads.
# The liquid has water's density and surface tension and fifty times its viscosity
#   (Oh = 0.22), so that the drop settles within its 30 ms.
geometry:
  spacing: 2.5e-5           # m: the block's height over 31
  bodies:
    - rectangle: {center: [0.0, 3.927e-4], size: [2.0e-3, 7.854e-4]}
walls:
  - rectangle: {center: [0.0, -2.0e-4], size: [6.0e-3, 4.0e-4]}      # the floor, its face at y = 0
    contact_angle: 60       # degrees, inside the liquid
fluid:
  density: 1000             # kg/m^3
  viscosity: 0.05           # Pa s
  surface_tension: 0.0728   # N/m
surface_tension:
  model: csf
run:
  end_time: 0.03            # s
output:
  sample_interval: 5.0e-4   # s
