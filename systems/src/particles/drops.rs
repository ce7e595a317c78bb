//! Drops: the particles' connected components, two particles linked when closer than
//! [`LINK_SPACINGS`] Δs, and what a model needs of each: its particle count, the background
//! pressure p_b that its boundary polygon carries (`surface_tension::surface_polygon`) and its
//! delta of the density diffusion. Both follow the drop's own size and shape, so that drops of
//! any size, shape and number, and drops that merge or split, each get their own.

use crate::params::{Discretisation, Numerics, density_diffusion_of_drop, laplace_pressure_in_particles};
use crate::particles::components::{Curvature, SurfaceFlag};
use bevy_ecs::prelude::*;
use glam::DVec2;

/// Two particles closer than this many spacings belong to one drop: more than the nearest
/// neighbours of any packing the engine starts from (Δs in the ring packing, 1.07 Δs on the
/// hexagonal lattice, 1.41 Δs on a square one's diagonal), so that a liquid is one drop, and
/// less than two rows, so that drops whose particle rows are a row of air apart are two.
pub const LINK_SPACINGS: f64 = 1.5;

/// Steps between two searches for the drops in a run: a drop that merges or splits takes up
/// its new p_b within this many steps, about 25 h / c_s, in which a neck growing at the
/// capillary speed (a fiftieth of c_s or less) widens by half a smoothing length. A search
/// costs about half a step on one thread (0.4 ms at N = 4921), so under 1% of the run.
pub const DROP_STEPS: u64 = 100;

/// The drops of the particles at the last search.
#[derive(Resource, Debug, Default, Clone)]
pub struct Drops {
    /// The drop of each particle (in storage order), 0.. in the order of their first particles.
    pub label: Vec<u32>,
    /// Each drop's particle count.
    pub particles: Vec<u32>,
    /// Each drop's background pressure p_b (Pa), zero for a model with no boundary polygon.
    pub background: Vec<f64>,
    /// Each particle's drop's p_b, for the passes over all particles to read in order.
    particle_background: Vec<f64>,
    /// Each drop's delta of the density diffusion (T22).
    pub diffusion: Vec<f64>,
    /// Each particle's drop's delta.
    particle_diffusion: Vec<f64>,
    /// Union-find scratch, kept between searches.
    parent: Vec<u32>,
    /// (drop, kappa R_eq) of each surface particle: scratch of the flattest sides, kept.
    surface: Vec<(u32, f64)>,
    /// Each drop's flattest kappa R_eq at the last search with a rule of its own.
    flattest: Vec<f64>,
}

