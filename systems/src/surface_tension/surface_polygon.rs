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
//!
//! The boundary's polygon also carries the background pressure p_b, the Laplace pressure
//! sigma / R_eq of the drop's equivalent circle less the share that stays in the particles
//! (`numerics.laplace_pressure_in_particles`), which the equation of state leaves out (the
//! fluid pass takes p - p_b): the energy p_b sum_i V_i of p_b in every particle is
//! replaced by p_b times the liquid's area, the polygon's A plus the half row of its vertices
//! outside it, L Δs/2. So E = (sigma - p_b Δs/2) L - p_b A, and each vertex feels the line
//! tension sigma - p_b Δs/2 and p_b dA/dx_i, p_b times half of each of its edges' outward
//! normal length. The half row puts p_b at R_eq = R_0 + Δs/2, not at the vertices' R_0: the
//! polygon is then balanced by its own forces and the particles' share, and a mode's work
//! against p_b is done at the liquid's edge, whose motion the vertices' row carries (without
//! it, mode 2 of the discrete forces was 0.74% short at N = 1261 and 0.50% at 4921; with it
//! +0.25% and +0.00%: `systems/tests/it/linear_modes.rs`). The area of
//! the kernel sums, sum_i m / rho_i, moves with the lattice's shear as well as with its area
//! (a ring packing's interior kernel sum rises by d2 e^2 / 2, d2 = 0.051, at a shear e at
//! h = Δs: `density::tests`), so p_b in every particle made the lattice an elastic solid of
//! d2/3 of mode 2's capillary stiffness: a shorter period, and a numerical damping as the
//! lattice relaxes it. The polygon's area has no such part; the share left in the particles
//! keeps the pair forces repulsive.

use crate::pairs::neighbours::Neighbours;
use crate::params::Discretisation;
use crate::particles::components::{Acceleration, Position, PositionDivergence, single_table};
use crate::particles::drops::Drops;
use crate::terms::free_surface::SURFACE_REGION_DIV_R;
use crate::walls::Walls;
use bevy_ecs::prelude::*;
use glam::DVec2;
use rayon::prelude::*;

/// alpha / h. The alpha shape fills a gap between two surfaces narrower than 2 alpha, and its
/// line tension across the gap's mouth pulls the two sides together: at 1.5h (2 alpha = 3h,
/// the support) touching drops clumped there (docs/theory.md section 9). A smaller alpha makes
/// larger energy jumps (the sagitta falls as 1/alpha) and must keep every vertex in the
/// surface region (`VERTEX_DIV_R`): at h an empty disc leaves a lattice particle div r 1.84,
/// and the coarse water square clumped.
pub const ALPHA_OVER_H: f64 = 1.25;

/// Which sides of the edge a, b (a < b, so that both ends see the same discs) are open, looking
/// for particles among `others` (positions, a and b among them or not): bit 0 for the disc
/// left of a -> b, bit 1 for the one on its right.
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
    let empty = |c: DVec2| {
        others.iter().all(|&k| {
            let k = k as usize;
            k == a || k == b || (x[k].0 - c).length_squared() >= alpha2
        })
    };
    u32::from(empty(mid + offset)) | (u32::from(empty(mid - offset)) << 1)
}

/// The boundary edges from i to j with open sides `sides` (of [`open_sides`]), directed with
/// the liquid on their left: x_q - x_p of each, the open side on its right.
fn directed(i: usize, j: usize, x: &[Position], sides: u32) -> impl Iterator<Item = DVec2> {
    // The disc left of a -> b (a < b) is open, so the liquid is left of b -> a.
    let d = if i < j { x[j].0 - x[i].0 } else { x[i].0 - x[j].0 };
    [(sides & 1 != 0).then_some(-d), (sides & 2 != 0).then_some(d)].into_iter().flatten()
}

/// div r (Eq. 27) at and above which a particle is no vertex: an empty disc of radius alpha
/// touching it takes its div r to 1.52 or less (a hex lattice at h = Δs with the disc cut out,
/// every direction), so the free-surface region of [`SURFACE_REGION_DIV_R`] holds every vertex.
const VERTEX_DIV_R: f64 = SURFACE_REGION_DIV_R;

/// The boundary edges of particle i: (j, open sides) for each neighbour j.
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
    /// Its length (m).
    pub length: f64,
    /// The area it encloses (m^2), the liquid on the left of each edge.
    pub area: f64,
    /// How many particles are its vertices.
    pub vertices: usize,
}

impl Boundary {
    const NONE: Self = Self { length: 0.0, area: 0.0, vertices: 0 };

    /// Its energy sigma L - p_b (A + L Δs/2) (J/m), for one drop of background `p_b`.
    pub fn energy(&self, disc: &Discretisation, p_b: f64) -> f64 {
        line_coefficient(disc, p_b) * self.length - p_b * self.area
    }
}

