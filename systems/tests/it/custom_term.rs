//! A pair term defined outside the engine, as docs/architecture.md, "How to add a pair term", shows: the count of
//! neighbours within the support, summed by the fluid pass and checked against a brute-force
//! count for every particle.

use bevy_ecs::prelude::*;
use droplet_systems::Simulation;
use droplet_systems::pairs::neighbours::build_neighbours;
use droplet_systems::params::{Discretisation, Fluid, Layout, Numerics, Scales};
use droplet_systems::particles::components::Position;
use droplet_systems::particles::packing::{ring_area_per_particle, ring_packing};
use droplet_systems::surface_tension::SurfaceTension;
use droplet_systems::terms::fluid::{self, Fluid as FluidGroup, FluidInput, FluidPair, FluidRates};
use droplet_systems::terms::{Needs, PairTerm, Scalar, Then};

/// Neighbours j within the support of particle i.
#[derive(Component, Clone, Copy, Default)]
struct NeighbourCount(f64);

/// Counts the pairs with F_ij != 0, i.e. within the support.
struct CountNeighbours;

impl PairTerm<FluidGroup> for CountNeighbours {
    const NEEDS: Needs = Needs::NONE;
    type Sums = Scalar;
    type Out = &'static mut NeighbourCount;

    fn add(&self, count: &mut Scalar, pairs: &FluidPair) {
        *count += pairs.f_ij.map(|f| if f != 0.0 { 1.0 } else { 0.0 });
    }

    fn write(&self, _: &FluidInput, _: usize, count: &Scalar, out: &mut NeighbourCount, _: &mut FluidRates) {
        out.0 = count.total();
    }

    fn names(&self, names: &mut Vec<&'static str>) {
        names.push("count_neighbours");
    }
}

#[test]
fn a_term_from_outside_the_engine_counts_the_neighbours() {
    let (radius, rings) = (1e-3, 11);
    let spacing = radius / (rings - 1) as f64;
    let x = ring_packing(radius, rings);
    let fluid = Fluid { density: 1000.0, viscosity: 0.0, surface_tension: 0.0728, sound_speed: 5.0 };
    let area_per_particle = ring_area_per_particle(radius, spacing, x.len());
    let layout = Layout {
        spacing,
        area_per_particle,
        initial_pressure: 0.0,
        scales: Scales::drop(radius, radius + 0.5 * spacing),
    };
    let disc = Discretisation::new(fluid, Numerics::default(), layout);
    let support = disc.kernel.support();
    let mut sim = Simulation::new(&x, disc, &SurfaceTension::None {});
    let entities: Vec<Entity> =
        sim.world.query_filtered::<Entity, With<Position>>().iter(&sim.world).collect();
    for e in entities {
        sim.world.entity_mut(e).insert(NeighbourCount::default());
    }
    let pass = fluid::Compile { walls: false }.then(CountNeighbours);
    assert_eq!(pass.terms, ["count_neighbours"]);
    let mut schedule = Schedule::default();
    schedule.add_systems((build_neighbours, pass.system).chain());
    schedule.run(&mut sim.world);

    let w = &mut sim.world;
    let state: Vec<(glam::DVec2, f64)> =
        w.query::<(&Position, &NeighbourCount)>().iter(w).map(|(p, c)| (p.0, c.0)).collect();
    for &(x_i, count) in &state {
        let brute = state.iter().filter(|(x_j, _)| *x_j != x_i && (x_i - *x_j).length() < support).count();
        assert_eq!(count, brute as f64, "particle at {x_i}");
    }
}
