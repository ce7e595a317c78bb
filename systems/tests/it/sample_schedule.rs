//! The schedules around a step: the sample systems see the probed surface, shifting reads the
//! same free surface under every model, and the probe writes no rate.

use bevy_ecs::prelude::*;
use droplet_systems::Simulation;
use droplet_systems::integrate::SimClock;
use droplet_systems::params::{Discretisation, Integrator, Scales};
use droplet_systems::params::{Fluid, Layout, Numerics};
use droplet_systems::particles::components::Curvature;
use droplet_systems::particles::packing;
use droplet_systems::surface_tension::SurfaceTension;
use glam::DVec2;

#[derive(Resource, Default)]
struct Seen(Vec<(u64, usize)>);

fn small_droplet(model: &SurfaceTension, numerics: Numerics) -> Simulation {
    let fluid = Fluid { density: 1000.0, viscosity: 1e-3, surface_tension: 0.07, sound_speed: 5.0 };
    let spacing = 1e-4;
    let x = packing::ring_packing(5.0 * spacing, 6);
    let layout = Layout {
        spacing,
        area_per_particle: std::f64::consts::PI * (5.5 * spacing).powi(2) / x.len() as f64,
        initial_pressure: 0.0,
        scales: Scales::drop(5.0 * spacing, 5.5 * spacing),
    };
    let disc = Discretisation::new(fluid, numerics, layout);
    Simulation::new(&x, disc, model)
}

/// The sample schedule runs after the probe, on the probed state, and only when asked.
#[test]
fn sample_systems_see_the_probed_surface() {
    let mut sim = small_droplet(&SurfaceTension::None {}, Numerics::default());
    sim.world.insert_resource(Seen::default());
    sim.add_sample_systems(|q: Query<&Curvature>, clock: Res<SimClock>, mut seen: ResMut<Seen>| {
        seen.0.push((clock.step, q.iter().filter(|k| k.0 > 0.0).count()));
    });
    sim.step();
    assert!(sim.world.resource::<Seen>().0.is_empty(), "a step runs no sample system");
    sim.sample();
    let seen = &sim.world.resource::<Seen>().0;
    assert_eq!(seen.len(), 1);
    // The outer ring of 30 particles is the surface, with positive curvature.
    assert_eq!(seen[0], (1, 30));
}

/// Shifting reads the free surface the CSF model finds, and finds its own for IIF: the
/// first step's shift, from the same positions, is the same under both and not zero.
#[test]
fn shifting_reads_the_same_free_surface_under_every_model() {
    use droplet_systems::particles::components::ShiftDirection;
    let shifted = Numerics { shifting: Some(1.0), ..Default::default() };
    let first_shift = |model: &SurfaceTension| {
        let mut sim = small_droplet(model, shifted.clone());
        sim.step();
        let w = &mut sim.world;
        w.query::<&ShiftDirection>().iter(w).map(|d| d.0).collect::<Vec<_>>()
    };
    let csf = first_shift(&SurfaceTension::Csf(droplet_systems::surface_tension::csf::CsfParams {
        delta: Default::default(),
    }));
    let iif = first_shift(&SurfaceTension::Iif(droplet_systems::surface_tension::iif::IifParams {
        strength: 1e-3,
    }));
    assert!(csf.iter().any(|d| *d != DVec2::ZERO));
    assert_eq!(csf, iif);
}

/// The probe measures the surface and leaves the rates the step computed alone (the
/// leapfrog's, which has a density rate).
#[test]
fn the_probe_writes_no_rate() {
    use droplet_systems::particles::components::{Acceleration, DensityRate};
    let leapfrog = Numerics { integrator: Integrator::Leapfrog, ..Default::default() };
    let mut sim = small_droplet(
        &SurfaceTension::Iif(droplet_systems::surface_tension::iif::IifParams { strength: 1e-3 }),
        leapfrog,
    );
    // From rest the first step has no density rate; the second has.
    sim.step();
    sim.step();
    let rates = |sim: &mut Simulation| -> Vec<(f64, DVec2)> {
        let w = &mut sim.world;
        w.query::<(&DensityRate, &Acceleration)>().iter(w).map(|(r, a)| (r.0, a.0)).collect()
    };
    let before = rates(&mut sim);
    assert!(before.iter().any(|(r, a)| *r != 0.0 && *a != DVec2::ZERO));
    sim.probe_surface();
    assert_eq!(rates(&mut sim), before);
    let surface = sim.world.query::<&Curvature>().iter(&sim.world).filter(|k| k.0 > 0.0).count();
    assert_eq!(surface, 30, "the probe finds the surface of an IIF droplet");
}
