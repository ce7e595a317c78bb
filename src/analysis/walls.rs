//! What the walls' validations read from a run (docs/theory.md section 3, Walls): a pool's
//! hydrostatic pressure and a drop's impact on a wall.

use super::drops::Drop;
use super::{Sample, slope};
use glam::DVec2;

/// A pool at rest on a floor: its pressure against depth.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pool {
    /// H, the liquid's height from the floor's face to its top row's half row (m).
    pub height: f64,
    /// dp/dy fitted over the interior (Pa/m): -rho g at rest.
    pub gradient: f64,
    /// The fit's pressure at the floor's face (Pa): rho g H at rest.
    pub floor_pressure: f64,
}

/// The pool of particles at `x` with pressures `p`, `spacing` apart on a lattice of rows `row`
/// apart (m), filling a tank whose floor and sides bound its particles' box: the pressure
/// fitted against height over the interior, three spacings from each side, the floor and the
/// surface (beyond the kernel's support, where the walls' and the surface's layers of
/// particles weigh in). `None` for a pool whose interior spans less than a spacing in height.
pub fn pool(x: &[DVec2], p: &[f64], spacing: f64, row: f64) -> Option<Pool> {
    let (lo, hi) =
        x.iter().fold((DVec2::INFINITY, DVec2::NEG_INFINITY), |(lo, hi), q| (lo.min(*q), hi.max(*q)));
    let half_row = 0.5 * row;
    let (floor, top) = (lo.y - half_row, hi.y + half_row);
    let margin = 3.0 * spacing;
    let interior: Vec<(f64, f64)> = x
        .iter()
        .zip(p)
        .filter(|(q, _)| {
            q.x > lo.x + margin && q.x < hi.x - margin && q.y > floor + margin && q.y < top - margin
        })
        .map(|(q, &p)| (q.y, p))
        .collect();
    let heights = interior
        .iter()
        .map(|s| s.0)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| (a.min(y), b.max(y)));
    if heights.1 - heights.0 < spacing {
        return None;
    }
    let gradient = slope(&interior)?;
    let mean = |f: fn(&(f64, f64)) -> f64| interior.iter().map(f).sum::<f64>() / interior.len() as f64;
    let floor_pressure = mean(|s| s.1) - gradient * (mean(|s| s.0) - floor);
    Some(Pool { height: top - floor, gradient, floor_pressure })
}

/// A drop's impact on a wall, from its rows of drops.csv.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Impact {
    /// D0, the drop's diameter before it touches, 2 r_eq at the first sample (m).
    pub diameter: f64,
    /// The largest spreading factor, wetted width over D0, and when (s).
    pub max_spread: f64,
    pub at: f64,
    /// The spreading factor at the last sample; zero off the wall.
    pub final_spread: f64,
    /// The last sample at which the drop touched the wall (s), if it is off it at the end: a
    /// rebound.
    pub rebound: Option<f64>,
}

impl Impact {
    /// The impact of the largest drop (drop 0) of `rows`; `None` if it never touches a wall.
    pub fn of(rows: &[Drop]) -> Option<Self> {
        let first = rows.iter().find(|d| d.drop == 0)?;
        let diameter = 2.0 * first.r_eq;
        let spread = spreading(rows, diameter);
        let &(at, max_spread) = spread.iter().max_by(|a, b| a.1.total_cmp(&b.1))?;
        if max_spread == 0.0 {
            return None;
        }
        let &(_, final_spread) = spread.last()?;
        let rebound =
            (final_spread == 0.0).then(|| spread.iter().rev().find(|s| s.1 > 0.0).map(|s| s.0)).flatten();
        Some(Self { diameter, max_spread, at, final_spread, rebound })
    }
}

/// The spreading factor, wetted width over `diameter`, of drop 0 at each sample: zero off the wall.
pub fn spreading(rows: &[Drop], diameter: f64) -> Vec<(f64, f64)> {
    rows.iter().filter(|d| d.drop == 0).map(|d| (d.time, d.wetted_width.unwrap_or(0.0) / diameter)).collect()
}

/// The mean of `f` over the samples from time `from` (s) on: a resting drop's forces balance on
/// average, while each step a contact force moves between particles as the contact line's
/// last vertex changes, a kick of up to 4% of 2 sigma sin theta in a single sample.
pub fn late_mean(samples: &[Sample], from: f64, f: impl Fn(&Sample) -> f64) -> f64 {
    let late: Vec<f64> = samples.iter().filter(|s| s.time >= from).map(f).collect();
    late.iter().sum::<f64>() / late.len() as f64
}