impl Drops {
    /// Finds the drops of the `n` particles at `x`: the components of the pairs closer than
    /// `link` among each particle's `candidates` (a superset of those within `link`; those from
    /// `n` on, walls, are in no drop).
    pub fn find<'a>(
        &mut self,
        n: usize,
        x: impl Fn(usize) -> DVec2,
        candidates: impl Fn(usize) -> &'a [u32],
        link: f64,
    ) {
        self.parent.clear();
        self.parent.extend(0..n as u32);
        let link2 = link * link;
        for i in 0..n {
            for &j in candidates(i) {
                if (j as usize) > i && (j as usize) < n && (x(i) - x(j as usize)).length_squared() < link2 {
                    let (a, b) = (root(&mut self.parent, i as u32), root(&mut self.parent, j));
                    if a != b {
                        self.parent[a.max(b) as usize] = a.min(b);
                    }
                }
            }
        }
        // A root is its component's smallest particle, so the labels run in order of first particles.
        self.label.clear();
        self.label.resize(n, 0);
        self.particles.clear();
        for i in 0..n {
            let r = root(&mut self.parent, i as u32) as usize;
            let label = if r == i {
                self.particles.push(0);
                self.particles.len() as u32 - 1
            } else {
                self.label[r]
            };
            self.label[i] = label;
            self.particles[label as usize] += 1;
        }
    }

    /// Sets each drop's p_b to the share of its Laplace pressure sigma / R_eq that `rules.share`
    /// leaves to its boundary polygon, R_eq the radius of the circle of its particles' area, and
    /// its delta to `rules.diffusion`; a drop's own reads its particles' `surface` flags and
    /// `curvature`.
    pub fn set_rules(
        &mut self,
        disc: &Discretisation,
        rules: DropRules,
        surface: &[SurfaceFlag],
        curvature: &[Curvature],
    ) {
        if rules.share == PerDrop::Own || rules.diffusion == PerDrop::Own {
            self.find_flattest(disc, surface, curvature);
        }
        let fluid = &disc.fluid;
        let (particles, flattest) = (&self.particles, &self.flattest);
        self.background.clear();
        self.background.extend(particles.iter().enumerate().map(|(d, &n)| {
            let p_b = laplace_pressure(disc, n as usize);
            let share = match rules.share {
                PerDrop::Fixed(beta) => beta,
                // Oh = mu / sqrt(rho0 sigma R_eq), with sigma / R_eq = p_b.
                PerDrop::Own => laplace_pressure_in_particles(
                    flattest[d],
                    fluid.viscosity * (p_b / fluid.density).sqrt() / fluid.surface_tension,
                ),
            };
            (1.0 - share) * p_b
        }));
        self.diffusion.clear();
        match rules.diffusion {
            PerDrop::Fixed(delta) => self.diffusion.resize(particles.len(), delta),
            PerDrop::Own => {
                self.diffusion.extend(flattest.iter().map(|&kappa_req| density_diffusion_of_drop(kappa_req)));
                // A drop holding particles that diffused keeps it: a lattice once strained
                // stays rearranged, and a swinging drop is round twice a period.
                for (&d, &delta) in self.label.iter().zip(&self.particle_diffusion) {
                    self.diffusion[d as usize] = self.diffusion[d as usize].max(delta);
                }
            }
        }
        let (background, diffusion) = (&self.background, &self.diffusion);
        self.particle_background.clear();
        self.particle_background.extend(self.label.iter().map(|&d| background[d as usize]));
        self.particle_diffusion.clear();
        self.particle_diffusion.extend(self.label.iter().map(|&d| diffusion[d as usize]));
    }

    /// Sets each drop's flattest curvature times its R_eq: the [`FLATTEST_QUANTILE`] of kappa R_eq
    /// over its surface particles; 1 (a circle's) for a drop with none.
    fn find_flattest(&mut self, disc: &Discretisation, surface: &[SurfaceFlag], curvature: &[Curvature]) {
        let particles = &self.particles;
        let req =
            |d: u32| disc.fluid.surface_tension / laplace_pressure(disc, particles[d as usize] as usize);
        self.surface.clear();
        self.surface.extend(
            self.label
                .iter()
                .zip(surface.iter().zip(curvature))
                .filter(|(_, (s, _))| s.0)
                .map(|(&d, (_, k))| (d, k.0 * req(d))),
        );
        self.surface.sort_unstable_by(|a, b| a.0.cmp(&b.0).then(a.1.total_cmp(&b.1)));
        self.flattest.clear();
        self.flattest.resize(particles.len(), 1.0);
        for run in self.surface.chunk_by(|a, b| a.0 == b.0) {
            self.flattest[run[0].0 as usize] = run[(FLATTEST_QUANTILE * run.len() as f64) as usize].1;
        }
    }

    /// p_b (Pa) of particle i's drop.
    #[inline]
    pub fn background_of(&self, i: usize) -> f64 {
        self.particle_background[i]
    }

    /// p_b (Pa) of each particle's drop, in storage order.
    pub fn particle_backgrounds(&self) -> &[f64] {
        &self.particle_background
    }

    /// Whether a drop's density diffusion is on.
    pub fn diffuses(&self) -> bool {
        self.diffusion.iter().any(|&delta| delta > 0.0)
    }

    /// The delta of each particle's drop, in storage order.
    pub fn particle_diffusions(&self) -> &[f64] {
        &self.particle_diffusion
    }
}

/// Union-find with path halving.
fn root(parent: &mut [u32], mut i: u32) -> u32 {
    while parent[i as usize] != i {
        let up = parent[parent[i as usize] as usize];
        parent[i as usize] = up;
        i = up;
    }
    i
}

/// A drop's Laplace pressure sigma / R_eq, R_eq the radius of the circle of its `count`
/// particles' area.
pub fn laplace_pressure(disc: &Discretisation, count: usize) -> f64 {
    let area = count as f64 * disc.mass / disc.initial_density;
    disc.fluid.surface_tension / (area / std::f64::consts::PI).sqrt()
}

/// The fraction of a drop's surface particles flatter than the curvature its Laplace share
/// is chosen by (T27): a flat side spans many particles, and one particle's noise moves no
/// share. The paper's drop, N = 1261: 0.813 at its release, whose least curvature is 0.81.
pub const FLATTEST_QUANTILE: f64 = 0.05;

/// A quantity each drop has: the same for every drop, or each drop's own, chosen at each
/// search from its flattest curvature (and its Ohnesorge number).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PerDrop {
    Fixed(f64),
    Own,
}

/// What the drop search sets for each drop. A resource, so that the search system
/// (`search_drops` in lib.rs) can read it.
#[derive(Resource, Debug, Clone, Copy, PartialEq)]
pub struct DropRules {
    /// How much of the drop's Laplace pressure stays in its particles' pressure; its boundary
    /// polygon carries the rest: a scene's `numerics.laplace_pressure_in_particles`, 1 (all of
    /// it) for a model with no polygon, or its own (T27, [`laplace_pressure_in_particles`]).
    pub share: PerDrop,
    /// The delta of its density diffusion: a scene's `numerics.density_diffusion`, none, or its
    /// own (T28, [`density_diffusion_of_drop`]).
    pub diffusion: PerDrop,
}

impl DropRules {
    /// All of the Laplace pressure in the particles, and the scene's delta for every drop (none
    /// unset): a model with no polygon.
    pub fn scene(numerics: &Numerics) -> Self {
        Self {
            share: PerDrop::Fixed(1.0),
            diffusion: PerDrop::Fixed(numerics.density_diffusion.unwrap_or(0.0)),
        }
    }

    /// Whether a run must search for its drops as it goes: a drop's p_b or delta of its own
    /// changes with it.
    pub fn follow_drops(&self) -> bool {
        self.share != PerDrop::Fixed(1.0) || self.diffusion == PerDrop::Own
    }
}
