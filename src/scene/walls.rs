//! Walls: fixed solid shapes of particles on the liquid's lattice (docs/scenes.md, Walls).
//!
//! A wall takes the body shapes and the one hexagonal lattice of [`bodies`]: its particles
//! are the lattice points inside its shape that lie within the kernel's support 3h of its
//! boundary. A deeper point would never reach a liquid particle, so it is left out. A liquid
//! touching a wall shares no lattice point with it (both keep only the points strictly
//! inside), and walls that overlap share theirs, which appear once.

use super::bodies::{self, Circle, Ellipse, Polygon, Rectangle, Shape};
use super::{Geometry, Scene};
use droplet_systems::kernel::Wendland2D;
use droplet_systems::params::Discretisation;
use droplet_systems::particles::drops::LINK_SPACINGS;
use droplet_systems::walls::{Slip, WallParticle};
use glam::DVec2;
use serde::{Deserialize, Serialize};
use std::collections::{HashMap, HashSet};

/// One wall as written: exactly one shape, its contact angle and its slip. No velocity:
/// walls are fixed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Wall {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub circle: Option<Circle>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ellipse: Option<Ellipse>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rectangle: Option<Rectangle>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub polygon: Option<Polygon>,
    /// The static contact angle (degrees), measured inside the liquid: in (0, 180).
    pub contact_angle: f64,
    /// How the wall holds the liquid along it; no-slip when absent.
    #[serde(default)]
    pub slip: Slip,
}

impl Wall {
    /// The shape keys given: exactly one for a valid wall.
    pub fn shapes(&self) -> Vec<(&'static str, Shape<'_>)> {
        bodies::shape_keys(
            self.circle.as_ref(),
            self.ellipse.as_ref(),
            self.rectangle.as_ref(),
            self.polygon.as_ref(),
        )
    }

    /// The wall's first shape: its one shape once the scene is checked.
    pub fn shape(&self) -> Option<Shape<'_>> {
        self.shapes().first().map(|&(_, shape)| shape)
    }

    /// The wall's particles as lattice indices (i, j), row by row: the points of its shape
    /// less deep than `support` (m).
    pub fn lattice(&self, spacing: f64, support: f64) -> Vec<(i64, i64)> {
        let Some(shape) = self.shape() else { return Vec::new() };
        let mut points = shape.lattice(spacing);
        points.retain(|&ij| shape.depth(bodies::lattice_point(ij, spacing)) < support);
        points
    }
}

impl Scene {
    /// The kernel's support 3h at the start (m), h = h/Δs x Δs: how deep a wall's particles
    /// reach and how thick a wall must be.
    pub fn kernel_support(&self) -> f64 {
        Wendland2D::new(self.numerics.h_over_dx * self.geometry.spacing()).support()
    }

    /// The walls' particles, each with its wall's slip and contact angle: every wall's
    /// [`Wall::lattice`] in the scene's order, a point that two walls share once, with the
    /// first one's. Empty without walls.
    pub fn wall_particles(&self) -> Vec<WallParticle> {
        let (spacing, support) = (self.geometry.spacing(), self.kernel_support());
        let mut seen = HashSet::new();
        let mut particles = Vec::new();
        for wall in &self.walls {
            for ij in wall.lattice(spacing, support) {
                // One lattice: a shared point has the same indices, and so the same position.
                if seen.insert(ij) {
                    particles.push(WallParticle {
                        position: bodies::lattice_point(ij, spacing),
                        slip: wall.slip,
                        contact_angle: wall.contact_angle.to_radians(),
                    });
                }
            }
        }
        particles
    }

    /// Each liquid particle's starting density beside the wall particles `walls` (of
    /// [`Scene::wall_particles`]), for the particles at `x` in the order of
    /// [`super::Geometry::particles_start`]: in a body that touches a wall (a particle within
    /// the drop link of a wall particle) under a body force g, hydrostatic, Eq. 3 inverted at
    /// p = rho0 |g| (top - height), height against g and top the body's highest particle,
    /// since it rests on the wall from the start and a uniform start rings with the column's
    /// sound (rho0 g H of amplitude, which the density diffusion damps over tens of ms); the
    /// layout's density elsewhere.
    pub fn start_densities(&self, x: &[DVec2], walls: &[WallParticle], disc: &Discretisation) -> Vec<f64> {
        let mut rho = vec![disc.initial_density; x.len()];
        let g = disc.body_force;
        if g == DVec2::ZERO || walls.is_empty() {
            return rho;
        }
        let link = LINK_SPACINGS * disc.spacing;
        let cell = |p: DVec2| ((p.x / link).floor() as i64, (p.y / link).floor() as i64);
        let mut grid: HashMap<(i64, i64), Vec<DVec2>> = HashMap::new();
        for w in walls {
            grid.entry(cell(w.position)).or_default().push(w.position);
        }
        let touches = |p: DVec2| {
            let (i, j) = cell(p);
            (i - 1..=i + 1).any(|a| {
                (j - 1..=j + 1)
                    .any(|b| grid.get(&(a, b)).is_some_and(|w| w.iter().any(|q| (*q - p).length() < link)))
            })
        };
        let up = -g.normalize();
        let mut start = 0;
        for count in self.geometry.body_particle_counts() {
            let body = start..start + count;
            start += count;
            if !x[body.clone()].iter().any(|&p| touches(p)) {
                continue;
            }
            let top = x[body.clone()].iter().map(|p| p.dot(up)).fold(f64::NEG_INFINITY, f64::max);
            for i in body {
                let p = disc.fluid.density * g.length() * (top - x[i].dot(up));
                rho[i] = disc.fluid.density_at(p);
            }
        }
        rho
    }
}

/// With walls under a body force g, sqrt(2 |g| D): the speed of a fall across the scene's
/// extent D along g (its liquid and walls), the fastest a body can meet a wall and the scale
/// of its hydrostatic pressure, rho0 |g| D = rho0 u^2 / 2, which the default sound speed
/// keeps at a flow Mach number. None without walls or force, or with a shape not yet checked
/// (a non-finite extent: the checks reject it).
pub fn fall_speed(geometry: &Geometry, walls: &[Wall], body_force: Option<DVec2>) -> Option<f64> {
    let g = body_force.filter(|g| *g != DVec2::ZERO && !walls.is_empty())?;
    let down = g.normalize();
    let liquid: Vec<(DVec2, DVec2)> = match geometry {
        // The Eq. 33 ellipse's semi-axes, or the circle's radius.
        Geometry::Ring(ring) => {
            let half = ring.stretch_theta.map_or(DVec2::splat(ring.radius), |theta| {
                let scale = ring.radius * (2.0 / theta.sin()).sqrt();
                DVec2::new(scale * (0.5 * theta).sin(), scale * (0.5 * theta).cos())
            });
            vec![(-half, half)]
        }
        Geometry::Bodies(b) => b.bodies.iter().filter_map(|body| body.shape()).map(|s| s.bounds()).collect(),
    };
    let boxes = liquid.into_iter().chain(walls.iter().filter_map(Wall::shape).map(|s| s.bounds()));
    let along: Vec<f64> = boxes
        .flat_map(|(lo, hi)| [lo, hi, DVec2::new(lo.x, hi.y), DVec2::new(hi.x, lo.y)])
        .map(|p| p.dot(down))
        .collect();
    let extent = along.iter().copied().fold(f64::NEG_INFINITY, f64::max)
        - along.iter().copied().fold(f64::INFINITY, f64::min);
    extent.is_finite().then(|| (2.0 * g.length() * extent).sqrt())
}