/// sigma - p_b Δs/2: p_b acts on the liquid's area, the polygon's plus the half row of the
/// vertices outside it, A + L Δs/2.
pub fn line_coefficient(disc: &Discretisation, p_b: f64) -> f64 {
    disc.fluid.surface_tension - 0.5 * p_b * disc.spacing
}

/// The boundary of the particles at `x` (div r and the neighbour lists of those positions).
pub fn boundary(x: &[Position], div_r: &[PositionDivergence], neighbours: &Neighbours, h: f64) -> Boundary {
    let alpha = ALPHA_OVER_H * h;
    (0..x.len())
        .into_par_iter()
        .map(|i| {
            // Each edge is found from both ends; x_i x (x_i + d) / 2 = x_i x d / 2.
            edges(i, x, div_r, neighbours, alpha).fold(Boundary::NONE, |b, (j, sides)| Boundary {
                length: b.length + 0.5 * f64::from(sides.count_ones()) * (x[j].0 - x[i].0).length(),
                area: b.area + directed(i, j, x, sides).map(|d| 0.25 * x[i].0.perp_dot(d)).sum::<f64>(),
                vertices: 1,
            })
        })
        .reduce(
            || Boundary::NONE,
            |a, b| Boundary {
                length: a.length + b.length,
                area: a.area + b.area,
                vertices: a.vertices + b.vertices,
            },
        )
}

/// Adds -grad(sigma L - p_b (A + L Δs/2)) / m to every particle: (sigma - p_b Δs/2)
/// (x_j - x_i)/|x_j - x_i| and p_b times half the outward normal -perp(x_q - x_p) of each of
/// its edges, p_b the mean of the edge's ends' drops' (one drop's, but across a gap of under
/// 2 alpha between two drops, which the alpha shape bridges). Where the boundary ends at a
/// wall, its end vertex is a contact point, whose force [`contact`] sets and spreads.
pub fn line_tension(
    mut query: Query<(&Position, &PositionDivergence, &mut Acceleration)>,
    neighbours: Res<Neighbours>,
    disc: Res<Discretisation>,
    drops: Res<Drops>,
    walls: Res<Walls>,
    mut contacts: Local<Vec<ContactEnd>>,
) {
    let Some((x, div_r, acc)) = single_table(query.contiguous_iter_mut().expect("dense")) else {
        return;
    };
    let alpha = ALPHA_OVER_H * disc.h();
    let m = disc.mass;
    let acc = &mut ContiguousMut::bypass_change_detection_split(acc).0[..walls.fluid];
    contacts.clear();
    contacts.par_extend(acc.par_iter_mut().enumerate().filter_map(|(i, acc)| {
        let p_i = drops.background_of(i);
        let (mut a, mut open, mut leaves) = (DVec2::ZERO, 0, false);
        for (j, sides) in edges(i, x, div_r, &neighbours, alpha) {
            let p_b = 0.5 * (p_i + drops.background_of(j));
            let pull = f64::from(sides.count_ones()) * (x[j].0 - x[i].0).normalize();
            let mut push = DVec2::ZERO;
            for d in directed(i, j, x, sides) {
                push -= d.perp();
                // Read only when this is i's one open side: whether the boundary leaves i.
                leaves = d.dot(x[j].0 - x[i].0) > 0.0;
            }
            a += line_coefficient(&disc, p_b) / m * pull + 0.5 * p_b / m * push;
            open += sides.count_ones();
        }
        // Every vertex of a closed boundary has two open sides; one, its boundary ends at a wall.
        if open == 1
            && let Some(wall) = wall_beside(i, x, &neighbours, &walls, &disc)
        {
            return Some(ContactEnd { vertex: i, a, wall, leaves });
        }
        acc.0 += a;
        None
    }));
    for end in contacts.iter() {
        let ContactEnd { mut vertex, mut a, mut wall, leaves } = *end;
        // Where the liquid meets the wall at more than about 90 degrees, the gas's wedge is
        // narrower than alpha's discs and the boundary ends rows above the wall: its last
        // vertex steps down to the wall along the liquid's outermost particles, each step an
        // edge of the line tension, so that the foot below it is held too (T37).
        let line = line_coefficient(&disc, drops.background_of(vertex)) / m;
        while wall.height > FIRST_ROW * disc.spacing {
            let Some((next, next_wall)) = step_down(vertex, wall, leaves, x, &neighbours, &walls, &disc)
            else {
                break;
            };
            let pull = line * (x[next].0 - x[vertex].0).normalize();
            acc[vertex].0 += a + pull;
            (vertex, a, wall) = (next, -pull, next_wall);
        }
        // The liquid at a contact line moves as one: each contact force is shared among the
        // vertex's liquid neighbours with the weight 1 - r/3h (T35). On the vertex alone it
        // tore the vertex off along the wall; shared by the kernel's weights a drop spreading
        // to 45 degrees clumped at its tip, shared evenly one receding to 135 degrees.
        let force = contact(a, wall.normal, wall.cos_angle, leaves, disc.fluid.surface_tension / m);
        let others = neighbours.of(vertex).iter().map(|&j| j as usize).filter(|&j| j < walls.fluid);
        let near = || std::iter::once(vertex).chain(others.clone());
        let weight = |j: usize| (1.0 - (x[j].0 - x[vertex].0).length() / disc.kernel.support()).max(0.0);
        let total: f64 = near().map(weight).sum();
        for j in near() {
            acc[j].0 += weight(j) / total * force;
        }
    }
}

