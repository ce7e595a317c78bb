//! The SPH engine: a 2D weakly compressible droplet with CSF or IIF surface tension
//! (Ehigiamusoe, Maxutov & Lee 2018), on `bevy_ecs`.
//!
//! Particles are entities (see [`particles::components`]); a step is one run of the schedule that
//! [`build_schedule`] assembles from the stages of [`SphSystems`], chained in one place.
//! The engine knows no file format, command line or viewer.

pub mod diagnostics;
pub mod integrate;
pub mod kernel;
pub mod pairs;
pub mod params;
pub mod particles;
pub mod stages;
pub mod surface_tension;
pub mod terms;
pub mod walls;

pub use stages::SphSystems;

use bevy_ecs::prelude::*;
use bevy_ecs::schedule::{LogLevel, ScheduleBuildSettings, SingleThreadedExecutor};
use bevy_ecs::system::ScheduleSystem;
use diagnostics::{Diagnostics, StageTimings, lap, start_stage_clock};
use glam::DVec2;
use integrate::SimClock;
use integrate::density;
use pairs::neighbours::{self, Neighbours};
use params::{Discretisation, Integrator, ViscousOperator};
use particles::components::{Curvature, ParticleBundle, Position, SurfaceFlag, single_table};
use particles::drops::{DROP_STEPS, DropRules, Drops, LINK_SPACINGS, PerDrop};
use particles::packing;
use surface_tension::{Model, ModelTerms, SurfaceTension, WithModel};
use terms::continuity::Continuity;
use terms::curvature::CurvatureTerm;
use terms::density_diffusion::DensityDiffusion;
use terms::fluid::{self, Rates};
use terms::free_surface::FreeSurface;
use terms::monaghan_cleary_viscosity::{self, MonaghanClearyViscosity};
use terms::morris_viscosity::MorrisViscosity;
use terms::nearest_pair::NearestPair;
use terms::pressure_gradient::PressureGradient;
use terms::shifting::Shifting;
use terms::tensile_control::TensileControl;
use terms::{Compiled, Optional, Then, surface};
use walls::{WallParticle, Walls};

/// The fewest particles an element-wise parallel loop hands to a thread: a piece of less work
/// (a few ns a particle) costs less done in place than woken on another thread (5-20 µs), so
/// a small drop's updates run on one thread and a large one's split as before.
pub const ELEMENTWISE_MIN_LEN: usize = 4096;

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

