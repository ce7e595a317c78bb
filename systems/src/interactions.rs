//! The pair pass of a step. Every pair term reads the same neighbours, so one loop over each
//! particle's candidates sums them all: continuity (Eq. 14), the pressure gradient and, for a
//! viscous fluid, the Morris viscosity of the momentum equation (Eq. 15), and, when the model
//! needs the free surface, its detection and normals (Eqs. 27, 28). The equation of state
//! (Eq. 3) runs first and gives p/rho^2 per particle.

use crate::components::{
    Acceleration, Density, DensityRate, NearestNeighbour, Normal, Position, PositionDivergence, PressureTerm,
    SurfaceFlag, Velocity, Volume, single_table,
};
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

/// The sums of one particle over its neighbours.
struct PairSums {
    /// sum_j (v_i - v_j) . grad_i W_ij (Eq. 14, without m).
    density_rate: f64,
    /// -sum_j (p_i/rho_i^2 + p_j/rho_j^2) grad_i W_ij (Eq. 15, without m).
    pressure: DVec2,
    /// sum_j V_j v_ij (1/r_ij) dW/dr (the Morris term of Eq. 15, without 2 mu / rho_i).
    viscous: DVec2,
    /// -sum_j V_j r_ij . grad_i W_ij (Eq. 27).
    div_r: f64,
    /// sum_j V_j grad_i W_ij, the colour gradient (Eq. 28).
    grad_c: DVec2,
    /// Smallest r_ij^2 within the support; infinite with none.
    nearest2: f64,
}

type PassQuery<'w, 's> = Query<
    'w,
    's,
    (
        &'static Position,
        &'static Velocity,
        &'static Volume,
        &'static PressureTerm,
        &'static Density,
        &'static mut DensityRate,
        &'static mut Acceleration,
        &'static mut NearestNeighbour,
        &'static mut PositionDivergence,
        &'static mut SurfaceFlag,
        &'static mut Normal,
    ),
>;

/// Stage `Interactions`: sets [`DensityRate`] (Eq. 14), [`Acceleration`] without the surface
/// force (Eq. 15: a_i = -sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) grad_i W_ij, plus for VISCOUS
/// the Morris term sum_j m_j (mu_i + mu_j)/(rho_i rho_j) v_ij (1/r_ij) dW/dr) and
/// [`NearestNeighbour`]; for SURFACE also div r_i = -sum_j V_j r_ij . grad_i W_ij (about 2
/// inside), the flag div r_i <= threshold (Eq. 27) and on the surface the inward normal
/// n_i = grad c_i / |grad c_i| with grad c_i = sum_j V_j grad_i W_ij (Eq. 28), zero elsewhere.
pub fn interactions<const VISCOUS: bool, const SURFACE: bool>(
    mut query: PassQuery,
    neighbours: Res<Neighbours>,
    disc: Res<Discretisation>,
) {
    let Some((x, v, vol, p, rho, mut rate, mut acc, mut nearest, mut div, mut flag, mut normal)) =
        single_table(query.contiguous_iter_mut().expect("dense"))
    else {
        return;
    };
    let (nb, kernel) = (&*neighbours, &disc.kernel);
    let support2 = kernel.support() * kernel.support();
    let sums = |i: usize| {
        let (x_i, v_i, p_i) = (x[i].0, v[i].0, p[i].0);
        let mut s = PairSums {
            density_rate: 0.0,
            pressure: DVec2::ZERO,
            viscous: DVec2::ZERO,
            div_r: 0.0,
            grad_c: DVec2::ZERO,
            nearest2: f64::INFINITY,
        };
        for &j in nb.of(i) {
            let j = j as usize;
            let r_ij = x_i - x[j].0;
            let r2 = r_ij.length_squared();
            // Zero beyond the support, so a candidate there adds nothing to any sum.
            let f_ij = kernel.dw_dr_over_r(r2.sqrt());
            let grad_w_ij = f_ij * r_ij;
            let v_ij = v_i - v[j].0;
            s.nearest2 = s.nearest2.min(if r2 < support2 { r2 } else { f64::INFINITY });
            s.density_rate += v_ij.dot(grad_w_ij);
            s.pressure -= (f_ij * (p_i + p[j].0)) * r_ij;
            if VISCOUS {
                s.viscous += (f_ij * vol[j].0) * v_ij;
            }
            if SURFACE {
                let v_j = vol[j].0;
                s.div_r -= v_j * r_ij.dot(grad_w_ij);
                s.grad_c += v_j * grad_w_ij;
            }
        }
        s
    };
    let (m, two_mu) = (disc.mass, 2.0 * disc.fluid.viscosity);
    let write = |i: usize,
                 s: &PairSums,
                 rate: &mut DensityRate,
                 acc: &mut Acceleration,
                 nearest: &mut NearestNeighbour| {
        rate.0 = m * s.density_rate;
        acc.0 = m * s.pressure + (two_mu / rho[i].0) * s.viscous;
        nearest.0 = s.nearest2.sqrt();
    };
    let fluid = rate.par_iter_mut().zip(acc.par_iter_mut()).zip(nearest.par_iter_mut());
    if SURFACE {
        let threshold = disc.numerics.surface_threshold;
        fluid
            .zip(div.par_iter_mut())
            .zip(flag.par_iter_mut())
            .zip(normal.par_iter_mut())
            .enumerate()
            .for_each(|(i, (((((rate, acc), nearest), div), flag), normal))| {
                let s = sums(i);
                write(i, &s, rate, acc, nearest);
                div.0 = s.div_r;
                flag.0 = s.div_r <= threshold;
                normal.0 = if flag.0 { s.grad_c.normalize_or_zero() } else { DVec2::ZERO };
            });
    } else {
        fluid.enumerate().for_each(|(i, ((rate, acc), nearest))| write(i, &sums(i), rate, acc, nearest));
    }
}
