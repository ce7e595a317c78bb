//! Tartakovsky & Meakin's inter-particle interaction force (Eq. 35):
//! F_ij = s_ij cos(1.5 pi r_ij / (3h)) r_ij/|r_ij| for r_ij < 3h, repulsive below h and
//! attractive between h and 3h; the acceleration of i is sum_j F_ij / m_i.

use crate::components::{Acceleration, Position, single_table};
use crate::lanes::{self, LANES, total};
use crate::neighbours::Neighbours;
use crate::params::Discretisation;
use bevy_ecs::prelude::*;
use glam::DVec2;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Parameters of the IIF model.
#[derive(Resource, Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IifParams {
    /// Pair force strength s_ij (N per metre of depth). The paper's "0.012 for water" has
    /// no units and no rule: this is the model's tuning parameter.
    pub strength: f64,
}

/// The systems of the IIF model, inside the `SurfaceTension` stage.
#[derive(SystemSet, Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct IifSystems;

/// Adds sum_j F_ij / m to every particle's acceleration (Eq. 35), over candidates in lanes.
pub fn iif_force(
    mut query: Query<(&Position, &mut Acceleration)>,
    neighbours: Res<Neighbours>,
    disc: Res<Discretisation>,
    params: Res<IifParams>,
) {
    let Some((x, mut acc)) = single_table(query.contiguous_iter_mut().expect("dense")) else {
        return;
    };
    let nb = &*neighbours;
    let s_over_m = params.strength / disc.mass;
    let support = disc.kernel.support();
    let phase = 1.5 * PI / support;
    acc.par_iter_mut().enumerate().for_each(|(i, out)| {
        let mut sum = [[0.0; LANES]; 2];
        for js in nb.of(i).chunks(LANES) {
            // A lane left over holds a pair beyond the support (within the cosine's 2 pi).
            let mut r_ij = [[1.2 * support; LANES], [0.0; LANES]];
            for (k, &j) in js.iter().enumerate() {
                let d = x[i].0 - x[j as usize].0;
                (r_ij[0][k], r_ij[1][k]) = (d.x, d.y);
            }
            pair_forces(&mut sum, &r_ij, support, phase, s_over_m);
        }
        out.0 += DVec2::new(total(&sum[0]), total(&sum[1]));
    });
}

/// Adds F_ij / m of the pairs r_ij to the lane sums: straight-line code over arrays, which
/// the compiler turns into vector instructions (see [`crate::lanes`]). Out of line because,
/// inlined into the loop over candidates, it was left scalar (measured 12% slower).
#[inline(never)]
fn pair_forces(
    sum: &mut [[f64; LANES]; 2],
    r_ij: &[[f64; LANES]; 2],
    support: f64,
    phase: f64,
    s_over_m: f64,
) {
    let [rx, ry] = r_ij;
    for k in 0..LANES {
        let r = (rx[k] * rx[k] + ry[k] * ry[k]).sqrt();
        let f = s_over_m * lanes::cos(phase * r) / r;
        // The cosine does not vanish at the support: beyond it a pair adds nothing.
        let f = if r < support { f } else { 0.0 };
        sum[0][k] += f * rx[k];
        sum[1][k] += f * ry[k];
    }
}
