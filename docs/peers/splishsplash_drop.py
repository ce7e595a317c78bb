#!/usr/bin/env python3
"""Throughput of SPlisHSPlasH (pySPlisHSPlasH wheel) on the 2D water drop of docs/peers.

Writes the drop as a Partio ASCII (.pda) point file, which SPlisHSPlasH's FluidModels
load as-is (an OBJ or PLY would be re-sampled as a mesh), builds a scene with no
boundaries and no gravity, and steps it headless. Only the stepping loop is timed;
the first --warmup steps (first neighbour search, first z-sort) are left out.

Threads: SPlisHSPlasH uses OpenMP, so set OMP_NUM_THREADS before starting Python.
Prints one 'RESULT,...' line that run.sh turns into a CSV row.
"""
import argparse
import json
import math
import os
import sys
import tempfile
import time

import numpy as np

# Surface tension methods of SPlisHSPlasH's Materials block (doc/file_format.md), each with
# its default coefficient (the method's own, not sigma in N/m): chosen so that the drop's
# inner half holds about its Laplace pressure, sigma/R = 18 Pa at R = 4 mm (15-20 Pa measured
# in the first 0.01 s, while the drop still rings). Becker & Teschner is the default: with
# Akinci's the particles pair up and the drop swells by a few per cent within 0.005 s (its
# cohesion kernel here lacks the short-range offset), Becker's keeps a clean lattice.
# salva2d runs the same Becker model with the same coefficient and kernel.
SURFACE_TENSION = {0: ("None", 0.0), 1: ("Becker & Teschner 2007", 0.09), 2: ("Akinci et al. 2013", 5.0e-4)}


def ring_disc(radius, spacing):
    """The engine's concentric-ring packing: ring k at k*spacing with 6k particles."""
    rings = int(round(radius / spacing))
    pts = [(0.0, 0.0)]
    for k in range(1, rings + 1):
        n = 6 * k
        for j in range(n):
            a = 2.0 * math.pi * j / n
            pts.append((k * spacing * math.cos(a), k * spacing * math.sin(a)))
    return np.array(pts)


def lattice_disc(radius, spacing):
    """A square lattice of the same spacing cut to the disc, its points at cell centres so
    that no lone point sticks out on the axes."""
    m = int(math.ceil(radius / spacing))
    i = (np.arange(-m, m) + 0.5) * spacing
    x, y = np.meshgrid(i, i)
    keep = x**2 + y**2 <= radius**2 * (1 + 1e-9)
    return np.column_stack([x[keep], y[keep]])


def particle_area(a, n):
    """The area, hence the mass rho0 * area, given to each particle: its share of the disc,
    spacing^2 on the lattice or pi R_eq^2 / N with R_eq = R + spacing/2 on the rings (the
    engine's), less 0.3%. The drop then starts 0.2% under rest density: solvers whose
    pressure is never negative (this WCSPH, salva's DFSPH) get no initial push, which would
    rebound as tension they cannot hold and open voids; the cohesion settles it instead."""
    share = a.spacing**2 if a.packing == "lattice" else math.pi * (a.radius + 0.5 * a.spacing) ** 2 / n
    return 0.997 * share


def write_pda(path, xy):
    # Partio's ASCII reader wants exactly this header; z = 0 for the 2D solver.
    with open(path, "w") as f:
        f.write("ATTRIBUTES\n position\nTYPES\n V\n")
        f.write(f"NUMBER_OF_PARTICLES: {len(xy)}\nBEGIN DATA\n")
        for x, y in xy:
            f.write(f"{x:.9e} {y:.9e} 0\n")


