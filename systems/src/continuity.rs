//! Continuity (Eq. 14): D rho_i / Dt = sum_j m_j (v_i - v_j) . grad_i W_ij.

use crate::components::{DensityRate, Position, Velocity, single_table};
use crate::neighbours::Neighbours;
use crate::params::Discretisation;
use bevy_ecs::prelude::*;
use rayon::prelude::*;

/// Stage `Continuity`: writes [`DensityRate`].
pub fn continuity(
    mut query: Query<(&Position, &Velocity, &mut DensityRate)>,
    neighbours: Res<Neighbours>,
    disc: Res<Discretisation>,
) {
    let Some((x, v, mut rate)) = single_table(query.contiguous_iter_mut().expect("dense")) else {
        return;
    };
    let (nb, m) = (&*neighbours, disc.mass);
    rate.par_iter_mut().enumerate().for_each(|(i, out)| {
        let mut sum = 0.0;
        for (j, f_ij) in nb.pairs(i) {
            let grad_w_ij = f_ij * (x[i].0 - x[j].0);
            sum += (v[i].0 - v[j].0).dot(grad_w_ij);
        }
        out.0 = m * sum;
    });
}
