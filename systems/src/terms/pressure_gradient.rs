//! The pressure gradient of the momentum equation (Eq. 15):
//! a_i = -sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) grad_i W_ij, antisymmetric in i and j, so
//! momentum is conserved to round-off.

use super::fluid::{Fluid, FluidInput, FluidPair, FluidRates};
use super::{Needs, PairTerm, Vector};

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

    #[inline(always)]
    fn add(&self, sums: &mut Vector, pair: &FluidPair) {
        let f_p = pair.f_ij * (pair.p_i + pair.p_j);
        *sums -= f_p * pair.r_ij;
    }

    #[inline(always)]
    fn write(&self, _: &FluidInput, _: usize, sums: &Vector, _: (), rates: &mut FluidRates) {
        rates.acceleration += self.mass * sums.total();
    }

    fn names(&self, names: &mut Vec<&'static str>) {
        names.push("pressure_gradient");
    }
}
