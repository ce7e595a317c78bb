//! Neighbour lists from a cell-linked search (cell size = support 3h plus a skin) that is
//! redone only when some particle has moved half the skin since the last search (Verlet
//! lists): between searches the lists are read as they are, and every pair loop weighs
//! each candidate by the kernel, which is zero beyond the support.
//!
//! Each particle's candidates are stored in a fixed-stride row, so the search fills rows in
//! parallel with no locks. A row that would overflow grows the stride and the search is
//! redone: no neighbour is ever dropped.

use crate::kernel::Wendland2D;
use crate::params::Discretisation;
use crate::particles::components::{Position, single_table};
use bevy_ecs::prelude::*;
use glam::DVec2;
use rayon::prelude::*;

/// Skin of the candidate lists, as a fraction of the support: a pair farther apart than
/// (1 + SKIN) 3h at the search cannot come within 3h before a particle has moved SKIN 3h / 2.
/// At 0.05 the pair loops read 10% more pairs than lie in the support, and the oscillating
/// droplet searches every ~125 steps; 0.03, 0.07 and 0.1 measured slower.
pub const SKIN: f64 = 0.05;

/// Spare slots per row beyond the largest candidate count of the last search.
const ROW_MARGIN: usize = 8;

/// Neighbour candidates: for particle i (its row in the particle table), every j != i that
/// was within (1 + SKIN) 3h at the last search, in a deterministic order. They include every
/// j within the support 3h now; none is farther than (1 + 2 SKIN) 3h.
#[derive(Resource, Debug, Default)]
pub struct Neighbours {
    stride: usize,
    count: Vec<u32>,
    candidates: Vec<u32>,
    /// Cell searches run so far.
    pub searches: u64,
    searched_at: Vec<DVec2>,
    cell_start: Vec<u32>,
    cell_items: Vec<u32>,
    cell_of: Vec<u32>,
}

impl Neighbours {
    /// Neighbour candidates j of particle i.
    #[inline]
    pub fn of(&self, i: usize) -> &[u32] {
        &self.candidates[i * self.stride..i * self.stride + self.count[i] as usize]
    }

    /// Brings the candidates up to positions `x` for the support of `kernel`: searches again
    /// if some particle has moved more than half the skin since the last search.
    pub fn rebuild(&mut self, x: &[Position], kernel: &Wendland2D) {
        let support = kernel.support();
        let skin = SKIN * support;
        let limit2 = (0.5 * skin) * (0.5 * skin);
        let stale = self.searched_at.len() != x.len()
            || x.par_iter()
                .zip(&self.searched_at)
                .with_min_len(crate::ELEMENTWISE_MIN_LEN)
                .any(|(p, q)| (p.0 - *q).length_squared() > limit2);
        if stale {
            self.search(x, support + skin);
        }
    }

    /// Cell search: every pair within `radius` becomes a candidate.
    fn search(&mut self, x: &[Position], radius: f64) {
        let n = x.len();
        self.searches += 1;
        self.searched_at.clear();
        self.searched_at.extend(x.iter().map(|p| p.0));
        self.count.resize(n, 0);
        if n == 0 {
            return;
        }
        let grid = CellGrid::bin(x, radius, &mut self.cell_of, &mut self.cell_start, &mut self.cell_items);
        if self.stride == 0 {
            // A first guess: about twice the candidates of a full support at h = Δs.
            self.stride = 64;
        }
        loop {
            self.candidates.resize(n * self.stride, 0);
            let stride = self.stride;
            let (cell_start, cell_items, cell_of) = (&self.cell_start, &self.cell_items, &self.cell_of);
            let r2_max = radius * radius;
            let most = self
                .candidates
                .par_chunks_mut(stride)
                .zip(self.count.par_iter_mut())
                .enumerate()
                .map(|(i, (row, count))| {
                    let x_i = x[i].0;
                    let (cx, cy) = grid.coords(cell_of[i]);
                    let mut c = 0usize;
                    let (x_lo, x_hi) = (cx.saturating_sub(1), (cx + 1).min(grid.nx - 1));
                    for ny in cy.saturating_sub(1)..=(cy + 1).min(grid.ny - 1) {
                        // The cells of one row of the 3x3 block are consecutive in the sort.
                        let first = cell_start[ny * grid.nx + x_lo] as usize;
                        let last = cell_start[ny * grid.nx + x_hi + 1] as usize;
                        for &j in &cell_items[first..last] {
                            let r2 = (x_i - x[j as usize].0).length_squared();
                            // Branch-free: about a third of the candidates are kept, an
                            // unpredictable branch; the slot is written every time and kept
                            // by advancing past it.
                            if c < stride {
                                row[c] = j;
                            }
                            c += usize::from(r2 < r2_max && j as usize != i);
                        }
                    }
                    *count = c as u32;
                    c
                })
                .max()
                .unwrap_or(0);
            // Rows fit the largest count with a margin: grown when one overflows, tightened
            // (one more search) when they are far too wide, since they are most of the memory.
            let fitted = (most + ROW_MARGIN).next_multiple_of(8);
            if most <= stride && fitted + ROW_MARGIN >= stride {
                return;
            }
            self.stride = fitted;
        }
    }
}

