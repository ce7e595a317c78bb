//! Tartakovsky & Meakin's inter-particle interaction force (Eq. 35):
//! F_ij = s_ij cos(1.5 pi r_ij / (3h)) r_ij/|r_ij| for r_ij < 3h, repulsive below h and
//! attractive between h and 3h; the acceleration of i is sum_j F_ij / m_i.

use crate::components::{Acceleration, Position, single_table};
use crate::neighbours::Neighbours;
use crate::params::Discretisation;
use bevy_ecs::prelude::*;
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

/// Adds sum_j F_ij / m to every particle's acceleration (Eq. 35).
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
    let phase = 1.5 * PI / disc.kernel.support();
    let support2 = disc.kernel.support() * disc.kernel.support();
    acc.par_iter_mut().enumerate().for_each(|(i, out)| {
        let mut sum = glam::DVec2::ZERO;
        for &j in nb.of(i) {
            let r_ij = x[i].0 - x[j as usize].0;
            // The cosine does not vanish at the support: candidates beyond it are skipped.
            if r_ij.length_squared() >= support2 {
                continue;
            }
            let r = r_ij.length();
            sum += (s_over_m * (phase * r).cos() / r) * r_ij;
        }
        out.0 += sum;
    });
}