/// A schedule whose stages run in the order of [`SphSystems::ALL`].
fn staged_schedule() -> Schedule {
    let mut schedule = new_schedule();
    for pair in SphSystems::ALL.windows(2) {
        schedule.configure_sets(pair[0].before(pair[1]));
    }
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

/// The fluid pass of a step: continuity (the leapfrog's; Verlet sums the density instead),
/// the pressure gradient, the nearest pair, the viscous operator for a viscous fluid, the
/// stabilisation asked for, the model's terms, shifting after the free surface it reads (the
/// model's, or its own), and the rates they sum; with `walls`, the walls' state before it.
fn fluid_pass(model: &impl Model, disc: &Discretisation, diffusion: bool, walls: bool) -> Compiled {
    let mass = disc.mass;
    let support2 = disc.kernel.support() * disc.kernel.support();
    let (mu, operator) = (disc.fluid.viscosity, disc.numerics.viscous_operator);
    let morris =
        (mu > 0.0 && operator == ViscousOperator::Morris).then_some(MorrisViscosity { two_mu: 2.0 * mu });
    let monaghan_cleary = (mu > 0.0 && operator == ViscousOperator::MonaghanCleary).then(|| {
        let h = disc.h();
        MonaghanClearyViscosity { k_mu: monaghan_cleary_viscosity::K * mu, eta2: 0.01 * h * h }
    });
    let numerics = &disc.numerics;
    let diffusion =
        diffusion.then(|| DensityDiffusion { coefficient: -2.0 * disc.h() * disc.fluid.sound_speed });
    let shifting = (numerics.shifting_factor() > 0.0).then(|| Shifting {
        h: disc.h(),
        surface_threshold: numerics.surface_threshold,
        inv_rho0: 1.0 / disc.fluid.density,
        mass,
    });
    let surface = FreeSurface { threshold: numerics.surface_threshold };
    let shifting_surface = (shifting.is_some() && !model.finds_free_surface()).then_some(surface);
    let tensile = numerics.tensile_control.then_some(TensileControl { mass });
    let rates = Optional { term: Some(Rates), next: fluid::Compile { walls } };
    let shifted = Optional { term: shifting_surface, next: Optional { term: shifting, next: rates } };
    let continuity = (numerics.integrator == Integrator::Leapfrog).then_some(Continuity { mass });
    let base = (PressureGradient { mass }, NearestPair { support2 });
    let model = ModelTerms { model, disc, next: shifted };
    let stabilisation = Optional { term: diffusion, next: Optional { term: tensile, next: model } };
    let viscosity = Optional { term: morris, next: Optional { term: monaghan_cleary, next: stabilisation } };
    Optional { term: continuity, next: Optional { term: Some(base), next: viscosity } }.then(())
}

/// The schedule of one step for `model`, with the density diffusion or without, and the names
/// of the terms it runs: only the systems its physics needs.
fn step_schedule(model: &impl Model, disc: &Discretisation, diffusion: bool, walls: bool) -> Step {
    let mut schedule = staged_schedule();
    if model.drop_rules(disc).follow_drops() {
        add_stage(
            &mut schedule,
            SphSystems::NeighbourGrid,
            (start_stage_clock, neighbours::build_neighbours, search_drops).chain(),
        );
    } else {
        add_stage(
            &mut schedule,
            SphSystems::NeighbourGrid,
            (start_stage_clock, neighbours::build_neighbours).chain(),
        );
    }
    let (verlet, shifting) =
        (disc.numerics.integrator == Integrator::Verlet, disc.numerics.shifting_factor() > 0.0);
    match (verlet, shifting) {
        (true, false) => add_stage(&mut schedule, SphSystems::Density, density::summation_density),
        (true, true) => {
            add_stage(&mut schedule, SphSystems::Density, density::summation_density_and_shift_sums)
        }
        (false, true) => add_stage(&mut schedule, SphSystems::Density, density::shift_sums),
        (false, false) => {}
    }
    let fluid = fluid_pass(model, disc, diffusion, walls);
    if walls {
        add_stage(&mut schedule, SphSystems::Interactions, (fluid.system, walls::wall_force).chain());
    } else {
        add_stage(&mut schedule, SphSystems::Interactions, fluid.system);
    }
    let mut terms = fluid.terms;
    if let Some(surface) = model.surface_pass(disc) {
        add_stage(&mut schedule, SphSystems::SurfaceTension, surface.system);
        terms.extend(surface.terms);
    }
    let integrate =
        if verlet { integrate::verlet.into_configs() } else { integrate::integrate.into_configs() };
    if shifting {
        add_stage(&mut schedule, SphSystems::Integrate, (integrate, integrate::shift::shift).chain());
    } else {
        add_stage(&mut schedule, SphSystems::Integrate, integrate);
    }
    add_stage(&mut schedule, SphSystems::Diagnostics, diagnostics::diagnose);
    Step { schedule, terms }
}

/// A step's schedule and the pair terms it runs, in order.
struct Step {
    schedule: Schedule,
    terms: Vec<&'static str>,
}

/// Stage `NeighbourGrid`, after the neighbour search: finds the drops, their p_b and their
/// delta every `DROP_STEPS` steps, from the surface the last step (or the start's probe)
/// found; scheduled only where a drop's p_b or delta follows it ([`DropRules::follow_drops`]).
fn search_drops(
    query: Query<(&Position, &SurfaceFlag, &Curvature)>,
    neighbours: Res<Neighbours>,
    disc: Res<Discretisation>,
    clock: Res<SimClock>,
    rules: Res<DropRules>,
    walls: Res<Walls>,
    mut drops: ResMut<Drops>,
) {
    if !clock.step.is_multiple_of(DROP_STEPS) {
        return;
    }
    let (x, surface, curvature) =
        single_table(query.contiguous_iter().expect("dense")).unwrap_or((&[], &[], &[]));
    let n = walls.fluid;
    drops.find(n, |i| x[i].0, |i| neighbours.of(i), LINK_SPACINGS * disc.spacing);
    drops.set_rules(&disc, *rules, &surface[..n], &curvature[..n]);
}

/// The step schedules of the scene's model: the one it runs and, where each drop's density
/// diffusion is its own, the one it runs while a drop diffuses, so that a run whose drops
/// need none pays nothing for the term (5% of a step of the paper's drop at N = 4921).
fn build_steps(model: &SurfaceTension, disc: &Discretisation, walls: bool) -> (Step, Option<Step>) {
    model.apply(StepSchedules { disc, walls })
}

/// [`step_schedule`]s for the chosen model.
struct StepSchedules<'d> {
    disc: &'d Discretisation,
    walls: bool,
}

