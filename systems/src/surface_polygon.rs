//! The free surface as the boundary of the particles' alpha shape (Edelsbrunner & Mücke 1994;
//! Dilts 1999's uncovered circles in SPH), and Eq. 25 integrated over it as a line tension:
//! the surface energy is sigma times the boundary's length, E = sigma sum_edges |x_i - x_j|,
//! and each particle feels minus its gradient, sigma (x_j - x_i)/|x_j - x_i| from every edge.
//!
//! An edge i, j (|x_i - x_j| < 2 alpha) is on the boundary once for each side on which the
//! disc of radius alpha through x_i and x_j holds no other particle. The edges are found
//! from both ends alike (the disc of a pair is computed in one order), so the forces come in
//! equal and opposite pairs. Unlike a surface set from a threshold on div r (Eq. 27), the
//! boundary changes only where a particle crosses such a disc, within its sagitta
//! alpha - sqrt(alpha^2 - |x_i - x_j|^2/4) of the edge, so E jumps by at most
//! 2 sagitta^2 / |x_i - x_j| of sigma a change, not by the length of a misjoined edge.

use crate::components::{Acceleration, Position, PositionDivergence, single_table};
use crate::neighbours::Neighbours;
use crate::params::Discretisation;
use crate::terms::free_surface::SURFACE_REGION_DIV_R;
use bevy_ecs::prelude::*;
use glam::DVec2;
use rayon::prelude::*;

/// alpha / h: the largest radius whose discs lie in every neighbour list (2 alpha = 3h, the
/// support), for the smallest energy jumps (the sagitta falls as 1/alpha).
pub const ALPHA_OVER_H: f64 = 1.5;

/// How many sides of the edge a, b (a < b, so that both ends see the same discs) are open: 0,
/// 1 or 2, looking for particles among `others` (positions, a and b among them or not).
fn open_sides(a: usize, b: usize, x: &[Position], others: &[u32], alpha: f64) -> u32 {
    let (xa, xb) = (x[a].0, x[b].0);
    let d = xb - xa;
    let l2 = d.length_squared();
    let alpha2 = alpha * alpha;
    if l2 >= 4.0 * alpha2 || l2 == 0.0 {
        return 0;
    }
    let mid = 0.5 * (xa + xb);
    let offset = d.perp() * ((alpha2 - 0.25 * l2) / l2).sqrt();
    [mid + offset, mid - offset]
        .into_iter()
        .filter(|&c| {
            others.iter().all(|&k| {
                let k = k as usize;
                k == a || k == b || (x[k].0 - c).length_squared() >= alpha2
            })
        })
        .count() as u32
}

/// div r (Eq. 27) at and above which a particle is no vertex: an empty disc of radius alpha
/// touching it takes its div r to about 1.33 or less (measured on a lattice with the disc
/// cut out), so the free-surface region of [`SURFACE_REGION_DIV_R`] holds every vertex.
const VERTEX_DIV_R: f64 = SURFACE_REGION_DIV_R;

/// The boundary edges of particle i: (j, number of open sides) for each neighbour j.
fn edges<'a>(
    i: usize,
    x: &'a [Position],
    div_r: &'a [PositionDivergence],
    neighbours: &'a Neighbours,
    alpha: f64,
) -> impl Iterator<Item = (usize, u32)> + 'a {
    let others = if div_r[i].0 < VERTEX_DIV_R { neighbours.of(i) } else { &[] };
    others.iter().filter_map(move |&j| {
        let j = j as usize;
        if div_r[j].0 >= VERTEX_DIV_R {
            return None;
        }
        let sides = open_sides(i.min(j), i.max(j), x, others, alpha);
        (sides > 0).then_some((j, sides))
    })
}

/// The boundary of the alpha shape, as its energy needs it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Boundary {
    /// Its length (m): E / sigma.
    pub length: f64,
    /// How many particles are its vertices.
    pub vertices: usize,
}

/// The boundary of the particles at `x` (div r and the neighbour lists of those positions).
pub fn boundary(x: &[Position], div_r: &[PositionDivergence], neighbours: &Neighbours, h: f64) -> Boundary {
    let alpha = ALPHA_OVER_H * h;
    (0..x.len())
        .into_par_iter()
        .map(|i| {
            // Each edge is found from both ends.
            edges(i, x, div_r, neighbours, alpha).fold(
                Boundary { length: 0.0, vertices: 0 },
                |b, (j, sides)| Boundary {
                    length: b.length + 0.5 * f64::from(sides) * (x[j].0 - x[i].0).length(),
                    vertices: 1,
                },
            )
        })
        .reduce(
            || Boundary { length: 0.0, vertices: 0 },
            |a, b| Boundary { length: a.length + b.length, vertices: a.vertices + b.vertices },
        )
}

/// Adds the line tension sigma sum_edges (x_j - x_i)/|x_j - x_i| / m to every particle.
pub fn line_tension(
    mut query: Query<(&Position, &PositionDivergence, &mut Acceleration)>,
    neighbours: Res<Neighbours>,
    disc: Res<Discretisation>,
) {
    let Some((x, div_r, acc)) = single_table(query.contiguous_iter_mut().expect("dense")) else {
        return;
    };
    let alpha = ALPHA_OVER_H * disc.h();
    let sigma_over_m = disc.fluid.surface_tension / disc.mass;
    ContiguousMut::bypass_change_detection_split(acc).0.par_iter_mut().enumerate().for_each(|(i, acc)| {
        let pull: DVec2 = edges(i, x, div_r, &neighbours, alpha)
            .map(|(j, sides)| f64::from(sides) * (x[j].0 - x[i].0).normalize())
            .sum();
        acc.0 += sigma_over_m * pull;
    });
}