/// The end of the boundary at a wall, before [`line_tension`] applies its contact force.
#[derive(Clone, Copy, Debug)]
pub struct ContactEnd {
    vertex: usize,
    /// The boundary's forces on the vertex (over m).
    a: DVec2,
    wall: WallSide,
    /// The boundary leaves the vertex (the liquid on its left); else it arrives there.
    leaves: bool,
}

/// The wall beside a liquid particle.
#[derive(Clone, Copy, Debug)]
struct WallSide {
    /// Its unit normal, into the liquid.
    normal: DVec2,
    /// The cosine of its contact angle.
    cos_angle: f64,
    /// The particle's height above the wall's first row of particles, along `normal`.
    height: f64,
}

/// The height over the wall's first row, in spacings, below which a liquid particle is in the
/// liquid's first row: a lattice's first row stands one spacing over it, its second 1.87.
const FIRST_ROW: f64 = 1.5;

/// The wall at particle i: the kernel-weighted means of the normal and cos theta over the wall
/// particles among i's neighbours, and i's height over the nearest; `None` with none.
fn wall_beside(
    i: usize,
    x: &[Position],
    neighbours: &Neighbours,
    walls: &Walls,
    disc: &Discretisation,
) -> Option<WallSide> {
    let wall = || neighbours.of(i).iter().map(|&k| k as usize).filter(|&k| k >= walls.fluid);
    let (mut away, mut cos_sum, mut w_sum) = (DVec2::ZERO, 0.0, 0.0);
    for k in wall() {
        let r = x[i].0 - x[k].0;
        let w = disc.kernel.w(r.length());
        away += w * r;
        cos_sum += w * walls.cos_angle[k - walls.fluid];
        w_sum += w;
    }
    if w_sum == 0.0 {
        return None;
    }
    let normal = away.normalize_or_zero();
    let height = wall().map(|k| (x[i].0 - x[k].0).dot(normal)).fold(f64::INFINITY, f64::min);
    Some(WallSide { normal, cos_angle: cos_sum / w_sum, height })
}

/// The next vertex down from a boundary's end `vertex` toward its wall: of the liquid
/// neighbours at least a quarter row lower, the outermost (gift wrapping: none lies outside the
/// edge to it), with its wall; `None` if there is none.
fn step_down(
    vertex: usize,
    wall: WallSide,
    leaves: bool,
    x: &[Position],
    neighbours: &Neighbours,
    walls: &Walls,
    disc: &Discretisation,
) -> Option<(usize, WallSide)> {
    let xv = x[vertex].0;
    // Outside the edge between the vertex and the liquid's next particle down: on the edge's
    // right, directed with the liquid on its left (toward the vertex if the boundary leaves it).
    let outside = |best: DVec2, k: DVec2| {
        if leaves { (xv - best).perp_dot(k - best) < 0.0 } else { (best - xv).perp_dot(k - xv) < 0.0 }
    };
    let mut next: Option<(usize, WallSide)> = None;
    for &k in neighbours.of(vertex) {
        let k = k as usize;
        if k >= walls.fluid {
            continue;
        }
        let Some(side) = wall_beside(k, x, neighbours, walls, disc) else {
            continue;
        };
        if side.height > wall.height - 0.25 * disc.spacing {
            continue;
        }
        if next.is_none_or(|(best, _)| outside(x[best].0, x[k].0)) {
            next = Some((k, side));
        }
    }
    next
}

/// The force (over m) of the contact line at a contact vertex, the end of the boundary at a
/// wall of unit normal `normal` (into the liquid) and contact angle theta, from `a`, the
/// boundary's forces on the vertex (T35): the wall holds the contact line on it, so only the
/// part of `a` along the wall moves it, and the wall's own energy, -sigma cos(theta) times the
/// wetted length, pulls it outward along the wall with sigma cos(theta) (Young's balance: at
/// rest the boundary's last edge meets the wall at theta). `leaves`: the boundary leaves the
/// vertex (the liquid on its left), so that outward is -perp(normal); else it arrives, and
/// outward is perp(normal).
fn contact(a: DVec2, normal: DVec2, cos_angle: f64, leaves: bool, sigma_over_m: f64) -> DVec2 {
    let outward = if leaves { -normal.perp() } else { normal.perp() };
    outward * (outward.dot(a) + sigma_over_m * cos_angle)
}