/// The most cells a grid has per particle (plus 1024): a dense drop has about 1/9 of one.
const MAX_CELLS_PER_PARTICLE: usize = 4;

/// A uniform grid over the particles' bounding box.
#[derive(Clone, Copy)]
struct CellGrid {
    nx: usize,
    ny: usize,
}

impl CellGrid {
    /// Bins particles into cells of size `cell` by a counting sort: `cell_items` lists the
    /// particles of cell c in `cell_start[c]..cell_start[c + 1]`, in increasing index.
    fn bin(
        x: &[Position],
        cell: f64,
        cell_of: &mut Vec<u32>,
        cell_start: &mut Vec<u32>,
        cell_items: &mut Vec<u32>,
    ) -> Self {
        let (lo, hi) = x.iter().fold((x[0].0, x[0].0), |(lo, hi), p| (lo.min(p.0), hi.max(p.0)));
        // Casts saturate, so a non-finite coordinate lands in an edge cell instead of
        // indexing out of range; the diagnostics stage fails the run on it.
        let nx = (((hi.x - lo.x) / cell) as usize).saturating_add(1);
        let ny = (((hi.y - lo.y) / cell) as usize).saturating_add(1);
        let (lo, nx, ny) = if nx.saturating_mul(ny) <= MAX_CELLS_PER_PARTICLE * x.len() + 1024 {
            (lo, nx, ny)
        } else {
            // Particles far apart (a drop flying off, with no box to stop it) would make the
            // grid huge: a square window about their mean instead, the particles outside it in
            // its edge cells. Clamping shortens distances, so a pair within `cell` still lies
            // in neighbouring cells; only the edge cells' candidates grow.
            let side = ((MAX_CELLS_PER_PARTICLE * x.len() + 1024) as f64).sqrt() as usize;
            let finite = x.iter().map(|p| p.0).filter(|p| p.is_finite());
            let (sum, count) = finite.fold((DVec2::ZERO, 0usize), |(s, n), p| (s + p, n + 1));
            let mean = if count > 0 { sum / count as f64 } else { DVec2::ZERO };
            (mean - DVec2::splat(0.5 * side as f64 * cell), side, side)
        };
        let grid = Self { nx, ny };
        cell_of.clear();
        cell_of.extend(x.iter().map(|Position(p)| {
            let cx = (((p.x - lo.x) / cell) as usize).min(nx - 1);
            let cy = (((p.y - lo.y) / cell) as usize).min(ny - 1);
            (cy * nx + cx) as u32
        }));
        cell_start.clear();
        cell_start.resize(nx * ny + 1, 0);
        for &c in cell_of.iter() {
            cell_start[c as usize + 1] += 1;
        }
        for c in 0..nx * ny {
            cell_start[c + 1] += cell_start[c];
        }
        cell_items.resize(x.len(), 0);
        // Fill each cell from its start; `cell_start[c]` then ends at the next cell's start,
        // and is shifted back below.
        for (i, &c) in cell_of.iter().enumerate() {
            let slot = &mut cell_start[c as usize];
            cell_items[*slot as usize] = i as u32;
            *slot += 1;
        }
        for c in (1..=nx * ny).rev() {
            cell_start[c] = cell_start[c - 1];
        }
        cell_start[0] = 0;
        grid
    }

    #[inline]
    fn coords(&self, cell: u32) -> (usize, usize) {
        let c = cell as usize;
        (c % self.nx, c / self.nx)
    }
}

/// Stage `NeighbourGrid`: rebuilds [`Neighbours`] from the positions.
pub fn build_neighbours(
    query: Query<&Position>,
    disc: Res<Discretisation>,
    mut neighbours: ResMut<Neighbours>,
) {
    let x: &[Position] = single_table(query.contiguous_iter().expect("Position is dense")).unwrap_or(&[]);
    neighbours.rebuild(x, &disc.kernel);
}
