# Water at rest in a tank under gravity.
# Shows: a 4 mm wide, 2 mm deep pool of water between a floor and two side walls, released
#   at uniform density, settling to its hydrostatic state.
# Reference: p = rho0 g (H - y), H the liquid's height to its top row's half row; the walls
#   push the weight, rho0 g A per metre of depth (force balance at rest).
# Target: the walls' force within 1% of the weight, dp/dy within 3% of rho0 g, the floor's
#   pressure within 1% of rho0 g H, no liquid past a face, spurious speed below
#   1e-3 sqrt(gH) after settling.
# Today (N = 3182; N = 777 at 0.1 mm): the weight to 3e-6 of it; dp/dy +0.57% (+0.47%), the
#   kernel's first moment on the lattice at h = dx; the floor +0.5%. The spurious speed is
#   1e-3 sqrt(gH) at 40 ms, then the lattice's rows slip from a top corner and lift it to
#   1.2e-2 at 75 ms; 1.5e-3 at 0.5 s (N = 777). Run time: about 1 min for 50 ms on 2 threads.
geometry:
  spacing: 5.0e-5           # m: H/40
  bodies:
    - rectangle: {center: [0.0, 1.0e-3], size: [4.0e-3, 2.0e-3]}
walls:
  - rectangle: {center: [0.0, -2.0e-4], size: [4.8e-3, 4.0e-4]}      # the floor
    contact_angle: 90
  - rectangle: {center: [-2.2e-3, 1.5e-3], size: [4.0e-4, 3.0e-3]}   # the left side
    contact_angle: 90
  - rectangle: {center: [2.2e-3, 1.5e-3], size: [4.0e-4, 3.0e-3]}    # the right side
    contact_angle: 90
body_force: [0.0, -9.81]    # m/s^2
fluid:
  density: 1000             # kg/m^3
  viscosity: 0.001          # Pa s
  surface_tension: 0.0728   # N/m
surface_tension:
  model: none
run:
  end_time: 0.05            # s
