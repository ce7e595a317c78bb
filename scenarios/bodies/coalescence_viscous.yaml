# Two equal touching drops of a liquid 290 times as viscous as water coalesce (Oh = 1.08).
# Shows: the neck between two 1 mm cylinders (N = 2 x 1253, a / Δs = 20) widening in
#   viscous flow, inertia small (the neck's Reynolds number sigma rho a / mu^2 = 1 / Oh^2 = 0.86).
# Reference: Hopper's exact plane-Stokes coalescence (docs/theory.md section 3): the neck
#   half-width r_n against tau = sigma t / (mu a), mu a / sigma = 4 ms; the snapshots are at
#   tau = 0.2, 0.3, 0.5, 0.75, 1, 1.5, 2, where r_n / a = 0.266, 0.364, 0.529, 0.694, 0.826,
#   1.017, 1.144.
# Target: r_n within 10% of Hopper's over 0.2 <= tau <= 2, closer at finer spacing.
# Today: within 10% from tau = 0.75 on (+4.2%, +0.2%, -0.5%, +1.1% at 0.75, 1, 1.5, 2), but
#   ahead before (+65% at 0.2, +37% at 0.3, +14% at 0.5): the line tension bridges the gap
#   between the drops where it is under 2.5h, so the neck opens to about 0.4 a at once,
#   closing pockets of vacuum behind the bridge. At a / Δs = 10: +74% at 0.2, then within 5%
#   from 0.75. At a / Δs = 40 (N = 10066, 4.6 min on 2 threads): +41% at 0.2, +23% at 0.3,
#   +8.0% at 0.5, then within 2.6%. The early error falls slowly (by 0.88, then 0.63, as Δs
#   halves): the waist's radius of curvature, 0.005 a at tau = 0.2, is far below any Δs here.
#   IIF (strength 0.017) stalls at 0.5 a (-54% at tau = 2).
geometry:
  spacing: 5.0e-5           # m: a/20
  bodies:
    - circle: {center: [-1.0e-3, 0.0], radius: 1.0e-3}
    - circle: {center: [1.0e-3, 0.0], radius: 1.0e-3}
fluid:
  density: 1000             # kg/m^3
  viscosity: 0.2912         # Pa s: mu a / sigma = 4 ms
  surface_tension: 0.0728   # N/m
surface_tension:
  model: csf
run:
  end_time: 0.008           # s: tau = 2
output:
  snapshot_times: [0.0008, 0.0012, 0.002, 0.003, 0.004, 0.006, 0.008]
