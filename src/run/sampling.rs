//! What a run measures at its sample times (one row of timeseries.csv) and at its snapshot
//! times (every particle), both after probing the free surface.

use crate::analysis::drops::{self, Drop};
use crate::analysis::{self, Sample};
use bevy_ecs::world::World;
use droplet_systems::Simulation;
use droplet_systems::pairs::neighbours::Neighbours;
use droplet_systems::params::Discretisation;
use droplet_systems::particles::components::{
    Curvature, Density, Normal, Position, PositionDivergence, SurfaceFlag, Velocity, Volume,
};
use glam::DVec2;
use serde::{Deserialize, Serialize};

/// Measures the state now, probing the free surface for every model; the application's
/// sample systems (the Rerun logger) run on the probed state. Also the drops, as rows of
/// drops.csv.
pub(super) fn sample(sim: &mut Simulation) -> (Sample, Vec<Drop>) {
    sim.sample();
    let clock = sim.clock();
    let d = sim.diagnostics().clone();
    let fluid = sim.discretisation().fluid.clone();
    let centre = d.centre;
    let half_spacing = 0.5 * sim.discretisation().spacing;
    let (n, wall_force) = (sim.walls().fluid, sim.walls().force);
    let world = &mut sim.world;
    let mut surface = Vec::new();
    let mut polar = Vec::new();
    for (x, flag, kappa) in world.query::<(&Position, &SurfaceFlag, &Curvature)>().iter(world).take(n) {
        if flag.0 {
            let d = x.0 - centre;
            surface.push((d.length(), kappa.0));
            polar.push((d.y.atan2(d.x), d.length()));
        }
    }
    let particles = Arrays::of(world, n);
    let close_pair_fraction = close_pair_fraction(world, &particles.x, half_spacing);
    let (_, drops) = particles.drops(world, clock.time);
    let mass = world.resource::<Discretisation>().mass;
    let angular_momentum =
        particles.x.iter().zip(&particles.v).map(|(x, v)| mass * (*x - centre).perp_dot(*v)).sum();
    let n_s = surface.len().max(1) as f64;
    let surface_radius = surface.iter().map(|s| s.0).sum::<f64>() / n_s;
    let kappa_rc: Vec<f64> = surface.iter().map(|s| s.1 * surface_radius).collect();
    let kappa_rc_mean = kappa_rc.iter().sum::<f64>() / n_s;
    let kappa_rc_std = (kappa_rc.iter().map(|k| (k - kappa_rc_mean).powi(2)).sum::<f64>() / n_s).sqrt();
    let (mut p_sum, mut p_count) = (0.0, 0usize);
    for (x, rho) in world.query::<(&Position, &Density)>().iter(world).take(n) {
        if (x.0 - centre).length() < 0.5 * surface_radius {
            p_sum += fluid.pressure(rho.0);
            p_count += 1;
        }
    }
    let sample = Sample {
        time: clock.time,
        step: clock.step,
        dt: clock.dt,
        r_x: d.r_x,
        r_y: d.r_y,
        kinetic_energy: d.kinetic_energy,
        // The engine's name for it; the application's is the Rerun series' one.
        max_density_deviation: d.max_density_error,
        surface_count: surface.len(),
        surface_radius,
        kappa_rc_mean,
        kappa_rc_std,
        interior_pressure: p_sum / p_count.max(1) as f64,
        max_speed: d.max_speed,
        mode2_amplitude: analysis::fourier_cosine(&mut polar, 2),
        close_pair_fraction,
        drops: drops.len(),
        momentum_x: d.momentum.x,
        momentum_y: d.momentum.y,
        angular_momentum,
        wall_force_x: wall_force.x,
        wall_force_y: wall_force.y,
        surface_force_x: d.force.x - wall_force.x,
        surface_force_y: d.force.y - wall_force.y,
    };
    (sample, drops)
}