impl<'a> WithModel<'a> for StepSchedules<'_> {
    type Output = (Step, Option<Step>);
    fn with<M: Model + 'a>(self, model: &'a M) -> Self::Output {
        let (disc, walls) = (self.disc, self.walls);
        match model.drop_rules(disc).diffusion {
            PerDrop::Fixed(delta) => (step_schedule(model, disc, delta > 0.0, walls), None),
            PerDrop::Own => {
                (step_schedule(model, disc, false, walls), Some(step_schedule(model, disc, true, walls)))
            }
        }
    }
}

/// Measures the free surface (flags, normals, curvature) and refreshes the diagnostics at
/// the current positions, for any model, moving nothing and writing no rate; with `sum_density`
/// under Verlet, at the density the next step sums.
fn build_probe(disc: &Discretisation, sum_density: bool, walls: bool) -> Schedule {
    let support2 = disc.kernel.support() * disc.kernel.support();
    let detect = fluid::Compile { walls }
        .then((FreeSurface { threshold: disc.numerics.surface_threshold }, NearestPair { support2 }));
    let curvature = surface::Compile.then(CurvatureTerm);
    let mut schedule = staged_schedule();
    schedule.add_systems(neighbours::build_neighbours.in_set(SphSystems::NeighbourGrid));
    if sum_density && disc.numerics.integrator == Integrator::Verlet {
        // The density of the probed positions, as the next step's Density stage sums it.
        schedule.add_systems(density::summation_density.in_set(SphSystems::Density));
    }
    schedule.add_systems(detect.system.in_set(SphSystems::Interactions));
    schedule.add_systems(curvature.system.in_set(SphSystems::SurfaceTension));
    schedule.add_systems(diagnostics::diagnose.in_set(SphSystems::Diagnostics));
    schedule
}

/// A world of particles with its step, probe and sample schedules.
pub struct Simulation {
    pub world: World,
    step: Step,
    /// The step while a drop's own density diffusion is on (T28), if the drops choose theirs.
    diffusing: Option<Step>,
    probe: Schedule,
    /// The application's systems that observe the particles at sample times (a logger, say):
    /// the engine runs them and knows nothing of what they do.
    sample: Schedule,
}

impl Simulation {
    /// Particles at rest at `positions` with the initial density ([`Simulation::moving`]).
    pub fn new(positions: &[DVec2], disc: Discretisation, model: &SurfaceTension) -> Self {
        Self::moving(positions, &vec![DVec2::ZERO; positions.len()], disc, model)
    }

    /// Particles at `positions` moving at `velocities` with the initial density, spawned (so
    /// stored) in Z-order: neighbours in space are then neighbours in memory for the pair loops.
    pub fn moving(
        positions: &[DVec2],
        velocities: &[DVec2],
        disc: Discretisation,
        model: &SurfaceTension,
    ) -> Self {
        let densities = vec![disc.initial_density; positions.len()];
        Self::with_walls(positions, velocities, &densities, &[], disc, model)
    }

