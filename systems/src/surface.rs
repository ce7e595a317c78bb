//! Curvature of the free surface (Eq. 29), from the flags and normals that the pair pass
//! finds (Eqs. 27, 28, in [`crate::interactions`]). CSF needs it every step; the probe
//! schedule measures it for any model.

use crate::components::{Curvature, Normal, Position, SurfaceFlag, Volume, single_table};
use crate::neighbours::Neighbours;
use crate::params::Discretisation;
use bevy_ecs::prelude::*;
use rayon::prelude::*;

/// epsilon * d of Eq. 29 (epsilon = 0.5, d = 2): the reading of SPEC.md section 2, under which
/// points on a circle with radial normals give kappa = 1/R exactly.
const CURVATURE_SCALE: f64 = 0.5 * 2.0;

/// Stage `Curvature`: kappa_i = -epsilon d [sum_j V_j (n_i - n_j) . grad_i W_ij] / [sum_j V_j |r_ij| dW/dr],
/// both sums over surface neighbours j only (Eq. 29 as SPEC.md reads it); zero off the
/// surface or with no surface neighbour.
pub fn curvature(
    mut query: Query<(&Position, &Volume, &SurfaceFlag, &Normal, &mut Curvature)>,
    neighbours: Res<Neighbours>,
    disc: Res<Discretisation>,
) {
    let Some((x, vol, flag, normal, mut kappa)) = single_table(query.contiguous_iter_mut().expect("dense"))
    else {
        return;
    };
    let (nb, kernel) = (&*neighbours, &disc.kernel);
    kappa.par_iter_mut().enumerate().for_each(|(i, out)| {
        out.0 = 0.0;
        if !flag[i].0 {
            return;
        }
        let (mut num, mut den) = (0.0, 0.0);
        for &j in nb.of(i) {
            let j = j as usize;
            if !flag[j].0 {
                continue;
            }
            let r_ij = x[i].0 - x[j].0;
            // Zero beyond the support.
            let f_ij = kernel.dw_dr_over_r(r_ij.length());
            let v_j = vol[j].0;
            // |r_ij| dW/dr = F_ij r^2.
            num += v_j * f_ij * (normal[i].0 - normal[j].0).dot(r_ij);
            den += v_j * f_ij * r_ij.length_squared();
        }
        if den != 0.0 {
            out.0 = -CURVATURE_SCALE * num / den;
        }
    });
}
