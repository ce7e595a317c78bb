//! Energy of an inviscid drop with no surface tension, set in motion by a straining flow:
//! kinetic plus internal energy (the Tait equation of state, Eq. 3) is the whole energy, and
//! the only forces are the pressure pairs of Eq. 15. Velocity Verlet on the summed density
//! conserves it to its time step's bounded error; the leapfrog on continuity does not.

use crate::common;

use droplet_systems::Simulation;
use droplet_systems::params::{Discretisation, Fluid, Integrator, Layout, Numerics, Scales};
use droplet_systems::particles::components::{PreviousVelocity, Velocity};
use droplet_systems::particles::packing::{ring_area_per_particle, ring_packing};
use droplet_systems::surface_tension::SurfaceTension;

const RINGS: usize = 11;
const SPACING: f64 = 1e-4;
const DT: f64 = 5e-6;
/// Strain rate of the start (1/s): speeds up to 5 mm/s on the 1 mm drop.
const STRAIN: f64 = 5.0;

fn fluid() -> Fluid {
    Fluid { density: 1000.0, viscosity: 0.0, surface_tension: 0.0, sound_speed: 5.0 }
}

fn simulation(integrator: Integrator) -> Simulation {
    let radius = SPACING * (RINGS - 1) as f64;
    let x = ring_packing(radius, RINGS);
    // No shifting: it moves particles outside the equations of motion, so it is no energy's.
    let numerics = Numerics { integrator, fixed_dt: Some(DT), shifting: Some(0.0), ..Default::default() };
    let area_per_particle = ring_area_per_particle(radius, SPACING, x.len());
    let layout = Layout {
        spacing: SPACING,
        area_per_particle,
        initial_pressure: 0.0,
        scales: Scales::drop(radius, radius + 0.5 * SPACING),
    };
    let mut sim =
        Simulation::new(&x, Discretisation::new(fluid(), numerics, layout), &SurfaceTension::None {});
    let w = &mut sim.world;
    let mut q = w
        .query::<(&droplet_systems::particles::components::Position, &mut Velocity, &mut PreviousVelocity)>();
    for (x, mut v, mut v_prev) in q.iter_mut(w) {
        v.0 = STRAIN * glam::DVec2::new(x.0.x, -x.0.y);
        v_prev.0 = v.0;
    }
    sim
}

fn energy(sim: &mut Simulation, integrator: Integrator) -> f64 {
    common::kinetic_and_internal(sim, integrator, DT)
}

/// (largest |E - E_0| over the first half, over the second half) of 4000 steps (20 ms), as
/// fractions of E_0.
fn energy_errors(integrator: Integrator) -> (f64, f64) {
    let mut sim = simulation(integrator);
    sim.step();
    let e0 = energy(&mut sim, integrator);
    let (mut first, mut second) = (0.0f64, 0.0f64);
    for step in 1..4000 {
        sim.step();
        assert!(sim.diagnostics().failure.is_none(), "{:?}", sim.diagnostics().failure);
        let error = (energy(&mut sim, integrator) - e0).abs() / e0;
        if step < 2000 { first = first.max(error) } else { second = second.max(error) }
    }
    (first, second)
}

/// Measured: Verlet 1.5e-6 in the first half and 1.3e-6 in the second (bounded, no drift);
/// the leapfrog 1.3e-4 and 4.7e-4 (growing).
#[test]
fn verlet_keeps_the_energy_of_a_pressure_driven_flow() {
    let (first, second) = energy_errors(Integrator::Verlet);
    // A symplectic step's error is O(dt^2) and bounded: 1e-5 is 7 times the measured one and
    // 13 times below the leapfrog's first half.
    assert!(first < 1e-5, "largest energy error in the first 10 ms: {first:e}");
    // No drift: the second half's error no larger than the first's, with a margin for the
    // error's own oscillation.
    assert!(second < 1.5 * first.max(1e-7), "energy error grew from {first:e} to {second:e}");
}
