//! Pressure and viscous accelerations of the momentum equation (Eq. 15), and the equation of
//! state that feeds them (Eq. 3). The pressure system sets the acceleration; every later
//! force (viscosity, surface tension) adds to it.

use crate::components::{Acceleration, Density, Position, Pressure, Velocity, single_table};
use crate::neighbours::Neighbours;
use crate::params::Discretisation;
use bevy_ecs::prelude::*;
use rayon::prelude::*;

/// p = B ((rho/rho0)^7 - 1), Eq. 3.
pub fn equation_of_state(mut query: Query<(&Density, &mut Pressure)>, disc: Res<Discretisation>) {
    for (rho, mut p) in &mut query {
        p.0 = disc.fluid.pressure(rho.0);
    }
}

/// a_i = -sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) grad_i W_ij (Eq. 15, first term). Sets
/// [`Acceleration`].
pub fn pressure_force(
    mut query: Query<(&Position, &Density, &Pressure, &mut Acceleration)>,
    neighbours: Res<Neighbours>,
    disc: Res<Discretisation>,
) {
    let Some((x, rho, p, mut acc)) = single_table(query.contiguous_iter_mut().expect("dense")) else {
        return;
    };
    let (nb, m) = (&*neighbours, disc.mass);
    acc.par_iter_mut().enumerate().for_each(|(i, out)| {
        let p_i = p[i].0 / (rho[i].0 * rho[i].0);
        let mut sum = glam::DVec2::ZERO;
        for (j, f_ij) in nb.pairs(i) {
            let grad_w_ij = f_ij * (x[i].0 - x[j].0);
            sum -= (p_i + p[j].0 / (rho[j].0 * rho[j].0)) * grad_w_ij;
        }
        out.0 = m * sum;
    });
}

/// Morris viscosity, a_i += sum_j m_j (mu_i + mu_j)/(rho_i rho_j) v_ij (1/r_ij) dW/dr
/// (Eq. 15, second term). Scheduled only for a viscous fluid.
pub fn viscous_force(
    mut query: Query<(&Velocity, &Density, &mut Acceleration)>,
    neighbours: Res<Neighbours>,
    disc: Res<Discretisation>,
) {
    let Some((v, rho, mut acc)) = single_table(query.contiguous_iter_mut().expect("dense")) else {
        return;
    };
    let nb = &*neighbours;
    let m_mu_sum = disc.mass * 2.0 * disc.fluid.viscosity;
    acc.par_iter_mut().enumerate().for_each(|(i, out)| {
        let mut sum = glam::DVec2::ZERO;
        for (j, f_ij) in nb.pairs(i) {
            sum += (f_ij / rho[j].0) * (v[i].0 - v[j].0);
        }
        out.0 += (m_mu_sum / rho[i].0) * sum;
    });
}