    /// [`Simulation::moving`] with each particle's own initial density (a liquid at rest on a
    /// wall starts hydrostatic) and fixed wall particles at the positions of `walls`, each of
    /// its slip ([`walls`]), stored after the fluid, in Z-order too. Every particle has the
    /// one mass of `disc`: the walls fill the liquid's lattice.
    pub fn with_walls(
        positions: &[DVec2],
        velocities: &[DVec2],
        densities: &[f64],
        walls: &[WallParticle],
        mut disc: Discretisation,
        model: &SurfaceTension,
    ) -> Self {
        assert_eq!(positions.len(), velocities.len(), "a velocity for every particle");
        assert_eq!(positions.len(), densities.len(), "a density for every particle");
        let scales = disc.scales;
        let contact_line = !walls.is_empty() && model.has_boundary_polygon();
        disc.numerics.resolve(&disc.fluid, &scales, contact_line);
        let mut world = World::new();
        disc.centre = positions.iter().sum::<DVec2>() / positions.len().max(1) as f64;
        let (m, rho, support) = (disc.mass, disc.initial_density, disc.kernel.support());
        let order = packing::spatial_order(positions, support);
        let wall_x: Vec<DVec2> = walls.iter().map(|w| w.position).collect();
        let wall_order = packing::spatial_order(&wall_x, support);
        // One batch: its length known, the table's columns are sized once, where a second
        // batch would grow them to twice the fluid's (1250 B a particle beside a wall).
        let fluid =
            order.into_iter().map(|i| ParticleBundle::moving(positions[i], velocities[i], m, densities[i]));
        world.spawn_batch(fluid.chain(wall_order.iter().map(|&i| ParticleBundle::wall(wall_x[i], m, rho))));
        let slip = wall_order.iter().map(|&i| walls[i].slip).collect();
        let cos_angle = wall_order.iter().map(|&i| walls[i].contact_angle.cos()).collect();
        let has_walls = !walls.is_empty();
        let (step, diffusing) = build_steps(model, &disc, has_walls);
        let probe = build_probe(&disc, true, has_walls);
        // The start: the density offsets, then the drops from the starting surface, for the
        // first step and any probe before it (one drop of no p_b when no polygon carries it).
        let mut start = build_probe(&disc, false, has_walls);
        world.insert_resource(Walls { fluid: positions.len(), slip, cos_angle, force: DVec2::ZERO });
        let verlet = disc.numerics.integrator == Integrator::Verlet;
        let rules = model.model().drop_rules(&disc);
        world.insert_resource(disc);
        world.insert_resource(Neighbours::default());
        world.insert_resource(SimClock::default());
        world.insert_resource(Diagnostics::default());
        world.insert_resource(StageTimings::default());
        world.insert_resource(rules);
        world.insert_resource(Drops::default());
        if verlet {
            start.add_systems(
                density::initial_offsets
                    .after(neighbours::build_neighbours)
                    .in_set(SphSystems::NeighbourGrid),
            );
        }
        start.add_systems(search_drops.after(SphSystems::SurfaceTension));
        start.run(&mut world);
        Self { world, step, diffusing, probe, sample: new_schedule() }
    }

    /// Advances one time step.
    pub fn step(&mut self) {
        let diffuses = self.world.resource::<Drops>().diffuses();
        let step = match &mut self.diffusing {
            Some(step) if diffuses => step,
            _ => &mut self.step,
        };
        let world = &mut self.world;
        // On a pool thread the stages' parallel loops fork in place; from outside the pool
        // each of them would be injected and waited for (about 15 us each, measured).
        rayon::scope(|_| step.schedule.run(world));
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

    /// The pair terms the next step runs, in order: continuity, pressure_gradient, ...
    pub fn terms(&self) -> &[&'static str] {
        match &self.diffusing {
            Some(step) if self.world.resource::<Drops>().diffuses() => &step.terms,
            _ => &self.step.terms,
        }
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

    /// The walls: where their particles are stored and the force they exert on the liquid.
    pub fn walls(&self) -> &Walls {
        self.world.resource::<Walls>()
    }
}
