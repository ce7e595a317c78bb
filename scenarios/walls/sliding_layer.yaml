# A viscous layer sliding on a floor.
# Shows: a 4 mm long, 0.5 mm thick layer ten times as viscous as water, released at 1 cm/s
#   along a no-slip floor, shears at the floor and slows.
# Reference: Stokes's first problem, the floor's impulse on the layer 2 mu U L sqrt(t/(pi nu))
#   per metre of depth while the shear layer sqrt(nu t) is thin against the layer (0.14 mm
#   at 2 ms); on a free-slip floor none (`--set "walls=[{rectangle: {center: [0.0, -2.0e-4],
#   size: [6.0e-3, 4.0e-4]}, contact_angle: 90, slip: free_slip}]"`).
# Target: within 3% from 0.2 ms on; free slip, under 1e-3 of it.
# Today (N = 3129): -1.5% at 0.2 ms, -0.5% to -0.8% from 0.4 ms to 2 ms; free slip loses
#   3.7e-4 of the no-slip loss. Run time: about 7 s on 2 threads.
geometry:
  spacing: 2.5e-5           # m: the layer's thickness / 20
  bodies:
    - rectangle: {center: [0.0, 2.5e-4], size: [4.0e-3, 5.0e-4]}
      velocity: [0.01, 0.0]
walls:
  - rectangle: {center: [0.0, -2.0e-4], size: [6.0e-3, 4.0e-4]}
    contact_angle: 90
    slip: no_slip
fluid:
  density: 1000             # kg/m^3
  viscosity: 0.01           # Pa s
  surface_tension: 0.0728   # N/m
surface_tension:
  model: none
run:
  end_time: 0.002           # s