def scene(a, pda):
    c = a.sound_speed
    # Tait EOS p = B((rho/rho0)^7 - 1) with B = rho0 c^2 / 7, as a WCSPH engine would set it.
    stiffness = a.density * c * c / 7.0
    return {
        "Configuration": {
            "sim2D": True,
            "particleRadius": a.particle_radius,
            "simulationMethod": 0,          # WCSPH
            "WCSPH": {"stiffness": stiffness, "exponent": 7},
            "gravitation": [0, 0, 0],
            "timeStepSize": a.dt,
            "cflMethod": 0,                 # fixed step: its CFL only sees velocity, not c
            "cflMaxTimeStepSize": a.dt,
            "boundaryHandlingMethod": 0,    # no walls: particle boundaries then cost nothing,
                                            # the default volume maps still sweep every particle
            "stopAt": 1.0e9,                # stopped from the step callback instead
            "enablePartioExport": False,
            "enableVTKExport": False,
        },
        "Materials": [{
            "id": "Fluid",
            "density0": a.density,
            "viscosityMethod": 1,           # Standard: the Monaghan-style SPH Laplacian
            "Standard viscosity": {"viscosity": a.viscosity / a.density},  # kinematic
            "surfaceTensionMethod": a.surface_tension_method,
            SURFACE_TENSION[a.surface_tension_method][0]: {"surfaceTension": a.surface_tension},
        }],
        "FluidModels": [{"particleFile": pda, "id": "Fluid"}],
    }


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--radius", type=float, default=4.0e-3, help="drop radius (m)")
    p.add_argument("--spacing", type=float, default=1.0e-4, help="particle spacing (m)")
    p.add_argument("--packing", choices=["lattice", "rings"], default="lattice")
    p.add_argument("--particle-radius", type=float, default=None,
                   help="SPlisHSPlasH particleRadius (m); default: see particle_area()")
    p.add_argument("--density", type=float, default=1000.0)
    p.add_argument("--viscosity", type=float, default=1.0e-3, help="dynamic (Pa s)")
    p.add_argument("--sound-speed", type=float, default=10.0, help="sets the WCSPH stiffness (m/s)")
    p.add_argument("--dt", type=float, default=2.5e-6, help="fixed time step (s): 0.25 spacing / c")
    p.add_argument("--surface-tension-method", type=int, choices=sorted(SURFACE_TENSION), default=1)
    p.add_argument("--surface-tension", type=float, default=None,
                   help="the method's own coefficient (not sigma in N/m); default: see SURFACE_TENSION")
    p.add_argument("--steps", type=int, default=1000)
    p.add_argument("--warmup", type=int, default=10)
    p.add_argument("--workdir", default=None, help="scratch for scene, points and log")
    p.add_argument("--save-positions", default=None, help="write the final x y z to this text file")
    a = p.parse_args()
    a.warmup = max(a.warmup, 1)  # the clock starts in the callback after a step
    if a.surface_tension is None:
        a.surface_tension = SURFACE_TENSION[a.surface_tension_method][1]
    work = a.workdir or tempfile.mkdtemp(prefix="splash-drop-")
    os.makedirs(work, exist_ok=True)
    xy = (ring_disc if a.packing == "rings" else lattice_disc)(a.radius, a.spacing)
    if a.particle_radius is None:
        # SPlisHSPlasH's only handle on a particle's mass: it gives a 2D particle the area
        # (2r)^2 and the mass rho0 (2r)^2.
        a.particle_radius = 0.5 * math.sqrt(particle_area(a, len(xy)))
    pda = os.path.join(work, "drop.pda")
    write_pda(pda, xy)
    scene_file = os.path.join(work, "drop.json")
    with open(scene_file, "w") as f:
        json.dump(scene(a, pda), f, indent=1)

    # Imported late so that --help works without the wheel.
    import pysplishsplash as sph

    base = sph.Exec.SimulatorBase()
    base.init(sceneFile=scene_file, useCache=False, outputDir=os.path.join(work, "out"),
              initialPause=False, useGui=False, stopAt=1.0e9)
    base.initSimulation()

    state = {"n": 0, "t0": None, "t1": None}

    def on_step():
        # Runs after every step inside SPlisHSPlasH's own headless loop.
        state["n"] += 1
        if state["n"] == a.warmup:
            state["t0"] = time.perf_counter()
        elif state["n"] == a.warmup + a.steps:
            state["t1"] = time.perf_counter()
            base.setValueFloat(base.STOP_AT, 1.0e-30)  # loop ends before the next step

    base.setTimeStepCB(on_step)
    base.runSimulation()

    sim = sph.Simulation.getCurrent()
    fluid = sim.getFluidModel(0)
    n = fluid.numActiveParticles()
    pos = np.array([fluid.getPosition(i) for i in range(n)])
    vel = np.array([fluid.getVelocity(i) for i in range(n)])
    rho = np.array([fluid.getDensity(i) for i in range(n)])
    if a.save_positions:
        np.savetxt(a.save_positions, pos)
    wall = state["t1"] - state["t0"]
    simulated = sph.TimeManager.getCurrent().getTime()
    lo, hi = pos[:, :2].min(axis=0), pos[:, :2].max(axis=0)
    # Mean pressure of the inner half from the same Tait law: a drop in equilibrium holds
    # its Laplace pressure sigma/R (18 Pa at R = 4 mm, 9 Pa at 8 mm) there.
    centre = pos[:, :2].mean(axis=0)
    inner = np.linalg.norm(pos[:, :2] - centre, axis=1) < 0.5 * a.radius
    p_inner = (a.density * a.sound_speed**2 / 7.0 * ((rho[inner] / a.density) ** 7 - 1.0)).mean()
    # Stays a drop: its RMS radius barely moves and no particle has left it.
    r_now = np.linalg.norm(pos[:, :2] - centre, axis=1)
    rms_ratio = math.sqrt((r_now**2).mean() / (np.linalg.norm(xy, axis=1) ** 2).mean())
    outside = int((r_now > 1.2 * (a.radius + a.spacing)).sum())
    base.cleanup()

    threads = os.environ.get("OMP_NUM_THREADS", str(os.cpu_count()))
    print(f"particles {n}, steps {a.steps} (+{a.warmup} warm-up), dt {a.dt:g} s, "
          f"simulated {simulated:.6g} s, threads {threads}, particle radius {a.particle_radius*1e3:.5f} mm")
    print(f"bounding box x [{lo[0]*1e3:.4f}, {hi[0]*1e3:.4f}] mm, y [{lo[1]*1e3:.4f}, {hi[1]*1e3:.4f}] mm "
          f"(start radius {a.radius*1e3:g} mm), max speed {np.linalg.norm(vel, axis=1).max():.4g} m/s, "
          f"density {rho.min():.1f}..{rho.max():.1f} kg/m^3, inner pressure {p_inner:.3g} Pa")
    print(f"wall {wall:.3f} s, {n * a.steps / wall:.4g} particle-steps/s")
    print(f"RMS radius {rms_ratio:.4f} of the start's, {outside} particles beyond 1.2 (R + spacing)")
    stable = bool(np.all(np.isfinite(pos)) and abs(rms_ratio - 1.0) < 0.1 and outside == 0)
    print(f"RESULT,{n},{a.steps},{wall:.6f},{n * a.steps / wall:.1f},{'stable' if stable else 'UNSTABLE'}")
    return 0 if stable else 1


if __name__ == "__main__":
    sys.exit(main())
