//! The SPH engine: a 2D weakly compressible droplet with CSF or IIF surface tension
//! (Ehigiamusoe, Maxutov & Lee 2018), on `bevy_ecs`.
//!
//! Particles are entities (see [`components`]); a step is one run of the schedule that
//! [`build_schedule`] assembles from the stages of [`SphSystems`], chained in one place.
//! The engine knows no file format, command line or viewer.

pub mod components;
pub mod csf;
pub mod diagnostics;
pub mod iif;
pub mod integrate;
pub mod interactions;
pub mod kernel;
pub mod lanes;
pub mod neighbours;
pub mod packing;
pub mod params;
pub mod surface;

use bevy_ecs::prelude::*;
use bevy_ecs::schedule::{LogLevel, ScheduleBuildSettings, ScheduleConfigs, SingleThreadedExecutor};
use bevy_ecs::system::ScheduleSystem;
use components::ParticleBundle;
use csf::{CsfDelta, CsfSystems};
use diagnostics::{Diagnostics, StageTimings, lap, start_stage_clock};
use glam::DVec2;
use iif::IifSystems;
use integrate::SimClock;
use neighbours::Neighbours;
use params::{Discretisation, SurfaceTension};

/// The stages of one step, in order. Each names what it reads and writes.
#[derive(SystemSet, Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SphSystems {
    /// Reads Position; writes the [`Neighbours`] resource (searched again when stale).
    NeighbourGrid,
    /// Reads Position, Velocity, Density, Volume; writes PressureTerm, DensityRate,
    /// Acceleration, NearestNeighbour and, for a model that needs the free surface,
    /// PositionDivergence, SurfaceFlag, Normal (Eqs. 3, 14, 15, 27, 28), in one pair pass.
    Interactions,
    /// Reads Position, Volume, SurfaceFlag, Normal; writes Curvature (Eq. 29).
    Curvature,
    /// Reads Position and the model's inputs; adds to Acceleration (Eq. 25 or 35).
    SurfaceTension,
    /// Reads Acceleration, DensityRate; writes Position, Velocity, Density and their
    /// previous values, Volume, and the [`SimClock`] (Eqs. 16-24).
    Integrate,
    /// Reads Position, Velocity, Density, NearestNeighbour; writes [`Diagnostics`].
    Diagnostics,
}

impl SphSystems {
    pub const ALL: [SphSystems; 6] = [
        Self::NeighbourGrid,
        Self::Interactions,
        Self::Curvature,
        Self::SurfaceTension,
        Self::Integrate,
        Self::Diagnostics,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Self::NeighbourGrid => "neighbour_grid",
            Self::Interactions => "interactions",
            Self::Curvature => "curvature",
            Self::SurfaceTension => "surface_tension",
            Self::Integrate => "integrate",
            Self::Diagnostics => "diagnostics",
        }
    }
}

/// A deterministic schedule: one thread for the ECS (parallelism lives inside systems),
/// and any ambiguity in system order is an error.
fn new_schedule() -> Schedule {
    let mut schedule = Schedule::default();
    schedule.set_executor(SingleThreadedExecutor::new());
    schedule.set_build_settings(ScheduleBuildSettings {
        ambiguity_detection: LogLevel::Error,
        ..Default::default()
    });
    schedule
}

/// Adds `systems` (a single system or a chain) to `stage`, followed by the stage's timer.
fn add_stage<M>(
    schedule: &mut Schedule,
    stage: SphSystems,
    systems: impl IntoScheduleConfigs<ScheduleSystem, M>,
) {
    schedule.add_systems((systems, lap(stage)).chain().in_set(stage));
}

/// The pair pass for a fluid with or without viscosity, with or without the free surface.
fn interactions(viscous: bool, surface: bool) -> ScheduleConfigs<ScheduleSystem> {
    let pass = match (viscous, surface) {
        (false, false) => interactions::interactions::<false, false>.into_configs(),
        (false, true) => interactions::interactions::<false, true>.into_configs(),
        (true, false) => interactions::interactions::<true, false>.into_configs(),
        (true, true) => interactions::interactions::<true, true>.into_configs(),
    };
    (interactions::equation_of_state, pass).chain()
}

/// The schedule of one step for `model`: only the systems its physics needs.
pub fn build_schedule(model: &SurfaceTension, viscous: bool) -> Schedule {
    let mut schedule = new_schedule();
    schedule.configure_sets(
        (
            SphSystems::NeighbourGrid,
            SphSystems::Interactions,
            SphSystems::Curvature,
            SphSystems::SurfaceTension,
            SphSystems::Integrate,
            SphSystems::Diagnostics,
        )
            .chain(),
    );
    add_stage(
        &mut schedule,
        SphSystems::NeighbourGrid,
        (start_stage_clock, neighbours::build_neighbours).chain(),
    );
    // Viscosity and the free surface are compiled into the pair pass only where needed.
    let surface = matches!(model, SurfaceTension::Csf(_));
    add_stage(&mut schedule, SphSystems::Interactions, interactions(viscous, surface));
    match model {
        SurfaceTension::None => {}
        SurfaceTension::Csf(params) => {
            schedule.configure_sets(CsfSystems.in_set(SphSystems::SurfaceTension));
            add_stage(&mut schedule, SphSystems::Curvature, surface::curvature);
            let force = match params.delta {
                CsfDelta::Literal => csf::csf_force_literal.in_set(CsfSystems),
                CsfDelta::SurfaceSpacing => csf::csf_force_surface_spacing.in_set(CsfSystems),
            };
            add_stage(&mut schedule, SphSystems::SurfaceTension, force);
        }
        SurfaceTension::Iif(_) => {
            schedule.configure_sets(IifSystems.in_set(SphSystems::SurfaceTension));
            add_stage(&mut schedule, SphSystems::SurfaceTension, iif::iif_force.in_set(IifSystems));
        }
    }
    add_stage(&mut schedule, SphSystems::Integrate, integrate::integrate);
    add_stage(&mut schedule, SphSystems::Diagnostics, diagnostics::diagnose);
    schedule
}

