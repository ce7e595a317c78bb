//! Continuity (Eq. 14): D rho_i/Dt = sum_j m_j (v_i - v_j) . grad_i W_ij.

use super::fluid::{Fluid, FluidInput, FluidPair, FluidRates};
use super::{Needs, PairTerm, Scalar};

/// Eq. 14 with one mass m for every particle.
pub struct Continuity {
    /// Particle mass m (kg per metre of depth).
    pub mass: f64,
}

impl PairTerm<Fluid> for Continuity {
    const NEEDS: Needs = Needs { velocity: true, ..Needs::NONE };
    /// sum_j v_ij . grad_i W_ij.
    type Sums = Scalar;
    type Out = ();

    #[inline(always)]
    fn add(&self, sums: &mut Scalar, pair: &FluidPair) {
        *sums += pair.f_ij * pair.v_ij.dot(pair.r_ij);
    }

    #[inline(always)]
    fn write(&self, _: &FluidInput, _: usize, sums: &Scalar, _: (), rates: &mut FluidRates) {
        rates.density_rate += self.mass * sums.total();
    }

    fn names(&self, names: &mut Vec<&'static str>) {
        names.push("continuity");
    }
}
