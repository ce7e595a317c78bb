//! The pressure gradient of the momentum equation (Eq. 15):
//! a_i = -sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) grad_i W_ij, antisymmetric in i and j, so
//! momentum is conserved to round-off.

use super::fluid::{Fluid, FluidInput, FluidLanes, FluidRates};
use super::{Needs, PairTerm, Vector, vector_total};
use crate::lanes::LANES;

/// The pressure part of Eq. 15 with one mass m for every particle.
pub struct PressureGradient {
    /// Particle mass m (kg per metre of depth).
    pub mass: f64,
}

impl PairTerm<Fluid> for PressureGradient {
    const NEEDS: Needs = Needs { pressure: true, ..Needs::NONE };
    /// -sum_j (p_i/rho_i^2 + p_j/rho_j^2) grad_i W_ij.
    type Sums = Vector;
    type Out = ();

    fn start(&self, _: &FluidInput, _: usize) -> Vector {
        [[0.0; LANES]; 2]
    }

    #[inline(always)]
    fn add(&self, sums: &mut Vector, inp: &FluidInput, i: usize, l: &FluidLanes) {
        let p_i = inp.p[i].0;
        for k in 0..LANES {
            let f_p = l.f_ij[k] * (p_i + l.p_j[k]);
            sums[0][k] -= f_p * l.r_ij[0][k];
            sums[1][k] -= f_p * l.r_ij[1][k];
        }
    }

    #[inline(always)]
    fn write(&self, _: &FluidInput, _: usize, sums: &Vector, _: (), rates: &mut FluidRates) {
        rates.acceleration += self.mass * vector_total(sums);
    }

    fn names(&self, names: &mut Vec<&'static str>) {
        names.push("pressure_gradient");
    }
}