/// Measures the free surface (flags, normals, curvature) and refreshes the diagnostics at
/// the current positions, for any model: the same systems a step runs, moving nothing. Its
/// pair pass also sets DensityRate and the fluid part of Acceleration, which the next step
/// computes again before it reads them.
fn build_probe() -> Schedule {
    let mut schedule = new_schedule();
    schedule.add_systems(
        (neighbours::build_neighbours, interactions(false, true), surface::curvature, diagnostics::diagnose)
            .chain(),
    );
    schedule
}

/// A world of particles with its step, probe and sample schedules.
pub struct Simulation {
    pub world: World,
    step: Schedule,
    probe: Schedule,
    /// The application's systems that observe the particles at sample times (a logger, say):
    /// the engine runs them and knows nothing of what they do.
    sample: Schedule,
}

impl Simulation {
    /// Particles at rest at `positions` with the initial density, spawned (so stored) in
    /// Z-order: neighbours in space are then neighbours in memory for the pair loops.
    pub fn new(positions: &[DVec2], mut disc: Discretisation, model: &SurfaceTension) -> Self {
        let mut world = World::new();
        disc.centre = positions.iter().sum::<DVec2>() / positions.len().max(1) as f64;
        let (m, rho) = (disc.mass, disc.initial_density);
        let order = packing::spatial_order(positions, disc.kernel.support());
        world.spawn_batch(order.into_iter().map(|i| ParticleBundle::at_rest(positions[i], m, rho)));
        let viscous = disc.fluid.viscosity > 0.0;
        world.insert_resource(disc);
        world.insert_resource(Neighbours::default());
        world.insert_resource(SimClock::default());
        world.insert_resource(Diagnostics::default());
        world.insert_resource(StageTimings::default());
        // CSF's only parameter (the delta form) picks its systems; IIF's strength is read
        // by its force system.
        if let SurfaceTension::Iif(p) = model {
            world.insert_resource(p.clone());
        }
        Self { world, step: build_schedule(model, viscous), probe: build_probe(), sample: new_schedule() }
    }

    /// Advances one time step.
    pub fn step(&mut self) {
        // On a pool thread the stages' parallel loops fork in place; from outside the pool
        // each of them would be injected and waited for (about 15 us each, measured).
        let (schedule, world) = (&mut self.step, &mut self.world);
        rayon::scope(|_| schedule.run(world));
    }

    /// Refreshes SurfaceFlag, Normal, Curvature and the diagnostics at the current positions.
    pub fn probe_surface(&mut self) {
        let (schedule, world) = (&mut self.probe, &mut self.world);
        rayon::scope(|_| schedule.run(world));
    }

    /// Adds systems to the sample schedule, which [`Simulation::sample`] runs after the probe.
    pub fn add_sample_systems<M>(&mut self, systems: impl IntoScheduleConfigs<ScheduleSystem, M>) {
        self.sample.add_systems(systems);
    }

    /// Refreshes the free surface and the diagnostics (as [`Simulation::probe_surface`]), then
    /// runs the sample systems on that state.
    pub fn sample(&mut self) {
        self.probe_surface();
        let (schedule, world) = (&mut self.sample, &mut self.world);
        rayon::scope(|_| schedule.run(world));
    }

    pub fn diagnostics(&self) -> &Diagnostics {
        self.world.resource::<Diagnostics>()
    }

    pub fn clock(&self) -> SimClock {
        *self.world.resource::<SimClock>()
    }

    pub fn discretisation(&self) -> &Discretisation {
        self.world.resource::<Discretisation>()
    }

    pub fn timings(&self) -> &StageTimings {
        self.world.resource::<StageTimings>()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::components::Curvature;
    use crate::params::{Fluid, Layout, Numerics};

    #[derive(Resource, Default)]
    struct Seen(Vec<(u64, usize)>);

    /// The sample schedule runs after the probe, on the probed state, and only when asked.
    #[test]
    fn sample_systems_see_the_probed_surface() {
        let fluid = Fluid { density: 1000.0, viscosity: 0.0, surface_tension: 0.07, sound_speed: 5.0 };
        let spacing = 1e-4;
        let x = packing::ring_packing(5.0 * spacing, 6);
        let layout = Layout {
            spacing,
            area_per_particle: std::f64::consts::PI * (5.5 * spacing).powi(2) / x.len() as f64,
            radius: 5.0 * spacing,
            initial_pressure: 0.0,
        };
        let disc = Discretisation::new(fluid, Numerics::default(), layout);
        let mut sim = Simulation::new(&x, disc, &SurfaceTension::None);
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
}