/// The fluid particles' state the drops are found from, in storage order (the walls after them).
struct Arrays {
    x: Vec<DVec2>,
    v: Vec<DVec2>,
    /// m / rho (m^2)
    area: Vec<f64>,
    surface: Vec<bool>,
    /// The wall particles' positions.
    walls: Vec<DVec2>,
}

impl Arrays {
    /// The first `n` particles', the fluid's, and the walls' positions.
    fn of(world: &mut World, n: usize) -> Self {
        let mut q = world.query::<(&Position, &Velocity, &Volume, &SurfaceFlag)>();
        let mut a =
            Self { x: Vec::new(), v: Vec::new(), area: Vec::new(), surface: Vec::new(), walls: Vec::new() };
        for (k, (p, u, vol, s)) in q.iter(world).enumerate() {
            if k >= n {
                a.walls.push(p.0);
                continue;
            }
            a.x.push(p.0);
            a.v.push(u.0);
            a.area.push(vol.0);
            a.surface.push(s.0);
        }
        a
    }

    /// The drop of every particle and the drops ([`drops::find`]), from the probe's neighbour
    /// lists and surface flags.
    fn drops(&self, world: &World, time: f64) -> (Vec<usize>, Vec<Drop>) {
        let disc = world.resource::<Discretisation>();
        let (spacing, fluid) = (disc.spacing, &disc.fluid);
        let capillary_length = (fluid.surface_tension / (fluid.density * disc.body_force.length())).sqrt();
        let nb = world.resource::<Neighbours>();
        let candidates = |i: usize| nb.of(i);
        let particles = drops::Particles {
            x: &self.x,
            v: &self.v,
            area: &self.area,
            surface: &self.surface,
            walls: &self.walls,
            candidates: &candidates,
            capillary_length,
        };
        drops::find(&particles, spacing, time)
    }
}

/// Fraction of the fluid particles at `x` with a fluid neighbour closer than `limit`, from the
/// probe's neighbour lists.
fn close_pair_fraction(world: &World, x: &[DVec2], limit: f64) -> f64 {
    let nb = world.resource::<Neighbours>();
    let close = (0..x.len())
        .filter(|&i| {
            nb.of(i).iter().any(|&j| x.get(j as usize).is_some_and(|&x_j| (x[i] - x_j).length() < limit))
        })
        .count();
    close as f64 / x.len().max(1) as f64
}

/// The state of one particle in a snapshot.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct ParticleState {
    pub x: DVec2,
    pub v: DVec2,
    /// kg per metre of depth
    pub mass: f64,
    pub density: f64,
    /// The liquid's pressure by Eq. 3, with no background pressure taken out (Pa).
    pub pressure: f64,
    pub div_r: f64,
    pub surface: bool,
    pub normal: DVec2,
    pub curvature: f64,
    /// The particle's drop at the snapshot (0 the largest; drops.csv's `drop`).
    pub drop: usize,
}

/// All particles at one time, with the free surface probed.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Snapshot {
    pub time: f64,
    pub particles: Vec<ParticleState>,
}

pub(super) fn take_snapshot(sim: &mut Simulation) -> Snapshot {
    sim.probe_surface();
    let time = sim.clock().time;
    let (fluid, mass) = (sim.discretisation().fluid.clone(), sim.discretisation().mass);
    let n = sim.walls().fluid;
    let world = &mut sim.world;
    let (label, _) = Arrays::of(world, n).drops(world, time);
    let mut q = world
        .query::<(&Position, &Velocity, &Density, &PositionDivergence, &SurfaceFlag, &Normal, &Curvature)>();
    let particles = q
        .iter(world)
        .zip(label)
        .map(|((x, v, rho, div, s, n, k), drop)| ParticleState {
            x: x.0,
            v: v.0,
            mass,
            density: rho.0,
            pressure: fluid.pressure(rho.0),
            div_r: div.0,
            surface: s.0,
            normal: n.0,
            curvature: k.0,
            drop,
        })
        .collect();
    Snapshot { time, particles }
}
