//! Free-surface geometry: detection by the divergence of position (Eq. 27), inward normals
//! from the colour gradient (Eq. 28) and curvature (Eq. 29). CSF needs all three every step;
//! the probe schedule measures them for any model.

use crate::components::{Curvature, Normal, Position, PositionDivergence, SurfaceFlag, Volume, single_table};
use crate::neighbours::Neighbours;
use crate::params::Discretisation;
use bevy_ecs::prelude::*;
use glam::DVec2;
use rayon::prelude::*;

/// epsilon * d of Eq. 29 (epsilon = 0.5, d = 2): the reading of SPEC.md section 2, under which
/// points on a circle with radial normals give kappa = 1/R exactly.
const CURVATURE_SCALE: f64 = 0.5 * 2.0;

/// Stage `FreeSurface`: div r_i = -sum_j V_j r_ij . grad_i W_ij (about 2 inside); surface when
/// div r_i <= threshold (Eq. 27). On the surface n_i = grad c_i / |grad c_i| with
/// grad c_i = sum_j V_j grad_i W_ij, pointing inward (Eq. 28); zero elsewhere.
pub fn detect_free_surface(
    mut query: Query<(&Position, &Volume, &mut PositionDivergence, &mut SurfaceFlag, &mut Normal)>,
    neighbours: Res<Neighbours>,
    disc: Res<Discretisation>,
) {
    let Some((x, vol, mut div, mut flag, mut normal)) =
        single_table(query.contiguous_iter_mut().expect("dense"))
    else {
        return;
    };
    let nb = &*neighbours;
    let threshold = disc.numerics.surface_threshold;
    div.par_iter_mut().zip(flag.par_iter_mut()).zip(normal.par_iter_mut()).enumerate().for_each(
        |(i, ((div, flag), normal))| {
            let mut div_r = 0.0;
            let mut grad_c = DVec2::ZERO;
            for (j, f_ij) in nb.pairs(i) {
                let r_ij = x[i].0 - x[j].0;
                let grad_w_ij = f_ij * r_ij;
                let v_j = vol[j].0;
                div_r -= v_j * r_ij.dot(grad_w_ij);
                grad_c += v_j * grad_w_ij;
            }
            div.0 = div_r;
            flag.0 = div_r <= threshold;
            normal.0 = if flag.0 { grad_c.normalize_or_zero() } else { DVec2::ZERO };
        },
    );
}

/// kappa_i = -epsilon d [sum_j V_j (n_i - n_j) . grad_i W_ij] / [sum_j V_j |r_ij| dW/dr],
/// both sums over surface neighbours j only (Eq. 29 as SPEC.md reads it); zero off the
/// surface or with no surface neighbour.
pub fn curvature(
    mut query: Query<(&Position, &Volume, &SurfaceFlag, &Normal, &mut Curvature)>,
    neighbours: Res<Neighbours>,
) {
    let Some((x, vol, flag, normal, mut kappa)) = single_table(query.contiguous_iter_mut().expect("dense"))
    else {
        return;
    };
    let nb = &*neighbours;
    kappa.par_iter_mut().enumerate().for_each(|(i, out)| {
        out.0 = 0.0;
        if !flag[i].0 {
            return;
        }
        let (mut num, mut den) = (0.0, 0.0);
        for (j, f_ij) in nb.pairs(i) {
            if !flag[j].0 {
                continue;
            }
            let r_ij = x[i].0 - x[j].0;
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
