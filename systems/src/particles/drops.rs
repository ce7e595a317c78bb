//! Drops: the particles' connected components, two particles linked when closer than
//! [`LINK_SPACINGS`] Δs, and what a model needs of each: its particle count and the background
//! pressure p_b that its boundary polygon carries (`surface_tension::surface_polygon`).
//! A drop's p_b follows its own size, so that drops of any size and number, and drops that
//! merge or split, each carry their own Laplace pressure.

use crate::params::Discretisation;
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
    /// Union-find scratch, kept between searches.
    parent: Vec<u32>,
}

impl Drops {
    /// Finds the drops of the `n` particles at `x`: the components of the pairs closer than
    /// `link` among each particle's `candidates` (a superset of those within `link`).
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
                if (j as usize) > i && (x(i) - x(j as usize)).length_squared() < link2 {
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

    /// Sets each drop's p_b to `share` of its Laplace pressure sigma / R_eq, R_eq the radius of
    /// the circle of its particles' area.
    pub fn set_background(&mut self, disc: &Discretisation, share: f64) {
        self.background.clear();
        self.background.extend(self.particles.iter().map(|&n| share * laplace_pressure(disc, n as usize)));
        self.particle_background.clear();
        self.particle_background.extend(self.label.iter().map(|&d| self.background[d as usize]));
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

/// The share of a drop's Laplace pressure that its boundary polygon carries: what
/// [`Drops::set_background`] is given, a resource so that the search system
/// (`search_drops` in lib.rs) can read it.
#[derive(Resource, Debug, Clone, Copy)]
pub struct PolygonShare(pub f64);
