//! Pressure and viscous accelerations of the momentum equation (Eq. 15), and the equation of
//! state that feeds them (Eq. 3). The momentum system sets the acceleration; the surface
//! tension stage adds to it.

use crate::components::{Acceleration, Density, Position, PressureTerm, Velocity, Volume, single_table};
use crate::neighbours::Neighbours;
use crate::params::Discretisation;
use bevy_ecs::prelude::*;
use glam::DVec2;
use rayon::prelude::*;

/// p = B ((rho/rho0)^7 - 1), Eq. 3, stored as p / rho^2.
pub fn equation_of_state(mut query: Query<(&Density, &mut PressureTerm)>, disc: Res<Discretisation>) {
    let Some((rho, mut term)) = single_table(query.contiguous_iter_mut().expect("dense")) else {
        return;
    };
    let fluid = &disc.fluid;
    term.par_iter_mut()
        .zip(rho.par_iter())
        .for_each(|(t, rho)| t.0 = fluid.pressure(rho.0) / (rho.0 * rho.0));
}

/// Eq. 15 without the surface force: a_i = -sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) grad_i W_ij,
/// plus, for a viscous fluid (VISCOUS), the Morris term
/// sum_j m_j (mu_i + mu_j)/(rho_i rho_j) v_ij (1/r_ij) dW/dr, in one pass over the pairs.
/// Sets [`Acceleration`].
pub fn momentum<const VISCOUS: bool>(
    mut query: Query<(&Position, &Velocity, &Density, &Volume, &PressureTerm, &mut Acceleration)>,
    neighbours: Res<Neighbours>,
    disc: Res<Discretisation>,
) {
    let Some((x, v, rho, vol, p, mut acc)) = single_table(query.contiguous_iter_mut().expect("dense")) else {
        return;
    };
    let (nb, m) = (&*neighbours, disc.mass);
    let two_mu = 2.0 * disc.fluid.viscosity;
    acc.par_iter_mut().enumerate().for_each(|(i, out)| {
        let p_i = p[i].0;
        let (mut pressure, mut viscous) = (DVec2::ZERO, DVec2::ZERO);
        for (j, f_ij) in nb.pairs(i) {
            pressure -= (f_ij * (p_i + p[j].0)) * (x[i].0 - x[j].0);
            if VISCOUS {
                viscous += (f_ij * vol[j].0) * (v[i].0 - v[j].0);
            }
        }
        out.0 = m * pressure + (two_mu / rho[i].0) * viscous;
    });
}
